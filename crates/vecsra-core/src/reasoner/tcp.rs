//! The reasoner over TCP: a remote `vecsra-scasp --listen HOST:PORT` server speaking the
//! JSON-lines protocol of docs/scasp-engine.md §5.6 (issue 9; the paper's server-based setup).
//!
//! The same requests as [`super::pipe::PipeReasoner`] (load once, facts of the changed
//! predicates, one query per cycle) over a socket instead of a child's pipes, with what a
//! network adds:
//!
//! - **Token.** When a token is configured (`VECSRA_TOKEN` or `--token-file`, see
//!   [`TcpEndpoint`]) the first line of every connection is `{"op":"auth","token":..}`;
//!   a refusal is an [`CoreError::EngineRequest`] of kind `auth_failed` (a configuration
//!   error, not an engine failure: retrying cannot fix it).
//! - **Reconnect.** When the connection drops (the server restarted, an idle timeout, a
//!   reset), the next request reconnects once, reloads every program and resends the last
//!   facts of each dynamic predicate, then repeats the request: every request this backend
//!   sends is idempotent (`load` and `facts` replace, `query` only reads), so a repeat
//!   cannot change the result. [`TcpReasoner::reconnects`] counts them.
//! - **Safe hold.** When the server cannot be reached again, or does not answer within the
//!   client deadline (the query's timeout plus a grace period), the request fails with
//!   [`CoreError::EngineDied`] / [`CoreError::EngineTimeout`], exactly as a dead or hung
//!   child does: the agent holds a safe state and calls [`Reasoner::restart`], which here
//!   reconnects (a few attempts with back-off) and reloads; when that fails too the mission
//!   ends with the error in its report.
//! - **No blocking forever.** Connecting, writing and reading all have deadlines; the write
//!   and the reply of one request share one absolute deadline, checked between reads, so a
//!   peer that trickles one byte a second cannot extend it.
//! - **Bounded replies.** Every reply is read within the [`ReplyLimits`] of
//!   [`super::reply`] (docs/reliability.md §2); a reply past them is a
//!   [`CoreError::BadReply`], an engine failure.
//!
//! Plain blocking `std::net` sockets: one request is in flight at a time, so an async
//! runtime would add nothing.

use std::io::{BufRead, BufReader, Write};
use std::net::{Shutdown, SocketAddr, TcpStream, ToSocketAddrs};
use std::path::Path;
use std::time::{Duration, Instant};

use vecsra_scasp::server::tcp::Token;

use super::proto::{self, QueryResp, Reply, ReplyHead, Request};
use super::reply::{LineReader, ReplyLimits, Take, excerpt, parse_reply};
use super::{LoadInfo, ProgramSpec, QueryOptions, QueryResult, Reasoner};
use crate::error::CoreError;

/// Where the server is and how to prove who we are.
#[derive(Clone, Debug)]
pub struct TcpEndpoint {
    /// `HOST:PORT`.
    pub addr: String,
    /// The shared token, if the server wants one.
    pub token: Option<Token>,
}

impl TcpEndpoint {
    /// Parses `tcp://HOST:PORT`. The token comes from `token_file` when given, else from
    /// the `VECSRA_TOKEN` environment variable when set, else there is none.
    ///
    /// # Errors
    /// [`CoreError::InProcess`]-free: a bad URL or an unreadable/weak token is a
    /// [`CoreError::EngineRequest`] with `during` = `connect` and a message naming the
    /// flag or variable.
    pub fn parse(url: &str, token_file: Option<&Path>) -> Result<TcpEndpoint, CoreError> {
        let bad = |message: String| CoreError::EngineRequest {
            during: "connect".into(),
            kind: "bad_address".into(),
            message,
            diagnostics: Vec::new(),
        };
        let addr = url
            .strip_prefix("tcp://")
            .ok_or_else(|| bad(format!("--engine {url}: expected tcp://HOST:PORT")))?
            .trim_end_matches('/');
        match addr.rsplit_once(':') {
            Some((h, p)) if !h.is_empty() && p.parse::<u16>().is_ok() => {}
            _ => return Err(bad(format!("--engine {url}: expected tcp://HOST:PORT"))),
        }
        let token_err = |e: vecsra_scasp::server::tcp::TcpError| CoreError::EngineRequest {
            during: "connect".into(),
            kind: "bad_token".into(),
            message: e.to_string(),
            diagnostics: Vec::new(),
        };
        let token = match token_file {
            Some(f) => Some(Token::from_file(f).map_err(token_err)?),
            None => match std::env::var("VECSRA_TOKEN") {
                Ok(t) => Some(Token::new(&t, "VECSRA_TOKEN").map_err(token_err)?),
                Err(_) => None,
            },
        };
        Ok(TcpEndpoint {
            addr: addr.to_string(),
            token,
        })
    }
}

