//! Justifications and answers (docs/scasp-engine.md §4.1, §3.10): after the machine found an
//! answer, the event log becomes the unfiltered justification tree, the partial model is
//! derived from it, and everything is copied out of the heap into owned terms
//! ([`OwnedAnswer`]) that outlive the machine. Filtering for printing is in
//! `output::tree` (docs/scasp-engine.md §4.2).

use crate::compile::code::{
    BuiltinId, CompiledProgram, GoalTpl, Polarity, PredId, PredKind, TermTpl,
};
use crate::solve::machine::{Event, LeafKind, LimitReason, Machine};
use crate::syntax::ast::{SrcPos, Term, VarId};
use crate::term::{Addr, Cell};
use std::cmp::Ordering;
use std::sync::Arc;

/// What a tree node stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NodeKind {
    /// The root `query`.
    Query,
    /// A user goal expanded by a clause.
    Goal,
    /// `chs(G)`.
    Chs,
    /// `proved(G)`.
    Proved,
    /// `assume(G)` (with `--assume`).
    #[allow(dead_code, reason = "no node is recorded with it yet; the printers and the server encode the mark")]
    Assume,
    /// The negation of an undefined predicate (a leaf).
    Undefined,
    /// A builtin.
    Builtin(BuiltinId),
    /// A forall.
    Forall,
    /// A findall.
    Findall,
    /// `k` rows of a fact dual that ran natively (`solve::facts`), each a `not o_p_i(args)`
    /// node with the single child `arg1 \= c_i`: the node is the first of them (and its
    /// child). Rows are auxiliary, so no filtered tree shows them; only the variable naming
    /// of docs/scasp-engine.md §5.4 counts them, `k` times (`output::model`). (`--long` trees run the generic
    /// duals, which have no such rows.)
    Rows(u32),
}

/// A node of the justification tree.
#[derive(Clone, Debug)]
pub struct Node {
    /// Kind.
    pub kind: NodeKind,
    /// For goals and markers: true for `not A`.
    pub neg: bool,
    /// The atom (raw predicate name, e.g. `'-p'(a)`), or the builtin / forall term.
    pub term: Term,
    /// The predicate (goals and markers).
    pub pred: Option<PredId>,
    /// Source of the user clause that expanded it.
    pub origin: Option<SrcPos>,
    /// True when the predicate is auxiliary (`o_...`).
    pub aux: bool,
    /// True when the goal is a global constraint (`not o_chk_i`) or `o_nmr_check`.
    pub global: bool,
    /// True for `o_nmr_check`.
    pub nmr: bool,
    /// Children in order.
    pub children: Vec<Node>,
}

impl Node {
    /// A leaf of `kind` for `term` that is no goal of a predicate (the root, a builtin, a
    /// forall, a findall): positive, of no predicate or clause, not auxiliary.
    pub(crate) fn plain(kind: NodeKind, term: Term) -> Node {
        Node {
            kind,
            neg: false,
            term,
            pred: None,
            origin: None,
            aux: false,
            global: false,
            nmr: false,
            children: Vec::new(),
        }
    }
}

/// Drops deep trees without recursion (a proof a hundred thousand goals deep is a chain
/// of that many nodes): the children move onto a work list first.
impl Drop for Node {
    fn drop(&mut self) {
        if self.children.iter().all(|c| c.children.is_empty()) {
            return;
        }
        let mut work: Vec<Node> = std::mem::take(&mut self.children);
        while let Some(mut n) = work.pop() {
            work.append(&mut n.children);
        }
    }
}

/// A literal of the partial model.
#[derive(Clone, Debug, PartialEq)]
pub struct Literal {
    /// `not`.
    pub neg: bool,
    /// Classical negation (`-p`).
    pub classical: bool,
    /// The underlying atom (for `-p(a)`: `p(a)`).
    pub atom: Term,
}

/// Constraints of one answer variable.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VarInfo {
    /// The query variable name, when it is one.
    pub query_name: Option<String>,
    /// Exclusion set (ground terms, standard order).
    pub excl: Vec<Term>,
    /// CLP(Q) constraints as `(operator, other side)` pairs on this variable, in print
    /// order (`X #> 3` is `("#>", 3)`).
    pub clp: Vec<(String, Term)>,
    /// The connected group of CLP(Q) variables it belongs to (the smallest store id of the
    /// group), `None` when it takes part in no constraint. Text output uses it for the
    /// oracle's printing quirk (`constraints::clpq` module doc, [`crate::output::model::Names`]).
    pub clp_group: Option<u32>,
}

