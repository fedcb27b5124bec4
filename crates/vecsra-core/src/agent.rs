//! The decision loop (docs/architecture.md, "A decision, step by step"): observe → emit → slice →
//! reason → act → record, within the mission's limits.
//!
//! [`Agent::new`] loads the knowledge base into a [`Reasoner`] once: the rule slice as program
//! `slice` and the whole knowledge base as program `full` (only `full` with slicing off), each
//! with its dynamic predicates. [`Agent::run`] then flies the mission. Each decision:
//!
//! 1. observes the world and emits the facts and the `choose_action(A, State, Goal)` query
//!    ([`crate::facts`]);
//! 2. classifies the facts by use ([`crate::slice::RuleSlice::fact_uses`]: facts no kept
//!    rule can use are never sent, facts a negation or constraint can use always are),
//!    tries the query on the sliced facts (radius around the drone), widens the radius when
//!    no action is found, and finally asks the full program with every fact
//!    ([`crate::slice::SliceLevel::ladder`]);
//! 3. turns the answer into a command ([`crate::memory::parse_action`]) and executes it, or
//!    stops on `done`;
//! 4. records the outcome in memory and emits a [`DecisionRecord`].
//!
//! When no action is legal the drone holds a safe state (hovers when airborne, stays put when
//! landed) and the mission ends with "no legal plan", justified by the engine's proof of
//! `not choose_action(A, State, Goal)`. When the engine dies, hangs, sends a reply past its
//! bounds or refuses a request, the drone holds a safe state, the engine is restarted once
//! for that failure, and the mission goes on; a failed restart, or a failure past the
//! restart budget, ends the mission (docs/reliability.md §2.4).

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::env::{Command, Environment, Mission, Observation};
use crate::error::{CoreError, KbDiagnostic};
use crate::facts::{FactSet, dynamic_predicates, emit_facts, query_text};
use crate::kb::KnowledgeBase;
use crate::memory::{Action, Memory, action_term, parse_action};
use crate::reasoner::{
    Forall, ProgramSpec, QueryOptions, QueryStatus, Reasoner, Tree, TreeNeed, ms, tree_lines,
};
use crate::record::{
    AnswerRecord, AttemptRecord, DecisionOutcome, DecisionRecord, EndReason, FactsRecord,
    MissionReport, Percentiles, SliceMismatch, SliceRecord, StageTimings,
};
use crate::slice::{FactSlicer, PredKey, RuleSlice, SliceLevel};

/// The forall algorithm (docs/scasp-engine.md §3.6) of every program the agent loads: the sound
/// `prev`, as the design recommends for VECSR-A (see [`Forall`]).
pub const AGENT_FORALL: Forall = Forall::Prev;

/// Engine program holding the rule slice.
pub const SLICE_PROGRAM: &str = "slice";
/// Engine program holding the whole knowledge base.
pub const FULL_PROGRAM: &str = "full";

/// How the agent runs.
#[derive(Clone, Debug)]
pub struct AgentConfig {
    /// Slice rules and facts (`--no-slice` turns it off).
    pub slicing: bool,
    /// First radius of the fact slice, metres (mission parameter `slice_radius_m` wins).
    pub slice_radius_m: f64,
    /// Engine time limit per query.
    pub query_timeout: Duration,
    /// Ask for `--human` justifications too.
    pub human: bool,
    /// Write each attempt's exact program and query here (`--dump-programs`).
    pub dump_dir: Option<PathBuf>,
    /// Stop after this decision (used by `explain`).
    pub stop_after: Option<u32>,
    /// Seconds of a safe-state hover.
    pub safe_hover_s: f64,
    /// Engine restarts allowed per mission (one per failure).
    pub max_restarts: u32,
    /// Differential check: ask every sliced decision on the full program with every fact
    /// too, and report each difference in the chosen action.
    pub differential: bool,
    /// How much simulated time passes while a decision is being made (`--reasoning-latency`).
    pub reasoning_latency: ReasoningLatency,
    /// Whether each decision's record keeps its whole justification tree
    /// ([`TreeNeed::Full`], the default: `explain`, MCAP and the report read it) or only
    /// its one-line reason ([`TreeNeed::Reason`]: the engine sends the top of the tree
    /// alone, and the record's `justification` is empty).
    pub trees: TreeNeed,
}

/// How much simulated time passes while the agent decides: the drone hovers (or stays
/// landed) on its last observation while the world moves on, as it would in flight.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReasoningLatency {
    /// The same fixed time every decision, on every engine and host: deterministic. The
    /// default is zero (the world waits for the reasoner).
    Fixed(Duration),
    /// The wall time the decision took (observe, emit, slice and reason): a slow engine
    /// costs mission time. Not deterministic.
    Measured,
}

impl Default for ReasoningLatency {
    fn default() -> Self {
        ReasoningLatency::Fixed(Duration::ZERO)
    }
}

impl ReasoningLatency {
    /// The simulated seconds a decision that took `wall` costs.
    pub fn seconds(self, wall: Duration) -> f64 {
        match self {
            ReasoningLatency::Fixed(d) => d.as_secs_f64(),
            ReasoningLatency::Measured => wall.as_secs_f64(),
        }
    }

    /// `measured`, or the fixed time in milliseconds (`0`, `1300`).
    pub fn label(self) -> String {
        match self {
            ReasoningLatency::Fixed(d) => d.as_millis().to_string(),
            ReasoningLatency::Measured => "measured".into(),
        }
    }
}

