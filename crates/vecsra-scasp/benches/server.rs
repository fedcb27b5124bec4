//! Criterion bench of one VECSR-A control-cycle decision through the server
//! (scasp-engine.md §5.6, §6.5 target: ≤ 1 ms median per decision in server mode, pipe
//! round trip included; issue 4).
//!
//! The rule base is `benches/programs/uav_cycle.pl` (15 beds, 21 objects, `choose_action/3`).
//! Its drone state — `drone_at/3`, `battery/1`, `is_landed/1`, `holding/1`, `sprayed/1` —
//! is declared dynamic. One *decision* is what the agent does every cycle: a `facts`
//! request replacing the state, then a `query` for the first `choose_action(A, s0,
//! goal(spray_all))` answer (model included, no tree). The state changes every iteration
//! (drone position, battery, sprayed beds cycle through 16 variants), so no iteration is a
//! repeat of the previous one.
//!
//! Groups:
//! - `server_pipe/decision`: over real pipes to a spawned `vecsra-scasp --server` (JSON
//!   encoding, the reader thread, the response parse on this side all included);
//! - `server_in_process/decision`: the same two requests parsed and handed to the
//!   server's `EngineService` in this process (no pipes, no response encoding to text);
//! - `server_in_process/query_only`: just the query, facts unchanged (the solve plus
//!   answer encoding, without the per-version compile);
//!
//! Run: `cargo bench -p vecsra-scasp --bench server`. Reference figures (bench README):
//! the reference system takes 0.67 s of CPU per `uav_cycle.pl` decision (`-s1`, 0.04 s of it
//! process start).

use criterion::{Criterion, criterion_group, criterion_main};
use serde_json::{Value, json};
use std::hint::black_box;
use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};
use vecsra_scasp::server::wire::{Body, Request, parse_line};
use vecsra_scasp::server::{Ctx, EngineService, Service};

const PROGRAM: &str = include_str!("programs/uav_cycle.pl");
const DYNAMIC: [&str; 5] = [
    "drone_at/3",
    "battery/1",
    "is_landed/1",
    "holding/1",
    "sprayed/1",
];
const QUERY: &str = "choose_action(A, s0, goal(spray_all))";

/// The state facts of cycle `i` (16 variants).
fn state(i: u64) -> String {
    let k = i % 16;
    let sprayed = ["bed0", "bed7", "bed14", "bed3", "bed9"];
    let mut s = format!(
        "drone_at({}, {}, 12).\nbattery({}).\nis_landed(false).\nholding(nothing).\n",
        (k as i64) * 17 - 100,
        (k as i64) * 11 - 60,
        90 - k
    );
    for b in sprayed.iter().take(3 + (k % 3) as usize) {
        s.push_str(&format!("sprayed({b}).\n"));
    }
    s
}

fn facts_req(id: u64) -> Value {
    json!({"id":id,"op":"facts","replace":DYNAMIC,"text":state(id)})
}

fn query_req(id: u64) -> Value {
    json!({"id":id,"op":"query","query":QUERY,"max_answers":1,"model":true})
}

fn load_req() -> Value {
    json!({"id":0,"op":"load","text":PROGRAM,"dynamic":DYNAMIC})
}

struct Pipe {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    line: String,
}

impl Pipe {
    fn start() -> Pipe {
        let mut child = Command::new(env!("CARGO_BIN_EXE_vecsra-scasp"))
            .arg("--server")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("spawn vecsra-scasp --server");
        let stdin = child.stdin.take().expect("stdin");
        let stdout = BufReader::new(child.stdout.take().expect("stdout"));
        Pipe {
            child,
            stdin,
            stdout,
            line: String::new(),
        }
    }
    fn call(&mut self, v: &Value) -> Value {
        let mut s = v.to_string();
        s.push('\n');
        self.stdin.write_all(s.as_bytes()).expect("write");
        self.stdin.flush().expect("flush");
        self.line.clear();
        self.stdout.read_line(&mut self.line).expect("read");
        let r: Value = serde_json::from_str(&self.line).expect("response JSON");
        assert_eq!(r["ok"], true, "{r}");
        r
    }
}

impl Drop for Pipe {
    fn drop(&mut self) {
        let _ = self
            .stdin
            .write_all(b"{\"id\":\"bye\",\"op\":\"shutdown\"}\n");
        let _ = self.stdin.flush();
        let _ = self.child.wait();
    }
}

fn handle(svc: &mut EngineService, v: &Value, started: Instant) -> Body {
    let env = parse_line(&v.to_string());
    let req: Request = env.req.expect("valid request");
    let flag = Arc::new(AtomicBool::new(false));
    let ctx = Ctx {
        id: &env.id,
        cancel: &flag,
        requests: 0,
        started,
    };
    match svc.handle(req, &ctx) {
        Ok(b) => b,
        Err(e) => panic!("request {v} failed: {e:?}"),
    }
}

fn bench_server(c: &mut Criterion) {
    // One decision up front, printed, so the bench log shows what is being measured.
    let mut pipe = Pipe::start();
    let r = pipe.call(&load_req());
    eprintln!("load: {}", r["stats"]);
    pipe.call(&facts_req(1));
    let r = pipe.call(&query_req(2));
    eprintln!(
        "decision: A = {} ({} steps, {} ms in the server)",
        r["answers"][0]["text"]["A"], r["steps"], r["ms"]
    );

    let mut g = c.benchmark_group("server_pipe");
    g.measurement_time(Duration::from_secs(5)).sample_size(30);
    let mut id = 10;
    g.bench_function("decision", |b| {
        b.iter(|| {
            id += 2;
            pipe.call(&facts_req(id));
            black_box(pipe.call(&query_req(id + 1)))
        })
    });
    g.finish();
    drop(pipe);

    let started = Instant::now();
    let mut svc = EngineService::new();
    handle(&mut svc, &load_req(), started);
    let mut g = c.benchmark_group("server_in_process");
    g.measurement_time(Duration::from_secs(5)).sample_size(30);
    let mut id = 10;
    // the request JSON is built and parsed inside the timed part (a few µs)
    g.bench_function("decision", |b| {
        b.iter(|| {
            id += 2;
            handle(&mut svc, &facts_req(id), started);
            black_box(handle(&mut svc, &query_req(id + 1), started))
        })
    });
    g.bench_function("query_only", |b| {
        b.iter(|| {
            id += 1;
            black_box(handle(&mut svc, &query_req(id), started))
        })
    });
    g.finish();
}

criterion_group!(benches, bench_server);
criterion_main!(benches);
