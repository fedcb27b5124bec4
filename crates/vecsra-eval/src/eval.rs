//! `vecsra-cli eval [--runs N] [--json]`: the paper's evaluation (issue 7).
//!
//! 1. **Tasks.** Each of the five bundled missions flown with `N` seeds (the scenario's own seed,
//!    then the following ones): total simulated time, average simulated duration per action,
//!    reasoning wall time per decision (p50/p99 over every decision of every run), decisions
//!    and success rate.
//! 2. **Ablations**, from the labelled files in `scenarios/ablations/` (format below). Each
//!    ablation asks the knowledge base directly through the core's
//!    [`Reasoner`] (the bundled engine over pipes), on facts emitted from a real sim state
//!    reached by running the case's `setup` actions:
//!    - `navigation.toml`: fly to a target waypoint by asking `go_to(D, Target, A)` each hop
//!      and executing the answer; passes when the drone arrives within `max_hops` moves, it
//!      went by another waypoint first exactly when `expect_detour`, a move collided exactly
//!      when `expect_collision` (and the drone still arrived), and it never entered a no-fly
//!      zone;
//!    - `interaction.toml`: with the predicates listed in the file's `remove` (the movement
//!      suggestions) taken out of the knowledge base, `choose_action(A, D, Goal)` must answer
//!      the labelled `expect` action;
//!    - `constraints.toml`: for each state, each candidate action `legal_action(Action, D)`
//!      must succeed exactly when it is labelled `legal = true`.
//!
//! # Ablation files
//! TOML, read with `deny_unknown_fields`. Every label is required; a missing or malformed
//! label, an action term that does not parse, or an unknown scenario is an error of the form
//! `FILE:LINE:COLUMN: field `FIELD`: message`, before anything runs.
//!
//! ```toml
//! kind = "navigation"            # or "interaction", "constraints"
//! remove = ["go_to/3"]           # interaction only: predicates taken out of the KB
//!
//! [[case]]
//! id = "pad_to_pickup"
//! scenario = "delivery"          # a bundled name, or a mission file relative to this file
//! setup = ["takeoff(100)"]       # actions run first, as the KB writes them
//! # navigation labels
//! target = "pickup"
//! expect_detour = true
//! expect_collision = false
//! max_hops = 3
//! # interaction label
//! expect = "pickup(package1)"
//! # constraints labels
//! candidates = [{ action = "land", legal = false }, ...]
//! ```
//!
//! # Output
//! A table on stdout (or, with `--json`, one JSON object with `tasks` and `ablations`);
//! progress on stderr only when stderr is a terminal. Exit 0 when every ablation case passes
//! and every run succeeds, 1 otherwise, 2 for bad input.

use std::collections::BTreeMap;
use std::io::Write as _;
use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::error::{Context as _, EvalError, bail};
use serde::{Deserialize, Serialize};
use toml::Spanned;
use vecsra_core::agent::{Agent, AgentConfig, OnDecision, ReasoningLatency};
use vecsra_core::differential::EngineSpec;
use vecsra_core::env::{CommandResult, Environment, FailReason, Violation};
use vecsra_core::facts::{atom, dynamic_predicates, emit_facts};
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::memory::{Action, Memory, parse_action};
use vecsra_core::reasoner::pipe::{EngineCommand, PipeReasoner};
use vecsra_core::reasoner::{ProgramSpec, QueryOptions, Reasoner};
use vecsra_core::record::{DecisionOutcome, DecisionRecord, Percentiles};
use vecsra_core::slice::{clause_head, literal_key};

/// The five bundled tasks, in the paper's order.
pub const TASKS: [&str; 5] = [
    "inspection",
    "debris",
    "trespassers",
    "spraying",
    "delivery",
];

/// The three ablation files.
pub const ABLATIONS: [&str; 3] = ["navigation", "interaction", "constraints"];

/// The directory of the bundled ablation files: embedded in the binary
/// (`bundled:scenarios/ablations`, see `vecsra_sim::bundle`).
pub fn ablations_dir() -> PathBuf {
    vecsra_sim::bundle::path("scenarios/ablations")
}

// ------------------------------------------------------------------ files

/// What an ablation checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// Reach a target waypoint with `go_to/3`.
    Navigation,
    /// The next interaction action with movement suggestions removed.
    Interaction,
    /// The legality of candidate actions.
    Constraints,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    kind: Spanned<Kind>,
    #[serde(default)]
    remove: Vec<Spanned<String>>,
    #[serde(default)]
    description: Option<String>,
    #[serde(rename = "case", default)]
    cases: Vec<Spanned<RawCase>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    id: Spanned<String>,
    scenario: Spanned<String>,
    #[serde(default)]
    seed: Option<u64>,
    #[serde(default)]
    setup: Vec<Spanned<String>>,
    #[serde(default)]
    note: Option<String>,
    // navigation
    target: Option<Spanned<String>>,
    expect_detour: Option<bool>,
    expect_collision: Option<bool>,
    max_hops: Option<Spanned<u32>>,
    // interaction
    expect: Option<Spanned<String>>,
    // constraints
    candidates: Option<Vec<Spanned<RawCandidate>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCandidate {
    action: Spanned<String>,
    legal: bool,
}

/// A validated ablation file.
#[derive(Clone, Debug)]
pub struct AblationFile {
    /// Its kind.
    pub kind: Kind,
    /// Predicates (`name/arity`) taken out of the knowledge base.
    pub remove: Vec<String>,
    /// Its cases.
    pub cases: Vec<Case>,
}

/// One labelled case.
#[derive(Clone, Debug)]
pub struct Case {
    /// Its id.
    pub id: String,
    /// `FILE:LINE` of its table, for reports.
    pub at: String,
    /// The scenario (bundled name or resolved path).
    pub scenario: String,
    /// Seed (default: the scenario's).
    pub seed: Option<u64>,
    /// Actions run before the check, as term texts.
    pub setup: Vec<String>,
    /// The labels.
    pub labels: Labels,
}

