//! The solver machine (docs/scasp-engine.md §6.4, §3.2, §3.11, §3.12): an explicit goal stack
//! (a persistent list of frames in an arena), choice points, the trail (in [`Heap`]), the
//! ancestor chain, the proved log and the justification event log. No Rust recursion is
//! used for solving: every goal is a frame, every alternative a choice point.
//!
//! The coinductive checks live in `solve::chs`, `forall` in `solve::forall`, `findall` in
//! `solve::findall`, builtins in `solve::builtins`.

use crate::compile::code::{
    BuiltinId, ClauseId, CompiledProgram, GoalTpl, IndexKey, Polarity, PredId, QueryTpl, TermTpl,
};
use crate::symbols::{FunId, Interner};
use crate::syntax::ast::Number;
use crate::term::{Addr, Cell, Heap, HeapMark};
use crate::term::{hash_mix as mix, hash_number};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering as AtomicOrdering};
use std::time::Instant;

fn trace_on() -> bool {
    static T: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *T.get_or_init(|| std::env::var_os("VECSRA_SCASP_TRACE").is_some())
}

/// End of the goal list / no ancestor.
pub const NONE: u32 = u32::MAX;

/// A pointer to a goal template inside the program (or query) a [`Machine`] holds by `Arc`
/// (frames and forall contexts keep these instead of borrowing the program, so that the
/// machine can change while they exist). Reading one is `unsafe` ([`GRef::get`]): the
/// pointer does not keep the template alive.
///
/// ```compile_fail
/// // the reference it gives is not tied to the machine: only `unsafe` code may take it
/// fn template(g: vecsra_scasp::solve::machine::GRef) -> &'static vecsra_scasp::compile::code::GoalTpl {
///     g.get()
/// }
/// ```
#[derive(Clone, Copy, Debug)]
pub struct GRef(*const GoalTpl);

// SAFETY: a GRef is a plain address of a `GoalTpl`, which is `Send + Sync` and immutable
// behind its `Arc`; moving or sharing the address between threads is as safe as sharing a
// `&GoalTpl`. Dereferencing it is what needs care, and that is `GRef::get`'s contract.
unsafe impl Send for GRef {}
unsafe impl Sync for GRef {}

impl GRef {
    pub(crate) fn new(g: &GoalTpl) -> GRef {
        GRef(g as *const GoalTpl)
    }

    /// The template.
    ///
    /// # Safety
    ///
    /// `self` must have been made by `GRef::new` from a template inside the
    /// `CompiledProgram` or the `QueryTpl` that a [`Machine`] holds (its `prog` and `query`
    /// `Arc`s, including the bodies nested in their goals and the lazily built clauses of a
    /// fact region), that machine must still be alive, and the returned reference must not
    /// be used after it is dropped. The machine never replaces those `Arc`s after
    /// [`Machine::new`] and their contents are immutable, so the template stays in place
    /// for the machine's whole life.
    #[inline]
    pub unsafe fn get<'a>(self) -> &'a GoalTpl {
        // SAFETY: the caller guarantees the pointee is alive and unchanged (see above).
        unsafe { &*self.0 }
    }
}

/// A raw slice of clause ids inside the program a [`Machine`] holds (a choice point's
/// remaining clauses). Reading it is `unsafe` ([`ClauseList::get`]).
#[derive(Clone, Copy, Debug)]
pub struct ClauseList(*const ClauseId, u32);
// SAFETY: as for `GRef`: the address of an immutable `[ClauseId]`.
unsafe impl Send for ClauseList {}
unsafe impl Sync for ClauseList {}

impl ClauseList {
    fn new(s: &[ClauseId]) -> ClauseList {
        ClauseList(s.as_ptr(), s.len() as u32)
    }

    /// The clause ids.
    ///
    /// # Safety
    ///
    /// `self` must have been made by `ClauseList::new` from a clause list of a predicate of
    /// the `CompiledProgram` that a live [`Machine`] holds (`Machine::clause_list`), and the
    /// returned slice must not be used after that machine is dropped; as for [`GRef::get`],
    /// the program stays in place and unchanged while the machine lives.
    #[inline]
    unsafe fn get<'a>(self) -> &'a [ClauseId] {
        // SAFETY: the caller guarantees the slice is alive and unchanged (see above).
        unsafe { std::slice::from_raw_parts(self.0, self.1 as usize) }
    }
}

/// One atomic constraint of a forall store (docs/scasp-engine.md §3.6.1): on forall variable `var` (an index
/// into the forall's innermost-first variable list).
#[derive(Clone, Debug, PartialEq)]
pub struct Cons {
    /// Index of the variable in the forall's variable list (innermost first), or in the
    /// free-variable list for re-try stores.
    pub var: u32,
    /// `true` for `X = v`, `false` for `X ≠ v` (ignored when `clp` is set).
    pub eq: bool,
    /// A CLP(Q) comparison `X op v` instead.
    pub clp: Option<crate::constraints::clpq::CmpOp>,
    /// A ground value (a frozen heap copy).
    pub val: Addr,
}

/// A store: a list of constraints.
pub type Store = Arc<[Cons]>;

/// Frame kinds of the goal list.
#[derive(Clone, Debug)]
pub enum FK {
    /// A goal template instantiated in environment `env` (of `nvars` slots).
    Goal { g: GRef, env: Addr, nvars: u32 },
    /// A user goal built at run time (`call/1`).
    Heap { pid: PredId, atom: Addr },
    /// End of the body of the goal on ancestor `anc`.
    Exit { anc: u32 },
    /// forall `all`: cover store `idx` of `todo` (docs/scasp-engine.md §3.6.2).
    ForallTry {
        ctx: u32,
        entry: Store,
        todo: Arc<[Store]>,
        idx: u32,
        /// The choice points this store list's failure may go back to (`solve::forall`,
        /// backjumping): the number of choice points when the proof whose dump made `todo`
        /// ended; [`NONE`] when the forall does not backjump.
        jump: u32,
    },
    /// forall `all`: after one proof, split what it needed.
    ForallAfter {
        ctx: u32,
        env: Addr,
        entry: Store,
        st: Store,
        /// The piece record of this store (`Machine::pieces`), or [`NONE`].
        piece: u32,
    },
    /// forall `all` backjumping: the store of piece `piece` was covered once.
    ForallPieceDone { piece: u32 },
    /// forall `all`: the cover succeeded.
    ForallDone { ctx: u32, barrier: u32, retry: bool },
    /// Close a forall node in the event log.
    ForallExit,
    /// forall `prev` (docs/scasp-engine.md §3.6.3), level `k`.
    PrevStart { ctx: u32, k: u32, env: Addr },
    /// forall `prev`: inspect the variable after a proof.
    PrevCheck {
        ctx: u32,
        k: u32,
        env: Addr,
        copy: Addr,
        barrier: u32,
    },
    /// forall `prev`: prove the body for one excluded value.
    PrevValue {
        ctx: u32,
        k: u32,
        env: Addr,
        val: Addr,
    },
    /// findall: record one solution.
    FindallCollect { fid: u32 },
    /// Failure probe of site `site` (`compile::probe`): solve the literal `g` in `env`
    /// once, undo it, and go on with the clause body; if it has no proof, fail.
    Probe {
        site: u32,
        g: GRef,
        env: Addr,
        nvars: u32,
    },
    /// The probe whose choice point is `cp` found a proof.
    ProbeOk { cp: u32, site: u32 },
    /// The negation probe (`compile::probe`) whose choice point is `cp` found a proof of
    /// the positive goal: the ground `not` of dual `pid` fails.
    NegProbeOk { cp: u32, pid: PredId },
    /// The continuation probe whose choice point is `cp` found a proof: expand the dual
    /// goal `atom` of `pid` (ground hash `gh`) as planned, or, when the probed goal is the
    /// positive form of a waiting ground `not` (`inverted`), fail.
    ContProbeOk {
        cp: u32,
        pid: PredId,
        atom: Addr,
        gh: Option<u64>,
        inverted: bool,
    },
    /// The rows `from..` of the outer fact dual `not p` (`pid`) for goal `atom`, whose
    /// clause environment is `env` (`solve::facts`).
    DualRows {
        pid: PredId,
        atom: Addr,
        env: Addr,
        from: u32,
    },
}

/// A frame: a goal and the rest of the list.
#[derive(Clone, Debug)]
pub struct Frame {
    /// What to do.
    pub k: FK,
    /// The rest.
    pub next: u32,
}

/// Lengths of every undoable structure.
#[derive(Clone, Copy, Debug)]
pub struct Snap {
    pub(crate) heap: HeapMark,
    pub(crate) frames: u32,
    pub(crate) ancs: u32,
    pub(crate) cur_anc: u32,
    pub(crate) proved: u32,
    pub(crate) events: u32,
    pub(crate) fctx: u32,
    pub(crate) findalls: u32,
    pub(crate) anc_undo: u32,
    pub(crate) findall_depth: u32,
}

