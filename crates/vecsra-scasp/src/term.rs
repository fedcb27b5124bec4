//! The runtime heap of terms (docs/scasp-engine.md §6.2, §3.4, §3.10): cells, bindings, the trail,
//! variable attributes (exclusion sets, CLP(Q) ids), unification, disunification, standard
//! order, identity and variant checks, and conversion to the owned [`Term`] for printing.
//!
//! A term is addressed by the index of a cell ([`Addr`]). `Ref(a)` with `a` its own index is
//! an unbound variable; `Ptr(h)` points to a compound header `Fun(f)` whose `arity` argument
//! cells follow it. Everything that changes a cell or an attribute is recorded on the trail
//! and undone by [`Heap::undo_to`].

use crate::symbols::{FunId, Interner, Sym};
use crate::syntax::ast::{Number, Term, VarId};
use rustc_hash::FxHashMap;
use std::cmp::Ordering;
use std::sync::Arc;

/// Index of a heap cell.
pub type Addr = u32;

/// One heap cell (16 bytes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell {
    /// A variable: unbound when it points to itself, else bound to the target.
    Ref(Addr),
    /// An atom.
    Atom(Sym),
    /// A small integer.
    Int(i64),
    /// A float.
    Float(f64),
    /// A big integer or rational, index into [`Heap::nums`].
    Num(u32),
    /// A string constant, index into [`Heap::strs`].
    Str(u32),
    /// A compound header; its arguments are the next `arity` cells.
    Fun(FunId),
    /// A pointer to a compound header.
    Ptr(Addr),
}

/// An undo record.
#[derive(Clone, Copy, Debug)]
pub enum Undo {
    /// The variable was bound: reset it to unbound.
    Bind(Addr),
    /// The attribute of the variable changed: restore the previous one (`NO_ATTR` = none).
    Attr(Addr, u32),
    /// A CLP(Q) post (undone by the store itself, keyed by trail length).
    Clp,
    /// Value `pos` was inserted in place into the exclusion set of attribute `attr`
    /// (index into the attribute arena): remove it.
    ExclIns(u32, u32),
}

/// "No attribute" marker in [`Undo::Attr`].
pub const NO_ATTR: u32 = u32::MAX;

/// The attributes of a variable: its exclusion set (ground terms in standard order) and its
/// CLP(Q) variable id.
#[derive(Clone, Debug, Default)]
pub struct Attr {
    /// Ground values the variable must not take, sorted in standard order.
    pub excl: Vec<Addr>,
    /// The CLP(Q) variable behind it, if any.
    pub clp: Option<u32>,
}

/// Lengths to return to on backtracking.
#[derive(Clone, Copy, Debug, Default)]
pub struct HeapMark {
    /// Cells.
    pub cells: u32,
    /// Trail entries.
    pub trail: u32,
    /// Attribute arena.
    pub attrs: u32,
    /// Number side table.
    pub nums: u32,
    /// String side table.
    pub strs: u32,
}

/// The heap, the trail and the attribute tables.
#[derive(Debug, Default)]
pub struct Heap {
    /// The cells.
    pub cells: Vec<Cell>,
    /// Big integers and rationals (and any number that is not `Int`/`Float`).
    pub nums: Vec<Number>,
    /// Running total of the bit sizes of `nums[..=i]` ([`crate::arith::number_bits`]), for
    /// the memory bound on big numbers ([`Heap::num_bits`]).
    num_bits: Vec<u64>,
    /// String constants.
    pub strs: Vec<Arc<str>>,
    /// Undo records.
    pub trail: Vec<Undo>,
    /// Cell address → index into `attrs` (`NO_ATTR`: none; addresses past the end have
    /// none). Dense: looked up on every variable binding. Every change is trailed, and the
    /// trail is undone before cells are dropped, so no stale entry survives a cell.
    attr_of: Vec<u32>,
    attrs: Vec<Attr>,
    scratch: Vec<(Addr, Addr)>,
    pending: Vec<(Addr, Addr)>,
    /// Cell address → the newest proved-log entry whose witness variable it is
    /// (`u32::MAX`: none), kept by the solver (`solve::chs`).
    pub(crate) watch: Vec<u32>,
    /// Watched variables bound since the solver last looked (a superset: bindings undone
    /// since stay listed).
    pub(crate) woke: Vec<Addr>,
}

/// Borrowed view of a number cell.
#[derive(Clone, Copy, Debug)]
pub enum NumRef<'a> {
    /// Small integer.
    Int(i64),
    /// Float.
    Float(f64),
    /// Other number.
    Big(&'a Number),
}

impl NumRef<'_> {
    /// The owned number.
    pub fn to_number(self) -> Number {
        match self {
            NumRef::Int(i) => Number::Int(i),
            NumRef::Float(f) => Number::Float(f),
            NumRef::Big(n) => n.clone(),
        }
    }
}

/// Compares two numbers by value (standard order): equal values of different types order
/// the float first.
pub fn compare_numbers(a: &Number, b: &Number) -> Ordering {
    let by_value = match (a, b) {
        (Number::Int(x), Number::Int(y)) => x.cmp(y),
        (Number::Float(x), Number::Float(y)) => x.partial_cmp(y).unwrap_or(Ordering::Equal),
        _ => match (a.to_rational(), b.to_rational()) {
            (Some(x), Some(y)) => x.cmp(&y),
            _ => {
                let (x, y) = (a.to_f64(), b.to_f64());
                x.partial_cmp(&y).unwrap_or(Ordering::Equal)
            }
        },
    };
    if by_value != Ordering::Equal {
        return by_value;
    }
    match (matches!(a, Number::Float(_)), matches!(b, Number::Float(_))) {
        (true, false) => Ordering::Less,
        (false, true) => Ordering::Greater,
        _ => Ordering::Equal,
    }
}

/// A LIFO for term walks: the first `N` entries live inline (on the Rust stack), deeper
/// terms spill to a `Vec`, so walking a small term allocates nothing (the coinductive
/// checks compare and inspect atoms on every goal).
struct SmallStack<T: Copy, const N: usize> {
    /// `inline[..len]` is initialized (no zeroing of the whole array per walk).
    inline: [std::mem::MaybeUninit<T>; N],
    len: usize,
    spill: Vec<T>,
}

impl<T: Copy, const N: usize> SmallStack<T, N> {
    #[inline]
    fn new(first: T) -> Self {
        let mut s = SmallStack {
            inline: [const { std::mem::MaybeUninit::uninit() }; N],
            len: 0,
            spill: Vec::new(),
        };
        s.push(first);
        s
    }

