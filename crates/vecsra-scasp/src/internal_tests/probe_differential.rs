//! Adversarial differential test of the probes of `compile::probe` (failure probes at clause
//! entry, negation probes of ground `not p(t)`, continuation probes before a dual is
//! expanded): they must never change any output, only the step count.
//!
//! A seeded generator (PCG, deterministic) writes many small programs aimed at the
//! probes' preconditions: fact tables (some with integer arguments), lift-safe rules
//! (positive bodies of facts and other lift-safe predicates, `is`, `<`, `>=`, `=`, ...),
//! non-lift-safe rules with `not` of lift-safe predicates called with ground and non-ground
//! arguments, a lift-safe call or a ground `not` waiting after a costly `not`, recursion,
//! even loops, odd loops and global constraints, a few CLP(Q) constraints, and a query.
//! Every program is run without probes and with them (all of them, and each kind alone),
//! under both forall algorithms, all answers, and printed in every output mode (plain,
//! `--tree`, `--tree --pos`, `--tree --long`, `--tree --human`, `--json` with tree): the
//! texts must be identical. A program that reaches the step limit in any run is skipped
//! (the limit falls elsewhere when the steps differ).
//!
//! On a difference the program is shrunk (clauses, then body literals, then query goals
//! dropped while some difference remains) and the shrunk program and both outputs are
//! reported.

use super::common::zero_timings;
use super::modes;
use crate::compile::code::{CompiledProgram, QueryTpl};
use crate::compile::{CompileOptions, compile};
use crate::output::tree::TreeMode;
use crate::output::{RunOptions, run_query};
use crate::program::{NoFiles, parse_program_with};
use crate::solve::{ForallAlgo, Limits, Machine, MachineOptions, Stop};
use std::sync::Arc;

/// Programs generated.
const PROGRAMS: u64 = 1_000;
/// Steps a program may take (all answers) without probes before it is skipped.
const PRE_STEPS: u64 = 10_000;
/// The same for a program with CLP(Q) constraints: the work of the constraint store is not
/// counted in steps, and it can grow much faster than they do.
const PRE_STEPS_CLP: u64 = 1_500;
/// Wall-clock bound of every run, a safety net only: a run that reaches it makes the
/// program skipped (counted in `Stats::skipped_time`, asserted to stay rare).
const DEADLINE: std::time::Duration = std::time::Duration::from_secs(2);

// ---------------------------------------------------------------------------- the PRNG

/// The seeded generator (PCG, `rand_pcg`), with the draws the program writer needs.
struct Rng(rand_pcg::Pcg64Mcg);

impl Rng {
    fn new(seed: u64) -> Self {
        use rand_core::SeedableRng;
        Rng(rand_pcg::Pcg64Mcg::seed_from_u64(seed))
    }

    fn next(&mut self) -> u64 {
        use rand_core::Rng as _;
        self.0.next_u64()
    }

    /// Uniform in `0..n` (`n > 0`).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// True with probability `pct`%.
    fn pct(&mut self, pct: u64) -> bool {
        self.next() % 100 < pct
    }

    fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
}

// ------------------------------------------------------------------------ the generator

/// Argument types: atoms `a`, `b`, `c` or small integers.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Ty {
    Atom,
    Int,
}

#[derive(Clone, Debug)]
struct PredInfo {
    name: String,
    args: Vec<Ty>,
}

/// A generated program: clauses as head and body literals (no body: a fact; no head: a
/// global constraint), and the query's goals.
#[derive(Clone, Debug)]
struct Prog {
    clauses: Vec<(Option<String>, Vec<String>)>,
    query: Vec<String>,
}

impl Prog {
    fn text(&self) -> String {
        let mut s = String::new();
        for (h, b) in &self.clauses {
            match (h, b.is_empty()) {
                (Some(h), true) => s.push_str(&format!("{h}.\n")),
                (Some(h), false) => s.push_str(&format!("{h} :- {}.\n", b.join(", "))),
                (None, _) => s.push_str(&format!(":- {}.\n", b.join(", "))),
            }
        }
        s.push_str(&format!("?- {}.\n", self.query.join(", ")));
        s
    }
}

const ATOMS: [&str; 3] = ["a", "b", "c"];

/// Variables of one clause (or of the query): name and type.
struct Scope {
    vars: Vec<(String, Ty)>,
    fresh: usize,
}

impl Scope {
    fn new() -> Scope {
        Scope {
            vars: Vec::new(),
            fresh: 0,
        }
    }