impl Default for AgentConfig {
    fn default() -> Self {
        AgentConfig {
            slicing: true,
            slice_radius_m: 40.0,
            query_timeout: Duration::from_secs(5),
            human: false,
            dump_dir: None,
            stop_after: None,
            safe_hover_s: 2.0,
            max_restarts: 3,
            differential: false,
            reasoning_latency: ReasoningLatency::default(),
            trees: TreeNeed::Full,
        }
    }
}

/// The agent: a knowledge base loaded into a reasoner.
pub struct Agent<'r> {
    reasoner: &'r mut dyn Reasoner,
    slice: Arc<RuleSlice>,
    full: Arc<RuleSlice>,
    slice_dynamic: Vec<String>,
    full_dynamic: Vec<String>,
    config: AgentConfig,
    /// Warnings the engine reported at load.
    pub load_warnings: Vec<String>,
    mismatches: Vec<SliceMismatch>,
    /// The knowledge base, for the goal-directed slice made when the goal is known.
    kb: KnowledgeBase,
}

/// The report of a mission that never flew because its engine failed before the first
/// decision (while loading the programs): the drone is where it started, which is the
/// safe state, and the report says why ([`EndReason::EngineFailed`]).
pub fn engine_failed_before_flight(env: &dyn Environment, error: &CoreError) -> MissionReport {
    let mission = env.mission();
    let violations = env.safety_report();
    MissionReport {
        scenario: mission.name.clone(),
        seed: mission.seed,
        goal: mission.goal.clone(),
        success: false,
        end: EndReason::EngineFailed {
            error: error.to_string(),
        },
        actions: Vec::new(),
        decisions: 0,
        sim_time_s: env.sim_time(),
        reasoning_ms: Percentiles::of(&[]),
        violations,
        reports: env.reports(),
        engine_restarts: 0,
        widened: 0,
        slice_mismatches: Vec::new(),
    }
}

/// The diagnostics of a refused program `program` (the clauses `keep` of `kb`), placed in
/// the knowledge base's files.
fn kb_rejected(
    kb: &KnowledgeBase,
    keep: &[usize],
    program: &str,
    diagnostics: &[vecsra_proto::Diagnostic],
) -> CoreError {
    let diagnostics = diagnostics
        .iter()
        .filter(|d| d.severity.as_deref() != Some("warning"))
        .map(|d| {
            let placed = match (d.line, d.column) {
                (Some(l), Some(c)) if d.file.as_deref().is_none_or(|f| f == program) => {
                    kb.locate(keep, l as usize, c as usize)
                }
                _ => None,
            };
            match placed {
                Some((file, line, column)) => KbDiagnostic {
                    file: file.to_string(),
                    line,
                    column,
                    message: d.message.clone(),
                },
                None => KbDiagnostic {
                    file: d.file.clone().unwrap_or_else(|| program.to_string()),
                    line: d.line.unwrap_or(0) as usize,
                    column: d.column.unwrap_or(0) as usize,
                    message: d.message.clone(),
                },
            }
        })
        .collect();
    CoreError::KbRejected { diagnostics }
}

/// The query predicate, `choose_action/3`.
pub fn query_pred() -> PredKey {
    PredKey {
        name: crate::DECISION_PREDICATE.into(),
        arity: 3,
    }
}

