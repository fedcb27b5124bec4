//! The compiled program: clause templates, predicates, indexes (docs/scasp-engine.md §6.3, §2.8).
//!
//! This is the interface between the compiler (`compile::*`) and the solver (`solve::*`).
//! Everything here is computed once per program and is immutable afterwards
//! (`CompiledProgram: Send + Sync`); a query is compiled to a [`QueryTpl`] against it.
//!
//! Conventions:
//! - Every predicate *polarity* is its own [`Pred`]: the positive predicate `p/n` (its
//!   clauses prove `p(..)`) and its dual `not p/n` (its clauses prove `not p(..)`) are two
//!   entries with the same [`Pred::fun`] and opposite [`Pred::polarity`], linked by
//!   [`Pred::complement`].
//! - Generated predicates carry the oracle's printed names (`o_p_1`, `o_p_1_vh3`, `o_chk_1`,
//!   `o__chk_1_1`, `o_nmr_check`, `'-p'` for classical negation), so printing needs no
//!   name mangling (docs/scasp-engine.md §2.1).
//! - Clause templates use clause-local variable slots `0..nvars`; calling a clause copies
//!   it into the heap with `nvars` fresh variables.

pub use super::facts::{DualSkip, FactTables};
use crate::symbols::{FunId, Interner, Sym};
use crate::syntax::ast::{Number, SrcPos, Term};
use rustc_hash::FxHashMap;
use std::sync::Arc;

/// Dense index of a [`Pred`] in [`CompiledProgram::preds`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PredId(pub u32);

/// Dense index of a [`Clause`] in [`CompiledProgram::clauses`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ClauseId(pub u32);

/// A clause-local variable slot, `0..Clause::nvars` (or `0..QueryTpl::nvars`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarSlot(pub u32);

/// A term template: a term whose variables are clause-local slots.
#[derive(Clone, Debug, PartialEq)]
pub enum TermTpl {
    /// Variable slot (fresh per clause call).
    Var(VarSlot),
    /// An atom (including `[]`).
    Atom(Sym),
    /// A number literal: `Int(i64)`, big integer, rational or float (canonical, see
    /// [`Number`]).
    Num(Number),
    /// A string constant `"..."`.
    Str(Arc<str>),
    /// A compound; `FunId`'s arity equals `args.len()` (≥ 1). Lists use [`FunId::CONS`].
    Compound(FunId, Vec<TermTpl>),
}

impl TermTpl {
    /// True when the template contains no variable slot.
    pub fn is_ground(&self) -> bool {
        crate::stack::grow(|| match self {
            TermTpl::Var(_) => false,
            TermTpl::Compound(_, a) => a.iter().all(TermTpl::is_ground),
            _ => true,
        })
    }
}

/// The builtins of docs/scasp-engine.md §1.6 (and the always-failing comparisons the oracle does not define).
///
/// Each builtin takes its arguments from [`GoalTpl::Builtin`]'s argument list, in source
/// order (`X = Y` has args `[X, Y]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BuiltinId {
    /// `true`: succeeds.
    True,
    /// `fail` / `false`: fails. (`fail/0` also draws the "does not exist" warning at load.)
    Fail,
    /// `not true`: fails (docs/scasp-engine.md §3.2 item 3).
    NotTrue,
    /// `X = Y`: unification respecting disequality constraints (docs/scasp-engine.md §3.4).
    Unify,
    /// `X \= Y`: constructive disunification (docs/scasp-engine.md §3.4).
    NotUnify,
    /// `X is E`: arithmetic evaluation; an evaluation error fails.
    Is,
    /// `not (X is E)`: `X` differs from the value of `E` (docs/scasp-engine.md §3.2 item 2).
    NotIs,
    /// `X < Y` (numeric).
    Lt,
    /// `X > Y`.
    Gt,
    /// `X =< Y`.
    Le,
    /// `X >= Y`.
    Ge,
    /// `X #= Y` (CLP(Q), docs/scasp-engine.md §3.9).
    ClpEq,
    /// `X #<> Y`.
    ClpNe,
    /// `X #< Y`.
    ClpLt,
    /// `X #> Y`.
    ClpGt,
    /// `X #=< Y`.
    ClpLe,
    /// `X #>= Y`.
    ClpGe,
    /// `inf(E, I)`: **quirk**: always fails in 1.1.4.
    Inf,
    /// `sup(E, S)`: **quirk**: always fails in 1.1.4.
    Sup,
    /// `=:=`: **quirk**: not a builtin in 1.1.4, every call fails, no warning.
    ArithEq,
    /// `=\=`: **quirk**: always fails.
    ArithNe,
    /// `@<`: **quirk**: always fails.
    TermLt,
    /// `@>`: **quirk**: always fails.
    TermGt,
    /// `@=<`: **quirk**: always fails.
    TermLe,
    /// `@>=`: **quirk**: always fails.
    TermGe,
    /// `call(G)`: solve the runtime goal `G` (its predicate looked up with
    /// [`CompiledProgram::lookup_pred`]).
    Call,
    /// `not call(G)`: solve `not G`.
    NotCall,
}

