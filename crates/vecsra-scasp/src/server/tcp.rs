//! The JSON-lines server over TCP: `vecsra-scasp --listen ADDR:PORT` (issue 9; the
//! protocol is docs/scasp-engine.md §5.6, exactly as `--server` speaks it on stdin/stdout).
//!
//! The paper runs the s(CASP) reasoner as a separate server process that the agent reaches
//! over TCP. This module serves the *same* request handling as `--server` — one
//! [`EngineService`] driven by [`serve_with_options`] — on each accepted socket instead of
//! stdin/stdout, with what a network service needs and the original harness lacked:
//!
//! - **Loopback by default.** [`TcpServer::bind`] refuses any address that is not
//!   loopback unless a token is configured ([`TcpError::TokenRequired`]).
//! - **A shared token.** With a token (`--token-file FILE`: the file's text without its
//!   trailing whitespace, at least [`MIN_TOKEN_BYTES`] bytes), the first line of every
//!   connection must be `{"op":"auth","token":"..."}` (an `id` is optional and echoed).
//!   The token is compared in constant time. Success answers
//!   `{"id":..,"ok":true,"auth":true}`; anything else answers one error line of kind
//!   `auth_failed` and closes the connection. Without a configured token an `auth` first
//!   line is accepted and answered the same way (clients may always send one); any other
//!   first line is served as a request.
//! - **One session per connection.** Each connection has its own thread and its own
//!   [`EngineService`]: its programs and fact versions are invisible to other clients. At
//!   most `max_connections` sessions are served at once; one more is answered with an error
//!   of kind `busy` and closed. As many more connections may be waiting for their first
//!   line; one more closes the one waiting longest when it has waited a second (`busy`),
//!   so that slow or silent peers cannot lock out a client that presents its token at once
//!   (in a burst of fresh connections the new one is refused `busy` instead). A connection thread's stack
//!   is [`CONNECTION_STACK_BYTES`] (the engine's walks grow theirs on the heap), and a
//!   connection whose thread cannot start is answered `busy` too, never dropped silently.
//! - **Bounds.** A line longer than `max_line_bytes` is skipped and answered with a
//!   `bad_request` naming the limit; a `load` text or a `facts` text over
//!   `max_program_bytes` is answered with an error of kind `too_large`; a connection
//!   holds at most [`MAX_PROGRAMS_PER_CONNECTION`] programs; the memory bounds of
//!   `server::limits` hold per request, per connection and for the whole process
//!   (`memory_limit`). In each case the connection goes on serving.
//! - **No file-system access.** `load` with `files` and `#include` are refused
//!   ([`EngineService::without_files`]): a remote client must not read the server's files.
//! - **Absolute deadlines.** With a token, the first line must come within `auth_timeout`
//!   (10 s) of the accept. After it, when `idle_timeout` passes from the last complete
//!   request (a whole line read, or a response written) while no request of the connection
//!   runs, the server writes `{"id":null,"ok":false,"error":{"kind":"idle_timeout",...}}`
//!   and closes it. Bytes that do not complete a line move neither deadline. A client that
//!   does not read its answers for `idle_timeout` is disconnected too.
//! - **A client may vanish at any time.** When its input ends (or the socket fails) the
//!   connection's running and queued requests are cancelled (`cancel_on_eof`), the
//!   session is dropped, and the server goes on serving the other clients.
//! - **`shutdown` ends the connection, not the server** (other clients may be using it);
//!   the server process stops on a signal.
//!
//! DIVERGENCE: the original VECSR-A harness sent the whole program with every query over an
//! unframed, unauthenticated socket; here a connection loads its programs once and the
//! messages are the framed JSON lines of docs/scasp-engine.md §5.6.

use super::EngineService;
use super::limits::{MemoryGuard, MemoryLimits};
use super::transport::{
    Activity, Ctx, DEFAULT_MAX_QUEUE, DEFAULT_MAX_QUEUE_BYTES, MAX_LINE_CAP, ServeOptions, Service,
    serve_with_options,
};
use super::wire::{AuthResp, Body, ErrorBody, Id, Request, Response};
use serde_json::Value;
use std::collections::{HashMap, HashSet, VecDeque};
use std::io::{self, BufRead, BufReader, Read, Write};
use std::net::{Shutdown, SocketAddr, TcpListener, TcpStream, ToSocketAddrs};
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Default longest request line over TCP (16 MiB).
pub const DEFAULT_MAX_LINE_BYTES: usize = 16 << 20;
/// Default largest `load`/`facts` text over TCP (8 MiB).
pub const DEFAULT_MAX_PROGRAM_BYTES: usize = 8 << 20;
/// Default idle timeout (5 minutes).
pub const DEFAULT_IDLE_TIMEOUT: Duration = Duration::from_secs(300);
/// Default number of connections served at once.
pub const DEFAULT_MAX_CONNECTIONS: usize = 32;
/// Programs one connection may hold (distinct `load` names).
pub const MAX_PROGRAMS_PER_CONNECTION: usize = 16;
/// Shortest accepted token, in bytes.
pub const MIN_TOKEN_BYTES: usize = 16;
/// How long a connection waits for its first line before one more arriving may close it.
const EVICT_AFTER: Duration = Duration::from_secs(1);
/// Longest first line of a connection when a token is required (its `auth` line).
pub const MAX_AUTH_LINE_BYTES: usize = 64 << 10;
/// Default time a connection has, from its accept, to present its token.
pub const DEFAULT_AUTH_TIMEOUT: Duration = Duration::from_secs(10);
/// Stack of a connection thread. The recursive walks over terms grow their stack on the
/// heap when it runs low (`crate::stack`), so this only sets where they start doing so;
/// small, so that hundreds of connections do not reserve gigabytes of address space.
pub const CONNECTION_STACK_BYTES: usize = 8 << 20;