/// Alternatives of a choice point.
#[derive(Clone, Debug)]
pub enum Alt {
    /// Next clause `pos` of `list` for goal `atom` of predicate `pid`.
    Clauses {
        pid: PredId,
        atom: Addr,
        list: ClauseList,
        pos: u32,
    },
    /// Next disunification branch.
    Diseq { alts: Arc<[(Addr, Addr)]>, pos: u32 },
    /// A cut barrier: fails through.
    #[allow(dead_code, reason = "no choice point of this kind is pushed yet")]
    Barrier,
    /// The start of the negation probe of the ground goal `atom` of dual `pid`: reached on
    /// backtracking when the positive goal had no proof (or the probe was given up); the
    /// dual is expanded then. `gh` is the goal's ground hash.
    NegProbe {
        pid: PredId,
        atom: Addr,
        gh: Option<u64>,
    },
    /// The start of a continuation probe (`compile::probe`) before the dual goal `atom` of
    /// `pid` is expanded: reached on backtracking when the probed goal had no proof
    /// (prune, or expand the dual when `inverted`), or when the probe was given up (expand
    /// the dual).
    ContProbe {
        pid: PredId,
        atom: Addr,
        gh: Option<u64>,
        inverted: bool,
    },
    /// The start of failure probe `site`: reached on backtracking when the probe found no
    /// proof (fail through: the clause is pruned) or was given up (go on with the body).
    Probe { site: u32 },
    /// forall `all` re-try with dual store `pos` of `duals` on the free variables.
    ForallRetry {
        ctx: u32,
        duals: Arc<[Store]>,
        pos: u32,
    },
    /// findall: all solutions collected.
    FindallEnd { fid: u32 },
    /// forall `all` backjumping (`solve::forall`): pushed before the proof of one store;
    /// reached on backtracking when that store's proofs and everything after them failed.
    /// The choice points above `to` cannot change that, so they are dropped.
    Backjump { to: u32, piece: u32 },
    /// CLP(Q) `#<>` second branch, or `\=` on a CLP variable.
    ClpSecond { a: Addr, b: Addr, op: u8 },
    /// The second clause of row `row` of the outer fact dual `not p` (`pid`, goal `atom`,
    /// environment `env`) whose first clause ran natively; rows `from..row` ran natively
    /// in the same run, the goal continues with `cont` (`solve::facts`).
    DualRow {
        pid: PredId,
        atom: Addr,
        env: Addr,
        row: u32,
        from: u32,
        cont: u32,
    },
}

/// A choice point.
#[derive(Clone, Debug)]
pub struct Choice {
    alt: Alt,
    goals: u32,
    snap: Snap,
}

/// An ancestor (a user goal being expanded).
#[derive(Clone, Copy, Debug)]
pub struct Anc {
    /// The atom.
    pub atom: Addr,
    /// Its functor.
    pub fun: FunId,
    /// True for `not A`.
    pub neg: bool,
    /// The predicate (polarity included).
    #[allow(dead_code, reason = "written for every ancestor, read by no check yet")]
    pub pid: PredId,
    /// Parent ancestor or [`NONE`].
    pub parent: u32,
    /// The nearest ancestor above this one with the same functor, or [`NONE`] (the
    /// per-predicate chain the checks of docs/scasp-engine.md §3.3 walk, §6.4).
    pub prev_same: u32,
    /// Number of `not` ancestors from the root down to this one, itself included.
    pub negc: u32,
    /// Number of ancestors from the root down to this one, itself included.
    pub depth: u32,
    /// The ground hash of the atom when it was ground at its checks (reused when the goal
    /// is logged at its exit).
    pub gh: Option<u64>,
    /// [`crate::term::Heap::atomic_key`] of the first argument when pushed (`None`: not a
    /// constant, or arity 0).
    pub key: Option<u64>,
    /// The nearest ancestor above this one with the same functor and the same `key`, or
    /// [`NONE`]: a goal whose first argument is a constant `k` can only meet ancestors
    /// keyed `k` or unkeyed (see [`AncWalk`]).
    pub prev_key: u32,
}

/// The ancestors of one functor a check visits, nearest first: all of them (`prev_same`),
/// or, for a goal whose first argument is a constant, the merge of the ancestors keyed by
/// that constant and the unkeyed ones (`prev_key`). An ancestor whose first argument was a
/// different constant when pushed still has it, so it is neither identical to, a variant
/// of, unifiable with nor subsuming the goal, and `differ` with it changes nothing: the
/// checks skip it with the same verdicts, and a deep recursion over distinct constants
/// costs one visit per check instead of one per ancestor.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AncWalk {
    /// Next ancestor of the keyed chain (or of the whole chain when `all`).
    a: u32,
    /// Next ancestor of the unkeyed chain.
    b: u32,
    all: bool,
}

impl AncWalk {
    /// The next ancestor, nearest first.
    #[inline]
    pub(crate) fn next(&mut self, ancs: &[Anc]) -> Option<u32> {
        if self.all {
            let i = self.a;
            if i == NONE {
                return None;
            }
            self.a = ancs[i as usize].prev_same;
            return Some(i);
        }
        // indices grow with depth, so the larger one is the nearer ancestor
        let pick_a = match (self.a, self.b) {
            (NONE, NONE) => return None,
            (NONE, _) => false,
            (_, NONE) => true,
            (a, b) => a > b,
        };
        let i = if pick_a { self.a } else { self.b };
        let n = ancs[i as usize].prev_key;
        if pick_a {
            self.a = n
        } else {
            self.b = n
        }
        Some(i)
    }
}

/// Kind of a proved-log entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PK {
    /// Proved by its clauses.
    Plain,
    /// Coinductive success.
    Chs,
    /// Reused.
    Proved,
}

/// A proved-log entry.
#[derive(Clone, Copy, Debug)]
pub struct ProvedEntry {
    /// How it was proved.
    pub kind: PK,
    /// The atom.
    pub atom: Addr,
    /// Negated goal.
    pub neg: bool,
    /// Functor of the atom.
    pub fun: FunId,
    /// The atom was ground when logged (it stays ground until the entry is undone).
    pub ground: bool,
    /// [`crate::term::Heap::ground_hash`] of the atom when `ground`.
    pub gh: u64,
    /// [`crate::term::Heap::atomic_key`] of the first argument when logged (a constant stays one).
    pub key: Option<u64>,
    /// When not `ground`: an unbound variable of the atom when logged ([`NONE`] otherwise).
    /// While it stays unbound the atom is not ground, so it cannot be identical to a ground
    /// goal (the checks of docs/scasp-engine.md §3.3 skip such entries without a term walk).
    pub wit: Addr,
    /// The next older entry with the same witness ([`NONE`]: none).
    pub wit_prev: u32,
    /// The witness was bound at some point: the entry is on its buckets' `revived` lists
    /// (`solve::chs`).
    pub revived: bool,
}

/// Leaf kinds of the event log.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LeafKind {
    /// `chs(G)`.
    Chs,
    /// `proved(G)`.
    Proved,
    /// The negation of an undefined predicate (succeeds as a leaf).
    #[allow(dead_code, reason = "no leaf of this kind is recorded yet")]
    Undefined,
}

/// Justification events (docs/scasp-engine.md §4.1).
#[derive(Clone, Copy, Debug)]
pub enum Event {
    /// A user goal is expanded with `clause`.
    Enter {
        pid: PredId,
        atom: Addr,
        clause: ClauseId,
    },
    /// End of the last open node.
    Exit,
    /// A user-goal leaf.
    Leaf {
        kind: LeafKind,
        pid: PredId,
        atom: Addr,
    },
    /// A builtin leaf with up to 3 argument terms.
    Builtin {
        b: BuiltinId,
        args: [Addr; 3],
        n: u8,
    },
    /// A forall node opens (`ctx` names the forall).
    ForallEnter { ctx: u32 },
    /// A findall node opens.
    #[allow(dead_code, reason = "not recorded yet; the justification builder handles it")]
    FindallEnter { fid: u32 },
    /// Rows `from..to` of the outer fact dual `not p` (`pid`, the innermost open node)
    /// succeeded at their first clause `V1 \= c` without running as goals (skipped on a
    /// bound first argument or run natively on a free one); the tree builder adds their
    /// nodes (`solve::facts`).
    DualRows { pid: PredId, from: u32, to: u32 },
}

/// Data of one forall being solved.
#[derive(Clone, Debug)]
pub struct ForallCtx {
    /// The body template.
    pub body: GRef,
    /// The environment of the forall goal.
    pub env: Addr,
    /// Its size.
    pub nvars: u32,
    /// Forall variable slots, innermost first (`[Xn..X1]`).
    pub vars: Vec<u32>,
    /// Forall variable slots, outermost first (for `prev`).
    pub vars_outer: Vec<u32>,
    /// Free variables of the body (other than the forall variables), dereferenced.
    pub free: Vec<Addr>,
    /// True when `free` was ground at entry.
    pub free_ground: bool,
    /// State at entry (re-tries return to it).
    pub snap: Snap,
    /// Continuation of the forall goal.
    pub cont: u32,
    /// The proofs of its stores are independent of each other (`solve::forall`,
    /// backjumping): a store that cannot be covered is not retried after other proofs.
    pub backjump: bool,
    /// With `backjump`: the key of the body goal with the forall variables free
    /// (`solve::forall`), `None` when it has no key (big numbers, strings).
    pub body_key: Option<Arc<[u64]>>,
    /// With `backjump`: `Machine::pieces` at the start.
    pub pieces_at: u32,
}