    #[inline]
    fn push(&mut self, p: T) {
        // spill is non-empty only while the inline part is full, so LIFO order holds
        if self.len < N {
            self.inline[self.len] = std::mem::MaybeUninit::new(p);
            self.len += 1;
        } else {
            self.spill.push(p);
        }
    }

    #[inline]
    fn pop(&mut self) -> Option<T> {
        if let Some(p) = self.spill.pop() {
            return Some(p);
        }
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        // SAFETY: every slot below `len` was written by `push`.
        Some(unsafe { self.inline[self.len].assume_init() })
    }
}

type PairStack = SmallStack<(Addr, Addr), 32>;

/// How [`Heap::to_term`] numbers the unbound variables it meets: in order of first
/// occurrence, `VarId(i)` for the `i`-th distinct variable.
pub trait VarNames {
    /// The number of variable `a` (dereferenced), given on first sight.
    fn var_id(&mut self, a: Addr) -> u32;
}

impl VarNames for Vec<Addr> {
    fn var_id(&mut self, a: Addr) -> u32 {
        match self.iter().position(|&v| v == a) {
            Some(i) => i as u32,
            None => {
                self.push(a);
                self.len() as u32 - 1
            }
        }
    }
}

/// A [`VarNames`] table with a hash index, for terms with many variables (a whole
/// justification tree).
#[derive(Debug, Default, Clone)]
pub struct VarIndex {
    /// The variables in order of first occurrence.
    pub list: Vec<Addr>,
    map: FxHashMap<Addr, u32>,
}

impl VarNames for VarIndex {
    fn var_id(&mut self, a: Addr) -> u32 {
        let next = self.list.len() as u32;
        let id = *self.map.entry(a).or_insert(next);
        if id == next {
            self.list.push(a);
        }
        id
    }
}

/// `a.cmp(b)` (byte order, which is code-point order), with an inline loop: atom names
/// are short, and exclusion sets of atoms sort by name on every insertion.
#[inline]
fn cmp_names(a: &str, b: &str) -> Ordering {
    let (x, y) = (a.as_bytes(), b.as_bytes());
    for (p, q) in x.iter().zip(y) {
        if p != q {
            return p.cmp(q);
        }
    }
    x.len().cmp(&y.len())
}

/// One step of the term hashes ([`Heap::ground_hash`], [`Heap::atomic_key`], and the fact
/// tables' hashes in `compile::facts` and the machine's probe).
#[inline]
pub fn hash_mix(h: u64, x: u64) -> u64 {
    (h.rotate_left(5) ^ x).wrapping_mul(0x517c_c1b7_2722_0a95)
}

/// A hash of a number (big integers and rationals included).
pub fn hash_number(n: &Number) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = rustc_hash::FxHasher::default();
    n.hash(&mut h);
    h.finish()
}

impl Heap {
    /// An empty heap.
    pub fn new() -> Heap {
        Heap::default()
    }

    /// The current lengths (for a choice point).
    pub fn mark(&self) -> HeapMark {
        HeapMark {
            cells: self.cells.len() as u32,
            trail: self.trail.len() as u32,
            attrs: self.attrs.len() as u32,
            nums: self.nums.len() as u32,
            strs: self.strs.len() as u32,
        }
    }

    /// Undoes the trail down to `m.trail` (cells and side tables keep their length).
    pub fn undo_trail(&mut self, trail_len: u32) {
        while self.trail.len() > trail_len as usize {
            match self.trail.pop().expect("trail entry") {
                Undo::Bind(v) => self.cells[v as usize] = Cell::Ref(v),
                Undo::Clp => {}
                Undo::ExclIns(a, pos) => {
                    self.attrs[a as usize].excl.remove(pos as usize);
                }
                Undo::Attr(v, old) => self.attr_of[v as usize] = old,
            }
        }
    }

    /// Returns to mark `m`: undoes the trail and truncates every table.
    pub fn undo_to(&mut self, m: &HeapMark) {
        self.undo_trail(m.trail);
        self.cells.truncate(m.cells as usize);
        self.attrs.truncate(m.attrs as usize);
        self.nums.truncate(m.nums as usize);
        self.num_bits.truncate(m.nums as usize);
        self.strs.truncate(m.strs as usize);
    }

    /// Total bit size of the big numbers on the heap.
    #[inline]
    pub fn num_bits(&self) -> u64 {
        self.num_bits.last().copied().unwrap_or(0)
    }

    /// A fresh unbound variable.
    pub fn new_var(&mut self) -> Addr {
        let a = self.cells.len() as Addr;
        self.cells.push(Cell::Ref(a));
        a
    }

    /// Pushes a cell and returns its address.
    pub fn push(&mut self, c: Cell) -> Addr {
        let a = self.cells.len() as Addr;
        self.cells.push(c);
        a
    }

    /// A cell holding number `n`.
    pub fn num_cell(&mut self, n: &Number) -> Cell {
        match n {
            Number::Int(i) => Cell::Int(*i),
            Number::Float(f) => Cell::Float(*f),
            other => {
                let total = self.num_bits() + crate::arith::number_bits(other);
                self.nums.push(other.clone());
                self.num_bits.push(total);
                Cell::Num(self.nums.len() as u32 - 1)
            }
        }
    }

    /// Pushes number `n` and returns its address.
    pub fn push_num(&mut self, n: &Number) -> Addr {
        let c = self.num_cell(n);
        self.push(c)
    }

    /// A cell holding the string `s`.
    pub fn str_cell(&mut self, s: &Arc<str>) -> Cell {
        self.strs.push(s.clone());
        Cell::Str(self.strs.len() as u32 - 1)
    }

    /// Follows bindings: the address of an unbound variable, an atomic cell or a compound
    /// header.
    #[inline]
    pub fn deref(&self, mut a: Addr) -> Addr {
        loop {
            match self.cells[a as usize] {
                Cell::Ref(b) if b != a => a = b,
                Cell::Ptr(h) => return h,
                _ => return a,
            }
        }
    }

    /// The cell at `a` (after [`Heap::deref`]).
    #[inline]
    pub fn cell(&self, a: Addr) -> Cell {
        self.cells[a as usize]
    }

    /// True when `a` (dereferenced) is an unbound variable.
    #[inline]
    pub fn is_var(&self, a: Addr) -> bool {
        let a = self.deref(a);
        matches!(self.cells[a as usize], Cell::Ref(_))
    }

    /// The functor of a compound (dereferenced address), if it is one.
    #[inline]
    pub fn functor_of(&self, a: Addr) -> Option<FunId> {
        match self.cells[self.deref(a) as usize] {
            Cell::Fun(f) => Some(f),
            _ => None,
        }
    }