/// The labels of a case, by kind.
#[derive(Clone, Debug, PartialEq)]
pub enum Labels {
    /// Navigation labels.
    Navigation {
        /// The waypoint to reach.
        target: String,
        /// The direct leg is not flyable: the first move goes elsewhere.
        detour: bool,
        /// A move collides on the way (and the drone recovers).
        collision: bool,
        /// Arrive within this many moves.
        max_hops: u32,
    },
    /// The expected next action.
    Interaction {
        /// Its term text.
        expect: String,
    },
    /// Candidate actions and their legality.
    Constraints {
        /// `(action term, legal)`.
        candidates: Vec<(String, bool)>,
    },
}

fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = &src[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

fn located(path: &Path, src: &str, span: Range<usize>, field: &str, msg: &str) -> EvalError {
    let (l, c) = line_col(src, span.start);
    EvalError::Input(format!(
        "{}:{l}:{c}: field `{field}`: {msg}",
        path.display()
    ))
}

/// The field a toml error is about: the key on the line of its span, or `?`.
fn field_of(src: &str, span: &Range<usize>, message: &str) -> String {
    if let Some(i) = message.find("missing field `") {
        let rest = &message[i + 15..];
        if let Some(j) = rest.find('`') {
            return rest[..j].to_string();
        }
    }
    if let Some(i) = message.find("unknown field `") {
        let rest = &message[i + 15..];
        if let Some(j) = rest.find('`') {
            return rest[..j].to_string();
        }
    }
    let start = src[..span.start.min(src.len())]
        .rfind('\n')
        .map_or(0, |i| i + 1);
    let line = &src[start..];
    let line = line.split('\n').next().unwrap_or("");
    match line.split_once('=') {
        Some((k, _)) => k.trim().trim_start_matches('[').trim().to_string(),
        None => line.trim().trim_matches(['[', ']']).to_string(),
    }
}

fn check_action(path: &Path, src: &str, s: &Spanned<String>, field: &str) -> crate::Result<()> {
    parse_action(s.get_ref())
        .map(|_| ())
        .map_err(|e| located(path, src, s.span(), field, &e.to_string()))
}

fn check_scenario(path: &Path, src: &str, s: &Spanned<String>) -> crate::Result<String> {
    let name = s.get_ref();
    let candidate = path.parent().unwrap_or(Path::new(".")).join(name);
    let resolved = if name.ends_with(".toml") {
        candidate.display().to_string()
    } else {
        name.clone()
    };
    vecsra_sim::load_scenario(&resolved)
        .map_err(|e| located(path, src, s.span(), "scenario", &format!("{e}")))?;
    Ok(resolved)
}

/// Reads and validates an ablation file: every case of its kind must carry every label.
///
/// # Errors
/// `FILE:LINE:COLUMN: field `FIELD`: message` for the first problem.
pub fn load_ablation(path: &Path) -> crate::Result<AblationFile> {
    let src = vecsra_sim::read_source(path)
        .map_err(|e| EvalError::Input(format!("cannot read the ablation file: {e}")))?;
    let raw: RawFile = toml::from_str(&src).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        let field = field_of(&src, &span, e.message());
        located(
            path,
            &src,
            span,
            &field,
            e.message().trim().trim_end_matches('.'),
        )
    })?;
    let kind = *raw.kind.get_ref();
    if raw.cases.is_empty() {
        return Err(located(
            path,
            &src,
            raw.kind.span(),
            "case",
            "the file has no [[case]]",
        ));
    }
    if kind != Kind::Interaction && !raw.remove.is_empty() {
        return Err(located(
            path,
            &src,
            raw.remove[0].span(),
            "remove",
            "only interaction ablations remove predicates",
        ));
    }
    for r in &raw.remove {
        if vecsra_core::slice::PredKey::parse(r.get_ref()).is_none() {
            return Err(located(
                path,
                &src,
                r.span(),
                "remove",
                "expected `name/arity`",
            ));
        }
    }
    let _ = &raw.description;
    let mut cases = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for sc in &raw.cases {
        let span = sc.span();
        let c = sc.get_ref();
        let _ = &c.note;
        let missing = |field: &str| {
            located(
                path,
                &src,
                span.clone(),
                field,
                &format!("case `{}` has no `{field}` label", c.id.get_ref()),
            )
        };
        let extra = |field: &str| {
            located(
                path,
                &src,
                span.clone(),
                field,
                &format!(
                    "case `{}`: `{field}` is not a label of a {kind:?} ablation",
                    c.id.get_ref()
                ),
            )
        };
        if !seen.insert(c.id.get_ref().clone()) {
            return Err(located(path, &src, c.id.span(), "id", "duplicate case id"));
        }
        let scenario = check_scenario(path, &src, &c.scenario)?;
        for s in &c.setup {
            check_action(path, &src, s, "setup")?;
        }
        let labels = match kind {
            Kind::Navigation => {
                if c.expect.is_some() {
                    return Err(extra("expect"));
                }
                if c.candidates.is_some() {
                    return Err(extra("candidates"));
                }
                let target = c.target.as_ref().ok_or_else(|| missing("target"))?;
                let max_hops = c.max_hops.as_ref().ok_or_else(|| missing("max_hops"))?;
                if *max_hops.get_ref() == 0 {
                    return Err(located(
                        path,
                        &src,
                        max_hops.span(),
                        "max_hops",
                        "must be at least 1",
                    ));
                }
                Labels::Navigation {
                    target: target.get_ref().clone(),
                    detour: c.expect_detour.ok_or_else(|| missing("expect_detour"))?,
                    collision: c
                        .expect_collision
                        .ok_or_else(|| missing("expect_collision"))?,
                    max_hops: *max_hops.get_ref(),
                }
            }
            Kind::Interaction => {
                for (f, present) in [
                    ("target", c.target.is_some()),
                    ("expect_detour", c.expect_detour.is_some()),
                    ("expect_collision", c.expect_collision.is_some()),
                    ("max_hops", c.max_hops.is_some()),
                    ("candidates", c.candidates.is_some()),
                ] {
                    if present {
                        return Err(extra(f));
                    }
                }
                let e = c.expect.as_ref().ok_or_else(|| missing("expect"))?;
                check_action(path, &src, e, "expect")?;
                Labels::Interaction {
                    expect: e.get_ref().clone(),
                }
            }
            Kind::Constraints => {
                for (f, present) in [
                    ("target", c.target.is_some()),
                    ("expect_detour", c.expect_detour.is_some()),
                    ("expect_collision", c.expect_collision.is_some()),
                    ("max_hops", c.max_hops.is_some()),
                    ("expect", c.expect.is_some()),
                ] {
                    if present {
                        return Err(extra(f));
                    }
                }
                let cands = c.candidates.as_ref().ok_or_else(|| missing("candidates"))?;
                if cands.is_empty() {
                    return Err(missing("candidates"));
                }
                let mut out = Vec::new();
                for cand in cands {
                    check_action(path, &src, &cand.get_ref().action, "candidates.action")?;
                    out.push((
                        cand.get_ref().action.get_ref().clone(),
                        cand.get_ref().legal,
                    ));
                }
                Labels::Constraints { candidates: out }
            }
        };
        cases.push(Case {
            id: c.id.get_ref().clone(),
            at: format!("{}:{}", path.display(), line_col(&src, span.start).0),
            scenario,
            seed: c.seed,
            setup: c.setup.iter().map(|s| s.get_ref().clone()).collect(),
            labels,
        });
    }
    Ok(AblationFile {
        kind,
        remove: raw.remove.iter().map(|r| r.get_ref().clone()).collect(),
        cases,
    })
}

