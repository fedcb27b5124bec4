//! Hostile clients against the engine server (`vecsra-scasp --server` and `--listen`;
//! docs/reliability.md §3): slow and silent peers, vanished clients, pipelined floods,
//! oversized loads, hundreds of concurrent connections, bytes that are not UTF-8, absurd
//! flags and `#include`s of files that are not programs.
//!
//! Every test talks to the real binary and asserts a clean end: the error line (kind and a
//! readable message), the server still serving afterwards, its exit status, and where the
//! test is about memory the server's peak resident size (`VmHWM` of the child, read from
//! `/proc`) under the bound the test states. The only time bounds are generous hang guards:
//! a server that breaks a deadline or fails to cancel is caught because it would otherwise
//! run for minutes (or forever), never by a speed threshold.

mod common;

use common::{Client, status_kb};
use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Barrier};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_vecsra-scasp");
/// Hang guard of any single wait.
const GUARD: Duration = Duration::from_secs(90);
const TOKEN: &str = "s3cret-token-0123456789";
const PROGRAM: &str = "goal(10).\ncurr_x(3).\naction(right) :- curr_x(X), goal(G), X < G.\n\
                       safe(A) :- action(A), not blocked(A).\nblocked(right) :- obstacle(right).\n";
const NAT: &str = "nat(0).\nnat(s(X)) :- nat(X).\n";

/// Peak resident size of a process, MiB.
fn peak_mib(pid: u32) -> u64 {
    status_kb(pid, "VmHWM:") / 1024
}

/// CPU time (user + system) of a process, in clock ticks.
fn cpu_ticks(pid: u32) -> u64 {
    let s = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
    let after = s.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = after.split_whitespace().collect();
    // fields 14 and 15 of stat; `after` starts at field 3
    f.get(11).and_then(|u| u.parse::<u64>().ok()).unwrap_or(0)
        + f.get(12).and_then(|u| u.parse::<u64>().ok()).unwrap_or(0)
}

