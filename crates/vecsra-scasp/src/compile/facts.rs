//! Fact tables for the fast fact duals (docs/scasp-engine.md §6.5 items 1 and 5, §6.6), built
//! once per compiled program (and once per fact version of a dynamic program, see
//! `dynamic.rs`), never per query.
//!
//! Two tables, both keyed by the `PredId` of a dual `not p`:
//!
//! - [`FactTables::ground`]: for a predicate made only of ground facts, a hash of each
//!   fact's arguments. A ground `not p(t)` is then decided by one probe (docs/scasp-engine.md §6.5 item 5).
//! - [`FactTables::skip`]: the first-argument skip of the outer dual
//!   `not p(X..) :- not o_p_1(X..), ..., not o_p_m(X..)`. Row `i` is *skippable on key
//!   `c'`* when the clause dual `not o_p_i` is exactly the one of a fact whose first
//!   argument is the constant `c'` (an atom or a small integer): its first clause is
//!   `not o_p_i(V1, ..) :- V1 \= c'` and every later clause starts with `V1 = c'` (and no
//!   forall helper). For a call whose first argument is bound to a constant `c` with a
//!   different key, `not o_p_i` then succeeds at its first clause with no binding, no
//!   constraint and no alternative that can succeed, so the machine does not run it; the
//!   rows that remain run exactly as in the generic dual, in the same order. The skipped
//!   nodes are put back into the justification tree when it is built
//!   (`justify.rs`, [`skipped_row_node`]), so trees — and the variable names that depend
//!   on them — are unchanged; their proved-log entries are not recorded (they can never
//!   change a later verdict: an `o_p_i` goal is never an ancestor, its positive twin never
//!   exists, and an identical later ground `not o_p_i` goal is preceded by its identical
//!   parent `not p`, which the "already proved" check catches first).

use super::code::{
    BuiltinId, ClauseId, CompiledProgram, GoalTpl, IndexKey, Polarity, Pred, PredId, TermTpl,
};
use crate::syntax::ast::Number;
use crate::term::{hash_mix as mix, hash_number};
use rustc_hash::FxHashMap;

/// The fact tables of one compiled program (one fact version).
#[derive(Clone, Debug, Default)]
pub struct FactTables {
    /// Dual `PredId` → argument hash → facts with that hash (ground fact-only predicates).
    pub ground: FxHashMap<PredId, FxHashMap<u64, Vec<ClauseId>>>,
    /// Dual `PredId` → first-argument skip index of its outer dual clause.
    pub skip: FxHashMap<PredId, DualSkip>,
}

/// The first-argument skip index of one outer dual clause (the rows are the body goals
/// `not o_p_i(..)` of `clause`, from 0).
#[derive(Clone, Debug)]
pub struct DualSkip {
    /// The outer dual clause.
    pub clause: ClauseId,
    /// Number of rows (body goals).
    pub rows: u32,
    /// Key → rows that must run for a call whose first argument has that key: the rows
    /// skippable on that same key and the rows never skippable, in row order.
    pub by_key: FxHashMap<IndexKey, Vec<u32>>,
    /// Rows never skippable (the answer for a key absent from `by_key`).
    pub always: Vec<u32>,
    /// Per row, the constant it is skippable on (`None`: never skipped).
    pub row_key: Vec<Option<IndexKey>>,
    /// `named[r]`: how many rows before `r` are skippable on an atom or an integer (the
    /// rows a skipped run shows in a tree, `solve::facts::row_nodes`); `rows + 1` entries.
    pub named: Vec<u32>,
}

impl DualSkip {
    /// The rows to run for a call whose first argument has key `k`.
    pub fn lookup(&self, k: &IndexKey) -> &[u32] {
        self.by_key.get(k).map(|v| &v[..]).unwrap_or(&self.always)
    }
}

/// Hash of a ground template (`None` when it has variables or strings); must agree with
/// the machine's hash of heap terms.
pub(crate) fn hash_tpl(t: &TermTpl) -> Option<u64> {
    crate::stack::grow(|| {
        Some(match t {
            TermTpl::Var(_) => return None,
            TermTpl::Atom(s) => mix(1, s.0 as u64),
            TermTpl::Num(Number::Int(i)) => mix(2, *i as u64),
            TermTpl::Num(n) => mix(4, hash_number(n)),
            TermTpl::Str(_) => return None,
            TermTpl::Compound(f, args) => {
                let mut h = mix(3, f.0 as u64);
                for a in args {
                    h = mix(h, hash_tpl(a)?);
                }
                h
            }
        })
    })
}

/// The key a skippable row is skipped on: atoms and small integers only (their
/// unifiability is identity of the key).
fn skip_key(t: &TermTpl) -> Option<IndexKey> {
    match t {
        TermTpl::Atom(s) => Some(IndexKey::Atom(*s)),
        TermTpl::Num(Number::Int(i)) => Some(IndexKey::Int(*i)),
        _ => None,
    }
}

