//! `forall` (docs/scasp-engine.md §3.6): the oracle's default algorithm `all` (cover the domain
//! of the forall variables piece by piece, then re-try the free variables on the duals of
//! what the first run needed) and the sound per-variable algorithm `prev`.
//!
//! Both run as frames on the goal list: `ForallTry` covers one store of a to-do list,
//! `ForallAfter` splits what a proof needed into the duals, `ForallDone` commits (cut) and
//! leaves the re-try alternative; `PrevStart`/`PrevCheck`/`PrevValue` implement `prev`.
//!
//! Details copied from the oracle (`solve_other_forall/12`, `solve_var_forall_/11`):
//! - the re-try alternative commits to the first dual store whose forall succeeds, so a
//!   forall has at most two solutions;
//! - `append_set` drops an entry constraint when a constraint of the new store has the same
//!   operator and value, *whatever variable it is on* (constraint terms are compared by
//!   unification with the variables free) — part of the unsoundness of docs/scasp-engine.md §3.6.4;
//! - a variable bound to a non-ground term contributes nothing to a dump.

use super::machine::{
    Alt, Cons, Event, FK, ForallAlgo, ForallCtx, GRef, Machine, NONE, Snap, Store,
};
use crate::compile::code::{BuiltinId, GoalTpl, PredId, TermTpl, VarSlot};
use crate::term::{Addr, Cell};
use std::sync::Arc;

/// Bound on the stores one query remembers as uncoverable (`Machine::piece_failed`): past it,
/// no more are remembered (the memory of a query stays bounded; only steps change).
const MAX_UNCOVERABLE: usize = 1 << 20;

impl Machine {
    fn collect_tpl_vars(&self, t: &TermTpl, env: Addr, skip: &[u32], out: &mut Vec<Addr>) {
        crate::stack::grow(|| match t {
            TermTpl::Var(s) if !skip.contains(&s.0) => {
                self.heap.term_vars(self.syms(), env + s.0, out);
            }
            TermTpl::Compound(_, args) => {
                for a in args {
                    self.collect_tpl_vars(a, env, skip, out);
                }
            }
            _ => {}
        })
    }

    fn collect_goal_vars(&self, g: &GoalTpl, env: Addr, skip: &[u32], out: &mut Vec<Addr>) {
        crate::stack::grow(|| match g {
            GoalTpl::Call(_, args) | GoalTpl::Not(_, args) | GoalTpl::Builtin(_, args) => {
                for a in args {
                    self.collect_tpl_vars(a, env, skip, out);
                }
            }
            GoalTpl::Forall(vs, b) => {
                let mut sk = skip.to_vec();
                sk.extend(vs.iter().map(|v| v.0));
                self.collect_goal_vars(b, env, &sk, out);
            }
            GoalTpl::Findall(t, b, l) => {
                self.collect_tpl_vars(t, env, skip, out);
                self.collect_goal_vars(b, env, skip, out);
                self.collect_tpl_vars(l, env, skip, out);
            }
            GoalTpl::Conj(gs) => {
                for x in gs {
                    self.collect_goal_vars(x, env, skip, out);
                }
            }
        })
    }

    /// Backjumping in `all` (docs/scasp-engine.md §6.5 item 8). The cover of a forall
    /// (docs/scasp-engine.md §3.6.2) is a conjunction of proofs, one per store, run in
    /// depth-first order: after the proof of a store, the stores split from what it needed, then the next store of
    /// the same list. When a store cannot be covered, chronological backtracking goes back
    /// into the proofs of the stores before it in the list (and their splits) before it
    /// reaches the proof that made the list. With a body of the kind accepted here, those
    /// other proofs cannot change the outcome of that store: the store is applied to fresh
    /// copies of the forall variables, the free variables are ground, and a body that calls
    /// one predicate whose clause bodies are builtins only logs nothing but entries of that
    /// predicate, which the checks of other proofs of it read only to reuse an identical
    /// ground goal (docs/scasp-engine.md §3.3 rule 1; rules 2–5 read ancestors, fixed
    /// during the forall, and the other polarity, which no proof of the forall logs). A reused ground goal succeeds as
    /// its expansion would (its clauses are builtins on ground values and fresh variables)
    /// and leaves the same dump: its forall variables are all bound. So every way through
    /// those proofs meets the same store again and fails on it again; dropping their choice
    /// points (`Alt::Backjump`) cuts only failing branches, like the probes, and the answers,
    /// their order, models and trees stay those of the reference. Off with `--no-probes`,
    /// under `--dcc` (its checks read other literals) and when a free variable is unbound.
    fn independent_body(&mut self, body: &GoalTpl) -> bool {
        match body {
            GoalTpl::Call(pid, _) | GoalTpl::Not(pid, _) => self.builtin_only(*pid),
            _ => false,
        }
    }

