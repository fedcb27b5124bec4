//! Criterion bench of the fact tables (docs/scasp-engine.md §6.5 items 1 and 5, §6.6).
//!
//! - `facts/swap_uav_cycle`: one `facts` change of `benches/programs/uav_cycle.pl` with all
//!   its fact predicates dynamic (≈ 90 facts): reading the fact text, applying it and
//!   building the new version (`DynProgram::change_facts` + `snapshot`);
//!   The same text every time: its facts come from the fact cache (`dynamic.rs`), and
//!   the version is the previous one edited in place (nothing changed but the version);
//! - `facts/swap_one_changed`: two texts that differ in the drone's position, in turn
//!   (the agent's case: the facts resent, a few of them changed): cached rows, and the
//!   version edited in place (`compile::region::patch_version`);
//! - `facts/swap_new_rows`: a text whose every row is new (no cached row), and the
//!   version built afresh when the number of facts changes (one row more or less in
//!   turn);
//! - `facts/version_build`: building the version alone (the region of the facts' clauses,
//!   duals, indexes and tables over the rules compiled once);
//! - `facts/full_compile`: what a version cost before, a compile of the whole program;
//! - `facts/solve_uav_cycle/{fast,generic}`: the first `choose_action(A, s0,
//!   goal(spray_all))` answer with the fast fact duals (ground probe, first-argument skip)
//!   and with the generic duals. The machine steps of both are printed first.
//!
//! Run: `cargo bench -p vecsra-scasp --bench facts`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use vecsra_scasp::api::{Answers, Engine, EngineOptions, Program, QueryLimits};
use vecsra_scasp::compile::{CompileOptions, compile};
use vecsra_scasp::dynamic::{DynProgram, UnknownPolicy};
use vecsra_scasp::program::{NoFiles, parse_program_with};

const PROGRAM: &str = include_str!("programs/uav_cycle.pl");
const QUERY: &str = "choose_action(A, s0, goal(spray_all))";
const FACT_PREDS: [&str; 13] = [
    "drone_at/3",
    "holding/1",
    "battery/1",
    "is_landed/1",
    "spray_range/1",
    "person_radius/1",
    "bed/1",
    "at/4",
    "target/1",
    "sprayed/1",
    "object/2",
    "on/2",
    "obstructed/1",
];

/// The fact lines of the program's fact predicates.
fn fact_text(dynamic: &[String]) -> String {
    let names: Vec<String> = dynamic
        .iter()
        .map(|d| format!("{}(", d.rsplit_once('/').map(|x| x.0).unwrap_or(d)))
        .collect();
    PROGRAM
        .lines()
        .filter(|l| {
            let l = l.trim();
            !l.contains(":-") && l.ends_with('.') && names.iter().any(|n| l.starts_with(n))
        })
        .map(|l| format!("{l}\n"))
        .collect()
}

/// The fact predicates of the program that really are fact-only.
fn dynamic_preds() -> Vec<String> {
    let rules: Vec<&str> = PROGRAM.lines().filter(|l| l.contains(":-")).collect();
    FACT_PREDS
        .iter()
        .filter(|d| {
            let n = format!("{}(", d.rsplit_once('/').map(|x| x.0).unwrap_or(d));
            !rules.iter().any(|r| r.trim_start().starts_with(&n))
        })
        .map(|s| s.to_string())
        .collect()
}

/// `uav_cycle.pl` loaded with the default options (no dynamic predicate).
fn uav_cycle() -> std::sync::Arc<Program> {
    Engine::new(EngineOptions::default())
        .load_str("uav_cycle.pl", PROGRAM, &[])
        .expect("load")
}

/// [`QUERY`] on `prog` for its first answer, with the fast fact duals or (`long_tree`) the
/// generic ones.
fn first_answer(prog: &std::sync::Arc<Program>, long_tree: bool) -> Answers {
    prog.session()
        .query(
            QUERY,
            QueryLimits {
                long_tree,
                max_answers: Some(1),
                ..Default::default()
            },
        )
        .expect("query")
}

fn steps(long_tree: bool) -> (String, u64) {
    let mut it = first_answer(&uav_cycle(), long_tree);
    let a = it.next().expect("an answer").expect("no limit");
    (a.binding_text("A"), it.steps())
}

fn bench(c: &mut Criterion) {
    let dynamic = dynamic_preds();
    let text = fact_text(&dynamic);
    let n_facts = text.lines().count();
    let (a1, fast) = steps(false);
    let (a2, generic) = steps(true);
    assert_eq!(a1, a2);
    eprintln!(
        "uav_cycle decision (A = {a1}): {fast} machine steps with the fast fact duals, \
         {generic} with the generic duals; fact swap of {n_facts} facts over {} dynamic predicates",
        dynamic.len()
    );

    let (mut dp, _) = DynProgram::load_sources(
        &[("uav_cycle.pl".to_string(), PROGRAM.to_string())],
        &dynamic,
        UnknownPolicy::Warning,
        &NoFiles,
    )
    .expect("load");
    let mut g = c.benchmark_group("facts");
    g.bench_function("swap_uav_cycle", |b| {
        b.iter(|| {
            dp.change_facts(&dynamic, Some(&text), None, None)
                .expect("facts");
            black_box(dp.snapshot());
        })
    });
    let moved = text.replacen("drone_at(0, 0, 12).", "drone_at(5, 0, 12).", 1);
    assert_ne!(moved, text, "the fixture has the drone's position");
    let mut flip = false;
    let patched = dp.patched_versions();
    g.bench_function("swap_one_changed", |b| {
        b.iter(|| {
            flip = !flip;
            let t = if flip { &moved } else { &text };
            dp.change_facts(&dynamic, Some(t), None, None)
                .expect("facts");
            black_box(dp.snapshot());
        })
    });
    assert!(
        dp.patched_versions() > patched,
        "versions were edited in place"
    );
    let mut n = 0u64;
    g.bench_function("swap_new_rows", |b| {
        b.iter(|| {
            n += 1;
            // every row new (the last argument counts), one row more every other time
            let mut t: String = text
                .lines()
                .map(|l| match l.strip_prefix("at(") {
                    Some(rest) => format!("at({}, {n}).\n", &rest[..rest.rfind(',').unwrap_or(0)]),
                    None => format!("{l}\n"),
                })
                .collect();
            if n.is_multiple_of(2) {
                t.push_str(&format!("battery({n}).\n"));
            }
            dp.change_facts(&dynamic, Some(&t), None, None)
                .expect("facts");
            black_box(dp.snapshot());
        })
    });
    g.bench_function("version_build", |b| {
        b.iter(|| black_box(dp.build_version()))
    });
    let (p, _) = parse_program_with("uav_cycle.pl", PROGRAM, &NoFiles);
    g.bench_function("full_compile", |b| {
        b.iter(|| black_box(compile(&p, &CompileOptions::default())))
    });
    let prog = uav_cycle();
    for (name, long_tree) in [("fast", false), ("generic", true)] {
        g.bench_function(format!("solve_uav_cycle/{name}"), |b| {
            b.iter(|| black_box(first_answer(&prog, long_tree).next()))
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