/// One store being covered by a backjumping forall (`solve::forall`).
#[derive(Clone, Debug, Default)]
pub struct Piece {
    /// The key of the store (the body, the entry store and the store), if it has one.
    pub key: Option<Vec<u64>>,
    /// The keys of the dumps its proofs left so far.
    pub dumps: Vec<Vec<u64>>,
    /// Its cover succeeded once.
    pub done: bool,
}

/// One findall in progress.
#[derive(Clone, Debug)]
pub struct FindallRec {
    /// Template term instance.
    pub tpl: Addr,
    /// Result list argument.
    pub list: Addr,
    /// Collected solutions (owned copies).
    pub results: Vec<crate::syntax::ast::Term>,
    /// Term nodes in `results` (bounded by [`Machine::set_max_findall_nodes`]).
    pub nodes: usize,
}

/// Default bound on the term nodes one `findall/3` collects (about 16 million; a node is
/// an atom, number, variable or compound of a collected solution).
pub const DEFAULT_MAX_FINDALL_NODES: usize = 1 << 24;

/// Default memory bound on the big numbers (integers above 64 bits, rationals) on the heap
/// of one query: 8 Gbit (1 GiB).
pub const DEFAULT_MAX_NUM_BITS: u64 = 1 << 33;

/// Which forall algorithm to run (docs/scasp-engine.md §3.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ForallAlgo {
    /// The oracle's default (`all`, with the re-try of free variables).
    #[default]
    All,
    /// The sound per-variable algorithm.
    Prev,
}

/// Resource limits of one query (docs/scasp-engine.md §3.12).
#[derive(Clone, Debug, Default)]
pub struct Limits {
    /// Stop after this many steps: goal dispatches plus the entries visited by the CHS
    /// checks (see [`Machine::steps`]; `None`: no limit).
    pub max_steps: Option<u64>,
    /// Stop at this instant.
    pub deadline: Option<Instant>,
    /// Stop when this flag becomes true.
    pub cancel: Option<Arc<AtomicBool>>,
    /// Maximum number of heap cells (memory cap).
    pub max_cells: Option<usize>,
    /// Maximum depth of the proof: user goals open on the current ancestor chain.
    pub max_depth: Option<u32>,
}

/// What a limit that a builtin met was (see [`Machine::limit_reason`]).
#[derive(Clone, Debug, PartialEq)]
pub enum LimitReason {
    /// An arithmetic result above the integer size bound, or the deadline passing inside
    /// an expensive evaluation.
    Arith(crate::arith::ArithError),
    /// A `findall/3` collected more term nodes than its bound.
    Findall {
        /// The bound that was exceeded.
        nodes: usize,
    },
    /// The heap of big numbers grew above the memory bound.
    NumberMemory {
        /// The bound, in bits.
        bits: u64,
    },
    /// The answer (its terms, justification tree, model and their text) would take more
    /// than what the memory bound leaves after the heap (`justify::try_build_answer`).
    AnswerMemory {
        /// What was left for it, in bytes.
        bytes: u64,
    },
}

/// Why solving stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// An answer is ready.
    Answer,
    /// No more answers.
    Exhausted,
    /// The step budget or heap cap ran out.
    Limit,
    /// The deadline passed.
    Timeout,
    /// The cancel flag was set.
    Cancelled,
}

impl Stop {
    /// How the search ended, as the status every driver reports ([`crate::Status`]: the
    /// library API, the command line and the server), or `None` for [`Stop::Answer`] (the
    /// search goes on).
    pub fn status(self) -> Option<crate::Status> {
        use crate::Status;
        match self {
            Stop::Answer => None,
            Stop::Exhausted => Some(Status::Complete),
            Stop::Limit => Some(Status::Limit),
            Stop::Timeout => Some(Status::Timeout),
            Stop::Cancelled => Some(Status::Cancelled),
        }
    }
}

/// Machine options.
#[derive(Clone, Debug, Default)]
pub struct MachineOptions {
    /// forall algorithm.
    pub forall: ForallAlgo,
    /// Limits.
    pub limits: Limits,
    /// Run every dual of a fact predicate through its generic clauses: no ground probe and
    /// no first-argument skip (`solve::facts`). Answers, bindings, constraints, models and
    /// default/`--pos` trees are the same either way; only the `--long` tree shows the
    /// difference (the ground probe records `not p(t)` without its `not o_p_i` children),
    /// so the CLI and the server set this for `--long`.
    pub generic_duals: bool,
    /// Do not run any probe of `compile::probe` (answers, models and trees are the
    /// same either way; only the steps differ): for differential tests.
    pub no_probes: bool,
}

/// Steps one failure probe may take before it is given up as "unknown" (`compile::probe`);
/// a site whose probe was given up is not probed again in the query. With
/// [`PROBE_MAX_USELESS`] this bounds what the probes of one site can cost a query that they
/// do not help: 8 successful probes and one given up.
const PROBE_BUDGET: u64 = 1 << 18;
/// A probe site whose probe has succeeded (pruned nothing) this many times in one query is
/// not probed again in that query.
const PROBE_MAX_USELESS: u32 = 8;
/// A negation or continuation probe decided something: one useless probe fewer on its
/// score (down to `-PROBE_MAX_USELESS`).
fn useful(score: &mut i32) {
    *score = (*score - 1).max(-(PROBE_MAX_USELESS as i32));
}

/// Frames of the continuation a continuation probe looks through for a lift-safe call.
const CONT_PROBE_WALK: usize = 32;

/// The solver machine for one query.
pub struct Machine {
    /// The program (never replaced after [`Machine::new`]: frames, choice points and
    /// [`Machine::program`] point into it).
    pub(crate) prog: Arc<CompiledProgram>,
    /// The query being solved (never replaced after [`Machine::new`]: frames point into it,
    /// see [`GRef::get`]).
    pub(crate) query: Arc<QueryTpl>,
    /// Heap, trail, attributes.
    pub heap: Heap,
    pub(crate) frames: Vec<Frame>,
    pub(crate) choices: Vec<Choice>,
    /// Ancestors.
    pub ancs: Vec<Anc>,
    pub(crate) cur_anc: u32,
    /// The proved log.
    pub proved: Vec<ProvedEntry>,
    /// The proved log indexed by functor and polarity (`solve::chs`).
    pub(crate) rels: crate::solve::chs::RelTable,
    /// The nearest ancestor of each functor on the current chain.
    pub(crate) anc_top: Vec<u32>,
    /// Undo log of `anc_top` and `anc_key_top`: (functor, previous value, key, previous
    /// value of the keyed top).
    pub(crate) anc_undo: Vec<(FunId, u32, Option<u64>, u32)>,
    /// The nearest ancestor of each functor and first-argument key ([`Anc::key`]).
    pub(crate) anc_key_top: rustc_hash::FxHashMap<(FunId, Option<u64>), u32>,
    /// The justification log.
    pub events: Vec<Event>,
    pub(crate) fctx: Vec<ForallCtx>,
    pub(crate) findalls: Vec<FindallRec>,
    pub(crate) cur: u32,
    /// Environment of the query variables.
    pub query_env: Addr,
    /// Options.
    pub opts: MachineOptions,
    /// Steps so far: goal dispatches plus the ancestor and proved-log entries visited by
    /// the CHS checks (`chs.rs`; a derivation deepening without end does work quadratic in
    /// its depth there, not in goal dispatches) plus the rows the CLP(Q) store went over
    /// (`solve::clp`).
    pub steps: u64,
    /// `steps` value at which [`Machine::check_limits`] runs next (every 1024 steps; one
    /// CHS check may add many).
    next_check: u64,
    started: bool,
    /// CLP(Q) store hook (None until CLP(Q) is used).
    pub clp: crate::constraints::ClpState,
    /// The ground hash of the goal the last CHS check ran on, when it was ground.
    pub(crate) last_gh: Option<u64>,
    /// The choice point of the failure probe running now, or [`NONE`] (`compile::probe`).
    probe_cp: u32,
    /// The running probe met a builtin it cannot decide on (arithmetic on unbound values)
    /// or ran out of its budget: it prunes nothing.
    probe_unknown: bool,
    /// The step count at which the running probe is given up.
    probe_deadline: u64,
    /// Per probe site: how often its probe pruned nothing this query (saturates at
    /// [`PROBE_MAX_USELESS`], which switches the site off).
    probe_useless: Vec<u32>,
    /// Per dual with a negation probe: useless probes minus useful ones this query (at
    /// [`PROBE_MAX_USELESS`] the dual is not probed again); empty without negation probes.
    neg_useless: Vec<i32>,
    /// Useless continuation probes minus useful ones this query (at [`PROBE_MAX_USELESS`]
    /// they stop).
    cont_useless: i32,
    /// The CLP(Q) store's work already counted in `steps` (`solve::clp`).
    pub(crate) clp_work_seen: u64,
    /// Per outer fact dual, its rows in standard order of their keys (`solve::facts`).
    pub(crate) row_orders: rustc_hash::FxHashMap<PredId, Arc<[u32]>>,
    /// Scratch of the batched exclusions of `solve::facts` (keys seen, rows that joined).
    pub(crate) batch_seen: rustc_hash::FxHashSet<(bool, u64)>,
    pub(crate) batch_vals: Vec<(u32, Addr, u32)>,
    /// A limit met inside a step (a builtin's resource error): the solving loop returns it
    /// after the step.
    pub(crate) pending_stop: Option<Stop>,
    /// Why the last `Stop::Limit` or `Stop::Timeout` happened, when a builtin knows more
    /// than the loop (docs/scasp-engine.md §3.12).
    pub limit_reason: Option<LimitReason>,
    /// Bit size bound of the integers arithmetic builds ([`crate::arith::MAX_INT_BITS`]
    /// unless [`Machine::set_max_int_bits`] says otherwise).
    pub(crate) max_int_bits: u64,
    /// Bound on the total bit size of the big numbers on the heap.
    pub(crate) max_num_bits: u64,
    /// Bound on the term nodes one `findall/3` collects.
    pub(crate) max_findall_nodes: usize,
    /// Dynamic consistency checking is on (`--dcc`, `solve::dcc`).
    pub(crate) dcc: bool,
    /// Number of `findall/3` goals whose sub-search is running (no dcc checks there).
    pub(crate) findall_depth: u32,
    /// Derivations the dynamic consistency checks cut off so far.
    pub dcc_pruned: u64,
    /// Per predicate: 0 not known yet, 1 every clause body is builtins only (no user goal,
    /// `call/1`, `forall` or `findall`), 2 not (`solve::forall`, backjumping).
    pub(crate) builtin_only: Vec<u8>,
    /// The stores being covered by backjumping foralls, oldest first (`solve::forall`).
    pub(crate) pieces: Vec<Piece>,
    /// Keys of stores whose cover failed (`solve::forall`): no proof of them can succeed.
    pub(crate) uncoverable: rustc_hash::FxHashSet<Vec<u64>>,
}

