//! Stress tests of the `vecsra-scasp` binary on input-sized structures (issue 14, item 5):
//! a list of 100,000 elements and a term nested 100,000 deep are read, compiled, solved and
//! printed (plain and `--tree`; `--json` for a shallower term); a recursion a million levels deep and a `not` over
//! a deep chain end with the resource-limit error of the default limits (`--max-depth`);
//! a user-defined `forall/2` compiles. Each runs the built binary in a child process, so a
//! stack overflow (SIGABRT/SIGSEGV) shows as a failure: every test asserts an exit *code*
//! and the answer or error text. The child has a hang guard (minutes, far above the
//! seconds these take), which only turns a hang into a failure and times nothing.

mod common;

use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;

/// Hang guard for one run of the binary.
const GUARD: Duration = Duration::from_secs(300);

fn program_file(name: &str, text: &str) -> PathBuf {
    common::program_file("stress", name, text)
}

/// Runs the binary; fails the test if it ended by a signal or ran past [`GUARD`].
fn run(args: &[&str], file: &PathBuf) -> common::Run {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"));
    cmd.args(args).arg(file);
    let r = common::run_guarded(cmd, GUARD);
    assert!(
        r.code.is_some(),
        "vecsra-scasp {args:?} {} hung (killed)",
        file.display()
    );
    r
}

fn list_program(n: usize) -> String {
    let items: Vec<String> = (0..n).map(|i| i.to_string()).collect();
    format!(
        "p([{}]).\nfirst([X|_], X).\n?- p(L), first(L, F).\n",
        items.join(",")
    )
}

fn nested_program(n: usize) -> String {
    format!(
        "p({}a{}).\nhead(f(X), X).\n?- p(T), head(T, S).\n",
        "f(".repeat(n),
        ")".repeat(n)
    )
}

#[test]
fn list_of_100000_elements_is_answered() {
    let n = 100_000;
    let f = program_file("list.pl", &list_program(n));
    let r = run(&["-s1"], &f);
    assert_eq!(r.code, Some(0), "stderr: {}", common::tail(&r.stderr));
    assert!(r.stdout.contains("Answer 1"), "{}", common::tail(&r.stdout));
    assert!(r.stdout.contains("F = 0"), "{}", common::tail(&r.stdout));
    // the whole list is printed, last element included
    let last = format!(",{}]", n - 1);
    assert!(r.stdout.contains(&last), "{}", common::tail(&r.stdout));
    let r = run(&["-s1", "--tree"], &f);
    assert_eq!(r.code, Some(0), "--tree: {}", common::tail(&r.stderr));
    assert!(
        r.stdout.contains(&last),
        "--tree: {}",
        common::tail(&r.stdout)
    );
}

#[test]
fn term_nested_100000_deep_is_answered() {
    let n = 100_000;
    let f = program_file("nested.pl", &nested_program(n));
    for args in [&["-s1"][..], &["-s1", "--tree"][..]] {
        let r = run(args, &f);
        assert_eq!(r.code, Some(0), "{args:?}: {}", common::tail(&r.stderr));
        assert!(
            r.stdout.contains("Answer 1"),
            "{args:?}: {}",
            common::tail(&r.stdout)
        );
        // `S` is the term one level down: n-1 `f(`s around `a`
        let s_line = r
            .stdout
            .lines()
            .find(|l| l.starts_with("S = "))
            .map(|l| l.trim_end_matches(','))
            .unwrap_or_else(|| panic!("{args:?}: no binding of S: {}", common::tail(&r.stdout)));
        let expected = format!("S = {}a{}", "f(".repeat(n - 1), ")".repeat(n - 1));
        assert!(
            s_line == expected,
            "{args:?}: wrong S ({} bytes)",
            s_line.len()
        );
    }
}

