//! `vecsra-cli explain --why-not`: why an action was not chosen, end to end on the bundled
//! spraying mission (its rock on bed2, its gardener by bed3).

mod common;

use std::process::{Command, Output};

use common::workspace_bin;

fn cli(args: &[&str]) -> Output {
    Command::new(workspace_bin("vecsra-cli"))
        .args(args)
        .output()
        .expect("vecsra-cli runs")
}

/// The decision at which the drone leaves the garden: the first move after the last spray.
fn leaving_step() -> (u32, String) {
    let out = cli(&["run", "--scenario", "spraying", "--quiet", "--json"]);
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("summary JSON");
    let trace = doc["trace"].as_array().expect("trace");
    let last_spray = trace
        .iter()
        .rposition(|e| e["action"].as_str().unwrap_or("").starts_with("spray("))
        .expect("the mission sprays a bed");
    let leave = trace[last_spray..]
        .iter()
        .find(|e| e["action"].as_str().unwrap_or("").starts_with("move_to("))
        .expect("the drone leaves the garden");
    (
        leave["step"].as_u64().unwrap() as u32,
        leave["action"].as_str().unwrap().to_string(),
    )
}

fn why_not(step: u32, action: &str, json: bool) -> Output {
    let step = step.to_string();
    let mut args = vec![
        "explain",
        "--scenario",
        "spraying",
        "--step",
        &step,
        "--why-not",
        action,
    ];
    if json {
        args.push("--json");
    }
    cli(&args)
}

#[test]
fn why_not_names_the_rock_the_gardener_and_the_chosen_action() {
    let (step, chosen) = leaving_step();
    let out = why_not(step, "spray(bed2)", false);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("rock_bed"), "{text}");
    assert!(text.contains("fails: sprayable(bed2)"), "{text}");

    let out = why_not(step, "spray(bed3)", true);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let w = &doc["why_not"];
    assert_eq!(w["legal"], false, "{w}");
    let legal = w["rules"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["predicate"] == "legal_action/2")
        .expect("the legal_action rule for spray");
    let sprayable = legal["defeats"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["condition"] == "sprayable(bed3)")
        .expect("sprayable(bed3) defeats it");
    let because = sprayable["because"].to_string();
    assert!(because.contains("gardener"), "{because}");
    // Every defeating condition is listed: the drone is not at bed3's approach point either.
    assert!(legal["defeats"].as_array().unwrap().len() >= 2, "{legal}");

    let out = why_not(step, &chosen, false);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("was chosen"), "{text}");
}

#[test]
fn why_not_refuses_a_bad_action_with_exit_2() {
    let out = why_not(2, "spray(", false);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--why-not"));
}
