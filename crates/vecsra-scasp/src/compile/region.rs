//! Fact versions of a dynamic program without recompiling the rules (docs/scasp-engine.md §6.6).
//!
//! The rule base is compiled once with empty fact tables ([`prepare_base`]): its dynamic
//! predicates (both polarities) get a [`Pred::slot`]. A fact version ([`build_version`])
//! shares everything of the base by `Arc` and adds a [`FactRegion`]: replacements of the
//! dynamic predicates whose clause lists are the base rules followed by the table facts,
//! the outer duals over rules and facts, the clause duals of the facts (docs/scasp-engine.md §2.3 applied to
//! each fact, named `o_p_i` after the rules' rows), their first-argument indexes and the
//! fact tables of `compile::facts`. The work is proportional to the facts; new atoms go
//! into the version's extension of the base's (frozen) interner.
//!
//! The clauses built here are the ones `compile` builds for the same facts written in the
//! program after its rules: same templates, same variable slots, same order.
//!
//! [`patch_version`] turns a version into the next one in place when every table keeps
//! its number of facts (all ids stay): the changed facts are lowered again, the others
//! only get their new positions, and the changed predicates' indexes and fact tables are
//! rebuilt by the code [`build_version_named`] uses. [`rebuild_version`] does the same
//! when facts come and go, moving the previous version's pieces into the new layout.

use super::code::*;
use super::dual::{DualOpts, SrcClause, clause_dual, clause_dual_name};
use super::{GenClause, build_index_with};
use crate::program::Rule;
use crate::symbols::{FunId, Interner};
use crate::syntax::ast::{SrcPos, Term, VarId};
use rustc_hash::FxHashMap;
use std::sync::Arc;

/// One table fact of a version: the fact as read (a body-less rule, shared by every version
/// and fact text that holds the same clause text, see `dynamic.rs`) and where it is in the
/// text it was last given in (the rule's own `pos` is ignored).
#[derive(Clone, Debug)]
pub struct TableFact {
    /// The fact.
    pub rule: Arc<Rule>,
    /// Its position in the current fact text.
    pub pos: SrcPos,
}

impl TableFact {
    /// A fact at its own position.
    pub fn new(rule: Rule) -> TableFact {
        TableFact {
            pos: rule.pos.clone(),
            rule: Arc::new(rule),
        }
    }
}

/// Marks the dynamic predicates of a freshly compiled base (both polarities) as replaced
/// per version. Call once, before the program is shared.
pub fn prepare_base(prog: &mut CompiledProgram) {
    let dynamic = prog.dynamic.clone();
    let preds = Arc::make_mut(&mut prog.preds);
    for (i, &pos) in dynamic.iter().enumerate() {
        preds[pos.0 as usize].slot = 2 * i as u32;
        if let Some(neg) = preds[pos.0 as usize].complement {
            preds[neg.0 as usize].slot = 2 * i as u32 + 1;
        }
    }
}

/// The names fact versions need, interned once for all versions: the base's interner
/// extended with the row names `o_p_k` of the dynamic predicates (grown, and frozen again,
/// only when a version has more facts than every earlier one).
#[derive(Clone, Debug)]
pub struct VersionNames {
    symbols: Interner,
    /// Names in the base's interner.
    base_len: usize,
    /// Per dynamic predicate, row `k + 1` (`o_p_{k+1}/n`).
    rows: Vec<Vec<RowName>>,
    /// Every row functor so far, to check [`VersionNames::rows_unique`].
    row_funs: rustc_hash::FxHashSet<FunId>,
    /// No two rows (of any dynamic predicates) share a functor (always so for the names
    /// `clause_dual_name` makes, checked all the same): a row predicate is then made only
    /// by its own row.
    rows_unique: bool,
}

/// The row predicate `not o_p_k` of a table row, as `RegionBuilder::pred_fun` would make it
/// (worked out once, when the name is interned).
#[derive(Clone, Copy, Debug)]
struct RowName {
    fun: FunId,
    /// The base's predicate of that functor, if it has one.
    base: Option<PredId>,
    kind: PredKind,
    sym: crate::symbols::Sym,
    auxiliary: bool,
}

impl RowName {
    /// A new (clause-less) row predicate of this name: a dual of polarity `Neg`.
    fn new_pred(&self) -> Pred {
        Pred::new(
            self.fun,
            Polarity::Neg,
            self.kind,
            self.sym,
            self.auxiliary,
        )
    }
}

impl VersionNames {
    /// Most names [`VersionNames::absorb`] keeps beyond the base's.
    pub const MAX_ABSORBED: usize = 1 << 16;

    /// The names of `base` (prepared with [`prepare_base`]).
    pub fn new(base: &CompiledProgram) -> VersionNames {
        VersionNames {
            symbols: base.symbols.clone(),
            base_len: base.symbols.len(),
            rows: vec![Vec::new(); base.dynamic.len()],
            row_funs: Default::default(),
            rows_unique: true,
        }
    }

