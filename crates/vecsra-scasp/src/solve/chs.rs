//! The coinductive checks (docs/scasp-engine.md §3.3): every user goal is compared with its
//! ancestors and with the proved log before it is expanded. Also the procedure `differ`
//! (the oracle's `loop_term/2`) that propagates disequalities between a goal and the
//! complementary goals around it.
//!
//! The proved log is indexed (docs/scasp-engine.md §6.4) by functor, polarity and first-argument constant
//! ([`RelTable`]); ground `Plain` entries by ground hash (chains, newest first). An entry
//! that was not ground when logged keeps one of its unbound variables as a *witness*
//! ([`ProvedEntry::wit`]): while the witness is unbound the entry is not ground, so it can
//! be identical to no ground goal. Every binding of a watched variable is noted by the heap
//! ([`crate::term::Heap::note_bind`]); the next check moves the entries watching it onto
//! their buckets' `revived` lists, and rules 1 and 3 for a ground goal visit only those
//! (the other nonground entries cannot match it). The verdicts, the order of every visit
//! that changes the state (rule 5) and so the answers are those of the full scans (tests
//! below compare both over the conformance corpus); only the step count (work) is smaller.

use super::machine::{Machine, NONE, PK, ProvedEntry};
use crate::compile::code::PredId;
use crate::symbols::FunId;
use crate::term::{Addr, Cell};
use rustc_hash::FxHashMap;

#[cfg(test)]
thread_local! {
    /// Tests: visit every nonground entry with a full term walk (no witness
    /// skip), to compare against.
    static INDEX_OFF: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// False in tests that compare against the unindexed scans.
#[inline]
fn index_on() -> bool {
    #[cfg(test)]
    {
        !INDEX_OFF.with(|c| c.get())
    }
    #[cfg(not(test))]
    {
        true
    }
}

/// Outcome of the checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Ground and already proved: leaf `proved(G)`.
    Proved,
    /// Coinductive success: leaf `chs(G)`.
    CoSuccess,
    /// Coinductive failure (contradiction or positive loop).
    Fail,
    /// Expand the goal by its clauses.
    Continue,
}

/// Proved-log indices (oldest first) of one group of entries.
#[derive(Debug, Default)]
struct Bucket {
    /// Every entry.
    all: Vec<u32>,
    /// Entries whose atom was not ground when logged.
    nonground: Vec<u32>,
    /// The `nonground` entries whose witness variable was bound at some point since they
    /// were logged ([`ProvedEntry::revived`], in no particular order): only they can have
    /// become ground.
    revived: Vec<u32>,
    /// `Chs` entries.
    chs: Vec<u32>,
    /// `Plain` entries ground when logged, by [`crate::term::Heap::ground_hash`]: the
    /// newest entry of each hash, older ones through [`RelTable::chain`] (only kept in the
    /// per-key buckets; no vector per hash).
    plain_ground: FxHashMap<u64, u32>,
}

impl Bucket {
    fn push(&mut self, i: u32, e: &ProvedEntry, hashed: bool, chain: &mut Vec<u32>) {
        self.all.push(i);
        if !e.ground {
            self.nonground.push(i);
        } else if hashed && e.kind == PK::Plain {
            let prev = self.plain_ground.insert(e.gh, i).unwrap_or(NONE);
            if chain.len() <= i as usize {
                chain.resize(i as usize + 1, NONE);
            }
            chain[i as usize] = prev;
        }
        if e.kind == PK::Chs {
            self.chs.push(i);
        }
    }

    fn pop(&mut self, i: u32, e: &ProvedEntry, hashed: bool, chain: &[u32]) {
        self.all.pop();
        if !e.ground {
            self.nonground.pop();
            if e.revived
                && let Some(p) = self.revived.iter().rposition(|&x| x == i)
            {
                self.revived.swap_remove(p);
            }
        } else if hashed && e.kind == PK::Plain {
            match chain[i as usize] {
                NONE => {
                    self.plain_ground.remove(&e.gh);
                }
                prev => {
                    self.plain_ground.insert(e.gh, prev);
                }
            }
        }
        if e.kind == PK::Chs {
            self.chs.pop();
        }
    }

