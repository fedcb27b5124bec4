//! The program model after reading (docs/scasp-engine.md §1.3–§1.6, §2.6, §6.6).
//!
//! [`parse_program`] reads a text (and its `#include`s) into a [`Program`]: rules (facts,
//! rules and denials, in program order, with the abducible rules where their directive
//! was), the last query, `#show` and `#pred` directives, plus diagnostics. It applies the
//! oracle loader's rewrites (terms README): integer fractions `A/B` become rationals, atoms
//! starting with `_` get the prefix `o_`, atoms written with surrounding quote characters
//! lose them, the `.=.` CLP(Q) spellings become `#=` etc., and `-p(..)` becomes the
//! predicate `'-p'(..)` (classical negation, docs/scasp-engine.md §1.5). Constructs s(CASP) does not have
//! (`;`, `->`, `write/1`, `nl/0`, `not` over builtins other than `is`) are compile
//! errors here, where the oracle crashes (docs/scasp-engine.md §1.7).

use crate::error::{DiagKind, Diagnostic};
use crate::syntax::ast::{Number, QUOTED_NIL, ReadClause, SrcPos, Term};
use crate::syntax::parser::read_clauses;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One rule: a fact, a rule or a denial (`head == None`).
#[derive(Clone, Debug)]
pub struct Rule {
    /// The head atom (`'-p'(..)` for classical negation); `None` for a denial `:- B`.
    pub head: Option<Term>,
    /// Body literals in order: atoms, `not(A)`, builtins, `findall/3`, `forall/2`.
    pub body: Vec<Term>,
    /// Source names of the variables, by [`VarId`].
    pub var_names: Vec<Arc<str>>,
    /// Where the clause starts.
    pub pos: SrcPos,
    /// True for rules the loader generated (abducible rules).
    pub generated: bool,
}

/// The query (`?- Q.` or `--query`).
#[derive(Clone, Debug)]
pub struct Query {
    /// Literals in order (`'-p'(..)` for classical negation, `not(A)` for negation).
    pub goals: Vec<Term>,
    /// Source names of the variables, by [`VarId`].
    pub var_names: Vec<Arc<str>>,
    /// Where the query starts.
    pub pos: SrcPos,
}

/// One `#show` item: `p/n` or `not p/n`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShowSpec {
    /// Predicate name (`-p` for classical negation).
    pub name: String,
    /// Arity.
    pub arity: u32,
    /// True for `not p/n`.
    pub negated: bool,
}

/// A `#pred Pattern :: 'Text'` directive.
#[derive(Clone, Debug)]
pub struct PredDirective {
    /// The pattern (`p(X)`, `not p(X)`, `'-p'(X)`).
    pub pattern: Term,
    /// The text.
    pub text: String,
    /// Source names of the pattern variables.
    pub var_names: Vec<Arc<str>>,
    /// Where the directive is.
    pub pos: SrcPos,
}

/// A program after reading.
#[derive(Clone, Debug, Default)]
pub struct Program {
    /// The main file name as given.
    pub file: String,
    /// Rules in program order.
    pub rules: Vec<Rule>,
    /// The last query, if any.
    pub query: Option<Query>,
    /// `#show` items in order.
    pub show: Vec<ShowSpec>,
    /// `#pred` directives in order.
    pub preds: Vec<PredDirective>,
    /// Abducible atoms, in directive order.
    pub abducibles: Vec<Term>,
    /// Predicates declared dynamic (docs/scasp-engine.md §6.6), as `(name, arity)`.
    pub dynamic: Vec<(String, u32)>,
}

/// How to find included files.
pub trait SourceLoader {
    /// The text of `path`, or an error message.
    fn load(&self, path: &Path) -> Result<String, String>;
}

/// Loads include files from the file system.
pub struct FsLoader;

impl SourceLoader for FsLoader {
    fn load(&self, path: &Path) -> Result<String, String> {
        std::fs::read_to_string(path).map_err(|e| e.to_string())
    }
}

/// A loader that finds nothing (for programs given as text without a file system).
pub struct NoFiles;

impl SourceLoader for NoFiles {
    fn load(&self, path: &Path) -> Result<String, String> {
        Err(format!("{} does not exist", path.display()))
    }
}

