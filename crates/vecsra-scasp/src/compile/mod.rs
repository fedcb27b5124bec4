//! The compiler: normalization, duals, odd loops, NMR check, code generation (docs/scasp-engine.md §2).
//!
//! [`compile`] turns a [`Program`] into a [`CompiledProgram`]:
//! 1. the predicate list in the oracle's order (query predicates, then each rule's head and
//!    body predicates, first occurrence wins), which fixes the order of the duals;
//! 2. classical-negation denials `:- -p(X), p(X)` for every `-p` whose `p` also occurs;
//! 3. the OLON analysis ([`olon`]) and the NMR check ([`nmr`]);
//! 4. the duals of every predicate ([`dual`]);
//! 5. lowering of all clauses (user rules, duals, checks, `o_nmr_check`) into templates
//!    ([`code`]) with first-argument indexes, plus the query.
//!
//! [`dump_rules`] prints the generated program exactly like the `.rules` files of the
//! conformance suite (`--dump-rules`).

pub mod code;
pub mod dual;
pub mod facts;
pub mod nmr;
pub mod normalize;
pub mod olon;
pub mod probe;
pub mod region;

use crate::error::{DiagKind, Diagnostic};
use crate::output::write::{letter_name, listing_style};
use crate::program::{Program, Query};
use crate::symbols::{FunId, Interner, Sym};
use crate::syntax::ast::{SrcPos, Term, VarId};
use code::*;
use dual::{DualOpts, SrcClause, pred_duals};
use rustc_hash::FxHashMap;
use std::sync::Arc;

/// A generated (or user) clause before lowering: names and owned terms.
#[derive(Clone, Debug)]
pub struct GenClause {
    /// Predicate name as printed (`p`, `o_p_1`, `'-p'` as `-p`).
    pub name: String,
    /// Positive clause or dual clause.
    pub polarity: Polarity,
    /// Head arguments.
    pub head: Vec<Term>,
    /// Body literals (`not(A)` for negation, `forall(V, G)`, builtins).
    pub body: Vec<Term>,
    /// Variables are below this number.
    #[allow(dead_code, reason = "computed with the clause, read by no stage yet")]
    pub nvars: u32,
    /// Where the source clause is.
    pub pos: Option<SrcPos>,
    /// Source variable names when known.
    pub var_names: Vec<Arc<str>>,
    /// True when produced by the compiler (duals, checks).
    pub generated: bool,
}

impl GenClause {
    /// The clause of `pred` lowered from this one: its `head` and `body` templates, whose
    /// variables got `slots`, each slot printed with the source name of its variable
    /// (none for `_`).
    pub(crate) fn lowered(
        &self,
        syms: &mut Interner,
        pred: PredId,
        head: Vec<TermTpl>,
        body: Vec<GoalTpl>,
        slots: &FxHashMap<VarId, VarSlot>,
    ) -> Clause {
        let mut var_names = vec![None; slots.len()];
        for (v, s) in slots {
            if let Some(n) = self.var_names.get(v.0 as usize)
                && &**n != "_"
            {
                var_names[s.0 as usize] = Some(syms.intern(n));
            }
        }
        Clause {
            pred,
            head,
            body,
            nvars: slots.len() as u32,
            var_names,
            origin: Origin {
                pos: self.pos.clone(),
                generated: self.generated,
            },
        }
    }

    /// A generated clause.
    pub fn new(
        name: &str,
        polarity: Polarity,
        head: Vec<Term>,
        body: Vec<Term>,
        nvars: u32,
        pos: Option<SrcPos>,
    ) -> Self {
        GenClause {
            name: name.to_string(),
            polarity,
            head,
            body,
            nvars,
            pos,
            var_names: Vec::new(),
            generated: true,
        }
    }
    /// The clause as a term `Head-[Body]`, the `.rules` listing form (duals as `not(H)`).
    pub fn listing_term(&self) -> Term {
        let atom = Term::compound(&self.name, self.head.clone());
        let head = match self.polarity {
            Polarity::Pos => atom,
            Polarity::Neg => Term::compound("not", vec![atom]),
        };
        Term::compound(
            "-",
            vec![head, Term::list(self.body.clone(), Term::atom("[]"))],
        )
    }
}

/// Options of the compiler.
#[derive(Clone, Debug, Default)]
pub struct CompileOptions {
    /// `--plaindual` (docs/scasp-engine.md §2.3).
    pub plain_dual: bool,
    /// `--no-nmr`: do not append `o_nmr_check` to the query.
    pub no_nmr: bool,
    /// Predicates declared dynamic (docs/scasp-engine.md §6.6), `name/arity`.
    pub dynamic: Vec<(String, u32)>,
    /// A query that replaces the program's (`--query`); bindings keep source order.
    pub query: Option<Query>,
}

/// What compiling produced.
#[derive(Clone, Debug)]
pub struct CompileOutput {
    /// The program (usable when `diagnostics` has no error).
    pub program: CompiledProgram,
    /// Warnings (undefined predicates) and errors (query existence errors).
    pub diagnostics: Vec<Diagnostic>,
    /// Every generated clause in listing order, for [`dump_rules`].
    pub listing: Vec<GenClause>,
    /// The query literals of the listing (`query([...])`), if any.
    pub query_listing: Option<(Vec<Term>, Vec<Arc<str>>)>,
}

/// How a body literal is treated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Class {
    /// A builtin goal.
    Builtin(BuiltinId),
    /// `forall/2`.
    Forall,
    /// `findall/3`.
    Findall,
    /// A predicate call.
    Pred,
}

fn classify(t: &Term) -> Class {
    use BuiltinId::*;
    let name = t.name().unwrap_or("");
    let b = match (name, t.arity()) {
        ("true", 0) => True,
        ("false", 0) => Fail,
        ("=", 2) => Unify,
        ("\\=", 2) => NotUnify,
        ("is", 2) => Is,
        ("<", 2) => Lt,
        (">", 2) => Gt,
        ("=<", 2) => Le,
        (">=", 2) => Ge,
        ("#=", 2) => ClpEq,
        ("#<>", 2) => ClpNe,
        ("#<", 2) => ClpLt,
        ("#>", 2) => ClpGt,
        ("#=<", 2) => ClpLe,
        ("#>=", 2) => ClpGe,
        ("inf", 2) => Inf,
        ("sup", 2) => Sup,
        ("=:=", 2) => ArithEq,
        ("=\\=", 2) => ArithNe,
        ("@<", 2) => TermLt,
        ("@>", 2) => TermGt,
        ("@=<", 2) => TermLe,
        ("@>=", 2) => TermGe,
        ("call", 1) => Call,
        ("findall", 3) => return Class::Findall,
        ("forall", 2) => return Class::Forall,
        _ => return Class::Pred,
    };
    Class::Builtin(b)
}

