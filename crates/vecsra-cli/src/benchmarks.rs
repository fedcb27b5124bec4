//! `vecsra-cli benchmarks [--out docs/benchmarks.md]`: writes the whole figures file, every
//! section measured in one run on one host, so that the ratios in it compare like with like.
//!
//! Sections (each issue that adds figures adds its section here):
//! 1. **The reference s(CASP) in the loop**: every decision of the five missions (flown on
//!    the bundled engine with `--dump-programs`) replayed on the bundled engine and on the
//!    reference ([`vecsra_core::differential`]): how many first answers agree, and how many
//!    agree on the first five answers with their models; then the task table of `eval
//!    --engines bundled,swipl` with each engine's reasoning time per decision and per task and
//!    their ratio.
//! 2. **Reasoning latency per decision**: the table of `eval --bench-table` (pipes and in
//!    process, sliced and full, the irrelevant-object sweep).
//!
//! Without the reference (`--skip-reference`) section 1 says so instead of giving figures.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Context as _;
use vecsra_core::agent::{Agent, AgentConfig};
use vecsra_core::differential::{self, EngineSpec, ReplayOptions};
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::pipe::{EngineCommand, PipeReasoner};

use vecsra_eval::eval::{self, TASKS};

/// `benchmarks` flags.
#[derive(Debug, clap::Args)]
pub struct BenchmarksArgs {
    /// The file to write (`-` for stdout)
    #[arg(long, default_value = "docs/benchmarks.md", value_name = "FILE")]
    pub out: PathBuf,
    /// Seeds per task of the side-by-side task table
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub runs: u32,
    /// Passes over the recorded decisions per row of the latency table
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub passes: usize,
    /// Leave out the figures that need the reference s(CASP)
    #[arg(long)]
    pub skip_reference: bool,
    #[command(flatten)]
    pub swipl: crate::cli::SwiplArgs,
}

/// Runs every section and writes the file; exit 0, or 1 when the engines disagree on a
/// decision or a mission fails (the file is written all the same).
///
/// # Errors
/// Bad flags, a missing reference (unless skipped), engine or scenario failures, an
/// unwritable output.
pub fn benchmarks_command(args: BenchmarksArgs) -> anyhow::Result<u8> {
    if args.runs == 0 || args.passes == 0 {
        anyhow::bail!("--runs and --passes must be at least 1");
    }
    let kb = KnowledgeBase::bundled().context("loading the knowledge base")?;
    let bundled = EngineSpec {
        label: "bundled".into(),
        command: EngineCommand::cli_binary(
            std::env::current_exe().context("cannot find this program's own path")?,
        ),
    };
    let reference = if args.skip_reference {
        None
    } else {
        Some(EngineSpec {
            label: "swipl".into(),
            command: args.swipl.command().context(
                "the reference s(CASP) is needed for section 1 (or give --skip-reference)",
            )?,
        })
    };
    let profile = if cfg!(debug_assertions) {
        "debug"
    } else {
        "release"
    };
    let mut doc = String::new();
    let _ = writeln!(doc, "# Benchmarks");
    let _ = writeln!(doc);
    let _ = writeln!(
        doc,
        "Written by `vecsra-cli benchmarks` ({profile} build) on {}, {}. Every figure of this \
         file was measured in that one run on that one host; compare the ratios, which hold \
         across hosts, rather than the absolute times, which differ 2-3x between hosts.",
        eval::machine(),
        eval::utc_now()
    );
    let _ = writeln!(doc);
    let mut ok = true;

    let _ = writeln!(doc, "## 1. The reference s(CASP) in the loop");
    let _ = writeln!(doc);
    match &reference {
        None => {
            let _ = writeln!(
                doc,
                "Not measured in this run (`--skip-reference`). With SWI-Prolog and s(CASP) \
                 1.1.4 (`--swipl`, `--scasp-lib`), this section replays every decision of the \
                 five missions on both engines and gives the side-by-side task table."
            );
        }
        Some(reference) => {
            ok &= reference_section(&mut doc, &kb, &bundled, reference, args.runs)?;
        }
    }
    let _ = writeln!(doc);

    let _ = writeln!(doc, "## 2. Reasoning latency per decision");
    let _ = writeln!(doc);
    let bar = crate::progress::bar(0, "latency table");
    let rows = eval::latency_rows(&bundled.command, &kb, args.passes, &mut |s| {
        bar.set_message(format!("latency table: {s}"));
        bar.tick();
    })?;
    bar.finish_and_clear();
    let _ = writeln!(
        doc,
        "Each task flown once and recorded, then its decisions replayed {} times over pipes \
         and in process, sliced and with the whole knowledge base, and with irrelevant objects \
         added (`vecsra-cli eval --bench-table`):",
        args.passes
    );
    let _ = writeln!(doc);
    doc.push_str(&vecsra_core::replay::markdown(&rows));
    if let Some((p50, ratio)) = vecsra_core::replay::targets(&rows) {
        let _ = writeln!(doc);
        let _ = writeln!(
            doc,
            "Sliced p50 over pipes at 100 objects: {p50:.3} ms; 10,000 objects over 100 \
             objects: {ratio:.2}x."
        );
    }

    if args.out.as_os_str() == "-" {
        print!("{doc}");
    } else {
        if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        std::fs::write(&args.out, &doc)
            .with_context(|| format!("writing {}", args.out.display()))?;
        eprintln!("wrote {}", args.out.display());
    }
    Ok(if ok { 0 } else { 1 })
}

