//! Protocol tests of `vecsra-scasp --server` (docs/scasp-engine.md §5.6, §6.6; issue 4): the
//! rustdoc example exchange replayed, every conformance program answered through the
//! server equal to the CLI's `--json`, fact swaps between queries, timeouts and cancel,
//! malformed input (the process survives), a 1 MB program and 10,000 queries in a row.
//!
//! Every test talks to a real child process over pipes. Timing is never asserted beyond
//! generous "it came back at all" bounds; speed is measured by `benches/server.rs`.

mod common;

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_vecsra-scasp");
/// Upper bound for any single response (a hung server fails the test instead of hanging it).
const WAIT: Duration = Duration::from_secs(120);

struct Server {
    child: Child,
    stdin: Option<ChildStdin>,
    lines: Receiver<String>,
}

impl Server {
    fn start() -> Server {
        let mut child = common::spawn_server(BIN, &[]);
        let stdin = child.stdin.take();
        let stdout = child.stdout.take().expect("stdout");
        let (tx, rx) = channel();
        std::thread::spawn(move || {
            for l in BufReader::new(stdout).lines() {
                let Ok(l) = l else { break };
                if tx.send(l).is_err() {
                    break;
                }
            }
        });
        Server {
            child,
            stdin,
            lines: rx,
        }
    }

    fn send_raw(&mut self, bytes: &[u8]) {
        let w = self.stdin.as_mut().expect("stdin open");
        w.write_all(bytes).expect("write request");
        w.flush().expect("flush");
    }

    fn send(&mut self, v: &Value) {
        let mut s = v.to_string();
        s.push('\n');
        self.send_raw(s.as_bytes());
    }

    fn recv(&self) -> Value {
        let l = match self.lines.recv_timeout(WAIT) {
            Ok(l) => l,
            Err(RecvTimeoutError::Timeout) => panic!("no response within {WAIT:?}"),
            Err(RecvTimeoutError::Disconnected) => panic!("server closed stdout (crashed?)"),
        };
        serde_json::from_str(&l).unwrap_or_else(|e| panic!("response is not JSON ({e}): {l}"))
    }

    fn call(&mut self, v: Value) -> Value {
        self.send(&v);
        let r = self.recv();
        assert_eq!(r["id"], v["id"], "response id for {v}: {r}");
        r
    }

    fn shutdown(mut self) {
        let r = self.call(json!({"id":"bye","op":"shutdown"}));
        assert_eq!(r["ok"], true);
        drop(self.stdin.take());
        let status = self.child.wait().expect("wait");
        assert!(status.success(), "server exit status {status}");
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}

/// Zeroes the values that depend on time or the machine.
fn normalize(v: &mut Value) {
    match v {
        Value::Object(m) => {
            for (k, x) in m.iter_mut() {
                if matches!(
                    k.as_str(),
                    "ms" | "solve_ms" | "compile_ms" | "uptime_ms" | "rss_kb" | "peak_rss_kb"
                ) {
                    *x = json!(0);
                } else {
                    normalize(x);
                }
            }
        }
        Value::Array(a) => a.iter_mut().for_each(normalize),
        _ => {}
    }
}

#[test]
fn rustdoc_example_exchange_replays() {
    replay(include_str!("../src/server/mod.rs"), "//! ", 15);
}

/// The example exchange of the protocol's document replays too.
#[test]
fn docs_protocol_exchange_replays() {
    replay(include_str!("../../../docs/protocol.md"), "", 8);
}

/// Replays the exchange documented in `doc` (lines `→ REQUEST` and `← RESPONSE` after
/// `prefix`) against a fresh server: at least `min_steps` requests, each answered as
/// documented up to the timing and machine values, the last one `shutdown`.
fn replay(doc: &str, prefix: &str, min_steps: usize) {
    let mut steps = Vec::new();
    for l in doc.lines() {
        let Some(l) = l.strip_prefix(prefix) else {
            continue;
        };
        if let Some(r) = l.strip_prefix("→ ") {
            steps.push((r.to_string(), None));
        } else if let Some(a) = l.strip_prefix("← ") {
            let last = steps.last_mut().expect("a response follows a request");
            last.1 = Some(a.to_string());
        }
    }
    assert!(
        steps.len() >= min_steps,
        "the example exchange has {} steps",
        steps.len()
    );
    let mut s = Server::start();
    for (req, resp) in &steps {
        let resp = resp
            .as_ref()
            .unwrap_or_else(|| panic!("no response documented for {req}"));
        s.send_raw(format!("{req}\n").as_bytes());
        let mut got = s.recv();
        let mut want: Value = serde_json::from_str(resp).expect("documented response is JSON");
        normalize(&mut got);
        normalize(&mut want);
        assert_eq!(got, want, "request {req}");
    }
    // the last documented request is `shutdown`: the process exits by itself
    drop(s.stdin.take());
    let st = s.child.wait().expect("wait");
    assert!(st.success());
}

// ------------------------------------------------------------------------- conformance

fn conformance_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/conformance")
}