/// An answer copied out of the heap: terms share one variable numbering (`VarId` indexes
/// [`OwnedAnswer::vars`]).
#[derive(Clone, Debug)]
pub struct OwnedAnswer {
    /// Query variables that are bound or constrained, in print order (sorted by name for a
    /// file query, source order for `--query`).
    pub bindings: Vec<(String, Term)>,
    /// Every named query variable with its value, in the same order (JSON lists them all).
    pub query_vars: Vec<(String, Term)>,
    /// The partial model, canonical (docs/scasp-engine.md §3.10).
    pub model: Vec<Literal>,
    /// The unfiltered justification tree (root `query`).
    pub tree: Node,
    /// The variables.
    pub vars: Vec<VarInfo>,
}

impl Literal {
}

/// The rank of a term's type in the standard order: variables, numbers, atoms, strings,
/// compounds.
pub(crate) fn standard_rank(t: &Term) -> u8 {
    match t {
        Term::Var(_) => 0,
        Term::Num(_) => 1,
        Term::Atom(_) => 3,
        Term::Str(_) => 4,
        Term::Compound(..) => 5,
    }
}

/// Standard order of owned terms; variables compare by `var_key`.
pub fn compare_terms(a: &Term, b: &Term, var_key: &dyn Fn(VarId) -> u32) -> Ordering {
    order_terms(a, b, &standard_rank, &|a, b| match (a, b) {
        (Term::Var(x), Term::Var(y)) => var_key(*x).cmp(&var_key(*y)),
        (Term::Str(x), Term::Str(y)) => x.cmp(y),
        _ => Ordering::Equal,
    })
}

/// An order of owned terms in the shape of the standard order: by `rank` of the type first,
/// numbers by value, atoms by name, compounds by arity, name, then arguments left to
/// right; two other terms of the same rank (variables, strings) by `other`.
pub(crate) fn order_terms(
    a: &Term,
    b: &Term,
    rank: &dyn Fn(&Term) -> u8,
    other: &dyn Fn(&Term, &Term) -> Ordering,
) -> Ordering {
    crate::stack::grow(|| {
        let (ra, rb) = (rank(a), rank(b));
        if ra != rb {
            return ra.cmp(&rb);
        }
        match (a, b) {
            (Term::Num(x), Term::Num(y)) => crate::arith::standard_order(x, y),
            (Term::Atom(x), Term::Atom(y)) => x.cmp(y),
            (Term::Compound(f, xs), Term::Compound(g, ys)) => xs
                .len()
                .cmp(&ys.len())
                .then_with(|| f.cmp(g))
                .then_with(|| {
                    for (x, y) in xs.iter().zip(ys) {
                        let o = order_terms(x, y, rank, other);
                        if o != Ordering::Equal {
                            return o;
                        }
                    }
                    Ordering::Equal
                }),
            _ => other(a, b),
        }
    })
}

/// Strips the classical-negation prefix of a predicate name: `'-p'` → `p`.
pub fn classical_name(name: &str) -> Option<&str> {
    if name.len() > 1 && name.starts_with('-') {
        Some(&name[1..])
    } else {
        None
    }
}

/// Bytes one node of a term copied into an answer is counted as, besides its text
/// ([`text_bytes`]): the owned [`Term`] and its slot in the argument vector of its parent,
/// with the allocator's rounding.
const TERM_NODE_BYTES: u64 = std::mem::size_of::<Term>() as u64 + 16;

/// Bytes one node of the justification tree is counted as (the [`Node`], its slot in its
/// parent's children and allocator rounding), besides its term.
const TREE_NODE_BYTES: u64 = std::mem::size_of::<Node>() as u64 + 16;

/// The bytes the printers write for an atom, string or functor name: the name, quotes and
/// the escapes of a few characters, and the brackets or comma around it.
fn text_bytes(name: &str) -> u64 {
    name.len() as u64 + name.len() as u64 / 4 + 4
}

