//! Odd loops over negation: the oracle's call-graph search, reproduced (docs/scasp-engine.md §2.4).
//!
//! Rules are numbered in program order (denials get numbers but no arcs). Arcs
//! `(head, goal, negated, rule)` are sorted by internal names (`p_1` for `p/1`, `c_p_1`
//! for `-p/1`) and merged; a depth-first search from each node in turn, with a visited set
//! of `(node, parity)` shared across roots, records cycles with an odd number of negated
//! arcs. The rules on those cycles are the OLON rules. Like the oracle's, this search can
//! miss cycles (the design keeps that, docs/scasp-engine.md §8 item 3).

use crate::syntax::ast::Term;
use std::collections::BTreeMap;

/// The internal name the oracle sorts by: `name_arity`, with `-p` as `c_p`.
pub fn internal_name(name: &str, arity: usize) -> String {
    match name.strip_prefix('-') {
        Some(rest) => format!("c_{rest}_{arity}"),
        None => format!("{name}_{arity}"),
    }
}

/// One rule as the analysis sees it: its head predicate (None for a denial) and the
/// predicates of its body literals with a negation flag.
#[derive(Clone, Debug)]
pub struct RuleDeps {
    /// Internal head name, `None` for denials.
    pub head: Option<String>,
    /// `(internal goal name, negated)` for each body literal that is a predicate call.
    pub goals: Vec<(String, bool)>,
    /// The head term (the oracle processes rules sorted by it).
    pub head_term: Option<Term>,
}

#[derive(Clone, Debug)]
struct Arc {
    from: String,
    to: String,
    neg: bool,
    rules: Vec<usize>,
}

fn parity(n: u8, neg: bool) -> u8 {
    match (n, neg) {
        (2, true) => 1,
        (n, false) => n,
        (n, true) => n + 1,
    }
}

/// The indices (into `rules`, from 0) of the OLON rules, ascending.
pub fn olon_rules(rules: &[RuleDeps]) -> Vec<usize> {
    // arcs keyed by (head, goal, neg) → rule numbers, sorted
    let mut merged: BTreeMap<(String, String, bool), Vec<usize>> = BTreeMap::new();
    // quirk (random/122, random/298): the oracle builds its call graph from the rules
    // sorted by head term (variables after constants), and when the *first* body goal of
    // a rule leads to an arc that already exists, the rule is filed under the most
    // recently created arc instead of that one. So `r(X) :- q(X).` after
    // `r(X) :- q(X), not p.` is not an OLON rule there (its arc r→q is filed under r→p),
    // and `t(X,X) :- not p(X,a).` after `t(X,X) :- not p(b,X), s(b).` is (filed under
    // t→s). The mechanism is inferred from the corpus (all 300 random programs and the 40
    // core ones agree with it); the oracle's call-graph source was not available.
    let mut order: Vec<usize> = (0..rules.len()).collect();
    order.sort_by(|&x, &y| {
        rules[x]
            .head
            .cmp(&rules[y].head)
            .then_with(|| head_order(rules[x].head_term.as_ref(), rules[y].head_term.as_ref()))
            .then(x.cmp(&y))
    });
    let mut last: Option<(String, String, bool)> = None;
    for &i in &order {
        let r = &rules[i];
        let Some(h) = &r.head else { continue };
        for (gi, (g, neg)) in r.goals.iter().enumerate() {
            let key = (h.clone(), g.clone(), *neg);
            if !merged.contains_key(&key) {
                merged.entry(key.clone()).or_default().push(i);
                last = Some(key);
            } else if gi == 0
                && let Some(l) = &last
            {
                merged.entry(l.clone()).or_default().push(i);
            } else {
                merged.entry(key).or_default().push(i);
            }
        }
    }
    let arcs: Vec<Arc> = merged
        .into_iter()
        .map(|((from, to, neg), rules)| Arc {
            from,
            to,
            neg,
            rules,
        })
        .collect();
    let mut nodes: Vec<&str> = Vec::new();
    for a in &arcs {
        if nodes.last() != Some(&a.from.as_str()) && !nodes.contains(&a.from.as_str()) {
            nodes.push(&a.from);
        }
    }
    let out_arcs =
        |n: &str| -> Vec<usize> { (0..arcs.len()).filter(|&i| arcs[i].from == n).collect() };
    let mut visited: Vec<(String, u8)> = Vec::new();
    let mut olon_cycles: Vec<Vec<usize>> = Vec::new();

    // explicit stack DFS reproducing dfs3: (arcs to try, next index, path length, parity)
    struct Frame {
        arcs: Vec<usize>,
        next: usize,
        parity: u8,
    }
    for root in &nodes {
        visited.push((root.to_string(), 0));
        let mut path: Vec<usize> = Vec::new();
        let mut stack = vec![Frame {
            arcs: out_arcs(root),
            next: 0,
            parity: 0,
        }];
        while let Some(top) = stack.last_mut() {
            if top.next >= top.arcs.len() {
                stack.pop();
                path.pop();
                continue;
            }
            let ai = top.arcs[top.next];
            top.next += 1;
            let n = top.parity;
            let a = &arcs[ai];
            if a.from == a.to {
                if a.neg {
                    olon_cycles.push(vec![ai]);
                }
                continue;
            }
            if path.iter().any(|&p| arcs[p].from == a.to) {
                // cycle: arcs from the most recent back to the one leaving `a.to`
                let mut cyc = vec![ai];
                let mut negs = a.neg as u32;
                for &p in path.iter().rev() {
                    cyc.push(p);
                    negs += arcs[p].neg as u32;
                    if arcs[p].from == a.to {
                        break;
                    }
                }
                if negs % 2 == 1 {
                    olon_cycles.push(cyc);
                }
                continue;
            }
            let n3 = parity(n, a.neg);
            if visited.iter().any(|(v, p)| *v == a.to && *p == n3) {
                continue;
            }
            visited.push((a.to.clone(), n3));
            path.push(ai);
            let next_arcs = out_arcs(&a.to);
            stack.push(Frame {
                arcs: next_arcs,
                next: 0,
                parity: n3,
            });
        }
    }
    let mut ids: Vec<usize> = olon_cycles
        .iter()
        .flatten()
        .flat_map(|&a| arcs[a].rules.iter().copied())
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

/// The order in which the oracle sorts rule heads: standard order of its internal terms,
/// where a variable is the compound `$(Name)` ([`rule_deps_named`]). A plain variable
/// (heads from [`rule_deps`]) sorts like an unnamed `$`, after numbers, atoms and strings.
fn head_order(a: Option<&Term>, b: Option<&Term>) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    fn rank(t: &Term) -> u8 {
        match t {
            Term::Num(_) => 1,
            Term::Atom(_) => 3,
            Term::Str(_) => 4,
            Term::Var(_) => 5,
            Term::Compound(..) => 6,
        }
    }
    match (a, b) {
        (Some(a), Some(b)) => crate::justify::order_terms(a, b, &rank, &|_, _| Ordering::Equal),
        _ => Ordering::Equal,
    }
}