    /// Takes over the names `version` (built from these names) interned for its facts, so
    /// that later versions with the same atoms intern nothing.
    ///
    /// At most [`VersionNames::MAX_ABSORBED`] names beyond the base are kept, so that fact
    /// texts with ever new atoms do not grow memory without bound (later versions then
    /// intern their new atoms in their own extension, dropped with the version).
    ///
    /// Returns true when these names now extend the version's (every name of the version
    /// has the same id here), which [`patch_version`] needs.
    pub fn absorb(&mut self, version: &CompiledProgram) -> bool {
        if version.symbols.extension_len() == 0 {
            return true;
        }
        if version.symbols.len() <= self.base_len + Self::MAX_ABSORBED {
            self.symbols = version.symbols.clone();
            self.symbols.freeze();
            return true;
        }
        false
    }

    /// Makes sure the rows of `tables` (and the base rules) have names.
    pub fn ensure(&mut self, base: &CompiledProgram, tables: &[Vec<TableFact>]) {
        let mut grown = false;
        for (i, &pos) in base.dynamic.iter().enumerate() {
            let bp = &base.preds[pos.0 as usize];
            let want = bp.clauses.len() + tables.get(i).map_or(0, Vec::len);
            if self.rows[i].len() >= want {
                continue;
            }
            let name = base.symbols.fun_name(bp.fun).to_string();
            let arity = base.symbols.fun_arity(bp.fun);
            for k in self.rows[i].len()..want {
                let row = clause_dual_name(&name, k + 1);
                let fun = self.symbols.functor_named(&row, arity);
                self.rows_unique &= self.row_funs.insert(fun);
                self.rows[i].push(RowName {
                    fun,
                    base: base.pred_by_fun.get(&(fun, Polarity::Neg)).copied(),
                    kind: super::pred_kind(&row),
                    sym: self.symbols.fun(fun).sym,
                    auxiliary: row.starts_with("o_"),
                });
            }
            grown = true;
        }
        if grown {
            self.symbols.freeze();
        }
    }
}

/// Builds a version of `base` with names interned beforehand ([`VersionNames::ensure`] for
/// `tables`): no row name is interned again.
pub fn build_version_named(
    base: &CompiledProgram,
    names: &VersionNames,
    tables: &[Vec<TableFact>],
    dopts: DualOpts,
) -> CompiledProgram {
    let mut b = RegionBuilder {
        base,
        rows: &names.rows,
        rows_unique: names.rows_unique,
        others: false,
        syms: names.symbols.clone(),
        region: FactRegion {
            n_over: 2 * base.dynamic.len() as u32,
            base_preds: base.preds.len() as u32,
            base_clauses: base.clauses.len() as u32,
            ..Default::default()
        },
    };
    // every fact adds a clause, a row predicate and (mostly) a lazy row: reserve once
    let n_facts: usize = tables.iter().map(Vec::len).sum();
    let arity_sum: usize = base
        .dynamic
        .iter()
        .zip(tables)
        .map(|(&p, t)| t.len() * base.symbols.fun_arity(base.preds[p.0 as usize].fun) as usize)
        .sum();
    b.region.clauses.reserve(n_facts + base.dynamic.len());
    b.region.preds.reserve(2 * base.dynamic.len() + n_facts);
    b.region.pred_by_fun.reserve(n_facts);
    b.region.lazy_rows.reserve(n_facts);
    b.region.lazy_of.reserve(arity_sum);
    for &pos in &base.dynamic {
        let p = &base.preds[pos.0 as usize];
        b.region.preds.push(p.clone());
        let neg = p.complement.map(|n| base.preds[n.0 as usize].clone());
        // a dynamic predicate always has its dual (the compiler lists it)
        b.region.preds.push(neg.unwrap_or_else(|| p.clone()));
    }
    for (i, &pos) in base.dynamic.iter().enumerate() {
        let facts = tables.get(i).map(|v| &v[..]).unwrap_or(&[]);
        b.dynamic_pred(i, pos, facts, dopts);
    }
    b.finish()
}

struct RegionBuilder<'b> {
    base: &'b CompiledProgram,
    rows: &'b [Vec<RowName>],
    /// See [`VersionNames::rows_unique`].
    rows_unique: bool,
    /// A predicate other than a row's was made in the region (a forall helper's, ...).
    others: bool,
    syms: Interner,
    region: FactRegion,
}

type Slots = FxHashMap<VarId, VarSlot>;

