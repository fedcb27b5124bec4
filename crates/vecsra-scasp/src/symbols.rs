//! Symbol interning: atom and functor names ↔ dense ids (docs/scasp-engine.md §6.1, §6.2).
//!
//! Every atom name is interned once as a [`Sym`]; every `name/arity` pair as a [`FunId`].
//! Comparing atoms or functors is then a `u32` compare, and names are looked up only when
//! printing. The [`Interner`] is built by the compiler and owned (immutably) by the
//! [`CompiledProgram`](crate::compile::code::CompiledProgram); a query compiled later may
//! extend a clone of it (see [`Interner::len`] for the split point).

use rustc_hash::FxHashMap;
use std::sync::Arc;

/// An interned atom name (an index into [`Interner`]'s name table).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sym(pub u32);

/// An interned functor `name/arity` (an index into [`Interner`]'s functor table).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FunId(pub u32);

/// A functor: a name and an arity. Atoms are functors of arity 0 when they are predicates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Functor {
    /// The name.
    pub sym: Sym,
    /// The number of arguments.
    pub arity: u32,
}

impl Sym {
    /// `[]`, the empty list (interned first by [`Interner::new`]).
    pub const NIL: Sym = Sym(0);
    /// `'[|]'`, the list constructor name (SWI-Prolog 7 style).
    pub const DOT: Sym = Sym(1);
    /// `{}`, the curly-term name.
    pub const CURLY: Sym = Sym(2);
    /// `-`, used for classical negation and arithmetic.
    pub const MINUS: Sym = Sym(3);
    /// `not`, default negation.
    pub const NOT: Sym = Sym(4);
    /// `true`.
    pub const TRUE: Sym = Sym(5);
    /// `','`, conjunction.
    pub const COMMA: Sym = Sym(6);
    /// `o_nmr_check`, the NMR check predicate.
    pub const NMR_CHECK: Sym = Sym(7);
    /// `forall`.
    pub const FORALL: Sym = Sym(8);
    /// `findall`.
    pub const FINDALL: Sym = Sym(9);
}

impl FunId {
    /// `'[|]'/2`, the list cell (interned first by [`Interner::new`]).
    pub const CONS: FunId = FunId(0);
    /// `{}/1`, a curly term `{X}`.
    pub const CURLY1: FunId = FunId(1);
    /// `-/1`.
    pub const MINUS1: FunId = FunId(2);
    /// `not/1`.
    pub const NOT1: FunId = FunId(3);
    /// `','/2`.
    pub const COMMA2: FunId = FunId(4);
}

/// The pre-interned names, in the order of the [`Sym`] constants.
const FIXED_SYMS: [&str; 10] = [
    "[]",
    "[|]",
    "{}",
    "-",
    "not",
    "true",
    ",",
    "o_nmr_check",
    "forall",
    "findall",
];

/// The frozen part of an [`Interner`], shared by `Arc` between its clones.
#[derive(Debug, Default)]
struct Frozen {
    names: Vec<Arc<str>>,
    by_name: FxHashMap<Arc<str>, Sym>,
    functors: Vec<Functor>,
    by_functor: FxHashMap<Functor, FunId>,
}

/// Interns atom names and functors. Ids are dense and assigned in first-seen order, so the
/// same program always gets the same ids (determinism).
///
/// Two levels: a frozen part shared by `Arc` ([`Interner::freeze`]) and a local extension.
/// Cloning costs only the extension, so a query or a fact version that adds a few names
/// to a compiled program's interner does not copy the whole table (docs/scasp-engine.md §6.6).
#[derive(Clone, Debug)]
pub struct Interner {
    frozen: Arc<Frozen>,
    names: Vec<Arc<str>>,
    by_name: FxHashMap<Arc<str>, Sym>,
    functors: Vec<Functor>,
    by_functor: FxHashMap<Functor, FunId>,
}

impl Default for Interner {
    fn default() -> Self {
        Self::new()
    }
}

impl Interner {
    /// A new interner holding the fixed symbols ([`Sym::NIL`] …) and functors ([`FunId::CONS`] …).
    pub fn new() -> Self {
        let mut i = Interner {
            frozen: Arc::new(Frozen::default()),
            names: Vec::new(),
            by_name: FxHashMap::default(),
            functors: Vec::new(),
            by_functor: FxHashMap::default(),
        };
        for n in FIXED_SYMS {
            i.intern(n);
        }
        i.functor(Sym::DOT, 2);
        i.functor(Sym::CURLY, 1);
        i.functor(Sym::MINUS, 1);
        i.functor(Sym::NOT, 1);
        i.functor(Sym::COMMA, 2);
        i
    }

    /// Moves the local extension into the shared frozen part (ids do not change), so that
    /// later clones are cheap. Copies the frozen part once when another clone shares it.
    pub fn freeze(&mut self) {
        if self.names.is_empty() && self.functors.is_empty() {
            return;
        }
        let f = frozen_mut(&mut self.frozen);
        f.names.append(&mut self.names);
        f.functors.append(&mut self.functors);
        f.by_name.extend(self.by_name.drain());
        f.by_functor.extend(self.by_functor.drain());
    }

    /// The id of `name`, interning it if new.
    pub fn intern(&mut self, name: &str) -> Sym {
        if let Some(s) = self.lookup(name) {
            return s;
        }
        let s = Sym(self.len() as u32);
        let a: Arc<str> = Arc::from(name);
        self.names.push(a.clone());
        self.by_name.insert(a, s);
        s
    }

    /// The id of `name` if it is interned.
    pub fn lookup(&self, name: &str) -> Option<Sym> {
        if let Some(&s) = self.frozen.by_name.get(name) {
            return Some(s);
        }
        if self.by_name.is_empty() {
            return None;
        }
        self.by_name.get(name).copied()
    }