impl BuiltinId {
    /// The name the builtin is written with (`not` forms print as `not(Name ...)`).
    pub fn name(self) -> &'static str {
        use BuiltinId::*;
        match self {
            True | NotTrue => "true",
            Fail => "fail",
            Unify => "=",
            NotUnify => "\\=",
            Is | NotIs => "is",
            Lt => "<",
            Gt => ">",
            Le => "=<",
            Ge => ">=",
            ClpEq => "#=",
            ClpNe => "#<>",
            ClpLt => "#<",
            ClpGt => "#>",
            ClpLe => "#=<",
            ClpGe => "#>=",
            Inf => "inf",
            Sup => "sup",
            ArithEq => "=:=",
            ArithNe => "=\\=",
            TermLt => "@<",
            TermGt => "@>",
            TermLe => "@=<",
            TermGe => "@>=",
            Call | NotCall => "call",
        }
    }
    /// True for the forms written under `not` (`not (X is E)`, `not true`, `not call(G)`).
    pub fn is_negated(self) -> bool {
        matches!(
            self,
            BuiltinId::NotIs | BuiltinId::NotTrue | BuiltinId::NotCall
        )
    }
}

/// A body goal template.
#[derive(Clone, Debug, PartialEq)]
pub enum GoalTpl {
    /// A positive call of predicate `PredId` (polarity [`Polarity::Pos`]). Undefined
    /// predicates have a `Pred` with no clauses, so the call fails.
    Call(PredId, Vec<TermTpl>),
    /// `not A`: the `PredId` is that of `A`'s **dual** (polarity [`Polarity::Neg`]);
    /// the arguments are `A`'s arguments.
    Not(PredId, Vec<TermTpl>),
    /// A builtin (docs/scasp-engine.md §1.6, §3.7) with its arguments.
    Builtin(BuiltinId, Vec<TermTpl>),
    /// `forall(X1, forall(X2, ... G))`, flattened: `vars` lists `X1..Xn` **outermost
    /// first** (the design's innermost-first list `[Xn..X1]` is `vars` reversed); the body
    /// is the innermost goal (in generated code always a [`GoalTpl::Not`]).
    Forall(Vec<VarSlot>, Box<GoalTpl>),
    /// `findall(Template, Goal, List)` (docs/scasp-engine.md §3.8).
    Findall(TermTpl, Box<GoalTpl>, TermTpl),
    /// A conjunction `(G1, G2, ...)`, only inside `findall`/`forall` goals written by users.
    Conj(Vec<GoalTpl>),
}

/// Which way a [`Pred`]'s clauses prove its atom.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Polarity {
    /// The clauses prove `p(..)`.
    Pos,
    /// The clauses prove `not p(..)` (a dual).
    Neg,
}

