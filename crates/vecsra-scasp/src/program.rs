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

impl Program {
    /// Appends program `p` (several input files, as the command line reads them): its
    /// rules, `#show`s (each once), `#pred`s, abducibles and dynamic declarations after
    /// these; its query, if any, replaces this one; the file name is the first one's.
    pub fn append(&mut self, p: Program) {
        if self.file.is_empty() {
            self.file = p.file;
        }
        self.rules.extend(p.rules);
        if p.query.is_some() {
            self.query = p.query;
        }
        for s in p.show {
            if !self.show.contains(&s) {
                self.show.push(s);
            }
        }
        self.preds.extend(p.preds);
        self.abducibles.extend(p.abducibles);
        self.dynamic.extend(p.dynamic);
    }
}

/// Largest file one `#include` may read through [`FsLoader`] (64 MiB).
pub const MAX_INCLUDE_FILE_BYTES: u64 = 64 << 20;
/// Largest number of bytes all the `#include`s of one program may read together through
/// [`FsLoader`] (64 MiB). Each file is read once (see [`parse_program_with`]), so this
/// bounds the whole expansion.
pub const MAX_INCLUDE_TOTAL_BYTES: u64 = 64 << 20;

/// Why an included file cannot be read (the message names the path).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum IncludeError {
    /// No file at the path.
    #[error("{path} not found")]
    NotFound {
        /// The path tried.
        path: String,
    },
    /// A directory.
    #[error("{path} is a directory")]
    IsDir {
        /// The path.
        path: String,
    },
    /// A device, a pipe, a socket: anything but a regular file.
    #[error("{path} is not a regular file")]
    NotRegular {
        /// The path.
        path: String,
    },
    /// Bytes that are not UTF-8.
    #[error("{path} is not UTF-8 at byte {offset}")]
    NotUtf8 {
        /// The path.
        path: String,
        /// Offset of the first bad byte.
        offset: usize,
    },
    /// Over the size bound.
    #[error("{path} is too large: {size} bytes, over the bound of {limit} bytes")]
    TooLarge {
        /// The path.
        path: String,
        /// Its size (at least; a growing file is cut at the bound).
        size: u64,
        /// The bound.
        limit: u64,
    },
    /// Another read error.
    #[error("{path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// The system's message.
        message: String,
    },
    /// The loader reads no files.
    #[error("{path}: not read (this server does not read its files)")]
    Refused {
        /// The path.
        path: String,
    },
}

/// How to find included files.
pub trait SourceLoader {
    /// The text of `path`, at most `max_bytes` bytes long.
    ///
    /// # Errors
    /// [`IncludeError::NotFound`] when nothing is at `path` (the next candidate name is
    /// tried), any other [`IncludeError`] when something is there that cannot be read.
    fn load(&self, path: &Path, max_bytes: u64) -> Result<String, IncludeError>;

    /// The most bytes all the includes of one program may read together.
    fn max_total_bytes(&self) -> u64 {
        MAX_INCLUDE_TOTAL_BYTES
    }

    /// Whether the loader reads the file system (so that the including files' real paths
    /// are looked up, for cycles).
    fn reads_files(&self) -> bool {
        true
    }
}

/// Loads include files from the file system, each at most [`MAX_INCLUDE_FILE_BYTES`] and
/// all of them together at most [`MAX_INCLUDE_TOTAL_BYTES`].
pub struct FsLoader;

impl SourceLoader for FsLoader {
    fn load(&self, path: &Path, max_bytes: u64) -> Result<String, IncludeError> {
        read_source(path, max_bytes.min(MAX_INCLUDE_FILE_BYTES))
    }
}

/// Loads include files from the file system with explicit bounds (the server's, derived
/// from its memory bound of a request).
#[derive(Clone, Copy, Debug)]
pub struct BoundedFs {
    /// Largest file.
    pub max_file_bytes: u64,
    /// All the includes of one program together.
    pub max_total_bytes: u64,
}

impl SourceLoader for BoundedFs {
    fn load(&self, path: &Path, max_bytes: u64) -> Result<String, IncludeError> {
        read_source(path, max_bytes.min(self.max_file_bytes))
    }
    fn max_total_bytes(&self) -> u64 {
        self.max_total_bytes
    }
}

