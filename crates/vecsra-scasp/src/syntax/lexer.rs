//! The tokenizer of the reader (docs/scasp-engine.md §1.1): Prolog tokens with positions.
//!
//! Follows SWI-Prolog's token syntax where the design needs it: quoted atoms with escapes,
//! `0'c` character codes, `0x`/`0o`/`0b` integers, `_` digit groups, floats with
//! `Inf`/`NaN`, `1r3` rationals, strings, and the "functional notation" flag for a `(`
//! written directly after a name. A `.` followed by layout, `%` or the end of the text ends
//! a clause. Non-ASCII letters follow Unicode (`é` starts an atom, `É` a variable); other
//! non-ASCII, non-space characters are symbol characters.

use num_bigint::BigInt;
use num_traits::{Num, Zero};
use std::fmt;

/// What a token is.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    /// An unquoted atom: letter-digit (`foo`), symbol-char (`=..`) or solo (`!`, `;`).
    Name(String),
    /// A quoted atom `'...'` (escapes resolved).
    QName(String),
    /// A variable name (`X`, `_foo`, `_`).
    Var(String),
    /// An integer literal (non-negative; `-` is a separate token).
    Int(BigInt),
    /// A float literal (non-negative, or infinite / NaN).
    Float(f64),
    /// A rational literal `NrD` (non-negative numerator).
    Rat(BigInt, BigInt),
    /// A double-quoted string.
    Str(String),
    /// A back-quoted string.
    BackQ(String),
    /// `(` written directly after a name or variable (functional notation).
    OpenCT,
    /// `(` after layout or punctuation.
    Open,
    /// `)`.
    Close,
    /// `[`.
    OpenList,
    /// `]`.
    CloseList,
    /// `{`.
    OpenCurly,
    /// `}`.
    CloseCurly,
    /// `,`.
    Comma,
    /// `|`.
    Bar,
    /// The end of a clause: `.` followed by layout, `%` or the end of the text.
    End,
}

impl fmt::Display for Tok {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Tok::Name(s) => write!(f, "{s}"),
            Tok::QName(s) => write!(f, "'{s}'"),
            Tok::Var(s) => write!(f, "{s}"),
            Tok::Int(i) => write!(f, "{i}"),
            Tok::Float(x) => write!(f, "{x}"),
            Tok::Rat(n, d) => write!(f, "{n}r{d}"),
            Tok::Str(s) => write!(f, "\"{s}\""),
            Tok::BackQ(s) => write!(f, "`{s}`"),
            Tok::OpenCT | Tok::Open => write!(f, "("),
            Tok::Close => write!(f, ")"),
            Tok::OpenList => write!(f, "["),
            Tok::CloseList => write!(f, "]"),
            Tok::OpenCurly => write!(f, "{{"),
            Tok::CloseCurly => write!(f, "}}"),
            Tok::Comma => write!(f, ","),
            Tok::Bar => write!(f, "|"),
            Tok::End => write!(f, "."),
        }
    }
}

/// A token with its position.
#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    /// The token.
    pub tok: Tok,
    /// Line (from 1).
    pub line: u32,
    /// Column (from 1, in characters).
    pub col: u32,
    /// Byte offset of the first character.
    pub offset: usize,
    /// Byte offset just after the last character.
    pub end: usize,
    /// True when layout (space, newline, comment) came directly before the token.
    pub layout_before: bool,
}

/// A lexical error: message and position (line, column, byte offset).
#[derive(Clone, Debug, PartialEq)]
pub struct LexError {
    /// SWI-style message, e.g. `Illegal number`.
    pub message: String,
    /// Line, from 1.
    pub line: u32,
    /// Column, from 1.
    pub col: u32,
    /// Byte offset.
    pub offset: usize,
}

/// True for the ASCII symbol characters and for non-ASCII characters that are neither
/// letters, digits nor white space (Unicode symbols such as `→` or `😀`).
pub fn is_symbol_char(c: char) -> bool {
    if c.is_ascii() {
        "+-*/\\^<>=~:.?@#&$".contains(c)
    } else {
        !c.is_alphanumeric() && !c.is_whitespace() && !is_solo_unicode(c)
    }
}

fn is_solo_unicode(_c: char) -> bool {
    false
}

/// True for characters that may continue a letter-digit name.
pub fn is_alnum(c: char) -> bool {
    c == '_' || c.is_alphanumeric()
}

/// True for characters that start a variable (uppercase letters and `_`).
pub fn is_var_start(c: char) -> bool {
    c == '_' || c.is_uppercase()
}

/// True for characters that start a letter-digit atom (letters that are not uppercase).
pub fn is_atom_start(c: char) -> bool {
    c.is_alphabetic() && !c.is_uppercase()
}