struct Conn {
    w: TcpStream,
    r: BufReader<TcpStream>,
    reader: LineReader,
}

/// How a request on the current connection went wrong.
enum Fail {
    /// The connection is gone (EOF, reset, broken pipe, idle close): reconnect and repeat.
    Lost(String),
    /// Any other failure (deadline, protocol, auth): no repeat.
    Other(CoreError),
}

/// A reasoner on a remote engine server.
pub struct TcpReasoner {
    ep: TcpEndpoint,
    conn: Option<Conn>,
    programs: Vec<ProgramSpec>,
    /// The last fact text sent per program and predicate: compared to skip unchanged
    /// predicates, resent after a reconnect.
    sent: super::SentFacts,
    next_id: u64,
    /// The bounds and deadlines of every reply.
    limits: ReplyLimits,
    connect_timeout: Duration,
    connects: u32,
    reconnects: u32,
    /// Fact deltas the engine refused (its tables drifted), each followed by a full send.
    resyncs: u32,
    /// Fact changes sent as deltas.
    deltas: u32,
}

impl TcpReasoner {
    /// A reasoner that will connect to `ep` at its first request.
    pub fn new(ep: TcpEndpoint) -> TcpReasoner {
        TcpReasoner {
            ep,
            conn: None,
            programs: Vec::new(),
            sent: Default::default(),
            next_id: 1,
            limits: ReplyLimits::default(),
            connect_timeout: Duration::from_secs(3),
            connects: 0,
            reconnects: 0,
            resyncs: 0,
            deltas: 0,
        }
    }

    /// The same reasoner with other reply bounds and deadlines.
    pub fn with_limits(mut self, limits: ReplyLimits) -> TcpReasoner {
        self.limits = limits;
        self
    }

    /// Connections opened so far (the first one included).
    pub fn connects(&self) -> u32 {
        self.connects
    }

    /// Dropped connections replaced transparently by a request.
    pub fn reconnects(&self) -> u32 {
        self.reconnects
    }

    /// How many fact deltas the engine refused (each was followed by a full send).
    pub fn resyncs(&self) -> u32 {
        self.resyncs
    }

    /// How many fact changes were sent as deltas against a version.
    pub fn deltas(&self) -> u32 {
        self.deltas
    }

    /// With `whole`, every decision sends every predicate whole, changed or not (no fact
    /// deltas: the reference they are tested against); without, only the facts that
    /// changed (the default).
    pub fn with_whole_facts(mut self, whole: bool) -> TcpReasoner {
        self.sent.set_whole(whole);
        self
    }

    fn url(&self) -> String {
        format!("tcp://{}", self.ep.addr)
    }

    fn lost(&self, during: &str, why: &str) -> CoreError {
        CoreError::EngineDied {
            status: format!("connection to {} lost: {why}", self.url()),
            during: during.to_string(),
            stderr_tail: "(a remote server: see its own log)".into(),
        }
    }

