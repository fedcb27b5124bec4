//! The library API (docs/scasp-engine.md §6.7): [`Engine`] loads programs into immutable,
//! shareable [`Program`]s (`Send + Sync`, behind `Arc`); a [`Session`] runs queries and
//! yields [`Answer`]s that own their terms, with [`QueryLimits`] and a [`Status`] (the one
//! status type of the crate) that says why the search stopped.
//!
//! ```
//! use vecsra_scasp::api::{Engine, EngineOptions, QueryLimits};
//! let prog = Engine::new(EngineOptions::default())
//!     .load_str("kb", "p(a). p(b). q(X) :- p(X).", &[])
//!     .unwrap();
//! let mut answers = prog.session().query("q(X)", QueryLimits::default()).unwrap();
//! let a = answers.next().unwrap().unwrap();
//! assert_eq!(a.binding_text("X"), "a");
//! ```
//!
//! Dynamic predicates (docs/scasp-engine.md §6.6): predicates named at load may have their facts replaced with
//! [`Program::replace_facts`]; this returns a new program version. A program is a
//! [`DynProgram`]: the rules are compiled once, and a version only builds the clauses,
//! duals and tables of the new facts (`compile::region`). The load text's facts of a
//! dynamic predicate are its version-0 table, replaced like any other.

pub use crate::Status;
use crate::compile::code::{CompiledProgram, QueryTpl};
use crate::compile::compile_query;
use crate::dynamic::{DynProgram, FactsError, UnknownPolicy};
use crate::error::Diagnostic;
use crate::justify::{NodeKind, OwnedAnswer, answer_bytes_left, try_build_answer};
use crate::output::model::{Names, literal_text};
pub use crate::output::tree::TreeMode;
use crate::output::tree::{FilteredRef, filter_ref, node_literal, node_text, tree_text};
use crate::program::{NoFiles, parse_query};
pub use crate::solve::ForallAlgo;
use crate::solve::{Limits, Machine, MachineOptions};
use crate::syntax::ast::Term;
use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

/// Errors of the library API.
#[derive(Debug, thiserror::Error)]
pub enum ApiError {
    /// The program or query has errors (syntax, invalid directive, existence error).
    #[error("{}", .0.iter().map(|d| d.render()).collect::<Vec<_>>().join("\n"))]
    Diagnostics(Vec<Diagnostic>),
    /// `replace_facts` named a predicate not declared dynamic, or a clause that is not a
    /// fact of it.
    #[error("{0}")]
    BadFacts(String),
}

/// Options of an [`Engine`].
#[derive(Clone, Debug, Default)]
pub struct EngineOptions {
    /// The forall algorithm (`All` is the oracle's default; `Prev` is sound).
    pub forall: ForallAlgo,
    /// `--plaindual`.
    pub plain_dual: bool,
}

/// Loads programs.
#[derive(Clone, Debug, Default)]
pub struct Engine {
    opts: EngineOptions,
}

/// Per-query limits (docs/scasp-engine.md §3.12). `None` fields mean no limit.
#[derive(Clone, Debug, Default)]
pub struct QueryLimits {
    /// Stop after this many answers (`None` or `Some(0)`: all).
    pub max_answers: Option<usize>,
    /// Goal-expansion budget.
    pub max_steps: Option<u64>,
    /// Wall-clock budget.
    pub timeout: Option<Duration>,
    /// Heap cap in cells.
    pub max_cells: Option<usize>,
    /// Set to true from another thread to cancel.
    pub cancel: Option<Arc<AtomicBool>>,
    /// Append the NMR check (default true; `false` is `--no-nmr`).
    pub no_nmr: bool,
    /// Run the duals of fact predicates through their generic clauses (no ground probe,
    /// no first-argument skip), so that [`Answer::tree_text`] with `TreeMode::Long` equals
    /// the CLI's `--long` tree. Other outputs are the same either way.
    pub long_tree: bool,
    /// Dynamic consistency checking (`--dcc`, docs/scasp-engine.md §3.13): the denials are
    /// checked while solving, as soon as the literals they name are in the partial model.
    /// Same answers, fewer steps where a denial prunes; like the reference system's
    /// `--dcc`, meant for [`ForallAlgo::Prev`] (see [`EngineOptions::forall`]).
    pub dcc: bool,
    /// Largest integer arithmetic may build, in bits (`None`:
    /// [`crate::arith::MAX_INT_BITS`]); a larger result ends the query with
    /// [`Status::Limit`].
    pub max_int_bits: Option<u64>,
    /// Most term nodes one `findall/3` may collect (`None`:
    /// [`crate::solve::machine::DEFAULT_MAX_FINDALL_NODES`]); more end the query with
    /// [`Status::Limit`].
    pub max_findall_nodes: Option<usize>,
}