fn programs() -> Vec<PathBuf> {
    let root = conformance_dir();
    let mut out = Vec::new();
    for sub in ["", "clpq", "terms", "random"] {
        let d = root.join(sub);
        let Ok(rd) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut v: Vec<PathBuf> = rd
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "pl"))
            .collect();
        v.sort();
        out.extend(v);
    }
    out
}

struct Args {
    answers: u64,
    forall: Option<String>,
    human: bool,
}

fn program_args(text: &str) -> Args {
    let line = text.lines().next().unwrap_or("");
    let mut a = Args {
        answers: 1,
        forall: None,
        human: false,
    };
    for w in line
        .strip_prefix("%! args:")
        .unwrap_or("")
        .split_whitespace()
    {
        if let Some(n) = w.strip_prefix("-s").or_else(|| w.strip_prefix("-n")) {
            a.answers = n.parse().unwrap_or(1);
        } else if let Some(f) = w.strip_prefix("--forall=") {
            a.forall = Some(f.to_string());
        } else if w == "--human" {
            a.human = true;
        }
    }
    a
}

/// The server's protocol encoding turned back into the CLI's `--json` one (integers are
/// rationals with denominator 1 there).
fn to_cli_ints(v: &Value) -> Value {
    match v {
        Value::Array(a) => Value::Array(a.iter().map(to_cli_ints).collect()),
        // the protocol writes integers beyond ±2^53 exactly, as strings; `--json` (like the
        // oracle) as the nearest double
        Value::Object(m) if m.get("type") == Some(&json!("int")) => {
            let n = match &m["value"] {
                Value::String(s) => json!(s.parse::<f64>().expect("integer string")),
                v => v.clone(),
            };
            json!({"type":"rational","numerator":n,"denominator":1})
        }
        // the protocol writes non-finite floats as "inf"/"-inf"/"nan"; `--json` as null
        Value::Object(m) if m.get("type") == Some(&json!("number")) && m["value"].is_string() => {
            json!({"type":"number","value":null})
        }
        Value::Object(m) => {
            Value::Object(m.iter().map(|(k, x)| (k.clone(), to_cli_ints(x))).collect())
        }
        x => x.clone(),
    }
}

const STEP_CAP: u64 = 200_000;

