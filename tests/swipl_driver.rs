//! The reference s(CASP) in the loop (`--engine swipl`): the SWI-Prolog driver
//! (`engines/swipl/vecsra_scasp_driver.pl`) against the real s(CASP) 1.1.4 library, every
//! bundled mission flown on it with the bundled engine's actions, every decision of those
//! missions replayed on both engines (`vecsra-cli replay`), and the errors a user sees when
//! swipl or the library is missing.
//!
//! They need `swipl` and the library's `prolog/` directory (`VECSRA_SCASP_LIB`, else the
//! vendored copy at `../shared/vendor/scasp/prolog`). Without them a test prints why and
//! passes, except under CI (`CI=true`), where it fails.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use common::{Reference, reference};
use serde_json::Value;

fn driver() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("engines/swipl/vecsra_scasp_driver.pl")
}

/// Sends `lines` to a fresh driver (with the library when `lib` is given) and returns its
/// responses, parsed, and its exit code.
fn exchange(swipl: &Path, lib: Option<&Path>, lines: &[&str]) -> (Vec<Value>, i32) {
    let mut cmd = Command::new(swipl);
    if let Some(lib) = lib {
        cmd.arg("-p").arg(format!("library={}", lib.display()));
    }
    let mut child = cmd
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

fn cli() -> PathBuf {
    common::workspace_bin("vecsra-cli")
}

/// `vecsra-cli ARGS` with the reference configured through the environment.
fn run_cli(r: &Reference, args: &[&str]) -> Output {
    Command::new(cli())
        .args(args)
        .env("VECSRA_SWIPL", &r.swipl)
        .env("VECSRA_SCASP_LIB", &r.lib)
        .output()
        .expect("vecsra-cli runs")
}

fn summary(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "no --json summary ({e}); stderr: {}",
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

#[test]
fn driver_speaks_the_protocol_and_survives_bad_lines() {
    let Some(swipl) = common::swipl() else {
        assert!(!common::in_ci(), "CI=true and swipl does not run");
        eprintln!("skipped: swipl not found (install swi-prolog-nox or set VECSRA_SWIPL)");
        return;
    };
    let (r, code) = exchange(
        &swipl,
        None,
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
    assert_eq!(r[1]["id"], Value::Null);
    assert_eq!(r[1]["error"]["kind"], "bad_request");
    assert_eq!(r[2]["error"]["kind"], "unknown_op");
    assert_eq!(r[3]["error"]["kind"], "bad_request");
    assert_eq!(r[4]["bye"], true);
}

#[test]
fn driver_answers_with_the_library_as_the_bundled_server_does() {
    let Some(r) = reference("driver_answers_with_the_library_as_the_bundled_server_does") else {
        return;
    };
    // dynamic facts, negation, classical negation, an even loop and a global constraint
    // (`:- t.` is a constraint in s(CASP), not a directive: it removes the models with t)
    let load = r#"{"id":1,"op":"load","text":"p(X) :- q(X), not r(X).\nr(b).\n-s(a).\n-s(c).\nt :- not u.\nu :- not t.\n:- t.\n","dynamic":["q/1"]}"#;
    let facts = r#"{"id":2,"op":"facts","replace":["q/1"],"text":"q(a). q(b)."}"#;
    let query = r#"{"id":3,"op":"query","query":"?- p(X), -s(X).","max_answers":0,"timeout_ms":20000,"model":true,"tree":"mid"}"#;
    let none = r#"{"id":4,"op":"query","query":"t","max_answers":0,"timeout_ms":20000}"#;
    let some = r#"{"id":5,"op":"query","query":"u","max_answers":0,"timeout_ms":20000}"#;
    let (resp, code) = exchange(&r.swipl, Some(&r.lib), &[load, facts, query, none, some]);
    assert_eq!(code, 0);
    assert_eq!(resp.len(), 5, "{resp:?}");
    assert_eq!(resp[0]["ok"], true, "{:?}", resp[0]);
    assert_eq!(resp[1]["facts"], 2, "{:?}", resp[1]);
    assert_eq!(resp[2]["status"], "complete", "{:?}", resp[2]);
    let answers = resp[2]["answers"].as_array().expect("answers");
    assert_eq!(answers.len(), 1, "only X = a: {answers:?}");
    let a = &answers[0];
    assert_eq!(a["text"]["X"], "a");
    // model items as the bundled server writes them
    let model = a["model"].as_array().expect("model");
    let has = |truth: Value, functor: &str| {
        model
            .iter()
            .any(|m| m["truth"] == truth && m["value"]["functor"] == functor)
    };
    assert!(has(Value::Bool(true), "p"), "{model:?}");
    assert!(has(Value::from("unlikely"), "r"), "not r(a): {model:?}");
    assert!(has(Value::Bool(false), "s"), "-s(a): {model:?}");
    // the compact tree: [text, marks, children], the query at the root
    let tree = &a["tree"];
    assert_eq!(tree[0], "query", "{tree}");
    let first = &tree[2][0];
    assert_eq!(first[0], "p(a)", "{tree}");
    let kids: Vec<&str> = first[2]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k[0].as_str().unwrap())
        .collect();
    assert_eq!(kids, ["q(a)", "not r(a)"], "{tree}");
    assert_eq!(resp[3]["answers"], Value::Array(vec![]), "{:?}", resp[3]);
    // `human`: the library's sentences from the program's #pred templates
    let load =
        r#"{"id":1,"op":"load","text":"p(X) :- q(X).\nq(7).\n#pred p(X) :: '@(X) is fine'.\n"}"#;
    let query = r#"{"id":2,"op":"query","query":"p(X)","tree":"mid","human":true}"#;
    let (h, _) = exchange(&r.swipl, Some(&r.lib), &[load, query]);
    let text = h[1]["answers"][0]["human"].as_str().unwrap_or_default();
    assert!(text.contains("7 is fine"), "{:?}", h[1]);
    assert_eq!(
        resp[4]["answers"].as_array().map(Vec::len),
        Some(1),
        "{:?}",
        resp[4]
    );
}

/// The missions the reference flies: the five bundled ones and every scenario file under
/// `tests/` (none today; `tests/scenarios/*.toml` when there are).
fn missions() -> Vec<String> {
    let mut v: Vec<String> = [
        "debris",
        "delivery",
        "inspection",
        "spraying",
        "trespassers",
    ]
    .map(String::from)
    .to_vec();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/scenarios");
    if let Ok(rd) = std::fs::read_dir(&dir) {
        let mut files: Vec<String> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .map(|p| p.display().to_string())
            .collect();
        files.sort();
        v.extend(files);
    }
    v
}

#[test]
fn every_mission_flies_on_the_reference_with_the_bundled_actions_and_every_decision_agrees() {
    let name =
        "every_mission_flies_on_the_reference_with_the_bundled_actions_and_every_decision_agrees";
    let Some(r) = reference(name) else {
        return;
    };
    let root = std::env::temp_dir().join(format!("vecsra-swipl-missions-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let mut total = 0;
    for m in missions() {
        let dump = root.join(m.replace('/', "_"));
        let dump_s = dump.display().to_string();
        let bundled = run_cli(
            &r,
            &[
                "run",
                "--scenario",
                &m,
                "--json",
                "--quiet",
                "--dump-programs",
                &dump_s,
            ],
        );
        let swipl = run_cli(
            &r,
            &[
                "run",
                "--scenario",
                &m,
                "--json",
                "--quiet",
                "--engine",
                "swipl",
            ],
        );
        let (b, s) = (summary(&bundled), summary(&swipl));
        assert_eq!(b["engine"], "bundled");
        assert_eq!(s["engine"], "swipl");
        assert!(
            b["actions"].as_array().is_some_and(|a| !a.is_empty()),
            "{m}: {b}"
        );
        assert_eq!(
            s["actions"], b["actions"],
            "{m}: the reference chose otherwise"
        );
        assert_eq!(s["success"], b["success"], "{m}");
        assert_eq!(swipl.status.code(), bundled.status.code(), "{m}");
        // every decision of the mission, answered by both engines from its dump
        let replay = run_cli(
            &r,
            &["replay", &dump_s, "--engines", "bundled,swipl", "--json"],
        );
        let rep: Value = serde_json::from_slice(&replay.stdout).unwrap_or_else(|e| {
            panic!(
                "{m}: replay gave no JSON ({e}): {}",
                String::from_utf8_lossy(&replay.stderr)
            )
        });
        let decisions = rep["decisions"].as_u64().unwrap();
        assert!(
            decisions as usize >= b["actions"].as_array().unwrap().len(),
            "{m}: {rep}"
        );
        let bad: Vec<&Value> = rep["per_decision"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|d| d["first_agrees"] != true)
            .collect();
        assert!(
            bad.is_empty(),
            "{m}: decisions where the engines disagree: {bad:?}"
        );
        assert_eq!(rep["disagreements"], 0, "{m}");
        assert_eq!(replay.status.code(), Some(0), "{m}");
        total += decisions;
    }
    eprintln!("replayed {total} decisions on both engines: 0 disagreements");
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn replay_reports_a_disagreement_and_exits_1() {
    let Some(r) = reference("replay_reports_a_disagreement_and_exits_1") else {
        return;
    };
    // A program on which the engines cannot disagree, compared with a `vecsra-scasp` that is
    // not an engine at all (a script that answers every request with an error): the replay
    // must report the failing engine as a disagreement.
    let dir = std::env::temp_dir().join(format!("vecsra-replay-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("decision_0001.pl"), "p(a).\np(b).\n?- p(X).\n").unwrap();
    let ok = run_cli(
        &r,
        &[
            "replay",
            &dir.display().to_string(),
            "--engines",
            "bundled,swipl",
            "--models",
            "2",
        ],
    );
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let text = String::from_utf8_lossy(&ok.stdout);
    assert!(text.contains("decision_0001.pl  agree"), "{text}");
    assert!(text.contains("X = a"), "{text}");
    let fake = dir.join("fake-engine.sh");
    std::fs::write(
        &fake,
        "#!/bin/sh\nwhile read -r line; do\n  id=$(printf '%s' \"$line\" | sed 's/.*\"id\":\\([0-9]*\\).*/\\1/')\n  echo \"{\\\"id\\\":$id,\\\"ok\\\":true,\\\"status\\\":\\\"complete\\\",\\\"answers\\\":[{\\\"text\\\":{\\\"X\\\":\\\"b\\\"}}]}\"\ndone\n",
    )
    .unwrap();
    make_executable(&fake);
    let engines = format!("bundled,{}", fake.display());
    let bad = run_cli(
        &r,
        &["replay", &dir.display().to_string(), "--engines", &engines],
    );
    let text = String::from_utf8_lossy(&bad.stdout);
    assert_eq!(bad.status.code(), Some(1), "{text}");
    assert!(
        text.contains("DISAGREE") && text.contains("1 disagreements"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn make_executable(p: &Path) {
    use std::os::unix::fs::PermissionsExt;
    let mut perm = std::fs::metadata(p).unwrap().permissions();
    perm.set_mode(0o755);
    std::fs::set_permissions(p, perm).unwrap();
}

#[test]
fn a_wrapper_script_that_adds_the_library_is_accepted() {
    let Some(r) = reference("a_wrapper_script_that_adds_the_library_is_accepted") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("vecsra-wrapper-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let script = dir.join("swipl-with-scasp");
    std::fs::write(
        &script,
        format!(
            "#!/bin/sh\nexec '{}' -p library='{}' \"$@\"\n",
            r.swipl.display(),
            r.lib.display()
        ),
    )
    .unwrap();
    make_executable(&script);
    let out = Command::new(cli())
        .args([
            "run",
            "--scenario",
            "delivery",
            "--json",
            "--quiet",
            "--engine",
            "swipl",
        ])
        .arg("--swipl")
        .arg(&script)
        .env_remove("VECSRA_SCASP_LIB")
        .env_remove("VECSRA_SWIPL")
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(summary(&out)["success"], true);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_missing_swipl_or_library_says_what_to_install_or_set_and_exits_2() {
    let cli = cli();
    let run = |envs: &[(&str, &str)], extra: &[&str]| {
        let mut c = Command::new(&cli);
        c.args(["run", "--scenario", "delivery", "--engine", "swipl"])
            .args(extra)
            .env_remove("VECSRA_SCASP_LIB")
            .env_remove("VECSRA_SWIPL");
        for (k, v) in envs {
            c.env(k, v);
        }
        let o = c.output().expect("vecsra-cli runs");
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let (code, err) = run(&[("VECSRA_SWIPL", "/nonexistent/swipl")], &[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("swi-prolog-nox") && err.contains("--swipl"),
        "{err}"
    );
    let (code, err) = run(&[], &["--swipl", "/nonexistent/swipl"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("/nonexistent/swipl"), "{err}");
    let (code, err) = run(&[("VECSRA_SCASP_LIB", "/nonexistent/scasp/prolog")], &[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("/nonexistent/scasp/prolog") && err.contains("scasp.pl"),
        "{err}"
    );
    // swipl without the library (where no scasp pack is installed): the library is named
    if let Some(swipl) = common::swipl() {
        let has_pack = Command::new(&swipl)
            .args(["-g", "(exists_source(library(scasp)) -> halt(0) ; halt(1))"])
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false);
        if !has_pack {
            let (code, err) = run(&[("VECSRA_SWIPL", swipl.to_str().unwrap())], &[]);
            assert_eq!(code, Some(2), "{err}");
            assert!(
                err.contains("VECSRA_SCASP_LIB") && err.contains("--scasp-lib"),
                "{err}"
            );
        }
    }
}

#[test]
fn eval_puts_both_engines_side_by_side_with_their_ratio() {
    let Some(r) = reference("eval_puts_both_engines_side_by_side_with_their_ratio") else {
        return;
    };
    // No simulated time passes while an engine thinks (`--reasoning-latency 0`): with the
    // default, each engine's own wall time moves the world, and whether the trespasser is
    // seen inside the zone from s3 or from s4 depends on how fast the engine is, not on
    // what the rules say.
    let out = run_cli(
        &r,
        &[
            "eval",
            "--runs",
            "1",
            "--engines",
            "bundled,swipl",
            "--reasoning-latency",
            "0",
            "--json",
        ],
    );
    let v = summary(&out);
    assert_eq!(out.status.code(), Some(0), "{v}");
    assert_eq!(v["engines"], serde_json::json!(["bundled", "swipl"]));
    let tasks = v["tasks"].as_array().expect("tasks");
    assert_eq!(tasks.len(), 5, "{v}");
    for t in tasks {
        let task = t["task"].as_str().unwrap();
        assert_eq!(t["actions_agree"], true, "{task}");
        for e in ["bundled", "swipl"] {
            let row = &t["by_engine"][e];
            assert_eq!(row["success_rate"], 1.0, "{task} {e}");
            assert!(
                row["reasoning_ms"]["p50"].as_f64().unwrap() > 0.0,
                "{task} {e}"
            );
            assert!(
                row["reasoning_ms_per_task"].as_f64().unwrap() > 0.0,
                "{task} {e}"
            );
        }
        // the top-level fields are the first engine's, as with one engine
        assert_eq!(t["reasoning_ms"], t["by_engine"]["bundled"]["reasoning_ms"]);
        let q = &t["ratios"]["swipl/bundled"];
        let want = t["by_engine"]["swipl"]["reasoning_ms_per_task"]
            .as_f64()
            .unwrap()
            / t["by_engine"]["bundled"]["reasoning_ms_per_task"]
                .as_f64()
                .unwrap();
        assert!(
            (q["per_task"].as_f64().unwrap() - want).abs() < 1e-6 * want,
            "{q}"
        );
    }
    assert!(
        v["ratios"]["swipl/bundled"]["per_task"].as_f64().unwrap() > 0.0,
        "{v}"
    );
}
