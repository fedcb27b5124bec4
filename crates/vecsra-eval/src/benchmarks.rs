//! The figures file, `docs/benchmarks.md`: every section measured in one run on one host, so
//! that the ratios in it compare like with like (`vecsra-cli benchmarks` calls [`figures`]
//! and writes the text).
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
//! Without the reference, section 1 says so instead of giving figures.

use std::fmt::Write as _;

use vecsra_core::agent::{Agent, AgentConfig};
use vecsra_core::differential::{self, EngineSpec, ReplayOptions};
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::pipe::PipeReasoner;

use crate::error::{Context as _, Result, bail};
use crate::eval::{self, TASKS};

/// What [`figures`] measures.
#[derive(Clone, Debug)]
pub struct FigureOptions {
    /// The bundled engine (the `vecsra-scasp` server, or this binary's `engine` mode).
    pub bundled: EngineSpec,
    /// The reference s(CASP); `None` leaves section 1 out.
    pub reference: Option<EngineSpec>,
    /// Seeds per task of the side-by-side task table.
    pub runs: u32,
    /// Passes over the recorded decisions per row of the latency table.
    pub passes: usize,
    /// Seeds per task of the sweep section (0 leaves it out).
    pub sweep_seeds: u64,
    /// Procedural worlds per task of the sweep section (`None`: as many as `sweep_seeds`).
    pub procedural_seeds: Option<u64>,
    /// Parallel runs of the sweeps (`None`: one per core).
    pub sweep_jobs: Option<usize>,
    /// `release` or `debug`, for the header.
    pub profile: &'static str,
}

/// Where long work reports its progress (a bar on a terminal, nothing otherwise).
pub trait Progress {
    /// A new stage of `len` steps (0: unknown), named `what`.
    fn begin(&mut self, len: u64, what: &str);
    /// Steps done in the current stage.
    fn at(&mut self, pos: u64);
    /// What the current stage is doing now.
    fn note(&mut self, what: &str);
    /// The current stage is over.
    fn end(&mut self);
}

/// No progress shown.
impl Progress for () {
    fn begin(&mut self, _: u64, _: &str) {}
    fn at(&mut self, _: u64) {}
    fn note(&mut self, _: &str) {}
    fn end(&mut self) {}
}