impl RegionBuilder<'_> {
    fn dynamic_pred(&mut self, i: usize, pos: PredId, facts: &[TableFact], dopts: DualOpts) {
        let base = self.base;
        let bp = &base.preds[pos.0 as usize];
        let arity = base.symbols.fun_arity(bp.fun);
        let n_rules = bp.clauses.len();
        let row_funs = &self.rows[i];
        let mut rows: Vec<PredId> = Vec::with_capacity(n_rules + facts.len());
        for r in &row_funs[..n_rules] {
            rows.push(self.row_pred(r));
        }
        self.region.preds[2 * i].clauses.reserve(facts.len());
        let mut first_fact_pos = None;
        for tf in facts {
            let r = &*tf.rule;
            let Some(h) = &r.head else { continue };
            // the positive fact, after the rules
            let id = self.fact_clause(pos, h.args(), r, &tf.pos);
            self.region.preds[2 * i].clauses.push(id);
            if first_fact_pos.is_none() {
                first_fact_pos = Some(tf.pos.clone());
            }
            // its clause dual, the next row of the outer dual
            let row = self.row_pred(&row_funs[rows.len()]);
            rows.push(row);
            let fact = &self.region.clauses[(id.0 - self.region.base_clauses) as usize];
            if let Some(k) = lazy_equation_count(&fact.head) {
                // generated on first use (`LazyRow`)
                let key = lazy_key(&fact.head, dopts);
                let li = self.region.lazy_rows.len() as u32;
                let first = ClauseId(LAZY_FIRST + self.region.lazy_of.len() as u32);
                self.region.lazy_of.extend(std::iter::repeat_n(li, k));
                self.region
                    .lazy_rows
                    .push(LazyRow::new(row, id, first, dopts.plain, key));
                let p = self.pred_mut(row);
                p.lazy_row = li;
                p.clauses = (0..k as u32).map(|j| ClauseId(first.0 + j)).collect();
            } else {
                // a variable only inside a compound argument: a forall helper (docs/scasp-engine.md §2.3)
                let cname = self.syms.fun_name(row_funs[rows.len() - 1].fun).to_string();
                let mut all = r.body.clone();
                all.push(h.clone());
                let c = SrcClause {
                    head: h.args().to_vec(),
                    body: r.body.clone(),
                    nvars: (r.var_names.len() as u32).max(max_var(&all)),
                    pos: Some(tf.pos.clone()),
                };
                let mut duals = Vec::new();
                clause_dual(&cname, &c, dopts, &mut duals);
                for gc in &duals {
                    let pid = self.pred(&gc.name, gc.head.len() as u32, Polarity::Neg);
                    let id = self.clause(gc, pid);
                    self.pred_mut(pid).clauses.push(id);
                }
            }
        }
        let Some(neg) = bp.complement else { return };
        // the outer dual over the rules' rows (in the base) and the facts' rows
        let first_pos = if n_rules > 0 {
            base.clause(bp.clauses[0]).origin.pos.clone()
        } else {
            first_fact_pos
        };
        let head: Vec<TermTpl> = (0..arity).map(|v| TermTpl::Var(VarSlot(v))).collect();
        let body: Vec<GoalTpl> = rows
            .iter()
            .map(|&row| GoalTpl::Not(row, head.clone()))
            .collect();
        let pos = if body.is_empty() { None } else { first_pos };
        let id = self.push_clause(Clause {
            pred: neg,
            head,
            body,
            nvars: arity,
            var_names: vec![None; arity as usize],
            origin: Origin {
                pos,
                generated: true,
            },
        });
        self.region.preds[2 * i + 1].clauses = vec![id];
    }

    fn push_clause(&mut self, c: Clause) -> ClauseId {
        let id = ClauseId(self.region.base_clauses + self.region.clauses.len() as u32);
        self.region.clauses.push(c);
        id
    }

    /// The positive clause of fact `args` (as `compile` lowers a user fact).
    fn fact_clause(&mut self, pos: PredId, args: &[Term], r: &Rule, at: &SrcPos) -> ClauseId {
        let c = fact_clause(&mut self.syms, pos, args, r, at);
        self.push_clause(c)
    }

    fn pred_mut(&mut self, id: PredId) -> &mut Pred {
        let i = id.0 as usize;
        if i < self.base.preds.len() {
            let slot = self.base.preds[i].slot as usize;
            &mut self.region.preds[slot]
        } else {
            let k = self.region.n_over as usize + i - self.base.preds.len();
            &mut self.region.preds[k]
        }
    }

    /// The predicate `name/arity` of `pol`: the base's (or its replacement), else a new
    /// predicate of the region.
    fn pred(&mut self, name: &str, arity: u32, pol: Polarity) -> PredId {
        let f = self.syms.functor_named(name, arity);
        self.pred_fun(f, pol)
    }

    /// The row predicate of `r`: [`RegionBuilder::pred_fun`] for its functor and `Neg`,
    /// without looking up what cannot be there.
    fn row_pred(&mut self, r: &RowName) -> PredId {
        if let Some(p) = r.base {
            return p;
        }
        // with unique row names, only another kind of predicate can have taken it
        if (!self.rows_unique || self.others)
            && let Some(&p) = self.region.pred_by_fun.get(&(r.fun, Polarity::Neg))
        {
            return p;
        }
        let id = PredId(
            self.region.base_preds + (self.region.preds.len() - self.region.n_over as usize) as u32,
        );
        self.region.preds.push(r.new_pred());
        self.region.pred_by_fun.insert((r.fun, Polarity::Neg), id);
        id
    }

    /// The predicate of functor `f` and `pol` (see [`RegionBuilder::pred`]).
    fn pred_fun(&mut self, f: FunId, pol: Polarity) -> PredId {
        if let Some(&p) = self.base.pred_by_fun.get(&(f, pol)) {
            return p;
        }
        if let Some(&p) = self.region.pred_by_fun.get(&(f, pol)) {
            return p;
        }
        let id = PredId(
            self.region.base_preds + (self.region.preds.len() - self.region.n_over as usize) as u32,
        );
        let sym = self.syms.fun(f).sym;
        let name = self.syms.name(sym);
        let (kind, auxiliary) = (super::pred_kind(name), name.starts_with("o_"));
        self.others = true;
        self.region
            .preds
            .push(Pred::new(f, pol, kind, sym, auxiliary));
        self.region.pred_by_fun.insert((f, pol), id);
        id
    }

    /// Lowers `gc` (a fact, an outer dual or a clause dual of a fact) as a clause of `pid`,
    /// with the slots `compile`'s lowering gives it.
    fn clause(&mut self, gc: &GenClause, pid: PredId) -> ClauseId {
        let mut slots = Slots::default();
        let head: Vec<TermTpl> = gc.head.iter().map(|t| self.tpl(t, &mut slots)).collect();
        let body: Vec<GoalTpl> = gc.body.iter().map(|g| self.goal(g, &mut slots)).collect();
        let id = ClauseId(self.region.base_clauses + self.region.clauses.len() as u32);
        let c = gc.lowered(&mut self.syms, pid, head, body, &slots);
        self.region.clauses.push(c);
        id
    }

    fn tpl(&mut self, t: &Term, slots: &mut Slots) -> TermTpl {
        crate::stack::grow(|| tpl(&mut self.syms, t, slots))
    }

    /// The goals of fact duals: `X = t`, `X \= t`, `not q(..)`, `forall(V, G)`.
    fn goal(&mut self, g: &Term, slots: &mut Slots) -> GoalTpl {
        crate::stack::grow(|| {
            match g {
                Term::Compound(n, a) if &**n == "not" && a.len() == 1 => {
                    let inner = &a[0];
                    let pid = self.pred(
                        inner.name().unwrap_or(""),
                        inner.arity() as u32,
                        Polarity::Neg,
                    );
                    let args = inner.args().iter().map(|x| self.tpl(x, slots)).collect();
                    GoalTpl::Not(pid, args)
                }
                Term::Compound(n, a) if &**n == "forall" && a.len() == 2 => {
                    let mut vars = Vec::new();
                    let mut cur = g;
                    while let Term::Compound(n, a) = cur
                        && &**n == "forall"
                        && a.len() == 2
                        && let Term::Var(v) = &a[0]
                    {
                        let k = slots.len() as u32;
                        vars.push(*slots.entry(*v).or_insert(VarSlot(k)));
                        cur = &a[1];
                    }
                    let body = self.goal(cur, slots);
                    GoalTpl::Forall(vars, Box::new(body))
                }
                Term::Compound(n, a) if a.len() == 2 && (&**n == "=" || &**n == "\\=") => {
                    let b = if &**n == "=" {
                        BuiltinId::Unify
                    } else {
                        BuiltinId::NotUnify
                    };
                    let args = a.iter().map(|x| self.tpl(x, slots)).collect();
                    GoalTpl::Builtin(b, args)
                }
                // fact duals contain nothing else; keep a failing goal rather than panic
                _ => GoalTpl::Builtin(BuiltinId::Fail, vec![]),
            }
        })
    }

    fn finish(mut self) -> CompiledProgram {
        let base = self.base;
        let base_n = base.clauses.len();
        let n = self.region.preds.len();
        let mut indexes = Vec::with_capacity(n);
        {
            let region_clauses = &self.region.clauses;
            let clause = |c: ClauseId| {
                let i = c.0 as usize;
                if i < base_n {
                    &base.clauses[i]
                } else {
                    &region_clauses[i - base_n]
                }
            };
            for p in &self.region.preds {
                if p.lazy_row != NO_SLOT {
                    // a clause dual's head is distinct variables: nothing to index
                    indexes.push(FirstArgIndex::default());
                    continue;
                }
                indexes.push(build_index_with(
                    &clause,
                    &p.clauses,
                    self.syms.fun_arity(p.fun),
                ));
            }
        }
        for (p, ix) in self.region.preds.iter_mut().zip(indexes) {
            p.index = ix;
        }
        let mut prog = CompiledProgram {
            symbols: self.syms,
            region: None,
            ..base.clone()
        };
        let n_dyn = base.dynamic.len();
        prog.region = Some(Arc::new(self.region));
        let mut tables = FactTables::default();
        for i in 0..n_dyn {
            let pos = base.dynamic[i];
            tables.add_pred(&prog, pos);
            if let Some(neg) = base.preds[pos.0 as usize].complement {
                tables.add_pred(&prog, neg);
            }
        }
        if let Some(r) = prog.region.as_mut().and_then(Arc::get_mut) {
            r.facts = tables;
        }
        prog
    }
}