/// A loaded program: immutable, `Send + Sync`, shared behind `Arc`.
#[derive(Debug)]
pub struct Program {
    compiled: Arc<CompiledProgram>,
    dynp: DynProgram,
    opts: EngineOptions,
    /// Load warnings (undefined predicates ...).
    pub warnings: Vec<Diagnostic>,
}

impl Engine {
    /// An engine with options `opts`.
    pub fn new(opts: EngineOptions) -> Engine {
        Engine { opts }
    }

    /// Loads program text `src` named `name`; `dynamic` lists `name/arity` predicates whose
    /// facts may be replaced later.
    pub fn load_str(
        &self,
        name: &str,
        src: &str,
        dynamic: &[&str],
    ) -> Result<Arc<Program>, ApiError> {
        let mut dyns = Vec::new();
        for d in dynamic {
            d.rsplit_once('/')
                .and_then(|(n, a)| a.parse::<u32>().ok().map(|a| (n.to_string(), a)))
                .ok_or_else(|| ApiError::BadFacts(format!("bad predicate indicator `{d}`")))?;
            dyns.push(d.to_string());
        }
        let (mut dynp, warnings) = DynProgram::load_sources_with(
            &[(name.to_string(), src.to_string())],
            &dyns,
            UnknownPolicy::Warning,
            &NoFiles,
            self.opts.plain_dual,
        )
        .map_err(|d| ApiError::Diagnostics(d.into_iter().filter(Diagnostic::is_error).collect()))?;
        let compiled = dynp.snapshot().program.clone();
        Ok(Arc::new(Program {
            compiled,
            dynp,
            opts: self.opts.clone(),
            warnings,
        }))
    }
}

impl Program {
    /// The compiled program (an internal type, not part of the facade; hidden from the
    /// docs). Kept public for now: it is what keeps the compiled program's accessors and
    /// the symbol table's constants reachable; without it about 35 of them are dead code to
    /// sort out (docs/scasp-engine.md §6.7).
    #[doc(hidden)]
    pub fn compiled(&self) -> &Arc<CompiledProgram> {
        &self.compiled
    }

    /// The fact version (0 after load, +1 per replacement).
    pub fn version(&self) -> u64 {
        self.dynp.version()
    }

    /// A new version of the program whose facts of dynamic predicate `pred` (`name/arity`)
    /// are the facts in `text` (the rules are not compiled again).
    pub fn replace_facts(&self, pred: &str, text: &str) -> Result<Arc<Program>, ApiError> {
        self.replace_facts_of(&[(pred, text)])
    }

    /// [`Program::replace_facts`] for several predicates at once, `(name/arity, text)`
    /// each: one new version (one copy of the tables, one build), all or nothing.
    pub fn replace_facts_of(&self, items: &[(&str, &str)]) -> Result<Arc<Program>, ApiError> {
        let mut dynp = self.dynp.clone();
        for (pred, text) in items {
            dynp.replace_facts(pred, text).map_err(|e| match e {
                FactsError::Text(d) => ApiError::Diagnostics(d),
                e => ApiError::BadFacts(e.to_string()),
            })?;
        }
        let compiled = dynp.snapshot().program.clone();
        Ok(Arc::new(Program {
            compiled,
            dynp,
            opts: self.opts.clone(),
            warnings: self.warnings.clone(),
        }))
    }

    /// The checksum of the fact tables (docs/protocol.md §2.1, `vecsra_proto::Checksum`).
    pub fn checksum(&self) -> u64 {
        self.dynp.checksum()
    }