/// Measures every section; the whole file's text, and `false` when the engines disagree on a
/// decision or took other actions.
///
/// # Errors
/// Bad options, engine or scenario failures.
pub fn figures(opts: &FigureOptions, progress: &mut dyn Progress) -> Result<(String, bool)> {
    if opts.runs == 0 || opts.passes == 0 {
        bail!("--runs and --passes must be at least 1");
    }
    let kb = KnowledgeBase::bundled().context("loading the knowledge base")?;
    let mut doc = String::new();
    let _ = writeln!(doc, "# Benchmarks");
    let _ = writeln!(doc);
    let _ = writeln!(
        doc,
        "Written by `vecsra-cli benchmarks` ({} build) on {}, {}. Every figure of this \
         file was measured in that one run on that one host; compare the ratios, which hold \
         across hosts, rather than the absolute times, which differ 2-3x between hosts.",
        opts.profile,
        eval::machine(),
        eval::utc_now()
    );
    let _ = writeln!(doc);
    let mut ok = true;

    let _ = writeln!(doc, "## 1. The reference s(CASP) in the loop");
    let _ = writeln!(doc);
    match &opts.reference {
        None => {
            let _ = writeln!(
                doc,
                "Not measured in this run (`--skip-reference`). With SWI-Prolog and s(CASP) \
                 1.1.4 (`--swipl`, `--scasp-lib`), this section replays every decision of the \
                 five missions on both engines and gives the side-by-side task table."
            );
        }
        Some(reference) => {
            ok &= reference_section(&mut doc, &kb, &opts.bundled, reference, opts.runs, progress)?;
        }
    }
    let _ = writeln!(doc);

    let _ = writeln!(doc, "## 2. Reasoning latency per decision");
    let _ = writeln!(doc);
    progress.begin(0, "latency table");
    let (rows, ratios) = eval::latency_table(&opts.bundled.command, &kb, opts.passes, &mut |s| {
        progress.note(&format!("latency table: {s}"));
    })?;
    progress.end();
    let _ = writeln!(
        doc,
        "Each task flown once and recorded, then its decisions replayed {} times over pipes \
         and in process, sliced and with the whole knowledge base, and with irrelevant objects \
         added (`vecsra-cli eval --bench-table`):",
        opts.passes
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
    let _ = writeln!(doc);
    let _ = writeln!(doc, "{}", vecsra_core::replay::ratios_text(&ratios));
    let _ = writeln!(doc);

    let _ = writeln!(doc, "## 3. Sweeps");
    let _ = writeln!(doc);
    if opts.sweep_seeds == 0 {
        let _ = writeln!(
            doc,
            "Not measured in this run (`--sweep-seeds 0`). With `--sweep-seeds N` this section \
             flies each task over seeds `1..N` with `vecsra-cli sweep` (docs/sweeps.md)."
        );
    } else {
        ok &= sweep_section(&mut doc, &kb, opts, progress)?;
    }
    Ok((doc, ok))
}

/// Section 3; `false` when a run failed.
fn sweep_section(
    doc: &mut String,
    kb: &KnowledgeBase,
    opts: &FigureOptions,
    progress: &mut dyn Progress,
) -> Result<bool> {
    use crate::sweep::{SeedRange, Shard, SweepOptions, WorldSource, sweep};
    let seeds = SeedRange {
        first: 1,
        last: opts.sweep_seeds,
    };
    let jobs = opts.sweep_jobs.map_or_else(
        || {
            std::thread::available_parallelism()
                .map(|n| n.to_string())
                .unwrap_or_else(|_| "?".into())
        },
        |j| j.to_string(),
    );
    let _ = writeln!(
        doc,
        "Each task flown over seeds `{seeds}` (`vecsra-cli sweep --scenario TASK --seeds {seeds} \
         --jobs {jobs}`, the bundled engine, `--reasoning-latency 0`; docs/sweeps.md defines the \
         distinct paths: arc-length resampled, apart by more than 5 m somewhere). Seed N draws \
         the mission's ranged fields (positions of things, buildings and zones, facings, counts, \
         speeds, timings, sensor and photo noise, and the weather: light, fog, wind and gusts; \
         scenarios/README.md) and seeds the world's random draws:"
    );
    let _ = writeln!(doc);
    let _ = writeln!(
        doc,
        "| task | runs | successes | violations | infeasible | action sequences | paths | trajectories | wall s |"
    );
    let _ = writeln!(doc, "|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let mut ok = true;
    let run = |source: WorldSource,
               seeds: SeedRange,
               label: &str,
               progress: &mut dyn Progress|
     -> Result<crate::sweep::Summary> {
        let sweep_opts = SweepOptions {
            source,
            seeds,
            shard: Shard::ALL,
            jobs: opts.sweep_jobs,
            engine: opts.bundled.command.clone(),
            engine_label: opts.bundled.label.clone(),
            kb: kb.clone(),
            slicing: true,
            timeout: AgentConfig::default().query_timeout,
            limits: vecsra_core::reasoner::reply::ReplyLimits::default(),
            reasoning_latency: vecsra_core::agent::ReasoningLatency::default(),
        };
        progress.begin(seeds.len(), &format!("sweep {label}"));
        let s = sweep(&sweep_opts, &mut std::io::sink(), false, &mut |n| {
            progress.at(n)
        })?;
        progress.end();
        Ok(s)
    };
    let mut failing = Vec::new();
    for task in TASKS {
        let s = run(WorldSource::scenario(task)?, seeds, task, progress)?;
        ok &= s.failing_seeds.is_empty();
        failing.extend(
            s.failing_seeds
                .iter()
                .map(|f| format!("{task} seed {}: {}", f.seed, f.end_detail)),
        );
        let _ = writeln!(
            doc,
            "| {task} | {} | {} | {} | {} | {} | {} | {} | {:.1} |",
            s.runs,
            s.successes,
            s.violations,
            s.infeasible,
            s.distinct_action_sequences,
            s.distinct_paths,
            s.distinct_trajectories,
            s.timing.wall_s
        );
    }
    let _ = writeln!(doc);
    let seeds = SeedRange {
        first: 1,
        last: opts.procedural_seeds.unwrap_or(opts.sweep_seeds),
    };
    let _ = writeln!(
        doc,
        "Procedural worlds (`vecsra-cli sweep --procedural TASK --seeds {seeds} --jobs {jobs}`: \
         seed N is the city `vecsra-cli gen --task TASK --seed N` writes; about one in five says \
         its goal cannot be reached, and is flown correctly when the run ends `infeasible`):"
    );
    let _ = writeln!(doc);
    let _ = writeln!(
        doc,
        "| task | runs | feasible | succeeded | infeasible worlds | ended infeasible | violations | action sequences | paths | trajectories | wall s |"
    );
    let _ = writeln!(
        doc,
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for task in TASKS {
        let t: vecsra_sim::procgen::Task = task
            .parse()
            .map_err(|e: String| crate::error::EvalError::Input(e))?;
        let s = run(
            WorldSource::procedural(t, vecsra_sim::procgen::DEFAULT_SIZE_M)?,
            seeds,
            &format!("procedural {task}"),
            progress,
        )?;
        ok &= s.failing_seeds.is_empty();
        failing.extend(
            s.failing_seeds
                .iter()
                .map(|f| format!("procedural {task} seed {}: {}", f.seed, f.end_detail)),
        );
        let _ = writeln!(
            doc,
            "| {task} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.1} |",
            s.runs,
            s.feasible_runs,
            s.feasible_successes,
            s.infeasible_worlds,
            s.infeasible_correct,
            s.violations,
            s.distinct_action_sequences,
            s.distinct_paths,
            s.distinct_trajectories,
            s.timing.wall_s
        );
    }
    let _ = writeln!(doc);
    if failing.is_empty() {
        let _ = writeln!(doc, "Every run was correct.");
    } else {
        let _ = writeln!(doc, "Runs that were not correct:");
        for f in failing {
            let _ = writeln!(doc, "- {f}");
        }
    }
    Ok(ok)
}

/// Section 1; `false` when the engines disagree somewhere or a mission failed.
fn reference_section(
    doc: &mut String,
    kb: &KnowledgeBase,
    bundled: &EngineSpec,
    reference: &EngineSpec,
    runs: u32,
    progress: &mut dyn Progress,
) -> Result<bool> {
    let dir = std::env::temp_dir().join(format!("vecsra-benchmarks-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut programs = Vec::new();
    progress.begin(TASKS.len() as u64, "flying the missions");
    for (i, task) in TASKS.iter().enumerate() {
        let task = *task;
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
        if !report.success {
            bail!("{task}: the mission failed on the bundled engine");
        }
        programs.extend(
            differential::read_dump_dir(&dir.join(task))
                .with_context(|| format!("reading the programs of `{task}`"))?
                .into_iter()
                .map(|mut p| {
                    p.name = format!("{task}/{}", p.name);
                    p
                }),
        );
        progress.at(i as u64 + 1);
    }
    progress.end();
    let engines = [bundled.clone(), reference.clone()];
    let mut replay = |models: usize, what: &str| {
        progress.begin(programs.len() as u64, what);
        let r = differential::replay(
            &programs,
            &engines,
            ReplayOptions {
                models,
                timeout: std::time::Duration::from_secs(120),
            },
            &mut |n| progress.at(n as u64),
        );
        progress.end();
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

    progress.begin(0, "task table");
    let mut rows = Vec::new();
    let mut agree = true;
    for task in TASKS {
        let mut cols = Vec::new();
        for e in &engines {
            progress.note(&format!("task table: {task} on {}", e.label));
            // A fixed (zero) latency: the engines must take the same actions to compare.
            cols.push(eval::run_task(
                &e.command,
                kb,
                task,
                runs,
                vecsra_core::agent::ReasoningLatency::default(),
                &mut |_| {},
            )?);
        }
        agree &= cols[1]
            .outcomes
            .iter()
            .zip(&cols[0].outcomes)
            .all(|(a, b)| a.actions == b.actions);
        rows.push(cols);
    }
    progress.end();
    let _ = writeln!(
        doc,
        "**Task table** (`vecsra-cli eval --engines bundled,swipl --runs {runs} \
         --reasoning-latency 0`; reasoning \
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
