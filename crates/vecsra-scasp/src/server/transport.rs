//! The server's threads (docs/scasp-engine.md §5.6): a reader thread that splits input lines,
//! answers `ping` and `cancel` out of band and queues every other request; the calling
//! thread that handles the queue one request at a time, in order; one writer lock so that
//! every response is one whole line.
//!
//! Cancellation: every queued request gets an `Arc<AtomicBool>` at the moment the reader
//! queues it. `cancel` sets the flags of every queued or running request with that id; a
//! running query polls its flag (the solver checks it with the deadline), a queued one sees
//! it set when it starts and answers `cancelled` at once. A client that is gone cancels
//! everything it asked for: over TCP the end of its input ([`ServeOptions::cancel_on_eof`]);
//! on stdio a response that cannot be written, or, after the end of input, an output whose
//! reader has closed it ([`ServeOptions::output_gone`]).
//!
//! Bounds (docs/reliability.md §3): a line longer than [`ServeOptions::max_line`] is skipped
//! to its end and answered as `bad_request`; the queue of requests waiting behind the running
//! one holds at most [`ServeOptions::max_queue`] requests and [`ServeOptions::max_queue_bytes`]
//! bytes of request lines: past that the reader stops reading until the queue drains (the
//! client's writes block), so pipelining cannot grow the server. The reader's line buffer is
//! given back after a long line.
//!
//! Nothing here ends the process: malformed lines, lines that are not UTF-8 and unknown ops
//! are answered, a panic in a handler is caught and answered as `internal`. Only `shutdown`,
//! the end of input and a client that is gone stop the loop.

use super::wire::{
    Body, CancelResp, ErrorBody, Id, Parsed, PingResp, Request, Response, ShutdownResp, parse_line,
    unknown_op,
};
use rustc_hash::FxHashMap;
use std::collections::VecDeque;
use std::io::{self, BufRead, Write};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

/// Longest accepted input line on stdio, in bytes (64 MiB). A longer line is skipped and
/// answered with a `bad_request`.
pub const MAX_LINE: usize = 64 << 20;
/// Largest line bound any option may set (1 GiB): a larger value (even `u64::MAX`) is read
/// as this.
pub const MAX_LINE_CAP: usize = 1 << 30;
/// Requests that may wait behind the running one.
pub const DEFAULT_MAX_QUEUE: usize = 64;
/// Bytes of request lines that may wait behind the running one (64 MiB; one line longer
/// than that waits alone).
pub const DEFAULT_MAX_QUEUE_BYTES: usize = 64 << 20;
/// A reader line buffer larger than this is given back after its line.
const KEEP_BUF: usize = 1 << 20;
/// How often the reader, after the end of input, checks whether the client is gone.
const GONE_POLL: Duration = Duration::from_millis(50);

/// Options of [`serve_with_options`] (the TCP server, `server::tcp`, sets them per
/// connection; [`serve_with`] uses the defaults).
#[derive(Clone, Debug)]
pub struct ServeOptions {
    /// Longest accepted input line, in bytes (1 to [`MAX_LINE_CAP`]; outside, clamped); a
    /// longer line is skipped and answered with a `bad_request` naming the limit.
    pub max_line: usize,
    /// At the end of input (or an input error), cancel the running and queued requests
    /// instead of finishing them: a network client that went away is not waiting for them.
    pub cancel_on_eof: bool,
    /// Requests that may wait behind the running one (at least 1).
    pub max_queue: usize,
    /// Bytes of request lines that may wait behind the running one.
    pub max_queue_bytes: usize,
    /// Checked after the end of input while requests remain: true when whoever reads the
    /// responses is gone (stdio: the read end of stdout is closed); the remaining requests
    /// are then cancelled.
    pub output_gone: Option<fn() -> bool>,
    /// Told of every complete line and every request run (the TCP idle rule).
    pub activity: Option<Arc<Activity>>,
}

