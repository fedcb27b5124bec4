//! Scenario files: the bundled ones load; bad files give errors naming file, line, column and
//! field; a goal mentioning an unknown id is refused before the run.

use std::path::{Path, PathBuf};

use vecsra_sim::{SimError, bundled_scenarios, load_scenario, scenarios_dir};

#[test]
fn bundled_scenarios_load_with_goals() {
    let all = bundled_scenarios().unwrap();
    let names: Vec<&str> = all.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "debris",
            "delivery",
            "inspection",
            "spraying",
            "trespassers"
        ]
    );
    let delivery = &all[1].1;
    assert_eq!(delivery, "deliver(package1, truck1)");
    for (n, _) in &all {
        let sc = load_scenario(n).unwrap();
        assert!(sc.limits.max_decisions > 0 && sc.limits.max_sim_s > 0.0);
        vecsra_sim::Sim::new(&sc, sc.seed).unwrap();
    }
    assert!(matches!(
        load_scenario("nope"),
        Err(SimError::UnknownScenario { .. })
    ));
}

/// A scratch directory with a copy of the city layout and one mission file.
fn scratch(name: &str, mission: &str, layout_patch: Option<(&str, &str)>) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vecsra-sim-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut city = std::fs::read_to_string(scenarios_dir().join("city.toml")).unwrap();
    if let Some((from, to)) = layout_patch {
        assert!(city.contains(from));
        city = city.replacen(from, to, 1);
    }
    std::fs::write(dir.join("city.toml"), city).unwrap();
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, mission).unwrap();
    path
}

const GOOD: &str = "name = \"t\"\nlayout = \"city\"\ngoal = \"deliver(package1, truck1)\"\nseed = 1\n\n[limits]\nmax_decisions = 5\nmax_sim_s = 10.0\n";

fn input_err(path: &Path) -> (PathBuf, usize, usize, String, String) {
    match vecsra_sim::load_scenario_file(path) {
        Err(SimError::Input {
            file,
            line,
            column,
            field,
            message,
        }) => (file, line, column, field, message),
        other => panic!("expected an input error, got {other:?}"),
    }
}

#[test]
fn explicit_path_loads() {
    let p = scratch("good", GOOD, None);
    let sc = load_scenario(p.to_str().unwrap()).unwrap();
    assert_eq!(sc.goal, "deliver(package1, truck1)");
}

#[test]
fn unknown_field_is_located() {
    let m = GOOD.replace("seed = 1\n", "seed = 1\nspeed = 3\n");
    let p = scratch("unknown", &m, None);
    let (file, line, column, field, message) = input_err(&p);
    assert_eq!(file, p);
    assert_eq!((line, column), (5, 1));
    assert_eq!(field, "speed");
    assert!(message.contains("unknown field"), "{message}");
}

#[test]
fn bad_type_is_located_in_the_layout() {
    let p = scratch(
        "badtype",
        GOOD,
        Some(("height = 40.0", "height = \"tall\"")),
    );
    let (file, line, column, field, message) = input_err(&p);
    assert!(file.ends_with("city.toml"), "{file:?}");
    let city = std::fs::read_to_string(&file).unwrap();
    let want = city.lines().position(|l| l.contains("\"tall\"")).unwrap() + 1;
    assert_eq!(line, want);
    assert_eq!(column, "height = ".len() + 1);
    assert_eq!(field, "buildings.height");
    assert!(
        message.contains("invalid type") || message.contains("expected"),
        "{message}"
    );
    // The display names everything.
    let shown = vecsra_sim::load_scenario_file(&p).unwrap_err().to_string();
    assert!(
        shown.contains(&format!(
            "city.toml:{line}:{column}: field `buildings.height`"
        )),
        "{shown}"
    );
}

#[test]
fn unknown_id_in_goal_is_refused() {
    let m = GOOD.replace("deliver(package1, truck1)", "deliver(package9, truck1)");
    let p = scratch("goal", &m, None);
    let (_, line, column, field, message) = input_err(&p);
    assert_eq!((line, column, field.as_str()), (3, 8, "goal"));
    assert!(message.contains("package9"), "{message}");
}

#[test]
fn malformed_goal_and_bad_references_are_refused() {
    let p = scratch(
        "goal2",
        &GOOD.replace("deliver(package1, truck1)", "deliver(package1"),
        None,
    );
    assert_eq!(input_err(&p).3, "goal");
    let p = scratch("on", GOOD, Some(("on = \"b1\"", "on = \"b99\"")));
    let (_, _, _, field, message) = input_err(&p);
    assert_eq!(field, "debris.on");
    assert!(message.contains("b99"));
    let p = scratch("dup", GOOD, Some(("id = \"b2\"", "id = \"b1\"")));
    assert!(input_err(&p).4.contains("used twice"));
    let m = format!("{GOOD}\n[[deliveries]]\npackage = \"rock1\"\nto = \"truck1\"\n");
    let p = scratch("deliv", &m, None);
    assert_eq!(input_err(&p).3, "deliveries.package");
    let m = format!("remove = [\"nothing_here\"]\n{GOOD}");
    let p = scratch("remove", &m, None);
    assert_eq!(input_err(&p).3, "remove");
    let p = scratch("missing", &GOOD.replace("seed = 1\n", ""), None);
    let (_, _, _, field, message) = input_err(&p);
    assert!(message.contains("seed"), "{field}: {message}");
}

#[test]
fn mission_overrides_apply() {
    let m = format!(
        "remove = [\"rock_bed\"]\n{GOOD}\n[params]\nphoto_threshold = 70.0\n\n[[set]]\nid = \"car_intruder\"\nstart_s = 0.0\n\n[[add.packages]]\nid = \"package2\"\npos = [5.0, 5.0]\n"
    );
    let p = scratch("overrides", &m, None);
    let sc = vecsra_sim::load_scenario_file(&p).unwrap();
    assert_eq!(sc.params.photo_threshold, 70.0);
    assert!(!sc.entities.debris.iter().any(|d| d.id == "rock_bed"));
    assert!(sc.entities.packages.iter().any(|d| d.id == "package2"));
    assert_eq!(
        sc.entities
            .vehicles
            .iter()
            .find(|v| v.id == "car_intruder")
            .unwrap()
            .start_s,
        0.0
    );
    // Errors in added entities point into the mission file.
    let m = format!("{GOOD}\n[[add.debris]]\nid = \"r9\"\npos = [1.0]\n");
    let p = scratch("addbad", &m, None);
    let (file, line, _, field, _) = input_err(&p);
    assert_eq!(file, p);
    assert_eq!(field, "debris.pos");
    assert_eq!(line, 12);
}
