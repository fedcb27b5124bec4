//! The term writer: SWI `writeq`/`print` style (docs/scasp-engine.md §5.2) and variable naming (§5.4).
//!
//! This is the one writer of the crate. It prints owned [`Term`]s; the solver converts heap
//! terms to `Term` first. What it reproduces from SWI-Prolog 9:
//! - atoms quoted only when needed (`hello`, `'Hello'`, `[]` vs `'[]'`, `'don\'t'`,
//!   Unicode letters and symbols as SWI classifies them);
//! - operators written infix/prefix with SWI's spacing: symbolic operators glued unless two
//!   symbol characters (or two alphanumerics) would touch (`1- -1`, `a+ -1`), alphabetic
//!   operators surrounded by spaces (`a mod b`, `X is Y`), a space between a prefix `-`/`+`
//!   and a number (`- 1`) or a bracketed operand (`- (a+b)`), operator atoms bracketed as
//!   operands (`(-)-(-)`);
//! - shortest round-trip floats with `.0` (`1.0e+15`, `0.0001`, `1.0e-5`, `1.0Inf`,
//!   `1.5NaN`), rationals as `N/D`, big integers in full;
//! - lists `[a,b|T]`, curly terms `{a,b}`, strings `"a\"b"`, `'$VAR'(N)` as `A`, `B1`, ...
//!
//! Variables print through a caller-supplied naming function, so answers can inline their
//! constraints (`X | {X ∉ [a]}`) and choose names as docs/scasp-engine.md §5.4 says ([`name_vars`]).

use crate::syntax::ast::{Number, QUOTED_NIL, Term, VarId};
use crate::syntax::lexer::{is_alnum, is_atom_start, is_symbol_char};
use crate::syntax::ops::OpTable;
use rustc_hash::FxHashMap;
use std::sync::OnceLock;

/// How to write a term.
pub struct WriteOpts<'a> {
    /// The operator table.
    pub ops: &'a OpTable,
    /// Quote atoms and strings where needed (`writeq`); `false` is `write`.
    pub quoted: bool,
    /// Print `'$VAR'(N)` as a variable name (`print/1` does).
    pub numbervars: bool,
    /// `portray_clause` spacing: a space after the comma between arguments and list
    /// elements (`f(a, b)`, `[1, 2]`).
    pub space_args: bool,
    /// The text of a variable (name, possibly with inlined constraints).
    pub var: &'a dyn Fn(VarId) -> String,
}

/// The table answers, models and trees are printed with (SWI defaults plus `not` and
/// the CLP(Q) comparisons).
pub fn scasp_ops() -> &'static OpTable {
    static T: OnceLock<OpTable> = OnceLock::new();
    T.get_or_init(OpTable::scasp_writer)
}

/// SWI's default table (the `.rules` listing).
pub fn swi_ops() -> &'static OpTable {
    static T: OnceLock<OpTable> = OnceLock::new();
    T.get_or_init(OpTable::swi)
}

/// Writes `t` with `print/1` style options (quoted, numbervars, s(CASP) operators) at
/// priority 1200 (top level: `a:-b`), naming variables with `var`.
pub fn term_to_string(t: &Term, var: &dyn Fn(VarId) -> String) -> String {
    print_style(t, 1200, var)
}

/// Writes `t` as an argument (priority 999: `(a:-b)`), `print/1` style.
pub fn arg_to_string(t: &Term, var: &dyn Fn(VarId) -> String) -> String {
    print_style(t, 999, var)
}

/// Writes `t` at priority `prec`, `print/1` style.
fn print_style(t: &Term, prec: u32, var: &dyn Fn(VarId) -> String) -> String {
    quoted_with(scasp_ops(), t, prec, var)
}

/// Writes `t` at priority `prec` as the `.rules` listing does: `print/1` style with SWI's
/// default operators.
pub fn listing_style(t: &Term, prec: u32, var: &dyn Fn(VarId) -> String) -> String {
    quoted_with(swi_ops(), t, prec, var)
}