/// What produced a predicate (docs/scasp-engine.md §2.1). Indices `i` count from 1, as printed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PredKind {
    /// A user predicate (positive; includes classically negated `'-p'` and the positive
    /// rules that abducibles generate for `p`).
    User,
    /// The dual `not p` of predicate `of` (the positive `Pred`).
    Dual(PredId),
    /// `o_p_i`: the dual of clause `i` of `of` (a `Pred` of polarity `Neg` whose positive
    /// twin has no clauses).
    DualClause(PredId, u32),
    /// `o_p_i_vhk`: the forall helper of clause `i` of `of`.
    DualBodyVars(PredId, u32),
    /// `o_chk_i`: NMR sub-check `i` (its dual; the positive has no clauses).
    Chk(u32),
    /// `o__chk_i_1` (and its `_vhk` helper): the dual of check `i`'s single clause.
    ChkClause(u32),
    /// `o_nmr_check`.
    NmrCheck,
    /// The abducible helpers `o_p`, `abducible/1`, `o_abducible/1` (docs/scasp-engine.md §2.6).
    Abducible,
}

/// First-argument index of a predicate's clauses (docs/scasp-engine.md §6.5 item 1).
///
/// `lookup(key)` gives, in clause order, the clauses whose first head argument has that
/// key **or is a variable**. Calls whose first argument is unbound use
/// [`Pred::clauses`]. The index is empty (`enabled == false`) for arity 0 and when no
/// clause has an indexable first argument; then callers use `Pred::clauses` too.
#[derive(Clone, Debug, Default)]
pub struct FirstArgIndex {
    /// True when the index may be used.
    pub enabled: bool,
    /// Key → clauses with that key or a variable first argument, in clause order.
    pub by_key: FxHashMap<IndexKey, Vec<ClauseId>>,
    /// Clauses whose first head argument is a variable, in clause order (the answer for a
    /// key absent from `by_key`).
    pub var_clauses: Vec<ClauseId>,
}

impl FirstArgIndex {
    /// Clauses that may match a call whose first argument has key `k`.
    pub fn lookup(&self, k: &IndexKey) -> &[ClauseId] {
        self.by_key
            .get(k)
            .map(|v| &v[..])
            .unwrap_or(&self.var_clauses)
    }
}

/// The index key of a bound first argument.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum IndexKey {
    /// An atom.
    Atom(Sym),
    /// A small integer.
    Int(i64),
    /// A compound's functor (lists: [`FunId::CONS`]).
    Fun(FunId),
    /// Any other constant (float, big number, string): compared by value.
    Other(Number),
    /// A string constant.
    Str(Arc<str>),
}

impl IndexKey {
    /// The key of a template argument (`None` for a variable).
    pub fn of_tpl(t: &TermTpl) -> Option<IndexKey> {
        Some(match t {
            TermTpl::Var(_) => return None,
            TermTpl::Atom(s) => IndexKey::Atom(*s),
            TermTpl::Num(Number::Int(i)) => IndexKey::Int(*i),
            TermTpl::Num(n) => IndexKey::Other(n.clone()),
            TermTpl::Str(s) => IndexKey::Str(s.clone()),
            TermTpl::Compound(f, _) => IndexKey::Fun(*f),
        })
    }
}

/// A predicate polarity with its clauses.
#[derive(Clone, Debug)]
pub struct Pred {
    /// The functor of the underlying atom as named in the program (`p/2`, `'-p'/2`,
    /// `o_p_1/2`, `o_chk_1/0`, ...). The dual of `p/2` has the same `fun` as `p/2`.
    pub fun: FunId,
    /// `Pos` for `p`, `Neg` for `not p`.
    pub polarity: Polarity,
    /// What produced it.
    pub kind: PredKind,
    /// Clauses in solving order.
    pub clauses: Vec<ClauseId>,
    /// First-argument index over `clauses`.
    pub index: FirstArgIndex,
    /// True when the **positive** predicate of `fun` has at least one clause (the docs/scasp-engine.md §2.8
    /// "user predicate" flag). Same value on both polarities. A `not A` goal is collected
    /// into the model only when this holds (docs/scasp-engine.md §3.10).
    pub is_user: bool,
    /// The name printed for the atom (equal to `fun`'s name: generated predicates are
    /// named as the oracle prints them).
    pub printed_name: Sym,
    /// Declared dynamic at load (docs/scasp-engine.md §6.6): a user predicate even when it has no clauses.
    pub dynamic: bool,
    /// The other polarity of the same functor, when it exists in `preds`.
    pub complement: Option<PredId>,
    /// True when the printed name starts with `o_` (auxiliary; hidden from models and
    /// default trees, docs/scasp-engine.md §2.1).
    pub auxiliary: bool,
    /// For the positive and dual predicates of a dynamic predicate in the base of a
    /// [`crate::dynamic::DynProgram`]: the slot of their per-version replacement in
    /// [`FactRegion::preds`]; [`NO_SLOT`] otherwise.
    pub slot: u32,
    /// For the clause-dual row of a table fact whose clauses are generated on first use:
    /// its index in [`FactRegion::lazy_rows`]; [`NO_SLOT`] otherwise.
    pub lazy_row: u32,
}

