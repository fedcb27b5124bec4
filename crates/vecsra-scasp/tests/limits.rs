//! Limits inside long builtins and the command line's default limits (docs/reliability.md,
//! "Engine limits"). Each test runs the built binary in a child process with a generous
//! hang guard; the guard only turns a hang into a failure, no test times anything.

mod common;

use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;
use vecsra_scasp::api::{Engine, EngineOptions, QueryLimits, Status};

/// Hang guard of one run.
const GUARD: Duration = Duration::from_secs(20);

fn program(name: &str, text: &str) -> PathBuf {
    common::program_file("limits", name, text)
}

/// Runs the binary with `args`; fails on a signal or when the guard runs out.
fn run(args: &[&str]) -> common::Run {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"));
    cmd.args(args);
    let r = common::run_guarded(cmd, GUARD);
    assert!(
        r.code.is_some(),
        "{args:?}: still running after the {GUARD:?} hang guard"
    );
    r
}

/// The case: sixty goals `X is 3^2600000` (4.1 Mbit each, under the integer bound;
/// a fraction of a second each) with a 100 ms limit end with the time-limit status, not
/// `true` after many seconds.
#[test]
fn long_big_integer_goals_stop_at_the_deadline() {
    let goals: Vec<String> = (0..60).map(|i| format!("X{i} is 3^2600000")).collect();
    let f = program("pow60.pl", &format!("p :- {}.\n?- p.\n", goals.join(", ")));
    let r = run(&["--timeout=0.1", f.to_str().unwrap()]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(
        r.stderr.contains("time limit reached after 0 answer(s)"),
        "{}",
        r.stderr
    );
    assert!(!r.stdout.contains("Answer"), "{}", r.stdout);
}

#[test]
fn integers_above_the_bound_are_a_resource_error() {
    // 3^6000000 has 9.5 Mbit, above the default 8 Mbit: refused before it is computed
    let f = program("pow_big.pl", "p :- X is 3^6000000.\nq.\n?- p.\n");
    let r = run(&[f.to_str().unwrap()]);
    assert_eq!(r.code, Some(1), "{}", r.stderr);
    assert!(
        r.stderr.contains("resource limit reached") && r.stderr.contains("--max-int-bits"),
        "{}",
        r.stderr
    );
    assert!(!r.stdout.contains("Answer"), "{}", r.stdout);
    // the bound is a flag: small bounds refuse small powers, products and shifts
    for (goal, refused) in [
        ("X is 2^900", false),
        ("X is 2^2000", true),
        ("Y is 2^600, X is Y*Y", true),
        ("X is 1 << 1500", true),
        ("X is 1 << 900", false),
    ] {
        let f = program("pow_small.pl", &format!("p :- {goal}.\n?- p.\n"));
        let r = run(&["--max-int-bits=1000", f.to_str().unwrap()]);
        assert_eq!(
            r.stderr.contains("resource limit reached"),
            refused,
            "{goal}: {}",
            r.stderr
        );
        assert_eq!(
            r.stdout.contains("Answer 1"),
            !refused,
            "{goal}: {}",
            r.stdout
        );
    }
}

#[test]
fn findall_collections_are_bounded() {
    let mut src = String::new();
    for i in 0..20_000 {
        src.push_str(&format!("n({i}).\n"));
    }
    src.push_str("q(L) :- findall(X, n(X), L).\n?- q(L).\n");
    let f = program("findall.pl", &src);
    // 1 MiB: 16384 term nodes for one findall
    let r = run(&["--max-memory=1", f.to_str().unwrap()]);
    assert_eq!(r.code, Some(1), "{}", r.stderr);
    assert!(
        r.stderr
            .contains("resource limit reached (findall/3 collected more than"),
        "{}",
        r.stderr
    );
    // under the default bound it collects all
    let r = run(&[f.to_str().unwrap()]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(r.stdout.contains("Answer 1"));
    // the library's bound (`QueryLimits::max_findall_nodes`): the search stops with the
    // limit status; a bound above the 20,000 elements collects them all
    let session = Engine::new(EngineOptions::default())
        .load_str("findall", &src, &[])
        .expect("load")
        .session();
    let bounded = |nodes| QueryLimits {
        max_findall_nodes: Some(nodes),
        ..QueryLimits::default()
    };
    let mut answers = session.program_query(bounded(1000)).expect("a query");
    assert_eq!(answers.next().map(|a| a.err()), Some(Some(Status::Limit)));
    let mut answers = session.program_query(bounded(100_000)).expect("a query");
    let a = answers.next().expect("an answer").expect("not a limit");
    assert_eq!(a.binding_text("L").matches(',').count(), 19_999);
}

#[test]
fn a_runaway_recursion_ends_under_the_default_limits() {
    // without a depth limit the deadline stops it (a short one here; the default is 60 s)
    let f = program(
        "runaway.pl",
        "p(X) :- X > 0, Y is X-1, p(Y).\n?- p(1000000000).\n",
    );
    let r = run(&["--max-depth=0", "--timeout=0.5", f.to_str().unwrap()]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(r.stderr.contains("time limit reached"), "{}", r.stderr);
    // with the defaults, the depth limit ends it first
    let r = run(&[f.to_str().unwrap()]);
    assert_eq!(r.code, Some(1), "{}", r.stderr);
    assert!(r.stderr.contains("resource limit reached"), "{}", r.stderr);
}

#[test]
fn huge_and_bad_flag_values() {
    let f = program("ok.pl", "p.\n?- p.\n");
    let file = f.to_str().unwrap();
    // huge time limits mean no limit (they used to overflow a Duration and panic)
    for t in [
        "--timeout=1e300",
        "--timeout=1e19",
        "--timeout=inf",
        "--timeout=0",
    ] {
        let r = run(&[t, file]);
        assert_eq!(r.code, Some(0), "{t}: {}", r.stderr);
        assert!(r.stdout.contains("Answer 1"), "{t}: {}", r.stdout);
    }
    // out of range or malformed: status 2 and a message naming the option
    for (args, opt) in [
        (
            vec!["--max-line-bytes", "18446744073709551615"],
            "--max-line-bytes",
        ),
        (vec!["--max-line-bytes", "0"], "--max-line-bytes"),
        (
            vec!["--max-program-bytes=99999999999999999999"],
            "--max-program-bytes",
        ),
        (
            vec!["--idle-timeout-ms=18446744073709551615"],
            "--idle-timeout-ms",
        ),
        (vec!["--max-connections=0"], "--max-connections"),
        (vec!["--timeout=-1"], "--timeout"),
        (vec!["--timeout=nan"], "--timeout"),
        (vec!["--timeout=soon"], "--timeout"),
        (vec!["--max-steps=-5"], "--max-steps"),
        (vec!["--max-depth=4294967296"], "--max-depth"),
        (vec!["--max-memory=2000000"], "--max-memory"),
        (vec!["--width=18446744073709551615"], "--width"),
        (vec!["--bogus"], "--bogus"),
    ] {
        let mut a = args.clone();
        a.push(file);
        let r = run(&a);
        assert_eq!(r.code, Some(2), "{args:?}: {}", r.stderr);
        assert!(r.stderr.contains(opt), "{args:?}: {}", r.stderr);
        assert!(r.stdout.is_empty(), "{args:?}: {}", r.stdout);
    }
}

#[test]
fn an_input_file_that_is_not_a_program_file_says_what_it_is() {
    // The reference's words for a missing file; the precise reason for anything else that
    // cannot be read (a device is never read: `/dev/zero` used to be read without end).
    let bad = program("bad_utf8.pl", "p.\n");
    std::fs::write(&bad, b"p.\n\xff\n").unwrap();
    let dir = bad.parent().unwrap().display().to_string();
    let bad = bad.display().to_string();
    for (file, want) in [
        ("/no/such/file.pl", "does not exist".to_string()),
        (dir.as_str(), "is a directory".to_string()),
        ("/dev/zero", "is not a regular file".to_string()),
        (bad.as_str(), "is not UTF-8 at byte 3".to_string()),
    ] {
        let r = run(&[file]);
        assert_eq!(r.code, Some(1), "{file}: {}", r.stderr);
        assert!(
            r.stderr.contains(&format!("Input file {file} {want}")),
            "{file}: {}",
            r.stderr
        );
    }
}

/// A derivation of n literals of growing size (`d(N, f(f(...)))`) has a heap of n cells but
/// a model and a justification tree of n²/2 term nodes: at n = 6000 the answer alone would
/// take about 2.6 GiB. The memory bound counts the answer as it is built (and the `--json`
/// text as it is written), so the query ends with the resource error within the bound,
/// not with the kernel's OOM kill.
#[test]
fn an_answer_larger_than_the_memory_bound_is_a_resource_error() {
    let chain =
        |n: u32| format!("d(0, a).\nd(N, f(X)) :- N > 0, M is N - 1, d(M, X).\n?- d({n}, X).\n");
    let big = program("chain6000.pl", &chain(6_000));
    for mode in [&[][..], &["--json"], &["--tree"]] {
        let mut args: Vec<&str> = mode.to_vec();
        args.extend(["--max-memory=256", big.to_str().unwrap()]);
        let r = run(&args);
        assert_eq!(r.code, Some(1), "{args:?}: {}", r.stderr);
        assert!(
            r.stderr
                .contains("resource limit reached (the answer's terms, tree and model"),
            "{args:?}: {}",
            r.stderr
        );
        assert!(
            r.peak_kb < 512 * 1024,
            "{args:?}: peak resident memory {} KiB under a 256 MiB bound",
            r.peak_kb
        );
        assert!(!r.stdout.contains("Answer 1"), "{args:?}: {}", r.stdout);
    }
    // the same chain, small enough for the bound, is answered in full
    let small = program("chain300.pl", &chain(300));
    let r = run(&["--max-memory=256", "--tree", small.to_str().unwrap()]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let deepest = format!("{}a{}", "f(".repeat(300), ")".repeat(300));
    assert!(r.stdout.contains(&format!("X = {deepest}")), "{}", r.stdout);
}

/// The library's driver (`api::Answers`) builds its answers within the same bound: the chain
/// ends with [`Status::Limit`], in the test's own process, without the answer being built.
#[test]
fn the_library_bounds_the_answers_it_builds() {
    let src = "d(0, a).\nd(N, f(X)) :- N > 0, M is N - 1, d(M, X).\n";
    let session = Engine::new(EngineOptions::default())
        .load_str("chain", src, &[])
        .expect("load")
        .session();
    let limits = |cells| QueryLimits {
        max_cells: Some(cells),
        ..QueryLimits::default()
    };
    // 4 MiB of heap cells: the heap of the chain fits, its answer (8 · 10⁶ term nodes) not
    let mut answers = session.query("d(4000, X)", limits(1 << 18)).expect("query");
    assert_eq!(answers.next().map(|a| a.err()), Some(Some(Status::Limit)));
    assert_eq!(answers.status(), Some(Status::Limit));
    assert!(answers.next().is_none());
    // a short chain is answered
    let mut answers = session.query("d(50, X)", limits(1 << 18)).expect("query");
    let a = answers.next().expect("an answer").expect("not a limit");
    assert_eq!(a.binding_text("X").matches("f(").count(), 50);
}