    /// A new version of the program by one atomic change, as the protocol's `facts`
    /// request makes it: the predicates of `replace` (`name/arity`) get the facts of
    /// `text`; then the facts of `remove` are deleted (every identical copy) and those of
    /// `add` appended. With `checksum`, the change is refused unless the tables have that
    /// checksum afterwards ([`ApiError::BadFacts`]).
    pub fn edit_facts(
        &self,
        replace: &[String],
        text: Option<&str>,
        remove: Option<&str>,
        add: Option<&str>,
        checksum: Option<u64>,
    ) -> Result<Arc<Program>, ApiError> {
        let mut dynp = self.dynp.clone();
        dynp.apply(&crate::dynamic::FactEdit {
            replace,
            text,
            add,
            remove,
            base: None,
            checksum,
        })
        .map_err(|e| match e {
            FactsError::Text(d) => ApiError::Diagnostics(d),
            e => ApiError::BadFacts(e.to_string()),
        })?;
        let compiled = dynp.snapshot().program.clone();
        Ok(Arc::new(Program {
            compiled,
            dynp,
            opts: self.opts.clone(),
            warnings: self.warnings.clone(),
        }))
    }

    /// [`Program::edit_facts`] made on `prog` itself: when `prog` is the only handle on its
    /// program (no other `Arc`, session or answer holds it), its tables are edited and the
    /// next version is made from the current one in place (docs/scasp-engine.md §6.6), the
    /// same program a copy would give; otherwise `prog` becomes the copy's new version. When
    /// the change fails, `prog` is as it was.
    pub fn edit_facts_in_place(
        prog: &mut Arc<Program>,
        replace: &[String],
        text: Option<&str>,
        remove: Option<&str>,
        add: Option<&str>,
        checksum: Option<u64>,
    ) -> Result<(), ApiError> {
        let Some(p) = Arc::get_mut(prog) else {
            *prog = prog.edit_facts(replace, text, remove, add, checksum)?;
            return Ok(());
        };
        // let go of the current version while the next one is made from it
        p.compiled = p.dynp.shared_base();
        let r = p.dynp.apply(&crate::dynamic::FactEdit {
            replace,
            text,
            add,
            remove,
            base: None,
            checksum,
        });
        p.compiled = p.dynp.snapshot().program.clone();
        r.map(|_| ()).map_err(|e| match e {
            FactsError::Text(d) => ApiError::Diagnostics(d),
            e => ApiError::BadFacts(e.to_string()),
        })
    }

    /// A session for queries.
    pub fn session(self: &Arc<Self>) -> Session {
        Session { prog: self.clone() }
    }
}

/// Runs queries against a program (one thread at a time; make one per thread).
#[derive(Debug, Clone)]
pub struct Session {
    prog: Arc<Program>,
}

impl Session {
    /// Starts query `text` (one or more literals, without `?-` and final period).
    pub fn query(&self, text: &str, limits: QueryLimits) -> Result<Answers, ApiError> {
        let q = parse_query("query", text).map_err(|d| ApiError::Diagnostics(vec![d]))?;
        let (qt, ext) = compile_query(&self.prog.compiled, &q, !limits.no_nmr, false)
            .map_err(|d| ApiError::Diagnostics(vec![d]))?;
        let prog = match ext {
            None => self.prog.compiled.clone(),
            Some(symbols) => Arc::new(CompiledProgram {
                symbols,
                ..(*self.prog.compiled).clone()
            }),
        };
        Ok(Answers::new(
            prog,
            Arc::new(qt),
            self.prog.opts.forall,
            limits,
        ))
    }

    /// Runs the program's own query (`?- Q.`), if it has one.
    pub fn program_query(&self, limits: QueryLimits) -> Option<Answers> {
        let q = self.prog.dynp.own_query()?;
        let (qt, ext) = compile_query(&self.prog.compiled, q, !limits.no_nmr, true).ok()?;
        let prog = match ext {
            None => self.prog.compiled.clone(),
            Some(symbols) => Arc::new(CompiledProgram {
                symbols,
                ..(*self.prog.compiled).clone()
            }),
        };
        Some(Answers::new(
            prog,
            Arc::new(qt),
            self.prog.opts.forall,
            limits,
        ))
    }
}

