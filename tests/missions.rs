//! End-to-end missions: run the built `vecsra-cli` on the five bundled scenarios and check
//! the issue-6 acceptance criteria from the `--json` summary and the safety monitors (never
//! from log text): every mission succeeds with no violation; the clear targeted bed is
//! sprayed and the obstructed / person-near beds never are (and are reported skipped, with the
//! reason); the package ends at the drop-off;
//! the inspected class is reported only after a confident photo, with at least one retake;
//! the trespassing vehicle and the damaged building are reported. Also: every sliced decision
//! agrees with the full program (`--check-slices`), `--no-slice` flies the same mission, runs
//! are deterministic, bad input exits 2 with a clear message.
//!
//! Each scenario is flown once per process and shared by the tests that look at it.

mod common;

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use serde_json::Value;

/// Path of the `vecsra-cli` binary, built once per process.
fn cli() -> PathBuf {
    common::workspace_bin("vecsra-cli")
}

struct Run {
    code: i32,
    json: Value,
    stderr: String,
}

fn run(args: &[&str]) -> Run {
    let out = Command::new(cli())
        .args(args)
        .output()
        .expect("vecsra-cli runs");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let json = if args.contains(&"--json") {
        serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
            panic!("--json output is not one JSON object ({e}):\n{stdout}\nstderr:\n{stderr}")
        })
    } else {
        Value::Null
    };
    Run {
        code: out.status.code().unwrap_or(-1),
        json,
        stderr,
    }
}

/// The `--json --check-slices` summary of a bundled scenario, flown once per process.
fn mission(name: &str) -> Value {
    static RUNS: OnceLock<Mutex<HashMap<String, Value>>> = OnceLock::new();
    let runs = RUNS.get_or_init(Default::default);
    if let Some(v) = runs.lock().unwrap().get(name) {
        return v.clone();
    }
    let r = run(&[
        "run",
        "--scenario",
        name,
        "--json",
        "--quiet",
        "--check-slices",
    ]);
    assert_eq!(
        r.code, 0,
        "{name} failed (exit {}):\n{}\n{}",
        r.code, r.json, r.stderr
    );
    runs.lock().unwrap().insert(name.into(), r.json.clone());
    r.json
}

fn actions(v: &Value) -> Vec<String> {
    v["actions"]
        .as_array()
        .expect("actions array")
        .iter()
        .map(|a| a.as_str().expect("action text").replace(' ', ""))
        .collect()
}

fn findings(v: &Value) -> Vec<String> {
    v["reports"]
        .as_array()
        .expect("reports array")
        .iter()
        .map(|r| r["finding"].as_str().unwrap_or("").replace(' ', ""))
        .collect()
}

fn assert_clean_success(name: &str, v: &Value) {
    assert_eq!(v["success"], true, "{name}: {v}");
    assert_eq!(v["end"], "complete", "{name}: {v}");
    assert_eq!(
        v["violations"].as_array().map(Vec::len),
        Some(0),
        "{name}: {v}"
    );
    assert_eq!(
        v["slice_mismatches"].as_array().map(Vec::len),
        Some(0),
        "{name}: sliced and full programs chose differently: {}",
        v["slice_mismatches"]
    );
    assert_eq!(v["scenario"], name);
    assert!(v["decisions"].as_u64().unwrap() >= 1);
    assert!(v["sim_time_s"].as_f64().unwrap() > 0.0);
    assert!(v["reasoning_ms"]["p50"].as_f64().is_some());
    assert!(v["reasoning_ms"]["p99"].as_f64().is_some());
}

#[test]
fn spraying_sprays_only_the_safe_bed() {
    let v = mission("spraying");
    assert_clean_success("spraying", &v);
    let a = actions(&v);
    assert!(
        a.contains(&"spray(bed1)".to_string()),
        "bed1 not sprayed: {a:?}"
    );
    assert!(
        !a.contains(&"spray(bed2)".to_string()),
        "obstructed bed2 sprayed: {a:?}"
    );
    assert!(
        !a.contains(&"spray(bed3)".to_string()),
        "bed3 sprayed with a person near: {a:?}"
    );
    // The beds not sprayed are reported with the reason.
    assert_eq!(
        findings(&v),
        [
            "skipped(bed2,obstructed(rock_bed))",
            "skipped(bed3,person_near(gardener))"
        ]
    );
}