/// The constant row `not o_p_i` (predicate `row`) is skippable on, if any (see the module
/// documentation for the exact shape required).
fn row_skip_key<'p>(
    pred: &dyn Fn(PredId) -> &'p Pred,
    clause: &dyn Fn(ClauseId) -> &'p super::code::Clause,
    lazy: &dyn Fn(PredId) -> Option<Option<IndexKey>>,
    row: PredId,
) -> Option<IndexKey> {
    let p = pred(row);
    if p.polarity != Polarity::Neg || p.clauses.is_empty() {
        return None;
    }
    if let Some(k) = lazy(row) {
        // a table fact's row, not generated: its key is known from the fact
        return k;
    }
    let c0 = clause(p.clauses[0]);
    let TermTpl::Var(h0) = c0.head.first()? else {
        return None;
    };
    // the head must be distinct variables (a normalized dual head)
    let mut seen = Vec::with_capacity(c0.head.len());
    for h in &c0.head {
        match h {
            TermTpl::Var(s) if !seen.contains(s) => seen.push(*s),
            _ => return None,
        }
    }
    let key_of = |g: &GoalTpl, want: BuiltinId| -> Option<IndexKey> {
        match g {
            GoalTpl::Builtin(b, args) if *b == want && args.len() == 2 => match &args[0] {
                TermTpl::Var(s) if s == h0 => skip_key(&args[1]),
                _ => None,
            },
            _ => None,
        }
    };
    if c0.body.len() != 1 {
        return None;
    }
    let k = key_of(&c0.body[0], BuiltinId::NotUnify)?;
    for &c in &p.clauses[1..] {
        let cl = clause(c);
        if cl.head != c0.head {
            return None;
        }
        if key_of(cl.body.first()?, BuiltinId::Unify)? != k {
            return None;
        }
    }
    Some(k)
}

/// The skip index of dual `dual` (whose single clause is an outer dual over clause-dual
/// rows), or `None` when no row is skippable.
pub(crate) fn dual_skip<'p>(
    pred: &dyn Fn(PredId) -> &'p Pred,
    clause: &dyn Fn(ClauseId) -> &'p super::code::Clause,
    lazy: &dyn Fn(PredId) -> Option<Option<IndexKey>>,
    dual: PredId,
) -> Option<DualSkip> {
    let d = pred(dual);
    if d.polarity != Polarity::Neg || d.clauses.len() != 1 {
        return None;
    }
    let cid = d.clauses[0];
    let outer = clause(cid);
    // the outer dual: head of distinct variables, body of `not o_p_i(head vars)` goals
    let mut row_key = Vec::with_capacity(outer.body.len());
    for g in &outer.body {
        match g {
            GoalTpl::Not(row, args) if args == &outer.head && !outer.head.is_empty() => {
                row_key.push(row_skip_key(pred, clause, lazy, *row));
            }
            _ => return None,
        }
    }
    if row_key.iter().all(Option::is_none) {
        return None;
    }
    let mut by_key: FxHashMap<IndexKey, Vec<u32>> = FxHashMap::default();
    let mut always = Vec::new();
    for (i, k) in row_key.iter().enumerate() {
        match k {
            Some(k) => match by_key.get_mut(k) {
                Some(rows) => rows.push(i as u32),
                None => {
                    by_key.insert(k.clone(), vec![i as u32]);
                }
            },
            None => always.push(i as u32),
        }
    }
    // merge the never-skippable rows into every key's list, keeping row order (each list
    // is sorted already)
    if !always.is_empty() {
        for rows in by_key.values_mut() {
            rows.extend_from_slice(&always);
            rows.sort_unstable();
        }
    }
    let mut named = Vec::with_capacity(row_key.len() + 1);
    let mut n = 0u32;
    named.push(0);
    for k in &row_key {
        n += matches!(k, Some(IndexKey::Atom(_) | IndexKey::Int(_))) as u32;
        named.push(n);
    }
    Some(DualSkip {
        clause: cid,
        rows: row_key.len() as u32,
        by_key,
        always,
        row_key,
        named,
    })
}

/// The ground-probe table of positive predicate `p` (all clauses ground facts), if any.
pub(crate) fn ground_table<'p>(
    clause: &dyn Fn(ClauseId) -> &'p super::code::Clause,
    p: &Pred,
) -> Option<FxHashMap<u64, Vec<ClauseId>>> {
    if p.polarity != Polarity::Pos || p.clauses.is_empty() {
        return None;
    }
    let mut table: FxHashMap<u64, Vec<ClauseId>> =
        FxHashMap::with_capacity_and_hasher(p.clauses.len(), Default::default());
    for &c in &p.clauses {
        let cl = clause(c);
        if !cl.body.is_empty() {
            return None;
        }
        let mut h = 0u64;
        for a in &cl.head {
            h = mix(h, hash_tpl(a)?);
        }
        table.entry(h).or_default().push(c);
    }
    Some(table)
}

