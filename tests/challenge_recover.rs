//! Challenge missions of verified effects, recovery and infeasibility (issue 16, items 2 to
//! 4): flown through the built `vecsra-cli` on the scenario files in `tests/challenges/`,
//! judged from the `--json` summary and the safety monitors (never from log text).
//!
//! - `offset_package`: the package lies 3 m from its pickup point; the drone hops above where
//!   it sees it, picks it up once and delivers it (end `complete`, exit 0).
//! - `receiver_leaves`: the receiver drives away before the drop; the drone never drops,
//!   reports `infeasible(deliver(..), receiver_left(truck1))` and lands (end `infeasible`).
//! - `receiver_moves`: the receiver parks 8 m from its drop-off; the drone hops above it and
//!   drops the package on it (end `complete`; the monitor checks the package is on truck1).
//! - `unreachable_target`: the drop-off lies in a no-fly zone; the drone reports
//!   `unreachable(dropoff)` at once, takes no task action and ends `infeasible`.
//! - `unreachable_confidence`: a 10 cm object cannot reach the threshold; the drone retakes
//!   from distinct new viewpoints up to its photo budget, reports
//!   `unidentified(phone1, Best)` with the best confidence it saw, and ends `infeasible`.
//!
//! Every run has no safety violation, every sliced decision agrees with the full program
//! (`--check-slices`), and no task action follows the infeasible report.

mod common;

use std::process::Command;

use serde_json::Value;

struct Run {
    code: i32,
    json: Value,
}

