//! Owned terms: what the reader produces and what the writer prints (docs/scasp-engine.md §1.1, §5.2).
//!
//! [`Term`] is the one owned term type of the crate: reader output, compiler input, and the
//! type that runtime heap terms are converted to for printing (`output::write`). Atom and
//! functor names are shared strings, so a `Term` needs no interner and outlives any program.
//! Variables are numbered ([`VarId`]); their source names live beside the term (a
//! [`ReadClause`]'s `var_names`) or are chosen at print time (docs/scasp-engine.md §5.4).

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};
use std::fmt;
use std::sync::Arc;

/// The internal name of the quoted atom `'[]'`, which SWI-Prolog 7+ keeps distinct from the
/// empty list `[]`. The name includes the quotes; no other atom can have it, because the
/// loader strips quotes that start and end an atom's text (terms README).
pub const QUOTED_NIL: &str = "'[]'";

/// A variable of an owned term, numbered within its clause (reader) or answer (output).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarId(pub u32);

/// A number literal of the number tower: small integer, big integer, rational or float.
///
/// Values are kept canonical by the constructors [`Number::int`], [`Number::big`] and
/// [`Number::rational`]: `Big` only outside the `i64` range, `Rat` only with a denominator
/// other than 1 (and positive).
#[derive(Clone, Debug)]
pub enum Number {
    /// An integer that fits in `i64`.
    Int(i64),
    /// An integer outside the `i64` range.
    Big(Arc<BigInt>),
    /// A rational with a denominator > 1 (SWI `1r3`, printed `1/3`).
    Rat(Arc<BigRational>),
    /// A double.
    Float(f64),
}

impl Number {
    /// The integer `i`.
    pub fn int(i: i64) -> Number {
        Number::Int(i)
    }
    /// A big integer, demoted to `Int` when it fits.
    pub fn big(b: BigInt) -> Number {
        match b.to_i64() {
            Some(i) => Number::Int(i),
            None => Number::Big(Arc::new(b)),
        }
    }
    /// A rational, demoted to an integer when the denominator is 1.
    pub fn rational(r: BigRational) -> Number {
        if r.denom().is_one() {
            Number::big(r.numer().clone())
        } else {
            Number::Rat(Arc::new(r))
        }
    }
    /// `n/d` as a canonical rational; `None` when `d` is zero.
    pub fn ratio(n: BigInt, d: BigInt) -> Option<Number> {
        if d.is_zero() {
            None
        } else {
            Some(Number::rational(BigRational::new(n, d)))
        }
    }
    /// True for `Int` and `Big`.
    pub fn is_integer(&self) -> bool {
        matches!(self, Number::Int(_) | Number::Big(_))
    }
    /// The value as a big integer when it is an integer.
    pub fn to_bigint(&self) -> Option<BigInt> {
        match self {
            Number::Int(i) => Some(BigInt::from(*i)),
            Number::Big(b) => Some((**b).clone()),
            _ => None,
        }
    }
    /// The value as an exact rational (integers too); `None` for floats.
    pub fn to_rational(&self) -> Option<BigRational> {
        match self {
            Number::Int(i) => Some(BigRational::from_integer(BigInt::from(*i))),
            Number::Big(b) => Some(BigRational::from_integer((**b).clone())),
            Number::Rat(r) => Some((**r).clone()),
            Number::Float(_) => None,
        }
    }
    /// The value as a float (approximate for big numbers).
    pub fn to_f64(&self) -> f64 {
        match self {
            Number::Int(i) => *i as f64,
            Number::Big(b) => b.to_f64().unwrap_or(f64::NAN),
            Number::Rat(r) => r.to_f64().unwrap_or(f64::NAN),
            Number::Float(f) => *f,
        }
    }
    /// The negated value (used by the reader for `-` before a literal).
    pub fn neg(&self) -> Number {
        match self {
            Number::Int(i) => match i.checked_neg() {
                Some(n) => Number::Int(n),
                None => Number::big(-BigInt::from(*i)),
            },
            Number::Big(b) => Number::big(-(**b).clone()),
            Number::Rat(r) => Number::rational(-(**r).clone()),
            Number::Float(f) => Number::Float(-f),
        }
    }
    /// True when the value is negative (a float `-0.0` counts as negative, as SWI prints it
    /// with a sign).
    pub fn is_negative(&self) -> bool {
        match self {
            Number::Int(i) => *i < 0,
            Number::Big(b) => b.sign() == num_bigint::Sign::Minus,
            Number::Rat(r) => r.numer().sign() == num_bigint::Sign::Minus,
            Number::Float(f) => f.is_sign_negative() && !f.is_nan(),
        }
    }
}

