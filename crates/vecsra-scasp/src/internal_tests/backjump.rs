//! Backjumping in forall `all` (`solve::forall`, docs/scasp-engine.md §6.5 item 8): on
//! programs whose foralls qualify (a body calling one predicate with builtin-only clauses,
//! ground free variables), every output mode must be what it is without backjumping
//! (`no_probes`, which turns it off with the probes), answers to exhaustion, and the steps
//! must drop. The conformance corpus is compared both ways by `fact_tables` (every program,
//! every mode, with and without `--no-probes`).

use super::common::zero_timings;
use super::modes;
use crate::compile::{CompileOptions, compile};
use crate::output::{RunOptions, run_query};
use crate::program::{NoFiles, parse_program_with};
use crate::solve::{ForallAlgo, Limits, Machine, MachineOptions, Stop};
use crate::test_util::crate_path;
use std::sync::Arc;

/// `queens.pl` of the benches with `N` queens.
fn queens(n: u32) -> String {
    let text =
        std::fs::read_to_string(crate_path("benches/programs/queens.pl")).expect("queens.pl");
    text.replace("?- queens(6, Q).", &format!("?- queens({n}, Q)."))
}

/// Foralls over two variables with a builtin-only body that succeed for some goals and
/// fail for others: `ok(X)` for the `t(X)` that are not `f(A, A)`.
const PAIRS: &str = "
q(X) :- X = f(A, B), A = B.
t(f(1, 2)). t(f(1, 1)). t(f(a, b)). t(g(1)). t(f(c, c)).
ok(X) :- t(X), not q(X).
?- ok(X).
";

fn compiled(
    name: &str,
    text: &str,
) -> (
    Arc<crate::compile::code::CompiledProgram>,
    Arc<crate::compile::code::QueryTpl>,
) {
    let (p, d) = parse_program_with(name, text, &NoFiles);
    assert!(!d.iter().any(|d| d.is_error()), "{name}: {d:?}");
    let out = compile(&p, &CompileOptions::default());
    let q = out.program.query.clone().expect("a query");
    (Arc::new(out.program), Arc::new(q))
}

fn render(
    prog: &Arc<crate::compile::code::CompiledProgram>,
    q: &Arc<crate::compile::code::QueryTpl>,
    mode: (
        &'static str,
        Option<crate::output::tree::TreeMode>,
        bool,
        bool,
    ),
    no_probes: bool,
) -> String {
    let (_, tree, human, json) = mode;
    let o = RunOptions {
        max_answers: 0,
        tree,
        json,
        human,
        forall: ForallAlgo::All,
        no_probes,
        limits: Limits {
            max_steps: Some(50_000_000),
            ..Default::default()
        },
        ..Default::default()
    };
    let mut out = Vec::new();
    let mut err = Vec::new();
    let code = run_query(prog.clone(), q.clone(), &o, &mut out, &mut err).expect("memory");
    zero_timings(&format!(
        "{}\n%%%% stderr\n{}\n%%%% exit {code}",
        String::from_utf8_lossy(&out),
        String::from_utf8_lossy(&err)
    ))
}

/// Steps to exhaustion (or to answer `upto`) under `all`, and the answers.
fn steps(
    prog: &Arc<crate::compile::code::CompiledProgram>,
    q: &Arc<crate::compile::code::QueryTpl>,
    no_probes: bool,
    upto: Option<usize>,
) -> (u64, usize) {
    let mut m = Machine::new(
        prog.clone(),
        q.clone(),
        MachineOptions {
            forall: ForallAlgo::All,
            no_probes,
            ..Default::default()
        },
    );
    let mut n = 0;
    loop {
        match m.next_answer() {
            Stop::Answer => {
                n += 1;
                if Some(n) == upto {
                    return (m.steps, n);
                }
            }
            Stop::Exhausted => return (m.steps, n),
            s => panic!("stopped: {s:?}"),
        }
    }
}

#[test]
fn backjumping_changes_no_output_and_cuts_the_steps() {
    // (`pairs` has nothing to cut: its frames for the pieces cost a few steps more)
    for (name, text, cut) in [
        ("queens4", queens(4), true),
        ("queens5", queens(5), true),
        ("pairs", PAIRS.to_string(), false),
    ] {
        let (prog, q) = compiled(name, &text);
        for mode in modes() {
            let without = render(&prog, &q, mode, true);
            let with = render(&prog, &q, mode, false);
            assert_eq!(with, without, "{name}, {}", mode.0);
        }
        let (s_without, n_without) = steps(&prog, &q, true, None);
        let (s_with, n_with) = steps(&prog, &q, false, None);
        assert_eq!(n_with, n_without, "{name}: answers");
        assert!(n_with > 0, "{name}: no answer");
        if cut {
            assert!(
                s_with < s_without,
                "{name}: {s_with} steps with backjumping, {s_without} without"
            );
        }
    }
}

/// The bench's 6 queens: the first answer (the same, by the test above on smaller boards
/// and by `fact_tables` on the bench programs) in less than a fifth of the steps.
#[test]
fn backjumping_cuts_the_steps_of_six_queens() {
    let (prog, q) = compiled("queens6", &queens(6));
    let (s_without, _) = steps(&prog, &q, true, Some(1));
    let (s_with, n) = steps(&prog, &q, false, Some(1));
    assert_eq!(n, 1);
    assert!(
        s_with * 5 < s_without,
        "{s_with} steps with backjumping, {s_without} without"
    );
}