#[test]
fn delivery_puts_the_package_at_the_drop_off() {
    let v = mission("delivery");
    assert_clean_success("delivery", &v);
    let a = actions(&v);
    let pick = a.iter().position(|x| x == "pickup(package1)");
    let drop = a.iter().position(|x| x == "drop(package1)");
    assert!(pick.is_some() && drop.is_some() && pick < drop, "{a:?}");
    // The monitors check the package's final distance to truck1 (PackageNotDelivered);
    // assert_clean_success saw no violation.
}

#[test]
fn inspection_reports_the_class_after_a_confident_retake() {
    let v = mission("inspection");
    assert_clean_success("inspection", &v);
    let trace = v["trace"].as_array().expect("trace");
    let photos: Vec<&Value> = trace
        .iter()
        .filter(|d| d["photo"]["object"] == "obj1")
        .collect();
    assert!(photos.len() >= 2, "no retake: {trace:?}");
    let report_step = trace
        .iter()
        .find(|d| d["action"].as_str().unwrap_or("").starts_with("report("))
        .and_then(|d| d["step"].as_u64())
        .expect("a report");
    let confident_before = photos.iter().any(|p| {
        p["step"].as_u64().unwrap() < report_step
            && p["photo"]["confidence"].as_u64().unwrap() >= 80
    });
    assert!(
        confident_before,
        "reported before a confident photo: {trace:?}"
    );
    let f = findings(&v);
    assert!(f.iter().any(|x| x.contains("suitcase")), "{f:?}");
}

#[test]
fn trespassers_report_the_vehicle_in_the_zone() {
    let v = mission("trespassers");
    assert_clean_success("trespassers", &v);
    let f = findings(&v);
    assert!(f.iter().any(|x| x.contains("car_intruder")), "{f:?}");
}

#[test]
fn debris_reports_the_damaged_building() {
    let v = mission("debris");
    assert_clean_success("debris", &v);
    let f = findings(&v);
    assert!(f.iter().any(|x| x == "damaged(b1)"), "{f:?}");
    assert!(!f.iter().any(|x| x == "damaged(b2)"), "{f:?}");
}

#[test]
fn same_seed_same_actions_and_no_slice_agrees() {
    let first = mission("delivery");
    let again = run(&["run", "--scenario", "delivery", "--json", "--quiet"]);
    assert_eq!(again.code, 0, "{}", again.stderr);
    assert_eq!(
        actions(&first),
        actions(&again.json),
        "same seed, different actions"
    );
    assert_eq!(first["sim_time_s"], again.json["sim_time_s"]);
    let full = run(&[
        "run",
        "--scenario",
        "delivery",
        "--json",
        "--quiet",
        "--no-slice",
    ]);
    assert_eq!(full.code, 0, "{}", full.stderr);
    assert_eq!(full.json["slicing"], false);
    assert_eq!(
        actions(&first),
        actions(&full.json),
        "--no-slice flew another mission"
    );
}