/// True for literals that name a predicate in the oracle's predicate list (user atoms,
/// plus `call/1`, `findall/3`, `inf/2`, `sup/2`, whose duals are skipped).
fn in_pred_list(t: &Term) -> bool {
    matches!(
        classify(t),
        Class::Pred
            | Class::Findall
            | Class::Builtin(BuiltinId::Call | BuiltinId::Inf | BuiltinId::Sup)
    )
}

fn no_dual(name: &str, arity: usize) -> bool {
    matches!(
        (name, arity),
        ("call", 1) | ("findall", 3) | ("inf", 2) | ("sup", 2)
    )
}

fn goal_atom(t: &Term) -> &Term {
    match t {
        Term::Compound(n, a) if &**n == "not" && a.len() == 1 => &a[0],
        t => t,
    }
}

type Key = (String, usize);

fn key_of(t: &Term) -> Key {
    (t.name().unwrap_or("").to_string(), t.arity())
}

fn max_var(terms: &[Term]) -> u32 {
    let mut m = 0;
    for t in terms {
        t.for_each_var(&mut |v| m = m.max(v.0 + 1));
    }
    m
}

/// The predicate indicator as SWI prints it in messages: `p/1`, `(==)/2`, `'-p'/1`.
pub fn pred_indicator(name: &str, arity: usize) -> String {
    let t = Term::compound("/", vec![Term::atom(name), Term::int(arity as i64)]);
    crate::output::write::term_to_string(&t, &|v| format!("_{}", v.0))
}

/// Compiles `prog` (docs/scasp-engine.md §2). Never fails as a whole: problems are diagnostics.
pub fn compile(prog: &Program, opts: &CompileOptions) -> CompileOutput {
    compile_with(prog, opts, OlonSearch::Oracle)
}

/// Which odd-loop analysis to run (docs/scasp-engine.md §2.4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OlonSearch {
    /// The oracle's depth-first search, copied (default; it can miss odd loops).
    #[default]
    Oracle,
    /// `--complete-olon`: SCCs plus parity labelling; never misses an odd loop.
    Complete,
}

