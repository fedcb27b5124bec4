//! The client side of a decision (docs/scasp-engine.md §5.6; issue 4: one decision ≤ 1 ms
//! median, pipe round trip included): [`Reasoner::decide`] — facts of the changed
//! predicates, then the query with the agent's options — through each backend, against the
//! same requests written by a bare blocking client.
//!
//! Programs: *trivial* (`p(0).`, `p/1` dynamic, query `p(X)`: the fixed cost of a round
//! trip) and `uav_cycle.pl` of the engine's benches (the drone state dynamic; 16 state
//! variants so that no decision repeats the previous one's facts).
//!
//! - `client/<program>/pipe_reasoner`: [`PipeReasoner`] (tokio, the child's pipes, JSON
//!   decode of the response into the agent's [`vecsra_core::reasoner::Answer`]);
//! - `client/<program>/bare_pipe`: the same two request lines over the same kind of
//!   child, written and read with blocking std I/O and the response parsed into a
//!   `serde_json::Value` (the difference to the previous line is the client's own cost);
//! - `client/<program>/inproc_reasoner`: [`InProcReasoner`] (the engine in this process).
//!
//! After each group the bench prints the client's own CPU time per decision (this thread's
//! run time from `/proc/thread-self/schedstat`, the engine child excluded; tokio's
//! current-thread runtime runs on it) for the two pipe clients: on a shared, loaded machine
//! the wall-clock figures mostly measure the scheduler, this does not.
//!
//! The engine is `VECSRA_SCASP_BIN`, else the release `vecsra-scasp` of this target dir
//! (`cargo build --release -p vecsra-scasp` first). Run:
//! `cargo bench -p vecsra-core --bench reasoner` (`--profile dev` avoids a release build
//! of the simulator, a dev-dependency; the client is then unoptimised but its
//! dependencies — tokio, serde_json — are at opt-level 2).

use std::hint::black_box;
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use vecsra_core::reasoner::inproc::InProcReasoner;
use vecsra_core::reasoner::pipe::{EngineCommand, PipeReasoner};
use vecsra_core::reasoner::{ProgramSpec, QueryOptions, Reasoner};

const UAV: &str = include_str!("../../vecsra-scasp/benches/programs/uav_cycle.pl");
const UAV_DYNAMIC: [&str; 5] = [
    "drone_at/3",
    "battery/1",
    "is_landed/1",
    "holding/1",
    "sprayed/1",
];
const UAV_QUERY: &str = "choose_action(A, s0, goal(spray_all))";

/// The release engine binary.
fn engine() -> PathBuf {
    if let Some(p) = std::env::var_os("VECSRA_SCASP_BIN") {
        return PathBuf::from(p);
    }
    // target/<profile>/deps/reasoner-xxxx -> target/
    let exe = std::env::current_exe().expect("bench path");
    let target = exe
        .parent()
        .and_then(|d| d.parent())
        .and_then(|d| d.parent())
        .expect("target dir");
    let bin = target.join("release/vecsra-scasp");
    assert!(
        bin.is_file(),
        "{} is missing: run `cargo build --release -p vecsra-scasp` (or set VECSRA_SCASP_BIN)",
        bin.display()
    );
    bin
}

/// This thread's CPU time so far, in nanoseconds (Linux; 0 elsewhere).
fn cpu_ns() -> u64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next().and_then(|x| x.parse().ok()))
        .unwrap_or(0)
}

/// Mean client CPU time of `n` runs of `f`, in microseconds.
fn cpu_per_call(n: u64, mut f: impl FnMut()) -> f64 {
    let t = cpu_ns();
    for _ in 0..n {
        f();
    }
    (cpu_ns() - t) as f64 / n as f64 / 1e3
}

/// A program, its facts at cycle `i` (per dynamic predicate) and its query.
struct Case {
    name: &'static str,
    spec: ProgramSpec,
    query: &'static str,
    facts: fn(u64) -> Vec<(String, String)>,
}

fn trivial_facts(i: u64) -> Vec<(String, String)> {
    vec![("p/1".into(), format!("p({}).\n", i % 7))]
}

fn uav_facts(i: u64) -> Vec<(String, String)> {
    let k = i % 16;
    let sprayed: String = ["bed0", "bed7", "bed14", "bed3", "bed9"]
        .iter()
        .take(3 + (k % 3) as usize)
        .map(|b| format!("sprayed({b}).\n"))
        .collect();
    vec![
        (
            "drone_at/3".into(),
            format!(
                "drone_at({}, {}, 12).\n",
                (k as i64) * 17 - 100,
                (k as i64) * 11 - 60
            ),
        ),
        ("battery/1".into(), format!("battery({}).\n", 90 - k)),
        ("is_landed/1".into(), "is_landed(false).\n".into()),
        ("holding/1".into(), "holding(nothing).\n".into()),
        ("sprayed/1".into(), sprayed),
    ]
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "trivial",
            spec: ProgramSpec {
                name: "t".into(),
                text: "p(0).\n".into(),
                dynamic: vec!["p/1".into()],
                forall: Default::default(),
            },
            query: "p(X)",
            facts: trivial_facts,
        },
        Case {
            name: "uav_cycle",
            spec: ProgramSpec {
                name: "uav".into(),
                text: UAV.into(),
                dynamic: UAV_DYNAMIC.iter().map(|s| s.to_string()).collect(),
                forall: Default::default(),
            },
            query: UAV_QUERY,
            facts: uav_facts,
        },
    ]
}

