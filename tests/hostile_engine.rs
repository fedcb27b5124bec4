//! Hostile engines (issue 20, docs/reliability.md §2.5): `vecsra-cli run --scenario delivery
//! --engine FAKE --json --timeout-ms 1000` against the fake engine of `tests/bin/fake_engine.rs`,
//! which takes off and then answers every query with one kind of hostile reply: 100,000-deep
//! nesting, an endless line, an endless stderr stream with no reply, bytes that are not
//! UTF-8, a line that is not JSON, a refusal of every query, silence, and (over TCP) one
//! byte a second or a 100,000-deep reply. One more run puts `--max-reply-bytes` below the
//! real engine's replies.
//!
//! Each run must end cleanly: no signal, exit 1, the `--json` summary with `engine_failed`
//! and a message naming the fault, the failed decisions held a safe state (the airborne drone
//! hovered), the restart budget was spent, and the peak RSS of `vecsra-cli` (VmHWM, read from
//! /proc while it runs) stayed under [`RSS_BOUND_KIB`]. The only time bound is a hang guard
//! far above the deadlines.

mod common;

use std::io::{BufRead, BufReader, Read};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

const FAKE: &str = env!("CARGO_BIN_EXE_vecsra-fake-engine");

/// Peak RSS allowed to `vecsra-cli` under any hostile engine: the 64 MiB reply bound plus
/// 64 MiB for the agent, the sim and the knowledge base (a mission alone peaks near 20 MiB).
const RSS_BOUND_KIB: u64 = 128 << 10;

/// Hang guard: a run that takes longer has hung (the deadlines are seconds).
const HANG_GUARD: Duration = Duration::from_secs(240);

struct Outcome {
    code: Option<i32>,
    json: Value,
    stderr: String,
    peak_kib: u64,
}

fn vm_hwm_kib(pid: u32) -> Option<u64> {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let l = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    l.split_whitespace().nth(1)?.parse().ok()
}

/// Runs `vecsra-cli` to its end, polling its peak RSS.
fn run_cli(args: &[&str], envs: &[(&str, String)]) -> Outcome {
    let mut cmd = Command::new(common::workspace_bin("vecsra-cli"));
    cmd.args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for (k, v) in envs {
        cmd.env(k, v);
    }
    let mut child = cmd.spawn().expect("vecsra-cli starts");
    let pid = child.id();
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let err = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        String::from_utf8_lossy(&s).into_owned()
    });
    let t0 = Instant::now();
    let mut peak = 0;
    let status = loop {
        if let Some(k) = vm_hwm_kib(pid) {
            peak = peak.max(k);
        }
        match child.try_wait().expect("wait") {
            Some(s) => break s,
            None if t0.elapsed() > HANG_GUARD => {
                let _ = child.kill();
                let _ = child.wait();
                panic!("vecsra-cli {args:?} hung: {}", err.join().unwrap());
            }
            None => std::thread::sleep(Duration::from_millis(20)),
        }
    };
    use std::os::unix::process::ExitStatusExt;
    let stderr = err.join().unwrap();
    assert_eq!(status.signal(), None, "killed by a signal: {stderr}");
    let stdout = out.join().unwrap();
    let json = serde_json::from_str(stdout.trim())
        .unwrap_or_else(|e| panic!("no JSON summary ({e}): {stdout}\nstderr: {stderr}"));
    Outcome {
        code: status.code(),
        json,
        stderr,
        peak_kib: peak,
    }
}

/// A scratch file path for the fake engine's state, unique per test.
fn state_file(test: &str) -> PathBuf {
    let p = std::env::temp_dir().join(format!(
        "vecsra-hostile-{test}-{}.state",
        std::process::id()
    ));
    let _ = std::fs::remove_file(&p);
    p
}

/// `run --scenario delivery --engine ENGINE --json --timeout-ms 1000`, plus `extra`.
fn fly(engine: &str, extra: &[&str], envs: &[(&str, String)]) -> Outcome {
    let mut args = vec![
        "run",
        "--scenario",
        "delivery",
        "--engine",
        engine,
        "--json",
        "--timeout-ms",
        "1000",
    ];
    args.extend_from_slice(extra);
    run_cli(&args, envs)
}

/// Runs the pipe fake engine in `mode`.
fn fly_fake(mode: &str) -> Outcome {
    let state = state_file(mode);
    let o = fly(
        FAKE,
        &[],
        &[
            ("VECSRA_FAKE_MODE", mode.to_string()),
            ("VECSRA_FAKE_STATE", state.display().to_string()),
        ],
    );
    let _ = std::fs::remove_file(&state);
    o
}