/// Why the TCP server cannot start (or a token cannot be read).
#[derive(Debug, thiserror::Error)]
pub enum TcpError {
    /// The address does not parse or resolve.
    #[error("--listen {addr}: not an ADDR:PORT address ({message})")]
    BadAddress {
        /// The address as given.
        addr: String,
        /// Why.
        message: String,
    },
    /// A non-loopback address without a token.
    #[error(
        "--listen {addr}: refusing to serve on a non-loopback address without a token; \
         give --token-file FILE (a shared secret of at least {MIN_TOKEN_BYTES} bytes), \
         or listen on 127.0.0.1"
    )]
    TokenRequired {
        /// The address as given.
        addr: String,
    },
    /// The token file cannot be read.
    #[error("--token-file {path}: cannot read the token: {source}")]
    TokenFile {
        /// The file.
        path: String,
        /// The cause.
        #[source]
        source: io::Error,
    },
    /// The token is too short (or empty).
    #[error(
        "--token-file {path}: the token has {len} bytes; at least {MIN_TOKEN_BYTES} are required"
    )]
    WeakToken {
        /// The file.
        path: String,
        /// Its length without trailing whitespace.
        len: usize,
    },
    /// Binding failed.
    #[error("--listen {addr}: cannot listen: {source}")]
    Bind {
        /// The address as given.
        addr: String,
        /// The cause.
        #[source]
        source: io::Error,
    },
}

/// A shared secret (its bytes are never printed).
#[derive(Clone, PartialEq, Eq)]
pub struct Token(Vec<u8>);

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Token(<{} bytes>)", self.0.len())
    }
}

impl Token {
    /// A token from its text (trailing whitespace removed).
    ///
    /// # Errors
    /// [`TcpError::WeakToken`] when shorter than [`MIN_TOKEN_BYTES`]; `origin` names it.
    pub fn new(text: &str, origin: &str) -> Result<Token, TcpError> {
        let t = text.trim_end();
        if t.len() < MIN_TOKEN_BYTES {
            return Err(TcpError::WeakToken {
                path: origin.to_string(),
                len: t.len(),
            });
        }
        Ok(Token(t.as_bytes().to_vec()))
    }

    /// Reads a token file: its text without trailing whitespace.
    ///
    /// # Errors
    /// An unreadable file or a weak token.
    pub fn from_file(path: &Path) -> Result<Token, TcpError> {
        let text = std::fs::read_to_string(path).map_err(|source| TcpError::TokenFile {
            path: path.display().to_string(),
            source,
        })?;
        Token::new(&text, &path.display().to_string())
    }

    /// The token's text (to send it).
    pub fn as_str(&self) -> &str {
        std::str::from_utf8(&self.0).unwrap_or("")
    }

    /// Compares with `other` in time that depends only on the lengths.
    pub fn matches(&self, other: &[u8]) -> bool {
        ct_eq(&self.0, other)
    }
}

/// Constant-time equality: every byte of the longer input is visited whatever differs.
pub fn ct_eq(a: &[u8], b: &[u8]) -> bool {
    let n = a.len().max(b.len());
    let mut diff = (a.len() ^ b.len()) as u64;
    for i in 0..n {
        let x = a.get(i).copied().unwrap_or(0);
        let y = b.get(i).copied().unwrap_or(0);
        diff |= u64::from(std::hint::black_box(x ^ y));
    }
    std::hint::black_box(diff) == 0
}