impl<'r> Agent<'r> {
    /// Computes the slices (cached per knowledge base) and loads the programs. An engine
    /// that fails while loading is restarted, within [`AgentConfig::max_restarts`].
    ///
    /// # Errors
    /// [`CoreError::KbRejected`] when the engine refuses a program (its diagnostics placed
    /// in the knowledge base's files); the last engine failure when the restarts are spent.
    pub fn new(
        reasoner: &'r mut dyn Reasoner,
        kb: &KnowledgeBase,
        config: AgentConfig,
    ) -> Result<Agent<'r>, CoreError> {
        let dynamic: Vec<String> = dynamic_predicates().iter().map(|s| s.to_string()).collect();
        let slice = RuleSlice::cached(kb, &query_pred());
        let full = Arc::new(RuleSlice::full(kb, &query_pred()));
        let slice_dynamic = slice.dynamic_in_slice(&dynamic);
        let mut programs = Vec::new();
        if config.slicing {
            programs.push((
                &slice.keep,
                ProgramSpec {
                    name: SLICE_PROGRAM.into(),
                    text: slice.text.clone(),
                    dynamic: slice_dynamic.clone(),
                    forall: AGENT_FORALL,
                },
            ));
        }
        programs.push((
            &full.keep,
            ProgramSpec {
                name: FULL_PROGRAM.into(),
                text: full.text.clone(),
                dynamic: dynamic.clone(),
                forall: AGENT_FORALL,
            },
        ));
        let mut load_warnings = Vec::new();
        let mut restarts = 0;
        let mut i = 0;
        while i < programs.len() {
            let (keep, spec) = &programs[i];
            match reasoner.load(spec) {
                Ok(info) => {
                    load_warnings.extend(info.warnings);
                    i += 1;
                }
                Err(e) if e.is_engine_failure() && restarts < config.max_restarts => {
                    // `restart` reloads what had loaded; go on with the rest.
                    restarts += 1;
                    reasoner.restart()?;
                }
                Err(CoreError::EngineRequest { diagnostics, .. }) if !diagnostics.is_empty() => {
                    return Err(kb_rejected(kb, keep, &spec.name, &diagnostics));
                }
                Err(e) => return Err(e),
            }
        }
        load_warnings.sort();
        load_warnings.dedup();
        Ok(Agent {
            reasoner,
            slice,
            full,
            slice_dynamic,
            full_dynamic: dynamic,
            config,
            load_warnings,
            mismatches: Vec::new(),
            kb: kb.clone(),
        })
    }

    /// Replaces the rule slice by the goal-directed one of `goal`
    /// ([`RuleSlice::cached_goal`]) when it keeps fewer clauses: it is loaded as the slice
    /// program. A load that fails leaves the predicate-level slice in use (an engine
    /// failure is then met, and handled, by the first decision).
    fn slice_for_goal(&mut self, goal: &str) {
        if !self.config.slicing {
            return;
        }
        let q = format!("{}(A, S, {goal})", crate::DECISION_PREDICATE);
        let slice = RuleSlice::cached_goal(&self.kb, &query_pred(), &q);
        if slice.keep.len() >= self.slice.keep.len() {
            return;
        }
        let slice_dynamic = slice.dynamic_in_slice(&self.full_dynamic);
        let spec = ProgramSpec {
            name: SLICE_PROGRAM.into(),
            text: slice.text.clone(),
            dynamic: slice_dynamic.clone(),
            forall: AGENT_FORALL,
        };
        if self.reasoner.load(&spec).is_ok() {
            self.slice = slice;
            self.slice_dynamic = slice_dynamic;
        }
    }

    /// The rule slice in use.
    pub fn rule_slice(&self) -> &RuleSlice {
        &self.slice
    }

    /// Flies the mission in `env`; `observer` sees the world after every observation and
    /// every command, every decision's record, and the end.
    ///
    /// # Errors
    /// None so far: an engine failure is handled by a safe hold and a restart, and any other
    /// failure of a decision (an action term that does not parse, a `--dump-programs` write)
    /// by a safe hold and [`EndReason::Aborted`]. The `Result` is kept for the backends'
    /// sake.
    pub fn run(
        &mut self,
        env: &mut dyn Environment,
        observer: &mut dyn Observer,
    ) -> Result<MissionReport, CoreError> {
        let report = self.fly(env, observer)?;
        observer.on_end(&report);
        Ok(report)
    }

    /// The loop: observe → facts → decide → act → record, until one decision ends the
    /// mission or a limit is reached. Each turn's record is finished in one place (here) and
    /// the run ends in one place (the `break`).
    fn fly(
        &mut self,
        env: &mut dyn Environment,
        observer: &mut dyn Observer,
    ) -> Result<MissionReport, CoreError> {
        let mission = env.mission();
        self.slice_for_goal(&mission.goal);
        let mut run = RunState::default();
        let radius = mission
            .params
            .get("slice_radius_m")
            .copied()
            .unwrap_or(self.config.slice_radius_m);
        let end = loop {
            if let Some(limit) = self.limit_reached(&mission, env, run.decisions) {
                break limit;
            }
            run.decisions += 1;
            let (mut record, end) = self.turn(env, observer, &mission, radius, &mut run)?;
            record.sim_time_after_s = env.sim_time();
            run.reasoning.push(record.timings.reason_ms);
            observer.on_decision(&record);
            if let Some(end) = end {
                break end;
            }
        };
        let violations = env.safety_report();
        Ok(MissionReport {
            scenario: mission.name.clone(),
            seed: mission.seed,
            goal: mission.goal.clone(),
            success: end == EndReason::Complete && violations.is_empty(),
            end,
            actions: run.actions,
            decisions: run.decisions,
            sim_time_s: env.sim_time(),
            reasoning_ms: Percentiles::of(&run.reasoning),
            violations,
            reports: env.reports(),
            engine_restarts: run.restarts,
            widened: run.widened,
            slice_mismatches: std::mem::take(&mut self.mismatches),
        })
    }

    /// The decision, time or `stop_after` limit that ends the mission before decision
    /// `decisions + 1`, if any.
    fn limit_reached(
        &self,
        mission: &Mission,
        env: &dyn Environment,
        decisions: u32,
    ) -> Option<EndReason> {
        if decisions >= mission.max_decisions {
            Some(EndReason::DecisionLimit)
        } else if env.sim_time() >= mission.max_sim_s {
            Some(EndReason::TimeLimit)
        } else if self.config.stop_after.is_some_and(|k| decisions >= k) {
            Some(EndReason::Stopped)
        } else {
            None
        }
    }

    /// One turn: observe, emit the facts, decide (through the slicing ladder), act. Returns
    /// the decision's record (all but the time after it) and, when the turn ends the mission,
    /// why.
    fn turn(
        &mut self,
        env: &mut dyn Environment,
        observer: &mut dyn Observer,
        mission: &Mission,
        radius: f64,
        run: &mut RunState,
    ) -> Result<(DecisionRecord, Option<EndReason>), CoreError> {
        let step = run.decisions;
        let mut timings = StageTimings::default();

        let decision_start = Instant::now();
        let t = decision_start;
        let obs = env.observe();
        timings.observe_ms = ms(t.elapsed());
        observer.on_observe(env);
        run.memory.observe(&obs);

        let t = Instant::now();
        run.memory.observe(&obs);
        let facts = emit_facts(&obs, &run.memory, mission);
        let query = query_text(&obs, mission);
        let facts_text = facts.to_program_text();
        timings.emit_ms = ms(t.elapsed());
        let facts_record = FactsRecord::new(&facts_text, run.prev_facts.as_deref());
        run.prev_facts = Some(facts_text);

        let attempt = self.attempts(step, &obs, mission, &facts, &query, radius, &mut timings);
        // The world does not wait for the answer: the drone hovers on its last observation
        // while the decision takes its time (docs/architecture.md, "Time").
        let latency_s = env.pass_time(
            self.config
                .reasoning_latency
                .seconds(decision_start.elapsed()),
        );
        if latency_s > 0.0 {
            observer.on_step(env);
        }
        let mut record = DecisionRecord {
            step,
            sim_time_s: obs.time_s,
            sim_time_after_s: obs.time_s,
            query: query.clone(),
            facts: facts_record,
            slice: SliceRecord {
                enabled: self.config.slicing,
                rules: [self.slice.keep.len(), self.slice.total_clauses],
                facts_total: facts.len(),
                attempts: Vec::new(),
            },
            answer: None,
            justification: None,
            human: None,
            reason: String::new(),
            timings,
            outcome: DecisionOutcome::Done,
            latency_s,
        };
        let found = match attempt {
            // A refused `facts` or `query` mid-mission is handled as a failure too: the
            // programs loaded, so the engine is misbehaving (docs/reliability.md §2.4).
            Err(e) if e.is_engine_failure() || matches!(e, CoreError::EngineRequest { .. }) => {
                let held = self.hold(env, &obs, observer, run);
                run.restarts += 1;
                let restart = if run.restarts > self.config.max_restarts {
                    Err(e.to_string())
                } else {
                    self.reasoner.restart().map_err(|r| r.to_string())
                };
                record.reason = format!("engine failure: {e}");
                record.outcome = DecisionOutcome::EngineFailure {
                    error: e.to_string(),
                    held,
                    restarted: restart.is_ok(),
                };
                let end = restart.err().map(|error| EndReason::EngineFailed { error });
                return Ok((record, end));
            }
            // Not the engine (a `--dump-programs` write failed): hold a safe state and end
            // the mission with its report rather than mid-air with nothing.
            Err(e) => return Ok(self.abort(env, &obs, observer, run, record, e)),
            Ok(a) => a,
        };
        record.timings = found.timings;
        record.slice.attempts = found.attempts;
        if record.slice.attempts.len() > 1 && found.answer.is_some() {
            run.widened += 1;
        }

        let Some(mut answer) = found.answer else {
            // No legal action: hold a safe state and say why.
            let held = self.hold(env, &obs, observer, run);
            let justification = self.why_not(&query);
            record.reason = "no legal action".into();
            record.outcome = DecisionOutcome::NoLegalPlan { held };
            return Ok((record, Some(EndReason::NoLegalPlan { justification })));
        };
        let action_text = answer.bindings.get("A").cloned().unwrap_or_default();
        record.reason = one_line_reason(answer.tree.as_ref());
        record.justification = answer.tree.take();
        if self.config.trees == TreeNeed::Reason {
            // the top of the tree only: not a justification to keep
            record.justification = None;
        }
        record.human = answer.human.take();
        record.answer = Some(AnswerRecord {
            action: action_text.clone(),
            bindings: answer.bindings.clone(),
            steps: answer.steps,
        });
        let action = match parse_action(&action_text) {
            Ok(a) => a,
            Err(e) => {
                let e = CoreError::BadAction {
                    action: action_text.clone(),
                    message: e.to_string(),
                };
                return Ok(self.abort(env, &obs, observer, run, record, e));
            }
        };
        match action {
            Action::Done => {
                record.outcome = DecisionOutcome::Done;
                Ok((record, Some(EndReason::Complete)))
            }
            Action::Infeasible(reason) => {
                record.outcome = DecisionOutcome::Infeasible {
                    reason: reason.clone(),
                };
                Ok((record, Some(EndReason::Infeasible { reason })))
            }
            Action::Command(cmd) => {
                let t = Instant::now();
                let outcome = env.execute(&cmd);
                record.timings.act_ms = ms(t.elapsed());
                observer.on_step(env);
                run.memory.record(&obs, &cmd, &outcome);
                run.actions.push(action_text);
                record.outcome = DecisionOutcome::Acted {
                    command: cmd,
                    outcome,
                };
                Ok((record, None))
            }
        }
    }

    /// Holds a safe state (see [`Agent::hold_safe_state`]), tells the observer the world
    /// moved and notes the command among the mission's actions.
    fn hold(
        &mut self,
        env: &mut dyn Environment,
        obs: &Observation,
        observer: &mut dyn Observer,
        run: &mut RunState,
    ) -> Option<Command> {
        let held = self.hold_safe_state(env, obs);
        if let Some(c) = &held {
            observer.on_step(env);
            run.actions.push(action_term(c));
        }
        held
    }

    /// Ends the mission on a failure that is not the engine's: a safe hold, the record of
    /// the decision with the error, and [`EndReason::Aborted`].
    fn abort(
        &mut self,
        env: &mut dyn Environment,
        obs: &Observation,
        observer: &mut dyn Observer,
        run: &mut RunState,
        mut record: DecisionRecord,
        e: CoreError,
    ) -> (DecisionRecord, Option<EndReason>) {
        let held = self.hold(env, obs, observer, run);
        record.reason = format!("aborted: {e}");
        record.outcome = DecisionOutcome::Aborted {
            error: e.to_string(),
            held,
        };
        (
            record,
            Some(EndReason::Aborted {
                error: e.to_string(),
            }),
        )
    }

    /// Hover when airborne; stay put when landed. Returns the command executed.
    fn hold_safe_state(&mut self, env: &mut dyn Environment, obs: &Observation) -> Option<Command> {
        if obs.drone.landed {
            return None;
        }
        let cmd = Command::Hover {
            seconds: self.config.safe_hover_s,
        };
        env.execute(&cmd);
        Some(cmd)
    }

    /// The justification of `not choose_action(..)` on the full program and facts.
    fn why_not(&mut self, query: &str) -> Vec<String> {
        let opts = QueryOptions {
            timeout: self.config.query_timeout,
            human: self.config.human,
            tree: TreeNeed::Full,
        };
        match self
            .reasoner
            .query(FULL_PROGRAM, &format!("not {query}"), &opts)
        {
            Ok(r) => match r.answer {
                Some(a) => match (a.human, a.tree) {
                    (Some(h), _) => h.lines().map(str::to_string).collect(),
                    (None, Some(t)) => tree_lines(&t),
                    (None, None) => vec![format!("not {query} holds")],
                },
                None => vec![format!(
                    "no action and no proof of `not {query}` ({:?})",
                    r.status
                )],
            },
            Err(e) => vec![format!("no justification: {e}")],
        }
    }

    /// Runs the slicing ladder for one decision.
    #[allow(clippy::too_many_arguments)]
    fn attempts(
        &mut self,
        step: u32,
        obs: &Observation,
        mission: &Mission,
        facts: &FactSet,
        query: &str,
        radius: f64,
        timings: &mut StageTimings,
    ) -> Result<Found, CoreError> {
        let levels = if self.config.slicing {
            SliceLevel::ladder(radius)
        } else {
            vec![SliceLevel::Full]
        };
        let opts = QueryOptions {
            timeout: self.config.query_timeout,
            human: self.config.human,
            tree: self.config.trees,
        };
        let t = Instant::now();
        let slicer = self.config.slicing.then(|| {
            (
                FactSlicer::new(obs, &mission.goal),
                self.slice.fact_uses(facts),
            )
        });
        timings.slice_ms += ms(t.elapsed());
        let mut attempts = Vec::new();
        let mut last_set: Option<usize> = None;
        for (i, level) in levels.iter().enumerate() {
            let t = Instant::now();
            let (program, preds, set) = match (level, &slicer) {
                (SliceLevel::Radius { .. }, Some((slicer, uses))) => {
                    let set = self.slice.slice_facts(facts, uses, slicer, *level);
                    (SLICE_PROGRAM, &self.slice_dynamic, set)
                }
                _ => (FULL_PROGRAM, &self.full_dynamic, facts.clone()),
            };
            // A widened attempt that sees exactly the facts of the previous one is skipped.
            if matches!(level, SliceLevel::Radius { .. }) && last_set == Some(set.len()) {
                timings.slice_ms += ms(t.elapsed());
                continue;
            }
            last_set = Some(set.len());
            let payload: Vec<(String, String)> = preds
                .iter()
                .map(|p| (p.clone(), set.predicate_text(p)))
                .collect();
            timings.slice_ms += ms(t.elapsed());
            if let Some(dir) = &self.config.dump_dir {
                let text = if program == SLICE_PROGRAM {
                    &self.slice.text
                } else {
                    &self.full.text
                };
                dump_program(
                    dir, step, i, mission, *level, program, text, &payload, query,
                )?;
            }
            let d = self.reasoner.decide(program, &payload, query, &opts)?;
            timings.reason_ms += d.timings.facts_ms + d.timings.query_ms;
            timings.engine_ms += d.timings.engine_ms;
            let found = d
                .result
                .answer
                .as_ref()
                .is_some_and(|a| a.bindings.contains_key("A"));
            attempts.push(AttemptRecord {
                level: *level,
                program: program.into(),
                facts: set.len(),
                preds_sent: d.timings.preds_sent,
                status: d.result.status,
                found,
                facts_ms: d.timings.facts_ms,
                query_ms: d.timings.query_ms,
                engine_ms: d.timings.engine_ms,
            });
            if found && self.config.differential && *level != SliceLevel::Full {
                let payload: Vec<(String, String)> = self
                    .full_dynamic
                    .iter()
                    .map(|p| (p.clone(), facts.predicate_text(p)))
                    .collect();
                let full = self.reasoner.decide(FULL_PROGRAM, &payload, query, &opts)?;
                let a = |r: &crate::reasoner::QueryResult| {
                    r.answer
                        .as_ref()
                        .and_then(|a| a.bindings.get("A").cloned())
                        .unwrap_or_else(|| "(no action)".into())
                };
                let (sliced, full) = (a(&d.result), a(&full.result));
                if sliced != full {
                    self.mismatches.push(SliceMismatch { step, sliced, full });
                }
            }
            if found {
                return Ok(Found {
                    answer: d.result.answer,
                    attempts,
                    timings: *timings,
                });
            }
            if d.result.status == QueryStatus::Complete || d.result.status == QueryStatus::Timeout {
                continue;
            }
        }
        Ok(Found {
            answer: None,
            attempts,
            timings: *timings,
        })
    }
}

