//! The binary works with no checkout in reach (issue 20, part 1): the built `vecsra-cli` is copied
//! into a fresh temporary directory (a copy, not `cargo install --root`, which would rebuild
//! the workspace) and run from another fresh temporary directory. It lists the scenarios, flies
//! `delivery`, explains a decision, runs the evaluation (tasks and ablations), exports its knowledge base and
//! scenarios, uses edited copies of both, and, when the reference is present, flies with
//! `--engine swipl`. A tidy check keeps `env!("CARGO_MANIFEST_DIR")` out of non-test code.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

/// A scratch directory of its own, outside the checkout.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("vecsra-install-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The built binary copied alone into `dir/bin`, and an empty working directory `dir/work`.
fn installed(dir: &Path) -> (PathBuf, PathBuf) {
    let bin = dir.join("bin");
    let work = dir.join("work");
    std::fs::create_dir_all(&bin).unwrap();
    std::fs::create_dir_all(&work).unwrap();
    let exe = bin.join("vecsra-cli");
    std::fs::copy(common::workspace_bin("vecsra-cli"), &exe).unwrap();
    (exe, work)
}

/// Runs `exe args` in `cwd` with the vecsra variables cleared; a hang guard (10 minutes, far
/// beyond any of these commands) kills it and fails the test.
fn run_in(exe: &Path, cwd: &Path, args: &[&str]) -> Output {
    let mut cmd = Command::new(exe);
    cmd.args(args)
        .current_dir(cwd)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for (k, _) in std::env::vars_os() {
        if k.to_string_lossy().starts_with("VECSRA_") {
            cmd.env_remove(k);
        }
    }
    // A copy just written can be "busy" for a moment: another test thread may fork while the
    // copy's file is still open, and its child holds the descriptor until it execs.
    let mut tries = 0;
    let child = loop {
        match cmd.spawn() {
            Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy && tries < 100 => {
                tries += 1;
                std::thread::sleep(Duration::from_millis(20));
            }
            r => break r.expect("vecsra-cli starts"),
        }
    };
    let pid = child.id();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    let start = Instant::now();
    match rx.recv_timeout(Duration::from_secs(600)) {
        Ok(out) => out.expect("vecsra-cli runs"),
        Err(_) => {
            let _ = Command::new("kill").args(["-9", &pid.to_string()]).status();
            panic!(
                "hang guard: `vecsra-cli {}` still running after {:?}",
                args.join(" "),
                start.elapsed()
            );
        }
    }
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn the_installed_binary_needs_no_checkout() {
    let dir = scratch("main");
    let (exe, work) = installed(&dir);

    let out = run_in(&exe, &work, &["scenarios"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let list = text(&out.stdout);
    let names: Vec<&str> = list
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert_eq!(
        names,
        [
            "debris",
            "delivery",
            "inspection",
            "spraying",
            "trespassers"
        ],
        "{list}"
    );
    assert!(list.contains("deliver(package1, truck1)"), "{list}");

    // A flight, with its programs dumped: the kb files carry stable names.
    let out = run_in(
        &exe,
        &work,
        &[
            "run",
            "--scenario",
            "delivery",
            "--json",
            "--quiet",
            "--dump-programs",
            "dump",
        ],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: Value = serde_json::from_str(text(&out.stdout).trim()).unwrap();
    assert_eq!(v["end"], "complete");
    assert_eq!(v["success"], true);
    let actions: Vec<&str> = v["actions"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        actions.contains(&"pickup(package1)") && actions.last() == Some(&"land"),
        "{actions:?}"
    );
    let first = std::fs::read_to_string(work.join("dump/decision_0001.pl")).unwrap();
    assert!(
        first.contains("% ---- kb/agent.pl ----\n"),
        "{}",
        &first[..first.len().min(600)]
    );
    assert!(
        !first.contains("../") && !first.contains("/.."),
        "a path into the build tree leaked into the program"
    );

    let out = run_in(
        &exe,
        &work,
        &["explain", "--scenario", "delivery", "--step", "2"],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).starts_with("Decision 2 of delivery"),
        "{}",
        text(&out.stdout)
    );

    let out = run_in(&exe, &work, &["eval", "--runs", "1"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let table = text(&out.stdout);
    for t in [
        "inspection",
        "debris",
        "trespassers",
        "spraying",
        "delivery",
        "ablation Constraints",
    ] {
        assert!(table.contains(t), "no `{t}` in the eval table:\n{table}");
    }

    // An unknown name lists the bundled scenarios, every one of which runs (above).
    let out = run_in(&exe, &work, &["run", "--scenario", "deliveryy"]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("unknown scenario `deliveryy`") && err.contains("delivery, inspection"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn exported_copies_are_used_and_never_overwritten_silently() {
    let dir = scratch("export");
    let (exe, work) = installed(&dir);

    let out = run_in(&exe, &work, &["export-kb", "mykb"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(work.join("mykb/agent.pl").is_file() && work.join("mykb/nav.pl").is_file());
    let out = run_in(&exe, &work, &["export-kb", "mykb"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("--force"),
        "{}",
        text(&out.stderr)
    );
    let out = run_in(&exe, &work, &["export-kb", "mykb", "--force"]);
    assert!(out.status.success(), "{}", text(&out.stderr));

    // An edited copy is what runs: a syntax error is reported in the copy, at its line.
    let agent = work.join("mykb/agent.pl");
    let mut src = std::fs::read_to_string(&agent).unwrap();
    let lines = src.lines().count();
    src.push_str("broken(X :- .\n");
    std::fs::write(&agent, src).unwrap();
    let out = run_in(
        &exe,
        &work,
        &["run", "--scenario", "delivery", "--kb", "mykb"],
    );
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains(&format!("mykb/agent.pl:{}:", lines + 1)),
        "{err}"
    );

    let out = run_in(&exe, &work, &["export-scenarios", "sc"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        work.join("sc/city.toml").is_file() && work.join("sc/ablations/nav_crane.toml").is_file()
    );
    let m = work.join("sc/delivery.toml");
    let src = std::fs::read_to_string(&m)
        .unwrap()
        .replace("max_sim_s = 600.0", "max_sim_s = nan");
    std::fs::write(&m, src).unwrap();
    let out = run_in(&exe, &work, &["run", "--scenario", "sc/delivery.toml"]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("sc/delivery.toml:11:13: field `limits.max_sim_s`: must be a finite number"),
        "{err}"
    );
    let out = run_in(
        &exe,
        &work,
        &["eval", "--ablations-only", "--ablations", "sc/ablations"],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));

    // A file where the directory should be.
    std::fs::write(work.join("plain"), "x").unwrap();
    let out = run_in(&exe, &work, &["export-kb", "plain"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("plain: exists and is not a directory"),
        "{}",
        text(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_installed_binary_flies_on_the_reference() {
    let Some(r) = common::reference("the_installed_binary_flies_on_the_reference") else {
        return;
    };
    let dir = scratch("swipl");
    let (exe, work) = installed(&dir);
    let (swipl, lib) = (
        r.swipl.to_string_lossy().into_owned(),
        r.lib.to_string_lossy().into_owned(),
    );
    let out = run_in(
        &exe,
        &work,
        &[
            "run",
            "--scenario",
            "delivery",
            "--json",
            "--quiet",
            "--engine",
            "swipl",
            "--swipl",
            &swipl,
            "--scasp-lib",
            &lib,
            "--timeout-ms",
            "60000",
        ],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: Value = serde_json::from_str(text(&out.stdout).trim()).unwrap();
    assert_eq!(v["end"], "complete");
    assert_eq!(v["engine"], "swipl");
    let _ = std::fs::remove_dir_all(&dir);
}

/// No run-time lookup goes through the build tree: `env!("CARGO_MANIFEST_DIR")` appears in
/// non-test code nowhere (test modules start at `#[cfg(test)]`; `tests/` and `benches/` are
/// test code).
#[test]
fn no_build_tree_paths_in_library_or_binary_code() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut dirs = vec![root.join("src")];
    for c in std::fs::read_dir(root.join("crates")).unwrap() {
        dirs.push(c.unwrap().path().join("src"));
    }
    let mut bad = Vec::new();
    while let Some(d) = dirs.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let src = std::fs::read_to_string(&p).unwrap();
                let code = src.split("#[cfg(test)]").next().unwrap_or("");
                for (i, l) in code.lines().enumerate() {
                    if l.contains("CARGO_MANIFEST_DIR") && !l.trim_start().starts_with("//") {
                        bad.push(format!("{}:{}: {}", p.display(), i + 1, l.trim()));
                    }
                }
            }
        }
    }
    assert!(
        bad.is_empty(),
        "build-tree lookups in non-test code:\n{}",
        bad.join("\n")
    );
}
