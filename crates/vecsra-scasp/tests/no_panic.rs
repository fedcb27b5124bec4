//! Robustness: no input makes the `vecsra-scasp` binary panic (issue 3,
//! docs/scasp-engine.md §7.3 "Fuzzing").
//!
//! Tricky inputs (`common/tricky.rs`, which the crate's unit tests
//! `src/internal_tests/reader.rs` also feed to the reader and the compiler, with proptest
//! over token streams, bytes and edited programs) plus very deep nesting, which could
//! overflow a recursive parser's stack, go through the binary, both `--dump-rules` and a
//! normal run: the process must not panic (exit 101 or a "panicked at" message) nor die of
//! a signal, and must finish within a time limit.
//!
//! The cargo-fuzz target over the same entry points lives outside the workspace, in
//! `/fuzz/fuzz_targets/reader.rs`.

mod common;
#[path = "common/tricky.rs"]
mod tricky;

use std::path::Path;
use std::process::Command;
use std::time::Duration;
use tricky::TRICKY;

/// Runs the binary in `dir` with `args` under the hang guard `limit`: its exit code and
/// stderr, or why it did not end (a signal ends the test in `common::run_guarded`).
fn run_bin(dir: &Path, args: &[&str], limit: Duration) -> Result<(i32, String), String> {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"));
    cmd.args(args).current_dir(dir);
    let r = common::run_guarded(cmd, limit);
    match r.code {
        Some(code) => Ok((code, r.stderr)),
        None => Err(format!("did not finish within {limit:?}")),
    }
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

/// Runs the binary (`--dump-rules`, then `-s1`) on each input; fails with every problem
/// seen.
fn check_binary(tag: &str, inputs: &[String]) {
    let dir = scratch_dir();
    let mut problems = Vec::new();
    for (k, src) in inputs.iter().enumerate() {
        let name = format!("{tag}{k}.pl");
        std::fs::write(dir.join(&name), src).expect("write input");
        for args in [
            vec!["--dump-rules", name.as_str()],
            vec!["-s1", name.as_str()],
        ] {
            let shown: String = src.chars().take(60).collect();
            // a hang guard, not a speed requirement (the machine may be busy)
            match run_bin(&dir, &args, Duration::from_secs(30)) {
                Err(e) => problems.push(format!("{args:?} on {shown:?}: {e}")),
                Ok((101, err)) => {
                    problems.push(format!("{args:?} on {shown:?}: panicked: {}", err.trim()))
                }
                Ok((_, err)) if err.contains("panicked at") => {
                    problems.push(format!("{args:?} on {shown:?}: panicked: {}", err.trim()))
                }
                Ok(_) => {}
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} problem(s):\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn binary_survives_tricky_inputs() {
    let mut inputs: Vec<String> = TRICKY.iter().map(|s| format!("{s}\n?- p.\n")).collect();
    inputs.extend(TRICKY.iter().map(|s| s.to_string()));
    check_binary("tricky", &inputs);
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
    check_binary("deep", &inputs);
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
                if code == 101 {
                    problems.push(format!("{args:?}: crashed ({code:?}): {}", err.trim()));
                } else if err.trim().is_empty() {
                    problems.push(format!("{args:?}: stopped without a message on stderr"));
                }
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