/// How the TCP server runs.
#[derive(Clone, Debug)]
pub struct TcpOptions {
    /// `ADDR:PORT` (port 0: any free port; see [`TcpServer::local_addr`]).
    pub addr: String,
    /// The shared token; required for non-loopback addresses.
    pub token: Option<Token>,
    /// Longest request line, bytes.
    pub max_line_bytes: usize,
    /// Largest `load` or `facts` text, bytes.
    pub max_program_bytes: usize,
    /// How long a connection may stay silent while none of its requests runs.
    pub idle_timeout: Duration,
    /// Connections served at once (sessions, after their first line); as many more may
    /// be waiting to present their first line, the one waiting longest being closed when
    /// one more arrives.
    pub max_connections: usize,
    /// Time from a connection's accept to its first line when a token is required (without
    /// one, the idle timeout): absolute, however the bytes trickle in.
    pub auth_timeout: Duration,
    /// The memory bounds (`server::limits`): per request, per connection, in total.
    pub memory: MemoryLimits,
    /// Requests that may wait behind a connection's running one.
    pub max_queue: usize,
    /// Log connections on stderr.
    pub log: bool,
}

impl TcpOptions {
    /// Defaults for `addr`: no token, the `DEFAULT_*` bounds, logging on.
    pub fn new(addr: impl Into<String>) -> TcpOptions {
        TcpOptions {
            addr: addr.into(),
            token: None,
            max_line_bytes: DEFAULT_MAX_LINE_BYTES,
            max_program_bytes: DEFAULT_MAX_PROGRAM_BYTES,
            idle_timeout: DEFAULT_IDLE_TIMEOUT,
            max_connections: DEFAULT_MAX_CONNECTIONS,
            auth_timeout: DEFAULT_AUTH_TIMEOUT,
            memory: MemoryLimits::default(),
            max_queue: DEFAULT_MAX_QUEUE,
            log: true,
        }
    }

    /// The line bound in effect: `max_line_bytes`, at most [`MAX_LINE_CAP`] and the request
    /// bound (so that any value, even `u64::MAX`, is sane).
    pub fn line_bound(&self) -> usize {
        self.memory
            .max_line(self.max_line_bytes.clamp(1, MAX_LINE_CAP))
    }
}

/// A connection waiting for its first line: its number, a handle on its socket, the flag
/// set when it is closed to make room, and when it was accepted.
type Waiting = (u64, TcpStream, Arc<AtomicBool>, Instant);

struct Shared {
    opts: TcpOptions,
    /// Sessions being served (connections past their first line).
    active: AtomicUsize,
    stop: AtomicBool,
    next_conn: AtomicU64,
    /// Open connections (to close them on [`TcpServerHandle::stop`]).
    conns: Mutex<HashMap<u64, TcpStream>>,
    /// Connections waiting for their first line, oldest first, with the flag that says
    /// they were closed to make room.
    pending: Mutex<VecDeque<Waiting>>,
    /// The process's memory bound, shared by every connection.
    memory: Arc<MemoryGuard>,
}

impl Shared {
    fn log(&self, msg: std::fmt::Arguments<'_>) {
        if self.opts.log {
            eprintln!("vecsra-scasp --listen: {msg}");
        }
    }
}

/// A bound TCP server (not yet accepting).
pub struct TcpServer {
    listener: TcpListener,
    local: SocketAddr,
    shared: Arc<Shared>,
}

/// True when every address `addr` resolves to is loopback.
fn resolve(addr: &str) -> Result<Vec<SocketAddr>, TcpError> {
    let addrs: Vec<SocketAddr> = addr
        .to_socket_addrs()
        .map_err(|e| TcpError::BadAddress {
            addr: addr.to_string(),
            message: e.to_string(),
        })?
        .collect();
    if addrs.is_empty() {
        return Err(TcpError::BadAddress {
            addr: addr.to_string(),
            message: "resolves to no address".into(),
        });
    }
    Ok(addrs)
}

impl TcpServer {
    /// Binds `opts.addr`.
    ///
    /// # Errors
    /// A bad address, a non-loopback address without a token, or a failed bind.
    pub fn bind(opts: TcpOptions) -> Result<TcpServer, TcpError> {
        let opts_memory = opts.memory;
        let addrs = resolve(&opts.addr)?;
        if opts.token.is_none() && addrs.iter().any(|a| !a.ip().is_loopback()) {
            return Err(TcpError::TokenRequired { addr: opts.addr });
        }
        let listener = TcpListener::bind(&addrs[..]).map_err(|source| TcpError::Bind {
            addr: opts.addr.clone(),
            source,
        })?;
        let local = listener.local_addr().map_err(|source| TcpError::Bind {
            addr: opts.addr.clone(),
            source,
        })?;
        Ok(TcpServer {
            listener,
            local,
            shared: Arc::new(Shared {
                opts,
                active: AtomicUsize::new(0),
                stop: AtomicBool::new(false),
                next_conn: AtomicU64::new(1),
                conns: Mutex::new(HashMap::new()),
                pending: Mutex::new(VecDeque::new()),
                memory: MemoryGuard::new(opts_memory),
            }),
        })
    }