    /// Opens a connection and presents the token; nothing is loaded yet.
    fn open(&mut self, during: &str) -> Result<Conn, CoreError> {
        let addrs: Vec<SocketAddr> = self
            .ep
            .addr
            .to_socket_addrs()
            .map_err(|e| self.lost(during, &format!("cannot resolve: {e}")))?
            .collect();
        let mut last = None;
        let mut stream = None;
        for a in &addrs {
            match TcpStream::connect_timeout(a, self.connect_timeout) {
                Ok(s) => {
                    stream = Some(s);
                    break;
                }
                Err(e) => last = Some(e),
            }
        }
        let Some(s) = stream else {
            let e = last
                .map(|e| e.to_string())
                .unwrap_or_else(|| "no address".into());
            return Err(self.lost(during, &format!("cannot connect: {e}")));
        };
        let _ = s.set_nodelay(true);
        let setup = |e: std::io::Error| self.lost(during, &e.to_string());
        let r = BufReader::with_capacity(1 << 16, s.try_clone().map_err(setup)?);
        let mut conn = Conn {
            w: s,
            r,
            reader: LineReader::default(),
        };
        self.connects += 1;
        if let Some(t) = self.ep.token.clone() {
            let req = Request::Auth {
                token: t.as_str().into(),
            };
            let deadline = self.limits.facts_deadline();
            let r = match self.exchange(&mut conn, &req, deadline) {
                Ok(r) => r,
                Err(Fail::Lost(why)) => return Err(self.lost("auth", &why)),
                Err(Fail::Other(e)) => return Err(e),
            };
            r.check("auth")?;
        }
        Ok(conn)
    }

    /// Connects, reloads every program and resends every last fact text.
    fn connect_and_restore(&mut self, during: &str) -> Result<(), CoreError> {
        let mut conn = self.open(during)?;
        let programs = self.programs.clone();
        for p in &programs {
            let deadline = self.limits.load_deadline();
            let r = self.exchange_or_lost(&mut conn, &proto::load_req(p), deadline)?;
            r.check("load")?;
        }
        // The facts, one request per program, in a stable order.
        let reqs: Vec<Request<'static>> = self
            .sent
            .sorted()
            .into_iter()
            .map(|(prog, preds)| proto::facts_req_owned(prog, preds))
            .collect();
        for req in reqs {
            let deadline = self.limits.facts_deadline();
            let r = self.exchange_or_lost(&mut conn, &req, deadline)?;
            r.check("facts")?;
        }
        // the new connection's versions are its own: the next change syncs them again
        self.sent.unsync_all();
        self.conn = Some(conn);
        Ok(())
    }

    fn exchange_or_lost(
        &mut self,
        conn: &mut Conn,
        req: &Request<'_>,
        deadline: Duration,
    ) -> Result<Reply, CoreError> {
        match self.exchange(conn, req, deadline) {
            Ok(r) => Ok(r),
            Err(Fail::Lost(why)) => Err(self.lost(req.op(), &why)),
            Err(Fail::Other(e)) => Err(e),
        }
    }

