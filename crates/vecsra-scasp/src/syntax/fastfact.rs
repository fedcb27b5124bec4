//! A fast path of the reader (docs/scasp-engine.md §1.1, §6.6) for the clauses a control cycle
//! sends most: ground facts written plainly, such as `at(o3, 232, -14, 0).`.
//!
//! [`try_fact`] accepts only a strict subset of the syntax — a name of lower-case ASCII
//! letters, digits and `_` that is no operator; arguments that are such names, nested
//! compounds of them (the `(` right after the name), or decimal integers fitting `i64`
//! (`-` directly before the digits for a negative one, no leading zeros); spaces, tabs
//! and newlines between tokens; the end `.` followed by layout or the end of the text —
//! and gives up (`None`) on anything else, without consuming input, so the general lexer
//! and parser read the clause as before. What it returns is exactly what they would have
//! built (checked by the tests below against the general reader).

use super::ast::{Number, Term};
use super::ops::OpTable;
use std::sync::Arc;

/// Where a clause starts or the reader resumes: byte offset, line, column (characters).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct At {
    /// Byte offset.
    pub pos: usize,
    /// Line, from 1.
    pub line: u32,
    /// Column, from 1.
    pub col: u32,
}

struct Cur<'a> {
    b: &'a [u8],
    at: At,
}

/// Deepest nesting of compound arguments the fast path reads.
const MAX_DEPTH: u32 = 8;

impl Cur<'_> {
    fn peek(&self) -> Option<u8> {
        self.b.get(self.at.pos).copied()
    }

    fn bump(&mut self) {
        if self.b[self.at.pos] == b'\n' {
            self.at.line += 1;
            self.at.col = 1;
        } else {
            self.at.col += 1;
        }
        self.at.pos += 1;
    }

    fn layout(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n')) {
            self.bump();
        }
    }

    fn name(&mut self, ops: &OpTable) -> Option<&str> {
        let start = self.at.pos;
        if !matches!(self.peek(), Some(b'a'..=b'z')) {
            return None;
        }
        while matches!(
            self.peek(),
            Some(b'a'..=b'z' | b'A'..=b'Z' | b'0'..=b'9' | b'_')
        ) {
            self.bump();
        }
        // ASCII only, so the slice is valid UTF-8
        let n = std::str::from_utf8(&self.b[start..self.at.pos]).ok()?;
        if ops.is_op(n) {
            return None;
        }
        Some(n)
    }

    fn int(&mut self) -> Option<i64> {
        let neg = self.peek() == Some(b'-');
        if neg {
            self.bump();
        }
        let start = self.at.pos;
        while matches!(self.peek(), Some(b'0'..=b'9')) {
            self.bump();
        }
        let digits = &self.b[start..self.at.pos];
        if digits.is_empty() || (digits.len() > 1 && digits[0] == b'0') {
            return None;
        }
        // `1.5`, `1e3`, `1_000`, `0'c`, `12abc`: not ours
        if matches!(self.peek(), Some(b'_' | b'\'' | b'a'..=b'z' | b'A'..=b'Z'))
            || (self.peek() == Some(b'.')
                && matches!(self.b.get(self.at.pos + 1), Some(b'0'..=b'9')))
        {
            return None;
        }
        let v: i64 = std::str::from_utf8(digits).ok()?.parse().ok()?;
        Some(if neg { v.checked_neg()? } else { v })
    }

    /// `name` or `name(args)` (the `(` right after the name).
    fn callable(&mut self, ops: &OpTable, depth: u32) -> Option<Term> {
        let name: Arc<str> = Arc::from(self.name(ops)?);
        if self.peek() != Some(b'(') {
            return Some(Term::Atom(name));
        }
        if depth >= MAX_DEPTH {
            return None;
        }
        self.bump();
        let mut args = Vec::new();
        loop {
            self.layout();
            let a = match self.peek()? {
                b'0'..=b'9' | b'-' => Term::Num(Number::Int(self.int()?)),
                b'a'..=b'z' => self.callable(ops, depth + 1)?,
                _ => return None,
            };
            args.push(a);
            self.layout();
            match self.peek()? {
                b',' => self.bump(),
                b')' => {
                    self.bump();
                    return Some(Term::Compound(name, args));
                }
                _ => return None,
            }
        }
    }
}

/// The reader's operator table (`OpTable::reader`, what `parser::read_clauses` reads with),
/// built once.
pub fn reader_ops() -> &'static OpTable {
    static READER: std::sync::OnceLock<OpTable> = std::sync::OnceLock::new();
    READER.get_or_init(OpTable::reader)
}