    fn fresh(&mut self, ty: Ty) -> String {
        let n = match ty {
            Ty::Atom => format!("X{}", self.fresh),
            Ty::Int => format!("N{}", self.fresh),
        };
        self.fresh += 1;
        self.vars.push((n.clone(), ty));
        n
    }

    fn of(&self, ty: Ty) -> Vec<String> {
        self.vars
            .iter()
            .filter(|(_, t)| *t == ty)
            .map(|(n, _)| n.clone())
            .collect()
    }
}

fn constant(r: &mut Rng, ty: Ty) -> String {
    match ty {
        Ty::Atom => r.pick(&ATOMS).to_string(),
        Ty::Int => r.below(5).to_string(),
    }
}

/// An argument of type `ty`: an existing variable, a fresh one or a constant.
fn arg(r: &mut Rng, s: &mut Scope, ty: Ty, p_const: u64, p_fresh: u64) -> String {
    let have = s.of(ty);
    let x = r.below(100) as u64;
    if x < p_const || (have.is_empty() && x < p_const + p_fresh + 20) {
        constant(r, ty)
    } else if have.is_empty() || x < p_const + p_fresh {
        s.fresh(ty)
    } else {
        r.pick(&have).clone()
    }
}

fn atom(p: &PredInfo, args: &[String]) -> String {
    if args.is_empty() {
        p.name.clone()
    } else {
        format!("{}({})", p.name, args.join(", "))
    }
}

fn call(r: &mut Rng, s: &mut Scope, p: &PredInfo, p_const: u64, p_fresh: u64) -> String {
    let args: Vec<String> = p
        .args
        .iter()
        .map(|&t| arg(r, s, t, p_const, p_fresh))
        .collect();
    atom(p, &args)
}

/// A call whose arguments are all bound at call time when the body runs left to right
/// (variables already seen or constants): the ground `not` the negation probes want.
fn ground_call(r: &mut Rng, s: &mut Scope, p: &PredInfo) -> String {
    let args: Vec<String> = p
        .args
        .iter()
        .map(|&t| {
            let have = s.of(t);
            if have.is_empty() || r.pct(25) {
                constant(r, t)
            } else {
                r.pick(&have).clone()
            }
        })
        .collect();
    atom(p, &args)
}

/// One of the scope's integer variables, or a fresh one (when there is none, and
/// `fresh_pct` percent of the time).
fn int_var(r: &mut Rng, s: &mut Scope, fresh_pct: u64) -> String {
    let ints = s.of(Ty::Int);
    if ints.is_empty() || r.pct(fresh_pct) {
        s.fresh(Ty::Int)
    } else {
        r.pick(&ints).clone()
    }
}

/// A fresh integer variable `fresh_pct` percent of the time, else one of the scope's (there
/// is one).
fn fresh_or_int(r: &mut Rng, s: &mut Scope, fresh_pct: u64) -> String {
    if r.pct(fresh_pct) {
        s.fresh(Ty::Int)
    } else {
        r.pick(&s.of(Ty::Int)).clone()
    }
}

/// An arithmetic builtin of the lift-safe kind over the scope's integer variables.
fn arith(r: &mut Rng, s: &mut Scope) -> String {
    let x = int_var(r, s, 10);
    let k = r.below(5);
    match r.below(8) {
        i @ 0..=3 => format!("{x} {} {k}", [">", ">=", "<", "=<"][i]),
        4 | 5 => {
            let y = fresh_or_int(r, s, 70);
            let op = *r.pick(&["+", "-", "*"]);
            format!("{y} is {x} {op} {k}")
        }
        6 => {
            let y = r.pick(&s.of(Ty::Int)).clone();
            format!("{x} < {y}")
        }
        _ => format!("{x} = {k}"),
    }
}

/// A unification of the lift-safe kind.
fn unify(r: &mut Rng, s: &mut Scope) -> String {
    let atoms = s.of(Ty::Atom);
    if atoms.is_empty() || r.pct(20) {
        let x = s.fresh(Ty::Atom);
        return format!("{x} = {}", r.pick(&ATOMS));
    }
    let x = r.pick(&atoms).clone();
    if r.pct(50) {
        format!("{x} = {}", r.pick(&ATOMS))
    } else {
        let y = r.pick(&atoms).clone();
        format!("{x} = {y}")
    }
}

