//! Criterion bench of one VECSR-A control-cycle decision through the server
//! (docs/scasp-engine.md §5.6, §6.5 target: ≤ 1 ms median per decision in server mode, pipe
//! round trip included; issue 4), and of the fixed cost around the solve.
//!
//! A *decision* is what the agent does every cycle (`vecsra-core`'s pipe reasoner): a
//! `facts` request replacing the dynamic state, then a `query` for the first answer with
//! the agent's options (`model:false`, `tree:"mid"`, `tree_format:"compact"`: the agent
//! records every decision's justification). Two programs:
//!
//! - *trivial*: `p(0).` with `p/1` dynamic, query `p(X)` — what a round trip costs when
//!   the solve costs nothing (request parsing, the fact swap, answer and tree encoding,
//!   the reader thread's hand-off, the pipes, the response parse on this side);
//! - *uav_cycle*: `benches/programs/uav_cycle.pl` (15 beds, 21 objects, `choose_action/3`)
//!   with the drone state `drone_at/3`, `battery/1`, `is_landed/1`, `holding/1`,
//!   `sprayed/1` dynamic; the state changes every iteration (16 variants), so no iteration
//!   repeats the previous one; query `choose_action(A, s0, goal(spray_all))`. Loaded as
//!   the agent loads its programs, with `forall` = `prev` (docs/scasp-engine.md §3.6.3), and once more with the
//!   reference's default `all` for `uav_cycle/decision_pipe_forall_all`.
//!
//! Groups:
//! - `roundtrip/ping_pipe`: a `ping` over real pipes to a spawned `vecsra-scasp --server`
//!   (answered by its reader thread: the pipe and JSON floor);
//! - `roundtrip/trivial_pipe`, `uav_cycle/decision_pipe`: a decision over real pipes, its
//!   two request lines written together as the agent writes them
//!   (`uav_cycle/decision_pipe_forall_all`: the same under `forall` = `all`);
//! - `roundtrip/trivial_in_process`, `uav_cycle/decision_in_process`: the same two request
//!   lines parsed, handed to the server's `EngineService` in this process and their
//!   responses encoded to lines (no pipes, no threads);
//! - `uav_cycle/query_only_in_process`: just the query, facts unchanged (the solve plus the
//!   answer encoding, without the fact swap);
//! - `uav_cycle/answer_build` and `uav_cycle/answer_encode`: after one solve, copying the
//!   answer out of the machine (`justify::build_answer`: bindings, the whole tree, the
//!   model) and encoding it with the agent's options (`server::encode`): the part of a
//!   decision after the search.
//!
//! Before the groups, the bench prints one decision of each program: its answer, its
//! steps and the server's own `ms`. `benches/tcp.rs` has the same decisions over TCP.
//!
//! Run: `cargo bench -p vecsra-scasp --bench server`. Reference figures (bench README):
//! the reference system takes 0.67 s of CPU per `uav_cycle.pl` decision (`-s1`, 0.04 s of it
//! process start).

#[path = "common/spawn.rs"]
mod spawn;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use serde_json::{Value, json};
use std::hint::black_box;
use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, ChildStdout};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};
use vecsra_scasp::compile::compile_query;
use vecsra_scasp::dynamic::DynProgram;
use vecsra_scasp::justify::build_answer;
use vecsra_scasp::output::tree::TreeMode;
use vecsra_scasp::program::parse_query;
use vecsra_scasp::server::handler::EngineService;
use vecsra_scasp::server::transport::{Ctx, Service};
use vecsra_scasp::server::wire::{AnswerOut, Request, Response, parse_line};
use vecsra_scasp::solve::{Limits, Machine, MachineOptions, Stop};

#[path = "common/uav_decision.rs"]
mod uav_decision;
use uav_decision::{DYNAMIC, PROGRAM, QUERY, state};

/// The agent's query options (`vecsra-core` `reasoner::pipe`).
const AGENT_OPTS: &str = r#""max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false"#;

/// The two request lines of a decision of `program` at cycle `id`.
trait Decision {
    fn load(&self) -> String;
    fn facts(&self, id: u64) -> String;
    fn query(&self, id: u64) -> String;
}

struct Trivial;