    /// The backjump marker of piece `piece` is reached: its store and everything after it
    /// failed. A store whose cover never succeeded is recorded as uncoverable; the choice
    /// points above `to` are dropped.
    pub(crate) fn piece_failed(&mut self, to: u32, piece: u32) -> bool {
        if let Some(p) = self.pieces.get_mut(piece as usize)
            && !p.done
            && let Some(k) = p.key.take()
            && self.uncoverable.len() < MAX_UNCOVERABLE
        {
            self.uncoverable.insert(k);
        }
        self.pieces.truncate(piece as usize);
        self.choices.truncate(to as usize);
        false
    }

    /// An exact key of the body goal of a backjumping forall in `env`, its forall
    /// variables numbered by first occurrence; `None` for a goal holding a big number or a
    /// string (no key is made for those).
    fn body_key(&mut self, body: &GoalTpl, env: Addr) -> Option<Arc<[u64]>> {
        let (pid, args) = match body {
            GoalTpl::Call(pid, args) | GoalTpl::Not(pid, args) => (*pid, args),
            _ => return None,
        };
        let atom = self.build_atom(pid, args, env);
        let mut out = vec![u64::from(pid.0)];
        let mut vars = Vec::new();
        self.term_key(atom, &mut out, &mut vars)
            .then(|| Arc::from(out))
    }

    /// The key of a store of forall `ctx` with entry store `entry`: the body's key, then
    /// both stores. `None` when something has no key.
    fn piece_key(&self, ctx: u32, entry: &[Cons], st: &[Cons]) -> Option<Vec<u64>> {
        let body = self.fctx[ctx as usize].body_key.clone()?;
        let mut out = body.to_vec();
        for part in [entry, st] {
            out.push(u64::MAX);
            out.extend(self.cons_key(part)?);
        }
        Some(out)
    }

    /// An exact key of a list of constraints with ground values (`None` with a CLP(Q)
    /// constraint, a big number or a string).
    fn cons_key(&self, cs: &[Cons]) -> Option<Vec<u64>> {
        let mut out = Vec::with_capacity(cs.len() * 4);
        let mut vars = Vec::new();
        for c in cs {
            if c.clp.is_some() {
                return None;
            }
            out.push((u64::from(c.var) << 1) | u64::from(c.eq));
            if !self.term_key(c.val, &mut out, &mut vars) || !vars.is_empty() {
                return None;
            }
        }
        Some(out)
    }

    /// Appends an exact key of the term at `a` to `out` (unbound variables by their index
    /// in `vars`, in order of first occurrence); false for a big number or a string.
    fn term_key(&self, a: Addr, out: &mut Vec<u64>, vars: &mut Vec<Addr>) -> bool {
        let syms = self.syms();
        let mut stack = vec![a];
        while let Some(x) = stack.pop() {
            let x = self.heap.deref(x);
            match self.heap.cell(x) {
                Cell::Ref(_) => {
                    let i = match vars.iter().position(|&v| v == x) {
                        Some(i) => i,
                        None => {
                            vars.push(x);
                            vars.len() - 1
                        }
                    };
                    out.extend([1, i as u64]);
                }
                Cell::Atom(s) => out.extend([2, u64::from(s.0)]),
                Cell::Int(i) => out.extend([3, i as u64]),
                Cell::Float(f) => out.extend([4, f.to_bits()]),
                Cell::Fun(f) => {
                    out.extend([5, u64::from(f.0)]);
                    let n = syms.fun_arity(f);
                    for i in (0..n).rev() {
                        stack.push(x + 1 + i);
                    }
                }
                Cell::Num(_) | Cell::Str(_) | Cell::Ptr(_) => return false,
            }
        }
        true
    }