/// A template of `t` (as `compile` lowers a term), names interned into `syms`.
fn tpl(syms: &mut Interner, t: &Term, slots: &mut Slots) -> TermTpl {
    super::term_tpl(syms, t, slots)
}

/// The positive clause of table fact `r` (head arguments `args`) at `at`, of predicate
/// `pos` (as `compile` lowers a user fact).
fn fact_clause(syms: &mut Interner, pos: PredId, args: &[Term], r: &Rule, at: &SrcPos) -> Clause {
    let mut slots = Slots::default();
    let head: Vec<TermTpl> = args.iter().map(|t| tpl(syms, t, &mut slots)).collect();
    let mut var_names = vec![None; slots.len()];
    for (v, s) in &slots {
        if let Some(n) = r.var_names.get(v.0 as usize)
            && &**n != "_"
        {
            var_names[s.0 as usize] = Some(syms.intern(n));
        }
    }
    Clause {
        pred: pos,
        head,
        body: Vec::new(),
        nvars: slots.len() as u32,
        var_names,
        origin: Origin {
            pos: Some(at.clone()),
            generated: r.generated,
        },
    }
}

/// The constant a table fact's row is skippable on (`compile::facts`): its first argument
/// when that is an atom or an integer (never with `--plaindual`).
fn lazy_key(head: &[TermTpl], dopts: DualOpts) -> Option<IndexKey> {
    if dopts.plain {
        return None;
    }
    match head.first() {
        Some(TermTpl::Atom(a)) => Some(IndexKey::Atom(*a)),
        Some(TermTpl::Num(crate::syntax::ast::Number::Int(n))) => Some(IndexKey::Int(*n)),
        _ => None,
    }
}