/// The answers of one query, in SLD order (an iterator).
pub struct Answers {
    machine: Machine,
    max: Option<usize>,
    n: usize,
    prog: Arc<CompiledProgram>,
    status: Option<Status>,
    /// How many times its counted bytes a kept answer takes until the caller drops it
    /// (`0`: answers are not kept, each is bounded alone; see [`Answers::keep_answers`]).
    keep_factor: u64,
    /// Bytes counted for the answers kept so far (with `keep_factor` above 0).
    kept: u64,
}

impl Answers {
    fn new(
        prog: Arc<CompiledProgram>,
        q: Arc<QueryTpl>,
        forall: ForallAlgo,
        l: QueryLimits,
    ) -> Answers {
        let limits = Limits {
            max_steps: l.max_steps,
            deadline: l.timeout.map(|t| Instant::now() + t),
            cancel: l.cancel.clone(),
            max_cells: l.max_cells,
            max_depth: None,
        };
        let mut machine = Machine::new(
            prog.clone(),
            q,
            MachineOptions {
                forall,
                limits,
                generic_duals: l.long_tree,
                no_probes: false,
            },
        );
        machine.set_dcc(l.dcc);
        if let Some(b) = l.max_int_bits {
            machine.set_max_int_bits(b);
        }
        if let Some(n) = l.max_findall_nodes {
            machine.set_max_findall_nodes(n);
        }
        Answers::drive(prog, machine, l.max_answers.unwrap_or(0))
    }

    /// The solver driver: the answers of `machine` (set up for `prog`), at most `max` of
    /// them (`0`: all), each built once the machine stops at it, ending with the machine's
    /// stop as a [`Status`]. Library queries and the command line (`output::run_query`)
    /// both run through it.
    pub(crate) fn drive(prog: Arc<CompiledProgram>, machine: Machine, max: usize) -> Answers {
        Answers {
            machine,
            max: (max > 0).then_some(max),
            n: 0,
            prog,
            status: None,
            keep_factor: 0,
            kept: 0,
        }
    }

    /// The caller keeps every answer until the end, each taking `factor` times the bytes
    /// it is counted as (the command line's `--json` document): the answers together,
    /// not each alone, then stay within what the memory bound leaves after the heap.
    pub(crate) fn keep_answers(&mut self, factor: u64) {
        self.keep_factor = factor.max(1);
    }

    /// The bytes the kept answers take: what they were counted as, times the factor of
    /// [`Answers::keep_answers`] (`0` when answers are not kept).
    pub(crate) fn kept_bytes(&self) -> u64 {
        self.kept.saturating_mul(self.keep_factor)
    }

    /// The machine (after the search: what stopped it, `Machine::limit_reason`).
    pub(crate) fn machine(&self) -> &Machine {
        &self.machine
    }

    /// Why the search stopped (`None` while answers may still come).
    pub fn status(&self) -> Option<Status> {
        self.status
    }

    /// Steps so far: goal dispatches plus CHS entries visited (what `max_steps` bounds).
    pub fn steps(&self) -> u64 {
        self.machine.steps
    }

    /// Derivations cut off by the dynamic consistency checks so far ([`QueryLimits::dcc`]).
    pub fn dcc_pruned(&self) -> u64 {
        self.machine.dcc_pruned
    }
}

impl Iterator for Answers {
    type Item = Result<Answer, Status>;

