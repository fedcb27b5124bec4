//! `vecsra-cli gen`: procedural missions written by the built binary, flown by it.

mod common;

use std::path::Path;
use std::process::{Command, Output};

use common::workspace_bin;

fn cli(args: &[&str]) -> Output {
    Command::new(workspace_bin("vecsra-cli"))
        .args(args)
        .output()
        .expect("vecsra-cli runs")
}

fn gen_into(dir: &Path, task: &str, seed: u64) -> Output {
    cli(&[
        "gen",
        "--task",
        task,
        "--seed",
        &seed.to_string(),
        "-o",
        dir.to_str().unwrap(),
    ])
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("vecsra-gen-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn gen_writes_both_files_once_and_the_same_seed_gives_the_same_files() {
    let a = tmp("a");
    let b = tmp("b");
    for t in [
        "debris",
        "delivery",
        "inspection",
        "spraying",
        "trespassers",
    ] {
        let out = gen_into(&a, t, 5);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(gen_into(&b, t, 5).status.success());
        for f in [format!("gen_{t}_5.toml"), format!("gen_{t}_5_city.toml")] {
            let x = std::fs::read_to_string(a.join(&f)).unwrap();
            let y = std::fs::read_to_string(b.join(&f)).unwrap();
            assert_eq!(x, y, "{f} differs between two runs of the same seed");
        }
        let mission = std::fs::read_to_string(a.join(format!("gen_{t}_5.toml"))).unwrap();
        assert!(mission.contains("feasible = "), "{mission}");
        assert!(mission.contains("feasible_reason = "), "{mission}");
        // A second write without --force refuses and writes nothing.
        let again = gen_into(&a, t, 5);
        assert_eq!(again.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    }
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn gen_refuses_bad_flags_with_exit_2() {
    let d = tmp("bad");
    for args in [
        vec!["gen", "--task", "painting", "--seed", "1"],
        vec!["gen", "--task", "delivery", "--seed", "-1"],
        vec!["gen", "--task", "delivery", "--seed", "1", "--size", "50"],
        vec!["gen", "--task", "delivery", "--seed", "1", "--size", "NaN"],
    ] {
        let mut a = args.clone();
        a.extend(["-o", d.to_str().unwrap()]);
        let out = cli(&a);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("--task") || err.contains("--seed") || err.contains("--size"),
            "{args:?}: {err}"
        );
    }
    assert!(!d.exists(), "nothing is written on bad input");
}

/// A small procedural sweep per task: every world flown correctly (the feasible ones
/// succeed, the infeasible ones end `infeasible`), and the infeasible kind occurs.
#[test]
fn procedural_worlds_are_flown_correctly() {
    // Seed ranges that hold an infeasible world where the generator draws one early.
    for (task, seeds, infeasible_at_least) in [
        ("delivery", "1..4", 1),
        ("inspection", "5..8", 2),
        ("spraying", "11..13", 1),
        ("trespassers", "13..15", 1),
        ("debris", "23..26", 2),
    ] {
        let out = cli(&[
            "sweep",
            "--procedural",
            task,
            "--seeds",
            seeds,
            "--jobs",
            "2",
            "--json",
        ]);
        let s: serde_json::Value = serde_json::from_slice(&out.stdout)
            .unwrap_or_else(|e| panic!("{task}: {e}: {}", String::from_utf8_lossy(&out.stderr)));
        assert_eq!(out.status.code(), Some(0), "{task}: {s}");
        assert_eq!(
            s["failing_seeds"].as_array().unwrap().len(),
            0,
            "{task}: {s}"
        );
        assert_eq!(s["violations"], 0, "{task}: {s}");
        assert_eq!(s["scenario"], format!("procedural:{task}"));
        let inf = s["infeasible_worlds"].as_u64().unwrap();
        assert!(inf >= infeasible_at_least, "{task}: {s}");
        assert_eq!(s["infeasible_correct"].as_u64(), Some(inf), "{task}: {s}");
        assert_eq!(
            s["feasible_successes"], s["feasible_runs"],
            "{task}: every feasible world succeeds: {s}"
        );
    }
}
