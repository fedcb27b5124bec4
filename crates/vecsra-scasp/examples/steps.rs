//! Solves a program's own query (`?- ...`) repeatedly and prints the machine steps and the
//! solve time per run: a quick probe for profiling the solver (`perf record` on this).
//!
//! `cargo run --release -p vecsra-scasp --example steps -- FILE [RUNS] [ANSWERS] [all|prev|dcc]`
//! (`dcc`: `prev` with dynamic consistency checking, as `--dcc`).

use std::time::Instant;

// The allocator of the `vecsra-scasp` binary, so that the figures are the engine's.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;
use vecsra_scasp::api::{Engine, EngineOptions, QueryLimits};

fn main() -> anyhow::Result<()> {
    vecsra_scasp::server::no_transparent_huge_pages();
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .ok_or_else(|| anyhow::anyhow!("usage: steps FILE [RUNS] [ANSWERS] [all|prev|dcc]"))?;
    let runs: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(10);
    let answers: usize = args.next().map(|s| s.parse()).transpose()?.unwrap_or(1);
    let mode = args.next();
    let dcc = mode.as_deref() == Some("dcc");
    let forall = match mode.as_deref() {
        None | Some("all") => vecsra_scasp::api::ForallAlgo::All,
        Some("prev" | "dcc") => vecsra_scasp::api::ForallAlgo::Prev,
        Some(o) => anyhow::bail!("unknown forall algorithm {o:?} (all, prev or dcc)"),
    };
    let src = std::fs::read_to_string(&path)?;
    let t0 = Instant::now();
    let prog = Engine::new(EngineOptions {
        forall,
        ..Default::default()
    })
    .load_str(&path, &src, &[])?;
    let load = t0.elapsed();
    let mut best = f64::MAX;
    let mut steps = 0;
    let mut found = 0;
    for _ in 0..runs {
        let t = Instant::now();
        let limits = QueryLimits {
            max_answers: Some(answers),
            dcc,
            ..Default::default()
        };
        let mut it = prog
            .session()
            .program_query(limits)
            .ok_or_else(|| anyhow::anyhow!("{path}: no query"))?;
        found = 0;
        for a in it.by_ref() {
            a.map_err(|s| anyhow::anyhow!("query stopped: {s:?}"))?;
            found += 1;
        }
        steps = it.steps();
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!(
        "{path}: load {:.3} ms, solve {:.3} ms (best of {runs}), {steps} steps, {found} answers",
        load.as_secs_f64() * 1e3,
        best * 1e3
    );
    Ok(())
}
