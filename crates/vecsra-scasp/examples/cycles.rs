//! Memory check of the server over many control cycles (issue 4: "memory stays flat over
//! 100,000 consecutive cycles; print the peak RSS").
//!
//! Spawns `vecsra-scasp --server`, loads `benches/programs/uav_cycle.pl` with its drone
//! state dynamic, and runs N cycles (default 100,000) of one `facts` request (a new state)
//! and one `choose_action` query with the agent's options (`vecsra-core` `reasoner::pipe`:
//! first answer, no model, the default tree in compact form). Every N/10 cycles it reads
//! the child's `VmRSS` and `VmHWM` from `/proc/<pid>/status` and prints them; at the end
//! it prints the peak RSS and exits
//! non-zero when memory did not stay flat: the RSS at the end must be within 10 % + 4 MiB of
//! the RSS after the first tenth (the warm-up: caches, allocator arenas).
//!
//! Run (release, the server binary must be built first):
//! `cargo build --release -p vecsra-scasp && cargo run --release -p vecsra-scasp --example cycles [N] [path/to/vecsra-scasp] [QUERY]`.
//! Without a path (or with `-`), the binary next to this example's folder is used
//! (`target/release/vecsra-scasp`). QUERY replaces `choose_action(A, s0, goal(spray_all))`
//! (e.g. `legal_action(A, s0)` for a cheaper query when 100,000 full decisions would take
//! too long on a loaded machine; the fact swap and recompile per cycle are the same).

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, ExitCode, Stdio};
use std::time::Instant;

// the tests' helpers: this example reads /proc through `common::status_kb`
#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../benches/common/uav_decision.rs"]
mod uav_decision;
use uav_decision::{DYNAMIC, FORALL, PROGRAM, QUERY, state};

/// `(VmRSS, VmHWM)` of process `pid` in KiB.
fn status_kb(pid: u32) -> (u64, u64) {
    (
        common::status_kb(pid, "VmRSS:"),
        common::status_kb(pid, "VmHWM:"),
    )
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: u64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(100_000);
    let query = args.get(2).cloned().unwrap_or_else(|| QUERY.into());
    let bin = args
        .get(1)
        .filter(|a| *a != "-")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            let exe = std::env::current_exe().expect("current exe");
            exe.parent()
                .and_then(|p| p.parent())
                .map(|p| p.join("vecsra-scasp"))
                .expect("target dir")
        });
    let mut child = match Command::new(&bin)
        .arg("--server")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
    {
        Ok(c) => c,
        Err(e) => {
            eprintln!(
                "cannot start {}: {e} (build it first: cargo build --release -p vecsra-scasp)",
                bin.display()
            );
            return ExitCode::from(2);
        }
    };
    let pid = child.id();
    let mut stdin = child.stdin.take().expect("stdin");
    let mut stdout = BufReader::new(child.stdout.take().expect("stdout"));
    let mut line = String::new();
    let mut call = |v: Value| -> Value {
        let mut s = v.to_string();
        s.push('\n');
        stdin.write_all(s.as_bytes()).expect("write");
        stdin.flush().expect("flush");
        line.clear();
        stdout.read_line(&mut line).expect("read");
        serde_json::from_str(&line).expect("response JSON")
    };
    let r = call(
        json!({"id":0,"op":"load","text":PROGRAM,"dynamic":DYNAMIC,"options":{"forall":FORALL}}),
    );
    assert_eq!(r["ok"], true, "{r}");
    println!(
        "server {} (pid {pid}), {n} cycles of facts + `{query}`",
        bin.display()
    );
    println!(
        "{:>9} {:>10} {:>10} {:>12}",
        "cycle", "VmRSS kB", "VmHWM kB", "µs/cycle"
    );
    let tenth = (n / 10).max(1);
    let mut warm_rss = 0;
    let mut t = Instant::now();
    let mut actions = std::collections::BTreeMap::new();
    for i in 1..=n {
        let r = call(json!({"id":2*i,"op":"facts","replace":DYNAMIC,"text":state(i)}));
        assert_eq!(r["ok"], true, "{r}");
        let r = call(
            json!({"id":2*i+1,"op":"query","query":query,"max_answers":1,
            "timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false}),
        );
        assert_eq!(r["ok"], true, "{r}");
        let a = r["answers"][0]["text"]["A"]
            .as_str()
            .unwrap_or("none")
            .to_string();
        *actions.entry(a).or_insert(0u64) += 1;
        if i % tenth == 0 {
            let (rss, hwm) = status_kb(pid);
            let us = t.elapsed().as_secs_f64() * 1e6 / tenth as f64;
            t = Instant::now();
            println!("{i:>9} {rss:>10} {hwm:>10} {us:>12.1}");
            if i == tenth {
                warm_rss = rss;
            }
        }
    }
    let (rss, hwm) = status_kb(pid);
    let _ = call(json!({"id":"bye","op":"shutdown"}));
    let _ = child.wait();
    println!("actions chosen: {actions:?}");
    println!(
        "peak RSS (VmHWM) of the server over {n} cycles: {hwm} kB; RSS at the end {rss} kB, after warm-up {warm_rss} kB"
    );
    let limit = warm_rss + warm_rss / 10 + 4096;
    if rss > limit {
        println!("NOT FLAT: RSS grew from {warm_rss} kB to {rss} kB (limit {limit} kB)");
        return ExitCode::from(1);
    }
    println!("flat: RSS stayed within {limit} kB");
    ExitCode::SUCCESS
}
