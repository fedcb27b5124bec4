//! The `vecsra-cli` binary: the vecsra command line.
//!
//! Owns flags ([`cli`]), progress output, summaries and exit codes. Must not hold logic that a
//! library user would also need: that lives in `vecsra-core` and `vecsra-sim`.
//!
//! # `run --json`
//! One JSON object on stdout (the [`Summary`] wire type), for example:
//!
//! ```json
//! {"scenario":"delivery","seed":7,"goal":"deliver(package1, truck1)","success":true,
//!  "end":"complete","actions":["takeoff(100)","move_to(w_pickup)","..."],"decisions":9,
//!  "sim_time_s":84.2,"reasoning_ms":{"p50":0.41,"p99":1.9,"mean":0.52,"max":1.9},
//!  "violations":[],"reports":[],"engine_restarts":0,"widened":0,"slice_mismatches":[],
//!  "no_plan_justification":null,"engine":"bundled","slicing":true,
//!  "reasoning_latency":"0","trace":[...],"world":{"name":"delivery","seed":7,"digest":"...","params":{...},"entities":{...}}}
//! ```

mod benchmarks;
mod cli;
mod engine;
mod eval;
mod export;
mod sweep;

use std::io::Write as _;
use std::process::ExitCode;

use anyhow::Context as _;
use clap::Parser;
use serde::Serialize;
use vecsra_core::agent::{Agent, AgentConfig, OnDecision};
use vecsra_core::env::Violation;
use vecsra_core::error::CoreError;
use vecsra_core::reasoner::Reasoner;

// The solver, the answer encoder and the fact reader allocate many small objects per
// decision; with glibc's allocator a quarter of a decision went to its bookkeeping.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;
use vecsra_core::reasoner::pipe::PipeReasoner;
use vecsra_core::reasoner::tcp::TcpReasoner;
use vecsra_core::reasoner::tree_lines;
use vecsra_core::record::{DecisionRecord, EndReason, MissionReport, Percentiles};

use crate::cli::{Cli, Command, ExplainArgs, MissionOptions, RunArgs};

/// The mission succeeded, or the command did its job.
const EXIT_OK: u8 = 0;
/// The mission failed.
const EXIT_FAILED: u8 = 1;
/// Bad input (flags, files), or an error before the mission started.
const EXIT_BAD_INPUT: u8 = 2;