/// Reads one plain ground fact at `at` in `src`: the term, where it starts, and where the
/// reader resumes (just after the end `.`). `None` when the clause there is not of the
/// fast kind (nothing is consumed then).
pub fn try_fact(src: &str, at: At, ops: &OpTable) -> Option<(Term, At, At)> {
    let mut c = Cur {
        b: src.as_bytes(),
        at,
    };
    c.layout();
    let start = c.at;
    let t = c.callable(ops, 0)?;
    c.layout();
    if c.peek() != Some(b'.') {
        return None;
    }
    c.bump();
    match c.peek() {
        None | Some(b' ' | b'\t' | b'\n') => Some((t, start, c.at)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::parser::read_clauses_impl;

    /// A clause as read: term, line, column, offset, number of variable names.
    type Read = (Term, u32, u32, u32, usize);

    /// The clauses read from `src`, with or without the fast path, and the syntax errors.
    fn read(src: &str, fast: bool) -> (Vec<Read>, Vec<String>) {
        let ops = OpTable::reader();
        let (cs, errs) = read_clauses_impl("t", src, &ops, fast);
        (
            cs.into_iter()
                .map(|c| {
                    let n = c.var_names.len();
                    (c.term, c.pos.line, c.pos.col, c.pos.offset, n)
                })
                .collect(),
            errs.iter().map(|d| d.render()).collect(),
        )
    }

    fn general(src: &str) -> Vec<(Term, u32, u32, u32)> {
        let (cs, errs) = read(src, false);
        assert!(errs.is_empty(), "{src}: {errs:?}");
        cs.into_iter().map(|(t, l, c, o, _)| (t, l, c, o)).collect()
    }

    #[test]
    fn mixed_texts_read_alike_with_and_without_the_fast_path() {
        for src in [
            "p(a). % comment\nq(b).\n",
            "p(a).\nq(X) :- p(X).\nr(1, -2).\n",
            "s(a)./* c */ t(b).",
            "u(1.5). u(2). u('A'). u(-3). u(- 4).",
            "p(a).\nbroken(.\nq(b).\n",
            "p(a)",
            "é(1). f(2).",
            "p(is). p(a).",
        ] {
            assert_eq!(read(src, true), read(src, false), "{src}");
        }
    }

    fn fast_all(src: &str) -> Option<Vec<(Term, u32, u32, u32)>> {
        let ops = OpTable::reader();
        let mut at = At {
            pos: 0,
            line: 1,
            col: 1,
        };
        let mut out = Vec::new();
        loop {
            let mut c = Cur {
                b: src.as_bytes(),
                at,
            };
            c.layout();
            if c.peek().is_none() {
                return Some(out);
            }
            let (t, s, next) = try_fact(src, at, &ops)?;
            out.push((t, s.line, s.col, s.pos as u32));
            at = next;
        }
    }

    #[test]
    fn plain_facts_read_as_the_general_reader_reads_them() {
        for src in [
            "at(o3, 232, -14, 0).",
            "p.\nq(a).\n\n  r(b,c)  .\n",
            "obj(o1,kind(car),at(1,-2,3)). obj(o2, kind(person), at(0,0,0)).",
            "big(9223372036854775807, -9223372036854775807).",
            "t(a_b, aB9, x_1).\n\tt(zero, 0).",
            "nest(a(b(c(d)))).",
        ] {
            assert_eq!(fast_all(src), Some(general(src)), "{src}");
        }
    }

    #[test]
    fn anything_else_is_left_to_the_general_reader() {
        let ops = OpTable::reader();
        let at = At {
            pos: 0,
            line: 1,
            col: 1,
        };
        for src in [
            "p(X).",
            "p('quoted').",
            "p(\"str\").",
            "p(1.5).",
            "p(1e3).",
            "p(007).",
            "p(0'a).",
            "p(1_000).",
            "p(- 1).",
            "p([a]).",
            "p(a) :- q.",
            "p (a).",
            "p(a)./* c */",
            "-p(a).",
            "p(is).",
            "mod(a).",
            "p(99999999999999999999).",
            "p(a).q",
            "p(é).",
            "p(a)",
            "p(a,).",
            "p(a,b",
            "Q(a).",
        ] {
            assert!(try_fact(src, at, &ops).is_none(), "{src}");
        }
    }

    /// Random fact texts (seeded) mixing fast-path clauses with near misses.
    #[test]
    fn random_fact_texts_read_alike() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut rnd = |n: u64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % n
        };
        let atoms = ["a", "bed3", "o_1", "xY", "is", "mod", "'q'", "[]", "X", "_"];
        let layout = ["", " ", "  ", "\n", "\t", "\n  "];
        for _ in 0..2000 {
            let mut src = String::new();
            for _ in 0..1 + rnd(4) {
                fn arg(r: &mut dyn FnMut(u64) -> u64, atoms: &[&str], d: u32) -> String {
                    crate::stack::grow(|| match r(6) {
                        0 | 1 => atoms[r(atoms.len() as u64) as usize].to_string(),
                        2 => format!("{}", r(2000) as i64 - 1000),
                        3 => ["007", "1.5", "0", "- 2", "-0", "12a"][r(6) as usize].to_string(),
                        _ if d < 3 => {
                            let n = 1 + r(3);
                            let a: Vec<String> = (0..n).map(|_| arg(r, atoms, d + 1)).collect();
                            format!("f{}({})", r(3), a.join(","))
                        }
                        _ => "z".to_string(),
                    })
                }
                let head = arg(&mut rnd, &atoms, 0);
                src.push_str(layout[rnd(layout.len() as u64) as usize]);
                src.push_str(&head);
                src.push_str(layout[rnd(2) as usize]);
                src.push('.');
                src.push_str(layout[1 + rnd(layout.len() as u64 - 1) as usize]);
            }
            assert_eq!(read(&src, true), read(&src, false), "{src:?}");
        }
    }
}