impl Pred {
    /// A predicate of functor `fun` and `polarity` with no clauses yet: not a user
    /// predicate, not dynamic, without complement, slot or lazy row.
    pub(crate) fn new(
        fun: FunId,
        polarity: Polarity,
        kind: PredKind,
        printed_name: Sym,
        auxiliary: bool,
    ) -> Pred {
        Pred {
            fun,
            polarity,
            kind,
            clauses: Vec::new(),
            index: FirstArgIndex::default(),
            is_user: false,
            printed_name,
            dynamic: false,
            complement: None,
            auxiliary,
            slot: NO_SLOT,
            lazy_row: NO_SLOT,
        }
    }
}

/// [`Pred::slot`] of a predicate that no fact version replaces.
pub const NO_SLOT: u32 = u32::MAX;

/// Where a clause came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Origin {
    /// Source position of the user clause it came from (the clause itself for user rules,
    /// the original clause for its duals). `None` for clauses of undefined predicates and
    /// other purely generated code.
    pub pos: Option<SrcPos>,
    /// True for generated clauses (duals, checks, abducible helpers, implied denials).
    pub generated: bool,
}

/// A clause template.
#[derive(Clone, Debug)]
pub struct Clause {
    /// The predicate it belongs to.
    pub pred: PredId,
    /// Head arguments (as written for user clauses; normalized variables for duals).
    pub head: Vec<TermTpl>,
    /// Body goals in order (empty for facts).
    pub body: Vec<GoalTpl>,
    /// Number of variable slots (head and body).
    pub nvars: u32,
    /// Source names of the slots when known (user clauses), for `--long` trees.
    pub var_names: Vec<Option<Sym>>,
    /// Where it came from.
    pub origin: Origin,
}

/// One `#show` entry: `p/n` or `not p/n` (docs/scasp-engine.md §1.4, §3.10 step 5).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ShowItem {
    /// The predicate's functor (`'-p'/n` for `#show -p/n`).
    pub fun: FunId,
    /// True for `not p/n`.
    pub negated: bool,
}

/// The accumulated `#show` directives, in order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShowSet {
    /// The entries, in directive order (duplicates kept once).
    pub items: Vec<ShowItem>,
}

/// A piece of a `#pred` text (docs/scasp-engine.md §4.4).
#[derive(Clone, Debug, PartialEq)]
pub enum TextPart {
    /// Literal text.
    Lit(String),
    /// `@(V)` / `{{V}}` (`ty == None`) or `@(V:type)`; `var` indexes
    /// [`Template::var_names`].
    Var {
        /// Index into [`Template::var_names`] (the pattern's [`crate::syntax::ast::VarId`]).
        var: u32,
        /// The type name of `@(V:type)`.
        ty: Option<String>,
    },
}

/// A `#pred Pattern :: 'Text'` template for `--human` output (docs/scasp-engine.md §4.4).
#[derive(Clone, Debug, PartialEq)]
pub struct Template {
    /// The atom pattern as written (`p(X)`, `not p(X)`, `-p(X)`); variables are
    /// `VarId`s named by `var_names`.
    pub pattern: Term,
    /// Source names of the pattern's variables, indexed by `VarId`.
    pub var_names: Vec<Arc<str>>,
    /// The text, split into literal and variable parts.
    pub parts: Vec<TextPart>,
    /// The raw text as written.
    pub text: String,
    /// Where the directive was.
    pub pos: SrcPos,
}