impl Machine {
    /// A machine ready to solve `query` against `prog`.
    pub fn new(prog: Arc<CompiledProgram>, query: Arc<QueryTpl>, opts: MachineOptions) -> Machine {
        let mut m = Machine {
            prog,
            query,
            heap: Heap::new(),
            frames: Vec::with_capacity(1024),
            choices: Vec::with_capacity(256),
            ancs: Vec::with_capacity(256),
            cur_anc: NONE,
            proved: Vec::with_capacity(256),
            rels: Default::default(),
            anc_top: Vec::new(),
            anc_undo: Vec::new(),
            anc_key_top: Default::default(),
            events: Vec::with_capacity(1024),
            fctx: Vec::new(),
            findalls: Vec::new(),
            cur: NONE,
            query_env: 0,
            opts,
            steps: 0,
            next_check: 1024,
            started: false,
            clp: Default::default(),
            last_gh: None,
            probe_cp: NONE,
            probe_unknown: false,
            probe_deadline: 0,
            probe_useless: Vec::new(),
            neg_useless: Vec::new(),
            cont_useless: 0,
            clp_work_seen: 0,
            row_orders: Default::default(),
            batch_seen: Default::default(),
            batch_vals: Vec::new(),
            pending_stop: None,
            limit_reason: None,
            max_int_bits: crate::arith::MAX_INT_BITS,
            max_num_bits: DEFAULT_MAX_NUM_BITS,
            max_findall_nodes: DEFAULT_MAX_FINDALL_NODES,
            dcc: false,
            findall_depth: 0,
            dcc_pruned: 0,
            builtin_only: Vec::new(),
            pieces: Vec::new(),
            uncoverable: Default::default(),
        };
        if !m.opts.no_probes {
            m.probe_useless = vec![0; m.prog.probes.len()];
            if m.prog.probes.has_neg_probes() {
                m.neg_useless = vec![0; m.prog.probes.negs.len()];
            }
        }
        let q = m.query.clone();
        m.query_env = m.heap.cells.len() as Addr;
        for _ in 0..q.nvars {
            m.heap.new_var();
        }
        let mut next = NONE;
        for g in q.goals.iter().rev() {
            next = m.push_frame(
                FK::Goal {
                    g: GRef::new(g),
                    env: m.query_env,
                    nvars: q.nvars,
                },
                next,
            );
        }
        m.cur = next;
        m
    }

    /// Turns dynamic consistency checking (`--dcc`, docs/scasp-engine.md §3.13) on or off
    /// for this query (off by default); call it before the first answer. It prunes
    /// derivations that violate a denial as soon as the literals involved are in the
    /// partial model, and, like the reference system, is meant for `ForallAlgo::Prev`.
    pub fn set_dcc(&mut self, on: bool) {
        self.dcc = on && !self.prog.dcc.is_empty();
    }

    /// Sets the largest bit size of an integer that arithmetic may build in this query
    /// (default [`crate::arith::MAX_INT_BITS`]); a larger result ends the query with
    /// [`Stop::Limit`] and [`LimitReason::Arith`].
    pub fn set_max_int_bits(&mut self, bits: u64) {
        self.max_int_bits = bits;
    }

    /// Sets the memory bound on the big numbers of this query's heap, in bits (default
    /// [`DEFAULT_MAX_NUM_BITS`]); above it the query ends with [`Stop::Limit`].
    pub fn set_max_num_bits(&mut self, bits: u64) {
        self.max_num_bits = bits;
    }

    /// Sets the bound on the term nodes one `findall/3` may collect (default
    /// [`DEFAULT_MAX_FINDALL_NODES`]); above it the query ends with [`Stop::Limit`].
    pub fn set_max_findall_nodes(&mut self, nodes: usize) {
        self.max_findall_nodes = nodes;
    }

    /// Ends the query with `s` after the current step (the first reason wins).
    pub(crate) fn stop_for(&mut self, s: Stop) {
        if self.pending_stop.is_none() {
            self.pending_stop = Some(s);
        }
    }

    /// Makes the solving loop check the limits (deadline, cancel flag, heap cap) after the
    /// current step, as after an expensive builtin.
    pub(crate) fn check_limits_now(&mut self) {
        self.next_check = self.steps;
    }

    /// The foralls of the current derivation.
    pub fn fctx_ref(&self) -> &[ForallCtx] {
        &self.fctx
    }

    /// The program, borrowed apart from `self` so that solving code can read it while it
    /// changes the machine, without reference-count traffic on the `Arc` per goal.
    ///
    /// # Safety
    ///
    /// The returned reference is not tied to the borrow of `self`: the caller must not use
    /// it after this machine is dropped (in practice: only inside the method that took it,
    /// never stored in the machine or returned). The machine owns an `Arc` of the program
    /// for its whole life, never replaces it (no code assigns `prog` after
    /// [`Machine::new`]) and the program is immutable, so it stays valid until then.
    #[inline]
    pub(crate) unsafe fn program<'a>(&self) -> &'a CompiledProgram {
        // SAFETY: the caller keeps the reference within the machine's life (see above).
        unsafe { &*Arc::as_ptr(&self.prog) }
    }

    /// The interner.
    #[inline]
    pub fn syms(&self) -> &Interner {
        &self.prog.symbols
    }

    pub(crate) fn push_frame(&mut self, k: FK, next: u32) -> u32 {
        self.frames.push(Frame { k, next });
        self.frames.len() as u32 - 1
    }

    pub(crate) fn snap(&self) -> Snap {
        Snap {
            heap: self.heap.mark(),
            frames: self.frames.len() as u32,
            ancs: self.ancs.len() as u32,
            cur_anc: self.cur_anc,
            proved: self.proved.len() as u32,
            events: self.events.len() as u32,
            fctx: self.fctx.len() as u32,
            findalls: self.findalls.len() as u32,
            anc_undo: self.anc_undo.len() as u32,
            findall_depth: self.findall_depth,
        }
    }

    pub(crate) fn restore(&mut self, s: &Snap) {
        self.heap.undo_to(&s.heap);
        self.clp.undo_to(s.heap.trail);
        self.frames.truncate(s.frames as usize);
        self.ancs.truncate(s.ancs as usize);
        self.cur_anc = s.cur_anc;
        while self.proved.len() > s.proved as usize {
            let e = self.proved.pop().expect("proved entry");
            if e.kind != PK::Proved {
                let i = self.proved.len() as u32;
                self.rels.pop(i, &e);
                if e.wit != NONE {
                    self.heap.watch[e.wit as usize] = e.wit_prev;
                }
            }
        }
        while self.anc_undo.len() > s.anc_undo as usize {
            let (f, old, key, old_key) = self.anc_undo.pop().expect("anc undo entry");
            self.set_anc_top(f, old);
            self.set_anc_key_top(f, key, old_key);
        }
        self.events.truncate(s.events as usize);
        self.fctx.truncate(s.fctx as usize);
        self.findalls.truncate(s.findalls as usize);
        self.findall_depth = s.findall_depth;
    }

    pub(crate) fn push_choice(&mut self, alt: Alt, goals: u32) {
        let snap = self.snap();
        self.choices.push(Choice { alt, goals, snap });
    }

    pub(crate) fn push_choice_snap(&mut self, alt: Alt, goals: u32, snap: Snap) {
        self.choices.push(Choice { alt, goals, snap });
    }

    /// Removes every choice point above `to` (a cut).
    pub(crate) fn cut_to(&mut self, to: u32) {
        self.choices.truncate(to as usize);
    }

    pub(crate) fn add_proved(&mut self, kind: PK, atom: Addr, neg: bool, fun: FunId) {
        self.add_proved_h(kind, atom, neg, fun, None)
    }

