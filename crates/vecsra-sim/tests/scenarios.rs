//! Scenario files: the bundled ones load; bad files give errors naming file, line, column and
//! field; a goal mentioning an unknown id is refused before the run.

use std::path::{Path, PathBuf};

use vecsra_sim::{SimError, bundled_scenarios, load_scenario};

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

/// The tower's (ranged) height in the bundled city.
const TOWER_HEIGHT: &str = "height = { value = 40.0, range = [32.0, 48.0] }";

/// A scratch directory with a copy of the city layout and one mission file.
fn scratch(name: &str, mission: &str, layout_patch: Option<(&str, &str)>) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vecsra-sim-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut city =
        vecsra_sim::read_source(&vecsra_sim::bundle::path("scenarios/city.toml")).unwrap();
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
    let p = scratch("badtype", GOOD, Some((TOWER_HEIGHT, "height = \"tall\"")));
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
            .start_s
            .value,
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

/// Every class of bad number the hostile-input review found (issue 20, part 2, item 5) is refused at
/// its place, before a world is built.
#[test]
fn bad_numbers_are_refused_at_their_place() {
    let cases: [(&str, &str, &str, &str); 11] = [
        (
            "[params]\nmax_speed_v = 0\n",
            "params.max_speed_v",
            "between 0.5 and 20 m/s, found 0",
            "0",
        ),
        (
            "[params]\nmax_speed_h = 1e-9\n",
            "params.max_speed_h",
            "found 1e-9",
            "1e-9",
        ),
        (
            "[params]\ndrone_radius_m = 1e10\n",
            "params.drone_radius_m",
            "found 1e10",
            "1e10",
        ),
        (
            "[params]\ndrone_radius_m = 1e30\n",
            "params.drone_radius_m",
            "found 1e30",
            "1e30",
        ),
        (
            "[params]\nmax_speed_h = -8.0\n",
            "params.max_speed_h",
            "found -8.0",
            "-8.0",
        ),
        (
            "[params]\nmax_speed_h = nan\n",
            "params.max_speed_h",
            "must be a finite number, found nan",
            "nan",
        ),
        (
            "[params]\ncamera_range_m = inf\n",
            "params.camera_range_m",
            "must be a finite number, found inf",
            "inf",
        ),
        (
            "[params]\nsensor_hfov_deg = 400.0\n",
            "params.sensor_hfov_deg",
            "between 1 and 360 degrees, found 400.0",
            "400.0",
        ),
        (
            "[params]\nsensor_pitch_deg = -95\n",
            "params.sensor_pitch_deg",
            "found -95",
            "-95",
        ),
        (
            "[params]\nsensor_range_m = 0.5\n",
            "params.sensor_range_m",
            "found 0.5",
            "0.5",
        ),
        (
            "[[set]]\nid = \"package1\"\npos = [nan, 5.0]\n",
            "set.pos",
            "must be a finite number, found nan",
            "nan",
        ),
    ];
    for (i, (extra, want_field, want_msg, literal)) in cases.iter().enumerate() {
        let m = format!("{GOOD}\n{extra}");
        let p = scratch(&format!("num{i}"), &m, None);
        let (file, line, column, field, message) = input_err(&p);
        assert_eq!(file, p);
        assert_eq!(&field, want_field, "{extra}");
        assert!(message.contains(want_msg), "{extra}: {message}");
        // The line and column are those of the literal.
        let at = m.lines().nth(line - 1).unwrap();
        let col_byte = at.char_indices().nth(column - 1).unwrap().0;
        assert!(
            at[col_byte..].starts_with(literal),
            "{at:?} at {column}: {extra}"
        );
    }
    // The layout's numbers are checked too, located in the layout.
    let p = scratch("numlayout", GOOD, Some((TOWER_HEIGHT, "height = 1e30")));
    let (file, _, _, field, message) = input_err(&p);
    assert!(file.ends_with("city.toml"), "{file:?}");
    assert_eq!(field, "buildings.height");
    assert!(message.contains("found 1e30"), "{message}");
    // An inverted zone.
    let m = format!(
        "{GOOD}\n[[add.zones]]\nid = \"z9\"\nkind = \"search\"\nmin = [10.0, 10.0]\nmax = [-10.0, 20.0]\n"
    );
    let p = scratch("numzone", &m, None);
    let (file, _, _, field, message) = input_err(&p);
    assert_eq!((file, field.as_str()), (p, "zones.min"));
    assert!(message.contains("must be south-west of `max`"), "{message}");
    // A negative mover speed.
    let m = format!("{GOOD}\n[[set]]\nid = \"car_intruder\"\nspeed_mps = -3.0\n");
    let p = scratch("numspeed", &m, None);
    assert_eq!(input_err(&p).3, "set.speed_mps");
}

/// A path that is a directory, a device or not UTF-8 says so instead of "does not exist".
#[test]
fn unreadable_paths_say_why() {
    let dir = std::env::temp_dir().join(format!("vecsra-sim-paths-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("adir.toml")).unwrap();
    let e = load_scenario(dir.join("adir.toml").to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.ends_with("adir.toml: is a directory, not a file"), "{e}");
    let e = load_scenario("/dev/null").unwrap_err().to_string();
    assert_eq!(
        e,
        "/dev/null: is not a regular file (a device, a FIFO or a socket)"
    );
    std::fs::write(dir.join("bin.toml"), b"name = \"\xff\"\n").unwrap();
    let e = load_scenario(dir.join("bin.toml").to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.ends_with("bin.toml: is not UTF-8 text (invalid byte at line 1, column 9)"),
        "{e}"
    );
    let e = load_scenario(dir.join("none.toml").to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.ends_with("none.toml: does not exist"), "{e}");
    // A mission whose layout is missing names the layout file.
    std::fs::write(dir.join("lonely.toml"), GOOD).unwrap();
    let e = load_scenario(dir.join("lonely.toml").to_str().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.ends_with("city.toml: does not exist"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
