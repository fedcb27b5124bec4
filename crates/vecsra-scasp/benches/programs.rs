//! Criterion bench over the s(CASP) benchmark programs (issue 3, scasp-engine.md §6.5).
//!
//! Inputs: `benches/programs/` (a copy of the project's shared bench folder; its README holds
//! the reference system's figures) plus the `uav_cycle` decision scaled up by
//! `programs/scale/gen_uav_cycle.py` (`scale/uav_cycle_B_O.pl`, B beds and O objects).
//!
//! For each program the bench measures, as the reference README does, the first answer
//! (`-s1`) and, where the README measured it, all answers (`-s0`): reading and compiling
//! once, then solving the program's own query from a fresh machine per iteration. A
//! separate `compile/` group measures reading + compiling. Before registering a bench, one
//! probe run checks that the query finishes within a step budget and a time limit; a
//! program that does not is skipped with a printed reason (and its answer count and steps
//! are printed for those that do).
//!
//! Run: `cargo bench -p vecsra-scasp --bench programs` (add a criterion filter such as
//! `uav_cycle` to run one). Every bench uses `sample_size(10)` and a short measurement time.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};
use vecsra_scasp::compile::code::{CompiledProgram, QueryTpl};
use vecsra_scasp::compile::{CompileOptions, compile};
use vecsra_scasp::program::parse_program;
use vecsra_scasp::solve::{Limits, Machine, MachineOptions, Stop};

/// Step budget of the probe run (goal dispatches).
const PROBE_STEPS: u64 = 200_000_000;
/// Wall-clock limit of the probe run.
const PROBE_TIME: Duration = Duration::from_secs(10);

/// (file, bench all answers too)
const PROGRAMS: &[(&str, bool)] = &[
    ("uav_cycle.pl", true),
    ("hamcycle.pl", true),
    ("grid_path.pl", false),
    ("queens.pl", false),
    ("scale/uav_cycle_40_120.pl", false),
    ("scale/uav_cycle_100_1000.pl", false),
    ("scale/uav_cycle_1000_10000.pl", false),
];

struct Loaded {
    prog: Arc<CompiledProgram>,
    query: Arc<QueryTpl>,
}

fn dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/benches/programs"))
}

fn load(file: &str) -> Result<Loaded, String> {
    let path = dir().join(file);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let name = path.to_string_lossy().into_owned();
    let (prog, diags) = parse_program(&name, &text);
    if let Some(d) = diags.iter().find(|d| d.is_error()) {
        return Err(format!("read error: {}", d.render()));
    }
    let out = compile(&prog, &CompileOptions::default());
    if let Some(d) = out.diagnostics.iter().find(|d| d.is_error()) {
        return Err(format!("compile error: {}", d.render()));
    }
    let query = out
        .program
        .query
        .clone()
        .ok_or_else(|| "the program has no query".to_string())?;
    Ok(Loaded {
        prog: Arc::new(out.program),
        query: Arc::new(query),
    })
}

/// Solves the query; `max` answers (0 = all). Returns (answers, steps, how it stopped).
fn solve(l: &Loaded, max: usize, limits: Limits) -> (usize, u64, Stop) {
    let mut m = Machine::new(
        Arc::clone(&l.prog),
        Arc::clone(&l.query),
        MachineOptions {
            limits,
            ..MachineOptions::default()
        },
    );
    let mut n = 0;
    loop {
        match m.next_answer() {
            Stop::Answer => {
                n += 1;
                if max != 0 && n >= max {
                    return (n, m.steps, Stop::Answer);
                }
            }
            other => return (n, m.steps, other),
        }
    }
}

fn probe(l: &Loaded, max: usize) -> Result<(usize, u64, Duration), String> {
    let limits = Limits {
        max_steps: Some(PROBE_STEPS),
        deadline: Some(Instant::now() + PROBE_TIME),
        ..Limits::default()
    };
    let t = Instant::now();
    let (n, steps, stop) = solve(l, max, limits);
    let took = t.elapsed();
    match stop {
        Stop::Answer | Stop::Exhausted => Ok((n, steps, took)),
        Stop::Limit => Err(format!(
            "exceeded the step budget ({PROBE_STEPS} steps) after {n} answers"
        )),
        Stop::Timeout => Err(format!(
            "exceeded {PROBE_TIME:?} ({steps} steps, {n} answers)"
        )),
        Stop::Cancelled => Err("cancelled".to_string()),
    }
}

fn bench_programs(c: &mut Criterion) {
    let mut compile_group = c.benchmark_group("compile");
    compile_group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    for (file, _) in PROGRAMS {
        let path = dir().join(file);
        let Ok(text) = std::fs::read_to_string(&path) else {
            println!("skipping compile/{file}: cannot read {}", path.display());
            continue;
        };
        let name = path.to_string_lossy().into_owned();
        compile_group.bench_function(*file, |b| {
            b.iter(|| {
                let (prog, _) = parse_program(&name, black_box(&text));
                black_box(compile(&prog, &CompileOptions::default()))
            })
        });
    }
    compile_group.finish();

    let mut group = c.benchmark_group("solve");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(3));
    for (file, all) in PROGRAMS {
        let loaded = match load(file) {
            Ok(l) => l,
            Err(e) => {
                println!("skipping {file}: {e}");
                continue;
            }
        };
        let modes: &[(&str, usize)] = if *all {
            &[("first", 1), ("all", 0)]
        } else {
            &[("first", 1)]
        };
        for (mode, max) in modes {
            match probe(&loaded, *max) {
                Err(why) => println!("skipping solve/{file}/{mode}: {why}"),
                Ok((n, steps, took)) => {
                    println!("probe solve/{file}/{mode}: {n} answer(s), {steps} steps, {took:?}");
                    group.bench_function(format!("{file}/{mode}"), |b| {
                        b.iter(|| black_box(solve(&loaded, *max, Limits::default())))
                    });
                }
            }
        }
    }
    group.finish();
}

criterion_group!(benches, bench_programs);
criterion_main!(benches);
