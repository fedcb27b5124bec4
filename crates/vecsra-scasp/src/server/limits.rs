//! The server's memory bounds (docs/reliability.md §3): per request, per connection and in
//! total, with the flags that set them ([`take_flags`]) and the watchdog that stops running
//! queries when the process passes its total ([`MemoryGuard`]).
//!
//! What each bound covers:
//!
//! - **A request** ([`MemoryLimits::request`], `--max-request-bytes`, default 1 GiB): its
//!   line (the line bound is at most this), the compiled size of a `load` or `facts` text,
//!   estimated before anything is parsed as [`LOAD_BYTES_PER_BYTE`] bytes per byte of text
//!   (the measured worst case: docs/reliability.md §3.3), the heap of a query (its cell cap
//!   is at most a quarter of this, and at most [`super::handler::DEFAULT_MAX_CELLS`]) and the
//!   encoded answers of a query (at most a quarter of this: past it the query stops with
//!   status `limit` and the answers found so far).
//! - **A connection** ([`MemoryLimits::connection`], `--max-connection-bytes`, default 2 GiB;
//!   stdio is one connection): the estimated size of the programs it holds plus the `load`
//!   being made; its queued request lines are bounded separately
//!   ([`super::transport::ServeOptions::max_queue_bytes`]).
//! - **The process** ([`MemoryLimits::total`], `--max-memory-bytes`, default 3 GiB): its
//!   resident memory (`VmRSS`). A `load` or `facts` whose estimate does not fit beside the
//!   resident memory, and any query that starts while the process is over the bound, is
//!   refused; a running query is stopped (status `limit`) by the watchdog, which samples the
//!   resident size every [`WATCH_EVERY`] while queries run.
//!
//! A request past a bound is answered with an error of kind `memory_limit` naming the bound
//! and its flag, and the server goes on serving.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, Weak};
use std::time::Duration;

/// Default bound of one request (1 GiB).
pub const DEFAULT_MAX_REQUEST_BYTES: u64 = 1 << 30;
/// Default bound of one connection (2 GiB).
pub const DEFAULT_MAX_CONNECTION_BYTES: u64 = 2 << 30;
/// Default bound of the whole process (3 GiB).
pub const DEFAULT_MAX_MEMORY_BYTES: u64 = 3 << 30;
/// Smallest value a memory flag accepts (1 MiB).
pub const MIN_MEMORY_BYTES: u64 = 1 << 20;
/// Estimated bytes of a compiled program per byte of its text: above the worst case
/// measured on the release build (peak resident size of a `load` per byte of its text: 468
/// for `p(a).` repeated, 417 for distinct atoms `pN.`, 305 for `p(N).`, 257 for
/// `fact(N, aK).`, 238 for rules; docs/reliability.md §3.3).
pub const LOAD_BYTES_PER_BYTE: u64 = 512;
/// Bytes of one heap cell of the solver.
pub const CELL_BYTES: u64 = 16;
/// How often the watchdog samples the resident size while a query runs.
pub const WATCH_EVERY: Duration = Duration::from_millis(10);

/// The three memory bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MemoryLimits {
    /// One request, bytes.
    pub request: u64,
    /// One connection (stdio: the session), bytes.
    pub connection: u64,
    /// The process's resident memory, bytes.
    pub total: u64,
}

impl Default for MemoryLimits {
    fn default() -> Self {
        MemoryLimits {
            request: DEFAULT_MAX_REQUEST_BYTES,
            connection: DEFAULT_MAX_CONNECTION_BYTES,
            total: DEFAULT_MAX_MEMORY_BYTES,
        }
    }
}

impl MemoryLimits {
    /// The estimated compiled size of `text_bytes` bytes of program or fact text.
    pub fn load_estimate(text_bytes: u64) -> u64 {
        text_bytes.saturating_mul(LOAD_BYTES_PER_BYTE)
    }

    /// The most text one `load` may bring (its estimate within the request bound).
    pub fn max_text_bytes(&self) -> u64 {
        self.request / LOAD_BYTES_PER_BYTE
    }

    /// The heap cap of a query, in cells: at most `default`, and a quarter of the request
    /// bound.
    pub fn max_cells(&self, default: usize) -> usize {
        let cells = self.request / 4 / CELL_BYTES;
        usize::try_from(cells)
            .unwrap_or(usize::MAX)
            .min(default)
            .max(1)
    }

    /// The most bytes of encoded answers one query may return.
    pub fn max_answer_bytes(&self) -> usize {
        usize::try_from(self.request / 4).unwrap_or(usize::MAX)
    }

    /// The longest request line: `max_line`, and at most the request bound.
    pub fn max_line(&self, max_line: usize) -> usize {
        usize::try_from(self.request)
            .unwrap_or(usize::MAX)
            .min(max_line)
    }
}

/// Why a flag was refused.
#[derive(Debug, thiserror::Error)]
pub enum FlagError {
    /// A flag without its value.
    #[error("ERROR: {flag} needs a value")]
    Missing {
        /// The flag.
        flag: &'static str,
    },
    /// A value that is not a number in range.
    #[error("ERROR: {flag} {value}: expected a whole number from {min} to {max}")]
    Range {
        /// The flag.
        flag: &'static str,
        /// The value given.
        value: String,
        /// Smallest accepted.
        min: u64,
        /// Largest accepted.
        max: u64,
    },
}