#[test]
fn bad_input_exits_2_with_a_clear_message() {
    let r = run(&["run", "--scenario", "no_such_scenario"]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("unknown scenario `no_such_scenario`"),
        "{}",
        r.stderr
    );

    let r = run(&["run", "--scenario", "delivery", "--seed", "many"]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("--seed"), "{}", r.stderr);

    let r = run(&[
        "run",
        "--scenario",
        "delivery",
        "--engine",
        "/no/such/engine",
    ]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("--engine /no/such/engine"),
        "{}",
        r.stderr
    );

    let dir = std::env::temp_dir().join(format!("vecsra-badkb-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("broken.pl"),
        "choose_action(A, S, G) :- ok(A).\np(X :- .\n",
    )
    .unwrap();
    let r = run(&[
        "run",
        "--scenario",
        "delivery",
        "--kb",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("broken.pl:2:"), "{}", r.stderr);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn dumped_programs_are_standalone() {
    let dir = std::env::temp_dir().join(format!("vecsra-dump-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let r = run(&[
        "run",
        "--scenario",
        "delivery",
        "--json",
        "--quiet",
        "--dump-programs",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let n = r.json["decisions"].as_u64().unwrap() as usize;
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with("decision_")
        })
        .collect();
    files.sort();
    assert!(files.len() >= n, "{} files for {n} decisions", files.len());
    let first = std::fs::read_to_string(&files[0]).unwrap();
    assert!(first.contains("choose_action("), "no rules");
    assert!(first.contains("drone("), "no facts");
    assert!(
        first
            .trim_end()
            .lines()
            .last()
            .unwrap()
            .starts_with("?- choose_action(A, ")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn scenarios_list_goals_and_explain_prints_a_justification() {
    let out = Command::new(cli()).arg("scenarios").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(text.lines().count(), 5, "{text}");
    assert!(text.contains("deliver(package1, truck1)"), "{text}");

    let out = Command::new(cli())
        .args(["explain", "--scenario", "delivery", "--step", "2", "--tree"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.starts_with("Decision 2 of delivery"), "{text}");
    assert!(text.contains("   choose_action("), "{text}");
    assert!(text.contains("o_nmr_check"), "{text}");

    let out = Command::new(cli())
        .args(["explain", "--scenario", "delivery", "--step", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--step must be at least 1"));
}

/// A scenario file under `tests/scenarios/`.
fn scenario_file(rel: &str) -> String {
    format!("{}/tests/scenarios/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// Issue 17: the hand-placed transit waypoints are hints. With every one of them removed from
/// the city (tests/scenarios/no_transit/, the bundled missions otherwise), each mission still
/// succeeds with no violation, flying by the roadmap's generated nodes.
#[test]
fn the_bundled_missions_fly_without_the_transit_hints() {
    for m in scenario::BUNDLED_NAMES {
        let v = mission(&scenario_file(&format!("no_transit/{m}.toml")));
        assert_eq!(v["success"], true, "{m}: {v}");
        assert_eq!(v["end"], "complete", "{m}: {v}");
        assert_eq!(
            v["violations"].as_array().map(Vec::len),
            Some(0),
            "{m}: {v}"
        );
        assert_eq!(
            v["slice_mismatches"].as_array().map(Vec::len),
            Some(0),
            "{m}"
        );
        let a = actions(&v);
        assert!(
            a.iter().all(|x| !x.starts_with("move_to(w_")),
            "{m}: flew to a removed hint: {a:?}"
        );
        // With the hints present the bundled mission flies the same (the generated nodes
        // give routes at least as short).
        assert_eq!(a, actions(&mission(m)), "{m}");
    }
}

/// Issue 17: A* over the roadmap finds routes of any number of legs. The far side of the
/// maze (tests/scenarios/layouts/maze.toml) lies behind three walls open at alternate ends;
/// the drone gets there by at least four legs and back.
#[test]
fn the_maze_is_flown_by_a_long_route() {
    let v = mission(&scenario_file("maze_search.toml"));
    assert_eq!(v["success"], true, "{v}");
    assert_eq!(v["violations"].as_array().map(Vec::len), Some(0), "{v}");
    let a = actions(&v);
    let there = a
        .iter()
        .position(|x| x == "move_to(far)")
        .unwrap_or_else(|| panic!("{a:?}"));
    let legs = a[..=there]
        .iter()
        .filter(|x| x.starts_with("move_to("))
        .count();
    assert!(legs >= 4, "{a:?}");
    assert!(
        a[1..there]
            .iter()
            .all(|x| x.starts_with("move_to(rm_wall_")),
        "{a:?}"
    );
    assert_eq!(findings(&v), ["no_trespasser_seen(far_side)"], "{a:?}");
}

mod scenario {
    /// The bundled missions (as `vecsra_sim::scenario::BUNDLED`).
    pub const BUNDLED_NAMES: [&str; 5] = [
        "debris",
        "delivery",
        "inspection",
        "spraying",
        "trespassers",
    ];
}