/// A CLP(Q) constraint over the scope's integer variables.
fn clpq(r: &mut Rng, s: &mut Scope) -> String {
    let x = int_var(r, s, 25);
    let k = r.below(5);
    match r.below(6) {
        i @ 0..=3 => format!("{x} {} {k}", ["#>", "#<", "#>=", "#<>"][i]),
        4 => {
            let y = fresh_or_int(r, s, 50);
            format!("{y} #= {x} + {k}")
        }
        _ => format!("{x} #=< {k}"),
    }
}

/// A head: distinct fresh variables, sometimes a constant.
fn head(r: &mut Rng, s: &mut Scope, p: &PredInfo) -> String {
    let args: Vec<String> = p
        .args
        .iter()
        .map(|&t| {
            if r.pct(12) {
                constant(r, t)
            } else if r.pct(10) && !s.of(t).is_empty() {
                r.pick(&s.of(t)).clone()
            } else {
                s.fresh(t)
            }
        })
        .collect();
    atom(p, &args)
}

fn gen_types(r: &mut Rng, max: usize) -> Vec<Ty> {
    let n = r.below(max + 1);
    (0..n)
        .map(|_| if r.pct(70) { Ty::Atom } else { Ty::Int })
        .collect()
}

fn generate(seed: u64) -> Prog {
    let mut r = Rng::new(seed);
    let clp = r.pct(15);
    let mut clauses: Vec<(Option<String>, Vec<String>)> = Vec::new();
    let mut preds: Vec<PredInfo> = Vec::new();

    // fact tables
    let facts = |name: &str, args: Vec<Ty>, r: &mut Rng, clauses: &mut Vec<_>| {
        let p = PredInfo {
            name: name.into(),
            args,
        };
        let n = 1 + r.below(5);
        let mut seen = Vec::new();
        for _ in 0..n {
            let args: Vec<String> = p.args.iter().map(|&t| constant(r, t)).collect();
            let a = atom(&p, &args);
            if !seen.contains(&a) {
                seen.push(a.clone());
                clauses.push((Some(a), vec![]));
            }
        }
        p
    };
    preds.push(facts("d", vec![Ty::Atom], &mut r, &mut clauses));
    preds.push(facts("e", vec![Ty::Atom, Ty::Atom], &mut r, &mut clauses));
    if r.pct(70) {
        preds.push(facts("w", vec![Ty::Atom, Ty::Int], &mut r, &mut clauses));
    }
    if r.pct(30) {
        preds.push(facts("k", vec![Ty::Int], &mut r, &mut clauses));
    }
    let n_facts = preds.len();

    // lift-safe rules, each over the facts and the earlier ones
    let n_safe = 2 + r.below(3);
    for i in 0..n_safe {
        let mut args = gen_types(&mut r, 2);
        if args.is_empty() && r.pct(60) {
            args.push(Ty::Atom);
        }
        let p = PredInfo {
            name: format!("s{i}"),
            args,
        };
        let n_cl = 1 + r.below(2) + r.pct(20) as usize;
        for c in 0..n_cl {
            let mut s = Scope::new();
            let h = head(&mut r, &mut s, &p);
            if c > 0 && r.pct(15) {
                // a fact among the rules
                let args: Vec<String> = p.args.iter().map(|&t| constant(&mut r, t)).collect();
                clauses.push((Some(atom(&p, &args)), vec![]));
                continue;
            }
            let n_lit = 1 + r.below(3);
            let mut body = Vec::new();
            for _ in 0..n_lit {
                let x = r.below(100);
                if x < 55 {
                    let callee = preds[r.below(preds.len())].clone();
                    body.push(call(&mut r, &mut s, &callee, 15, 30));
                } else if x < 85 {
                    body.push(arith(&mut r, &mut s));
                } else if x < 97 {
                    body.push(unify(&mut r, &mut s));
                } else {
                    body.push(if r.pct(50) { "true" } else { "fail" }.into());
                }
            }
            clauses.push((Some(h), body));
        }
        preds.push(p);
    }
    let safe: Vec<PredInfo> = preds[n_facts..].to_vec();

    // free rules (negation, recursion, loops)
    let n_free = 2 + r.below(4);
    let free: Vec<PredInfo> = (0..n_free)
        .map(|i| PredInfo {
            name: format!("u{i}"),
            args: gen_types(&mut r, 2),
        })
        .collect();
    preds.extend(free.iter().cloned());
    for p in &free {
        let n_cl = 1 + r.below(3);
        for _ in 0..n_cl {
            let mut s = Scope::new();
            let h = head(&mut r, &mut s, p);
            let mut body = Vec::new();
            if r.pct(45) {
                // the probes' shape: bind, a costly `not`, then a lift-safe call or a
                // ground `not` waiting
                let g = preds[r.below(n_facts)].clone();
                body.push(call(&mut r, &mut s, &g, 10, 40));
                let n = if r.pct(70) {
                    safe[r.below(safe.len())].clone()
                } else {
                    preds[r.below(preds.len())].clone()
                };
                body.push(format!("not {}", ground_call(&mut r, &mut s, &n)));
                if r.pct(30) {
                    let n = safe[r.below(safe.len())].clone();
                    body.push(format!("not {}", ground_call(&mut r, &mut s, &n)));
                }
                let w = safe[r.below(safe.len())].clone();
                if r.pct(70) {
                    body.push(call(&mut r, &mut s, &w, 10, 20));
                } else {
                    body.push(format!("not {}", ground_call(&mut r, &mut s, &w)));
                }
            }
            let n_lit = r.below(4);
            for _ in 0..n_lit {
                let x = r.below(100);
                if x < 30 {
                    let callee = preds[r.below(preds.len())].clone();
                    body.push(call(&mut r, &mut s, &callee, 15, 30));
                } else if x < 55 {
                    let callee = safe[r.below(safe.len())].clone();
                    if r.pct(60) {
                        body.push(format!("not {}", ground_call(&mut r, &mut s, &callee)));
                    } else {
                        body.push(format!("not {}", call(&mut r, &mut s, &callee, 15, 30)));
                    }
                } else if x < 70 {
                    let callee = preds[r.below(preds.len())].clone();
                    body.push(format!("not {}", call(&mut r, &mut s, &callee, 15, 30)));
                } else if x < 80 {
                    let callee = safe[r.below(safe.len())].clone();
                    body.push(call(&mut r, &mut s, &callee, 15, 30));
                } else if x < 88 {
                    if clp {
                        body.push(clpq(&mut r, &mut s));
                    } else {
                        body.push(arith(&mut r, &mut s));
                    }
                } else if x < 94 {
                    let atoms = s.of(Ty::Atom);
                    if let Some(v) = atoms.first() {
                        body.push(format!("{v} \\= {}", r.pick(&ATOMS)));
                    } else {
                        body.push(unify(&mut r, &mut s));
                    }
                } else {
                    body.push(arith(&mut r, &mut s));
                }
            }
            if clp && r.pct(30) {
                body.push(clpq(&mut r, &mut s));
            }
            if body.is_empty() && r.pct(50) {
                let callee = safe[r.below(safe.len())].clone();
                body.push(format!("not {}", call(&mut r, &mut s, &callee, 15, 30)));
            }
            clauses.push((Some(h), body));
        }
    }

    // an even loop
    if r.pct(40) {
        let unary = r.pct(50);
        let (hp, hq, guard) = if unary {
            ("ev_p(X)", "ev_q(X)", vec!["d(X)".to_string()])
        } else {
            ("ev_p", "ev_q", vec![])
        };
        let mut bp = guard.clone();
        bp.push(format!("not {hq}"));
        let mut bq = guard;
        bq.push(format!("not {hp}"));
        if r.pct(50) {
            let w = safe[r.below(safe.len())].clone();
            let mut s = Scope::new();
            if unary {
                s.vars.push(("X".into(), Ty::Atom));
            }
            bp.push(call(&mut r, &mut s, &w, 20, 20));
        }
        clauses.push((Some(hp.into()), bp));
        clauses.push((Some(hq.into()), bq));
        let args = if unary { vec![Ty::Atom] } else { vec![] };
        for n in ["ev_p", "ev_q"] {
            preds.push(PredInfo {
                name: n.into(),
                args: args.clone(),
            });
        }
        // and a rule that uses it behind a costly `not` (ancestors that are duals)
        if r.pct(60) {
            let mut s = Scope::new();
            let u = free[r.below(free.len())].clone();
            let h = head(&mut r, &mut s, &u);
            let ev = preds[preds.len() - 2 + r.below(2)].clone();
            let mut body = vec![call(&mut r, &mut s, &ev, 30, 20)];
            let n = safe[r.below(safe.len())].clone();
            body.push(format!("not {}", ground_call(&mut r, &mut s, &n)));
            let w = safe[r.below(safe.len())].clone();
            body.push(call(&mut r, &mut s, &w, 10, 20));
            clauses.push((Some(h), body));
        }
    }
    // an odd loop with an escape, or a global constraint
    if r.pct(20) {
        let mut s = Scope::new();
        let u = free[r.below(free.len())].clone();
        let g = call(&mut r, &mut s, &u, 30, 30);
        clauses.push((Some("odd".into()), vec!["not odd".into(), g]));
        let w = safe[r.below(safe.len())].clone();
        let g = call(&mut r, &mut s, &w, 30, 30);
        clauses.push((Some("odd".into()), vec![g]));
    }
    if r.pct(35) {
        let mut s = Scope::new();
        let n_lit = 1 + r.below(2);
        let mut body = Vec::new();
        for _ in 0..n_lit {
            let callee = preds[n_facts + r.below(preds.len() - n_facts)].clone();
            if r.pct(35) {
                body.push(format!("not {}", ground_call(&mut r, &mut s, &callee)));
            } else {
                body.push(call(&mut r, &mut s, &callee, 25, 30));
            }
        }
        clauses.push((None, body));
    }

    // the query
    let mut s = Scope::new();
    let mut query = Vec::new();
    let n_goals = 1 + r.below(3);
    for _ in 0..n_goals {
        let x = r.below(100);
        let callee = if x < 70 {
            preds[n_facts + n_safe + r.below(preds.len() - n_facts - n_safe)].clone()
        } else {
            preds[r.below(preds.len())].clone()
        };
        if r.pct(20) {
            query.push(format!("not {}", call(&mut r, &mut s, &callee, 30, 40)));
        } else {
            query.push(call(&mut r, &mut s, &callee, 20, 40));
        }
    }
    if clp && r.pct(30) {
        query.push(clpq(&mut r, &mut s));
    }
    // shuffle the clauses a little: order matters for the answers' order
    if r.pct(30) {
        let n = clauses.len();
        for _ in 0..3 {
            let (i, j) = (r.below(n), r.below(n));
            clauses.swap(i, j);
        }
    }
    Prog { clauses, query }
}

