//! Tests of the JSON-lines server over TCP (`vecsra-scasp --listen`, `server::tcp`; issue 9):
//! loopback by default and a token required elsewhere, the token handshake (right, wrong,
//! missing), one session per connection, line and program bounds (the connection goes on
//! serving), idle timeouts that spare running queries, a client vanishing mid-query, the
//! connection cap, and answers equal to those of `--server` over pipes.
//!
//! The binary is tested for its flags and its refusal to start; the rest runs the library's
//! [`TcpServer`] on a background thread (same code, no process start per test). Times are
//! only generous "it came back" bounds.

mod common;

use common::Client;
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use vecsra_scasp::server::tcp::{TcpOptions, TcpServer, TcpServerHandle, Token};

const BIN: &str = env!("CARGO_BIN_EXE_vecsra-scasp");
const WAIT: Duration = Duration::from_secs(60);
const TOKEN: &str = "s3cret-token-0123456789";
const PROGRAM: &str = "goal(10).\ncurr_x(3).\naction(right) :- curr_x(X), goal(G), X < G.\n\
                       action(stop) :- curr_x(X), goal(X).\nsafe(A) :- action(A), not blocked(A).\n\
                       blocked(right) :- obstacle(right).\n";

fn start(f: impl FnOnce(&mut TcpOptions)) -> TcpServerHandle {
    let mut o = TcpOptions::new("127.0.0.1:0");
    o.log = false;
    f(&mut o);
    TcpServer::bind(o).expect("bind").spawn().expect("spawn")
}

/// `auth` with `token` on `c`.
fn auth(c: &mut Client, token: &str) -> Value {
    c.call(json!({"id":"a","op":"auth","token":token}))
}

fn kind(v: &Value) -> &str {
    v["error"]["kind"].as_str().unwrap_or("")
}

fn token() -> Token {
    Token::new(TOKEN, "test").unwrap()
}

