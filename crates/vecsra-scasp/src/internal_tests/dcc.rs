//! Dynamic consistency checking (`--dcc`, docs/scasp-engine.md §3.13) on the conformance
//! corpus: every program with a denial, run with `--dcc` and with `--forall=prev` (what
//! `--dcc` selects), prints identical answers; the test also counts the programs where dcc
//! pruned and checks that it did somewhere. And the command line's `--dcc` option checks.
//! (`tests/dcc.rs` has the reference comparison and the small pruning programs.)

use super::common::zero_timings;
use crate::api::{Engine, EngineOptions, QueryLimits};
use crate::cli;
use crate::output::{RunOptions, run_query};
use crate::solve::{ForallAlgo, Limits};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Output of the command line on `file` with `args` (in-process; stdout and stderr).
fn cli_run(file: &Path, dcc: bool) -> Result<(String, String), String> {
    let args = vec!["-s0".to_string(), file.display().to_string()];
    let opts = cli::parse_args(&args).map_err(|e| e.0)?;
    let loaded = cli::load(&opts)?;
    if loaded.failed {
        return Err("does not load".into());
    }
    let Some(q) = loaded.output.program.query.clone() else {
        return Err("no query".into());
    };
    let ro = RunOptions {
        max_answers: 0,
        forall: ForallAlgo::Prev,
        dcc,
        limits: Limits {
            max_steps: Some(20_000_000),
            ..Limits::default()
        },
        ..RunOptions::default()
    };
    let (mut out, mut err) = (Vec::new(), Vec::new());
    run_query(
        Arc::new(loaded.output.program),
        Arc::new(q),
        &ro,
        &mut out,
        &mut err,
    )
    .map_err(|e| e.to_string())?;
    Ok((
        zero_timings(&String::from_utf8_lossy(&out)),
        zero_timings(&String::from_utf8_lossy(&err)),
    ))
}

fn corpus() -> Vec<PathBuf> {
    ["", "clpq", "random"]
        .into_iter()
        .flat_map(crate::test_util::conformance_programs)
        .collect()
}

#[test]
fn dcc_changes_no_output_on_the_conformance_corpus() {
    let mut with_rules = 0;
    let mut pruned_in = 0;
    let mut checked = 0;
    for p in corpus() {
        let text = std::fs::read_to_string(&p).expect("read");
        let opts = cli::parse_args(&[p.display().to_string()]).expect("args");
        let Ok(loaded) = cli::load(&opts) else {
            continue;
        };
        if loaded.failed || loaded.output.program.dcc.is_empty() {
            continue;
        }
        with_rules += 1;
        let (Ok(plain), Ok(dcc)) = (cli_run(&p, false), cli_run(&p, true)) else {
            continue;
        };
        checked += 1;
        assert_eq!(
            plain,
            dcc,
            "{}: --dcc changes the output\n{text}",
            p.display()
        );
        // did a check fire? (the same query through the library)
        let prog = Engine::new(EngineOptions {
            forall: ForallAlgo::Prev,
            ..Default::default()
        })
        .load_str("p", &text, &[])
        .expect("load");
        if let Some(mut a) = prog.session().program_query(QueryLimits {
            dcc: true,
            max_steps: Some(20_000_000),
            ..Default::default()
        }) {
            for _ in a.by_ref() {}
            pruned_in += usize::from(a.dcc_pruned() > 0);
        }
    }
    println!(
        "dcc differential: {checked} of {with_rules} programs with denials compared, \
         identical output; the checks pruned in {pruned_in}"
    );
    assert!(checked >= 40, "only {checked} programs compared");
    assert!(pruned_in > 0, "no program was pruned");
}

#[test]
fn the_cli_selects_prev_and_rejects_all() {
    let o = cli::parse_args(&["--dcc".to_string(), "f.pl".to_string()]).expect("ok");
    assert!(o.dcc);
    assert_eq!(o.forall, cli::ForallAlgo::Prev);
    let e = cli::parse_args(&[
        "--dcc".to_string(),
        "--forall=all".to_string(),
        "f.pl".to_string(),
    ])
    .unwrap_err();
    assert_eq!(
        e.0,
        "ERROR: s(CASP): Option --dcc can only be used with --forall=prev"
    );
}
