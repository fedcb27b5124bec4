//! The decision record (docs/architecture.md, "A decision, step by step", step 6).
//!
//! Every decision of a mission becomes one [`DecisionRecord`]: the facts sent (in full for the
//! first decision, then as a hash plus a line diff against the previous decision), the query,
//! each slicing attempt, the answer, the justification tree, the one-line reason, per-stage
//! wall timings (observe / emit / slice / reason / act), the outcome and the simulated time.
//! A [`MissionReport`] closes the mission. Both are plain serde types, so a recorder (JSON
//! lines, or the MCAP channels of issue 7) can write them as they are; nothing here knows a
//! file format.
//!
//! To rebuild the full fact text of decision `k`: start from decision 1's `facts.text` (its
//! lines), then for each later decision remove its `removed` lines and append its `added`
//! lines; the line *set* equals the set the decision used and `facts.hash` is the FNV-1a hash
//! of that decision's full text (lines in emission order, each ending in `\n`).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::env::{Command, Outcome, Report, Violation};
use crate::reasoner::QueryStatus;
use crate::slice::SliceLevel;

/// 64-bit FNV-1a hash (stable across platforms and runs; [`crate::env::Fnv1a`]).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    crate::env::Fnv1a::of(bytes)
}

/// The facts of a decision.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FactsRecord {
    /// FNV-1a hash of the full fact text, as 16 hex digits.
    pub hash: String,
    /// Number of facts.
    pub count: usize,
    /// The full text (first decision only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub text: Option<String>,
    /// Lines new since the previous decision, in emission order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub added: Vec<String>,
    /// Lines gone since the previous decision, in their previous order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub removed: Vec<String>,
}

impl FactsRecord {
    /// The record of `text` given the previous decision's text (`None` for the first).
    pub fn new(text: &str, previous: Option<&str>) -> FactsRecord {
        let hash = format!("{:016x}", fnv1a(text.as_bytes()));
        let count = text.lines().count();
        match previous {
            None => FactsRecord {
                hash,
                count,
                text: Some(text.to_string()),
                added: vec![],
                removed: vec![],
            },
            Some(prev) => {
                let old: std::collections::HashSet<&str> = prev.lines().collect();
                let new: std::collections::HashSet<&str> = text.lines().collect();
                FactsRecord {
                    hash,
                    count,
                    text: None,
                    added: text
                        .lines()
                        .filter(|l| !old.contains(l))
                        .map(str::to_string)
                        .collect(),
                    removed: prev
                        .lines()
                        .filter(|l| !new.contains(l))
                        .map(str::to_string)
                        .collect(),
                }
            }
        }
    }
}

/// One query attempt of a decision (sliced, widened or full).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttemptRecord {
    /// What the attempt saw.
    pub level: SliceLevel,
    /// The engine program asked (`slice` or `full`).
    pub program: String,
    /// Facts the attempt's program held.
    pub facts: usize,
    /// Predicates whose facts were sent (the changed ones).
    pub preds_sent: usize,
    /// How the search ended.
    pub status: QueryStatus,
    /// True when it found an action.
    pub found: bool,
    /// Wall time of the facts request, milliseconds.
    pub facts_ms: f64,
    /// Wall time of the query request, milliseconds.
    pub query_ms: f64,
    /// What the engine reported for the query, milliseconds.
    pub engine_ms: f64,
}

/// Slicing of one decision.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SliceRecord {
    /// False with `--no-slice`.
    pub enabled: bool,
    /// Clauses of the rule slice / of the whole knowledge base.
    pub rules: [usize; 2],
    /// Facts emitted before slicing.
    pub facts_total: usize,
    /// The attempts, in order; the last one decided.
    pub attempts: Vec<AttemptRecord>,
}

/// The answer of a decision.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AnswerRecord {
    /// The chosen action term, e.g. `move_to(w_pickup)`.
    pub action: String,
    /// Every query variable's binding as text.
    pub bindings: BTreeMap<String, String>,
    /// Solver steps, when reported.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<u64>,
}

/// Wall-clock time per stage of a decision, milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StageTimings {
    /// Observing the world.
    pub observe_ms: f64,
    /// Emitting the facts and the query.
    pub emit_ms: f64,
    /// Selecting the facts of each attempt.
    pub slice_ms: f64,
    /// Talking to the engine (facts and queries of all attempts).
    pub reason_ms: f64,
    /// Executing the command (wall time of the simulation).
    pub act_ms: f64,
    /// What the engine reported for its queries.
    pub engine_ms: f64,
}

