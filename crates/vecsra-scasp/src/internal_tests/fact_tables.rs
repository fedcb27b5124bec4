//! Differential tests of the fact tables (docs/scasp-engine.md §6.5 items 1 and 5, §6.6).
//!
//! Every conformance program (`tests/conformance/`, its `random/`, `clpq/` and `terms/`
//! folders) is run:
//! 1. once compiled normally, and once with every *fact predicate* (all its clauses are
//!    facts) declared dynamic, its facts removed by one fact version and swapped back in by
//!    the next through `DynProgram::change_facts`: the printed answers must be identical in
//!    every output mode (plain, `--tree`, `--tree --pos`, `--tree --long`,
//!    `--tree --human`, `--json` with tree);
//! 2. once with the fast fact duals (ground probe, first-argument skip, native rows on a free
//!    first argument) and once with the
//!    generic duals (`QueryLimits::long_tree`): bindings, models, default and `--pos`
//!    trees, JSON and the step-independent status must be identical;
//! 3. once with the failure probes of `compile::probe` and once without (`--no-probes`):
//!    every output mode must be identical (only the steps may differ), and on
//!    `benches/programs/uav_cycle.pl` the probes must prune.

#[allow(dead_code)] // `program_for` is the benches' entry point
#[path = "../../benches/common/scale.rs"]
mod scale;

use super::common::zero_timings;
use super::modes;
use crate::api::{Engine, EngineOptions, QueryLimits, Status};
use crate::compile::{CompileOptions, compile, compile_query};
use crate::dynamic::{DynProgram, UnknownPolicy};
use crate::output::tree::TreeMode;
use crate::output::write::listing_style;
use crate::output::{RunOptions, run_query};
use crate::program::{NoFiles, Program, parse_program_with};
use crate::solve::{ForallAlgo, Limits};
use crate::syntax::ast::VarId;
use crate::test_util::crate_path;
use std::path::{Path, PathBuf};
use std::sync::Arc;

const MAX_STEPS: u64 = 2_000_000;

fn programs() -> Vec<PathBuf> {
    let out: Vec<PathBuf> = ["", "random", "clpq", "terms"]
        .into_iter()
        .flat_map(crate::test_util::conformance_programs)
        .collect();
    assert!(out.len() > 300, "only {} programs found", out.len());
    out
}

/// `-sN` and `--forall=prev` of line 1 (`%! args: ...`).
fn args(text: &str) -> (usize, ForallAlgo) {
    let mut n = 1;
    let mut forall = ForallAlgo::All;
    if let Some(rest) = text.lines().next().and_then(|l| l.strip_prefix("%! args:")) {
        for a in rest.split_whitespace() {
            if let Some(k) = a.strip_prefix("-s") {
                n = k.parse().unwrap_or(1);
            } else if a == "--forall=prev" {
                forall = ForallAlgo::Prev;
            }
        }
    }
    (n, forall)
}

