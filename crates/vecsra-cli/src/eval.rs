//! `vecsra-cli eval`: validates the flags, then calls the evaluation of `vecsra_eval::eval`
//! (the task table over seeds and engines, the ablations, or `--bench-table`).

use anyhow::{Context as _, bail};
use vecsra_core::kb::KnowledgeBase;
use vecsra_eval::eval::{EvalOptions, ablations_dir, bench_table, eval};

/// `vecsra-cli eval`: validates the flags and the ablation files, then runs [`eval`].
///
/// # Errors
/// Bad flags or files (exit 2 in `main`), engine failures.
pub fn eval_command(args: crate::cli::EvalArgs) -> anyhow::Result<u8> {
    if args.runs == 0 {
        bail!("--runs must be at least 1");
    }
    let engines = crate::cli::parse_engines(&args.engines, &args.swipl)?;
    let kb =
        KnowledgeBase::load_or_bundled(args.kb.as_deref()).context("loading the knowledge base")?;
    if args.bench_table {
        if args.passes == 0 {
            bail!("--passes must be at least 1");
        }
        if engines.len() != 1 || engines[0].label == "swipl" {
            bail!(
                "--bench-table replays the decisions over pipes and in process: give one \
                 bundled-protocol engine (`--engines bundled` or a vecsra-scasp path)"
            );
        }
        return Ok(bench_table(
            &engines[0].command,
            &kb,
            args.passes,
            args.json,
        )?);
    }
    Ok(eval(&EvalOptions {
        runs: args.runs,
        json: args.json,
        ablations: args.ablations.unwrap_or_else(ablations_dir),
        engines,
        kb,
        skip_tasks: args.ablations_only,
        reasoning_latency: crate::cli::parse_reasoning_latency(&args.reasoning_latency)?,
    })?)
}
