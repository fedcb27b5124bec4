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
//! All three send only the facts that changed since the previous cycle, as deltas against
//! the engine's fact version with the checksum they leave (docs/protocol.md §2.1; whole
//! predicates to an engine that reports no checksums), and send every predicate whole again
//! when the engine refuses a delta.

pub mod inproc;
pub mod pipe;
pub mod proto;
pub mod reply;
pub mod tcp;

pub use proto::{Forall, Mark, Status as QueryStatus, Tree};
pub use reply::{ReplyFault, ReplyLimits};

use std::collections::{BTreeMap, HashMap, HashSet};
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use crate::error::CoreError;
use proto::{Checksum, FactsResp, LoadResp};

/// Which facts a backend has already given the engine, per program: the last text sent per
/// predicate, and the engine's fact version when its tables are known to hold exactly
/// those facts (docs/protocol.md §2.1). A cycle then sends only the facts that changed, as
/// `remove` and `add` lists against that version with the checksum the tables must have
/// afterwards ([`FactChange`]); an engine that does not report checksums (the reference
/// s(CASP)'s driver) gets the changed predicates whole, as before. The texts are kept whole
/// and compared byte for byte first (a few tens of kilobytes per program; comparing is
/// faster than hashing them, and no collision can hide a change).
#[derive(Debug, Default)]
pub(crate) struct SentFacts(HashMap<String, ProgramFacts>, Whole, Capable);

/// The engine's last `load` reported a checksum: it takes fact deltas and `tree_depth`
/// (docs/protocol.md §2.1, §3).
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct Capable(pub bool);

/// Every predicate sent whole at every change, changed or not (the reference the fact
/// deltas are tested against).
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct Whole(pub bool);

/// What one program's engine tables hold, as far as the client knows.
#[derive(Debug, Default)]
struct ProgramFacts {
    /// The last text sent per predicate.
    texts: HashMap<String, String>,
    /// The checksum of `texts` (of every fact line).
    checksum: Checksum,
    /// The engine's version whose tables are exactly `texts` (their checksum agreed).
    synced: Option<u64>,
    /// The next change replaces every predicate given, changed or not (after a refused
    /// delta: the engine's tables drifted from `texts`).
    resync: bool,
}

/// One change to send: the predicates that differ from what was last sent, and how they
/// are sent (whole, or as fact deltas against a version), to record once the engine has
/// taken them ([`SentFacts::record`]).
pub(crate) struct FactChange<'a> {
    program: String,
    /// `(predicate, text)` pairs that changed, in the caller's order.
    pub changed: Vec<&'a (String, String)>,
    /// Predicates sent whole (`replace`) and their texts, concatenated.
    pub replace: Vec<&'a String>,
    pub text: String,
    /// Fact deltas of the other changed predicates: lines deleted, then lines appended.
    pub remove: String,
    pub add: String,
    /// The version the deltas are against (none: the change replaces whole predicates).
    pub base: Option<u64>,
    /// The checksum of everything sent once this change is in.
    pub checksum: Checksum,
}

/// The fact lines of a predicate text (one clause per line, blank lines skipped).
fn fact_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines().filter(|l| !l.trim().is_empty())
}

/// How predicate text `old` becomes `new` by deleting facts and appending facts, the table
/// order kept exact (the engine deletes every copy of a fact, then appends): the longest
/// prefix of the facts that stay, in order, stays; every other old fact is deleted and
/// every new fact after that prefix appended. `None` when either text repeats a fact (a
/// delete would take every copy) or the delta is no smaller than `new` itself.
fn line_delta<'t>(old: &'t str, new: &'t str) -> Option<(Vec<&'t str>, Vec<&'t str>)> {
    let o: Vec<&str> = fact_lines(old).collect();
    let n: Vec<&str> = fact_lines(new).collect();
    let nset: HashSet<&str> = n.iter().copied().collect();
    let oset: HashSet<&str> = o.iter().copied().collect();
    if nset.len() != n.len() || oset.len() != o.len() {
        return None;
    }
    let mut kept = 0;
    // a fact that stays but is out of place: every later one is deleted and appended again
    let mut broken = false;
    let mut removes = Vec::new();
    for l in &o {
        if !broken && kept < n.len() && *l == n[kept] {
            kept += 1;
        } else {
            broken |= nset.contains(l);
            removes.push(*l);
        }
    }
    let adds: Vec<&str> = n[kept..].to_vec();
    (removes.len() + adds.len() < n.len().max(1)).then_some((removes, adds))
}