/// [`compile`] with a choice of odd-loop analysis.
pub fn compile_with(
    prog: &Program,
    opts: &CompileOptions,
    olon_search: OlonSearch,
) -> CompileOutput {
    let mut diags = Vec::new();
    let dopts = DualOpts {
        plain: opts.plain_dual,
    };
    let query = opts.query.as_ref().or(prog.query.as_ref());

    // 1. predicate list
    let mut preds: Vec<Key> = Vec::new();
    let push = |k: Key, preds: &mut Vec<Key>| {
        if !preds.contains(&k) {
            preds.push(k)
        }
    };
    if let Some(q) = query {
        for g in &q.goals {
            let a = goal_atom(g);
            if in_pred_list(a) {
                push(key_of(a), &mut preds);
            }
        }
    }
    for r in &prog.rules {
        if let Some(h) = &r.head {
            push(key_of(h), &mut preds);
        }
        for g in &r.body {
            let a = goal_atom(g);
            if in_pred_list(a) {
                push(key_of(a), &mut preds);
            }
        }
    }
    for (n, a) in &opts.dynamic {
        push((n.clone(), *a as usize), &mut preds);
    }

    // 2. rules (user, then classical-negation denials)
    struct R {
        head: Option<Term>,
        body: Vec<Term>,
        nvars: u32,
        var_names: Vec<Arc<str>>,
        pos: Option<SrcPos>,
        generated: bool,
    }
    let mut rules: Vec<R> = prog
        .rules
        .iter()
        .map(|r| {
            let mut all: Vec<Term> = r.body.clone();
            if let Some(h) = &r.head {
                all.push(h.clone());
            }
            R {
                head: r.head.clone(),
                body: r.body.clone(),
                nvars: (r.var_names.len() as u32).max(max_var(&all)),
                var_names: r.var_names.clone(),
                pos: Some(r.pos.clone()),
                generated: r.generated,
            }
        })
        .collect();
    let n_user = rules.len();
    for (name, ar) in preds.clone() {
        if let Some(pos_name) = name.strip_prefix('-')
            && preds.contains(&(pos_name.to_string(), ar))
        {
            let vs: Vec<Term> = (0..ar as u32).map(|i| Term::Var(VarId(i))).collect();
            rules.push(R {
                head: None,
                body: vec![
                    Term::compound(&name, vs.clone()),
                    Term::compound(pos_name, vs),
                ],
                nvars: ar as u32,
                var_names: (0..ar)
                    .map(|i| Arc::from(letter_name(i as u64).as_str()))
                    .collect(),
                pos: None,
                generated: true,
            });
        }
    }

    // 3. OLON rules and checks
    let deps: Vec<olon::RuleDeps> = rules
        .iter()
        .map(|r| {
            olon::rule_deps_named(r.head.as_ref(), &r.var_names, &r.body, |t| {
                classify(t) == Class::Pred
            })
        })
        .collect();
    // DIVERGENCE (opt-in): `--complete-olon` may add checks the oracle does not generate.
    let olon_ids = if olon_search == OlonSearch::Complete {
        olon::olon_rules_complete(&deps)
    } else {
        olon::olon_rules(&deps)
    };
    let mut checks: Vec<nmr::CheckRule> = Vec::new();
    let to_check = |i: usize, r: &R| nmr::CheckRule {
        head: r.head.clone(),
        body: r.body.clone(),
        nvars: r.nvars,
        var_names: r.var_names.clone(),
        number: i,
        pos: r.pos.clone(),
    };
    for (i, r) in rules.iter().enumerate() {
        if r.head.is_none() {
            checks.push(to_check(i, r));
        }
    }
    let mut olon_checks: Vec<nmr::CheckRule> = olon_ids
        .iter()
        .filter(|&&i| rules[i].head.is_some())
        .map(|&i| to_check(i, &rules[i]))
        .collect();
    nmr::sort_olon(&mut olon_checks);
    checks.extend(olon_checks);
    let (check_clauses, nmr_goals, nmr_nv) = nmr::build_checks(&checks, dopts);

    // 4. listing: user rules, duals, checks, o_false, o_nmr_check, global_constraints
    let mut listing: Vec<GenClause> = Vec::new();
    for r in rules.iter().take(n_user) {
        if let Some(h) = &r.head {
            listing.push(GenClause {
                name: h.name().unwrap_or("").to_string(),
                polarity: Polarity::Pos,
                head: h.args().to_vec(),
                body: r.body.clone(),
                nvars: r.nvars,
                pos: r.pos.clone(),
                var_names: r.var_names.clone(),
                generated: r.generated,
            });
        }
    }
    let mut by_pred: FxHashMap<Key, Vec<SrcClause>> = FxHashMap::default();
    for r in rules.iter().take(n_user) {
        if let Some(h) = &r.head {
            by_pred.entry(key_of(h)).or_default().push(SrcClause {
                head: h.args().to_vec(),
                body: r.body.clone(),
                nvars: r.nvars,
                pos: r.pos.clone(),
            });
        }
    }
    let dynamic: Vec<Key> = opts
        .dynamic
        .iter()
        .map(|(n, a)| (n.clone(), *a as usize))
        .collect();
    for k in &preds {
        if no_dual(&k.0, k.1) {
            continue;
        }
        let cl = by_pred.get(k).map(|v| &v[..]).unwrap_or(&[]);
        if cl.is_empty() && !dynamic.contains(k) && k.0 != "fail" || cl.is_empty() && k.0 == "fail"
        {
            diags.push(Diagnostic::warning(
                DiagKind::UndefinedPredicate {
                    pred: pred_indicator(&k.0, k.1),
                },
                None,
                undefined_message(&k.0, k.1),
            ));
        }
        listing.extend(pred_duals(&k.0, k.1 as u32, cl, dopts));
    }
    for k in &preds {
        if k.0 == "call" && k.1 == 1 && !by_pred.contains_key(k) {
            diags.push(Diagnostic::warning(
                DiagKind::UndefinedPredicate {
                    pred: "call/1".into(),
                },
                None,
                undefined_message("call", 1),
            ));
        }
    }
    listing.extend(check_clauses);
    listing.push(GenClause::new(
        "o_false",
        Polarity::Neg,
        vec![],
        vec![],
        0,
        None,
    ));
    listing.push(GenClause::new(
        "o_nmr_check",
        Polarity::Pos,
        vec![],
        nmr_goals,
        nmr_nv,
        None,
    ));
    listing.push(GenClause::new(
        "global_constraints",
        Polarity::Pos,
        vec![],
        vec![Term::atom("o_nmr_check")],
        0,
        None,
    ));

    // 5. lowering
    let mut low = Lower::new(&preds, &dynamic);
    let mut listing_ids = Vec::new();
    for gc in &listing {
        listing_ids.push(low.clause(gc));
    }
    low.finish_preds();
    let nmr_check = low.pred(("o_nmr_check".into(), 0), Polarity::Pos);
    let mut program = CompiledProgram {
        symbols: Interner::new(),
        preds: Arc::new(Vec::new()),
        clauses: Arc::new(Vec::new()),
        pred_by_fun: Arc::new(FxHashMap::default()),
        nmr_check,
        show: None,
        templates: Arc::new(Vec::new()),
        query: None,
        dynamic: Vec::new(),
        listing: Arc::new(listing_ids),
        facts: Arc::new(facts::FactTables::default()),
        region: None,
        probes: Arc::new(probe::Probes::default()),
        dcc: Arc::new(DccRules::default()),
    };
    program.dcc = Arc::new(dcc_rules(
        &mut low,
        rules
            .iter()
            .filter(|r| r.head.is_none())
            .map(|r| &r.body[..]),
    ));
    let mut templates = Vec::new();
    // show, templates, dynamic
    if !prog.show.is_empty() {
        let items = prog
            .show
            .iter()
            .map(|s| ShowItem {
                fun: low.syms.functor_named(&s.name, s.arity),
                negated: s.negated,
            })
            .collect();
        program.show = Some(ShowSet { items });
    }
    for p in &prog.preds {
        templates.push(Template {
            pattern: p.pattern.clone(),
            var_names: p.var_names.clone(),
            parts: template_parts(&p.text, &p.var_names),
            text: p.text.clone(),
            pos: p.pos.clone(),
        });
    }
    for k in &dynamic {
        program.dynamic.push(low.pred(k.clone(), Polarity::Pos));
    }
    let mut query_listing = None;
    if let Some(q) = query {
        let sort = opts.query.is_none();
        match low.query(q, !opts.no_nmr, sort) {
            Ok(qt) => program.query = Some(qt),
            Err(d) => diags.push(d),
        }
        query_listing = Some((q.goals.clone(), q.var_names.clone()));
    }
    let (mut syms, preds_v, clauses, by_fun) = low.into_parts();
    syms.freeze();
    program.templates = Arc::new(templates);
    program.symbols = syms;
    program.preds = Arc::new(preds_v);
    program.clauses = Arc::new(clauses);
    program.pred_by_fun = Arc::new(by_fun);
    program.facts = Arc::new(facts::FactTables::build(&program));
    program.probes = Arc::new(probe::analyze(&program));
    CompileOutput {
        program,
        diagnostics: diags,
        listing,
        query_listing,
    }
}

/// The dynamic consistency rules of the denials `bodies` (docs/scasp-engine.md §3.13): one
/// rule per user literal (`p(..)` or `not p(..)`) of each denial, whose body is the rest of
/// the denial with its user literals first. A denial with a goal the check cannot evaluate
/// against the partial model (`forall`, `findall`, `call/1`, a conjunction) gives no rules,
/// so it is checked by the NMR check only.
fn dcc_rules<'t>(low: &mut Lower, bodies: impl Iterator<Item = &'t [Term]>) -> DccRules {
    let mut out = DccRules::default();
    for (d, body) in bodies.enumerate() {
        for (j, t) in body.iter().enumerate() {
            let a = goal_atom(t);
            if classify(a) != Class::Pred {
                continue;
            }
            let neg = !std::ptr::eq(a, t);
            let mut slots: FxHashMap<VarId, VarSlot> = FxHashMap::default();
            let args = low.args(a, &mut slots);
            let fun = low.functor(a.name().unwrap_or(""), a.arity() as u32);
            let (mut lits, mut tests) = (Vec::new(), Vec::new());
            let mut usable = true;
            for (k, g) in body.iter().enumerate() {
                if k == j {
                    continue;
                }
                match low.goal(g, &mut slots) {
                    g @ (GoalTpl::Call(..) | GoalTpl::Not(..)) => lits.push(g),
                    GoalTpl::Builtin(BuiltinId::Call | BuiltinId::NotCall, _) => usable = false,
                    g @ GoalTpl::Builtin(..) => tests.push(g),
                    _ => usable = false,
                }
            }
            if !usable {
                break;
            }
            lits.extend(tests);
            out.by_trigger.entry((fun, neg)).or_default().push(DccRule {
                args,
                body: lits,
                nvars: slots.len() as u32,
                denial: d as u32,
            });
        }
    }
    out
}