    /// The name of `s`. Panics only if `s` came from another interner.
    pub fn name(&self, s: Sym) -> &str {
        self.name_arc(s)
    }

    /// The name of `s` as a shared string (cheap to clone into owned terms).
    #[inline]
    pub fn name_arc(&self, s: Sym) -> &Arc<str> {
        let i = s.0 as usize;
        let n = self.frozen.names.len();
        if i < n {
            &self.frozen.names[i]
        } else {
            &self.names[i - n]
        }
    }

    /// The functor id of `sym/arity`, interning it if new.
    pub fn functor(&mut self, sym: Sym, arity: u32) -> FunId {
        if let Some(id) = self.lookup_functor(sym, arity) {
            return id;
        }
        let f = Functor { sym, arity };
        let id = FunId(self.functor_count() as u32);
        self.functors.push(f);
        self.by_functor.insert(f, id);
        id
    }

    /// The functor id of `name/arity`, interning both if new.
    pub fn functor_named(&mut self, name: &str, arity: u32) -> FunId {
        let s = self.intern(name);
        self.functor(s, arity)
    }

    /// The functor id of `sym/arity` if it is interned.
    pub fn lookup_functor(&self, sym: Sym, arity: u32) -> Option<FunId> {
        let f = Functor { sym, arity };
        if let Some(&id) = self.frozen.by_functor.get(&f) {
            return Some(id);
        }
        if self.by_functor.is_empty() {
            return None;
        }
        self.by_functor.get(&f).copied()
    }

    /// The functor behind `f`.
    #[inline]
    pub fn fun(&self, f: FunId) -> Functor {
        let i = f.0 as usize;
        let n = self.frozen.functors.len();
        if i < n {
            self.frozen.functors[i]
        } else {
            self.functors[i - n]
        }
    }

    /// The name of functor `f`.
    pub fn fun_name(&self, f: FunId) -> &str {
        self.name(self.fun(f).sym)
    }

    /// The arity of functor `f`.
    #[inline]
    pub fn fun_arity(&self, f: FunId) -> u32 {
        self.fun(f).arity
    }

    /// `name/arity` of functor `f` as SWI prints predicate indicators in warnings
    /// (plain, without quoting; see `output::write` for the quoted form).
    pub fn fun_display(&self, f: FunId) -> String {
        let fu = self.fun(f);
        format!("{}/{}", self.name(fu.sym), fu.arity)
    }

    /// Number of interned names (symbols below this value belong to this interner).
    pub fn len(&self) -> usize {
        self.frozen.names.len() + self.names.len()
    }

    /// Never true: the fixed symbols are always present.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of interned functors.
    pub fn functor_count(&self) -> usize {
        self.frozen.functors.len() + self.functors.len()
    }

    /// Number of names and functors in the local (unfrozen) extension.
    pub fn extension_len(&self) -> usize {
        self.names.len() + self.functors.len()
    }
}

/// `Arc::make_mut` for [`Frozen`] (which is not `Clone` on purpose: copying it is the cost
/// freezing avoids, so it is spelled out here, the only place it happens).
fn frozen_mut(this: &mut Arc<Frozen>) -> &mut Frozen {
    if Arc::get_mut(this).is_none() {
        let f = Frozen {
            names: this.names.clone(),
            by_name: this.by_name.clone(),
            functors: this.functors.clone(),
            by_functor: this.by_functor.clone(),
        };
        *this = Arc::new(f);
    }
    Arc::get_mut(this).expect("unique after copy")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_symbols_have_their_ids() {
        let i = Interner::new();
        assert_eq!(i.name(Sym::NIL), "[]");
        assert_eq!(i.name(Sym::DOT), "[|]");
        assert_eq!(i.name(Sym::NMR_CHECK), "o_nmr_check");
        assert_eq!(
            i.fun(FunId::CONS),
            Functor {
                sym: Sym::DOT,
                arity: 2
            }
        );
        assert_eq!(
            i.fun(FunId::NOT1),
            Functor {
                sym: Sym::NOT,
                arity: 1
            }
        );
        assert_eq!(
            i.fun(FunId::COMMA2),
            Functor {
                sym: Sym::COMMA,
                arity: 2
            }
        );
    }

    #[test]
    fn interning_is_idempotent_and_dense() {
        let mut i = Interner::new();
        let n = i.len();
        let a = i.intern("p");
        assert_eq!(a.0 as usize, n);
        assert_eq!(i.intern("p"), a);
        let f = i.functor(a, 2);
        assert_eq!(i.functor_named("p", 2), f);
        assert_ne!(i.functor(a, 1), f);
        assert_eq!(i.fun_display(f), "p/2");
        assert_eq!(i.lookup("q"), None);
    }

    #[test]
    fn frozen_interners_clone_cheaply_and_keep_ids() {
        let mut i = Interner::new();
        let p = i.intern("p");
        let f = i.functor(p, 2);
        i.freeze();
        assert_eq!(i.extension_len(), 0);
        let mut j = i.clone();
        let q = j.intern("q");
        assert_eq!(q.0 as usize, i.len());
        assert_eq!(j.intern("p"), p);
        assert_eq!(j.functor_named("p", 2), f);
        let g = j.functor(q, 1);
        assert_eq!(j.fun_display(g), "q/1");
        assert_eq!(j.extension_len(), 2);
        assert_eq!(i.lookup("q"), None);
        // freezing a shared clone copies the frozen part once; the original is untouched
        j.freeze();
        assert_eq!(j.lookup("q"), Some(q));
        assert_eq!(j.name(p), "p");
        assert_eq!(i.lookup("q"), None);
        assert_eq!(i.len() + 1, j.len());
    }
}