/// The bytes counted for a number (its digits and its owned copy).
fn num_bytes(n: &crate::syntax::ast::Number) -> u64 {
    24 + crate::arith::number_bits(n) / 3
}

/// What the owned copy of the heap term at `a` costs ([`TERM_NODE_BYTES`] a node plus its
/// text), or `None` as soon as it passes `cap`. The walk visits at most about
/// `cap / TERM_NODE_BYTES` nodes, so a term whose copy would be huge (a deep chain, or a
/// heap graph whose tree is exponential) is refused before anything is copied.
fn heap_term_cost(m: &Machine, syms: &crate::symbols::Interner, a: Addr, cap: u64) -> Option<u64> {
    let heap = &m.heap;
    let mut cost = 0u64;
    let mut todo = vec![a];
    while let Some(a) = todo.pop() {
        let a = heap.deref(a);
        cost += TERM_NODE_BYTES;
        cost += match heap.cells[a as usize] {
            Cell::Ref(_) => 6,
            Cell::Atom(s) => text_bytes(syms.name(s)),
            Cell::Int(_) | Cell::Float(_) => 24,
            Cell::Num(i) => num_bytes(&heap.nums[i as usize]),
            Cell::Str(i) => text_bytes(&heap.strs[i as usize]),
            Cell::Fun(f) => {
                let fu = syms.fun(f);
                todo.extend((0..fu.arity).map(|i| a + 1 + i));
                text_bytes(syms.name(fu.sym))
            }
            Cell::Ptr(h) => {
                cost -= TERM_NODE_BYTES;
                todo.push(h);
                0
            }
        };
        if cost > cap {
            return None;
        }
    }
    Some(cost)
}

/// What another owned copy of `t` costs (as [`heap_term_cost`] counts), or `None` past `cap`.
fn term_cost(t: &Term, cap: u64) -> Option<u64> {
    let mut cost = 0u64;
    let mut todo = vec![t];
    while let Some(t) = todo.pop() {
        cost += TERM_NODE_BYTES;
        cost += match t {
            Term::Var(_) => 6,
            Term::Atom(s) | Term::Str(s) => text_bytes(s),
            Term::Num(n) => num_bytes(n),
            Term::Compound(f, args) => {
                todo.extend(args.iter());
                text_bytes(f)
            }
        };
        if cost > cap {
            return None;
        }
    }
    Some(cost)
}

/// The memory an answer may take: what is left of `bytes` (`None`: no bound) once
/// [`charge`](AnswerBudget::charge) has counted its parts.
struct AnswerBudget {
    left: u64,
    over: bool,
}

impl AnswerBudget {
    /// Takes `cost` bytes (`None`: more than is left); false, and the budget is over, when
    /// they are not there.
    fn charge(&mut self, cost: Option<u64>) -> bool {
        match cost {
            Some(c) if !self.over && c <= self.left => {
                self.left -= c;
                true
            }
            _ => {
                self.over = true;
                false
            }
        }
    }
}

struct Builder<'a> {
    m: &'a Machine,
    prog: &'a CompiledProgram,
    vars: crate::term::VarIndex,
    budget: AnswerBudget,
}