/// Section 1; `false` when the engines disagree somewhere or a mission failed.
fn reference_section(
    doc: &mut String,
    kb: &KnowledgeBase,
    bundled: &EngineSpec,
    reference: &EngineSpec,
    runs: u32,
) -> anyhow::Result<bool> {
    let dir = std::env::temp_dir().join(format!("vecsra-benchmarks-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut programs = Vec::new();
    let bar = crate::progress::bar(TASKS.len() as u64, "flying the missions");
    for task in TASKS {
        let scenario = vecsra_sim::load_scenario(task).with_context(|| format!("task `{task}`"))?;
        let mut sim = vecsra_sim::Sim::new(&scenario, scenario.seed)
            .with_context(|| format!("building `{task}`"))?;
        let mut reasoner = PipeReasoner::new(bundled.command.clone())?;
        let config = AgentConfig {
            dump_dir: Some(dir.join(task)),
            ..AgentConfig::default()
        };
        let mut agent = Agent::new(&mut reasoner, kb, config)?;
        let report = agent.run(&mut sim, &mut ())?;
        anyhow::ensure!(
            report.success,
            "{task}: the mission failed on the bundled engine"
        );
        programs.extend(
            differential::read_dump_dir(&dir.join(task))?
                .into_iter()
                .map(|mut p| {
                    p.name = format!("{task}/{}", p.name);
                    p
                }),
        );
        bar.inc(1);
    }
    bar.finish_and_clear();
    let engines = [bundled.clone(), reference.clone()];
    let replay = |models: usize, what: &str| {
        let bar = crate::progress::bar(programs.len() as u64, what);
        let r = differential::replay(
            &programs,
            &engines,
            ReplayOptions {
                models,
                timeout: std::time::Duration::from_secs(120),
            },
            &mut |n| bar.set_position(n as u64),
        );
        bar.finish_and_clear();
        r
    };
    let first = replay(0, "replaying (first answers)")?;
    let models = replay(5, "replaying (five answers with models)")?;
    let _ = std::fs::remove_dir_all(&dir);
    let _ = writeln!(
        doc,
        "**Replay** (`vecsra-cli replay DIR --engines bundled,swipl`, every decision of the five \
         missions, written with `run --dump-programs`): the first answer (the action) agrees on \
         **{} of {}** decisions; the first five answers with their models agree on {} of {}.",
        first.decisions - first.disagreements,
        first.decisions,
        models.decisions - models.disagreements,
        models.decisions
    );
    if models.disagreements > 0 {
        let _ = writeln!(
            doc,
            "Where the models differ, the listed cause is in \
             `crates/vecsra-scasp/tests/conformance/KNOWN_DIFFERENCES.md`."
        );
    }
    let _ = writeln!(doc);
    let _ = writeln!(
        doc,
        "Per decision, each engine loads the decision's program and answers its query \
         (for the reference, a query includes compiling the program):"
    );
    let _ = writeln!(doc);
    let _ = writeln!(doc, "| engine | total ms | p50 ms per decision | ratio |");
    let _ = writeln!(doc, "|---|---:|---:|---:|");
    for t in &first.totals {
        let _ = writeln!(
            doc,
            "| {} | {:.1} | {:.2} | {:.1}x |",
            t.engine, t.wall_ms, t.wall_ms_p50, t.ratio_to_first
        );
    }
    let _ = writeln!(doc);

    let bar = crate::progress::bar(0, "task table");
    let mut rows = Vec::new();
    let mut agree = true;
    for task in TASKS {
        let mut cols = Vec::new();
        for e in &engines {
            bar.set_message(format!("task table: {task} on {}", e.label));
            bar.tick();
            cols.push(eval::run_task(&e.command, kb, task, runs, &mut |_| {})?);
        }
        agree &= cols[1]
            .outcomes
            .iter()
            .zip(&cols[0].outcomes)
            .all(|(a, b)| a.actions == b.actions);
        rows.push(cols);
    }
    bar.finish_and_clear();
    let _ = writeln!(
        doc,
        "**Task table** (`vecsra-cli eval --engines bundled,swipl --runs {runs}`; reasoning \
         time is the agent's wall time per decision: facts, query and answer over the pipe). \
         The paper reports 1.24-1.32 s of s(CASP) per action on its host; the ratio column is \
         the comparison that carries over:"
    );
    let _ = writeln!(doc);
    let _ = writeln!(
        doc,
        "| task | decisions | bundled p50 ms | swipl p50 ms | ratio p50 | bundled ms per task | swipl ms per task | ratio per task |"
    );
    let _ = writeln!(doc, "|---|---:|---:|---:|---:|---:|---:|---:|");
    let (mut tb, mut ts) = (0.0, 0.0);
    for cols in &rows {
        let (b, s) = (&cols[0], &cols[1]);
        tb += b.reasoning_ms_per_task;
        ts += s.reasoning_ms_per_task;
        let _ = writeln!(
            doc,
            "| {} | {:.1} | {:.2} | {:.1} | {:.0}x | {:.1} | {:.0} | {:.0}x |",
            b.task,
            b.decisions,
            b.reasoning_ms.p50,
            s.reasoning_ms.p50,
            s.reasoning_ms.p50 / b.reasoning_ms.p50.max(1e-9),
            b.reasoning_ms_per_task,
            s.reasoning_ms_per_task,
            s.reasoning_ms_per_task / b.reasoning_ms_per_task.max(1e-9)
        );
    }
    let _ = writeln!(
        doc,
        "| all tasks | | | | | {tb:.1} | {ts:.0} | {:.0}x |",
        ts / tb.max(1e-9)
    );
    let _ = writeln!(doc);
    let _ = writeln!(
        doc,
        "The two engines took the same actions in every run: {}.",
        if agree { "yes" } else { "**no**" }
    );
    Ok(agree && first.disagreements == 0)
}
