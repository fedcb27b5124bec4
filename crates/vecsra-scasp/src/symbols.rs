//! Symbol interning: atom and functor names ↔ dense ids (scasp-engine.md §6.1, §6.2).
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

/// Interns atom names and functors. Ids are dense and assigned in first-seen order, so the
/// same program always gets the same ids (determinism).
#[derive(Clone, Debug)]
pub struct Interner {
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

    /// The id of `name`, interning it if new.
    pub fn intern(&mut self, name: &str) -> Sym {
        if let Some(&s) = self.by_name.get(name) {
            return s;
        }
        let s = Sym(self.names.len() as u32);
        let a: Arc<str> = Arc::from(name);
        self.names.push(a.clone());
        self.by_name.insert(a, s);
        s
    }

    /// The id of `name` if it is interned.
    pub fn lookup(&self, name: &str) -> Option<Sym> {
        self.by_name.get(name).copied()
    }

    /// The name of `s`. Panics only if `s` came from another interner.
    pub fn name(&self, s: Sym) -> &str {
        &self.names[s.0 as usize]
    }

    /// The name of `s` as a shared string (cheap to clone into owned terms).
    pub fn name_arc(&self, s: Sym) -> &Arc<str> {
        &self.names[s.0 as usize]
    }

    /// The functor id of `sym/arity`, interning it if new.
    pub fn functor(&mut self, sym: Sym, arity: u32) -> FunId {
        let f = Functor { sym, arity };
        if let Some(&id) = self.by_functor.get(&f) {
            return id;
        }
        let id = FunId(self.functors.len() as u32);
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
        self.by_functor.get(&Functor { sym, arity }).copied()
    }

    /// The functor behind `f`.
    pub fn fun(&self, f: FunId) -> Functor {
        self.functors[f.0 as usize]
    }

    /// The name of functor `f`.
    pub fn fun_name(&self, f: FunId) -> &str {
        self.name(self.fun(f).sym)
    }

    /// The arity of functor `f`.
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
        self.names.len()
    }

    /// Never true: the fixed symbols are always present.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// Number of interned functors.
    pub fn functor_count(&self) -> usize {
        self.functors.len()
    }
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
}