#[test]
fn binary_refuses_a_public_address_without_a_token() {
    let out = Command::new(BIN)
        .args(["--listen", "0.0.0.0:0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("non-loopback") && err.contains("--token-file"),
        "{err}"
    );

    let dir = std::env::temp_dir().join(format!("vecsra-tcp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let weak = dir.join("weak");
    std::fs::write(&weak, "abc\n").unwrap();
    let out = Command::new(BIN)
        .args(["--listen", "127.0.0.1:0", "--token-file"])
        .arg(&weak)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("3 bytes") && err.contains("at least 16"),
        "{err}"
    );
    let out = Command::new(BIN)
        .args([
            "--listen",
            "127.0.0.1:0",
            "--token-file",
            "/nonexistent/token",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/token"));
}

#[test]
fn binary_serves_with_a_token() {
    let dir = std::env::temp_dir().join(format!("vecsra-tcp-bin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let tf = dir.join("token");
    std::fs::write(&tf, format!("{TOKEN}\n")).unwrap();
    let mut child = Command::new(BIN)
        .args([
            "--listen",
            "127.0.0.1:0",
            "--idle-timeout-ms",
            "20000",
            "--token-file",
        ])
        .arg(&tf)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let addr = common::listening_addr(&mut child);

    // Right token: served.
    let mut c = Client::connect(addr, WAIT);
    let a = auth(&mut c, TOKEN);
    assert_eq!(a, json!({"id":"a","ok":true,"auth":true}));
    let r = c.call(json!({"id":1,"op":"load","text":PROGRAM,"dynamic":["curr_x/1","obstacle/1"]}));
    assert_eq!(r["ok"], true, "{r}");
    let r = c.call(json!({"id":2,"op":"query","query":"safe(A)","model":false}));
    assert_eq!(r["answers"][0]["text"]["A"], "right", "{r}");

    // Wrong token: one error line, then closed.
    let mut w = Client::connect(addr, WAIT);
    let r = auth(&mut w, "s3cret-token-0123456780");
    assert_eq!(kind(&r), "auth_failed", "{r}");
    assert_eq!(r["id"], "a");
    assert!(
        r["error"]["message"]
            .as_str()
            .unwrap()
            .contains("wrong token")
    );
    w.assert_closed();

    // No token: the first request is refused.
    let mut m = Client::connect(addr, WAIT);
    let r = m.call(json!({"id":1,"op":"load","text":"p."}));
    assert_eq!(kind(&r), "auth_failed", "{r}");
    assert!(
        r["error"]["message"]
            .as_str()
            .unwrap()
            .contains("requires a token")
    );
    m.assert_closed();

    // An auth line without a token field.
    let mut n = Client::connect(addr, WAIT);
    let r = n.call(json!({"op":"auth"}));
    assert_eq!(kind(&r), "auth_failed", "{r}");
    n.assert_closed();

    // The first client is still served; a `shutdown` ends its connection only.
    let r = c.call(json!({"id":3,"op":"ping"}));
    assert_eq!(r["pong"], true);
    let r = c.call(json!({"id":4,"op":"shutdown"}));
    assert_eq!(r["bye"], true);
    c.assert_closed();
    let mut d = Client::connect(addr, WAIT);
    assert_eq!(auth(&mut d, TOKEN)["ok"], true);
    assert_eq!(d.call(json!({"id":1,"op":"ping"}))["pong"], true);
    assert!(
        child.try_wait().unwrap().is_none(),
        "the server must still run"
    );
    child.kill().unwrap();
    child.wait().unwrap();
}

#[test]
fn each_connection_has_its_own_programs() {
    let srv = start(|_| {});
    let mut a = Client::connect(srv.local_addr(), WAIT);
    let mut b = Client::connect(srv.local_addr(), WAIT);
    // Without a configured token an auth line is accepted (clients may always send one).
    assert_eq!(auth(&mut a, "anything")["ok"], true);
    assert_eq!(
        a.call(json!({"id":1,"op":"load","text":"who(a).\n"}))["ok"],
        true
    );
    assert_eq!(
        b.call(json!({"id":1,"op":"load","text":"who(b).\n"}))["ok"],
        true
    );
    let qa = a.call(json!({"id":2,"op":"query","query":"who(X)","model":false}));
    let qb = b.call(json!({"id":2,"op":"query","query":"who(X)","model":false}));
    assert_eq!(qa["answers"][0]["text"]["X"], "a");
    assert_eq!(qb["answers"][0]["text"]["X"], "b");
    let mut c = Client::connect(srv.local_addr(), WAIT);
    let r = c.call(json!({"id":1,"op":"query","query":"who(X)"}));
    assert_eq!(kind(&r), "no_program", "{r}");

    // Several clients at once, each with its own fact versions.
    let addr = srv.local_addr();
    let threads: Vec<_> = (0..6)
        .map(|k| {
            std::thread::spawn(move || {
                let mut c = Client::connect(addr, WAIT);
                let r = c.call(json!({"id":0,"op":"load","text":"n(0).\n","dynamic":["n/1"]}));
                assert_eq!(r["ok"], true, "{r}");
                for i in 0..40u64 {
                    let v = k * 1000 + i;
                    let r = c.call(
                        json!({"id":i,"op":"facts","replace":["n/1"],"text":format!("n({v}).")}),
                    );
                    assert_eq!(r["version"], i + 1, "{r}");
                    let r = c.call(json!({"id":i,"op":"query","query":"n(X)","model":false}));
                    assert_eq!(r["answers"][0]["text"]["X"], v.to_string(), "{r}");
                }
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
}

#[test]
fn a_server_without_file_access() {
    let srv = start(|_| {});
    let mut c = Client::connect(srv.local_addr(), WAIT);
    let r = c.call(json!({"id":1,"op":"load","files":["/etc/hostname"]}));
    assert_eq!(kind(&r), "bad_request", "{r}");
    let r = c.call(json!({"id":2,"op":"load","text":"#include('/etc/hostname').\np.\n"}));
    assert_eq!(r["ok"], false, "{r}");
    assert!(
        r["error"]["message"]
            .as_str()
            .unwrap()
            .contains("not read (this server does not read its files)"),
        "{r}"
    );
}

#[test]
fn oversized_lines_and_programs_are_rejected_and_serving_goes_on() {
    let srv = start(|o| {
        o.max_line_bytes = 4096;
        o.max_program_bytes = 1000;
    });
    let mut c = Client::connect(srv.local_addr(), WAIT);
    assert_eq!(
        c.call(json!({"id":1,"op":"load","text":PROGRAM}))["ok"],
        true
    );
    // A 100 kB line: skipped, answered, the connection lives on.
    let big = format!(
        "{{\"id\":2,\"op\":\"load\",\"text\":\"{}\"}}\n",
        "p. ".repeat(33_000)
    );
    c.send_raw(big.as_bytes());
    let r = c.recv().unwrap();
    assert_eq!(kind(&r), "bad_request", "{r}");
    assert!(
        r["error"]["message"].as_str().unwrap().contains("4096"),
        "{r}"
    );
    let r = c.call(json!({"id":3,"op":"query","query":"safe(A)","model":false}));
    assert_eq!(r["answers"][0]["text"]["A"], "right", "{r}");
    // A program under the line bound but over the program bound.
    let r = c.call(json!({"id":4,"op":"load","name":"big","text":"q. ".repeat(400)}));
    assert_eq!(kind(&r), "too_large", "{r}");
    assert!(
        r["error"]["message"]
            .as_str()
            .unwrap()
            .contains("--max-program-bytes")
    );
    let r = c.call(json!({"id":5,"op":"query","name":"big","query":"q"}));
    assert_eq!(kind(&r), "no_program", "{r}");
    // Facts texts are bounded too.
    let r = c
        .call(json!({"id":6,"op":"facts","replace":["curr_x/1"],"text":"curr_x(1). ".repeat(100)}));
    assert_eq!(kind(&r), "too_large", "{r}");
    // An over-long first line of a fresh connection.
    let mut d = Client::connect(srv.local_addr(), WAIT);
    d.send_raw(format!("{}\n", "x".repeat(10_000)).as_bytes());
    let r = d.recv().unwrap();
    assert_eq!(kind(&r), "bad_request", "{r}");
    assert_eq!(d.call(json!({"id":1,"op":"ping"}))["pong"], true);
    let r = c.call(json!({"id":7,"op":"query","query":"safe(A)","model":false}));
    assert_eq!(r["answers"][0]["text"]["A"], "right", "{r}");
    // An over-long first line while a token is required: refused.
    let srv = start(|o| {
        o.max_line_bytes = 4096;
        o.token = Some(token());
    });
    let mut e = Client::connect(srv.local_addr(), WAIT);
    e.send_raw(format!("{}\n", "x".repeat(10_000)).as_bytes());
    assert_eq!(kind(&e.recv().unwrap()), "auth_failed");
}

#[test]
fn idle_connections_time_out_but_running_queries_do_not() {
    let srv = start(|o| o.idle_timeout = Duration::from_millis(400));
    let mut c = Client::connect(srv.local_addr(), WAIT);
    let t = Instant::now();
    let r = c.recv().expect("an idle_timeout line");
    assert_eq!(kind(&r), "idle_timeout", "{r}");
    assert!(
        t.elapsed() >= Duration::from_millis(350),
        "{:?}",
        t.elapsed()
    );
    c.assert_closed();

    // A query that runs for longer than the idle timeout is answered, and the clock
    // restarts at its answer.
    let mut d = Client::connect(srv.local_addr(), WAIT);
    let r = d.call(json!({"id":1,"op":"load","text":"nat(0).\nnat(s(X)) :- nat(X).\n"}));
    assert_eq!(r["ok"], true);
    let r = d.call(
        json!({"id":2,"op":"query","query":"nat(N), N = a","max_answers":0,"timeout_ms":1200}),
    );
    assert_eq!(r["status"], "timeout", "{r}");
    std::thread::sleep(Duration::from_millis(200));
    assert_eq!(d.call(json!({"id":3,"op":"ping"}))["pong"], true);

    // With a token, the token must come in time too.
    let srv = start(|o| {
        o.idle_timeout = Duration::from_millis(300);
        o.token = Some(token());
    });
    let mut e = Client::connect(srv.local_addr(), WAIT);
    let r = e.recv().unwrap();
    assert_eq!(kind(&r), "auth_failed", "{r}");
}

fn wait_for(what: &str, mut f: impl FnMut() -> bool) {
    let t = Instant::now();
    while !f() {
        assert!(t.elapsed() < WAIT, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn a_client_vanishing_mid_query_leaves_the_server_healthy() {
    let srv = start(|_| {});
    let mut keep = Client::connect(srv.local_addr(), WAIT);
    assert_eq!(
        keep.call(json!({"id":1,"op":"load","text":PROGRAM}))["ok"],
        true
    );
    for _ in 0..3 {
        let mut c = Client::connect(srv.local_addr(), WAIT);
        c.call(json!({"id":1,"op":"load","text":"nat(0).\nnat(s(X)) :- nat(X).\n"}));
        // An endless query (no time limit), then the client goes away.
        c.send(&json!({"id":2,"op":"query","query":"nat(N), N = a","max_answers":0}));
        std::thread::sleep(Duration::from_millis(50));
        drop(c);
    }
    // The vanished clients' queries are cancelled and their connections end.
    wait_for("the vanished connections to end", || {
        srv.active_connections() == 1
    });
    let r = keep.call(json!({"id":2,"op":"query","query":"safe(A)","model":false}));
    assert_eq!(r["answers"][0]["text"]["A"], "right", "{r}");
    let mut fresh = Client::connect(srv.local_addr(), WAIT);
    assert_eq!(fresh.call(json!({"id":1,"op":"ping"}))["busy"], Value::Null);
}

#[test]
fn connections_beyond_the_cap_are_refused() {
    let srv = start(|o| o.max_connections = 1);
    let mut a = Client::connect(srv.local_addr(), WAIT);
    assert_eq!(a.call(json!({"id":1,"op":"ping"}))["pong"], true);
    let mut b = Client::connect(srv.local_addr(), WAIT);
    let r = b.recv().unwrap();
    assert_eq!(kind(&r), "busy", "{r}");
    b.assert_closed();
    drop(a);
    wait_for("the first connection to end", || {
        srv.active_connections() == 0
    });
    let mut c = Client::connect(srv.local_addr(), WAIT);
    assert_eq!(c.call(json!({"id":1,"op":"ping"}))["pong"], true);
}

/// Strips what differs between two runs of the same request (timings).
fn untimed(v: &mut Value) {
    match v {
        Value::Object(m) => {
            for k in ["ms", "solve_ms", "compile_ms"] {
                m.remove(k);
            }
            m.values_mut().for_each(untimed);
        }
        Value::Array(a) => a.iter_mut().for_each(untimed),
        _ => {}
    }
}

#[test]
fn answers_over_tcp_equal_answers_over_pipes() {
    let program = include_str!("../benches/programs/uav_cycle.pl");
    let dynamic = [
        "drone_at/3",
        "battery/1",
        "is_landed/1",
        "holding/1",
        "sprayed/1",
    ];
    let mut reqs = vec![json!({"id":0,"op":"load","text":program,"dynamic":dynamic})];
    for i in 0..6i64 {
        let state = format!(
            "drone_at({}, {}, 12).\nbattery({}).\nis_landed(false).\nholding(nothing).\nsprayed(bed{}).\n",
            i * 17 - 100,
            i * 11 - 60,
            90 - i,
            i
        );
        reqs.push(json!({"id":2*i+1,"op":"facts","replace":dynamic,"text":state}));
        reqs.push(
            json!({"id":2*i+2,"op":"query","query":"choose_action(A, s0, goal(spray_all))",
                         "max_answers":2,"model":true,"tree":"mid","tree_format":"compact"}),
        );
    }
    // Over pipes.
    let mut child = common::spawn_server(BIN, &[]);
    let mut stdin = child.stdin.take().unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut pipes = Vec::new();
    for r in &reqs {
        writeln!(stdin, "{r}").unwrap();
        let mut l = String::new();
        stdout.read_line(&mut l).unwrap();
        pipes.push(serde_json::from_str::<Value>(&l).unwrap());
    }
    drop(stdin);
    child.wait().unwrap();
    // Over TCP.
    let srv = start(|_| {});
    let mut c = Client::connect(srv.local_addr(), WAIT);
    let tcp: Vec<Value> = reqs.iter().map(|r| c.call(r.clone())).collect();
    assert!(pipes.iter().all(|v| v["ok"] == true), "{pipes:?}");
    assert!(
        pipes
            .iter()
            .any(|v| v["answers"][0]["text"]["A"].is_string()),
        "the cycle must choose actions"
    );
    for (mut p, mut t) in pipes.into_iter().zip(tcp) {
        untimed(&mut p);
        untimed(&mut t);
        if let Some(d) = first_difference(&p, &t, "") {
            panic!("pipes and TCP differ at {d}\n--- pipes\n{p}\n--- tcp\n{t}");
        }
    }
}

/// The JSON path of the first place where `a` and `b` differ, with both values there.
fn first_difference(a: &Value, b: &Value, path: &str) -> Option<String> {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (k, v) in x {
                let p = format!("{path}/{k}");
                match y.get(k) {
                    Some(w) => {
                        if let Some(d) = first_difference(v, w, &p) {
                            return Some(d);
                        }
                    }
                    None => return Some(format!("{p}: only in the first")),
                }
            }
            y.keys()
                .find(|k| !x.contains_key(*k))
                .map(|k| format!("{path}/{k}: only in the second"))
        }
        (Value::Array(x), Value::Array(y)) => {
            for (i, (v, w)) in x.iter().zip(y).enumerate() {
                if let Some(d) = first_difference(v, w, &format!("{path}/{i}")) {
                    return Some(d);
                }
            }
            (x.len() != y.len()).then(|| format!("{path}: {} vs {} items", x.len(), y.len()))
        }
        _ => (a != b).then(|| format!("{path}: {a} vs {b}")),
    }
}