    /// The address actually bound (with the chosen port when the port was 0).
    pub fn local_addr(&self) -> SocketAddr {
        self.local
    }

    /// Accepts connections until [`TcpServerHandle::stop`] (never, for the binary); each
    /// is served on a thread of its own.
    ///
    /// # Errors
    /// None in practice: accept errors (e.g. out of file descriptors) are logged and the
    /// loop goes on after a short pause.
    pub fn run(self) -> io::Result<()> {
        accept_loop(&self.listener, &self.shared);
        Ok(())
    }

    /// Runs the accept loop on a background thread (tests, benches).
    ///
    /// # Errors
    /// When the thread cannot be started.
    pub fn spawn(self) -> io::Result<TcpServerHandle> {
        let shared = self.shared.clone();
        let local = self.local;
        let listener = self.listener;
        let sh = shared.clone();
        let thread = std::thread::Builder::new()
            .name("scasp-tcp-accept".into())
            .spawn(move || accept_loop(&listener, &sh))?;
        Ok(TcpServerHandle {
            local,
            shared,
            thread: Some(thread),
        })
    }
}

/// A server running on a background thread; dropping it stops it.
pub struct TcpServerHandle {
    local: SocketAddr,
    shared: Arc<Shared>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl TcpServerHandle {
    /// The bound address.
    pub fn local_addr(&self) -> SocketAddr {
        self.local
    }

    /// Connections being served now.
    pub fn active_connections(&self) -> usize {
        self.shared.active.load(Ordering::SeqCst)
    }

    /// Stops accepting and closes every open connection (their clients see the
    /// connection drop, as when the server process dies).
    pub fn stop(&mut self) {
        self.shared.stop.store(true, Ordering::SeqCst);
        // Wake the accept loop.
        let _ = TcpStream::connect_timeout(&self.local, Duration::from_secs(1));
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        let conns: Vec<TcpStream> = lock(&self.shared.conns).drain().map(|(_, s)| s).collect();
        for s in conns {
            let _ = s.shutdown(Shutdown::Both);
        }
    }
}

impl Drop for TcpServerHandle {
    fn drop(&mut self) {
        self.stop();
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

fn accept_loop(listener: &TcpListener, sh: &Arc<Shared>) {
    for conn in listener.incoming() {
        if sh.stop.load(Ordering::SeqCst) {
            return;
        }
        let stream = match conn {
            Ok(s) => s,
            Err(e) => {
                sh.log(format_args!("accept failed: {e}"));
                std::thread::sleep(Duration::from_millis(50));
                continue;
            }
        };
        let peer = stream
            .peer_addr()
            .map(|a| a.to_string())
            .unwrap_or_else(|_| "?".into());
        if sh.active.load(Ordering::SeqCst) >= sh.opts.max_connections {
            refuse_busy_later(sh, stream, &peer, Busy::Serving);
            continue;
        }
        let id = sh.next_conn.fetch_add(1, Ordering::SeqCst);
        let evicted = Arc::new(AtomicBool::new(false));
        let (Ok(c1), Ok(c2)) = (stream.try_clone(), stream.try_clone()) else {
            sh.log(format_args!("{peer}: cannot clone the socket"));
            refuse_now(
                &stream,
                "busy",
                "the server cannot serve this connection now",
            );
            continue;
        };
        {
            // at most `max_connections` connections wait for their first line: one more
            // closes the one waiting longest when it has waited a while (a slow or silent
            // peer), so that waiting peers cannot lock out a client that presents its token
            // at once; in a burst of fresh connections the new one is refused instead
            let mut p = lock(&sh.pending);
            let mut full = p.len() >= sh.opts.max_connections.max(1);
            while full && p.front().is_some_and(|o| o.3.elapsed() >= EVICT_AFTER) {
                if let Some((_, s, flag, _)) = p.pop_front() {
                    flag.store(true, Ordering::SeqCst);
                    let _ = s.shutdown(Shutdown::Read);
                }
                full = p.len() >= sh.opts.max_connections.max(1);
            }
            if full {
                drop(p);
                refuse_busy_later(sh, stream, &peer, Busy::Waiting);
                continue;
            }
            p.push_back((id, c1, evicted.clone(), Instant::now()));
        }
        lock(&sh.conns).insert(id, c2);
        let sh2 = sh.clone();
        let spawned = std::thread::Builder::new()
            .name(format!("scasp-tcp-{id}"))
            .stack_size(CONNECTION_STACK_BYTES)
            .spawn(move || {
                let mut guard = ConnGuard {
                    sh: &sh2,
                    id,
                    session: false,
                };
                let why = serve_connection(&stream, &sh2, &evicted, &mut guard);
                sh2.log(format_args!("{peer}: closed ({why})"));
            });
        if let Err(e) = spawned {
            sh.log(format_args!("cannot start a connection thread: {e}"));
            lock(&sh.pending).retain(|p| p.0 != id);
            if let Some(s) = lock(&sh.conns).remove(&id) {
                refuse_now(
                    &s,
                    "busy",
                    &format!(
                        "the server cannot start a thread for this connection ({e}); try again later"
                    ),
                );
            }
        }
    }
}

/// Writes one error line from the accept loop without waiting for a slow peer, drains what
/// the peer already sent (so that the close is not a reset that loses the line), and closes.
/// Why a connection is refused as `busy`.
#[derive(Clone, Copy)]
enum Busy {
    /// `--max-connections` connections are served.
    Serving,
    /// `--max-connections` connections wait for their first line.
    Waiting,
}

/// Refuses `stream` from `peer` with a `busy` error (logged), on a small thread of its
/// own, so that a slow client cannot hold up the accept loop; when no thread starts, at
/// once with a shorter message.
fn refuse_busy_later(sh: &Shared, stream: TcpStream, peer: &str, why: Busy) {
    let max = sh.opts.max_connections;
    let (log, msg, fallback) = match why {
        Busy::Serving => (
            "busy",
            format!(
                "the server already serves {max} connections (--max-connections); try again later"
            ),
            "the server already serves its --max-connections",
        ),
        Busy::Waiting => (
            "too many waiting",
            format!(
                "{max} connections are waiting to send their first line (--max-connections); \
                 try again later"
            ),
            "too many connections are waiting (--max-connections)",
        ),
    };
    sh.log(format_args!("{peer}: refused ({log})"));
    let spare = stream.try_clone();
    let refuser = std::thread::Builder::new()
        .stack_size(64 << 10)
        .spawn(move || refuse(&stream, None, "busy", &msg));
    if let (Err(e), Ok(s)) = (refuser, spare) {
        sh.log(format_args!("cannot start a thread to refuse {peer}: {e}"));
        refuse_now(&s, "busy", fallback);
    }
}

fn refuse_now(stream: &TcpStream, kind: &str, message: &str) {
    let mut line = Response::err(None, ErrorBody::new(kind, message)).to_line();
    line.push('\n');
    let _ = stream.set_write_timeout(Some(Duration::from_millis(200)));
    let mut w = stream;
    let _ = w.write_all(line.as_bytes()).and_then(|_| w.flush());
    let _ = stream.shutdown(Shutdown::Write);
    if stream.set_nonblocking(true).is_ok() {
        let mut buf = [0u8; 4096];
        let mut r = stream;
        for _ in 0..256 {
            match r.read(&mut buf) {
                Ok(n) if n > 0 => {}
                _ => break,
            }
        }
    }
}

/// Takes a connection out of the waiting ones and counts it as a session; false when the
/// sessions are at their bound.
fn enter_session(sh: &Shared, guard: &mut ConnGuard<'_>) -> bool {
    lock(&sh.pending).retain(|p| p.0 != guard.id);
    let admitted = sh
        .active
        .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| {
            (n < sh.opts.max_connections).then_some(n + 1)
        })
        .is_ok();
    guard.session = admitted;
    admitted
}

/// Undoes the bookkeeping of a connection however its thread ends.
struct ConnGuard<'a> {
    sh: &'a Shared,
    id: u64,
    /// Counted in [`Shared::active`].
    session: bool,
}

impl Drop for ConnGuard<'_> {
    fn drop(&mut self) {
        lock(&self.sh.conns).remove(&self.id);
        lock(&self.sh.pending).retain(|p| p.0 != self.id);
        if self.session {
            self.sh.active.fetch_sub(1, Ordering::SeqCst);
        }
    }
}