impl SentFacts {
    /// The change that brings `program`'s engine tables from what was last sent to `facts`.
    pub(crate) fn change<'a>(
        &self,
        program: &str,
        facts: &'a [(String, String)],
    ) -> FactChange<'a> {
        let sent = self.0.get(program);
        let resync = self.1.0 || sent.is_some_and(|p| p.resync);
        let old_text = |pred: &str| -> &str {
            sent.and_then(|m| m.texts.get(pred))
                .map_or("", String::as_str)
        };
        let changed: Vec<&(String, String)> = facts
            .iter()
            .filter(|(pred, text)| {
                resync
                    || sent
                        .and_then(|m| m.texts.get(pred.as_str()))
                        .is_none_or(|old| old != text)
            })
            .collect();
        let base = sent.and_then(|p| p.synced).filter(|_| !resync);
        let mut checksum = sent.map_or(Checksum::EMPTY, |p| p.checksum);
        let mut c = FactChange {
            program: program.to_string(),
            changed: Vec::new(),
            replace: Vec::new(),
            text: String::new(),
            remove: String::new(),
            add: String::new(),
            base,
            checksum,
        };
        for pair in &changed {
            let (pred, new) = *pair;
            let old = old_text(pred);
            for l in fact_lines(old) {
                checksum = checksum.without(l);
            }
            for l in fact_lines(new) {
                checksum = checksum.with(l);
            }
            match base.and_then(|_| line_delta(old, new)) {
                Some((removes, adds)) => {
                    for l in removes {
                        c.remove.push_str(l);
                        c.remove.push('\n');
                    }
                    for l in adds {
                        c.add.push_str(l);
                        c.add.push('\n');
                    }
                }
                None => {
                    c.replace.push(pred);
                    c.text.push_str(new);
                    if !new.is_empty() && !new.ends_with('\n') {
                        c.text.push('\n');
                    }
                }
            }
        }
        c.changed = changed;
        c.checksum = checksum;
        c
    }

    /// Notes that the engine took `change`, answering `resp` (its version and, from an
    /// engine that reports one, the checksum of its tables).
    pub(crate) fn record(&mut self, change: FactChange<'_>, resp: &FactsResp) {
        let sent = self.0.entry(change.program).or_default();
        for (pred, text) in change.changed {
            match sent.texts.get_mut(pred.as_str()) {
                Some(old) => old.clone_from(text),
                None => {
                    sent.texts.insert(pred.clone(), text.clone());
                }
            }
        }
        sent.checksum = change.checksum;
        sent.resync = false;
        sent.synced = (resp.checksum == Some(change.checksum)).then_some(resp.version);
    }

    /// Sends every predicate whole at every change (`whole`), or only the facts that
    /// changed (the default).
    pub(crate) fn set_whole(&mut self, whole: bool) {
        self.1 = Whole(whole);
    }

    /// True when the engine takes the protocol's newer fields (`base`, `checksum`,
    /// `tree_depth`): its last `load` reported a checksum.
    pub(crate) fn capable(&self) -> bool {
        self.2.0
    }

    /// True when the next change of `program` is sent as fact deltas.
    pub(crate) fn sends_deltas(&self, program: &str) -> bool {
        !self.1.0
            && self
                .0
                .get(program)
                .is_some_and(|p| p.synced.is_some() && !p.resync)
    }

    /// Notes a (re)load of `program`: its tables hold the load's own facts (`resp`), and
    /// nothing that was sent.
    pub(crate) fn loaded(&mut self, program: &str, resp: &LoadResp) {
        self.2 = Capable(resp.checksum.is_some());
        let p = ProgramFacts {
            synced: (resp.checksum == Some(Checksum::EMPTY)).then_some(resp.version),
            ..ProgramFacts::default()
        };
        self.0.insert(program.to_string(), p);
    }

    /// The engine refused a change against what this client believed it held: the next
    /// change sends every predicate whole.
    pub(crate) fn drifted(&mut self, program: &str) {
        let p = self.0.entry(program.to_string()).or_default();
        p.synced = None;
        p.resync = true;
    }

    /// Forgets the engine's versions (a new connection restored the facts whole): the next
    /// change sends the changed predicates whole, which syncs again.
    pub(crate) fn unsync_all(&mut self) {
        for p in self.0.values_mut() {
            p.synced = None;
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
    /// a new engine connection); programs that were sent nothing are left out.
    pub(crate) fn sorted(&self) -> Vec<(&String, Vec<(&String, &String)>)> {
        let mut progs: Vec<_> = self
            .0
            .iter()
            .filter(|(_, p)| !p.texts.is_empty())
            .map(|(prog, p)| {
                let mut v: Vec<(&String, &String)> = p.texts.iter().collect();
                v.sort();
                (prog, v)
            })
            .collect();
        progs.sort();
        progs
    }
}

impl FactChange<'_> {
    /// The `facts` request of this change (`None` when nothing changed).
    pub(crate) fn request(&self) -> Option<proto::Request<'_>> {
        if self.changed.is_empty() {
            return None;
        }
        let opt = |s: &str| (!s.is_empty()).then(|| std::borrow::Cow::Owned(s.to_string()));
        Some(proto::Request::Facts(proto::FactsReq {
            name: std::borrow::Cow::Borrowed(&self.program),
            replace: self
                .replace
                .iter()
                .map(|p| std::borrow::Cow::Borrowed(p.as_str()))
                .collect(),
            text: (!self.replace.is_empty()).then(|| std::borrow::Cow::Borrowed(&*self.text)),
            add: opt(&self.add),
            remove: opt(&self.remove),
            base: self.base,
            checksum: self.base.map(|_| self.checksum),
        }))
    }

    /// True when it sends fact deltas against a version.
    pub(crate) fn is_delta(&self) -> bool {
        self.base.is_some()
    }

    /// The fact lines it sends: those of the replaced predicates, removed and added.
    pub(crate) fn lines(&self) -> usize {
        [&self.text, &self.remove, &self.add]
            .iter()
            .map(|t| fact_lines(t).count())
            .sum()
    }
}

