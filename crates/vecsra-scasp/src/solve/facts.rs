//! Fast fact duals at run time (docs/scasp-engine.md §6.5 items 1 and 5, §2.3, §3.3, §4.1): the
//! rows of an outer dual `not p(X..) :- not o_p_1(X..), ..., not o_p_m(X..)` whose clause
//! dual is that of a fact with a constant first argument `c_i` (see `compile::facts` for the
//! exact shape: first clause `V1 \= c_i`, every later clause starting with `V1 = c_i`), and
//! the justification nodes of those rows.
//!
//! [`Machine::try_dual_skip`] enters the outer dual and runs its rows through
//! [`Machine::dual_rows`] (frame `FK::DualRows`), which takes the longest run of rows from
//! the current one that need not run as goals, then pushes the next row as an ordinary goal
//! followed by a new `FK::DualRows` frame for the rows after it. What a row needs depends on
//! the call's first argument *at the time the row is reached*, exactly as in the generic
//! dual:
//!
//! - bound to a constant `c` (atom or small integer): a row with another key `c_i` succeeds
//!   at its first clause with no binding, no constraint and an alternative (`V1 = c_i`)
//!   that cannot succeed: it is *skipped* (no choice point; the generic run's choice point
//!   only fails). The rows to run are those of `DualSkip::lookup(c)` (binary search).
//! - an unbound variable `V` without a CLP(Q) id: the generic row would add `V ∉ {c_i}`
//!   (`\=`, docs/scasp-engine.md §3.4: the mgu of `V` and `c_i` is `V = c_i`, attributes ignored) and leave a
//!   choice point on its second clause. The row is run *natively*: one choice point
//!   ([`Alt::DualRow`]) with the same snapshot position in the derivation, then the same
//!   exclusion added to `V` (`Heap::add_excl`, same order: row order). On backtracking,
//!   [`Machine::dual_row_second`] rebuilds what the generic run had at that choice point —
//!   the row's atom, its ancestor, its `Exit` frame, the continuation over the later rows —
//!   and resumes the row's clause list at its second clause, as `Alt::Clauses` would. The
//!   later rows then see `V = c_i` and take the first case.
//!   Once `V` has an attribute, a run's exclusions are added as one batch
//!   (`Heap::excl_defer`/`Heap::excl_merge`): the trail gets the records the one-by-one
//!   additions leave (positions computed at the merge), so every choice point and every
//!   undo sees the same sets, without a sorted insertion per row.
//! - anything else (a compound, a float, a string, a CLP(Q) variable): every remaining row
//!   runs as a goal, as the outer clause's body.
//!
//! A row whose first argument is free is run natively only when no `not o_p_i` ancestor is
//! open on the current chain (`anc_top_of`, O(1)); otherwise it runs as a goal.
//!
//! **Why the CHS checks of the rows not run as goals can change no verdict (docs/scasp-engine.md §3.3).** The
//! predicate `o_p_i` is an auxiliary clause dual: it is only ever called negated, and only
//! as row `i` of `not p` (no positive `o_p_i` clause exists, so a positive call fails
//! before any check and leaves no entry). For a native row the goal `not o_p_i(V, ..)` is
//! not ground, so rule 1 (already proved) does not apply; rules 3 and 5 only look at
//! positive `o_p_i` entries and ancestors (none exist); rule 2 looks at open `not o_p_i`
//! ancestors, and the native path requires none. So the check's verdict is `Continue` and
//! it visits no entry (its step count is 0). For a skipped row (bound first argument) the
//! argument of the first-argument skip holds: see `compile::facts`. The proved-log entries
//! of these rows are not recorded; they could only matter to rule 1 of a later identical
//! ground `not o_p_i(t)` goal, but such a goal is only called as a row of a later
//! `not p(t)` whose own check (its earlier identical entry in the proved log, or its open
//! ancestor, whose arguments are those of the rows) decides it first; and a native row's
//! entry `not o_p_i(V, ..)` carries `V ∉ {c_i}`, so it never becomes identical to a row
//! goal whose first argument is `c_i`. Ancestors of these rows are never observable: their
//! body is one builtin that runs inside the loop.
//!
//! **Trees (docs/scasp-engine.md §4.1).** The rows not run as goals leave one [`Event::DualRows`] per run,
//! `from..to`; [`row_nodes`] turns a run into one [`NodeKind::Rows`] node: the first row's
//! node (`not o_p_i(args)` with the single child `arg1 \= c_i`) and the number of rows.
//! Rows are auxiliary and their child is a `\=`, so no filtered tree (default, `--pos`,
//! JSON) shows them; the variable naming of docs/scasp-engine.md §5.4 counts each of their terms once per row
//! (`output::model`), as it would count the rows made one by one (they all carry the call's
//! arguments), so the names are the generic duals' in every filtered mode. `--long` trees
//! come from the generic duals (`long_tree`, set by the CLI and the server for `--long`).
//! After backtracking into row `r`, the event of the rows `from..r` that precede it in the
//! same run is pushed again (the snapshot was taken before it).
//!
//! **Steps.** The step counter counts frames dispatched (plus the entries visited by CHS
//! checks, `chs.rs`): one run of rows not run as goals costs the one step of its
//! `FK::DualRows` frame (the first run none: it is taken inside the outer dual's step),
//! whatever the number of rows, where the generic dual costs three steps per row (the goal,
//! its `\=`, its `Exit`). `MachineOptions::generic_duals` (`--long`) keeps the generic path.