    /// The next answer; after the last one, `None` (see [`Answers::status`]). A search
    /// stopped by a limit, the deadline or the cancel flag yields that status once, as an
    /// error.
    fn next(&mut self) -> Option<Self::Item> {
        if self.status.is_some() {
            return None;
        }
        if let Some(m) = self.max
            && self.n >= m
        {
            self.status = Some(Status::Complete);
            return None;
        }
        let stop = self.machine.next_answer();
        match stop.status() {
            None => {
                // the owned answer (terms, tree, model) is what grows after solving: a
                // derivation of n literals of growing size is n² term nodes over n heap
                // cells, so it is built within what the memory bound leaves
                let left = answer_bytes_left(&self.machine).map(|b| match self.keep_factor {
                    0 => b,
                    f => (b / f).saturating_sub(self.kept),
                });
                match try_build_answer(&self.machine, left) {
                    Ok((data, used)) => {
                        if self.keep_factor > 0 {
                            self.kept = self.kept.saturating_add(used);
                        }
                        self.n += 1;
                        Some(Ok(Answer {
                            n: self.n,
                            data,
                            prog: self.prog.clone(),
                        }))
                    }
                    Err(r) => {
                        self.machine.limit_reason = Some(r);
                        self.status = Some(Status::Limit);
                        Some(Err(Status::Limit))
                    }
                }
            }
            Some(Status::Complete) => {
                self.status = Some(Status::Complete);
                None
            }
            Some(s) => {
                self.status = Some(s);
                Some(Err(s))
            }
        }
    }
}

/// One answer, with owned terms (it outlives the session).
#[derive(Clone, Debug)]
pub struct Answer {
    /// Answer number, from 1.
    pub n: usize,
    /// Bindings, model, tree and variable constraints.
    pub(crate) data: OwnedAnswer,
    /// The program that answered (its symbols name the answer's terms; `--human` text).
    prog: Arc<CompiledProgram>,
}