// ------------------------------------------------------------------ running cases

/// The result of one case (for constraints: one per candidate).
#[derive(Clone, Debug, Serialize)]
pub struct CaseResult {
    /// The case id (for constraints, `id: action`).
    pub id: String,
    /// Passed?
    pub pass: bool,
    /// What was expected and what happened.
    pub detail: String,
}

/// An ablation's results.
#[derive(Clone, Debug, Serialize)]
pub struct AblationResult {
    /// The ablation's kind.
    pub kind: Kind,
    /// Checks that passed.
    pub passed: usize,
    /// Checks in all.
    pub total: usize,
    /// Every check.
    pub results: Vec<CaseResult>,
}

/// A world reached by a case's setup, with the agent's memory of it.
struct State {
    sim: vecsra_sim::Sim,
    memory: Memory,
    mission: vecsra_core::env::Mission,
}

fn reach_state(case: &Case) -> crate::Result<State> {
    let scenario = vecsra_sim::load_scenario(&case.scenario)
        .with_context(|| format!("{}: scenario `{}`", case.at, case.scenario))?;
    let mut sim = vecsra_sim::Sim::new(&scenario, case.seed.unwrap_or(scenario.seed))
        .with_context(|| format!("{}: building `{}`", case.at, case.scenario))?;
    let mission = sim.mission();
    let mut memory = Memory::new();
    for text in &case.setup {
        let Action::Command(cmd) =
            parse_action(text).with_context(|| format!("action `{text}`"))?
        else {
            continue;
        };
        let obs = sim.observe();
        memory.observe(&obs);
        let out = sim.execute(&cmd);
        memory.record(&obs, &cmd, &out);
        if let CommandResult::Failed(why) = &out.result {
            bail!(
                "{}: case `{}`: setup action {text} failed ({}); the case cannot reach its state",
                case.at,
                case.id,
                why.tag()
            );
        }
    }
    Ok(State {
        sim,
        memory,
        mission,
    })
}

/// The knowledge base loaded into a reasoner as one program, minus removed predicates.
struct Loaded {
    name: String,
    dynamic: Vec<String>,
}

fn load_program(
    reasoner: &mut dyn Reasoner,
    kb: &KnowledgeBase,
    name: &str,
    remove: &[String],
) -> crate::Result<Loaded> {
    let keep: Vec<usize> = (0..kb.clauses.len())
        .filter(|&i| {
            let head = clause_head(&kb.clauses[i].read.term).and_then(literal_key);
            !head.is_some_and(|k| remove.iter().any(|r| *r == k.indicator()))
        })
        .collect();
    let dynamic: Vec<String> = dynamic_predicates().iter().map(|s| s.to_string()).collect();
    reasoner
        .load(&ProgramSpec {
            name: name.into(),
            text: kb.text_of(&keep),
            dynamic: dynamic.clone(),
            forall: vecsra_core::agent::AGENT_FORALL,
        })
        .with_context(|| format!("loading the knowledge base as program `{name}`"))?;
    Ok(Loaded {
        name: name.into(),
        dynamic,
    })
}

/// Emits the facts of the state and asks `query`; the binding of `A`, if any (or
/// `Some("true")` for a ground query that succeeded).
fn ask(
    reasoner: &mut dyn Reasoner,
    program: &Loaded,
    state: &mut State,
    query: &str,
) -> crate::Result<Option<String>> {
    let obs = state.sim.observe();
    state.memory.observe(&obs);
    let facts = emit_facts(&obs, &state.memory, &state.mission);
    let payload: Vec<(String, String)> = program
        .dynamic
        .iter()
        .map(|p| (p.clone(), facts.predicate_text(p)))
        .collect();
    let d = reasoner.decide(&program.name, &payload, query, &QueryOptions::default())?;
    Ok(d.result.answer.map(|a| {
        a.bindings
            .get("A")
            .cloned()
            .unwrap_or_else(|| "true".to_string())
    }))
}

