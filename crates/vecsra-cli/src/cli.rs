//! The command-line definition (one clap table, docs/style.md habit 16) and its validation into
//! [`Options`] before any work starts.
//!
//! Exit codes: 0 the mission succeeded (or the command did its job), 1 the mission failed
//! (not complete, a safety violation, no legal plan, the engine gave up), 2 bad input (flags,
//! scenario or knowledge-base files) or another error before the mission started.

use std::path::PathBuf;

use anyhow::{Context, bail};
use clap::{Args, Parser, Subcommand};
use vecsra_core::agent::ReasoningLatency;
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::pipe::{EngineCommand, SwiplConfig};
use vecsra_core::reasoner::reply;
use vecsra_core::reasoner::tcp::TcpEndpoint;

/// Explainable UAV autonomy with s(CASP): run missions in a simulated city.
#[derive(Debug, Parser)]
#[command(name = "vecsra-cli", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Fly a mission: every action is chosen by s(CASP) reasoning and explained
    Run(RunArgs),
    /// Print the full justification of one decision of a mission
    Explain(ExplainArgs),
    /// Evaluate: the five tasks over N seeds and the three labelled ablations
    Eval(EvalArgs),
    /// Fly one mission over many seeds in parallel: one JSON line per run and a summary
    /// (`sweep merge FILES...` joins the outputs of `--shard K/N` runs)
    Sweep(SweepArgs),
    /// Answer every decision of a `--dump-programs` folder on two or more engines and
    /// compare them (exit 1 on any disagreement)
    Replay(ReplayArgs),
    /// Write the figures file (docs/benchmarks.md): every section measured in one run
    Benchmarks(crate::benchmarks::BenchmarksArgs),
    /// List the bundled scenarios with their goals
    Scenarios,
    /// Write the bundled knowledge base (embedded in this binary) into DIR for editing; use
    /// the copy with `--kb DIR`
    ExportKb(ExportArgs),
    /// Write the bundled scenarios (the missions, the city layout and `ablations/`) into DIR
    /// for editing; use them with `--scenario DIR/NAME.toml`, `eval --ablations DIR/ablations`
    ExportScenarios(ExportArgs),
    /// Serve the bundled s(CASP) engine (JSON lines on stdin/stdout)
    Engine(EngineArgs),
    /// Generate a procedural mission (a city layout and a mission file) for one task; the
    /// mission says whether its goal can be reached (`feasible`, `feasible_reason`)
    Gen(GenArgs),
    /// Write a self-contained HTML report of a recorded mission (`run --mcap FILE`): a map of
    /// the flight, the verdicts, plots and every decision with its justification
    Report(ReportArgs),
}

/// `report` flags.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The recording (`vecsra-cli run --scenario S --mcap FILE`), or a sweep's JSON lines
    /// (`vecsra-cli sweep ... --out FILE.jsonl`: success rates and the failing seeds)
    #[arg(value_name = "FILE.mcap|FILE.jsonl")]
    pub input: PathBuf,
    /// The HTML file to write
    #[arg(long, short = 'o', value_name = "FILE.html")]
    pub out: PathBuf,
}

/// `gen` flags.
#[derive(Debug, Args)]
pub struct GenArgs {
    /// The task: debris, delivery, inspection, spraying or trespassers
    #[arg(long, value_parser = parse_task)]
    pub task: vecsra_sim::procgen::Task,
    /// The seed every choice of the city is drawn from
    #[arg(long)]
    pub seed: u64,
    /// Side of the city, m (120 to 1200; rounded down to an odd number of 40 m blocks)
    #[arg(long, default_value_t = vecsra_sim::procgen::DEFAULT_SIZE_M)]
    pub size: f64,
    /// The directory to write `gen_TASK_SEED.toml` and `gen_TASK_SEED_city.toml` into
    #[arg(long, short = 'o', default_value = ".")]
    pub out: PathBuf,
    /// Overwrite the two files if they exist
    #[arg(long)]
    pub force: bool,
}

fn parse_task(s: &str) -> Result<vecsra_sim::procgen::Task, String> {
    s.parse()
}

