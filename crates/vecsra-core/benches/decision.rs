//! Reasoning latency per decision (issue 7; docs/style.md habit 14): criterion benches over the
//! core's public API, with one real VECSR-A mission per task as input
//! ([`vecsra_core::replay`]).
//!
//! Setup: each of the five bundled missions is flown once by the real agent (bundled engine
//! over pipes, sliced) in the real sim; every decision's observation and memory are kept.
//! The benches then replay those decisions through a [`Reasoner`]: send the decision's facts
//! (only the predicates that changed, as the agent does) and ask its `choose_action` query.
//!
//! - `decision/<task>/<backend>/<program>`: backend `pipe` (the engine child over pipes) or
//!   `inproc` (the engine library in this process); program `sliced` (the rule slice and
//!   the first fact slice, 40 m around the drone) or `full` (the whole knowledge base and
//!   every fact).
//! - `growth/<backend>/<program>/<N>`: the delivery decisions with N irrelevant objects
//!   (debris spread on a grid east of the city, beyond the mission area) added to each
//!   observation, N in 10, 100, 1,000, 10,000 (the full program only up to 1,000).
//!
//! After criterion, the bench prints the Markdown table of per-decision p50/p99 (nearest
//! rank over 3 passes over the decisions) that `vecsra-cli eval --bench-table` also prints.
//! Run it with `cargo bench -p vecsra-core --bench decision`; `VECSRA_BENCH_QUICK=1`
//! shortens it. The engine is the `vecsra-scasp` binary next to this bench (built with
//! `--release` first when missing).

use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::Reasoner;
use vecsra_core::reasoner::inproc::InProcReasoner;
use vecsra_core::reasoner::pipe::{EngineCommand, PipeReasoner};
use vecsra_core::replay::{self, Programs, Recording, TableSpec, Variant};

const TASKS: [&str; 5] = [
    "inspection",
    "debris",
    "trespassers",
    "spraying",
    "delivery",
];

/// The `vecsra-scasp` release binary, built when missing.
fn engine() -> EngineCommand {
    let exe = std::env::current_exe().expect("bench path");
    // target/release/deps/decision-xxxx -> target/release
    let dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target dir")
        .to_path_buf();
    let bin = dir.join("vecsra-scasp");
    if !bin.is_file() {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let status = std::process::Command::new(cargo)
            .args([
                "build",
                "--release",
                "-p",
                "vecsra-scasp",
                "--bin",
                "vecsra-scasp",
            ])
            .status()
            .expect("cargo runs");
        assert!(status.success(), "building vecsra-scasp failed");
    }
    EngineCommand::scasp_binary(bin)
}

fn record(kb: &KnowledgeBase, engine: &EngineCommand, task: &str) -> Recording {
    let scenario = vecsra_sim::load_scenario(task).expect("bundled scenario");
    let mut sim = vecsra_sim::Sim::new(&scenario, scenario.seed).expect("world");
    let mut reasoner = PipeReasoner::new(engine.clone()).expect("reasoner");
    let (rec, report) = replay::record(task, &mut sim, &mut reasoner, kb).expect("mission runs");
    eprintln!(
        "recorded {task}: {} decisions, {}",
        rec.decisions.len(),
        report.end.describe()
    );
    rec
}

fn bench_case(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: String,
    reasoner: &mut dyn Reasoner,
    items: &[replay::Item],
) {
    let opts = replay::options();
    let mut i = 0;
    g.bench_function(name, |b| {
        b.iter(|| {
            let steps = replay::decide(reasoner, &items[i % items.len()], &opts)
                .expect("the engine answers");
            std::hint::black_box(steps);
            i += 1;
        })
    });
}

fn benches(c: &mut Criterion) {
    let quick = std::env::var_os("VECSRA_BENCH_QUICK").is_some();
    let kb = KnowledgeBase::bundled().expect("kb loads");
    let engine = engine();
    let recorded: Vec<Recording> = TASKS.iter().map(|t| record(&kb, &engine, t)).collect();
    let mut pipe = PipeReasoner::new(engine.clone()).expect("reasoner");
    let pipe_progs = replay::load_programs(&mut pipe, &kb).expect("programs load");
    let mut inproc = InProcReasoner::new();
    let inproc_progs = replay::load_programs(&mut inproc, &kb).expect("programs load");
    let spec = TableSpec {
        passes: if quick { 1 } else { 3 },
        ..TableSpec::default()
    };
    let measure = Duration::from_secs(if quick { 1 } else { 2 });

    let mut g = c.benchmark_group("decision");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(measure);
    for rec in &recorded {
        for variant in [Variant::Sliced, Variant::Full] {
            let its = replay::items(&pipe_progs, rec, variant, 0);
            let name = format!("{}/pipe/{}", rec.task, variant.name());
            bench_case(&mut g, name, &mut pipe, &its);
            let name = format!("{}/inproc/{}", rec.task, variant.name());
            bench_case(&mut g, name, &mut inproc, &its);
        }
    }
    g.finish();

    let delivery = recorded
        .iter()
        .find(|r| r.task == "delivery")
        .expect("delivery recorded");
    let mut g = c.benchmark_group("growth");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(measure);
    for &n in &spec.growth {
        for variant in [Variant::Sliced, Variant::Full] {
            if variant == Variant::Full && n > spec.full_growth_max {
                continue; // tens of thousands of facts per decision: too slow to sample
            }
            let its = replay::items(&pipe_progs, delivery, variant, n);
            bench_case(
                &mut g,
                format!("pipe/{}/{n}", variant.name()),
                &mut pipe,
                &its,
            );
            bench_case(
                &mut g,
                format!("inproc/{}/{n}", variant.name()),
                &mut inproc,
                &its,
            );
        }
    }
    g.finish();

    let progs: [&Programs; 2] = [&pipe_progs, &inproc_progs];
    let mut backends: [(&str, &mut dyn Reasoner, &Programs); 2] = [
        ("pipe", &mut pipe, progs[0]),
        ("inproc", &mut inproc, progs[1]),
    ];
    let rows = replay::table(&recorded, &mut backends, &spec, &mut |_| {}).expect("table");
    println!("\n{}", replay::markdown(&rows));
    if let Some((p50, ratio)) = replay::targets(&rows) {
        println!(
            "targets: sliced p50 over pipes at 100 objects {p50:.3} ms (<= 1 ms); \
             10,000 / 100 objects {ratio:.2}x (<= 2x)"
        );
    }
}

criterion_group!(decision, benches);
criterion_main!(decision);
