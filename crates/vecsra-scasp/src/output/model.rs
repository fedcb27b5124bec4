//! Text of answers (docs/scasp-engine.md §5.1, §5.3, §5.4): variable names, constrained
//! variables inlined as `X | {X ∉ [a,b]}`, model literals, the column-major model table,
//! bindings and the answer header.

use crate::justify::{Literal, Node, OwnedAnswer};
use crate::output::write::{arg_to_string, term_to_string};
use crate::syntax::ast::{Term, VarId};
use rustc_hash::{FxHashMap, FxHashSet};
use std::sync::Arc;

/// Variable names of one answer.
pub struct Names {
    names: FxHashMap<VarId, String>,
    vars: Vec<crate::justify::VarInfo>,
}

fn tree_terms<'a>(n: &'a Node, out: &mut Vec<&'a Term>) {
    crate::stack::grow(|| {
        // a run of `k` fact-dual rows counts as the `k` rows it stands for (they share their
        // variables, so only the counts differ from one row)
        let times = match n.kind {
            crate::justify::NodeKind::Rows(k) => k,
            _ => 1,
        };
        for _ in 0..times {
            out.push(&n.term);
            for c in &n.children {
                tree_terms(c, out);
            }
        }
    })
}

/// The node terms of the unfiltered tree in the order the oracle's naming meets them
/// (docs/scasp-engine.md §5.4): its stack `StackOut` lists the goals of the derivation newest first, so the
/// walk is the reverse of the derivation (pre-)order, each term read left to right.
fn stack_terms(root: &Node) -> Vec<&Term> {
    let mut v = Vec::new();
    tree_terms(root, &mut v);
    v.reverse();
    v
}

/// The oracle's CLP(Q) printing quirk (`constraints::clpq` module doc): text output inlines
/// the constraints of the attributed variables one after the other, in order of first
/// occurrence in the term `t(Bindings, Model[, Stack])`, and deletes each variable's
/// attributes once visited, so a later variable of an already visited connected group prints
/// plain. `--json` runs without it (`inline_constraints(false)`): callers skip this there.
fn inline_quirk(order: &[VarId], vars: &mut [crate::justify::VarInfo]) {
    if !vars.iter().any(|v| v.clp_group.is_some()) {
        return;
    }
    let mut groups: FxHashSet<u32> = FxHashSet::default();
    for v in order {
        if let Some(info) = vars.get_mut(v.0 as usize)
            && let Some(g) = info.clp_group
            && !groups.insert(g)
        {
            info.clp.clear();
        }
    }
}

impl Names {
    /// Names for printing `a` (docs/scasp-engine.md §5.4): query variables keep their names; the others are `_`
    /// when they occur once in (bindings, model[, tree]) and `A`, `B`, ... otherwise, in
    /// order of first occurrence; the tree is read as the oracle's stack, newest goal
    /// first (see [`stack_terms`]).
    /// With `named_constrained`, constrained singletons get a name too and every variable
    /// keeps its own CLP(Q) projection (JSON); without it the CLP(Q) printing quirk applies
    /// ([`inline_quirk`]).
    pub fn new(a: &OwnedAnswer, with_tree: bool, named_constrained: bool) -> Names {
        let mut terms: Vec<&Term> = a.bindings.iter().map(|(_, t)| t).collect();
        terms.extend(a.model.iter().map(|l| &l.atom));
        if with_tree {
            terms.extend(stack_terms(&a.tree));
        }
        let mut fixed = FxHashMap::default();
        for (i, v) in a.vars.iter().enumerate() {
            if let Some(n) = &v.query_name {
                fixed.insert(VarId(i as u32), n.clone());
            }
        }
        let (order, count) = crate::output::write::var_occurrences(&terms);
        let names = if named_constrained {
            // constrained singletons get letters too, in first-occurrence order
            crate::output::write::assign_names(
                &order,
                &fixed,
                |v| {
                    let constrained = a
                        .vars
                        .get(v.0 as usize)
                        .map(|x| !x.excl.is_empty() || !x.clp.is_empty())
                        .unwrap_or(false);
                    count[v.0 as usize] == 1 && !constrained
                },
                false,
            )
        } else {
            crate::output::write::assign_names(&order, &fixed, |v| count[v.0 as usize] == 1, false)
        };
        let mut vars = a.vars.clone();
        if !named_constrained {
            inline_quirk(&order, &mut vars);
        }
        Names { names, vars }
    }

