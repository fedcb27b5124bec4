//! The SWI-Prolog driver (`engines/swipl/vecsra_scasp_driver.pl`) speaks the engine's JSON-lines
//! protocol. These tests need `swipl` (`VECSRA_SWIPL` or `PATH`); without it they print why and
//! pass. Where the s(CASP) pack is missing they check the clear `scasp_missing` error; where it
//! is present they check real answers.

mod common;

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn swipl() -> Option<PathBuf> {
    let candidate = std::env::var_os("VECSRA_SWIPL")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("swipl"));
    let ok = Command::new(&candidate)
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    ok.then_some(candidate)
}

fn driver() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("engines/swipl/vecsra_scasp_driver.pl")
}

fn scasp_installed(swipl: &PathBuf) -> bool {
    Command::new(swipl)
        .arg(driver())
        .arg("--check")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// Sends `lines` to a fresh driver and returns its responses, parsed.
fn exchange(swipl: &PathBuf, lines: &[&str]) -> (Vec<serde_json::Value>, i32) {
    let mut child = Command::new(swipl)
        .arg(driver())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("swipl starts");
    {
        let mut stdin = child.stdin.take().expect("stdin");
        for l in lines {
            writeln!(stdin, "{l}").expect("write request");
        }
    }
    let out = child.wait_with_output().expect("driver exits");
    let text = String::from_utf8(out.stdout).expect("utf-8 output");
    let responses = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("bad JSON line {l:?}: {e}")))
        .collect();
    (responses, out.status.code().unwrap_or(-1))
}

#[test]
fn driver_speaks_the_protocol_and_survives_bad_lines() {
    let Some(swipl) = swipl() else {
        eprintln!("skipped: swipl not found (install swi-prolog-nox or set VECSRA_SWIPL)");
        return;
    };
    let (r, code) = exchange(
        &swipl,
        &[
            r#"{"id":1,"op":"ping"}"#,
            "this is not json",
            r#"{"id":2,"op":"frobnicate"}"#,
            r#"{"id":3}"#,
            r#"{"id":4,"op":"shutdown"}"#,
            r#"{"id":5,"op":"ping"}"#,
        ],
    );
    assert_eq!(code, 0, "shutdown exits 0");
    assert_eq!(r.len(), 5, "one response per line up to shutdown: {r:?}");
    assert_eq!(r[0]["id"], 1);
    assert_eq!(r[0]["ok"], true);
    assert_eq!(r[0]["pong"], true);
    assert_eq!(r[1]["id"], serde_json::Value::Null);
    assert_eq!(r[1]["error"]["kind"], "bad_request");
    assert_eq!(r[2]["error"]["kind"], "unknown_op");
    assert_eq!(r[3]["error"]["kind"], "bad_request");
    assert_eq!(r[4]["bye"], true);
}

#[test]
fn driver_loads_and_queries_or_reports_missing_pack() {
    let Some(swipl) = swipl() else {
        eprintln!("skipped: swipl not found (install swi-prolog-nox or set VECSRA_SWIPL)");
        return;
    };
    let load =
        r#"{"id":1,"op":"load","text":"p(X) :- q(X), not r(X).\nr(b).\n","dynamic":["q/1"]}"#;
    let facts = r#"{"id":2,"op":"facts","replace":["q/1"],"text":"q(a). q(b)."}"#;
    let query = r#"{"id":3,"op":"query","query":"?- p(X).","max_answers":0,"timeout_ms":5000}"#;
    let (r, _) = exchange(&swipl, &[load, facts, query]);
    assert_eq!(r.len(), 3, "{r:?}");
    if !scasp_installed(&swipl) {
        eprintln!("library(scasp) is not installed: checking the clear error only");
        for resp in &r {
            assert_eq!(resp["ok"], false);
            assert_eq!(resp["error"]["kind"], "scasp_missing");
            let msg = resp["error"]["message"].as_str().unwrap_or_default();
            assert!(msg.contains("pack install scasp"), "{msg}");
        }
        return;
    }
    assert_eq!(r[0]["ok"], true, "{:?}", r[0]);
    assert_eq!(r[1]["facts"], 2, "{:?}", r[1]);
    assert_eq!(r[2]["status"], "complete", "{:?}", r[2]);
    let answers = r[2]["answers"].as_array().expect("answers");
    assert_eq!(answers.len(), 1, "{answers:?}");
    assert_eq!(answers[0]["text"]["X"], "a");
}

#[test]
fn mission_with_engine_swipl_flies_or_reports_missing_pack() {
    let Some(swipl) = swipl() else {
        eprintln!("skipped: swipl not found (install swi-prolog-nox or set VECSRA_SWIPL)");
        return;
    };
    let cli = common::workspace_bin("vecsra-cli");
    let run = |engine: &str| {
        Command::new(&cli)
            .args([
                "run",
                "--scenario",
                "delivery",
                "--json",
                "--quiet",
                "--engine",
                engine,
            ])
            .env("VECSRA_SWIPL", &swipl)
            .output()
            .expect("vecsra-cli runs")
    };
    let out = run("swipl");
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !scasp_installed(&swipl) {
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        assert!(stderr.contains("scasp_missing"), "{stderr}");
        assert!(stderr.contains("pack install scasp"), "{stderr}");
        return;
    }
    // With the pack: the same decisions as the bundled engine.
    let bundled = run("bundled");
    let actions = |o: &std::process::Output| -> serde_json::Value {
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("--json summary");
        v["actions"].clone()
    };
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert_eq!(actions(&out), actions(&bundled));
}

#[test]
fn engine_swipl_names_a_missing_swipl() {
    let cli = common::workspace_bin("vecsra-cli");
    let out = Command::new(&cli)
        .args(["run", "--scenario", "delivery", "--engine", "swipl"])
        .env("VECSRA_SWIPL", "/nonexistent/swipl")
        .output()
        .expect("vecsra-cli runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("VECSRA_SWIPL"), "{stderr}");
}