/// Writes `t` at priority `prec` quoted, with numbervars, under `ops`.
fn quoted_with(ops: &OpTable, t: &Term, prec: u32, var: &dyn Fn(VarId) -> String) -> String {
    let o = WriteOpts {
        ops,
        quoted: true,
        numbervars: true,
        space_args: false,
        var,
    };
    write_term(t, prec, &o)
}

/// Writes `t` at priority `prec` with options `o`.
pub fn write_term(t: &Term, prec: u32, o: &WriteOpts<'_>) -> String {
    let mut w = Writer {
        out: String::new(),
        o,
        fresh: false,
        spaces: Vec::new(),
    };
    w.term(t, prec, false);
    w.finish()
}

/// The text of atom `name` as `writeq` prints it.
pub fn atom_text(name: &str) -> String {
    if atom_needs_quotes(name) {
        quote(name, '\'')
    } else {
        name.to_string()
    }
}

/// True when `writeq` quotes atom `name`.
pub fn atom_needs_quotes(name: &str) -> bool {
    match name {
        "[]" | "!" | ";" | "{}" => return false,
        "," | "|" | "" => return true,
        _ => {}
    }
    if name == QUOTED_NIL {
        return false; // the text already carries its quotes
    }
    let mut cs = name.chars();
    let first = cs.next().unwrap_or(' ');
    if is_atom_start(first) {
        return !name.chars().all(is_alnum);
    }
    if name.chars().all(is_symbol_char) {
        // a lone `.` or a comment start would not read back
        return name == "." || name.starts_with("/*");
    }
    true
}

/// `s` between quote characters `q`, with SWI's escapes.
pub fn quote(s: &str, q: char) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push(q);
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            '\x07' => out.push_str("\\a"),
            '\x08' => out.push_str("\\b"),
            '\x0c' => out.push_str("\\f"),
            '\x0b' => out.push_str("\\v"),
            '\0' => out.push_str("\\0\\"),
            c if c == q => {
                out.push('\\');
                out.push(c);
            }
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                out.push_str(&format!("\\x{:x}\\", c as u32))
            }
            c => out.push(c),
        }
    }
    out.push(q);
    out
}

/// Numbers print as SWI-Prolog `print/1` writes them (one implementation, in `arith`).
pub use crate::arith::format_number;

