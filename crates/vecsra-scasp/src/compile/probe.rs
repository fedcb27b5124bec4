//! Failure probes: an exact pruning of clause bodies that are bound to fail (an addition to
//! docs/scasp-engine.md §6.5; no part of the reference's semantics).
//!
//! A positive predicate is *lift-safe* when its proofs are plain SLD resolution: every
//! clause body holds only positive calls of lift-safe predicates (or of fact predicates, or
//! of undefined ones) and the builtins `true`, `fail`, `=`, `is`, `<`, `>`, `=<`, `>=` (and
//! the always-failing quirks), and none of those calls leads back to it (no recursion). For
//! such a predicate the lifting lemma of SLD resolution holds: if the call `p(X̄)` with some
//! arguments unbound has no proof, no instance `p(t̄)` has one. An arithmetic builtin whose
//! arguments are not bound enough is the only place where a more general call could fail
//! while an instance succeeds; the machine treats such a failure inside a probe as
//! "unknown" and prunes nothing (`solve::machine`).
//!
//! A *probe site* is a body literal `Lj` (j ≥ 2) of a user clause that calls a lift-safe
//! predicate and comes after some literal that is not cheap (a `not`, a `forall`, a
//! `findall`, or a call of a predicate that is not lift-safe). When the clause is entered,
//! the machine first solves `Lj` as it is instantiated then (the later bindings of the
//! earlier literals not yet made) and undoes everything the proof did; if there is no
//! proof, the clause fails at once instead of after proving `L1 .. Lj-1` in every way.
//! Only failing branches are cut, so answers, their order, models and trees are exactly
//! those of the reference; only the machine's step count changes.
//!
//! For VECSR-A's shape, `suggest(spray(B), ..) :- sprayable(B), in_range(B)`: when the
//! drone is in range of no bed, `in_range(B)` fails for a free `B`, and the clause is given
//! up before `not person_near(B)` is proved for every target bed.
//!
//! A *negation probe* is the converse for a ground `not p(t)` whose `p` is lift-safe and
//! has a rule with a variable of its body only (so that its dual proves a `forall`): `p`'s proofs are plain SLD over a stratified, non-recursive part of the
//! program, so `p(t)` has a proof consistent with the CHS exactly when its dual has none.
//! Before the dual of `p(t)` is expanded, the machine solves `p(t)` once; when it has a
//! proof, `not p(t)` fails at once (undoing the proof), without the constructive dual
//! proving, for every value of every body variable, that no clause applies. When it has
//! none (or the probe is given up), the dual runs as always and builds the answer's
//! subtree. For `not person_near(B)` with 1,429 persons in the world and one of them near
//! bed `B`, the positive scan stops at that person; the dual would have gone through every
//! person before it up to the nested levels of `dist2/3`'s dual.
//!
//! Negation probes rely on the dual being sound: under forall `prev` it is; under `all`
//! (the reference's algorithm, kept as it is, docs/scasp-engine.md §3.6.4) a dual whose
//! `forall` covers two variables can succeed although `p(t)` has a proof (`p(a). p(c).
//! q(c, c). s :- p(X), q(Y, X). ?- not s.` has a model there), so they only run under
//! `prev`; so does the continuation probe of a waiting `not q(s)`.
//!
//! A *continuation probe* runs when such a dual is about to be expanded after all (its
//! negation probe found no proof, so the dual will succeed and may be long): the first call
//! of a lift-safe predicate among the goals waiting after it (the rest of its clause and of
//! the clauses of its ancestors, as far as plain goals and exits go) is solved once with
//! the bindings made so far. Every way to go on from here instantiates that goal further,
//! so when it has no proof now it has none on any of them: the branch fails at once. In
//! `suggest(spray(B), ..) :- sprayable(B), in_range(B)` this gives up a sprayable bed that
//! is out of range before its `not person_near(B)` is proved.

use super::code::{
    BuiltinId, ClauseId, CompiledProgram, GoalTpl, Polarity, PredId, PredKind, TermTpl,
};

/// The probe sites of a program's base clauses.
#[derive(Clone, Debug, Default)]
pub struct Probes {
    /// Per base clause (by [`ClauseId`]): the range of its sites in [`Probes::sites`].
    pub by_clause: Vec<(u32, u32)>,
    /// Sites in clause order; within a clause in body order. A site's id is its index.
    pub sites: Vec<ProbeSite>,
    /// Per base predicate (by [`PredId`]): for a dual `not p` whose positive `p` is
    /// lift-safe and has a rule with a variable of its body only, that positive predicate
    /// (a *negation probe*: a ground `not p(t)` fails at once when `p(t)` has a proof, see
    /// the module doc). Empty when no dual has one.
    pub negs: Vec<Option<PredId>>,
    /// Per base predicate: lift-safe (continuation probes, see the module doc).
    pub safe: Vec<bool>,
}

/// One probe site.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProbeSite {
    /// The body literal (0-based) that is probed.
    pub literal: u32,
}