/// What watches a mission as it flies (docs/architecture.md, "A decision, step by step"):
/// progress lines, the MCAP recorder, the evaluation. Every method has an empty default, so an
/// observer implements only what it needs. `()` observes nothing; [`OnDecision`] wraps a
/// closure over the records; a pair `(A, B)` is both.
pub trait Observer {
    /// The world was just observed (step 1), before the facts are emitted.
    fn on_observe(&mut self, _env: &mut dyn Environment) {}
    /// A command (the chosen action or a safe hold) has finished: the world moved.
    fn on_step(&mut self, _env: &mut dyn Environment) {}
    /// A decision is complete; its record is final.
    fn on_decision(&mut self, _record: &DecisionRecord) {}
    /// The mission ended with this report.
    fn on_end(&mut self, _report: &MissionReport) {}
}

impl Observer for () {}

/// An [`Observer`] that calls a closure with every decision record.
pub struct OnDecision<F: FnMut(&DecisionRecord)>(pub F);

impl<F: FnMut(&DecisionRecord)> Observer for OnDecision<F> {
    fn on_decision(&mut self, record: &DecisionRecord) {
        (self.0)(record);
    }
}

impl<A: Observer + ?Sized> Observer for &mut A {
    fn on_observe(&mut self, env: &mut dyn Environment) {
        (**self).on_observe(env);
    }
    fn on_step(&mut self, env: &mut dyn Environment) {
        (**self).on_step(env);
    }
    fn on_decision(&mut self, record: &DecisionRecord) {
        (**self).on_decision(record);
    }
    fn on_end(&mut self, report: &MissionReport) {
        (**self).on_end(report);
    }
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn on_observe(&mut self, env: &mut dyn Environment) {
        self.0.on_observe(env);
        self.1.on_observe(env);
    }
    fn on_step(&mut self, env: &mut dyn Environment) {
        self.0.on_step(env);
        self.1.on_step(env);
    }
    fn on_decision(&mut self, record: &DecisionRecord) {
        self.0.on_decision(record);
        self.1.on_decision(record);
    }
    fn on_end(&mut self, report: &MissionReport) {
        self.0.on_end(report);
        self.1.on_end(report);
    }
}