    /// No names at all (every variable prints `_`).
    pub fn empty() -> Names {
        Names {
            names: FxHashMap::default(),
            vars: Vec::new(),
        }
    }

    /// The plain name of `v` (`_` for anonymous ones).
    pub fn name(&self, v: VarId) -> String {
        self.names.get(&v).cloned().unwrap_or_else(|| "_".into())
    }

    /// True when `v` has a real name (not `_`).
    pub fn is_named(&self, v: VarId) -> bool {
        self.names.get(&v).map(|n| n != "_").unwrap_or(false)
    }

    /// The constraint info of `v`.
    pub fn info(&self, v: VarId) -> Option<&crate::justify::VarInfo> {
        self.vars.get(v.0 as usize)
    }

    /// The text of `v` with its constraints inlined (`X | {X ∉ [a]}`).
    pub fn inline(&self, v: VarId) -> String {
        let n = self.name(v);
        match self.vars.get(v.0 as usize) {
            Some(info) if !info.excl.is_empty() => {
                let plain = |w: VarId| self.name(w);
                let items: Vec<String> =
                    info.excl.iter().map(|t| arg_to_string(t, &plain)).collect();
                format!("{n} | {{{n} ∉ [{}]}}", items.join(","))
            }
            Some(info) if !info.clp.is_empty() => {
                let plain = |w: VarId| self.name(w);
                let items: Vec<String> = info
                    .clp
                    .iter()
                    .map(|(op, t)| {
                        let c =
                            Term::Compound(Arc::from(op.as_str()), vec![Term::Var(v), t.clone()]);
                        term_to_string(&c, &plain)
                    })
                    .collect();
                format!("{n} | {{{}}}", items.join(","))
            }
            _ => n,
        }
    }

    /// A term with constrained variables inlined.
    pub fn term(&self, t: &Term) -> String {
        let f = |v: VarId| self.inline(v);
        term_to_string(t, &f)
    }

    /// A term as an argument (priority 999), constraints inlined.
    pub fn arg(&self, t: &Term) -> String {
        let f = |v: VarId| self.inline(v);
        arg_to_string(t, &f)
    }
}

/// Text of a model literal: `p(a)`, `not p(a)`, `¬ p(a)`, `not ¬ p(a)`.
pub fn literal_text(l: &Literal, names: &Names) -> String {
    let mut s = String::new();
    if l.neg {
        s.push_str("not ");
    }
    if l.classical {
        s.push_str("¬ ");
    }
    s.push_str(&names.term(&l.atom));
    s
}

/// The length the oracle's layout gives literal `l` (docs/scasp-engine.md §5.3): it measures the literal with
/// `write_length/3` (`writeq` style), not as printed: a classical negation counts as `-`
/// (printed `¬ `), and `not` glues to it without a space (`not-p(a)`, printed `not ¬ p(a)`).
pub fn literal_layout_len(l: &Literal, names: &Names) -> usize {
    let base = names.term(&l.atom).chars().count();
    match (l.neg, l.classical) {
        (false, false) => base,
        (true, false) => base + 4,
        (false, true) => base + 1,
        (true, true) => base + 4,
    }
}