impl FactTables {
    /// The tables of every predicate of `prog`.
    pub fn build(prog: &CompiledProgram) -> FactTables {
        let mut t = FactTables::default();
        let n = prog.pred_count();
        for i in 0..n {
            t.add_pred(prog, PredId(i as u32));
        }
        t
    }

    /// Adds (or replaces) the tables of predicate `id` (either polarity; the tables are
    /// keyed by the dual).
    pub(crate) fn add_pred(&mut self, prog: &CompiledProgram, id: PredId) {
        let pred = |i: PredId| prog.pred(i);
        let clause = |c: ClauseId| prog.clause(c);
        let lazy = |r: PredId| prog.lazy_row(r).map(|l| l.key.clone());
        let p = prog.pred(id);
        match p.polarity {
            Polarity::Pos => {
                let Some(dual) = p.complement else { return };
                if prog.pred(dual).clauses.is_empty() {
                    return;
                }
                match ground_table(&clause, p) {
                    Some(tab) => {
                        self.ground.insert(dual, tab);
                    }
                    None => {
                        self.ground.remove(&dual);
                    }
                }
            }
            Polarity::Neg => {
                if !matches!(p.kind, super::code::PredKind::User) {
                    return;
                }
                match dual_skip(&pred, &clause, &lazy, id) {
                    Some(s) => {
                        self.skip.insert(id, s);
                    }
                    None => {
                        self.skip.remove(&id);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compile::{CompileOptions, compile};
    use crate::program::{NoFiles, parse_program_with};

    fn prog(src: &str, opts: &CompileOptions) -> CompiledProgram {
        let (p, d) = parse_program_with("t.pl", src, &NoFiles);
        assert!(d.iter().all(|d| !d.is_error()), "{d:?}");
        compile(&p, opts).program
    }

    fn skip_rows(p: &CompiledProgram, name: &str, arity: u32) -> Option<DualSkip> {
        let id = p.lookup_pred_named(name, arity, Polarity::Neg)?;
        p.facts.skip.get(&id).cloned()
    }

    #[test]
    fn rows_of_facts_with_a_constant_first_argument_are_skippable() {
        let p = prog(
            "at(a, 1). at(b, 2). at(X, 3). at(a, 4). at(f(x), 5). at(7, Y). ?- at(a, X).",
            &CompileOptions::default(),
        );
        let s = skip_rows(&p, "at", 2).expect("skip index");
        assert_eq!(s.rows, 6);
        let a = p.symbols.lookup("a").unwrap();
        let b = p.symbols.lookup("b").unwrap();
        assert_eq!(
            s.row_key,
            vec![
                Some(IndexKey::Atom(a)),
                Some(IndexKey::Atom(b)),
                None,
                Some(IndexKey::Atom(a)),
                None,
                Some(IndexKey::Int(7)),
            ]
        );
        assert_eq!(s.lookup(&IndexKey::Atom(a)), &[0, 2, 3, 4]);
        assert_eq!(s.lookup(&IndexKey::Int(7)), &[2, 4, 5]);
        assert_eq!(s.lookup(&IndexKey::Int(8)), &[2, 4]);
    }

    #[test]
    fn variable_first_arguments_plain_duals_and_body_variables_are_never_skipped() {
        let p = prog(
            "q(X) :- r(X). q(b). q(a) :- r(a). r(a). ?- q(X).",
            &CompileOptions::default(),
        );
        let s = skip_rows(&p, "q", 1).expect("skip index");
        assert_eq!(s.row_key[0], None);
        assert!(s.row_key[1].is_some());
        // a rule with a constant first argument: `V1 \= a` first, then `V1 = a, not r(a)`
        assert!(s.row_key[2].is_some());
        // --plaindual: later clauses do not repeat `V1 = c`, so alternatives may succeed
        let p = prog(
            "q(a, b). q(b, c). ?- q(X, Y).",
            &CompileOptions {
                plain_dual: true,
                ..Default::default()
            },
        );
        assert!(skip_rows(&p, "q", 2).is_none());
        // a fact with a variable inside a compound gets a forall helper
        let p = prog(
            "s(a, f(Y)). s(b, c). ?- s(X, Y).",
            &CompileOptions::default(),
        );
        let s = skip_rows(&p, "s", 2).expect("skip index");
        assert_eq!(s.row_key[0], None);
        assert!(s.row_key[1].is_some());
    }

    #[test]
    fn ground_tables_cover_small_and_dynamic_fact_predicates() {
        let p = prog(
            "c(a). d(X) :- not c(X). ?- d(b).",
            &CompileOptions {
                dynamic: vec![("c".into(), 1)],
                ..Default::default()
            },
        );
        let dual = p.lookup_pred_named("c", 1, Polarity::Neg).unwrap();
        assert!(p.facts.ground.contains_key(&dual));
        let p = prog("c(a). c(X). ?- c(b).", &CompileOptions::default());
        let dual = p.lookup_pred_named("c", 1, Polarity::Neg).unwrap();
        assert!(!p.facts.ground.contains_key(&dual));
    }
}
