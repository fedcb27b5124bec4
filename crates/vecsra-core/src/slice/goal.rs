//! Goal-directed rule slicing: the clauses a query for one goal can use.
//!
//! The predicate-level slice keeps every clause of every predicate reachable from
//! `choose_action/3`, and `choose_action` reaches every task. This analysis follows *calls*
//! instead of predicates: a call is a predicate with abstract arguments (terms cut at depth
//! [`DEPTH`], deeper parts and unknown values replaced by variables), starting from the
//! instantiated query (`choose_action(A, drone, deliver(package1, truck1))`). For each call,
//! every clause whose head unifies with it is kept, the unifier is applied to its body (with
//! the bindings of `=/2` at the body's top level), and each body literal becomes a call in
//! turn: under `not`, inside `findall/3` and `forall/2` too, since a negation's dual reads the
//! same clauses. The NMR check's own calls are roots as well: the bodies of the global
//! constraints and the heads of the possible odd-loop rules, with general patterns, and each
//! call of `p` also calls `-p` (the engine's `:- p, -p` denial).
//!
//! Why it is sound: abstract calls over-approximate every call the engine can make (cutting
//! a term only makes it more general), so a clause whose head unifies with none of them is
//! never resolved against, and its part of a dual (`not p(..)` for a call its head does not
//! match) holds trivially: dropping it changes no answer, no negation and no constraint. A
//! body that calls a variable goal or `call/N` cannot be read, and then the analysis gives
//! up ([`goal_clauses`] returns `None`: the predicate-level slice is used).

use std::sync::Arc;

use rustc_hash::{FxHashMap, FxHashSet};
use vecsra_scasp::syntax::Term;

use super::{PredKey, clause_head, literal_key};
use crate::kb::KnowledgeBase;

/// Depth at which call arguments are cut.
pub const DEPTH: usize = 4;

/// An abstract term.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum P {
    V(u32),
    A(Arc<str>),
    N(String),
    F(Arc<str>, Vec<P>),
}

/// Substitution over abstract variables.
#[derive(Default)]
struct Subst {
    map: FxHashMap<u32, P>,
}

impl Subst {
    fn walk<'a>(&'a self, mut p: &'a P) -> &'a P {
        while let P::V(v) = p {
            match self.map.get(v) {
                Some(q) => p = q,
                None => break,
            }
        }
        p
    }

    fn occurs(&self, v: u32, p: &P) -> bool {
        match self.walk(p) {
            P::V(w) => *w == v,
            P::F(_, a) => a.iter().any(|x| self.occurs(v, x)),
            _ => false,
        }
    }

    fn unify(&mut self, a: &P, b: &P) -> bool {
        let (a, b) = (self.walk(a).clone(), self.walk(b).clone());
        match (&a, &b) {
            (P::V(x), P::V(y)) if x == y => true,
            (P::V(x), t) | (t, P::V(x)) => {
                if self.occurs(*x, t) {
                    return false;
                }
                self.map.insert(*x, t.clone());
                true
            }
            (P::A(x), P::A(y)) => x == y,
            (P::N(x), P::N(y)) => x == y,
            (P::F(f, xs), P::F(g, ys)) => {
                f == g && xs.len() == ys.len() && xs.iter().zip(ys).all(|(x, y)| self.unify(x, y))
            }
            _ => false,
        }
    }

    /// `p` with the substitution applied, cut at `depth` (deeper parts become fresh
    /// variables from `fresh`).
    fn resolve(&self, p: &P, depth: usize, fresh: &mut u32) -> P {
        match self.walk(p) {
            _ if depth == 0 => {
                *fresh += 1;
                P::V(*fresh)
            }
            P::F(f, a) => P::F(
                f.clone(),
                a.iter()
                    .map(|x| self.resolve(x, depth - 1, fresh))
                    .collect(),
            ),
            q => q.clone(),
        }
    }
}

/// A clause term as an abstract term, its variables numbered from `base`.
fn lift(t: &Term, base: u32, fresh: &mut u32) -> P {
    match t {
        Term::Var(v) => P::V(base + v.0),
        Term::Atom(a) => P::A(a.clone()),
        Term::Num(n) if n.is_integer() => P::N(format!("{n:?}")),
        Term::Num(_) | Term::Str(_) => {
            // Not compared: any value.
            *fresh += 1;
            P::V(*fresh)
        }
        Term::Compound(f, a) => P::F(f.clone(), a.iter().map(|x| lift(x, base, fresh)).collect()),
    }
}

/// Renames the variables of a call's arguments in order of appearance, so equal calls are
/// equal keys.
fn canonical(args: &[P]) -> Vec<P> {
    fn go(p: &P, names: &mut FxHashMap<u32, u32>) -> P {
        match p {
            P::V(v) => {
                let n = names.len() as u32;
                P::V(*names.entry(*v).or_insert(n))
            }
            P::F(f, a) => P::F(f.clone(), a.iter().map(|x| go(x, names)).collect()),
            q => q.clone(),
        }
    }
    let mut names = FxHashMap::default();
    args.iter().map(|a| go(a, &mut names)).collect()
}

/// A call: a predicate and its abstract arguments.
type Call = (PredKey, Vec<P>);

/// Variables of canonical calls are below this; a clause's are renamed above it.
const CLAUSE_BASE: u32 = 1 << 20;
/// Fresh variables (from cutting and unknown values) start here, above any clause's.
const FRESH_BASE: u32 = 1 << 28;

struct Walk<'k> {
    kb: &'k KnowledgeBase,
    clauses_of: &'k FxHashMap<PredKey, Vec<usize>>,
    kept: FxHashSet<usize>,
    seen: FxHashSet<Call>,
    work: Vec<Call>,
    readable: bool,
}