/// True when `e` is the engine refusing a fact delta because its tables are not what the
/// client believed (`version_mismatch`, `checksum_mismatch`): the client sends the facts
/// whole and goes on.
pub(crate) fn is_drift(e: &CoreError) -> bool {
    matches!(e, CoreError::EngineRequest { kind, .. }
        if kind == "version_mismatch" || kind == "checksum_mismatch")
}

/// The `replace` list and the `text` of a `facts` request (docs/protocol.md §2) that sets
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

/// How much of the justification tree a query brings back.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TreeNeed {
    /// The whole tree (the decision record's justification: `explain`, MCAP, report).
    #[default]
    Full,
    /// Only its top [`REASON_DEPTH`] levels, what [`crate::agent::one_line_reason`] reads:
    /// the engine leaves the rest out of its answer (`tree_depth`, docs/protocol.md §3) when
    /// it can; the tree is cut here otherwise.
    Reason,
}

/// The levels below the root of the tree that [`crate::agent::one_line_reason`] reads
/// (the `choose_action` node, its `suggest` child, two levels of the decomposition and
/// whether the second has children).
pub const REASON_DEPTH: u32 = 5;

/// Options of one query.
#[derive(Clone, Debug)]
pub struct QueryOptions {
    /// Engine-side time limit; the answer status is `timeout` when it is hit.
    pub timeout: Duration,
    /// Ask for the `--human` rendering of the justification too.
    pub human: bool,
    /// How much of the tree to bring back.
    pub tree: TreeNeed,
}

impl Default for QueryOptions {
    fn default() -> Self {
        QueryOptions {
            timeout: Duration::from_millis(2000),
            human: false,
            tree: TreeNeed::Full,
        }
    }
}