    /// The `Plain` ground entries with hash `h`, newest first.
    fn ground_with<'a>(&self, h: u64, chain: &'a [u32]) -> Chain<'a> {
        Chain {
            next: self.plain_ground.get(&h).copied().unwrap_or(NONE),
            chain,
        }
    }
}

/// Walks a hash chain of [`Bucket::plain_ground`], newest first.
struct Chain<'a> {
    next: u32,
    chain: &'a [u32],
}

impl Iterator for Chain<'_> {
    type Item = u32;
    #[inline]
    fn next(&mut self) -> Option<u32> {
        if self.next == NONE {
            return None;
        }
        let r = self.next;
        self.next = self.chain[r as usize];
        Some(r)
    }
}

/// The proved-log entries of one functor and polarity, indexed for the checks (docs/scasp-engine.md §6.4).
/// An entry whose first argument is a constant other than the goal's can take part in no
/// check (it is neither identical, nor a variant, nor unifiable, and `differ` stops at
/// once on it), so entries are bucketed by the constant of their first argument.
/// Only `Plain` and `Chs` entries are indexed (reused `Proved` entries take part in no
/// check).
#[derive(Debug, Default)]
struct RelIdx {
    /// All entries (for goals whose first argument is a variable).
    every: Bucket,
    /// Entries whose first argument was not a constant when logged (or of arity 0).
    unkeyed: Bucket,
    /// Entries by the constant of their first argument ([`crate::term::Heap::atomic_key`]).
    by_key: FxHashMap<u64, Bucket>,
}

/// What a goal's first argument says about the entries it can meet.
#[derive(Clone, Copy)]
enum Class {
    /// A constant: its bucket and the unkeyed one.
    Const(u64),
    /// A compound (or arity 0): the unkeyed bucket only.
    Unkeyed,
    /// A variable: every entry.
    Var,
}

impl RelIdx {
    /// The buckets a goal of class `c` can meet (at most two).
    fn buckets(&self, c: Class) -> [Option<&Bucket>; 2] {
        match c {
            Class::Const(k) => [self.by_key.get(&k), Some(&self.unkeyed)],
            Class::Unkeyed => [Some(&self.unkeyed), None],
            Class::Var => [Some(&self.every), None],
        }
    }
}

/// The indexed proved log of one functor: positive and negated entries apart.
#[derive(Debug, Default)]
pub struct FunRels {
    pos: RelIdx,
    neg: RelIdx,
}

impl FunRels {
    fn side(&mut self, neg: bool) -> &mut RelIdx {
        if neg { &mut self.neg } else { &mut self.pos }
    }

    /// Indexes entry `i`.
    fn push(&mut self, i: u32, e: &ProvedEntry, chain: &mut Vec<u32>) {
        let r = self.side(e.neg);
        r.every.push(i, e, false, chain);
        match e.key {
            Some(k) => r.by_key.entry(k).or_default().push(i, e, true, chain),
            None => r.unkeyed.push(i, e, true, chain),
        }
    }

    /// Puts entry `i` (nonground, its witness just bound) on its buckets' `revived` lists.
    fn revive(&mut self, i: u32, e: &ProvedEntry) {
        let r = self.side(e.neg);
        r.every.revived.push(i);
        match e.key {
            Some(k) => {
                if let Some(b) = r.by_key.get_mut(&k) {
                    b.revived.push(i);
                }
            }
            None => r.unkeyed.revived.push(i),
        }
    }

    /// Removes entry `e` (index `i`), the newest one indexed (undo on backtracking).
    fn pop(&mut self, i: u32, e: &ProvedEntry, chain: &[u32]) {
        let r = self.side(e.neg);
        r.every.pop(i, e, false, chain);
        match e.key {
            Some(k) => {
                if let Some(b) = r.by_key.get_mut(&k) {
                    b.pop(i, e, true, chain);
                }
            }
            None => r.unkeyed.pop(i, e, true, chain),
        }
    }
}

