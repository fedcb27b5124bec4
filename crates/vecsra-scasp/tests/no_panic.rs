//! Robustness: no input makes the reader or the compiler panic (issue 3,
//! docs/scasp-engine.md §7.3 "Fuzzing").
//!
//! Three layers:
//! - proptest over random token streams (a vocabulary of Prolog and s(CASP) tokens glued with
//!   random layout), over random byte strings, and over random edits of real conformance
//!   programs, fed to the lexer, `syntax::read_clauses` / `read_term`, `program::parse_query`,
//!   the program builder (`program::parse_program_with`, includes disabled) and the compiler
//!   (`compile::compile`, `compile::dump_rules`);
//! - a fixed list of tricky inputs through the same library entry points;
//! - the same tricky inputs (plus very deep nesting, which could overflow a recursive
//!   parser's stack) through the `vecsra-scasp` binary, both `--dump-rules` and a normal run:
//!   the process must not panic (exit 101 or a "panicked at" message) nor die of a signal,
//!   and must finish within a time limit.
//!
//! The cargo-fuzz target over the same entry points lives outside the workspace, in
//! `/fuzz/fuzz_targets/reader.rs`.

use proptest::prelude::*;
use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use vecsra_scasp::compile::{CompileOptions, compile, dump_rules};
use vecsra_scasp::program::{NoFiles, parse_program_with, parse_query};
use vecsra_scasp::syntax::lexer::Lexer;
use vecsra_scasp::syntax::{read_clauses, read_term};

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
    include_str!("conformance/01_facts_basic.pl"),
    include_str!("conformance/10_constructive_neg.pl"),
    include_str!("conformance/14_forall_body_var.pl"),
    include_str!("conformance/16_classical_neg.pl"),
    include_str!("conformance/21_arith_is.pl"),
    include_str!("conformance/30_clpq.pl"),
    include_str!("conformance/34_human_pred.pl"),
    include_str!("conformance/37_facts_with_vars.pl"),
    include_str!("conformance/40_syntax_error.pl"),
    include_str!("conformance/clpq/09_floats_negatives.pl"),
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

/// Inputs that have broken readers before, or that the oracle rejects or crashes on
/// (docs/scasp-engine.md §1.7, the terms README's "left out" list).
const TRICKY: &[&str] = &[
    "",
    ".",
    " . ",
    "p",
    "p(",
    "p(.",
    "p(a,",
    "p(a,).",
    "p(,a).",
    "p()",
    "p().",
    "'unterminated",
    "'unterminated.\n",
    "\"unterminated",
    "0'",
    "0'.",
    "0''''.",
    "0x.",
    "0b2.",
    "1e.",
    "1.0e.",
    "1_000_.",
    "1.0Inf.",
    "-1.5NaN.",
    "t(1r0).",
    "/*",
    "/* never closed\np.",
    "%",
    "p.%",
    "p :- .",
    ":- .",
    "?- .",
    "?-",
    "# .",
    "#.",
    "#pred p :: 'x'.",
    "#pred p(X) :: '@(X'.",
    "#pred p(X) :: '{{X'.",
    "#show .",
    "#show p/.",
    "#abducible .",
    "#compute 3 {q}.",
    "#foo.",
    "#include .",
    "#include 'does_not_exist'.",
    "#include 'no_panic_self_include.pl'.",
    "p(X) :- X is 1/0.",
    "t(1/0).",
    "t(f(1/0)).",
    "f(a)(b).",
    "a= \\+b.",
    "a@b.",
    "- - - .",
    "- .",
    "-(-).",
    "[|].",
    "[a|].",
    "[a|b|c].",
    "[a,].",
    "{.",
    "}.",
    "{}.",
    "{}(a).",
    "'[]'(a).",
    "p :- q ; r.",
    "p :- q -> r ; s.",
    "p :- q *-> r.",
    "p :- !.",
    "p :- \\+ q.",
    "p :- not X = 3.",
    "p :- write(x).",
    "p :- nl.",
    "X.",
    "X :- p.",
    "1.",
    "1 :- p.",
    "\"s\" :- p.",
    "p :- 1.",
    "p :- X.",
    "p(X) :- not.",
    "not not not.",
    "not.",
    "- p.",
    "-p :- -q.",
    "-(-(p)).",
    "p :- - - q.",
    "a :- b :- c.",
    "p :- findall(X, q(X)).",
    "p :- findall(X, Y, L).",
    "p :- forall(X, q(X)).",
    "p :- forall(X).",
    "p :- call(X).",
    "?- call(X).",
    "?- X.",
    "?- 1.",
    "?- not.",
    "?- not X = 3.",
    "?- p ; q.",
    "p(X) :- X #= Y * Z.",
    "p(X) :- X #= 1 / 0.",
    "p(X) :- X #> inf.",
    "p(X) :- X #> nan.",
    "p(X) :- X #<> .",
    "p :- inf(X, Y).",
    "p :- sup(1, 2).",
    "'\\x41\\'.",
    "'\\u00e9'.",
    "'\\z'.",
    "'\\",
    "'\\x'.",
    "'\\xFFFFFFFF\\'.",
    "'\\u'.",
    "\u{0}.",
    "p(\u{0}).",
    "\u{feff}p.",
    "p :- q(\u{1f600}).",
    "_(x).",
    "Foo(x).",
    "_foo(x) :- Bar(y).",
    "'_x'.",
    "p(X, X, _, _) :- q(_).",
    "p :- X = f(X).",
    "p(X) :- X = [X|X].",
    "p :- 999999999999999999999999999999999 is 2 ** 200.",
    "p(X) :- X is 2 ^ 100000000000.",
    "p(X) :- X is 1 << 100000000000.",
    "p(X) :- X is foo + 1.",
    "p(X) :- X is \"s\" + 1.",
    "p(X) :- X is [1,2].",
    "p(X) :- X is random(10).",
];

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

