//! Head normalization of a clause before its dual is built (docs/scasp-engine.md §2.2).
//!
//! `p(t1..tn) :- B` becomes `p(V1..Vn) :- E, B` over distinct head variables: compound
//! arguments are replaced by fresh variables first (equations `Z = f(..)`), then repeated
//! variables and atomic arguments (equations `Y = t`); the second group of equations comes
//! first. Fresh variables are numbered from `*next`.

use crate::syntax::ast::{Term, VarId};

/// The normalized head arguments and the equations to put in front of the body.
pub fn normalize_head(args: &[Term], next: &mut u32) -> (Vec<Term>, Vec<Term>) {
    let mut fresh = || {
        let v = Term::Var(VarId(*next));
        *next += 1;
        v
    };
    let mut head: Vec<Term> = Vec::with_capacity(args.len());
    let mut eq_compound = Vec::new();
    for a in args {
        match a {
            Term::Compound(..) => {
                let z = fresh();
                eq_compound.push(Term::compound("=", vec![z.clone(), a.clone()]));
                head.push(z);
            }
            t => head.push(t.clone()),
        }
    }
    let mut eq_simple = Vec::new();
    let mut seen: Vec<VarId> = Vec::new();
    for h in head.iter_mut() {
        match h {
            Term::Var(v) if !seen.contains(v) => seen.push(*v),
            _ => {
                let y = fresh();
                eq_simple.push(Term::compound("=", vec![y.clone(), h.clone()]));
                if let Term::Var(v) = &y {
                    seen.push(*v);
                }
                *h = y;
            }
        }
    }
    eq_simple.extend(eq_compound);
    (head, eq_simple)
}

/// The variables of `body` that are not in `head`, in order of first occurrence.
pub fn body_vars(head: &[Term], body: &[Term]) -> Vec<VarId> {
    let mut hv = Vec::new();
    for h in head {
        h.for_each_var(&mut |v| hv.push(v));
    }
    let mut out = Vec::new();
    for g in body {
        g.for_each_var(&mut |v| {
            if !hv.contains(&v) && !out.contains(&v) {
                out.push(v)
            }
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::write::term_to_string;

    fn show(args: Vec<Term>) -> String {
        let mut next = 10;
        let (h, e) = normalize_head(&args, &mut next);
        let v = |v: VarId| format!("V{}", v.0);
        let hs: Vec<String> = h.iter().map(|t| term_to_string(t, &v)).collect();
        let es: Vec<String> = e.iter().map(|t| term_to_string(t, &v)).collect();
        format!("p({}) :- {}", hs.join(","), es.join(", "))
    }

    #[test]
    fn examples_of_the_design() {
        let x = Term::Var(VarId(0));
        assert_eq!(show(vec![x.clone(), x.clone()]), "p(V0,V10) :- V10=V0");
        let f = Term::compound("f", vec![x.clone(), Term::atom("a")]);
        assert_eq!(show(vec![f, x.clone()]), "p(V10,V0) :- V10=f(V0,a)");
        assert_eq!(
            show(vec![Term::atom("a"), Term::compound("g", vec![x])]),
            "p(V11,V10) :- V11=a, V10=g(V0)"
        );
    }
}