/// Reads the regular file `path` as UTF-8, at most `limit` bytes: a directory, a device, a
/// file over the bound or a text that is not UTF-8 is an error that says so, and at most
/// `limit + 1` bytes are read whatever the file is.
pub fn read_source(path: &Path, limit: u64) -> Result<String, IncludeError> {
    use std::io::Read;
    let shown = || path.display().to_string();
    let io = |e: std::io::Error| match e.kind() {
        std::io::ErrorKind::NotFound => IncludeError::NotFound { path: shown() },
        _ => IncludeError::Io {
            path: shown(),
            message: e.to_string(),
        },
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if meta.is_dir() {
        return Err(IncludeError::IsDir { path: shown() });
    }
    if !meta.is_file() {
        return Err(IncludeError::NotRegular { path: shown() });
    }
    if meta.len() > limit {
        return Err(IncludeError::TooLarge {
            path: shown(),
            size: meta.len(),
            limit,
        });
    }
    let f = std::fs::File::open(path).map_err(io)?;
    // the file may have changed since: check what is opened, and read at most the bound
    let meta = f.metadata().map_err(io)?;
    if !meta.is_file() {
        return Err(IncludeError::NotRegular { path: shown() });
    }
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len().min(limit)).unwrap_or(0));
    f.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(IncludeError::TooLarge {
            path: shown(),
            size: bytes.len() as u64,
            limit,
        });
    }
    String::from_utf8(bytes).map_err(|e| IncludeError::NotUtf8 {
        path: shown(),
        offset: e.utf8_error().valid_up_to(),
    })
}

/// A loader that reads nothing (for programs given as text without a file system): every
/// `#include` is an error saying so.
pub struct NoFiles;