/// Structural identity (`==`): same type and value; floats compare by bits so that `-0.0`
/// and `0.0` differ and `NaN == NaN`, as Prolog's `==` does.
impl PartialEq for Number {
    fn eq(&self, other: &Number) -> bool {
        match (self, other) {
            (Number::Int(a), Number::Int(b)) => a == b,
            (Number::Big(a), Number::Big(b)) => a == b,
            (Number::Rat(a), Number::Rat(b)) => a == b,
            (Number::Float(a), Number::Float(b)) => a.to_bits() == b.to_bits(),
            _ => false,
        }
    }
}
impl Eq for Number {}

impl std::hash::Hash for Number {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        crate::stack::grow(|| match self {
            Number::Int(i) => (0u8, i).hash(h),
            Number::Big(b) => (1u8, &**b).hash(h),
            Number::Rat(r) => (2u8, r.numer(), r.denom()).hash(h),
            Number::Float(f) => (3u8, f.to_bits()).hash(h),
        })
    }
}

/// An owned Prolog term. Cloning, comparing, hashing and dropping go one level deeper per
/// argument on a heap-grown stack when the thread's runs low ([`crate::stack`]), so a term
/// as deep as its input costs no thread stack (the server's connection threads are small).
#[derive(Debug)]
pub enum Term {
    /// A variable.
    Var(VarId),
    /// An atom, e.g. `hello`, `[]`, `'-fly'`.
    Atom(Arc<str>),
    /// A number.
    Num(Number),
    /// A string constant `"..."`.
    Str(Arc<str>),
    /// A compound `name(args..)` with at least one argument. Lists use the functor
    /// `'[|]'/2` and the atom `[]`.
    Compound(Arc<str>, Vec<Term>),
}

impl Term {
    /// An atom term.
    pub fn atom(name: &str) -> Term {
        Term::Atom(Arc::from(name))
    }
    /// A compound term (an atom when `args` is empty).
    pub fn compound(name: &str, args: Vec<Term>) -> Term {
        if args.is_empty() {
            Term::Atom(Arc::from(name))
        } else {
            Term::Compound(Arc::from(name), args)
        }
    }
    /// An integer term.
    pub fn int(i: i64) -> Term {
        Term::Num(Number::Int(i))
    }
    /// A proper list of `items` ending in `tail` (`[]` for a proper list).
    pub fn list(items: Vec<Term>, tail: Term) -> Term {
        let mut t = tail;
        for it in items.into_iter().rev() {
            t = Term::Compound(Arc::from("[|]"), vec![it, t]);
        }
        t
    }
    /// The name of an atom or compound.
    pub fn name(&self) -> Option<&str> {
        match self {
            Term::Atom(a) | Term::Compound(a, _) => Some(a),
            _ => None,
        }
    }
    /// The arguments of a compound (empty for other terms).
    pub fn args(&self) -> &[Term] {
        match self {
            Term::Compound(_, a) => a,
            _ => &[],
        }
    }
    /// The arity: number of arguments of a compound, 0 otherwise.
    pub fn arity(&self) -> usize {
        self.args().len()
    }
    /// True for atoms and compounds (terms that can be goals or predicates).
    pub fn is_callable(&self) -> bool {
        matches!(self, Term::Atom(_) | Term::Compound(..))
    }
    /// True when `self` is the compound `name/arity` (or the atom `name` when `arity` is 0).
    pub fn is_functor(&self, name: &str, arity: usize) -> bool {
        match self {
            Term::Atom(a) => arity == 0 && &**a == name,
            Term::Compound(a, args) => args.len() == arity && &**a == name,
            _ => false,
        }
    }
    /// True when the term contains no variable.
    pub fn is_ground(&self) -> bool {
        crate::stack::grow(|| match self {
            Term::Var(_) => false,
            Term::Compound(_, a) => a.iter().all(Term::is_ground),
            _ => true,
        })
    }
    /// Calls `f` on every variable occurrence, left to right, depth first.
    pub fn for_each_var(&self, f: &mut impl FnMut(VarId)) {
        crate::stack::grow(|| match self {
            Term::Var(v) => f(*v),
            Term::Compound(_, a) => a.iter().for_each(|t| t.for_each_var(f)),
            _ => {}
        })
    }
    /// The distinct variables in order of first occurrence.
    pub fn vars(&self) -> Vec<VarId> {
        let mut out = Vec::new();
        self.for_each_var(&mut |v| {
            if !out.contains(&v) {
                out.push(v)
            }
        });
        out
    }
    /// Replaces variables by `f(v)` (a substitution over owned terms).
    pub fn map_vars(&self, f: &mut impl FnMut(VarId) -> Term) -> Term {
        crate::stack::grow(|| match self {
            Term::Var(v) => f(*v),
            Term::Compound(n, a) => {
                Term::Compound(n.clone(), a.iter().map(|t| t.map_vars(f)).collect())
            }
            t => t.clone(),
        })
    }
}

