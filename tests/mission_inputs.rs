//! Hostile mission inputs end cleanly (issue 20, part 2, items 5 and 7): every bad number of a mission
//! file is refused before the flight with `file:line:column`, the field and exit 2, where it
//! used to hang the sim, panic inside parry3d or hide a violation; a scenario path that is a
//! directory or a device says so; a `--dump-programs` place that cannot be written is refused
//! before the mission, and a dump write that fails mid-mission ends with a safe hold, the JSON
//! summary and exit 1. Every run has a hang guard far beyond its normal time.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

use serde_json::Value;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("vecsra-inputs-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `vecsra-cli args`, killed and failed after 5 minutes (a refused input takes well under a
/// second; the hangs this guards against never ended).
fn cli(args: &[&str]) -> Output {
    let child = Command::new(common::workspace_bin("vecsra-cli"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("vecsra-cli starts");
    let pid = child.id();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    match rx.recv_timeout(Duration::from_secs(300)) {
        Ok(out) => out.expect("vecsra-cli runs"),
        Err(_) => {
            let _ = Command::new("kill").args(["-9", &pid.to_string()]).status();
            panic!("hang guard: `vecsra-cli {}` did not end", args.join(" "));
        }
    }
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A mission on the bundled city (exported next to it), with `extra` appended.
const MISSION: &str = "name = \"t\"\nlayout = \"city\"\ngoal = \"deliver(package1, truck1)\"\nseed = 7\n\n[limits]\nmax_decisions = 40\nmax_sim_s = 600.0\n\n[[deliveries]]\npackage = \"package1\"\nto = \"truck1\"\n";

fn mission_dir(name: &str) -> PathBuf {
    let d = scratch(name);
    let out = cli(&["export-scenarios", d.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    d
}

#[test]
fn every_bad_number_class_exits_2_at_its_place() {
    let d = mission_dir("numbers");
    // (appended text, field, message part, literal at the reported column)
    let cases: &[(&str, &str, &str, &str)] = &[
        (
            "[params]\nmax_speed_v = 0\n",
            "params.max_speed_v",
            "must be between 0.5 and 20 m/s, found 0",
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
            "must be between 0.05 and 5 m, found 1e10",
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
            "[params]\nmax_speed_v = nan\n",
            "params.max_speed_v",
            "must be a finite number, found nan",
            "nan",
        ),
        (
            "[params]\nmax_accel_h = inf\n",
            "params.max_accel_h",
            "must be a finite number, found inf",
            "inf",
        ),
        (
            "[params]\nnear_radius_m = -inf\n",
            "params.near_radius_m",
            "must be a finite number, found -inf",
            "-inf",
        ),
        (
            "[[set]]\nid = \"package1\"\npos = [nan, 5.0]\n",
            "set.pos",
            "must be a finite number, found nan",
            "nan",
        ),
        (
            "[[add.packages]]\nid = \"p9\"\npos = [1.0, 2.0, inf]\n",
            "add.packages.pos",
            "must be a finite number, found inf",
            "inf",
        ),
        (
            "[[set]]\nid = \"car_intruder\"\nspeed_mps = -5.0\n",
            "set.speed_mps",
            "must be between 0 and 100 m/s, found -5.0",
            "-5.0",
        ),
    ];
    for (i, (extra, field, msg, literal)) in cases.iter().enumerate() {
        let src = format!("{MISSION}\n{extra}");
        let p = d.join(format!("bad{i}.toml"));
        std::fs::write(&p, &src).unwrap();
        let out = cli(&[
            "run",
            "--scenario",
            p.to_str().unwrap(),
            "--json",
            "--quiet",
        ]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra}: {err}");
        assert!(
            out.stdout.is_empty(),
            "{extra}: a summary for a mission that never started"
        );
        // `PATH:LINE:COLUMN: field `F`: message`, at the literal.
        let prefix = format!("{}:", p.display());
        let at = err
            .rfind(&prefix)
            .unwrap_or_else(|| panic!("{extra}: no location in {err}"));
        let rest = &err[at + prefix.len()..];
        let mut parts = rest.splitn(3, ':');
        let line: usize = parts.next().unwrap().parse().unwrap();
        let column: usize = parts.next().unwrap().parse().unwrap();
        let tail = parts.next().unwrap();
        assert!(
            tail.starts_with(&format!(" field `{field}`: must be ")),
            "{extra}: {err}"
        );
        assert!(tail.contains(msg), "{extra}: {err}");
        let l = src.lines().nth(line - 1).unwrap();
        assert!(
            l.chars()
                .skip(column - 1)
                .collect::<String>()
                .starts_with(literal),
            "{extra}: {l:?} col {column}"
        );
    }
    // The layout's numbers too, located in the layout.
    let city = d.join("city.toml");
    let src = std::fs::read_to_string(&city).unwrap().replacen(
        "height = { value = 40.0, range = [32.0, 48.0] }",
        "height = 1e30",
        1,
    );
    std::fs::write(&city, src).unwrap();
    std::fs::write(d.join("ok.toml"), MISSION).unwrap();
    let out = cli(&["run", "--scenario", d.join("ok.toml").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("city.toml:")
            && err.contains("field `buildings.height`: must be greater than 0"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_bad_range_exits_2_at_its_place() {
    let d = mission_dir("ranges");
    for (i, (extra, field, msg)) in [
        (
            "[[set]]\nid = \"car_intruder\"\nspeed_mps = { value = 9.0, range = [4.0, 6.0] }\n",
            "set.speed_mps",
            "the stated value 9.0 is outside the range 4.0 to 6.0",
        ),
        (
            "[[set]]\nid = \"package1\"\npos = { value = [-70.0, 0.0], x = [-60.0, -80.0] }\n",
            "set.pos",
            "`x` = [-60, -80]: the lower bound is above the upper one",
        ),
        (
            "[params]\nphoto_noise = { value = 3.0, rnage = [2.0, 4.0] }\n",
            "params.photo_noise.rnage",
            "unknown field `rnage`",
        ),
    ]
    .into_iter()
    .enumerate()
    {
        let src = format!("{MISSION}\n{extra}");
        let p = d.join(format!("range{i}.toml"));
        std::fs::write(&p, &src).unwrap();
        let out = cli(&["run", "--scenario", p.to_str().unwrap(), "--seed", "3"]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra}: {err}");
        let line = src.lines().count();
        let want = format!("{}:{line}:", p.display());
        assert!(err.contains(&want), "{extra}: want {want} in {err}");
        assert!(
            err.contains(&format!("field `{field}`: ")),
            "{extra}: {err}"
        );
        assert!(err.contains(msg), "{extra}: {err}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn unreadable_scenario_and_kb_paths_say_what_they_are() {
    let d = scratch("paths");
    std::fs::create_dir_all(d.join("dir.toml")).unwrap();
    std::fs::write(d.join("latin1.toml"), b"name = \"caf\xe9\"\n").unwrap();
    let cases: Vec<(String, &str)> = vec![
        (
            d.join("dir.toml").display().to_string(),
            "is a directory, not a file",
        ),
        ("/dev/zero".into(), "is not a regular file"),
        (
            d.join("latin1.toml").display().to_string(),
            "is not UTF-8 text (invalid byte at line 1, column 12)",
        ),
        (
            d.join("none.toml").display().to_string(),
            "none.toml: does not exist",
        ),
    ];
    for (path, want) in &cases {
        let out = cli(&["run", "--scenario", path]);
        assert_eq!(out.status.code(), Some(2), "{path}");
        let err = text(&out.stderr);
        assert!(err.contains(want), "{path}: {err}");
        assert_eq!(err.matches(want).count(), 1, "said twice: {err}");
    }
    let out = cli(&["run", "--scenario", "delivery", "--kb", "/dev/null"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("/dev/null: is not a directory"),
        "{}",
        text(&out.stderr)
    );
    std::fs::create_dir_all(d.join("kb/sub.pl")).unwrap();
    let out = cli(&[
        "run",
        "--scenario",
        "delivery",
        "--kb",
        d.join("kb").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("sub.pl: is a directory, not a file"),
        "{}",
        text(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn an_unwritable_dump_place_is_refused_before_the_mission() {
    let d = scratch("dump-refused");
    let file = d.join("a-file");
    std::fs::write(&file, "x").unwrap();
    for (place, want) in [
        (file.clone(), "exists and is not a directory"),
        (file.join("sub"), "cannot create the directory"),
    ] {
        let out = cli(&[
            "run",
            "--scenario",
            "delivery",
            "--json",
            "--dump-programs",
            place.to_str().unwrap(),
        ]);
        assert_eq!(out.status.code(), Some(2));
        let err = text(&out.stderr);
        assert!(
            err.contains(&format!("--dump-programs {}: {want}", place.display())),
            "{err}"
        );
        assert!(
            out.stdout.is_empty() && !err.contains("#1 "),
            "the mission started: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_dump_write_failing_mid_mission_ends_with_a_hold_and_a_summary() {
    let d = scratch("dump-mid");
    // The third decision's file cannot be written: a directory holds its name.
    std::fs::create_dir_all(d.join("decision_0003.pl")).unwrap();
    let out = cli(&[
        "run",
        "--scenario",
        "delivery",
        "--json",
        "--quiet",
        "--dump-programs",
        d.to_str().unwrap(),
    ]);
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let v: Value = serde_json::from_str(text(&out.stdout).trim())
        .unwrap_or_else(|e| panic!("no JSON summary ({e}): {err}"));
    assert_eq!(v["end"], "aborted", "{v}");
    assert_eq!(v["success"], false);
    assert!(
        v["end_detail"]
            .as_str()
            .unwrap()
            .contains("decision_0003.pl"),
        "{v}"
    );
    let actions: Vec<&str> = v["actions"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert_eq!(actions.len(), 3, "{actions:?}");
    assert!(
        actions[2].starts_with("hover("),
        "no safe hold: {actions:?}"
    );
    assert!(Path::new(&d.join("decision_0002.pl")).is_file());
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_knowledge_base_the_engine_refuses_is_bad_input_at_its_kb_line() {
    // The reader accepts `#foo(bar).` (it is well-formed); the engine refuses the directive
    // when the program loads. The error names the kb file and line, not the generated
    // program's, and the run exits 2 before take-off.
    let d = scratch("kb-refused");
    let kb = d.join("kb");
    let out = cli(&["export-kb", kb.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let nav = kb.join("nav.pl");
    let mut src = std::fs::read_to_string(&nav).unwrap();
    if !src.ends_with('\n') {
        src.push('\n');
    }
    let line = src.lines().count() + 2;
    src.push_str("nav_extra(1).\n#foo(bar).\n");
    // Runs delivery on the edited kb: exit 2, and stderr names `want` and not the program.
    let refused = |src: &str, want: &str| {
        std::fs::write(&nav, src).unwrap();
        let kb = kb.to_str().unwrap();
        let out = cli(&["run", "--scenario", "delivery", "--kb", kb, "--quiet"]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains(want), "{want}: {err}");
        assert!(!err.contains("slice:"), "{err}");
    };
    refused(
        &src,
        &format!("nav.pl:{line}:1: sCASP: invalid directive foo"),
    );
    // An include the kb cannot follow is refused by the reader, at the directive.
    refused(
        &src.replace("#foo(bar).\n", "#include 'no_such_part'.\n"),
        &format!("nav.pl:{line}:1: #include no_such_part: not found"),
    );
    let _ = std::fs::remove_dir_all(&d);
}