    /// Every clause body of `pid` is builtins only (no user goal, `call/1`, `forall` or
    /// `findall`), and its clauses are fixed (not a dynamic table nor a lazily built row).
    fn builtin_only(&mut self, pid: PredId) -> bool {
        let i = pid.0 as usize;
        if let Some(&k) = self.builtin_only.get(i)
            && k != 0
        {
            return k == 1;
        }
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let pred = prog.pred(pid);
        let yes = !pred.dynamic
            && pred.lazy_row == crate::compile::code::NO_SLOT
            && pred.clauses.iter().all(|&c| {
                prog.clause(c).body.iter().all(|g| {
                    matches!(g, GoalTpl::Builtin(b, _)
                        if !matches!(b, BuiltinId::Call | BuiltinId::NotCall))
                })
            });
        if self.builtin_only.len() <= i {
            self.builtin_only.resize(i + 1, 0);
        }
        self.builtin_only[i] = if yes { 1 } else { 2 };
        yes
    }

    /// Starts a forall goal.
    pub(crate) fn forall_start(
        &mut self,
        vars: &[VarSlot],
        body: GRef,
        env: Addr,
        nvars: u32,
        next: u32,
    ) -> bool {
        let vars_outer: Vec<u32> = vars.iter().map(|v| v.0).collect();
        let vars_inner: Vec<u32> = vars_outer.iter().rev().copied().collect();
        let mut free = Vec::new();
        // SAFETY: `body` was made by `dispatch` from a forall template of this machine's
        // program or query; used only here, while `self` lives.
        self.collect_goal_vars(unsafe { body.get() }, env, &vars_outer, &mut free);
        let free_ground = free.is_empty();
        // SAFETY: as above.
        let backjump = self.opts.forall == ForallAlgo::All
            && free_ground
            && !self.dcc
            && !self.opts.no_probes
            && self.independent_body(unsafe { body.get() });
        let ctx = self.fctx.len() as u32;
        self.events.push(Event::ForallEnter { ctx });
        let exit = self.push_frame(FK::ForallExit, next);
        self.fctx.push(ForallCtx {
            body,
            env,
            nvars,
            vars: vars_inner,
            vars_outer,
            free,
            free_ground,
            snap: self.snap(),
            cont: exit,
            backjump,
            body_key: None,
            pieces_at: self.pieces.len() as u32,
        });
        if backjump {
            // SAFETY: as above.
            let key = self.body_key(unsafe { body.get() }, env);
            self.fctx[ctx as usize].body_key = key;
        }
        let s = self.snap();
        self.fctx[ctx as usize].snap = s;
        match self.opts.forall {
            ForallAlgo::Prev => {
                self.cur = self.push_frame(FK::PrevStart { ctx, k: 0, env }, exit);
            }
            ForallAlgo::All => {
                let barrier = self.choices.len() as u32;
                self.all_start(ctx, barrier, false, exit);
            }
        }
        true
    }

    /// Starts (or, `retry`, restarts) the `all` algorithm of forall context `ctx`: a first
    /// try from the empty store, then the done frame (with choice barrier `barrier`) that
    /// continues at `exit`.
    fn all_start(&mut self, ctx: u32, barrier: u32, retry: bool, exit: u32) {
        let jump = if self.fctx[ctx as usize].backjump {
            barrier
        } else {
            NONE
        };
        let done = self.push_frame(
            FK::ForallDone {
                ctx,
                barrier,
                retry,
            },
            exit,
        );
        let empty: Store = Arc::from(Vec::new());
        let todo: Arc<[Store]> = Arc::from(vec![empty.clone()]);
        self.cur = self.push_frame(
            FK::ForallTry {
                ctx,
                entry: empty,
                todo,
                idx: 0,
                jump,
            },
            done,
        );
    }

    /// A copy of the forall's environment in which the slots `fresh` are new variables and
    /// every other slot refers to the original.
    fn copy_env(&mut self, env: Addr, nvars: u32, fresh: &[u32]) -> Addr {
        let base = self.heap.cells.len() as Addr;
        for s in 0..nvars {
            if fresh.contains(&s) {
                self.heap.new_var();
            } else {
                self.heap.push(Cell::Ref(env + s));
            }
        }
        base
    }