impl Builder<'_> {
    /// The owned copy of the heap term at `a`, counted against the answer's budget; past
    /// the budget, the atom `'...'` (the answer is then refused, see [`try_build_answer`]).
    fn term(&mut self, a: Addr) -> Term {
        let cost = if self.budget.over {
            None
        } else {
            heap_term_cost(self.m, &self.prog.symbols, a, self.budget.left)
        };
        if !self.budget.charge(cost) {
            return Term::atom("...");
        }
        self.m.heap.to_term(&self.prog.symbols, a, &mut self.vars)
    }

    /// Counts another copy of `t` against the budget.
    fn charge_copy(&mut self, t: &Term) -> bool {
        let cost = if self.budget.over {
            None
        } else {
            term_cost(t, self.budget.left)
        };
        self.budget.charge(cost)
    }

    fn goal_node(&mut self, kind: NodeKind, pid: PredId, atom: Addr) -> Node {
        let pred = self.prog.pred(pid);
        let neg = pred.polarity == Polarity::Neg;
        let term = self.term(atom);
        let chk = matches!(pred.kind, PredKind::Chk(_));
        let nmr = matches!(pred.kind, PredKind::NmrCheck) || pid == self.prog.nmr_check;
        Node {
            kind,
            neg,
            term,
            pred: Some(pid),
            origin: None,
            aux: pred.auxiliary,
            global: (chk && neg) || nmr,
            nmr,
            children: Vec::new(),
        }
    }

    fn builtin_term(&mut self, b: BuiltinId, args: &[Addr]) -> Term {
        let args: Vec<Term> = args.iter().map(|&a| self.term(a)).collect();
        let t = Term::compound(b.name(), args);
        if b.is_negated() {
            Term::Compound(Arc::from("not"), vec![t])
        } else {
            t
        }
    }

    fn tree(&mut self) -> Node {
        let mut stack: Vec<Node> = vec![Node::plain(NodeKind::Query, Term::atom("query"))];
        for ev in &self.m.events {
            // a node and its line of the printed tree, indented 3 spaces a level
            let line = TREE_NODE_BYTES + 3 * stack.len() as u64;
            if !matches!(ev, Event::Exit) && !self.budget.charge(Some(line)) {
                break;
            }
            match *ev {
                Event::Enter { pid, atom, clause } => {
                    let mut n = self.goal_node(NodeKind::Goal, pid, atom);
                    let c = self.prog.clause(clause);
                    // positive clauses (user rules and the rules an abducible directive
                    // generates) carry their source; duals do not
                    if self.prog.pred(pid).polarity == Polarity::Pos {
                        n.origin = c.origin.pos.clone();
                    }
                    stack.push(n);
                }
                Event::Exit => {
                    if stack.len() > 1 {
                        let n = stack.pop().expect("node");
                        stack.last_mut().expect("parent").children.push(n);
                    }
                }
                Event::DualRows { pid, from, to } => {
                    let parent = stack.last_mut().expect("dual node");
                    let rows = crate::solve::facts::row_nodes(self.prog, pid, from, to, parent);
                    parent.children.extend(rows);
                }
                Event::Leaf { kind, pid, atom } => {
                    let k = match kind {
                        LeafKind::Chs => NodeKind::Chs,
                        LeafKind::Proved => NodeKind::Proved,
                        LeafKind::Undefined => NodeKind::Undefined,
                    };
                    let n = self.goal_node(k, pid, atom);
                    stack.last_mut().expect("parent").children.push(n);
                }
                Event::Builtin { b, args, n } => {
                    let t = self.builtin_term(b, &args[..n as usize]);
                    stack
                        .last_mut()
                        .expect("parent")
                        .children
                        .push(Node::plain(NodeKind::Builtin(b), t));
                }
                Event::ForallEnter { ctx } => {
                    let t = self.forall_term(ctx);
                    stack.push(Node::plain(NodeKind::Forall, t));
                }
                Event::FindallEnter { .. } => {
                    stack.push(Node::plain(NodeKind::Findall, Term::atom("findall")));
                }
            }
        }
        while stack.len() > 1 {
            let n = stack.pop().expect("node");
            stack.last_mut().expect("parent").children.push(n);
        }
        stack.pop().expect("root")
    }

    /// The forall goal as the oracle pushes it on its stack: `forall(X1, forall(X2, G))`
    /// with the original (never bound) forall variables and the body instantiated in the
    /// goal's environment. Each forall variable occurs twice in it, so docs/scasp-engine.md §5.4 names it.
    fn forall_term(&mut self, ctx: u32) -> Term {
        let c = &self.m.fctx_ref()[ctx as usize];
        let (env, body, outer) = (c.env, c.body, c.vars_outer.clone());
        let vars: Vec<Term> = outer
            .iter()
            .map(|s| {
                self.term(env + s)
            })
            .collect();
        // SAFETY: `body` is the body of a forall context of `self.m`, a template of the
        // program that machine holds; the machine is borrowed for the builder's life.
        let mut t = self.goal_tpl_term(unsafe { body.get() }, env);
        for v in vars.into_iter().rev() {
            t = Term::Compound(Arc::from("forall"), vec![v, t]);
        }
        t
    }

    fn tpl_term(&mut self, t: &TermTpl, env: Addr) -> Term {
        crate::stack::grow(|| match t {
            TermTpl::Var(s) => self.term(env + s.0),
            TermTpl::Atom(s) => Term::Atom(self.prog.symbols.name_arc(*s).clone()),
            TermTpl::Num(n) => Term::Num(n.clone()),
            TermTpl::Str(s) => Term::Str(s.clone()),
            TermTpl::Compound(f, args) => {
                let name = self
                    .prog
                    .symbols
                    .name_arc(self.prog.symbols.fun(*f).sym)
                    .clone();
                let args = args.iter().map(|a| self.tpl_term(a, env)).collect();
                Term::Compound(name, args)
            }
        })
    }

    fn atom_tpl_term(&mut self, pid: PredId, args: &[TermTpl], env: Addr) -> Term {
        let name = self
            .prog
            .symbols
            .fun_name(self.prog.pred(pid).fun)
            .to_string();
        if args.is_empty() {
            return Term::atom(&name);
        }
        let args = args.iter().map(|a| self.tpl_term(a, env)).collect();
        Term::Compound(Arc::from(name.as_str()), args)
    }

    /// A body goal template as a term (`not p(..)` as `not(p(..))`, raw names).
    fn goal_tpl_term(&mut self, g: &GoalTpl, env: Addr) -> Term {
        crate::stack::grow(|| match g {
            GoalTpl::Call(pid, args) => self.atom_tpl_term(*pid, args, env),
            GoalTpl::Not(pid, args) => {
                let a = self.atom_tpl_term(*pid, args, env);
                Term::Compound(Arc::from("not"), vec![a])
            }
            GoalTpl::Builtin(b, args) => {
                let args: Vec<Term> = args.iter().map(|a| self.tpl_term(a, env)).collect();
                let t = if args.is_empty() {
                    Term::atom(b.name())
                } else {
                    Term::compound(b.name(), args)
                };
                if b.is_negated() {
                    Term::Compound(Arc::from("not"), vec![t])
                } else {
                    t
                }
            }
            GoalTpl::Forall(vs, b) => {
                let vars: Vec<Term> = vs
                    .iter()
                    .map(|s| self.term(env + s.0))
                    .collect();
                let mut t = self.goal_tpl_term(b, env);
                for v in vars.into_iter().rev() {
                    t = Term::Compound(Arc::from("forall"), vec![v, t]);
                }
                t
            }
            GoalTpl::Findall(tp, b, l) => {
                let tp = self.tpl_term(tp, env);
                let b = self.goal_tpl_term(b, env);
                let l = self.tpl_term(l, env);
                Term::Compound(Arc::from("findall"), vec![tp, b, l])
            }
            GoalTpl::Conj(gs) => {
                let mut it = gs.iter().rev();
                let mut t = match it.next() {
                    Some(g) => self.goal_tpl_term(g, env),
                    None => Term::atom("true"),
                };
                for g in it {
                    let h = self.goal_tpl_term(g, env);
                    t = Term::Compound(Arc::from(","), vec![h, t]);
                }
                t
            }
        })
    }
}

