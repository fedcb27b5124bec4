//! Dynamic consistency checking (`--dcc`, docs/scasp-engine.md §3.13).
//!
//! - `hamilton_c_agrees_with_the_reference`: the reference suite's `dcc/hamilton_c.pl` with
//!   `--dcc` on both engines: same answers (count, models, bindings). Needs the vendored
//!   suite and `swipl` (`VECSRA_SCASP_VENDOR`, `VECSRA_SCASP_LIB`, `VECSRA_SWIPL`); skipped
//!   with a printed reason without them, a failure under `CI=true`.
//! - small programs where the checks prune: same answers as without, fewer steps.
//!
//! The corpus differential (every conformance program with a denial, with and without
//! `--dcc`) and the command line's option checks are unit tests of the crate
//! (`src/internal_tests/dcc.rs`).

mod common;

use std::path::PathBuf;
use std::process::Command;
use std::time::Duration;
use vecsra_scasp::api::{Engine, EngineOptions, ForallAlgo, QueryLimits};

/// Hang guard of one run (not a speed requirement).
const GUARD: Duration = Duration::from_secs(120);

fn unavailable(why: &str) {
    common::unavailable("dcc reference test", why)
}

fn hamilton() -> PathBuf {
    common::vendor_dir().join("test/all_programs/dcc/hamilton_c.pl")
}

/// Runs `cmd` (no stdin), killing it after [`GUARD`]; `None` when killed.
fn run_guarded(cmd: Command) -> Option<(String, i32)> {
    let r = common::run_guarded(cmd, GUARD);
    r.code.map(|c| (r.stdout, c))
}

/// The answers of a command-line run: per answer, its `% Model` and `% Bindings` lines.
fn answers(out: &str) -> Vec<Vec<String>> {
    let mut res: Vec<Vec<String>> = Vec::new();
    let mut on = false;
    for l in out.lines() {
        if l.contains(" Answer ") && l.contains(" sec)") {
            res.push(Vec::new());
            on = false;
        } else if l == "% Model" {
            on = true;
        } else if on
            && !l.starts_with("% ―")
            && !l.trim().is_empty()
            && let Some(a) = res.last_mut()
        {
            a.push(l.trim_end().to_string());
        }
    }
    res
}

#[test]
fn hamilton_c_agrees_with_the_reference() {
    let file = hamilton();
    if !file.is_file() {
        return unavailable(&format!("no vendored suite at {}", file.display()));
    }
    let swipl = common::swipl();
    if !common::swipl_runs(&swipl) {
        return unavailable(&format!("`{swipl}` does not run (set VECSRA_SWIPL)"));
    }
    let dir = file.parent().expect("folder");
    let mut r = Command::new(&swipl);
    r.arg(common::scasp_lib().join("scasp/main.pl"))
        .args(["-s0", "--dcc", "hamilton_c.pl"])
        .current_dir(dir);
    let (ref_out, ref_code) = run_guarded(r).expect("the reference gave no answer in time");
    let mut o = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"));
    o.args(["-s0", "--dcc", "hamilton_c.pl"]).current_dir(dir);
    let (our_out, our_code) = run_guarded(o).expect("no answer in time");
    assert_eq!(our_code, ref_code);
    let (ours, theirs) = (answers(&our_out), answers(&ref_out));
    assert_eq!(theirs.len(), 3, "the reference's answers:\n{ref_out}");
    assert_eq!(ours, theirs, "ours:\n{our_out}\nreference:\n{ref_out}");
    // the run it stands for: `--dcc` selects `--forall=prev`, whose answers are the same
    let mut p = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"));
    p.args(["-s0", "--forall=prev", "hamilton_c.pl"])
        .current_dir(dir);
    let (prev_out, _) = run_guarded(p).expect("no answer in time");
    assert_eq!(
        common::zero_timings(&prev_out),
        common::zero_timings(&our_out)
    );
}