/// What came of a decision.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DecisionOutcome {
    /// The action became a command and ran.
    Acted {
        /// The command.
        command: Command,
        /// What happened.
        outcome: Outcome,
    },
    /// The knowledge base answered `done`: the mission is complete.
    Done,
    /// The knowledge base answered `infeasible(Why)`: the goal cannot be reached.
    Infeasible {
        /// `Why`, written canonically.
        reason: String,
    },
    /// No action was legal; the drone held a safe state (`held`, when airborne).
    NoLegalPlan {
        /// The safe-state command executed, if any.
        held: Option<Command>,
    },
    /// The engine died or hung; the drone held a safe state while it was restarted.
    EngineFailure {
        /// The error, rendered.
        error: String,
        /// The safe-state command executed, if any.
        held: Option<Command>,
        /// True when the engine came back.
        restarted: bool,
    },
    /// A failure that is not the engine's (an action that does not parse, a
    /// `--dump-programs` write) ended the mission after a safe hold.
    Aborted {
        /// The error, rendered.
        error: String,
        /// The safe-state command executed, if any.
        held: Option<Command>,
    },
}

/// One decision of a mission.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecisionRecord {
    /// 1-based decision number.
    pub step: u32,
    /// Simulated time when the decision was made.
    pub sim_time_s: f64,
    /// Simulated time after its action.
    pub sim_time_after_s: f64,
    /// The query asked.
    pub query: String,
    /// The facts emitted.
    pub facts: FactsRecord,
    /// The slicing attempts.
    pub slice: SliceRecord,
    /// The answer, when there was one.
    pub answer: Option<AnswerRecord>,
    /// The justification tree (written in the compact form `[text, marks, children]`).
    pub justification: Option<crate::reasoner::Tree>,
    /// The `--human` justification, when it was asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub human: Option<String>,
    /// A one-line reason for the action.
    pub reason: String,
    /// Per-stage wall timings.
    pub timings: StageTimings,
    /// What came of it.
    pub outcome: DecisionOutcome,
    /// Simulated seconds that passed while the decision was made (`--reasoning-latency`;
    /// between `sim_time_s` and the start of the action).
    #[serde(default)]
    pub latency_s: f64,
}

impl DecisionRecord {
    /// The action's text, or a description of what happened instead.
    pub fn action_text(&self) -> String {
        match (&self.answer, &self.outcome) {
            (Some(a), _) => a.action.clone(),
            (None, DecisionOutcome::NoLegalPlan { .. }) => "(no legal plan)".into(),
            (None, DecisionOutcome::Aborted { .. }) => "(aborted)".into(),
            (None, DecisionOutcome::EngineFailure { .. }) => "(engine failure)".into(),
            (None, _) => "(none)".into(),
        }
    }
}

/// How a mission ended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "end", rename_all = "snake_case")]
pub enum EndReason {
    /// The knowledge base answered `done`.
    Complete,
    /// The knowledge base answered `infeasible(Why)`: it derived that no correct plan
    /// reaches the goal, reported it and landed.
    Infeasible {
        /// `Why`, written canonically.
        reason: String,
    },
    /// No action was legal.
    NoLegalPlan {
        /// Why, as justification lines (of `not choose_action(..)`), when available.
        justification: Vec<String>,
    },
    /// The mission's decision limit was reached.
    DecisionLimit,
    /// The mission's simulated-time limit was reached.
    TimeLimit,
    /// The engine failed and could not be restarted.
    EngineFailed {
        /// The error, rendered.
        error: String,
    },
    /// The run was stopped on request after a given decision (`explain`).
    Stopped,
    /// A decision failed for a reason other than the engine (a `--dump-programs` write
    /// failed, the knowledge base answered an action that does not parse): the drone held a
    /// safe state and the mission ended.
    Aborted {
        /// The error, rendered.
        error: String,
    },
}