/// Flags shared by `run` and `explain`.
#[derive(Debug, Args)]
pub struct MissionArgs {
    /// A bundled scenario name (e.g. `delivery`) or a path to a scenario TOML file
    #[arg(long)]
    pub scenario: String,
    /// World seed: draws every ranged field of the scenario from N (positions, counts,
    /// timings, speeds, noise; scenarios/README.md) and seeds the photo noise with N.
    /// Absent: the stated world and the scenario's own seed
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Send the whole knowledge base and every fact each decision
    #[arg(long)]
    pub no_slice: bool,
    /// `bundled` (this binary's engine, re-executed as `vecsra-cli engine --server`), the
    /// path of a `vecsra-scasp` binary (started as `PATH --server`), `swipl` (the reference
    /// s(CASP) in SWI-Prolog through the embedded driver, see `--swipl` and `--scasp-lib`), or
    /// `tcp://HOST:PORT` (a `vecsra-scasp --listen` server)
    #[arg(
        long,
        default_value = "bundled",
        value_name = "bundled|swipl|PATH|tcp://HOST:PORT"
    )]
    pub engine: String,
    #[command(flatten)]
    pub swipl: SwiplArgs,
    /// The token for `--engine tcp://...` (default: the `VECSRA_TOKEN` environment variable)
    #[arg(long, value_name = "FILE")]
    pub token_file: Option<PathBuf>,
    /// Knowledge-base directory (default: the bundled knowledge base, embedded in this binary;
    /// `export-kb DIR` writes it out for editing)
    #[arg(long, value_name = "DIR")]
    pub kb: Option<PathBuf>,
    /// Engine time limit per query, milliseconds
    #[arg(long, default_value_t = 5000, value_name = "MS")]
    pub timeout_ms: u64,
    /// Simulated time that passes while each decision is made, the drone hovering on its
    /// last observation: `measured` (the decision's wall time: a slow engine costs mission
    /// time) or fixed milliseconds (default 0; fixed values are deterministic)
    #[arg(long, default_value = "0", value_name = "measured|MS")]
    pub reasoning_latency: String,
    #[command(flatten)]
    pub reply: ReplyArgs,
}

/// Highest fixed `--reasoning-latency`, milliseconds (one minute per decision).
const MAX_REASONING_LATENCY_MS: u64 = 60_000;

/// Parses `--reasoning-latency measured|MS`.
///
/// # Errors
/// Anything but `measured` or a whole number of milliseconds up to a minute.
pub fn parse_reasoning_latency(value: &str) -> anyhow::Result<ReasoningLatency> {
    if value == "measured" {
        return Ok(ReasoningLatency::Measured);
    }
    match value.parse::<u64>() {
        Ok(ms) if ms <= MAX_REASONING_LATENCY_MS => Ok(ReasoningLatency::Fixed(
            std::time::Duration::from_millis(ms),
        )),
        _ => bail!(
            "--reasoning-latency {value}: give `measured` or a whole number of milliseconds \
             from 0 to {MAX_REASONING_LATENCY_MS}"
        ),
    }
}

/// The bounds on every engine reply (docs/reliability.md §2); anything past them is an
/// engine fault: safe hold, restart, then a clean end.
#[derive(Debug, Args, Clone)]
pub struct ReplyArgs {
    /// Longest engine reply accepted, bytes
    #[arg(long, default_value_t = reply::DEFAULT_MAX_REPLY_BYTES, value_name = "BYTES")]
    pub max_reply_bytes: usize,
    /// Deepest nesting of arrays and objects accepted in an engine reply
    #[arg(long, default_value_t = reply::DEFAULT_MAX_REPLY_DEPTH, value_name = "LEVELS")]
    pub max_reply_depth: usize,
    /// Added to --timeout-ms (and to --load-timeout-ms) to get the deadline of each engine
    /// reply, milliseconds
    #[arg(long, default_value_t = reply::DEFAULT_GRACE.as_millis() as u64, value_name = "MS")]
    pub reply_grace_ms: u64,
    /// Time limit of loading the knowledge base into the engine, milliseconds
    #[arg(long, default_value_t = reply::DEFAULT_LOAD_TIMEOUT.as_millis() as u64, value_name = "MS")]
    pub load_timeout_ms: u64,
}