/// The indexed proved log of every functor: a dense slot per functor met so far.
#[derive(Debug, Default)]
pub struct RelTable {
    /// Functor id → 1 + index into `tabs` (0: none yet).
    slot: Vec<u32>,
    tabs: Vec<FunRels>,
    /// Proved-log index → the next older entry with the same ground hash in the same
    /// bucket ([`NONE`]: none), for the entries in a [`Bucket::plain_ground`] chain.
    chain: Vec<u32>,
}

impl RelTable {
    /// Indexes proved-log entry `i` (functor `e.fun`).
    pub(crate) fn push(&mut self, i: u32, e: &ProvedEntry) {
        let mut chain = std::mem::take(&mut self.chain);
        self.get_mut(e.fun).push(i, e, &mut chain);
        self.chain = chain;
    }

    /// Removes entry `e` (index `i`), the newest one indexed.
    pub(crate) fn pop(&mut self, i: u32, e: &ProvedEntry) {
        let chain = std::mem::take(&mut self.chain);
        self.get_mut(e.fun).pop(i, e, &chain);
        self.chain = chain;
    }

    /// The entries of functor `f` (created empty on first use).
    pub(crate) fn get_mut(&mut self, f: FunId) -> &mut FunRels {
        let i = f.0 as usize;
        if i >= self.slot.len() {
            self.slot.resize(i + 1, 0);
        }
        if self.slot[i] == 0 {
            self.tabs.push(FunRels::default());
            self.slot[i] = self.tabs.len() as u32;
        }
        &mut self.tabs[self.slot[i] as usize - 1]
    }

    /// Proved-log indices of the `Plain` and `Chs` entries of functor `f` (negated when
    /// `neg`) that a literal whose first argument has key `key`
    /// ([`crate::term::Heap::atomic_key`]) can match: for a constant, its bucket and the
    /// unkeyed one; otherwise all (`solve::dcc`).
    pub(crate) fn entries(&self, f: FunId, neg: bool, key: Option<u64>) -> [&[u32]; 2] {
        let Some(r) = self.get(f) else {
            return [&[], &[]];
        };
        let side = if neg { &r.neg } else { &r.pos };
        match key {
            Some(k) => [
                side.by_key.get(&k).map_or(&[][..], |b| &b.all[..]),
                &side.unkeyed.all[..],
            ],
            None => [&side.every.all[..], &[]],
        }
    }

    /// The entries of functor `f`, if any were logged.
    fn get(&self, f: FunId) -> Option<&FunRels> {
        match self.slot.get(f.0 as usize) {
            Some(&s) if s > 0 => Some(&self.tabs[s as usize - 1]),
            _ => None,
        }
    }
}

/// The union of two ascending index lists, newest first.
struct Desc<'a> {
    a: &'a [u32],
    b: &'a [u32],
}

impl Iterator for Desc<'_> {
    type Item = u32;
    fn next(&mut self) -> Option<u32> {
        match (self.a.last(), self.b.last()) {
            (Some(&x), Some(&y)) if x > y => {
                self.a = &self.a[..self.a.len() - 1];
                Some(x)
            }
            (_, Some(&y)) => {
                self.b = &self.b[..self.b.len() - 1];
                Some(y)
            }
            (Some(&x), None) => {
                self.a = &self.a[..self.a.len() - 1];
                Some(x)
            }
            (None, None) => None,
        }
    }
}

/// List `f` of the buckets, merged newest first.
fn desc<'a>(bs: [Option<&'a Bucket>; 2], f: impl Fn(&'a Bucket) -> &'a [u32]) -> Desc<'a> {
    Desc {
        a: bs[0].map(&f).unwrap_or(&[]),
        b: bs[1].map(&f).unwrap_or(&[]),
    }
}