/// Reads program text `src` named `name`; `#include`s are resolved relative to `name`'s
/// directory through the file system. Returns the program and all diagnostics (syntax
/// errors, invalid directives, unsupported constructs). The program is usable only when no
/// diagnostic is an error.
pub fn parse_program(name: &str, src: &str) -> (Program, Vec<Diagnostic>) {
    parse_program_with(name, src, &FsLoader)
}

/// Like [`parse_program`] with an explicit include loader.
pub fn parse_program_with(
    name: &str,
    src: &str,
    loader: &dyn SourceLoader,
) -> (Program, Vec<Diagnostic>) {
    let mut b = Builder {
        prog: Program {
            file: name.to_string(),
            ..Default::default()
        },
        diags: Vec::new(),
        loader,
        depth: 0,
    };
    b.text(name, src);
    // report in source order (syntax errors are found before the clauses are processed)
    let mut diags = b.diags;
    diags.sort_by_key(|d| d.pos.as_ref().map(|p| (p.file.to_string(), p.offset)));
    (b.prog, diags)
}

/// Reads a `--query` text (`"p(X), not q(X)"`, with or without `?-` and final `.`).
pub fn parse_query(name: &str, src: &str) -> Result<Query, Diagnostic> {
    let s = src.trim();
    let s = s.strip_prefix("?-").unwrap_or(s);
    let rc = crate::syntax::parser::read_term(name, s)?;
    let mut diags = Vec::new();
    let term = rewrite(&rc.term, &rc.pos, &mut diags);
    if let Some(d) = diags.into_iter().next() {
        return Err(d);
    }
    let mut goals = Vec::new();
    flatten_conj(&term, &mut goals);
    let mut out = Vec::new();
    for g in goals {
        out.push(body_literal(&g, &rc.pos)?);
    }
    Ok(Query {
        goals: out,
        var_names: name_anonymous(rc.var_names),
        pos: rc.pos,
    })
}

/// Names the anonymous variables of a query `_V0`, `_V1`, ... in the order they occur, as
/// the reference's reader does (`bind_anon/2`), so that the query, the model and the
/// bindings show them by name (`_V0 = unloaded`).
pub(crate) fn name_anonymous(mut names: Vec<Arc<str>>) -> Vec<Arc<str>> {
    let mut i = 0;
    for n in names.iter_mut() {
        if &**n == "_" {
            *n = Arc::from(format!("_V{i}"));
            i += 1;
        }
    }
    names
}

/// The fact clause `rc` is, as [`parse_program_with`] would add it to a program's rules
/// (the same checks and rewrites, by the same code): `None` unless it is a fact (a head,
/// no body) and gives no diagnostic and nothing else (query, directive).
pub(crate) fn fact_rule(rc: ReadClause) -> Option<Rule> {
    let mut b = Builder {
        prog: Program::default(),
        diags: Vec::new(),
        loader: &NoFiles,
        depth: 0,
    };
    b.clause("", rc);
    let p = b.prog;
    if !b.diags.is_empty()
        || p.rules.len() != 1
        || p.query.is_some()
        || !p.show.is_empty()
        || !p.preds.is_empty()
        || !p.abducibles.is_empty()
        || !p.dynamic.is_empty()
    {
        return None;
    }
    let r = p.rules.into_iter().next()?;
    (r.head.is_some() && r.body.is_empty() && !r.generated).then_some(r)
}

struct Builder<'a> {
    prog: Program,
    diags: Vec<Diagnostic>,
    loader: &'a dyn SourceLoader,
    depth: u32,
}

