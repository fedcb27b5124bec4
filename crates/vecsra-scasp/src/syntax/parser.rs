//! Operator-precedence parser over the tokens of [`super::lexer`] (scasp-engine.md §1.1, §1.2).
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
use num_bigint::BigInt;
use std::sync::Arc;

/// Reads all clauses of `src` (named `file` in positions) with the reader's operator
/// table. Returns the clauses read and the syntax errors met (one per bad clause).
pub fn read_clauses(file: &str, src: &str) -> (Vec<ReadClause>, Vec<Diagnostic>) {
    read_clauses_with(file, src, &OpTable::reader())
}

/// Like [`read_clauses`] with an explicit operator table.
pub fn read_clauses_with(file: &str, src: &str, ops: &OpTable) -> (Vec<ReadClause>, Vec<Diagnostic>) {
    let file: Arc<str> = Arc::from(file);
    let mut lexer = Lexer::new(src);
    let mut clauses = Vec::new();
    let mut errors = Vec::new();
    loop {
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
                SrcPos { file: file.clone(), line: e.line, col: e.col, offset: e.offset as u32 },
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
                SrcPos { file: file.clone(), line, col, offset: offset as u32 },
                "Unexpected end of file",
            ));
            break;
        }
        let mut p = Parser { toks: &toks, i: 0, ops, file: &file, vars: Vec::new(), var_names: Vec::new(), depth: 0 };
        match p.clause() {
            Ok(term) => {
                let t0 = &toks[0];
                clauses.push(ReadClause {
                    term,
                    pos: SrcPos { file: file.clone(), line: t0.line, col: t0.col, offset: t0.offset as u32 },
                    var_names: p.var_names,
                });
            }
            Err(e) => errors.push(e),
        }
        if at_eof {
            break;
        }
    }
    (clauses, errors)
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
        let pos = SrcPos { file: Arc::from(file), line: 1, col: 1, offset: 0 };
        return Err(Diagnostic::syntax(pos, if cl.is_empty() { "Unexpected end of file" } else { "End of clause expected" }));
    }
    Ok(cl.remove(0))
}

