//! End-to-end tests of `vecsra-cli eval` (issue 7): bad or missing ablation labels are input
//! errors (exit 2) that name the file, line, column and field before anything runs; the bundled
//! ablations run through the engine and every labelled check passes.

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::workspace_bin;

fn ablations_copy(tag: &str) -> PathBuf {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/ablations");
    let dir = std::env::temp_dir().join(format!("vecsra-eval-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(&src).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, dir.join(p.file_name().unwrap())).unwrap();
    }
    // Relative scenario paths and the layout must still resolve.
    std::fs::copy(
        src.parent().unwrap().join("city.toml"),
        dir.parent().unwrap().join("city.toml"),
    )
    .ok();
    dir
}

#[test]
fn a_missing_label_is_an_input_error() {
    let dir = ablations_copy("missing");
    let path = dir.join("constraints.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    // Drop the legality label of the second candidate of the first state.
    let broken = text.replacen(
        "{ action = \"takeoff(50)\", legal = false }",
        "{ action = \"takeoff(50)\" }",
        1,
    );
    assert_ne!(broken, text);
    std::fs::write(&path, broken).unwrap();
    let line = text
        .lines()
        .position(|l| l.contains("takeoff(50)"))
        .unwrap()
        + 1;
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["eval", "--runs", "1", "--ablations"])
        .arg(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!("constraints.toml:{line}:")) && err.contains("field `legal`"),
        "{err}"
    );
    assert!(out.stdout.is_empty(), "nothing ran");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_missing_ablation_file_is_an_input_error() {
    let dir = ablations_copy("nofile");
    std::fs::remove_file(dir.join("interaction.toml")).unwrap();
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["eval", "--ablations"])
        .arg(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("interaction.toml: missing ablation file"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bundled_ablations_all_pass() {
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["eval", "--ablations-only", "--json"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
        panic!(
            "no JSON ({e}): {stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    });
    let abl = v["ablations"].as_array().unwrap();
    let totals: Vec<(String, u64, u64)> = abl
        .iter()
        .map(|a| {
            (
                a["kind"].as_str().unwrap().to_string(),
                a["passed"].as_u64().unwrap(),
                a["total"].as_u64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        totals
            .iter()
            .map(|t| (t.0.as_str(), t.2))
            .collect::<Vec<_>>(),
        [
            ("navigation", 10),
            ("interaction", 10),
            ("constraints", 100)
        ]
    );
    let failures: Vec<&serde_json::Value> = abl
        .iter()
        .flat_map(|a| a["results"].as_array().unwrap())
        .filter(|r| r["pass"] == false)
        .collect();
    assert!(failures.is_empty(), "failed checks: {failures:#?}");
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn the_task_table_is_flown_with_the_measured_latency_and_says_so() {
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["eval", "--runs", "1"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let first = stdout.lines().next().unwrap_or_default();
    assert!(
        first.starts_with("reasoning latency: measured ("),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for task in [
        "inspection",
        "debris",
        "trespassers",
        "spraying",
        "delivery",
    ] {
        assert!(
            stdout
                .lines()
                .any(|l| l.starts_with(task) && l.trim_end().ends_with("100%")),
            "{task} did not succeed: {stdout}"
        );
    }
    assert_eq!(out.status.code(), Some(0), "{stdout}");

    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["eval", "--runs", "1", "--reasoning-latency", "soon"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--reasoning-latency soon: give `measured`"),
        "{err}"
    );
}
