//! Operator-precedence parser over the tokens of [`super::lexer`] (docs/scasp-engine.md §1.1, §1.2).
//!
//! Reads a text clause by clause (as SWI does: the tokens up to the clause-ending `.` first,
//! then the term), so one syntax error skips one clause and reading continues; every error
//! is reported as `file:line:col` with an SWI-style message. Arguments of compounds and
//! list elements may hold operators above 999 (`f(a:-b)`), as SWI-Prolog 9 allows; only
//! `,` and `|` end them.

use super::ast::{Number, ReadClause, SrcPos, Term, VarId};
use super::lexer::{LexError, Lexer, Tok, Token};
use super::ops::OpTable;
use crate::error::Diagnostic;
use std::sync::Arc;

/// Reads all clauses of `src` (named `file` in positions) with the reader's operator
/// table. Returns the clauses read and the syntax errors met (one per bad clause).
pub fn read_clauses(file: &str, src: &str) -> (Vec<ReadClause>, Vec<Diagnostic>) {
    // built once: the table is ~150 hash-map entries, and the server reads a fact text and
    // a query text every control cycle
    static READER: std::sync::OnceLock<OpTable> = std::sync::OnceLock::new();
    read_clauses_with(file, src, READER.get_or_init(OpTable::reader))
}

/// Like [`read_clauses`] with an explicit operator table.
pub fn read_clauses_with(
    file: &str,
    src: &str,
    ops: &OpTable,
) -> (Vec<ReadClause>, Vec<Diagnostic>) {
    read_clauses_impl(file, src, ops, true)
}

/// [`read_clauses_with`]; `fast` lets plain ground facts take `syntax::fastfact`.
pub(crate) fn read_clauses_impl(
    file: &str,
    src: &str,
    ops: &OpTable,
    fast: bool,
) -> (Vec<ReadClause>, Vec<Diagnostic>) {
    let file: Arc<str> = Arc::from(file);
    let mut lexer = Lexer::new(src);
    let mut clauses = Vec::new();
    let mut errors = Vec::new();
    loop {
        // plain ground facts (most of a fact text) skip the general lexer and parser
        let (line, col, pos) = lexer.position();
        let at = crate::syntax::fastfact::At { pos, line, col };
        if fast
            && let Some((term, start, next)) =
                crate::syntax::fastfact::try_fact(lexer.source(), at, ops)
        {
            clauses.push(ReadClause {
                term,
                pos: SrcPos {
                    file: file.clone(),
                    line: start.line,
                    col: start.col,
                    offset: start.pos as u32,
                },
                var_names: Vec::new(),
            });
            lexer.resume_at(next);
            continue;
        }
        // collect one clause's tokens
        let mut toks: Vec<Token> = Vec::new();
        let mut lex_err: Option<LexError> = None;
        let mut at_eof = false;
        loop {
            match lexer.next_token() {
                Ok(Some(t)) => {
                    let end = t.tok == Tok::End;
                    toks.push(t);
                    if end {
                        break;
                    }
                }
                Ok(None) => {
                    at_eof = true;
                    break;
                }
                Err(e) => {
                    lex_err = Some(e);
                    break;
                }
            }
        }
        if let Some(e) = lex_err {
            errors.push(Diagnostic::syntax(
                SrcPos {
                    file: file.clone(),
                    line: e.line,
                    col: e.col,
                    offset: e.offset as u32,
                },
                e.message,
            ));
            lexer.skip_to_end();
            continue;
        }
        if toks.is_empty() {
            break;
        }
        if at_eof && toks.last().map(|t| &t.tok) != Some(&Tok::End) {
            let (line, col, offset) = lexer.position();
            errors.push(Diagnostic::syntax(
                SrcPos {
                    file: file.clone(),
                    line,
                    col,
                    offset: offset as u32,
                },
                "Unexpected end of file",
            ));
            break;
        }
        match parse_tokens(&toks, ops, &file) {
            Ok(c) => clauses.push(c),
            Err(e) => errors.push(e),
        }
        if at_eof {
            break;
        }
    }
    (clauses, errors)
}