    fn apply_store(&mut self, vars: &[Addr], st: &[Cons]) -> bool {
        for c in st {
            let v = vars[c.var as usize];
            let ok = match c.clp {
                Some(op) => self.clp_post_addr(v, op, c.val),
                None if c.eq => self.unify(v, c.val),
                None => self.disunify_first(v, c.val),
            };
            if !ok {
                return false;
            }
        }
        true
    }

    pub(crate) fn forall_try(
        &mut self,
        ctx: u32,
        entry: Store,
        todo: Arc<[Store]>,
        idx: u32,
        jump: u32,
        next: u32,
    ) -> bool {
        if idx as usize >= todo.len() {
            return true;
        }
        let c = &self.fctx[ctx as usize];
        let (cenv, nvars, body) = (c.env, c.nvars, c.body);
        let st = todo[idx as usize].clone();
        // the forall variables' slots, borrowed out of the context while the heap changes
        let vars = std::mem::take(&mut self.fctx[ctx as usize].vars);
        let env1 = self.copy_env(cenv, nvars, &vars);
        let vaddrs: Vec<Addr> = vars.iter().map(|s| env1 + s).collect();
        self.fctx[ctx as usize].vars = vars;
        if !self.apply_store(&vaddrs, &entry) {
            return false;
        }
        let mark = self.heap.trail.len() as u32;
        if !self.apply_store(&vaddrs, &st) {
            self.heap.undo_trail(mark);
            self.clp.undo_to(mark);
            self.cur = self.push_frame(
                FK::ForallTry {
                    ctx,
                    entry,
                    todo,
                    idx: idx + 1,
                    jump,
                },
                next,
            );
            return true;
        }
        let mut piece = NONE;
        if jump != NONE {
            let key = self.piece_key(ctx, &entry, &st);
            if let Some(k) = &key
                && self.uncoverable.contains(k)
            {
                // covered by nothing before, so by nothing now
                self.choices.truncate(jump as usize);
                return false;
            }
            piece = self.pieces.len() as u32;
            self.pieces.push(super::machine::Piece {
                key,
                dumps: Vec::new(),
                done: false,
            });
        }
        let mut sib = self.push_frame(
            FK::ForallTry {
                ctx,
                entry: entry.clone(),
                todo,
                idx: idx + 1,
                jump,
            },
            next,
        );
        if piece != NONE {
            sib = self.push_frame(FK::ForallPieceDone { piece }, sib);
        }
        let after = self.push_frame(
            FK::ForallAfter {
                ctx,
                env: env1,
                entry,
                st,
                piece,
            },
            sib,
        );
        if piece != NONE {
            // if this store and what follows it fail, no other proof of the stores before
            // it can change that (see `independent_body`)
            self.push_choice(Alt::Backjump { to: jump, piece }, after);
        }
        self.cur = self.push_frame(
            FK::Goal {
                g: body,
                env: env1,
                nvars,
            },
            after,
        );
        true
    }

    /// What a proof needed of variables `vars`: `V = v` for ground ones, `V ≠ s` for each
    /// excluded value (docs/scasp-engine.md §3.6.1 dump).
    fn dump(&mut self, vars: &[Addr], freeze: bool) -> Vec<Cons> {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let syms = &prog.symbols;
        let mut out = Vec::new();
        for (i, &v) in vars.iter().enumerate() {
            let d = self.heap.deref(v);
            if self.heap.is_ground(syms, d) {
                let val = if freeze {
                    self.heap.copy_term(syms, d, &mut None)
                } else {
                    d
                };
                out.push(Cons {
                    var: i as u32,
                    eq: true,
                    val,
                    clp: None,
                });
            } else if matches!(self.heap.cell(d), Cell::Ref(_)) {
                let ex = self.heap.excl(d).to_vec();
                for e in ex {
                    let val = if freeze {
                        self.heap.copy_term(syms, e, &mut None)
                    } else {
                        e
                    };
                    out.push(Cons {
                        var: i as u32,
                        eq: false,
                        val,
                        clp: None,
                    });
                }
                for (op, n) in self.clp_bounds(d) {
                    let val = self.heap.push_num(&n);
                    out.push(Cons {
                        var: i as u32,
                        eq: false,
                        val,
                        clp: Some(op),
                    });
                }
            }
        }
        out
    }