/// Builds the owned answer of the machine's current state (call right after
/// [`Machine::next_answer`] returned `Answer`), with no bound on its size (the drivers use
/// [`try_build_answer`]).
#[cfg(any(test, feature = "bench-internals"))]
pub fn build_answer(m: &Machine) -> OwnedAnswer {
    match try_build_answer(m, None) {
        Ok((a, _)) => a,
        Err(_) => unreachable!("an answer without a bound is always built"),
    }
}

/// Bytes a cell of the heap counts as against [`crate::solve::Limits::max_cells`].
const CELL_BYTES: u64 = 16;

/// What the memory bound of `m` ([`crate::solve::Limits::max_cells`], 16 bytes a cell)
/// leaves for its answer once its heap is counted, in bytes; `None` without a bound. The
/// owned answer ([`try_build_answer`]) and the text printed from it are what grows with
/// the query after solving: a derivation of `n` literals of growing size has a model and
/// a tree of `n²/2` term nodes over a heap of `n` cells.
pub fn answer_bytes_left(m: &Machine) -> Option<u64> {
    let mc = m.opts.limits.max_cells?;
    let used = (m.heap.cells.len() as u64)
        .saturating_mul(CELL_BYTES)
        .saturating_add(m.heap.num_bits() / 8);
    Some((mc as u64).saturating_mul(CELL_BYTES).saturating_sub(used))
}

