//! Builtins at run time (docs/scasp-engine.md §1.6, §3.7): unification, constructive
//! disunification with its choice of alternatives (docs/scasp-engine.md §3.4), `is`, `not is`, arithmetic
//! comparisons, CLP(Q) constraints, `call/1`, and the builtins that always fail in 1.1.4.

use super::machine::{Alt, Event, Machine};
use crate::arith;
use crate::compile::code::{BuiltinId, Polarity, TermTpl};
use crate::symbols::FunId;
use crate::syntax::ast::Number;
use crate::term::{Addr, Cell};
use std::sync::Arc;

impl Machine {
    pub(crate) fn builtin(&mut self, b: BuiltinId, args: &[TermTpl], env: Addr, next: u32) -> bool {
        use BuiltinId::*;
        let mut a = [0 as Addr; 3];
        let n = args.len().min(3);
        for i in 0..n {
            a[i] = self.build(&args[i], env);
        }
        match b {
            Fail | NotTrue | Inf | Sup | ArithEq | ArithNe | TermLt | TermGt | TermLe | TermGe => {
                false
            }
            Call | NotCall => self.call_runtime(a[0], b == NotCall, next),
            _ => {
                self.events.push(Event::Builtin {
                    b,
                    args: a,
                    n: n as u8,
                });
                match b {
                    True => true,
                    Unify => self.unify(a[0], a[1]),
                    NotUnify => self.diseq(a[0], a[1]),
                    Is => match self.eval(a[1]) {
                        Some(v) => {
                            let x = self.heap.push_num(&v);
                            self.unify(a[0], x)
                        }
                        None => self.arith_undecided(),
                    },
                    NotIs => match self.eval(a[1]) {
                        Some(v) => {
                            let x = self.heap.push_num(&v);
                            self.diseq(a[0], x)
                        }
                        None => false,
                    },
                    Lt | Gt | Le | Ge => {
                        let (x, y) = match (self.eval(a[0]), self.eval(a[1])) {
                            (Some(x), Some(y)) => (x, y),
                            _ => return self.arith_undecided(),
                        };
                        match arith::compare_op(b.name(), &x, &y) {
                            Ok(r) => r,
                            Err(_) => self.arith_undecided(),
                        }
                    }
                    ClpEq | ClpNe | ClpLt | ClpGt | ClpLe | ClpGe => {
                        self.clp_constraint(b, a[0], a[1])
                    }
                    _ => false,
                }
            }
        }
    }