// ---------------------------------------------------------------------------- running

/// Which probes a run uses.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Variant {
    /// All probes.
    All,
    /// Failure probes only.
    Failure,
    /// Negation and continuation probes only.
    NegCont,
    /// Negation probes (and continuation probes of waiting ground `not`s) only.
    Neg,
}

/// `prog` with only the probes of `v`.
fn variant(prog: &CompiledProgram, v: Variant) -> Arc<CompiledProgram> {
    let mut p = prog.clone();
    let mut pr = (*p.probes).clone();
    match v {
        Variant::All => {}
        Variant::Failure => pr.negs.iter_mut().for_each(|n| *n = None),
        Variant::NegCont => pr.by_clause.iter_mut().for_each(|b| *b = (0, 0)),
        Variant::Neg => {
            pr.by_clause.iter_mut().for_each(|b| *b = (0, 0));
            pr.safe.iter_mut().for_each(|s| *s = false);
        }
    }
    p.probes = Arc::new(pr);
    Arc::new(p)
}

/// All answers through the machine: total steps and answers, `None` at a limit.
fn steps(
    prog: &Arc<CompiledProgram>,
    q: &Arc<QueryTpl>,
    forall: ForallAlgo,
    no_probes: bool,
    max_steps: u64,
) -> Result<(u64, usize), Stop> {
    let mut m = Machine::new(
        prog.clone(),
        q.clone(),
        MachineOptions {
            forall,
            no_probes,
            limits: limits(max_steps),
            ..Default::default()
        },
    );
    let mut n = 0;
    loop {
        match m.next_answer() {
            Stop::Answer => n += 1,
            Stop::Exhausted => return Ok((m.steps, n)),
            s => return Err(s),
        }
    }
}