/// The tokenizer over one source text.
pub struct Lexer<'a> {
    src: &'a str,
    pos: usize,
    line: u32,
    col: u32,
    after_name: bool,
}

impl<'a> Lexer<'a> {
    /// A lexer at the start of `src`.
    pub fn new(src: &'a str) -> Self {
        Lexer {
            src,
            pos: 0,
            line: 1,
            col: 1,
            after_name: false,
        }
    }

    fn peek(&self) -> Option<char> {
        self.src[self.pos..].chars().next()
    }

    fn peek_at(&self, n: usize) -> Option<char> {
        self.src[self.pos..].chars().nth(n)
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.pos += c.len_utf8();
        if c == '\n' {
            self.line += 1;
            self.col = 1;
        } else {
            self.col += 1;
        }
        Some(c)
    }

    fn err(&self, msg: &str) -> LexError {
        LexError {
            message: msg.to_string(),
            line: self.line,
            col: self.col,
            offset: self.pos,
        }
    }

    /// Skips layout and comments; returns whether any was skipped. An unterminated block
    /// comment is an error.
    fn skip_layout(&mut self) -> Result<bool, LexError> {
        let mut any = false;
        loop {
            match self.peek() {
                Some(c) if c.is_whitespace() => {
                    self.bump();
                    any = true;
                }
                Some('%') => {
                    while let Some(c) = self.peek() {
                        if c == '\n' {
                            break;
                        }
                        self.bump();
                    }
                    any = true;
                }
                Some('/') if self.peek_at(1) == Some('*') => {
                    let start = self.err("Unterminated block comment");
                    self.bump();
                    self.bump();
                    loop {
                        match self.bump() {
                            None => return Err(start),
                            Some('*') if self.peek() == Some('/') => {
                                self.bump();
                                break;
                            }
                            _ => {}
                        }
                    }
                    any = true;
                }
                _ => return Ok(any),
            }
        }
    }

    /// Skips to just after the next clause end (`.` followed by layout or end of text),
    /// ignoring quoted text. Used to resynchronize after a syntax error.
    pub fn skip_to_end(&mut self) {
        loop {
            match self.next_token() {
                Ok(Some(t)) if t.tok == Tok::End => return,
                Ok(Some(_)) => {}
                Ok(None) => return,
                Err(_) => {
                    // skip one character and keep going
                    if self.bump().is_none() {
                        return;
                    }
                }
            }
        }
    }

    /// The current position (line, column, byte offset).
    pub fn position(&self) -> (u32, u32, usize) {
        (self.line, self.col, self.pos)
    }

    /// Continues reading at `at` (after a clause read by `syntax::fastfact`).
    pub(crate) fn resume_at(&mut self, at: crate::syntax::fastfact::At) {
        self.pos = at.pos;
        self.line = at.line;
        self.col = at.col;
        self.after_name = false;
    }