    /// `call(G)` / `not call(G)`.
    fn call_runtime(&mut self, g: Addr, neg: bool, next: u32) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let mut d = self.heap.deref(g);
        let mut neg = neg;
        if self.heap.cell(d) == Cell::Fun(FunId::NOT1) {
            d = self.heap.deref(d + 1);
            neg = !neg;
        }
        let fun = match self.heap.cell(d) {
            Cell::Fun(f) => f,
            // no functor, so no predicate and no dual: the call fails either way
            Cell::Atom(s) => match prog.symbols.lookup_functor(s, 0) {
                Some(f) => f,
                None => return false,
            },
            _ => return false,
        };
        let pol = if neg { Polarity::Neg } else { Polarity::Pos };
        // As the reference: `call(not G)` and `not call(G)` solve `not G` as a user
        // predicate, which fails where the program has no dual of `G` (a predicate that
        // appears only inside `call/1`), as `call(G)` fails where it has no clauses.
        match prog.lookup_pred(fun, pol) {
            Some(pid) => self.call_user(pid, d, next),
            None => false,
        }
    }

    /// Constructive disunification `a \= b` (docs/scasp-engine.md §3.4), with a choice point over the bindings
    /// of the most general unifier.
    pub(crate) fn diseq(&mut self, a: Addr, b: Addr) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        match self.heap.mgu(&prog.symbols, a, b) {
            None => true,
            Some(alts) => {
                if alts.is_empty() {
                    return false;
                }
                if alts.len() == 1 {
                    // one alternative: no choice point, as `diseq_from` would leave none
                    let (v, val) = alts[0];
                    return self.apply_ne(v, val, true);
                }
                self.diseq_from(Arc::from(alts), 0)
            }
        }
    }

    pub(crate) fn diseq_from(&mut self, alts: Arc<[(Addr, Addr)]>, pos: u32) -> bool {
        if pos as usize >= alts.len() {
            return false;
        }
        if (pos as usize) + 1 < alts.len() {
            self.push_choice(
                Alt::Diseq {
                    alts: alts.clone(),
                    pos: pos + 1,
                },
                self.cur,
            );
        }
        let (v, val) = alts[pos as usize];
        self.apply_ne(v, val, true)
    }

    /// One disunification alternative `var ≠ value`: a ground value joins the exclusion
    /// set; a CLP(Q) variable gets `#<` or `#>` (a choice when `choice`).
    pub(crate) fn apply_ne(&mut self, var: Addr, val: Addr, choice: bool) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let vd = self.heap.deref(var);
        if !matches!(self.heap.cell(vd), Cell::Ref(_)) {
            return false;
        }
        if self.heap.is_var(val) {
            return false;
        }
        if self.heap.clp_id(vd).is_some() {
            return self.clp_ne(vd, val, choice);
        }
        if !self.heap.is_ground(&prog.symbols, val) {
            return false;
        }
        self.heap.add_excl(&prog.symbols, vd, val);
        true
    }

    /// Evaluates an arithmetic expression; `None` on any error. A resource error (a result
    /// above the machine's integer bound, or the deadline passing inside an expensive
    /// operation, docs/scasp-engine.md §3.12) also stops the query: it is noted in
    /// [`Machine::pending_stop`], which the solving loop returns after this step. A large
    /// result makes the loop check its limits (the deadline) after this step.
    pub(crate) fn eval(&mut self, e: Addr) -> Option<Number> {
        let flags = arith::ArithFlags {
            max_int_bits: self.max_int_bits,
            deadline: self.opts.limits.deadline,
            ..arith::ArithFlags::ORACLE
        };
        match self.eval_with(flags, e) {
            Ok(n) => {
                if arith::number_bits(&n) > arith::EXPENSIVE_BITS {
                    self.check_limits_now();
                }
                Some(n)
            }
            Err(Some(err)) if err.is_resource() => {
                self.stop_for(match err {
                    arith::ArithError::Timeout => super::Stop::Timeout,
                    _ => super::Stop::Limit,
                });
                self.limit_reason = Some(super::machine::LimitReason::Arith(err));
                None
            }
            Err(_) => None,
        }
    }

    /// [`Machine::eval`] without its side effects: `Err(None)` when the term is not an
    /// arithmetic expression (an unbound variable, a string).
    fn eval_with(
        &self,
        flags: arith::ArithFlags,
        e: Addr,
    ) -> Result<Number, Option<arith::ArithError>> {
        crate::stack::grow(|| {
            let d = self.heap.deref(e);
            match self.heap.cell(d) {
                Cell::Int(i) => Ok(Number::Int(i)),
                Cell::Float(f) => Ok(Number::Float(f)),
                Cell::Num(i) => Ok(self.heap.nums[i as usize].clone()),
                Cell::Atom(s) => {
                    arith::eval_functor_with(flags, self.syms().name(s), &[]).map_err(Some)
                }
                Cell::Fun(f) => {
                    let fu = self.syms().fun(f);
                    let mut args = Vec::with_capacity(fu.arity as usize);
                    for i in 0..fu.arity {
                        args.push(self.eval_with(flags, d + 1 + i)?);
                    }
                    arith::eval_functor_with(flags, self.syms().name(fu.sym), &args).map_err(Some)
                }
                _ => Err(None),
            }
        })
    }
}
