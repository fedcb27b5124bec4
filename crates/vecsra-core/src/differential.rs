//! Differential replay: every decision of a `--dump-programs` folder answered by two or more
//! engines, side by side (`vecsra-cli replay DIR --engines bundled,swipl`).
//!
//! A dump folder holds one standalone program per decision attempt (`decision_NNNN.pl`,
//! `decision_NNNN_attemptK.pl`): the rules the agent sent, the facts it emitted and the
//! `?- choose_action(...)` query (see `agent::Agent`'s `dump_dir`). Each engine gets every
//! program as a fresh `load` and answers its query, through the same pipe protocol the agent
//! uses ([`PipeReasoner::answers`]). A decision *agrees* when every engine gives the same first
//! answer (its bindings: for the agent, the action) and, with `models > 0`, the same number
//! of answers among the first `models` with the same bindings and the same models (literal
//! sets) in the same order. An engine that fails on a decision (an error or a timeout)
//! disagrees.
//!
//! Times per decision: the wall-clock time of the load and the query, and the query time the
//! engine reports itself (for the reference, which compiles the program at each query, that
//! includes the compilation).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use serde::Serialize;

use crate::agent::AGENT_FORALL;
use crate::error::CoreError;
use crate::reasoner::pipe::{Answers, EngineCommand, PipeReasoner};
use crate::reasoner::{ProgramSpec, QueryStatus, Reasoner};

/// One decision program of a dump folder.
#[derive(Clone, Debug)]
pub struct DecisionProgram {
    /// Its file name (`decision_0003.pl`).
    pub name: String,
    /// The program text without the query line.
    pub program: String,
    /// The query, without `?-` and the final full stop.
    pub query: String,
}

/// Reads the decision programs of a `--dump-programs` folder, in file-name order.
///
/// # Errors
/// The folder cannot be read or holds no `decision_*.pl`; a file has no `?- Query.` line.
pub fn read_dump_dir(dir: &Path) -> Result<Vec<DecisionProgram>, CoreError> {
    let entries = std::fs::read_dir(dir).map_err(|e| CoreError::DumpInvalid {
        path: dir.to_path_buf(),
        message: format!("cannot read the folder: {e}"),
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("decision_") && n.ends_with(".pl"))
        })
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(CoreError::DumpInvalid {
            path: dir.to_path_buf(),
            message: "no decision_*.pl file (write them with `vecsra-cli run --dump-programs DIR`)"
                .into(),
        });
    }
    files.iter().map(|f| read_decision(f)).collect()
}

/// Reads one decision program: everything but its last `?- Query.` line, and that query.
///
/// # Errors
/// The file cannot be read, or has no query line.
pub fn read_decision(path: &Path) -> Result<DecisionProgram, CoreError> {
    let text = std::fs::read_to_string(path).map_err(|e| CoreError::DumpInvalid {
        path: path.to_path_buf(),
        message: format!("cannot read: {e}"),
    })?;
    let (line_no, query_line) = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.trim_start().starts_with("?-"))
        .last()
        .ok_or_else(|| CoreError::DumpInvalid {
            path: path.to_path_buf(),
            message: "no `?- Query.` line".into(),
        })?;
    let q = query_line.trim().trim_start_matches("?-").trim();
    let q = q.strip_suffix('.').unwrap_or(q).trim();
    if q.is_empty() {
        return Err(CoreError::DumpInvalid {
            path: path.to_path_buf(),
            message: format!("line {}: the query is empty", line_no + 1),
        });
    }
    let program: String = text
        .lines()
        .enumerate()
        .filter(|(i, _)| *i != line_no)
        .map(|(_, l)| format!("{l}\n"))
        .collect();
    Ok(DecisionProgram {
        name: path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default(),
        program,
        query: q.to_string(),
    })
}

/// An engine of the replay: its label (`bundled`, `swipl`, a path) and how to start it.
#[derive(Clone, Debug)]
pub struct EngineSpec {
    /// The name shown in reports.
    pub label: String,
    /// How to start it.
    pub command: EngineCommand,
}

