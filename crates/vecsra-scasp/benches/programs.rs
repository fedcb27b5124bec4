//! Criterion bench over the s(CASP) benchmark programs (issue 3, docs/scasp-engine.md §6.5).
//!
//! Inputs: `benches/programs/` (a copy of the project's shared bench folder; its README holds
//! the reference system's figures) plus the `uav_cycle` decision scaled up
//! (`scale/uav_cycle_B_O.pl`, B beds and O objects), generated when the bench starts by
//! `common/scale.rs` (`programs/scale/README.md` has the reference figures for these sizes).
//!
//! Everything goes through the library API (`vecsra_scasp::api`, docs/scasp-engine.md §6.7): `Engine::load_str`
//! once per program, then per iteration a fresh `Session` runs the program's own query
//! (`Session::program_query`) and collects owned answers. As the reference README does, the
//! bench measures the first answer (`-s1`) and, where the README measured it, all answers
//! (`-s0`); a separate `load/` group measures reading + compiling. Before registering a
//! solve bench, one probe run checks that the query finishes within a step budget and a time
//! limit; a program that does not is skipped with a printed reason. The probe also prints the
//! answer count, the steps and the first answer's bindings.
//!
//! Bench names are `solve/FILE/ALGO/first|all` with ALGO the forall algorithm.
//!
//! Run: `cargo bench -p vecsra-scasp --bench programs` (add a criterion filter such as
//! `uav_cycle` to run one). Every bench uses `sample_size(10)` and a short measurement time.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};
use vecsra_scasp::api::{Engine, EngineOptions, ForallAlgo, Program, QueryLimits, Status};

/// Step budget of the probe run (goal dispatches).
const PROBE_STEPS: u64 = 200_000_000;
/// Wall-clock limit of the probe run.
const PROBE_TIME: Duration = Duration::from_secs(10);

/// (file, bench all answers too, forall algorithm). The reference figures are for the
/// default `all`; the `uav_cycle` family also runs under `prev`, the sound algorithm the
/// agent uses (docs/scasp-engine.md §3.6.4): under `all` the reference and this engine both
/// search exponentially long on the larger worlds (a failing forall over an obstructed bed
/// backtracks through every combination of the `on/2` fact duals).
const PROGRAMS: &[(&str, bool, ForallAlgo)] = &[
    ("uav_cycle.pl", true, ForallAlgo::All),
    ("uav_cycle.pl", true, ForallAlgo::Prev),
    ("hamcycle.pl", true, ForallAlgo::All),
    ("grid_path.pl", false, ForallAlgo::All),
    ("queens.pl", false, ForallAlgo::All),
    ("scale/uav_cycle_40_120.pl", false, ForallAlgo::All),
    ("scale/uav_cycle_40_120.pl", false, ForallAlgo::Prev),
    ("scale/uav_cycle_100_1000.pl", false, ForallAlgo::Prev),
    ("scale/uav_cycle_1000_10000.pl", false, ForallAlgo::Prev),
];

#[path = "common/scale.rs"]
mod scale;

fn dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/benches/programs"))
}

/// The program `file` names: a generated `scale/` world, or a file of `benches/programs/`.
fn read(file: &str) -> Result<(String, String), String> {
    if let Some(text) = scale::program_for(file) {
        return Ok((file.to_string(), text));
    }
    let path = dir().join(file);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((path.to_string_lossy().into_owned(), text))
}

fn load(name: &str, text: &str, forall: ForallAlgo) -> Result<Arc<Program>, String> {
    Engine::new(EngineOptions {
        forall,
        ..EngineOptions::default()
    })
    .load_str(name, text, &[])
    .map_err(|e| format!("load error: {e}"))
}

/// Runs the program's query for `max` answers (0 = all). Returns (answers, steps, status,
/// bindings of the first answer).
fn solve(
    p: &Arc<Program>,
    max: usize,
    limits: QueryLimits,
) -> (usize, u64, Option<Status>, String) {
    let limits = QueryLimits {
        max_answers: Some(max),
        ..limits
    };
    let Some(mut answers) = p.session().program_query(limits) else {
        return (0, 0, Some(Status::Complete), String::new());
    };
    let mut n = 0;
    let mut first = String::new();
    for a in answers.by_ref() {
        match a {
            Ok(a) => {
                if n == 0 {
                    first = a
                        .bound_variables()
                        .iter()
                        .map(|name| format!("{name} = {}", a.binding_text(name)))
                        .collect::<Vec<_>>()
                        .join(", ");
                }
                n += 1;
            }
            Err(_) => break,
        }
    }
    (n, answers.steps(), answers.status(), first)
}

fn probe(p: &Arc<Program>, max: usize) -> Result<String, String> {
    let limits = QueryLimits {
        max_steps: Some(PROBE_STEPS),
        timeout: Some(PROBE_TIME),
        ..QueryLimits::default()
    };
    let t = Instant::now();
    let (n, steps, status, first) = solve(p, max, limits);
    let took = t.elapsed();
    match status {
        Some(Status::Complete) | None => Ok(format!(
            "{n} answer(s), {steps} steps, {took:?}; first: {}",
            if first.is_empty() {
                "no bindings"
            } else {
                &first
            }
        )),
        Some(Status::Limit) => Err(format!(
            "exceeded the step budget ({PROBE_STEPS} steps) after {n} answer(s)"
        )),
        Some(Status::Timeout) => Err(format!(
            "exceeded {PROBE_TIME:?} ({steps} steps, {n} answer(s))"
        )),
        Some(Status::Cancelled) => Err("cancelled".to_string()),
    }
}

fn bench_programs(c: &mut Criterion) {
    let mut load_group = c.benchmark_group("load");
    load_group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    for (file, _, forall) in PROGRAMS {
        if *forall != ForallAlgo::All {
            continue;
        }
        match read(file) {
            Err(e) => println!("skipping load/{file}: {e}"),
            Ok((name, text)) => {
                load_group.bench_function(*file, |b| {
                    b.iter(|| black_box(load(&name, &text, ForallAlgo::All)))
                });
            }
        }
    }
    load_group.finish();

    let mut group = c.benchmark_group("solve");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(3));
    for (file, all, forall) in PROGRAMS {
        let algo = match forall {
            ForallAlgo::All => "all",
            ForallAlgo::Prev => "prev",
        };
        let file = &format!("{file}/{algo}");
        let path = file.rsplit_once('/').map(|p| p.0).unwrap_or(file);
        let prog = match read(path).and_then(|(name, text)| load(&name, &text, *forall)) {
            Ok(p) => p,
            Err(e) => {
                println!("skipping solve/{file}: {e}");
                continue;
            }
        };
        let modes: &[(&str, usize)] = if *all {
            &[("first", 1), ("all", 0)]
        } else {
            &[("first", 1)]
        };
        for (mode, max) in modes {
            match probe(&prog, *max) {
                Err(why) => println!("skipping solve/{file}/{mode}: {why}"),
                Ok(info) => {
                    println!("probe solve/{file}/{mode}: {info}");
                    group.bench_function(format!("{file}/{mode}"), |b| {
                        b.iter(|| black_box(solve(&prog, *max, QueryLimits::default())))
                    });
                }
            }
        }
    }
    group.finish();
}

criterion_group!(benches, bench_programs);
criterion_main!(benches);