/// What a version edited in place (by [`patch_version`] or [`rebuild_version`]) needs
/// from the one it replaces: `names` extend `prog`'s (`names_extend`; no name id of `prog`
/// lies beyond them) and both versions have a table per dynamic predicate of `base`.
fn editable(
    prog: &CompiledProgram,
    base: &CompiledProgram,
    names: &VersionNames,
    names_extend: bool,
    prev: &[&[TableFact]],
    tables: &[Vec<TableFact>],
) -> bool {
    let n_dyn = base.dynamic.len();
    names_extend
        && prev.len() == n_dyn
        && tables.len() == n_dyn
        && prog.symbols.len() <= names.symbols.len()
        && prog.symbols.functor_count() <= names.symbols.functor_count()
}

/// Turns `prog`, the version built (by [`build_version_named`] or this function) from
/// the tables `prev` over `base` with `names` and `dopts`, into the version of `tables`
/// in place, when that is a small edit: every table has as many facts as before and every
/// fact's clause dual is lazy with as many clauses as the fact it replaces (then every
/// clause and predicate id stays). Only the changed facts are lowered again (a fact is
/// unchanged when it is the same shared row, `Arc::ptr_eq`), the positions of the others
/// are updated, and the indexes and fact tables of the predicates with a changed fact are
/// rebuilt. The result is what [`build_version_named`] builds for `tables` (interned
/// names included: the new facts' new names get the ids a fresh build would give them).
///
/// `names_extend` tells that `names` extend `prog`'s names ([`VersionNames::absorb`]
/// returned true for it): the version then takes `names` as they are now (what a fresh
/// build starts from) without changing any id it holds.
///
/// Returns false, leaving `prog` in an unspecified state to be dropped, when the edit is
/// not small (or `prog` shares its region).
pub fn patch_version(
    prog: &mut CompiledProgram,
    base: &CompiledProgram,
    names: &VersionNames,
    names_extend: bool,
    prev: &[&[TableFact]],
    tables: &[Vec<TableFact>],
    dopts: DualOpts,
) -> bool {
    let n_dyn = base.dynamic.len();
    if !editable(prog, base, names, names_extend, prev, tables)
        || prev.iter().zip(tables).any(|(p, t)| p.len() != t.len())
    {
        return false;
    }
    // the names a fresh build starts from (they extend the version's)
    prog.symbols = names.symbols.clone();
    let n_facts: usize = tables.iter().map(Vec::len).sum();
    let syms = &mut prog.symbols;
    let ok = (|| {
        let region = Arc::get_mut(prog.region.as_mut()?)?;
        let base_clauses = region.base_clauses as usize;
        let base_preds = region.base_preds as usize;
        let n_over = region.n_over as usize;
        // every fact's dual is lazy (no forall helpers: positions live in their clauses)
        if region.lazy_rows.len() != n_facts || region.preds.len() != n_over + n_facts {
            return None;
        }
        let mut changed = vec![false; n_dyn];
        let mut j = 0;
        for i in 0..n_dyn {
            let pos = base.dynamic[i];
            let bp = &base.preds[pos.0 as usize];
            let n_rules = bp.clauses.len();
            if region.preds[2 * i].clauses.len() != n_rules + tables[i].len() {
                return None;
            }
            for (k, (old, new)) in prev[i].iter().zip(&tables[i]).enumerate() {
                let lazy = &region.lazy_rows[j];
                let fact = region.preds[2 * i].clauses[n_rules + k];
                let (row, first) = (lazy.row, lazy.first);
                let ci = (fact.0 as usize).checked_sub(base_clauses)?;
                if lazy.fact != fact || (row.0 as usize) < base_preds || ci >= region.clauses.len()
                {
                    return None;
                }
                let rp = n_over + row.0 as usize - base_preds;
                if Arc::ptr_eq(&old.rule, &new.rule) {
                    // the same fact: only its position may be new (the clauses of its dual,
                    // when generated, hold it too)
                    let c = &mut region.clauses[ci];
                    if c.origin.pos.as_ref() != Some(&new.pos) {
                        c.origin.pos = Some(new.pos.clone());
                        let key = region.lazy_rows[j].key.clone();
                        region.lazy_rows[j] = LazyRow::new(row, fact, first, dopts.plain, key);
                    }
                } else {
                    let h = new.rule.head.as_ref()?;
                    let c = fact_clause(syms, pos, h.args(), &new.rule, &new.pos);
                    if lazy_equation_count(&c.head) != Some(region.preds[rp].clauses.len()) {
                        return None;
                    }
                    let key = lazy_key(&c.head, dopts);
                    region.clauses[ci] = c;
                    region.lazy_rows[j] = LazyRow::new(row, fact, first, dopts.plain, key);
                    changed[i] = true;
                }
                j += 1;
            }
            // the outer dual's position: the first rule's, else the first fact's
            if let Some(neg) = bp.complement
                && let Some(&outer) = region.preds[2 * i + 1].clauses.first()
            {
                let first_pos = if n_rules > 0 {
                    base.clause(bp.clauses[0]).origin.pos.clone()
                } else {
                    tables[i].first().map(|f| f.pos.clone())
                };
                let oi = (outer.0 as usize).checked_sub(base_clauses)?;
                let oc = region.clauses.get_mut(oi)?;
                if oc.pred != neg {
                    return None;
                }
                if !oc.body.is_empty() {
                    oc.origin.pos = first_pos;
                }
            }
        }
        // indexes of the changed predicates, as `finish` builds them
        for i in (0..n_dyn).filter(|&i| changed[i]) {
            let arity = syms.fun_arity(region.preds[2 * i].fun);
            let ix = {
                let region_clauses = &region.clauses;
                let clause = |c: ClauseId| {
                    let k = c.0 as usize;
                    if k < base_clauses {
                        &base.clauses[k]
                    } else {
                        &region_clauses[k - base_clauses]
                    }
                };
                build_index_with(&clause, &region.preds[2 * i].clauses, arity)
            };
            region.preds[2 * i].index = ix;
        }
        Some(changed)
    })();
    let Some(changed) = ok else { return false };
    // the fact tables of the changed predicates (they read the patched program)
    add_changed_tables(prog, base, &changed)
}