/// Writes one error line, half-closes, and drains what the client still sends (briefly), so
/// that the error line reaches it instead of being lost to a reset.
fn refuse(stream: &TcpStream, id: Option<Id>, kind: &str, message: &str) {
    let mut line = Response::err(id, ErrorBody::new(kind, message)).to_line();
    line.push('\n');
    let _ = stream.set_write_timeout(Some(Duration::from_secs(2)));
    let mut w = stream;
    let _ = w.write_all(line.as_bytes()).and_then(|_| w.flush());
    let _ = stream.shutdown(Shutdown::Write);
    let _ = stream.set_read_timeout(Some(Duration::from_millis(200)));
    let deadline = Instant::now() + Duration::from_secs(1);
    let mut buf = [0u8; 4096];
    let mut r = stream;
    while Instant::now() < deadline {
        match r.read(&mut buf) {
            Ok(0) | Err(_) => break,
            Ok(_) => {}
        }
    }
    let _ = stream.shutdown(Shutdown::Both);
}

/// The socket's read side with the idle rule: while no request of the connection runs, a
/// read must come within `idle` of the last complete request ([`Activity`]): an absolute
/// deadline that bytes which do not complete a line cannot move.
struct IdleReader {
    stream: TcpStream,
    act: Arc<Activity>,
    idle: Duration,
    timed_out: Arc<AtomicBool>,
}