use super::machine::{Alt, Event, FK, GRef, Machine, NONE};
use crate::compile::code::{BuiltinId, CompiledProgram, DualSkip, GoalTpl, IndexKey, PredId};
use crate::justify::{Node, NodeKind};
use crate::syntax::ast::{Number, Term};
use crate::term::{Addr, Cell, Heap};

/// The first argument of a dual call, as far as the rows care.
enum First {
    /// An atom or a small integer.
    Key(IndexKey),
    /// An unbound variable without a CLP(Q) id (dereferenced).
    Free(Addr),
    /// Anything else.
    Other,
}

fn first_arg(heap: &Heap, atom: Addr) -> First {
    let d = heap.deref(atom);
    if !matches!(heap.cell(d), Cell::Fun(_)) {
        return First::Other;
    }
    let a1 = heap.deref(d + 1);
    match heap.cell(a1) {
        Cell::Atom(s) => First::Key(IndexKey::Atom(s)),
        Cell::Int(i) => First::Key(IndexKey::Int(i)),
        Cell::Ref(_) if heap.clp_id(a1).is_none() => First::Free(a1),
        _ => First::Other,
    }
}

impl Machine {
    /// Expands dual goal `atom` of `pid` with the fast rows, continuing with `cont` (the
    /// goal's `Exit` frame). `None` when they do not apply (the caller runs the generic
    /// clauses); otherwise whether the expansion started.
    pub(crate) fn try_dual_skip(&mut self, pid: PredId, atom: Addr, cont: u32) -> Option<bool> {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let skip = prog.dual_skip(pid)?;
        match first_arg(&self.heap, atom) {
            First::Key(k) if skip.lookup(&k).len() < skip.rows as usize => {}
            // some row is skippable (else there is no index): each may run natively
            First::Free(_) => {}
            _ => return None,
        }
        let Some(env) = self.enter_clause(pid, atom, skip.clause) else {
            return Some(false);
        };
        Some(self.dual_rows(pid, atom, env, 0, cont))
    }