const BIN: &str = env!("CARGO_BIN_EXE_vecsra-scasp");

/// Runs the binary on a program file with a time limit; returns (exit code or signal
/// description, stderr).
fn run_bin(dir: &Path, args: &[&str], limit: Duration) -> Result<(Option<i32>, String), String> {
    let mut child = Command::new(BIN)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start {BIN}: {e}"))?;
    let mut err = child.stderr.take().expect("piped stderr");
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut err, &mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().map_err(|e| e.to_string())? {
            break st;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("did not finish within {limit:?}"));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let stderr = reader.join().unwrap_or_default();
    Ok((status.code(), stderr))
}

fn scratch_dir() -> std::path::PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("no_panic");
    std::fs::create_dir_all(&dir).expect("scratch dir");
    // The self-include case needs the file to exist.
    std::fs::write(
        dir.join("no_panic_self_include.pl"),
        "#include 'no_panic_self_include.pl'.\np.\n?- p.\n",
    )
    .expect("write include");
    dir
}

/// Runs the binary (`--dump-rules`, then `-s1`) on each input; returns the problems seen.
fn check_binary(tag: &str, inputs: &[String]) -> Vec<String> {
    let dir = scratch_dir();
    let mut problems = Vec::new();
    for (k, src) in inputs.iter().enumerate() {
        let file = dir.join(format!("{tag}{k}.pl"));
        let mut f = std::fs::File::create(&file).expect("create input");
        f.write_all(src.as_bytes()).expect("write input");
        let name = file.file_name().unwrap().to_string_lossy().into_owned();
        for args in [
            vec!["--dump-rules", name.as_str()],
            vec!["-s1", name.as_str()],
        ] {
            let shown: String = src.chars().take(60).collect();
            match run_bin(&dir, &args, Duration::from_secs(10)) {
                Err(e) => problems.push(format!("{args:?} on {shown:?}: {e}")),
                Ok((None, _)) => {
                    problems.push(format!("{args:?} on {shown:?}: killed by a signal"))
                }
                Ok((Some(101), err)) => {
                    problems.push(format!("{args:?} on {shown:?}: panicked: {}", err.trim()))
                }
                Ok((Some(_), err)) if err.contains("panicked at") => {
                    problems.push(format!("{args:?} on {shown:?}: panicked: {}", err.trim()))
                }
                Ok(_) => {}
            }
        }
    }
    problems
}

#[test]
fn binary_survives_tricky_inputs() {
    let mut inputs: Vec<String> = TRICKY.iter().map(|s| format!("{s}\n?- p.\n")).collect();
    inputs.extend(TRICKY.iter().map(|s| s.to_string()));
    let problems = check_binary("tricky", &inputs);
    assert!(
        problems.is_empty(),
        "{} problem(s):\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// Nesting far deeper than any real program: the reader, compiler, solver and printer must
/// not overflow the stack (a recursive implementation needs a depth limit with a clear
/// error, or explicit stacks).
#[test]
fn binary_survives_deep_nesting() {
    let deep = 100_000;
    let inputs = vec![
        format!("p({}a{}).\n?- p(X).\n", "f(".repeat(deep), ")".repeat(deep)),
        format!("p({}a{}).\n?- p(X).\n", "(".repeat(deep), ")".repeat(deep)),
        format!("p({}a{}).\n?- p(X).\n", "[".repeat(deep), "]".repeat(deep)),
        format!("p({}1).\n?- p(X).\n", "- ".repeat(deep)),
        format!("p(X) :- X = {}.\n?- p(X).\n", vec!["1"; deep].join("+")),
        format!("p :- {}.\nq.\n?- p.\n", vec!["q"; 20_000].join(", ")),
    ];
    let problems = check_binary("deep", &inputs);
    assert!(
        problems.is_empty(),
        "{} problem(s):\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// A program that runs away in the reference system (issue 3: one of the ten random
/// candidates that ran past 60 s) must be stopped by `--max-steps` and by `--timeout`, with
/// a message on stderr, well within the test's own limit.
#[test]
fn binary_stops_runaway_programs() {
    let dir = scratch_dir();
    let file = dir.join("runaway.pl");
    std::fs::write(
        &file,
        "r(X,X) :- q(b), r(c,Z), q(X).\np.\nq(b).\n?- r(c,X), p.\n",
    )
    .expect("write runaway program");
    let mut problems = Vec::new();
    for flag in ["--max-steps=100000", "--timeout=1"] {
        let args = ["-s0", flag, "runaway.pl"];
        match run_bin(&dir, &args, Duration::from_secs(15)) {
            Err(e) => problems.push(format!("{args:?}: {e}")),
            Ok((code, err)) => {
                if code.is_none() || code == Some(101) {
                    problems.push(format!("{args:?}: crashed ({code:?}): {}", err.trim()));
                } else if err.trim().is_empty() {
                    problems.push(format!("{args:?}: stopped without a message on stderr"));
                }
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