    fn make_duals(t: &[Cons]) -> Vec<Store> {
        let mut out = Vec::with_capacity(t.len());
        for i in 0..t.len() {
            match t[i].clp {
                Some(op) => {
                    for d in op.duals() {
                        let mut s = t.to_vec();
                        s[i].clp = Some(*d);
                        out.push(Arc::from(s));
                    }
                }
                None => {
                    let mut s = t.to_vec();
                    s[i].eq = !s[i].eq;
                    out.push(Arc::from(s));
                }
            }
        }
        out
    }

    fn append_set(&self, entry: &[Cons], st: &[Cons]) -> Store {
        let syms = self.syms();
        let mut out: Vec<Cons> = Vec::with_capacity(entry.len() + st.len());
        for e in entry {
            let dup = st
                .iter()
                .any(|s| s.eq == e.eq && s.clp == e.clp && self.heap.identical(syms, s.val, e.val));
            if !dup {
                out.push(e.clone());
            }
        }
        out.extend(st.iter().cloned());
        Arc::from(out)
    }

    pub(crate) fn forall_after(
        &mut self,
        ctx: u32,
        env1: Addr,
        entry: Store,
        st: Store,
        piece: u32,
        next: u32,
    ) -> bool {
        let vaddrs: Vec<Addr> = self.fctx[ctx as usize]
            .vars
            .iter()
            .map(|s| env1 + s)
            .collect();
        let t = self.dump(&vaddrs, false);
        if piece != NONE
            && let Some(k) = self.cons_key(&t)
        {
            // another proof of this store that needed the same: what follows it is what
            // followed the earlier one, which failed (see `independent_body`)
            let seen = &mut self.pieces[piece as usize].dumps;
            if seen.contains(&k) {
                return false;
            }
            seen.push(k);
        }
        let duals: Arc<[Store]> = Arc::from(Self::make_duals(&t));
        let new_entry = self.append_set(&entry, &st);
        // the stores split from this proof depend on it and on the proofs before it in the
        // cover tree, whose choice points are all below this mark
        let jump = if self.fctx[ctx as usize].backjump {
            self.choices.len() as u32
        } else {
            NONE
        };
        self.cur = self.push_frame(
            FK::ForallTry {
                ctx,
                entry: new_entry,
                todo: duals,
                idx: 0,
                jump,
            },
            next,
        );
        true
    }

    pub(crate) fn forall_done(&mut self, ctx: u32, barrier: u32, retry: bool, next: u32) -> bool {
        self.cut_to(barrier);
        if self.fctx[ctx as usize].backjump {
            let at = self.fctx[ctx as usize].pieces_at as usize;
            self.pieces.truncate(at);
        }
        if !retry && !self.fctx[ctx as usize].free_ground {
            let free = std::mem::take(&mut self.fctx[ctx as usize].free);
            let a = self.dump(&free, true);
            self.fctx[ctx as usize].free = free;
            if !a.is_empty() {
                let c = &self.fctx[ctx as usize];
                let (csnap, cont) = (c.snap, c.cont);
                let duals: Arc<[Store]> = Arc::from(Self::make_duals(&a));
                let snap = self.retry_snap(&csnap);
                self.push_choice_snap(Alt::ForallRetry { ctx, duals, pos: 0 }, cont, snap);
            }
        }
        let _ = next;
        true
    }

    /// The entry snapshot of a forall, keeping heap cells and number tables (frozen values
    /// live there) and the frames.
    fn retry_snap(&self, s: &Snap) -> Snap {
        let mut s = *s;
        let now = self.snap();
        s.heap.cells = now.heap.cells;
        s.heap.nums = now.heap.nums;
        s.heap.strs = now.heap.strs;
        s.frames = now.frames;
        s
    }