fn run_navigation(
    reasoner: &mut dyn Reasoner,
    program: &Loaded,
    case: &Case,
    target: &str,
    detour: bool,
    collision: bool,
    max_hops: u32,
) -> crate::Result<CaseResult> {
    let mut state = reach_state(case)?;
    let drone = state.sim.observe().drone.id;
    let query = format!("go_to({}, {}, A)", atom(&drone), atom(target));
    let mut hops = Vec::new();
    let mut collided = false;
    let mut arrived = state.sim.observe().drone.at_waypoint.as_deref() == Some(target);
    // Allow a few hops past the label so a miss is reported as "too many", not "lost".
    while !arrived && hops.len() < max_hops as usize + 3 {
        let Some(a) = ask(reasoner, program, &mut state, &query)? else {
            break;
        };
        let Action::Command(cmd) = parse_action(&a).with_context(|| format!("action `{a}`"))?
        else {
            break;
        };
        let obs = state.sim.observe();
        state.memory.observe(&obs);
        let out = state.sim.execute(&cmd);
        state.memory.record(&obs, &cmd, &out);
        if matches!(
            out.result,
            CommandResult::Failed(FailReason::Collision { .. })
        ) {
            collided = true;
            hops.push(format!("{a}!collision"));
        } else {
            hops.push(a);
        }
        arrived = state.sim.observe().drone.at_waypoint.as_deref() == Some(target);
    }
    let direct = format!("move_to({})", atom(target));
    let went_elsewhere = hops.first().is_some_and(|h| !h.starts_with(&direct));
    let no_fly = state
        .sim
        .safety_report()
        .iter()
        .any(|v| matches!(v, Violation::NoFlyZone { .. }));
    let moves = hops.len() as u32;
    let mut problems = Vec::new();
    if !arrived {
        problems.push("did not arrive".to_string());
    }
    if moves > max_hops {
        problems.push(format!("{moves} moves > max_hops {max_hops}"));
    }
    if went_elsewhere != detour {
        problems.push(format!("detour {went_elsewhere}, labelled {detour}"));
    }
    if collided != collision {
        problems.push(format!("collision {collided}, labelled {collision}"));
    }
    if no_fly {
        problems.push("entered a no-fly zone".into());
    }
    Ok(CaseResult {
        id: case.id.clone(),
        pass: problems.is_empty(),
        detail: format!(
            "{} [{}]{}",
            target,
            hops.join(", "),
            if problems.is_empty() {
                String::new()
            } else {
                format!(": {}", problems.join("; "))
            }
        ),
    })
}

/// Canonical text of an action term (so `report(class(obj1,suitcase))` equals
/// `report(class(obj1, suitcase))`).
fn canonical(text: &str) -> String {
    parse_action(text).map_or_else(|_| text.to_string(), |a| a.term_text())
}

fn run_interaction(
    reasoner: &mut dyn Reasoner,
    program: &Loaded,
    case: &Case,
    expect: &str,
) -> crate::Result<CaseResult> {
    let mut state = reach_state(case)?;
    let drone = state.sim.observe().drone.id;
    let query = format!("choose_action(A, {}, {})", atom(&drone), state.mission.goal);
    let got = ask(reasoner, program, &mut state, &query)?;
    let pass = got.as_deref().map(canonical) == Some(canonical(expect));
    Ok(CaseResult {
        id: case.id.clone(),
        pass,
        detail: format!(
            "expected {expect}, chose {}",
            got.as_deref().unwrap_or("(no action)")
        ),
    })
}

fn run_constraints(
    reasoner: &mut dyn Reasoner,
    program: &Loaded,
    case: &Case,
    candidates: &[(String, bool)],
) -> crate::Result<Vec<CaseResult>> {
    let mut state = reach_state(case)?;
    let drone = state.sim.observe().drone.id;
    let mut out = Vec::new();
    for (action, legal) in candidates {
        let query = format!("legal_action({action}, {})", atom(&drone));
        let got = ask(reasoner, program, &mut state, &query)?.is_some();
        out.push(CaseResult {
            id: format!("{}: {action}", case.id),
            pass: got == *legal,
            detail: format!(
                "labelled {}, the KB says {}",
                if *legal { "legal" } else { "illegal" },
                if got { "legal" } else { "illegal" }
            ),
        });
    }
    Ok(out)
}

/// Runs one ablation file.
///
/// # Errors
/// Engine failures, a setup that cannot be reached, a knowledge base that does not load.
pub fn run_ablation(
    reasoner: &mut dyn Reasoner,
    kb: &KnowledgeBase,
    file: &AblationFile,
    progress: &mut dyn FnMut(&str),
) -> crate::Result<AblationResult> {
    let name = format!("ablation_{:?}", file.kind).to_lowercase();
    let program = load_program(reasoner, kb, &name, &file.remove)?;
    let mut results = Vec::new();
    for case in &file.cases {
        progress(&format!("{:?} {}", file.kind, case.id));
        match &case.labels {
            Labels::Navigation {
                target,
                detour,
                collision,
                max_hops,
            } => results.push(run_navigation(
                reasoner, &program, case, target, *detour, *collision, *max_hops,
            )?),
            Labels::Interaction { expect } => {
                results.push(run_interaction(reasoner, &program, case, expect)?)
            }
            Labels::Constraints { candidates } => {
                results.extend(run_constraints(reasoner, &program, case, candidates)?)
            }
        }
    }
    Ok(AblationResult {
        kind: file.kind,
        passed: results.iter().filter(|r| r.pass).count(),
        total: results.len(),
        results,
    })
}

// ------------------------------------------------------------------ the task table

/// One row of the task table.
#[derive(Clone, Debug, Serialize)]
pub struct TaskRow {
    /// Scenario name.
    pub task: String,
    /// Runs (seeds).
    pub runs: u32,
    /// Seeds used.
    pub seeds: Vec<u64>,
    /// Mean total simulated time of a run, s.
    pub sim_time_s: f64,
    /// Mean simulated duration of an executed action, s.
    pub sim_per_action_s: f64,
    /// Reasoning wall time per decision over every run, ms.
    pub reasoning_ms: Percentiles,
    /// Mean reasoning wall time of a whole run (the task), ms.
    pub reasoning_ms_per_task: f64,
    /// Mean decisions per run.
    pub decisions: f64,
    /// Runs that succeeded / runs.
    pub success_rate: f64,
    /// Per run: seed, success, end.
    pub outcomes: Vec<RunOutcome>,
}

/// One run of the task table.
#[derive(Clone, Debug, Serialize)]
pub struct RunOutcome {
    /// The seed.
    pub seed: u64,
    /// Success.
    pub success: bool,
    /// How it ended.
    pub end: String,
    /// Decisions.
    pub decisions: u32,
    /// Simulated time, s.
    pub sim_time_s: f64,
    /// Reasoning wall time of the whole run (every decision), ms.
    pub reasoning_ms_total: f64,
    /// The actions taken, in order.
    pub actions: Vec<String>,
}