fn main() -> ExitCode {
    vecsra_scasp::server::no_transparent_huge_pages();
    let cli = Cli::parse();
    match dispatch(cli) {
        Ok(code) => ExitCode::from(code),
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

fn dispatch(cli: Cli) -> anyhow::Result<u8> {
    match cli.command {
        Command::Run(args) => run(args),
        Command::Explain(args) => explain(args),
        Command::Eval(args) => eval::eval_command(args),
        Command::Replay(args) => replay(args),
        Command::Sweep(args) => sweep::sweep_command(args),
        Command::Benchmarks(args) => benchmarks::benchmarks_command(args),
        Command::Scenarios => {
            let list = vecsra_sim::bundled_scenarios().context("listing the bundled scenarios")?;
            let width = list.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
            let mut out = std::io::stdout().lock();
            for (name, goal) in list {
                if writeln!(out, "{name:width$}  {goal}").is_err() {
                    break; // broken pipe: stop quietly
                }
            }
            Ok(EXIT_OK)
        }
        Command::ExportKb(args) => {
            let written = export::export(&args.dir, &export::kb_files(), args.force)?;
            eprintln!(
                "wrote the bundled knowledge base ({} files) to {}; use it with --kb {}",
                written.len(),
                args.dir.display(),
                args.dir.display()
            );
            Ok(EXIT_OK)
        }
        Command::ExportScenarios(args) => {
            let written = export::export(&args.dir, &export::scenario_files(), args.force)?;
            eprintln!(
                "wrote the bundled scenarios ({} files) to {}; run one with --scenario {}",
                written.len(),
                args.dir.display(),
                args.dir.join("delivery.toml").display()
            );
            Ok(EXIT_OK)
        }
        Command::Gen(args) => generate(args),
        Command::Report(args) => {
            if args.input.extension().is_some_and(|e| e == "jsonl") {
                vecsra_eval::report::write_sweep_report(&args.input, &args.out)?;
            } else {
                vecsra_eval::report::write_report(&args.input, &args.out)?;
            }
            eprintln!("wrote {}", args.out.display());
            Ok(EXIT_OK)
        }
        Command::Engine(args) => {
            if !args.server {
                anyhow::bail!("`engine` needs `--server` (the only mode it has)");
            }
            engine::serve()?;
            Ok(EXIT_OK)
        }
    }
}

/// `gen --task T --seed N`: writes the two files of a procedural mission.
fn generate(args: cli::GenArgs) -> anyhow::Result<u8> {
    use vecsra_sim::procgen::{GenOptions, generate};
    let g = generate(&GenOptions {
        task: args.task,
        seed: args.seed,
        size_m: args.size,
    })?;
    let files = [
        (
            std::path::PathBuf::from(format!("{}.toml", g.name)),
            g.mission.as_str(),
        ),
        (
            std::path::PathBuf::from(format!("{}.toml", g.layout_name)),
            g.layout.as_str(),
        ),
    ];
    let written = export::export(&args.out, &files, args.force)?;
    eprintln!(
        "wrote {} and {} (feasible: {}: {}); fly it with --scenario {}",
        written[0].display(),
        written[1].display(),
        g.feasible,
        g.reason,
        written[0].display()
    );
    Ok(EXIT_OK)
}

/// `replay DIR --engines LIST`: exit 0 when every decision agrees, 1 otherwise.
fn replay(args: cli::ReplayArgs) -> anyhow::Result<u8> {
    use vecsra_core::differential::{ReplayOptions, read_dump_dir, replay};
    if args.timeout_ms == 0 {
        anyhow::bail!("--timeout-ms must be at least 1");
    }
    let programs = read_dump_dir(&args.dir)?;
    let engines = cli::parse_engines(&args.engines, &args.swipl)?;
    if engines.len() < 2 {
        anyhow::bail!("--engines {}: name at least two engines", args.engines);
    }
    let opts = ReplayOptions {
        models: args.models,
        timeout: std::time::Duration::from_millis(args.timeout_ms),
    };
    let bar = vecsra_eval::progress::bar(programs.len() as u64, "replaying");
    let report = replay(&programs, &engines, opts, &mut |n| {
        bar.set_position(n as u64)
    })?;
    bar.finish_and_clear();
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        let mut out = std::io::stdout().lock();
        for d in &report.per_decision {
            if args.quiet && d.agrees() {
                continue;
            }
            let verdict = if d.agrees() { "agree" } else { "DISAGREE" };
            let _ = writeln!(out, "{}  {verdict}", d.decision);
            for e in &d.engines {
                let _ = writeln!(
                    out,
                    "    {:<10} {:>10.2} ms  {}  [{}{}]",
                    e.engine,
                    e.wall_ms,
                    e.first,
                    e.status,
                    if report.models > 0 {
                        format!(", {} answers", e.answers)
                    } else {
                        String::new()
                    }
                );
            }
        }
        let _ = writeln!(
            out,
            "{} decisions, {} disagreements{}",
            report.decisions,
            report.disagreements,
            if report.models > 0 {
                format!(" (first {} answers and models compared)", report.models)
            } else {
                " (first answers compared)".to_string()
            }
        );
        for t in &report.totals {
            let _ = writeln!(
                out,
                "  {:<10} total {:>10.1} ms  p50 {:>9.2} ms/decision  {:>8.1}x the {}",
                t.engine, t.wall_ms, t.wall_ms_p50, t.ratio_to_first, report.engines[0]
            );
        }
    }
    Ok(if report.disagreements == 0 {
        EXIT_OK
    } else {
        EXIT_FAILED
    })
}

/// The `--json` summary (wire type, converted by hand from [`MissionReport`]).
#[derive(Serialize)]
struct Summary<'a> {
    scenario: &'a str,
    seed: u64,
    goal: &'a str,
    success: bool,
    end: &'static str,
    end_detail: String,
    actions: &'a [String],
    decisions: u32,
    sim_time_s: f64,
    reasoning_ms: Percentiles,
    violations: &'a [Violation],
    reports: Vec<ReportOut<'a>>,
    engine_restarts: u32,
    widened: u32,
    slice_mismatches: Vec<MismatchOut>,
    no_plan_justification: Option<&'a [String]>,
    engine: &'a str,
    slicing: bool,
    /// `--reasoning-latency`: `measured` or the fixed milliseconds.
    reasoning_latency: String,
    trace: &'a [TraceOut],
    /// The world flown: every value concrete (`vecsra_sim::World`), with its digest.
    world: vecsra_sim::World<'a>,
}