impl Read for IdleReader {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        loop {
            let wait = if self.act.running() {
                self.idle
            } else {
                match self.idle.checked_sub(self.act.since()) {
                    Some(left) if !left.is_zero() => left,
                    _ => {
                        self.timed_out.store(true, Ordering::SeqCst);
                        return Err(io::Error::new(
                            io::ErrorKind::TimedOut,
                            "no complete request in time",
                        ));
                    }
                }
            };
            self.stream
                .set_read_timeout(Some(wait.max(Duration::from_millis(1))))?;
            match self.stream.read(buf) {
                Ok(n) => return Ok(n),
                Err(e)
                    if matches!(
                        e.kind(),
                        io::ErrorKind::Interrupted
                            | io::ErrorKind::WouldBlock
                            | io::ErrorKind::TimedOut
                    ) => {}
                Err(e) => return Err(e),
            }
        }
    }
}

/// The socket's write side: a failed (or timed-out) write closes the connection, so that a
/// client that stopped reading cannot make requests pile up.
struct ConnWriter {
    stream: TcpStream,
}

impl Write for ConnWriter {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.stream.write(buf).inspect_err(|_| {
            let _ = self.stream.shutdown(Shutdown::Both);
        })
    }
    fn flush(&mut self) -> io::Result<()> {
        self.stream.flush()
    }
}

/// The connection's service: the engine's [`EngineService`] behind the size bounds.
struct Guarded {
    inner: EngineService,
    max_program: usize,
    names: HashSet<String>,
}

impl Guarded {
    fn check(&self, req: &Request<'_>) -> Result<(), ErrorBody> {
        let too_large = |field: &str, len: usize| {
            ErrorBody::new(
                "too_large",
                format!(
                    "field `{field}`: {len} bytes is over this server's limit of {} bytes \
                     (--max-program-bytes)",
                    self.max_program
                ),
            )
        };
        match req {
            Request::Load(l) => {
                let len = l.text.as_ref().map_or(0, |t| t.len());
                if len > self.max_program {
                    return Err(too_large("text", len));
                }
                let name: &str = &l.name;
                if !self.names.contains(name) && self.names.len() >= MAX_PROGRAMS_PER_CONNECTION {
                    return Err(ErrorBody::new(
                        "too_large",
                        format!(
                            "field `name`: a connection holds at most \
                             {MAX_PROGRAMS_PER_CONNECTION} programs; reuse a name to replace one"
                        ),
                    ));
                }
            }
            Request::Facts(f) => {
                for (field, t) in [("text", &f.text), ("add", &f.add), ("remove", &f.remove)] {
                    let len = t.as_ref().map_or(0, |t| t.len());
                    if len > self.max_program {
                        return Err(too_large(field, len));
                    }
                }
            }
            _ => {}
        }
        Ok(())
    }
}

impl Service for Guarded {
    fn handle(&mut self, req: Request<'static>, ctx: &Ctx<'_>) -> Result<Body, ErrorBody> {
        let load_name = match &req {
            Request::Load(l) => Some(l.name.to_string()),
            _ => None,
        };
        let r = self.check(&req).and_then(|()| self.inner.handle(req, ctx));
        if let (Ok(_), Some(n)) = (&r, load_name) {
            self.names.insert(n);
        }
        r
    }

    fn after_response(&mut self) {
        self.inner.after_response();
    }

    fn idle(&mut self) {
        self.inner.idle();
    }
}

/// Reads the first line (at most `max` bytes, without its newline). `None` at end of input
/// or on a read error; `Some(Err(()))` for a line over the bound.
fn first_line<R: BufRead>(r: &mut R, max: usize) -> Option<Result<Vec<u8>, ()>> {
    let mut buf = Vec::new();
    let n = r
        .take((max as u64).saturating_add(1))
        .read_until(b'\n', &mut buf)
        .ok()?;
    if n == 0 {
        return None;
    }
    if buf.last() == Some(&b'\n') {
        buf.pop();
        if buf.last() == Some(&b'\r') {
            buf.pop();
        }
        return Some(Ok(buf));
    }
    if buf.len() > max {
        return Some(Err(()));
    }
    Some(Ok(buf))
}

/// What a first line is.
enum Hello {
    /// `{"op":"auth",...}` with its id and token.
    Auth(Option<Id>, Option<String>),
    /// Anything else.
    Other,
}

fn hello(line: &[u8]) -> Hello {
    let Ok(Value::Object(m)) = serde_json::from_slice::<Value>(line) else {
        return Hello::Other;
    };
    if m.get("op").and_then(Value::as_str) != Some("auth") {
        return Hello::Other;
    }
    let id = m
        .get("id")
        .cloned()
        .and_then(|v| serde_json::from_value::<Id>(v).ok());
    let token = m.get("token").and_then(Value::as_str).map(str::to_string);
    Hello::Auth(id, token)
}

