//! Helpers shared by the integration tests (and, through `#[path]`, the crate's own
//! `internal_tests`): timings zeroed, the reference system's paths, guarded child processes.
#![allow(dead_code)]

/// `s` with every timing (`(0.001 sec)`, `(0.001 seconds)`, `"time":0.001`) printed as 0.
pub fn zero_timings(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && i > 0 && (b[i - 1] == b'(' || b[i - 1] == b':') {
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_digit() || b[j] == b'.') {
                j += 1;
            }
            if s[j..].starts_with(" sec") || b[i - 1] == b':' && s[i..j].contains('.') {
                out.push('0');
                i = j;
                continue;
            }
        }
        out.push(b[i] as char);
        i += 1;
    }
    out
}

// ------------------------------------------------------------------ child processes

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// True under CI (`CI=true`), where a missing reference fails a test instead of skipping it.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// Skips test `what` (prints why) outside CI; fails it in CI.
pub fn unavailable(what: &str, why: &str) {
    if in_ci() {
        panic!("{what} cannot run in CI: {why}");
    }
    eprintln!("SKIPPED {what}: {why}");
}

/// The vendored reference s(CASP) (`VECSRA_SCASP_VENDOR`, or `shared/vendor/scasp` beside
/// the checkout).
pub fn vendor_dir() -> PathBuf {
    match std::env::var_os("VECSRA_SCASP_VENDOR") {
        Some(d) => PathBuf::from(d),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/vendor/scasp"),
    }
}

/// The reference's `prolog/` folder (`VECSRA_SCASP_LIB`, or the vendored one).
pub fn scasp_lib() -> PathBuf {
    match std::env::var_os("VECSRA_SCASP_LIB") {
        Some(d) => PathBuf::from(d),
        None => vendor_dir().join("prolog"),
    }
}

/// The SWI-Prolog binary (`VECSRA_SWIPL`, or `swipl`).
pub fn swipl() -> String {
    std::env::var("VECSRA_SWIPL").unwrap_or_else(|_| "swipl".into())
}

/// Writes `text` to `name` in this test process's folder `tag` under the temp dir.
pub fn program_file(tag: &str, name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vecsra-scasp-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::File::create(&p)
        .and_then(|mut f| f.write_all(text.as_bytes()))
        .expect("write program");
    p
}

/// A `/proc/PID/status` field in KiB (0 once the process is gone).
pub fn status_kb(pid: u32, field: &str) -> u64 {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    s.lines()
        .find_map(|l| l.strip_prefix(field))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0)
}

/// What a guarded child process did.
pub struct Run {
    /// Exit status; `None`: killed by the guard.
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
    /// Peak resident memory (`VmHWM`) as last read while it ran, KiB.
    pub peak_kb: u64,
}

/// The last 2,000 bytes of `s` (at a character boundary).
pub fn tail(s: &str) -> &str {
    let mut i = s.len().saturating_sub(2000);
    while !s.is_char_boundary(i) {
        i += 1;
    }
    &s[i..]
}