/// One decision in the `--json` summary.
#[derive(Serialize)]
struct TraceOut {
    step: u32,
    sim_time_s: f64,
    action: String,
    /// `done`, `failed:<reason>`, `mission_complete`, `no_legal_plan` or `engine_failure`.
    result: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    photo: Option<PhotoOut>,
    reason: String,
    reasoning_ms: f64,
    /// Simulated seconds that passed while deciding (`--reasoning-latency`).
    latency_s: f64,
    attempts: usize,
    /// Engine steps to the first answer of the deciding attempt, when reported.
    #[serde(skip_serializing_if = "Option::is_none")]
    steps: Option<u64>,
    /// Facts the deciding attempt saw.
    facts: usize,
}

#[derive(Serialize)]
struct PhotoOut {
    object: String,
    class: String,
    confidence: u8,
}

fn trace_of(r: &DecisionRecord) -> TraceOut {
    use vecsra_core::env::CommandResult;
    use vecsra_core::record::DecisionOutcome;
    let (result, photo) = match &r.outcome {
        DecisionOutcome::Acted { outcome, .. } => (
            match &outcome.result {
                CommandResult::Done => "done".to_string(),
                CommandResult::Failed(f) => format!("failed:{}", f.tag()),
            },
            outcome.photo.as_ref().map(|p| PhotoOut {
                object: p.object.clone(),
                class: p.class.clone(),
                confidence: p.confidence,
            }),
        ),
        DecisionOutcome::Done => ("mission_complete".into(), None),
        DecisionOutcome::Infeasible { .. } => ("infeasible".into(), None),
        DecisionOutcome::NoLegalPlan { .. } => ("no_legal_plan".into(), None),
        DecisionOutcome::EngineFailure { .. } => ("engine_failure".into(), None),
        DecisionOutcome::Aborted { .. } => ("aborted".into(), None),
    };
    TraceOut {
        step: r.step,
        sim_time_s: r.sim_time_s,
        action: r.action_text(),
        result,
        photo,
        reason: r.reason.clone(),
        reasoning_ms: r.timings.reason_ms,
        latency_s: r.latency_s,
        attempts: r.slice.attempts.len(),
        steps: r.answer.as_ref().and_then(|a| a.steps),
        facts: r.slice.attempts.last().map_or(0, |a| a.facts),
    }
}

#[derive(Serialize)]
struct ReportOut<'a> {
    time_s: f64,
    finding: &'a str,
}

#[derive(Serialize)]
struct MismatchOut {
    step: u32,
    sliced: String,
    full: String,
}