impl Walk<'_> {
    fn push(&mut self, key: PredKey, args: Vec<P>) {
        let args = canonical(&args);
        let comp = key.complement();
        if self.clauses_of.contains_key(&comp) {
            let c = (comp, args.clone());
            if !self.seen.contains(&c) {
                self.seen.insert(c.clone());
                self.work.push(c);
            }
        }
        let c = (key, args);
        if !self.seen.contains(&c) {
            self.seen.insert(c.clone());
            self.work.push(c);
        }
    }

    /// The calls of a body under substitution `s`; `top` while still in the body's top-level
    /// conjunction (where `=/2` binds).
    fn body(&mut self, t: &Term, s: &mut Subst, top: bool, fresh: &mut u32) -> bool {
        match t {
            Term::Compound(n, a) if a.len() == 2 && &**n == "," => {
                self.body(&a[0], s, top, fresh) && self.body(&a[1], s, top, fresh)
            }
            Term::Compound(n, a) if a.len() == 2 && matches!(&**n, ";" | "->" | "*->") => {
                self.body(&a[0], s, false, fresh);
                self.body(&a[1], s, false, fresh);
                true
            }
            Term::Compound(n, a) if a.len() == 1 && matches!(&**n, "not" | "\\+") => {
                self.body(&a[0], s, false, fresh);
                true
            }
            Term::Compound(n, a) if a.len() == 3 && &**n == "findall" => {
                self.body(&a[1], s, false, fresh);
                true
            }
            Term::Compound(n, a) if a.len() == 2 && &**n == "forall" => {
                self.body(&a[0], s, false, fresh);
                self.body(&a[1], s, false, fresh);
                true
            }
            Term::Compound(n, a) if a.len() == 2 && &**n == "=" => {
                if top {
                    let x = lift(&a[0], CLAUSE_BASE, fresh);
                    let y = lift(&a[1], CLAUSE_BASE, fresh);
                    // A failing top-level unification: nothing after it runs.
                    return s.unify(&x, &y);
                }
                true
            }
            Term::Compound(n, _)
                if matches!(
                    &**n,
                    "call"
                        | "once"
                        | "ignore"
                        | "bagof"
                        | "setof"
                        | "aggregate_all"
                        | "catch"
                        | "apply"
                        | "tnot"
                ) =>
            {
                self.readable = false;
                true
            }
            Term::Var(_) => {
                self.readable = false;
                true
            }
            Term::Num(_) | Term::Str(_) => true,
            t => {
                let (lit, key) = match t {
                    Term::Compound(n, a) if a.len() == 1 && &**n == "-" => (&a[0], literal_key(t)),
                    t => (t, literal_key(t)),
                };
                if let Some(key) = key
                    && self.clauses_of.contains_key(&key)
                {
                    let args = lit
                        .args()
                        .iter()
                        .map(|x| s.resolve(&lift(x, CLAUSE_BASE, fresh), DEPTH, fresh))
                        .collect();
                    self.push(key, args);
                }
                true
            }
        }
    }

    fn run(&mut self) {
        let mut fresh = FRESH_BASE;
        while let Some((key, args)) = self.work.pop() {
            let Some(cs) = self.clauses_of.get(&key) else {
                continue;
            };
            for &i in cs {
                let t = &self.kb.clauses[i].read.term;
                let Some(head) = clause_head(t) else {
                    continue;
                };
                let head = match head {
                    Term::Compound(n, a) if a.len() == 1 && &**n == "-" => &a[0],
                    h => h,
                };
                let mut s = Subst::default();
                let ok = head.args().len() == args.len()
                    && head
                        .args()
                        .iter()
                        .zip(&args)
                        .all(|(h, c)| s.unify(&lift(h, CLAUSE_BASE, &mut fresh), c));
                if !ok {
                    continue;
                }
                self.kept.insert(i);
                if t.is_functor(":-", 2) {
                    self.body(&t.args()[1], &mut s, true, &mut fresh);
                }
            }
        }
    }
}

/// The indices of the clauses (of predicates with rules) that the query `query` (a term,
/// e.g. `choose_action(A, drone, deliver(package1, truck1))`) and the NMR check can use, or
/// `None` when some body cannot be read (a variable goal, `call/N`). `olon_heads` are the
/// possible odd-loop rule heads (called with general patterns).
pub fn goal_clauses(
    kb: &KnowledgeBase,
    clauses_of: &FxHashMap<PredKey, Vec<usize>>,
    query: &Term,
    olon_heads: &[PredKey],
) -> Option<FxHashSet<usize>> {
    let mut w = Walk {
        kb,
        clauses_of,
        kept: FxHashSet::default(),
        seen: FxHashSet::default(),
        work: Vec::new(),
        readable: true,
    };
    let mut fresh = FRESH_BASE;
    let qkey = literal_key(query)?;
    let qargs = query
        .args()
        .iter()
        .map(|a| {
            let p = lift(a, CLAUSE_BASE, &mut fresh);
            Subst::default().resolve(&p, DEPTH, &mut fresh)
        })
        .collect();
    w.push(qkey, qargs);
    for h in olon_heads {
        let args = (0..h.arity as u32).map(P::V).collect();
        w.push(h.clone(), args);
    }
    for c in &kb.clauses {
        let t = &c.read.term;
        if t.is_functor(":-", 1) {
            let mut s = Subst::default();
            w.body(&t.args()[0], &mut s, true, &mut fresh);
        }
    }
    w.run();
    w.readable.then_some(w.kept)
}
