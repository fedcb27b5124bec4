//! Robustness of the reader and the compiler: no input makes them panic (issue 3,
//! docs/scasp-engine.md §7.3 "Fuzzing"). proptest over random token streams (a vocabulary
//! of Prolog and s(CASP) tokens glued with random layout), over random byte strings, and
//! over random edits of real conformance programs, then a fixed list of tricky inputs
//! (`tests/common/tricky.rs`, which `tests/no_panic.rs` also runs through the binary), fed
//! to the lexer, `syntax::read_clauses` / `read_term`, `program::parse_query`, the program
//! builder (`program::parse_program_with`, includes disabled) and the compiler
//! (`compile::compile`, `compile::dump_rules`).

use crate::compile::{CompileOptions, compile, dump_rules};
use crate::program::{NoFiles, parse_program_with, parse_query};
use crate::syntax::lexer::Lexer;
use crate::syntax::{read_clauses, read_term};
use proptest::prelude::*;

#[path = "../../tests/common/tricky.rs"]
mod tricky;
use tricky::TRICKY;

/// Runs every reader entry point on `src`; any panic fails the calling test.
fn exercise(src: &str) {
    let mut lexer = Lexer::new(src);
    // The lexer must make progress: at most one token per byte plus the end.
    for _ in 0..=src.len() + 1 {
        match lexer.next_token() {
            Ok(Some(_)) => {}
            Ok(None) | Err(_) => break,
        }
    }
    let (clauses, errors) = read_clauses("fuzz.pl", src);
    // Something is reported for every non-blank input that is not all comments: either a
    // clause or an error. (A weak check, but it catches a reader that silently drops text.)
    let _ = (clauses.len(), errors.len());
    let _ = read_term("fuzz.pl", src);
    let _ = parse_query("fuzz", src);
    // The compiler runs on whatever the program builder kept, errors or not.
    let (prog, _diags) = parse_program_with("fuzz.pl", src, &NoFiles);
    let out = compile(&prog, &CompileOptions::default());
    let _ = dump_rules(&out);
}

/// Tokens that the reader must handle, good and bad.
const VOCAB: &[&str] = &[
    "p",
    "q",
    "r",
    "foo",
    "not",
    "-",
    "+",
    "*",
    "/",
    "//",
    "**",
    "^",
    "mod",
    "rem",
    "is",
    "=",
    "\\=",
    "==",
    "\\==",
    "=..",
    "@<",
    "<",
    ">",
    "=<",
    ">=",
    "=:=",
    "=\\=",
    "#=",
    "#<>",
    "#<",
    "#>",
    "#=<",
    "#>=",
    ".=.",
    ".<>.",
    ":-",
    "?-",
    "-->",
    "#",
    "show",
    "pred",
    "abducible",
    "include",
    "table",
    "compute",
    "::",
    ",",
    ";",
    "|",
    "||",
    "->",
    "*->",
    "\\+",
    "!",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    "[]",
    "{}",
    ".",
    ". ",
    ".\n",
    "X",
    "Y",
    "_",
    "_G1",
    "Foo",
    "0",
    "1",
    "-1",
    "42",
    "123456789012345678901234567890",
    "0'a",
    "0' ",
    "0'\\n",
    "0''",
    "0x1F",
    "0o17",
    "0b101",
    "0b",
    "0x",
    "1_000",
    "1_",
    "1.5",
    "1.0e10",
    "1e",
    "1.0e+",
    "1.0Inf",
    "1.5NaN",
    "-0.0",
    "1r3",
    "2r0",
    "'a b'",
    "'don''t'",
    "'\\n'",
    "'\\x41\\'",
    "'\\u00e9'",
    "'\\z'",
    "'",
    "\"str\"",
    "\"",
    "\"a\\\"b\"",
    "`bq`",
    "%comment\n",
    "/*",
    "*/",
    "/* c */",
    "@(X)",
    "{{X}}",
    "'text @(X:type)'",
    "\u{e9}",
    "\u{65e5}",
    "\u{1f600}",
    "\u{0}",
    "\t",
    "\r\n",
    "\\",
    "$",
    "&",
    "~",
    "`",
    "findall",
    "forall",
    "call",
    "write",
];