    /// The source text.
    pub(crate) fn source(&self) -> &'a str {
        self.src
    }

    /// The next token, `Ok(None)` at the end of the text.
    pub fn next_token(&mut self) -> Result<Option<Token>, LexError> {
        let layout = self.skip_layout()?;
        let (line, col, offset) = (self.line, self.col, self.pos);
        let Some(c) = self.peek() else {
            return Ok(None);
        };
        let mut tok = self.token(c)?;
        if tok == Tok::Open && self.after_name && !layout {
            tok = Tok::OpenCT;
        }
        self.after_name = matches!(tok, Tok::Name(_) | Tok::QName(_) | Tok::Var(_));
        Ok(Some(Token {
            tok,
            line,
            col,
            offset,
            end: self.pos,
            layout_before: layout || offset == 0,
        }))
    }

    fn token(&mut self, c: char) -> Result<Tok, LexError> {
        match c {
            '(' => {
                self.bump();
                Ok(Tok::Open)
            }
            ')' => {
                self.bump();
                Ok(Tok::Close)
            }
            '[' => {
                self.bump();
                Ok(Tok::OpenList)
            }
            ']' => {
                self.bump();
                Ok(Tok::CloseList)
            }
            '{' => {
                self.bump();
                Ok(Tok::OpenCurly)
            }
            '}' => {
                self.bump();
                Ok(Tok::CloseCurly)
            }
            ',' => {
                self.bump();
                Ok(Tok::Comma)
            }
            '|' => {
                self.bump();
                if self.peek() == Some('|') {
                    self.bump();
                    return Ok(Tok::Name("||".into()));
                }
                Ok(Tok::Bar)
            }
            '!' | ';' => {
                self.bump();
                Ok(Tok::Name(c.to_string()))
            }
            '\'' => {
                self.bump();
                Ok(Tok::QName(self.quoted('\'')?))
            }
            '"' => {
                self.bump();
                Ok(Tok::Str(self.quoted('"')?))
            }
            '`' => {
                self.bump();
                Ok(Tok::BackQ(self.quoted('`')?))
            }
            '0'..='9' => self.number(),
            '.' if matches!(self.peek_at(1), None | Some('%'))
                || self.peek_at(1).is_some_and(char::is_whitespace) =>
            {
                self.bump();
                Ok(Tok::End)
            }
            c if is_var_start(c) => Ok(Tok::Var(self.take_while(is_alnum))),
            c if c.is_alphabetic() => Ok(Tok::Name(self.take_while(is_alnum))),
            c if is_symbol_char(c) => Ok(Tok::Name(self.take_while(is_symbol_char))),
            _ => {
                let e = self.err("Illegal character");
                self.bump();
                Err(e)
            }
        }
    }

    fn take_while(&mut self, f: impl Fn(char) -> bool) -> String {
        let start = self.pos;
        while let Some(c) = self.peek() {
            if !f(c) {
                break;
            }
            self.bump();
        }
        self.src[start..self.pos].to_string()
    }

    /// Reads the body of a quoted item up to the closing `q` (already past the opening).
    fn quoted(&mut self, q: char) -> Result<String, LexError> {
        let start = self.err("End of file in quoted item");
        let mut out = String::new();
        loop {
            let Some(c) = self.bump() else {
                return Err(start);
            };
            if c == q {
                if self.peek() == Some(q) {
                    self.bump();
                    out.push(q);
                    continue;
                }
                return Ok(out);
            }
            if c == '\\' {
                if let Some(ch) = self.escape()? {
                    out.push(ch);
                }
                continue;
            }
            out.push(c);
        }
    }

    /// Reads an escape sequence after `\`; `None` for a line continuation.
    fn escape(&mut self) -> Result<Option<char>, LexError> {
        let e = self.err("Undefined escape sequence");
        let Some(c) = self.bump() else { return Err(e) };
        let ch = match c {
            'n' => '\n',
            't' => '\t',
            'r' => '\r',
            'a' => '\x07',
            'b' => '\x08',
            'f' => '\x0c',
            'v' => '\x0b',
            'e' => '\x1b',
            's' => ' ',
            '0'..='7' => {
                let mut s = String::from(c);
                while let Some(d) = self.peek() {
                    if d.is_digit(8) {
                        s.push(d);
                        self.bump();
                    } else {
                        break;
                    }
                }
                if self.peek() == Some('\\') {
                    self.bump();
                }
                let v = u32::from_str_radix(&s, 8).map_err(|_| e.clone())?;
                return char::from_u32(v).map(Some).ok_or(e);
            }
            'x' => {
                let s = self.take_while(|d| d.is_ascii_hexdigit());
                if self.peek() == Some('\\') {
                    self.bump();
                }
                let v = u32::from_str_radix(&s, 16).map_err(|_| e.clone())?;
                return char::from_u32(v).map(Some).ok_or(e);
            }
            'u' | 'U' => {
                let n = if c == 'u' { 4 } else { 8 };
                let mut s = String::new();
                for _ in 0..n {
                    match self.peek() {
                        Some(d) if d.is_ascii_hexdigit() => {
                            s.push(d);
                            self.bump();
                        }
                        _ => return Err(e),
                    }
                }
                let v = u32::from_str_radix(&s, 16).map_err(|_| e.clone())?;
                return char::from_u32(v).map(Some).ok_or(e);
            }
            '\n' => return Ok(None),
            '\\' | '\'' | '"' | '`' => c,
            _ => return Err(e),
        };
        Ok(Some(ch))
    }

    fn digits(&mut self, radix: u32) -> String {
        let mut s = String::new();
        while let Some(c) = self.peek() {
            if c.is_digit(radix) {
                s.push(c);
                self.bump();
            } else if c == '_'
                && self.peek_at(1).is_some_and(|d| d.is_digit(radix))
                && !s.is_empty()
            {
                self.bump();
            } else {
                break;
            }
        }
        s
    }

    fn number(&mut self) -> Result<Tok, LexError> {
        let e = self.err("Illegal number");
        if self.peek() == Some('0') {
            match self.peek_at(1) {
                Some('\'') => {
                    // 0'c character code
                    self.bump();
                    self.bump();
                    let Some(c) = self.bump() else { return Err(e) };
                    let code = match c {
                        '\\' => match self.escape()? {
                            Some(ch) => ch as u32,
                            None => return Err(e),
                        },
                        '\'' => {
                            if self.peek() == Some('\'') {
                                self.bump();
                                '\'' as u32
                            } else {
                                return Err(e);
                            }
                        }
                        c => c as u32,
                    };
                    return Ok(Tok::Int(BigInt::from(code)));
                }
                Some(r @ ('x' | 'o' | 'b')) => {
                    let radix = match r {
                        'x' => 16,
                        'o' => 8,
                        _ => 2,
                    };
                    if self.peek_at(2).is_some_and(|d| d.is_digit(radix)) {
                        self.bump();
                        self.bump();
                        let s = self.digits(radix);
                        return BigInt::from_str_radix(&s, radix)
                            .map(Tok::Int)
                            .map_err(|_| e);
                    }
                }
                _ => {}
            }
        }
        let int = self.digits(10);
        // rational NrD
        if self.peek() == Some('r') && self.peek_at(1).is_some_and(|d| d.is_ascii_digit()) {
            self.bump();
            let den = self.digits(10);
            let n = BigInt::from_str_radix(&int, 10).map_err(|_| e.clone())?;
            let d = BigInt::from_str_radix(&den, 10).map_err(|_| e.clone())?;
            if d.is_zero() {
                return Err(e);
            }
            return Ok(Tok::Rat(n, d));
        }
        let mut text = int.clone();
        let mut is_float = false;
        if self.peek() == Some('.') && self.peek_at(1).is_some_and(|d| d.is_ascii_digit()) {
            self.bump();
            text.push('.');
            text.push_str(&self.digits(10));
            is_float = true;
        }
        if matches!(self.peek(), Some('e' | 'E')) {
            let sign = self.peek_at(1);
            let (skip, ok) = match sign {
                Some('+' | '-') => (2, self.peek_at(2).is_some_and(|d| d.is_ascii_digit())),
                Some(d) if d.is_ascii_digit() => (1, true),
                _ => (0, false),
            };
            if ok {
                text.push('e');
                self.bump();
                if skip == 2 {
                    text.push(self.bump().unwrap_or('+'));
                }
                text.push_str(&self.digits(10));
                is_float = true;
            }
        }
        if is_float {
            let v: f64 = text.parse().map_err(|_| e.clone())?;
            if self.src[self.pos..].starts_with("Inf") {
                for _ in 0..3 {
                    self.bump();
                }
                return Ok(Tok::Float(f64::INFINITY));
            }
            if self.src[self.pos..].starts_with("NaN") {
                for _ in 0..3 {
                    self.bump();
                }
                return Ok(Tok::Float(f64::NAN));
            }
            if v.is_infinite() {
                return Err(e);
            }
            return Ok(Tok::Float(v));
        }
        BigInt::from_str_radix(&int, 10)
            .map(Tok::Int)
            .map_err(|_| e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<Tok> {
        let mut l = Lexer::new(s);
        let mut v = Vec::new();
        while let Some(t) = l.next_token().unwrap() {
            v.push(t.tok);
        }
        v
    }

    #[test]
    fn basic_tokens() {
        assert_eq!(
            toks("p(X, 'a b') :- q."),
            vec![
                Tok::Name("p".into()),
                Tok::OpenCT,
                Tok::Var("X".into()),
                Tok::Comma,
                Tok::QName("a b".into()),
                Tok::Close,
                Tok::Name(":-".into()),
                Tok::Name("q".into()),
                Tok::End
            ]
        );
    }

    #[test]
    fn numbers() {
        assert_eq!(toks("0'a"), vec![Tok::Int(97.into())]);
        assert_eq!(toks("0' "), vec![Tok::Int(32.into())]);
        assert_eq!(toks("0'\\n"), vec![Tok::Int(10.into())]);
        assert_eq!(toks("0x1F"), vec![Tok::Int(31.into())]);
        assert_eq!(toks("1_000_000"), vec![Tok::Int(1_000_000.into())]);
        assert_eq!(toks("1e10"), vec![Tok::Float(1e10)]);
        assert_eq!(toks("1.0Inf"), vec![Tok::Float(f64::INFINITY)]);
        assert_eq!(toks("1r3"), vec![Tok::Rat(1.into(), 3.into())]);
        assert_eq!(toks("2. "), vec![Tok::Int(2.into()), Tok::End]);
    }

    #[test]
    fn escapes_and_unicode() {
        assert_eq!(toks("'don''t'"), vec![Tok::QName("don't".into())]);
        assert_eq!(toks("'\\u00e9'"), vec![Tok::QName("é".into())]);
        assert_eq!(
            toks("émile Émile"),
            vec![Tok::Name("émile".into()), Tok::Var("Émile".into())]
        );
        assert_eq!(toks("→"), vec![Tok::Name("→".into())]);
    }

    #[test]
    fn errors_do_not_panic() {
        for s in ["'abc", "0'", "/* x", "0x", "\"abc\\q\"", "1r0"] {
            let mut l = Lexer::new(s);
            let mut n = 0;
            while let Ok(Some(_)) = l.next_token() {
                n += 1;
                if n > 10 {
                    break;
                }
            }
        }
    }
}