    /// The number at `a`, if it is one.
    pub fn number(&self, a: Addr) -> Option<NumRef<'_>> {
        match self.cells[self.deref(a) as usize] {
            Cell::Int(i) => Some(NumRef::Int(i)),
            Cell::Float(f) => Some(NumRef::Float(f)),
            Cell::Num(i) => Some(NumRef::Big(&self.nums[i as usize])),
            _ => None,
        }
    }

    /// The cell to store in an argument slot to refer to the term at `a`.
    #[inline]
    pub fn ref_cell(&self, a: Addr) -> Cell {
        let a = self.deref(a);
        match self.cells[a as usize] {
            Cell::Fun(_) => Cell::Ptr(a),
            Cell::Ref(_) => Cell::Ref(a),
            c => c,
        }
    }

    /// Binds unbound variable `v` to the term at `t` (no constraint checks).
    #[inline]
    pub fn bind_raw(&mut self, v: Addr, t: Addr) {
        self.note_bind(v);
        self.bind_quiet(v, t);
    }

    /// [`Heap::bind_raw`] without [`Heap::note_bind`] (for bindings undone at once).
    #[inline]
    fn bind_quiet(&mut self, v: Addr, t: Addr) {
        let c = self.ref_cell(t);
        self.cells[v as usize] = c;
        self.trail.push(Undo::Bind(v));
    }

    /// Records that variable `v` is being bound when some proved-log entry watches it
    /// (`watch`, set by the solver): every binding of a variable goes through here.
    #[inline]
    pub fn note_bind(&mut self, v: Addr) {
        if let Some(&w) = self.watch.get(v as usize)
            && w != u32::MAX
        {
            self.woke.push(v);
        }
    }

    /// Builds the compound `f(args..)` from argument cells; returns the header address.
    pub fn push_compound(&mut self, f: FunId, args: &[Cell]) -> Addr {
        let h = self.push(Cell::Fun(f));
        for &c in args {
            self.cells.push(c);
        }
        h
    }

    // ---------------------------------------------------------------- attributes

    /// Index into `attrs` of the attribute of `v`, or `NO_ATTR`.
    #[inline]
    fn attr_idx(&self, v: Addr) -> u32 {
        self.attr_of.get(v as usize).copied().unwrap_or(NO_ATTR)
    }

    /// The attribute of variable `v` (dereferenced), if any.
    pub fn attr(&self, v: Addr) -> Option<&Attr> {
        match self.attr_idx(v) {
            NO_ATTR => None,
            i => Some(&self.attrs[i as usize]),
        }
    }

    /// The exclusion set of `v` (empty when none).
    pub fn excl(&self, v: Addr) -> &[Addr] {
        match self.attr(v) {
            Some(a) => &a.excl,
            None => &[],
        }
    }

    /// The CLP(Q) id of variable `v`, if any.
    pub fn clp_id(&self, v: Addr) -> Option<u32> {
        self.attr(v).and_then(|a| a.clp)
    }

    /// True when `v` has any attribute.
    pub fn has_attr(&self, v: Addr) -> bool {
        self.attr_idx(v) != NO_ATTR
    }

    /// Replaces the attribute of `v` (trailed).
    pub fn set_attr(&mut self, v: Addr, a: Attr) {
        let old = self.attr_idx(v);
        self.attrs.push(a);
        let idx = self.attrs.len() as u32 - 1;
        if self.attr_of.len() <= v as usize {
            self.attr_of.resize(v as usize + 1, NO_ATTR);
        }
        self.attr_of[v as usize] = idx;
        self.trail.push(Undo::Attr(v, old));
    }

    /// Gives `v` an empty attribute when it has none (the oracle's `neg_var/2` side
    /// effect: such a variable counts as constrained for bindings and variant checks).
    pub fn mark_attr(&mut self, v: Addr) {
        if !self.has_attr(v) {
            self.set_attr(v, Attr::default());
        }
    }

    /// Sets the CLP(Q) id of `v`.
    pub fn set_clp(&mut self, v: Addr, id: u32) {
        let mut a = self.attr(v).cloned().unwrap_or_default();
        a.clp = Some(id);
        self.set_attr(v, a);
    }

    /// Adds ground value `val` to the exclusion set of unbound `v` (kept sorted, no
    /// duplicates; `ord_add_element`).
    pub fn add_excl(&mut self, syms: &Interner, v: Addr, val: Addr) {
        let val = self.deref(val);
        let idx = self.attr_idx(v);
        if idx == NO_ATTR {
            self.set_attr(
                v,
                Attr {
                    excl: vec![val],
                    clp: None,
                },
            );
            return;
        }
        // In place, with the insertion on the trail: every undo goes through the trail in
        // reverse order, so the arena entry is back as it was whenever a mark is restored
        // (a copy per added value made a set of n values cost O(n²) time and memory).
        let found = self.attrs[idx as usize]
            .excl
            .binary_search_by(|&x| self.compare_members(syms, x, val));
        if let Err(pos) = found {
            self.attrs[idx as usize].excl.insert(pos, val);
            self.trail.push(Undo::ExclIns(idx, pos as u32));
        }
    }

    /// [`Heap::compare`] of two exclusion-set members (dereferenced), with the atoms and
    /// small integers that fill most sets compared directly.
    #[inline]
    fn compare_members(&self, syms: &Interner, x: Addr, y: Addr) -> Ordering {
        match (self.cells[x as usize], self.cells[y as usize]) {
            (Cell::Atom(p), Cell::Atom(q)) if p == q => Ordering::Equal,
            (Cell::Atom(p), Cell::Atom(q)) => cmp_names(syms.name(p), syms.name(q)),
            (Cell::Int(p), Cell::Int(q)) => p.cmp(&q),
            (Cell::Int(_), Cell::Atom(_)) => Ordering::Less,
            (Cell::Atom(_), Cell::Int(_)) => Ordering::Greater,
            _ => self.compare(syms, x, y),
        }
    }

    /// One value of a batch of additions to the exclusion set of `v` (which has an
    /// attribute): `val` is a constant in its own cell whose identity is `key` (an atom's
    /// symbol, or a small integer flagged `true`). When it is neither in the set as it was
    /// when the batch began nor in `seen` (the batch's earlier values), a trail record is
    /// pushed where [`Heap::add_excl`] would push its own, and its trail index returned;
    /// the set itself and the record's final form only come at [`Heap::excl_merge`].
    /// Nothing may read the set or undo the trail in between.
    pub(crate) fn excl_defer(
        &mut self,
        syms: &Interner,
        v: Addr,
        val: Addr,
        key: (bool, u64),
        seen: &mut rustc_hash::FxHashSet<(bool, u64)>,
    ) -> Option<u32> {
        let idx = self.attr_idx(v);
        if seen.contains(&key)
            || self.attrs[idx as usize]
                .excl
                .binary_search_by(|&x| self.compare_members(syms, x, val))
                .is_ok()
        {
            return None;
        }
        seen.insert(key);
        let t = self.trail.len() as u32;
        self.trail.push(Undo::ExclIns(idx, 0));
        Some(t)
    }

    /// Ends a batch of [`Heap::excl_defer`] on `v`: `batch` lists the values that joined
    /// with their trail records, in the order they were added, `order` the indices of
    /// `batch` in standard order of the values. The values are merged into the set, and
    /// each record gets the position the additions one by one would have inserted at (the
    /// members below the value: those of the old set, plus the earlier values of the
    /// batch, counted with a Fenwick tree over `order`), so that undoing the records in
    /// reverse order goes through exactly the sets of the one-by-one additions.
    pub(crate) fn excl_merge(
        &mut self,
        syms: &Interner,
        v: Addr,
        batch: &[(Addr, u32)],
        order: &[u32],
    ) {
        let k = batch.len();
        if k == 0 {
            return;
        }
        let idx = self.attr_idx(v);
        let old = std::mem::take(&mut self.attrs[idx as usize].excl);
        let mut out = Vec::with_capacity(old.len() + k);
        // per batch entry: its rank among the batch values and the old members below it
        let mut rank = vec![0u32; k];
        let mut below = vec![0u32; k];
        let mut i = 0;
        for (j, &b) in order.iter().enumerate() {
            let val = batch[b as usize].0;
            while i < old.len() && self.compare_members(syms, old[i], val) == Ordering::Less {
                out.push(old[i]);
                i += 1;
            }
            rank[b as usize] = j as u32;
            below[b as usize] = i as u32;
            out.push(val);
        }
        out.extend_from_slice(&old[i..]);
        self.attrs[idx as usize].excl = out;
        let mut fenwick = vec![0u32; k + 1];
        for (b, &(_, t)) in batch.iter().enumerate() {
            let r = rank[b] as usize;
            let mut less = 0;
            let mut x = r;
            while x > 0 {
                less += fenwick[x];
                x &= x - 1;
            }
            self.trail[t as usize] = Undo::ExclIns(idx, below[b] + less);
            let mut x = r + 1;
            while x <= k {
                fenwick[x] += 1;
                x += x & x.wrapping_neg();
            }
        }
    }

    // ---------------------------------------------------------------- unification

    /// Constructive unification (docs/scasp-engine.md §3.4): syntactic unification with an occurs check when a
    /// variable is bound to a compound (see [`Heap::occurs_in`], a DIVERGENCE); binding
    /// a variable with an exclusion set checks the new value against every member, two
    /// constrained variables merge their sets. `clp_bind` is consulted when a CLP(Q)
    /// variable gets a value; it returns false to reject.
    pub fn unify(&mut self, syms: &Interner, a: Addr, b: Addr) -> bool {
        self.unify_in(syms, a, b, &mut |_, _, _| true, true)
    }

    /// [`Heap::unify`] with a hook for CLP(Q) variables: `clp(heap, var, value)` is called
    /// (before binding) when a variable with a CLP id is bound to a non-variable, and after
    /// binding two CLP variables with `value` the other variable.
    pub fn unify_with(
        &mut self,
        syms: &Interner,
        a: Addr,
        b: Addr,
        clp: &mut dyn FnMut(&mut Heap, Addr, Addr) -> bool,
    ) -> bool {
        self.unify_in(syms, a, b, clp, false)
    }

    /// [`Heap::unify_with`]. With `early` (no CLP(Q) hook can run), binding a variable to a
    /// constant in its exclusion set fails at once: the check of that member after the
    /// unification (`t \= s` with `t == s` ground) could only fail, and a failed
    /// unification is always undone by the caller, so only the work differs.
    fn unify_in(
        &mut self,
        syms: &Interner,
        a: Addr,
        b: Addr,
        clp: &mut dyn FnMut(&mut Heap, Addr, Addr) -> bool,
        early: bool,
    ) -> bool {
        let mut stack = std::mem::take(&mut self.scratch);
        stack.clear();
        stack.push((a, b));
        // (bound variable, its value): the variable's exclusion set is checked against the
        // value after the whole unification (the set of a bound variable no longer changes)
        let mut pending = std::mem::take(&mut self.pending);
        pending.clear();
        let mut ok = true;
        while let Some((x, y)) = stack.pop() {
            let x = self.deref(x);
            let y = self.deref(y);
            if x == y {
                continue;
            }
            match (self.cells[x as usize], self.cells[y as usize]) {
                (Cell::Ref(_), Cell::Ref(_)) => {
                    // Bind the younger variable to the older one; the survivor gets the
                    // union of both exclusion sets.
                    let (old, young) = if x < y { (x, y) } else { (y, x) };
                    let ya = self.attr(young).cloned();
                    if let Some(ya) = ya {
                        if ya.clp.is_some() && !clp(self, young, old) {
                            ok = false;
                            break;
                        }
                        if !ya.excl.is_empty() {
                            for &e in &ya.excl {
                                self.add_excl(syms, old, e);
                            }
                        }
                        if let Some(id) = ya.clp
                            && self.clp_id(old).is_none()
                        {
                            self.set_clp(old, id);
                        }
                    }
                    self.bind_raw(young, old);
                }
                (Cell::Ref(_), _) => {
                    if !self.bind_checked(syms, x, y, &mut pending, clp, early) {
                        ok = false;
                        break;
                    }
                }
                (_, Cell::Ref(_)) => {
                    if !self.bind_checked(syms, y, x, &mut pending, clp, early) {
                        ok = false;
                        break;
                    }
                }
                _ => {
                    if !self.unify_tops(syms, x, y, |p| stack.push(p)) {
                        ok = false;
                        break;
                    }
                }
            }
        }
        stack.clear();
        self.scratch = stack;
        if ok {
            'outer: for &(v, t) in &pending {
                let ai = self.attr_idx(v);
                if ai == NO_ATTR {
                    continue;
                }
                let mut j = 0;
                while j < self.attrs[ai as usize].excl.len() {
                    let s = self.attrs[ai as usize].excl[j];
                    if !self.disunify_first(syms, t, s) {
                        ok = false;
                        break 'outer;
                    }
                    j += 1;
                }
            }
        }
        pending.clear();
        self.pending = pending;
        ok
    }

    /// True when unbound variable `v` occurs in the term at `t` (dereferenced address).
    ///
    /// DIVERGENCE: the runtime unification (`=`, head unification, `unifiable/3`) performs
    /// this occurs check whenever a variable is bound to a compound, so binding `X` to
    /// `f(X)` fails instead of creating the rational tree SWI-Prolog would build. No cyclic
    /// term ever exists on the heap, so the recursive copy, printing, comparison and
    /// variant code cannot loop on one. Binding to an atomic or a variable costs nothing
    /// extra. See `tests/conformance/KNOWN_DIFFERENCES.md`.
    pub fn occurs_in(&self, syms: &Interner, v: Addr, t: Addr) -> bool {
        let t = self.deref(t);
        if !matches!(self.cells[t as usize], Cell::Fun(_)) {
            return t == v;
        }
        let mut stack = vec![t];
        while let Some(x) = stack.pop() {
            let Cell::Fun(f) = self.cells[x as usize] else {
                continue;
            };
            let n = syms.fun_arity(f);
            for i in 0..n {
                let a = self.deref(x + 1 + i);
                match self.cells[a as usize] {
                    Cell::Ref(_) if a == v => return true,
                    Cell::Fun(_) => stack.push(a),
                    _ => {}
                }
            }
        }
        false
    }

    fn bind_checked(
        &mut self,
        syms: &Interner,
        v: Addr,
        t: Addr,
        pending: &mut Vec<(Addr, Addr)>,
        clp: &mut dyn FnMut(&mut Heap, Addr, Addr) -> bool,
        early: bool,
    ) -> bool {
        if matches!(self.cells[t as usize], Cell::Fun(_)) && self.occurs_in(syms, v, t) {
            return false;
        }
        if let Some(a) = self.attr(v) {
            let has_clp = a.clp.is_some();
            if !a.excl.is_empty() {
                if early
                    && self.atomic_key(t).is_some()
                    && a.excl.iter().any(|&s| self.atomic_eq(s, t))
                {
                    return false;
                }
                pending.push((v, t));
            }
            if has_clp && !clp(self, v, t) {
                return false;
            }
        }
        self.bind_raw(v, t);
        true
    }

    /// The most general unifier of `a` and `b` as `(variable, value)` pairs in left-to-right
    /// binding order, computed without leaving any binding (attributes are ignored, as
    /// SWI's `unifiable/3`). `None` when they do not unify.
    pub fn mgu(&mut self, syms: &Interner, a: Addr, b: Addr) -> Option<Vec<(Addr, Addr)>> {
        let mark = self.trail.len() as u32;
        let mut out = Vec::new();
        let mut stack = PairStack::new((a, b));
        let mut ok = true;
        while let Some((x, y)) = stack.pop() {
            let x = self.deref(x);
            let y = self.deref(y);
            if x == y {
                continue;
            }
            match (self.cells[x as usize], self.cells[y as usize]) {
                (Cell::Ref(_), _) => {
                    if self.occurs_in(syms, x, y) {
                        ok = false;
                        break;
                    }
                    out.push((x, y));
                    self.bind_quiet(x, y);
                }
                (_, Cell::Ref(_)) => {
                    if self.occurs_in(syms, y, x) {
                        ok = false;
                        break;
                    }
                    out.push((y, x));
                    self.bind_quiet(y, x);
                }
                _ => {
                    if !self.unify_tops(syms, x, y, |p| stack.push(p)) {
                        ok = false;
                        break;
                    }
                }
            }
        }
        self.undo_trail(mark);
        if ok { Some(out) } else { None }
    }

    /// One step of unifying two non-variable cells: two compounds of the same functor hand
    /// their argument pairs to `push` (last first, so a stack pops them left to right),
    /// the same atomic value unifies; anything else clashes (false).
    #[inline]
    fn unify_tops(
        &self,
        syms: &Interner,
        x: Addr,
        y: Addr,
        mut push: impl FnMut((Addr, Addr)),
    ) -> bool {
        match (self.cells[x as usize], self.cells[y as usize]) {
            (Cell::Fun(f), Cell::Fun(g)) => {
                if f != g {
                    return false;
                }
                for i in (0..syms.fun_arity(f)).rev() {
                    push((x + 1 + i, y + 1 + i));
                }
                true
            }
            _ => self.atomic_eq(x, y),
        }
    }

    /// Whether the cells at `x` and `y` are the same atomic value (false for anything else).
    #[inline]
    fn atomic_eq(&self, x: Addr, y: Addr) -> bool {
        match (self.cells[x as usize], self.cells[y as usize]) {
            (Cell::Atom(p), Cell::Atom(q)) => p == q,
            (Cell::Int(p), Cell::Int(q)) => p == q,
            (Cell::Float(p), Cell::Float(q)) => p.to_bits() == q.to_bits(),
            (Cell::Num(p), Cell::Num(q)) => self.nums[p as usize] == self.nums[q as usize],
            (Cell::Str(p), Cell::Str(q)) => self.strs[p as usize] == self.strs[q as usize],
            _ => false,
        }
    }

    /// True when compounds `a` and `b` certainly do not unify, as seen from their
    /// arguments alone (no binding is made): different functors, two different atoms or
    /// small integers at the same position, or a constant at a position where the other
    /// has an unbound variable that excludes it (binding it there, or binding it to a
    /// variable earlier, leaves the value excluded, so the unification fails whatever its
    /// order). False means "unknown".
    pub fn clash_at_top(&self, syms: &Interner, a: Addr, b: Addr) -> bool {
        let (a, b) = (self.deref(a), self.deref(b));
        let (Cell::Fun(f), Cell::Fun(g)) = (self.cells[a as usize], self.cells[b as usize]) else {
            return false;
        };
        if f != g {
            return true;
        }
        let excludes = |v: Addr, c: Addr| self.excl(v).iter().any(|&s| self.atomic_eq(s, c));
        for i in 1..=syms.fun_arity(f) {
            let (x, y) = (self.deref(a + i), self.deref(b + i));
            match (self.cells[x as usize], self.cells[y as usize]) {
                (Cell::Atom(p), Cell::Atom(q)) if p != q => return true,
                (Cell::Int(p), Cell::Int(q)) if p != q => return true,
                (Cell::Atom(_), Cell::Int(_)) | (Cell::Int(_), Cell::Atom(_)) => return true,
                (Cell::Ref(_), Cell::Atom(_) | Cell::Int(_)) if excludes(x, y) => return true,
                (Cell::Atom(_) | Cell::Int(_), Cell::Ref(_)) if excludes(y, x) => return true,
                _ => {}
            }
        }
        false
    }

    /// Applies disunification alternative `(var, value)`: succeeds only when `value` is
    /// ground (it joins `var`'s exclusion set). CLP(Q) variables are not handled here.
    pub fn apply_diseq_alt(&mut self, syms: &Interner, var: Addr, value: Addr) -> bool {
        let var = self.deref(var);
        if !matches!(self.cells[var as usize], Cell::Ref(_)) {
            return false;
        }
        if self.is_var(value) || !self.is_ground(syms, value) {
            return false;
        }
        self.add_excl(syms, var, value);
        true
    }

    /// `a \= b` taking the first alternative that succeeds (deterministic form used inside
    /// unification hooks and `differ`).
    pub fn disunify_first(&mut self, syms: &Interner, a: Addr, b: Addr) -> bool {
        // two constants (the exclusion checks of a binding): no unifier walk
        let (x, y) = (self.deref(a), self.deref(b));
        if self.atomic_key(x).is_some() && self.atomic_key(y).is_some() {
            return !self.atomic_eq(x, y);
        }
        match self.mgu(syms, a, b) {
            None => true,
            Some(alts) => {
                for (v, val) in alts {
                    if self.apply_diseq_alt(syms, v, val) {
                        return true;
                    }
                }
                false
            }
        }
    }

    // ---------------------------------------------------------------- inspection

    /// True when the term at `a` has no unbound variable.
    pub fn is_ground(&self, syms: &Interner, a: Addr) -> bool {
        let mut stack: SmallStack<Addr, 32> = SmallStack::new(a);
        while let Some(x) = stack.pop() {
            let x = self.deref(x);
            match self.cells[x as usize] {
                Cell::Ref(_) => return false,
                Cell::Fun(f) => {
                    let n = syms.fun_arity(f);
                    for i in 0..n {
                        stack.push(x + 1 + i);
                    }
                }
                _ => {}
            }
        }
        true
    }

    /// A hash of the term at `a` when it is ground (`None` when it has a variable), in one
    /// walk. Terms that are [`Heap::identical`] hash alike; the converse needs a check.
    pub fn ground_hash(&self, syms: &Interner, a: Addr) -> Option<u64> {
        self.ground_hash_or_var(syms, a).ok()
    }

    /// [`Heap::ground_hash`], or the first unbound variable met (dereferenced) when the term
    /// is not ground.
    pub fn ground_hash_or_var(&self, syms: &Interner, a: Addr) -> Result<u64, Addr> {
        // Fast path for an atom whose arguments are all atomic or unbound (most goals):
        // the same pre-order walk as below, without the stack.
        let d = self.deref(a);
        if let Cell::Fun(f) = self.cells[d as usize] {
            let mut h = hash_mix(0, hash_mix(3, f.0 as u64));
            let mut flat = true;
            for i in 1..=syms.fun_arity(f) {
                let x = self.deref(d + i);
                match self.cells[x as usize] {
                    Cell::Ref(_) => return Err(x),
                    Cell::Fun(_) => {
                        flat = false;
                        break;
                    }
                    _ => h = hash_mix(h, self.atomic_key(x).unwrap_or(0)),
                }
            }
            if flat {
                return Ok(h);
            }
        }
        let mut h: u64 = 0;
        let mut stack: SmallStack<Addr, 32> = SmallStack::new(a);
        while let Some(x) = stack.pop() {
            let x = self.deref(x);
            let v = match self.cells[x as usize] {
                Cell::Ref(_) => return Err(x),
                Cell::Fun(f) => {
                    let n = syms.fun_arity(f);
                    for i in (0..n).rev() {
                        stack.push(x + 1 + i);
                    }
                    hash_mix(3, f.0 as u64)
                }
                _ => self.atomic_key(x).unwrap_or(0),
            };
            h = hash_mix(h, v);
        }
        Ok(h)
    }

    /// True when variable `v` (an address that held an unbound variable) is still unbound.
    #[inline]
    pub fn is_unbound(&self, v: Addr) -> bool {
        self.cells[v as usize] == Cell::Ref(v)
    }

    /// A hash key of the atomic term at `a` (dereferenced): `None` for a variable or a
    /// compound. Equal constants give equal keys; different keys mean different constants.
    pub fn atomic_key(&self, a: Addr) -> Option<u64> {
        let a = self.deref(a);
        Some(match self.cells[a as usize] {
            Cell::Atom(s) => hash_mix(1, s.0 as u64),
            Cell::Int(i) => hash_mix(2, i as u64),
            Cell::Float(f) => hash_mix(4, f.to_bits()),
            Cell::Num(i) => hash_mix(5, hash_number(&self.nums[i as usize])),
            Cell::Str(i) => {
                use std::hash::{Hash, Hasher};
                let mut st = rustc_hash::FxHasher::default();
                self.strs[i as usize].hash(&mut st);
                hash_mix(6, st.finish())
            }
            Cell::Ref(_) | Cell::Fun(_) | Cell::Ptr(_) => return None,
        })
    }

    /// The distinct unbound variables of the term at `a`, in order of first occurrence.
    pub fn term_vars(&self, syms: &Interner, a: Addr, out: &mut Vec<Addr>) {
        let mut stack = vec![a];
        while let Some(x) = stack.pop() {
            let x = self.deref(x);
            match self.cells[x as usize] {
                Cell::Ref(_) if !out.contains(&x) => {
                    out.push(x);
                }
                Cell::Fun(f) => {
                    let n = syms.fun_arity(f);
                    for i in (0..n).rev() {
                        stack.push(x + 1 + i);
                    }
                }
                _ => {}
            }
        }
    }

    /// Structural identity (`==`).
    pub fn identical(&self, syms: &Interner, a: Addr, b: Addr) -> bool {
        self.compare_walk(syms, a, b, true) == Ordering::Equal
    }

    /// Variant check (`=@=`): equal up to a consistent renaming of variables. Two CLP(Q)
    /// variables count as variants whatever their constraints; the solver's coinductive
    /// checks use [`Heap::variant_by`] with a comparison of their constraints instead.
    pub fn variant(&self, syms: &Interner, a: Addr, b: Addr) -> bool {
        self.variant_by(syms, a, b, &|_, _| true)
    }

    /// [`Heap::variant`], where two CLP(Q) variables are variants only when `clp_same`
    /// says so (SWI's `=@=` compares the attributes of attributed variables as variants).
    pub fn variant_by(
        &self,
        syms: &Interner,
        a: Addr,
        b: Addr,
        clp_same: &dyn Fn(Addr, Addr) -> bool,
    ) -> bool {
        // A cheap pass over the arguments first: a variable against a non-variable, an
        // attributed variable against a plain one, or two different constants at the same
        // position already decide it (the coinductive checks mostly meet such pairs).
        let (da, db) = (self.deref(a), self.deref(b));
        if let (Cell::Fun(f), Cell::Fun(g)) = (self.cells[da as usize], self.cells[db as usize]) {
            if f != g {
                return false;
            }
            for i in 1..=syms.fun_arity(f) {
                let (x, y) = (self.deref(da + i), self.deref(db + i));
                match (self.cells[x as usize], self.cells[y as usize]) {
                    (Cell::Ref(_), Cell::Ref(_)) if self.has_attr(x) != self.has_attr(y) => {
                        return false;
                    }
                    (Cell::Ref(_), Cell::Ref(_)) => {}
                    (Cell::Ref(_), _) | (_, Cell::Ref(_)) => return false,
                    (Cell::Atom(p), Cell::Atom(q)) if p != q => return false,
                    (Cell::Int(p), Cell::Int(q)) if p != q => return false,
                    _ => {}
                }
            }
        }
        let mut m1: Vec<(Addr, Addr)> = Vec::new();
        let mut stack = PairStack::new((a, b));
        while let Some((x, y)) = stack.pop() {
            let x = self.deref(x);
            let y = self.deref(y);
            match (self.cells[x as usize], self.cells[y as usize]) {
                (Cell::Ref(_), Cell::Ref(_)) => {
                    // SWI's =@= compares attributed variables by their attributes: an
                    // attributed variable is no variant of a plain one.
                    match (self.attr(x), self.attr(y)) {
                        (None, None) => {}
                        (Some(p), Some(q)) => {
                            if p.clp.is_some() != q.clp.is_some()
                                || p.excl.len() != q.excl.len()
                                || p.excl
                                    .iter()
                                    .zip(&q.excl)
                                    .any(|(&u, &w)| !self.identical(syms, u, w))
                                || (p.clp.is_some() && !clp_same(x, y))
                            {
                                return false;
                            }
                        }
                        _ => return false,
                    }
                    let l = m1.iter().find(|p| p.0 == x).map(|p| p.1);
                    let r = m1.iter().find(|p| p.1 == y).map(|p| p.0);
                    match (l, r) {
                        (None, None) => m1.push((x, y)),
                        (Some(yy), Some(xx)) if yy == y && xx == x => {}
                        _ => return false,
                    }
                }
                (Cell::Fun(f), Cell::Fun(g)) => {
                    if f != g {
                        return false;
                    }
                    for i in 0..syms.fun_arity(f) {
                        stack.push((x + 1 + i, y + 1 + i));
                    }
                }
                (Cell::Ref(_), _) | (_, Cell::Ref(_)) => return false,
                _ => {
                    if !self.atomic_eq(x, y) {
                        return false;
                    }
                }
            }
        }
        true
    }

    fn type_rank(&self, c: Cell) -> u8 {
        match c {
            Cell::Ref(_) => 0,
            Cell::Int(_) | Cell::Float(_) | Cell::Num(_) => 1,
            Cell::Atom(_) => 3,
            Cell::Str(_) => 4,
            Cell::Fun(_) | Cell::Ptr(_) => 5,
        }
    }

    fn num_owned(&self, c: Cell) -> Number {
        match c {
            Cell::Int(i) => Number::Int(i),
            Cell::Float(f) => Number::Float(f),
            Cell::Num(i) => self.nums[i as usize].clone(),
            _ => Number::Int(0),
        }
    }

    /// Standard order of terms (docs/scasp-engine.md §3.10): Var < Number < Atom < String < Compound; numbers by
    /// value (float first when equal); atoms by code points; compounds by arity, name, then
    /// arguments. Variables by address (creation order).
    pub fn compare(&self, syms: &Interner, a: Addr, b: Addr) -> Ordering {
        self.compare_walk(syms, a, b, false)
    }

    /// [`Heap::compare`]; with `eq_only`, any difference answers `Less` at once (no name
    /// comparison), for [`Heap::identical`]. The work stack lives on the Rust stack for
    /// small terms (no allocation per call: the coinductive checks compare on every goal).
    fn compare_walk(&self, syms: &Interner, a: Addr, b: Addr, eq_only: bool) -> Ordering {
        let mut stack = PairStack::new((a, b));
        while let Some((x, y)) = stack.pop() {
            let x = self.deref(x);
            let y = self.deref(y);
            if x == y {
                continue;
            }
            let (cx, cy) = (self.cells[x as usize], self.cells[y as usize]);
            let (rx, ry) = (self.type_rank(cx), self.type_rank(cy));
            if rx != ry {
                return rx.cmp(&ry);
            }
            let o = match (cx, cy) {
                (Cell::Ref(_), Cell::Ref(_)) => x.cmp(&y),
                (Cell::Int(p), Cell::Int(q)) => p.cmp(&q),
                (Cell::Atom(p), Cell::Atom(q)) => {
                    if p == q {
                        Ordering::Equal
                    } else if eq_only {
                        Ordering::Less
                    } else {
                        cmp_names(syms.name(p), syms.name(q))
                    }
                }
                (Cell::Str(p), Cell::Str(q)) => self.strs[p as usize].cmp(&self.strs[q as usize]),
                (Cell::Fun(f), Cell::Fun(g)) => {
                    if f == g {
                        let n = syms.fun_arity(f);
                        for i in (0..n).rev() {
                            stack.push((x + 1 + i, y + 1 + i));
                        }
                        Ordering::Equal
                    } else if eq_only {
                        Ordering::Less
                    } else {
                        let (ff, gg) = (syms.fun(f), syms.fun(g));
                        ff.arity
                            .cmp(&gg.arity)
                            .then_with(|| cmp_names(syms.name(ff.sym), syms.name(gg.sym)))
                    }
                }
                _ => {
                    let (p, q) = (self.num_owned(cx), self.num_owned(cy));
                    compare_numbers(&p, &q)
                }
            };
            if o != Ordering::Equal {
                return o;
            }
        }
        Ordering::Equal
    }

    /// Copies the term at `a` into fresh cells, fully dereferenced. Unbound variables are
    /// shared (not renamed) unless `rename` maps them.
    pub fn copy_term(
        &mut self,
        syms: &Interner,
        a: Addr,
        rename: &mut Option<FxHashMap<Addr, Addr>>,
    ) -> Addr {
        crate::stack::grow(|| {
            let a = self.deref(a);
            match self.cells[a as usize] {
                Cell::Ref(_) => match rename {
                    Some(m) => {
                        if let Some(&n) = m.get(&a) {
                            n
                        } else {
                            let n = self.new_var();
                            m.insert(a, n);
                            n
                        }
                    }
                    None => a,
                },
                Cell::Fun(f) => {
                    let n = syms.fun_arity(f);
                    let mut args = Vec::with_capacity(n as usize);
                    for i in 0..n {
                        let sub = self.copy_term(syms, a + 1 + i, rename);
                        args.push(self.ref_cell(sub));
                    }
                    self.push_compound(f, &args)
                }
                c => self.push(c),
            }
        })
    }

    /// Converts the term at `a` to an owned [`Term`]; variables are numbered in order of
    /// first occurrence through `vars` (which collects their addresses).
    pub fn to_term<V: VarNames>(&self, syms: &Interner, a: Addr, vars: &mut V) -> Term {
        crate::stack::grow(|| {
            let a = self.deref(a);
            match self.cells[a as usize] {
                Cell::Ref(_) => Term::Var(VarId(vars.var_id(a))),
                Cell::Atom(s) => Term::Atom(syms.name_arc(s).clone()),
                Cell::Int(i) => Term::Num(Number::Int(i)),
                Cell::Float(f) => Term::Num(Number::Float(f)),
                Cell::Num(i) => Term::Num(self.nums[i as usize].clone()),
                Cell::Str(i) => Term::Str(self.strs[i as usize].clone()),
                Cell::Fun(f) => {
                    let fu = syms.fun(f);
                    let args = (0..fu.arity)
                        .map(|i| self.to_term(syms, a + 1 + i, vars))
                        .collect();
                    Term::Compound(syms.name_arc(fu.sym).clone(), args)
                }
                Cell::Ptr(h) => self.to_term(syms, h, vars),
            }
        })
    }

    /// Builds an owned term on the heap. Variables map through `vars` (created on first
    /// use). Functors are looked up in `syms`; unknown functors yield `None`.
    #[allow(
        clippy::wrong_self_convention,
        reason = "builds on this heap: `self` is where the term goes"
    )]
    pub fn from_term(
        &mut self,
        syms: &Interner,
        t: &Term,
        vars: &mut FxHashMap<VarId, Addr>,
    ) -> Option<Addr> {
        crate::stack::grow(|| {
            Some(match t {
                Term::Var(v) => {
                    if let Some(&a) = vars.get(v) {
                        a
                    } else {
                        let a = self.new_var();
                        vars.insert(*v, a);
                        a
                    }
                }
                Term::Atom(s) => {
                    let sym = syms.lookup(s)?;
                    self.push(Cell::Atom(sym))
                }
                Term::Num(n) => self.push_num(n),
                Term::Str(s) => {
                    let c = self.str_cell(s);
                    self.push(c)
                }
                Term::Compound(name, args) => {
                    let sym = syms.lookup(name)?;
                    let f = syms.lookup_functor(sym, args.len() as u32)?;
                    let mut cells = Vec::with_capacity(args.len());
                    for x in args {
                        let a = self.from_term(syms, x, vars)?;
                        cells.push(self.ref_cell(a));
                    }
                    self.push_compound(f, &cells)
                }
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup() -> (Interner, Heap) {
        let mut s = Interner::new();
        s.functor_named("f", 2);
        s.intern("a");
        s.intern("b");
        let h = Heap::new();
        (s, h)
    }

    #[test]
    fn unify_binds_and_undoes() {
        let (s, mut h) = setup();
        let f = s.lookup_functor(s.lookup("f").unwrap(), 2).unwrap();
        let a = s.lookup("a").unwrap();
        let x = h.new_var();
        let t1 = h.push_compound(f, &[Cell::Ref(x), Cell::Atom(a)]);
        let y = h.new_var();
        let t2 = h.push_compound(f, &[Cell::Atom(a), Cell::Ref(y)]);
        let m = h.mark();
        assert!(h.unify(&s, t1, t2));
        assert!(h.is_ground(&s, t1));
        assert!(h.identical(&s, t1, t2));
        h.undo_to(&m);
        assert!(h.is_var(x) && h.is_var(y));
    }

    #[test]
    fn occurs_check_refuses_cyclic_bindings() {
        let (s, mut h) = setup();
        let f = s.lookup_functor(s.lookup("f").unwrap(), 2).unwrap();
        let a = s.lookup("a").unwrap();
        let x = h.new_var();
        let inner = h.push_compound(f, &[Cell::Ref(x), Cell::Atom(a)]);
        let t = h.push_compound(f, &[Cell::Atom(a), Cell::Ptr(inner)]);
        assert!(h.occurs_in(&s, x, t));
        let m = h.mark();
        // X = f(a, f(X, a)) fails, both ways round, and leaves X unbound.
        assert!(!h.unify(&s, x, t));
        h.undo_to(&m);
        assert!(!h.unify(&s, t, x));
        h.undo_to(&m);
        assert!(h.is_var(x));
        assert!(h.mgu(&s, x, t).is_none());
        // f(X, a) = f(f(X, a), a) fails at the inner binding.
        let t2 = h.push_compound(f, &[Cell::Ptr(inner), Cell::Atom(a)]);
        assert!(!h.unify(&s, inner, t2));
        h.undo_to(&m);
        // A variable not in the term still binds.
        let y = h.new_var();
        assert!(!h.occurs_in(&s, y, t));
        assert!(h.unify(&s, y, t));
        assert!(h.identical(&s, y, t));
    }

    #[test]
    fn exclusion_set_blocks_binding() {
        let (s, mut h) = setup();
        let a = h.push(Cell::Atom(s.lookup("a").unwrap()));
        let b = h.push(Cell::Atom(s.lookup("b").unwrap()));
        let x = h.new_var();
        assert!(h.disunify_first(&s, x, a));
        assert_eq!(h.excl(x).len(), 1);
        let m = h.mark();
        assert!(!h.unify(&s, x, a));
        h.undo_to(&m);
        assert!(h.unify(&s, x, b));
    }

    #[test]
    fn mgu_lists_bindings_left_to_right() {
        let (s, mut h) = setup();
        let f = s.lookup_functor(s.lookup("f").unwrap(), 2).unwrap();
        let x = h.new_var();
        let y = h.new_var();
        let t1 = h.push_compound(f, &[Cell::Ref(x), Cell::Ref(y)]);
        let t2 = h.push_compound(f, &[Cell::Int(1), Cell::Int(2)]);
        let m = h.mgu(&s, t1, t2).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].0, x);
        assert_eq!(m[1].0, y);
        assert!(h.is_var(x));
    }

    #[test]
    fn standard_order() {
        let (s, mut h) = setup();
        let v = h.new_var();
        let one = h.push(Cell::Int(1));
        let onef = h.push(Cell::Float(1.0));
        let a = h.push(Cell::Atom(s.lookup("a").unwrap()));
        assert_eq!(h.compare(&s, v, one), Ordering::Less);
        assert_eq!(h.compare(&s, onef, one), Ordering::Less);
        assert_eq!(h.compare(&s, one, a), Ordering::Less);
    }
}
