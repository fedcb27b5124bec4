//! The reasoner: the agent's view of an s(CASP) engine (docs/architecture.md, step 4;
//! docs/scasp-engine.md §5.6 and §6.6).
//!
//! A [`Reasoner`] loads a program once with its dynamic predicates, then, every control cycle,
//! replaces the facts of those predicates and asks one query with a timeout. Two backends:
//!
//! - [`pipe::PipeReasoner`] (the default): an engine child process speaking the JSON-lines
//!   protocol of docs/scasp-engine.md §5.6 over its stdin/stdout, driven by tokio. The bundled
//!   engine is started as `vecsra-cli engine --server` (the running binary re-executed) or as
//!   any `vecsra-scasp --server` binary.
//! - [`inproc::InProcReasoner`]: the engine library in the same process (benches).
//! - [`tcp::TcpReasoner`]: a remote `vecsra-scasp --listen` server over TCP (issue 9).
//!
//! Both only send the facts of predicates whose text changed since the previous cycle.

pub mod inproc;
pub mod pipe;
pub mod proto;
pub mod reply;
pub mod tcp;

pub use proto::{Forall, Mark, Status as QueryStatus, Tree};
pub use reply::{ReplyFault, ReplyLimits};

use std::collections::{BTreeMap, HashMap};
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use crate::error::CoreError;

/// Which fact texts a backend has already given the engine: the last text sent per program
/// and predicate, so that a cycle resends only the predicates that changed. The texts are
/// kept whole and compared byte for byte (a few tens of kilobytes per program; comparing is
/// faster than hashing them, and no collision can hide a change).
#[derive(Debug, Default)]
pub(crate) struct SentFacts(HashMap<String, HashMap<String, String>>);

/// The predicates of one change that differ from what was last sent, to record once the
/// engine has taken them ([`SentFacts::record`]).
pub(crate) struct FactChange<'a> {
    program: String,
    /// `(predicate, text)` pairs to send, in the caller's order.
    pub changed: Vec<&'a (String, String)>,
}

impl SentFacts {
    /// The entries of `facts` for `program` whose text differs from the last one sent.
    pub(crate) fn change<'a>(
        &self,
        program: &str,
        facts: &'a [(String, String)],
    ) -> FactChange<'a> {
        let sent = self.0.get(program);
        let changed = facts
            .iter()
            .filter(|(pred, text)| {
                sent.and_then(|m| m.get(pred.as_str()))
                    .is_none_or(|old| old != text)
            })
            .collect();
        FactChange {
            program: program.to_string(),
            changed,
        }
    }

    /// Notes that the engine took `change`.
    pub(crate) fn record(&mut self, change: FactChange<'_>) {
        let sent = self.0.entry(change.program).or_default();
        for (pred, text) in change.changed {
            match sent.get_mut(pred.as_str()) {
                Some(old) => old.clone_from(text),
                None => {
                    sent.insert(pred.clone(), text.clone());
                }
            }
        }
    }

    /// Forgets what was sent for `program` (it was loaded again).
    pub(crate) fn forget(&mut self, program: &str) {
        self.0.remove(program);
    }

    /// Forgets everything (a new engine process).
    pub(crate) fn clear(&mut self) {
        self.0.clear();
    }

    /// Everything last sent, per program, programs and predicates in name order (to restore
    /// a new engine connection).
    pub(crate) fn sorted(&self) -> Vec<(&String, Vec<(&String, &String)>)> {
        let mut progs: Vec<_> = self
            .0
            .iter()
            .map(|(prog, preds)| {
                let mut v: Vec<(&String, &String)> = preds.iter().collect();
                v.sort();
                (prog, v)
            })
            .collect();
        progs.sort();
        progs
    }
}

/// The `replace` list and the `text` of a `facts` request (docs/scasp-engine.md §5.6) that sets
/// the given predicates to the given fact texts: the texts concatenated, each ended by a
/// newline.
pub(crate) fn facts_request_parts<'a>(
    preds: impl IntoIterator<Item = (&'a String, &'a String)>,
) -> (Vec<&'a String>, String) {
    let mut replace = Vec::new();
    let mut text = String::new();
    for (pred, t) in preds {
        replace.push(pred);
        text.push_str(t);
        if !t.is_empty() && !t.ends_with('\n') {
            text.push('\n');
        }
    }
    (replace, text)
}

/// A program to load: its name, text and dynamic predicates (`name/arity`).
#[derive(Clone, Debug)]
pub struct ProgramSpec {
    /// The name later requests use (e.g. `slice`, `full`).
    pub name: String,
    /// The program text (rules; the facts come per cycle).
    pub text: String,
    /// Predicates whose facts change every cycle, e.g. `at/2`.
    pub dynamic: Vec<String>,
    /// The forall algorithm the program's queries run with (docs/scasp-engine.md §3.6).
    pub forall: Forall,
}

impl ProgramSpec {
    /// Program `name` of `text` with the `dynamic` predicates, under the default forall.
    pub fn new(name: &str, text: &str, dynamic: &[&str]) -> ProgramSpec {
        ProgramSpec {
            name: name.into(),
            text: text.into(),
            dynamic: dynamic.iter().map(|d| d.to_string()).collect(),
            forall: Forall::default(),
        }
    }
}

/// What a load reported.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct LoadInfo {
    /// Warnings as text (`undefined_predicate member/2`, ...).
    pub warnings: Vec<String>,
    /// Compile time reported by the engine, milliseconds.
    pub compile_ms: f64,
}

/// Options of one query.
#[derive(Clone, Debug)]
pub struct QueryOptions {
    /// Engine-side time limit; the answer status is `timeout` when it is hit.
    pub timeout: Duration,
    /// Ask for the `--human` rendering of the justification too.
    pub human: bool,
}