/// Serves one connection to its end; returns why it ended (for the log).
fn serve_connection(
    stream: &TcpStream,
    sh: &Shared,
    evicted: &AtomicBool,
    guard: &mut ConnGuard<'_>,
) -> &'static str {
    let opts = &sh.opts;
    let max_line = opts.line_bound();
    let _ = stream.set_nodelay(true);
    let (Ok(rs), Ok(ws)) = (stream.try_clone(), stream.try_clone()) else {
        return "cannot clone the socket";
    };
    // the first line's deadline counts from the accept
    let act = Activity::new();
    let timed_out = Arc::new(AtomicBool::new(false));
    let first_timeout = if opts.token.is_some() {
        opts.idle_timeout.min(opts.auth_timeout)
    } else {
        opts.idle_timeout
    };
    if ws.set_write_timeout(Some(opts.idle_timeout)).is_err() {
        return "cannot set socket timeouts";
    }
    let mut reader = BufReader::with_capacity(
        1 << 16,
        IdleReader {
            stream: rs,
            act: act.clone(),
            idle: first_timeout,
            timed_out: timed_out.clone(),
        },
    );
    let mut writer = ConnWriter { stream: ws };
    let evicted_msg = "closed: more connections are waiting to present their first line \
                       than --max-connections, and this one waited longest";

    // The handshake: the first line, if it is (or must be) `auth`.
    let mut replay: Vec<u8> = Vec::new();
    let looks_json = opts.token.is_some()
        || reader
            .fill_buf()
            .is_ok_and(|b| b.iter().find(|c| !c.is_ascii_whitespace()) == Some(&b'{'));
    if evicted.load(Ordering::SeqCst) {
        refuse(stream, None, "busy", evicted_msg);
        return "closed to make room";
    }
    if timed_out.load(Ordering::SeqCst) {
        let (kind, msg) = if opts.token.is_some() {
            (
                "auth_failed",
                "no token presented in time: the first line must be \
                 {\"op\":\"auth\",\"token\":\"...\"}"
                    .to_string(),
            )
        } else {
            (
                "idle_timeout",
                format!(
                    "no request for {} ms: closing the connection (--idle-timeout-ms)",
                    first_timeout.as_millis()
                ),
            )
        };
        refuse(stream, None, kind, &msg);
        return "no first line in time";
    }
    if looks_json {
        // with a token the first line is an `auth` line: a few bytes, not a program
        let first_max = if opts.token.is_some() {
            max_line.min(MAX_AUTH_LINE_BYTES)
        } else {
            max_line
        };
        let first = first_line(&mut reader, first_max);
        if evicted.load(Ordering::SeqCst) {
            // (what was read of its line when its reading was shut down is not a line)
            refuse(stream, None, "busy", evicted_msg);
            return "closed to make room";
        }
        let line = match first {
            None if timed_out.load(Ordering::SeqCst) => {
                refuse(
                    stream,
                    None,
                    "auth_failed",
                    "no token presented in time: the first line must be \
                     {\"op\":\"auth\",\"token\":\"...\"}",
                );
                return "no token in time";
            }
            None => return "client closed before its first request",
            Some(Err(())) if opts.token.is_some() => {
                refuse(
                    stream,
                    None,
                    "auth_failed",
                    "this server requires a token: the first line must be \
                     {\"op\":\"auth\",\"token\":\"...\"} (got an over-long line)",
                );
                return "refused: over-long first line";
            }
            Some(Err(())) => {
                if !enter_session(sh, guard) {
                    return refuse_busy(stream, sh);
                }
                // No token needed: answer it as the transport answers any over-long line.
                let mut l = Response::err(
                    None,
                    ErrorBody::new("bad_request", format!("line longer than {max_line} bytes")),
                )
                .to_line();
                l.push('\n');
                if writer.write_all(l.as_bytes()).is_err() {
                    return "write failed";
                }
                skip_line(&mut reader);
                Vec::new()
            }
            Some(Ok(l)) => l,
        };
        match (hello(&line), &opts.token) {
            (Hello::Auth(id, presented), token) => {
                let ok = match token {
                    None => true,
                    Some(t) => presented
                        .as_deref()
                        .is_some_and(|p| t.matches(p.as_bytes())),
                };
                if !ok {
                    let msg = if presented.is_none() {
                        "field `token`: missing"
                    } else {
                        "wrong token"
                    };
                    refuse(stream, id, "auth_failed", msg);
                    return "refused: wrong or missing token";
                }
                if !guard.session && !enter_session(sh, guard) {
                    return refuse_busy(stream, sh);
                }
                let mut l = Response::ok(id, Body::Auth(AuthResp { auth: true })).to_line();
                l.push('\n');
                if writer.write_all(l.as_bytes()).is_err() {
                    return "write failed";
                }
            }
            (Hello::Other, Some(_)) => {
                refuse(
                    stream,
                    None,
                    "auth_failed",
                    "this server requires a token: the first line must be \
                     {\"op\":\"auth\",\"token\":\"...\"}",
                );
                return "refused: no token";
            }
            (Hello::Other, None) => {
                replay = line;
                replay.push(b'\n');
            }
        }
    }
    if !guard.session && !enter_session(sh, guard) {
        return refuse_busy(stream, sh);
    }
    // Authenticated (or no token needed): the ordinary protocol, one session.
    act.touch();
    reader.get_mut().idle = opts.idle_timeout;
    let mut svc = Guarded {
        inner: EngineService::without_files().with_limits(opts.memory, Some(sh.memory.clone())),
        max_program: opts.max_program_bytes,
        names: HashSet::new(),
    };
    let so = ServeOptions {
        max_line,
        cancel_on_eof: true,
        max_queue: opts.max_queue,
        max_queue_bytes: usize::try_from(opts.memory.connection)
            .unwrap_or(usize::MAX)
            .min(DEFAULT_MAX_QUEUE_BYTES),
        output_gone: None,
        activity: Some(act),
    };
    let input = io::Cursor::new(replay).chain(reader);
    let res = serve_with_options(&mut svc, input, &mut writer, &so);
    drop(svc);
    if let Err(e) = &res {
        // (its only error: the session's reader thread could not start)
        refuse(
            stream,
            None,
            "busy",
            &format!("the server cannot start a thread for this connection ({e}); try again later"),
        );
        return "cannot start the session";
    }
    if timed_out.load(Ordering::SeqCst) {
        let msg = format!(
            "no request for {} ms: closing the connection (--idle-timeout-ms)",
            opts.idle_timeout.as_millis()
        );
        refuse(stream, None, "idle_timeout", &msg);
        return "idle timeout";
    }
    let _ = stream.shutdown(Shutdown::Both);
    match res {
        Ok(()) => "end of input or shutdown",
        Err(_) => "server error",
    }
}

