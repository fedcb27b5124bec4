//! `findall/3` (docs/scasp-engine.md §3.8): runs the goal to exhaustion in a sub-search that
//! shares the ancestor chain and proved log, collects a copy of the template per solution,
//! then unifies the list.
//!
//! DIVERGENCE: the literals and trees of the solutions are not kept after the findall (the
//! sub-search is undone by backtracking); the oracle keeps them in the model and tree. No
//! conformance program uses findall.

use super::machine::{Alt, FK, FindallRec, GRef, Machine, NONE};
use crate::compile::code::TermTpl;
use crate::symbols::{FunId, Sym};
use crate::term::{Addr, Cell};
use rustc_hash::FxHashMap;

/// Number of nodes (atoms, numbers, variables, compounds) of `t`.
fn term_nodes(t: &crate::syntax::ast::Term) -> usize {
    use crate::syntax::ast::Term;
    let mut n = 0usize;
    let mut todo = vec![t];
    while let Some(t) = todo.pop() {
        n += 1;
        if let Term::Compound(_, args) = t {
            todo.extend(args.iter());
        }
    }
    n
}

impl Machine {
    pub(crate) fn findall_start(
        &mut self,
        t: &TermTpl,
        body: GRef,
        l: &TermTpl,
        env: Addr,
        nvars: u32,
        next: u32,
    ) -> bool {
        let tpl = self.build(t, env);
        let list = self.build(l, env);
        let fid = self.findalls.len() as u32;
        self.findalls.push(FindallRec {
            tpl,
            list,
            results: Vec::new(),
            nodes: 0,
        });
        self.push_choice(Alt::FindallEnd { fid }, next);
        // the sub-search runs until backtracking reaches `FindallEnd`, whose snapshot
        // restores the depth
        self.findall_depth += 1;
        let collect = self.push_frame(FK::FindallCollect { fid }, NONE);
        self.cur = self.push_frame(
            FK::Goal {
                g: body,
                env,
                nvars,
            },
            collect,
        );
        true
    }

    pub(crate) fn findall_collect(&mut self, fid: u32) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let rec = &self.findalls[fid as usize];
        let mut vars = Vec::new();
        let t = self.heap.to_term(&prog.symbols, rec.tpl, &mut vars);
        let n = term_nodes(&t);
        let rec = &mut self.findalls[fid as usize];
        rec.results.push(t);
        rec.nodes = rec.nodes.saturating_add(n);
        if rec.nodes > self.max_findall_nodes {
            self.limit_reason = Some(super::machine::LimitReason::Findall {
                nodes: self.max_findall_nodes,
            });
            self.stop_for(super::Stop::Limit);
        }
        // a findall can run long between two steps of the main loop: the limits (deadline,
        // cancel flag) are checked after every solution
        self.check_limits_now();
        false
    }

    pub(crate) fn findall_end(&mut self, fid: u32) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let rec = self.findalls[fid as usize].clone();
        let mut items = Vec::with_capacity(rec.results.len());
        for r in &rec.results {
            let mut vm = FxHashMap::default();
            match self.heap.from_term(&prog.symbols, r, &mut vm) {
                Some(a) => items.push(a),
                None => return false,
            }
        }
        let mut tail = self.heap.push(Cell::Atom(Sym::NIL));
        for a in items.into_iter().rev() {
            let c = self.heap.ref_cell(a);
            let tc = self.heap.ref_cell(tail);
            tail = self.heap.push_compound(FunId::CONS, &[c, tc]);
        }
        self.unify(tail, rec.list)
    }
}
