//! `vecsra-cli sweep` and `sweep merge`: validates the flags, then calls
//! `vecsra_eval::sweep` (the flying, the lines, the counting and the merge live there); owns
//! the progress bar, where the lines go, and the exit code.

use std::io::Write;
use std::path::Path;

use anyhow::{Context as _, bail};
use vecsra_core::kb::KnowledgeBase;
use vecsra_eval::sweep::{SeedRange, Shard, Summary, SweepOptions, WorldSource, merge, sweep};

use crate::cli::{SweepAction, SweepArgs, SweepMergeArgs, SweepRunArgs};

/// `sweep ...` or `sweep merge ...`: exit 0 when every run succeeded, 1 otherwise.
///
/// # Errors
/// Bad flags or files (exit 2 in `main`).
pub fn sweep_command(args: SweepArgs) -> anyhow::Result<u8> {
    match args.action {
        Some(SweepAction::Merge(m)) => merge_command(m),
        None => run_command(args.run),
    }
}

/// Where the lines go: `--out FILE`, else stdout unless `--json` (which then owns stdout).
fn lines_to(out: Option<&Path>, json: bool) -> anyhow::Result<(Box<dyn Write>, bool)> {
    Ok(match out {
        Some(path) => {
            let f = std::fs::File::create(path)
                .with_context(|| format!("--out {}: cannot create the file", path.display()))?;
            (Box::new(std::io::BufWriter::new(f)), true)
        }
        None if json => (Box::new(std::io::sink()), false),
        None => (Box::new(std::io::stdout().lock()), true),
    })
}

fn run_command(args: SweepRunArgs) -> anyhow::Result<u8> {
    let source = match (args.scenario.as_deref(), args.procedural) {
        (Some(scenario), _) => Some(WorldSource::scenario(scenario)?),
        (None, Some(task)) => Some(
            WorldSource::procedural(task, args.size)
                .map_err(|e| anyhow::anyhow!("--size {}: {e}", args.size))?,
        ),
        (None, None) => None,
    };
    let (Some(source), Some(seeds)) = (source, args.seeds.as_deref()) else {
        bail!(
            "sweep: give --scenario NAME|FILE (or --procedural TASK) and --seeds A..B (or \
             `sweep merge FILES...`)"
        );
    };
    let seeds = SeedRange::parse(seeds)?;
    let shard = match &args.shard {
        Some(s) => Shard::parse(s)?,
        None => Shard::ALL,
    };
    if args.jobs == Some(0) {
        bail!("--jobs 0: give at least 1 parallel run");
    }
    if args.timeout_ms == 0 {
        bail!("--timeout-ms must be at least 1");
    }
    if args.engine.contains(',') || args.engine.starts_with("tcp://") {
        bail!(
            "--engine {}: a sweep takes one engine started over pipes: `bundled`, `swipl` or \
             the path of a vecsra-scasp binary",
            args.engine
        );
    }
    let engine = crate::cli::parse_engines(&args.engine, &args.swipl)
        .map_err(|e| anyhow::anyhow!("{}", format!("{e:#}").replacen("--engines", "--engine", 1)))?
        .remove(0);
    let timeout = std::time::Duration::from_millis(args.timeout_ms);
    let opts = SweepOptions {
        source,
        seeds,
        shard,
        jobs: args.jobs,
        engine: engine.command,
        engine_label: engine.label,
        kb: KnowledgeBase::load_or_bundled(args.kb.as_deref())
            .context("loading the knowledge base")?,
        slicing: !args.no_slice,
        timeout,
        limits: args.reply.limits(timeout)?,
        reasoning_latency: crate::cli::parse_reasoning_latency(&args.reasoning_latency)?,
    };
    let (mut out, lines) = lines_to(args.out.as_deref(), args.json)?;
    let runs = seeds.seeds(shard).count() as u64;
    let bar = vecsra_eval::progress::bar(runs, &format!("sweep {}", opts.source.label()));
    let summary = sweep(&opts, &mut out, lines, &mut |n| bar.set_position(n))?;
    bar.finish_and_clear();
    finish(&summary, args.json)
}

fn merge_command(args: SweepMergeArgs) -> anyhow::Result<u8> {
    if let Some(out) = &args.out {
        let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
            (Ok(a), Ok(b)) => a == b,
            _ => a == b,
        };
        if args.files.iter().any(|f| same(f, out)) {
            bail!(
                "--out {}: is also one of the files to merge; write elsewhere",
                out.display()
            );
        }
    }
    // Everything is read and checked before a byte is written.
    let mut merged = Vec::new();
    let summary = merge(&args.files, &mut merged, args.out.is_some() || !args.json)?;
    let (mut out, _) = lines_to(args.out.as_deref(), args.json)?;
    out.write_all(&merged)
        .and_then(|()| out.flush())
        .context("writing the merged lines")?;
    finish(&summary, args.json)
}

/// The summary in words on stderr, as JSON on stdout with `--json`; the exit code.
fn finish(s: &Summary, json: bool) -> anyhow::Result<u8> {
    eprintln!(
        "{} seeds {}{}: {} runs, {} succeeded, {} violations, {} infeasible; {} action \
         sequences, {} paths, {} trajectories; {:.1} s",
        s.scenario,
        s.seeds,
        s.shard
            .as_ref()
            .map_or(String::new(), |k| format!(" shard {k}")),
        s.runs,
        s.successes,
        s.violations,
        s.infeasible,
        s.distinct_action_sequences,
        s.distinct_paths,
        s.distinct_trajectories,
        s.timing.wall_s
    );
    for f in s.failing_seeds.iter().take(10) {
        eprintln!("  seed {}: {} ({})", f.seed, f.end, f.end_detail);
    }
    if s.failing_seeds.len() > 10 {
        eprintln!(
            "  ... and {} more failing seeds",
            s.failing_seeds.len() - 10
        );
    }
    if json {
        let line = serde_json::to_string(s)?;
        let _ = writeln!(std::io::stdout().lock(), "{line}");
    }
    Ok(if s.failing_seeds.is_empty() { 0 } else { 1 })
}
