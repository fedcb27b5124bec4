//! CLP(Q) goals in the solver (docs/scasp-engine.md §3.9): posting `#=`-family constraints,
//! `#<>` as a choice (`#<` first, then `#>`), disequality on CLP(Q) variables (`#>` first,
//! then `#<`), projection of the constraints for printing, and the subsumption test of the
//! positive-loop check.

use super::machine::{Alt, Machine};
use crate::compile::code::BuiltinId;
use crate::constraints::clpq::{ClpStore, CmpOp, LinExpr};
use crate::symbols::Interner;
use crate::syntax::ast::{Number, Term};
use crate::term::{Addr, Cell, Heap};

impl Machine {
    /// The linear expression of the term at `a`; unbound variables become CLP(Q) variables.
    fn linexpr(&mut self, a: Addr) -> Option<LinExpr> {
        crate::stack::grow(|| {
            let d = self.heap.deref(a);
            match self.heap.cell(d) {
                Cell::Ref(_) => {
                    let id = match self.heap.clp_id(d) {
                        Some(id) => id,
                        None => {
                            self.heap.set_clp(d, d);
                            d
                        }
                    };
                    Some(LinExpr::var(id))
                }
                Cell::Int(_) | Cell::Float(_) | Cell::Num(_) => {
                    let n = self.heap.number(d)?.to_number();
                    LinExpr::number(&n).ok()
                }
                Cell::Fun(f) => {
                    let fu = self.syms().fun(f);
                    let name = self.syms().name(fu.sym).to_string();
                    match (name.as_str(), fu.arity) {
                        ("-", 1) => Some(self.linexpr(d + 1)?.neg()),
                        ("+", 1) => self.linexpr(d + 1),
                        ("+", 2) => Some(self.linexpr(d + 1)?.add(&self.linexpr(d + 2)?)),
                        ("-", 2) => Some(self.linexpr(d + 1)?.sub(&self.linexpr(d + 2)?)),
                        ("*", 2) => self.linexpr(d + 1)?.mul(&self.linexpr(d + 2)?).ok(),
                        ("/", 2) => self.linexpr(d + 1)?.div(&self.linexpr(d + 2)?).ok(),
                        _ => None,
                    }
                }
                _ => None,
            }
        })
    }

    /// Posts `x op y` for heap terms (forall stores).
    pub(crate) fn clp_post_addr(&mut self, x: Addr, op: CmpOp, y: Addr) -> bool {
        self.post(x, op, y)
    }

    /// The projection of CLP(Q) variable `v` as `(op, bound)` pairs (dump of docs/scasp-engine.md §3.6.1).
    pub(crate) fn clp_bounds(&self, v: Addr) -> Vec<(CmpOp, Number)> {
        let Some(id) = self.heap.clp_id(v) else {
            return Vec::new();
        };
        if self.clp.is_empty() {
            return Vec::new();
        }
        match self.clp.tc.store().projection(id) {
            Ok(p) => p
                .constraints()
                .into_iter()
                .map(|b| (b.op, Number::rational(b.value)))
                .collect(),
            Err(_) => Vec::new(),
        }
    }

    fn post(&mut self, x: Addr, op: CmpOp, y: Addr) -> bool {
        let (Some(l), Some(r)) = (self.linexpr(x), self.linexpr(y)) else {
            return false;
        };
        self.clp_post(&l, op, &r)
    }

    /// Posts `l op r` to the store; the store's work since the last post (this one's and
    /// that of the unifications of constrained variables in between) counts as steps, so
    /// that `max_steps` bounds a query whose time goes to the CLP(Q) store.
    fn clp_post(&mut self, l: &LinExpr, op: CmpOp, r: &LinExpr) -> bool {
        let ok = self.clp.post(&mut self.heap, l, op, r);
        let w = self.clp.tc.store().work();
        self.steps += w - self.clp_work_seen.min(w);
        self.clp_work_seen = w;
        ok
    }

    /// Posts a CLP(Q) constraint.
    pub(crate) fn clp_constraint(&mut self, b: BuiltinId, x: Addr, y: Addr) -> bool {
        let op = match b {
            BuiltinId::ClpEq => CmpOp::Eq,
            BuiltinId::ClpLt => CmpOp::Lt,
            BuiltinId::ClpGt => CmpOp::Gt,
            BuiltinId::ClpLe => CmpOp::Le,
            BuiltinId::ClpGe => CmpOp::Ge,
            BuiltinId::ClpNe => {
                let (Some(l), Some(r)) = (self.linexpr(x), self.linexpr(y)) else {
                    return false;
                };
                if self.clp.tc.store().ne_fails_quirk(&l, &r) {
                    return false;
                }
                self.push_choice(Alt::ClpSecond { a: x, b: y, op: 1 }, self.cur);
                return self.clp_post(&l, CmpOp::Lt, &r);
            }
            _ => return false,
        };
        self.post(x, op, y)
    }

