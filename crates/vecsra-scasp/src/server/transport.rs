//! The server's threads (docs/scasp-engine.md §5.6): a reader thread that splits input lines,
//! answers `ping` and `cancel` out of band and queues every other request; the calling
//! thread that handles the queue one request at a time, in order; one writer lock so that
//! every response is one whole line.
//!
//! Cancellation: every queued request gets an `Arc<AtomicBool>` at the moment the reader
//! queues it. `cancel` sets the flags of every queued or running request with that id; a
//! running query polls its flag (the solver checks it with the deadline), a queued one sees
//! it set when it starts and answers `cancelled` at once.
//!
//! Nothing here ends the process: malformed lines and unknown ops are answered, a panic in
//! a handler is caught and answered as `internal`, an over-long line is skipped to its end
//! and answered as `bad_request`. Only `shutdown` and the end of input stop the loop.

use super::wire::{
    Body, CancelResp, Envelope, ErrorBody, PingResp, Request, Response, ShutdownResp, parse_line,
};
use rustc_hash::FxHashMap;
use serde_json::Value;
use std::io::{self, BufRead, Write};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Longest accepted input line, in bytes (64 MiB). A longer line is skipped and answered
/// with a `bad_request`.
pub const MAX_LINE: usize = 64 << 20;

/// Options of [`serve_with_options`] (the TCP server, `server::tcp`, sets them per
/// connection; [`serve_with`] uses the defaults).
#[derive(Clone, Debug)]
pub struct ServeOptions {
    /// Longest accepted input line, in bytes; a longer line is skipped and answered with a
    /// `bad_request` naming the limit.
    pub max_line: usize,
    /// At the end of input (or an input error), cancel the running and queued requests
    /// instead of finishing them: a network client that went away is not waiting for them.
    pub cancel_on_eof: bool,
}

impl Default for ServeOptions {
    fn default() -> Self {
        ServeOptions {
            max_line: MAX_LINE,
            cancel_on_eof: false,
        }
    }
}

/// What a request handler sees besides its request.
pub struct Ctx<'a> {
    /// The request's id.
    pub id: &'a Value,
    /// Set by `cancel` (polled by running queries).
    pub cancel: &'a Arc<AtomicBool>,
    /// Requests received so far (all ops, including this one).
    pub requests: u64,
    /// When the server started.
    pub started: Instant,
}

/// The request handler: everything but `ping` and `cancel`, which the transport answers.
pub trait Service {
    /// Handles one request. `Request::Ping` and `Request::Cancel` never arrive here;
    /// `Request::Shutdown` does (after it the transport stops).
    fn handle(&mut self, req: Request, ctx: &Ctx<'_>) -> Result<Body, ErrorBody>;

    /// Called after each response has been written: work that need not delay it (the
    /// engine frees the answers of the last query here).
    fn after_response(&mut self) {}

    /// Called after [`Service::after_response`] when no request is waiting: work a later
    /// request would otherwise do first (the engine builds the fact version a `facts`
    /// change made stale, while the client prepares its query). A request that arrives
    /// meanwhile waits for it.
    fn idle(&mut self) {}
}

type Flags = FxHashMap<String, Vec<Arc<AtomicBool>>>;

struct Shared<W> {
    out: Mutex<W>,
    inflight: Mutex<Flags>,
    busy: Mutex<Option<Value>>,
    requests: std::sync::atomic::AtomicU64,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|p| p.into_inner())
}

fn id_key(id: &Value) -> String {
    id.to_string()
}