/// Nesting (brackets and prefix operators) up to which a clause is parsed on the caller's
/// stack; deeper clauses are parsed on a helper thread with [`DEEP_STACK`] bytes of stack
/// (the recursive parser needs about 12 KB per level in a debug build).
const SHALLOW_NESTING: usize = 40;

/// Stack of the helper thread for deeply nested clauses.
const DEEP_STACK: usize = 64 << 20;

fn nesting(toks: &[Token], ops: &OpTable) -> usize {
    let (mut d, mut max, mut run) = (0usize, 0usize, 0usize);
    for t in toks {
        match &t.tok {
            Tok::Open | Tok::OpenCT | Tok::OpenList | Tok::OpenCurly => {
                d += 1;
                run = 0;
            }
            Tok::Close | Tok::CloseList | Tok::CloseCurly => {
                d = d.saturating_sub(1);
                run = 0;
            }
            Tok::Name(n) if ops.prefix(n).is_some() => run += 1,
            _ => run = 0,
        }
        max = max.max(d + run);
    }
    max
}

fn parse_tokens(toks: &[Token], ops: &OpTable, file: &Arc<str>) -> Result<ReadClause, Diagnostic> {
    let run = || {
        let mut p = Parser {
            toks,
            i: 0,
            ops,
            file,
            vars: Vec::new(),
            var_names: Vec::new(),
            depth: 0,
        };
        let term = p.clause()?;
        check_depth(&term, &toks[0], file)?;
        let t0 = &toks[0];
        Ok(ReadClause {
            term,
            pos: SrcPos {
                file: file.clone(),
                line: t0.line,
                col: t0.col,
                offset: t0.offset as u32,
            },
            var_names: p.var_names,
        })
    };
    if nesting(toks, ops) <= SHALLOW_NESTING {
        return run();
    }
    std::thread::scope(|s| {
        match std::thread::Builder::new()
            .stack_size(DEEP_STACK)
            .spawn_scoped(s, run)
        {
            Ok(h) => h.join().unwrap_or_else(|_| {
                let t0 = &toks[0];
                let pos = SrcPos {
                    file: file.clone(),
                    line: t0.line,
                    col: t0.col,
                    offset: t0.offset as u32,
                };
                Err(Diagnostic::syntax(pos, "Term too deeply nested"))
            }),
            Err(_) => run(),
        }
    })
}

/// Reads one term from `src` (which may or may not end with `.`), e.g. a `--query` text.
/// Returns the term with its variable names.
pub fn read_term(file: &str, src: &str) -> Result<ReadClause, Diagnostic> {
    let mut text = src.trim_end().to_string();
    if !text.ends_with('.') || text.ends_with("..") {
        text.push_str(" .");
    } else {
        text.push(' ');
    }
    let (mut cl, mut errs) = read_clauses(file, &text);
    if let Some(e) = errs.drain(..).next() {
        return Err(e);
    }
    if cl.len() != 1 {
        let pos = SrcPos {
            file: Arc::from(file),
            line: 1,
            col: 1,
            offset: 0,
        };
        return Err(Diagnostic::syntax(
            pos,
            if cl.is_empty() {
                "Unexpected end of file"
            } else {
                "End of clause expected"
            },
        ));
    }
    Ok(cl.remove(0))
}

// DIVERGENCE: the oracle is bounded only by the Prolog stacks; the engine rejects clauses
// beyond the limits below with a syntax error. They are far above what any phase needs:
// every recursive walk grows its stack on the heap (`crate::stack::grow`), so the limits
// only bound memory.

/// Maximum nesting of the parser's recursion (brackets, compound arguments, prefix
/// operators). Chains of one operator (`a, b, c`) and lists are read in loops.
pub const MAX_DEPTH: u32 = 10_000_000;

/// Maximum depth of a term read (lists and left-nested operators `1+1+...` included).
pub const MAX_TERM_DEPTH: usize = 10_000_000;