/// Flies one mission; `on_decision` sees every record.
fn fly(
    opts: &MissionOptions,
    config: AgentConfig,
    on_decision: &mut dyn FnMut(&DecisionRecord),
    mcap: Option<vecsra_eval::mcap::McapRecorder<std::io::BufWriter<std::fs::File>>>,
) -> anyhow::Result<(MissionReport, Vec<String>)> {
    let mut sim = vecsra_sim::Sim::new(&opts.scenario, opts.seed)
        .with_context(|| format!("building the world of `{}`", opts.scenario.name))?;
    let mut pipe;
    let mut tcp;
    let reasoner: &mut dyn Reasoner = match &opts.tcp {
        Some(ep) => {
            tcp = TcpReasoner::new(ep.clone()).with_limits(opts.limits);
            &mut tcp
        }
        None => {
            pipe = PipeReasoner::new(opts.engine.clone())?.with_limits(opts.limits);
            &mut pipe
        }
    };
    let mut agent = match Agent::new(reasoner, &opts.kb, config) {
        Ok(a) => a,
        // The engine failed before the first decision: the drone never left its start,
        // and the run still ends with its summary.
        Err(e) if e.is_engine_failure() => {
            eprintln!("error: loading the knowledge base into the engine: {e}");
            return Ok((
                vecsra_core::agent::engine_failed_before_flight(&sim, &e),
                Vec::new(),
            ));
        }
        Err(e) => {
            return Err(anyhow::Error::new(e).context("loading the knowledge base into the engine"));
        }
    };
    let warnings = agent.load_warnings.clone();
    let report = match mcap {
        None => agent.run(&mut sim, &mut OnDecision(on_decision))?,
        Some(recorder) => {
            vecsra_eval::mcap::record_mission(recorder, &mut sim, |env, recorder| {
                Ok::<_, anyhow::Error>(
                    agent.run(env, &mut (recorder, OnDecision(&mut *on_decision)))?,
                )
            })
            .context("--mcap")?
            .0
        }
    };
    Ok((report, warnings))
}

