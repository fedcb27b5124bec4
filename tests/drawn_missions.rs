//! Randomized missions (issue 17): a few drawn worlds per bundled mission fly to success with
//! no safety violation, and what the drone reports matches the drawn world (a rock drawn on
//! b2 makes b2 damaged, every drawn intruder is reported). The `--json` summary carries the
//! world flown; `--print-world` prints it without flying.
//!
//! Seed 10 is picked for what it draws: two intruders, two rocks on b1 and a
//! rock on b2 (see `--print-world`); `vecsra-sim`'s tests/draw.rs covers many more seeds
//! without flying, and scenarios/README.md gives the sweep over 1000 seeds per mission.

mod common;

use std::process::Command;

use serde_json::Value;

const SEEDS: [u64; 1] = [10];

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(common::workspace_bin("vecsra-cli"))
        .args(args)
        .output()
        .expect("vecsra-cli runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).to_string(),
    )
}

fn fly(name: &str, seed: u64) -> Value {
    let s = seed.to_string();
    let (code, out) = run(&["run", "--scenario", name, "--seed", &s, "--quiet", "--json"]);
    let v: Value = serde_json::from_str(out.trim()).expect("one JSON object");
    assert_eq!(code, 0, "{name} --seed {seed}: {v}");
    assert_eq!(v["success"], true, "{name} --seed {seed}: {v}");
    assert_eq!(v["violations"].as_array().map(Vec::len), Some(0), "{v}");
    assert_eq!(v["seed"], seed);
    assert_eq!(v["world"]["drawn_from"], seed);
    v
}

fn ids(v: &Value, list: &str) -> Vec<String> {
    v["world"]["entities"][list]
        .as_array()
        .expect("entity list")
        .iter()
        .map(|e| e["id"].as_str().unwrap_or("").to_string())
        .collect()
}

fn findings(v: &Value) -> Vec<String> {
    v["reports"]
        .as_array()
        .expect("reports")
        .iter()
        .map(|r| r["finding"].as_str().unwrap_or("").replace(' ', ""))
        .collect()
}

#[test]
fn drawn_worlds_fly_to_success_and_the_reports_match_them() {
    let mut digests = std::collections::HashSet::new();
    for name in [
        "inspection",
        "debris",
        "spraying",
        "delivery",
        "trespassers",
    ] {
        for seed in SEEDS {
            let v = fly(name, seed);
            digests.insert(v["world"]["digest"].as_str().unwrap_or("").to_string());
            let f = findings(&v);
            match name {
                "debris" => {
                    let b2 = ids(&v, "debris").iter().any(|d| d == "rock_b2");
                    assert!(b2, "seed {seed} draws a rock on b2");
                    assert!(f.contains(&"damaged(b1)".to_string()), "{f:?}");
                    assert!(f.contains(&"damaged(b2)".to_string()), "{f:?}");
                }
                "trespassers" => {
                    for car in ids(&v, "vehicles")
                        .iter()
                        .filter(|c| c.starts_with("car_intruder"))
                    {
                        assert!(
                            f.contains(&format!("trespasser({car},ndz1)")),
                            "seed {seed}: {car} not reported: {f:?}"
                        );
                    }
                }
                "inspection" => assert!(f.iter().any(|x| x.contains("suitcase")), "{f:?}"),
                _ => {}
            }
        }
    }
    // The same city is drawn for every mission of a seed, and it is not the stated one.
    assert_eq!(digests.len(), SEEDS.len(), "{digests:?}");
    assert!(!digests.contains("30f7191511aaee70"), "{digests:?}");
}

#[test]
fn print_world_prints_the_drawn_world_and_does_not_fly() {
    let (code, stated) = run(&["run", "--scenario", "inspection", "--print-world"]);
    assert_eq!(code, 0);
    assert!(stated.contains("digest = \"30f7191511aaee70\""), "{stated}");
    assert!(
        stated.contains("pos = [70.0, 60.0]"),
        "obj1 at its stated place"
    );
    let (code, drawn) = run(&[
        "run",
        "--scenario",
        "inspection",
        "--seed",
        "3",
        "--print-world",
    ]);
    assert_eq!(code, 0);
    assert!(drawn.contains("seed = 3\ndrawn_from = 3\n"), "{drawn}");
    assert!(drawn.contains("id = \"car_intruder_2\""), "{drawn}");
    assert_ne!(stated, drawn);
    let again = run(&[
        "run",
        "--scenario",
        "inspection",
        "--seed",
        "3",
        "--print-world",
    ])
    .1;
    assert_eq!(drawn, again, "the same seed draws the same world");
}