/// Maximum length of an operator chain (`a,b,c,...`, `1+1+...`).
pub const MAX_CHAIN: usize = 10_000_000;

/// Maximum number of goals in one conjunction `a, b, c, ...`: the dual of a clause with a
/// body of `n` goals has about `n²/2` goals (each dual clause repeats the goals before the
/// one it negates), so a longer body is refused with a clear error instead of compiling for
/// minutes.
pub const MAX_CONJ: usize = 1_000;

/// Maximum number of list elements.
pub const MAX_LIST: usize = 10_000_000;

/// Rejects terms deeper than [`MAX_TERM_DEPTH`] (computed without recursion).
fn check_depth(t: &Term, first: &Token, file: &Arc<str>) -> Result<(), Diagnostic> {
    let mut stack: Vec<(&Term, usize)> = vec![(t, 1)];
    while let Some((t, d)) = stack.pop() {
        if d > MAX_TERM_DEPTH {
            let pos = SrcPos {
                file: file.clone(),
                line: first.line,
                col: first.col,
                offset: first.offset as u32,
            };
            return Err(Diagnostic::syntax(
                pos,
                format!("Term too deep (more than {MAX_TERM_DEPTH} levels)"),
            ));
        }
        if let Term::Compound(_, args) = t {
            for a in args {
                stack.push((a, d + 1));
            }
        }
    }
    Ok(())
}

struct Parser<'a> {
    toks: &'a [Token],
    i: usize,
    ops: &'a OpTable,
    file: &'a Arc<str>,
    vars: Vec<(String, VarId)>,
    var_names: Vec<Arc<str>>,
    depth: u32,
}