/// ``scasp_predicate `p/1' does not exist`` (with a hint for `!` and `\+`).
///
/// DIVERGENCE: for `!/0` and `(\+)/1` the warning ends with a hint (docs/scasp-engine.md §1.3 asks for it); the
/// oracle prints the bare warning.
pub fn undefined_message(name: &str, arity: usize) -> String {
    let pi = pred_indicator(name, arity);
    let hint = match (name, arity) {
        ("!", 0) => " (hint: s(CASP) has no cut)",
        ("\\+", 1) => " (hint: use not/1 for negation in s(CASP))",
        _ => "",
    };
    format!("scasp_predicate `{pi}' does not exist{hint}")
}

/// Splits a `#pred` text into literal and variable parts: `@(V)`, `@(V:type)`, `{{V}}`.
pub fn template_parts(text: &str, names: &[Arc<str>]) -> Vec<TextPart> {
    let find = |n: &str| names.iter().position(|x| &**x == n).map(|i| i as u32);
    let mut parts = Vec::new();
    let mut lit = String::new();
    let mut rest = text;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix("@(")
            && let Some(end) = r.find(')')
        {
            let inner = &r[..end];
            let (v, ty) = match inner.split_once(':') {
                Some((v, t)) => (v.trim(), Some(t.trim().to_string())),
                None => (inner.trim(), None),
            };
            if let Some(idx) = find(v) {
                if !lit.is_empty() {
                    parts.push(TextPart::Lit(std::mem::take(&mut lit)));
                }
                parts.push(TextPart::Var { var: idx, ty });
                rest = &r[end + 1..];
                continue;
            }
        }
        if let Some(r) = rest.strip_prefix("{{")
            && let Some(end) = r.find("}}")
        {
            let v = r[..end].trim();
            if let Some(idx) = find(v) {
                if !lit.is_empty() {
                    parts.push(TextPart::Lit(std::mem::take(&mut lit)));
                }
                parts.push(TextPart::Var { var: idx, ty: None });
                rest = &r[end + 2..];
                continue;
            }
        }
        let c = rest.chars().next().unwrap_or(' ');
        lit.push(c);
        rest = &rest[c.len_utf8()..];
    }
    if !lit.is_empty() {
        parts.push(TextPart::Lit(lit));
    }
    parts
}

/// What lowering produces: symbols, preds, clauses and the `(functor, polarity)` map.
type LoweredParts = (
    Interner,
    Vec<Pred>,
    Vec<Clause>,
    FxHashMap<(FunId, Polarity), PredId>,
);

/// Where a term's names are interned while it is lowered to a template ([`term_tpl`]).
pub(crate) trait TplNames {
    /// The symbol of atom `n`.
    fn atom_sym(&mut self, n: &str) -> Sym;
    /// The functor `n/arity`.
    fn functor_id(&mut self, n: &str, arity: u32) -> FunId;
}

impl TplNames for Interner {
    fn atom_sym(&mut self, n: &str) -> Sym {
        self.intern(n)
    }
    fn functor_id(&mut self, n: &str, arity: u32) -> FunId {
        self.functor_named(n, arity)
    }
}

impl TplNames for Lower<'_> {
    fn atom_sym(&mut self, n: &str) -> Sym {
        self.intern(n)
    }
    fn functor_id(&mut self, n: &str, arity: u32) -> FunId {
        self.functor(n, arity)
    }
}

/// The template of `t`: variables numbered by first occurrence in `slots`, names interned
/// by `names`.
pub(crate) fn term_tpl<N: TplNames + ?Sized>(
    names: &mut N,
    t: &Term,
    slots: &mut FxHashMap<VarId, VarSlot>,
) -> TermTpl {
    crate::stack::grow(|| match t {
        Term::Var(v) => {
            let n = slots.len() as u32;
            TermTpl::Var(*slots.entry(*v).or_insert(VarSlot(n)))
        }
        Term::Atom(a) => TermTpl::Atom(names.atom_sym(a)),
        Term::Num(n) => TermTpl::Num(n.clone()),
        Term::Str(s) => TermTpl::Str(s.clone()),
        Term::Compound(n, args) => {
            let f = names.functor_id(n, args.len() as u32);
            TermTpl::Compound(f, args.iter().map(|a| term_tpl(names, a, slots)).collect())
        }
    })
}

/// Builds preds and clause templates. With `base` set (runtime queries), predicates and
/// symbols are looked up in that program instead: nothing is copied unless the query names
/// a new atom (then the interner is cloned once, see [`compile_query`]).
struct Lower<'b> {
    base: Option<&'b CompiledProgram>,
    cloned: bool,
    missing: bool,
    syms: Interner,
    preds: Vec<Pred>,
    clauses: Vec<Clause>,
    by_fun: FxHashMap<(FunId, Polarity), PredId>,
    user_keys: Vec<Key>,
    dynamic: Vec<Key>,
}

