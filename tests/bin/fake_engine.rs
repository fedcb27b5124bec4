//! A hostile fake engine for `tests/hostile_engine.rs` (docs/reliability.md §2.5): it speaks
//! just enough of the JSON-lines protocol (docs/scasp-engine.md §5.6) to be loaded, answers
//! the first query of its first life with `takeoff(100)` so that the drone is airborne, and
//! then answers every query the way `VECSRA_FAKE_MODE` says:
//!
//! - `deep`: a reply nested 100,000 levels deep (about 200 KB);
//! - `endless-line`: one reply line that never ends;
//! - `endless-stderr`: no reply, while stderr streams without end (lines and one endless line);
//! - `not-utf8`: a reply with bytes that are not UTF-8;
//! - `garbage`: a line that is not JSON;
//! - `reject`: a well-formed refusal (`"ok":false`) of every query;
//! - `deep-load`: the 100,000-deep reply to the first `load` already;
//! - `silent`: no reply at all;
//! - `trickle`: a valid reply, one byte a second;
//! - `crash-at=N`: a faithful engine that crashes. It runs the real engine named by
//!   `VECSRA_FAKE_REAL` (started with `--server`) and passes every line through, until the
//!   N-th query of its first life: then it exits at once without a reply, as a crashing
//!   engine would. Later lives pass everything through (fault injection for the restart
//!   path lives here, in a test engine, not in the agent).
//!
//! Started as `fake-engine --server` it serves stdin/stdout (a child of `vecsra-cli run
//! --engine PATH`); `VECSRA_FAKE_STATE` names a file whose existence means "not the first
//! life" (so a restarted engine misbehaves at once). Started as `fake-engine --listen` it
//! serves TCP on a free loopback port, prints `listening on ADDR` on stdout, and counts
//! queries over all its connections.

use std::io::{BufRead, BufReader, Read, Write};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::Duration;

static QUERIES: AtomicU32 = AtomicU32::new(0);

fn field<'a>(line: &'a str, key: &str) -> Option<&'a str> {
    let at = line.find(&format!("\"{key}\":"))? + key.len() + 3;
    let rest = &line[at..];
    let rest = rest.strip_prefix('"').unwrap_or(rest);
    let end = rest.find(['"', ',', '}']).unwrap_or(rest.len());
    Some(&rest[..end])
}

fn good_query(id: &str) -> String {
    format!(
        "{{\"id\":{id},\"ok\":true,\"status\":\"complete\",\"answers\":[{{\"n\":1,\
         \"text\":{{\"A\":\"takeoff(100)\"}},\"tree\":[\"query\",\"\",[]],\"steps\":1}}],\"ms\":0.1}}\n"
    )
}

/// Serves one stream; returns when the peer is gone or asks to shut down.
fn serve(input: impl Read, mut out: impl Write, mode: &str, first_life: bool) {
    let mut lines = BufReader::new(input);
    let mut l = String::new();
    loop {
        l.clear();
        match lines.read_line(&mut l) {
            Ok(0) | Err(_) => return,
            Ok(_) => {}
        }
        let id = field(&l, "id").unwrap_or("0").to_string();
        let reply = match field(&l, "op").unwrap_or("") {
            "auth" => format!("{{\"id\":{id},\"ok\":true}}\n"),
            "load" if mode == "deep-load" => {
                hostile(&mut out, "deep", &id);
                return;
            }
            "load" => format!(
                "{{\"id\":{id},\"ok\":true,\"warnings\":[],\"stats\":{{\"compile_ms\":0}}}}\n"
            ),
            "facts" => format!("{{\"id\":{id},\"ok\":true,\"facts\":1,\"version\":1}}\n"),
            "query" => {
                let n = QUERIES.fetch_add(1, Ordering::SeqCst);
                if n == 0 && first_life {
                    good_query(&id)
                } else {
                    hostile(&mut out, mode, &id);
                    return;
                }
            }
            _ => return,
        };
        if out
            .write_all(reply.as_bytes())
            .and_then(|_| out.flush())
            .is_err()
        {
            return;
        }
    }
}