/// The query (docs/scasp-engine.md §2.7): its goals, with `o_nmr_check` appended unless disabled.
#[derive(Clone, Debug)]
pub struct QueryTpl {
    /// The goals in order; the last one is `Call(nmr_check)` when `with_nmr`.
    pub goals: Vec<GoalTpl>,
    /// Number of variable slots.
    pub nvars: u32,
    /// Source names of the slots (`None` for `_`).
    pub var_names: Vec<Option<Arc<str>>>,
    /// The query literals as written (without `o_nmr_check`; `-p(X)` as the atom
    /// `'-p'(X)`), for printing `% Query`. Variables are `VarId(slot)`.
    pub literals: Vec<Term>,
    /// True when the NMR check goal was appended.
    pub with_nmr: bool,
    /// True for a file query (`?- Q.`): bindings print sorted by name; false for
    /// `--query` (source order).
    pub sort_bindings: bool,
    /// Where the query was written (`None` for `--query`).
    pub pos: Option<SrcPos>,
}

/// One dynamic consistency rule (`--dcc`, docs/scasp-engine.md §3.13): when a ground
/// literal matching `trigger(args)` enters the partial model, the denial it comes from is
/// violated if every goal of `body` (the denial's other literals: user literals first, in
/// order, then its builtins, in order) holds against the partial model.
#[derive(Clone, Debug)]
pub struct DccRule {
    /// The trigger literal's arguments (slots of this rule).
    pub args: Vec<TermTpl>,
    /// The rest of the denial: [`GoalTpl::Call`] and [`GoalTpl::Not`] goals, then
    /// [`GoalTpl::Builtin`] goals.
    pub body: Vec<GoalTpl>,
    /// Number of variable slots.
    pub nvars: u32,
    /// The denial's number among the program's denials (from 0).
    pub denial: u32,
}

/// The dynamic consistency rules of a program, by trigger functor and polarity (`true`:
/// the trigger is `not p(..)`).
#[derive(Clone, Debug, Default)]
pub struct DccRules {
    /// Trigger `(functor, negated)` → its rules, in denial order.
    pub by_trigger: FxHashMap<(FunId, bool), Vec<DccRule>>,
}

impl DccRules {
    /// The rules a literal of functor `fun` (negated when `neg`) triggers.
    #[inline]
    pub fn of(&self, fun: FunId, neg: bool) -> &[DccRule] {
        self.by_trigger
            .get(&(fun, neg))
            .map(|v| &v[..])
            .unwrap_or(&[])
    }

    /// True when no literal triggers a rule.
    pub fn is_empty(&self) -> bool {
        self.by_trigger.is_empty()
    }
}

/// A compiled program (docs/scasp-engine.md §6.3). Immutable and `Send + Sync`; cheap to clone (the large parts
/// are shared by `Arc`).
///
/// A fact version of a dynamic program (docs/scasp-engine.md §6.6) is the rule base compiled once (`preds`,
/// `clauses`, `pred_by_fun`: shared by every version) plus a [`FactRegion`] with the
/// dynamic predicates' clauses, their duals, indexes and fact tables. Always go through
/// [`CompiledProgram::pred`], [`CompiledProgram::clause`] and
/// [`CompiledProgram::lookup_pred`], which see the region.
#[derive(Clone, Debug)]
pub struct CompiledProgram {
    /// All names and functors of the program.
    pub symbols: Interner,
    /// Predicates (both polarities) of the base, by [`PredId`] (see [`Self::pred`]).
    pub preds: Arc<Vec<Pred>>,
    /// Clauses of the base, by [`ClauseId`] (see [`Self::clause`]).
    pub clauses: Arc<Vec<Clause>>,
    /// `(functor, polarity) → PredId` of the base, for `call/1`, queries and the server
    /// (see [`Self::lookup_pred`]).
    pub pred_by_fun: Arc<FxHashMap<(FunId, Polarity), PredId>>,
    /// The positive `o_nmr_check` predicate.
    pub nmr_check: PredId,
    /// `#show` directives, if any.
    pub show: Option<ShowSet>,
    /// `#pred` templates in directive order.
    pub templates: Arc<Vec<Template>>,
    /// The program's query (the last `?-`), if any.
    pub query: Option<QueryTpl>,
    /// Predicates declared dynamic at load, in declaration order (positive `PredId`s).
    pub dynamic: Vec<PredId>,
    /// The generated program in generation order, exactly as `--dump-rules` prints it
    /// (user rules, duals, checks, `o_nmr_check`).
    pub listing: Arc<Vec<ClauseId>>,
    /// Fact tables of the base predicates (ground probes and first-argument skips,
    /// `compile::facts`), built once.
    pub facts: Arc<FactTables>,
    /// The fact version's region, for a dynamic program.
    pub region: Option<Arc<FactRegion>>,
    /// Failure probes of the base clauses (`compile::probe`).
    pub probes: Arc<super::probe::Probes>,
    /// The dynamic consistency rules of the denials (used with `--dcc`).
    pub dcc: Arc<DccRules>,
}