/// Builds the owned answer of the machine's current state (call right after
/// [`Machine::next_answer`] returned `Answer`) when its terms, tree and model take at most
/// `max_bytes` (`None`: no bound), counted as they are copied, with the text the printers
/// write for them ([`TERM_NODE_BYTES`] and [`TREE_NODE_BYTES`] a node, plus its text); with
/// the bytes it was counted as. Past the bound nothing more is copied and the answer is
/// refused with [`LimitReason::AnswerMemory`].
pub fn try_build_answer(
    m: &Machine,
    max_bytes: Option<u64>,
) -> Result<(OwnedAnswer, u64), LimitReason> {
    let prog: &CompiledProgram = &m.prog;
    let mut b = Builder {
        m,
        prog,
        vars: Default::default(),
        budget: AnswerBudget {
            left: max_bytes.unwrap_or(u64::MAX),
            over: false,
        },
    };
    let refused = || LimitReason::AnswerMemory {
        bytes: max_bytes.unwrap_or(u64::MAX),
    };
    let q = m.query.clone();
    // bindings
    let mut bindings = Vec::new();
    let mut qv: Vec<(String, Term)> = Vec::new();
    let mut qnames: Vec<(Addr, String)> = Vec::new();
    for (i, name) in q.var_names.iter().enumerate() {
        let Some(name) = name else { continue };
        let a = m.query_env + i as u32;
        let d = m.heap.deref(a);
        let unbound = matches!(m.heap.cell(d), Cell::Ref(_));
        if unbound && !qnames.iter().any(|(x, _)| *x == d) {
            qnames.push((d, name.to_string()));
        }
        let t = b.term(a);
        if !qv.iter().any(|(n, _): &(String, Term)| n == name.as_ref()) && b.charge_copy(&t) {
            qv.push((name.to_string(), t.clone()));
        }
        if unbound && !m.heap.has_attr(d) {
            continue;
        }
        bindings.push((name.to_string(), t));
    }
    if q.sort_bindings {
        bindings.sort_by(|x, y| x.0.cmp(&y.0));
        qv.sort_by(|x, y| x.0.cmp(&y.0));
    }
    // tree and model
    if b.budget.over {
        return Err(refused());
    }
    let tree = b.tree();
    let mut lits: Vec<(Literal, Term)> = Vec::new();
    if b.budget.over || !collect_model(prog, &tree, &mut lits, &mut b.budget) {
        return Err(refused());
    }
    let vars_addr = b.vars.list.clone();
    let key = |v: VarId| vars_addr.get(v.0 as usize).copied().unwrap_or(u32::MAX);
    // dedup identical
    // (first occurrence kept; a hash set, since a model can hold thousands of literals)
    let mut seen: rustc_hash::FxHashSet<&Term> = rustc_hash::FxHashSet::default();
    seen.reserve(lits.len());
    let mut keep = vec![false; lits.len()];
    for (i, l) in lits.iter().enumerate() {
        keep[i] = seen.insert(&l.1);
    }
    drop(seen);
    let mut uniq: Vec<(Literal, Term)> = lits
        .into_iter()
        .zip(keep)
        .filter_map(|(l, k)| k.then_some(l))
        .collect();
    uniq.sort_by(|x, y| compare_terms(&x.1, &y.1, &key));
    // #show
    if let Some(show) = &prog.show {
        uniq.retain(|(l, _)| {
            let name = match l.atom.name() {
                Some(n) => n.to_string(),
                None => return false,
            };
            let name = if l.classical {
                format!("-{name}")
            } else {
                name
            };
            show.items.iter().any(|it| {
                let f = prog.symbols.fun(it.fun);
                it.negated == l.neg
                    && prog.symbols.name(f.sym) == name
                    && f.arity as usize == l.atom.arity()
            })
        });
    }
    let flag = |l: &Literal| match (l.neg, l.classical) {
        (false, false) => 0,
        (true, false) => 1,
        (false, true) => 2,
        (true, true) => 3,
    };
    uniq.sort_by(|x, y| {
        compare_terms(&x.0.atom, &y.0.atom, &key).then_with(|| flag(&x.0).cmp(&flag(&y.0)))
    });
    // `p` next to `-p` of the other sign: keep the positive one (moved, not copied)
    let mut model: Vec<Literal> = Vec::with_capacity(uniq.len());
    let mut it = uniq.into_iter().map(|(l, _)| l).peekable();
    while let Some(l) = it.next() {
        if let Some(n) = it.peek()
            && n.atom == l.atom
        {
            let drop = !l.classical && n.classical && l.neg != n.neg;
            if drop && l.neg {
                continue;
            }
            if drop {
                model.push(l);
                it.next();
                continue;
            }
        }
        model.push(l);
    }
    // variables
    let vars_addr = b.vars.list.clone();
    let mut vars = Vec::with_capacity(vars_addr.len());
    let mut k = 0;
    while k < b.vars.list.len() {
        let a = b.vars.list[k];
        let excl: Vec<Addr> = m.heap.excl(a).to_vec();
        let excl_t: Vec<Term> = excl.iter().map(|&e| b.term(e)).collect();
        let qn = qnames.iter().find(|(x, _)| *x == a).map(|(_, n)| n.clone());
        vars.push(VarInfo {
            query_name: qn,
            excl: excl_t,
            clp: m.clp_constraints_of(a, &mut b.vars.list, &prog.symbols, &m.heap),
            clp_group: m.clp_group_of(a, &m.heap),
        });
        k += 1;
    }
    let _ = vars_addr;
    if b.budget.over {
        return Err(refused());
    }
    let used = max_bytes.unwrap_or(u64::MAX) - b.budget.left;
    Ok((
        OwnedAnswer {
            bindings,
            query_vars: qv,
            model,
            tree,
            vars,
        },
        used,
    ))
}