/// Refuses a connection past `--max-connections` sessions.
fn refuse_busy(stream: &TcpStream, sh: &Shared) -> &'static str {
    let msg = format!(
        "the server already serves {} connections (--max-connections); try again later",
        sh.opts.max_connections
    );
    refuse(stream, None, "busy", &msg);
    "refused (busy)"
}

fn skip_line<R: BufRead>(r: &mut R) {
    loop {
        let Ok(avail) = r.fill_buf() else { return };
        if avail.is_empty() {
            return;
        }
        if let Some(p) = avail.iter().position(|&b| b == b'\n') {
            r.consume(p + 1);
            return;
        }
        let l = avail.len();
        r.consume(l);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_time_eq_is_equality() {
        assert!(ct_eq(b"abc", b"abc"));
        assert!(!ct_eq(b"abc", b"abd"));
        assert!(!ct_eq(b"abc", b"abcd"));
        assert!(!ct_eq(b"", b"a"));
        assert!(ct_eq(b"", b""));
    }

    #[test]
    fn weak_tokens_are_refused() {
        assert!(matches!(
            Token::new("short\n", "t"),
            Err(TcpError::WeakToken { len: 5, .. })
        ));
        let t = Token::new("0123456789abcdef\n", "t").unwrap();
        assert_eq!(t.as_str(), "0123456789abcdef");
        assert!(t.matches(b"0123456789abcdef"));
        assert!(!format!("{t:?}").contains("0123"));
    }

    #[test]
    fn non_loopback_needs_a_token() {
        let e = TcpServer::bind(TcpOptions::new("0.0.0.0:0")).err().unwrap();
        assert!(matches!(e, TcpError::TokenRequired { .. }), "{e}");
        assert!(e.to_string().contains("--token-file"), "{e}");
        let mut o = TcpOptions::new("0.0.0.0:0");
        o.token = Some(Token::new("0123456789abcdef", "t").unwrap());
        assert!(TcpServer::bind(o).is_ok());
        assert!(TcpServer::bind(TcpOptions::new("127.0.0.1:0")).is_ok());
        assert!(matches!(
            TcpServer::bind(TcpOptions::new("nonsense")),
            Err(TcpError::BadAddress { .. })
        ));
    }

    #[test]
    fn first_line_is_bounded() {
        let mut c = io::Cursor::new(b"0123456789\nok\n".to_vec());
        assert_eq!(first_line(&mut c, 5), Some(Err(())));
        let mut c = io::Cursor::new(b"ok\r\nrest".to_vec());
        assert_eq!(first_line(&mut c, 5), Some(Ok(b"ok".to_vec())));
    }
}