impl ReplyArgs {
    /// The limits, the `facts` deadline following the query's `timeout`.
    ///
    /// # Errors
    /// A bound too small for any reply, or too large to be enforced.
    pub fn limits(&self, timeout: std::time::Duration) -> anyhow::Result<reply::ReplyLimits> {
        if !(1024..=MAX_REPLY_BYTES).contains(&self.max_reply_bytes) {
            bail!("--max-reply-bytes must be between 1024 and {MAX_REPLY_BYTES}");
        }
        if !(8..=MAX_REPLY_DEPTH).contains(&self.max_reply_depth) {
            bail!("--max-reply-depth must be between 8 and {MAX_REPLY_DEPTH}");
        }
        if self.load_timeout_ms == 0 {
            bail!("--load-timeout-ms must be at least 1");
        }
        Ok(reply::ReplyLimits {
            max_reply_bytes: self.max_reply_bytes,
            max_depth: self.max_reply_depth,
            grace: std::time::Duration::from_millis(self.reply_grace_ms),
            load_timeout: std::time::Duration::from_millis(self.load_timeout_ms),
            facts_timeout: timeout,
        })
    }
}

/// Highest `--max-reply-bytes` (4 GiB).
const MAX_REPLY_BYTES: usize = 1 << 32;

/// Highest `--max-reply-depth`: deeper replies would need a parser stack of gigabytes.
const MAX_REPLY_DEPTH: usize = 100_000;

/// Where the reference s(CASP) comes from (`--engine swipl`, `--engines ...,swipl`).
#[derive(Debug, Args, Clone, Default)]
pub struct SwiplArgs {
    /// The swipl binary, or a script that starts it, for the swipl engine (default:
    /// `VECSRA_SWIPL`, else `swipl` on `PATH`)
    #[arg(long, value_name = "PATH")]
    pub swipl: Option<PathBuf>,
    /// The s(CASP) `prolog/` directory for the swipl engine (default: `VECSRA_SCASP_LIB`,
    /// else the installed `scasp` pack)
    #[arg(long, value_name = "DIR")]
    pub scasp_lib: Option<PathBuf>,
}

impl SwiplArgs {
    /// The flags over the environment.
    pub fn config(&self) -> SwiplConfig {
        SwiplConfig::from_env_or(self.swipl.clone(), self.scasp_lib.clone())
    }

    /// Probes the engine (see `EngineCommand::swipl`).
    ///
    /// # Errors
    /// swipl or the library is missing, or the probe failed.
    pub fn command(&self) -> anyhow::Result<EngineCommand> {
        Ok(EngineCommand::swipl(&self.config())?)
    }
}

/// `run` flags.
#[derive(Debug, Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub mission: MissionArgs,
    /// Print the summary as one JSON object on stdout
    #[arg(long)]
    pub json: bool,
    /// No per-decision lines on stderr
    #[arg(long)]
    pub quiet: bool,
    /// A progress bar over the mission's decision limit, with an ETA (on a terminal only;
    /// the per-decision lines are then left out)
    #[arg(long)]
    pub progress: bool,
    /// Write each decision's exact program and query as a standalone `.pl` file in DIR,
    /// replayable with the reference s(CASP)
    #[arg(long, value_name = "DIR")]
    pub dump_programs: Option<PathBuf>,
    /// Also ask every sliced decision on the full program and fail on any difference
    #[arg(long)]
    pub check_slices: bool,
    /// Print the world to be flown (every ranged field drawn, as TOML, with its digest) on
    /// stdout and exit without flying
    #[arg(long)]
    pub print_world: bool,
    /// Write the mission as an MCAP file (Foxglove 3D replay, simulated time; see `vecsra_eval::mcap`)
    #[arg(long, value_name = "FILE")]
    pub mcap: Option<PathBuf>,
}