/// Options of a replay.
#[derive(Clone, Copy, Debug)]
pub struct ReplayOptions {
    /// Compare the first `models` answers with their models too (0: the first answer's
    /// bindings only).
    pub models: usize,
    /// Each engine's time limit per query.
    pub timeout: Duration,
}

/// What one engine gave on one decision.
#[derive(Clone, Debug, Serialize)]
pub struct EngineResult {
    /// The engine's label.
    pub engine: String,
    /// The first answer's bindings as `Var = text` joined by `, ` (`A = move_to(w1)`), or
    /// `no answer`.
    pub first: String,
    /// The answers' count (up to the number asked for).
    pub answers: usize,
    /// The models of the answers compared (with `models > 0`), each as sorted literals.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub models: Vec<Vec<String>>,
    /// How the search ended (`complete`, `timeout`, ...) or `error: ...`.
    pub status: String,
    /// Wall-clock time of the load and the query, milliseconds.
    pub wall_ms: f64,
    /// The query time the engine reports, milliseconds.
    pub engine_ms: f64,
    #[serde(skip)]
    bindings: Vec<std::collections::BTreeMap<String, String>>,
}

/// One decision replayed on every engine.
#[derive(Clone, Debug, Serialize)]
pub struct DecisionReplay {
    /// The file name.
    pub decision: String,
    /// Every engine gave the same first answer.
    pub first_agrees: bool,
    /// With `models > 0`: the same answers and models too.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub models_agree: Option<bool>,
    /// Per engine, in the order given.
    pub engines: Vec<EngineResult>,
}

impl DecisionReplay {
    /// The decision agrees on everything compared.
    pub fn agrees(&self) -> bool {
        self.first_agrees && self.models_agree.unwrap_or(true)
    }
}

/// One engine's totals over a replay.
#[derive(Clone, Debug, Serialize)]
pub struct EngineTotals {
    /// The engine's label.
    pub engine: String,
    /// Sum of the wall-clock times, milliseconds.
    pub wall_ms: f64,
    /// Median wall-clock time per decision, milliseconds.
    pub wall_ms_p50: f64,
    /// Sum of the engine-reported query times, milliseconds.
    pub engine_ms: f64,
    /// This engine's total wall-clock time over the first engine's.
    pub ratio_to_first: f64,
}

/// A whole replay.
#[derive(Clone, Debug, Serialize)]
pub struct ReplayReport {
    /// The engines, in the order given.
    pub engines: Vec<String>,
    /// How many answers with models were compared per decision (0: first answers only).
    pub models: usize,
    /// The decisions replayed.
    pub decisions: usize,
    /// How many disagree.
    pub disagreements: usize,
    /// Per engine.
    pub totals: Vec<EngineTotals>,
    /// Per decision, in file-name order.
    pub per_decision: Vec<DecisionReplay>,
}

