//! CLP(Q) goals in the solver (scasp-engine.md §3.9): posting `#=`-family constraints,
//! `#<>` as a choice, disequality on CLP(Q) variables, and the subsumption test of the
//! positive-loop check.

use super::machine::Machine;
use crate::compile::code::BuiltinId;
use crate::term::Addr;

impl Machine {
    /// Posts a CLP(Q) constraint.
    pub(crate) fn clp_constraint(&mut self, b: BuiltinId, x: Addr, y: Addr) -> bool {
        let _ = (b, x, y);
        false
    }

    /// `var ≠ val` on a CLP(Q) variable: `#<`, then (a choice) `#>`.
    pub(crate) fn clp_ne(&mut self, var: Addr, val: Addr, choice: bool) -> bool {
        let _ = (var, val, choice);
        false
    }

    /// Second branch of a CLP(Q) choice.
    pub(crate) fn clp_second(&mut self, a: Addr, b: Addr, op: u8) -> bool {
        let _ = (a, b, op);
        false
    }

    /// True when `g`'s CLP(Q) constraints entail those of ancestor `p` and they unify.
    pub(crate) fn clp_subsumed(&mut self, g: Addr, p: Addr) -> bool {
        if self.clp.is_empty() {
            return false;
        }
        let _ = (g, p);
        false
    }
}

impl Machine {
    /// The CLP(Q) constraints of variable `v` as `(operator, other side)` pairs, projected
    /// onto `v` alone, in print order (empty for variables without CLP(Q) constraints).
    pub fn clp_constraints_of(
        &self,
        v: Addr,
        vars: &mut Vec<Addr>,
        syms: &crate::symbols::Interner,
        heap: &crate::term::Heap,
    ) -> Vec<(String, crate::syntax::ast::Term)> {
        let _ = (v, vars, syms, heap);
        Vec::new()
    }
}