impl Builder<'_> {
    fn text(&mut self, name: &str, src: &str) {
        let (clauses, errs) = read_clauses(name, src);
        self.diags.extend(errs);
        for c in clauses {
            self.clause(name, c);
        }
    }

    fn err(&mut self, kind: DiagKind, pos: &SrcPos, msg: String) {
        self.diags
            .push(Diagnostic::error(kind, Some(pos.clone()), msg));
    }

    fn clause(&mut self, file: &str, rc: ReadClause) {
        let mut diags = Vec::new();
        let term = rewrite(&rc.term, &rc.pos, &mut diags);
        if !diags.is_empty() {
            self.diags.extend(diags);
            return;
        }
        let pos = rc.pos.clone();
        match &term {
            Term::Compound(n, a) if &**n == ":-" && a.len() == 2 => {
                self.rule(Some(&a[0]), &a[1], &rc, pos)
            }
            Term::Compound(n, a) if &**n == ":-" && a.len() == 1 => {
                if a[0].is_functor("use_module", 1) {
                    return;
                }
                self.rule(None, &a[0], &rc, pos)
            }
            Term::Compound(n, a) if &**n == "?-" && a.len() == 1 => {
                let mut goals = Vec::new();
                flatten_conj(&a[0], &mut goals);
                let mut lits = Vec::new();
                for g in &goals {
                    match body_literal(g, &pos) {
                        Ok(l) => lits.push(l),
                        Err(d) => {
                            self.diags.push(d);
                            return;
                        }
                    }
                }
                self.prog.query = Some(Query {
                    goals: lits,
                    var_names: name_anonymous(rc.var_names.clone()),
                    pos,
                });
            }
            Term::Compound(n, a) if &**n == "#" && a.len() == 1 => {
                self.directive(file, &a[0], &rc, pos)
            }
            t if t.is_callable() => self.rule_head_body(t, &[], &rc, pos),
            _ => self.err(
                DiagKind::Unsupported,
                &pos,
                "s(CASP): a clause must be an atom or compound (no number, string or variable)"
                    .into(),
            ),
        }
    }

    fn rule(&mut self, head: Option<&Term>, body: &Term, rc: &ReadClause, pos: SrcPos) {
        let mut goals = Vec::new();
        flatten_conj(body, &mut goals);
        match head {
            Some(h) => self.rule_head_body(h, &goals, rc, pos),
            None => {
                let mut lits = Vec::new();
                for g in &goals {
                    match body_literal(g, &pos) {
                        Ok(l) => lits.push(l),
                        Err(d) => return self.diags.push(d),
                    }
                }
                self.prog.rules.push(Rule {
                    head: None,
                    body: lits,
                    var_names: rc.var_names.clone(),
                    pos,
                    generated: false,
                });
            }
        }
    }

    fn rule_head_body(&mut self, head: &Term, goals: &[Term], rc: &ReadClause, pos: SrcPos) {
        let h = match head_atom(head) {
            Some(h) => h,
            None => {
                return self.err(
                    DiagKind::Unsupported,
                    &pos,
                    "s(CASP): the head of a clause must be an atom or compound".into(),
                );
            }
        };
        let mut lits = Vec::new();
        for g in goals {
            match body_literal(g, &pos) {
                Ok(l) => lits.push(l),
                Err(d) => return self.diags.push(d),
            }
        }
        self.prog.rules.push(Rule {
            head: Some(h),
            body: lits,
            var_names: rc.var_names.clone(),
            pos,
            generated: false,
        });
    }

    fn directive(&mut self, file: &str, d: &Term, rc: &ReadClause, pos: SrcPos) {
        match d {
            Term::Compound(n, a) if a.len() == 1 && &**n == "show" => {
                let mut items = Vec::new();
                flatten_conj(&a[0], &mut items);
                for it in items {
                    let (negated, pi) = match &it {
                        Term::Compound(n, a) if &**n == "not" && a.len() == 1 => {
                            (true, a[0].clone())
                        }
                        t => (false, t.clone()),
                    };
                    match &pi {
                        Term::Compound(s, a) if &**s == "/" && a.len() == 2 => {
                            let name = match &a[0] {
                                Term::Atom(x) => Some(x.to_string()),
                                Term::Compound(m, b) if &**m == "-" && b.len() == 1 => b[0]
                                    .name()
                                    .filter(|_| b[0].arity() == 0)
                                    .map(|x| format!("-{x}")),
                                _ => None,
                            };
                            let arity = match &a[1] {
                                Term::Num(Number::Int(i)) if *i >= 0 => Some(*i as u32),
                                _ => None,
                            };
                            if let (Some(name), Some(arity)) = (name, arity) {
                                let s = ShowSpec {
                                    name,
                                    arity,
                                    negated,
                                };
                                if !self.prog.show.contains(&s) {
                                    self.prog.show.push(s);
                                }
                                continue;
                            }
                        }
                        _ => {}
                    }
                    self.err(
                        DiagKind::InvalidDirective,
                        &pos,
                        "sCASP: invalid directive show".into(),
                    );
                }
            }
            Term::Compound(n, a) if a.len() == 1 && &**n == "pred" => match &a[0] {
                Term::Compound(m, b) if &**m == "::" && b.len() == 2 => {
                    let text = match &b[1] {
                        Term::Atom(t) | Term::Str(t) => t.to_string(),
                        _ => {
                            return self.err(
                                DiagKind::InvalidDirective,
                                &pos,
                                "sCASP: invalid directive pred".into(),
                            );
                        }
                    };
                    let pattern = head_atom_or_not(&b[0]);
                    match pattern {
                        Some(p) => self.prog.preds.push(PredDirective {
                            pattern: p,
                            text,
                            var_names: rc.var_names.clone(),
                            pos,
                        }),
                        None => self.err(
                            DiagKind::InvalidDirective,
                            &pos,
                            "sCASP: invalid directive pred".into(),
                        ),
                    }
                }
                _ => self.err(
                    DiagKind::InvalidDirective,
                    &pos,
                    "sCASP: invalid directive pred".into(),
                ),
            },
            Term::Compound(n, a) if a.len() == 1 && &**n == "abducible" => {
                let Some(atom) = head_atom(&a[0]) else {
                    return self.err(
                        DiagKind::InvalidDirective,
                        &pos,
                        "sCASP: invalid directive abducible".into(),
                    );
                };
                self.abducible(atom, rc, pos);
            }
            Term::Compound(n, a) if a.len() == 1 && &**n == "table" => {}
            Term::Compound(n, a) if a.len() == 1 && &**n == "include" => {
                let target = match &a[0] {
                    Term::Atom(f) | Term::Str(f) => f.to_string(),
                    _ => {
                        return self.err(
                            DiagKind::InvalidDirective,
                            &pos,
                            "sCASP: invalid directive include".into(),
                        );
                    }
                };
                self.include(file, &target, &pos);
            }
            t => {
                let name = t
                    .name()
                    .map(|s| s.to_string())
                    .unwrap_or_else(|| "?".into());
                self.err(
                    DiagKind::InvalidDirective,
                    &pos,
                    format!("sCASP: invalid directive {name}"),
                );
            }
        }
    }

    fn include(&mut self, from: &str, target: &str, pos: &SrcPos) {
        if self.depth > 32 {
            return self.err(
                DiagKind::Io,
                pos,
                format!("s(CASP): include nesting too deep at {target}"),
            );
        }
        let base = Path::new(from)
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default();
        let cand: PathBuf = if Path::new(target).is_absolute() {
            PathBuf::from(target)
        } else {
            base.join(target)
        };
        for ext in [".asp", ".pl", ""] {
            let p = PathBuf::from(format!("{}{ext}", cand.display()));
            if let Ok(text) = self.loader.load(&p) {
                let name = p.display().to_string();
                self.depth += 1;
                self.text(&name, &text);
                self.depth -= 1;
                return;
            }
        }
        self.err(
            DiagKind::Io,
            pos,
            format!("s(CASP): include file {target} does not exist"),
        );
    }

    /// `#abducible p(X)`: the four rules of docs/scasp-engine.md §2.6.
    fn abducible(&mut self, atom: Term, rc: &ReadClause, pos: SrcPos) {
        let name = atom.name().unwrap_or("").to_string();
        let twin = Term::compound(&format!("o_{}", strip_o(&name, true)), atom.args().to_vec());
        let abd = Term::compound("abducible", vec![atom.clone()]);
        let o_abd = Term::compound("o_abducible", vec![atom.clone()]);
        let not = |t: &Term| Term::compound("not", vec![t.clone()]);
        let rules = [
            (atom.clone(), vec![not(&twin), abd.clone()]),
            (twin.clone(), vec![not(&atom)]),
            (abd.clone(), vec![not(&o_abd)]),
            (o_abd.clone(), vec![not(&abd)]),
        ];
        for (h, b) in rules {
            self.prog.rules.push(Rule {
                head: Some(h),
                body: b,
                var_names: rc.var_names.clone(),
                pos: pos.clone(),
                generated: true,
            });
        }
        self.prog.abducibles.push(atom);
    }
}