/// What a mission run carries from one turn to the next.
#[derive(Default)]
struct RunState {
    memory: Memory,
    prev_facts: Option<String>,
    actions: Vec<String>,
    reasoning: Vec<f64>,
    restarts: u32,
    widened: u32,
    decisions: u32,
}

struct Found {
    answer: Option<crate::reasoner::Answer>,
    attempts: Vec<AttemptRecord>,
    timings: StageTimings,
}

/// A one-line reason from a justification's structure: the literals that justified
/// `choose_action` in the tree, following the task decomposition under `suggest` (never the
/// wording of a rendering, which the knowledge base's `#pred` templates decide).
pub fn one_line_reason(tree: Option<&Tree>) -> String {
    let Some(tree) = tree else {
        return String::from("(no justification)");
    };
    // Find the choose_action node (depth first, no recursion) and describe its children
    // (one level under suggest).
    let Some(node) = tree
        .walk()
        .map(|(_, t)| t)
        .find(|t| t.label().starts_with("choose_action("))
    else {
        return String::from("(no choose_action node in the justification)");
    };
    let kids = &node.children;
    let Some(suggest) = kids.iter().find(|k| k.label().starts_with("suggest(")) else {
        // The fallback rule: any legal action.
        let legal = kids
            .iter()
            .map(Tree::label)
            .find(|t| t.starts_with("legal_action("))
            .unwrap_or_default();
        return shorten(&format!("no suggestion applies; {legal} holds"), 140);
    };
    // Follow the decomposition: at each level the first child that is itself justified by
    // further literals (a rule, not a fact), two levels down.
    let mut chain = Vec::new();
    let mut cur = suggest;
    for _ in 0..2 {
        match cur.children.iter().find(|k| !k.children.is_empty()) {
            Some(next) => {
                chain.push(next.label());
                cur = next;
            }
            None => break,
        }
    }
    let text = match chain.split_last() {
        None => "suggested, and legal".to_string(),
        Some((last, above)) => {
            let names: Vec<&str> = above
                .iter()
                .map(|t| t.split('(').next().unwrap_or(t))
                .collect();
            if names.is_empty() {
                format!("{last}, and legal")
            } else {
                format!("{} › {last}, and legal", names.join(" › "))
            }
        }
    };
    shorten(&text, 140)
}