/// The per-version part of a dynamic program (docs/scasp-engine.md §6.6): replacements of the
/// dynamic predicates (both polarities), the predicates their facts' duals need, the
/// clauses of both, and their fact tables.
#[derive(Clone, Debug, Default)]
pub struct FactRegion {
    /// First the replacements (slot `i` replaces the base predicate whose
    /// [`Pred::slot`] is `i`), then the new predicates: `PredId(base_preds + j)` is
    /// `preds[n_over + j]`.
    pub preds: Vec<Pred>,
    /// Number of replacements at the front of `preds`.
    pub n_over: u32,
    /// Number of base predicates (the first new `PredId`).
    pub base_preds: u32,
    /// The region's clauses: `ClauseId(base_clauses + j)` is `clauses[j]`.
    pub clauses: Vec<Clause>,
    /// The clause-dual rows of table facts, generated on first use (most rows of a fact
    /// table are never run: the ground probe and the first-argument skip decide them).
    /// Their clauses have the ids `LAZY_FIRST + lazy_of.len()`...
    pub lazy_rows: Vec<LazyRow>,
    /// Lazy clause `ClauseId(LAZY_FIRST + k)` belongs to row `lazy_of[k]`.
    pub lazy_of: Vec<u32>,
    /// Number of base clauses (the first region `ClauseId`).
    pub base_clauses: u32,
    /// `(functor, polarity) → PredId` of the new predicates.
    pub pred_by_fun: FxHashMap<(FunId, Polarity), PredId>,
    /// Fact tables of the replaced dynamic predicates (they take precedence over the base
    /// tables for their duals).
    pub facts: FactTables,
}

/// The first id of the lazily generated clauses of a [`FactRegion`].
pub const LAZY_FIRST: u32 = 1 << 31;

/// The clause dual `not o_p_i` of one table fact (docs/scasp-engine.md §2.3), generated from the fact's clause
/// on first use: for the normalized equations `E1..Ek` of the fact's head (docs/scasp-engine.md §2.2), clause `j`
/// is `E1, .., E(j-1), neg(Ej)` (or `neg(Ej)` alone with `--plaindual`). Only facts whose
/// variables all occur as direct arguments are lazy (the others need a forall helper and are
/// built eagerly).
#[derive(Debug)]
pub struct LazyRow {
    /// The row predicate (`not o_p_i`).
    pub row: PredId,
    /// The fact's positive clause.
    pub fact: ClauseId,
    /// Id of the row's first clause (the others follow).
    pub first: ClauseId,
    /// `--plaindual`.
    pub plain: bool,
    /// The constant the row is skippable on (`compile::facts`), when it is one.
    pub key: Option<IndexKey>,
    clauses: std::sync::OnceLock<Box<[Clause]>>,
}

impl Clone for LazyRow {
    fn clone(&self) -> Self {
        LazyRow {
            row: self.row,
            fact: self.fact,
            first: self.first,
            plain: self.plain,
            key: self.key.clone(),
            clauses: std::sync::OnceLock::new(),
        }
    }
}

impl LazyRow {
    /// A row whose clauses are not generated yet.
    pub fn new(
        row: PredId,
        fact: ClauseId,
        first: ClauseId,
        plain: bool,
        key: Option<IndexKey>,
    ) -> LazyRow {
        LazyRow {
            row,
            fact,
            first,
            plain,
            key,
            clauses: std::sync::OnceLock::new(),
        }
    }

    /// The row's clauses, generated from `fact` (its positive clause) on first use.
    pub fn clauses(&self, fact: &Clause) -> &[Clause] {
        self.clauses
            .get_or_init(|| fact_dual_clauses(fact, self.row, self.plain).into_boxed_slice())
    }