/// Builds the fact tables of the dynamic predicates `changed` marks (both polarities) into
/// `prog`'s region; they read `prog` as it is now. False when the region is shared.
fn add_changed_tables(
    prog: &mut CompiledProgram,
    base: &CompiledProgram,
    changed: &[bool],
) -> bool {
    let Some(mut facts) = prog
        .region
        .as_mut()
        .and_then(Arc::get_mut)
        .map(|r| std::mem::take(&mut r.facts))
    else {
        return false;
    };
    for (&pos, _) in base.dynamic.iter().zip(changed).filter(|(_, c)| **c) {
        facts.add_pred(prog, pos);
        if let Some(neg) = base.preds[pos.0 as usize].complement {
            facts.add_pred(prog, neg);
        }
    }
    if let Some(r) = prog.region.as_mut().and_then(Arc::get_mut) {
        r.facts = facts;
    }
    true
}

/// A predicate that holds nothing (what a moved-out slot keeps).
fn empty_pred() -> Pred {
    Pred::new(
        FunId(0),
        Polarity::Pos,
        PredKind::User,
        crate::symbols::Sym(0),
        false,
    )
}

/// A clause that holds nothing (what a moved-out slot keeps).
fn empty_clause() -> Clause {
    Clause {
        pred: PredId(0),
        head: Vec::new(),
        body: Vec::new(),
        nvars: 0,
        var_names: Vec::new(),
        origin: Origin {
            pos: None,
            generated: false,
        },
    }
}

/// `c` moved by `delta` when it is a region clause (ids from `base_clauses`).
fn shift(c: &mut ClauseId, base_clauses: u32, delta: i64) {
    if c.0 >= base_clauses && c.0 < LAZY_FIRST {
        c.0 = (i64::from(c.0) + delta) as u32;
    }
}