impl Lower<'_> {
    fn new(pred_list: &[Key], dynamic: &[Key]) -> Self {
        let mut l = Lower {
            base: None,
            cloned: false,
            missing: false,
            syms: Interner::new(),
            preds: Vec::new(),
            clauses: Vec::new(),
            by_fun: FxHashMap::default(),
            user_keys: pred_list.to_vec(),
            dynamic: dynamic.to_vec(),
        };
        // positive and dual preds of the user predicate list first, in order
        for k in pred_list {
            l.pred(k.clone(), Polarity::Pos);
            l.pred(k.clone(), Polarity::Neg);
        }
        l
    }

    fn intern(&mut self, n: &str) -> Sym {
        if let Some(b) = self.base
            && !self.cloned
        {
            if let Some(s) = b.symbols.lookup(n) {
                return s;
            }
            self.syms = b.symbols.clone();
            self.cloned = true;
        }
        self.syms.intern(n)
    }

    fn functor(&mut self, n: &str, arity: u32) -> FunId {
        if let Some(b) = self.base
            && !self.cloned
        {
            if let Some(f) = b
                .symbols
                .lookup(n)
                .and_then(|s| b.symbols.lookup_functor(s, arity))
            {
                return f;
            }
            self.syms = b.symbols.clone();
            self.cloned = true;
        }
        self.syms.functor_named(n, arity)
    }

    /// The predicate of `f` with `pol`, if it exists (either mode).
    fn find_pred(&self, f: FunId, pol: Polarity) -> Option<&Pred> {
        match self.base {
            Some(b) => b.lookup_pred(f, pol).map(|p| b.pred(p)),
            None => self
                .by_fun
                .get(&(f, pol))
                .map(|p| &self.preds[p.0 as usize]),
        }
    }

    fn pred(&mut self, k: Key, pol: Polarity) -> PredId {
        let f = self.functor(&k.0, k.1 as u32);
        if let Some(b) = self.base {
            return match b.lookup_pred(f, pol) {
                Some(p) => p,
                None => {
                    self.missing = true;
                    PredId(0)
                }
            };
        }
        self.pred_fun(f, pol)
    }

    fn pred_fun(&mut self, f: FunId, pol: Polarity) -> PredId {
        if let Some(&id) = self.by_fun.get(&(f, pol)) {
            return id;
        }
        let id = PredId(self.preds.len() as u32);
        let sym = self.syms.fun(f).sym;
        let name = self.syms.name(sym).to_string();
        let kind = pred_kind(&name);
        let key = (name.clone(), self.syms.fun_arity(f) as usize);
        self.preds.push(Pred {
            dynamic: self.dynamic.contains(&key),
            ..Pred::new(f, pol, kind, sym, name.starts_with("o_"))
        });
        self.by_fun.insert((f, pol), id);
        let other = match pol {
            Polarity::Pos => Polarity::Neg,
            Polarity::Neg => Polarity::Pos,
        };
        if let Some(&o) = self.by_fun.get(&(f, other)) {
            self.preds[id.0 as usize].complement = Some(o);
            self.preds[o.0 as usize].complement = Some(id);
        }
        let _ = &self.user_keys;
        id
    }

    fn clause(&mut self, gc: &GenClause) -> ClauseId {
        let pid = self.pred((gc.name.clone(), gc.head.len()), gc.polarity);
        let mut slots: FxHashMap<VarId, VarSlot> = FxHashMap::default();
        let head: Vec<TermTpl> = gc.head.iter().map(|t| self.tpl(t, &mut slots)).collect();
        let body: Vec<GoalTpl> = gc.body.iter().map(|g| self.goal(g, &mut slots)).collect();
        let id = ClauseId(self.clauses.len() as u32);
        let c = gc.lowered(&mut self.syms, pid, head, body, &slots);
        self.clauses.push(c);
        self.preds[pid.0 as usize].clauses.push(id);
        id
    }

    fn tpl(&mut self, t: &Term, slots: &mut FxHashMap<VarId, VarSlot>) -> TermTpl {
        term_tpl(self, t, slots)
    }

    fn args(&mut self, t: &Term, slots: &mut FxHashMap<VarId, VarSlot>) -> Vec<TermTpl> {
        crate::stack::grow(|| t.args().iter().map(|a| self.tpl(a, slots)).collect())
    }

    fn goal(&mut self, g: &Term, slots: &mut FxHashMap<VarId, VarSlot>) -> GoalTpl {
        if let Term::Compound(n, a) = g
            && &**n == "not"
            && a.len() == 1
        {
            let inner = &a[0];
            return match classify(inner) {
                Class::Builtin(BuiltinId::Is) => {
                    GoalTpl::Builtin(BuiltinId::NotIs, self.args(inner, slots))
                }
                Class::Builtin(BuiltinId::True) => GoalTpl::Builtin(BuiltinId::NotTrue, vec![]),
                Class::Builtin(BuiltinId::Fail) => GoalTpl::Builtin(BuiltinId::True, vec![]),
                Class::Builtin(BuiltinId::Call) => {
                    GoalTpl::Builtin(BuiltinId::NotCall, self.args(inner, slots))
                }
                // inf/2 and sup/2 always fail in 1.1.4, so their negation holds.
                Class::Builtin(BuiltinId::Inf | BuiltinId::Sup) => {
                    GoalTpl::Builtin(BuiltinId::True, vec![])
                }
                // `not findall(..)` always fails (docs/scasp-engine.md §3.2); so does a negated forall.
                Class::Findall | Class::Forall => GoalTpl::Builtin(BuiltinId::Fail, vec![]),
                Class::Builtin(b) => {
                    // negated comparisons are rejected by the loader; generated code
                    // never contains them. Keep a failing goal rather than panic.
                    let _ = b;
                    GoalTpl::Builtin(BuiltinId::Fail, vec![])
                }
                Class::Pred => {
                    let pid = self.pred(key_of(inner), Polarity::Neg);
                    GoalTpl::Not(pid, self.args(inner, slots))
                }
            };
        }
        match classify(g) {
            Class::Builtin(b) => GoalTpl::Builtin(b, self.args(g, slots)),
            Class::Forall => {
                let mut vars = Vec::new();
                let mut cur = g;
                loop {
                    match cur {
                        // A first argument that is not a variable stands for its variables,
                        // as in the reference (which copies it with the goal as if it were
                        // the variable): `forall(f(X, Y), G)` quantifies `X` and `Y`, and
                        // `forall(a, G)` just proves `G`. Peeling it here also keeps `cur`
                        // from being this same forall again (which recursed without end).
                        Term::Compound(n, a) if &**n == "forall" && a.len() == 2 => {
                            let mut tvars = Vec::new();
                            a[0].for_each_var(&mut |v| {
                                if !tvars.contains(&v) {
                                    tvars.push(v);
                                }
                            });
                            for v in tvars {
                                let n = slots.len() as u32;
                                vars.push(*slots.entry(v).or_insert(VarSlot(n)));
                            }
                            cur = &a[1];
                        }
                        _ => break,
                    }
                }
                let body = self.goal_conj(cur, slots);
                GoalTpl::Forall(vars, Box::new(body))
            }
            Class::Findall => {
                let a = g.args();
                let t = self.tpl(&a[0], slots);
                let body = self.goal_conj(&a[1], slots);
                let l = self.tpl(&a[2], slots);
                GoalTpl::Findall(t, Box::new(body), l)
            }
            Class::Pred => {
                let pid = self.pred(key_of(g), Polarity::Pos);
                GoalTpl::Call(pid, self.args(g, slots))
            }
        }
    }

    fn goal_conj(&mut self, g: &Term, slots: &mut FxHashMap<VarId, VarSlot>) -> GoalTpl {
        let mut gs = Vec::new();
        crate::program::flatten_conj(g, &mut gs);
        if gs.len() == 1 {
            let g0 = crate::program::body_literal(&gs[0], &dummy_pos())
                .unwrap_or_else(|_| gs[0].clone());
            return self.goal(&g0, slots);
        }
        let v = gs
            .iter()
            .map(|x| {
                let x = crate::program::body_literal(x, &dummy_pos()).unwrap_or_else(|_| x.clone());
                self.goal(&x, slots)
            })
            .collect();
        GoalTpl::Conj(v)
    }

    fn finish_preds(&mut self) {
        // is_user flags and indexes
        let n = self.preds.len();
        for i in 0..n {
            let p = &self.preds[i];
            let pos_has = match p.polarity {
                Polarity::Pos => !p.clauses.is_empty(),
                Polarity::Neg => p
                    .complement
                    .is_some_and(|c| !self.preds[c.0 as usize].clauses.is_empty()),
            };
            let is_user = pos_has || p.dynamic;
            let index = build_index(&self.clauses, &p.clauses, self.syms.fun_arity(p.fun));
            let p = &mut self.preds[i];
            p.is_user = is_user;
            p.index = index;
        }
    }

    fn query(&mut self, q: &Query, with_nmr: bool, sort: bool) -> Result<QueryTpl, Diagnostic> {
        let mut slots: FxHashMap<VarId, VarSlot> = FxHashMap::default();
        // slots follow the query's VarIds so that `literals` can use VarId(slot)
        for i in 0..q.var_names.len() {
            slots.insert(VarId(i as u32), VarSlot(i as u32));
        }
        let mut goals = Vec::new();
        for g in &q.goals {
            let a = goal_atom(g);
            let negated = !std::ptr::eq(a, g);
            if let Class::Pred = classify(a) {
                let f = self.functor(a.name().unwrap_or(""), a.arity() as u32);
                let defined = self
                    .find_pred(f, Polarity::Pos)
                    .is_some_and(|p| p.is_user || p.dynamic);
                if !defined {
                    let pi = pred_indicator(a.name().unwrap_or(""), a.arity());
                    return Err(Diagnostic::error(
                        DiagKind::ExistenceError { pred: pi.clone() },
                        Some(q.pos.clone()),
                        format!("scasp_predicate `{pi}' does not exist"),
                    ));
                }
            } else if matches!(classify(a), Class::Builtin(BuiltinId::Call))
                || negated && matches!(classify(a), Class::Builtin(BuiltinId::Inf | BuiltinId::Sup))
            {
                // `call/1` in a query and `not inf/sup(..)` are errors for the oracle (docs/scasp-engine.md §1.6)
                let pi = pred_indicator(a.name().unwrap_or(""), a.arity());
                let pi = if negated { format!("not {pi}") } else { pi };
                return Err(Diagnostic::error(
                    DiagKind::ExistenceError { pred: pi.clone() },
                    Some(q.pos.clone()),
                    format!("scasp_predicate `{pi}' does not exist"),
                ));
            }
            goals.push(self.goal(g, &mut slots));
        }
        if with_nmr {
            let p = self.pred(("o_nmr_check".into(), 0), Polarity::Pos);
            goals.push(GoalTpl::Call(p, vec![]));
        }
        let mut var_names = vec![None; slots.len()];
        for (v, s) in &slots {
            if let Some(n) = q.var_names.get(v.0 as usize)
                && &**n != "_"
            {
                var_names[s.0 as usize] = Some(n.clone());
            }
        }
        Ok(QueryTpl {
            goals,
            nvars: slots.len() as u32,
            var_names,
            literals: q.goals.clone(),
            with_nmr,
            sort_bindings: sort,
            pos: Some(q.pos.clone()),
        })
    }

    fn into_parts(self) -> LoweredParts {
        (self.syms, self.preds, self.clauses, self.by_fun)
    }
}