    /// [`Machine::add_proved`]; `known` is the ground hash of `atom` when it is known to be
    /// ground (it was when its checks ran: a ground term stays ground and identical).
    pub(crate) fn add_proved_h(
        &mut self,
        kind: PK,
        atom: Addr,
        neg: bool,
        fun: FunId,
        known: Option<u64>,
    ) {
        let i = self.proved.len() as u32;
        let (ground, gh, key, wit) = if kind == PK::Proved {
            // Reused entries take part in no check (docs/scasp-engine.md §3.3 reads `Plain` and `Chs` only).
            (false, 0, None, NONE)
        } else {
            let syms = &self.prog.symbols;
            let gh = match known {
                Some(h) => Ok(h),
                None => self.heap.ground_hash_or_var(syms, atom),
            };
            let d = self.heap.deref(atom);
            let key = match self.heap.cell(d) {
                Cell::Fun(_) => self.heap.atomic_key(d + 1),
                _ => None,
            };
            match gh {
                Ok(h) => (true, h, key, NONE),
                Err(v) => (false, 0, key, v),
            }
        };
        let e = ProvedEntry {
            kind,
            atom,
            neg,
            fun,
            ground,
            gh,
            key,
            wit,
            wit_prev: NONE,
            revived: false,
        };
        let mut e = e;
        if wit != NONE {
            // the entry watches its witness (`solve::chs`: rules 1 and 3 for ground goals
            // only visit entries whose witness was bound since)
            let w = &mut self.heap.watch;
            if w.len() <= wit as usize {
                w.resize(wit as usize + 1, NONE);
            }
            e.wit_prev = w[wit as usize];
            w[wit as usize] = i;
        }
        self.proved.push(e);
        if kind != PK::Proved {
            self.rels.push(i, &e);
        }
    }

    /// Sets the nearest ancestor of functor `f` (`NONE`: none) without logging.
    fn set_anc_top(&mut self, f: FunId, v: u32) {
        let i = f.0 as usize;
        if i >= self.anc_top.len() {
            self.anc_top.resize(i + 1, NONE);
        }
        self.anc_top[i] = v;
    }

    fn set_anc_key_top(&mut self, f: FunId, key: Option<u64>, v: u32) {
        // `NONE` is stored rather than the entry removed: the same keys come back at every
        // push and pop, and an update in place costs less than a removal and an insertion
        match self.anc_key_top.get_mut(&(f, key)) {
            Some(x) => *x = v,
            None if v == NONE => {}
            None => {
                self.anc_key_top.insert((f, key), v);
            }
        }
    }

    fn anc_key_top_of(&self, f: FunId, key: Option<u64>) -> u32 {
        self.anc_key_top.get(&(f, key)).copied().unwrap_or(NONE)
    }

    /// The ancestors of functor `f` that a check of a goal whose first argument has key
    /// `key` ([`crate::term::Heap::atomic_key`]) must visit.
    pub(crate) fn anc_walk(&self, f: FunId, key: Option<u64>) -> AncWalk {
        match key {
            Some(_) => AncWalk {
                a: self.anc_key_top_of(f, key),
                b: self.anc_key_top_of(f, None),
                all: false,
            },
            None => AncWalk {
                a: self.anc_top_of(f),
                b: NONE,
                all: true,
            },
        }
    }

    /// The nearest ancestor of functor `f` on the current chain, or [`NONE`].
    #[inline]
    pub(crate) fn anc_top_of(&self, f: FunId) -> u32 {
        self.anc_top.get(f.0 as usize).copied().unwrap_or(NONE)
    }

    /// Pushes user goal `atom` on the ancestor chain and makes it the current ancestor.
    pub(crate) fn push_anc(&mut self, atom: Addr, fun: FunId, neg: bool, pid: PredId) -> u32 {
        let anc = self.ancs.len() as u32;
        let prev_same = self.anc_top_of(fun);
        let negc = self.cur_negc() + u32::from(neg);
        let key = self.first_arg_key(atom);
        let prev_key = self.anc_key_top_of(fun, key);
        let depth = self.cur_depth() + 1;
        self.ancs.push(Anc {
            atom,
            fun,
            neg,
            pid,
            parent: self.cur_anc,
            prev_same,
            negc,
            depth,
            gh: None,
            key,
            prev_key,
        });
        self.cur_anc = anc;
        self.anc_undo.push((fun, prev_same, key, prev_key));
        self.set_anc_top(fun, anc);
        self.set_anc_key_top(fun, key, anc);
        anc
    }

    /// Pops ancestor `anc` (its body is done).
    fn pop_anc(&mut self, anc: u32) {
        let a = self.ancs[anc as usize];
        debug_assert_eq!(self.cur_anc, anc, "ancestors leave in stack order");
        self.cur_anc = a.parent;
        self.anc_undo.push((a.fun, anc, a.key, anc));
        self.set_anc_top(a.fun, a.prev_same);
        self.set_anc_key_top(a.fun, a.key, a.prev_key);
    }

    /// [`crate::term::Heap::atomic_key`] of the first argument of `atom` (`None` for an
    /// atom of arity 0 or a first argument that is not a constant).
    pub(crate) fn first_arg_key(&self, atom: Addr) -> Option<u64> {
        let d = self.heap.deref(atom);
        match self.heap.cell(d) {
            Cell::Fun(_) => self.heap.atomic_key(d + 1),
            _ => None,
        }
    }

    /// Depth of the current ancestor chain.
    #[inline]
    pub(crate) fn cur_depth(&self) -> u32 {
        if self.cur_anc == NONE {
            0
        } else {
            self.ancs[self.cur_anc as usize].depth
        }
    }

    /// `not` ancestors on the current chain.
    #[inline]
    pub(crate) fn cur_negc(&self) -> u32 {
        if self.cur_anc == NONE {
            0
        } else {
            self.ancs[self.cur_anc as usize].negc
        }
    }

    // ------------------------------------------------------------------ driver

    /// Runs until the next answer, exhaustion, or a limit.
    pub fn next_answer(&mut self) -> Stop {
        if self.started && !self.backtrack() {
            return Stop::Exhausted;
        }
        self.started = true;
        self.run()
    }

    fn run(&mut self) -> Stop {
        // the CLP(Q) store's eliminations check the deadline too
        crate::constraints::clpq::with_deadline(self.opts.limits.deadline, || self.run_loop())
    }

    fn run_loop(&mut self) -> Stop {
        loop {
            if self.cur == NONE {
                return Stop::Answer;
            }
            self.steps += 1;
            if self.steps >= self.next_check {
                self.next_check = self.steps + 1024;
                if let Some(s) = self.check_limits() {
                    return s;
                }
            } else if let Some(ms) = self.opts.limits.max_steps
                && self.steps > ms
            {
                return Stop::Limit;
            }
            if self.probe_cp != NONE && self.steps > self.probe_deadline {
                // the probe ran out of budget: it decides nothing
                self.probe_give_up();
                if !self.backtrack() {
                    return Stop::Exhausted;
                }
                continue;
            }
            let cur = self.cur as usize;
            let next = self.frames[cur].next;
            self.cur = next;
            // the common kinds are read in place (copies of their fields; no clone of the
            // frame with its reference counts)
            let ok = match self.frames[cur].k {
                FK::Goal { g, env, nvars } => self.dispatch(g, env, nvars, next),
                FK::Exit { anc } => self.exit_goal(anc),
                _ => {
                    let k = self.frames[cur].k.clone();
                    self.step(k, next)
                }
            };
            if !ok && self.clp.take_timed_out() {
                self.stop_for(Stop::Timeout);
            }
            if let Some(s) = self.pending_stop.take() {
                return s;
            }
            if !ok && !self.backtrack() {
                return Stop::Exhausted;
            }
        }
    }

    fn check_limits(&mut self) -> Option<Stop> {
        if self.heap.num_bits() > self.max_num_bits {
            self.limit_reason = Some(LimitReason::NumberMemory {
                bits: self.max_num_bits,
            });
            return Some(Stop::Limit);
        }
        let l = &self.opts.limits;
        if let Some(ms) = l.max_steps
            && self.steps > ms
        {
            return Some(Stop::Limit);
        }
        if let Some(c) = &l.cancel
            && c.load(AtomicOrdering::Relaxed)
        {
            return Some(Stop::Cancelled);
        }
        if let Some(d) = l.deadline
            && Instant::now() >= d
        {
            return Some(Stop::Timeout);
        }
        if let Some(mc) = l.max_cells
            && self.heap.cells.len() > mc
        {
            return Some(Stop::Limit);
        }
        if let Some(md) = l.max_depth
            && self.cur_depth() > md
        {
            return Some(Stop::Limit);
        }
        None
    }

    /// Backtracks to the newest choice point with an alternative that can start.
    pub(crate) fn backtrack(&mut self) -> bool {
        while let Some(ch) = self.choices.pop() {
            self.restore(&ch.snap);
            self.cur = ch.goals;
            if self.resume(ch.alt, ch.snap) {
                return true;
            }
        }
        false
    }