    /// Writes one request on `conn` and reads the response with the same id.
    fn exchange(
        &mut self,
        conn: &mut Conn,
        req: &Request<'_>,
        deadline: Duration,
    ) -> Result<Reply, Fail> {
        let id = self.next_id;
        self.next_id += 1;
        let op = req.op();
        let line = proto::request_line(id, req);
        // One absolute deadline for the write and the reply: a peer that reads or writes
        // one byte at a time cannot extend it.
        let now = Instant::now();
        // (a deadline past the clock's range waits for good: it cannot be reached anyway)
        let end = now
            .checked_add(deadline)
            .unwrap_or_else(|| now + Duration::from_secs(1 << 40));
        let timeout = || {
            Fail::Other(CoreError::EngineTimeout {
                during: op.to_string(),
                ms: deadline.as_millis() as u64,
            })
        };
        let is_timeout = |e: &std::io::Error| {
            matches!(
                e.kind(),
                std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
            )
        };
        let mut out = line.as_bytes();
        while !out.is_empty() {
            let left = end.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return Err(timeout());
            }
            if let Err(e) = conn.w.set_write_timeout(Some(left)) {
                return Err(Fail::Lost(e.to_string()));
            }
            match conn.w.write(out) {
                Ok(0) => return Err(Fail::Lost(format!("cannot send `{op}`: closed"))),
                Ok(n) => out = &out[n..],
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) if is_timeout(&e) => return Err(timeout()),
                Err(e) => return Err(Fail::Lost(format!("cannot send `{op}`: {e}"))),
            }
        }
        let limits = self.limits;
        let Conn { r, reader, .. } = conn;
        reader.begin_reply();
        loop {
            reader.next_line();
            loop {
                let left = end.saturating_duration_since(Instant::now());
                if left.is_zero() {
                    return Err(timeout());
                }
                if let Err(e) = r.get_ref().set_read_timeout(Some(left)) {
                    return Err(Fail::Lost(e.to_string()));
                }
                let chunk = match r.fill_buf() {
                    Ok([]) => return Err(Fail::Lost("closed by the server".into())),
                    Ok(c) => c,
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                    Err(e) if is_timeout(&e) => return Err(timeout()),
                    Err(e) => return Err(Fail::Lost(e.to_string())),
                };
                let (n, t) = reader
                    .take(chunk, limits.max_reply_bytes)
                    .map_err(|f| Fail::Other(f.during(op)))?;
                r.consume(n);
                if t == Take::Line {
                    break;
                }
            }
            let head: ReplyHead =
                parse_reply(&reader.line, &limits).map_err(|f| Fail::Other(f.during(op)))?;
            match &head.id {
                Some(proto::Id::Num(n)) if *n == id => {
                    let line = std::mem::take(&mut reader.line);
                    return Ok(Reply { head, line });
                }
                None => {
                    let kind = head.error.as_ref().map(|e| e.kind.as_str());
                    if kind == Some("idle_timeout") {
                        return Err(Fail::Lost("the server closed an idle connection".into()));
                    }
                    if kind == Some("auth_failed") {
                        // Refused before any request was read: the caller reports it as
                        // the engine's error (a configuration problem, not a crash).
                        let line = std::mem::take(&mut reader.line);
                        return Ok(Reply { head, line });
                    }
                    return Err(Fail::Other(CoreError::Protocol {
                        during: op.to_string(),
                        message: format!("response without an id: {}", excerpt(&reader.line)),
                    }));
                }
                _ => continue, // a late answer to an older request
            }
        }
    }

    /// Sends one request, connecting first if needed; a dropped connection is replaced
    /// once and the request repeated.
    fn request(&mut self, req: &Request<'_>, deadline: Duration) -> Result<Reply, CoreError> {
        let op = req.op();
        let fresh = self.conn.is_none();
        if fresh {
            self.connect_and_restore(op)?;
        }
        let mut conn = self.conn.take().expect("connected above");
        match self.exchange(&mut conn, req, deadline) {
            Ok(r) => {
                self.conn = Some(conn);
                Ok(r)
            }
            Err(Fail::Other(e)) => Err(e), // the connection is dropped: state unknown
            Err(Fail::Lost(why)) if fresh => Err(self.lost(op, &why)),
            Err(Fail::Lost(_)) => {
                drop(conn);
                self.connect_and_restore(op)?;
                self.reconnects += 1;
                let mut conn = self.conn.take().expect("connected above");
                match self.exchange(&mut conn, req, deadline) {
                    Ok(r) => {
                        self.conn = Some(conn);
                        Ok(r)
                    }
                    Err(Fail::Lost(why)) => Err(self.lost(op, &why)),
                    Err(Fail::Other(e)) => Err(e),
                }
            }
        }
    }
}

impl Reasoner for TcpReasoner {
    fn backend(&self) -> String {
        self.url()
    }

    fn load(&mut self, program: &ProgramSpec) -> Result<LoadInfo, CoreError> {
        // Forget the old version first: a reconnect inside this request must not restore it.
        self.programs.retain(|p| p.name != program.name);
        self.sent.forget(&program.name);
        let r = self.request(&proto::load_req(program), self.limits.load_deadline())?;
        let body: proto::LoadResp = r.ok_body(&self.limits, "load")?;
        self.sent.loaded(&program.name, &body);
        self.programs.push(program.clone());
        Ok(body.into())
    }