impl Decision for Trivial {
    fn load(&self) -> String {
        r#"{"id":0,"op":"load","name":"t","text":"p(0).\n","dynamic":["p/1"]}"#.into()
    }
    fn facts(&self, id: u64) -> String {
        format!(
            r#"{{"id":{id},"op":"facts","name":"t","replace":["p/1"],"text":"p({}).\n"}}"#,
            id % 7
        )
    }
    fn query(&self, id: u64) -> String {
        format!(r#"{{"id":{id},"op":"query","name":"t","query":"p(X)",{AGENT_OPTS}}}"#)
    }
}

/// The `uav_cycle.pl` decision, its program loaded with one forall algorithm (docs/scasp-engine.md §3.6).
struct Uav {
    name: &'static str,
    forall: &'static str,
}

/// As the agent loads its programs: `forall` = `prev` (`vecsra_core::agent::AGENT_FORALL`).
const UAV: Uav = Uav {
    name: "uav",
    forall: uav_decision::FORALL,
};
/// The reference's default algorithm, `all`.
const UAV_ALL: Uav = Uav {
    name: "uav_all",
    forall: "all",
};

impl Decision for Uav {
    fn load(&self) -> String {
        json!({"id":0,"op":"load","name":self.name,"text":PROGRAM,"dynamic":DYNAMIC,
            "options":{"forall":self.forall}})
        .to_string()
    }
    fn facts(&self, id: u64) -> String {
        json!({"id":id,"op":"facts","name":self.name,"replace":DYNAMIC,"text":state(id / 2)})
            .to_string()
    }
    fn query(&self, id: u64) -> String {
        let name = self.name;
        format!(r#"{{"id":{id},"op":"query","name":"{name}","query":"{QUERY}",{AGENT_OPTS}}}"#)
    }
}

struct Pipe {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    line: String,
}

impl Pipe {
    fn start() -> Pipe {
        let mut child = spawn::server(env!("CARGO_BIN_EXE_vecsra-scasp"));
        let stdin = child.stdin.take().expect("stdin");
        let stdout = BufReader::new(child.stdout.take().expect("stdout"));
        Pipe {
            child,
            stdin,
            stdout,
            line: String::new(),
        }
    }
    /// One request line, its response parsed (as a client does).
    fn call(&mut self, req: &str) -> Value {
        self.stdin.write_all(req.as_bytes()).expect("write");
        self.stdin.write_all(b"\n").expect("write");
        self.stdin.flush().expect("flush");
        self.line.clear();
        self.stdout.read_line(&mut self.line).expect("read");
        let r: Value = serde_json::from_str(&self.line).expect("response JSON");
        assert_eq!(r["ok"], true, "{r}");
        r
    }
    /// A decision as the agent makes it (`vecsra-core`'s pipe reasoner): the `facts` and
    /// `query` lines written together, then both responses read.
    fn decision(&mut self, d: &dyn Decision, id: u64) -> Value {
        let mut lines = d.facts(id);
        lines.push('\n');
        lines.push_str(&d.query(id + 1));
        lines.push('\n');
        self.stdin.write_all(lines.as_bytes()).expect("write");
        self.stdin.flush().expect("flush");
        let mut last = Value::Null;
        for _ in 0..2 {
            self.line.clear();
            self.stdout.read_line(&mut self.line).expect("read");
            last = serde_json::from_str(&self.line).expect("response JSON");
            assert_eq!(last["ok"], true, "{last}");
        }
        last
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

/// The server in this process: parse a line, handle it, encode the response line.
struct InProc {
    svc: EngineService,
    started: Instant,
    out: Vec<u8>,
}

impl InProc {
    fn new() -> InProc {
        InProc {
            svc: EngineService::new(),
            started: Instant::now(),
            out: Vec::new(),
        }
    }
    fn call(&mut self, line: &str) -> usize {
        let env = parse_line(line);
        let req: Request = env.req.expect("valid request");
        let flag = Arc::new(AtomicBool::new(false));
        let ctx = Ctx {
            id: &env.id,
            cancel: &flag,
            requests: 0,
            started: self.started,
        };
        let body = match self.svc.handle(req, &ctx) {
            Ok(b) => b,
            Err(e) => panic!("request {line} failed: {e:?}"),
        };
        self.out.clear();
        Response::ok(env.id.clone(), body).write_line(&mut self.out);
        // (the pipe server frees the answers after writing the response, off the client's
        // wait; here they are freed inside the timed part)
        self.svc.after_response();
        self.out.len()
    }
    fn decision(&mut self, d: &dyn Decision, id: u64) -> usize {
        self.call(&d.facts(id));
        self.call(&d.query(id + 1))
    }
}

fn describe(name: &str, r: &Value) {
    let a = &r["answers"][0];
    eprintln!(
        "{name}: {} = {}, {} steps per decision, {} ms in the server's query, tree {} bytes",
        if a["text"]["A"].is_null() { "X" } else { "A" },
        if a["text"]["A"].is_null() {
            &a["text"]["X"]
        } else {
            &a["text"]["A"]
        },
        r["steps"],
        r["ms"],
        a["tree"].to_string().len()
    );
}

fn bench_server(c: &mut Criterion) {
    let mut pipe = Pipe::start();
    for d in [&Trivial as &dyn Decision, &UAV, &UAV_ALL] {
        pipe.call(&d.load());
    }
    describe("trivial", &pipe.decision(&Trivial, 1));
    describe("uav_cycle (forall=prev)", &pipe.decision(&UAV, 1));
    describe("uav_cycle (forall=all)", &pipe.decision(&UAV_ALL, 1));
    let mut inproc = InProc::new();
    for d in [&Trivial as &dyn Decision, &UAV] {
        inproc.call(&d.load());
    }

    let mut g = c.benchmark_group("roundtrip");
    g.measurement_time(Duration::from_secs(4)).sample_size(50);
    let mut id = 10;
    g.bench_function("ping_pipe", |b| {
        b.iter(|| {
            id += 1;
            black_box(pipe.call(&format!(r#"{{"id":{id},"op":"ping"}}"#)))
        })
    });
    g.bench_function("trivial_pipe", |b| {
        b.iter(|| {
            id += 2;
            black_box(pipe.decision(&Trivial, id))
        })
    });
    g.bench_function("trivial_in_process", |b| {
        b.iter(|| {
            id += 2;
            black_box(inproc.decision(&Trivial, id))
        })
    });
    g.finish();

    let mut g = c.benchmark_group("uav_cycle");
    g.measurement_time(Duration::from_secs(5)).sample_size(20);
    g.bench_function("decision_pipe", |b| {
        b.iter(|| {
            id += 2;
            black_box(pipe.decision(&UAV, id))
        })
    });
    g.bench_function("decision_pipe_forall_all", |b| {
        b.iter(|| {
            id += 2;
            black_box(pipe.decision(&UAV_ALL, id))
        })
    });
    g.bench_function("decision_in_process", |b| {
        b.iter(|| {
            id += 2;
            black_box(inproc.decision(&UAV, id))
        })
    });
    g.bench_function("query_only_in_process", |b| {
        b.iter(|| {
            id += 1;
            black_box(inproc.call(&UAV.query(id)))
        })
    });
    // one solve, then the answer's copy and encoding alone
    let mut p = DynProgram::load_str("uav", PROGRAM, &DYNAMIC).expect("uav_cycle.pl loads");
    p.replace_facts("drone_at/3", "drone_at(-100, -60, 12).")
        .expect("facts");
    let snap = p.snapshot();
    let q = parse_query("query", QUERY).expect("query parses");
    let (qt, ext) = compile_query(&snap.program, &q, true, false).expect("query compiles");
    let prog = match ext {
        None => snap.program.clone(),
        Some(symbols) => Arc::new(vecsra_scasp::compile::code::CompiledProgram {
            symbols,
            ..(*snap.program).clone()
        }),
    };
    let mut m = Machine::new(
        prog,
        Arc::new(qt),
        MachineOptions {
            forall: vecsra_scasp::solve::ForallAlgo::Prev,
            limits: Limits::default(),
            generic_duals: false,
            no_probes: false,
        },
    );
    assert_eq!(m.next_answer(), Stop::Answer);
    let a = build_answer(&m);
    let encoded = AnswerOut::new(1, a.clone(), false, Some((TreeMode::Mid, true)), 0, 0.0);
    eprintln!(
        "uav_cycle answer: {} model literals, {} bytes encoded with the agent's options",
        a.model.len(),
        encoded.to_raw().get().len()
    );
    g.bench_function("answer_build", |b| b.iter(|| black_box(build_answer(&m))));
    g.bench_function("answer_encode", |b| {
        b.iter_batched(
            || a.clone(),
            |a| {
                AnswerOut::new(1, a, false, Some((TreeMode::Mid, true)), 0, 0.0)
                    .to_raw()
                    .get()
                    .len()
            },
            BatchSize::SmallInput,
        )
    });
    g.finish();
}

criterion_group!(benches, bench_server);
criterion_main!(benches);