/// `explain` flags.
#[derive(Debug, Args)]
pub struct ExplainArgs {
    #[command(flatten)]
    pub mission: MissionArgs,
    /// The decision to explain (1 is the first)
    #[arg(long, value_name = "K")]
    pub step: u32,
    /// Print the justification as sentences (the default)
    #[arg(long, conflicts_with = "tree")]
    pub human: bool,
    /// Print the plain justification tree instead of sentences
    #[arg(long)]
    pub tree: bool,
    /// Say why ACTION (a term, e.g. 'spray(bed2)') was not chosen at this decision: which
    /// rule of suggest/3 and legal_action/2 fails, every condition that defeats it, and why
    #[arg(long, value_name = "ACTION")]
    pub why_not: Option<String>,
    /// With --why-not: print the answer as one JSON object on stdout
    #[arg(long, requires = "why_not")]
    pub json: bool,
}

/// `eval` flags.
#[derive(Debug, Args)]
pub struct EvalArgs {
    /// Seeds per task (the scenario's own seed, then the following ones)
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub runs: u32,
    /// Print the results as one JSON object on stdout
    #[arg(long)]
    pub json: bool,
    /// Directory of the labelled ablation files (default: the bundled ones, embedded in this
    /// binary; `export-scenarios DIR` writes them to `DIR/ablations`)
    #[arg(long, value_name = "DIR")]
    pub ablations: Option<PathBuf>,
    /// Run only the ablations, not the task table
    #[arg(long)]
    pub ablations_only: bool,
    /// Print the reasoning-latency table instead (the README's; as `cargo bench -p
    /// vecsra-core --bench decision` prints it): each task's recorded decisions replayed over
    /// pipes and in process, sliced and full, and the 10/100/1,000/10,000 irrelevant-object
    /// sweep; with the machine and the date
    #[arg(long, conflicts_with = "ablations_only")]
    pub bench_table: bool,
    /// Passes over the recorded decisions per row of `--bench-table`
    #[arg(long, default_value_t = 5, value_name = "N", requires = "bench_table")]
    pub passes: usize,
    /// The engines to evaluate, comma-separated: `bundled` (this binary's engine), `swipl`
    /// (the reference s(CASP), see `--swipl` and `--scasp-lib`) or the path of a
    /// `vecsra-scasp` binary. Each task runs on every engine; the table gives each engine's
    /// reasoning time side by side with its ratio to the first (`--engine` is an alias)
    #[arg(long, alias = "engine", default_value = "bundled", value_name = "LIST")]
    pub engines: String,
    #[command(flatten)]
    pub swipl: SwiplArgs,
    /// Knowledge-base directory (default: the bundled knowledge base, embedded in this binary;
    /// `export-kb DIR` writes it out for editing)
    #[arg(long, value_name = "DIR")]
    pub kb: Option<PathBuf>,
    /// Simulated time that passes while each decision of the task table is made:
    /// `measured` (the default: each engine's own wall time costs mission time) or fixed
    /// milliseconds
    #[arg(long, default_value = "measured", value_name = "measured|MS")]
    pub reasoning_latency: String,
}

/// `sweep` flags, or `sweep merge FILES...`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct SweepArgs {
    /// `merge`: join the outputs of the shards of one sweep
    #[command(subcommand)]
    pub action: Option<SweepAction>,
    #[command(flatten)]
    pub run: SweepRunArgs,
}

/// `sweep` subcommands.
#[derive(Debug, Subcommand)]
pub enum SweepAction {
    /// Join the JSON-lines outputs of shards 0/N .. N-1/N of one sweep into the lines and
    /// summary of the unsharded sweep (exit 1 when a run failed, 2 for bad or missing files)
    Merge(SweepMergeArgs),
}

/// `sweep merge` flags.
#[derive(Debug, Args)]
pub struct SweepMergeArgs {
    /// The shards' `--out` files (any order)
    #[arg(value_name = "FILES", required = true, num_args = 1..)]
    pub files: Vec<PathBuf>,
    /// Write the merged JSON lines to FILE (default: stdout, unless `--json`)
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print the merged summary as one JSON object on stdout (the lines then go only to `--out`)
    #[arg(long)]
    pub json: bool,
}