    /// True when the clauses were generated.
    pub fn generated(&self) -> bool {
        self.clauses.get().is_some()
    }
}

/// The normalized head equations of a fact's head (docs/scasp-engine.md §2.2) over the dual's slots (argument
/// `i` is slot `i`): `(slot, right-hand side)` in order; `None` when a variable occurs only
/// inside compound arguments.
pub fn fact_equations(head: &[TermTpl]) -> Option<Vec<(u32, TermTpl)>> {
    // fact slot -> dual slot of its first direct occurrence
    let mut map: Vec<(u32, u32)> = Vec::new();
    let mut eqs = Vec::new();
    for (i, a) in head.iter().enumerate() {
        match a {
            TermTpl::Var(s) => match map.iter().find(|(f, _)| *f == s.0) {
                Some(&(_, d)) => eqs.push((i as u32, TermTpl::Var(VarSlot(d)))),
                None => map.push((s.0, i as u32)),
            },
            TermTpl::Compound(..) => {}
            t => eqs.push((i as u32, t.clone())),
        }
    }
    fn remap(t: &TermTpl, map: &[(u32, u32)]) -> Option<TermTpl> {
        crate::stack::grow(|| {
            Some(match t {
                TermTpl::Var(s) => TermTpl::Var(VarSlot(map.iter().find(|(f, _)| *f == s.0)?.1)),
                TermTpl::Compound(f, args) => {
                    let mut out = Vec::with_capacity(args.len());
                    for a in args {
                        out.push(remap(a, map)?);
                    }
                    TermTpl::Compound(*f, out)
                }
                t => t.clone(),
            })
        })
    }
    for (i, a) in head.iter().enumerate() {
        if let TermTpl::Compound(..) = a {
            eqs.push((i as u32, remap(a, &map)?));
        }
    }
    Some(eqs)
}

/// The clauses of the clause dual (predicate `row`) of fact clause `fact` (docs/scasp-engine.md §2.3), as
/// `compile` lowers them. The fact must satisfy [`fact_equations`].
pub fn fact_dual_clauses(fact: &Clause, row: PredId, plain: bool) -> Vec<Clause> {
    let eqs = fact_equations(&fact.head).unwrap_or_default();
    let n = fact.head.len() as u32;
    let head: Vec<TermTpl> = (0..n).map(|v| TermTpl::Var(VarSlot(v))).collect();
    let goal = |b: BuiltinId, (s, t): &(u32, TermTpl)| {
        GoalTpl::Builtin(b, vec![TermTpl::Var(VarSlot(*s)), t.clone()])
    };
    let mut out = Vec::with_capacity(eqs.len());
    for j in 0..eqs.len() {
        let mut body = Vec::with_capacity(j + 1);
        if !plain {
            body.extend(eqs[..j].iter().map(|e| goal(BuiltinId::Unify, e)));
        }
        body.push(goal(BuiltinId::NotUnify, &eqs[j]));
        out.push(Clause {
            pred: row,
            head: head.clone(),
            body,
            nvars: n,
            var_names: Vec::new(),
            origin: Origin {
                pos: fact.origin.pos.clone(),
                generated: true,
            },
        });
    }
    out
}

impl CompiledProgram {
    /// The predicate `id`.
    #[inline]
    pub fn pred(&self, id: PredId) -> &Pred {
        let i = id.0 as usize;
        if let Some(p) = self.preds.get(i) {
            if p.slot == NO_SLOT {
                return p;
            }
            return match &self.region {
                Some(r) => &r.preds[p.slot as usize],
                None => p,
            };
        }
        let r = self
            .region
            .as_ref()
            .expect("a predicate id of another program");
        &r.preds[r.n_over as usize + i - self.preds.len()]
    }
    /// The clause `id` (a lazily generated clause of a table fact's dual is generated
    /// here on first use).
    #[inline]
    pub fn clause(&self, id: ClauseId) -> &Clause {
        let i = id.0 as usize;
        match self.clauses.get(i) {
            Some(c) => c,
            None => self.region_clause(id),
        }
    }