    /// Runs rows `from..` of the outer dual `pid` (goal `atom`, clause environment `env`),
    /// continuing with `cont` (see the module documentation).
    pub(crate) fn dual_rows(
        &mut self,
        pid: PredId,
        atom: Addr,
        env: Addr,
        from: u32,
        cont: u32,
    ) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let Some(skip) = prog.dual_skip(pid) else {
            return false;
        };
        let clause = prog.clause(skip.clause);
        let n = skip.rows;
        let mut r = from;
        let mut all_goals = false;
        match first_arg(&self.heap, atom) {
            First::Key(k) => {
                let run = skip.lookup(&k);
                let i = run.partition_point(|&x| x < from);
                r = run.get(i).copied().unwrap_or(n);
            }
            First::Free(v) => {
                // Once `v` has an attribute, the run's exclusions are added as one batch
                // (`Heap::excl_defer`, then one sorted merge): the trail and every choice
                // point see what the additions one by one leave, without a sorted insertion
                // (a binary search and a shift of the set) per row.
                let mut seen = std::mem::take(&mut self.batch_seen);
                seen.clear();
                let mut joined = std::mem::take(&mut self.batch_vals);
                joined.clear();
                while r < n {
                    let Some(key) = &skip.row_key[r as usize] else {
                        break;
                    };
                    let GoalTpl::Not(rp, _) = &clause.body[r as usize] else {
                        break;
                    };
                    let rpred = prog.pred(*rp);
                    if self.anc_top_of(rpred.fun) != NONE {
                        break;
                    }
                    let (cell, ckey) = match key {
                        IndexKey::Atom(s) => (Cell::Atom(*s), (false, u64::from(s.0))),
                        IndexKey::Int(i) => {
                            (self.heap.num_cell(&Number::Int(*i)), (true, *i as u64))
                        }
                        _ => break,
                    };
                    if rpred.clauses.len() > 1 {
                        self.push_choice(
                            Alt::DualRow {
                                pid,
                                atom,
                                env,
                                row: r,
                                from,
                                cont,
                            },
                            cont,
                        );
                    }
                    let c = self.heap.push(cell);
                    if self.heap.has_attr(v) {
                        if let Some(t) = self.heap.excl_defer(&prog.symbols, v, c, ckey, &mut seen)
                        {
                            joined.push((r, c, t));
                        }
                    } else {
                        self.heap.add_excl(&prog.symbols, v, c);
                    }
                    r += 1;
                }
                if !joined.is_empty() {
                    let order = self.batch_order(pid, skip, &joined);
                    let batch: Vec<(Addr, u32)> = joined.iter().map(|&(_, c, t)| (c, t)).collect();
                    self.heap.excl_merge(&prog.symbols, v, &batch, &order);
                }
                self.batch_seen = seen;
                self.batch_vals = joined;
            }
            First::Other => all_goals = true,
        }
        if r > from {
            self.events.push(Event::DualRows { pid, from, to: r });
        }
        if r >= n {
            self.cur = cont;
            return true;
        }
        let mut next = cont;
        if all_goals {
            for g in clause.body[r as usize..].iter().rev() {
                next = self.push_frame(
                    FK::Goal {
                        g: GRef::new(g),
                        env,
                        nvars: clause.nvars,
                    },
                    next,
                );
            }
        } else {
            if r + 1 < n {
                next = self.push_frame(
                    FK::DualRows {
                        pid,
                        atom,
                        env,
                        from: r + 1,
                    },
                    next,
                );
            }
            next = self.push_frame(
                FK::Goal {
                    g: GRef::new(&clause.body[r as usize]),
                    env,
                    nvars: clause.nvars,
                },
                next,
            );
        }
        self.cur = next;
        true
    }

    /// The indices of `joined` (row, key cell, trail record; rows in order, distinct keys)
    /// in standard order of their keys: sorted directly when few, else through the rows of
    /// `pid` sorted once per machine by key ([`Machine::row_order`]).
    fn batch_order(
        &mut self,
        pid: PredId,
        skip: &DualSkip,
        joined: &[(u32, Addr, u32)],
    ) -> Vec<u32> {
        if joined.len() < 64 {
            // SAFETY: used only inside this method, while `self` (which owns the program) lives.
            let syms = &unsafe { self.program() }.symbols;
            let mut v: Vec<u32> = (0..joined.len() as u32).collect();
            v.sort_by(|&a, &b| {
                self.heap
                    .compare(syms, joined[a as usize].1, joined[b as usize].1)
            });
            return v;
        }
        let order = self.row_order(pid, skip);
        let mut at = vec![NONE; skip.rows as usize];
        for (k, &(r, _, _)) in joined.iter().enumerate() {
            at[r as usize] = k as u32;
        }
        order
            .iter()
            .filter_map(|&r| match at[r as usize] {
                NONE => None,
                k => Some(k),
            })
            .collect()
    }

    /// The rows of the outer dual `pid` with an atom or small-integer key, in standard
    /// order of their keys (ties in row order), computed once per machine.
    fn row_order(&mut self, pid: PredId, skip: &DualSkip) -> std::sync::Arc<[u32]> {
        if let Some(o) = self.row_orders.get(&pid) {
            return o.clone();
        }
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let syms = &unsafe { self.program() }.symbols;
        let mut rows: Vec<u32> = (0..skip.rows)
            .filter(|&r| {
                matches!(
                    skip.row_key[r as usize],
                    Some(IndexKey::Atom(_) | IndexKey::Int(_))
                )
            })
            .collect();
        let key = |r: u32| skip.row_key[r as usize].as_ref();
        rows.sort_by(|&a, &b| match (key(a), key(b)) {
            (Some(IndexKey::Int(x)), Some(IndexKey::Int(y))) => x.cmp(y),
            (Some(IndexKey::Int(_)), _) => std::cmp::Ordering::Less,
            (_, Some(IndexKey::Int(_))) => std::cmp::Ordering::Greater,
            (Some(IndexKey::Atom(x)), Some(IndexKey::Atom(y))) => syms.name(*x).cmp(syms.name(*y)),
            _ => std::cmp::Ordering::Equal,
        });
        let o: std::sync::Arc<[u32]> = rows.into();
        self.row_orders.insert(pid, o.clone());
        o
    }

    /// Backtracking into the second clause of natively run row `row` (see
    /// [`Alt::DualRow`]): the state the generic row had at its choice point, then its
    /// clauses from the second.
    pub(crate) fn dual_row_second(
        &mut self,
        pid: PredId,
        atom: Addr,
        env: Addr,
        row: u32,
        from: u32,
        cont: u32,
    ) -> bool {
        // SAFETY: used only inside this method, while `self` (which owns the program) lives.
        let prog = unsafe { self.program() };
        let Some(skip) = prog.dual_skip(pid) else {
            return false;
        };
        let clause = prog.clause(skip.clause);
        let GoalTpl::Not(rp, args) = &clause.body[row as usize] else {
            return false;
        };
        if row > from {
            self.events.push(Event::DualRows { pid, from, to: row });
        }
        let mut rest = cont;
        if row + 1 < skip.rows {
            rest = self.push_frame(
                FK::DualRows {
                    pid,
                    atom,
                    env,
                    from: row + 1,
                },
                rest,
            );
        }
        let ratom = self.build_atom(*rp, args, env);
        let fun = prog.pred(*rp).fun;
        let anc = self.push_anc(ratom, fun, true, *rp);
        let exit = self.push_frame(FK::Exit { anc }, rest);
        let list = self.clause_list(*rp, ratom);
        self.try_clauses(*rp, ratom, list, 1, exit)
    }
}