thread_local! {
    /// The response line being written, reused from one response to the next (per thread:
    /// the reader thread answers `ping`/`cancel` while the handler thread encodes).
    static LINE: std::cell::RefCell<Vec<u8>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// A reused line buffer larger than this is given back after use.
const KEEP_LINE: usize = 1 << 20;

impl<W: Write> Shared<W> {
    fn send(&self, r: &Response) {
        LINE.with(|cell| {
            let mut guard = cell.try_borrow_mut();
            let mut fresh = Vec::new();
            let line: &mut Vec<u8> = match guard.as_deref_mut() {
                Ok(l) => l,
                Err(_) => &mut fresh,
            };
            line.clear();
            r.write_line(line);
            line.push(b'\n');
            {
                let mut out = lock(&self.out);
                // A closed stdout cannot be answered on; the loop ends at the next read.
                let _ = out.write_all(line).and_then(|_| out.flush());
            }
            if line.capacity() > KEEP_LINE {
                *line = Vec::new();
            }
        })
    }
}

enum Item {
    Req {
        id: Value,
        req: Result<Request, ErrorBody>,
        flag: Arc<AtomicBool>,
    },
}

/// Reads one line into `buf` (without the newline). `Ok(None)` at end of input;
/// `Ok(Some(false))` for a line longer than `max` bytes (skipped to its end).
fn read_line<R: BufRead>(r: &mut R, buf: &mut Vec<u8>, max: usize) -> io::Result<Option<bool>> {
    buf.clear();
    let n = <&mut R as io::Read>::take(&mut *r, max as u64 + 1).read_until(b'\n', buf)?;
    if n == 0 {
        return Ok(None);
    }
    if buf.last() == Some(&b'\n') {
        buf.pop();
        if buf.last() == Some(&b'\r') {
            buf.pop();
        }
        return Ok(Some(true));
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
        return Ok(Some(false));
    }
    Ok(Some(true)) // last line without a newline
}

fn cancel_all<W>(sh: &Shared<W>) {
    for flags in lock(&sh.inflight).values() {
        for f in flags {
            f.store(true, Ordering::SeqCst);
        }
    }
}

fn reader_loop<R: BufRead, W: Write>(
    mut input: R,
    sh: &Shared<W>,
    tx: mpsc::Sender<Item>,
    opts: &ServeOptions,
) {
    let mut buf = Vec::with_capacity(4096);
    loop {
        let env = match read_line(&mut input, &mut buf, opts.max_line) {
            Ok(None) => {
                if opts.cancel_on_eof {
                    cancel_all(sh);
                }
                return;
            }
            Err(e) => {
                if opts.cancel_on_eof {
                    cancel_all(sh);
                } else {
                    eprintln!("vecsra-scasp --server: input error: {e}");
                }
                return;
            }
            Ok(Some(false)) => Envelope {
                id: Value::Null,
                req: Err(ErrorBody::new(
                    "bad_request",
                    format!("line longer than {} bytes", opts.max_line),
                )),
            },
            Ok(Some(true)) => match std::str::from_utf8(&buf) {
                Err(e) => Envelope {
                    id: Value::Null,
                    req: Err(ErrorBody::new(
                        "bad_request",
                        format!("line is not UTF-8: {e}"),
                    )),
                },
                Ok(s) if s.trim().is_empty() => continue,
                Ok(s) => parse_line(s),
            },
        };
        sh.requests.fetch_add(1, Ordering::Relaxed);
        match env.req {
            Ok(Request::Ping) => {
                let busy = lock(&sh.busy).clone();
                sh.send(&Response::ok(
                    env.id,
                    Body::Ping(PingResp { pong: true, busy }),
                ));
            }
            Ok(Request::Cancel(c)) => {
                let mut found = false;
                if let Some(flags) = lock(&sh.inflight).get(&id_key(&c.target)) {
                    for f in flags {
                        f.store(true, Ordering::SeqCst);
                        found = true;
                    }
                }
                sh.send(&Response::ok(
                    env.id,
                    Body::Cancel(CancelResp {
                        target: c.target,
                        cancelled: found,
                    }),
                ));
            }
            req => {
                let shutdown = matches!(req, Ok(Request::Shutdown));
                let flag = Arc::new(AtomicBool::new(false));
                if req.is_ok() {
                    lock(&sh.inflight)
                        .entry(id_key(&env.id))
                        .or_default()
                        .push(flag.clone());
                }
                if tx
                    .send(Item::Req {
                        id: env.id,
                        req,
                        flag,
                    })
                    .is_err()
                    || shutdown
                {
                    return;
                }
            }
        }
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
        inflight: Mutex::new(FxHashMap::default()),
        busy: Mutex::new(None),
        requests: Default::default(),
    };
    let (tx, rx) = mpsc::channel::<Item>();
    std::thread::scope(|scope| {
        let shr = &sh;
        std::thread::Builder::new()
            .name("scasp-server-reader".into())
            .spawn_scoped(scope, move || reader_loop(input, shr, tx, opts))
            .map_err(io::Error::other)?;
        let mut next: Option<Item> = None;
        while let Some(Item::Req { id, req, flag }) = next.take().or_else(|| rx.recv().ok()) {
            let shutdown = matches!(req, Ok(Request::Shutdown));
            let resp = match req {
                Err(e) => Response::err(id.clone(), e),
                Ok(req) => {
                    *lock(&sh.busy) = Some(id.clone());
                    let ctx = Ctx {
                        id: &id,
                        cancel: &flag,
                        requests: sh.requests.load(Ordering::Relaxed),
                        started,
                    };
                    let r = catch_unwind(AssertUnwindSafe(|| service.handle(req, &ctx)));
                    *lock(&sh.busy) = None;
                    let key = id_key(&id);
                    let mut inflight = lock(&sh.inflight);
                    if let Some(v) = inflight.get_mut(&key) {
                        v.retain(|f| !Arc::ptr_eq(f, &flag));
                        if v.is_empty() {
                            inflight.remove(&key);
                        }
                    }
                    drop(inflight);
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
            sh.send(&resp);
            drop(resp);
            service.after_response();
            if shutdown {
                break;
            }
            match rx.try_recv() {
                Ok(item) => next = Some(item),
                Err(mpsc::TryRecvError::Empty) => service.idle(),
                Err(mpsc::TryRecvError::Disconnected) => {}
            }
        }
        Ok(())
    })
}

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
        fn handle(&mut self, req: Request, ctx: &Ctx<'_>) -> Result<Body, ErrorBody> {
            match req {
                Request::Shutdown => Ok(shutdown_body()),
                Request::Stats => panic!("boom"),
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

    fn run(input: &str) -> Vec<Value> {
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
        assert_eq!(r[0]["id"], Value::Null);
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
        assert_eq!(read_line(&mut c, &mut buf, MAX_LINE).unwrap(), Some(true));
        assert_eq!(buf, b"xxxxxxxxxx");
        assert_eq!(read_line(&mut c, &mut buf, MAX_LINE).unwrap(), Some(true));
        assert_eq!(read_line(&mut c, &mut buf, MAX_LINE).unwrap(), None);
        let mut c = Cursor::new(b"0123456789\nok\n".to_vec());
        assert_eq!(read_line(&mut c, &mut buf, 5).unwrap(), Some(false));
        assert_eq!(read_line(&mut c, &mut buf, 5).unwrap(), Some(true));
        assert_eq!(buf, b"ok");
    }
}