impl EndReason {
    /// The end as one word, as `run --json` gives it in `end`: `complete`, `infeasible`,
    /// `no_legal_plan`, `decision_limit`, `time_limit`, `engine_failed`, `stopped`,
    /// `aborted`.
    pub fn tag(&self) -> &'static str {
        match self {
            EndReason::Complete => "complete",
            EndReason::Infeasible { .. } => "infeasible",
            EndReason::NoLegalPlan { .. } => "no_legal_plan",
            EndReason::DecisionLimit => "decision_limit",
            EndReason::TimeLimit => "time_limit",
            EndReason::EngineFailed { .. } => "engine_failed",
            EndReason::Stopped => "stopped",
            EndReason::Aborted { .. } => "aborted",
        }
    }

    /// A short description.
    pub fn describe(&self) -> String {
        match self {
            EndReason::Complete => "mission complete".into(),
            EndReason::Infeasible { reason } => format!("infeasible: {reason}"),
            EndReason::NoLegalPlan { .. } => "no legal plan".into(),
            EndReason::DecisionLimit => "decision limit reached".into(),
            EndReason::TimeLimit => "simulated-time limit reached".into(),
            EndReason::EngineFailed { error } => format!("engine failed: {error}"),
            EndReason::Stopped => "stopped".into(),
            EndReason::Aborted { error } => format!("aborted after a safe hold: {error}"),
        }
    }
}

/// Percentiles of a sample, milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Percentiles {
    /// Median (nearest rank).
    pub p50: f64,
    /// 99th percentile (nearest rank).
    pub p99: f64,
    /// Mean.
    pub mean: f64,
    /// Maximum.
    pub max: f64,
}

impl Percentiles {
    /// Nearest-rank percentiles of `xs` (all zero when empty).
    pub fn of(xs: &[f64]) -> Percentiles {
        if xs.is_empty() {
            return Percentiles::default();
        }
        let mut v = xs.to_vec();
        v.sort_by(f64::total_cmp);
        let rank = |p: f64| {
            let r = (p / 100.0 * v.len() as f64).ceil() as usize;
            v[r.clamp(1, v.len()) - 1]
        };
        Percentiles {
            p50: rank(50.0),
            p99: rank(99.0),
            mean: v.iter().sum::<f64>() / v.len() as f64,
            max: v[v.len() - 1],
        }
    }
}

/// The end of a mission.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MissionReport {
    /// Scenario name.
    pub scenario: String,
    /// The seed.
    pub seed: u64,
    /// The goal term.
    pub goal: String,
    /// True when the mission completed with no safety violation.
    pub success: bool,
    /// How it ended.
    pub end: EndReason,
    /// The action terms executed, in order (safe-state holds included).
    pub actions: Vec<String>,
    /// Decisions made.
    pub decisions: u32,
    /// Simulated seconds at the end.
    pub sim_time_s: f64,
    /// Reasoning wall time per decision (all attempts), milliseconds.
    pub reasoning_ms: Percentiles,
    /// What the safety monitors saw.
    pub violations: Vec<Violation>,
    /// The findings reported.
    pub reports: Vec<Report>,
    /// Engine restarts.
    pub engine_restarts: u32,
    /// Decisions decided by a widened or full attempt.
    pub widened: u32,
    /// Decisions where the sliced and the full program chose differently (only checked
    /// with `AgentConfig::differential`).
    pub slice_mismatches: Vec<SliceMismatch>,
}

/// A decision where the sliced program chose another action than the full program.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SliceMismatch {
    /// The decision.
    pub step: u32,
    /// The sliced program's action.
    pub sliced: String,
    /// The full program's action.
    pub full: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_is_stable() {
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn facts_diff() {
        let a = FactsRecord::new("p(1).\nq(2).\n", None);
        assert_eq!(a.count, 2);
        assert!(a.text.is_some());
        let b = FactsRecord::new("q(2).\nr(3).\n", Some("p(1).\nq(2).\n"));
        assert_eq!(b.added, vec!["r(3)."]);
        assert_eq!(b.removed, vec!["p(1)."]);
        assert!(b.text.is_none());
    }

    #[test]
    fn nearest_rank_percentiles() {
        let p = Percentiles::of(&[5.0, 1.0, 3.0, 2.0, 4.0]);
        assert_eq!(p.p50, 3.0);
        assert_eq!(p.p99, 5.0);
        assert_eq!(p.max, 5.0);
        assert_eq!(Percentiles::of(&[]).p50, 0.0);
    }
}