/// Replays `programs` on every engine of `engines` (at least two). `progress` is called after
/// each decision with the number done so far.
///
/// # Errors
/// Fewer than two engines; an engine that cannot be started. A failure on one decision is a
/// disagreement, not an error.
pub fn replay(
    programs: &[DecisionProgram],
    engines: &[EngineSpec],
    opts: ReplayOptions,
    progress: &mut dyn FnMut(usize),
) -> Result<ReplayReport, CoreError> {
    if engines.len() < 2 {
        return Err(CoreError::EngineUnavailable {
            message: "a differential replay needs at least two engines (e.g. bundled,swipl)".into(),
        });
    }
    let mut reasoners = engines
        .iter()
        .map(|e| PipeReasoner::new(e.command.clone()))
        .collect::<Result<Vec<_>, _>>()?;
    let mut per_decision = Vec::with_capacity(programs.len());
    for (i, p) in programs.iter().enumerate() {
        let mut results = Vec::with_capacity(engines.len());
        for (e, r) in engines.iter().zip(reasoners.iter_mut()) {
            results.push(answer_one(r, &e.label, p, opts));
        }
        let first = &results[0];
        let first_agrees = results
            .iter()
            .all(|r| !r.status.starts_with("error") && r.first == first.first);
        let models_agree = (opts.models > 0).then(|| {
            results.iter().all(|r| {
                !r.status.starts_with("error")
                    && r.bindings == first.bindings
                    && r.models == first.models
            })
        });
        per_decision.push(DecisionReplay {
            decision: p.name.clone(),
            first_agrees,
            models_agree,
            engines: results,
        });
        progress(i + 1);
    }
    let totals = engines
        .iter()
        .enumerate()
        .map(|(k, e)| {
            let mut walls: Vec<f64> = per_decision.iter().map(|d| d.engines[k].wall_ms).collect();
            let wall_ms = walls.iter().sum();
            walls.sort_by(f64::total_cmp);
            EngineTotals {
                engine: e.label.clone(),
                wall_ms,
                wall_ms_p50: walls.get(walls.len() / 2).copied().unwrap_or(0.0),
                engine_ms: per_decision.iter().map(|d| d.engines[k].engine_ms).sum(),
                ratio_to_first: 0.0,
            }
        })
        .collect::<Vec<_>>();
    let base = totals[0].wall_ms;
    let totals = totals
        .into_iter()
        .map(|mut t| {
            t.ratio_to_first = if base > 0.0 { t.wall_ms / base } else { 0.0 };
            t
        })
        .collect();
    Ok(ReplayReport {
        engines: engines.iter().map(|e| e.label.clone()).collect(),
        models: opts.models,
        decisions: per_decision.len(),
        disagreements: per_decision.iter().filter(|d| !d.agrees()).count(),
        totals,
        per_decision,
    })
}

/// One engine on one decision; a failure is reported in the result (and the engine is
/// restarted lazily by its next request).
fn answer_one(
    r: &mut PipeReasoner,
    label: &str,
    p: &DecisionProgram,
    opts: ReplayOptions,
) -> EngineResult {
    let t0 = Instant::now();
    let spec = ProgramSpec {
        name: "replay".into(),
        text: p.program.clone(),
        dynamic: Vec::new(),
        forall: AGENT_FORALL,
    };
    let asked = opts.models.max(1) as u64;
    let got = r
        .load(&spec)
        .and_then(|_| r.answers("replay", &p.query, asked, opts.models > 0, opts.timeout));
    let wall_ms = t0.elapsed().as_secs_f64() * 1e3;
    match got {
        Ok(a) => result_of(label, a, wall_ms),
        Err(e) => EngineResult {
            engine: label.to_string(),
            first: String::new(),
            answers: 0,
            models: Vec::new(),
            status: format!("error: {e}"),
            wall_ms,
            engine_ms: 0.0,
            bindings: Vec::new(),
        },
    }
}

fn result_of(label: &str, a: Answers, wall_ms: f64) -> EngineResult {
    let first = match a.bindings.first() {
        None => "no answer".to_string(),
        Some(b) if b.is_empty() => "yes".to_string(),
        Some(b) => b
            .iter()
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", "),
    };
    let status = match a.status {
        QueryStatus::Complete => "complete",
        QueryStatus::Timeout => "timeout",
        QueryStatus::Limit => "limit",
        QueryStatus::Cancelled => "cancelled",
    };
    EngineResult {
        engine: label.to_string(),
        first,
        answers: a.bindings.len(),
        models: a.models,
        status: status.to_string(),
        wall_ms,
        engine_ms: a.engine_ms,
        bindings: a.bindings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_decision_file_splits_into_program_and_query() {
        let dir = std::env::temp_dir().join(format!("vecsra-diff-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("decision_0001.pl");
        std::fs::write(&f, "% c\np(a).\n\n?- p(X).\n").unwrap();
        let d = read_decision(&f).unwrap();
        assert_eq!(d.query, "p(X)");
        assert_eq!(d.program, "% c\np(a).\n\n");
        std::fs::write(dir.join("decision_0002.pl"), "p(a).\n").unwrap();
        let err = read_dump_dir(&dir).unwrap_err().to_string();
        assert!(
            err.contains("decision_0002.pl") && err.contains("no `?- Query.`"),
            "{err}"
        );
        let empty = dir.join("empty");
        std::fs::create_dir_all(&empty).unwrap();
        assert!(
            read_dump_dir(&empty)
                .unwrap_err()
                .to_string()
                .contains("no decision_")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
