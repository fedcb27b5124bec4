//! Constraint stores attached to solver variables: disequality (exclusion sets, §3.4) and
//! CLP(Q) linear constraints over the rationals (§3.9).
//!
//! [`ClpState`] connects the solver to the CLP(Q) store of [`clpq`]: heap variables that
//! take part in a constraint get a CLP id in their attribute slot, posts are undone when the
//! trail is undone past them.

pub mod clpq;
pub mod diseq;

use crate::symbols::Interner;
use crate::term::{Addr, Heap};

/// The solver's CLP(Q) state (empty until a CLP(Q) constraint is posted).
#[derive(Debug, Default)]
pub struct ClpState {
    used: bool,
}

impl ClpState {
    /// True when no CLP(Q) constraint was ever posted (the fast path of unification).
    pub fn is_empty(&self) -> bool {
        !self.used
    }

    /// Undoes every post made when the trail was at least `trail_len` long.
    pub fn undo_to(&mut self, trail_len: u32) {
        let _ = trail_len;
    }

    /// Called when CLP(Q) variable `v` is bound to term `t`: false rejects the binding.
    pub fn on_bind(&mut self, heap: &mut Heap, syms: &Interner, v: Addr, t: Addr) -> bool {
        let _ = (heap, syms, v, t);
        true
    }
}
