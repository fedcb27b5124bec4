//! Constraint stores attached to solver variables: disequality (exclusion sets, docs/scasp-engine.md §3.4) and
//! CLP(Q) linear constraints over the rationals (docs/scasp-engine.md §3.9).
//!
//! [`ClpState`] connects the solver to the CLP(Q) store of [`clpq`]: heap variables that
//! take part in a constraint get a CLP id in their attribute slot, posts are undone when the
//! trail is undone past them.

pub mod clpq;
pub mod diseq;

use crate::symbols::Interner;
use crate::term::{Addr, Cell, Heap, Undo};

/// The solver's CLP(Q) state (empty until a CLP(Q) constraint is posted).
#[derive(Debug, Default)]
pub struct ClpState {
    /// The store, stamped with trail lengths.
    pub tc: clpq::TrailedClp,
    used: bool,
    /// A post was abandoned because the deadline of [`clpq::with_deadline`] passed (the
    /// solver ends the query with a timeout; [`ClpState::take_timed_out`]).
    timed_out: bool,
}

impl ClpState {
    /// True once after a post was abandoned at the deadline.
    pub fn take_timed_out(&mut self) -> bool {
        std::mem::take(&mut self.timed_out)
    }

    /// True when no CLP(Q) constraint was ever posted (the fast path of unification).
    pub fn is_empty(&self) -> bool {
        !self.used
    }

    /// Undoes every post made when the trail was at least `trail_len` long.
    pub fn undo_to(&mut self, trail_len: u32) {
        if self.used {
            self.tc.undo_to_trail(trail_len);
        }
    }

    /// Posts `lhs op rhs`; on success records one trail entry and binds the variables the
    /// store now fixes. False when the store would become unsatisfiable.
    pub fn post(
        &mut self,
        heap: &mut Heap,
        lhs: &clpq::LinExpr,
        op: clpq::CmpOp,
        rhs: &clpq::LinExpr,
    ) -> bool {
        self.used = true;
        let tl = heap.trail.len() as u32;
        match self.tc.post(tl, lhs, op, rhs) {
            Ok(Some(posted)) => {
                heap.trail.push(Undo::Clp);
                for (x, v) in posted.fixed {
                    let xd = heap.deref(x);
                    if matches!(heap.cell(xd), Cell::Ref(_)) {
                        let n = crate::syntax::ast::Number::rational(v);
                        // a value the variable's disequalities exclude (`X \= 1, X #= 1`)
                        // fails, as the reference's attribute hook does on unification
                        let excluded = heap.excl(xd).iter().any(|&e| {
                            heap.number(e).is_some_and(|r| {
                                let m = r.to_number();
                                !matches!(m, crate::syntax::ast::Number::Float(_))
                                    && crate::term::compare_numbers(&m, &n).is_eq()
                            })
                        });
                        if excluded {
                            return false;
                        }
                        let c = heap.num_cell(&n);
                        heap.note_bind(xd);
                        heap.cells[xd as usize] = c;
                        heap.trail.push(Undo::Bind(xd));
                    }
                }
                true
            }
            Err(clpq::ClpError::Timeout) => {
                self.timed_out = true;
                false
            }
            _ => false,
        }
    }

    /// Called when CLP(Q) variable `v` is about to be bound to term `t`: false rejects the
    /// binding (a non-number, or a value the constraints exclude).
    pub fn on_bind(&mut self, heap: &mut Heap, syms: &Interner, v: Addr, t: Addr) -> bool {
        let _ = syms;
        let Some(id) = heap.clp_id(v) else {
            return true;
        };
        let td = heap.deref(t);
        match heap.cell(td) {
            Cell::Ref(_) => match heap.clp_id(td) {
                Some(id2) if id2 != id => self.post(
                    heap,
                    &clpq::LinExpr::var(id),
                    clpq::CmpOp::Eq,
                    &clpq::LinExpr::var(id2),
                ),
                _ => true,
            },
            Cell::Int(_) | Cell::Float(_) | Cell::Num(_) => {
                let n = heap.number(td).map(|n| n.to_number());
                match n.and_then(|n| clpq::LinExpr::number(&n).ok()) {
                    Some(e) => self.post(heap, &clpq::LinExpr::var(id), clpq::CmpOp::Eq, &e),
                    None => false,
                }
            }
            _ => false,
        }
    }
}