impl Probes {
    /// The sites of clause `c` with their ids (none for clauses of fact versions).
    pub fn of(&self, c: ClauseId) -> std::ops::Range<usize> {
        match self.by_clause.get(c.0 as usize) {
            Some(&(a, b)) => a as usize..b as usize,
            None => 0..0,
        }
    }

    /// Number of sites.
    pub fn len(&self) -> usize {
        self.sites.len()
    }

    /// True when the program has no site.
    pub fn is_empty(&self) -> bool {
        self.sites.is_empty()
    }

    /// The positive predicate a ground call of the dual `p` is probed with, if any.
    #[inline]
    pub fn neg_probe(&self, p: PredId) -> Option<PredId> {
        self.negs.get(p.0 as usize).copied().flatten()
    }

    /// True when a call of `p` is lift-safe.
    #[inline]
    pub fn is_safe(&self, p: PredId) -> bool {
        self.safe.get(p.0 as usize).copied().unwrap_or(false)
    }

    /// True when some dual has a negation probe (checked when each query starts).
    pub fn has_neg_probes(&self) -> bool {
        !self.negs.is_empty()
    }
}

/// Builtins whose success on a call implies success on any more general call, or that
/// fail on every call (`fail`, the quirks): lifting holds through them (arithmetic
/// instantiation failures excepted, see the module doc).
fn lift_safe_builtin(b: BuiltinId) -> bool {
    use BuiltinId::*;
    matches!(
        b,
        True | Fail
            | NotTrue
            | Unify
            | Is
            | Lt
            | Gt
            | Le
            | Ge
            | Inf
            | Sup
            | ArithEq
            | ArithNe
            | TermLt
            | TermGt
            | TermLe
            | TermGe
    )
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum State {
    Unknown,
    Visiting,
    Safe,
    Unsafe,
}

/// Which positive predicates of `prog`'s base are lift-safe.
pub fn lift_safe(prog: &CompiledProgram) -> Vec<bool> {
    let n = prog.preds.len();
    let mut st = vec![State::Unknown; n];
    for i in 0..n {
        visit(prog, PredId(i as u32), &mut st);
    }
    st.into_iter().map(|s| s == State::Safe).collect()
}

fn visit(prog: &CompiledProgram, p: PredId, st: &mut [State]) -> bool {
    // an explicit stack: (pred, next clause index, next literal index)
    let i = p.0 as usize;
    match st[i] {
        State::Safe => return true,
        State::Unsafe | State::Visiting => return false,
        State::Unknown => {}
    }
    let mut stack: Vec<(PredId, usize, usize)> = vec![(p, 0, 0)];
    st[i] = State::Visiting;
    let base_ok = |q: PredId| {
        let pr = &prog.preds[q.0 as usize];
        pr.polarity == Polarity::Pos && pr.kind == PredKind::User
    };
    if !base_ok(p) {
        st[i] = State::Unsafe;
        return false;
    }
    while let Some(&mut (q, ref mut ci, ref mut li)) = stack.last_mut() {
        let pr = &prog.preds[q.0 as usize];
        if *ci >= pr.clauses.len() {
            st[q.0 as usize] = State::Safe;
            stack.pop();
            continue;
        }
        let cl = prog.clause(pr.clauses[*ci]);
        if *li >= cl.body.len() {
            *ci += 1;
            *li = 0;
            continue;
        }
        let g = &cl.body[*li];
        *li += 1;
        let ok = match g {
            GoalTpl::Builtin(b, _) => Some(lift_safe_builtin(*b)),
            GoalTpl::Call(r, _) => {
                let ri = r.0 as usize;
                if !base_ok(*r) {
                    Some(false)
                } else {
                    match st[ri] {
                        State::Safe => Some(true),
                        State::Unsafe | State::Visiting => Some(false),
                        State::Unknown => {
                            st[ri] = State::Visiting;
                            stack.push((*r, 0, 0));
                            None
                        }
                    }
                }
            }
            _ => Some(false),
        };
        if ok == Some(false) {
            // everything on the stack depends on this literal
            for (s, _, _) in stack.drain(..) {
                st[s.0 as usize] = State::Unsafe;
            }
        }
    }
    st[i] == State::Safe
}

/// Number of distinct variable slots in head arguments `head`.
fn head_slots(head: &[TermTpl]) -> usize {
    fn walk(t: &TermTpl, seen: &mut Vec<u32>) {
        crate::stack::grow(|| match t {
            TermTpl::Var(v) if !seen.contains(&v.0) => seen.push(v.0),
            TermTpl::Compound(_, args) => args.iter().for_each(|a| walk(a, seen)),
            _ => {}
        })
    }
    let mut seen = Vec::new();
    head.iter().for_each(|t| walk(t, &mut seen));
    seen.len()
}

/// The probe sites of `prog`'s base clauses (see the module doc).
pub fn analyze(prog: &CompiledProgram) -> Probes {
    let safe = lift_safe(prog);
    let is_safe_call = |g: &GoalTpl| match g {
        GoalTpl::Call(p, _) => safe.get(p.0 as usize).copied().unwrap_or(false),
        _ => false,
    };
    let cheap = |g: &GoalTpl| match g {
        GoalTpl::Builtin(b, _) => !matches!(b, BuiltinId::Call | BuiltinId::NotCall),
        g => is_safe_call(g),
    };
    let mut out = Probes::default();
    for cl in prog.clauses.iter() {
        let start = out.sites.len() as u32;
        let pr = &prog.preds[cl.pred.0 as usize];
        if pr.polarity == Polarity::Pos && pr.kind == PredKind::User {
            let mut costly_before = false;
            for (j, g) in cl.body.iter().enumerate() {
                if costly_before && is_safe_call(g) {
                    out.sites.push(ProbeSite { literal: j as u32 });
                }
                if !cheap(g) {
                    costly_before = true;
                }
            }
        }
        out.by_clause.push((start, out.sites.len() as u32));
    }
    out.negs = prog
        .preds
        .iter()
        .map(|pr| {
            if pr.polarity != Polarity::Neg {
                return None;
            }
            let pos = pr.complement?;
            let pp = prog.pred(pos);
            // a rule with a variable of its body only: its dual proves a `forall` (the
            // costly case the probe avoids; a dual without one costs about as much as the
            // probe itself)
            let has_rule = pp.clauses.iter().any(|&c| {
                let cl = prog.clause(c);
                !cl.body.is_empty() && head_slots(&cl.head) < cl.nvars as usize
            });
            (safe.get(pos.0 as usize).copied().unwrap_or(false) && has_rule && !pp.dynamic)
                .then_some(pos)
        })
        .collect();
    if out.negs.iter().all(Option::is_none) {
        out.negs.clear();
    }
    out.safe = safe;
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compile::{CompileOptions, compile};
    use crate::program::{NoFiles, parse_program_with};

    fn prog(src: &str) -> CompiledProgram {
        let (p, d) = parse_program_with("t.pl", src, &NoFiles);
        assert!(d.iter().all(|d| !d.is_error()), "{d:?}");
        compile(&p, &CompileOptions::default()).program
    }

    fn safe_names(p: &CompiledProgram) -> Vec<String> {
        let s = lift_safe(p);
        let mut v: Vec<String> = p
            .preds
            .iter()
            .enumerate()
            .filter(|(i, _)| s[*i])
            .map(|(_, pr)| p.symbols.fun_name(pr.fun).to_string())
            .collect();
        v.sort();
        v.dedup();
        v
    }

    #[test]
    fn lift_safe_predicates_are_positive_non_recursive_and_negation_free() {
        let p = prog(
            "at(a, 1). at(b, 5).\n\
             near(X) :- at(X, D), D < 3.\n\
             far(X) :- at(X, D), not near(X), D > 3.\n\
             path(X, Y) :- e(X, Y).\n path(X, Y) :- e(X, Z), path(Z, Y).\n e(a, b).\n\
             twice(X) :- near(X), Y = X, near(Y).\n\
             diff(X) :- at(X, _), X \\= a.\n",
        );
        let names = safe_names(&p);
        assert!(names.contains(&"near".to_string()), "{names:?}");
        assert!(names.contains(&"at".to_string()), "{names:?}");
        assert!(names.contains(&"twice".to_string()), "{names:?}");
        assert!(names.contains(&"e".to_string()), "{names:?}");
        assert!(!names.contains(&"far".to_string()), "negation: {names:?}");
        assert!(!names.contains(&"path".to_string()), "recursion: {names:?}");
        assert!(
            !names.contains(&"diff".to_string()),
            "\\= is not lift-safe: {names:?}"
        );
    }

    #[test]
    fn sites_are_safe_calls_after_a_costly_literal() {
        let p = prog(
            "at(a, 1). at(b, 5).\n\
             near(X) :- at(X, D), D < 3.\n\
             ok(X) :- at(X, _), not bad(X).\n bad(b).\n\
             pick(X) :- ok(X), near(X).\n\
             cheap(X) :- at(X, _), near(X).\n",
        );
        let sites_of = |name: &str| -> Vec<u32> {
            p.clauses
                .iter()
                .enumerate()
                .filter(|(_, c)| {
                    let pr = &p.preds[c.pred.0 as usize];
                    pr.polarity == Polarity::Pos && p.symbols.fun_name(pr.fun) == name
                })
                .flat_map(|(i, _)| {
                    let r = p.probes.of(ClauseId(i as u32));
                    p.probes.sites[r]
                        .iter()
                        .map(|s| s.literal)
                        .collect::<Vec<_>>()
                })
                .collect()
        };
        assert_eq!(sites_of("pick"), vec![1]);
        assert!(sites_of("cheap").is_empty());
        assert!(sites_of("near").is_empty());
    }
}