/// `o_p` for the abducible twin of `p`: the oracle prints `o_` + name.
fn strip_o(name: &str, _twin: bool) -> &str {
    name
}

/// Splits a `,`-conjunction into its conjuncts.
pub fn flatten_conj(t: &Term, out: &mut Vec<Term>) {
    crate::stack::grow(|| match t {
        Term::Compound(n, a) if &**n == "," && a.len() == 2 => {
            flatten_conj(&a[0], out);
            flatten_conj(&a[1], out);
        }
        t => out.push(t.clone()),
    })
}

/// A head atom: callable, with `-p(..)` turned into `'-p'(..)`.
fn head_atom(t: &Term) -> Option<Term> {
    match t {
        Term::Compound(n, a) if &**n == "-" && a.len() == 1 && a[0].is_callable() => {
            let inner = &a[0];
            Some(Term::compound(
                &format!("-{}", inner.name()?),
                inner.args().to_vec(),
            ))
        }
        t if t.is_callable() => Some(t.clone()),
        _ => None,
    }
}

fn head_atom_or_not(t: &Term) -> Option<Term> {
    match t {
        Term::Compound(n, a) if &**n == "not" && a.len() == 1 => {
            Some(Term::compound("not", vec![head_atom(&a[0])?]))
        }
        t => head_atom(t),
    }
}