impl SourceLoader for NoFiles {
    fn load(&self, path: &Path, _max_bytes: u64) -> Result<String, IncludeError> {
        Err(IncludeError::Refused {
            path: path.display().to_string(),
        })
    }
    fn reads_files(&self) -> bool {
        false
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
///
/// `#include(F)` reads `F` (then `F.asp`... in the order `F.asp`, `F.pl`, `F`) relative to
/// the directory of the including file (for a text without a file, such as a server's
/// `load` text, the current directory). Only regular UTF-8 files are read, each within the
/// loader's bound and all of them together within [`SourceLoader::max_total_bytes`]. A file
/// that is already being read further up the include chain is an error naming the cycle;
/// a file already included elsewhere is not read again, so that no include graph expands
/// more than once per file.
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
        stack: Vec::new(),
        seen: Vec::new(),
        budget: loader.max_total_bytes(),
    };
    if loader.reads_files()
        && let Ok(real) = std::fs::canonicalize(name)
        && real.is_file()
    {
        b.stack.push(real.clone());
        b.seen.push(real);
    }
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
        stack: Vec::new(),
        seen: Vec::new(),
        budget: 0,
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
    /// The real paths of the files being read, outermost first (the include chain).
    stack: Vec<PathBuf>,
    /// The real paths of every file read so far.
    seen: Vec<PathBuf>,
    /// Bytes the includes may still read.
    budget: u64,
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
        let mut tried = Vec::new();
        for ext in [".asp", ".pl", ""] {
            let mut p = cand.clone().into_os_string();
            p.push(ext);
            let p = PathBuf::from(p);
            let real = if self.loader.reads_files() {
                match std::fs::canonicalize(&p) {
                    Ok(r) => Some(r),
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                        tried.push(p.display().to_string());
                        continue;
                    }
                    Err(_) => None,
                }
            } else {
                None
            };
            if let Some(r) = &real {
                if let Some(at) = self.stack.iter().position(|s| s == r) {
                    let chain: Vec<String> = self.stack[at..]
                        .iter()
                        .chain(std::iter::once(r))
                        .map(|s| s.display().to_string())
                        .collect();
                    return self.err(
                        DiagKind::Io,
                        pos,
                        format!(
                            "s(CASP): include file {target} is already being read: include cycle {}",
                            chain.join(" -> ")
                        ),
                    );
                }
                if self.seen.contains(r) {
                    // read once: a second include adds nothing (and cannot expand a graph)
                    return;
                }
            }
            match self.loader.load(&p, self.budget) {
                Ok(text) => {
                    self.budget = self.budget.saturating_sub(text.len() as u64);
                    let name = p.display().to_string();
                    if let Some(r) = real {
                        self.seen.push(r.clone());
                        self.stack.push(r);
                    }
                    self.depth += 1;
                    self.text(&name, &text);
                    self.depth -= 1;
                    if self.loader.reads_files() {
                        self.stack.pop();
                    }
                    return;
                }
                Err(IncludeError::NotFound { path }) => tried.push(path),
                Err(IncludeError::TooLarge { path, size, limit }) if limit == self.budget => {
                    return self.err(
                        DiagKind::Io,
                        pos,
                        format!(
                            "s(CASP): include file {path} is too large: {size} bytes, over the \
                             {limit} bytes the includes of this program may still read"
                        ),
                    );
                }
                Err(e) => {
                    return self.err(DiagKind::Io, pos, format!("s(CASP): include file {e}"));
                }
            }
        }
        self.err(
            DiagKind::Io,
            pos,
            format!(
                "s(CASP): include file {target} not found (tried {})",
                tried.join(", ")
            ),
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

    /// A fresh directory for one test's files.
    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("vecsra-include-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn read(path: &Path) -> (Program, Vec<Diagnostic>) {
        let text = std::fs::read_to_string(path).unwrap();
        parse_program_with(&path.display().to_string(), &text, &FsLoader)
    }

    fn errors(d: &[Diagnostic]) -> Vec<String> {
        d.iter()
            .filter(|d| d.is_error())
            .map(|d| d.message.clone())
            .collect()
    }

    #[test]
    fn includes_resolve_against_the_including_file_once_each() {
        let d = scratch("graph");
        std::fs::create_dir_all(d.join("sub")).unwrap();
        // a -> sub/b -> c (relative to sub/), a -> sub/c directly too: c is read once
        std::fs::write(
            d.join("a.pl"),
            "#include('sub/b.pl').\n#include('sub/c').\np :- q.\n",
        )
        .unwrap();
        std::fs::write(d.join("sub/b.pl"), "#include('c.pl').\nq :- r.\n").unwrap();
        std::fs::write(d.join("sub/c.pl"), "r.\n").unwrap();
        let (pr, diags) = read(&d.join("a.pl"));
        assert!(errors(&diags).is_empty(), "{diags:?}");
        assert_eq!(pr.rules.len(), 3, "{:?}", pr.rules);
        // a chain of files each including the next twice: linear, not 2^30
        for i in 0..30 {
            std::fs::write(
                d.join(format!("x{i}.pl")),
                format!(
                    "#include('x{n}.pl').\n#include('x{n}.pl').\nx{i}.\n",
                    n = i + 1
                ),
            )
            .unwrap();
        }
        std::fs::write(d.join("x30.pl"), "x30.\n").unwrap();
        let (pr, diags) = read(&d.join("x0.pl"));
        assert!(errors(&diags).is_empty(), "{diags:?}");
        assert_eq!(pr.rules.len(), 31);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn include_cycles_and_unreadable_files_are_errors_that_say_why() {
        let d = scratch("bad");
        // a 65-byte file that includes itself twice
        let me = d.join("me.pl");
        std::fs::write(&me, "#include('me.pl').\n#include('me.pl').\np.\n").unwrap();
        let (pr, diags) = read(&me);
        let e = errors(&diags);
        assert_eq!(e.len(), 2, "{e:?}");
        assert!(
            e[0].contains("include cycle") && e[0].contains("me.pl -> "),
            "{e:?}"
        );
        assert_eq!(pr.rules.len(), 1);
        // a -> b -> a names the chain
        std::fs::write(d.join("a.pl"), "#include('b').\n").unwrap();
        std::fs::write(d.join("b.pl"), "#include('a').\n").unwrap();
        let e = errors(&read(&d.join("a.pl")).1);
        assert!(
            e[0].contains("a.pl -> ") && e[0].contains("b.pl -> "),
            "{e:?}"
        );
        std::fs::create_dir_all(d.join("dir")).unwrap();
        std::fs::write(d.join("latin1.pl"), b"p('\xe9').\n").unwrap();
        std::fs::write(d.join("big.pl"), "p.\n".repeat(100)).unwrap();
        for (target, want) in [
            ("dir", "is a directory"),
            ("/dev/zero", "/dev/zero is not a regular file"),
            ("latin1", "is not UTF-8 at byte 3"),
            ("missing", "not found (tried "),
        ] {
            let top = d.join("top.pl");
            std::fs::write(&top, format!("#include('{target}').\n")).unwrap();
            let e = errors(&read(&top).1);
            assert_eq!(e.len(), 1, "{target}: {e:?}");
            assert!(e[0].contains(want), "{target}: {e:?}");
        }
        // the size bounds: per file, and for all the includes of a program together
        let small = BoundedFs {
            max_file_bytes: 100,
            max_total_bytes: 1000,
        };
        let src = format!("#include('{}').\n", d.join("big.pl").display());
        let (_, diags) = parse_program_with("t", &src, &small);
        let e = errors(&diags);
        assert!(
            e[0].contains("is too large: 300 bytes, over the bound of 100"),
            "{e:?}"
        );
        let tight = BoundedFs {
            max_file_bytes: 1000,
            max_total_bytes: 200,
        };
        let e = errors(&parse_program_with("t", &src, &tight).1);
        assert!(
            e[0].contains("the includes of this program may still read"),
            "{e:?}"
        );
        // a loader without files says so
        let e = errors(&parse_program_with("t", &src, &NoFiles).1);
        assert!(
            e[0].contains("this server does not read its files"),
            "{e:?}"
        );
        let _ = std::fs::remove_dir_all(&d);
    }
}