    fn resume(&mut self, alt: Alt, snap: Snap) -> bool {
        match alt {
            Alt::Barrier => false,
            Alt::Probe { site } => self.probe_failed(site),
            Alt::NegProbe { pid, atom, gh } => {
                self.probe_cp = NONE;
                let gave_up = std::mem::take(&mut self.probe_unknown);
                let u = &mut self.neg_useless[pid.0 as usize];
                *u = if gave_up {
                    PROBE_MAX_USELESS as i32
                } else {
                    *u + 1
                };
                if !gave_up && let Some(started) = self.cont_probe_start(pid, atom, gh, self.cur) {
                    return started;
                }
                self.expand(pid, atom, gh, self.cur)
            }
            Alt::ContProbe {
                pid,
                atom,
                gh,
                inverted,
            } => {
                self.probe_cp = NONE;
                if std::mem::take(&mut self.probe_unknown) {
                    self.cont_useless = PROBE_MAX_USELESS as i32;
                    return self.expand(pid, atom, gh, self.cur);
                }
                if inverted {
                    // the waiting `not q(s)` may succeed: go on
                    self.cont_useless += 1;
                    return self.expand(pid, atom, gh, self.cur);
                }
                // the waiting goal has no proof with the bindings made so far: no way on
                useful(&mut self.cont_useless);
                false
            }
            Alt::Clauses {
                pid,
                atom,
                list,
                pos,
            } => self.try_clauses(pid, atom, list, pos, self.cur),
            Alt::Diseq { alts, pos } => self.diseq_from(alts, pos),
            Alt::ForallRetry { ctx, duals, pos } => self.forall_retry(ctx, duals, pos, snap),
            Alt::FindallEnd { fid } => self.findall_end(fid),
            Alt::Backjump { to, piece } => self.piece_failed(to, piece),
            Alt::ClpSecond { a, b, op } => self.clp_second(a, b, op),
            Alt::DualRow {
                pid,
                atom,
                env,
                row,
                from,
                cont,
            } => self.dual_row_second(pid, atom, env, row, from, cont),
        }
    }

    /// The body of the goal on ancestor `anc` is done: log it as proved.
    #[inline]
    fn exit_goal(&mut self, anc: u32) -> bool {
        let a = self.ancs[anc as usize];
        self.events.push(Event::Exit);
        self.add_proved_h(PK::Plain, a.atom, a.neg, a.fun, a.gh);
        // a goal ground when expanded was checked then (`expand`); one that became ground
        // while proved is checked now
        if self.dcc
            && a.gh.is_none()
            && self.proved.last().is_some_and(|e| e.ground)
            && self.dcc_violated(a.fun, a.neg, a.atom)
        {
            return false;
        }
        self.pop_anc(anc);
        true
    }

    fn step(&mut self, k: FK, next: u32) -> bool {
        match k {
            FK::Goal { g, env, nvars } => self.dispatch(g, env, nvars, next),
            FK::Heap { pid, atom } => self.call_user(pid, atom, next),
            FK::Exit { anc } => self.exit_goal(anc),
            FK::ForallTry {
                ctx,
                entry,
                todo,
                idx,
                jump,
            } => self.forall_try(ctx, entry, todo, idx, jump, next),
            FK::ForallAfter {
                ctx,
                env,
                entry,
                st,
                piece,
            } => self.forall_after(ctx, env, entry, st, piece, next),
            FK::ForallPieceDone { piece } => {
                if let Some(p) = self.pieces.get_mut(piece as usize) {
                    p.done = true;
                }
                true
            }
            FK::ForallDone {
                ctx,
                barrier,
                retry,
            } => self.forall_done(ctx, barrier, retry, next),
            FK::ForallExit => {
                self.events.push(Event::Exit);
                true
            }
            FK::PrevStart { ctx, k, env } => self.prev_start(ctx, k, env, next),
            FK::PrevCheck {
                ctx,
                k,
                env,
                copy,
                barrier,
            } => self.prev_check(ctx, k, env, copy, barrier, next),
            FK::PrevValue { ctx, k, env, val } => self.prev_value(ctx, k, env, val, next),
            FK::FindallCollect { fid } => self.findall_collect(fid),
            FK::Probe {
                site,
                g,
                env,
                nvars,
            } => self.probe_start(site, g, env, nvars, next),
            FK::ProbeOk { cp, site } => self.probe_ok(cp, site),
            FK::NegProbeOk { cp, pid } => {
                // `p(t)` has a proof: `not p(t)` fails; backtracking past the probe's choice
                // point undoes the proof
                self.end_probe(cp);
                useful(&mut self.neg_useless[pid.0 as usize]);
                false
            }
            FK::ContProbeOk {
                cp,
                pid,
                atom,
                gh,
                inverted,
            } => {
                if inverted {
                    // `q(s)` has a proof, so the waiting `not q(s)` fails on every way on
                    self.end_probe(cp);
                    useful(&mut self.cont_useless);
                    return false;
                }
                self.cont_useless += 1;
                let ch = self.choices[cp as usize].clone();
                self.end_probe(cp);
                self.restore(&ch.snap);
                self.expand(pid, atom, gh, ch.goals)
            }
            FK::DualRows {
                pid,
                atom,
                env,
                from,
            } => self.dual_rows(pid, atom, env, from, next),
        }
    }

    // ------------------------------------------------------------------ terms

    /// Builds the cell for template `t` in environment `env`.
    pub(crate) fn put_tpl(&mut self, t: &TermTpl, env: Addr) -> Cell {
        match t {
            TermTpl::Var(s) => self.heap.ref_cell(env + s.0),
            TermTpl::Atom(s) => Cell::Atom(*s),
            TermTpl::Num(n) => self.heap.num_cell(n),
            TermTpl::Str(s) => self.heap.str_cell(s),
            // only a compound recurses: the stack check is paid once per compound, not per
            // leaf (most arguments are leaves)
            TermTpl::Compound(f, args) => crate::stack::grow(|| {
                let h = self.heap.push(Cell::Fun(*f));
                for _ in 0..args.len() {
                    self.heap.cells.push(Cell::Int(0));
                }
                for (i, a) in args.iter().enumerate() {
                    let c = self.put_tpl(a, env);
                    self.heap.cells[h as usize + 1 + i] = c;
                }
                Cell::Ptr(h)
            }),
        }
    }

    /// Builds template `t` and returns an address for it.
    pub(crate) fn build(&mut self, t: &TermTpl, env: Addr) -> Addr {
        match t {
            TermTpl::Var(s) => env + s.0,
            _ => {
                let c = self.put_tpl(t, env);
                match c {
                    Cell::Ptr(h) => h,
                    c => self.heap.push(c),
                }
            }
        }
    }

    /// Builds the atom of predicate `pid` with argument templates `args`.
    pub(crate) fn build_atom(&mut self, pid: PredId, args: &[TermTpl], env: Addr) -> Addr {
        let fun = self.prog.pred(pid).fun;
        if args.is_empty() {
            let sym = self.syms().fun(fun).sym;
            return self.heap.push(Cell::Atom(sym));
        }
        let h = self.heap.push(Cell::Fun(fun));
        for _ in 0..args.len() {
            self.heap.cells.push(Cell::Int(0));
        }
        for (i, a) in args.iter().enumerate() {
            let c = self.put_tpl(a, env);
            self.heap.cells[h as usize + 1 + i] = c;
        }
        h
    }

    /// Unifies template `t` (environment `env`, whose unbound slots are fresh) with the
    /// term at `a`.
    pub(crate) fn unify_tpl(&mut self, t: &TermTpl, env: Addr, a: Addr) -> bool {
        // only the compound case recurses into `unify_tpl` (see `put_tpl`)
        if matches!(t, TermTpl::Compound(..)) {
            crate::stack::grow(|| self.unify_tpl_at(t, env, a))
        } else {
            self.unify_tpl_at(t, env, a)
        }
    }

    #[inline]
    fn unify_tpl_at(&mut self, t: &TermTpl, env: Addr, a: Addr) -> bool {
        {
            match t {
                TermTpl::Var(s) => {
                    let v = env + s.0;
                    let vd = self.heap.deref(v);
                    if matches!(self.heap.cell(vd), Cell::Ref(_)) && !self.heap.has_attr(vd) {
                        let ad = self.heap.deref(a);
                        if ad != vd {
                            // DIVERGENCE: occurs check (see `Heap::occurs_in`).
                            if matches!(self.heap.cell(ad), Cell::Fun(_))
                                && self.heap.occurs_in(&self.prog.symbols, vd, ad)
                            {
                                return false;
                            }
                            self.heap.bind_raw(vd, ad);
                        }
                        true
                    } else {
                        self.unify(v, a)
                    }
                }
                TermTpl::Compound(f, args) => {
                    let ad = self.heap.deref(a);
                    match self.heap.cell(ad) {
                        Cell::Fun(g) => {
                            if g != *f {
                                return false;
                            }
                            for (i, x) in args.iter().enumerate() {
                                if !self.unify_tpl(x, env, ad + 1 + i as u32) {
                                    return false;
                                }
                            }
                            true
                        }
                        Cell::Ref(_) => {
                            let b = self.build(t, env);
                            self.unify(ad, b)
                        }
                        _ => false,
                    }
                }
                _ => {
                    let ad = self.heap.deref(a);
                    let c = self.heap.cell(ad);
                    match (t, c) {
                        (TermTpl::Atom(s), Cell::Atom(q)) => *s == q,
                        (TermTpl::Num(Number::Int(i)), Cell::Int(j)) => *i == j,
                        (_, Cell::Ref(_)) if !self.heap.has_attr(ad) => {
                            let c = self.put_tpl(t, env);
                            self.heap.note_bind(ad);
                            self.heap.cells[ad as usize] = c;
                            self.heap.trail.push(crate::term::Undo::Bind(ad));
                            true
                        }
                        (_, Cell::Ref(_)) => {
                            let b = self.build(t, env);
                            self.unify(ad, b)
                        }
                        (TermTpl::Atom(_), _) | (TermTpl::Num(Number::Int(_)), _) => false,
                        _ => {
                            let b = self.build(t, env);
                            self.unify(ad, b)
                        }
                    }
                }
            }
        }
    }