/// Runs `cmd` with no stdin, reading its output on threads (a large output cannot block
/// it), and kills it after `guard` (a hang guard, not a speed requirement). Panics when it
/// cannot start or ends by a signal.
pub fn run_guarded(mut cmd: Command, guard: Duration) -> Run {
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{cmd:?}: cannot start: {e}"));
    let read = |mut r: Box<dyn std::io::Read + Send>| {
        std::thread::spawn(move || {
            let mut s = Vec::new();
            let _ = r.read_to_end(&mut s);
            String::from_utf8_lossy(&s).into_owned()
        })
    };
    let t_out = read(Box::new(child.stdout.take().expect("stdout")));
    let t_err = read(Box::new(child.stderr.take().expect("stderr")));
    let start = Instant::now();
    let mut peak_kb = 0;
    let status = loop {
        peak_kb = peak_kb.max(status_kb(child.id(), "VmHWM:"));
        if let Some(st) = child.try_wait().expect("wait") {
            break Some(st);
        }
        if start.elapsed() > guard {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let stdout = t_out.join().unwrap_or_default();
    let stderr = t_err.join().unwrap_or_default();
    let code = status.map(|st| {
        st.code().unwrap_or_else(|| {
            panic!(
                "{cmd:?} ended by a signal ({st:?}); stderr tail: {}",
                tail(&stderr)
            )
        })
    });
    Run {
        code,
        stdout,
        stderr,
        peak_kb,
    }
}

/// Whether `swipl --version` runs.
pub fn swipl_runs(swipl: &str) -> bool {
    Command::new(swipl)
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

// ------------------------------------------------------------------ a TCP client

use std::io::{BufRead, BufReader, Read};
use std::net::{SocketAddr, TcpStream};

/// A JSON-lines client of the TCP server.
pub struct Client {
    pub w: TcpStream,
    pub r: BufReader<TcpStream>,
}

impl Client {
    /// Connects to `addr`; a read waits at most `read_timeout`.
    pub fn connect(addr: SocketAddr, read_timeout: Duration) -> Client {
        let s = TcpStream::connect(addr).expect("connect");
        s.set_read_timeout(Some(read_timeout)).unwrap();
        Client {
            w: s.try_clone().unwrap(),
            r: BufReader::new(s),
        }
    }

    pub fn send_raw(&mut self, b: &[u8]) {
        self.w.write_all(b).expect("write");
    }

    /// Sends `v` as one line.
    pub fn send(&mut self, v: &serde_json::Value) {
        self.send_raw(format!("{v}\n").as_bytes());
    }

    /// The next line, or `None` at the end of the stream (or a reset); another read error
    /// (a timeout) fails the test.
    pub fn recv(&mut self) -> Option<serde_json::Value> {
        let mut l = String::new();
        match self.r.read_line(&mut l) {
            Ok(0) => None,
            Ok(_) => Some(serde_json::from_str(&l).unwrap_or_else(|e| panic!("{e}: {l}"))),
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionReset => None,
            Err(e) => panic!("read: {e}"),
        }
    }

    /// The next line, or `None` when none comes (the end, any read error, a timeout).
    pub fn recv_or_none(&mut self) -> Option<serde_json::Value> {
        let mut l = String::new();
        match self.r.read_line(&mut l) {
            Ok(0) | Err(_) => None,
            Ok(_) => Some(serde_json::from_str(&l).unwrap_or_else(|e| panic!("{e}: {l}"))),
        }
    }

    /// Sends `v` and reads its response.
    pub fn call(&mut self, v: serde_json::Value) -> serde_json::Value {
        self.send(&v);
        self.recv().expect("a response")
    }

    /// Fails unless the server has closed the stream with nothing more sent.
    pub fn assert_closed(&mut self) {
        let mut rest = Vec::new();
        let _ = self.r.read_to_end(&mut rest);
        assert!(rest.is_empty(), "{}", String::from_utf8_lossy(&rest));
    }
}

/// `BIN --server ARGS` (`BIN`: the built `vecsra-scasp`) with piped stdin and stdout,
/// stderr dropped.
pub fn spawn_server(bin: &str, args: &[&str]) -> std::process::Child {
    Command::new(bin)
        .arg("--server")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn vecsra-scasp --server")
}

/// The address a `vecsra-scasp --listen` child (stderr piped) says it listens on, from its
/// first stderr line; the rest of its stderr is read away on a thread.
pub fn listening_addr(child: &mut std::process::Child) -> SocketAddr {
    let mut err = BufReader::new(child.stderr.take().expect("stderr piped"));
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    let addr: SocketAddr = line
        .trim()
        .strip_prefix("vecsra-scasp: listening on ")
        .unwrap_or_else(|| panic!("{line}"))
        .parse()
        .unwrap();
    std::thread::spawn(move || for _ in err.lines() {});
    addr
}