fn dummy_pos() -> SrcPos {
    SrcPos {
        file: Arc::from(""),
        line: 0,
        col: 0,
        offset: 0,
    }
}

pub(crate) fn pred_kind(name: &str) -> PredKind {
    if name == "o_nmr_check" {
        PredKind::NmrCheck
    } else if let Some(i) = name.strip_prefix("o_chk_") {
        PredKind::Chk(i.parse().unwrap_or(0))
    } else if let Some(rest) = name.strip_prefix("o__chk_") {
        PredKind::ChkClause(
            rest.split('_')
                .next()
                .and_then(|s| s.parse().ok())
                .unwrap_or(0),
        )
    } else if name == "abducible" || name == "o_abducible" {
        PredKind::Abducible
    } else {
        PredKind::User
    }
}

fn build_index(clauses: &[Clause], ids: &[ClauseId], arity: u32) -> FirstArgIndex {
    build_index_with(&|c: ClauseId| &clauses[c.0 as usize], ids, arity)
}

/// The first-argument index of clauses `ids` (looked up with `clause`).
pub(crate) fn build_index_with<'c>(
    clause: &dyn Fn(ClauseId) -> &'c Clause,
    ids: &[ClauseId],
    arity: u32,
) -> FirstArgIndex {
    let mut ix = FirstArgIndex::default();
    if arity == 0 || ids.len() < 2 {
        return ix;
    }
    let keys: Vec<Option<IndexKey>> = ids
        .iter()
        .map(|&c| IndexKey::of_tpl(&clause(c).head[0]))
        .collect();
    if keys.iter().all(Option::is_none) {
        return ix;
    }
    ix.enabled = true;
    // one pass: the clauses of each key, then merge in the variable clauses by clause order
    let mut own: FxHashMap<IndexKey, Vec<usize>> = FxHashMap::default();
    let mut var_pos: Vec<usize> = Vec::new();
    for (i, k) in keys.into_iter().enumerate() {
        match k {
            Some(k) => own.entry(k).or_default().push(i),
            None => var_pos.push(i),
        }
    }
    for (k, list) in own {
        let mut merged = Vec::with_capacity(list.len() + var_pos.len());
        let (mut a, mut b) = (0, 0);
        while a < list.len() || b < var_pos.len() {
            let take_own = b >= var_pos.len() || (a < list.len() && list[a] < var_pos[b]);
            if take_own {
                merged.push(ids[list[a]]);
                a += 1;
            } else {
                merged.push(ids[var_pos[b]]);
                b += 1;
            }
        }
        ix.by_key.insert(k, merged);
    }
    ix.var_clauses = var_pos.iter().map(|&i| ids[i]).collect();
    ix
}

/// Compiles a query against an already compiled program (server and library use). New
/// atoms are interned into a clone of the program's interner, returned when the query
/// needed any (`None` means the program's interner suffices). Apart from that clone, the
/// cost is proportional to the query, not to the program.
pub fn compile_query(
    prog: &CompiledProgram,
    q: &Query,
    with_nmr: bool,
    sort_bindings: bool,
) -> Result<(QueryTpl, Option<Interner>), Diagnostic> {
    let mut low = Lower {
        base: Some(prog),
        cloned: false,
        missing: false,
        syms: Interner::new(),
        preds: Vec::new(),
        clauses: Vec::new(),
        by_fun: FxHashMap::default(),
        user_keys: Vec::new(),
        dynamic: Vec::new(),
    };
    let qt = low.query(q, with_nmr, sort_bindings)?;
    if low.missing {
        // the query calls an undefined predicate inside a builtin (call/findall), or the
        // negation of a predicate without a dual: the solver has no `Pred` for it
        return Err(Diagnostic::error(
            DiagKind::ExistenceError { pred: "?".into() },
            Some(q.pos.clone()),
            "the query calls a predicate the program does not define".to_string(),
        ));
    }
    let ext = if low.cloned { Some(low.syms) } else { None };
    Ok((qt, ext))
}