/// The model table (docs/scasp-engine.md §5.3) of `model` at width `w`, literals printed with `names` and
/// measured with [`literal_layout_len`].
pub fn model_table_of(model: &[Literal], names: &Names, w: usize) -> String {
    let items: Vec<String> = model.iter().map(|l| literal_text(l, names)).collect();
    let lens: Vec<usize> = model.iter().map(|l| literal_layout_len(l, names)).collect();
    model_table_with(&items, &lens, w)
}

/// The model table (docs/scasp-engine.md §5.3) for literal texts `items` at width `w` (each measured by its
/// printed length; [`model_table_of`] measures as the oracle does).
#[cfg(any(test, feature = "bench-internals"))]
pub fn model_table(items: &[String], w: usize) -> String {
    let lens: Vec<usize> = items.iter().map(|s| s.chars().count()).collect();
    model_table_with(items, &lens, w)
}

/// The model table for `items` whose layout lengths are `lens`.
fn model_table_with(items: &[String], lens: &[usize], w: usize) -> String {
    let l = items.len();
    if l == 0 {
        return "{ \n}".into();
    }
    let m = lens.iter().copied().max().unwrap_or(0);
    let cols0 = std::cmp::max(1, w / (m + 3));
    let rows = l.div_ceil(cols0);
    let cols = l.div_ceil(rows);
    let colw = std::cmp::min(m + 3, w / cols);
    let mut out = String::from("{ ");
    for r in 0..rows {
        if r > 0 {
            out.push_str("\n  ");
        }
        let mut c = 0;
        while r + c * rows < l {
            let i = r + c * rows;
            let last_in_row = r + (c + 1) * rows >= l;
            let very_last = r == rows - 1 && last_in_row;
            let text = &items[i];
            if very_last {
                out.push_str(text);
            } else if last_in_row {
                out.push_str(text);
                out.push(',');
            } else {
                out.push_str(text);
                out.push(',');
                let len = text.chars().count() + 1;
                for _ in len..colw {
                    out.push(' ');
                }
            }
            c += 1;
        }
    }
    out.push_str("\n}");
    out
}

/// `% Bindings` block (or `% No bindings` / `true`), without the final empty line.
/// A binding whose value prints as the variable's own plain name (a CLP(Q) variable whose
/// constraints the printing quirk left out, `clpq/06`) is omitted, as the oracle's
/// `empty_binding/1` does.
pub fn bindings_text(a: &OwnedAnswer, names: &Names) -> String {
    let lines: Vec<String> = a
        .bindings
        .iter()
        .filter_map(|(n, t)| {
            let v = names.term(t);
            (!matches!(t, Term::Var(_)) || v != *n).then(|| format!("{n} = {v}"))
        })
        .collect();
    if lines.is_empty() {
        return "% No bindings\ntrue".into();
    }
    format!("% Bindings\n{}", lines.join(",\n"))
}

/// The three header lines of answer `n` (time in seconds).
pub fn answer_header(n: usize, secs: f64) -> String {
    let rule = format!("% {}", "―".repeat(70));
    let title = format!(" Answer {} ({:.3} sec) ", thousands(n), secs);
    let len = title.chars().count();
    let total = 71usize.saturating_sub(len);
    let left = total / 2;
    let right = total - left;
    format!(
        "{rule}\n%{}{}{}\n{rule}",
        " ".repeat(left),
        title,
        " ".repeat(right)
    )
}