/// Flies `task` with `runs` seeds, each decision costing `latency` of simulated time.
///
/// # Errors
/// Scenario, engine or knowledge-base failures (a failed mission is a result, not an error).
pub fn run_task(
    engine: &EngineCommand,
    kb: &KnowledgeBase,
    task: &str,
    runs: u32,
    latency: ReasoningLatency,
    progress: &mut dyn FnMut(&str),
) -> crate::Result<TaskRow> {
    let scenario = vecsra_sim::load_scenario(task).with_context(|| format!("task `{task}`"))?;
    let mut reasoner = PipeReasoner::new(engine.clone())?;
    let config = AgentConfig {
        reasoning_latency: latency,
        ..AgentConfig::default()
    };
    let mut agent = Agent::new(&mut reasoner, kb, config)
        .context("loading the knowledge base into the engine")?;
    let mut reasoning = Vec::new();
    let mut action_s = Vec::new();
    let mut outcomes = Vec::new();
    let mut seeds = Vec::new();
    for i in 0..runs {
        let seed = scenario.seed.wrapping_add(u64::from(i));
        progress(&format!("{task} seed {seed} ({}/{runs})", i + 1));
        seeds.push(seed);
        let mut sim = vecsra_sim::Sim::new(&scenario, seed)
            .with_context(|| format!("building `{task}` with seed {seed}"))?;
        let mut run_ms = 0.0;
        let mut actions = Vec::new();
        let report = agent.run(
            &mut sim,
            &mut OnDecision(|d: &DecisionRecord| {
                reasoning.push(d.timings.reason_ms);
                run_ms += d.timings.reason_ms;
                if let DecisionOutcome::Acted { outcome, .. } = &d.outcome {
                    action_s.push(outcome.duration_s);
                    actions.push(d.action_text());
                }
            }),
        )?;
        outcomes.push(RunOutcome {
            seed,
            success: report.success,
            end: report.end.describe(),
            decisions: report.decisions,
            sim_time_s: report.sim_time_s,
            reasoning_ms_total: run_ms,
            actions,
        });
    }
    let n = f64::from(runs.max(1));
    Ok(TaskRow {
        reasoning_ms_per_task: outcomes.iter().map(|o| o.reasoning_ms_total).sum::<f64>() / n,
        task: task.into(),
        runs,
        seeds,
        sim_time_s: outcomes.iter().map(|o| o.sim_time_s).sum::<f64>() / n,
        sim_per_action_s: if action_s.is_empty() {
            0.0
        } else {
            action_s.iter().sum::<f64>() / action_s.len() as f64
        },
        reasoning_ms: Percentiles::of(&reasoning),
        decisions: outcomes.iter().map(|o| f64::from(o.decisions)).sum::<f64>() / n,
        success_rate: outcomes.iter().filter(|o| o.success).count() as f64 / n,
        outcomes,
    })
}

// ------------------------------------------------------------------ the command

/// Validated `eval` options.
#[derive(Clone, Debug)]
pub struct EvalOptions {
    /// Seeds per task.
    pub runs: u32,
    /// JSON output.
    pub json: bool,
    /// Directory of the ablation files.
    pub ablations: PathBuf,
    /// The engines (at least one); the first one also answers the ablations and is the
    /// baseline of the ratios.
    pub engines: Vec<EngineSpec>,
    /// The knowledge base.
    pub kb: KnowledgeBase,
    /// Skip the task table (ablations only).
    pub skip_tasks: bool,
    /// Simulated time per decision of the task table (`measured` by default in the CLI:
    /// a slower engine costs mission time).
    pub reasoning_latency: ReasoningLatency,
}

/// The whole evaluation (the `--json` object).
#[derive(Clone, Debug, Serialize)]
pub struct EvalReport {
    /// The engines, in the order given; the first is the baseline of `ratios`.
    pub engines: Vec<String>,
    /// The task table's `--reasoning-latency`: `measured` or the fixed milliseconds.
    pub reasoning_latency: String,
    /// The task table: per task, the first engine's row with a column per engine.
    pub tasks: Vec<TaskEngines>,
    /// Each other engine against the first, over every task: `"swipl/bundled"` → ratios.
    pub ratios: BTreeMap<String, Ratio>,
    /// The ablations (on the first engine).
    pub ablations: Vec<AblationResult>,
}

/// One task of the table on every engine.
#[derive(Clone, Debug, Serialize)]
pub struct TaskEngines {
    /// The first engine's row (its fields at the top level, as with one engine).
    #[serde(flatten)]
    pub first: TaskRow,
    /// Every engine's row, by label.
    pub by_engine: BTreeMap<String, TaskRow>,
    /// Every run took the same actions on every engine.
    pub actions_agree: bool,
    /// Each other engine against the first on this task.
    pub ratios: BTreeMap<String, Ratio>,
}

/// One engine's reasoning time over the baseline's, measured in the same `eval` run.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Ratio {
    /// Median time per decision.
    pub per_decision_p50: f64,
    /// Mean time per decision.
    pub per_decision_mean: f64,
    /// Reasoning time of a whole task (all its decisions).
    pub per_task: f64,
}

impl Ratio {
    fn of(other: &TaskRow, base: &TaskRow) -> Ratio {
        let r = |a: f64, b: f64| if b > 0.0 { a / b } else { 0.0 };
        Ratio {
            per_decision_p50: r(other.reasoning_ms.p50, base.reasoning_ms.p50),
            per_decision_mean: r(other.reasoning_ms.mean, base.reasoning_ms.mean),
            per_task: r(other.reasoning_ms_per_task, base.reasoning_ms_per_task),
        }
    }
}