    pub(crate) fn forall_retry(
        &mut self,
        ctx: u32,
        duals: Arc<[Store]>,
        pos: u32,
        snap: Snap,
    ) -> bool {
        if pos as usize >= duals.len() {
            return false;
        }
        let cut_at = self.choices.len() as u32;
        let cont = self.fctx[ctx as usize].cont;
        if (pos as usize) + 1 < duals.len() {
            self.push_choice_snap(
                Alt::ForallRetry {
                    ctx,
                    duals: duals.clone(),
                    pos: pos + 1,
                },
                cont,
                snap,
            );
        }
        let d = duals[pos as usize].clone();
        let free = std::mem::take(&mut self.fctx[ctx as usize].free);
        let ok = self.apply_store(&free, &d);
        self.fctx[ctx as usize].free = free;
        if !ok {
            return false;
        }
        self.all_start(ctx, cut_at, true, cont);
        true
    }

    // ------------------------------------------------------------------ prev

    pub(crate) fn prev_start(&mut self, ctx: u32, k: u32, env: Addr, next: u32) -> bool {
        let (slot, nvars) = self.prev_slot(ctx, k);
        let mut next = next;
        if k > 0 {
            self.events.push(Event::ForallEnter { ctx });
            next = self.push_frame(FK::ForallExit, next);
        }
        let env1 = self.copy_env1(env, nvars, slot);
        let barrier = self.choices.len() as u32;
        let check = self.push_frame(
            FK::PrevCheck {
                ctx,
                k,
                env,
                copy: env1 + slot,
                barrier,
            },
            next,
        );
        self.cur = self.prev_inner(ctx, k, env1, check);
        true
    }

    /// The slot of variable `k` (outermost first) of forall `ctx`, and the size of its
    /// environment (no copy of the context: this runs for every level of every proof).
    #[inline]
    fn prev_slot(&self, ctx: u32, k: u32) -> (u32, u32) {
        let c = &self.fctx[ctx as usize];
        (c.vars_outer[k as usize], c.nvars)
    }

    /// [`Machine::copy_env`] with the one fresh slot `fresh`, for `prev`. Every other slot
    /// holds what the original slot dereferences to (its value, or a reference to its
    /// unbound variable) instead of a reference to the slot: the same term for every reader
    /// (all of them dereference), without the reference chains that nested levels would
    /// otherwise build (one more link per level). The original's bindings are older than
    /// the copy, so no backtracking can undo them while the copy lives.
    fn copy_env1(&mut self, env: Addr, nvars: u32, fresh: u32) -> Addr {
        let base = self.heap.cells.len() as Addr;
        self.heap.cells.reserve(nvars as usize);
        for s in 0..nvars {
            let c = if s == fresh {
                Cell::Ref(base + s)
            } else {
                self.heap.ref_cell(env + s)
            };
            self.heap.cells.push(c);
        }
        base
    }

    fn prev_inner(&mut self, ctx: u32, k: u32, env1: Addr, next: u32) -> u32 {
        let c = &self.fctx[ctx as usize];
        let (levels, body, nvars) = (c.vars_outer.len(), c.body, c.nvars);
        if (k as usize) + 1 < levels {
            self.push_frame(
                FK::PrevStart {
                    ctx,
                    k: k + 1,
                    env: env1,
                },
                next,
            )
        } else {
            self.push_frame(
                FK::Goal {
                    g: body,
                    env: env1,
                    nvars,
                },
                next,
            )
        }
    }

    pub(crate) fn prev_check(
        &mut self,
        ctx: u32,
        k: u32,
        env: Addr,
        copy: Addr,
        barrier: u32,
        next: u32,
    ) -> bool {
        let d = self.heap.deref(copy);
        if !matches!(self.heap.cell(d), Cell::Ref(_)) {
            return false;
        }
        let len = self.heap.excl(d).len();
        if len == 0 {
            return true;
        }
        self.cut_to(barrier);
        let mut n = next;
        for i in (0..len).rev() {
            let v = self.heap.excl(d)[i];
            n = self.push_frame(
                FK::PrevValue {
                    ctx,
                    k,
                    env,
                    val: v,
                },
                n,
            );
        }
        self.cur = n;
        true
    }

    pub(crate) fn prev_value(&mut self, ctx: u32, k: u32, env: Addr, val: Addr, next: u32) -> bool {
        let (slot, nvars) = self.prev_slot(ctx, k);
        let env2 = self.copy_env1(env, nvars, slot);
        if !self.unify(env2 + slot, val) {
            return false;
        }
        self.cur = self.prev_inner(ctx, k, env2, next);
        true
    }
}