/// A blocking client writing the pipe reasoner's request lines.
struct Bare {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    line: String,
    id: u64,
}

impl Bare {
    fn start(bin: &PathBuf) -> Bare {
        let mut child = Command::new(bin)
            .arg("--server")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .expect("spawn the engine");
        let stdin = child.stdin.take().expect("stdin");
        let stdout = BufReader::new(child.stdout.take().expect("stdout"));
        Bare {
            child,
            stdin,
            stdout,
            line: String::new(),
            id: 0,
        }
    }
    fn call(&mut self, mut req: serde_json::Value) -> serde_json::Value {
        self.id += 1;
        req["id"] = self.id.into();
        let mut l = req.to_string();
        l.push('\n');
        self.stdin.write_all(l.as_bytes()).expect("write");
        self.stdin.flush().expect("flush");
        self.line.clear();
        self.stdout.read_line(&mut self.line).expect("read");
        let v: serde_json::Value = serde_json::from_str(&self.line).expect("JSON");
        assert_eq!(v["ok"], true, "{v}");
        v
    }
    fn decide(&mut self, c: &Case, i: u64) -> serde_json::Value {
        let facts = (c.facts)(i);
        let replace: Vec<&String> = facts.iter().map(|(p, _)| p).collect();
        let text: String = facts.iter().map(|(_, t)| t.as_str()).collect();
        self.call(
            serde_json::json!({"op":"facts","name":c.spec.name,"replace":replace,"text":text}),
        );
        self.call(serde_json::json!({"op":"query","name":c.spec.name,"query":c.query,
            "max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false}))
    }
}

impl Drop for Bare {
    fn drop(&mut self) {
        let _ = self.stdin.write_all(b"{\"id\":0,\"op\":\"shutdown\"}\n");
        let _ = self.stdin.flush();
        let _ = self.child.wait();
    }
}

fn bench_clients(c: &mut Criterion) {
    let bin = engine();
    let opts = QueryOptions {
        timeout: Duration::from_secs(2),
        human: false,
        ..QueryOptions::default()
    };
    for case in cases() {
        let mut g = c.benchmark_group(format!("client/{}", case.name));
        if case.name == "trivial" {
            g.measurement_time(Duration::from_secs(3)).sample_size(50);
        } else {
            g.measurement_time(Duration::from_secs(5)).sample_size(15);
        }
        let mut pipe = PipeReasoner::new(EngineCommand::scasp_binary(&bin)).expect("runtime");
        pipe.load(&case.spec).expect("load");
        let d = pipe
            .decide(&case.spec.name, &(case.facts)(1), case.query, &opts)
            .expect("decision");
        let a = d.result.answer.as_ref().expect("an answer");
        eprintln!(
            "{}: {:?}, {} steps per decision, {} ms in the engine",
            case.name,
            a.bindings,
            a.steps.unwrap_or(0),
            d.result.engine_ms
        );
        let mut i = 2;
        g.bench_function("pipe_reasoner", |b| {
            b.iter(|| {
                i += 1;
                black_box(
                    pipe.decide(&case.spec.name, &(case.facts)(i), case.query, &opts)
                        .expect("decision"),
                )
            })
        });
        let n = if case.name == "trivial" { 2000 } else { 20 };
        let pipe_cpu = cpu_per_call(n, || {
            i += 1;
            black_box(
                pipe.decide(&case.spec.name, &(case.facts)(i), case.query, &opts)
                    .expect("decision"),
            );
        });
        drop(pipe);
        let mut bare = Bare::start(&bin);
        bare.call(serde_json::json!({"op":"load","name":case.spec.name,"text":case.spec.text,"dynamic":case.spec.dynamic}));
        g.bench_function("bare_pipe", |b| {
            b.iter(|| {
                i += 1;
                black_box(bare.decide(&case, i))
            })
        });
        let bare_cpu = cpu_per_call(n, || {
            i += 1;
            black_box(bare.decide(&case, i));
        });
        drop(bare);
        eprintln!(
            "{}: client CPU per decision: pipe_reasoner {pipe_cpu:.1} µs, bare_pipe {bare_cpu:.1} µs",
            case.name
        );
        let mut inproc = InProcReasoner::new();
        inproc.load(&case.spec).expect("load");
        g.bench_function("inproc_reasoner", |b| {
            b.iter(|| {
                i += 1;
                black_box(
                    inproc
                        .decide(&case.spec.name, &(case.facts)(i), case.query, &opts)
                        .expect("decision"),
                )
            })
        });
        g.finish();
    }
}

criterion_group!(benches, bench_clients);
criterion_main!(benches);