fn shorten(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        s.to_string()
    } else {
        let mut t: String = s.chars().take(n - 1).collect();
        t.push('…');
        t
    }
}

#[allow(clippy::too_many_arguments)]
fn dump_program(
    dir: &std::path::Path,
    step: u32,
    attempt: usize,
    mission: &Mission,
    level: SliceLevel,
    program: &str,
    rules: &str,
    facts: &[(String, String)],
    query: &str,
) -> Result<(), CoreError> {
    let name = if attempt == 0 {
        format!("decision_{step:04}.pl")
    } else {
        format!("decision_{step:04}_attempt{}.pl", attempt + 1)
    };
    let path = dir.join(name);
    let mut out = String::new();
    out.push_str(&format!(
        "% vecsra decision {step}, attempt {}: scenario {}, seed {}, program `{program}`, \
         slice {level:?}\n% Replay with the reference s(CASP): scasp {}\n\n",
        attempt + 1,
        mission.name,
        mission.seed,
        path.file_name()
            .map(|f| f.to_string_lossy())
            .unwrap_or_default(),
    ));
    out.push_str(rules);
    out.push_str("\n% ---- facts ----\n");
    for (_, t) in facts {
        out.push_str(t);
    }
    out.push_str(&format!("\n?- {query}.\n"));
    std::fs::create_dir_all(dir)
        .and_then(|_| std::fs::write(&path, out))
        .map_err(|source| CoreError::Write { path, source })
}