    /// `var ≠ val` on a CLP(Q) variable: `#>`, then (a choice when `choice`) `#<`.
    pub(crate) fn clp_ne(&mut self, var: Addr, val: Addr, choice: bool) -> bool {
        if choice {
            self.push_choice(
                Alt::ClpSecond {
                    a: var,
                    b: val,
                    op: 2,
                },
                self.cur,
            );
            return self.post(var, CmpOp::Gt, val);
        }
        let mark = self.heap.trail.len() as u32;
        if self.post(var, CmpOp::Gt, val) {
            return true;
        }
        self.heap.undo_trail(mark);
        self.clp.undo_to(mark);
        self.post(var, CmpOp::Lt, val)
    }

    /// Second branch of a CLP(Q) choice: `op` 1 is `#>` (of `#<>`), 2 is `#<` (of `≠`).
    pub(crate) fn clp_second(&mut self, a: Addr, b: Addr, op: u8) -> bool {
        let op = if op == 1 { CmpOp::Gt } else { CmpOp::Lt };
        self.post(a, op, b)
    }

    /// True when `g` unifies with ancestor `p` and `g`'s CLP(Q) constraints entail `p`'s
    /// (argument by argument, for CLP(Q) variables).
    pub(crate) fn clp_subsumed(&mut self, g: Addr, p: Addr) -> bool {
        if self.clp.is_empty() {
            return false;
        }
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let syms = &prog.symbols;
        let (g, p) = (self.heap.deref(g), self.heap.deref(p));
        let n = match self.heap.cell(g) {
            Cell::Fun(f) => syms.fun_arity(f),
            _ => return false,
        };
        let mut any = false;
        for i in 0..n {
            let (x, y) = (self.heap.deref(g + 1 + i), self.heap.deref(p + 1 + i));
            match (self.heap.clp_id(x), self.heap.clp_id(y)) {
                (Some(a), Some(b)) if self.heap.is_var(x) && self.heap.is_var(y) => {
                    match self.clp.tc.store().var_entails(a, b) {
                        Ok(true) => any = true,
                        _ => return false,
                    }
                }
                _ => {
                    if !self.heap.identical(syms, x, y) {
                        return false;
                    }
                }
            }
        }
        any
    }
}

impl Machine {
    /// The CLP(Q) constraints of variable `v` as `(operator, bound)` pairs, projected onto
    /// `v` alone, in print order (empty for variables without CLP(Q) constraints).
    pub fn clp_constraints_of(
        &self,
        v: Addr,
        vars: &mut Vec<Addr>,
        syms: &Interner,
        heap: &Heap,
    ) -> Vec<(String, Term)> {
        let _ = (vars, syms);
        let Some(id) = heap.clp_id(v) else {
            return Vec::new();
        };
        if self.clp.is_empty() {
            return Vec::new();
        }
        let store: &ClpStore = self.clp.tc.store();
        let mut pr = store.projector();
        match pr.project(id) {
            Ok(bs) => bs
                .into_iter()
                .map(|b| {
                    (
                        b.op.name().to_string(),
                        Term::Num(Number::rational(b.value)),
                    )
                })
                .collect(),
            Err(_) => Vec::new(),
        }
    }

    /// The connected group of CLP(Q) variable `v` in the store, named by its smallest store
    /// id; `None` when `v` takes part in no active constraint.
    pub fn clp_group_of(&self, v: Addr, heap: &Heap) -> Option<u32> {
        let id = heap.clp_id(v)?;
        if self.clp.is_empty() {
            return None;
        }
        self.clp.tc.store().group_of(id).first().copied()
    }

    /// The oracle's `\+ A \= B` in the coinductive checks (docs/scasp-engine.md §3.3 rule 5): `A` and `B`
    /// unify with the constraints respected (a value in a variable's exclusion set, or
    /// outside its CLP(Q) bounds, does not unify with it); nothing stays bound.
    pub(crate) fn unifiable_constrained(&mut self, a: Addr, b: Addr) -> bool {
        // most relatives met by rule 5 clash at an argument (a cheap test, no binding)
        if self.heap.clash_at_top(&self.prog.symbols, a, b) {
            return false;
        }
        let mark = self.heap.trail.len() as u32;
        let ok = self.unify(a, b);
        self.heap.undo_trail(mark);
        self.clp.undo_to(mark);
        ok
    }

