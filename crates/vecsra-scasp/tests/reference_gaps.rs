//! Regression tests for the gaps the reference's own suite showed (issue 14, item 5), each
//! on a small program written here in the shape of the suite's (the vendored files stay
//! out of the repository), with the answer the reference s(CASP) 1.1.4 gives:
//! - `min_programs/solve_forall.pl`: `forall` over a variable constrained by CLP(Q), and
//!   the disequality a CLP(Q) post must respect (`X \= 1, X #= 1` fails);
//! - `min_programs/solve_call.pl`: `not call(G)` of a goal with no dual fails;
//! - `min_programs/yale_shooting_casp_v2.pl`: anonymous query variables are named `_V0`,
//!   `_V1`, ... and printed with their bindings;
//! - `all_programs/list-scasp.pl`: `forall/2` whose first argument is a goal quantifies
//!   the goal's variables (and a user definition of `forall/2` is not used).
//!
//! Each runs the built binary (`-s0`) and asserts its exit code and output.

use std::path::PathBuf;
use std::process::{Command, Stdio};

fn run(name: &str, program: &str) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!("vecsra-scasp-gaps-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file: PathBuf = dir.join(name);
    std::fs::write(&file, program).expect("write program");
    let out = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"))
        .arg("-s0")
        .arg(&file)
        .stdin(Stdio::null())
        .output()
        .expect("run vecsra-scasp");
    let code = out.status.code().expect("exit code, not a signal");
    (
        code,
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn answers(stdout: &str) -> usize {
    stdout
        .lines()
        .filter(|l| l.starts_with('%') && l.contains(" Answer "))
        .count()
}

#[test]
fn forall_over_a_clpq_constrained_variable_has_no_models() {
    let (code, out, err) = run(
        "solve_forall.pl",
        "subset(S1, S2) :- forall(X, contained(X, S1, S2)).\n\
         contained(X, S1, S2) :- member(X, S1), member(X, S2).\n\
         contained(X, S1, S2) :- member(X, S2), not member(X, S1).\n\
         member(X1, [X2|_]) :- X1 #= X2.\n\
         member(X, [_|R]) :- member(X, R).\n\
         ?- subset([1], [1,3]).\n",
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(answers(&out), 0, "{out}");
    assert!(err.contains("No models"), "{err}");
    // the smallest form: the dual of `X #= 1` is tried and fails
    let (code, out, err) = run(
        "forall_eq.pl",
        "p :- forall(X, c(X)).\nc(X) :- X #= 1.\n?- p.\n",
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(answers(&out), 0, "{out}");
}

#[test]
fn clpq_post_respects_disequalities() {
    let (_, out, err) = run("diseq_clp.pl", "p(X) :- X \\= 1, X #= 1.\n?- p(X).\n");
    assert_eq!(answers(&out), 0, "{out}");
    assert!(err.contains("No models"), "{err}");
    // a value the disequality does not exclude is still fixed
    let (_, out, _) = run("diseq_clp2.pl", "p(X) :- X \\= 2, X #= 1.\n?- p(X).\n");
    assert_eq!(answers(&out), 1, "{out}");
    assert!(out.contains("X = 1"), "{out}");
}

#[test]
fn not_call_of_a_goal_without_dual_fails() {
    let (code, out, err) = run(
        "solve_call.pl",
        "process(G) :- call(G).\n\
         process(G) :- exception(G), not(call(G)).\n\
         exception(test).\n\
         ?- process(test).\n",
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(answers(&out), 0, "{out}");
    // with a dual, `not call(G)` is `not G`
    let (_, out, _) = run(
        "not_call_dual.pl",
        "p :- not call(q).\nq :- not r.\nr :- not q.\n?- p.\n",
    );
    assert_eq!(answers(&out), 1, "{out}");
    assert!(out.contains("not q"), "{out}");
}

#[test]
fn anonymous_query_variables_are_named_and_bound() {
    let (code, out, err) = run(
        "anon.pl",
        "holds(state(dead, unloaded, 0), [shoot]).\n?- holds(state(dead, _, _), L).\n",
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("?- holds(state(dead, _V0, _V1), L)."), "{out}");
    assert!(
        out.contains("L = [shoot],\n_V0 = unloaded,\n_V1 = 0"),
        "{out}"
    );
}

#[test]
fn forall_with_a_goal_first_argument_quantifies_its_variables() {
    // as list-scasp.pl: `belongs_to(C, B)` must hold for every `C`, which it does not
    let (code, out, err) = run(
        "forall_goal.pl",
        "is_a_subset_of(A, B) :- set(A), set(B), forall(belongs_to(C, A), belongs_to(C, B)).\n\
         set(f1).\n\
         belongs_to(bob, f1).\n\
         ?- is_a_subset_of(X, Y).\n",
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(answers(&out), 0, "{out}");
    // `q(X)` holds for every `X`: the forall holds
    let (_, out, _) = run(
        "forall_goal2.pl",
        "p :- forall(f(X), q(X)).\nq(_).\n?- p.\n",
    );
    assert_eq!(answers(&out), 1, "{out}");
    // a user definition of forall/2 compiles (it used to recurse without end) and is not
    // what `forall` in a body means
    let (code, out, err) = run(
        "forall_user.pl",
        "p :- forall(a, b).\nforall(A, B) :- q.\nq.\n?- p.\n",
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(answers(&out), 0, "{out}");
}