/// Collects the model literals under `n` (each two copies of its term, counted against
/// `budget`); false when the budget ran out.
fn collect_model(
    prog: &CompiledProgram,
    n: &Node,
    out: &mut Vec<(Literal, Term)>,
    budget: &mut AnswerBudget,
) -> bool {
    crate::stack::grow(|| {
        if n.kind == NodeKind::Goal
            && let Some(pid) = n.pred
        {
            let pred = prog.pred(pid);
            let name = prog.symbols.fun_name(pred.fun);
            let keep = (!n.neg || pred.is_user)
                && !n.nmr
                && !name.starts_with("o_")
                && !name.ends_with('$')
                && name != "abducible";
            if keep {
                let cost = term_cost(&n.term, budget.left / 2).map(|c| 2 * c);
                if !budget.charge(cost) {
                    return false;
                }
                let (classical, atom) = match classical_name(name) {
                    Some(base) => (true, rename(&n.term, base)),
                    None => (false, n.term.clone()),
                };
                let raw = if n.neg {
                    Term::Compound(Arc::from("not"), vec![n.term.clone()])
                } else {
                    n.term.clone()
                };
                out.push((
                    Literal {
                        neg: n.neg,
                        classical,
                        atom,
                    },
                    raw,
                ));
            }
        }
        n.children
            .iter()
            .all(|c| collect_model(prog, c, out, budget))
    })
}

/// `t` with its principal functor renamed to `name`.
pub fn rename(t: &Term, name: &str) -> Term {
    match t {
        Term::Atom(_) => Term::atom(name),
        Term::Compound(_, a) => Term::Compound(Arc::from(name), a.clone()),
        other => other.clone(),
    }
}

#[cfg(test)]
mod drop_tests {
    use super::*;

    /// A proof chain and a term far deeper than the test thread's 2 MB stack could drop
    /// recursively.
    #[test]
    fn deep_trees_and_terms_drop_without_recursion() {
        let leaf = || Node::plain(NodeKind::Goal, Term::atom("p"));
        let mut root = leaf();
        for _ in 0..300_000 {
            let mut parent = leaf();
            parent.children.push(root);
            root = parent;
        }
        drop(root);
        let mut t = Term::atom("a");
        for _ in 0..300_000 {
            t = Term::compound("f", vec![t]);
        }
        drop(t);
    }
}
