//! Dual rules (docs/scasp-engine.md §2.3): the clauses of `not p` for every predicate.
//!
//! For `p/n` with clauses `C1..Cm`: the outer dual `not p(X) :- not o_p_1(X), ...,
//! not o_p_m(X)` (a fact when `m = 0`), and for each clause `Ci` the clause duals
//! `not o_p_i(V) :- G1, ..., G(j-1), neg(Gj)` (with a `forall` over the body variables
//! through the helper `o_p_i_vhK` when the normalized clause has body variables).

use super::GenClause;
use super::normalize::{body_vars, normalize_head};
use crate::compile::code::Polarity;
use crate::syntax::ast::{SrcPos, Term, VarId};

/// One clause of the predicate whose dual is built.
#[derive(Clone, Debug)]
pub struct SrcClause {
    /// Head arguments.
    pub head: Vec<Term>,
    /// Body literals.
    pub body: Vec<Term>,
    /// Variables used are below this number.
    pub nvars: u32,
    /// Where the clause is.
    pub pos: Option<SrcPos>,
}

/// The printed name of the dual of clause `i` of predicate `name`: `o_p_i`, or
/// `o__x_i` when the name already starts with `o_` (docs/scasp-engine.md §2.1).
pub fn clause_dual_name(name: &str, i: usize) -> String {
    match name.strip_prefix("o_") {
        Some(rest) => format!("o__{rest}_{i}"),
        None => format!("o_{name}_{i}"),
    }
}

/// `neg(G)` of docs/scasp-engine.md §2.3 item 4.
pub fn neg(g: &Term) -> Term {
    if let Term::Compound(n, a) = g {
        if &**n == "not" && a.len() == 1 {
            return a[0].clone();
        }
        if a.len() == 2 {
            let d = match &**n {
                "=" => Some("\\="),
                "\\=" => Some("="),
                "<" => Some(">="),
                ">=" => Some("<"),
                ">" => Some("=<"),
                "=<" => Some(">"),
                "#=" => Some("#<>"),
                "#<>" => Some("#="),
                "#<" => Some("#>="),
                "#>=" => Some("#<"),
                "#>" => Some("#=<"),
                "#=<" => Some("#>"),
                "=:=" => Some("=\\="),
                "=\\=" => Some("=:="),
                "@<" => Some("@>="),
                "@>=" => Some("@<"),
                "@>" => Some("@=<"),
                "@=<" => Some("@>"),
                _ => None,
            };
            if let Some(d) = d {
                return Term::compound(d, a.clone());
            }
        }
    }
    Term::compound("not", vec![g.clone()])
}

fn vars(n: u32) -> Vec<Term> {
    (0..n).map(|i| Term::Var(VarId(i))).collect()
}

/// Options of dual generation.
#[derive(Clone, Copy, Debug, Default)]
pub struct DualOpts {
    /// `--plaindual`: clause duals hold only `neg(Gj)`, not the earlier goals.
    pub plain: bool,
}

/// The dual clauses of predicate `name/arity` with `clauses`, in generation order.
pub fn pred_duals(name: &str, arity: u32, clauses: &[SrcClause], opts: DualOpts) -> Vec<GenClause> {
    let mut out = Vec::new();
    let head = vars(arity);
    if clauses.is_empty() {
        out.push(GenClause::new(
            name,
            Polarity::Neg,
            head,
            vec![],
            arity,
            None,
        ));
        return out;
    }
    let mut outer_body = Vec::new();
    for (i, c) in clauses.iter().enumerate() {
        let cname = clause_dual_name(name, i + 1);
        clause_dual(&cname, c, opts, &mut out);
        outer_body.push(Term::compound(
            "not",
            vec![Term::compound(&cname, head.clone())],
        ));
    }
    let pos = clauses.first().and_then(|c| c.pos.clone());
    out.push(GenClause::new(
        name,
        Polarity::Neg,
        head,
        outer_body,
        arity,
        pos,
    ));
    out
}

/// The duals of one clause under the name `cname` (`o_p_i`).
pub fn clause_dual(cname: &str, c: &SrcClause, opts: DualOpts, out: &mut Vec<GenClause>) {
    let mut next = c.nvars;
    let (head, eqs) = normalize_head(&c.head, &mut next);
    let mut body = eqs;
    body.extend(c.body.iter().cloned());
    let bv = body_vars(&head, &body);
    let emit = |hname: &str, hargs: &[Term], out: &mut Vec<GenClause>| {
        for j in 0..body.len() {
            let mut b: Vec<Term> = if opts.plain {
                Vec::new()
            } else {
                body[..j].to_vec()
            };
            b.push(neg(&body[j]));
            out.push(GenClause::new(
                hname,
                Polarity::Neg,
                hargs.to_vec(),
                b,
                next,
                c.pos.clone(),
            ));
        }
    };
    if bv.is_empty() {
        emit(cname, &head, out);
    } else {
        let mut hargs = head.clone();
        hargs.extend(bv.iter().map(|v| Term::Var(*v)));
        let helper = format!("{cname}_vh{}", hargs.len());
        emit(&helper, &hargs, out);
        let mut g = Term::compound("not", vec![Term::compound(&helper, hargs)]);
        for v in bv.iter().rev() {
            g = Term::compound("forall", vec![Term::Var(*v), g]);
        }
        out.push(GenClause::new(
            cname,
            Polarity::Neg,
            head,
            vec![g],
            next,
            c.pos.clone(),
        ));
    }
}