/// At most `max_steps` steps, and the wall-clock safety net [`DEADLINE`] from now.
fn limits(max_steps: u64) -> Limits {
    Limits {
        max_steps: Some(max_steps),
        deadline: Some(std::time::Instant::now() + DEADLINE),
        ..Default::default()
    }
}

fn render(
    prog: &Arc<CompiledProgram>,
    q: &Arc<QueryTpl>,
    mode: (&'static str, Option<TreeMode>, bool, bool),
    forall: ForallAlgo,
    no_probes: bool,
    max_steps: u64,
) -> String {
    let (_, tree, human, json) = mode;
    let o = RunOptions {
        max_answers: 0,
        tree,
        json,
        human,
        forall,
        no_probes,
        limits: limits(max_steps),
        ..Default::default()
    };
    let mut out = Vec::new();
    let mut err = Vec::new();
    let code = run_query(prog.clone(), q.clone(), &o, &mut out, &mut err).expect("memory");
    zero_timings(&format!(
        "{}\n%%%% stderr\n{}\n%%%% exit {code}",
        String::from_utf8_lossy(&out),
        String::from_utf8_lossy(&err)
    ))
}

#[derive(Default, Debug)]
struct Stats {
    generated: usize,
    parse_errors: usize,
    no_query: usize,
    skipped_limit: usize,
    skipped_time: usize,
    /// Programs compared under `prev` only: without probes `all` and `prev` differ.
    all_guarded: usize,
    compared_programs: usize,
    compared_runs: usize,
    with_sites: usize,
    with_neg_probes: usize,
    /// Programs whose steps differ with all probes (some probe did something).
    steps_differ: usize,
    /// ... with the failure probes only.
    steps_differ_failure: usize,
    /// ... with the negation and continuation probes only.
    steps_differ_negcont: usize,
    /// ... where the continuation probes change the steps of the negation probes alone.
    steps_differ_cont: usize,
}

/// What happened to one program.
enum Outcome {
    /// Not compared (parse error, no query, step limit).
    Skipped,
    /// Compared: no difference.
    Same,
    /// A difference: a description with both outputs.
    Differs(String),
}

/// Compiles and compares one program; `stats` counts what was compared.
fn check(text: &str, guard_all: bool, stats: &mut Stats) -> Outcome {
    let (p, d) = parse_program_with("gen.pl", text, &NoFiles);
    if d.iter().any(|d| d.is_error()) {
        stats.parse_errors += 1;
        return Outcome::Skipped;
    }
    if p.query.is_none() {
        stats.no_query += 1;
        return Outcome::Skipped;
    }
    let out = compile(&p, &CompileOptions::default());
    let Some(q) = out.program.query.clone() else {
        stats.no_query += 1;
        return Outcome::Skipped;
    };
    let q = Arc::new(q);
    let base = out.program;
    let variants: Vec<(Variant, Arc<CompiledProgram>)> = [
        Variant::All,
        Variant::Failure,
        Variant::NegCont,
        Variant::Neg,
    ]
    .into_iter()
    .map(|v| (v, variant(&base, v)))
    .collect();
    let none = variants[0].1.clone();
    let foralls = [ForallAlgo::All, ForallAlgo::Prev];
    let pre = if text.contains('#') {
        PRE_STEPS_CLP
    } else {
        PRE_STEPS
    };
    // the compared runs' limit (probes cost steps of their own)
    let max_steps = 4 * pre;
    let skip = |stats: &mut Stats, s: Stop| {
        if s == Stop::Timeout {
            stats.skipped_time += 1;
        } else {
            stats.skipped_limit += 1;
        }
        Outcome::Skipped
    };
    // steps of every variant; skip the program at any limit
    let mut st = Vec::new();
    for &forall in &foralls {
        let s0 = match steps(&none, &q, forall, true, pre) {
            Ok(s) => s,
            Err(s) => return skip(stats, s),
        };
        let mut row = vec![s0];
        for (_, prog) in &variants {
            match steps(prog, &q, forall, false, max_steps) {
                Ok(s) => row.push(s),
                Err(s) => return skip(stats, s),
            }
        }
        st.push(row);
    }
    // the outputs without probes; under `all` the reference's forall is unsound when it
    // covers several variables (docs/scasp-engine.md §3.6.4), the negation probes assume exact
    // duals: with `guard_all`, `all` is compared only when both algorithms agree without
    // probes (see `negation_probes_change_unsound_all_answers`)
    let mut none_out = Vec::new();
    for &forall in &foralls {
        let mut row = Vec::new();
        for mode in modes() {
            let a = render(&none, &q, mode, forall, true, max_steps);
            if a.contains("limit reached") {
                stats.skipped_limit += 1;
                return Outcome::Skipped;
            }
            row.push(a);
        }
        none_out.push(row);
    }
    let compare_all = !guard_all || none_out[0] == none_out[1];
    stats.all_guarded += !compare_all as usize;
    let compared: Vec<usize> = (0..foralls.len())
        .filter(|&fi| compare_all || foralls[fi] != ForallAlgo::All)
        .collect();
    // the answers' count is output too: compare it first (cheap)
    for &fi in &compared {
        let row = &st[fi];
        for (vi, s) in row.iter().enumerate().skip(1) {
            if s.1 != row[0].1 {
                return Outcome::Differs(format!(
                    "{:?} [{:?}]: {} answers without probes, {} with",
                    variants[vi - 1].0,
                    foralls[fi],
                    row[0].1,
                    s.1
                ));
            }
        }
    }
    stats.with_sites += (!base.probes.is_empty()) as usize;
    stats.with_neg_probes += base.probes.has_neg_probes() as usize;
    let differ = |i: usize| st.iter().any(|row| row[i].0 != row[0].0);
    stats.steps_differ += differ(1) as usize;
    stats.steps_differ_failure += differ(2) as usize;
    stats.steps_differ_negcont += differ(3) as usize;
    stats.steps_differ_cont += st.iter().any(|row| row[3].0 != row[4].0) as usize;
    for &fi in &compared {
        let forall = foralls[fi];
        for (mi, mode) in modes().into_iter().enumerate() {
            let a = &none_out[fi][mi];
            for (v, prog) in &variants {
                // every variant in the richest modes, all probes in every mode
                if *v != Variant::All && !matches!(mode.0, "json" | "long") {
                    continue;
                }
                let b = render(prog, &q, mode, forall, false, max_steps);
                if b.contains("limit reached") {
                    stats.skipped_limit += 1;
                    return Outcome::Skipped;
                }
                stats.compared_runs += 1;
                if *a != b {
                    return Outcome::Differs(format!(
                        "{v:?} [{}, {forall:?}]:\n--- no probes\n{a}\n--- probes\n{b}",
                        mode.0
                    ));
                }
            }
        }
    }
    stats.compared_programs += 1;
    Outcome::Same
}

/// Drops clauses, body literals and query goals while a difference remains.
fn shrink(mut p: Prog) -> Prog {
    let differs = |p: &Prog| {
        let mut s = Stats::default();
        matches!(check(&p.text(), true, &mut s), Outcome::Differs(_))
    };
    loop {
        let mut changed = false;
        let mut i = 0;
        while i < p.clauses.len() {
            let mut t = p.clone();
            t.clauses.remove(i);
            if differs(&t) {
                p = t;
                changed = true;
            } else {
                i += 1;
            }
        }
        for c in 0..p.clauses.len() {
            let mut j = 0;
            while j < p.clauses[c].1.len() {
                let mut t = p.clone();
                t.clauses[c].1.remove(j);
                if t.clauses[c].0.is_none() && t.clauses[c].1.is_empty() {
                    j += 1;
                    continue;
                }
                if differs(&t) {
                    p = t;
                    changed = true;
                } else {
                    j += 1;
                }
            }
        }
        let mut j = 0;
        while p.query.len() > 1 && j < p.query.len() {
            let mut t = p.clone();
            t.query.remove(j);
            if differs(&t) {
                p = t;
                changed = true;
            } else {
                j += 1;
            }
        }
        if !changed {
            return p;
        }
    }
}

/// Whether the random test compares `all` only for programs where both forall algorithms
/// agree without probes (a guard for probes that assume sound duals; none do under `all`).
const GUARD_ALL: bool = false;

/// Random programs print the same with and without every kind of probe, in every mode,
/// under both forall algorithms.
#[test]
fn probes_change_no_output_on_random_programs() {
    let t0 = std::time::Instant::now();
    let mut stats = Stats::default();
    let mut failures = Vec::new();
    // `PROBE_DIFF_SEEDS=a..b` runs other seeds (for hunting; the bounds below assume the
    // default)
    let env = std::env::var("PROBE_DIFF_SEEDS").ok();
    let seeds = env
        .as_deref()
        .and_then(|s| s.split_once(".."))
        .and_then(|(a, b)| Some(a.parse::<u64>().ok()?..b.parse::<u64>().ok()?))
        .unwrap_or(0..PROGRAMS);
    let n = (seeds.end - seeds.start) as usize;
    let verbose = std::env::var("PROBE_DIFF_VERBOSE").is_ok();
    for seed in seeds {
        let p = generate(seed);
        if verbose {
            eprintln!("seed {seed} at {:.2} s", t0.elapsed().as_secs_f64());
            if std::env::var("PROBE_DIFF_VERBOSE").as_deref() == Ok("text") {
                eprintln!("{}", p.text());
            }
        }
        stats.generated += 1;
        if let Outcome::Differs(_) = check(&p.text(), GUARD_ALL, &mut stats) {
            let small = shrink(p.clone());
            let mut s = Stats::default();
            let Outcome::Differs(why) = check(&small.text(), GUARD_ALL, &mut s) else {
                unreachable!("shrinking keeps a difference")
            };
            failures.push(format!(
                "seed {seed}:\n{}\n--- shrunk:\n{}{why}",
                p.text(),
                small.text()
            ));
            if failures.len() >= 3 {
                break;
            }
        }
    }
    eprintln!("{stats:#?}\n{:.1} s", t0.elapsed().as_secs_f64());
    super::assert_no_differences(&failures);
    assert!(stats.parse_errors == 0, "{stats:#?}");
    assert!(stats.skipped_time * 50 < n, "{stats:#?}");
    assert!(stats.compared_programs * 2 > n, "{stats:#?}");
    assert!(stats.compared_runs > 15 * n, "{stats:#?}");
    assert!(
        stats.steps_differ * 3 > stats.compared_programs,
        "{stats:#?}"
    );
    assert!(
        stats.steps_differ_failure * 10 > stats.compared_programs,
        "{stats:#?}"
    );
    assert!(
        stats.steps_differ_negcont * 5 > stats.compared_programs,
        "{stats:#?}"
    );
    assert!(
        stats.steps_differ_cont * 20 > stats.compared_programs,
        "{stats:#?}"
    );
}

/// The generator writes programs the engine parses, and a few print their text (for
/// looking at the generator's output: `--nocapture`).
#[test]
fn generated_programs_parse() {
    for seed in 0..200 {
        let text = generate(seed).text();
        let (_, d) = parse_program_with("gen.pl", &text, &NoFiles);
        assert!(
            !d.iter().any(|d| d.is_error()),
            "seed {seed}:\n{text}\n{d:?}"
        );
        if seed < 3 {
            eprintln!("--- seed {seed}\n{text}");
        }
    }
}

/// Programs the generator found (seeds 312, 1526, 2377 of a longer run, shrunk) where the
/// probes change the output under `--forall=all`, and the smallest form of them. `s` has a
/// proof (`p(c), q(c, c)`), but the dual `not s :- forall(X, forall(Y, not o_s_1_vh(X, Y)))`
/// covers two variables, where the reference's `all` algorithm is unsound (
/// docs/scasp-engine.md §3.6.4): without probes `not s` succeeds as in the reference; the negation probe of the
/// ground `not s` proves `s` first and fails the goal, so the probes print no answer.
const ALL_UNSOUND: [&str; 4] = [
    "p(a).\np(c).\nq(c, c).\ns :- p(X), q(Y, X).\n?- not s.\n",
    "w(b, 3).\nw(c, 1).\ns0 :- w(X0, N1), N1 =< 2.\nu1(X0, X1) :- u2.\nu2 :- not s0.\n\
     ?- u1(c, b).\n",
    "d(c).\ne(c, c).\ns0 :- d(X0), e(X1, X0).\nu0(X0, X1) :- not s0.\nd(a).\n\
     ?- u0(c, c).\n",
    "w(b, 2).\nw(c, 3).\ns0(N0) :- w(X1, N2), N2 = 3.\nu1 :- e(X1, X2).\n:- s0(1).\n\
     ?- not u1.\n",
];

/// The negation probes (and the continuation probes of a waiting ground `not q(s)`) assume
/// that a ground `not p(t)` of a lift-safe `p` succeeds exactly when `p(t)` has no proof.
/// Under `--forall=all` (the default) the reference's dual can succeed although `p(t)` has
/// a proof (docs/scasp-engine.md §3.6.4): for `ALL_UNSOUND[0]` one answer (`not s`, model
/// `{ not s, p(c), not q(c,a), ... }`). Those probes run under `prev` only, so the answers
/// of `all` stay the reference's, unsound ones included.
#[test]
fn negation_probes_keep_the_unsound_all_answers() {
    let mut failures = Vec::new();
    for text in ALL_UNSOUND {
        let mut s = Stats::default();
        match check(text, false, &mut s) {
            Outcome::Same => {}
            Outcome::Skipped => failures.push(format!("skipped:\n{text}")),
            Outcome::Differs(why) => failures.push(format!("{text}{why}")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// The same programs agree with and without probes under `--forall=prev` (and the guard of
/// the random test sees the unsound `all`: both algorithms differ without probes).
#[test]
fn unsound_all_programs_agree_under_prev() {
    for text in ALL_UNSOUND {
        let mut s = Stats::default();
        let out = check(text, true, &mut s);
        assert!(matches!(out, Outcome::Same), "{text}");
        assert_eq!(s.all_guarded, 1, "{text}");
    }
}