impl Default for QueryOptions {
    fn default() -> Self {
        QueryOptions {
            timeout: Duration::from_millis(2000),
            human: false,
        }
    }
}

/// One answer of a query.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Answer {
    /// Each query variable's binding as printed text, e.g. `A` → `move_to(w1)`.
    pub bindings: BTreeMap<String, String>,
    /// The justification tree (read from the compact form `[text, marks, children]`).
    pub tree: Option<Tree>,
    /// The `--human` justification text, when asked for.
    pub human: Option<String>,
    /// Solver steps, when reported.
    pub steps: Option<u64>,
}

/// The result of one query.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct QueryResult {
    /// How the search ended.
    pub status: QueryStatus,
    /// The first answer, if any.
    pub answer: Option<Answer>,
    /// Time the engine reports for the query, milliseconds.
    pub engine_ms: f64,
}

/// Wall-clock timings of one reasoning cycle, milliseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ReasonTimings {
    /// Sending the facts (and waiting for the acknowledgement).
    pub facts_ms: f64,
    /// Sending the query and receiving the answer.
    pub query_ms: f64,
    /// What the engine itself reports for the query.
    pub engine_ms: f64,
    /// How many fact predicates were sent (the changed ones).
    pub preds_sent: usize,
}

/// One reasoning cycle: the result and its timings.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Decided {
    /// The query's result.
    pub result: QueryResult,
    /// Timings.
    pub timings: ReasonTimings,
}

impl Decided {
    /// `result` of a decision that began at `t0`, whose facts (`preds_sent` predicates)
    /// were in at `t1` and whose answer came now.
    pub(crate) fn timed(
        result: QueryResult,
        t0: Instant,
        t1: Instant,
        preds_sent: usize,
    ) -> Decided {
        let t2 = Instant::now();
        Decided {
            timings: ReasonTimings {
                facts_ms: ms(t1 - t0),
                query_ms: ms(t2 - t1),
                engine_ms: result.engine_ms,
                preds_sent,
            },
            result,
        }
    }
}

/// An s(CASP) engine as the agent uses it.
pub trait Reasoner {
    /// A short name of the backend, e.g. `pipe:/path/to/vecsra-cli` or `inproc`.
    fn backend(&self) -> String;

    /// Loads (or replaces) a program. Programs stay loaded across [`Reasoner::restart`].
    ///
    /// # Errors
    /// Engine failures and load errors.
    fn load(&mut self, program: &ProgramSpec) -> Result<LoadInfo, CoreError>;

    /// Replaces the facts of the given dynamic predicates of `program`: each entry is an
    /// indicator and the facts' text (clauses ending in `.`, one per line; empty for none).
    /// Returns how many predicates were actually sent (unchanged ones are skipped).
    ///
    /// # Errors
    /// Engine failures.
    fn replace_facts(
        &mut self,
        program: &str,
        facts: &[(String, String)],
    ) -> Result<usize, CoreError>;

    /// Asks `query` (one or more literals, no `?-`), first answer only.
    ///
    /// # Errors
    /// Engine failures and query errors (a timeout is a [`QueryStatus`], not an error).
    fn query(
        &mut self,
        program: &str,
        query: &str,
        opts: &QueryOptions,
    ) -> Result<QueryResult, CoreError>;

    /// Replaces the facts, then asks the query, with timings.
    ///
    /// # Errors
    /// As [`Reasoner::replace_facts`] and [`Reasoner::query`].
    fn decide(
        &mut self,
        program: &str,
        facts: &[(String, String)],
        query: &str,
        opts: &QueryOptions,
    ) -> Result<Decided, CoreError> {
        let t0 = Instant::now();
        let preds_sent = self.replace_facts(program, facts)?;
        let t1 = Instant::now();
        let result = self.query(program, query, opts)?;
        Ok(Decided::timed(result, t0, t1, preds_sent))
    }

    /// Restarts the engine and reloads every program (facts are resent on the next cycle).
    ///
    /// # Errors
    /// When the engine cannot be started or a program no longer loads.
    fn restart(&mut self) -> Result<(), CoreError>;
}

/// A duration in milliseconds.
pub fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1000.0
}

/// The lines of a justification tree, indented three spaces per level ([`Tree::lines`]).
pub fn tree_lines(tree: &Tree) -> Vec<String> {
    tree.lines()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sent_facts_resends_only_changed_predicates_per_program() {
        let f = |p: &str, t: &str| (p.to_string(), t.to_string());
        let names = |c: &FactChange<'_>| -> Vec<String> {
            c.changed.iter().map(|(p, _)| p.clone()).collect()
        };
        let mut sent = SentFacts::default();
        let v1 = vec![f("at/2", "at(a,1).\n"), f("p/0", "")];
        let c = sent.change("slice", &v1);
        assert_eq!(names(&c), ["at/2", "p/0"]);
        sent.record(c);
        assert!(sent.change("slice", &v1).changed.is_empty());
        // another program has its own record
        assert_eq!(names(&sent.change("full", &v1)), ["at/2", "p/0"]);
        // one byte differs: only that predicate
        let v2 = vec![f("at/2", "at(a,2).\n"), f("p/0", "")];
        let c = sent.change("slice", &v2);
        assert_eq!(names(&c), ["at/2"]);
        // not recorded (the engine refused it): still to send
        assert_eq!(names(&sent.change("slice", &v2)), ["at/2"]);
        sent.record(sent.change("slice", &v2));
        assert!(sent.change("slice", &v2).changed.is_empty());
        sent.forget("slice");
        assert_eq!(names(&sent.change("slice", &v2)), ["at/2", "p/0"]);
    }
}