    /// Constructive unification with the CLP(Q) hook.
    pub(crate) fn unify(&mut self, a: Addr, b: Addr) -> bool {
        // Disjoint field borrows: no reference-count traffic on the program per call.
        let syms = &self.prog.symbols;
        if self.clp.is_empty() {
            return self.heap.unify(syms, a, b);
        }
        let clp = &mut self.clp;
        self.heap
            .unify_with(syms, a, b, &mut |h, v, t| clp.on_bind(h, syms, v, t))
    }

    // ------------------------------------------------------------------ dispatch

    fn dispatch(&mut self, g: GRef, env: Addr, nvars: u32, next: u32) -> bool {
        // SAFETY: every `FK::Goal` frame's GRef is made from a template of this machine's
        // program or query (`Machine::new`, `try_clauses`, `dispatch`, the probes); the
        // reference is used only in this call, while `self` lives.
        match unsafe { g.get() } {
            GoalTpl::Call(pid, args) => {
                let atom = self.build_atom(*pid, args, env);
                self.call_user(*pid, atom, next)
            }
            GoalTpl::Not(pid, args) => {
                let atom = self.build_atom(*pid, args, env);
                self.call_user(*pid, atom, next)
            }
            GoalTpl::Builtin(b, args) => self.builtin(*b, args, env, next),
            GoalTpl::Forall(vars, body) => {
                self.forall_start(vars, GRef::new(body), env, nvars, next)
            }
            GoalTpl::Findall(t, body, l) => {
                self.findall_start(t, GRef::new(body), l, env, nvars, next)
            }
            GoalTpl::Conj(gs) => {
                let mut n = next;
                for x in gs.iter().rev() {
                    n = self.push_frame(
                        FK::Goal {
                            g: GRef::new(x),
                            env,
                            nvars,
                        },
                        n,
                    );
                }
                self.cur = n;
                true
            }
        }
    }