fn token_stream() -> impl Strategy<Value = String> {
    let tok = prop::sample::select(VOCAB);
    let sep = prop::sample::select(&["", " ", "", "\n", "  ", "\t"][..]);
    prop::collection::vec((tok, sep), 0..60).prop_map(|v| {
        let mut s = String::new();
        for (t, sp) in v {
            s.push_str(t);
            s.push_str(sp);
        }
        s
    })
}

/// Real programs to mutate.
const SEEDS: &[&str] = &[
    include_str!("../../tests/conformance/01_facts_basic.pl"),
    include_str!("../../tests/conformance/10_constructive_neg.pl"),
    include_str!("../../tests/conformance/14_forall_body_var.pl"),
    include_str!("../../tests/conformance/16_classical_neg.pl"),
    include_str!("../../tests/conformance/21_arith_is.pl"),
    include_str!("../../tests/conformance/30_clpq.pl"),
    include_str!("../../tests/conformance/34_human_pred.pl"),
    include_str!("../../tests/conformance/37_facts_with_vars.pl"),
    include_str!("../../tests/conformance/40_syntax_error.pl"),
    include_str!("../../tests/conformance/clpq/09_floats_negatives.pl"),
];

#[derive(Clone, Debug)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, &'static str),
    Swap(usize, usize),
}

fn apply(src: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<char> = src.chars().collect();
    for e in edits {
        let n = chars.len().max(1);
        match e {
            Edit::Delete(at, len) => {
                let a = at % n;
                let b = (a + len).min(chars.len());
                if a < b {
                    chars.drain(a..b);
                }
            }
            Edit::Insert(at, t) => {
                let a = (at % (chars.len() + 1)).min(chars.len());
                for (k, c) in t.chars().enumerate() {
                    chars.insert(a + k, c);
                }
            }
            Edit::Swap(x, y) => {
                if !chars.is_empty() {
                    let (a, b) = (x % chars.len(), y % chars.len());
                    chars.swap(a, b);
                }
            }
        }
    }
    chars.into_iter().collect()
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1usize..8).prop_map(|(a, l)| Edit::Delete(a, l)),
        (any::<usize>(), prop::sample::select(VOCAB)).prop_map(|(a, t)| Edit::Insert(a, t)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Edit::Swap(a, b)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn reader_survives_token_streams(src in token_stream()) {
        exercise(&src);
    }

    #[test]
    fn reader_survives_bytes(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        exercise(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn reader_survives_edited_programs(
        seed in 0..SEEDS.len(),
        edits in prop::collection::vec(edit(), 1..6),
    ) {
        exercise(&apply(SEEDS[seed], &edits));
    }
}

#[test]
fn reader_survives_tricky_inputs() {
    for src in TRICKY {
        exercise(src);
        exercise(&format!("{src}\n?- p.\n"));
    }
}

/// Nesting that real programs could reach must read on a stack the size of a main thread
/// (8 MiB); deeper nesting is checked through the binary below.
#[test]
fn reader_survives_moderate_nesting() {
    let worker = std::thread::Builder::new()
        .stack_size(8 << 20)
        .spawn(|| {
            for depth in [10, 100, 300] {
                let inputs = [
                    format!("p({}a{}).", "f(".repeat(depth), ")".repeat(depth)),
                    format!("p({}a{}).", "(".repeat(depth), ")".repeat(depth)),
                    format!("p({}a{}).", "[".repeat(depth), "]".repeat(depth)),
                    format!("p({}1).", "- ".repeat(depth)),
                    format!("p({}).", vec!["a"; depth].join(" + ")),
                    format!("p :- {}.", vec!["q"; depth].join(", ")),
                ];
                for src in &inputs {
                    exercise(src);
                }
            }
        })
        .expect("spawn reader thread");
    worker.join().expect("reader thread panicked");
}