fn wait_exit(child: &mut Child) -> std::process::ExitStatus {
    let t = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        if t.elapsed() > GUARD {
            let _ = child.kill();
            panic!("the server did not end within {GUARD:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn kind(v: &Value) -> &str {
    v["error"]["kind"].as_str().unwrap_or("")
}

fn message(v: &Value) -> &str {
    v["error"]["message"].as_str().unwrap_or("")
}

// ------------------------------------------------------------------------------ stdio

struct Stdio_ {
    child: Child,
    stdin: Option<ChildStdin>,
    stdout: BufReader<ChildStdout>,
}

impl Stdio_ {
    fn start(args: &[&str]) -> Stdio_ {
        let mut child = common::spawn_server(BIN, args);
        let stdin = child.stdin.take();
        let stdout = BufReader::new(child.stdout.take().unwrap());
        Stdio_ {
            child,
            stdin,
            stdout,
        }
    }
    fn send_raw(&mut self, b: &[u8]) {
        let w = self.stdin.as_mut().unwrap();
        w.write_all(b).unwrap();
        w.flush().unwrap();
    }
    fn call(&mut self, v: Value) -> Value {
        let mut l = v.to_string();
        l.push('\n');
        self.send_raw(l.as_bytes());
        self.recv()
    }
    fn recv(&mut self) -> Value {
        let mut l = String::new();
        assert!(
            self.stdout.read_line(&mut l).unwrap() > 0,
            "the server closed stdout"
        );
        serde_json::from_str(&l).unwrap_or_else(|e| panic!("{e}: {l}"))
    }
    fn pid(&self) -> u32 {
        self.child.id()
    }
    /// Closes stdin and expects exit status 0.
    fn finish(mut self) {
        self.stdin.take();
        let s = wait_exit(&mut self.child);
        assert!(s.success(), "exit status {s:?}");
    }
}

fn facts_text(n: usize) -> String {
    (0..n)
        .map(|i| format!("fact({i}, a{}).\n", i % 100))
        .collect()
}

#[test]
fn oversized_loads_are_refused_before_parsing_and_serving_goes_on() {
    // the defaults: an 8 MiB load (the issue's) is over the request bound
    let mut s = Stdio_::start(&[]);
    let big = facts_text(500_000);
    assert!(big.len() > 8 << 20);
    let r = s.call(json!({"id":1,"op":"load","text":big}));
    assert_eq!(kind(&r), "memory_limit", "{r}");
    assert!(message(&r).contains("--max-request-bytes"), "{r}");
    let r = s.call(json!({"id":2,"op":"load","text":PROGRAM}));
    assert_eq!(r["ok"], true, "{r}");
    let r = s.call(json!({"id":3,"op":"query","query":"safe(A)","model":false}));
    assert_eq!(r["answers"][0]["text"]["A"], "right", "{r}");
    // compiled, the 8 MiB text would take gigabytes; refused, it costs its line (and the
    // line's copy while it is read)
    let peak = peak_mib(s.pid());
    assert!(peak < 160, "peak {peak} MiB");
    s.finish();

    // explicit bounds: request (a line and a load), connection, total
    let mut s = Stdio_::start(&[
        "--max-request-bytes",
        "33554432",
        "--max-connection-bytes",
        "4194304",
    ]);
    let r = s.call(json!({"id":1,"op":"load","text":facts_text(20_000)}));
    assert_eq!(kind(&r), "memory_limit", "{r}");
    assert!(message(&r).contains("at most 65536 bytes of text"), "{r}");
    // a line past the request bound is skipped, not read whole
    let line = format!(
        "{{\"id\":2,\"op\":\"load\",\"text\":\"{}\"}}\n",
        "p. ".repeat(12 << 20)
    );
    s.send_raw(line.as_bytes());
    let r = s.recv();
    assert_eq!(kind(&r), "bad_request", "{r}");
    assert!(message(&r).contains("longer than 33554432 bytes"), "{r}");
    // the connection bound: 4 MiB holds one 7.5 KB program (about 3.7 MiB compiled), not two
    let small = facts_text(500);
    assert!(small.len() < 9000);
    let r = s.call(json!({"id":3,"op":"load","name":"a","text":small}));
    assert_eq!(r["ok"], true, "{r}");
    let r = s.call(json!({"id":4,"op":"load","name":"b","text":small}));
    assert_eq!(kind(&r), "memory_limit", "{r}");
    assert!(message(&r).contains("--max-connection-bytes"), "{r}");
    // replacing a program is not holding two
    let r = s.call(json!({"id":5,"op":"load","name":"a","text":small}));
    assert_eq!(r["ok"], true, "{r}");
    let r = s.call(json!({"id":6,"op":"query","name":"a","query":"fact(7, X)","model":false}));
    assert_eq!(r["answers"][0]["text"]["X"], "a7", "{r}");
    let peak = peak_mib(s.pid());
    assert!(peak < 160, "peak {peak} MiB");
    s.finish();

    // a total bound the process is already over: requests are refused, ping still answers
    let mut s = Stdio_::start(&["--max-memory-bytes", "1048576"]);
    let r = s.call(json!({"id":1,"op":"load","text":PROGRAM}));
    assert_eq!(kind(&r), "memory_limit", "{r}");
    assert!(message(&r).contains("--max-memory-bytes"), "{r}");
    let r = s.call(json!({"id":2,"op":"query","query":"p"}));
    assert_eq!(kind(&r), "memory_limit", "{r}");
    assert_eq!(s.call(json!({"id":3,"op":"ping"}))["pong"], true);
    s.finish();

    // flags out of range
    for bad in [
        ["--max-request-bytes", "12"],
        ["--max-queue", "0"],
        ["--max-memory-bytes", "18446744073709551615"],
    ] {
        let out = Command::new(BIN)
            .arg("--server")
            .args(bad)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{bad:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(bad[0]) && err.contains("expected a whole number"),
            "{err}"
        );
    }
}

#[test]
fn pipelined_requests_queue_within_a_bound() {
    // 20,000 requests of 16 KB each (320 MB) written while nobody reads the answers: the
    // server reads only what its queue holds (64 requests, 64 MiB) and the writer blocks
    let mut s = Stdio_::start(&[]);
    let mut w = s.stdin.take().unwrap();
    let pad = "x".repeat(16 << 10);
    const N: u64 = 20_000;
    let written = Arc::new(AtomicU64::new(0));
    let wr = written.clone();
    let writer = std::thread::spawn(move || {
        for i in 0..N {
            let l = format!(
                "{{\"id\":{i},\"op\":\"facts\",\"name\":\"nope\",\"replace\":[\"p/1\"],\"text\":\"{pad}\"}}\n"
            );
            if w.write_all(l.as_bytes()).is_err() {
                return false;
            }
            wr.fetch_add(1, Ordering::SeqCst);
        }
        drop(w);
        true
    });
    // wait until the writer is blocked
    let t = Instant::now();
    let mut last = u64::MAX;
    loop {
        std::thread::sleep(Duration::from_millis(500));
        let now = written.load(Ordering::SeqCst);
        if now == last || t.elapsed() > GUARD {
            break;
        }
        last = now;
    }
    let blocked_at = written.load(Ordering::SeqCst);
    assert!(
        blocked_at < N,
        "the writer was never held back ({blocked_at} written)"
    );
    let peak = peak_mib(s.pid());
    assert!(
        peak < 200,
        "peak {peak} MiB with {blocked_at} requests written"
    );
    // now read every answer: all of them come, in order
    for i in 0..N {
        let r = s.recv();
        assert_eq!(r["id"], i, "{r}");
        assert_eq!(kind(&r), "no_program", "{r}");
    }
    assert!(writer.join().unwrap());
    let peak = peak_mib(s.pid());
    assert!(peak < 200, "peak {peak} MiB");
    let st = wait_exit(&mut s.child);
    assert!(st.success(), "{st:?}");
}

#[test]
fn a_vanished_stdio_client_cancels_its_query() {
    let mut s = Stdio_::start(&[]);
    assert_eq!(s.call(json!({"id":1,"op":"load","text":NAT}))["ok"], true);
    // an endless query with a ten-minute limit, then the client closes both pipes
    let q =
        json!({"id":2,"op":"query","query":"nat(N), N = a","max_answers":0,"timeout_ms":600000});
    s.send_raw(format!("{q}\n").as_bytes());
    std::thread::sleep(Duration::from_millis(300));
    let Stdio_ {
        mut child,
        stdin,
        stdout,
    } = s;
    drop(stdin);
    drop(stdout);
    // cancelled, the query answers at once; its answer cannot be written; the server ends
    let st = wait_exit(&mut child);
    assert!(st.code().is_some(), "ended by a signal: {st:?}");
}

#[test]
fn a_line_that_is_not_utf8_is_answered_and_includes_are_bounded() {
    let mut s = Stdio_::start(&[]);
    s.send_raw(b"{\"id\":1,\"op\":\"load\",\"text\":\"p('\xe9').\"}\n");
    let r = s.recv();
    assert_eq!(
        (kind(&r), r["id"].clone()),
        ("bad_request", Value::Null),
        "{r}"
    );
    assert!(message(&r).contains("byte 31 (0xe9)"), "{r}");
    // includes: a device, a directory, a file including itself twice
    let r = s.call(json!({"id":2,"op":"load","text":"#include('/dev/zero').\np.\n"}));
    assert_eq!(kind(&r), "io_error", "{r}");
    assert!(
        message(&r).contains("/dev/zero is not a regular file"),
        "{r}"
    );
    let r = s.call(json!({"id":3,"op":"load","text":"#include('/tmp').\np.\n"}));
    assert!(message(&r).contains("/tmp is a directory"), "{r}");
    let dir = std::env::temp_dir().join(format!("vecsra-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let me = dir.join("me.pl");
    std::fs::write(&me, "#include('me.pl').\n#include('me.pl').\np.\n").unwrap();
    let r = s.call(json!({"id":4,"op":"load","files":[me.display().to_string()]}));
    assert_eq!(kind(&r), "io_error", "{r}");
    assert!(message(&r).contains("include cycle"), "{r}");
    let r = s.call(json!({"id":5,"op":"load","files":["/dev/zero"]}));
    assert!(
        message(&r).contains("/dev/zero is not a regular file"),
        "{r}"
    );
    assert_eq!(s.call(json!({"id":6,"op":"ping"}))["pong"], true);
    let peak = peak_mib(s.pid());
    assert!(peak < 160, "peak {peak} MiB");
    let _ = std::fs::remove_dir_all(&dir);
    s.finish();
}

// -------------------------------------------------------------------------------- TCP

struct Listener {
    child: Child,
    addr: SocketAddr,
}

impl Listener {
    /// `vecsra-scasp --listen 127.0.0.1:0 ARGS`, with the address space capped at
    /// `as_cap` bytes when given.
    fn start(args: &[&str], as_cap: Option<u64>) -> Listener {
        let mut cmd = Command::new(BIN);
        cmd.args(["--listen", "127.0.0.1:0"])
            .args(args)
            .stderr(Stdio::piped());
        if let Some(cap) = as_cap {
            use std::os::unix::process::CommandExt;
            // SAFETY: setrlimit only changes this (forked) process's limit.
            unsafe {
                cmd.pre_exec(move || {
                    let l = libc::rlimit {
                        rlim_cur: cap,
                        rlim_max: cap,
                    };
                    if libc::setrlimit(libc::RLIMIT_AS, &l) != 0 {
                        return Err(std::io::Error::last_os_error());
                    }
                    Ok(())
                });
            }
        }
        let mut child = cmd.spawn().expect("spawn --listen");
        let addr = common::listening_addr(&mut child);
        Listener { child, addr }
    }
}

impl Drop for Listener {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// A peer that sends one byte of a first line every `every`, never a newline; returns the
/// error line the server closed it with (`None`: closed without one, or not within the
/// guard).
fn trickle(addr: SocketAddr, prefix: &[u8], every: Duration) -> Option<Value> {
    let mut s = TcpStream::connect(addr).ok()?;
    s.set_read_timeout(Some(every)).ok()?;
    if s.write_all(prefix).is_err() {
        return None;
    }
    let t = Instant::now();
    let mut got = Vec::new();
    let mut buf = [0u8; 4096];
    while t.elapsed() < GUARD {
        match s.read(&mut buf) {
            Ok(0) => break,
            Ok(n) => {
                got.extend_from_slice(&buf[..n]);
                if got.contains(&b'\n') {
                    break;
                }
            }
            Err(_) => {
                if s.write_all(b" ").is_err() {
                    break;
                }
            }
        }
    }
    let line = got.split(|&b| b == b'\n').next()?;
    serde_json::from_slice(line).ok()
}

fn token_file() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("vecsra-hostile-tok-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let tf = dir.join("token");
    std::fs::write(&tf, format!("{TOKEN}\n")).unwrap();
    tf
}

#[test]
fn slowloris_peers_do_not_lock_out_a_client_with_the_token() {
    let tf = token_file();
    let srv = Listener::start(&["--token-file", tf.to_str().unwrap()], None);
    let addr = srv.addr;
    // 32 peers (the default --max-connections) each trickle a byte every 500 ms
    let peers: Vec<_> = (0..32)
        .map(|_| std::thread::spawn(move || trickle(addr, b"{", Duration::from_millis(500))))
        .collect();
    std::thread::sleep(Duration::from_secs(2));
    // the client with the token is served at once
    let mut c = Client::connect(addr, GUARD);
    let a = c.call(json!({"id":"a","op":"auth","token":TOKEN}));
    assert_eq!(a, json!({"id":"a","ok":true,"auth":true}));
    assert_eq!(
        c.call(json!({"id":1,"op":"load","text":PROGRAM}))["ok"],
        true
    );
    let r = c.call(json!({"id":2,"op":"query","query":"safe(A)","model":false}));
    assert_eq!(r["answers"][0]["text"]["A"], "right", "{r}");
    // every slow peer is closed with an error line: the one waiting longest to make room,
    // the others at the first-line deadline (10 s from their accept), whatever they trickle
    let mut kinds = Vec::new();
    for p in peers {
        let r = p.join().unwrap().expect("an error line before the close");
        assert!(!message(&r).is_empty(), "{r}");
        kinds.push(kind(&r).to_string());
    }
    assert!(
        kinds.iter().all(|k| k == "auth_failed" || k == "busy"),
        "{kinds:?}"
    );
    assert!(kinds.iter().any(|k| k == "busy"), "{kinds:?}");
    assert!(kinds.iter().any(|k| k == "auth_failed"), "{kinds:?}");
    // the session is still served
    assert_eq!(c.call(json!({"id":3,"op":"ping"}))["pong"], true);
}

#[test]
fn the_idle_deadline_counts_from_the_last_complete_request() {
    let srv = Listener::start(&["--idle-timeout-ms", "1500"], None);
    let mut c = Client::connect(srv.addr, GUARD);
    assert_eq!(c.call(json!({"id":1,"op":"ping"}))["pong"], true);
    // bytes that never complete a line do not keep the connection
    let w = c.w.try_clone().unwrap();
    let stop = Arc::new(std::sync::atomic::AtomicBool::new(false));
    let st = stop.clone();
    let t = std::thread::spawn(move || {
        let mut w = w;
        let _ = w.write_all(b"{\"id\":2,");
        while !st.load(Ordering::SeqCst) {
            if w.write_all(b" ").is_err() {
                break;
            }
            std::thread::sleep(Duration::from_millis(200));
        }
    });
    let r = c.recv_or_none().expect("an idle_timeout line");
    assert_eq!(kind(&r), "idle_timeout", "{r}");
    assert!(message(&r).contains("--idle-timeout-ms"), "{r}");
    assert!(c.recv_or_none().is_none());
    stop.store(true, Ordering::SeqCst);
    t.join().unwrap();
    // a silent peer before its first line too
    let r = trickle(srv.addr, b"", Duration::from_secs(600));
    let r = r.expect("an error line");
    assert_eq!(kind(&r), "idle_timeout", "{r}");
}

#[test]
fn a_vanished_tcp_client_cancels_its_query() {
    let srv = Listener::start(&[], None);
    let pid = srv.child.id();
    let mut c = Client::connect(srv.addr, GUARD);
    assert_eq!(c.call(json!({"id":1,"op":"load","text":NAT}))["ok"], true);
    let q =
        json!({"id":2,"op":"query","query":"nat(N), N = a","max_answers":0,"timeout_ms":600000});
    c.send_raw(format!("{q}\n").as_bytes());
    std::thread::sleep(Duration::from_millis(500));
    let busy = cpu_ticks(pid);
    std::thread::sleep(Duration::from_secs(1));
    assert!(cpu_ticks(pid) > busy, "the query does not run");
    drop(c);
    std::thread::sleep(Duration::from_secs(1));
    // an idle server: a running query would use the whole second
    let t0 = cpu_ticks(pid);
    std::thread::sleep(Duration::from_secs(2));
    let used = cpu_ticks(pid) - t0;
    assert!(
        used < 50,
        "{used} ticks of CPU in 2 s after the client left"
    );
    let mut d = Client::connect(srv.addr, GUARD);
    assert_eq!(d.call(json!({"id":1,"op":"ping"}))["busy"], Value::Null);
}

#[test]
fn two_hundred_clients_each_get_an_answer_or_an_error_line() {
    // under a 4 GiB address-space cap, as the review ran it
    let srv = Listener::start(&[], Some(4 << 30));
    let addr = srv.addr;
    let n = 200;
    let start = Arc::new(Barrier::new(n));
    let clients: Vec<_> = (0..n)
        .map(|i| {
            let start = start.clone();
            std::thread::spawn(move || {
                start.wait();
                let Ok(s) = TcpStream::connect(addr) else {
                    return Err(format!("client {i}: cannot connect"));
                };
                s.set_read_timeout(Some(GUARD)).unwrap();
                let mut w = s.try_clone().unwrap();
                let mut r = BufReader::new(s);
                let reqs = format!(
                    "{}\n{}\n",
                    json!({"id":1,"op":"load","text":PROGRAM}),
                    json!({"id":2,"op":"query","query":"safe(A)","model":false})
                );
                let _ = w.write_all(reqs.as_bytes());
                loop {
                    let mut l = String::new();
                    match r.read_line(&mut l) {
                        Ok(0) | Err(_) => return Err(format!("client {i}: closed without a line")),
                        Ok(_) => {}
                    }
                    let v: Value = serde_json::from_str(&l).map_err(|e| format!("{e}: {l}"))?;
                    if v["ok"] == false {
                        return Ok((false, kind(&v).to_string(), message(&v).to_string()));
                    }
                    if v["id"] == 2 {
                        let a = v["answers"][0]["text"]["A"]
                            .as_str()
                            .unwrap_or("")
                            .to_string();
                        return Ok((true, a, String::new()));
                    }
                }
            })
        })
        .collect();
    let mut served = 0;
    for c in clients {
        match c.join().unwrap() {
            Ok((true, a, _)) => {
                assert_eq!(a, "right");
                served += 1;
            }
            Ok((false, k, m)) => {
                // past the sessions, or past what the address space holds: said, not dropped
                assert_eq!(k, "busy", "{m}");
                assert!(
                    m.contains("--max-connections") || m.contains("cannot start a thread"),
                    "{m}"
                );
            }
            Err(e) => panic!("{e}"),
        }
    }
    assert!(served >= 1, "no client served");
    let peak = peak_mib(srv.child.id());
    assert!(peak < 1024, "peak {peak} MiB");
    // and the server serves on
    let mut c = Client::connect(addr, GUARD);
    assert_eq!(c.call(json!({"id":1,"op":"ping"}))["pong"], true);
}

#[test]
fn absurd_line_bounds_are_sane_and_bad_bytes_are_answered() {
    // Past its range the flag is refused before anything is served (it used to wrap to 0)...
    let out = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"))
        .args([
            "--listen",
            "127.0.0.1:0",
            "--max-line-bytes",
            "18446744073709551615",
        ])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--max-line-bytes") && err.contains("4294967296"),
        "{err}"
    );
    // ... and its largest value is read as the request bound, not taken as 4 GiB of buffer.
    let srv = Listener::start(&["--max-line-bytes", "4294967296"], None);
    let mut c = Client::connect(srv.addr, GUARD);
    assert_eq!(c.call(json!({"id":1,"op":"ping"}))["pong"], true);
    c.send_raw(b"{\"id\":2,\"op\":\"ping\",\"x\":\"\xff\"}\n");
    let r = c.recv_or_none().unwrap();
    assert_eq!(kind(&r), "bad_request", "{r}");
    assert!(message(&r).contains("byte 25 (0xff)"), "{r}");
    assert_eq!(c.call(json!({"id":3,"op":"ping"}))["pong"], true);
}

#[test]
fn deep_terms_fit_the_small_connection_stacks() {
    // 100,000 levels of nesting through reading, compiling, solving and encoding, on a
    // connection thread (whose stack is 8 MiB: the walks grow theirs on the heap)
    let srv = Listener::start(&[], None);
    let mut c = Client::connect(srv.addr, GUARD);
    let depth = 100_000;
    let text = format!("p({}a{}).\n", "f(".repeat(depth), ")".repeat(depth));
    let r = c.call(json!({"id":1,"op":"load","text":text}));
    assert_eq!(r["ok"], true, "{r}");
    c.send_raw(
        format!(
            "{}\n",
            json!({"id":2,"op":"query","query":"p(X)","model":false})
        )
        .as_bytes(),
    );
    // the answer nests deeper than a JSON reader's default limit: read it as text
    let mut l = String::new();
    c.r.read_line(&mut l).unwrap();
    assert!(
        l.starts_with("{\"id\":2,\"ok\":true,\"status\":\"complete\""),
        "{}",
        &l[..l.len().min(300)]
    );
    assert_eq!(l.matches("\"functor\":\"f\"").count(), depth);
    assert_eq!(c.call(json!({"id":3,"op":"ping"}))["pong"], true);
}

/// Fact deltas against wrong versions, wrong or malformed checksums and huge removals are
/// refused with their kinds, change nothing, and serving goes on; a delta the client keeps
/// count of is taken (docs/protocol.md §2.1).
#[test]
fn hostile_fact_deltas_are_refused_and_change_nothing() {
    let mut s = Stdio_::start(&[]);
    let r =
        s.call(json!({"id":1,"op":"load","text":"ok(X) :- fact(X, _).\n","dynamic":["fact/2"]}));
    assert_eq!(r["checksum"], "0000000000000000", "{r}");
    let r = s.call(json!({"id":2,"op":"facts","replace":["fact/2"],"text":facts_text(1000)}));
    assert_eq!(r["version"], 1, "{r}");
    let sum = r["checksum"].as_str().unwrap().to_string();
    for (id, req, want) in [
        (3, json!({"add":"fact(1, z).","base":0}), "version_mismatch"),
        (
            4,
            json!({"add":"fact(1, z).","base":u64::MAX}),
            "version_mismatch",
        ),
        (
            5,
            json!({"add":"fact(1, z).","base":1,"checksum":sum}),
            "checksum_mismatch",
        ),
        (
            6,
            json!({"remove":facts_text(200_000),"base":1,"checksum":"0000000000000001"}),
            "checksum_mismatch",
        ),
        (
            7,
            json!({"add":"fact(1, z).","checksum":"not hex at all!!"}),
            "bad_request",
        ),
        (8, json!({"add":"fact(1, z).","base":"1"}), "bad_request"),
        (9, json!({"add":"fact(1, z).","base":-1}), "bad_request"),
        (10, json!({"add":"q(1).","base":1}), "not_dynamic"),
        (
            11,
            json!({"add":"fact(1, z) :- true.","base":1}),
            "unsupported",
        ),
    ] {
        let mut req = req;
        req["id"] = json!(id);
        req["op"] = json!("facts");
        let r = s.call(req);
        assert_eq!(kind(&r), want, "{r}");
        assert!(!message(&r).is_empty(), "{r}");
    }
    // nothing changed: still version 1, same checksum
    let r = s.call(json!({"id":12,"op":"stats"}));
    assert_eq!(r["programs"][0]["version"], 1, "{r}");
    assert_eq!(r["programs"][0]["facts"], 1000, "{r}");
    // a delta that keeps count: taken
    let r = s.call(
        json!({"id":13,"op":"facts","remove":"fact(0, a0).\n","add":"fact(0, b).\n","base":1}),
    );
    assert_eq!(r["version"], 2, "{r}");
    assert_ne!(r["checksum"].as_str().unwrap(), sum, "{r}");
    let r = s.call(json!({"id":14,"op":"query","query":"ok(0)","model":false}));
    assert_eq!(r["answers"].as_array().map(Vec::len), Some(1), "{r}");
    s.call(json!({"id":15,"op":"shutdown"}));
    s.finish();
}