#[cfg(test)]
mod loop_tests {
    //! The loop driven by a fake reasoner (scripted actions) in a fake world: no engine, no
    //! simulator.

    use super::*;
    use crate::env::{CommandResult, DroneState, Outcome, Report, Scene, Vec3, Violation};
    use crate::reasoner::{Answer, LoadInfo, QueryResult};

    /// Answers every `choose_action` query with the next scripted action (`None`: no
    /// answer), counting the queries.
    struct Scripted {
        actions: Vec<Option<&'static str>>,
        asked: usize,
    }

    impl Reasoner for Scripted {
        fn backend(&self) -> String {
            "scripted".into()
        }
        fn load(&mut self, _: &ProgramSpec) -> Result<LoadInfo, CoreError> {
            Ok(LoadInfo::default())
        }
        fn replace_facts(&mut self, _: &str, _: &[(String, String)]) -> Result<usize, CoreError> {
            Ok(0)
        }
        fn query(
            &mut self,
            _: &str,
            query: &str,
            _: &QueryOptions,
        ) -> Result<QueryResult, CoreError> {
            let next = if query.starts_with("not ") {
                None
            } else {
                let a = self.actions.get(self.asked).copied().flatten();
                self.asked += 1;
                a
            };
            Ok(QueryResult {
                status: QueryStatus::Complete,
                answer: next.map(|a| Answer {
                    bindings: [("A".to_string(), a.to_string())].into(),
                    tree: serde_json::from_value(serde_json::json!([
                        "query",
                        "",
                        [[
                            format!("choose_action({a},drone,g)"),
                            "",
                            [
                                [
                                    format!("suggest({a},drone,g)"),
                                    "",
                                    [["step_of(g)", "", [["fact", "", []]]]]
                                ],
                                [format!("legal_action({a},drone)"), "", []]
                            ]
                        ]]
                    ]))
                    .ok(),
                    human: None,
                    steps: Some(1),
                }),
                engine_ms: 0.0,
                solve_ms: None,
            })
        }
        fn restart(&mut self) -> Result<(), CoreError> {
            Ok(())
        }
    }

    /// A world where every command succeeds after one simulated second.
    #[derive(Default)]
    struct World {
        time: f64,
        landed: bool,
        executed: Vec<Command>,
        waited: Vec<f64>,
    }

    impl World {
        fn drone(&self) -> DroneState {
            DroneState {
                id: "drone".into(),
                position: Vec3::new(0.0, 0.0, if self.landed { 0.0 } else { 10.0 }),
                velocity: Vec3::new(0.0, 0.0, 0.0),
                yaw_deg: 0.0,
                altitude_m: if self.landed { 0.0 } else { 10.0 },
                clearance_below_m: 0.0,
                landed: self.landed,
                holding: None,
                at_waypoint: None,
            }
        }
    }

    impl Environment for World {
        fn mission(&self) -> Mission {
            Mission {
                name: "fake".into(),
                goal: "g".into(),
                seed: 1,
                max_decisions: 10,
                max_sim_s: 100.0,
                params: Default::default(),
            }
        }
        fn observe(&mut self) -> Observation {
            Observation {
                time_s: self.time,
                drone: self.drone(),
                waypoints: vec![],
                objects: vec![],
                zones: vec![],
                segments: vec![],
                roadmap: vec![],
                relations: vec![],
                events: vec![],
            }
        }
        fn execute(&mut self, c: &Command) -> Outcome {
            self.time += 1.0;
            self.landed = matches!(c, Command::Land);
            self.executed.push(c.clone());
            Outcome {
                duration_s: 1.0,
                result: CommandResult::Done,
                photo: None,
            }
        }
        fn scene(&self) -> Scene {
            Scene {
                time_s: self.time,
                entities: vec![],
                zones: vec![],
                waypoints: vec![],
                drone: self.drone(),
            }
        }
        fn sim_time(&self) -> f64 {
            self.time
        }
        fn safety_report(&self) -> Vec<Violation> {
            vec![]
        }
        fn reports(&self) -> Vec<Report> {
            vec![]
        }
        fn pass_time(&mut self, seconds: f64) -> f64 {
            if seconds > 0.0 {
                self.time += seconds;
                self.waited.push(seconds);
                seconds
            } else {
                0.0
            }
        }
    }

    /// Counts every hook in order.
    #[derive(Default)]
    struct Log(Vec<String>);

    impl Observer for Log {
        fn on_observe(&mut self, env: &mut dyn Environment) {
            self.0.push(format!("observe@{}", env.sim_time()));
        }
        fn on_step(&mut self, env: &mut dyn Environment) {
            self.0.push(format!("step@{}", env.sim_time()));
        }
        fn on_decision(&mut self, r: &DecisionRecord) {
            self.0
                .push(format!("decision {} {}", r.step, r.action_text()));
        }
        fn on_end(&mut self, r: &MissionReport) {
            self.0.push(format!("end {}", r.end.describe()));
        }
    }