    /// The variant check of the coinductive checks (docs/scasp-engine.md §3.3): SWI's `=@=` compares attributed
    /// variables by their attributes, so two CLP(Q) variables are variants only when their
    /// constraints are; this engine compares their projections (`clpq/10`: `battery(B)`
    /// with `B` in `[30,100]` is no variant of a proved `not battery(B')` with `B' < 30`).
    /// DIVERGENCE: the oracle compares the whole attribute terms, which also hold the
    /// variable's links to others; two linked variables with equal projections but
    /// differently shaped relations are variants here and may not be there.
    pub(crate) fn goal_variant(&self, a: Addr, b: Addr) -> bool {
        let syms = &self.prog.symbols;
        let heap = &self.heap;
        if self.clp.is_empty() {
            return heap.variant(syms, a, b);
        }
        let store = self.clp.tc.store();
        heap.variant_by(syms, a, b, &|x, y| match (heap.clp_id(x), heap.clp_id(y)) {
            (Some(i), Some(j)) if i != j => match (store.projection(i), store.projection(j)) {
                (Ok(p), Ok(q)) => p == q,
                _ => false,
            },
            _ => true,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::api::{Engine, QueryLimits};

    fn answers(src: &str, q: &str) -> Vec<Vec<String>> {
        let prog = Engine::default().load_str("t", src, &[]).unwrap();
        prog.session()
            .query(q, QueryLimits::default())
            .unwrap()
            .map(|a| a.unwrap().model_text())
            .collect()
    }

    /// `clpq/10`: inside the forall of `not low_battery`, `battery(B)` with `B` in
    /// `[30,100]` is no variant of the proved `not battery(B')` with `B' < 30`, so the
    /// contradiction rule does not fire and the forall covers every battery level.
    #[test]
    fn clp_variables_with_different_constraints_are_no_variants() {
        let src = "battery(B) :- B #>= 30, B #=< 100.\nlow_battery :- battery(B), B #< 20.\n";
        let a = answers(src, "not low_battery");
        assert_eq!(a.len(), 1, "{a:?}");
        assert!(
            a[0].contains(&"battery(_ | {_#>=30,_#=<100})".to_string()),
            "{a:?}"
        );
    }

    /// `random/210`: the constraint propagation of the coinductive checks (docs/scasp-engine.md §3.3 rule 5)
    /// only looks at relatives that *unify* with the goal, constraints included. The proved
    /// `p(A,A)` with `A ∉ [c]` does not unify with `p(E,c)`, so `E` is not bound to `c`
    /// from `A`'s exclusion set and both answers of the dual remain.
    #[test]
    fn propagation_skips_relatives_that_only_unify_without_constraints() {
        let src = "p(X, X) :- X \\= c.\ns(E) :- p(Z, Z), not p(E, c).\n";
        let prog = Engine::default().load_str("t", src, &[]).unwrap();
        let xs: Vec<String> = prog
            .session()
            .query("s(E)", QueryLimits::default())
            .unwrap()
            .map(|a| a.unwrap().binding_text("E"))
            .collect();
        assert_eq!(xs, vec!["E | {E ∉ [c]}", "c"]);
    }

    /// The store's work counts as steps: a chain of 20 linked `#>` constraints costs far
    /// more steps than the same chain of `is` (each post checks and projects every row of
    /// the chain so far), so `max_steps` bounds a query whose time goes to the store.
    #[test]
    fn clp_store_work_counts_as_steps() {
        let steps = |src: &str, q: &str, max_steps: Option<u64>| {
            let prog = Engine::default().load_str("t", src, &[]).unwrap();
            let mut it = prog
                .session()
                .query(
                    q,
                    QueryLimits {
                        max_steps,
                        ..Default::default()
                    },
                )
                .unwrap();
            let first = it.next();
            (first.is_some_and(|a| a.is_ok()), it.steps(), it.status())
        };
        let clp = "chain(0, _).\nchain(N, X) :- N > 0, Y #> X, M is N - 1, chain(M, Y).\n";
        let plain = "chain(0, _).\nchain(N, X) :- N > 0, Y is X + 1, M is N - 1, chain(M, Y).\n";
        let (ok_clp, clp_steps, _) = steps(clp, "chain(20, A)", None);
        let (ok_plain, plain_steps, _) = steps(plain, "chain(20, 0)", None);
        assert!(ok_clp && ok_plain);
        assert!(
            clp_steps > 4 * plain_steps,
            "CLP chain {clp_steps} steps, plain chain {plain_steps}"
        );
        let (ok, _, status) = steps(clp, "chain(20, A)", Some(clp_steps / 2));
        assert!(!ok);
        assert_eq!(status, Some(crate::Status::Limit));
    }
}