/// [`patch_version`] for a change that adds or removes facts: `prog`'s region is taken
/// apart and the version of `tables` is put together from its pieces — the same facts
/// (the same shared rows) keep their lowered clauses, the rows' predicates are reused by
/// position (a row's name is its position), the predicates whose facts are all the same
/// keep their index and fact tables (their clause ids moved), and only new facts are
/// lowered and the changed predicates' indexes and tables rebuilt, in the layout
/// [`build_version_named`] gives them. The result equals a fresh build.
///
/// Returns false (leaving `prog` in an unspecified state to be dropped) when a version
/// holds a fact whose dual needs a forall helper, or `prog` shares its region.
pub fn rebuild_version(
    prog: &mut CompiledProgram,
    base: &CompiledProgram,
    names: &VersionNames,
    names_extend: bool,
    prev: &[&[TableFact]],
    tables: &[Vec<TableFact>],
    dopts: DualOpts,
) -> bool {
    let n_dyn = base.dynamic.len();
    if !editable(prog, base, names, names_extend, prev, tables) || !names.rows_unique {
        return false;
    }
    let old_facts: usize = prev.iter().map(|t| t.len()).sum();
    let n_facts: usize = tables.iter().map(Vec::len).sum();
    let Some(region) = prog.region.as_mut().and_then(Arc::get_mut) else {
        return false;
    };
    let n_over = region.n_over as usize;
    if region.lazy_rows.len() != old_facts || region.preds.len() != n_over + old_facts {
        return false;
    }
    for (i, &pos) in base.dynamic.iter().enumerate() {
        let n_rules = base.preds[pos.0 as usize].clauses.len();
        let rows = &names.rows[i];
        if rows.len() < n_rules + tables[i].len()
            || rows[..n_rules].iter().any(|r| r.base.is_none())
            || rows[n_rules..n_rules + tables[i].len()]
                .iter()
                .any(|r| r.base.is_some())
            || region.preds[2 * i].clauses.len() != n_rules + prev[i].len()
        {
            return false;
        }
    }
    prog.symbols = names.symbols.clone();
    let syms = &mut prog.symbols;
    let mut old = std::mem::take(region);
    let base_clauses = old.base_clauses;
    let base_preds = old.base_preds;
    let mut new = FactRegion {
        n_over: old.n_over,
        base_preds,
        base_clauses,
        ..Default::default()
    };
    new.clauses.reserve(n_facts + n_dyn);
    new.preds.reserve(n_over + n_facts);
    new.lazy_rows.reserve(n_facts);
    new.lazy_of.reserve(old.lazy_of.len());
    // old region predicate (index past the replacements) -> new id, for `pred_by_fun`
    let mut remap = vec![u32::MAX; old_facts];
    let mut fresh_rows: Vec<(FunId, PredId)> = Vec::new();
    let mut changed = vec![false; n_dyn];
    let mut deltas = vec![0i64; n_dyn];
    for i in 0..n_dyn {
        new.preds
            .push(std::mem::replace(&mut old.preds[2 * i], empty_pred()));
        new.preds
            .push(std::mem::replace(&mut old.preds[2 * i + 1], empty_pred()));
    }
    let mut old_lazy = 0usize;
    for (i, &pos) in base.dynamic.iter().enumerate() {
        let bp = &base.preds[pos.0 as usize];
        let n_rules = bp.clauses.len();
        let (old_t, new_t) = (prev[i], &tables[i]);
        let same = old_t.len() == new_t.len()
            && old_t
                .iter()
                .zip(new_t)
                .all(|(a, b)| Arc::ptr_eq(&a.rule, &b.rule));
        changed[i] = !same;
        let old_ids: Vec<ClauseId> = new.preds[2 * i].clauses[n_rules..].to_vec();
        let old_rows: Vec<PredId> = (0..old_t.len())
            .map(|k| old.lazy_rows[old_lazy + k].row)
            .collect();
        old_lazy += old_t.len();
        // the old facts by shared row, for a changed table (each used once)
        let mut by_rule: FxHashMap<*const Rule, usize> = FxHashMap::default();
        if !same {
            by_rule.reserve(old_t.len());
            for (k, f) in old_t.iter().enumerate().rev() {
                by_rule.insert(Arc::as_ptr(&f.rule), k);
            }
        }
        let first_new = new.base_clauses + new.clauses.len() as u32;
        if let Some(&o) = old_ids.first() {
            deltas[i] = i64::from(first_new) - i64::from(o.0);
        }
        new.preds[2 * i].clauses.truncate(n_rules);
        let mut rows: Vec<PredId> = Vec::with_capacity(new_t.len());
        for (k, tf) in new_t.iter().enumerate() {
            let reuse = if same {
                Some(k)
            } else {
                by_rule.remove(&Arc::as_ptr(&tf.rule))
            };
            let mut c = match reuse {
                Some(k0) => {
                    let ci = (old_ids[k0].0 - base_clauses) as usize;
                    let mut c = std::mem::replace(&mut old.clauses[ci], empty_clause());
                    if c.origin.pos.as_ref() != Some(&tf.pos) {
                        c.origin.pos = Some(tf.pos.clone());
                    }
                    c
                }
                None => {
                    let Some(h) = &tf.rule.head else {
                        return false;
                    };
                    fact_clause(syms, pos, h.args(), &tf.rule, &tf.pos)
                }
            };
            let Some(n_eq) = lazy_equation_count(&c.head) else {
                return false;
            };
            let key = lazy_key(&c.head, dopts);
            c.pred = pos;
            let fact = ClauseId(new.base_clauses + new.clauses.len() as u32);
            new.clauses.push(c);
            new.preds[2 * i].clauses.push(fact);
            // the row's predicate: the one of the same position, else a new one
            let li = new.lazy_rows.len() as u32;
            let first = ClauseId(LAZY_FIRST + new.lazy_of.len() as u32);
            let row = PredId(base_preds + (new.preds.len() - n_over) as u32);
            let mut rp = match old_rows.get(k) {
                Some(&r) => {
                    let j = r.0 as usize - base_preds as usize;
                    remap[j] = row.0;
                    std::mem::replace(&mut old.preds[n_over + j], empty_pred())
                }
                None => {
                    let r = &names.rows[i][n_rules + k];
                    fresh_rows.push((r.fun, row));
                    r.new_pred()
                }
            };
            rp.lazy_row = li;
            rp.clauses.clear();
            rp.clauses
                .extend((0..n_eq as u32).map(|j| ClauseId(first.0 + j)));
            new.preds.push(rp);
            new.lazy_of.extend(std::iter::repeat_n(li, n_eq));
            new.lazy_rows
                .push(LazyRow::new(row, fact, first, dopts.plain, key));
            rows.push(row);
        }
        let Some(neg) = bp.complement else { continue };
        // the outer dual: the old clause, its row goals renumbered
        let arity = base.symbols.fun_arity(bp.fun);
        let oc = new.preds[2 * i + 1].clauses.first().copied();
        let mut outer = match oc {
            Some(o) if o.0 >= base_clauses => std::mem::replace(
                &mut old.clauses[(o.0 - base_clauses) as usize],
                empty_clause(),
            ),
            _ => return false,
        };
        if outer.pred != neg || outer.body.len() != n_rules + old_t.len() {
            return false;
        }
        outer.body.truncate(n_rules + new_t.len());
        for (g, &row) in outer.body[n_rules..].iter_mut().zip(&rows) {
            match g {
                GoalTpl::Not(r, _) => *r = row,
                _ => return false,
            }
        }
        let head: Vec<TermTpl> = (0..arity).map(|v| TermTpl::Var(VarSlot(v))).collect();
        for &row in &rows[outer.body.len() - n_rules..] {
            outer.body.push(GoalTpl::Not(row, head.clone()));
        }
        let first_pos = if n_rules > 0 {
            base.clause(bp.clauses[0]).origin.pos.clone()
        } else {
            new_t.first().map(|f| f.pos.clone())
        };
        outer.origin.pos = if outer.body.is_empty() {
            None
        } else {
            first_pos
        };
        let id = ClauseId(new.base_clauses + new.clauses.len() as u32);
        new.clauses.push(outer);
        new.preds[2 * i + 1].clauses.clear();
        new.preds[2 * i + 1].clauses.push(id);
    }
    // names of the rows: moved ones renumbered, dropped ones gone, new ones added
    let mut by_fun = std::mem::take(&mut old.pred_by_fun);
    by_fun.retain(|_, p| {
        let j = p.0 as usize - base_preds as usize;
        match remap.get(j) {
            Some(&n) if n != u32::MAX => {
                p.0 = n;
                true
            }
            _ => false,
        }
    });
    for (f, p) in fresh_rows {
        by_fun.insert((f, Polarity::Neg), p);
    }
    new.pred_by_fun = by_fun;
    // indexes: moved for unchanged tables, rebuilt for the others
    for i in 0..n_dyn {
        if changed[i] {
            let arity = syms.fun_arity(new.preds[2 * i].fun);
            let ix = {
                let region_clauses = &new.clauses;
                let clause = |c: ClauseId| {
                    let k = c.0 as usize;
                    if k < base_clauses as usize {
                        &base.clauses[k]
                    } else {
                        &region_clauses[k - base_clauses as usize]
                    }
                };
                build_index_with(&clause, &new.preds[2 * i].clauses, arity)
            };
            new.preds[2 * i].index = ix;
        } else {
            let ix = &mut new.preds[2 * i].index;
            for v in ix.by_key.values_mut() {
                for c in v {
                    shift(c, base_clauses, deltas[i]);
                }
            }
            for c in &mut ix.var_clauses {
                shift(c, base_clauses, deltas[i]);
            }
        }
    }
    // fact tables: moved for unchanged tables (their clause ids shifted)
    let mut facts = std::mem::take(&mut old.facts);
    for (i, &pos) in base.dynamic.iter().enumerate() {
        if changed[i] {
            continue;
        }
        let Some(neg) = base.preds[pos.0 as usize].complement else {
            continue;
        };
        if let Some(t) = facts.ground.get_mut(&neg) {
            for v in t.values_mut() {
                for c in v {
                    shift(c, base_clauses, deltas[i]);
                }
            }
        }
        // the skip index names the outer dual clause, which has a new id
        if let Some(sk) = facts.skip.get_mut(&neg)
            && let Some(&o) = new.preds[2 * i + 1].clauses.first()
        {
            sk.clause = o;
        }
    }
    new.facts = facts;
    *Arc::get_mut(prog.region.as_mut().expect("checked")).expect("checked") = new;
    drop(old);
    add_changed_tables(prog, base, &changed)
}