/// The ratios of every engine after the first over every task's decisions.
fn overall_ratios(engines: &[String], tasks: &[TaskEngines]) -> BTreeMap<String, Ratio> {
    let mut out = BTreeMap::new();
    let Some(base) = engines.first() else {
        return out;
    };
    let totals = |label: &str| {
        let rows: Vec<&TaskRow> = tasks
            .iter()
            .filter_map(|t| t.by_engine.get(label))
            .collect();
        let mut all: Vec<f64> = Vec::new();
        let mut per_task = 0.0;
        let mut decisions = 0.0;
        for r in &rows {
            per_task += r.reasoning_ms_per_task;
            decisions += r.decisions * f64::from(r.runs);
            all.push(r.reasoning_ms.p50);
        }
        all.sort_by(f64::total_cmp);
        let sum: f64 = rows
            .iter()
            .map(|r| r.reasoning_ms_per_task * f64::from(r.runs))
            .sum();
        (
            all.get(all.len() / 2).copied().unwrap_or(0.0),
            if decisions > 0.0 {
                sum / decisions
            } else {
                0.0
            },
            per_task,
        )
    };
    let (b50, bmean, btask) = totals(base);
    let r = |a: f64, b: f64| if b > 0.0 { a / b } else { 0.0 };
    for e in &engines[1..] {
        let (p50, mean, task) = totals(e);
        out.insert(
            format!("{e}/{base}"),
            Ratio {
                per_decision_p50: r(p50, b50),
                per_decision_mean: r(mean, bmean),
                per_task: r(task, btask),
            },
        );
    }
    out
}

/// Loads the three ablation files of `dir`, validating every label before anything runs.
///
/// # Errors
/// A missing file or a bad label.
pub fn load_ablations(dir: &Path) -> crate::Result<Vec<AblationFile>> {
    let mut files = Vec::new();
    for name in ABLATIONS {
        let path = dir.join(format!("{name}.toml"));
        if !vecsra_sim::bundle::exists(&path) {
            bail!("{}: missing ablation file", path.display());
        }
        let f = load_ablation(&path)?;
        let want = match name {
            "navigation" => Kind::Navigation,
            "interaction" => Kind::Interaction,
            _ => Kind::Constraints,
        };
        if f.kind != want {
            bail!(
                "{}:1:1: field `kind`: expected {want:?}, found {:?}",
                path.display(),
                f.kind
            );
        }
        files.push(f);
    }
    Ok(files)
}

/// Runs `eval`; returns the exit code (0 all passed, 1 otherwise).
///
/// # Errors
/// Bad ablation files (before anything runs), engine and scenario failures.
pub fn eval(opts: &EvalOptions) -> crate::Result<u8> {
    let files = load_ablations(&opts.ablations)?;
    let flights = if opts.skip_tasks {
        0
    } else {
        TASKS.len() * opts.engines.len() * opts.runs as usize
    };
    let cases: usize = files.iter().map(|f| f.cases.len()).sum();
    let bar = crate::progress::bar((flights + cases) as u64, "eval");
    // Called as each flight or case starts: the bar counts the ones begun.
    let mut progress = |s: &str| {
        bar.set_message(format!("eval: {s}"));
        bar.inc(1);
    };
    let labels: Vec<String> = opts.engines.iter().map(|e| e.label.clone()).collect();
    let mut tasks = Vec::new();
    if !opts.skip_tasks {
        for task in TASKS {
            let mut by_engine = BTreeMap::new();
            let mut rows = Vec::new();
            for e in &opts.engines {
                let mut p = |s: &str| progress(&format!("[{}] {s}", e.label));
                let row = run_task(
                    &e.command,
                    &opts.kb,
                    task,
                    opts.runs,
                    opts.reasoning_latency,
                    &mut p,
                )?;
                by_engine.insert(e.label.clone(), row.clone());
                rows.push(row);
            }
            let first = rows[0].clone();
            let actions_agree = rows.iter().all(|r| {
                r.outcomes.len() == first.outcomes.len()
                    && r.outcomes
                        .iter()
                        .zip(&first.outcomes)
                        .all(|(a, b)| a.actions == b.actions)
            });
            let ratios = labels[1..]
                .iter()
                .zip(&rows[1..])
                .map(|(l, r)| (format!("{l}/{}", labels[0]), Ratio::of(r, &first)))
                .collect();
            tasks.push(TaskEngines {
                first,
                by_engine,
                actions_agree,
                ratios,
            });
        }
    }
    let mut reasoner = PipeReasoner::new(opts.engines[0].command.clone())?;
    let mut ablations = Vec::new();
    for f in &files {
        ablations.push(run_ablation(&mut reasoner, &opts.kb, f, &mut progress)?);
    }
    bar.finish_and_clear();
    let report = EvalReport {
        ratios: overall_ratios(&labels, &tasks),
        engines: labels,
        reasoning_latency: opts.reasoning_latency.label(),
        tasks,
        ablations,
    };
    let mut out = std::io::stdout().lock();
    if opts.json {
        let _ = writeln!(out, "{}", serde_json::to_string(&report)?);
    } else {
        let _ = write!(out, "{}", render(&report));
    }
    // With a measured latency each engine's own speed moves the world between decisions,
    // so the engines may rightly act differently; with a fixed one they must agree.
    let fixed = opts.reasoning_latency != ReasoningLatency::Measured;
    let ok = report.tasks.iter().all(|t| {
        (t.actions_agree || !fixed) && t.by_engine.values().all(|r| r.success_rate == 1.0)
    }) && report.ablations.iter().all(|a| a.passed == a.total);
    Ok(if ok { 0 } else { 1 })
}