/// The clean end every hostile engine must get: exit 1, `engine_failed` naming `fault`, each
/// failed decision a safe hold, the restart budget spent, bounded memory.
fn assert_clean_end(o: &Outcome, fault: &str) {
    let j = &o.json;
    assert_eq!(o.code, Some(1), "{}\n{}", j, o.stderr);
    assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
    assert_eq!(j["success"], false, "{j}");
    assert_eq!(j["end"], "engine_failed", "{j}");
    let detail = j["end_detail"].as_str().unwrap_or("");
    assert!(detail.contains(fault), "`{fault}` not in: {detail}");
    let trace = j["trace"].as_array().expect("a trace");
    assert_eq!(trace[0]["action"], "takeoff(100)", "{j}");
    let failures: Vec<&Value> = trace
        .iter()
        .filter(|t| t["result"] == "engine_failure")
        .collect();
    // three restarts (the default budget), then the failure that ends the mission
    assert_eq!(failures.len(), 4, "{j}");
    for f in &failures {
        let r = f["reason"].as_str().unwrap_or("");
        assert!(r.contains(fault), "`{fault}` not in the reason: {f}");
    }
    assert_eq!(j["engine_restarts"], 4, "{j}");
    // every failed decision of the airborne drone held a safe state: one hover each
    let actions: Vec<&str> = j["actions"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert_eq!(actions.len(), 5, "{actions:?}");
    assert!(
        actions[1..].iter().all(|a| a.starts_with("hover(")),
        "{actions:?}"
    );
    eprintln!("`{fault}`: peak RSS {} KiB", o.peak_kib);
    assert!(
        o.peak_kib > 0 && o.peak_kib < RSS_BOUND_KIB,
        "peak RSS {} KiB (bound {} KiB)",
        o.peak_kib,
        RSS_BOUND_KIB
    );
}

#[test]
fn a_reply_nested_100000_deep_is_refused() {
    let o = fly_fake("deep");
    assert_clean_end(&o, "nested deeper than 1000 levels");
}

#[test]
fn an_endless_reply_line_is_cut_at_the_bound() {
    let o = fly_fake("endless-line");
    assert_clean_end(&o, "a reply line longer than 67108864 bytes");
}

#[test]
fn an_endless_stderr_stream_is_drained_in_bounded_memory() {
    let o = fly_fake("endless-stderr");
    // no reply: the deadline is --timeout-ms plus the 3 s grace
    assert_clean_end(&o, "did not answer `query` within 4000 ms");
}

#[test]
fn a_reply_that_is_not_utf8_is_a_bad_reply_not_a_death() {
    let o = fly_fake("not-utf8");
    assert_clean_end(&o, "not UTF-8");
    assert!(!o.json["end_detail"].as_str().unwrap().contains("died"));
}

#[test]
fn a_garbage_line_is_refused() {
    let o = fly_fake("garbage");
    assert_clean_end(&o, "not protocol JSON");
    assert!(
        o.json["end_detail"]
            .as_str()
            .unwrap()
            .contains("this is not a reply")
    );
}

#[test]
fn a_refused_query_mid_mission_is_held_like_a_failure() {
    let o = fly_fake("reject");
    assert_clean_end(&o, "the engine rejected `query`: hostile: no query today");
}

#[test]
fn silence_past_the_deadline_is_a_timeout_derived_from_timeout_ms() {
    let o = fly_fake("silent");
    assert_clean_end(&o, "did not answer `query` within 4000 ms");
}

#[test]
fn an_engine_that_crashes_mid_mission_is_restarted_and_the_mission_goes_on() {
    // The real engine behind a proxy that exits at the third query of its first life: the
    // decision is a safe hold, the engine is restarted with its programs, and the mission
    // ends as it would have.
    let state = state_file("crash-at");
    let o = fly(
        FAKE,
        &["--quiet"],
        &[
            ("VECSRA_FAKE_MODE", "crash-at=3".to_string()),
            ("VECSRA_FAKE_STATE", state.display().to_string()),
            (
                "VECSRA_FAKE_REAL",
                common::workspace_bin("vecsra-scasp").display().to_string(),
            ),
        ],
    );
    let _ = std::fs::remove_file(&state);
    let j = &o.json;
    assert_eq!(o.code, Some(0), "{j}\n{}", o.stderr);
    assert_eq!(j["success"], true, "{j}");
    assert_eq!(j["engine_restarts"], 1, "{j}");
    let trace = j["trace"].as_array().unwrap();
    assert_eq!(trace[2]["result"], "engine_failure", "{trace:?}");
    assert!(trace.len() > 3, "the mission went on after the restart");
    // The safe-state hold while the engine restarted is part of the flown actions.
    let a: Vec<&str> = j["actions"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(a.iter().any(|x| x.starts_with("hover(")), "{a:?}");
    // The same mission as without the crash, but for that hold.
    let clean = run_cli(&["run", "--scenario", "delivery", "--json", "--quiet"], &[]);
    let mut flown = a.clone();
    if let Some(i) = flown.iter().position(|x| x.starts_with("hover(")) {
        flown.remove(i);
    }
    let expected: Vec<&str> = clean.json["actions"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert_eq!(flown, expected);
}

#[test]
fn a_hostile_reply_to_the_first_load_ends_the_run_before_take_off() {
    // Nothing has flown yet: the engine is restarted within the budget, then the run ends
    // with exit 1 and its summary (`engine_failed`, no decision, no action: the drone is
    // still where it started).
    let o = fly_fake("deep-load");
    let j = &o.json;
    assert_eq!(o.code, Some(1), "{j}\n{}", o.stderr);
    assert_eq!(j["end"], "engine_failed", "{j}");
    assert_eq!(j["decisions"], 0, "{j}");
    assert_eq!(j["actions"].as_array().map(Vec::len), Some(0), "{j}");
    let detail = j["end_detail"].as_str().unwrap_or_default();
    assert!(
        detail.contains("bad reply to `load`") && detail.contains("nested deeper than 1000 levels"),
        "{j}"
    );
    assert!(
        o.stderr.contains("loading the knowledge base"),
        "{}",
        o.stderr
    );
    assert!(!o.stderr.contains("panicked"), "{}", o.stderr);
    assert!(o.peak_kib < 128 * 1024, "peak RSS {} KiB", o.peak_kib);
}

/// The fake engine serving TCP in `mode`, and its address.
struct FakeServer {
    child: Child,
    url: String,
}

impl FakeServer {
    fn start(mode: &str) -> FakeServer {
        let mut child = Command::new(FAKE)
            .arg("--listen")
            .env("VECSRA_FAKE_MODE", mode)
            .stdout(Stdio::piped())
            .spawn()
            .expect("the fake server starts");
        let mut l = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut l)
            .unwrap();
        let addr = l.trim().strip_prefix("listening on ").expect("an address");
        FakeServer {
            url: format!("tcp://{addr}"),
            child,
        }
    }
}

impl Drop for FakeServer {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[test]
fn a_tcp_server_trickling_one_byte_a_second_meets_the_absolute_deadline() {
    let srv = FakeServer::start("trickle");
    let o = fly(&srv.url, &[], &[]);
    assert_clean_end(&o, "did not answer `query` within 4000 ms");
}

#[test]
fn a_tcp_server_nesting_100000_deep_is_refused() {
    let srv = FakeServer::start("deep");
    let o = fly(&srv.url, &[], &[]);
    assert_clean_end(&o, "nested deeper than 1000 levels");
}

#[test]
fn the_reply_bound_is_a_flag_and_holds_against_the_real_engine() {
    // The bundled engine's decisions carry justification trees of a few kilobytes: under a
    // 2 KiB bound the first decision already fails, and the run ends as for a hostile engine.
    let o = run_cli(
        &[
            "run",
            "--scenario",
            "delivery",
            "--json",
            "--max-reply-bytes",
            "2048",
        ],
        &[],
    );
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert_eq!(o.json["end"], "engine_failed", "{}", o.json);
    let detail = o.json["end_detail"].as_str().unwrap_or("");
    assert!(detail.contains("longer than 2048 bytes"), "{detail}");
}

#[test]
fn reply_bounds_out_of_range_are_refused_before_flying() {
    for (flag, value, want) in [
        (
            "--max-reply-depth",
            "3",
            "--max-reply-depth must be between",
        ),
        (
            "--max-reply-depth",
            "1000000",
            "--max-reply-depth must be between",
        ),
        (
            "--max-reply-bytes",
            "10",
            "--max-reply-bytes must be between",
        ),
        (
            "--load-timeout-ms",
            "0",
            "--load-timeout-ms must be at least",
        ),
    ] {
        let out = Command::new(common::workspace_bin("vecsra-cli"))
            .args(["run", "--scenario", "delivery", flag, value])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{flag} {value}: {err}");
        assert!(err.contains(want), "{flag} {value}: {err}");
    }
}