/// A position in a source text: file, line and column (both from 1; columns count
/// characters) plus the byte offset.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct SrcPos {
    /// The file name as given by the user (or a program name such as `kb`).
    pub file: Arc<str>,
    /// Line, from 1.
    pub line: u32,
    /// Column, from 1, counting characters.
    pub col: u32,
    /// Byte offset in the text.
    pub offset: u32,
}

impl fmt::Display for SrcPos {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.col)
    }
}

/// One term read from a source text, with the names of its variables.
#[derive(Clone, Debug)]
pub struct ReadClause {
    /// The term (a clause, directive or query).
    pub term: Term,
    /// Where the term starts.
    pub pos: SrcPos,
    /// Source names of the variables, indexed by [`VarId`]. Anonymous `_` variables have
    /// the name `_` (each `_` is a distinct variable).
    pub var_names: Vec<Arc<str>>,
}

impl ReadClause {
    /// The source name of variable `v` (`_` when unknown).
    pub fn var_name(&self, v: VarId) -> &str {
        self.var_names
            .get(v.0 as usize)
            .map(|s| &**s)
            .unwrap_or("_")
    }
}

/// Drops deep terms without recursion: the arguments of a compound are moved onto a
/// work list before the compound itself goes, so a term nested a million deep (a long
/// list) is freed in a loop on any thread's stack.
impl Clone for Term {
    fn clone(&self) -> Term {
        match self {
            Term::Var(v) => Term::Var(*v),
            Term::Atom(a) => Term::Atom(a.clone()),
            Term::Num(n) => Term::Num(n.clone()),
            Term::Str(s) => Term::Str(s.clone()),
            Term::Compound(f, a) => crate::stack::grow(|| Term::Compound(f.clone(), a.clone())),
        }
    }
}

impl PartialEq for Term {
    fn eq(&self, other: &Term) -> bool {
        match (self, other) {
            (Term::Var(a), Term::Var(b)) => a == b,
            (Term::Atom(a), Term::Atom(b)) => a == b,
            (Term::Num(a), Term::Num(b)) => a == b,
            (Term::Str(a), Term::Str(b)) => a == b,
            (Term::Compound(f, a), Term::Compound(g, b)) => f == g && crate::stack::grow(|| a == b),
            _ => false,
        }
    }
}

impl Eq for Term {}

impl std::hash::Hash for Term {
    /// As `#[derive(Hash)]` hashes (the variant's index as an `isize`, then the fields), so
    /// that hash-ordered tables keep their order.
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        match self {
            Term::Var(v) => {
                h.write_isize(0);
                v.hash(h);
            }
            Term::Atom(a) => {
                h.write_isize(1);
                a.hash(h);
            }
            Term::Num(n) => {
                h.write_isize(2);
                n.hash(h);
            }
            Term::Str(s) => {
                h.write_isize(3);
                s.hash(h);
            }
            Term::Compound(f, a) => {
                h.write_isize(4);
                f.hash(h);
                crate::stack::grow(|| a.hash(h));
            }
        }
    }
}

impl Drop for Term {
    fn drop(&mut self) {
        let Term::Compound(_, args) = self else {
            return;
        };
        if args.iter().all(|a| !matches!(a, Term::Compound(..))) {
            return;
        }
        let mut work: Vec<Term> = std::mem::take(args);
        while let Some(mut t) = work.pop() {
            if let Term::Compound(_, a) = &mut t {
                work.append(a);
            }
            // `t` now has no arguments: dropping it recurses no further
        }
    }
}