/// Builtins that have a dual and may appear in bodies (docs/scasp-engine.md §1.6, §2.3 item 4).
const COMPARISONS: &[&str] = &[
    "=", "\\=", "<", ">", "=<", ">=", "#=", "#<>", "#<", "#>", "#=<", "#>=", "=:=", "=\\=", "@<",
    "@>", "@=<", "@>=",
];

/// True for the builtin comparison goals (`=`, `<`, `#=`, `=:=`, `@<`, ...).
pub fn is_comparison(t: &Term) -> bool {
    t.arity() == 2 && t.name().is_some_and(|n| COMPARISONS.contains(&n))
}

fn unsupported(pos: &SrcPos, msg: String) -> Diagnostic {
    Diagnostic::error(DiagKind::Unsupported, Some(pos.clone()), msg)
}

/// Checks and normalizes one body literal.
pub fn body_literal(t: &Term, pos: &SrcPos) -> Result<Term, Diagnostic> {
    let name = t.name().unwrap_or("");
    let ar = t.arity();
    match (name, ar) {
        _ if matches!(t, Term::Var(_)) => {
            Err(unsupported(pos, "s(CASP): a variable is not allowed as a body goal (use call/1)".into()))
        }
        _ if !t.is_callable() => Err(unsupported(pos, "s(CASP): a number or string is not a goal".into())),
        // DIVERGENCE: the oracle reports `invalid_predicate` for `;` and then crashes with a
        // stack overflow (also for `->`, `write/1`, `nl/0` and `not` over a comparison,
        // docs/scasp-engine.md §1.7); the engine rejects these constructs with a compile error instead.
        (";", 2) | ("|", 2) => Err(unsupported(
            pos,
            "s(CASP): disjunction (;) is not supported in rule bodies; write one rule per alternative".into(),
        )),
        ("->", 2) | ("*->", 2) => Err(unsupported(
            pos,
            "s(CASP): if-then-else (->) is not supported; use separate rules with negation".into(),
        )),
        ("write", 1) | ("writeln", 1) | ("print", 1) | ("writef", 2) | ("writef", 1) | ("nl", 0) | ("format", 1)
        | ("format", 2) => Err(unsupported(
            pos,
            format!("s(CASP): {name}/{ar} (output side effects) is not supported in s(CASP) programs"),
        )),
        ("-", 1) => match head_atom(t) {
            Some(a) => Ok(a),
            None => Err(unsupported(pos, "s(CASP): classical negation -X needs an atom or compound".into())),
        },
        ("not", 1) => {
            let inner = &t.args()[0];
            let inner = match inner {
                Term::Compound(n, a) if &**n == "-" && a.len() == 1 => head_atom(inner).unwrap_or_else(|| inner.clone()),
                x => x.clone(),
            };
            if matches!(inner, Term::Var(_)) || !inner.is_callable() {
                return Err(unsupported(pos, "s(CASP): not/1 needs an atom or compound".into()));
            }
            if is_comparison(&inner) {
                return Err(unsupported(
                    pos,
                    format!(
                        "s(CASP): negation of the builtin {}/2 is not supported; write its complement instead (the reference system crashes here)",
                        inner.name().unwrap_or("")
                    ),
                ));
            }
            let iname = inner.name().unwrap_or("");
            if matches!((iname, inner.arity()), (";", 2) | ("->", 2) | (",", 2)) {
                return Err(unsupported(pos, format!("s(CASP): not/1 over a control construct ({iname}) is not supported")));
            }
            Ok(Term::compound("not", vec![inner]))
        }
        _ => Ok(t.clone()),
    }
}