/// `tree` without its nodes more than `depth` levels below its root.
pub fn cut_tree(tree: &mut Tree, depth: u32) {
    let mut stack = vec![(tree, depth)];
    while let Some((t, d)) = stack.pop() {
        if d == 0 {
            t.children.clear();
        } else {
            stack.extend(t.children.iter_mut().map(|c| (c, d - 1)));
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
    /// The solver's own time to the first answer, when the engine reports it
    /// (docs/protocol.md §2: without the fact version's build and the answer's encoding).
    #[serde(default)]
    pub solve_ms: Option<f64>,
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
    use proptest::prelude::*;

    fn resp(version: u64, checksum: Option<Checksum>) -> FactsResp {
        FactsResp {
            facts: 0,
            version,
            checksum,
        }
    }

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
        sent.record(c, &resp(1, None));
        assert!(sent.change("slice", &v1).changed.is_empty());
        // another program has its own record
        assert_eq!(names(&sent.change("full", &v1)), ["at/2", "p/0"]);
        // one byte differs: only that predicate
        let v2 = vec![f("at/2", "at(a,2).\n"), f("p/0", "")];
        let c = sent.change("slice", &v2);
        assert_eq!(names(&c), ["at/2"]);
        // an engine without checksums: whole predicates
        assert!(!c.is_delta());
        // not recorded (the engine refused it): still to send
        assert_eq!(names(&sent.change("slice", &v2)), ["at/2"]);
        sent.record(sent.change("slice", &v2), &resp(2, None));
        assert!(sent.change("slice", &v2).changed.is_empty());
        sent.forget("slice");
        assert_eq!(names(&sent.change("slice", &v2)), ["at/2", "p/0"]);
    }

    /// What the engine does with a change (docs/protocol.md §2.1): `replace`, then every
    /// copy of each `remove` line deleted, then `add` appended.
    fn engine_apply(
        tables: &mut BTreeMap<String, Vec<String>>,
        facts: &[(String, String)],
        c: &FactChange<'_>,
    ) {
        for p in &c.replace {
            let text = &facts.iter().find(|(q, _)| q == *p).unwrap().1;
            tables.insert(
                p.to_string(),
                fact_lines(text).map(str::to_string).collect(),
            );
        }
        let pred_of = |l: &str| -> String {
            let name = l.split('(').next().unwrap();
            facts
                .iter()
                .map(|(p, _)| p.clone())
                .find(|p| p.split('/').next() == Some(name))
                .unwrap()
        };
        for l in fact_lines(&c.remove) {
            tables.entry(pred_of(l)).or_default().retain(|x| x != l);
        }
        for l in fact_lines(&c.add) {
            tables.entry(pred_of(l)).or_default().push(l.to_string());
        }
    }

    fn checksum_of(tables: &BTreeMap<String, Vec<String>>) -> Checksum {
        tables
            .values()
            .flatten()
            .fold(Checksum::EMPTY, |c, l| c.with(l))
    }

    fn text_of(name: &str, v: &[u8]) -> String {
        let mut seen = HashSet::new();
        v.iter()
            .map(|x| format!("{name}({x})."))
            .filter(|l| seen.insert(l.clone()))
            .map(|l| l + "\n")
            .collect()
    }

    proptest! {
        /// Every change of a synced program, sent as deltas, leaves the engine's tables
        /// exactly the new texts, in order, with the checksum the client computed.
        #[test]
        fn deltas_leave_the_tables_exactly_as_sent(
            steps in proptest::collection::vec(
                (proptest::collection::vec(0u8..12, 0..10), proptest::collection::vec(0u8..6, 0..5)),
                1..8,
            ),
        ) {
            let mut sent = SentFacts::default();
            let load = LoadResp { version: 0, checksum: Some(Checksum::EMPTY), ..Default::default() };
            sent.loaded("k", &load);
            let mut tables: BTreeMap<String, Vec<String>> = BTreeMap::new();
            let mut version = 0;
            for (a, b) in steps {
                let facts = vec![
                    ("at/1".to_string(), text_of("at", &a)),
                    ("on/1".to_string(), text_of("on", &b)),
                ];
                let c = sent.change("k", &facts);
                prop_assert!(c.changed.is_empty() || c.is_delta());
                engine_apply(&mut tables, &facts, &c);
                for (p, t) in &facts {
                    let want: Vec<String> = fact_lines(t).map(str::to_string).collect();
                    let have = tables.get(p).cloned().unwrap_or_default();
                    prop_assert_eq!(have, want);
                }
                prop_assert_eq!(checksum_of(&tables), c.checksum);
                if !c.changed.is_empty() {
                    version += 1;
                    let r = resp(version, Some(checksum_of(&tables)));
                    sent.record(c, &r);
                }
                prop_assert!(sent.sends_deltas("k"));
            }
        }
    }

    #[test]
    fn a_small_change_is_a_delta_and_drift_resends_everything() {
        let f = |p: &str, t: &str| (p.to_string(), t.to_string());
        let mut sent = SentFacts::default();
        sent.loaded(
            "k",
            &LoadResp {
                version: 0,
                checksum: Some(Checksum::EMPTY),
                ..Default::default()
            },
        );
        let many: String = (0..20).map(|i| format!("at(o{i}).\n")).collect();
        let v1 = vec![f("at/1", &many), f("now/1", "now(1).\n")];
        let c = sent.change("k", &v1);
        // everything is new: whole predicates, against version 0
        assert_eq!(c.replace.len(), 2);
        assert_eq!(c.base, Some(0));
        let sum = c.checksum;
        assert_eq!(sum, Checksum::of_lines(&format!("{many}now(1).\n")));
        sent.record(c, &resp(1, Some(sum)));
        // the last fact of `at/1` changes: one line out, one in
        let many2 = many.replace("at(o19).", "at(o99).");
        let v2 = vec![f("at/1", &many2), f("now/1", "now(1).\n")];
        let c = sent.change("k", &v2);
        assert!(c.replace.is_empty());
        assert_eq!(
            (c.remove.as_str(), c.add.as_str()),
            ("at(o19).\n", "at(o99).\n")
        );
        assert_eq!(c.base, Some(1));
        // a checksum the engine did not confirm: no deltas until a full send
        let sum2 = c.checksum;
        sent.record(c, &resp(2, Some(Checksum(sum2.0 ^ 1))));
        assert!(!sent.sends_deltas("k"));
        sent.drifted("k");
        let c = sent.change("k", &v2);
        assert_eq!(c.replace.len(), 2, "every predicate, changed or not");
        assert_eq!(c.base, None);
        sent.record(c, &resp(3, Some(sum2)));
        assert!(sent.sends_deltas("k"));
    }
}