type PResult<T> = Result<T, Diagnostic>;

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<&'a Token> {
        self.toks.get(self.i)
    }
    fn peek_tok(&self) -> Option<&'a Tok> {
        self.peek().map(|t| &t.tok)
    }
    fn next(&mut self) -> Option<&'a Token> {
        let t = self.toks.get(self.i);
        if t.is_some() {
            self.i += 1;
        }
        t
    }

    fn pos_of(&self, t: &Token) -> SrcPos {
        SrcPos {
            file: self.file.clone(),
            line: t.line,
            col: t.col,
            offset: t.offset as u32,
        }
    }

    /// Error at the current token; at the clause end, at the token before it (SWI reports
    /// the start of the last token read).
    fn err_here(&self, msg: &str) -> Diagnostic {
        let t = match self.peek() {
            Some(t) if t.tok != Tok::End => t,
            _ => {
                let k = self.i.min(self.toks.len()).saturating_sub(1);
                let k = if self.toks.get(k).is_some_and(|t| t.tok == Tok::End) {
                    k.saturating_sub(1)
                } else {
                    k
                };
                &self.toks[k]
            }
        };
        Diagnostic::syntax(self.pos_of(t), msg)
    }

    fn clause(&mut self) -> PResult<Term> {
        if self.peek_tok() == Some(&Tok::End) {
            return Err(self.err_here("Unexpected end of clause"));
        }
        let (t, _) = self.parse(1200, false)?;
        match self.peek_tok() {
            Some(Tok::End) => Ok(t),
            _ => Err(self.err_here("Operator expected")),
        }
    }

    fn var(&mut self, name: &str) -> Term {
        if name != "_"
            && let Some((_, v)) = self.vars.iter().find(|(n, _)| n == name)
        {
            return Term::Var(*v);
        }
        let v = VarId(self.var_names.len() as u32);
        self.var_names.push(Arc::from(name));
        if name != "_" {
            self.vars.push((name.to_string(), v));
        }
        Term::Var(v)
    }

    fn is_term_end(t: Option<&Tok>) -> bool {
        matches!(
            t,
            None | Some(
                Tok::Close | Tok::CloseList | Tok::CloseCurly | Tok::Comma | Tok::Bar | Tok::End
            )
        )
    }

    fn parse(&mut self, max: u32, arg_mode: bool) -> PResult<(Term, u32)> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.err_here("Term too deeply nested"));
        }
        let r = crate::stack::grow(|| self.parse_inner(max, arg_mode));
        self.depth -= 1;
        r
    }

    fn parse_inner(&mut self, max: u32, arg_mode: bool) -> PResult<(Term, u32)> {
        let (mut left, mut lp) = self.primary(max, arg_mode)?;
        let mut chain = 0usize;
        loop {
            chain += 1;
            if chain > MAX_CHAIN {
                return Err(self.err_here("Term too deep (operator chain too long)"));
            }
            let Some(tok) = self.peek() else { break };
            let name: &str = match &tok.tok {
                Tok::Name(n) => n,
                Tok::QName(n) => n,
                Tok::Comma if !arg_mode => ",",
                Tok::Bar if !arg_mode => "|",
                _ => break,
            };
            if let Some(def) = self.ops.infix(name)
                && def.pri <= max
                && lp <= def.left_max()
            {
                // an infix operator must be followed by a term
                let save = self.i;
                self.i += 1;
                if Self::is_term_end(self.peek_tok()) {
                    self.i = save;
                    break;
                }
                let fname = name.to_string();
                if def.ty == super::ops::OpType::Xfy {
                    // a chain `a, b, c` of right-associative operators of one priority is
                    // read in a loop (no recursion per element) and folded to the right
                    let mut operands = vec![left];
                    let mut names = vec![fname];
                    loop {
                        let (r, _) = self.parse(def.pri - 1, arg_mode)?;
                        operands.push(r);
                        if operands.len() > MAX_CHAIN {
                            return Err(self.err_here("Term too deep (operator chain too long)"));
                        }
                        if operands.len() > MAX_CONJ && names[0] == "," {
                            return Err(self.err_here(&format!(
                                "Conjunction too long (more than {MAX_CONJ} goals; its dual \
                                 would repeat them quadratically)"
                            )));
                        }
                        let next = match self.peek_tok() {
                            Some(Tok::Name(n)) | Some(Tok::QName(n)) => Some(n.as_str()),
                            Some(Tok::Comma) if !arg_mode => Some(","),
                            Some(Tok::Bar) if !arg_mode => Some("|"),
                            _ => None,
                        };
                        let Some(n2) = next else { break };
                        match self.ops.infix(n2) {
                            Some(d2) if d2.ty == super::ops::OpType::Xfy && d2.pri == def.pri => {
                                let save2 = self.i;
                                self.i += 1;
                                if Self::is_term_end(self.peek_tok()) {
                                    self.i = save2;
                                    break;
                                }
                                names.push(n2.to_string());
                            }
                            _ => break,
                        }
                    }
                    let mut t = operands.pop().unwrap_or_else(|| Term::atom("[]"));
                    while let (Some(l), Some(n)) = (operands.pop(), names.pop()) {
                        t = Term::Compound(Arc::from(n.as_str()), vec![l, t]);
                    }
                    left = t;
                } else {
                    let (right, _) = self.parse(def.right_max(), arg_mode)?;
                    left = Term::Compound(Arc::from(fname.as_str()), vec![left, right]);
                }
                lp = def.pri;
                continue;
            }
            if let Some(def) = self.ops.postfix(name)
                && def.pri <= max
                && lp <= def.left_max()
            {
                self.i += 1;
                left = Term::Compound(Arc::from(name), vec![left]);
                lp = def.pri;
                continue;
            }
            break;
        }
        Ok((left, lp))
    }

    fn args(&mut self) -> PResult<Vec<Term>> {
        // after OpenCT
        let mut args = Vec::new();
        loop {
            let (a, _) = self.parse(1200, true)?;
            args.push(a);
            match self.peek_tok() {
                Some(Tok::Comma) => {
                    self.i += 1;
                }
                Some(Tok::Close) => {
                    self.i += 1;
                    return Ok(args);
                }
                _ => return Err(self.err_here("Operator expected")),
            }
        }
    }

    fn primary(&mut self, max: u32, arg_mode: bool) -> PResult<(Term, u32)> {
        let Some(t) = self.next() else {
            return Err(self.err_here("Unexpected end of clause"));
        };
        match &t.tok {
            Tok::Int(i) => Ok((Term::Num(Number::big(i.clone())), 0)),
            Tok::Float(f) => Ok((Term::Num(Number::Float(*f)), 0)),
            Tok::Rat(n, d) => Ok((
                Term::Num(Number::ratio(n.clone(), d.clone()).unwrap_or(Number::Int(0))),
                0,
            )),
            Tok::Str(s) => Ok((Term::Str(Arc::from(s.as_str())), 0)),
            Tok::BackQ(s) => {
                let codes = s.chars().map(|c| Term::int(c as i64)).collect();
                Ok((Term::list(codes, Term::atom("[]")), 0))
            }
            Tok::Var(name) => {
                if self.peek_tok() == Some(&Tok::OpenCT) {
                    self.i += 1;
                    let args = self.args()?;
                    return Ok((Term::Compound(Arc::from(name.as_str()), args), 0));
                }
                Ok((self.var(name), 0))
            }
            Tok::Open | Tok::OpenCT => {
                let (inner, _) = self.parse(1200, false)?;
                match self.next().map(|t| &t.tok) {
                    Some(Tok::Close) => Ok((inner, 0)),
                    _ => {
                        self.i -= 1;
                        Err(self.err_here("Illegal start of term"))
                    }
                }
            }
            Tok::OpenList => {
                if self.peek_tok() == Some(&Tok::CloseList) {
                    self.i += 1;
                    return self.after_atom("[]", true, max, arg_mode);
                }
                let mut items = Vec::new();
                loop {
                    let (a, _) = self.parse(1200, true)?;
                    items.push(a);
                    if items.len() > MAX_LIST {
                        return Err(self.err_here("List too long"));
                    }
                    match self.next().map(|t| &t.tok) {
                        Some(Tok::Comma) => continue,
                        Some(Tok::Bar) => {
                            let (tail, _) = self.parse(1200, true)?;
                            match self.next().map(|t| &t.tok) {
                                Some(Tok::CloseList) => return Ok((Term::list(items, tail), 0)),
                                _ => {
                                    self.i -= 1;
                                    return Err(self.err_here("Illegal start of term"));
                                }
                            }
                        }
                        Some(Tok::CloseList) => {
                            return Ok((Term::list(items, Term::atom("[]")), 0));
                        }
                        _ => {
                            self.i -= 1;
                            return Err(self.err_here("Operator expected"));
                        }
                    }
                }
            }
            Tok::OpenCurly => {
                if self.peek_tok() == Some(&Tok::CloseCurly) {
                    self.i += 1;
                    return self.after_atom("{}", true, max, arg_mode);
                }
                let (inner, _) = self.parse(1200, false)?;
                match self.next().map(|t| &t.tok) {
                    Some(Tok::CloseCurly) => Ok((Term::Compound(Arc::from("{}"), vec![inner]), 0)),
                    _ => {
                        self.i -= 1;
                        Err(self.err_here("Illegal start of term"))
                    }
                }
            }
            Tok::Name(n) => {
                let n = n.clone();
                self.after_atom(&n, false, max, arg_mode)
            }
            Tok::QName(n) => {
                let n = n.clone();
                // SWI keeps `'[]'` distinct from `[]`; see `ast` for the encoding.
                let name = if n == "[]" {
                    super::ast::QUOTED_NIL.to_string()
                } else {
                    n
                };
                self.after_atom(&name, true, max, arg_mode)
            }
            Tok::Bar if !arg_mode => Ok((Term::atom("|"), 0)),
            Tok::End => {
                self.i -= 1;
                Err(self.err_here("Unexpected end of clause"))
            }
            _ => {
                self.i -= 1;
                Err(self.err_here("Illegal start of term"))
            }
        }
    }

    /// After reading a name: compound, negative number, prefix operator or plain atom.
    fn after_atom(
        &mut self,
        name: &str,
        quoted: bool,
        max: u32,
        arg_mode: bool,
    ) -> PResult<(Term, u32)> {
        if self.peek_tok() == Some(&Tok::OpenCT) {
            self.i += 1;
            let args = self.args()?;
            return Ok((Term::Compound(Arc::from(name), args), 0));
        }
        if quoted {
            return Ok((Term::Atom(Arc::from(name)), 0));
        }
        // `-` directly before a number literal: a negative number
        if name == "-"
            && let Some(nt) = self.peek()
            && !nt.layout_before
        {
            let neg = match &nt.tok {
                Tok::Int(i) => Some(Number::big(-i.clone())),
                Tok::Float(f) => Some(Number::Float(-f)),
                Tok::Rat(n, d) => Number::ratio(-n.clone(), d.clone()),
                _ => None,
            };
            if let Some(num) = neg {
                self.i += 1;
                return Ok((Term::Num(num), 0));
            }
        }
        if let Some(def) = self.ops.prefix(name) {
            let next = self.peek_tok();
            let next_is_infix = match next {
                Some(Tok::Name(m)) => {
                    self.ops.infix(m).is_some() && self.ops.prefix(m).is_none() && {
                        // `- = x`: the name is an atom operand of the infix operator, unless the
                        // infix name is itself followed by `(` (then it is a term: `- =(a,b)`)
                        let after = self.toks.get(self.i + 1).map(|t| &t.tok);
                        after != Some(&Tok::OpenCT)
                    }
                }
                _ => false,
            };
            if !Self::is_term_end(next) && !next_is_infix && def.pri <= max.max(999) {
                let (arg, _) = self.parse(def.right_max(), arg_mode)?;
                return Ok((Term::Compound(Arc::from(name), vec![arg]), def.pri.min(max)));
            }
        }
        Ok((Term::Atom(Arc::from(name)), 0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read1(s: &str) -> Term {
        let (c, e) = read_clauses("t", s);
        assert!(e.is_empty(), "{e:?}");
        c.into_iter().next().unwrap().term
    }

    fn a(s: &str) -> Term {
        Term::atom(s)
    }
    fn c(n: &str, args: Vec<Term>) -> Term {
        Term::compound(n, args)
    }

    #[test]
    fn operators() {
        assert_eq!(
            read1("a :- b, c."),
            c(":-", vec![a("a"), c(",", vec![a("b"), a("c")])])
        );
        assert_eq!(
            read1("x(1 - -1)."),
            c("x", vec![c("-", vec![Term::int(1), Term::int(-1)])])
        );
        assert_eq!(read1("x(- 1)."), c("x", vec![c("-", vec![Term::int(1)])]));
        assert_eq!(read1("x(-(1))."), c("x", vec![c("-", vec![Term::int(1)])]));
        assert_eq!(
            read1("x(- - -)."),
            c("x", vec![c("-", vec![c("-", vec![a("-")])])])
        );
        assert_eq!(
            read1("x(f(:-, -->))."),
            c("x", vec![c("f", vec![a(":-"), a("-->")])])
        );
        assert_eq!(
            read1("x(f(a:-b))."),
            c("x", vec![c("f", vec![c(":-", vec![a("a"), a("b")])])])
        );
        assert_eq!(
            read1("not p(X) ."),
            c("not", vec![c("p", vec![Term::Var(VarId(0))])])
        );
        assert_eq!(
            read1("x(2^3^4)."),
            c(
                "x",
                vec![c(
                    "^",
                    vec![Term::int(2), c("^", vec![Term::int(3), Term::int(4)])]
                )]
            )
        );
        assert_eq!(
            read1("x(a-b-c)."),
            c(
                "x",
                vec![c("-", vec![c("-", vec![a("a"), a("b")]), a("c")])]
            )
        );
    }

    #[test]
    fn directives() {
        let t = read1("#show p/1, not q/2.");
        assert_eq!(t.name(), Some("#"));
        assert_eq!(t.args()[0].name(), Some("show"));
        let t = read1("#pred p(X) :: '@(X) is'.");
        assert_eq!(t.args()[0].args()[0].name(), Some("::"));
    }

    #[test]
    fn syntax_error_position() {
        let (c, e) = read_clauses("f.pl", "p(1).\np(2 :- q.\n?- p(X).\n");
        assert_eq!(c.len(), 2);
        assert_eq!(e.len(), 1);
        assert_eq!(
            e[0].render(),
            "ERROR: f.pl:2:8: Syntax error: Operator expected"
        );
    }

    #[test]
    fn lists_and_curly() {
        assert_eq!(
            read1("x([a|b])."),
            c("x", vec![c("[|]", vec![a("a"), a("b")])])
        );
        assert_eq!(
            read1("x({a,b})."),
            c("x", vec![c("{}", vec![c(",", vec![a("a"), a("b")])])])
        );
        assert_eq!(read1("x([])."), c("x", vec![a("[]")]));
    }

    #[test]
    fn variables_share_by_name() {
        let (c, _) = read_clauses("t", "p(X, _, X, _).");
        assert_eq!(c[0].var_names.len(), 3);
    }
}

#[cfg(test)]
mod depth_tests {
    use super::*;

    #[test]
    fn deep_nesting_reads_on_a_small_stack() {
        // the test thread has the default 2 MB stack: reading grows it on the heap
        // (`stack::grow`) and dropping a term does not recurse (`ast::Term`'s `Drop`)
        for open in ["f(", "(", "[", "- "] {
            let close = match open {
                "f(" | "(" => ")",
                "[" => "]",
                _ => "",
            };
            let src = format!("p({}a{}).", open.repeat(100_000), close.repeat(100_000));
            let (c, e) = read_clauses("deep.pl", &src);
            assert!(c.len() == 1 && e.is_empty(), "{open}: {e:?}");
        }
        let src = format!("p(X) :- X = {}.", vec!["1"; 60_000].join("+"));
        let (c, e) = read_clauses("deep.pl", &src);
        assert!(c.len() == 1 && e.is_empty(), "{e:?}");
        // a long conjunction is refused (its dual is quadratic), clearly and at once
        let src = format!("p :- {}.", vec!["q"; 60_000].join(","));
        let (c, e) = read_clauses("deep.pl", &src);
        assert!(c.is_empty() && e.len() == 1, "{e:?}");
        assert!(format!("{e:?}").contains("Conjunction too long"), "{e:?}");
        let src = format!("p :- {}.", vec!["q"; MAX_CONJ].join(","));
        let (c, e) = read_clauses("deep.pl", &src);
        assert!(c.len() == 1 && e.is_empty(), "{e:?}");
    }

    #[test]
    fn long_chains_and_lists_read_and_print_on_a_small_stack() {
        let src = format!("p :- {}.", vec!["q(X)"; 1_000].join(", "));
        let (c, e) = read_clauses("deep.pl", &src);
        assert!(e.is_empty(), "{e:?}");
        let s = crate::output::write::term_to_string(&c[0].term, &|_| "X".into());
        assert_eq!(s.matches("q(X)").count(), 1_000);
        let src = format!("p([{}]).", vec!["1"; 5_000].join(","));
        let (c, e) = read_clauses("deep.pl", &src);
        assert!(e.is_empty(), "{e:?}");
        assert_eq!(
            crate::output::write::term_to_string(&c[0].term, &|_| "X".into()).len(),
            src.len() - 1
        );
    }

    #[test]
    fn moderately_deep_terms_read_and_print_on_a_small_stack() {
        let src = format!("p({}a{}).", "f(".repeat(290), ")".repeat(290));
        let (c, e) = read_clauses("deep.pl", &src);
        assert!(e.is_empty());
        let s = crate::output::write::term_to_string(&c[0].term, &|_| "_".into());
        assert_eq!(s.len(), src.len() - 1);
    }
}
