//! Fixed cost of a server round trip (docs/scasp-engine.md §5.6; issue 4: one decision ≤ 1 ms
//! median, pipe round trip included): everything around the solve.
//!
//! Spawns `vecsra-scasp --server`, then times N round trips of each kind over real pipes,
//! with a plain blocking client (write one line, read one line), and prints the median,
//! 10th and 90th percentile in microseconds:
//!
//! - `ping`: answered by the server's reader thread (pipe + line split + JSON parse +
//!   encode, no queue hand-off);
//! - `stats`-free `facts`: a one-fact program `p/1` (dynamic), its fact replaced;
//! - `query`: `p(X)` on it (one answer, model, no tree);
//! - `query+tree`: the same with the agent's options (`model:false`, `tree:"mid"`,
//!   `tree_format:"compact"`);
//! - `decision`: `facts` + `query` on the one-fact program (what a trivial cycle costs);
//! - with `uav` as the second argument, also the `uav_cycle.pl` decision of
//!   `benches/server.rs` with the agent's options, N/20 times (the solve then dominates),
//!   once line by line and once with both lines written together as the agent writes
//!   them; `uav-only` runs just those.
//!
//! Run: `cargo build --release -p vecsra-scasp && cargo run --release -p vecsra-scasp
//! --example roundtrip [N] [uav|uav-only|-] [path/to/vecsra-scasp]`.

use serde_json::Value;
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Instant;

#[path = "../benches/common/uav_decision.rs"]
mod uav_decision;
use uav_decision::{DYNAMIC, FORALL, PROGRAM, QUERY, state};

struct Pipe {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    line: String,
    out: String,
}

impl Pipe {
    fn call(&mut self, req: &str) -> &str {
        self.out.clear();
        self.out.push_str(req);
        self.out.push('\n');
        self.stdin.write_all(self.out.as_bytes()).expect("write");
        self.stdin.flush().expect("flush");
        self.line.clear();
        self.stdout.read_line(&mut self.line).expect("read");
        assert!(self.line.contains("\"ok\":true"), "{}", self.line);
        &self.line
    }

    /// Two requests written together (as the agent writes `facts` and `query`), then both
    /// responses read; the second is returned.
    fn call2(&mut self, a: &str, b: &str) -> &str {
        self.out.clear();
        for r in [a, b] {
            self.out.push_str(r);
            self.out.push('\n');
        }
        self.stdin.write_all(self.out.as_bytes()).expect("write");
        self.stdin.flush().expect("flush");
        for _ in 0..2 {
            self.line.clear();
            self.stdout.read_line(&mut self.line).expect("read");
            assert!(self.line.contains("\"ok\":true"), "{}", self.line);
        }
        &self.line
    }
}

fn percentiles(mut v: Vec<f64>) -> (f64, f64, f64) {
    v.sort_by(|a, b| a.total_cmp(b));
    let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    (at(0.5), at(0.1), at(0.9))
}

fn report(name: &str, v: Vec<f64>) {
    let n = v.len();
    let (med, p10, p90) = percentiles(v);
    println!("{name:<22} median {med:>9.1} µs   p10 {p10:>9.1}   p90 {p90:>9.1}   (n = {n})");
}

fn time<F: FnMut(u64)>(n: u64, mut f: F) -> Vec<f64> {
    for i in 0..(n / 10).max(10) {
        f(i); // warm-up
    }
    (0..n)
        .map(|i| {
            let t = Instant::now();
            f(i);
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: u64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(5000);
    let uav = args.get(1).is_some_and(|a| a == "uav" || a == "uav-only");
    let trivial = args.get(1).is_none_or(|a| a != "uav-only");
    let bin = args.get(2).map(PathBuf::from).unwrap_or_else(|| {
        let exe = std::env::current_exe().expect("current exe");
        exe.parent()
            .and_then(|p| p.parent())
            .map(|p| p.join("vecsra-scasp"))
            .expect("target dir")
    });
    let mut child = Command::new(&bin)
        .arg("--server")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {}: {e}", bin.display()));
    let stdin = child.stdin.take().expect("stdin");
    let stdout = BufReader::new(child.stdout.take().expect("stdout"));
    let mut p = Pipe {
        child,
        stdin,
        stdout,
        line: String::new(),
        out: String::new(),
    };
    println!("server {}: {n} round trips each", bin.display());
    p.call(r#"{"id":0,"op":"load","name":"t","text":"p(0).\n","dynamic":["p/1"]}"#);
    if trivial {
        trivial_round_trips(&mut p, n);
    }
    if uav {
        uav_decisions(&mut p, n);
    }
    let _ = p.stdin.write_all(b"{\"id\":\"bye\",\"op\":\"shutdown\"}\n");
    let _ = p.stdin.flush();
    let _ = p.child.wait();
}

fn trivial_round_trips(p: &mut Pipe, n: u64) {
    report(
        "ping",
        time(n, |i| {
            p.call(&format!(r#"{{"id":{i},"op":"ping"}}"#));
        }),
    );
    report(
        "facts (1 fact)",
        time(n, |i| {
            p.call(&format!(
                r#"{{"id":{i},"op":"facts","name":"t","replace":["p/1"],"text":"p({}).\n"}}"#,
                i % 7
            ));
        }),
    );
    report(
        "query p(X)",
        time(n, |i| {
            p.call(&format!(
                r#"{{"id":{i},"op":"query","name":"t","query":"p(X)","max_answers":1,"model":true}}"#
            ));
        }),
    );
    report(
        "query p(X) agent opts",
        time(n, |i| {
            p.call(&format!(
                r#"{{"id":{i},"op":"query","name":"t","query":"p(X)","max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false}}"#
            ));
        }),
    );
    report(
        "decision (1 fact)",
        time(n, |i| {
            p.call(&format!(
                r#"{{"id":{},"op":"facts","name":"t","replace":["p/1"],"text":"p({}).\n"}}"#,
                2 * i,
                i % 7
            ));
            p.call(&format!(
                r#"{{"id":{},"op":"query","name":"t","query":"p(X)","max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false}}"#,
                2 * i + 1
            ));
        }),
    );
}

fn uav_decisions(p: &mut Pipe, n: u64) {
    {
        let load = serde_json::json!({"id":1,"op":"load","name":"uav","text":PROGRAM,"dynamic":DYNAMIC,
                "options":{"forall":FORALL}});
        p.call(&load.to_string());
        let mut steps = 0;
        let m = (n / 20).max(20);
        let v = time(m, |i| {
            let f = serde_json::json!({"id":2*i,"op":"facts","name":"uav","replace":DYNAMIC,"text":state(i)});
            p.call(&f.to_string());
            let r = p.call(&format!(
                r#"{{"id":{},"op":"query","name":"uav","query":"{}","max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false}}"#,
                2 * i + 1,
                QUERY
            ));
            let v: Value = serde_json::from_str(r).expect("json");
            steps = v["steps"].as_u64().unwrap_or(0);
        });
        report("decision (uav_cycle)", v);
        // the same, as the agent sends it: both lines at once
        let v = time(m, |i| {
            let f = serde_json::json!({"id":2*i,"op":"facts","name":"uav","replace":DYNAMIC,"text":state(i)});
            let q = format!(
                r#"{{"id":{},"op":"query","name":"uav","query":"{}","max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false}}"#,
                2 * i + 1,
                QUERY
            );
            p.call2(&f.to_string(), &q);
        });
        report("decision (uav_cycle, pipelined)", v);
        println!("uav_cycle decision: {steps} steps");
    }
}