fn run(args: RunArgs) -> anyhow::Result<u8> {
    let opts = args.mission.validate()?;
    if args.print_world {
        print!("{}", opts.scenario.world_toml()?);
        return Ok(EXIT_OK);
    }
    if let Some(dir) = &args.dump_programs {
        check_dump_dir(dir)?;
    }
    let config = AgentConfig {
        slicing: opts.slicing,
        query_timeout: opts.timeout,
        dump_dir: args.dump_programs.clone(),
        differential: args.check_slices,
        reasoning_latency: opts.reasoning_latency,
        ..AgentConfig::default()
    };
    let quiet = args.quiet || args.progress;
    let bar = args.progress.then(|| {
        vecsra_eval::progress::bar(
            u64::from(opts.scenario.limits.max_decisions),
            &opts.scenario.name,
        )
    });
    let mut trace = Vec::new();
    let mut on_decision = |r: &DecisionRecord| {
        trace.push(trace_of(r));
        if let Some(b) = &bar {
            b.set_position(u64::from(r.step));
            b.set_message(format!("{} {}", opts.scenario.name, r.action_text()));
        }
        if !quiet {
            eprintln!(
                "[{:7.1} s] #{:<3} {:<32} {}",
                r.sim_time_s,
                r.step,
                r.action_text(),
                r.reason
            );
        }
    };
    let mcap = match &args.mcap {
        Some(path) => Some(
            vecsra_eval::mcap::McapRecorder::create(
                path,
                &vecsra_eval::mcap::RunInfo {
                    scenario: opts.scenario.name.clone(),
                    seed: opts.seed,
                    goal: opts.scenario.goal.clone(),
                    world: Some(std::collections::BTreeMap::from([
                        (
                            "digest".to_string(),
                            format!("{:016x}", opts.scenario.world_digest()),
                        ),
                        ("toml".to_string(), opts.scenario.world_toml()?),
                    ])),
                },
            )
            .with_context(|| format!("--mcap {}", path.display()))?,
        ),
        None => None,
    };
    let (report, _warnings) = match fly(&opts, config, &mut on_decision, mcap) {
        Ok(r) => r,
        // The engine refused the knowledge base: bad input, like a syntax error in it.
        Err(e)
            if matches!(
                e.downcast_ref::<CoreError>(),
                Some(CoreError::KbRejected { .. })
            ) =>
        {
            return Err(e);
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            return Ok(EXIT_FAILED);
        }
    };
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    print_summary(&report);
    if let Some(path) = &args.mcap {
        // Read the file back: --mcap promises a whole, valid replay.
        let replay = vecsra_eval::mcap::read_mcap_file(path)?;
        if !quiet {
            eprintln!(
                "  wrote {}: {} messages, {} decisions of `{}`, {:.1} s of simulated time",
                path.display(),
                replay.messages,
                replay.count(vecsra_eval::mcap::TOPIC_DECISION),
                replay.metadata.get("scenario").map_or("?", String::as_str),
                replay
                    .time_range_ns
                    .1
                    .saturating_sub(replay.time_range_ns.0) as f64
                    / 1e9
            );
        }
    }
    if args.json {
        let summary = Summary {
            scenario: &report.scenario,
            seed: report.seed,
            goal: &report.goal,
            success: report.success,
            end: report.end.tag(),
            end_detail: report.end.describe(),
            actions: &report.actions,
            decisions: report.decisions,
            sim_time_s: report.sim_time_s,
            reasoning_ms: report.reasoning_ms,
            violations: &report.violations,
            reports: report
                .reports
                .iter()
                .map(|r| ReportOut {
                    time_s: r.time_s,
                    finding: &r.finding,
                })
                .collect(),
            engine_restarts: report.engine_restarts,
            widened: report.widened,
            slice_mismatches: report
                .slice_mismatches
                .iter()
                .map(|m| MismatchOut {
                    step: m.step,
                    sliced: m.sliced.clone(),
                    full: m.full.clone(),
                })
                .collect(),
            no_plan_justification: match &report.end {
                EndReason::NoLegalPlan { justification } => Some(justification),
                _ => None,
            },
            engine: &opts.engine_label,
            slicing: opts.slicing,
            reasoning_latency: opts.reasoning_latency.label(),
            trace: &trace,
            world: opts.scenario.world(),
        };
        let line = serde_json::to_string(&summary)?;
        let _ = writeln!(std::io::stdout().lock(), "{line}");
    }
    Ok(if report.success { EXIT_OK } else { EXIT_FAILED })
}

/// `--dump-programs DIR`: created if missing, and refused before the mission starts unless a
/// file can be written in it (a write that fails later ends the mission with a safe hold).
fn check_dump_dir(dir: &std::path::Path) -> anyhow::Result<()> {
    let shown = dir.display();
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!("--dump-programs {shown}: exists and is not a directory");
    }
    std::fs::create_dir_all(dir)
        .with_context(|| format!("--dump-programs {shown}: cannot create the directory"))?;
    let probe = dir.join(format!(".vecsra-write-probe-{}", std::process::id()));
    std::fs::write(&probe, b"")
        .with_context(|| format!("--dump-programs {shown}: cannot write into the directory"))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

fn print_summary(report: &MissionReport) {
    eprintln!(
        "{}: {} — sim time {:.1} s, {} decisions, reasoning p50 {:.2} ms, p99 {:.2} ms{}",
        report.scenario,
        if report.success { "success" } else { "FAILED" },
        report.sim_time_s,
        report.decisions,
        report.reasoning_ms.p50,
        report.reasoning_ms.p99,
        if report.engine_restarts > 0 {
            format!(", {} engine restart(s)", report.engine_restarts)
        } else {
            String::new()
        }
    );
    eprintln!("  ended: {}", report.end.describe());
    if let EndReason::NoLegalPlan { justification } = &report.end {
        eprintln!("  why no action is legal:");
        for l in justification {
            eprintln!("    {l}");
        }
    }
    for v in &report.violations {
        eprintln!(
            "  violation: {}",
            serde_json::to_string(v).unwrap_or_else(|_| format!("{v:?}"))
        );
    }
    for m in &report.slice_mismatches {
        eprintln!(
            "  slice mismatch at decision {}: sliced chose {}, full chose {}",
            m.step, m.sliced, m.full
        );
    }
}