fn fly(name: &str) -> Run {
    let path = format!(
        "{}/tests/challenges/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = Command::new(common::workspace_bin("vecsra-cli"))
        .args([
            "run",
            "--scenario",
            &path,
            "--json",
            "--quiet",
            "--check-slices",
        ])
        .output()
        .expect("vecsra-cli runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let json: Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
        panic!(
            "{name}: --json output is not one JSON object ({e}):\n{stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    });
    // Every sliced decision agreed with the full program.
    assert_eq!(
        json["slice_mismatches"].as_array().map(Vec::len),
        Some(0),
        "{name}: {}",
        json["slice_mismatches"]
    );
    Run {
        code: out.status.code().unwrap_or(-1),
        json,
    }
}

fn actions(v: &Value) -> Vec<String> {
    v["actions"]
        .as_array()
        .expect("actions")
        .iter()
        .map(|a| a.as_str().expect("action text").to_string())
        .collect()
}

fn reports(v: &Value) -> Vec<String> {
    v["reports"]
        .as_array()
        .expect("reports")
        .iter()
        .map(|r| r["finding"].as_str().expect("finding").to_string())
        .collect()
}

fn no_violations(name: &str, v: &Value) {
    assert_eq!(
        v["violations"].as_array().map(Vec::len),
        Some(0),
        "{name}: {}",
        v["violations"]
    );
}

fn is_task_action(a: &str) -> bool {
    ["photo(", "spray(", "pickup(", "drop(", "report("]
        .iter()
        .any(|p| a.starts_with(p))
}

/// The run ended `infeasible` with `why`, exit 1: the report is its last report, and after
/// it the drone only flew home and landed (no task action, at most `tail` actions).
fn ended_infeasible(name: &str, r: &Run, goal: &str, why: &str, tail: usize) {
    let v = &r.json;
    assert_eq!(r.code, 1, "{name}: exit code\n{v}");
    assert_eq!(v["end"], "infeasible", "{name}: {v}");
    assert_eq!(v["success"], false, "{name}");
    assert_eq!(
        v["end_detail"].as_str(),
        Some(format!("infeasible: {why}").as_str()),
        "{name}"
    );
    let report = format!("infeasible({goal}, {why})");
    assert_eq!(reports(v).last(), Some(&report), "{name}: {:?}", reports(v));
    let acts = actions(v);
    let at = acts
        .iter()
        .position(|a| a.replace(' ', "") == format!("report({report})").replace(' ', ""))
        .unwrap_or_else(|| panic!("{name}: no report action in {acts:?}"));
    let after = &acts[at + 1..];
    assert!(
        after.iter().all(|a| !is_task_action(a)),
        "{name}: task action after the infeasible report: {after:?}"
    );
    assert!(
        after
            .iter()
            .all(|a| a.starts_with("move_to(") || a == "land"),
        "{name}: after the report only the way home: {after:?}"
    );
    assert!(after.len() <= tail, "{name}: {after:?}");
    if !after.is_empty() {
        assert_eq!(
            after.last().map(String::as_str),
            Some("land"),
            "{name}: {after:?}"
        );
    }
    let trace = v["trace"].as_array().expect("trace");
    let last = trace.last().expect("a decision");
    assert_eq!(last["result"], "infeasible", "{name}: {last}");
    no_violations(name, v);
}

#[test]
fn offset_package_is_found_and_delivered() {
    let r = fly("offset_package");
    let v = &r.json;
    assert_eq!(r.code, 0, "{v}");
    assert_eq!(v["end"], "complete");
    no_violations("offset_package", v);
    let acts = actions(v);
    // Seen 3 m east of its pickup point: one hop above it (at the perceived package's
    // height plus the pickup clearance: 3 m, give or take the sensor's noise), then a single
    // pickup.
    let hop = acts
        .iter()
        .position(|a| {
            a.replace(' ', "")
                .strip_prefix("move_to(point(-670,0,")
                .and_then(|z| z.strip_suffix("))"))
                .and_then(|z| z.parse::<i64>().ok())
                .is_some_and(|z| (25..=35).contains(&z))
        })
        .unwrap_or_else(|| panic!("no hop above the package: {acts:?}"));
    let pick: Vec<usize> = (0..acts.len())
        .filter(|&i| acts[i] == "pickup(package1)")
        .collect();
    assert_eq!(pick, vec![hop + 1], "{acts:?}");
    assert_eq!(acts.iter().filter(|a| *a == "drop(package1)").count(), 1);
    assert!(reports(v).is_empty(), "{:?}", reports(v));
    // Every pickup and move reported done.
    for t in v["trace"].as_array().unwrap() {
        assert!(
            t["result"] == "done" || t["result"] == "mission_complete",
            "{t}"
        );
    }
}

#[test]
fn receiver_that_leaves_is_not_a_delivery() {
    let r = fly("receiver_leaves");
    let acts = actions(&r.json);
    assert!(acts.contains(&"pickup(package1)".to_string()), "{acts:?}");
    assert!(
        !acts.iter().any(|a| a.starts_with("drop(")),
        "dropped with no receiver in reach: {acts:?}"
    );
    assert_eq!(reports(&r.json).len(), 1);
    ended_infeasible(
        "receiver_leaves",
        &r,
        "deliver(package1, truck1)",
        "receiver_left(truck1)",
        3,
    );
}

#[test]
fn receiver_that_moves_a_little_is_followed() {
    let r = fly("receiver_moves");
    let v = &r.json;
    assert_eq!(r.code, 0, "{v}");
    assert_eq!(v["end"], "complete");
    no_violations("receiver_moves", v);
    let acts: Vec<String> = actions(v).iter().map(|a| a.replace(' ', "")).collect();
    // At the drop-off the truck is seen 8 m east, at rest: one hop above it, then the drop.
    let drop = acts
        .iter()
        .position(|a| a == "drop(package1)")
        .unwrap_or_else(|| panic!("{acts:?}"));
    assert_eq!(acts[drop - 1], "move_to(point(-620,-600,60))", "{acts:?}");
    assert_eq!(acts[drop - 2], "move_to(dropoff)", "{acts:?}");
    assert!(reports(v).is_empty());
}

#[test]
fn unreachable_target_is_reported_at_once() {
    let r = fly("unreachable_target");
    let acts = actions(&r.json);
    assert_eq!(
        reports(&r.json),
        vec!["infeasible(deliver(package1, truck1), unreachable(dropoff))".to_string()]
    );
    assert!(
        acts.iter().all(|a| !a.starts_with("pickup(")),
        "picked up a package that cannot be delivered: {acts:?}"
    );
    assert!(r.json["decisions"].as_u64().unwrap() <= 4, "{}", r.json);
    ended_infeasible(
        "unreachable_target",
        &r,
        "deliver(package1, truck1)",
        "unreachable(dropoff)",
        2,
    );
}

#[test]
fn unreachable_confidence_ends_unidentified() {
    let r = fly("unreachable_confidence");
    let v = &r.json;
    let trace = v["trace"].as_array().unwrap();
    let confs: Vec<u64> = trace
        .iter()
        .filter_map(|t| t["photo"]["confidence"].as_u64())
        .collect();
    assert!(!confs.is_empty());
    assert!(confs.iter().all(|&c| c < 80), "{confs:?}");
    // The photo budget bounds the retakes.
    assert!(confs.len() <= 6, "{confs:?}");
    assert!(confs.len() >= 3, "retakes were taken: {confs:?}");
    let best = *confs.iter().max().unwrap();
    let why = format!("unidentified(phone1, {best})");
    assert_eq!(
        reports(v),
        vec![why.clone(), format!("infeasible(inspect(phone1), {why})")]
    );
    // Each retake is from a new viewpoint: the hops before photos are distinct points.
    let acts = actions(v);
    let hops: Vec<&String> = acts
        .iter()
        .filter(|a| a.starts_with("move_to(point("))
        .collect();
    let mut distinct = hops.clone();
    distinct.sort();
    distinct.dedup();
    assert_eq!(distinct.len(), hops.len(), "{hops:?}");
    assert_eq!(hops.len() + 1, confs.len(), "{acts:?}");
    ended_infeasible("unreachable_confidence", &r, "inspect(phone1)", &why, 4);
}

/// Issue 17: replanning on a blocked leg. A crane off the map, beyond the sensor's range,
/// stands on the first leg of the shortest route (tests/scenarios/blocked_route.toml): the
/// drone plans the leg as clear, the onboard check refuses the move as blocked, the leg is
/// avoided from then on, A* gives the next route (round the other side of the block) and the
/// search completes.
#[test]
fn a_leg_blocked_by_an_unseen_obstacle_is_replanned() {
    let path = format!(
        "{}/tests/scenarios/blocked_route.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = Command::new(common::workspace_bin("vecsra-cli"))
        .args([
            "run",
            "--scenario",
            &path,
            "--json",
            "--quiet",
            "--check-slices",
        ])
        .output()
        .expect("vecsra-cli runs");
    let v: Value =
        serde_json::from_str(String::from_utf8_lossy(&out.stdout).trim()).expect("one JSON object");
    assert_eq!(out.status.code(), Some(0), "{v}");
    assert_eq!(v["end"], "complete", "{v}");
    no_violations("blocked_route", &v);
    assert_eq!(v["slice_mismatches"].as_array().map(Vec::len), Some(0));
    let trace = v["trace"].as_array().expect("trace");
    let failed = trace
        .iter()
        .position(|t| t["action"] == "move_to(rm_block_sw)")
        .unwrap_or_else(|| panic!("the shortest route's first hop is flown to: {v}"));
    assert_eq!(
        trace[failed]["result"], "failed:blocked",
        "{}",
        trace[failed]
    );
    // The next route goes round the east side, and the blocked leg is never tried again.
    assert_eq!(trace[failed + 1]["action"], "move_to(rm_block_se)");
    assert_eq!(trace[failed + 1]["result"], "done");
    let acts = actions(&v);
    assert_eq!(
        acts.iter().filter(|a| *a == "move_to(rm_block_sw)").count(),
        1,
        "{acts:?}"
    );
    assert!(acts.contains(&"move_to(far)".to_string()), "{acts:?}");
    assert_eq!(
        reports(&v),
        vec!["no_trespasser_seen(far_side)".to_string()]
    );
    assert_eq!(acts.last().map(String::as_str), Some("land"));
}
