//! Criterion bench of one VECSR-A decision over loopback TCP beside pipes (issue 9;
//! docs/scasp-engine.md §5.6 protocol, `server::tcp`).
//!
//! The same decisions as `benches/server.rs` (the agent's query options: `model:false`,
//! `tree:"mid"`, `tree_format:"compact"`): a `facts` request replacing the state, then a
//! `query` for the first answer, on the *trivial* program (`p(0).`, `p/1` dynamic, query
//! `p(X)`: the fixed cost of a round trip) and on `benches/programs/uav_cycle.pl` with its
//! drone state dynamic (16 state variants, so no iteration repeats the previous one; query
//! `choose_action(A, s0, goal(spray_all))`). Every transport talks to a separate
//! `vecsra-scasp` process, so the difference is the transport alone:
//!
//! - `.../pipe`: `vecsra-scasp --server`, requests on its stdin;
//! - `.../tcp_loopback`: `vecsra-scasp --listen 127.0.0.1:0`, one connection
//!   (`TCP_NODELAY` on both ends), no token;
//! - `.../tcp_loopback_token`: the same with `--token-file` (the token is checked once per
//!   connection, so this should equal the previous line).
//!
//! Groups: `trivial_transport/<transport>` and `decision_transport/<transport>`.
//!
//! Run: `cargo bench -p vecsra-scasp --bench tcp`.

#[path = "common/spawn.rs"]
mod spawn;

use criterion::{Criterion, criterion_group, criterion_main};
use serde_json::{Value, json};
use std::hint::black_box;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

#[path = "common/uav_decision.rs"]
mod uav_decision;
use uav_decision::{DYNAMIC, FORALL, PROGRAM, QUERY, state};

const BIN: &str = env!("CARGO_BIN_EXE_vecsra-scasp");
const TOKEN: &str = "bench-token-0123456789abcdef";

/// A server process and a line-oriented connection to it.
struct Link {
    child: Child,
    w: Box<dyn Write>,
    r: Box<dyn BufRead>,
    line: String,
}

impl Link {
    fn pipe() -> Link {
        let mut child = spawn::server(BIN);
        let w = Box::new(child.stdin.take().expect("stdin"));
        let r = Box::new(BufReader::new(child.stdout.take().expect("stdout")));
        Link {
            child,
            w,
            r,
            line: String::new(),
        }
    }

    fn tcp(token: bool) -> Link {
        let mut cmd = Command::new(BIN);
        cmd.args(["--listen", "127.0.0.1:0"]);
        if token {
            let f = std::env::temp_dir().join(format!("vecsra-bench-token-{}", std::process::id()));
            std::fs::write(&f, TOKEN).expect("write the token file");
            cmd.arg("--token-file").arg(f);
        }
        let mut child = cmd
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn vecsra-scasp --listen");
        let mut err = BufReader::new(child.stderr.take().expect("stderr"));
        let mut l = String::new();
        err.read_line(&mut l).expect("the listening line");
        let addr: SocketAddr = l
            .trim()
            .strip_prefix("vecsra-scasp: listening on ")
            .unwrap_or_else(|| panic!("unexpected: {l}"))
            .parse()
            .expect("an address");
        // Keep draining the connection log.
        std::thread::spawn(move || {
            let mut sink = Vec::new();
            let _ = err.read_to_end(&mut sink);
        });
        let s = TcpStream::connect(addr).expect("connect");
        s.set_nodelay(true).expect("nodelay");
        let w = Box::new(s.try_clone().expect("clone"));
        let r = Box::new(BufReader::new(s));
        let mut link = Link {
            child,
            w,
            r,
            line: String::new(),
        };
        if token {
            link.call(&json!({"id":"a","op":"auth","token":TOKEN}));
        }
        link
    }

    fn call(&mut self, v: &Value) -> Value {
        let mut s = v.to_string();
        s.push('\n');
        self.w.write_all(s.as_bytes()).expect("write");
        self.w.flush().expect("flush");
        self.line.clear();
        self.r.read_line(&mut self.line).expect("read");
        let r: Value = serde_json::from_str(&self.line).expect("response JSON");
        assert_eq!(r["ok"], true, "{r}");
        r
    }

    fn decision(&mut self, id: u64) -> Value {
        self.call(
            &json!({"id":id,"op":"facts","name":"uav","replace":DYNAMIC,"text":state(id / 2)}),
        );
        self.call(&agent_query(id + 1, "uav", QUERY))
    }

    fn trivial(&mut self, id: u64) -> Value {
        self.call(&json!({"id":id,"op":"facts","name":"t","replace":["p/1"],"text":format!("p({}).", id % 7)}));
        self.call(&agent_query(id + 1, "t", "p(X)"))
    }
}

/// A query with the agent's options (`vecsra-core` `reasoner::pipe`).
fn agent_query(id: u64, name: &str, query: &str) -> Value {
    json!({"id":id,"op":"query","name":name,"query":query,"max_answers":1,"timeout_ms":2000,
           "model":false,"tree":"mid","tree_format":"compact","human":false})
}

impl Drop for Link {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn bench_transports(c: &mut Criterion) {
    let mut links = Vec::new();
    for (name, mut link) in [
        ("pipe", Link::pipe()),
        ("tcp_loopback", Link::tcp(false)),
        ("tcp_loopback_token", Link::tcp(true)),
    ] {
        link.call(
            &json!({"id":0,"op":"load","name":"uav","text":PROGRAM,"dynamic":DYNAMIC,
            "options":{"forall":FORALL}}),
        );
        link.call(&json!({"id":0,"op":"load","name":"t","text":"p(0).","dynamic":["p/1"]}));
        let r = link.decision(1);
        eprintln!(
            "{name}: A = {}, {} steps per decision",
            r["answers"][0]["text"]["A"], r["steps"]
        );
        links.push((name, link));
    }
    let mut g = c.benchmark_group("trivial_transport");
    g.measurement_time(Duration::from_secs(3)).sample_size(50);
    let mut id = 10;
    for (name, link) in links.iter_mut() {
        g.bench_function(*name, |b| {
            b.iter(|| {
                id += 2;
                black_box(link.trivial(id))
            })
        });
    }
    g.finish();
    let mut g = c.benchmark_group("decision_transport");
    g.measurement_time(Duration::from_secs(5)).sample_size(20);
    for (name, link) in links.iter_mut() {
        g.bench_function(*name, |b| {
            b.iter(|| {
                id += 2;
                black_box(link.decision(id))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_transports);
criterion_main!(benches);