/// `sweep` flags (flying).
#[derive(Debug, Args)]
pub struct SweepRunArgs {
    /// A bundled scenario name (e.g. `delivery`) or a path to a scenario TOML file
    #[arg(
        long,
        required_unless_present = "procedural",
        value_name = "NAME|FILE",
        conflicts_with = "procedural"
    )]
    pub scenario: Option<String>,
    /// Fly procedural worlds of this task instead (`vecsra-cli gen --task T --seed N` for
    /// each seed, built in memory): debris, delivery, inspection, spraying or trespassers
    #[arg(long, value_name = "TASK", value_parser = parse_task)]
    pub procedural: Option<vecsra_sim::procgen::Task>,
    /// With --procedural: the city's side, m (as `gen --size`)
    #[arg(long, value_name = "S", default_value_t = vecsra_sim::procgen::DEFAULT_SIZE_M, requires = "procedural")]
    pub size: f64,
    /// The seeds: `A..B`, both included (`1..1000` is 1000 runs)
    #[arg(long, required = true, value_name = "A..B")]
    pub seeds: Option<String>,
    /// Fly only shard K of N: the seeds whose index in the range is K modulo N (K from 0);
    /// join the shards' outputs with `sweep merge`
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Runs in parallel, each with its own engine (default: one per core)
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// Write the JSON lines to FILE (default: stdout, unless `--json`)
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Print the summary as one JSON object on stdout (the lines then go only to `--out`)
    #[arg(long)]
    pub json: bool,
    /// `bundled` (this binary's engine), `swipl` (the reference s(CASP), see `--swipl` and
    /// `--scasp-lib`) or the path of a `vecsra-scasp` binary; started afresh for every run
    #[arg(long, default_value = "bundled", value_name = "bundled|swipl|PATH")]
    pub engine: String,
    #[command(flatten)]
    pub swipl: SwiplArgs,
    /// Knowledge-base directory (default: the bundled knowledge base)
    #[arg(long, value_name = "DIR")]
    pub kb: Option<PathBuf>,
    /// Engine time limit per query, milliseconds
    #[arg(long, default_value_t = 5000, value_name = "MS")]
    pub timeout_ms: u64,
    /// Simulated time that passes while each decision is made: fixed milliseconds (default
    /// 0; deterministic) or `measured` (the wall time: the runs then depend on the machine)
    #[arg(long, default_value = "0", value_name = "measured|MS")]
    pub reasoning_latency: String,
    /// Send the whole knowledge base and every fact each decision
    #[arg(long)]
    pub no_slice: bool,
    #[command(flatten)]
    pub reply: ReplyArgs,
}

/// `replay` flags.
#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// A folder written by `run --dump-programs DIR`
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
    /// The engines to compare, comma-separated: `bundled`, `swipl`, or the path of a
    /// `vecsra-scasp` binary; the first is the baseline of the time ratios
    #[arg(long, default_value = "bundled,swipl", value_name = "LIST")]
    pub engines: String,
    /// Also compare the first N answers of each decision with their models
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub models: usize,
    /// Each engine's time limit per query, milliseconds
    #[arg(long, default_value_t = 60000, value_name = "MS")]
    pub timeout_ms: u64,
    /// Print the report as one JSON object on stdout
    #[arg(long)]
    pub json: bool,
    /// Print only the disagreements and the summary
    #[arg(long)]
    pub quiet: bool,
    #[command(flatten)]
    pub swipl: SwiplArgs,
}