/// The server's own flags, taken out of the command line before the rest is read.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ServerFlags {
    /// `--max-request-bytes N`.
    pub request: Option<u64>,
    /// `--max-connection-bytes N`.
    pub connection: Option<u64>,
    /// `--max-memory-bytes N`.
    pub total: Option<u64>,
    /// `--max-queue N`: requests that may wait behind the running one.
    pub queue: Option<usize>,
}

impl ServerFlags {
    /// The memory bounds these flags set (the defaults for the others).
    pub fn memory(&self) -> MemoryLimits {
        let d = MemoryLimits::default();
        MemoryLimits {
            request: self.request.unwrap_or(d.request),
            connection: self.connection.unwrap_or(d.connection),
            total: self.total.unwrap_or(d.total),
        }
    }
}

/// The usage lines of the server's own flags.
pub const USAGE: &str = "\
Server limits (--server and --listen; docs/reliability.md §3):
  --max-request-bytes N     memory of one request (default 1 GiB)
  --max-connection-bytes N  memory of one connection's programs (default 2 GiB)
  --max-memory-bytes N      resident memory of the whole server (default 3 GiB)
  --max-queue N             requests waiting behind the running one (default 64)
";

/// Removes the server's flags (and their values) from `args`, returning them; the other
/// arguments stay in order.
///
/// # Errors
/// A flag without a value, or a value that is not a whole number in range (memory: 1 MiB to
/// 2^50 bytes; queue: 1 to 100,000).
pub fn take_flags(args: &mut Vec<String>) -> Result<ServerFlags, FlagError> {
    const MAX_MEMORY: u64 = 1 << 50;
    let mut f = ServerFlags::default();
    let mut rest = Vec::with_capacity(args.len());
    let mut it = std::mem::take(args).into_iter();
    while let Some(a) = it.next() {
        let (flag, min, max): (&'static str, u64, u64) = match a.as_str() {
            "--max-request-bytes" => ("--max-request-bytes", MIN_MEMORY_BYTES, MAX_MEMORY),
            "--max-connection-bytes" => ("--max-connection-bytes", MIN_MEMORY_BYTES, MAX_MEMORY),
            "--max-memory-bytes" => ("--max-memory-bytes", MIN_MEMORY_BYTES, MAX_MEMORY),
            "--max-queue" => ("--max-queue", 1, 100_000),
            _ => {
                rest.push(a);
                continue;
            }
        };
        let value = it.next().ok_or(FlagError::Missing { flag })?;
        let n = value
            .parse::<u64>()
            .ok()
            .filter(|n| (min..=max).contains(n))
            .ok_or_else(|| FlagError::Range {
                flag,
                value: value.clone(),
                min,
                max,
            })?;
        match flag {
            "--max-request-bytes" => f.request = Some(n),
            "--max-connection-bytes" => f.connection = Some(n),
            "--max-memory-bytes" => f.total = Some(n),
            _ => f.queue = Some(usize::try_from(n).unwrap_or(usize::MAX)),
        }
    }
    *args = rest;
    Ok(f)
}

/// The resident size of this process in bytes (`/proc/self/statm`; `None` elsewhere).
pub fn resident_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = s.split_whitespace().nth(1)?.parse().ok()?;
    // SAFETY: sysconf only reads a system constant.
    let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) };
    Some(pages.saturating_mul(u64::try_from(page).unwrap_or(4096)))
}

/// A query the watchdog watches: its cancel flag, and whether the watchdog set it.
struct Watched {
    cancel: Arc<AtomicBool>,
    tripped: Arc<AtomicBool>,
}

#[derive(Default)]
struct Watch {
    queries: Vec<(u64, Watched)>,
    next: u64,
}

/// The process's total bound: admission checks and the watchdog of running queries. One per
/// server (stdio: the process; TCP: shared by every connection).
pub struct MemoryGuard {
    limits: MemoryLimits,
    watch: Mutex<Watch>,
    wake: Condvar,
}

/// A query being watched ([`MemoryGuard::watch`]); unwatched when dropped.
pub struct Watching {
    guard: Arc<MemoryGuard>,
    key: u64,
    tripped: Arc<AtomicBool>,
}

impl Watching {
    /// True when the watchdog stopped the query (the process passed its bound).
    pub fn tripped(&self) -> bool {
        self.tripped.load(Ordering::SeqCst)
    }
}

impl Drop for Watching {
    fn drop(&mut self) {
        let mut w = self.guard.watch.lock().unwrap_or_else(|p| p.into_inner());
        w.queries.retain(|(k, _)| *k != self.key);
    }
}

