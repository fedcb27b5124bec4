//! `vecsra-cli report`: the HTML report of a recorded mission, rendered by a real browser
//! (headless Chromium: `chromium --headless --dump-dom`). Under CI=true a missing browser
//! fails the test; elsewhere it is skipped with a message.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{in_ci, workspace_bin};

fn cli(args: &[&str]) -> Output {
    Command::new(workspace_bin("vecsra-cli"))
        .args(args)
        .output()
        .expect("vecsra-cli runs")
}

/// The browser: `VECSRA_CHROMIUM`, else `chromium` on PATH, if it runs.
fn chromium() -> Option<PathBuf> {
    let c = std::env::var_os("VECSRA_CHROMIUM")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("chromium"));
    let ok = Command::new(&c)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if ok {
        return Some(c);
    }
    assert!(
        !in_ci(),
        "CI=true but no chromium runs (install Debian's chromium or set VECSRA_CHROMIUM)"
    );
    eprintln!("skipped: no chromium (install Debian's chromium or set VECSRA_CHROMIUM)");
    None
}

/// The DOM after the page's script ran.
fn dump_dom(browser: &Path, url: &str) -> String {
    // A profile of its own per call: the tests of this file run in parallel, and Chromium
    // refuses a profile another instance holds (its SingletonLock).
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let profile = std::env::temp_dir().join(format!("vecsra-chromium-{}-{n}", std::process::id()));
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--allow-file-access-from-files",
            &format!("--user-data-dir={}", profile.display()),
            "--virtual-time-budget=5000",
            "--dump-dom",
            url,
        ])
        .output()
        .expect("chromium runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn record(scenario: &str, dir: &Path) -> (PathBuf, serde_json::Value) {
    let mcap = dir.join(format!("{scenario}.mcap"));
    let out = cli(&[
        "run",
        "--scenario",
        scenario,
        "--quiet",
        "--json",
        "--mcap",
        mcap.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (mcap, serde_json::from_slice(&out.stdout).expect("summary"))
}

#[test]
fn the_report_shows_every_decision_and_a_click_opens_its_tree() {
    let Some(browser) = chromium() else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("vecsra-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for scenario in [
        "debris",
        "delivery",
        "inspection",
        "spraying",
        "trespassers",
    ] {
        let (mcap, summary) = record(scenario, &dir);
        let html = dir.join(format!("{scenario}.html"));
        let out = cli(&[
            "report",
            mcap.to_str().unwrap(),
            "-o",
            html.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = std::fs::read_to_string(&html).unwrap();
        // Self-contained: nothing is fetched.
        for needle in ["src=\"http", "href=\"http", "<link", "@import", "src=\"//"] {
            assert!(
                !text.contains(needle),
                "{scenario}: the report loads {needle}"
            );
        }
        // The same recording gives the same report.
        let again = dir.join(format!("{scenario}-again.html"));
        assert!(
            cli(&[
                "report",
                mcap.to_str().unwrap(),
                "-o",
                again.to_str().unwrap()
            ])
            .status
            .success()
        );
        assert_eq!(text, std::fs::read_to_string(&again).unwrap());

        let actions: Vec<String> = summary["actions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_str().unwrap().to_string())
            .collect();
        let k = actions.len().div_ceil(2);
        let url = format!("file://{}#click={k}", html.display());
        let dom = dump_dom(&browser, &url);
        assert!(dom.contains("id=\"map\""), "{scenario}: no map");
        assert!(dom.contains("id=\"path\""), "{scenario}: no flown path");
        for (i, a) in actions.iter().enumerate() {
            let shown = format!(
                "<code class=\"action\">{}</code>",
                a.replace('&', "&amp;")
                    .replace('<', "&lt;")
                    .replace('>', "&gt;")
            );
            assert!(
                dom.contains(&shown),
                "{scenario}: decision {} ({a}) missing",
                i + 1
            );
        }
        // The clicked decision is open, and its tree is there; the others stay folded.
        let li = dom
            .split(&format!("id=\"d{k}\""))
            .nth(1)
            .unwrap_or_else(|| panic!("{scenario}: no decision {k}"));
        let li = &li[..li.find("</li><li class=\"decision\"").unwrap_or(li.len())];
        assert!(
            li.contains("<details open"),
            "{scenario}: decision {k} did not open"
        );
        assert!(
            li.contains("class=\"just\""),
            "{scenario}: decision {k} shows no tree"
        );
        assert!(
            li.contains("choose_action("),
            "{scenario}: the tree lacks its root"
        );
        let open = dom.matches("<details open").count();
        assert_eq!(open, 1, "{scenario}: {open} decisions open after one click");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_recording_is_refused_with_its_name() {
    let dir = std::env::temp_dir().join(format!("vecsra-report-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.mcap");
    std::fs::write(&bad, b"\x89MCAP0\r\nnot really").unwrap();
    let out = cli(&[
        "report",
        bad.to_str().unwrap(),
        "-o",
        dir.join("x.html").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.mcap"));
    assert!(!dir.join("x.html").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sweep_report_gives_the_rates_and_links_every_failing_seed() {
    let dir = std::env::temp_dir().join(format!("vecsra-report-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let lines = dir.join("sweep.jsonl");
    // The drop-off under a no-fly zone: both seeds fail (infeasible, and the file does not
    // say it is), so both are listed.
    let out = cli(&[
        "sweep",
        "--scenario",
        "tests/challenges/unreachable_target.toml",
        "--seeds",
        "7..8",
        "--out",
        lines.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let html = dir.join("sweep.html");
    let out = cli(&[
        "report",
        lines.to_str().unwrap(),
        "-o",
        html.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&html).unwrap();
    let dom = match chromium() {
        Some(b) => dump_dom(&b, &format!("file://{}", html.display())),
        None => text.clone(),
    };
    for seed in [7, 8] {
        assert!(
            dom.contains(&format!("href=\"#seed-{seed}\"")),
            "seed {seed} not linked"
        );
        assert!(
            dom.contains(&format!("id=\"seed-{seed}\"")),
            "seed {seed} has no row"
        );
        assert!(
            dom.contains(&format!("--seed {seed}")),
            "seed {seed}: no command to fly it again"
        );
    }
    assert!(dom.contains("0.0%"), "the success rate of two failed runs");
    // A bad lines file is refused with its name.
    let bad = dir.join("bad.jsonl");
    std::fs::write(&bad, "{\"kind\":\"run\"}\n").unwrap();
    let out = cli(&[
        "report",
        bad.to_str().unwrap(),
        "-o",
        dir.join("b.html").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.jsonl"));
    let _ = std::fs::remove_dir_all(&dir);
}