impl Machine {
    /// Runs the checks of docs/scasp-engine.md §3.3 for goal `atom` (negated when `neg`) of predicate `pid`.
    pub(crate) fn chs_check(&mut self, pid: PredId, atom: Addr, neg: bool) -> Verdict {
        let fun = self.prog.pred(pid).fun;
        // The checks read the indexed log but never change it: move the table out while
        // they run (three vectors; no copy, no allocation).
        let mut table = std::mem::take(&mut self.rels);
        // entries whose witness variable was bound since the last check: revive them
        while let Some(v) = self.heap.woke.pop() {
            let mut r = self.heap.watch.get(v as usize).copied().unwrap_or(NONE);
            while r != NONE {
                let e = &mut self.proved[r as usize];
                let next = e.wit_prev;
                if !e.revived {
                    e.revived = true;
                    let e = *e;
                    table.get_mut(e.fun).revive(r, &e);
                }
                r = next;
            }
        }
        // the functor's slot, made once (an empty default per check would write a large
        // struct on every goal)
        table.get_mut(fun);
        let mut work = 0u64;
        let rels = table.get(fun).expect("slot made above");
        let v = self.chs_check_in(fun, atom, neg, rels, &table.chain, &mut work);
        // Every visited ancestor or proved-log entry counts against the step limit (docs/scasp-engine.md §3.12),
        // so it also bounds a deep derivation whose checks grow with its depth.
        self.steps += work;
        self.rels = table;
        if v == Verdict::Fail && self.probing() && !self.heap.is_ground(&self.prog.symbols, atom) {
            // A non-ground goal can fail here by a variant (rules 3 and 4) where its
            // instances would go on: inside a failure probe (`compile::probe`) that
            // failure says nothing of the instances, so the probe decides nothing.
            self.probe_give_up();
        }
        v
    }

