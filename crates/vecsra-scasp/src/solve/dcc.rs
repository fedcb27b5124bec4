//! Dynamic consistency checking (`--dcc`, docs/scasp-engine.md §3.13): the denials are
//! checked while solving. When a ground user literal enters the partial model (its CHS
//! check said "expand" and it is pushed as an ancestor, it is proved by coinduction, or a
//! goal that was not ground when expanded exits ground), every rule it triggers
//! ([`crate::compile::code::DccRule`]) is tried: the rule's user literals are matched
//! against the ground literals of the partial model (the proved log and the ancestors),
//! then its builtins are evaluated; if all hold, some denial is violated by literals that
//! every model extending this derivation contains, so the derivation fails now instead of
//! in the NMR check at the end.
//!
//! DIVERGENCE: only ground literals take part, as the trigger and as the literals matched: a ground
//! literal of the partial model stays in every model the derivation can still produce, so
//! a check that fires only prunes derivations whose NMR check could not succeed. The
//! reference matches its stack by unification, also against literals that are not ground.
//! A builtin of the rule that is left with an unbound argument after the matching makes the
//! rule not fire (the reference evaluates it as a constraint).
//!
//! No check runs inside `findall/3`: the literals proved there are not kept in the model
//! (`solve::findall`), so a denial they take part in is not violated by the final model.

use super::machine::{Machine, NONE};
use crate::compile::code::{BuiltinId, DccRule, GoalTpl, TermTpl};
use crate::symbols::FunId;
use crate::term::{Addr, Cell};

impl Machine {
    /// True when the ground literal `atom` (functor `fun`, negated when `neg`), which has
    /// just entered the partial model, completes the body of a denial
    /// (docs/scasp-engine.md §3.13). Changes nothing (every binding made while matching is undone).
    pub(crate) fn dcc_violated(&mut self, fun: FunId, neg: bool, atom: Addr) -> bool {
        if !self.dcc || self.findall_depth > 0 {
            return false;
        }
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let rules = prog.dcc.of(fun, neg);
        if rules.is_empty() {
            return false;
        }
        let mark = self.heap.mark();
        let mut work = 0u64;
        let mut hit = false;
        for r in rules {
            work += 1;
            let env = self.heap.cells.len() as Addr;
            for _ in 0..r.nvars {
                self.heap.new_var();
            }
            let d = self.heap.deref(atom);
            let mut ok = true;
            for (i, t) in r.args.iter().enumerate() {
                if !self.unify_tpl(t, env, d + 1 + i as u32) {
                    ok = false;
                    break;
                }
            }
            if ok && self.dcc_body(r, 0, env, &mut work) {
                hit = true;
            }
            self.heap.undo_to(&mark);
            self.clp.undo_to(mark.trail);
            if hit {
                break;
            }
        }
        self.heap.woke.retain(|&v| v < mark.cells);
        self.steps += work;
        self.dcc_pruned += u64::from(hit);
        hit
    }