/// Parses `--engines LIST` into engines started over pipes: `bundled` (this binary serving
/// its engine), `swipl` (the reference, see [`SwiplArgs`]) or the path of a `vecsra-scasp`
/// binary. Each name at most once.
///
/// # Errors
/// An empty list, a repeated name, a path that is not a file, swipl or its library missing.
pub fn parse_engines(
    list: &str,
    swipl: &SwiplArgs,
) -> anyhow::Result<Vec<vecsra_core::differential::EngineSpec>> {
    let mut out: Vec<vecsra_core::differential::EngineSpec> = Vec::new();
    for label in list.split(',').map(str::trim) {
        if label.is_empty() {
            bail!("--engines {list:?}: an empty name; give e.g. `bundled,swipl`");
        }
        if out.iter().any(|e| e.label == label) {
            bail!("--engines {list:?}: `{label}` is named twice");
        }
        let command = match label {
            "bundled" => EngineCommand::cli_binary(
                std::env::current_exe()
                    .context("--engines bundled: cannot find this program's own path")?,
            ),
            "swipl" => swipl.command()?,
            path => {
                let p = PathBuf::from(path);
                if !p.is_file() {
                    bail!(
                        "--engines: `{path}` is not `bundled`, `swipl` or the path of a \
                         vecsra-scasp binary"
                    );
                }
                EngineCommand::scasp_binary(p)
            }
        };
        out.push(vecsra_core::differential::EngineSpec {
            label: label.to_string(),
            command,
        });
    }
    Ok(out)
}

/// `export-kb` and `export-scenarios` flags.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// The directory to write into (created if missing)
    #[arg(value_name = "DIR")]
    pub dir: PathBuf,
    /// Overwrite files that already exist (without it, nothing is written when any exists)
    #[arg(long)]
    pub force: bool,
}

/// `engine` flags.
#[derive(Debug, Args)]
pub struct EngineArgs {
    /// Serve the JSON-lines protocol on stdin/stdout (docs/scasp-engine.md §5.6)
    #[arg(long)]
    pub server: bool,
}

/// A validated mission setup.
pub struct MissionOptions {
    /// The loaded scenario.
    pub scenario: vecsra_sim::Scenario,
    /// The seed to use.
    pub seed: u64,
    /// Slicing on.
    pub slicing: bool,
    /// How to start the engine.
    pub engine: EngineCommand,
    /// `--engine tcp://...`: the remote server to use instead of a child (issue 9).
    pub tcp: Option<TcpEndpoint>,
    /// `bundled` or the path, for display.
    pub engine_label: String,
    /// The knowledge base.
    pub kb: KnowledgeBase,
    /// Per-query engine time limit.
    pub timeout: std::time::Duration,
    /// The bounds and deadlines of every engine reply.
    pub limits: reply::ReplyLimits,
    /// Simulated time per decision (`--reasoning-latency`).
    pub reasoning_latency: ReasoningLatency,
}