impl Answer {
    /// The value of query variable `name` (unbound variables are returned as variables).
    pub fn binding(&self, name: &str) -> Option<&Term> {
        self.data
            .query_vars
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, t)| t)
    }

    /// The names of the query's named variables, in print order (`binding` of each is its
    /// value).
    pub fn query_variables(&self) -> Vec<&str> {
        self.data
            .query_vars
            .iter()
            .map(|(n, _)| n.as_str())
            .collect()
    }

    /// The names of the query variables that are bound or constrained, in print order (the
    /// ones the CLI prints and [`Answer::bindings_text`] has).
    pub fn bound_variables(&self) -> Vec<&str> {
        self.data.bindings.iter().map(|(n, _)| n.as_str()).collect()
    }

    /// The value of `name` as the CLI prints it (`move(forward)`, `X | {X ∉ [a]}`); empty
    /// when there is no such variable.
    pub fn binding_text(&self, name: &str) -> String {
        let names = Names::new(&self.data, false, false);
        self.binding(name)
            .map(|t| names.term(t))
            .unwrap_or_default()
    }

    /// The model literals as the CLI prints them.
    pub fn model_text(&self) -> Vec<String> {
        let names = Names::new(&self.data, false, false);
        self.data
            .model
            .iter()
            .map(|l| literal_text(l, &names))
            .collect()
    }

    /// The justification tree as the CLI prints it with `--tree` (`mode` as `--pos`, ...).
    pub fn tree_text(&self, mode: TreeMode) -> String {
        let names = Names::new(&self.data, true, false);
        tree_text(&self.data.tree, &names, mode)
    }

    /// The bound or constrained query variables as the CLI prints them, by name: the
    /// protocol's `text` bindings. `with_tree` names variables as an answer printed with its
    /// tree does (the tree's variables count when numbering them).
    pub fn bindings_text(&self, with_tree: bool) -> BTreeMap<String, String> {
        let names = Names::new(&self.data, with_tree, false);
        self.data
            .bindings
            .iter()
            .map(|(k, t)| (k.clone(), names.term(t)))
            .collect()
    }

    /// The justification tree filtered as `mode`, in the protocol's typed compact form
    /// (docs/protocol.md §3: each node's literal as the plain tree prints it and its mark),
    /// exactly what the server's `tree_format: "compact"` carries. `None` when the filter
    /// leaves no root.
    pub fn tree(&self, mode: TreeMode) -> Option<vecsra_proto::Tree> {
        fn node(f: &FilteredRef<'_>, names: &Names, mode: TreeMode) -> vecsra_proto::Tree {
            use vecsra_proto::Mark;
            let n = f.node;
            let (text, mark) = match n.kind {
                NodeKind::Chs => (node_literal(n, names, mode), Mark::Chs),
                NodeKind::Proved => (node_literal(n, names, mode), Mark::Proved),
                NodeKind::Assume => (node_literal(n, names, mode), Mark::Assume),
                _ => (node_text(n, names, mode), Mark::None),
            };
            let children = f
                .children
                .iter()
                .map(|c| crate::stack::grow(|| node(c, names, mode)))
                .collect();
            vecsra_proto::Tree {
                text,
                mark,
                children,
            }
        }
        let names = Names::new(&self.data, true, false);
        let roots = filter_ref(&self.data.tree, mode);
        roots.first().map(|r| node(r, &names, mode))
    }

    /// The answer as `--human` prints it (the justification in natural language when
    /// `tree` is given, then the bindings).
    pub fn human_text(&self, tree: Option<TreeMode>) -> String {
        let names = Names::new(&self.data, tree.is_some(), false);
        crate::output::human::answer_text(&self.prog, &self.data, &names, tree)
    }

    /// The answer as the oracle's `--json` answer object.
    pub fn to_json(&self, with_tree: bool) -> serde_json::Value {
        crate::output::json::answer_json(self.n, &self.data, with_tree, TreeMode::Mid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send_sync<T: Send + Sync>() {}

    #[test]
    fn program_is_send_sync() {
        assert_send_sync::<Program>();
    }

    #[test]
    fn answers_in_sld_order_with_constraints() {
        let prog = Engine::default()
            .load_str("t", "p(a). p(b). q(X) :- not p(X).", &[])
            .unwrap();
        let s = prog.session();
        let xs: Vec<String> = s
            .query("p(X)", QueryLimits::default())
            .unwrap()
            .map(|a| a.unwrap().binding_text("X"))
            .collect();
        assert_eq!(xs, vec!["a", "b"]);
        let a = s
            .query("q(X)", QueryLimits::default())
            .unwrap()
            .next()
            .unwrap()
            .unwrap();
        assert_eq!(a.binding_text("X"), "X | {X ∉ [a,b]}");
    }

    #[test]
    fn limits_stop_runaway_queries() {
        let prog = Engine::default()
            .load_str("t", "nat(0). nat(s(X)) :- nat(X).", &[])
            .unwrap();
        let mut it = prog
            .session()
            .query(
                "nat(X), X = foo",
                QueryLimits {
                    max_steps: Some(10_000),
                    ..Default::default()
                },
            )
            .unwrap();
        assert_eq!(it.next().map(|r| r.err()), Some(Some(Status::Limit)));
        assert_eq!(it.status(), Some(Status::Limit));
    }

    #[test]
    fn big_integers_and_findall_are_bounded() {
        let prog = Engine::default()
            .load_str("t", "n(1). n(2). n(3). q(L) :- findall(X, n(X), L).", &[])
            .unwrap();
        let s = prog.session();
        let run = |q: &str, l: QueryLimits| {
            let mut it = s.query(q, l).unwrap();
            let first = it.next().map(|r| r.is_ok());
            (first, it.status())
        };
        let small = || QueryLimits {
            max_int_bits: Some(100),
            max_findall_nodes: Some(5),
            ..Default::default()
        };
        assert_eq!(run("X is 2^90", small()).0, Some(true));
        assert_eq!(
            run("X is 2^200", small()),
            (Some(false), Some(Status::Limit))
        );
        // [1,2,3] collects 3 nodes; twice that is over 5
        assert_eq!(run("q(L)", small()).0, Some(true));
        assert_eq!(
            run("q(L), findall(L, q(L), M)", small()),
            (Some(false), Some(Status::Limit))
        );
        assert_eq!(run("X is 2^200", QueryLimits::default()).0, Some(true));
    }

    /// The typed answer is what the server encodes: on every conformance program with a
    /// query, each answer's `bindings_text(true)`, `tree(mode)` and `human_text` equal the
    /// protocol's `text`, compact `tree` and `--human` text of the same answer (what the
    /// in-process reasoner relies on to match the pipe).
    #[test]
    fn typed_answers_equal_the_server_encoding_on_the_conformance_programs() {
        use crate::server::wire::AnswerOut;
        let files = crate::test_util::conformance_programs("");
        let mut answers = 0;
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            let Ok(prog) = Engine::default().load_str("t", &text, &[]) else {
                continue;
            };
            let Some(it) = prog.session().program_query(QueryLimits {
                max_answers: Some(3),
                max_steps: Some(100_000),
                ..Default::default()
            }) else {
                continue;
            };
            for a in it.map_while(Result::ok) {
                for mode in [TreeMode::Mid, TreeMode::Pos, TreeMode::Long] {
                    let out = AnswerOut::new(1, a.data.clone(), false, Some((mode, true)), 0, 0.0);
                    let wire = serde_json::to_value(&out).unwrap();
                    let tree = a.tree(mode).map(|t| serde_json::to_value(t).unwrap());
                    assert_eq!(tree.as_ref(), wire.get("tree"), "{}", f.display());
                    let texts = serde_json::to_value(a.bindings_text(true)).unwrap();
                    assert_eq!(Some(&texts), wire.get("text"), "{}", f.display());
                    let human = crate::output::human::answer_text(
                        prog.compiled(),
                        &out.answer,
                        out.text_names(),
                        Some(mode),
                    );
                    assert_eq!(a.human_text(Some(mode)), human, "{}", f.display());
                }
                answers += 1;
            }
        }
        assert!(answers > 50, "only {answers} answers compared");
    }

    #[test]
    fn replace_facts_gives_a_new_version() {
        let prog = Engine::default()
            .load_str("t", "ok(X) :- at(X), X > 3.", &["at/1"])
            .unwrap();
        let none = prog
            .session()
            .query("ok(X)", QueryLimits::default())
            .unwrap()
            .count();
        assert_eq!(none, 0);
        let p2 = prog.replace_facts("at/1", "at(5). at(2).").unwrap();
        let xs: Vec<String> = p2
            .session()
            .query("ok(X)", QueryLimits::default())
            .unwrap()
            .map(|a| a.unwrap().binding_text("X"))
            .collect();
        assert_eq!(xs, vec!["5"]);
    }

    #[test]
    fn facts_edited_in_place_equal_a_copy() {
        let ok = |p: &Arc<Program>| -> Vec<String> {
            p.session()
                .query("ok(X)", QueryLimits::default())
                .unwrap()
                .map(|a| a.unwrap().binding_text("X"))
                .collect()
        };
        let mut prog = Engine::default()
            .load_str("t", "ok(X) :- at(X), X > 3.", &["at/1"])
            .unwrap();
        let replace = ["at/1".to_string()];
        Program::edit_facts_in_place(
            &mut prog,
            &replace,
            Some("at(5). at(2). at(7)."),
            None,
            None,
            None,
        )
        .unwrap();
        let copy = prog
            .edit_facts(&[], None, Some("at(5)."), Some("at(9)."), None)
            .unwrap();
        // the only handle: edited in place, the next version patched from the current one
        Program::edit_facts_in_place(&mut prog, &[], None, Some("at(5)."), Some("at(9)."), None)
            .unwrap();
        assert!(prog.dynp.patched_versions() >= 1);
        assert_eq!(ok(&prog), ok(&copy));
        assert_eq!(ok(&prog), vec!["7", "9"]);
        assert_eq!(
            (prog.version(), prog.checksum()),
            (copy.version(), copy.checksum())
        );
        // a refused change leaves it as it was; another handle: a copy is made
        let before = (prog.version(), prog.checksum());
        let e = Program::edit_facts_in_place(&mut prog, &[], None, None, Some("at(1)."), Some(7));
        assert!(matches!(e, Err(ApiError::BadFacts(_))), "{e:?}");
        assert_eq!((prog.version(), prog.checksum()), before);
        assert_eq!(ok(&prog), vec!["7", "9"]);
        let held = prog.clone();
        Program::edit_facts_in_place(&mut prog, &[], None, None, Some("at(4)."), None).unwrap();
        assert_eq!(ok(&prog), vec!["7", "9", "4"]);
        assert_eq!(ok(&held), vec!["7", "9"]);
    }
}