/// Predicates whose clauses are all facts, in first-occurrence order, with their facts as
/// program text.
fn fact_predicates(p: &Program) -> Vec<((String, usize), String)> {
    let mut keys: Vec<(String, usize)> = Vec::new();
    let mut bad: Vec<(String, usize)> = Vec::new();
    for r in &p.rules {
        let Some(h) = &r.head else { continue };
        let k = (h.name().unwrap_or("").to_string(), h.arity());
        if !r.body.is_empty() || r.generated || k.0.contains('/') || k.0.is_empty() {
            bad.push(k.clone());
        }
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys.retain(|k| !bad.contains(k));
    keys.into_iter()
        .map(|k| {
            let mut text = String::new();
            for r in &p.rules {
                let Some(h) = &r.head else { continue };
                if h.name() != Some(k.0.as_str()) || h.arity() != k.1 {
                    continue;
                }
                let names = r.var_names.clone();
                let var = move |v: VarId| match names.get(v.0 as usize) {
                    Some(n) if &**n != "_" => n.to_string(),
                    _ => format!("_G{}", v.0),
                };
                text.push_str(&listing_style(h, 999, &var));
                text.push_str(".\n");
            }
            (k, text)
        })
        .collect()
}

/// The options of one run: `-sN`, the output mode, the forall algorithm, the step limit.
fn run_options(
    max_answers: usize,
    tree: Option<TreeMode>,
    human: bool,
    json: bool,
    forall: ForallAlgo,
) -> RunOptions {
    RunOptions {
        max_answers,
        tree,
        json,
        human,
        forall,
        limits: Limits {
            max_steps: Some(MAX_STEPS),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// Output with timings removed, and the JSON source positions of facts (swapped-in facts
/// come from another text).
fn normalize(s: &str) -> String {
    let s: String = s
        .lines()
        .filter(|l| !l.contains("\"source_file\"") && !l.contains("\"source_line\""))
        .map(|l| format!("{l}\n"))
        .collect();
    zero_timings(&s)
}

/// The file name, text and program of the file at `path`, when it reads without errors
/// and has a query.
fn read_with_query(path: &Path) -> Option<(String, String, Program)> {
    let text = std::fs::read_to_string(path).expect("program");
    let name = path.file_name().unwrap().to_string_lossy().to_string();
    let (p, d) = parse_program_with(&name, &text, &NoFiles);
    if d.iter().any(|d| d.is_error()) || p.query.is_none() {
        return None;
    }
    Some((name, text, p))
}

/// The printed output of `o` without the probes, then with them.
fn without_and_with_probes(
    prog: &Arc<crate::compile::code::CompiledProgram>,
    q: &Arc<crate::compile::code::QueryTpl>,
    o: RunOptions,
) -> (String, String) {
    let o = |no_probes| RunOptions {
        no_probes,
        ..o.clone()
    };
    (
        run(prog.clone(), q.clone(), &o(true)),
        run(prog.clone(), q.clone(), &o(false)),
    )
}

fn run(
    prog: Arc<crate::compile::code::CompiledProgram>,
    q: Arc<crate::compile::code::QueryTpl>,
    o: &RunOptions,
) -> String {
    let mut out = Vec::new();
    let mut err = Vec::new();
    run_query(prog, q, o, &mut out, &mut err).expect("write to memory");
    normalize(&format!(
        "{}\n%%%% stderr\n{}",
        String::from_utf8_lossy(&out),
        String::from_utf8_lossy(&err)
    ))
}

#[test]
fn dynamic_fact_tables_print_what_static_facts_print() {
    let mut compared = 0;
    let mut with_facts = 0;
    let mut unreadable = 0;
    let mut failures = Vec::new();
    for path in programs() {
        let Some((name, text, p)) = read_with_query(&path) else {
            continue;
        };
        let out = compile(&p, &CompileOptions::default());
        if out.diagnostics.iter().any(|d| d.is_error()) {
            continue;
        }
        let Some(q) = out.program.query.clone() else {
            continue;
        };
        let facts = fact_predicates(&p);
        let dynamic: Vec<String> = facts
            .iter()
            .map(|((n, a), _)| {
                if n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                    format!("{n}/{a}")
                } else {
                    format!("'{n}'/{a}")
                }
            })
            .collect();
        let Ok((mut dp, _)) = DynProgram::load_sources(
            &[(name.clone(), text.clone())],
            &dynamic,
            UnknownPolicy::Silent,
            &NoFiles,
        ) else {
            failures.push(format!("{name}: dynamic load failed"));
            continue;
        };
        // swap the facts out, then back in, through the dynamic API
        dp.change_facts(&dynamic, Some(""), None, None)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let all: String = facts.iter().map(|(_, t)| t.as_str()).collect();
        if dp.change_facts(&dynamic, Some(&all), None, None).is_err() {
            // the facts do not read back as written here (terms.pl's exotic terms)
            unreadable += 1;
            continue;
        }
        assert_eq!(dp.version(), 2);
        let snap = dp.snapshot();
        let own = dp.own_query().expect("own query").clone();
        let (dq, ext) = compile_query(&snap.program, &own, true, true)
            .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let dprog = match ext {
            None => snap.program.clone(),
            Some(symbols) => Arc::new(crate::compile::code::CompiledProgram {
                symbols,
                ..(*snap.program).clone()
            }),
        };
        let sprog = Arc::new(out.program);
        let q = Arc::new(q);
        let dq = Arc::new(dq);
        let (max_answers, forall) = args(&text);
        for (mode, tree, human, json) in modes() {
            let o = run_options(max_answers, tree, human, json, forall);
            let a = run(sprog.clone(), q.clone(), &o);
            let b = run(dprog.clone(), dq.clone(), &o);
            if a != b {
                failures.push(format!(
                    "{name} [{mode}] dynamic {dynamic:?}:\n--- static\n{a}\n--- dynamic\n{b}"
                ));
            }
            compared += 1;
        }
        with_facts += (!facts.is_empty()) as usize;
    }
    super::assert_no_differences(&failures);
    assert!(
        compared > 1500 && with_facts > 150,
        "{compared} runs, {with_facts} with facts"
    );
    assert!(
        unreadable <= 2,
        "{unreadable} programs whose facts could not be written back"
    );
}

#[derive(Debug, PartialEq)]
struct Seen {
    bindings: Vec<String>,
    model: Vec<String>,
    mid: String,
    pos: String,
    json: String,
}

fn answers(text: &str, name: &str, long_tree: bool) -> Option<(Vec<Seen>, Option<Status>)> {
    let (max_answers, forall) = args(text);
    let prog = Engine::new(EngineOptions {
        forall,
        plain_dual: false,
    })
    .load_str(name, text, &[])
    .ok()?;
    let mut it = prog.session().program_query(QueryLimits {
        max_answers: Some(max_answers),
        max_steps: Some(MAX_STEPS),
        long_tree,
        ..Default::default()
    })?;
    let mut out = Vec::new();
    for a in it.by_ref() {
        let Ok(a) = a else { break };
        let names = a.query_variables();
        out.push(Seen {
            bindings: names.iter().map(|n| a.binding_text(n)).collect(),
            model: a.model_text(),
            mid: a.tree_text(TreeMode::Mid),
            pos: a.tree_text(TreeMode::Pos),
            json: a.to_json(true).to_string(),
        });
    }
    Some((out, it.status()))
}

#[test]
fn fast_fact_duals_answer_like_the_generic_duals() {
    let mut compared = 0;
    let mut failures = Vec::new();
    for path in programs() {
        let text = std::fs::read_to_string(&path).expect("program");
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let Some((fast, sf)) = answers(&text, &name, false) else {
            continue;
        };
        let Some((generic, sg)) = answers(&text, &name, true) else {
            failures.push(format!("{name}: the generic run failed"));
            continue;
        };
        compared += 1;
        if sf == Some(Status::Limit) || sg == Some(Status::Limit) {
            // fewer steps may find more answers before the limit: compare what both found
            let n = fast.len().min(generic.len());
            if fast[..n] != generic[..n] {
                failures.push(format!(
                    "{name} (limit): {:?}\n{:?}",
                    &fast[..n],
                    &generic[..n]
                ));
            }
            continue;
        }
        if fast != generic || sf != sg {
            failures.push(format!("{name}: {sf:?} {fast:#?}\n{sg:?} {generic:#?}"));
        }
    }
    super::assert_no_differences(&failures);
    assert!(compared > 300, "{compared} programs");
}

/// Programs whose fact duals are called with a free first argument (native rows), with
/// backtracking into the rows' second clauses, exclusion sets in the answers, both forall
/// algorithms, and rows of rules: every answer must print the same with the fast and the
/// generic duals (`-s0`, all answers).
#[test]
fn free_first_argument_rows_answer_like_the_generic_duals() {
    let facts = "obj(o1, rock). obj(o2, person). obj(o3, car). obj(o4, person).\n\
                 obj(7, tree). obj(X, ghost). obj(f(a), rock).\n\
                 kind(rock). kind(person). kind(car). kind(tree). kind(ghost).\n";
    let programs = [
        // plain free first argument, exclusion set printed
        "?- not obj(P, person).",
        "?- not obj(P, K).",
        "?- not obj(P, person), P \\= o9.",
        // backtracking into a second clause, then the later rows see a bound argument
        "?- not obj(P, person), P = o1.",
        "?- not obj(P, rock), P = o2.",
        "?- not obj(P, car), kind(K), not obj(P, K).",
        // inside a forall (the bench's shape), both algorithms
        "near(B) :- obj(P, person), P = B.\nclear(B) :- not near(B).\n?- clear(o2).",
        "clear(K) :- forall(P, not obj(P, K)).\n?- kind(K), clear(K).",
        "%! args: --forall=prev\nclear(K) :- forall(P, not obj(P, K)).\n?- kind(K), clear(K).",
        "some(K) :- kind(K), not none(K).\nnone(K) :- forall(P, not obj(P, K)).\n?- some(K).",
        // rows of rules with a constant first argument under an open row
        "r(a) :- not r(b).\nr(b) :- not r(a).\nr(c).\nu(X) :- not r(X).\n?- u(X).",
        "r(a) :- not r(b).\nr(b) :- not r(a).\n?- not r(X), X \\= c.",
    ];
    let mut failures = Vec::new();
    for (i, p) in programs.iter().enumerate() {
        let (args, body) = match p.strip_prefix("%!") {
            Some(_) => p.split_once('\n').expect("args line"),
            None => ("", *p),
        };
        let text = format!(
            "{}\n{facts}{body}\n",
            if args.is_empty() {
                "%! args: -s0".to_string()
            } else {
                format!("{args} -s0")
            }
        );
        let name = format!("free{i}.pl");
        let (fast, sf) = answers(&text, &name, false).expect("fast run");
        let (generic, sg) = answers(&text, &name, true).expect("generic run");
        assert_ne!(sf, Some(Status::Limit), "{p}");
        if fast != generic || sf != sg {
            failures.push(format!("{p}:\n{sf:?} {fast:#?}\n{sg:?} {generic:#?}"));
        }
        if i == 0 {
            // then P = 7, o3, o1, ... by the second clauses of their rows
            assert!(fast.len() >= 4, "{p}: {fast:#?}");
            assert!(
                fast[0].bindings[0].contains("{P ∉ [7,o1,o2,o3,o4]}"),
                "{p}: {:?}",
                fast[0].bindings
            );
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Failure probes (`compile::probe`) cut only branches that fail: with and without them,
/// every conformance program and the bench programs print the same in every mode, under
/// both forall algorithms.
#[test]
fn failure_probes_change_no_output() {
    let bench = crate_path("benches/programs");
    let corpus = programs();
    let n_corpus = corpus.len();
    let mut paths = corpus;
    paths.push(bench.join("uav_cycle.pl"));
    // the 40-bed, 120-object world of `benches/programs.rs`, generated as the bench does
    let scaled = super::scratch_dir().join("uav_cycle_40_120.pl");
    std::fs::write(&scaled, scale::uav_cycle(40, 120)).expect("write the generated program");
    paths.push(scaled);
    let mut failures = Vec::new();
    let (mut compared, mut with_sites) = (0, 0);
    for (i, path) in paths.into_iter().enumerate() {
        let Some((name, text, p)) = read_with_query(&path) else {
            continue;
        };
        let out = compile(&p, &CompileOptions::default());
        let Some(q) = out.program.query.clone() else {
            continue;
        };
        with_sites += (!out.program.probes.is_empty()) as usize;
        let prog = Arc::new(out.program);
        let q = Arc::new(q);
        let (max_answers, own_forall) = args(&text);
        // the bench programs under the agent's `prev` only (under `all` the larger one
        // runs into the step limit without probes)
        let foralls = if i < n_corpus {
            vec![own_forall, ForallAlgo::Prev]
        } else {
            vec![ForallAlgo::Prev]
        };
        for forall in foralls {
            for (mode, tree, human, json) in modes() {
                let (a, b) = without_and_with_probes(
                    &prog,
                    &q,
                    run_options(max_answers, tree, human, json, forall),
                );
                if a.contains("limit reached") || b.contains("limit reached") {
                    // the step limit falls elsewhere when the steps differ
                    continue;
                }
                if a != b {
                    failures.push(format!(
                        "{name} [{mode}, {forall:?}]:\n--- no probes\n{a}\n--- probes\n{b}"
                    ));
                }
                compared += 1;
            }
        }
    }
    super::assert_no_differences(&failures);
    assert!(compared > 3000, "{compared} runs");
    assert!(
        with_sites >= 10,
        "only {with_sites} programs have probe sites"
    );
}

/// Asserts that the probes take `q` under `prev` to its first answer in fewer than half the
/// steps it takes without them.
fn assert_probes_halve_the_steps(
    prog: &Arc<crate::compile::code::CompiledProgram>,
    q: &Arc<crate::compile::code::QueryTpl>,
) {
    use crate::solve::{Machine, MachineOptions, Stop};
    let steps = |no_probes| {
        let mut m = Machine::new(
            prog.clone(),
            q.clone(),
            MachineOptions {
                forall: ForallAlgo::Prev,
                no_probes,
                ..Default::default()
            },
        );
        assert_eq!(m.next_answer(), Stop::Answer);
        m.steps
    };
    let (without, with) = (steps(true), steps(false));
    assert!(
        with * 2 < without,
        "probes: {with} steps, without: {without} steps"
    );
}

/// The world generator of the benches (`benches/common/scale.rs`) reproduces the world of
/// `uav_cycle.pl` at its size (15 beds, 21 objects): the same facts, drawn from the same
/// seed, and the same rules.
#[test]
fn the_scale_generator_reproduces_uav_cycle() {
    let path = crate_path("benches/programs/uav_cycle.pl");
    let text = std::fs::read_to_string(&path).expect("uav_cycle.pl");
    // the file is two comment lines, then what the generator writes (without its last newline)
    let body = text.splitn(3, '\n').nth(2).expect("two comment lines");
    assert_eq!(scale::uav_cycle(15, 21).trim_end(), body.trim_end());
    let big = scale::uav_cycle(1000, 10_000);
    // the committed program these sizes were measured on: 506,189 bytes, ending its facts so
    assert_eq!(big.len(), 506_189);
    assert!(
        big.contains("\nat(o9999, -21, 252, 0).\non(o0, bed0).\n"),
        "{}",
        &big[..200]
    );
}

/// On `uav_cycle.pl` the drone is in range of no bed, so `suggest(spray(B), ..)`'s probe of
/// `in_range(B)` gives the clause up before `not person_near(B)` is proved for each target
/// bed: the same first answer in far fewer steps.
#[test]
fn failure_probes_prune_the_uav_cycle_decision() {
    let path = crate_path("benches/programs/uav_cycle.pl");
    let text = std::fs::read_to_string(&path).expect("uav_cycle.pl");
    let (p, _) = parse_program_with("uav_cycle.pl", &text, &NoFiles);
    let out = compile(&p, &CompileOptions::default());
    let prog = Arc::new(out.program);
    let q = Arc::new(prog.query.clone().expect("query"));
    assert_probes_halve_the_steps(&prog, &q);
}

/// Negation and continuation probes (`compile::probe`): in a world where most target beds
/// have a person near (a ground `not near(B)` whose positive `near(B)` has a proof) and one
/// sprayable bed is out of reach (a lift-safe `reachable(B)` waits after its costly
/// `not near(B)`), the probes cut most of the search; every mode prints the same under
/// `prev`, for the first answer and for all of them.
#[test]
fn negation_and_continuation_probes_prune_and_change_no_output() {
    use std::fmt::Write as _;
    let mut src = String::new();
    // 40 persons on a line, 12 beds; beds 0..9 have a person within 3, beds 10 and 11 none
    for i in 0..40 {
        writeln!(src, "person(p{i}). at(p{i}, {}).", i * 10).unwrap();
    }
    for j in 0..12 {
        let x = if j < 10 { j * 40 + 1 } else { 1000 + j * 100 };
        writeln!(src, "bed(b{j}). target(b{j}). at(b{j}, {x}).").unwrap();
    }
    src.push_str(
        "on(o1, b3). rock(o1). on(o2, b7). rock(o2). on(o3, b11).\n\
         blocked(B) :- on(O, B), rock(O).\n\
         near(B) :- person(P), at(P, X), at(B, Y), D is X - Y, D < 3, D > -3.\n\
         ok(B) :- target(B), not blocked(B), not near(B).\n\
         reachable(B) :- at(B, Y), Y < 2050.\n\
         pick(B) :- ok(B), reachable(B).\n\
         pick(none) :- not some_ok.\n\
         some_ok :- ok(_).\n\
         ?- pick(B).\n",
    );
    let (p, d) = parse_program_with("probes.pl", &src, &NoFiles);
    assert!(d.iter().all(|d| !d.is_error()), "{d:?}");
    let out = compile(&p, &CompileOptions::default());
    assert!(out.program.probes.has_neg_probes(), "near/1 is probed");
    let prog = Arc::new(out.program);
    let q = Arc::new(prog.query.clone().expect("query"));
    assert_probes_halve_the_steps(&prog, &q);
    let mut failures = Vec::new();
    let mut compared = 0;
    // (negation probes run under `prev` only; `all` is covered by probe_differential.rs)
    for forall in [ForallAlgo::Prev] {
        for max_answers in [1, 0] {
            for (mode, tree, human, json) in modes() {
                let (a, b) = without_and_with_probes(
                    &prog,
                    &q,
                    run_options(max_answers, tree, human, json, forall),
                );
                assert!(!a.contains("limit reached"), "{a}");
                if a != b {
                    failures.push(format!(
                        "[{mode}, {forall:?}, -s{max_answers}]:\n--- no probes\n{a}\n--- probes\n{b}"
                    ));
                }
                compared += 1;
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(compared, 12);
}