/// The term of a skip key (an atom or a small integer).
fn key_term(prog: &CompiledProgram, k: &IndexKey) -> Option<Term> {
    match k {
        IndexKey::Atom(s) => Some(Term::Atom(prog.symbols.name_arc(*s).clone())),
        IndexKey::Int(i) => Some(Term::Num(Number::Int(*i))),
        _ => None,
    }
}

/// The node of row `row` of `skip` that succeeded at its first clause, under the dual node
/// `parent` (`not p(args)`): `not o_p_i(args)` with the single child `arg1 \= c_i`, as the
/// generic run records it (`c_i` is the row's key, so a lazily generated row stays
/// ungenerated).
fn skipped_row_node(
    prog: &CompiledProgram,
    skip: &DualSkip,
    row: u32,
    parent: &Node,
    ne: &std::sync::Arc<str>,
) -> Option<Node> {
    let outer = prog.clause(skip.clause);
    let GoalTpl::Not(rpid, _) = outer.body.get(row as usize)? else {
        return None;
    };
    let rp = prog.pred(*rpid);
    let key = skip.row_key.get(row as usize)?.as_ref()?;
    let Term::Compound(_, args) = &parent.term else {
        return None;
    };
    let name = prog.symbols.name_arc(prog.symbols.fun(rp.fun).sym).clone();
    let diseq = Term::Compound(
        ne.clone(),
        vec![args.first()?.clone(), key_term(prog, key)?],
    );
    Some(Node {
        kind: NodeKind::Goal,
        neg: true,
        term: Term::Compound(name, args.clone()),
        pred: Some(*rpid),
        origin: None,
        aux: rp.auxiliary,
        global: false,
        nmr: false,
        children: vec![Node::plain(NodeKind::Builtin(BuiltinId::NotUnify), diseq)],
    })
}