#[test]
fn nested_term_in_json_is_answered() {
    // JSON is indented per level (as the reference writes it), so its size grows with the
    // square of the depth: a shallower term keeps the output small.
    let n = 500;
    let f = program_file("nested_json.pl", &nested_program(n));
    let r = run(&["-s1", "--json"], &f);
    assert_eq!(r.code, Some(0), "{}", common::tail(&r.stderr));
    // parse without serde_json's recursion limit, on a thread with room for the depth
    let text = r.stdout;
    let v = std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(move || {
            use serde::Deserialize;
            let mut de = serde_json::Deserializer::from_str(&text);
            de.disable_recursion_limit();
            let v = serde_json::Value::deserialize(&mut de).expect("one JSON document");
            let answers = v["answers"].as_array().map(|a| a.len());
            // the binding of S: n-1 nested `f`s
            let mut depth = 0;
            let mut t = &v["answers"][0]["bindings"]["S"]["value"];
            while t["functor"] == "f" {
                depth += 1;
                t = &t["args"][0];
            }
            std::mem::forget(v); // a deep Value drops recursively
            (answers, depth)
        })
        .expect("thread")
        .join()
        .expect("parse JSON");
    assert_eq!(v, (Some(1), n - 1));
}

/// `r` ended with exit code 1 and the resource-limit message.
fn assert_resource_limit(r: &common::Run) {
    assert_eq!(r.code, Some(1), "stdout: {}", common::tail(&r.stdout));
    assert!(
        r.stderr.contains("resource limit reached"),
        "{}",
        common::tail(&r.stderr)
    );
}

#[test]
fn recursion_a_million_levels_deep_stops_at_the_depth_limit() {
    let f = program_file(
        "rec.pl",
        "c(0).\nc(N) :- N > 0, M is N-1, c(M).\n?- c(1000000).\n",
    );
    let r = run(&[], &f);
    assert_resource_limit(&r);
    assert!(!r.stdout.contains("Answer 1"));
    // within a raised limit the same recursion (here 20,000 deep) is answered
    let f = program_file(
        "rec20k.pl",
        "c(0).\nc(N) :- N > 0, M is N-1, c(M).\n?- c(20000).\n",
    );
    let r = run(&["-s1"], &f);
    assert_eq!(r.code, Some(0), "{}", common::tail(&r.stderr));
    assert!(r.stdout.contains("c(20000)"), "{}", common::tail(&r.stdout));
}

#[test]
fn not_over_a_deep_chain_stops_at_the_depth_limit() {
    let f = program_file(
        "notchain.pl",
        "q(N) :- N > 0, M is N-1, q(M).\n?- not q(1000000).\n",
    );
    let r = run(&[], &f);
    assert_resource_limit(&r);
    // a shorter chain is answered: `q(N)` fails for every N (no base case)
    let f = program_file(
        "notchain5k.pl",
        "q(N) :- N > 0, M is N-1, q(M).\n?- not q(5000).\n",
    );
    let r = run(&["-s1"], &f);
    assert_eq!(r.code, Some(0), "{}", common::tail(&r.stderr));
    assert!(
        r.stdout.contains("not q(5000)"),
        "{}",
        common::tail(&r.stdout)
    );
}

#[test]
fn user_defined_forall_compiles() {
    // used to recurse without end in the compiler (SIGABRT); the reference: no models
    let f = program_file(
        "forall.pl",
        "p :- forall(a,b). forall(A,B) :- q. q. ?- p.\n",
    );
    let r = run(&["-s0"], &f);
    assert_eq!(r.code, Some(0), "{}", common::tail(&r.stderr));
    assert!(r.stderr.contains("No models"), "{}", r.stderr);
    // with `b` true, `forall(a, b)` holds: `a` quantifies nothing
    let f = program_file("forall2.pl", "p :- forall(a,b). a. b. ?- p.\n");
    let r = run(&["-s0"], &f);
    assert_eq!(r.code, Some(0), "{}", common::tail(&r.stderr));
    assert!(r.stdout.contains("Answer 1"), "{}", r.stdout);
}