/// (answers as text, steps, pruned) of `query` on `src` with and without dcc.
fn both(src: &str, query: &str) -> [(Vec<Vec<String>>, u64, u64); 2] {
    let prog = Engine::new(EngineOptions {
        forall: ForallAlgo::Prev,
        ..Default::default()
    })
    .load_str("t", src, &[])
    .expect("load");
    [false, true].map(|dcc| {
        let mut it = prog
            .session()
            .query(
                query,
                QueryLimits {
                    dcc,
                    max_steps: Some(50_000_000),
                    ..Default::default()
                },
            )
            .expect("query");
        let mut res = Vec::new();
        for a in it.by_ref() {
            let a = a.expect("no limit");
            let mut m = a.model_text();
            m.push(format!("X = {}", a.binding_text("X")));
            res.push(m);
        }
        (res, it.steps(), it.dcc_pruned())
    })
}

#[test]
fn a_denial_prunes_a_choice_early() {
    // ten binary choices, the first two of which a denial forbids together: without dcc
    // every combination of the other eight is built before the NMR check rejects it
    let mut src = String::from(":- a1, a2.\n");
    for i in 1..=10 {
        src.push_str(&format!("a{i} :- not b{i}.\nb{i} :- not a{i}.\n"));
    }
    src.push_str("q(X) :- X = 1");
    for i in 1..=10 {
        src.push_str(&format!(", c{i}"));
    }
    src.push_str(".\n");
    for i in 1..=10 {
        src.push_str(&format!("c{i} :- a{i}.\nc{i} :- b{i}.\n"));
    }
    let [plain, dcc] = both(&src, "q(X)");
    println!(
        "ten choices, one denial: {} steps without dcc, {} with ({} pruned)",
        plain.1, dcc.1, dcc.2
    );
    assert_eq!(plain.0.len(), 768, "3 * 2^8 models");
    assert_eq!(plain.0, dcc.0);
    assert_eq!(plain.2, 0);
    assert!(dcc.2 > 0, "no pruning");
    assert!(
        dcc.1 < plain.1,
        "steps: {} with dcc, {} without",
        dcc.1,
        plain.1
    );
}

#[test]
fn builtins_and_negated_literals_in_denials() {
    let src = "
        item(1). item(2). item(3). item(4).
        in(X) :- item(X), not out(X).
        out(X) :- item(X), not in(X).
        % no two chosen items that differ by one
        :- in(X), in(Y), Y is X + 1.
        % item 4 must be out unless 1 is in
        :- in(4), not in(1).
        pick(X) :- in(X).
    ";
    let [plain, dcc] = both(src, "pick(X)");
    assert!(!plain.0.is_empty());
    assert_eq!(plain.0, dcc.0);
    assert!(dcc.2 > 0, "no pruning");
    assert!(dcc.1 < plain.1);
}

#[test]
fn variables_only_in_the_denial_and_classical_negation() {
    let src = "
        p(a). p(b). p(c).
        sel(X) :- p(X), not unsel(X).
        unsel(X) :- p(X), not sel(X).
        -sel(X) :- p(X), X \\= a, X \\= b.
        % at most one selected
        :- sel(X), sel(Y), X \\= Y.
        q(X) :- sel(X).
    ";
    let [plain, dcc] = both(src, "q(X)");
    assert!(!plain.0.is_empty());
    assert_eq!(plain.0, dcc.0);
    assert!(dcc.2 > 0, "no pruning");
}

#[test]
fn findall_bodies_are_not_checked() {
    // the literals proved inside findall are not kept in the model, so a denial over
    // them is not violated by it: with or without dcc, the same answers
    let src = "
        r(1). r(2).
        s(X) :- r(X), not t(X).
        t(X) :- r(X), not s(X).
        :- s(1), s(2).
        q(X) :- s(2), findall(Y, s(Y), X).
    ";
    let [plain, dcc] = both(src, "q(X)");
    // `s(1)` is proved inside the findall while `s(2)` is in the model
    assert!(
        plain.0.iter().any(|m| m.iter().any(|l| l == "X = [1,2]")),
        "{:?}",
        plain.0
    );
    assert_eq!(plain.0, dcc.0);
}