/// The `--dump-rules` text: one clause per line as `Head-[Body]` (SWI default operators,
/// `not(..)` canonical, variables `A`, `B`, ... by first occurrence), then `query([...])`
/// with query variables as `$'X'`.
pub fn dump_rules(out: &CompileOutput) -> String {
    let mut s = String::new();
    for gc in &out.listing {
        let t = gc.listing_term();
        s.push_str(&write_numbered(&t));
        s.push('\n');
    }
    if let Some((goals, names)) = &out.query_listing {
        let lits: Vec<Term> = goals
            .iter()
            .map(|g| {
                g.map_vars(&mut |v| {
                    let n = names
                        .get(v.0 as usize)
                        .map(|x| x.to_string())
                        .unwrap_or_else(|| "_".into());
                    Term::compound("$", vec![Term::atom(&n)])
                })
            })
            .collect();
        let t = Term::compound("query", vec![Term::list(lits, Term::atom("[]"))]);
        s.push_str(&write_numbered(&t));
        s.push('\n');
    }
    s
}

fn write_numbered(t: &Term) -> String {
    let vs = t.vars();
    let names: FxHashMap<VarId, String> = vs
        .iter()
        .enumerate()
        .map(|(i, v)| (*v, letter_name(i as u64)))
        .collect();
    let var = move |v: VarId| names.get(&v).cloned().unwrap_or_else(|| "_".into());
    listing_style(t, 1200, &var)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::program::{NoFiles, parse_program_with};

    /// Compiles `src` and compares the `--dump-rules` lines that start with `prefix`
    /// (all lines when `prefix` is empty) with `expected`.
    #[track_caller]
    fn check(src: &str, prefix: &str, expected: &[&str]) {
        let (p, d) = parse_program_with("t.pl", src, &NoFiles);
        assert!(d.iter().all(|d| !d.is_error()), "{d:?}");
        let out = compile(&p, &CompileOptions::default());
        let text = dump_rules(&out);
        let got: Vec<&str> = text.lines().filter(|l| l.starts_with(prefix)).collect();
        assert_eq!(got, expected, "\nfull listing:\n{text}");
    }

    #[test]
    fn fact_duals_use_disequalities() {
        check(
            "edge(a,b). edge(b,c). ?- edge(X,Y).",
            "not(",
            &[
                "not(o_edge_1(A,B))-[A\\=a]",
                "not(o_edge_1(A,B))-[A=a,B\\=b]",
                "not(o_edge_2(A,B))-[A\\=b]",
                "not(o_edge_2(A,B))-[A=b,B\\=c]",
                "not(edge(A,B))-[not(o_edge_1(A,B)),not(o_edge_2(A,B))]",
                "not(o_false)-[]",
            ],
        );
    }

    #[test]
    fn body_variables_give_forall() {
        check(
            "reach(X,Y) :- edge(X,Y). reach(X,Y) :- edge(X,Z), reach(Z,Y). edge(a,b). ?- reach(a,Y).",
            "not(o_reach",
            &[
                "not(o_reach_1(A,B))-[not(edge(A,B))]",
                "not(o_reach_2_vh3(A,B,C))-[not(edge(A,C))]",
                "not(o_reach_2_vh3(A,B,C))-[edge(A,C),not(reach(C,B))]",
                "not(o_reach_2(A,B))-[forall(C,not(o_reach_2_vh3(A,B,C)))]",
            ],
        );
    }

    #[test]
    fn builtins_are_negated_pairwise() {
        check(
            "p(X) :- X > 1, X =< 5, Y is X + 1, Y \\= 3, X #= 2. ?- p(X).",
            "not(o_p_1_vh2",
            &[
                "not(o_p_1_vh2(A,B))-[A=<1]",
                "not(o_p_1_vh2(A,B))-[A>1,A>5]",
                "not(o_p_1_vh2(A,B))-[A>1,A=<5,not(B is A+1)]",
                "not(o_p_1_vh2(A,B))-[A>1,A=<5,B is A+1,B=3]",
                "not(o_p_1_vh2(A,B))-[A>1,A=<5,B is A+1,B\\=3,#<>(A,2)]",
            ],
        );
    }

    #[test]
    fn undefined_predicates_get_a_dual_fact_and_a_warning() {
        let (p, _) = parse_program_with("t.pl", "p :- q(1). ?- p.", &NoFiles);
        let out = compile(&p, &CompileOptions::default());
        assert!(dump_rules(&out).contains("\nnot(q(A))-[]\n"));
        assert_eq!(out.diagnostics.len(), 1);
        assert_eq!(
            out.diagnostics[0].message,
            "scasp_predicate `q/1' does not exist"
        );
        let out = compile(
            &p,
            &CompileOptions {
                dynamic: vec![("q".into(), 1)],
                ..Default::default()
            },
        );
        assert!(out.diagnostics.is_empty());
    }

    #[test]
    fn odd_loops_and_denials_make_checks() {
        check(
            "p :- not q. q :- not p. r :- not r, p. :- p, q. ?- q.",
            "o_nmr_check",
            &["o_nmr_check-[not(o_chk_1),not(o_chk_2)]"],
        );
        check(
            "p :- not q. q :- not p. r :- not r, p. :- p, q. ?- q.",
            "not(o__chk",
            &[
                "not(o__chk_1_1)-[not(p)]",
                "not(o__chk_1_1)-[p,not(q)]",
                "not(o__chk_2_1)-[r]",
                "not(o__chk_2_1)-[not(r),not(p)]",
            ],
        );
    }

    #[test]
    fn classical_negation_adds_a_denial_only_when_both_occur() {
        check(
            "-p(X) :- q(X). q(a). ?- q(X).",
            "o_nmr_check",
            &["o_nmr_check-[]"],
        );
        check(
            "-p(X) :- q(X). p(b). q(a). ?- q(X).",
            "not(o__chk_1_1",
            &[
                "not(o__chk_1_1_vh1(A))-[not('-p'(A))]",
                "not(o__chk_1_1_vh1(A))-['-p'(A),not(p(A))]",
                "not(o__chk_1_1)-[forall(A,not(o__chk_1_1_vh1(A)))]",
            ],
        );
    }

    #[test]
    fn query_is_checked_and_listed() {
        let (p, _) = parse_program_with("t.pl", "p(a). ?- p(X), not p(b), X \\= c.", &NoFiles);
        let out = compile(&p, &CompileOptions::default());
        assert!(dump_rules(&out).ends_with("query([p($'X'),not(p(b)),$'X'\\=c])\n"));
        let q = out.program.query.as_ref().unwrap();
        assert_eq!(q.goals.len(), 4);
        assert!(matches!(q.goals[1], GoalTpl::Not(..)));
        assert!(matches!(
            q.goals[2],
            GoalTpl::Builtin(BuiltinId::NotUnify, _)
        ));
        assert!(matches!(q.goals[3], GoalTpl::Call(p, _) if p == out.program.nmr_check));
        let (p, _) = parse_program_with("t.pl", "p(a). ?- foo(X).", &NoFiles);
        let out = compile(&p, &CompileOptions::default());
        assert!(
            out.diagnostics
                .iter()
                .any(|d| d.is_error() && d.message == "scasp_predicate `foo/1' does not exist")
        );
    }

    #[test]
    fn runtime_queries_resolve_against_the_program() {
        let (p, _) = parse_program_with("t.pl", "c(a). c(b). d(X) :- not c(X).", &NoFiles);
        let prog = compile(&p, &CompileOptions::default()).program;
        let q = crate::program::parse_query("q", "c(X), d(a), not c(b)").unwrap();
        let (qt, ext) = compile_query(&prog, &q, true, false).unwrap();
        assert!(ext.is_none());
        assert_eq!(qt.goals.len(), 4);
        assert!(!qt.sort_bindings);
        let q = crate::program::parse_query("q", "c(zzz)").unwrap();
        let (qt, ext) = compile_query(&prog, &q, false, false).unwrap();
        let ext = ext.expect("a new atom extends the interner");
        match &qt.goals[0] {
            GoalTpl::Call(_, args) => match args[0] {
                TermTpl::Atom(s) => assert_eq!(ext.name(s), "zzz"),
                ref t => panic!("{t:?}"),
            },
            g => panic!("{g:?}"),
        }
        let q = crate::program::parse_query("q", "nope(1)").unwrap();
        assert!(compile_query(&prog, &q, true, false).is_err());
        let q = crate::program::parse_query("q", "findall(X, nope(X), L)").unwrap();
        assert!(compile_query(&prog, &q, true, false).is_err());
    }

    #[test]
    fn lowering_builds_indexes_and_links_polarities() {
        let (p, _) =
            parse_program_with("t.pl", "c(a). c(b). c(X) :- d(X). d(z). ?- c(X).", &NoFiles);
        let out = compile(&p, &CompileOptions::default());
        let prog = &out.program;
        let pid = prog.lookup_pred_named("c", 1, Polarity::Pos).unwrap();
        let pr = prog.pred(pid);
        assert!(pr.is_user && pr.index.enabled);
        let a = prog.symbols.lookup("a").unwrap();
        assert_eq!(pr.index.lookup(&IndexKey::Atom(a)).len(), 2);
        let dual = pr.complement.unwrap();
        assert_eq!(prog.pred(dual).polarity, Polarity::Neg);
        assert!(prog.pred(dual).is_user);
    }
}