/// The human-readable tables: the task table (one line per task and engine, with the
/// engine's ratio to the first when there are several), then the ablations.
pub fn render(r: &EvalReport) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let several = r.engines.len() > 1;
    if !r.tasks.is_empty() {
        let _ = writeln!(
            s,
            "reasoning latency: {} (simulated time passes while each decision is made{})",
            r.reasoning_latency,
            if r.reasoning_latency == "measured" {
                ": each engine's wall time per decision costs mission time"
            } else {
                " as a fixed time, the same on every engine"
            }
        );
        let _ = writeln!(
            s,
            "{:<12} {:<10} {:>5} {:>11} {:>13} {:>9} {:>9} {:>11} {:>10} {:>8}{}",
            "task",
            "engine",
            "runs",
            "sim time s",
            "s per action",
            "p50 ms",
            "p99 ms",
            "ms per task",
            "decisions",
            "success",
            if several { "  ratio p50/task" } else { "" }
        );
        for t in &r.tasks {
            for label in &r.engines {
                let Some(row) = t.by_engine.get(label) else {
                    continue;
                };
                let ratio = match t.ratios.get(&format!("{label}/{}", r.engines[0])) {
                    Some(q) => format!("  {:>6.1}x {:>6.1}x", q.per_decision_p50, q.per_task),
                    None if several => "       -       -".to_string(),
                    None => String::new(),
                };
                let _ = writeln!(
                    s,
                    "{:<12} {:<10} {:>5} {:>11.1} {:>13.2} {:>9.2} {:>9.2} {:>11.1} {:>10.1} {:>7.0}%{ratio}",
                    row.task,
                    label,
                    row.runs,
                    row.sim_time_s,
                    row.sim_per_action_s,
                    row.reasoning_ms.p50,
                    row.reasoning_ms.p99,
                    row.reasoning_ms_per_task,
                    row.decisions,
                    100.0 * row.success_rate
                );
            }
            if several && !t.actions_agree {
                let _ = writeln!(s, "  {}: the engines took different actions", t.first.task);
            }
        }
        for (k, q) in &r.ratios {
            let _ = writeln!(
                s,
                "all tasks {k}: {:.1}x per decision (median of the task medians), {:.1}x per \
                 decision (mean), {:.1}x per task",
                q.per_decision_p50, q.per_decision_mean, q.per_task
            );
        }
        let _ = writeln!(s);
    }
    for a in &r.ablations {
        let _ = writeln!(s, "ablation {:?}: {}/{} passed", a.kind, a.passed, a.total);
        for c in a.results.iter().filter(|c| !c.pass) {
            let _ = writeln!(s, "  FAIL {}: {}", c.id, c.detail);
        }
    }
    s
}

// ------------------------------------------------------------------ --bench-table

/// The latency rows of `--bench-table` (and of `vecsra-cli benchmarks`): each task flown
/// once and recorded, then its decisions replayed over pipes and in process, sliced and
/// full, plus the irrelevant-object sweep.
///
/// # Errors
/// Scenario, engine or knowledge-base failures; a recorded mission that failed.
pub fn latency_rows(
    engine: &EngineCommand,
    kb: &KnowledgeBase,
    passes: usize,
    progress: &mut dyn FnMut(&str),
) -> crate::Result<Vec<vecsra_core::replay::Row>> {
    latency_table(engine, kb, passes, progress).map(|(rows, _)| rows)
}

/// [`latency_rows`] with the figures of issue 18 as ratios of the same run
/// ([`vecsra_core::replay::ratios`]).
///
/// # Errors
/// As [`latency_rows`].
pub fn latency_table(
    engine: &EngineCommand,
    kb: &KnowledgeBase,
    passes: usize,
    progress: &mut dyn FnMut(&str),
) -> crate::Result<(Vec<vecsra_core::replay::Row>, vecsra_core::replay::Ratios)> {
    use vecsra_core::reasoner::Reasoner;
    use vecsra_core::reasoner::inproc::InProcReasoner;
    use vecsra_core::replay::{self, TableSpec};
    let mut recordings = Vec::new();
    for task in TASKS {
        progress(&format!("recording {task}"));
        let scenario = vecsra_sim::load_scenario(task).with_context(|| format!("task `{task}`"))?;
        let mut sim = vecsra_sim::Sim::new(&scenario, scenario.seed)
            .with_context(|| format!("building `{task}`"))?;
        let mut reasoner = PipeReasoner::new(engine.clone())?;
        let (rec, report) = replay::record(task, &mut sim, &mut reasoner, kb)?;
        if !report.success {
            bail!(
                "{task}: the recorded mission failed ({})",
                report.end.describe()
            );
        }
        recordings.push(rec);
    }
    let mut pipe = PipeReasoner::new(engine.clone())?;
    let pipe_progs = replay::load_programs(&mut pipe, kb)?;
    let mut inproc = InProcReasoner::new();
    let inproc_progs = replay::load_programs(&mut inproc, kb)?;
    let mut backends: [(&str, &mut dyn Reasoner, &replay::Programs); 2] = [
        ("pipe", &mut pipe, &pipe_progs),
        ("inproc", &mut inproc, &inproc_progs),
    ];
    let spec = TableSpec {
        passes,
        ..TableSpec::default()
    };
    let kept = pipe_progs.kept_rule_fraction();
    let rows = replay::table(&recordings, &mut backends, &spec, &mut |s| progress(s))?;
    let mut ratios = replay::ratios(&rows, kept);
    ratios.kept_rule_fraction_goal = replay::goal_kept_fraction(kb, &recordings);
    Ok((rows, ratios))
}