impl Default for ServeOptions {
    fn default() -> Self {
        ServeOptions {
            max_line: MAX_LINE,
            cancel_on_eof: false,
            max_queue: DEFAULT_MAX_QUEUE,
            max_queue_bytes: DEFAULT_MAX_QUEUE_BYTES,
            output_gone: None,
            activity: None,
        }
    }
}

/// When a session last completed a request (a whole line read, or a response written) and
/// whether one of its requests runs: the TCP server's idle rule (`server::tcp`). Bytes that
/// do not complete a line do not count, so a peer that trickles bytes cannot hold a
/// connection open.
#[derive(Debug)]
pub struct Activity {
    last: Mutex<Instant>,
    running: std::sync::atomic::AtomicUsize,
}

impl Activity {
    /// Activity now, nothing running.
    pub fn new() -> Arc<Activity> {
        Arc::new(Activity {
            last: Mutex::new(Instant::now()),
            running: Default::default(),
        })
    }

    /// A request completed now.
    pub fn touch(&self) {
        *lock(&self.last) = Instant::now();
    }

    /// Time since the last completed request.
    pub fn since(&self) -> Duration {
        lock(&self.last).elapsed()
    }

    /// True while a request of the session runs.
    pub fn running(&self) -> bool {
        self.running.load(Ordering::SeqCst) > 0
    }
}

/// What a request handler sees besides its request.
pub struct Ctx<'a> {
    /// The request's id.
    pub id: &'a Option<Id>,
    /// Set by `cancel`, and when the client is gone (polled by running queries).
    pub cancel: &'a Arc<AtomicBool>,
    /// Requests received so far (all ops, including this one).
    pub requests: u64,
    /// When the server started.
    pub started: Instant,
}

/// The request handler: everything but `ping` and `cancel`, which the transport answers.
pub trait Service {
    /// Handles one request. `Request::Ping`, `Request::Cancel` and `Request::Auth` never
    /// arrive here; `Request::Shutdown` does (after it the transport stops).
    fn handle(&mut self, req: Request<'static>, ctx: &Ctx<'_>) -> Result<Body, ErrorBody>;

    /// Called after each response has been written: work that need not delay it (the
    /// engine frees the answers of the last query here).
    fn after_response(&mut self) {}

    /// Called after [`Service::after_response`] when no request is waiting: work a later
    /// request would otherwise do first (the engine builds the fact version a `facts`
    /// change made stale, while the client prepares its query). A request that arrives
    /// meanwhile waits for it.
    fn idle(&mut self) {}
}

type Flags = FxHashMap<Id, Vec<Arc<AtomicBool>>>;

struct Item {
    id: Option<Id>,
    req: Result<Request<'static>, ErrorBody>,
    flag: Arc<AtomicBool>,
    /// Bytes of its line (what it counts in the queue bound).
    bytes: usize,
}

/// The requests waiting behind the running one.
#[derive(Default)]
struct Queue {
    items: VecDeque<Item>,
    bytes: usize,
    /// No more items will come (the reader ended).
    closed: bool,
    /// The handler stopped: the reader must not wait for room.
    stopped: bool,
    /// The handler is running a request (or about to).
    running: bool,
}