    /// [`Machine::chs_check`] with the relatives `rels` of the goal's functor. The order
    /// of visits that can change the state (rule 5) is the oracle's: proved-log entries
    /// newest first, then ancestors nearest first. Ancestors are reached through the
    /// per-functor chain ([`super::machine::Anc::prev_same`]); the `not` count between
    /// the goal and an ancestor is a difference of [`super::machine::Anc::negc`].
    fn chs_check_in(
        &mut self,
        fun: FunId,
        atom: Addr,
        neg: bool,
        rels: &FunRels,
        chain: &[u32],
        work: &mut u64,
    ) -> Verdict {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let syms = &prog.symbols;
        let gh = self.heap.ground_hash(syms, atom);
        self.last_gh = gh;
        let ground = gh.is_some();
        let (same, comp) = if neg {
            (&rels.neg, &rels.pos)
        } else {
            (&rels.pos, &rels.neg)
        };
        let d = self.heap.deref(atom);
        let class = match self.heap.cell(d) {
            Cell::Fun(_) => match self.heap.atomic_key(d + 1) {
                Some(k) => Class::Const(k),
                None if self.heap.is_var(d + 1) => Class::Var,
                None => Class::Unkeyed,
            },
            _ => Class::Unkeyed,
        };
        let plain = |m: &Machine, r: u32| m.proved[r as usize].kind == PK::Plain;
        let indexed = index_on();
        let still_nonground = |m: &Machine, r: u32| {
            let w = m.proved[r as usize].wit;
            indexed && w != NONE && m.heap.is_unbound(w)
        };
        // 1. already proved
        if let Some(h) = gh {
            for b in same.buckets(class).into_iter().flatten() {
                for r in b.ground_with(h, chain) {
                    *work += 1;
                    if self
                        .heap
                        .identical(syms, atom, self.proved[r as usize].atom)
                    {
                        return Verdict::Proved;
                    }
                }
                // only an entry whose witness was bound can have become ground
                let cands = if indexed { &b.revived } else { &b.nonground };
                for &r in cands.iter().rev() {
                    *work += 1;
                    // an entry whose variable is still unbound is not ground, so not `G`
                    if plain(self, r)
                        && !still_nonground(self, r)
                        && self
                            .heap
                            .identical(syms, atom, self.proved[r as usize].atom)
                    {
                        return Verdict::Proved;
                    }
                }
            }
        }
        // 2. coinductive success
        let walk = self.anc_walk(
            fun,
            match class {
                Class::Const(k) => Some(k),
                Class::Unkeyed | Class::Var => None,
            },
        );
        let cur_negc = self.cur_negc();
        let init: u32 = if neg { 1 } else { 0 };
        let mut w = walk;
        while let Some(ai) = w.next(&self.ancs) {
            let p = self.ancs[ai as usize];
            *work += 1;
            // `not` ancestors strictly nearer than `p`.
            let n = init + cur_negc - p.negc;
            if neg && p.neg {
                if self.goal_variant(atom, p.atom) {
                    if self.unify(atom, p.atom) {
                        return Verdict::CoSuccess;
                    }
                    return Verdict::Fail;
                }
            } else if !neg && !p.neg && self.heap.identical(syms, atom, p.atom) {
                if n > 0 && n.is_multiple_of(2) {
                    return Verdict::CoSuccess;
                }
                break;
            }
        }
        // 3. coinductive failure by contradiction (a ground entry is identical or a variant
        // only of a ground goal)
        // For a ground goal a variant is an identical term.
        let contra = |m: &Machine, a: Addr| {
            m.heap.identical(syms, atom, a) || (!ground && m.goal_variant(atom, a))
        };
        for b in comp.buckets(class).into_iter().flatten() {
            if let Some(h) = gh {
                for r in b.ground_with(h, chain) {
                    *work += 1;
                    if contra(self, self.proved[r as usize].atom) {
                        return Verdict::Fail;
                    }
                }
            }
            let cands = if indexed && ground {
                &b.revived
            } else {
                &b.nonground
            };
            for &r in cands.iter().rev() {
                *work += 1;
                if plain(self, r)
                    && !(ground && still_nonground(self, r))
                    && contra(self, self.proved[r as usize].atom)
                {
                    return Verdict::Fail;
                }
            }
        }
        let mut w = walk;
        while let Some(ai) = w.next(&self.ancs) {
            let p = self.ancs[ai as usize];
            *work += 1;
            if p.neg != neg && contra(self, p.atom) {
                return Verdict::Fail;
            }
        }
        // 4. positive loop: ancestors nearer than the nearest `not` ancestor
        if !neg {
            let mut w = walk;
            while let Some(ai) = w.next(&self.ancs) {
                let p = self.ancs[ai as usize];
                *work += 1;
                if p.neg || p.negc != cur_negc {
                    break;
                }
                if self.goal_variant(atom, p.atom) || self.clp_subsumed(atom, p.atom) {
                    return Verdict::Fail;
                }
            }
        }
        // 5. propagate constraints
        let cb = comp.buckets(class);
        if ground {
            // `differ` between two ground atoms that are not identical (rule 3 caught
            // those) changes nothing: only entries logged non-ground need it.
            for r in desc(cb, |b| &b.nonground) {
                *work += 1;
                if plain(self, r) && !self.differ(atom, self.proved[r as usize].atom) {
                    return Verdict::Fail;
                }
            }
            let mut w = walk;
            while let Some(ai) = w.next(&self.ancs) {
                let p = self.ancs[ai as usize];
                *work += 1;
                if p.neg != neg && !self.differ(atom, p.atom) {
                    return Verdict::Fail;
                }
            }
        } else if neg {
            // Positive `Plain`/`Chs` relatives, then positive ancestors, that unify.
            for r in desc(cb, |b| &b.all) {
                *work += 1;
                let e = self.proved[r as usize].atom;
                if self.unifiable_constrained(atom, e) {
                    self.differ_or_undo(atom, e);
                }
            }
            let mut w = walk;
            while let Some(ai) = w.next(&self.ancs) {
                let p = self.ancs[ai as usize];
                *work += 1;
                if !p.neg && self.unifiable_constrained(atom, p.atom) {
                    self.differ_or_undo(atom, p.atom);
                }
            }
        } else {
            // Negated coinductive relatives that unify.
            for r in desc(cb, |b| &b.chs) {
                *work += 1;
                let e = self.proved[r as usize].atom;
                if self.unifiable_constrained(atom, e) {
                    self.differ_or_undo(atom, e);
                }
            }
        }
        Verdict::Continue
    }

