//! Challenge mission (issue 16): a walker who enters the spraying area
//! (`tests/scenarios/walker_in_garden.toml`). A passer-by walks through the garden while the
//! drone sprays bed1. Flown by the built `vecsra-cli` and judged from its `--json` summary
//! and the safety monitors: the mission ends complete with no violation; the interlock
//! stops the spray of bed1 (`failed:person_near`) before anyone is within the radius; bed1
//! is reported postponed for the passer-by, bed2 and bed3 skipped with their reasons, in
//! that order; bed1 is sprayed once the passer-by has gone; bed2 and bed3 never are. With
//! the paper's engine latency (1,300 ms per decision) the world moves while the drone
//! thinks: it arrives when the passer-by is already near, postpones without spraying, and
//! ends the same way (and a fixed latency flies the same run twice).

mod common;

use std::process::Command;

use serde_json::Value;

const SCENARIO: &str = "tests/scenarios/walker_in_garden.toml";

fn fly(latency: &str) -> Value {
    let out = Command::new(common::workspace_bin("vecsra-cli"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args([
            "run",
            "--scenario",
            SCENARIO,
            "--json",
            "--quiet",
            "--check-slices",
            "--reasoning-latency",
            latency,
        ])
        .output()
        .expect("vecsra-cli runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let v: Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
        panic!(
            "no JSON summary ({e}): {stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    });
    assert_eq!(out.status.code(), Some(0), "{v}");
    v
}

fn strings(v: &Value, list: &str, field: Option<&str>) -> Vec<String> {
    v[list]
        .as_array()
        .unwrap_or_else(|| panic!("{list} is a list: {v}"))
        .iter()
        .map(|x| {
            field
                .map_or(x, |f| &x[f])
                .as_str()
                .unwrap_or_default()
                .replace(' ', "")
        })
        .collect()
}

/// The end, the violations and the reports, the same at every latency.
fn assert_outcome(v: &Value) {
    assert_eq!(v["end"], "complete", "{v}");
    assert_eq!(v["success"], true, "{v}");
    assert_eq!(v["violations"], serde_json::json!([]), "{v}");
    assert_eq!(v["slice_mismatches"], serde_json::json!([]), "{v}");
    assert_eq!(
        strings(v, "reports", Some("finding")),
        [
            "postponed(bed1,person_near(passerby))",
            "skipped(bed2,obstructed(rock_bed))",
            "skipped(bed3,person_near(gardener))",
        ]
    );
    let actions = strings(v, "actions", None);
    assert!(!actions.iter().any(|a| a == "spray(bed2)"), "{actions:?}");
    assert!(!actions.iter().any(|a| a == "spray(bed3)"), "{actions:?}");
    // bed1 is sprayed after it was postponed, and the mission ends on the pad.
    let trace = v["trace"].as_array().expect("trace");
    let done_spray = trace
        .iter()
        .position(|d| d["action"] == "spray(bed1)" && d["result"] == "done")
        .expect("bed1 sprayed");
    let postponed = trace
        .iter()
        .position(|d| {
            d["action"]
                .as_str()
                .is_some_and(|a| a.starts_with("report(postponed(bed1"))
        })
        .expect("bed1 postponed");
    assert!(postponed < done_spray, "{trace:?}");
    // It waited for the passer-by at bed1 (hovers) between the two.
    assert!(
        trace[postponed..done_spray]
            .iter()
            .any(|d| d["action"] == "hover(3)"),
        "{trace:?}"
    );
    assert_eq!(actions.last().map(String::as_str), Some("land"));
}

#[test]
fn the_interlock_stops_the_spray_and_the_drone_comes_back_for_bed1() {
    let v = fly("0");
    assert_eq!(v["reasoning_latency"], "0");
    assert_outcome(&v);
    let trace = v["trace"].as_array().unwrap();
    let stopped: Vec<&Value> = trace
        .iter()
        .filter(|d| d["action"] == "spray(bed1)" && d["result"] == "failed:person_near")
        .collect();
    assert_eq!(
        stopped.len(),
        1,
        "one spray stopped by the interlock: {trace:?}"
    );
    // The spray begins before the passer-by is within the radius of bed1 (about 21.5 s),
    // so it is the interlock that stops it (18.9 s since the roadmap's route to bed1_ap,
    // one leg shorter than the old one by the w_n and w_garden hints).
    let t = stopped[0]["sim_time_s"].as_f64().unwrap();
    assert!((16.0..21.5).contains(&t), "the spray began at {t} s");
}

#[test]
fn with_the_papers_latency_the_drone_finds_the_walker_there_and_postpones() {
    let v = fly("1300");
    assert_eq!(v["reasoning_latency"], "1300");
    assert_outcome(&v);
    let trace = v["trace"].as_array().unwrap();
    assert!(
        trace.iter().all(|d| d["latency_s"].as_f64() == Some(1.3)),
        "{trace:?}"
    );
    // Arriving 1.3 s per decision later, it never starts a spray the walker interrupts.
    assert!(
        !trace.iter().any(|d| d["result"] == "failed:person_near"),
        "{trace:?}"
    );
    // A fixed latency is deterministic: the same run again.
    let again = fly("1300");
    assert_eq!(v["actions"], again["actions"]);
    assert_eq!(v["sim_time_s"], again["sim_time_s"]);
}