    /// Sends the facts that changed as deltas when the engine's tables are known; when it
    /// refuses them (`version_mismatch`, `checksum_mismatch`: after a reconnect, say) they
    /// are sent again whole.
    fn replace_facts(
        &mut self,
        program: &str,
        facts: &[(String, String)],
    ) -> Result<usize, CoreError> {
        for attempt in 0..2 {
            let change = self.sent.change(program, facts);
            let Some(req) = change.request() else {
                return Ok(0);
            };
            let n = change.changed.len();
            let r = self.request(&req, self.limits.facts_deadline())?;
            match r.ok_body::<proto::FactsResp>(&self.limits, "facts") {
                Ok(resp) => {
                    drop(req);
                    self.deltas += u32::from(change.is_delta());
                    self.sent.record(change, &resp);
                    return Ok(n);
                }
                Err(e) if attempt == 0 && change.is_delta() && super::is_drift(&e) => {
                    self.sent.drifted(program);
                    self.resyncs += 1;
                }
                Err(e) => return Err(e),
            }
        }
        unreachable!("the second attempt sends the facts whole and returns")
    }

    fn query(
        &mut self,
        program: &str,
        query: &str,
        opts: &QueryOptions,
    ) -> Result<QueryResult, CoreError> {
        let req = proto::agent_query(program, query, opts, self.sent.capable());
        let r = self.request(&req, self.limits.query_deadline(opts.timeout))?;
        let body: QueryResp = r.ok_body(&self.limits, "query")?;
        Ok(proto::agent_result(body, opts))
    }

    /// Reconnects (up to five attempts, 100 ms to 1.6 s apart) and reloads every program.
    fn restart(&mut self) -> Result<(), CoreError> {
        if let Some(c) = self.conn.take() {
            let _ = c.w.shutdown(Shutdown::Both);
        }
        let mut wait = Duration::from_millis(100);
        let mut last = None;
        for _ in 0..5 {
            match self.connect_and_restore("restart") {
                Ok(()) => return Ok(()),
                Err(e) if e.is_engine_failure() => last = Some(e),
                Err(e) => return Err(e),
            }
            std::thread::sleep(wait);
            wait *= 2;
        }
        Err(last.unwrap_or_else(|| self.lost("restart", "no attempt made")))
    }
}

#[cfg(test)]
impl TcpReasoner {
    /// Test-only fault: drops the connection abruptly, as a network failure would; the next
    /// request reconnects.
    fn drop_connection(&mut self) -> bool {
        match self.conn.as_ref() {
            Some(c) => c.w.shutdown(Shutdown::Both).is_ok(),
            None => false,
        }
    }
}