impl MissionArgs {
    /// Validates the flags and loads the scenario and the knowledge base.
    ///
    /// # Errors
    /// Unknown scenario, malformed files, a missing engine binary, a bad timeout.
    pub fn validate(&self) -> anyhow::Result<MissionOptions> {
        let scenario = vecsra_sim::load_scenario(&self.scenario)
            .with_context(|| format!("--scenario {}", self.scenario))?
            .draw(self.seed)
            .with_context(|| format!("--scenario {} --seed", self.scenario))?;
        if self.timeout_ms == 0 {
            bail!("--timeout-ms must be at least 1");
        }
        let tcp = if self.engine.starts_with("tcp://") {
            Some(
                TcpEndpoint::parse(&self.engine, self.token_file.as_deref())
                    .map_err(|e| anyhow::anyhow!("{e}"))?,
            )
        } else if self.token_file.is_some() {
            bail!("--token-file is for --engine tcp://HOST:PORT");
        } else {
            None
        };
        let engine = if self.engine == "bundled" || tcp.is_some() {
            let exe = std::env::current_exe()
                .context("--engine bundled: cannot find this program's own path")?;
            EngineCommand::cli_binary(exe)
        } else if self.engine == "swipl" {
            self.swipl.command()?
        } else {
            let p = PathBuf::from(&self.engine);
            if !p.is_file() {
                bail!(
                    "--engine {}: no such file; give `bundled` or the path of a vecsra-scasp binary",
                    self.engine
                );
            }
            EngineCommand::scasp_binary(p)
        };
        let timeout = std::time::Duration::from_millis(self.timeout_ms);
        let limits = self.reply.limits(timeout)?;
        let reasoning_latency = parse_reasoning_latency(&self.reasoning_latency)?;
        let kb = KnowledgeBase::load_or_bundled(self.kb.as_deref())
            .context("loading the knowledge base")?;
        Ok(MissionOptions {
            seed: self.seed.unwrap_or(scenario.seed),
            scenario,
            slicing: !self.no_slice,
            engine,
            tcp,
            engine_label: self.engine.clone(),
            kb,
            timeout,
            limits,
            reasoning_latency,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::{CommandFactory, Parser};

    #[test]
    fn reasoning_latency_is_measured_or_bounded_milliseconds() {
        use super::{ReasoningLatency, parse_reasoning_latency};
        use std::time::Duration;
        assert_eq!(
            parse_reasoning_latency("measured").unwrap(),
            ReasoningLatency::Measured
        );
        assert_eq!(
            parse_reasoning_latency("1300").unwrap(),
            ReasoningLatency::Fixed(Duration::from_millis(1300))
        );
        assert_eq!(
            parse_reasoning_latency("0").unwrap(),
            ReasoningLatency::default()
        );
        for bad in ["-1", "1.5", "fast", "60001", ""] {
            let e = parse_reasoning_latency(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("--reasoning-latency {bad}:")), "{e}");
        }
    }

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn sweep_flags_parse_and_merge_is_apart() {
        let cli = Cli::try_parse_from([
            "vecsra-cli",
            "sweep",
            "--scenario",
            "delivery",
            "--seeds",
            "1..10",
            "--shard",
            "1/4",
            "--jobs",
            "2",
            "--json",
        ])
        .unwrap();
        match cli.command {
            super::Command::Sweep(s) => {
                assert!(s.action.is_none());
                assert_eq!(s.run.seeds.as_deref(), Some("1..10"));
                assert_eq!(s.run.shard.as_deref(), Some("1/4"));
                assert_eq!((s.run.jobs, s.run.json), (Some(2), true));
                assert_eq!(s.run.reasoning_latency, "0");
            }
            c => panic!("{c:?}"),
        }
        let cli =
            Cli::try_parse_from(["vecsra-cli", "sweep", "merge", "a.jsonl", "b.jsonl"]).unwrap();
        match cli.command {
            super::Command::Sweep(s) => match s.action {
                Some(super::SweepAction::Merge(m)) => assert_eq!(m.files.len(), 2),
                a => panic!("{a:?}"),
            },
            c => panic!("{c:?}"),
        }
        for bad in [
            &["vecsra-cli", "sweep", "--seeds", "1..2"][..],
            &["vecsra-cli", "sweep", "--scenario", "delivery"],
            &["vecsra-cli", "sweep", "merge"],
            &[
                "vecsra-cli",
                "sweep",
                "--scenario",
                "d",
                "--seeds",
                "1..2",
                "merge",
                "a",
            ],
            &[
                "vecsra-cli",
                "sweep",
                "--scenario",
                "d",
                "--seeds",
                "1..2",
                "--jobs",
                "x",
            ],
        ] {
            assert!(Cli::try_parse_from(bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn run_flags_parse() {
        let cli = Cli::try_parse_from([
            "vecsra-cli",
            "run",
            "--scenario",
            "delivery",
            "--seed",
            "3",
            "--no-slice",
            "--json",
            "--engine",
            "bundled",
        ])
        .unwrap();
        match cli.command {
            super::Command::Run(r) => {
                assert_eq!(r.mission.seed, Some(3));
                assert!(r.mission.no_slice && r.json && !r.quiet);
            }
            c => panic!("{c:?}"),
        }
        assert!(
            Cli::try_parse_from(["vecsra-cli", "run", "--seed", "x", "--scenario", "a"]).is_err()
        );
        assert!(
            Cli::try_parse_from([
                "vecsra-cli",
                "explain",
                "--scenario",
                "a",
                "--step",
                "1",
                "--human",
                "--tree"
            ])
            .is_err()
        );
    }
}