#[cfg(test)]
mod robustness {
    use super::*;
    use crate::program::{NoFiles, parse_program_with};

    /// Random programs built from s(CASP) tokens: reading, compiling and listing never
    /// panic (the proptest/fuzz targets in `tests/` cover the reader on arbitrary bytes).
    #[test]
    fn random_token_programs_compile_without_panics() {
        const VOCAB: &[&str] = &[
            "p",
            "q",
            "r(",
            "s(",
            "X",
            "Y",
            "_",
            "a",
            "1",
            "-",
            "not ",
            ",",
            ")",
            "(",
            ":-",
            ".\n",
            "?-",
            "[",
            "]",
            "|",
            "=",
            "\\=",
            "is",
            "+",
            "#=",
            "#>",
            ":- ",
            "#show ",
            "#abducible ",
            "#pred ",
            "::",
            "'t @(X)'",
            "/",
            "forall(",
            "findall(",
            "call(",
            "-p(",
            "0.5",
            "3r4",
            "1/0",
            "{",
            "}",
            ";",
            "->",
            "\"s\"",
        ];
        let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        for _ in 0..1500 {
            let n = (next() % 40) as usize;
            let mut src = String::new();
            for _ in 0..n {
                src.push_str(VOCAB[(next() % VOCAB.len() as u64) as usize]);
                if next() % 3 == 0 {
                    src.push(' ');
                }
            }
            src.push_str(".\n");
            let (p, _) = parse_program_with("r.pl", &src, &NoFiles);
            let out = compile(&p, &CompileOptions::default());
            let _ = dump_rules(&out);
            let out = compile_with(
                &p,
                &CompileOptions {
                    plain_dual: true,
                    ..Default::default()
                },
                OlonSearch::Complete,
            );
            let _ = dump_rules(&out);
        }
        // well-formed random programs (most clauses parse): predicates p..t of arity 0-2
        let mut ok = 0;
        for _ in 0..600 {
            let mut src = String::new();
            let atom = |r: u64| -> String {
                let name = ["p", "q", "r", "s", "-t"][(r % 5) as usize];
                match (r >> 3) % 3 {
                    0 => name.to_string(),
                    1 => format!(
                        "{name}({})",
                        ["X", "a", "f(Y)", "_"][((r >> 5) % 4) as usize]
                    ),
                    _ => format!(
                        "{name}({}, {})",
                        ["X", "b", "Y"][((r >> 5) % 3) as usize],
                        ["Y", "c", "X"][((r >> 7) % 3) as usize]
                    ),
                }
            };
            for _ in 0..(next() % 6) {
                let h = atom(next());
                let body: Vec<String> = (0..(next() % 4))
                    .map(|_| {
                        let r = next();
                        match r % 5 {
                            0 => format!("not {}", atom(r >> 8)),
                            1 => "X \\= Y".to_string(),
                            2 => "Y is X + 1".to_string(),
                            _ => atom(r >> 8),
                        }
                    })
                    .collect();
                if next() % 7 == 0 && !body.is_empty() {
                    src.push_str(&format!(":- {}.\n", body.join(", ")));
                } else if body.is_empty() {
                    src.push_str(&format!("{h}.\n"));
                } else {
                    src.push_str(&format!("{h} :- {}.\n", body.join(", ")));
                }
            }
            src.push_str(&format!("?- {}.\n", atom(next())));
            let (p, d) = parse_program_with("r.pl", &src, &NoFiles);
            ok += d.iter().all(|d| !d.is_error()) as u32;
            let out = compile(&p, &CompileOptions::default());
            let _ = dump_rules(&out);
            let _ = compile_with(&p, &CompileOptions::default(), OlonSearch::Complete);
        }
        assert!(
            ok > 400,
            "only {ok} of the generated programs were read without errors"
        );
    }
}