/// Misbehaves on the query `id`, until the peer is gone (or for good).
fn hostile(out: &mut impl Write, mode: &str, id: &str) {
    let forever = || loop {
        std::thread::sleep(Duration::from_secs(3600));
    };
    match mode {
        "deep" => {
            let d = 100_000;
            let line = format!(
                "{{\"id\":{id},\"ok\":true,\"status\":\"complete\",\"answers\":[{{\"text\":\
                 {{\"A\":\"hover(1)\"}},\"tree\":{}{}}}]}}\n",
                "[\"p\",\"\",[".repeat(d),
                "]]".repeat(d)
            );
            let _ = out.write_all(line.as_bytes()).and_then(|_| out.flush());
            forever()
        }
        "endless-line" => {
            let _ = write!(out, "{{\"id\":{id},\"ok\":true,\"status\":\"");
            let chunk = vec![b'x'; 1 << 16];
            while out.write_all(&chunk).is_ok() {}
        }
        "not-utf8" => {
            let mut line = format!(
                "{{\"id\":{id},\"ok\":true,\"status\":\"complete\",\"answers\":[{{\"text\":{{\"A\":\""
            )
            .into_bytes();
            line.extend_from_slice(b"hover(\xff\xfe)\"}}]}\n");
            let _ = out.write_all(&line).and_then(|_| out.flush());
            forever()
        }
        "garbage" => {
            let _ = out
                .write_all(b"this is not a reply {{{ \n")
                .and_then(|_| out.flush());
            forever()
        }
        "trickle" => {
            for b in good_query(id).bytes() {
                if out.write_all(&[b]).and_then(|_| out.flush()).is_err() {
                    return;
                }
                std::thread::sleep(Duration::from_secs(1));
            }
            forever()
        }
        "reject" => {
            let _ = writeln!(
                out,
                "{{\"id\":{id},\"ok\":false,\"error\":{{\"kind\":\"hostile\",\
                 \"message\":\"no query today\"}}}}"
            );
            let _ = out.flush();
            forever()
        }
        // "silent", "endless-stderr" and anything else: no reply
        _ => forever(),
    }
}

/// `crash-at=N`: passes lines between stdin/stdout and the real engine, and exits before
/// the `crash_at`-th query of the first life.
fn proxy(crash_at: u32, first_life: bool) {
    use std::process::{Command, Stdio};
    let real = std::env::var_os("VECSRA_FAKE_REAL").expect("VECSRA_FAKE_REAL names the engine");
    let mut child = Command::new(real)
        .arg("--server")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("the real engine starts");
    let mut to_real = child.stdin.take().expect("piped stdin");
    let mut from_real = BufReader::new(child.stdout.take().expect("piped stdout"));
    let mut input = BufReader::new(std::io::stdin().lock());
    let mut out = std::io::stdout().lock();
    let (mut line, mut reply) = (String::new(), String::new());
    loop {
        line.clear();
        if !matches!(input.read_line(&mut line), Ok(n) if n > 0) {
            break;
        }
        let op = field(&line, "op").unwrap_or("");
        if op == "query" {
            let n = QUERIES.fetch_add(1, Ordering::SeqCst) + 1;
            if first_life && n == crash_at {
                let _ = child.kill();
                std::process::exit(70);
            }
        }
        if to_real
            .write_all(line.as_bytes())
            .and_then(|_| to_real.flush())
            .is_err()
            || op == "shutdown"
        {
            break;
        }
        reply.clear();
        if !matches!(from_real.read_line(&mut reply), Ok(n) if n > 0) {
            break;
        }
        if out
            .write_all(reply.as_bytes())
            .and_then(|_| out.flush())
            .is_err()
        {
            break;
        }
    }
    drop(to_real);
    let _ = child.wait();
}

fn main() {
    let mode = std::env::var("VECSRA_FAKE_MODE").unwrap_or_else(|_| "silent".into());
    if std::env::args().any(|a| a == "--listen") {
        let l = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
        println!("listening on {}", l.local_addr().expect("addr"));
        let _ = std::io::stdout().flush();
        for s in l.incoming().flatten() {
            let mode = mode.clone();
            std::thread::spawn(move || {
                if let Ok(r) = s.try_clone() {
                    serve(r, s, &mode, true);
                }
            });
        }
        return;
    }
    let state = std::env::var_os("VECSRA_FAKE_STATE").map(std::path::PathBuf::from);
    let first_life = state.as_ref().is_none_or(|p| !p.exists());
    if let Some(p) = &state {
        let _ = std::fs::write(p, b"alive");
    }
    if let Some(n) = mode.strip_prefix("crash-at=") {
        proxy(n.parse().expect("crash-at=N takes a number"), first_life);
        return;
    }
    if mode == "endless-stderr" {
        std::thread::spawn(|| {
            let mut e = std::io::stderr().lock();
            let line = [b'e'; 1000];
            let chunk = [b'z'; 1 << 16];
            for _ in 0..1000 {
                if e.write_all(&line).and_then(|_| e.write_all(b"\n")).is_err() {
                    return;
                }
            }
            while e.write_all(&chunk).is_ok() {}
        });
    }
    serve(
        std::io::stdin().lock(),
        std::io::stdout().lock(),
        &mode,
        first_life,
    );
    // A hostile mode returns only when the peer is gone.
}