/// The loader's term rewrites (see the module doc).
pub fn rewrite(t: &Term, pos: &SrcPos, diags: &mut Vec<Diagnostic>) -> Term {
    crate::stack::grow(|| {
        match t {
            Term::Atom(a) => Term::Atom(rewrite_atom(a)),
            Term::Compound(n, args) => {
                let args: Vec<Term> = args.iter().map(|a| rewrite(a, pos, diags)).collect();
                if &**n == "/"
                    && args.len() == 2
                    && let (Term::Num(x), Term::Num(y)) = (&args[0], &args[1])
                    && let (Some(p), Some(q)) = (x.to_bigint(), y.to_bigint())
                {
                    match Number::ratio(p, q) {
                        Some(r) => return Term::Num(r),
                        None => {
                            // DIVERGENCE: the oracle's loader dies with a zero-division error
                            // and a backtrace; the engine reports the clause instead.
                            diags.push(unsupported(
                                    pos,
                                    "s(CASP): integer division by zero in a term (the reference system crashes while loading)"
                                        .into(),
                                ));
                            return Term::Compound(n.clone(), args);
                        }
                    }
                }
                let name = match &**n {
                    ".=." => Arc::from("#="),
                    ".<>." => Arc::from("#<>"),
                    ".<." => Arc::from("#<"),
                    ".>." => Arc::from("#>"),
                    ".=<." => Arc::from("#=<"),
                    ".>=." => Arc::from("#>="),
                    _ => rewrite_atom(n),
                };
                Term::Compound(name, args)
            }
            t => t.clone(),
        }
    })
}

fn rewrite_atom(a: &Arc<str>) -> Arc<str> {
    if &**a == QUOTED_NIL {
        return a.clone();
    }
    let mut s: &str = a;
    if s.len() >= 2 && s.starts_with('\'') && s.ends_with('\'') {
        s = &s[1..s.len() - 1];
    }
    if s.starts_with('_') {
        return Arc::from(format!("o{s}").as_str());
    }
    if s.len() != a.len() {
        Arc::from(s)
    } else {
        a.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::write::term_to_string;

    fn p(src: &str) -> (Program, Vec<Diagnostic>) {
        parse_program_with("t.pl", src, &NoFiles)
    }

    #[test]
    fn statements_and_query() {
        let (pr, d) = p("a. b :- a, not c. :- a, b. ?- b. ?- a.");
        assert!(d.is_empty());
        assert_eq!(pr.rules.len(), 3);
        assert!(pr.rules[2].head.is_none());
        assert_eq!(pr.query.unwrap().goals.len(), 1);
    }

    #[test]
    fn loader_rewrites() {
        let (pr, _) = p("t(1/3). t('_x'). t('\\'a\\''). t(-fly(x)). -fly(X) :- p(X).");
        let v = |_| "X".to_string();
        let s: Vec<String> = pr
            .rules
            .iter()
            .map(|r| term_to_string(r.head.as_ref().unwrap(), &v))
            .collect();
        assert_eq!(s, ["t(1/3)", "t(o_x)", "t(a)", "t(-fly(x))", "'-fly'(X)"]);
    }

    #[test]
    fn unsupported_constructs_are_errors() {
        for src in [
            "p :- a ; b.",
            "p :- (a -> b).",
            "p :- write(x).",
            "p :- nl.",
            "p(X) :- not X = 3.",
            "t(1/0).",
        ] {
            let (_, d) = p(src);
            assert!(d.iter().any(|d| d.is_error()), "{src}");
        }
    }

    #[test]
    fn directives() {
        let (pr, d) =
            p("#show p/1, not q/2. #pred p(X) :: '@(X) is'. #abducible r(X). #table p/1. #foo.");
        assert_eq!(pr.show.len(), 2);
        assert_eq!(pr.preds.len(), 1);
        assert_eq!(pr.rules.len(), 4);
        assert_eq!(d.len(), 1);
        assert_eq!(d[0].message, "sCASP: invalid directive foo");
    }
}