/// The nodes of rows `from..to` of the outer dual `pid` recorded by [`Event::DualRows`]
/// under its node `parent`: one [`NodeKind::Rows`] node standing for all of them (the first
/// row, with the count), or none.
pub fn row_nodes(
    prog: &CompiledProgram,
    pid: PredId,
    from: u32,
    to: u32,
    parent: &Node,
) -> Vec<Node> {
    let Some(skip) = prog.dual_skip(pid) else {
        return Vec::new();
    };
    let ne: std::sync::Arc<str> = std::sync::Arc::from(BuiltinId::NotUnify.name());
    // the rows that make a node: those skippable on an atom or an integer (every row is a
    // `not o_p_i(..)` goal, `compile::facts::dual_skip`), under a parent with arguments
    let to = to.min(skip.rows);
    if from >= to || !matches!(&parent.term, Term::Compound(_, a) if !a.is_empty()) {
        return Vec::new();
    }
    let k = skip.named[to as usize] - skip.named[from as usize];
    if k == 0 {
        return Vec::new();
    }
    // the first such row: the named count steps up after it
    let base = skip.named[from as usize];
    let j = skip.named[from as usize..=to as usize].partition_point(|&c| c == base);
    let first = from + j as u32 - 1;
    match skipped_row_node(prog, skip, first, parent, &ne) {
        Some(mut n) => {
            n.kind = NodeKind::Rows(k);
            vec![n]
        }
        None => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use crate::api::{Engine, EngineOptions, QueryLimits};
    use crate::output::tree::TreeMode;

    /// Everything an answer prints in the default modes for `query` on `src`, with the fast
    /// duals (`long_tree == false`) or the generic ones; plus the steps. (`--long` trees are
    /// made from the generic duals: a run of native rows is one `NodeKind::Rows` node.)
    fn run(src: &str, query: &str, long_tree: bool) -> (Vec<String>, u64) {
        let prog = Engine::new(EngineOptions::default())
            .load_str("t.pl", src, &[])
            .expect("load");
        let mut it = prog
            .session()
            .query(
                query,
                QueryLimits {
                    long_tree,
                    max_answers: Some(25),
                    ..Default::default()
                },
            )
            .expect("query");
        let mut out = Vec::new();
        for a in it.by_ref() {
            let a = a.expect("no limit");
            let names: Vec<String> = a.data.query_vars.iter().map(|(n, _)| n.clone()).collect();
            for n in names {
                out.push(format!("{n} = {}", a.binding_text(&n)));
            }
            out.push(a.model_text().join(" "));
            out.push(a.tree_text(TreeMode::Mid));
            out.push(a.tree_text(TreeMode::Pos));
            out.push(a.to_json(true).to_string());
        }
        (out, it.steps())
    }

    const FACTS: &str = "p(a, b). p(c, d). p(a, e). p(X, f). p(1, g). p(b, b).\n\
                         q(Y) :- not p(a, Y).\nr(X) :- not p(X, b).\n";

    #[track_caller]
    fn same(query: &str) -> (u64, u64) {
        let (fast, sf) = run(FACTS, query, false);
        let (generic, sg) = run(FACTS, query, true);
        assert_eq!(fast, generic, "{query}");
        assert!(!fast.is_empty(), "{query}: no answer");
        (sf, sg)
    }

    #[test]
    fn skipped_rows_leave_constraints_and_trees_unchanged() {
        // first argument bound: rows p(c,_), p(1,_), p(b,_) are skipped
        let (sf, sg) = same("not p(a, Y)");
        assert!(sf < sg, "the skip saves steps ({sf} vs {sg})");
        let (fast, _) = run(FACTS, "not p(a, Y)", false);
        assert_eq!(fast[0], "Y = Y | {Y ∉ [b,e,f]}");
        // first argument unbound: the rows run natively, constraints in clause order
        let (sf, sg) = same("r(X)");
        assert!(sf < sg, "the native rows save steps ({sf} vs {sg})");
        let (fast, _) = run(FACTS, "r(X)", false);
        assert_eq!(fast[0], "X = X | {X ∉ [1,a,b,c]}");
        // a skipped row sits between rows that run; the variable of the call is shared
        same("q(Y), Y \\= g");
        same("not p(1, Y)");
        same("not p(zz, Y)");
        same("not p(b, Y)");
        // ground calls take the probe
        let (fast, _) = run(FACTS, "not p(c, e)", false);
        let (generic, _) = run(FACTS, "not p(c, e)", true);
        assert_eq!(fast[0], generic[0]);
        assert_eq!(fast[1], generic[1]);
    }

    #[test]
    fn free_first_arguments_backtrack_into_second_clauses_like_the_generic_dual() {
        // every answer (the second clauses bind X and go on with the later rows)
        for q in [
            "r(X)",
            "not p(X, Y)",
            "not p(X, b), X \\= c",
            "not p(X, g), X = b",
            "not p(X, b), not p(X, d)",
            "q(Y), not p(Y, b)",
            "not p(X, e)",
            "X \\= a, not p(X, b)",
            "not p(X, b), X = zz",
        ] {
            let (sf, sg) = same(q);
            assert!(sf <= sg, "{q}: {sf} vs {sg}");
        }
        let (fast, _) = run(FACTS, "not p(X, Y)", false);
        // X free and constrained by every row with a constant first argument, in row order
        assert_eq!(fast[0], "X = X | {X ∉ [1,a,b,c]}");
        // more than one answer: the second clauses were resumed
        let (all, _) = run(FACTS, "r(X)", false);
        assert!(all.len() > 6, "{all:?}");
    }

    #[test]
    fn rule_rows_with_open_ancestors_run_as_goals() {
        // rows of rules with a constant first argument: their second clauses call user
        // goals, which call the same dual with a free first argument under an open row
        let src = "s(a) :- not s(b).\ns(b) :- not s(a).\ns(c).\n\
                   u(X) :- not s(X).\nw(a) :- not w2(Y), Y \\= b.\nw(b).\n\
                   w2(Y) :- not w(Y).\n";
        for q in ["u(X)", "not s(X)", "not w(X)"] {
            let (fast, _) = run(src, q, false);
            let (generic, _) = run(src, q, true);
            assert_eq!(fast, generic, "{q}");
        }
    }

    /// Long runs of native rows (more than the 64 sorted directly) on a variable that
    /// already has exclusions are added as one batch: the same sets, the same answers on
    /// backtracking into the rows' second clauses, and the same trees as the generic duals.
    #[test]
    fn batched_exclusions_answer_like_the_generic_duals() {
        let mut src = String::new();
        // atoms and integers, in an order that is not the standard order, one key twice
        for i in 0..90u32 {
            let k = (i * 37) % 90;
            if k % 3 == 0 {
                src.push_str(&format!("s({k}, v).\n"));
            } else {
                src.push_str(&format!("s(k{k}, v).\n"));
            }
        }
        src.push_str("s(k7, w).\nt(X) :- X \\= k1, not s(X, v).\n");
        for q in [
            "not s(X, v)",
            "X \\= k5, X \\= 3, not s(X, v)",
            "t(X)",
            "t(X), X = zz",
            "X \\= zz, not s(X, V)",
            "X \\= k2, not s(X, w), X = k8",
        ] {
            let (fast, sf) = run(&src, q, false);
            let (generic, sg) = run(&src, q, true);
            assert_eq!(fast, generic, "{q}");
            assert!(!fast.is_empty(), "{q}: no answer");
            assert!(sf <= sg, "{q}: {sf} vs {sg}");
        }
        let (fast, _) = run(&src, "X \\= k5, not s(X, v)", false);
        assert!(fast[0].starts_with("X = X | {X ∉ [0,3,6,"), "{}", fast[0]);
    }

    #[test]
    fn integer_and_atom_keys_do_not_mix() {
        let src = "s(1, x). s(a, y). s(2.0, z).\n";
        for q in [
            "not s(1, V)",
            "not s(a, V)",
            "not s(2, V)",
            "not s(b, V)",
            "not s(W, V)",
            "not s(W, z)",
        ] {
            let (fast, _) = run(src, q, false);
            let (generic, _) = run(src, q, true);
            assert_eq!(fast, generic, "{q}");
        }
        let (fast, _) = run(src, "not s(2, V)", false);
        // 2 and 2.0 do not unify: no row constrains V
        assert_eq!(fast[0], "V = V");
    }
}