    fn differ_or_undo(&mut self, a: Addr, b: Addr) {
        let mark = self.heap.trail.len() as u32;
        if !self.differ(a, b) {
            self.heap.undo_trail(mark);
            self.clp.undo_to(mark);
        }
    }

    /// `differ(A, B)` (docs/scasp-engine.md §3.3; the oracle's `loop_term/2`): make the atoms different at the
    /// first argument position where that is possible, unifying the positions before it.
    /// On failure the caller undoes.
    pub(crate) fn differ(&mut self, a: Addr, b: Addr) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let syms = &prog.symbols;
        let (a, b) = (self.heap.deref(a), self.heap.deref(b));
        let n = match self.heap.cell(a) {
            Cell::Fun(f) => syms.fun_arity(f),
            _ => 0,
        };
        for i in 0..n {
            let x = a + 1 + i;
            let y = b + 1 + i;
            if self.make_different(x, y) {
                return true;
            }
            if !self.unify(x, y) {
                return false;
            }
        }
        false
    }

    /// The oracle's `loop_var_disequality/2` (committed to its first solution).
    fn make_different(&mut self, x: Addr, y: Addr) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let syms = &prog.symbols;
        let (xd, yd) = (self.heap.deref(x), self.heap.deref(y));
        let xv = matches!(self.heap.cell(xd), Cell::Ref(_));
        let yv = matches!(self.heap.cell(yd), Cell::Ref(_));
        if xv {
            self.heap.mark_attr(xd);
            if yv {
                self.heap.mark_attr(yd);
            }
        }
        if xv && yv {
            let lx = self.heap.excl(xd).to_vec();
            let ly = self.heap.excl(yd).to_vec();
            if lx.is_empty() && !ly.is_empty() {
                let mark = self.heap.trail.len() as u32;
                for v in ly {
                    if self.unify(xd, v) {
                        return true;
                    }
                    self.heap.undo_trail(mark);
                }
            } else if ly.is_empty() && !lx.is_empty() {
                let mark = self.heap.trail.len() as u32;
                for v in lx {
                    if self.unify(yd, v) {
                        return true;
                    }
                    self.heap.undo_trail(mark);
                }
            }
        }
        let mark = self.heap.trail.len() as u32;
        if self.disunify_first(x, y) {
            return true;
        }
        self.heap.undo_trail(mark);
        let _ = syms;
        false
    }

    /// `a \= b`, first successful alternative (CLP(Q) aware).
    pub(crate) fn disunify_first(&mut self, a: Addr, b: Addr) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        // A variable against a constant (the common case in `differ`): the unifier is that
        // one binding, computed without the general walk and its vector.
        let (x, y) = (self.heap.deref(a), self.heap.deref(b));
        let atomic = |c: Cell| !matches!(c, Cell::Ref(_) | Cell::Fun(_) | Cell::Ptr(_));
        let (cx, cy) = (self.heap.cell(x), self.heap.cell(y));
        let one = match (cx, cy) {
            _ if x == y => return false,
            (Cell::Ref(_), c) if atomic(c) => Some((x, y)),
            (c, Cell::Ref(_)) if atomic(c) => Some((y, x)),
            _ => None,
        };
        if let Some((v, val)) = one {
            let mark = self.heap.trail.len() as u32;
            if self.apply_ne(v, val, false) {
                return true;
            }
            self.heap.undo_trail(mark);
            self.clp.undo_to(mark);
            return false;
        }
        match self.heap.mgu(&prog.symbols, a, b) {
            None => true,
            Some(alts) => {
                for (v, val) in alts {
                    let mark = self.heap.trail.len() as u32;
                    if self.apply_ne(v, val, false) {
                        return true;
                    }
                    self.heap.undo_trail(mark);
                    self.clp.undo_to(mark);
                }
                false
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::INDEX_OFF;
    use crate::api::{Engine, EngineOptions, QueryLimits};
    use crate::output::tree::TreeMode;
    use crate::solve::ForallAlgo;

    /// Everything an answer prints (bindings, model, default and `--long` trees, JSON) for
    /// up to `n` answers, with the indexed or the unindexed scans of nonground entries.
    fn run(src: &str, query: Option<&str>, forall: ForallAlgo, n: usize, off: bool) -> String {
        INDEX_OFF.with(|c| c.set(off));
        let prog = Engine::new(EngineOptions {
            forall,
            ..Default::default()
        })
        .load_str("t.pl", src, &[]);
        let mut out = String::new();
        let Ok(prog) = prog else {
            return "no load".into();
        };
        let limits = QueryLimits {
            max_answers: Some(n),
            max_steps: Some(3_000_000),
            ..Default::default()
        };
        let it = match query {
            Some(q) => prog.session().query(q, limits).ok(),
            None => prog.session().program_query(limits),
        };
        let Some(it) = it else {
            return "no query".into();
        };
        for a in it {
            let Ok(a) = a else {
                out.push_str("stopped\n");
                break;
            };
            let names: Vec<String> = a.data.query_vars.iter().map(|(n, _)| n.clone()).collect();
            for v in names {
                out.push_str(&format!("{v} = {}\n", a.binding_text(&v)));
            }
            out.push_str(&a.model_text().join(" "));
            out.push_str(&a.tree_text(TreeMode::Mid));
            out.push_str(&a.tree_text(TreeMode::Long));
            out.push_str(&a.to_json(true).to_string());
        }
        INDEX_OFF.with(|c| c.set(false));
        out
    }

    /// A nonground entry `not q(X)` (`X ∉ [a]`) that becomes ground later is still found
    /// by rule 1 (already proved) and rule 3 (contradiction); while its variable is unbound
    /// it is skipped for ground goals.
    #[test]
    fn entries_that_become_ground_are_still_found() {
        let src = "q(a).\nr(b).\nr(c).\ns(X) :- not q(X), r(X).\n";
        for q in [
            "not q(X), X = b, not q(b)",
            "not q(X), X = b, q(b)",
            "not q(X), not q(a)",
            "not q(X), q(Y)",
            "s(X), not q(X)",
            "not q(X), r(X), not q(c)",
            "not q(X), X = Y, q(Y)",
        ] {
            for forall in [ForallAlgo::All, ForallAlgo::Prev] {
                let on = run(src, Some(q), forall, 5, false);
                let off = run(src, Some(q), forall, 5, true);
                assert_eq!(on, off, "{q}");
            }
        }
        let proved = run(
            src,
            Some("not q(X), X = b, not q(b)"),
            ForallAlgo::All,
            1,
            false,
        );
        assert!(proved.contains("proved(not q(b))"), "{proved}");
        // the witness bound by head unification (a plain variable, written in place) and
        // through a unification of two variables
        let src = "t(_).\nr(b).\nu(X, X).\n";
        for q in [
            "t(X), r(X), t(b)",
            "t(X), u(X, Y), Y = b, t(b)",
            "t(X), t(Y), X = Y, Y = b, t(b)",
        ] {
            let on = run(src, Some(q), ForallAlgo::All, 5, false);
            let off = run(src, Some(q), ForallAlgo::All, 5, true);
            assert_eq!(on, off, "{q}");
            assert!(on.contains("proved(t(b))"), "{q}: {on}");
        }
    }

    /// Every conformance program, under both forall algorithms: the scans that skip
    /// entries by their witness variable print exactly what the full scans print.
    #[test]
    fn indexed_scans_answer_like_full_scans_on_the_corpus() {
        let mut n = 0;
        for sub in ["", "random", "terms"] {
            for f in crate::test_util::conformance_programs(sub) {
                let src = std::fs::read_to_string(&f).expect("program");
                for forall in [ForallAlgo::All, ForallAlgo::Prev] {
                    let on = run(&src, None, forall, 4, false);
                    let off = run(&src, None, forall, 4, true);
                    assert_eq!(on, off, "{} {forall:?}", f.display());
                }
                n += 1;
            }
        }
        assert!(n > 300, "{n} programs");
    }
}