/// The number of clauses of the clause dual of a fact with head `head` (its normalized
/// head equations, docs/scasp-engine.md §2.2), when the dual needs no forall helper (every variable occurs as a
/// direct argument), without allocating.
fn lazy_equation_count(head: &[TermTpl]) -> Option<usize> {
    let direct = |s: VarSlot| head.contains(&TermTpl::Var(s));
    fn vars_ok(t: &TermTpl, direct: &dyn Fn(VarSlot) -> bool) -> bool {
        crate::stack::grow(|| match t {
            TermTpl::Var(s) => direct(*s),
            TermTpl::Compound(_, args) => args.iter().all(|a| vars_ok(a, direct)),
            _ => true,
        })
    }
    let mut k = 0;
    for (i, a) in head.iter().enumerate() {
        match a {
            TermTpl::Var(s) => {
                if head[..i].contains(&TermTpl::Var(*s)) {
                    k += 1;
                }
            }
            TermTpl::Compound(..) => {
                if !vars_ok(a, &direct) {
                    return None;
                }
                k += 1;
            }
            _ => k += 1,
        }
    }
    Some(k)
}

fn max_var(terms: &[Term]) -> u32 {
    let mut m = 0;
    for t in terms {
        t.for_each_var(&mut |v| m = m.max(v.0 + 1));
    }
    m
}