/// [`rule_deps`], with the head kept as the oracle sorts it: each variable becomes the
/// compound `$(Name)` of its source name (`var_names`, indexed by variable id).
pub fn rule_deps_named(
    head: Option<&Term>,
    var_names: &[std::sync::Arc<str>],
    body: &[Term],
    is_pred_goal: impl Fn(&Term) -> bool,
) -> RuleDeps {
    fn named(t: &Term, names: &[std::sync::Arc<str>]) -> Term {
        crate::stack::grow(|| match t {
            Term::Var(v) => {
                let n = names
                    .get(v.0 as usize)
                    .map(|s| s.to_string())
                    .unwrap_or_else(|| format!("_{}", v.0));
                Term::compound("$", vec![Term::atom(&n)])
            }
            Term::Compound(f, a) => {
                Term::Compound(f.clone(), a.iter().map(|x| named(x, names)).collect())
            }
            other => other.clone(),
        })
    }
    let mut d = rule_deps(head, body, is_pred_goal);
    d.head_term = head.map(|h| named(h, var_names));
    d
}

/// The dependencies of a rule (head and body literals as terms).
pub fn rule_deps(
    head: Option<&Term>,
    body: &[Term],
    is_pred_goal: impl Fn(&Term) -> bool,
) -> RuleDeps {
    let head_term = head.cloned();
    let head = head.map(|h| internal_name(h.name().unwrap_or(""), h.arity()));
    let mut goals = Vec::new();
    for g in body {
        let (neg, a) = match g {
            Term::Compound(n, a) if &**n == "not" && a.len() == 1 => (true, &a[0]),
            t => (false, t),
        };
        if is_pred_goal(a) {
            goals.push((internal_name(a.name().unwrap_or(""), a.arity()), neg));
        }
    }
    RuleDeps {
        head,
        goals,
        head_term,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The dependencies of a rule with head `h` and goals `(name, negated)`.
    pub(super) fn r(h: &str, gs: &[(&str, bool)]) -> RuleDeps {
        RuleDeps {
            head: Some(h.into()),
            goals: gs.iter().map(|(g, n)| (g.to_string(), *n)).collect(),
            head_term: None,
        }
    }

    #[test]
    fn odd_and_even_loops() {
        // p :- not q. q :- not p. r :- not r, p.
        let rules = vec![
            r("p_0", &[("q_0", true)]),
            r("q_0", &[("p_0", true)]),
            r("r_0", &[("r_0", true), ("p_0", false)]),
        ];
        assert_eq!(olon_rules(&rules), vec![2]);
        // p :- not p. p :- q. q :- not r. r :- not q.
        let rules = vec![
            r("p_0", &[("p_0", true)]),
            r("p_0", &[("q_0", false)]),
            r("q_0", &[("r_0", true)]),
            r("r_0", &[("q_0", true)]),
        ];
        assert_eq!(olon_rules(&rules), vec![0]);
        // a :- not b. b :- not c. c :- not a.
        let rules = vec![
            r("a_0", &[("b_0", true)]),
            r("b_0", &[("c_0", true)]),
            r("c_0", &[("a_0", true)]),
        ];
        assert_eq!(olon_rules(&rules), vec![0, 1, 2]);
    }

    fn rt(h: &str, head: Term, gs: &[(&str, bool)]) -> RuleDeps {
        RuleDeps {
            head_term: Some(head),
            ..r(h, gs)
        }
    }

    /// The filing quirk (random/122, random/298): a rule whose first body goal reuses an
    /// existing arc is filed under the most recently created arc.
    #[test]
    fn first_goal_on_an_existing_arc_files_the_rule_under_the_newest_arc() {
        let x = || Term::Var(crate::syntax::ast::VarId(0));
        let rx = || Term::compound("r", vec![x()]);
        // q(b) :- not r(b).  r(X) :- q(X), not p.  r(X) :- q(X).
        let rules = vec![
            rt(
                "q_1",
                Term::compound("q", vec![Term::atom("b")]),
                &[("r_1", true)],
            ),
            rt("r_1", rx(), &[("q_1", false), ("p_0", true)]),
            rt("r_1", rx(), &[("q_1", false)]),
        ];
        assert_eq!(olon_rules(&rules), vec![0, 1]);
        // s(Y) :- s(Y), not q(Y,Y).  q(X,c) :- t(X,Z).
        // t(X,X) :- not p(b,X), s(b).  t(X,X) :- not p(X,a).
        let txx = || Term::compound("t", vec![x(), x()]);
        let rules = vec![
            rt("s_1", Term::atom("s"), &[("s_1", false), ("q_2", true)]),
            rt("q_2", Term::atom("q"), &[("t_2", false)]),
            rt("t_2", txx(), &[("p_2", true), ("s_1", false)]),
            rt("t_2", txx(), &[("p_2", true)]),
        ];
        assert_eq!(olon_rules(&rules), vec![0, 1, 2, 3]);
        // a rule that reuses an arc later in its body is filed correctly (random/222):
        // q(X) :- r(c,X), not q(X).  q(X) :- p(X,X), not q(X).
        let qx = || Term::compound("q", vec![x()]);
        let rules = vec![
            rt("q_1", qx(), &[("r_2", false), ("q_1", true)]),
            rt("q_1", qx(), &[("p_2", false), ("q_1", true)]),
        ];
        assert_eq!(olon_rules(&rules), vec![0, 1]);
    }

    /// Heads sort as the oracle's terms, variables by source name: `h(X) :- a.` is taken
    /// before `h(Y) :- a, b.`, so its `a` creates the arc h→a and `h(Y)` joins it.
    #[test]
    fn heads_sort_by_variable_name() {
        use crate::syntax::ast::VarId;
        let names: Vec<std::sync::Arc<str>> = vec!["Y".into(), "X".into(), "Z".into()];
        let call = |n: &str| Term::atom(n);
        let not = |t: Term| Term::compound("not", vec![t]);
        let h = |v: u32| Term::compound("h", vec![Term::Var(VarId(v))]);
        let pred = |_: &Term| true;
        let rules = vec![
            rule_deps_named(Some(&h(0)), &names, &[call("a"), call("b")], pred),
            rule_deps_named(Some(&h(1)), &names, &[call("a")], pred),
            rule_deps_named(Some(&call("a")), &names, &[not(h(2))], pred),
        ];
        assert_eq!(olon_rules(&rules), vec![0, 1, 2]);
        // with the names swapped `h(X) :- a, b.` comes first and `h(Y) :- a.` is filed
        // under h→b, off the odd cycle
        let names: Vec<std::sync::Arc<str>> = vec!["X".into(), "Y".into(), "Z".into()];
        let rules = vec![
            rule_deps_named(Some(&h(0)), &names, &[call("a"), call("b")], pred),
            rule_deps_named(Some(&h(1)), &names, &[call("a")], pred),
            rule_deps_named(Some(&call("a")), &names, &[not(h(2))], pred),
        ];
        assert_eq!(olon_rules(&rules), vec![0, 2]);
    }
}

/// The complete variant (`--complete-olon`): every rule on an arc inside a strongly
/// connected component of the dependency graph that contains a cycle with an odd number of
/// negated arcs. Components are found with Tarjan's algorithm (iteratively); a component
/// has an odd cycle exactly when its nodes cannot be labelled with parities consistent
/// with every arc (label(to) = label(from) xor negated). Safe: it never misses an odd loop,
/// at the price of checks the oracle would not generate.
pub fn olon_rules_complete(rules: &[RuleDeps]) -> Vec<usize> {
    use std::collections::HashMap;
    let mut names: Vec<String> = Vec::new();
    let mut id: HashMap<String, usize> = HashMap::new();
    let mut node = |n: &str, names: &mut Vec<String>| -> usize {
        if let Some(&i) = id.get(n) {
            return i;
        }
        id.insert(n.to_string(), names.len());
        names.push(n.to_string());
        names.len() - 1
    };
    // arcs: (from, to, neg, rule)
    let mut arcs: Vec<(usize, usize, bool, usize)> = Vec::new();
    for (r, d) in rules.iter().enumerate() {
        let Some(h) = &d.head else { continue };
        let hi = node(h, &mut names);
        for (g, neg) in &d.goals {
            let gi = node(g, &mut names);
            arcs.push((hi, gi, *neg, r));
        }
    }
    let n = names.len();
    let mut out_arcs: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, a) in arcs.iter().enumerate() {
        out_arcs[a.0].push(i);
    }
    // iterative Tarjan
    let mut index = vec![usize::MAX; n];
    let mut low = vec![0usize; n];
    let mut on_stack = vec![false; n];
    let mut comp = vec![usize::MAX; n];
    let (mut next_index, mut ncomp) = (0usize, 0usize);
    let mut stack: Vec<usize> = Vec::new();
    for root in 0..n {
        if index[root] != usize::MAX {
            continue;
        }
        let mut call: Vec<(usize, usize)> = vec![(root, 0)];
        index[root] = next_index;
        low[root] = next_index;
        next_index += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (v, ref mut k)) = call.last_mut() {
            if *k < out_arcs[v].len() {
                let w = arcs[out_arcs[v][*k]].1;
                *k += 1;
                if index[w] == usize::MAX {
                    index[w] = next_index;
                    low[w] = next_index;
                    next_index += 1;
                    stack.push(w);
                    on_stack[w] = true;
                    call.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                call.pop();
                if let Some(&(u, _)) = call.last() {
                    low[u] = low[u].min(low[v]);
                }
                if low[v] == index[v] {
                    while let Some(w) = stack.pop() {
                        on_stack[w] = false;
                        comp[w] = ncomp;
                        if w == v {
                            break;
                        }
                    }
                    ncomp += 1;
                }
            }
        }
    }
    // parity labelling per component
    let mut label: Vec<Option<bool>> = vec![None; n];
    let mut odd = vec![false; ncomp];
    for start in 0..n {
        if label[start].is_some() {
            continue;
        }
        label[start] = Some(false);
        let mut todo = vec![start];
        while let Some(v) = todo.pop() {
            let lv = label[v].unwrap_or(false);
            for &ai in &out_arcs[v] {
                let (_, w, neg, _) = arcs[ai];
                if comp[w] != comp[v] {
                    continue;
                }
                let want = lv ^ neg;
                match label[w] {
                    None => {
                        label[w] = Some(want);
                        todo.push(w);
                    }
                    Some(l) if l != want => odd[comp[v]] = true,
                    _ => {}
                }
            }
        }
    }
    let mut ids: Vec<usize> = arcs
        .iter()
        .filter(|a| comp[a.0] == comp[a.1] && odd[comp[a.0]])
        .map(|a| a.3)
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

#[cfg(test)]
mod complete_tests {
    use super::*;

    use super::tests::r;

    #[test]
    fn finds_odd_cycles_in_components() {
        // even loop only: nothing
        let rules = vec![r("p_0", &[("q_0", true)]), r("q_0", &[("p_0", true)])];
        assert!(olon_rules_complete(&rules).is_empty());
        // p :- not p.
        assert_eq!(olon_rules_complete(&[r("p_0", &[("p_0", true)])]), vec![0]);
        // a three-cycle of negations plus an unrelated rule
        let rules = vec![
            r("a_0", &[("b_0", true)]),
            r("b_0", &[("c_0", true)]),
            r("c_0", &[("a_0", true)]),
            r("d_0", &[("a_0", false)]),
        ];
        assert_eq!(olon_rules_complete(&rules), vec![0, 1, 2]);
        // agrees with the oracle's search on test 33's program
        let rules = vec![
            r("p_0", &[("q_0", true)]),
            r("q_0", &[("p_0", true)]),
            r("r_0", &[("r_0", true), ("p_0", false)]),
        ];
        assert_eq!(olon_rules_complete(&rules), olon_rules(&rules));
    }
}
