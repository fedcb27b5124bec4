//! Disequality constraints (docs/scasp-engine.md §3.4): a variable may carry an *exclusion set*,
//! a sorted set of ground terms it must not equal; there are no var≠var constraints.
//!
//! The sets live in the attribute slot of [`crate::term::Heap`] (`Attr::excl`); binding and
//! merging are part of [`crate::term::Heap::unify`], constructive disunification is
//! [`crate::term::Heap::mgu`] plus the per-binding alternatives applied by the solver
//! (`solve::builtins`). The printers read the sets from the heap.

#[cfg(test)]
mod tests {
    use crate::symbols::Interner;
    use crate::syntax::ast::Term;
    use crate::term::{Addr, Cell, Heap};

    /// The exclusion set of variable `v` as owned terms, in standard order.
    pub fn exclusion_terms(heap: &Heap, syms: &Interner, v: Addr) -> Vec<Term> {
        let v = heap.deref(v);
        heap.excl(v)
            .iter()
            .map(|&e| {
                let mut vars = Vec::new();
                heap.to_term(syms, e, &mut vars)
            })
            .collect()
    }

    #[test]
    fn exclusion_set_is_sorted() {
        let mut s = Interner::new();
        let a = s.intern("a");
        let b = s.intern("b");
        let mut h = Heap::new();
        let x = h.new_var();
        let vb = h.push(Cell::Atom(b));
        let va = h.push(Cell::Atom(a));
        h.add_excl(&s, x, vb);
        h.add_excl(&s, x, va);
        h.add_excl(&s, x, vb);
        let t = exclusion_terms(&h, &s, x);
        assert_eq!(t, vec![Term::atom("a"), Term::atom("b")]);
    }
}