impl Drop for TcpReasoner {
    fn drop(&mut self) {
        if let Some(mut c) = self.conn.take() {
            // Ends this session on the server at once (not only at our close).
            let _ = c.w.write_all(b"{\"id\":0,\"op\":\"shutdown\"}\n");
            let _ = c.w.shutdown(Shutdown::Write);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::reasoner::proto::Checksum;
    use vecsra_scasp::server::tcp::{TcpOptions, TcpServer, TcpServerHandle};

    const TOKEN: &str = "0123456789abcdef-token";
    const KB: &str = "pos(0).\nact(right) :- pos(X), X < 10.\nact(stop) :- pos(10).\n";

    fn server(addr: &str, token: bool) -> TcpServerHandle {
        let mut o = TcpOptions::new(addr);
        o.log = false;
        if token {
            o.token = Some(Token::new(TOKEN, "test").unwrap());
        }
        TcpServer::bind(o).unwrap().spawn().unwrap()
    }

    fn endpoint(h: &TcpServerHandle, token: Option<&str>) -> TcpEndpoint {
        TcpEndpoint {
            addr: h.local_addr().to_string(),
            token: token.map(|t| Token::new(t, "test").unwrap()),
        }
    }

    fn spec() -> ProgramSpec {
        ProgramSpec::new("kb", KB, &["pos/1"])
    }

    fn act(r: &mut TcpReasoner) -> Result<String, CoreError> {
        let q = r.query("kb", "act(A)", &QueryOptions::default())?;
        Ok(q.answer
            .map(|a| a.bindings["A"].clone())
            .unwrap_or_default())
    }

    fn pos(v: u32) -> Vec<(String, String)> {
        vec![("pos/1".into(), format!("pos({v}).\n"))]
    }

    #[test]
    fn a_cycle_over_a_loopback_server() {
        let h = server("127.0.0.1:0", false);
        let mut r = TcpReasoner::new(endpoint(&h, None));
        r.load(&spec()).unwrap();
        assert_eq!(act(&mut r).unwrap(), "right");
        let d = r
            .decide("kb", &pos(10), "act(A)", &QueryOptions::default())
            .unwrap();
        assert_eq!(d.timings.preds_sent, 1);
        assert_eq!(d.result.answer.unwrap().bindings["A"], "stop");
        // Unchanged facts are not sent again.
        assert_eq!(r.replace_facts("kb", &pos(10)).unwrap(), 0);
        assert_eq!(r.connects(), 1);
        assert!(r.backend().starts_with("tcp://127.0.0.1:"));
    }

    /// Many facts, so that a change of one is sent as a delta.
    fn many(v: u32) -> Vec<(String, String)> {
        let mut t: String = (20..40).map(|i| format!("pos({i}).\n")).collect();
        t.push_str(&format!("pos({v}).\n"));
        vec![("pos/1".into(), t)]
    }

    #[test]
    fn drift_is_refused_and_the_facts_are_sent_whole_again() {
        let h = server("127.0.0.1:0", false);
        let mut r = TcpReasoner::new(endpoint(&h, None));
        r.load(&spec()).unwrap();
        let opts = QueryOptions::default();
        let decide = |r: &mut TcpReasoner, v: u32| {
            let d = r.decide("kb", &many(v), "act(A)", &opts).unwrap();
            d.result.answer.unwrap().bindings["A"].clone()
        };
        // the load's own fact `pos(0)`: the first change replaces, and syncs
        assert!(!r.sent.sends_deltas("kb"));
        assert_eq!(decide(&mut r, 3), "right");
        assert!(r.sent.sends_deltas("kb"));
        let next = many(10);
        let delta = r.sent.change("kb", &next);
        assert!(delta.is_delta() && delta.replace.is_empty());
        assert_eq!(decide(&mut r, 10), "stop");
        assert_eq!(r.resyncs(), 0);
        // a client that lost count of the versions: refused, then sent whole
        if let Some(p) = r.sent.0.get_mut("kb") {
            p.synced = p.synced.map(|v| v + 7);
        }
        assert_eq!(decide(&mut r, 4), "right");
        assert_eq!(r.resyncs(), 1);
        assert!(r.sent.sends_deltas("kb"));
        // a delta the engine never got (the client believes it took `pos(10)` instead of
        // `pos(4)`): the next delta's checksum is refused, then everything is sent whole
        if let Some(p) = r.sent.0.get_mut("kb") {
            let t = many(10).remove(0).1;
            p.checksum = Checksum::of_lines(&t);
            p.texts.insert("pos/1".into(), t);
        }
        assert_eq!(decide(&mut r, 5), "right");
        assert_eq!(r.resyncs(), 2);
        assert_eq!(decide(&mut r, 10), "stop");
        assert_eq!(r.resyncs(), 2);
    }

    #[test]
    fn a_dropped_connection_reconnects_with_the_program_and_facts() {
        let h = server("127.0.0.1:0", true);
        let mut r = TcpReasoner::new(endpoint(&h, Some(TOKEN)));
        r.load(&spec()).unwrap();
        r.replace_facts("kb", &pos(10)).unwrap();
        assert!(r.drop_connection());
        // The next request reconnects, reloads, resends pos(10), and repeats the query.
        assert_eq!(act(&mut r).unwrap(), "stop");
        assert_eq!(r.reconnects(), 1);
        assert_eq!(r.connects(), 2);
    }

    #[test]
    fn a_reconnect_restores_programs_that_were_sent_no_facts() {
        let h = server("127.0.0.1:0", false);
        let mut r = TcpReasoner::new(endpoint(&h, None));
        r.load(&spec()).unwrap();
        r.load(&ProgramSpec::new("other", "q(1).\n", &["p/1"]))
            .unwrap();
        r.replace_facts("kb", &many(10)).unwrap();
        assert!(r.drop_connection());
        // `other` was never sent facts: nothing to restore for it, and no empty request
        assert_eq!(act(&mut r).unwrap(), "stop");
        assert_eq!(r.reconnects(), 1);
        // after the reconnect the next change is sent whole, then as deltas again
        assert_eq!(r.replace_facts("kb", &many(4)).unwrap(), 1);
        assert!(r.sent.sends_deltas("kb"));
        assert_eq!(act(&mut r).unwrap(), "right");
        assert_eq!(r.resyncs(), 0);
    }

    #[test]
    fn a_restarted_server_is_found_again() {
        let mut h = server("127.0.0.1:0", false);
        let addr = h.local_addr().to_string();
        let mut r = TcpReasoner::new(endpoint(&h, None));
        r.load(&spec()).unwrap();
        r.replace_facts("kb", &pos(10)).unwrap();
        h.stop();
        let _h2 = server(&addr, false);
        assert_eq!(act(&mut r).unwrap(), "stop");
        assert_eq!(r.reconnects(), 1);
    }

    #[test]
    fn a_dead_server_is_an_engine_failure_and_restart_says_why() {
        let mut h = server("127.0.0.1:0", false);
        let mut r = TcpReasoner::new(endpoint(&h, None));
        r.load(&spec()).unwrap();
        h.stop();
        let e = act(&mut r).unwrap_err();
        assert!(e.is_engine_failure(), "{e}");
        let e = r.restart().unwrap_err();
        assert!(e.to_string().contains("cannot connect"), "{e}");
    }

    #[test]
    fn a_wrong_or_missing_token_is_refused() {
        let h = server("127.0.0.1:0", true);
        for tok in [None, Some("0123456789abcdef-wrong")] {
            let mut r = TcpReasoner::new(endpoint(&h, tok));
            let e = r.load(&spec()).unwrap_err();
            assert!(!e.is_engine_failure(), "{e}");
            match &e {
                CoreError::EngineRequest { kind, .. } => assert_eq!(kind, "auth_failed"),
                other => panic!("{other}"),
            }
        }
    }

    #[test]
    fn endpoints_parse() {
        let e = TcpEndpoint::parse("tcp://127.0.0.1:7000", None).unwrap();
        assert_eq!(e.addr, "127.0.0.1:7000");
        for bad in ["127.0.0.1:7000", "tcp://host", "tcp://:70", "tcp://h:99999"] {
            assert!(TcpEndpoint::parse(bad, None).is_err(), "{bad}");
        }
        let err = TcpEndpoint::parse("tcp://h:1", Some(Path::new("/nonexistent/t")))
            .unwrap_err()
            .to_string();
        assert!(err.contains("/nonexistent/t"), "{err}");
    }

    #[test]
    fn an_unreachable_server_is_an_engine_failure() {
        // Port 1 on loopback: nothing listens there in a test environment.
        let mut r = TcpReasoner::new(TcpEndpoint::parse("tcp://127.0.0.1:1", None).unwrap());
        let err = r.load(&ProgramSpec::new("k", "p.", &[])).unwrap_err();
        assert!(err.is_engine_failure(), "{err}");
        assert!(err.to_string().contains("tcp://127.0.0.1:1"), "{err}");
    }
}