const MAX_DEPTH: u32 = 2000;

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
        SrcPos { file: self.file.clone(), line: t.line, col: t.col, offset: t.offset as u32 }
    }

    /// Error at the current token; at the clause end, at the token before it (SWI reports
    /// the start of the last token read).
    fn err_here(&self, msg: &str) -> Diagnostic {
        let t = match self.peek() {
            Some(t) if t.tok != Tok::End => t,
            _ => {
                let k = self.i.min(self.toks.len()).saturating_sub(1);
                let k = if self.toks.get(k).is_some_and(|t| t.tok == Tok::End) { k.saturating_sub(1) } else { k };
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
        if name != "_" {
            if let Some((_, v)) = self.vars.iter().find(|(n, _)| n == name) {
                return Term::Var(*v);
            }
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
            None | Some(Tok::Close | Tok::CloseList | Tok::CloseCurly | Tok::Comma | Tok::Bar | Tok::End)
        )
    }

    fn parse(&mut self, max: u32, arg_mode: bool) -> PResult<(Term, u32)> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.err_here("Term too deeply nested"));
        }
        let r = self.parse_inner(max, arg_mode);
        self.depth -= 1;
        r
    }

    fn parse_inner(&mut self, max: u32, arg_mode: bool) -> PResult<(Term, u32)> {
        let (mut left, mut lp) = self.primary(max, arg_mode)?;
        loop {
            let Some(tok) = self.peek() else { break };
            let name: &str = match &tok.tok {
                Tok::Name(n) => n,
                Tok::QName(n) => n,
                Tok::Comma if !arg_mode => ",",
                Tok::Bar if !arg_mode => "|",
                _ => break,
            };
            if let Some(def) = self.ops.infix(name) {
                if def.pri <= max && lp <= def.left_max() {
                    // an infix operator must be followed by a term
                    let save = self.i;
                    self.i += 1;
                    if Self::is_term_end(self.peek_tok()) {
                        self.i = save;
                        break;
                    }
                    let (right, _) = self.parse(def.right_max(), arg_mode)?;
                    let fname = name.to_string();
                    left = Term::Compound(Arc::from(fname.as_str()), vec![left, right]);
                    lp = def.pri;
                    continue;
                }
            }
            if let Some(def) = self.ops.postfix(name) {
                if def.pri <= max && lp <= def.left_max() {
                    self.i += 1;
                    left = Term::Compound(Arc::from(name), vec![left]);
                    lp = def.pri;
                    continue;
                }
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
        let Some(t) = self.next() else { return Err(self.err_here("Unexpected end of clause")) };
        match &t.tok {
            Tok::Int(i) => Ok((Term::Num(Number::big(i.clone())), 0)),
            Tok::Float(f) => Ok((Term::Num(Number::Float(*f)), 0)),
            Tok::Rat(n, d) => Ok((Term::Num(Number::ratio(n.clone(), d.clone()).unwrap_or(Number::Int(0))), 0)),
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
                        Some(Tok::CloseList) => return Ok((Term::list(items, Term::atom("[]")), 0)),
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
                let name = if n == "[]" { super::ast::QUOTED_NIL.to_string() } else { n };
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
    fn after_atom(&mut self, name: &str, quoted: bool, max: u32, arg_mode: bool) -> PResult<(Term, u32)> {
        if self.peek_tok() == Some(&Tok::OpenCT) {
            self.i += 1;
            let args = self.args()?;
            return Ok((Term::Compound(Arc::from(name), args), 0));
        }
        if quoted {
            return Ok((Term::Atom(Arc::from(name)), 0));
        }
        // `-` directly before a number literal: a negative number
        if name == "-" {
            if let Some(nt) = self.peek() {
                if !nt.layout_before {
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
            }
        }
        if let Some(def) = self.ops.prefix(name) {
            let next = self.peek_tok();
            let next_is_infix = match next {
                Some(Tok::Name(m)) => self.ops.infix(m).is_some() && self.ops.prefix(m).is_none() && {
                    // `- = x`: the name is an atom operand of the infix operator, unless the
                    // infix name is itself followed by `(` (then it is a term: `- =(a,b)`)
                    let after = self.toks.get(self.i + 1).map(|t| &t.tok);
                    after != Some(&Tok::OpenCT)
                },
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

/// Helper for tests and tools: the value of an integer token text.
pub fn parse_int(s: &str) -> Option<BigInt> {
    s.parse().ok()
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
        assert_eq!(read1("a :- b, c."), c(":-", vec![a("a"), c(",", vec![a("b"), a("c")])]));
        assert_eq!(read1("x(1 - -1)."), c("x", vec![c("-", vec![Term::int(1), Term::int(-1)])]));
        assert_eq!(read1("x(- 1)."), c("x", vec![c("-", vec![Term::int(1)])]));
        assert_eq!(read1("x(-(1))."), c("x", vec![c("-", vec![Term::int(1)])]));
        assert_eq!(read1("x(- - -)."), c("x", vec![c("-", vec![c("-", vec![a("-")])])]));
        assert_eq!(read1("x(f(:-, -->))."), c("x", vec![c("f", vec![a(":-"), a("-->")])]));
        assert_eq!(read1("x(f(a:-b))."), c("x", vec![c("f", vec![c(":-", vec![a("a"), a("b")])])]));
        assert_eq!(read1("not p(X) ."), c("not", vec![c("p", vec![Term::Var(VarId(0))])]));
        assert_eq!(read1("x(2^3^4)."), c("x", vec![c("^", vec![Term::int(2), c("^", vec![Term::int(3), Term::int(4)])])]));
        assert_eq!(read1("x(a-b-c)."), c("x", vec![c("-", vec![c("-", vec![a("a"), a("b")]), a("c")])]));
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
        assert_eq!(e[0].render(), "ERROR: f.pl:2:8: Syntax error: Operator expected");
    }

    #[test]
    fn lists_and_curly() {
        assert_eq!(read1("x([a|b])."), c("x", vec![c("[|]", vec![a("a"), a("b")])]));
        assert_eq!(read1("x({a,b})."), c("x", vec![c("{}", vec![c(",", vec![a("a"), a("b")])])]));
        assert_eq!(read1("x([])."), c("x", vec![a("[]")]));
    }

    #[test]
    fn variables_share_by_name() {
        let (c, _) = read_clauses("t", "p(X, _, X, _).");
        assert_eq!(c[0].var_names.len(), 3);
    }
}