struct Shared<W> {
    out: Mutex<W>,
    /// A response could not be written: the client is gone.
    out_dead: AtomicBool,
    inflight: Mutex<Flags>,
    busy: Mutex<Option<Id>>,
    requests: std::sync::atomic::AtomicU64,
    queue: Mutex<Queue>,
    /// Signalled when an item is queued or the queue closes.
    more: Condvar,
    /// Signalled when an item leaves the queue, the handler goes idle or stops.
    room: Condvar,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

thread_local! {
    /// The response line being written, reused from one response to the next (per thread:
    /// the reader thread answers `ping`/`cancel` while the handler thread encodes).
    static LINE: std::cell::RefCell<Vec<u8>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// A reused line buffer larger than this is given back after use.
const KEEP_LINE: usize = 1 << 20;

impl<W: Write> Shared<W> {
    /// Writes one response line; false when it cannot be written (the client is gone: every
    /// request still running or queued is cancelled).
    fn send(&self, r: &Response) -> bool {
        if self.out_dead.load(Ordering::SeqCst) {
            return false;
        }
        let ok = LINE.with(|cell| {
            let mut guard = cell.try_borrow_mut();
            let mut fresh = Vec::new();
            let line: &mut Vec<u8> = match guard.as_deref_mut() {
                Ok(l) => l,
                Err(_) => &mut fresh,
            };
            line.clear();
            r.write_line(line);
            line.push(b'\n');
            let ok = {
                let mut out = lock(&self.out);
                out.write_all(line).and_then(|_| out.flush()).is_ok()
            };
            if line.capacity() > KEEP_LINE {
                *line = Vec::new();
            }
            ok
        });
        if !ok {
            self.out_dead.store(true, Ordering::SeqCst);
            self.cancel_all();
            let mut q = lock(&self.queue);
            q.stopped = true;
            drop(q);
            self.more.notify_all();
            self.room.notify_all();
        }
        ok
    }

    fn cancel_all(&self) {
        for flags in lock(&self.inflight).values() {
            for f in flags {
                f.store(true, Ordering::SeqCst);
            }
        }
    }
}

/// How a line read ended.
#[derive(Debug, PartialEq, Eq)]
enum Line {
    /// A line (in the buffer, without its newline).
    Ok,
    /// A line longer than the bound (skipped to its end; the buffer is empty).
    TooLong,
    /// The end of input.
    Eof,
}

/// Reads one line into `buf` (without the newline), at most `max` bytes.
fn read_line<R: BufRead>(r: &mut R, buf: &mut Vec<u8>, max: usize) -> io::Result<Line> {
    buf.clear();
    let bound = (max as u64).saturating_add(1);
    let n = <&mut R as io::Read>::take(&mut *r, bound).read_until(b'\n', buf)?;
    if n == 0 {
        return Ok(Line::Eof);
    }
    if buf.last() == Some(&b'\n') {
        buf.pop();
        if buf.last() == Some(&b'\r') {
            buf.pop();
        }
        return Ok(Line::Ok);
    }
    if buf.len() > max {
        // Skip the rest of the line.
        loop {
            let avail = r.fill_buf()?;
            if avail.is_empty() {
                break;
            }
            if let Some(p) = avail.iter().position(|&b| b == b'\n') {
                r.consume(p + 1);
                break;
            }
            let l = avail.len();
            r.consume(l);
        }
        buf.clear();
        return Ok(Line::TooLong);
    }
    Ok(Line::Ok) // last line without a newline
}

/// The error of a line that is not UTF-8, naming the first bad byte.
pub fn not_utf8(line: &[u8], e: std::str::Utf8Error) -> ErrorBody {
    let at = e.valid_up_to();
    let byte = line.get(at).copied().unwrap_or(0);
    ErrorBody::new(
        "bad_request",
        format!(
            "line is not UTF-8: byte {at} (0x{byte:02x}) starts an invalid sequence \
             ({} valid bytes before it)",
            at
        ),
    )
}

/// The request of one line (a line that is not UTF-8 is answered, not read).
fn parse_bytes(line: &[u8]) -> Option<Parsed> {
    match std::str::from_utf8(line) {
        Err(e) => Some(Parsed {
            id: None,
            req: Err(not_utf8(line, e)),
        }),
        Ok(s) if s.trim().is_empty() => None,
        Ok(s) => Some(parse_line(s)),
    }
}

fn reader_loop<R: BufRead, W: Write>(mut input: R, sh: &Shared<W>, opts: &ServeOptions) {
    let max_line = opts.max_line.clamp(1, MAX_LINE_CAP);
    let max_queue = opts.max_queue.max(1);
    let mut buf = Vec::with_capacity(4096);
    let end = |eof: bool| {
        if opts.cancel_on_eof {
            sh.cancel_all();
        } else if eof && let Some(gone) = opts.output_gone {
            // finish the queue unless whoever reads the answers is gone
            loop {
                let q = lock(&sh.queue);
                if q.stopped || (q.items.is_empty() && !q.running) {
                    break;
                }
                drop(q);
                if gone() {
                    sh.cancel_all();
                    break;
                }
                std::thread::sleep(GONE_POLL);
            }
        }
    };
    loop {
        let read = read_line(&mut input, &mut buf, max_line);
        let bytes = buf.len();
        let parsed = match read {
            Ok(Line::Eof) => {
                close(sh);
                return end(true);
            }
            Err(e) => {
                if !opts.cancel_on_eof {
                    eprintln!("vecsra-scasp --server: input error: {e}");
                }
                close(sh);
                return end(false);
            }
            Ok(Line::TooLong) => Parsed {
                id: None,
                req: Err(ErrorBody::new(
                    "bad_request",
                    format!("line longer than {max_line} bytes"),
                )),
            },
            Ok(Line::Ok) => match parse_bytes(&buf) {
                None => continue,
                Some(p) => p,
            },
        };
        if buf.capacity() > KEEP_BUF {
            buf = Vec::with_capacity(4096);
        }
        if let Some(a) = &opts.activity {
            a.touch();
        }
        sh.requests.fetch_add(1, Ordering::Relaxed);
        match parsed.req {
            Ok(Request::Ping {}) => {
                let busy = lock(&sh.busy).clone();
                sh.send(&Response::ok(
                    parsed.id,
                    Body::Ping(PingResp { pong: true, busy }),
                ));
            }
            Ok(Request::Cancel { target }) => {
                let mut found = false;
                if let Some(flags) = lock(&sh.inflight).get(&target) {
                    for f in flags {
                        f.store(true, Ordering::SeqCst);
                        found = true;
                    }
                }
                sh.send(&Response::ok(
                    parsed.id,
                    Body::Cancel(CancelResp {
                        target,
                        cancelled: found,
                    }),
                ));
            }
            req => {
                // `auth` is the first line of a TCP connection only (`server::tcp`)
                let req = match req {
                    Ok(Request::Auth { .. }) => Err(unknown_op("auth")),
                    r => r,
                };
                let shutdown = matches!(req, Ok(Request::Shutdown {}));
                let flag = Arc::new(AtomicBool::new(false));
                if req.is_ok()
                    && let Some(id) = &parsed.id
                {
                    lock(&sh.inflight)
                        .entry(id.clone())
                        .or_default()
                        .push(flag.clone());
                }
                let item = Item {
                    id: parsed.id,
                    req,
                    flag,
                    bytes,
                };
                if !push(sh, item, max_queue, opts.max_queue_bytes) {
                    return;
                }
                if shutdown {
                    close(sh);
                    return;
                }
            }
        }
    }
}

/// Queues `item`, waiting while the queue is full; false when the handler stopped.
fn push<W>(sh: &Shared<W>, item: Item, max_items: usize, max_bytes: usize) -> bool {
    let mut q = lock(&sh.queue);
    while !q.stopped
        && !q.items.is_empty()
        && (q.items.len() >= max_items || q.bytes.saturating_add(item.bytes) > max_bytes)
    {
        q = sh.room.wait(q).unwrap_or_else(|p| p.into_inner());
    }
    if q.stopped {
        return false;
    }
    q.bytes += item.bytes;
    q.items.push_back(item);
    drop(q);
    sh.more.notify_one();
    true
}

fn close<W>(sh: &Shared<W>) {
    lock(&sh.queue).closed = true;
    sh.more.notify_all();
}

/// The next queued item, waiting for one; `None` when the queue is closed and empty. With
/// `wait` false, `Err(())` when none is queued now.
fn pop<W>(sh: &Shared<W>, wait: bool) -> Result<Option<Item>, ()> {
    let mut q = lock(&sh.queue);
    loop {
        if q.stopped {
            return Ok(None);
        }
        if let Some(it) = q.items.pop_front() {
            q.bytes -= it.bytes;
            q.running = true;
            drop(q);
            sh.room.notify_all();
            return Ok(Some(it));
        }
        q.running = false;
        if q.closed {
            return Ok(None);
        }
        if !wait {
            return Err(());
        }
        sh.room.notify_all();
        q = sh.more.wait(q).unwrap_or_else(|p| p.into_inner());
    }
}

/// Serves the protocol on `input`/`output` until `shutdown` or the end of input, handling
/// requests with `service` on the calling thread. Returns the output writer's last error
/// only through logging: protocol problems never end the loop.
pub fn serve_with<S, R, W>(service: &mut S, input: R, output: W) -> io::Result<()>
where
    S: Service,
    R: BufRead + Send,
    W: Write + Send,
{
    serve_with_options(service, input, output, &ServeOptions::default())
}

/// [`serve_with`] with explicit [`ServeOptions`].
pub fn serve_with_options<S, R, W>(
    service: &mut S,
    input: R,
    output: W,
    opts: &ServeOptions,
) -> io::Result<()>
where
    S: Service,
    R: BufRead + Send,
    W: Write + Send,
{
    let started = Instant::now();
    let sh = Shared {
        out: Mutex::new(output),
        out_dead: AtomicBool::new(false),
        inflight: Mutex::new(FxHashMap::default()),
        busy: Mutex::new(None),
        requests: Default::default(),
        queue: Mutex::new(Queue::default()),
        more: Condvar::new(),
        room: Condvar::new(),
    };
    std::thread::scope(|scope| {
        let shr = &sh;
        std::thread::Builder::new()
            .name("scasp-server-reader".into())
            .stack_size(READER_STACK_BYTES)
            .spawn_scoped(scope, move || reader_loop(input, shr, opts))
            .map_err(io::Error::other)?;
        let mut next: Option<Item> = None;
        loop {
            let item = match next.take() {
                Some(it) => it,
                None => match pop(&sh, true) {
                    Ok(Some(it)) => it,
                    _ => break,
                },
            };
            let Item { id, req, flag, .. } = item;
            let shutdown = matches!(req, Ok(Request::Shutdown {}));
            let resp = match req {
                Err(e) => Response::err(id.clone(), e),
                Ok(req) => {
                    if let Some(a) = &opts.activity {
                        a.running.fetch_add(1, Ordering::SeqCst);
                    }
                    *lock(&sh.busy) = id.clone();
                    let ctx = Ctx {
                        id: &id,
                        cancel: &flag,
                        requests: sh.requests.load(Ordering::Relaxed),
                        started,
                    };
                    let r = catch_unwind(AssertUnwindSafe(|| service.handle(req, &ctx)));
                    *lock(&sh.busy) = None;
                    if let Some(key) = &id {
                        let mut inflight = lock(&sh.inflight);
                        if let Some(v) = inflight.get_mut(key) {
                            v.retain(|f| !Arc::ptr_eq(f, &flag));
                            if v.is_empty() {
                                inflight.remove(key);
                            }
                        }
                    }
                    match r {
                        Ok(Ok(body)) => Response::ok(id.clone(), body),
                        Ok(Err(e)) => Response::err(id.clone(), e),
                        Err(p) => {
                            let msg = p
                                .downcast_ref::<&str>()
                                .map(|s| s.to_string())
                                .or_else(|| p.downcast_ref::<String>().cloned())
                                .unwrap_or_else(|| "unknown panic".into());
                            Response::err(
                                id.clone(),
                                ErrorBody::new("internal", format!("internal error: {msg}")),
                            )
                        }
                    }
                }
            };
            let sent = sh.send(&resp);
            drop(resp);
            if let Some(a) = &opts.activity
                && a.running()
            {
                a.touch();
                a.running.fetch_sub(1, Ordering::SeqCst);
            }
            service.after_response();
            if shutdown || !sent {
                break;
            }
            match pop(&sh, false) {
                Ok(Some(item)) => next = Some(item),
                Ok(None) => break,
                Err(()) => service.idle(),
            }
        }
        // the reader may wait for room: let it go
        lock(&sh.queue).stopped = true;
        sh.room.notify_all();
        Ok(())
    })
}

/// Stack of the reader thread: it parses request lines (`serde_json` recurses once per
/// nesting level of a line: 128 levels at most, its recursion limit).
const READER_STACK_BYTES: usize = 1 << 20;

/// A `shutdown` body (for services).
pub fn shutdown_body() -> Body {
    Body::Shutdown(ShutdownResp { bye: true })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Cursor;

    /// Echoes `load` names, sleeps in `query` until cancelled, panics on `stats`.
    struct Mock;
    impl Service for Mock {
        fn handle(&mut self, req: Request<'static>, ctx: &Ctx<'_>) -> Result<Body, ErrorBody> {
            match req {
                Request::Shutdown {} => Ok(shutdown_body()),
                Request::Stats {} => panic!("boom"),
                Request::Query(q) if q.query.as_deref() == Some("wait") => {
                    let t = Instant::now();
                    while !ctx.cancel.load(Ordering::SeqCst) && t.elapsed().as_secs() < 5 {
                        std::thread::sleep(std::time::Duration::from_millis(1));
                    }
                    Err(ErrorBody::new("cancelled_mock", ""))
                }
                _ => Err(ErrorBody::new("mock", "")),
            }
        }
    }

    fn run(input: &str) -> Vec<serde_json::Value> {
        let mut out = Vec::new();
        serve_with(&mut Mock, Cursor::new(input.as_bytes().to_vec()), &mut out).unwrap();
        String::from_utf8(out)
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect()
    }

    #[test]
    fn malformed_lines_and_panics_are_answered() {
        let r = run(
            "garbage\n\n{\"id\":1,\"op\":\"stats\"}\n{\"id\":2,\"op\":\"nope\"}\n{\"id\":3,\"op\":\"shutdown\"}\n{\"id\":4,\"op\":\"stats\"}\n",
        );
        let kinds: Vec<_> = r.iter().map(|v| v["error"]["kind"].clone()).collect();
        // ping/cancel are out of band; everything else is answered in order.
        assert_eq!(r.len(), 4, "{r:?}");
        assert_eq!(kinds[0], "bad_request");
        assert_eq!(r[0]["id"], serde_json::Value::Null);
        assert_eq!(kinds[1], "internal");
        assert_eq!(kinds[2], "unknown_op");
        assert_eq!(r[3]["bye"], true);
    }

    #[test]
    fn cancel_reaches_a_running_request() {
        // The query blocks until its flag is set; the cancel line behind it is read by the
        // reader thread while the query runs.
        let r = run(
            "{\"id\":7,\"op\":\"query\",\"query\":\"wait\"}\n{\"id\":8,\"op\":\"cancel\",\"target\":7}\n",
        );
        let cancel = r.iter().find(|v| v["id"] == 8).unwrap();
        assert_eq!(cancel["cancelled"], true);
        let q = r.iter().find(|v| v["id"] == 7).unwrap();
        assert_eq!(q["error"]["kind"], "cancelled_mock");
    }

    #[test]
    fn overlong_line_is_skipped() {
        let mut buf = Vec::new();
        let data = format!("{}\n{{\"id\":1,\"op\":\"ping\"}}\n", "x".repeat(10));
        let mut c = Cursor::new(data.into_bytes());
        assert_eq!(read_line(&mut c, &mut buf, MAX_LINE).unwrap(), Line::Ok);
        assert_eq!(buf, b"xxxxxxxxxx");
        assert_eq!(read_line(&mut c, &mut buf, MAX_LINE).unwrap(), Line::Ok);
        assert_eq!(read_line(&mut c, &mut buf, MAX_LINE).unwrap(), Line::Eof);
        let mut c = Cursor::new(b"0123456789\nok\n".to_vec());
        assert_eq!(read_line(&mut c, &mut buf, 5).unwrap(), Line::TooLong);
        assert_eq!(read_line(&mut c, &mut buf, 5).unwrap(), Line::Ok);
        assert_eq!(buf, b"ok");
        // a bound of usize::MAX does not wrap to 0 (which read nothing: the end of input)
        let mut c = Cursor::new(b"abc\n".to_vec());
        assert_eq!(read_line(&mut c, &mut buf, usize::MAX).unwrap(), Line::Ok);
        assert_eq!(buf, b"abc");
    }

    #[test]
    fn a_line_that_is_not_utf8_is_answered_with_its_offset() {
        let mut out = Vec::new();
        let input = b"{\"id\":1,\"op\":\"p\xffing\"}\n{\"id\":2,\"op\":\"ping\"}\n".to_vec();
        serve_with(&mut Mock, Cursor::new(input), &mut out).unwrap();
        let r: Vec<serde_json::Value> = String::from_utf8(out)
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        assert_eq!(r.len(), 2, "{r:?}");
        // (the ping is answered out of band: either order)
        let err = r.iter().find(|v| v["ok"] == false).expect("the error");
        assert_eq!(err["error"]["kind"], "bad_request");
        assert_eq!(err["id"], serde_json::Value::Null);
        let msg = err["error"]["message"].as_str().unwrap();
        assert!(msg.contains("byte 15 (0xff)"), "{msg}");
        let ping = r.iter().find(|v| v["id"] == 2).expect("the ping");
        assert_eq!(ping["pong"], true);
    }

    /// Lines produced on demand, counted: `{"id":0,"op":"query","query":"wait"}`, then
    /// `n` requests.
    struct Lines {
        n: usize,
        made: Arc<std::sync::atomic::AtomicUsize>,
        cur: Vec<u8>,
    }

    impl io::Read for Lines {
        fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
            if self.cur.is_empty() {
                let i = self.made.load(Ordering::SeqCst);
                if i > self.n {
                    return Ok(0);
                }
                self.cur = if i == 0 {
                    b"{\"id\":0,\"op\":\"query\",\"query\":\"gate\"}\n".to_vec()
                } else {
                    format!(
                        "{{\"id\":{i},\"op\":\"facts\",\"text\":\"{}\"}}\n",
                        "x".repeat(100)
                    )
                    .into_bytes()
                };
                self.made.fetch_add(1, Ordering::SeqCst);
            }
            let k = buf.len().min(self.cur.len());
            buf[..k].copy_from_slice(&self.cur[..k]);
            self.cur.drain(..k);
            Ok(k)
        }
    }

    static GATE: AtomicBool = AtomicBool::new(false);

    struct Gated;
    impl Service for Gated {
        fn handle(&mut self, req: Request<'static>, _: &Ctx<'_>) -> Result<Body, ErrorBody> {
            if let Request::Query(_) = req {
                let t = Instant::now();
                while !GATE.load(Ordering::SeqCst) && t.elapsed().as_secs() < 120 {
                    std::thread::sleep(Duration::from_millis(2));
                }
            }
            Err(ErrorBody::new("mock", ""))
        }
    }

    #[test]
    fn the_queue_behind_a_running_request_is_bounded() {
        let made = Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let input = io::BufReader::with_capacity(
            64,
            Lines {
                n: 2000,
                made: made.clone(),
                cur: Vec::new(),
            },
        );
        let opts = ServeOptions {
            max_queue: 4,
            max_queue_bytes: 1 << 20,
            ..ServeOptions::default()
        };
        let server = std::thread::spawn(move || {
            let mut out = Vec::new();
            serve_with_options(&mut Gated, input, &mut out, &opts).unwrap();
            out
        });
        // while the first request runs, the reader stops once the queue is full
        let mut last = usize::MAX;
        let t = Instant::now();
        loop {
            std::thread::sleep(Duration::from_millis(200));
            let now = made.load(Ordering::SeqCst);
            if now == last || t.elapsed().as_secs() > 60 {
                break;
            }
            last = now;
        }
        let read = made.load(Ordering::SeqCst);
        assert!(read <= 8, "{read} lines read while one request runs");
        // released, every request is answered
        GATE.store(true, Ordering::SeqCst);
        let out = server.join().unwrap();
        assert_eq!(out.iter().filter(|&&b| b == b'\n').count(), 2001);
    }
}