impl MemoryGuard {
    /// A guard of `limits.total`, with its watchdog thread (which ends with the guard).
    pub fn new(limits: MemoryLimits) -> Arc<MemoryGuard> {
        let g = Arc::new(MemoryGuard {
            limits,
            watch: Mutex::new(Watch::default()),
            wake: Condvar::new(),
        });
        let weak = Arc::downgrade(&g);
        let started = std::thread::Builder::new()
            .name("scasp-memory-watch".into())
            .stack_size(64 << 10)
            .spawn(move || watchdog(&weak));
        if let Err(e) = started {
            // without the watchdog the admission checks and the heap caps still hold
            eprintln!("vecsra-scasp: cannot start the memory watchdog: {e}");
        }
        g
    }

    /// Watches a running query: when the process passes its bound, `cancel` is set and
    /// [`Watching::tripped`] becomes true.
    pub fn watch(self: &Arc<Self>, cancel: Arc<AtomicBool>) -> Watching {
        let tripped = Arc::new(AtomicBool::new(false));
        let mut w = self.watch.lock().unwrap_or_else(|p| p.into_inner());
        let key = w.next;
        w.next += 1;
        w.queries.push((
            key,
            Watched {
                cancel,
                tripped: tripped.clone(),
            },
        ));
        drop(w);
        self.wake.notify_all();
        Watching {
            guard: self.clone(),
            key,
            tripped,
        }
    }

    /// `Ok` when `extra` more bytes fit beside the process's resident memory, else the
    /// resident size.
    pub fn admit(&self, extra: u64) -> Result<(), u64> {
        match resident_bytes() {
            Some(rss) if rss.saturating_add(extra) > self.limits.total => Err(rss),
            _ => Ok(()),
        }
    }
}

fn watchdog(weak: &Weak<MemoryGuard>) {
    loop {
        let Some(g) = weak.upgrade() else { return };
        let w = g.watch.lock().unwrap_or_else(|p| p.into_inner());
        if w.queries.is_empty() {
            // idle: wake for a new query, or now and then to see whether the guard is gone
            let r = g.wake.wait_timeout(w, Duration::from_millis(500));
            drop(r);
            continue;
        }
        drop(w);
        if resident_bytes().is_some_and(|rss| rss > g.limits.total) {
            let w = g.watch.lock().unwrap_or_else(|p| p.into_inner());
            for (_, q) in &w.queries {
                q.tripped.store(true, Ordering::SeqCst);
                q.cancel.store(true, Ordering::SeqCst);
            }
        }
        drop(g);
        std::thread::sleep(WATCH_EVERY);
    }
}

/// MiB, for messages.
pub fn mib(bytes: u64) -> String {
    let m = bytes as f64 / f64::from(1u32 << 20);
    if m >= 10.0 {
        format!("{m:.0} MiB")
    } else {
        format!("{m:.1} MiB")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_are_taken_out_and_checked() {
        let mut a: Vec<String> = [
            "--server",
            "--max-request-bytes",
            "2097152",
            "-s0",
            "--max-queue",
            "3",
        ]
        .map(String::from)
        .to_vec();
        let f = take_flags(&mut a).unwrap();
        assert_eq!(a, ["--server", "-s0"]);
        assert_eq!(f.request, Some(2 << 20));
        assert_eq!(f.queue, Some(3));
        assert_eq!(f.memory().total, DEFAULT_MAX_MEMORY_BYTES);
        for bad in [
            vec!["--max-memory-bytes"],
            vec!["--max-memory-bytes", "10"],
            vec!["--max-memory-bytes", "18446744073709551615"],
            vec!["--max-queue", "0"],
            vec!["--max-connection-bytes", "-5"],
        ] {
            let mut a: Vec<String> = bad.iter().map(|s| s.to_string()).collect();
            let e = take_flags(&mut a).unwrap_err().to_string();
            assert!(e.starts_with("ERROR: --max-"), "{e}");
        }
    }

    #[test]
    fn derived_bounds() {
        let m = MemoryLimits {
            request: 64 << 20,
            ..MemoryLimits::default()
        };
        assert_eq!(m.max_cells(usize::MAX), (16 << 20) / 16);
        assert_eq!(m.max_cells(10), 10);
        assert_eq!(m.max_line(usize::MAX), 64 << 20);
        assert_eq!(m.max_line(100), 100);
        assert_eq!(m.max_text_bytes(), (64 << 20) / LOAD_BYTES_PER_BYTE);
        assert!(resident_bytes().is_some_and(|r| r > 0));
    }

    #[test]
    fn the_watchdog_stops_queries_past_the_total() {
        let g = MemoryGuard::new(MemoryLimits {
            total: MIN_MEMORY_BYTES, // any test process is larger
            ..MemoryLimits::default()
        });
        assert!(g.admit(0).is_err());
        let flag = Arc::new(AtomicBool::new(false));
        let w = g.watch(flag.clone());
        let t = std::time::Instant::now();
        while !w.tripped() && t.elapsed() < Duration::from_secs(60) {
            std::thread::sleep(Duration::from_millis(5));
        }
        assert!(w.tripped() && flag.load(Ordering::SeqCst));
        let roomy = MemoryGuard::new(MemoryLimits {
            total: 1 << 50,
            ..MemoryLimits::default()
        });
        assert!(roomy.admit(1 << 20).is_ok());
    }
}