/// `1234567` → `1,234,567`.
pub fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, ch) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(ch);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_layout_matches_oracle_shape() {
        let items: Vec<String> = [
            "p(X | {X ∉ [1,2]})",
            "not q(X | {X ∉ [1,2]})",
            "not r(X | {X ∉ [1,2]},_)",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let t = model_table(&items, 80);
        assert_eq!(
            t,
            "{ p(X | {X ∉ [1,2]}),        not r(X | {X ∉ [1,2]},_),\n  not q(X | {X ∉ [1,2]})\n}"
        );
    }

    /// docs/scasp-engine.md §5.4: with `--tree` the hidden variables are named in the order of the oracle's
    /// stack (newest goal first), and every forall goal `forall(V, G)` on it holds its
    /// variable twice, so it takes a name. Regression for test 38 (`L1`/`H1`).
    #[test]
    fn tree_names_follow_the_reversed_stack() {
        use crate::api::{Engine, QueryLimits};
        let src = "p(1). q(a). s :- p(1).\n:- p(X), r(X,Y).\n:- q(Z), r(Z,W).\n";
        let prog = Engine::default().load_str("t", src, &[]).unwrap();
        let a = prog
            .session()
            .query("s", QueryLimits::default())
            .unwrap()
            .next()
            .unwrap()
            .unwrap();
        let t = a.tree_text(crate::output::TreeMode::Mid);
        // model: A, B; reversed stack: C (last goal), D/E (forall of o_chk_2), F, G/H
        assert!(t.contains("not r(a,C)."), "{t}");
        assert!(t.contains("not r(1,F) ∧"), "{t}");
        let long = a.tree_text(crate::output::TreeMode::Long);
        assert!(
            long.contains("forall(D,forall(E,not o__chk_2_1_vh2(D,E))) ←"),
            "{long}"
        );
    }

    /// The CLP(Q) printing quirk (`clpq/02`, `clpq/06`): the first visited variable of a
    /// connected group prints its projection, later ones print plain, and a binding that
    /// prints as its own name is left out; JSON keeps every projection.
    #[test]
    fn clpq_groups_print_once_per_answer() {
        use crate::api::{Engine, QueryLimits};
        let src = "leg(X, Y) :- Y #= X + 10, X #>= 0.\ngap(P, Q) :- P #< Q.\n";
        let prog = Engine::default().load_str("t", src, &[]).unwrap();
        let a = prog
            .session()
            .query("leg(X, Y), gap(P, Q), leg(3, Z)", QueryLimits::default())
            .unwrap()
            .next()
            .unwrap()
            .unwrap();
        let model = a.model_text();
        assert_eq!(model, vec!["gap(P,Q)", "leg(X | {X#>=0},Y)", "leg(3,13)"]);
        let names = Names::new(&a.data, false, false);
        assert_eq!(
            bindings_text(&a.data, &names),
            "% Bindings\nX = X | {X#>=0},\nZ = 13"
        );
        let j = a.to_json(false).to_string();
        assert!(j.contains(r##""Y":{"constraints":[{"type":"#>=""##), "{j}");
    }

    /// docs/scasp-engine.md §5.3: the layout measures `¬ p` as `-p` and `not ¬ p` as `not-p` (`clpq/10`).
    #[test]
    fn layout_measures_classical_negation_as_written() {
        use crate::justify::Literal;
        let l = |neg, classical| Literal {
            neg,
            classical,
            atom: Term::compound("safe", vec![Term::atom("a")]),
        };
        let names = Names::empty();
        assert_eq!(literal_layout_len(&l(false, false), &names), 7);
        assert_eq!(literal_layout_len(&l(true, false), &names), 11);
        assert_eq!(literal_layout_len(&l(false, true), &names), 8);
        assert_eq!(literal_layout_len(&l(true, true), &names), 11);
        assert_eq!(literal_text(&l(true, true), &names), "not ¬ safe(a)");
        let model: Vec<Literal> = vec![l(true, true), l(false, false), l(false, false)];
        // longest is 11 (13 as printed): three columns of 14 fit in 42, not two of 16
        assert_eq!(
            model_table_of(&model, &names, 42),
            "{ not ¬ safe(a),safe(a),      safe(a)\n}"
        );
    }

    #[test]
    fn header_is_centred() {
        let h = answer_header(1, 0.0);
        let l: Vec<&str> = h.lines().collect();
        assert_eq!(l[1].chars().count(), 72);
        assert!(l[1].starts_with("%                         Answer 1"));
        assert_eq!(thousands(1234567), "1,234,567");
    }
}