/// The name of the `n`-th variable in SWI's `numbervars` scheme: `A`..`Z`, `A1`..`Z1`, ...
pub fn letter_name(n: u64) -> String {
    let l = (b'A' + (n % 26) as u8) as char;
    if n < 26 {
        l.to_string()
    } else {
        format!("{l}{}", n / 26)
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Class {
    Alnum,
    Symbol,
    Other,
}

fn class_of(c: char) -> Class {
    if is_alnum(c) {
        Class::Alnum
    } else if is_symbol_char(c) {
        Class::Symbol
    } else {
        Class::Other
    }
}

struct Writer<'a, 'b> {
    out: String,
    o: &'a WriteOpts<'b>,
    /// The next [`Writer::emit`] starts an operand whose space is decided by its prefix
    /// operator: no glue space.
    fresh: bool,
    /// Byte offsets of `out` where a space goes in (ascending): a prefix operator decides
    /// on the space before its operand after writing the operand in place, and the spaces
    /// go in at the end in one pass (inserting each at once would copy the rest of the
    /// text, quadratic in a chain `- - - ... 1`).
    spaces: Vec<usize>,
}

impl Writer<'_, '_> {
    /// The text, with the pending spaces in.
    fn finish(self) -> String {
        if self.spaces.is_empty() {
            return self.out;
        }
        let mut spaces = self.spaces;
        spaces.sort_unstable();
        let mut res = String::with_capacity(self.out.len() + spaces.len());
        let mut from = 0;
        for at in spaces {
            res.push_str(&self.out[from..at]);
            res.push(' ');
            from = at;
        }
        res.push_str(&self.out[from..]);
        res
    }

    /// Appends a token, inserting a space when it would glue with the previous one.
    fn emit(&mut self, s: &str) {
        if std::mem::take(&mut self.fresh) {
            self.out.push_str(s);
            return;
        }
        if let (Some(last), Some(first)) = (self.out.chars().last(), s.chars().next()) {
            let (a, b) = (class_of(last), class_of(first));
            if a == b && a != Class::Other {
                self.out.push(' ');
            }
        }
        self.out.push_str(s);
    }

    fn atom(&mut self, name: &str) {
        let s = if self.o.quoted {
            atom_text(name)
        } else {
            name.to_string()
        };
        self.emit(&s);
    }

    fn is_op_atom(&self, name: &str) -> bool {
        self.o.ops.is_op(name)
    }

    fn comma(&mut self) {
        self.out.push(',');
        if self.o.space_args {
            self.out.push(' ');
        }
    }

    /// Writes `t` at priority `prec`; `op_arg` is true for operands of operators (then
    /// operator atoms are bracketed).
    fn term(&mut self, t: &Term, prec: u32, op_arg: bool) {
        crate::stack::grow(|| match t {
            Term::Var(v) => {
                let s = (self.o.var)(*v);
                self.emit(&s);
            }
            Term::Num(n) => {
                let s = format_number(n);
                self.emit(&s);
            }
            Term::Str(s) => {
                let s = if self.o.quoted {
                    quote(s, '"')
                } else {
                    s.to_string()
                };
                self.emit(&s);
            }
            Term::Atom(a) => {
                if op_arg && self.is_op_atom(a) && prec < 1200 {
                    self.emit("(");
                    self.atom(a);
                    self.out.push(')');
                } else {
                    self.atom(a);
                }
            }
            Term::Compound(name, args) => self.compound(name, args, prec),
        })
    }

    fn compound(&mut self, name: &str, args: &[Term], prec: u32) {
        if name == "[|]" && args.len() == 2 {
            return self.list(args);
        }
        if name == "{}" && args.len() == 1 {
            self.emit("{");
            self.term(&args[0], 1200, false);
            self.out.push('}');
            return;
        }
        if self.o.numbervars && name == "$VAR" && args.len() == 1 {
            match &args[0] {
                Term::Num(Number::Int(i)) if *i >= 0 => {
                    let s = letter_name(*i as u64);
                    self.emit(&s);
                    return;
                }
                Term::Atom(a)
                    if a.chars()
                        .next()
                        .is_some_and(crate::syntax::lexer::is_var_start)
                        && a.chars().all(is_alnum) =>
                {
                    let s = a.to_string();
                    self.emit(&s);
                    return;
                }
                _ => {}
            }
        }
        if args.len() == 2
            && let Some(def) = self.o.ops.infix(name)
        {
            let open = def.pri > prec;
            if open {
                self.emit("(");
            }
            self.term(&args[0], def.left_max(), true);
            if name == "," {
                self.out.push(',');
            } else if name.chars().next().is_some_and(is_alnum) {
                self.out.push(' ');
                self.atom(name);
                self.out.push(' ');
            } else if name == "|" {
                self.out.push('|');
            } else {
                self.atom(name);
            }
            self.term(&args[1], def.right_max(), true);
            if open {
                self.out.push(')');
            }
            return;
        }
        if args.len() == 1
            && let Some(def) = self.o.ops.prefix(name)
        {
            let open = def.pri > prec;
            if open {
                self.emit("(");
            }
            self.atom(name);
            // write the operand in place as if on its own, then decide on the space
            let last = self.out.chars().last();
            let start = self.out.len();
            self.fresh = true;
            self.term(&args[0], def.right_max(), true);
            self.fresh = false;
            let first = self.out[start..].chars().next().unwrap_or(' ');
            let num_operand = matches!(args[0], Term::Num(_)) || first.is_ascii_digit();
            let space = if first == '(' || ((name == "-" || name == "+") && num_operand) {
                true
            } else {
                // what `emit` does between two tokens
                last.is_some_and(|l| {
                    let (a, b) = (class_of(l), class_of(first));
                    a == b && a != Class::Other
                })
            };
            if space && start < self.out.len() {
                self.spaces.push(start);
            }
            if open {
                self.out.push(')');
            }
            return;
        }
        // canonical form
        self.atom(name);
        self.out.push('(');
        for (i, a) in args.iter().enumerate() {
            if i > 0 {
                self.comma();
            }
            self.term(a, 999, false);
        }
        self.out.push(')');
    }

    fn list(&mut self, args: &[Term]) {
        self.emit("[");
        self.term(&args[0], 999, false);
        let mut tail = &args[1];
        loop {
            match tail {
                Term::Compound(n, a) if &**n == "[|]" && a.len() == 2 => {
                    self.comma();
                    self.term(&a[0], 999, false);
                    tail = &a[1];
                }
                Term::Atom(a) if &**a == "[]" => break,
                t => {
                    self.out.push('|');
                    self.term(t, 999, false);
                    break;
                }
            }
        }
        self.out.push(']');
    }
}

/// Variable names for an answer or listing (docs/scasp-engine.md §5.4).
///
/// `fixed` names keep their names (query variables); the other variables of `terms` get
/// `_` when they occur once (if `singletons_anonymous`) and `A`, `B`, ..., `Z`, `A1`, ...
/// otherwise, in order of first occurrence, skipping names already taken by `fixed`.
#[cfg(any(test, feature = "bench-internals"))]
pub fn name_vars(
    terms: &[&Term],
    fixed: &FxHashMap<VarId, String>,
    singletons_anonymous: bool,
) -> FxHashMap<VarId, String> {
    let (order, count) = var_occurrences(terms);
    assign_names(
        &order,
        fixed,
        |v| singletons_anonymous && count[v.0 as usize] == 1,
        true,
    )
}

/// The variables of `terms` in order of first occurrence, and the number of occurrences of
/// each (indexed by [`VarId`]).
pub fn var_occurrences(terms: &[&Term]) -> (Vec<VarId>, Vec<u32>) {
    let mut order: Vec<VarId> = Vec::new();
    let mut count: Vec<u32> = Vec::new();
    for t in terms {
        t.for_each_var(&mut |v| {
            let i = v.0 as usize;
            if i >= count.len() {
                count.resize(i + 1, 0);
            }
            if count[i] == 0 {
                order.push(v);
            }
            count[i] += 1;
        });
    }
    (order, count)
}

/// Names for the variables of `order` (first-occurrence order): `fixed` ones keep their
/// names, those `anonymous` says are `_` (entered in the map only with `keep_anonymous`:
/// for readers that take a missing name as `_`), the others get `A`, `B`, ... in order,
/// skipping the fixed names.
pub fn assign_names(
    order: &[VarId],
    fixed: &FxHashMap<VarId, String>,
    anonymous: impl Fn(VarId) -> bool,
    keep_anonymous: bool,
) -> FxHashMap<VarId, String> {
    let taken: std::collections::HashSet<&str> = fixed.values().map(|s| s.as_str()).collect();
    let mut names = fixed.clone();
    names.reserve(order.len());
    let mut next = 0u64;
    for &v in order {
        if names.contains_key(&v) {
            continue;
        }
        if anonymous(v) {
            if keep_anonymous {
                names.insert(v, "_".into());
            }
            continue;
        }
        loop {
            let n = letter_name(next);
            next += 1;
            if !taken.contains(n.as_str()) {
                names.insert(v, n);
                break;
            }
        }
    }
    names
}

/// `portray_clause` style text of a query: `?- a(X, [1, 2]),\nb.` (one conjunct per line,
/// spaces after argument commas, final period). Variables are named by `var`.
pub fn format_query(literals: &[Term], var: &dyn Fn(VarId) -> String) -> String {
    let o = WriteOpts {
        ops: scasp_ops(),
        quoted: true,
        numbervars: true,
        space_args: true,
        var,
    };
    let mut s = String::from("?- ");
    for (i, l) in literals.iter().enumerate() {
        if i > 0 {
            s.push_str(",\n");
        }
        s.push_str(&write_term(l, 999, &o));
    }
    s.push('.');
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arith::format_float;
    use crate::syntax::parser::read_clauses;

    fn show(src: &str) -> (String, String) {
        let (c, e) = read_clauses("t", &format!("x({src}).\n"));
        assert!(e.is_empty(), "{src}: {e:?}");
        let t = &c[0].term.args()[0];
        let names = c[0].var_names.clone();
        let var = move |v: VarId| names[v.0 as usize].to_string();
        (arg_to_string(t, &var), term_to_string(t, &var))
    }

    #[track_caller]
    fn check(src: &str, arg: &str, top: &str) {
        assert_eq!(show(src), (arg.to_string(), top.to_string()), "input {src}");
    }

    #[test]
    fn floats() {
        assert_eq!(format_float(1e10), "10000000000.0");
        assert_eq!(format_float(1e15), "1.0e+15");
        assert_eq!(format_float(1e14), "100000000000000.0");
        assert_eq!(format_float(1234567890123456.0), "1.234567890123456e+15");
        assert_eq!(format_float(1e-4), "0.0001");
        assert_eq!(format_float(1e-5), "1.0e-5");
        assert_eq!(format_float(2.5e-5), "2.5e-5");
        assert_eq!(format_float(5e-324), "5.0e-324");
        assert_eq!(format_float(-244.78), "-244.78");
        assert_eq!(format_float(0.30000000000000004), "0.30000000000000004");
    }

    #[test]
    fn operators_and_spacing() {
        check("1 - -1", "1- -1", "1- -1");
        check("- 3", "- 3", "- 3");
        check("-(-(3))", "- - 3", "- - 3");
        check("-(a+b)", "- (a+b)", "- (a+b)");
        check("-(2)^2", "(- 2)^2", "(- 2)^2");
        check("-(2^2)", "- 2^2", "- 2^2");
        check("(-2)^2", "-2^2", "-2^2");
        check("a mod b", "a mod b", "a mod b");
        check("\\ \\ a", "\\ \\a", "\\ \\a");
        check("\\+ (-)", "\\+ (-)", "\\+ (-)");
        check("(-)-(-)", "(-)-(-)", "(-)-(-)");
        check("(a:-b)", "(a:-b)", "a:-b");
        check("(a,b;c)", "(a,b;c)", "a,b;c");
        check("not(-a)", "not-a", "not-a");
        check("(a::b)", "::(a,b)", "::(a,b)");
        check("f(:-, -->)", "f(:-,-->)", "f(:-,-->)");
        check("dynamic(a)", "(dynamic a)", "dynamic a");
        check("1*(-1)", "1* -1", "1* -1");
    }

    #[test]
    fn atoms_and_lists() {
        check("'don''t'", "'don\\'t'", "'don\\'t'");
        check("[a|[b|[c]]]", "[a,b,c]", "[a,b,c]");
        check("[a|'[]']", "[a|'[]']", "[a|'[]']");
        check("'{}'(a)", "{a}", "{a}");
        check("'$VAR'(27)", "B1", "B1");
        check(
            "\"with \\\"quote\\\"\"",
            "\"with \\\"quote\\\"\"",
            "\"with \\\"quote\\\"\"",
        );
        check("'Ωmega'", "'Ωmega'", "'Ωmega'");
        check("'日本'", "日本", "日本");
        check("'∀x'", "'∀x'", "'∀x'");
    }

    #[test]
    fn naming() {
        let t = Term::compound(
            "f",
            vec![
                Term::Var(VarId(0)),
                Term::Var(VarId(1)),
                Term::Var(VarId(1)),
            ],
        );
        let mut fixed = FxHashMap::default();
        fixed.insert(VarId(5), "A".to_string());
        let n = name_vars(&[&t], &fixed, true);
        assert_eq!(n[&VarId(0)], "_");
        assert_eq!(n[&VarId(1)], "B");
    }
}