#[test]
fn every_conformance_program_matches_the_cli_json() {
    let progs = programs();
    assert!(
        progs.len() >= 40,
        "conformance programs found: {}",
        progs.len()
    );
    let mut s = Server::start();
    let mut compared = 0;
    let mut answers_compared = 0;
    let mut failures = Vec::new();
    for (i, p) in progs.iter().enumerate() {
        let text = std::fs::read_to_string(p).expect("read program");
        let a = program_args(&text);
        let dir = p.parent().expect("dir");
        let file = p.file_name().expect("name").to_string_lossy().to_string();
        let mut cmd = Command::new(BIN);
        cmd.current_dir(dir).arg(format!("-s{}", a.answers)).args([
            "--tree",
            "--json=-",
            "--width=0",
        ]);
        cmd.arg(format!("--max-steps={STEP_CAP}"));
        if let Some(f) = &a.forall {
            cmd.arg(format!("--forall={f}"));
        }
        cmd.arg(&file).stdin(Stdio::null());
        let out = cmd.output().expect("run the CLI");
        let cli: Option<Value> = serde_json::from_slice(&out.stdout).ok();

        // loaded as text named like the file, as the CLI (run in the file's folder) names it
        let id = format!("load{i}");
        let load = s.call(json!({"id":id,"op":"load","name":file,"text":text}));
        let name = p
            .strip_prefix(conformance_dir())
            .unwrap_or(p)
            .display()
            .to_string();
        if load["ok"] != true {
            // the CLI must have refused it too
            if out.status.success() && cli.is_some() {
                failures.push(format!(
                    "{name}: server load failed but the CLI answered: {load}"
                ));
            }
            continue;
        }
        let mut q = json!({"id":format!("q{i}"),"op":"query","name":file,"max_answers":a.answers,"tree":"mid","max_steps":STEP_CAP,"human":a.human});
        if let Some(f) = &a.forall {
            q["forall"] = json!(f);
        }
        let r = s.call(q);
        let Some(cli) = cli else {
            if r["ok"] == true && !r["answers"].as_array().is_some_and(|x| x.is_empty()) {
                failures.push(format!(
                    "{name}: CLI printed no JSON (exit {}), server answered {r}",
                    out.status
                ));
            }
            continue;
        };
        if r["ok"] != true {
            failures.push(format!("{name}: server error {r}"));
            continue;
        }
        let sa = r["answers"].as_array().cloned().unwrap_or_default();
        let ca = cli["answers"].as_array().cloned().unwrap_or_default();
        if sa.len() != ca.len() {
            failures.push(format!(
                "{name}: {} answers through the server, {} from the CLI",
                sa.len(),
                ca.len()
            ));
            continue;
        }
        for (k, (x, y)) in sa.iter().zip(&ca).enumerate() {
            let bindings: serde_json::Map<String, Value> = x["bindings"]
                .as_object()
                .map(|m| {
                    m.iter()
                        .map(|(n, t)| (n.clone(), json!({"truth":true,"value":to_cli_ints(t)})))
                        .collect()
                })
                .unwrap_or_default();
            let parts = [
                ("bindings", Value::Object(bindings), y["bindings"].clone()),
                ("model", to_cli_ints(&x["model"]), y["model"].clone()),
                ("tree", to_cli_ints(&x["tree"]), y["tree"].clone()),
                (
                    "constraints",
                    to_cli_ints(&x["constraints"]),
                    y["constraints"].clone(),
                ),
            ];
            for (what, got, want) in parts {
                if got != want {
                    let short = |v: &Value| v.to_string().chars().take(400).collect::<String>();
                    failures.push(format!(
                        "{name}: answer {}: {what} differs:\n  server {}\n  cli    {}",
                        k + 1,
                        short(&got),
                        short(&want)
                    ));
                }
            }
            answers_compared += 1;
        }
        compared += 1;
    }
    s.shutdown();
    eprintln!("compared {compared} programs, {answers_compared} answers");
    assert!(
        failures.is_empty(),
        "{} differences:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(compared >= 40, "only {compared} programs were compared");
}

// --------------------------------------------------------------------------- behaviour

const KB: &str = "\
pos(0).
goal(3).
obstacle(none).
step(right) :- pos(X), goal(G), X < G, not blocked(right).
step(stay) :- pos(X), goal(X).
step(wait) :- blocked(right).
blocked(D) :- obstacle(D), D \\= none.
";

fn answers_of(r: &Value, var: &str) -> Vec<String> {
    assert_eq!(r["ok"], true, "{r}");
    r["answers"]
        .as_array()
        .expect("answers")
        .iter()
        .map(|a| a["text"][var].as_str().unwrap_or("?").to_string())
        .collect()
}

#[test]
fn fact_swaps_between_queries() {
    let mut s = Server::start();
    let r = s.call(json!({"id":1,"op":"load","text":KB,"dynamic":["pos/1","obstacle/1"]}));
    assert_eq!(r["ok"], true, "{r}");
    assert_eq!(r["version"], 0);
    let q = |id: u64| json!({"id":id,"op":"query","query":"step(A)","max_answers":0});
    assert_eq!(answers_of(&s.call(q(2)), "A"), ["right"]);
    let mut version = 0;
    for (i, x) in (0..=4).enumerate() {
        let r = s
            .call(json!({"id":100+i,"op":"facts","replace":["pos/1"],"text":format!("pos({x}).")}));
        version += 1;
        assert_eq!(r["version"], version, "{r}");
        assert_eq!(r["facts"], 1);
        let r = s.call(q(200 + i as u64));
        assert_eq!(r["version"], version);
        let want: Vec<&str> = match x {
            0..=2 => vec!["right"],
            3 => vec!["stay"],
            _ => vec![],
        };
        assert_eq!(answers_of(&r, "A"), want, "pos({x})");
    }
    // add and remove
    let r = s.call(json!({"id":300,"op":"facts","replace":["pos/1"],"text":"pos(1).","add":"obstacle(right)."}));
    assert_eq!(r["ok"], true, "{r}");
    assert_eq!(answers_of(&s.call(q(301)), "A"), ["wait"]);
    let r = s.call(json!({"id":302,"op":"facts","remove":"obstacle(right)."}));
    assert_eq!(r["ok"], true, "{r}");
    assert_eq!(answers_of(&s.call(q(303)), "A"), ["right"]);
    // an empty table
    s.call(json!({"id":304,"op":"facts","replace":["pos/1"],"text":""}));
    assert_eq!(answers_of(&s.call(q(305)), "A"), Vec::<String>::new());
    let v_before = s.call(json!({"id":306,"op":"stats"}))["programs"][0]["version"].clone();
    // refused changes leave everything as it was
    for (id, bad) in [
        (307, json!({"replace":["goal/1"],"text":"goal(1)."})),
        (308, json!({"replace":["pos/1"],"text":"pos(1"})),
        (
            309,
            json!({"replace":["pos/1"],"text":"pos(X) :- goal(X)."}),
        ),
        (310, json!({"replace":["pos/1"],"text":"obstacle(left)."})),
        (311, json!({"replace":["pos"]})),
        (312, json!({"name":"nope","replace":["pos/1"],"text":""})),
    ] {
        let mut req = bad.clone();
        req["id"] = json!(id);
        req["op"] = json!("facts");
        let r = s.call(req);
        assert_eq!(r["ok"], false, "{bad} was accepted: {r}");
        assert!(
            r["error"]["kind"].is_string() && r["error"]["message"].is_string(),
            "{r}"
        );
    }
    let stats = s.call(json!({"id":313,"op":"stats"}));
    assert_eq!(stats["programs"][0]["version"], v_before);
    assert_eq!(stats["programs"][0]["facts"], 1, "{stats}"); // obstacle(none)
    // two programs side by side keep their own facts
    s.call(json!({"id":400,"op":"load","name":"other","text":KB,"dynamic":["pos/1","obstacle/1"]}));
    s.call(json!({"id":401,"op":"facts","name":"other","replace":["pos/1"],"text":"pos(3)."}));
    let r = s.call(json!({"id":402,"op":"query","name":"other","query":"step(A)"}));
    assert_eq!(answers_of(&r, "A"), ["stay"]);
    assert_eq!(answers_of(&s.call(q(403)), "A"), Vec::<String>::new());
    s.shutdown();
}

const NAT: &str = "nat(0).\nnat(s(X)) :- nat(X).\n";
const COUNT: &str = "count(N, N).\ncount(N, X) :- M is N + 1, count(M, X).\n";

#[test]
fn timeouts_limits_and_cancel() {
    let mut s = Server::start();
    assert_eq!(
        s.call(json!({"id":1,"op":"load","name":"nat","text":NAT}))["ok"],
        true
    );
    // all answers of an infinite enumeration: stopped by the deadline, answers so far kept
    // (an enumeration of flat terms: `nat/1`'s answer n nests n deep, and the answers of a
    // fast engine in 300 ms would exceed any JSON parser's nesting limit)
    assert_eq!(
        s.call(json!({"id":"c","op":"load","name":"count","text":COUNT}))["ok"],
        true
    );
    let t = Instant::now();
    let r = s.call(json!({"id":2,"op":"query","name":"count","query":"count(0, X)","max_answers":0,"timeout_ms":300,"model":false}));
    assert!(t.elapsed() < Duration::from_secs(60));
    assert_eq!(r["status"], "timeout", "{r}");
    let n = r["answers"].as_array().unwrap().len();
    assert!(n > 3, "only {n} answers before the timeout");
    assert_eq!(r["answers"][2]["text"]["X"], "2");
    assert_eq!(r["answers"][n - 1]["n"], n);
    // a query with no answer at all
    let r = s.call(json!({"id":3,"op":"query","name":"nat","query":"nat(X), X = a","max_answers":0,"timeout_ms":200}));
    assert_eq!(r["status"], "timeout", "{r}");
    assert_eq!(r["answers"], json!([]));
    // step budget
    let r =
        s.call(json!({"id":4,"op":"query","name":"nat","query":"nat(X), X = a","max_steps":10000}));
    assert_eq!(r["status"], "limit", "{r}");
    assert!(r["steps"].as_u64().unwrap() >= 10000);
    // max_answers reached is `complete`
    let r = s.call(json!({"id":5,"op":"query","name":"nat","query":"nat(X)","max_answers":5}));
    assert_eq!(r["status"], "complete");
    assert_eq!(r["answers"].as_array().unwrap().len(), 5);

    // cancel a running query (no limits at all), out of band
    s.send(&json!({"id":"run","op":"query","name":"nat","query":"nat(X), X = a","max_answers":0}));
    // and one queued behind it
    s.send(&json!({"id":"queued","op":"query","name":"nat","query":"nat(X)"}));
    std::thread::sleep(Duration::from_millis(200));
    let ping = {
        s.send(&json!({"id":"p","op":"ping"}));
        s.recv()
    };
    assert_eq!(ping["id"], "p");
    assert_eq!(ping["busy"], "run", "{ping}");
    s.send(&json!({"id":"c2","op":"cancel","target":"queued"}));
    let c2 = s.recv();
    assert_eq!(c2["cancelled"], true, "{c2}");
    s.send(&json!({"id":"c1","op":"cancel","target":"run"}));
    let mut got = Vec::new();
    for _ in 0..3 {
        got.push(s.recv());
    }
    let by_id = |id: &str| {
        got.iter()
            .find(|v| v["id"] == id)
            .cloned()
            .unwrap_or_else(|| panic!("no {id} in {got:?}"))
    };
    assert_eq!(by_id("c1")["cancelled"], true);
    assert_eq!(by_id("run")["status"], "cancelled");
    assert_eq!(by_id("queued")["status"], "cancelled");
    assert_eq!(by_id("queued")["answers"], json!([]));
    // a finished or unknown target
    let r = s.call(json!({"id":"c3","op":"cancel","target":"run"}));
    assert_eq!(r["cancelled"], false);
    // still serving
    let r = s.call(json!({"id":6,"op":"query","name":"nat","query":"nat(s(0))"}));
    assert_eq!(r["status"], "complete");
    assert_eq!(r["answers"].as_array().unwrap().len(), 1);
    s.shutdown();
}

#[test]
fn bad_input_never_kills_the_process() {
    let mut s = Server::start();
    let bad_lines: Vec<&[u8]> = vec![
        b"not json at all\n",
        b"{\"id\":1,\"op\":\n",
        b"[1,2,3]\n",
        b"42\n",
        b"{}\n",
        b"{\"id\":{\"a\":1},\"op\":\"ping\"}\n",
        b"{\"op\":\"query\",\"query\":\"p\"}\n",
        b"\xff\xfe garbage \x00\n",
    ];
    for l in &bad_lines {
        s.send_raw(l);
        let r = s.recv();
        assert_eq!(r["ok"], false, "{r}");
        assert_eq!(r["id"], Value::Null, "{r}");
        assert_eq!(r["error"]["kind"], "bad_request", "{r}");
    }
    let cases = [
        json!({"id":10,"op":"explode"}),
        json!({"id":9,"op":7}),
        json!({"id":11,"op":"query","query":"p","bogus_field":1}),
        json!({"id":12,"op":"query","query":"p"}),
        json!({"id":13,"op":"load","text":"p(X) :- q(X.\nr."}),
        json!({"id":14,"op":"load","text":"p :- X = 1 ; X = 2."}),
        json!({"id":15,"op":"load","files":["/nonexistent/kb.pl"]}),
        json!({"id":16,"op":"load"}),
        json!({"id":17,"op":"load","text":"p.","tree":"x"}),
        json!({"id":18,"op":"query","name":"kb","query":"p(","tree":"pos"}),
        json!({"id":19,"op":"query","query":"p","tree":"sideways"}),
        json!({"id":20,"op":"facts","replace":["p/0"],"text":"p."}),
        json!({"id":21,"op":"query","query":"p","max_answers":-1}),
        json!({"id":22,"op":"load","text":"#foo.\np."}),
    ];
    for c in cases {
        let r = s.call(c.clone());
        assert_eq!(r["ok"], false, "{c} → {r}");
        assert!(
            r["error"]["kind"].is_string() && r["error"]["message"].is_string(),
            "{r}"
        );
    }
    let r = s.call(json!({"id":29,"op":"load","text":"#foo.\np."}));
    assert_eq!(r["error"]["kind"], "invalid_directive", "{r}");
    let r = s.call(json!({"id":30,"op":"load","text":"p(X) :- q(X.\n"}));
    assert_eq!(r["error"]["kind"], "syntax_error");
    let d = &r["error"]["diagnostics"][0];
    assert_eq!(d["file"], "kb");
    assert_eq!(d["line"], 1);
    assert!(d["column"].as_u64().unwrap() > 1);
    // existence error on a loaded program
    assert_eq!(
        s.call(json!({"id":31,"op":"load","text":"p(a)."}))["ok"],
        true
    );
    let r = s.call(json!({"id":32,"op":"query","query":"foo(X)"}));
    assert_eq!(r["error"]["kind"], "existence_error");
    assert_eq!(r["error"]["pred"], "foo/1");
    // undefined predicates are warnings
    let r = s.call(json!({"id":33,"op":"load","name":"w","text":"p :- q.\n"}));
    assert_eq!(r["ok"], true);
    assert_eq!(r["warnings"][0]["kind"], "undefined_predicate", "{r}");
    assert_eq!(r["warnings"][0]["pred"], "q/0");
    // an over-long-but-valid line is fine, and the server still answers
    let r = s.call(json!({"id":34,"op":"query","query":"p(X)"}));
    assert_eq!(r["answers"][0]["text"]["X"], "a");
    let r = s.call(json!({"id":35,"op":"ping"}));
    assert_eq!(r["pong"], true);
    s.shutdown();
}

#[test]
fn one_megabyte_program() {
    // A grid graph with a rule base on top: about 1 MB of text.
    let mut text = String::with_capacity(1 << 20);
    let mut n = 0;
    while text.len() < 1 << 20 {
        text.push_str(&format!("edge(node_{n}, node_{}, {}).\nlabel(node_{n}, \"a rather long label for node {n}\").\n", n + 1, n % 97));
        n += 1;
    }
    text.push_str("heavy(A) :- edge(A, _, W), W > 90.\nlight(A) :- edge(A, _, _), not heavy(A).\n");
    assert!(text.len() >= 1 << 20);
    let mut s = Server::start();
    let r = s.call(json!({"id":1,"op":"load","name":"big","text":text,"dynamic":["label/2"]}));
    assert_eq!(
        r["ok"],
        true,
        "{}",
        r.to_string().chars().take(500).collect::<String>()
    );
    let r =
        s.call(json!({"id":2,"op":"query","name":"big","query":"heavy(node_91)","model":false}));
    assert_eq!(r["answers"].as_array().unwrap().len(), 1, "{r}");
    let r = s.call(json!({"id":3,"op":"query","name":"big","query":"light(node_5)","model":false}));
    assert_eq!(r["answers"].as_array().unwrap().len(), 1, "{r}");
    let last = n - 1;
    let r = s.call(json!({"id":4,"op":"query","name":"big","query":format!("edge(node_{last}, B, W)"),"model":false}));
    assert_eq!(r["answers"][0]["text"]["B"], format!("node_{n}"));
    // swap the big dynamic table for a small one and back
    let r = s.call(
        json!({"id":5,"op":"facts","name":"big","replace":["label/2"],"text":"label(x, \"y\")."}),
    );
    assert_eq!(r["facts"], 1);
    let r = s.call(json!({"id":6,"op":"query","name":"big","query":"label(x, L)"}));
    assert_eq!(r["answers"][0]["text"]["L"], "\"y\"");
    s.shutdown();
}

#[test]
fn ten_thousand_queries_in_a_row() {
    const N: usize = 10_000;
    let mut s = Server::start();
    assert_eq!(
        s.call(json!({"id":0,"op":"load","text":KB,"dynamic":["pos/1","obstacle/1"]}))["ok"],
        true
    );
    // pipelined: a writer thread sends everything while this thread reads
    let mut stdin = s.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || {
        let mut buf = String::new();
        for i in 1..=N {
            let x = i % 5;
            if i % 2 == 0 {
                buf.push_str(
                    &json!({"id":i,"op":"facts","replace":["pos/1"],"text":format!("pos({x}).")})
                        .to_string(),
                );
            } else {
                buf.push_str(
                    &json!({"id":i,"op":"query","query":"step(A)","model":false}).to_string(),
                );
            }
            buf.push('\n');
            if buf.len() > 1 << 16 {
                stdin.write_all(buf.as_bytes()).expect("write");
                buf.clear();
            }
        }
        buf.push_str("{\"id\":\"end\",\"op\":\"shutdown\"}\n");
        stdin.write_all(buf.as_bytes()).expect("write");
        stdin
    });
    let mut pos = 0;
    for i in 1..=N {
        let r = s.recv();
        assert_eq!(r["id"], i, "responses come in request order");
        assert_eq!(r["ok"], true, "{r}");
        if i % 2 == 0 {
            pos = i % 5;
            assert_eq!(r["version"], i / 2);
        } else {
            let want = match pos {
                0..=2 => Some("right"),
                3 => Some("stay"),
                _ => None,
            };
            assert_eq!(
                r["answers"][0]["text"]["A"].as_str(),
                want,
                "query {i} at pos({pos})"
            );
        }
    }
    let end = s.recv();
    assert_eq!(end["id"], "end");
    let stdin = writer.join().expect("writer");
    drop(stdin);
    let st = s.child.wait().expect("wait");
    assert!(st.success());
}
