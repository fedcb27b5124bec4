//! Partial-observation challenge missions (`tests/challenges/*.toml`, layout
//! `challenge_city.toml`), flown through the CLI binary: the drone learns what it sees, where
//! it can see it, and the findings follow from that. Each asserts the exact end reason, the
//! exact reports and no safety violation; the dumped programs show *when* the drone first
//! believed what it reports (never before it could see it).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

fn mission_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/challenges")
        .join(format!("{name}.toml"))
}

/// Flies a challenge mission with `--check-slices`, dumping every decision's program;
/// returns the `--json` summary and the dumped programs in decision order.
fn fly(name: &str) -> (Value, Vec<String>) {
    let dump = std::env::temp_dir().join(format!("vecsra-challenge-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dump);
    let out = Command::new(common::workspace_bin("vecsra-cli"))
        .args(["run", "--scenario"])
        .arg(mission_path(name))
        .args(["--json", "--quiet", "--check-slices", "--dump-programs"])
        .arg(&dump)
        .output()
        .expect("vecsra-cli runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let v: Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
        panic!(
            "{name}: no JSON summary ({e}):\n{stdout}\n{}",
            String::from_utf8_lossy(&out.stderr)
        )
    });
    assert_eq!(out.status.code(), Some(0), "{name}: {v}");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dump)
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
    let programs = files
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    let _ = std::fs::remove_dir_all(&dump);
    (v, programs)
}

fn actions(v: &Value) -> Vec<String> {
    v["actions"]
        .as_array()
        .expect("actions")
        .iter()
        .map(|a| a.as_str().unwrap().replace(' ', ""))
        .collect()
}

fn findings(v: &Value) -> Vec<String> {
    v["reports"]
        .as_array()
        .expect("reports")
        .iter()
        .map(|r| r["finding"].as_str().unwrap().replace(' ', ""))
        .collect()
}

fn assert_clean(name: &str, v: &Value) {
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
        "{name}: {}",
        v["slice_mismatches"]
    );
}

/// The first decision whose facts hold `needle`.
fn first_decision_with(programs: &[String], needle: &str) -> Option<usize> {
    programs.iter().position(|p| p.contains(needle))
}

/// The index of the first action equal to `a`.
fn index_of(acts: &[String], a: &str) -> usize {
    acts.iter()
        .position(|x| x == a)
        .unwrap_or_else(|| panic!("no {a} in {acts:?}"))
}

#[test]
fn a_trespasser_hidden_behind_the_warehouse_is_found_from_the_east() {
    let (v, programs) = fly("hidden_trespasser");
    assert_clean("hidden_trespasser", &v);
    assert_eq!(findings(&v), ["trespasser(van_hidden,yard)"]);
    let a = actions(&v);
    // Decision k's program holds what the drone believed before action k: the van is
    // believed inside the yard first at the decision after the move to the east point,
    // not from the pad or the west and north points.
    let first = first_decision_with(&programs, "believed_vehicle_in_zone(van_hidden, yard, ")
        .expect("the van is seen at some point");
    assert_eq!(first, index_of(&a, "move_to(yard_e)") + 1, "{a:?}");
    assert!(index_of(&a, "report(trespasser(van_hidden,yard))") >= first);
    // The car on the street, outside the yard, is never believed in a zone.
    assert!(
        !programs
            .iter()
            .any(|p| p.contains("vehicle_in_zone(car_street"))
    );
}

#[test]
fn a_search_of_an_empty_lot_concludes_that_no_trespasser_was_seen() {
    let (v, programs) = fly("empty_lot");
    assert_clean("empty_lot", &v);
    assert_eq!(findings(&v), ["no_trespasser_seen(lot)"]);
    let a = actions(&v);
    // Only after both search points were visited.
    let r = index_of(&a, "report(no_trespasser_seen(lot))");
    assert!(r > index_of(&a, "move_to(lot_n)") && r > index_of(&a, "move_to(lot_s)"));
    // No vehicle was ever believed inside the lot (the van in the yard may be seen from
    // the lot's north point; it is in the yard, not the lot).
    assert!(!programs.iter().any(|p| {
        p.lines()
            .any(|l| l.starts_with("believed_vehicle_in_zone(") && l.contains(", lot, "))
    }));
}

#[test]
fn debris_hidden_by_the_blocks_is_seen_only_when_the_circle_reaches_the_west() {
    let (v, programs) = fly("hidden_debris");
    assert_clean("hidden_debris", &v);
    assert_eq!(findings(&v), ["damaged(annex)"]);
    let a = actions(&v);
    let first = first_decision_with(&programs, "believed_on_roof(roof_rock, annex, ")
        .expect("the rock is seen from the west");
    assert_eq!(first, index_of(&a, "move_to(annex_w)") + 1, "{a:?}");
    // The verdict comes after the whole circle: a photo from each of the four sides.
    let r = index_of(&a, "report(damaged(annex))");
    assert_eq!(
        a[..r].iter().filter(|x| *x == "photo(annex)").count(),
        4,
        "{a:?}"
    );
}

#[test]
fn without_the_west_viewpoint_the_drone_cannot_see_the_debris_and_says_so() {
    // Omniscient perception would report damaged(annex); from the sides the drone can reach
    // it sees no debris, and the verdict is the assumption the kb states.
    let (v, programs) = fly("hidden_debris_no_west");
    assert_clean("hidden_debris_no_west", &v);
    assert_eq!(findings(&v), ["safe(annex)"]);
    assert!(
        !programs.iter().any(|p| p.contains("roof_rock")),
        "the rock was seen"
    );
    let a = actions(&v);
    let r = index_of(&a, "report(safe(annex))");
    assert_eq!(a[..r].iter().filter(|x| *x == "photo(annex)").count(), 3);
}