fn explain(args: ExplainArgs) -> anyhow::Result<u8> {
    if args.step == 0 {
        anyhow::bail!("--step must be at least 1 (decisions are numbered from 1)");
    }
    let opts = args.mission.validate()?;
    let human = !args.tree;
    // --why-not analyses the decision's own program: the loop writes it out.
    let dump = args.why_not.as_ref().map(|_| {
        std::env::temp_dir().join(format!(
            "vecsra-why-not-{}-{}",
            std::process::id(),
            args.step
        ))
    });
    let config = AgentConfig {
        slicing: opts.slicing,
        query_timeout: opts.timeout,
        human,
        stop_after: Some(args.step),
        reasoning_latency: opts.reasoning_latency,
        dump_dir: dump.clone(),
        ..AgentConfig::default()
    };
    let mut wanted: Option<DecisionRecord> = None;
    let step = args.step;
    let (report, _) = fly(
        &opts,
        config,
        &mut |r| {
            if r.step == step {
                wanted = Some(r.clone());
            }
        },
        None,
    )?;
    let Some(r) = wanted else {
        anyhow::bail!(
            "--step {step}: the mission made only {} decision(s) ({})",
            report.decisions,
            report.end.describe()
        );
    };
    if let (Some(action), Some(dir)) = (&args.why_not, &dump) {
        let file = dir.join(format!("decision_{:04}.pl", r.step));
        let text = std::fs::read_to_string(&file);
        let _ = std::fs::remove_dir_all(dir);
        let text =
            text.with_context(|| format!("reading the decision's program {}", file.display()))?;
        // The program without its query line.
        let program: String = text
            .lines()
            .filter(|l| !l.starts_with("?-"))
            .map(|l| format!("{l}\n"))
            .collect();
        let chosen = r.answer.as_ref().map(|a| a.action.clone());
        let w = vecsra_core::whynot::why_not(
            &program,
            &r.query,
            action,
            chosen.as_deref(),
            opts.timeout,
        )
        .map_err(|e| anyhow::anyhow!("--why-not {action}: {e}"))?;
        let mut out = std::io::stdout().lock();
        if args.json {
            let doc = serde_json::json!({
                "scenario": report.scenario,
                "seed": report.seed,
                "step": r.step,
                "sim_time_s": r.sim_time_s,
                "why_not": w,
            });
            let _ = writeln!(out, "{doc}");
        } else {
            let _ = writeln!(
                out,
                "Decision {} of {} (seed {}) at sim time {:.1} s chose {}.\n",
                r.step,
                report.scenario,
                report.seed,
                r.sim_time_s,
                r.action_text()
            );
            let _ = write!(out, "{}", w.render());
        }
        return Ok(EXIT_OK);
    }
    let mut out = std::io::stdout().lock();
    let _ = writeln!(
        out,
        "Decision {} of {} (seed {}) at sim time {:.1} s: {}\nQuery: ?- {}.\n",
        r.step,
        report.scenario,
        report.seed,
        r.sim_time_s,
        r.action_text(),
        r.query
    );
    match (&r.human, &r.justification) {
        (Some(h), _) if human => {
            let _ = writeln!(out, "{h}");
        }
        (_, Some(t)) => {
            for l in tree_lines(t) {
                let _ = writeln!(out, "{l}");
            }
        }
        _ => {
            let _ = writeln!(out, "(no justification: {})", r.reason);
        }
    }
    Ok(EXIT_OK)
}