    /// Goals `i..` of rule `r` (environment `env`) hold against the partial model.
    fn dcc_body(&mut self, r: &DccRule, i: usize, env: Addr, work: &mut u64) -> bool {
        let Some(g) = r.body.get(i) else {
            return true;
        };
        match g {
            GoalTpl::Call(pid, args) | GoalTpl::Not(pid, args) => {
                // SAFETY: used only inside this method, while `self` (which owns the program) lives.
                let prog = unsafe { self.program() };
                let p = prog.pred(*pid);
                let neg = matches!(g, GoalTpl::Not(..));
                let fun = p.fun;
                // the constant of the first argument, when bound: only entries with that
                // constant or a compound first argument can match
                let key = match args.first() {
                    Some(TermTpl::Var(s)) => {
                        let a = self.heap.deref(env + s.0);
                        self.heap.atomic_key(a)
                    }
                    Some(t @ (TermTpl::Atom(_) | TermTpl::Num(_) | TermTpl::Str(_))) => {
                        let a = self.build(t, env);
                        self.heap.atomic_key(a)
                    }
                    _ => None,
                };
                // proved-log entries (a copy of the candidates: the matching below checks
                // further goals against the same log)
                let mut cands = Vec::new();
                for list in self.rels.entries(fun, neg, key) {
                    cands.extend_from_slice(list);
                }
                for e in cands {
                    *work += 1;
                    let atom = self.proved[e as usize].atom;
                    let ground =
                        self.proved[e as usize].ground || self.heap.is_ground(&prog.symbols, atom);
                    if ground && self.dcc_match(r, i, args, atom, env, work) {
                        return true;
                    }
                }
                // ancestors (goals being proved)
                let mut walk = self.anc_walk(fun, key);
                while let Some(a) = walk.next(&self.ancs) {
                    *work += 1;
                    let anc = self.ancs[a as usize];
                    if anc.neg != neg {
                        continue;
                    }
                    let ground = anc.gh.is_some() || self.heap.is_ground(&prog.symbols, anc.atom);
                    if ground && self.dcc_match(r, i, args, anc.atom, env, work) {
                        return true;
                    }
                }
                false
            }
            GoalTpl::Builtin(b, args) => {
                self.dcc_test(*b, args, env) && self.dcc_body(r, i + 1, env, work)
            }
            // not generated (`compile::dcc_rules` keeps no other goal)
            _ => false,
        }
    }

    /// Goal `i` of `r` (arguments `args`) matches the ground literal `atom` and goals
    /// `i+1..` hold; the bindings are undone either way.
    fn dcc_match(
        &mut self,
        r: &DccRule,
        i: usize,
        args: &[TermTpl],
        atom: Addr,
        env: Addr,
        work: &mut u64,
    ) -> bool {
        let mark = self.heap.mark();
        let d = self.heap.deref(atom);
        let mut ok = true;
        if !args.is_empty() {
            if !matches!(self.heap.cell(d), Cell::Fun(_)) {
                return false;
            }
            for (k, t) in args.iter().enumerate() {
                if !self.unify_tpl(t, env, d + 1 + k as u32) {
                    ok = false;
                    break;
                }
            }
        }
        let res = ok && self.dcc_body(r, i + 1, env, work);
        self.heap.undo_to(&mark);
        self.clp.undo_to(mark.trail);
        res
    }

    /// Evaluates builtin `b` of a rule on ground arguments; false when it fails or an
    /// argument it needs is not ground (the rule does not fire).
    fn dcc_test(&mut self, b: BuiltinId, args: &[TermTpl], env: Addr) -> bool {
        use BuiltinId::*;
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let syms = &prog.symbols;
        let mut a = [NONE; 3];
        for (k, t) in args.iter().take(3).enumerate() {
            a[k] = self.build(t, env);
        }
        let ground = |m: &Machine, x: Addr| m.heap.is_ground(syms, x);
        match b {
            True => true,
            Unify => self.unify(a[0], a[1]),
            NotUnify => {
                ground(self, a[0]) && ground(self, a[1]) && !self.heap.identical(syms, a[0], a[1])
            }
            Is | NotIs => {
                if !ground(self, a[0]) && b == NotIs {
                    return false;
                }
                match self.eval(a[1]) {
                    Some(v) => {
                        let x = self.heap.push_num(&v);
                        if b == Is {
                            self.unify(a[0], x)
                        } else {
                            !self.heap.identical(syms, a[0], x)
                        }
                    }
                    None => false,
                }
            }
            Lt | Gt | Le | Ge | ClpEq | ClpNe | ClpLt | ClpGt | ClpLe | ClpGe => {
                let (Some(x), Some(y)) = (self.eval(a[0]), self.eval(a[1])) else {
                    return false;
                };
                let op = match b {
                    ClpEq => "=:=",
                    ClpNe => "=\\=",
                    ClpLt => "<",
                    ClpGt => ">",
                    ClpLe => "=<",
                    ClpGe => ">=",
                    other => other.name(),
                };
                crate::arith::compare_op(op, &x, &y).unwrap_or(false)
            }
            // the builtins that always fail in 1.1.4, and `call/1` (not generated)
            _ => false,
        }
    }
}