    fn kb() -> KnowledgeBase {
        KnowledgeBase::from_sources(
            "fake",
            &[(
                "agent.pl",
                "choose_action(A, S, G) :- suggest(A, S, G).\nsuggest(land, _, _).\n",
            )],
        )
        .expect("kb")
    }

    #[test]
    fn the_loop_observes_decides_acts_and_tells_the_observer_in_order() {
        let mut r = Scripted {
            actions: vec![Some("hover(2)"), Some("land"), Some("done")],
            asked: 0,
        };
        let kb = kb();
        let config = AgentConfig {
            slicing: false,
            ..AgentConfig::default()
        };
        let mut agent = Agent::new(&mut r, &kb, config).unwrap();
        let mut world = World::default();
        let mut log = Log::default();
        let report = agent.run(&mut world, &mut log).unwrap();
        assert_eq!(report.end, EndReason::Complete);
        assert!(report.success);
        assert_eq!(report.actions, ["hover(2)", "land"]);
        assert_eq!(world.executed.len(), 2);
        assert_eq!(
            log.0,
            [
                "observe@0",
                "step@1",
                "decision 1 hover(2)",
                "observe@1",
                "step@2",
                "decision 2 land",
                "observe@2",
                "decision 3 done",
                "end mission complete",
            ]
        );
    }

    #[test]
    fn a_fixed_reasoning_latency_lets_the_world_move_before_each_action() {
        let mut r = Scripted {
            actions: vec![Some("hover(2)"), Some("land"), Some("done")],
            asked: 0,
        };
        let kb = kb();
        let config = AgentConfig {
            slicing: false,
            reasoning_latency: ReasoningLatency::Fixed(Duration::from_millis(1300)),
            ..AgentConfig::default()
        };
        let mut agent = Agent::new(&mut r, &kb, config).unwrap();
        let mut world = World::default();
        let mut log = Log::default();
        let mut latencies = Vec::new();
        let report = agent
            .run(
                &mut world,
                &mut (
                    &mut log,
                    OnDecision(|d: &DecisionRecord| latencies.push(d.latency_s)),
                ),
            )
            .unwrap();
        assert_eq!(report.end, EndReason::Complete);
        // Every decision, `done` included, cost 1.3 s of world time before its action.
        assert_eq!(world.waited, [1.3, 1.3, 1.3]);
        assert_eq!(latencies, [1.3, 1.3, 1.3]);
        assert!((report.sim_time_s - (3.0 * 1.3 + 2.0)).abs() < 1e-9);
        assert_eq!(
            log.0,
            [
                "observe@0",
                "step@1.3",
                "step@2.3",
                "decision 1 hover(2)",
                "observe@2.3",
                "step@3.5999999999999996",
                "step@4.6",
                "decision 2 land",
                "observe@4.6",
                "step@5.8999999999999995",
                "decision 3 done",
                "end mission complete",
            ]
        );
        assert_eq!(
            ReasoningLatency::Measured.seconds(Duration::from_millis(250)),
            0.25
        );
        // Measured: each decision costs its own (small, non-zero) wall time.
        let mut r = Scripted {
            actions: vec![Some("land"), Some("done")],
            asked: 0,
        };
        let config = AgentConfig {
            slicing: false,
            reasoning_latency: ReasoningLatency::Measured,
            ..AgentConfig::default()
        };
        let mut agent = Agent::new(&mut r, &kb, config).unwrap();
        let mut world = World::default();
        agent.run(&mut world, &mut ()).unwrap();
        assert_eq!(world.waited.len(), 2, "{:?}", world.waited);
        assert!(
            world.waited.iter().all(|&w| w > 0.0 && w < 5.0),
            "{:?}",
            world.waited
        );
        assert_eq!(
            ReasoningLatency::default().seconds(Duration::from_secs(9)),
            0.0
        );
    }

    #[test]
    fn no_answer_ends_the_mission_with_no_legal_plan_after_a_safe_hold() {
        let mut r = Scripted {
            actions: vec![Some("takeoff(10)"), None],
            asked: 0,
        };
        let kb = kb();
        let config = AgentConfig {
            slicing: false,
            ..AgentConfig::default()
        };
        let mut agent = Agent::new(&mut r, &kb, config).unwrap();
        let mut world = World {
            landed: true,
            ..World::default()
        };
        let mut log = Log::default();
        let report = agent.run(&mut world, &mut log).unwrap();
        assert!(
            matches!(report.end, EndReason::NoLegalPlan { .. }),
            "{:?}",
            report.end
        );
        assert!(!report.success);
        // takeoff, then the hover of the safe hold (the drone is airborne)
        assert_eq!(world.executed.len(), 2, "{:?}", world.executed);
        assert!(matches!(world.executed[1], Command::Hover { .. }));
        assert_eq!(
            log.0.last().map(String::as_str),
            Some("end no legal plan"),
            "{:?}",
            log.0
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reason_from_compact_tree() {
        let t: Tree = serde_json::from_str(
            r#"["query","",[["choose_action(move_to(w1),drone,deliver(p,t))","",[
                 ["suggest(move_to(w1),drone,deliver(p,t))","",[["airborne","",[]],
                   ["retrieve(p)","",[["hands_free","",[]]]]]],
                 ["legal_action(move_to(w1),drone)","",[]]]],
               ["o_nmr_check","",[]]]]"#,
        )
        .unwrap();
        assert_eq!(one_line_reason(Some(&t)), "retrieve(p), and legal");
        assert_eq!(one_line_reason(None), "(no justification)");
    }
}