    /// Solves user goal `atom` of predicate `pid` (docs/scasp-engine.md §3.2 item 6, 8).
    pub(crate) fn call_user(&mut self, pid: PredId, atom: Addr, next: u32) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let pred = prog.pred(pid);
        let neg = pred.polarity == Polarity::Neg;
        if pred.clauses.is_empty() && !pred.dynamic {
            // An undefined predicate's negation is reached through its generated dual fact;
            // a dual without clauses (the clause dual of a fact) fails.
            return false;
        }
        let verdict = self.chs_check(pid, atom, neg);
        if trace_on() {
            let mut vs = Vec::new();
            let t = self.heap.to_term(&prog.symbols, atom, &mut vs);
            let txt =
                crate::output::write::term_to_string(&t, &|v| format!("_{}", vs[v.0 as usize]));
            let mut depth = 0;
            let mut a = self.cur_anc;
            while a != NONE {
                depth += 1;
                a = self.ancs[a as usize].parent;
            }
            eprintln!(
                "{}{}{} -> {:?}",
                " ".repeat(depth),
                if neg { "not " } else { "" },
                txt,
                verdict
            );
        }
        match verdict {
            v @ (crate::solve::chs::Verdict::Proved | crate::solve::chs::Verdict::CoSuccess) => {
                // a leaf: proved before, or succeeding coinductively (a dcc check may
                // still reject the new literal)
                let proved = matches!(v, crate::solve::chs::Verdict::Proved);
                let (kind, pk) = if proved {
                    (LeafKind::Proved, PK::Proved)
                } else {
                    (LeafKind::Chs, PK::Chs)
                };
                self.events.push(Event::Leaf { kind, pid, atom });
                self.add_proved(pk, atom, neg, pred.fun);
                proved
                    || !(self.dcc
                        && self.proved.last().is_some_and(|e| e.ground)
                        && self.dcc_violated(pred.fun, neg, atom))
            }
            crate::solve::chs::Verdict::Fail => false,
            crate::solve::chs::Verdict::Continue => {
                let fast = neg && !self.opts.generic_duals;
                if fast && let Some(found) = self.fact_probe(pid, atom) {
                    // Ground `not p(t)` over a predicate of ground facts: the same
                    // outcome, model literal and default tree as running its dual.
                    if found {
                        return false;
                    }
                    self.events.push(Event::Enter {
                        pid,
                        atom,
                        clause: pred.clauses[0],
                    });
                    self.events.push(Event::Exit);
                    self.add_proved_h(PK::Plain, atom, true, pred.fun, self.last_gh);
                    return !(self.dcc && self.dcc_violated(pred.fun, true, atom));
                }
                if neg
                    && self.probe_cp == NONE
                    && !self.neg_useless.is_empty()
                    && let Some(pos) = prog.probes.neg_probe(pid)
                    && self.heap.is_ground(&prog.symbols, atom)
                {
                    // Under `all` a dual can succeed where `p(t)` has a proof (the
                    // reference's unsound forall, docs/scasp-engine.md §3.6.4, kept on purpose):
                    // no negation probe there.
                    if self.opts.forall == ForallAlgo::Prev
                        && self.neg_useless[pid.0 as usize] < PROBE_MAX_USELESS as i32
                    {
                        return self.neg_probe_start(pid, pos, atom, next);
                    }
                    if let Some(started) = self.cont_probe_start(pid, atom, self.last_gh, next) {
                        return started;
                    }
                }
                self.expand(pid, atom, self.last_gh, next)
            }
        }
    }

    /// Expands user goal `atom` of `pid` (its CHS check said `Continue`; `gh` is its ground
    /// hash): its ancestor entry, then its clauses.
    fn expand(&mut self, pid: PredId, atom: Addr, gh: Option<u64>, next: u32) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let pred = prog.pred(pid);
        let neg = pred.polarity == Polarity::Neg;
        let anc = self.push_anc(atom, pred.fun, neg, pid);
        self.ancs[anc as usize].gh = gh;
        if self.dcc && gh.is_some() && self.dcc_violated(pred.fun, neg, atom) {
            return false;
        }
        let exit = self.push_frame(FK::Exit { anc }, next);
        if neg
            && !self.opts.generic_duals
            && let Some(done) = self.try_dual_skip(pid, atom, exit)
        {
            return done;
        }
        let list = self.clause_list(pid, atom);
        self.try_clauses(pid, atom, list, 0, exit)
    }

    /// The probe whose choice point is `cp` is over: drop it and the choice points of its
    /// proof.
    fn end_probe(&mut self, cp: u32) {
        self.probe_cp = NONE;
        self.choices.truncate(cp as usize);
    }

    /// Starts a continuation probe (`compile::probe`) before the dual goal `atom` of `pid`
    /// is expanded with continuation `next`: finds the first lift-safe call among the goals
    /// waiting in `next` and solves it once. `None` when there is none (or the probes are
    /// off for this query).
    fn cont_probe_start(
        &mut self,
        pid: PredId,
        atom: Addr,
        gh: Option<u64>,
        next: u32,
    ) -> Option<bool> {
        if self.cont_useless >= PROBE_MAX_USELESS as i32 || self.probe_cp != NONE {
            return None;
        }
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let mut f = next;
        let mut found = None;
        for _ in 0..CONT_PROBE_WALK {
            if f == NONE {
                break;
            }
            let (k, fnext) = {
                let fr = &self.frames[f as usize];
                (
                    match fr.k {
                        FK::Exit { .. } => None,
                        FK::Goal { g, env, nvars } => Some((g, env, nvars)),
                        _ => break,
                    },
                    fr.next,
                )
            };
            match k {
                None => {}
                // SAFETY: the GRef of an `FK::Goal` frame of this machine (see `dispatch`),
                // used only in this call.
                Some((g, env, nvars)) => match unsafe { g.get() } {
                    GoalTpl::Call(p, _) if prog.probes.is_safe(*p) => {
                        found = Some((FK::Goal { g, env, nvars }, false));
                        break;
                    }
                    GoalTpl::Not(p, args) if self.opts.forall == ForallAlgo::Prev => {
                        if let Some(q) = prog.probes.neg_probe(*p) {
                            let a = self.build_atom(*p, args, env);
                            if self.heap.is_ground(&prog.symbols, a) {
                                found = Some((FK::Heap { pid: q, atom: a }, true));
                                break;
                            }
                        }
                    }
                    _ => {}
                },
            }
            f = fnext;
        }
        let (goal, inverted) = found?;
        let cp = self.choices.len() as u32;
        self.push_choice(
            Alt::ContProbe {
                pid,
                atom,
                gh,
                inverted,
            },
            next,
        );
        self.probe_cp = cp;
        self.probe_unknown = false;
        self.probe_deadline = self.steps + PROBE_BUDGET;
        let ok = self.push_frame(
            FK::ContProbeOk {
                cp,
                pid,
                atom,
                gh,
                inverted,
            },
            next,
        );
        self.cur = self.push_frame(goal, ok);
        Some(true)
    }

    /// Starts the negation probe of the ground goal `atom` of dual `pid` (`compile::probe`):
    /// a choice point that expands the dual when the positive goal (of `pos`) has no proof,
    /// then that goal, then [`FK::NegProbeOk`].
    fn neg_probe_start(&mut self, pid: PredId, pos: PredId, atom: Addr, next: u32) -> bool {
        let cp = self.choices.len() as u32;
        let gh = self.last_gh;
        self.push_choice(Alt::NegProbe { pid, atom, gh }, next);
        self.probe_cp = cp;
        self.probe_unknown = false;
        self.probe_deadline = self.steps + PROBE_BUDGET;
        let ok = self.push_frame(FK::NegProbeOk { cp, pid }, next);
        self.cur = self.push_frame(FK::Heap { pid: pos, atom }, ok);
        true
    }

    pub(crate) fn clause_list(&self, pid: PredId, atom: Addr) -> ClauseList {
        let pred = self.prog.pred(pid);
        if pred.index.enabled
            && let Some(f) = self.heap.functor_of(atom)
        {
            let _ = f;
            let a1 = self.heap.deref(atom + 1);
            let key = match self.heap.cell(a1) {
                Cell::Atom(s) => Some(IndexKey::Atom(s)),
                Cell::Int(i) => Some(IndexKey::Int(i)),
                Cell::Fun(f) => Some(IndexKey::Fun(f)),
                Cell::Float(x) => Some(IndexKey::Other(Number::Float(x))),
                Cell::Num(i) => Some(IndexKey::Other(self.heap.nums[i as usize].clone())),
                Cell::Str(i) => Some(IndexKey::Str(self.heap.strs[i as usize].clone())),
                _ => None,
            };
            if let Some(k) = key {
                return ClauseList::new(pred.index.lookup(&k));
            }
        }
        ClauseList::new(&pred.clauses)
    }

    /// Enters clause `cid` of `pid` for goal `atom`: logs the entry for the justification,
    /// allocates the clause's variables and unifies its head with the goal's arguments. The
    /// clause's environment, or `None` when the head does not unify.
    #[inline]
    pub(crate) fn enter_clause(&mut self, pid: PredId, atom: Addr, cid: ClauseId) -> Option<Addr> {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let clause = prog.clause(cid);
        self.events.push(Event::Enter {
            pid,
            atom,
            clause: cid,
        });
        let env = self.heap.cells.len() as Addr;
        for _ in 0..clause.nvars {
            self.heap.new_var();
        }
        let ad = self.heap.deref(atom);
        for (i, h) in clause.head.iter().enumerate() {
            if !self.unify_tpl(h, env, ad + 1 + i as u32) {
                return None;
            }
        }
        Some(env)
    }

    /// Tries clauses `pos..` of `list` for `atom`; the body continues with `cont` (the
    /// goal's `Exit` frame).
    pub(crate) fn try_clauses(
        &mut self,
        pid: PredId,
        atom: Addr,
        list: ClauseList,
        pos: u32,
        cont: u32,
    ) -> bool {
        // SAFETY: `list` comes from `clause_list` on this machine's program (directly or
        // through an `Alt::Clauses` choice point of this machine); used only in this call.
        let cl = unsafe { list.get() };
        if pos as usize >= cl.len() {
            return false;
        }
        if (pos as usize) + 1 < cl.len() {
            self.push_choice(
                Alt::Clauses {
                    pid,
                    atom,
                    list,
                    pos: pos + 1,
                },
                cont,
            );
        }
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let cid = cl[pos as usize];
        let clause = prog.clause(cid);
        let Some(env) = self.enter_clause(pid, atom, cid) else {
            return false;
        };
        let mut n = cont;
        for g in clause.body.iter().rev() {
            n = self.push_frame(
                FK::Goal {
                    g: GRef::new(g),
                    env,
                    nvars: clause.nvars,
                },
                n,
            );
        }
        if self.probe_cp == NONE && !self.probe_useless.is_empty() {
            let sites = prog.probes.of(cid);
            for site in sites.rev() {
                if self.probe_useless[site] >= PROBE_MAX_USELESS {
                    continue;
                }
                let lit = prog.probes.sites[site].literal as usize;
                n = self.push_frame(
                    FK::Probe {
                        site: site as u32,
                        g: GRef::new(&clause.body[lit]),
                        env,
                        nvars: clause.nvars,
                    },
                    n,
                );
            }
        }
        self.cur = n;
        true
    }

    // ------------------------------------------------------------------ failure probes

    /// Starts the failure probe of `site` (`compile::probe`): a choice point that prunes the
    /// clause when the literal has no proof, then the literal, then [`FK::ProbeOk`].
    fn probe_start(&mut self, site: u32, g: GRef, env: Addr, nvars: u32, next: u32) -> bool {
        if self.probe_cp != NONE || self.probe_useless[site as usize] >= PROBE_MAX_USELESS {
            // no nested probes (a probed literal's clauses have no sites anyway)
            return true;
        }
        let cp = self.choices.len() as u32;
        self.push_choice(Alt::Probe { site }, next);
        self.probe_cp = cp;
        self.probe_unknown = false;
        self.probe_deadline = self.steps + PROBE_BUDGET;
        let ok = self.push_frame(FK::ProbeOk { cp, site }, next);
        self.cur = self.push_frame(FK::Goal { g, env, nvars }, ok);
        true
    }

    /// The probed literal has a proof: undo all of it and go on with the clause body.
    fn probe_ok(&mut self, cp: u32, site: u32) -> bool {
        let u = &mut self.probe_useless[site as usize];
        *u = (*u + 1).min(PROBE_MAX_USELESS);
        let ch = self.choices[cp as usize].clone();
        self.choices.truncate(cp as usize);
        self.restore(&ch.snap);
        self.cur = ch.goals;
        self.probe_cp = NONE;
        true
    }

    /// Backtracking reached the start of probe `site`: no proof (prune), unless the probe
    /// was given up.
    fn probe_failed(&mut self, site: u32) -> bool {
        self.probe_cp = NONE;
        if std::mem::take(&mut self.probe_unknown) {
            // `cur` is the clause body (restored by `backtrack`); the site is not probed
            // again in this query
            self.probe_useless[site as usize] = PROBE_MAX_USELESS;
            return true;
        }
        false
    }

    /// True while a failure probe runs.
    pub(crate) fn probing(&self) -> bool {
        self.probe_cp != NONE
    }

    /// Gives the running probe up: it will decide nothing; the choice points it made are
    /// dropped so that the next backtrack reaches its start.
    pub(crate) fn probe_give_up(&mut self) {
        if self.probe_cp == NONE {
            return;
        }
        self.probe_unknown = true;
        self.choices.truncate(self.probe_cp as usize + 1);
    }

    /// An arithmetic builtin could not evaluate: inside a probe this decides nothing (a more
    /// general call failing there says nothing of its instances); the builtin fails.
    pub(crate) fn arith_undecided(&mut self) -> bool {
        self.probe_give_up();
        false
    }
}

impl Machine {
    fn hash_heap(&self, a: Addr) -> Option<u64> {
        crate::stack::grow(|| {
            let d = self.heap.deref(a);
            Some(match self.heap.cell(d) {
                Cell::Atom(s) => mix(1, s.0 as u64),
                Cell::Int(i) => mix(2, i as u64),
                Cell::Float(f) => mix(4, hash_number(&Number::Float(f))),
                Cell::Num(i) => mix(4, hash_number(&self.heap.nums[i as usize])),
                Cell::Fun(f) => {
                    let mut h = mix(3, f.0 as u64);
                    for i in 0..self.syms().fun_arity(f) {
                        h = mix(h, self.hash_heap(d + 1 + i)?);
                    }
                    h
                }
                _ => return None,
            })
        })
    }

    /// For a ground `not p(t)` of a fact-table predicate: `Some(true)` when `p(t)` is a
    /// fact, `Some(false)` when it is not; `None` when the fast path does not apply. The
    /// tables are built once per program or fact version (`compile::facts`).
    fn fact_probe(&mut self, pid: PredId, atom: Addr) -> Option<bool> {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let table = prog.ground_table(pid)?;
        let d = self.heap.deref(atom);
        let n = match self.heap.cell(d) {
            Cell::Fun(f) => prog.symbols.fun_arity(f),
            _ => return None,
        };
        let mut h = 0u64;
        for i in 0..n {
            h = mix(h, self.hash_heap(d + 1 + i)?);
        }
        let Some(cands) = table.get(&h) else {
            return Some(false);
        };
        for &c in cands {
            let cl = prog.clause(c);
            let mark = self.heap.trail.len() as u32;
            let mut eq = true;
            for (i, t) in cl.head.iter().enumerate() {
                if !self.unify_tpl(t, 0, d + 1 + i as u32) {
                    eq = false;
                    break;
                }
            }
            self.heap.undo_trail(mark);
            if eq {
                return Some(true);
            }
        }
        Some(false)
    }
}