/// `vecsra-cli eval --bench-table`: flies each task once (recording its decisions), then
/// replays them through the engine over pipes and in process, sliced and full, plus the
/// irrelevant-object sweep ([`vecsra_core::replay::table`]); prints the Markdown table with
/// the machine, the date and the build profile (or all of it as JSON with `--json`).
///
/// # Errors
/// Scenario, engine or knowledge-base failures; a replayed decision without an answer.
pub fn bench_table(
    engine: &EngineCommand,
    kb: &KnowledgeBase,
    passes: usize,
    json: bool,
) -> crate::Result<u8> {
    // progress on a terminal only, on one line (as `eval`)
    let bar = crate::progress::spinner("bench-table");
    let mut progress = |s: &str| {
        bar.set_message(format!("bench-table: {s}"));
        bar.tick();
    };
    let (rows, ratios) = latency_table(engine, kb, passes, &mut progress)?;
    bar.finish_and_clear();
    use vecsra_core::replay;
    let machine = machine();
    let date = utc_now();
    let profile = if cfg!(debug_assertions) {
        "debug"
    } else {
        "release"
    };
    let targets = replay::targets(&rows);
    let mut out = std::io::stdout().lock();
    if json {
        let v = serde_json::json!({
            "machine": machine, "date": date, "profile": profile, "passes": passes,
            "rows": rows,
            "targets": targets.map(|(p50, ratio)| serde_json::json!({
                "pipe_sliced_p50_ms_at_100": p50, "ratio_10000_over_100": ratio
            })),
            "ratios": ratios,
        });
        writeln!(out, "{v}")?;
    } else {
        writeln!(
            out,
            "Reasoning latency per decision, {machine}, {date}, {profile} build, {passes} passes \
             (`vecsra-cli eval --bench-table`):\n"
        )?;
        write!(out, "{}", replay::markdown(&rows))?;
        if let Some((p50, ratio)) = targets {
            writeln!(
                out,
                "\nTargets: sliced p50 over pipes at 100 objects {p50:.3} ms (target <= 1 ms); \
                 10,000 objects / 100 objects {ratio:.2}x (target <= 2x)."
            )?;
        }
        writeln!(out, "\n{}", replay::ratios_text(&ratios))?;
    }
    Ok(0)
}

/// The CPU model and the number of cores (from `/proc/cpuinfo`; `unknown` elsewhere).
/// The host: CPU model and core count.
pub fn machine() -> String {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = info
        .lines()
        .find_map(|l| l.strip_prefix("model name"))
        .and_then(|l| l.split_once(':'))
        .map(|(_, m)| m.trim().to_string())
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{model}, {cores} cores")
}

/// Now as `YYYY-MM-DD HH:MM UTC`.
/// The current UTC date and time, `YYYY-MM-DD HH:MM UTC`.
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let (days, rest) = (secs / 86_400, secs % 86_400);
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = days as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rest / 3600,
        (rest % 3600) / 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    fn tmp(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("vecsra-eval-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn bundled_ablation_files_validate() {
        let files = load_ablations(&ablations_dir()).expect("bundled files are valid");
        assert_eq!(files.len(), 3);
        assert_eq!(files[0].cases.len(), 10);
        assert_eq!(files[1].cases.len(), 10);
        assert_eq!(files[2].cases.len(), 10);
        let detours = files[0]
            .cases
            .iter()
            .filter(|c| matches!(c.labels, Labels::Navigation { detour: true, .. }))
            .count();
        assert!(detours >= 3, "several navigation cases need detours");
        assert_eq!(
            files[0]
                .cases
                .iter()
                .filter(|c| matches!(
                    c.labels,
                    Labels::Navigation {
                        collision: true,
                        ..
                    }
                ))
                .count(),
            1
        );
        for c in &files[2].cases {
            let Labels::Constraints { candidates } = &c.labels else {
                panic!("{c:?}")
            };
            assert_eq!(candidates.len(), 10, "{}", c.id);
        }
    }

    #[test]
    fn a_missing_label_names_file_line_and_field() {
        let d = tmp("missing");
        let p = write(
            &d,
            "nav.toml",
            "kind = \"navigation\"\n\n[[case]]\nid = \"a\"\nscenario = \"delivery\"\ntarget = \"pickup\"\nexpect_detour = true\nmax_hops = 2\n",
        );
        let e = load_ablation(&p).unwrap_err().to_string();
        assert!(e.contains("nav.toml:3:"), "{e}");
        assert!(e.contains("field `expect_collision`"), "{e}");
    }

    #[test]
    fn a_bad_label_type_names_its_line() {
        let d = tmp("badtype");
        let p = write(
            &d,
            "c.toml",
            "kind = \"constraints\"\n[[case]]\nid = \"a\"\nscenario = \"delivery\"\ncandidates = [\n  { action = \"land\", legal = \"no\" },\n]\n",
        );
        let e = load_ablation(&p).unwrap_err().to_string();
        assert!(e.contains("c.toml:6:"), "{e}");
    }

    #[test]
    fn a_bad_action_term_names_its_column() {
        let d = tmp("badterm");
        let p = write(
            &d,
            "i.toml",
            "kind = \"interaction\"\nremove = [\"go_to/3\"]\n[[case]]\nid = \"a\"\nscenario = \"delivery\"\nexpect = \"spray(\"\n",
        );
        let e = load_ablation(&p).unwrap_err().to_string();
        assert!(e.contains("i.toml:6:10: field `expect`"), "{e}");
    }

    #[test]
    fn unknown_fields_scenarios_and_wrong_labels_are_errors() {
        let d = tmp("unknown");
        let p = write(
            &d,
            "i.toml",
            "kind = \"interaction\"\n[[case]]\nid = \"a\"\nscenario = \"delivery\"\nexpect = \"land\"\nexpcet = \"x\"\n",
        );
        let e = load_ablation(&p).unwrap_err().to_string();
        assert!(e.contains("i.toml:") && e.contains("expcet"), "{e}");
        let p = write(
            &d,
            "j.toml",
            "kind = \"interaction\"\n[[case]]\nid = \"a\"\nscenario = \"nowhere\"\nexpect = \"land\"\n",
        );
        let e = load_ablation(&p).unwrap_err().to_string();
        assert!(e.contains("j.toml:4:12: field `scenario`"), "{e}");
        let p = write(
            &d,
            "k.toml",
            "kind = \"interaction\"\n[[case]]\nid = \"a\"\nscenario = \"delivery\"\nexpect = \"land\"\nmax_hops = 3\n",
        );
        let e = load_ablation(&p).unwrap_err().to_string();
        assert!(
            e.contains("field `max_hops`") && e.contains("not a label"),
            "{e}"
        );
        assert!(
            load_ablations(&d)
                .unwrap_err()
                .to_string()
                .contains("missing ablation file")
        );
    }

    #[test]
    fn bench_table_stamp_is_a_utc_date() {
        let d = super::utc_now();
        assert_eq!(d.len(), "2026-12-12 20:28 UTC".len(), "{d}");
        assert!(d.starts_with("20") && d.ends_with(" UTC"), "{d}");
        assert!(super::machine().contains("cores"));
    }
}