    fn region_clause(&self, id: ClauseId) -> &Clause {
        let r = self
            .region
            .as_ref()
            .expect("a clause id of another program");
        if id.0 >= LAZY_FIRST {
            let row = &r.lazy_rows[r.lazy_of[(id.0 - LAZY_FIRST) as usize] as usize];
            let fact = self.clause(row.fact);
            &row.clauses(fact)[(id.0 - row.first.0) as usize]
        } else {
            &r.clauses[id.0 as usize - self.clauses.len()]
        }
    }

    /// The lazy row of predicate `row`, if its clauses are generated on first use.
    pub fn lazy_row(&self, row: PredId) -> Option<&LazyRow> {
        let p = self.pred(row);
        if p.lazy_row == NO_SLOT {
            return None;
        }
        self.region.as_ref()?.lazy_rows.get(p.lazy_row as usize)
    }
    /// Number of predicates (`PredId`s are below it), region included.
    pub fn pred_count(&self) -> usize {
        self.preds.len()
            + self
                .region
                .as_ref()
                .map_or(0, |r| r.preds.len() - r.n_over as usize)
    }
    /// Number of clauses, region included (lazy ones too, generated or not).
    pub fn clause_count(&self) -> usize {
        self.clauses.len()
            + self
                .region
                .as_ref()
                .map_or(0, |r| r.clauses.len() + r.lazy_of.len())
    }
    /// The predicate of `fun` with `polarity`, if the program has one.
    pub fn lookup_pred(&self, fun: FunId, polarity: Polarity) -> Option<PredId> {
        if let Some(&p) = self.pred_by_fun.get(&(fun, polarity)) {
            return Some(p);
        }
        self.region
            .as_ref()
            .and_then(|r| r.pred_by_fun.get(&(fun, polarity)).copied())
    }
    /// The ground-probe table of dual `dual` (docs/scasp-engine.md §6.5 item 5), if its predicate is made of
    /// ground facts only.
    #[inline]
    pub fn ground_table(&self, dual: PredId) -> Option<&FxHashMap<u64, Vec<ClauseId>>> {
        if let Some(r) = &self.region
            && self
                .preds
                .get(dual.0 as usize)
                .is_some_and(|p| p.slot != NO_SLOT)
        {
            return r.facts.ground.get(&dual);
        }
        self.facts.ground.get(&dual)
    }
    /// The first-argument skip index of dual `dual`, if some of its rows are skippable.
    #[inline]
    pub fn dual_skip(&self, dual: PredId) -> Option<&DualSkip> {
        if let Some(r) = &self.region
            && self
                .preds
                .get(dual.0 as usize)
                .is_some_and(|p| p.slot != NO_SLOT)
        {
            return r.facts.skip.get(&dual);
        }
        self.facts.skip.get(&dual)
    }
    /// The predicate named `name/arity` with `polarity`, if any.
    pub fn lookup_pred_named(&self, name: &str, arity: u32, polarity: Polarity) -> Option<PredId> {
        let s = self.symbols.lookup(name)?;
        let f = self.symbols.lookup_functor(s, arity)?;
        self.lookup_pred(f, polarity)
    }
    /// The name of predicate `id`'s atom.
    pub fn pred_name(&self, id: PredId) -> &str {
        self.symbols.fun_name(self.pred(id).fun)
    }
    /// The arity of predicate `id`.
    pub fn pred_arity(&self, id: PredId) -> u32 {
        self.symbols.fun_arity(self.pred(id).fun)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send_sync<T: Send + Sync>() {}

    #[test]
    fn compiled_program_is_send_sync() {
        assert_send_sync::<CompiledProgram>();
    }

    #[test]
    fn index_lookup_falls_back_to_var_clauses() {
        let mut ix = FirstArgIndex {
            enabled: true,
            ..Default::default()
        };
        ix.var_clauses = vec![ClauseId(2)];
        ix.by_key
            .insert(IndexKey::Atom(Sym(20)), vec![ClauseId(0), ClauseId(2)]);
        assert_eq!(
            ix.lookup(&IndexKey::Atom(Sym(20))),
            &[ClauseId(0), ClauseId(2)]
        );
        assert_eq!(ix.lookup(&IndexKey::Int(3)), &[ClauseId(2)]);
    }
}
