//! The NMR check (docs/scasp-engine.md §2.5): one sub-check per denial and per OLON rule.
//!
//! Check order: denials first (user denials in program order, then the classical-negation
//! denials), then the OLON rules ordered by (head arity, internal head name, head arguments
//! in standard order with variables compared by source name, rule number). Check `i` of a
//! denial `:- B` is the dual of `o_chk_i :- B` and contributes `not o_chk_i`; check `i` of
//! an OLON rule `h(t) :- B` is the dual of `o_chk_i(t) :- B, not h(t)` and contributes
//! `forall(X1, ... not o_chk_i(X1..Xn))`.

use super::GenClause;
use super::dual::{DualOpts, SrcClause, pred_duals};
use crate::syntax::ast::{SrcPos, Term, VarId};
use std::cmp::Ordering;

/// A rule entering the check.
#[derive(Clone, Debug)]
pub struct CheckRule {
    /// The head (`None` for a denial).
    pub head: Option<Term>,
    /// The body.
    pub body: Vec<Term>,
    /// Variables are below this number.
    pub nvars: u32,
    /// Source names of the variables.
    pub var_names: Vec<std::sync::Arc<str>>,
    /// The rule number (program order, from 0).
    pub number: usize,
    /// Where it is.
    pub pos: Option<SrcPos>,
}

/// Standard order of terms where variables compare by their source names (as the oracle
/// sees them at this stage: variables are atoms named like the source variables).
fn cmp_named(
    a: &Term,
    b: &Term,
    na: &[std::sync::Arc<str>],
    nb: &[std::sync::Arc<str>],
) -> Ordering {
    crate::stack::grow(|| {
        use crate::syntax::ast::Number;
        let rank = crate::justify::standard_rank;
        let name = |v: &VarId, n: &[std::sync::Arc<str>]| {
            n.get(v.0 as usize)
                .map(|s| s.to_string())
                .unwrap_or_default()
        };
        match (a, b) {
            (Term::Var(x), Term::Var(y)) => name(x, na).cmp(&name(y, nb)),
            (Term::Num(x), Term::Num(y)) => {
                let (fx, fy) = (x.to_f64(), y.to_f64());
                fx.partial_cmp(&fy)
                    .unwrap_or(Ordering::Equal)
                    .then_with(|| matches!(y, Number::Float(_)).cmp(&matches!(x, Number::Float(_))))
            }
            (Term::Atom(x), Term::Atom(y)) | (Term::Str(x), Term::Str(y)) => {
                x.chars().cmp(y.chars())
            }
            (Term::Compound(fx, ax), Term::Compound(fy, ay)) => ax
                .len()
                .cmp(&ay.len())
                .then_with(|| fx.chars().cmp(fy.chars()))
                .then_with(|| {
                    for (p, q) in ax.iter().zip(ay) {
                        let o = cmp_named(p, q, na, nb);
                        if o != Ordering::Equal {
                            return o;
                        }
                    }
                    Ordering::Equal
                }),
            _ => rank(a).cmp(&rank(b)),
        }
    })
}

/// Orders the OLON rules as the oracle does.
pub fn sort_olon(rules: &mut [CheckRule]) {
    rules.sort_by(|a, b| {
        let (ha, hb) = (a.head.as_ref().unwrap(), b.head.as_ref().unwrap());
        let ka = super::olon::internal_name(ha.name().unwrap_or(""), ha.arity());
        let kb = super::olon::internal_name(hb.name().unwrap_or(""), hb.arity());
        ha.arity()
            .cmp(&hb.arity())
            .then_with(|| ka.chars().cmp(kb.chars()))
            .then_with(|| {
                for (p, q) in ha.args().iter().zip(hb.args()) {
                    let o = cmp_named(p, q, &a.var_names, &b.var_names);
                    if o != Ordering::Equal {
                        return o;
                    }
                }
                Ordering::Equal
            })
            .then_with(|| a.number.cmp(&b.number))
    });
}

/// Builds the checks. Returns the dual clauses of all checks (in order) and the goals of
/// `o_nmr_check` (with variables numbered from 0 across all goals) plus the number of variables they use (the goals of different checks share variable
/// numbers, as in the oracle's listing: `forall(A,..),forall(A,..)`).
pub fn build_checks(checks: &[CheckRule], opts: DualOpts) -> (Vec<GenClause>, Vec<Term>, u32) {
    let mut clauses = Vec::new();
    let mut goals = Vec::new();
    let mut nv = 0u32;
    for (k, c) in checks.iter().enumerate() {
        let i = k + 1;
        let name = format!("o_chk_{i}");
        match &c.head {
            None => {
                let sc = SrcClause {
                    head: vec![],
                    body: c.body.clone(),
                    nvars: c.nvars,
                    pos: c.pos.clone(),
                };
                clauses.extend(pred_duals(&name, 0, &[sc], opts));
                goals.push(Term::compound("not", vec![Term::atom(&name)]));
            }
            Some(h) => {
                let negh = Term::compound("not", vec![h.clone()]);
                let mut body = c.body.clone();
                if !body.contains(&negh) {
                    body.push(negh);
                }
                let n = h.arity() as u32;
                let sc = SrcClause {
                    head: h.args().to_vec(),
                    body,
                    nvars: c.nvars,
                    pos: c.pos.clone(),
                };
                clauses.extend(pred_duals(&name, n, &[sc], opts));
                let vs: Vec<Term> = (0..n).map(|j| Term::Var(VarId(j))).collect();
                let mut g = Term::compound("not", vec![Term::compound(&name, vs.clone())]);
                for v in vs.iter().rev() {
                    g = Term::compound("forall", vec![v.clone(), g]);
                }
                nv = nv.max(n);
                goals.push(g);
            }
        }
    }
    (clauses, goals, nv)
}
