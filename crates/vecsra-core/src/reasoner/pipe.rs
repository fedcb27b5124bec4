//! The default reasoner backend: an engine child process over pipes, speaking the JSON-lines
//! protocol of docs/scasp-engine.md §5.6 (requests on its stdin, responses on its stdout, one
//! object per line).
//!
//! The child is treated as a fallible resource (docs/style.md habit 8): it is spawned with
//! `kill_on_drop`, each request is written while its response is already being read, in
//! the same future (so a full stdout pipe can never deadlock against a blocked write, and no
//! writer task or channel sits between a request and the pipe), its stderr is drained
//! continuously into a bounded tail ([`StderrTail`]: 20 lines of at most 1 KiB), and when it
//! dies its exit is awaited and reported as [`CoreError::EngineDied`] with the tail of its
//! stderr. Every reply is read within the [`ReplyLimits`] of [`super::reply`] (length,
//! nesting, UTF-8, JSON; docs/reliability.md §2): a reply past them kills the child and
//! yields [`CoreError::BadReply`]. A request that gets no response within its client
//! deadline (the query's own timeout plus the grace; the load and facts deadlines of
//! [`ReplyLimits`]) kills the child and yields [`CoreError::EngineTimeout`].
//! [`Reasoner::restart`] spawns a new child and reloads every program.
//!
//! Exchange, as sent and received by this module:
//!
//! ```text
//! → {"id":1,"op":"load","name":"slice","text":"choose_action(A,S,G) :- ...","dynamic":["at/2"]}
//! ← {"id":1,"ok":true,"name":"slice","warnings":[],"stats":{"compile_ms":1.9}}
//! → {"id":2,"op":"facts","name":"slice","replace":["at/2"],"text":"at(drone,w1).\n"}
//! ← {"id":2,"ok":true,"facts":1,"version":2}
//! → {"id":3,"op":"query","name":"slice","query":"choose_action(A, s, deliver(p1,t1))",
//!    "max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact",
//!    "human":false}
//! ← {"id":3,"ok":true,"status":"complete","answers":[{"n":1,"text":{"A":"move_to(w2)"},
//!    "tree":["query","",[...]],"steps":1840,"ms":0.31}],"ms":0.35}
//! ```

use std::collections::VecDeque;
use std::path::PathBuf;
use std::process::Stdio;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use tokio::io::{AsyncBufReadExt, AsyncReadExt, AsyncWriteExt, BufReader};
use tokio::process::{Child, ChildStdin, ChildStdout};

use super::proto::{self, QueryReq, QueryResp, Reply, ReplyHead, Request, TreeOpt, millis};
use super::reply::{LineReader, ReplyLimits, Take, excerpt, parse_reply};
use super::{Decided, LoadInfo, ProgramSpec, QueryOptions, QueryResult, QueryStatus, Reasoner};
use crate::error::CoreError;

/// How many stderr lines of the child are kept for error reports.
const STDERR_TAIL_LINES: usize = 20;

/// How many bytes of each kept stderr line are kept (the rest is cut).
const STDERR_LINE_BYTES: usize = 1024;

/// The end of an engine's stderr: its last [`STDERR_TAIL_LINES`] lines, each cut to
/// [`STDERR_LINE_BYTES`] (docs/reliability.md §2.3). An endless stream, with or without
/// newlines, keeps at most about 21 KiB here.
#[derive(Debug, Default)]
pub(crate) struct StderrTail {
    lines: VecDeque<String>,
    cur: Vec<u8>,
    cut: bool,
    /// Bytes seen in all.
    pub bytes: u64,
}

impl StderrTail {
    /// Takes a chunk of the stream.
    pub(crate) fn push(&mut self, chunk: &[u8]) {
        self.bytes = self.bytes.saturating_add(chunk.len() as u64);
        for piece in chunk.split_inclusive(|&b| b == b'\n') {
            let (body, nl) = match piece.split_last() {
                Some((b'\n', body)) => (body, true),
                _ => (piece, false),
            };
            let room = STDERR_LINE_BYTES.saturating_sub(self.cur.len());
            if body.len() > room {
                self.cur.extend_from_slice(&body[..room]);
                self.cut = true;
            } else {
                self.cur.extend_from_slice(body);
            }
            if nl {
                self.end_line();
            }
        }
    }

    fn end_line(&mut self) {
        let mut l = String::from_utf8_lossy(&self.cur).into_owned();
        if self.cut {
            l.push_str(" …(cut)");
        }
        if self.lines.len() == STDERR_TAIL_LINES {
            self.lines.pop_front();
        }
        self.lines.push_back(l);
        self.cur.clear();
        self.cut = false;
    }

    /// The kept lines and the unfinished one, joined by newlines.
    pub(crate) fn text(&self) -> String {
        let mut out: Vec<String> = self.lines.iter().cloned().collect();
        if !self.cur.is_empty() {
            let mut l = String::from_utf8_lossy(&self.cur).into_owned();
            if self.cut {
                l.push_str(" …(cut)");
            }
            out.push(l);
        }
        out.join("\n")
    }
}

/// The mimalloc option set for engine children (see [`PipeReasoner`]'s spawn): `0`
/// disables transparent huge pages in the child unless the environment sets it already.
pub const ENGINE_THP_VAR: &str = vecsra_scasp::server::THP_VAR;

/// The program and arguments that start an engine server.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EngineCommand {
    /// The executable.
    pub program: PathBuf,
    /// Its arguments (e.g. `engine --server` or `--server`).
    pub args: Vec<String>,
}

/// Where the reference s(CASP) comes from (`--engine swipl`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SwiplConfig {
    /// The `swipl` binary, or a script that starts it (default: `swipl` on `PATH`).
    pub swipl: Option<PathBuf>,
    /// The s(CASP) `prolog/` directory, added as `-p library=DIR` (default: the installed
    /// `scasp` pack).
    pub scasp_lib: Option<PathBuf>,
}

impl SwiplConfig {
    /// `VECSRA_SWIPL` and `VECSRA_SCASP_LIB`, each replaced by the flag when one is given.
    pub fn from_env_or(swipl: Option<PathBuf>, scasp_lib: Option<PathBuf>) -> SwiplConfig {
        let env = |k: &str| {
            std::env::var_os(k)
                .filter(|v| !v.is_empty())
                .map(PathBuf::from)
        };
        SwiplConfig {
            swipl: swipl.or_else(|| env("VECSRA_SWIPL")),
            scasp_lib: scasp_lib.or_else(|| env("VECSRA_SCASP_LIB")),
        }
    }
}

/// How long the `--check` probe of the swipl backend may take (it compiles the library).
const SWIPL_PROBE_LIMIT: Duration = Duration::from_secs(60);

/// The SWI-Prolog driver, embedded so that an installed binary needs no checkout.
pub const SWIPL_DRIVER: &str = include_str!("../../../../engines/swipl/vecsra_scasp_driver.pl");

/// Writes [`SWIPL_DRIVER`] to `vecsra-driver-<hash>.pl` in the temporary directory (once per
/// content; written to a unique name, then renamed, so concurrent runs never see half a file)
/// and returns its path.
fn swipl_driver_file() -> std::io::Result<PathBuf> {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    SWIPL_DRIVER.hash(&mut h);
    let dir = std::env::temp_dir();
    let path = dir.join(format!("vecsra-driver-{:016x}.pl", h.finish()));
    if std::fs::read_to_string(&path).is_ok_and(|t| t == SWIPL_DRIVER) {
        return Ok(path);
    }
    let tmp = dir.join(format!(
        "vecsra-driver-{:016x}.{}.tmp",
        h.finish(),
        std::process::id()
    ));
    std::fs::write(&tmp, SWIPL_DRIVER)?;
    std::fs::rename(&tmp, &path)?;
    Ok(path)
}

impl EngineCommand {
    /// `program --server`: an external `vecsra-scasp` binary.
    pub fn scasp_binary(program: impl Into<PathBuf>) -> EngineCommand {
        EngineCommand {
            program: program.into(),
            args: vec!["--server".into()],
        }
    }

    /// The reference s(CASP) in SWI-Prolog: `swipl [-p library=LIB] DRIVER`, where DRIVER is
    /// the driver embedded in this library (`engines/swipl/vecsra_scasp_driver.pl`, written
    /// to a file in the temporary directory) unless `VECSRA_SWIPL_DRIVER` names another.
    ///
    /// Before it returns, the engine is probed: the driver's `--check` loads `library(scasp)`
    /// and answers a trivial query. Any wrapper script that starts SWI-Prolog works as
    /// `cfg.swipl`.
    ///
    /// # Errors
    /// [`CoreError::EngineUnavailable`] naming what is missing and what to install or set:
    /// `swipl` cannot be run, the library directory holds no `scasp.pl`, the library is not
    /// found, or the probe did not answer (with the end of its stderr).
    pub fn swipl(cfg: &SwiplConfig) -> Result<EngineCommand, CoreError> {
        let unavailable = |message: String| CoreError::EngineUnavailable { message };
        let program = cfg.swipl.clone().unwrap_or_else(|| PathBuf::from("swipl"));
        let mut args = Vec::new();
        if let Some(lib) = &cfg.scasp_lib {
            if !lib.join("scasp.pl").is_file() {
                return Err(unavailable(format!(
                    "--engine swipl: the s(CASP) library directory {} holds no scasp.pl; \
                     VECSRA_SCASP_LIB / --scasp-lib must name s(CASP)'s prolog/ directory \
                     (the one that holds scasp.pl and scasp/)",
                    lib.display()
                )));
            }
            args.push("-p".to_string());
            args.push(format!("library={}", lib.display()));
        }
        let driver = match std::env::var_os("VECSRA_SWIPL_DRIVER") {
            Some(d) => {
                let d = PathBuf::from(d);
                if !d.is_file() {
                    return Err(unavailable(format!(
                        "--engine swipl: VECSRA_SWIPL_DRIVER names {}, which does not exist",
                        d.display()
                    )));
                }
                d
            }
            None => swipl_driver_file().map_err(|e| {
                unavailable(format!(
                    "--engine swipl: cannot write the SWI-Prolog driver to the temporary \
                     directory: {e}"
                ))
            })?,
        };
        args.push(driver.display().to_string());
        let cmd = EngineCommand { program, args };
        cmd.probe_swipl(cfg)?;
        Ok(cmd)
    }

    /// Runs the driver's `--check` (see [`EngineCommand::swipl`]).
    fn probe_swipl(&self, cfg: &SwiplConfig) -> Result<(), CoreError> {
        let unavailable = |message: String| CoreError::EngineUnavailable { message };
        let shown = self.program.display();
        let mut child = match std::process::Command::new(&self.program)
            .args(&self.args)
            .arg("--check")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
        {
            Ok(c) => c,
            Err(e) => {
                return Err(unavailable(format!(
                    "--engine swipl: cannot run `{shown}` ({e}); install SWI-Prolog (Debian: \
                     apt-get install swi-prolog-nox) or set VECSRA_SWIPL / --swipl to the path \
                     of swipl or of a script that starts it"
                )));
            }
        };
        let stderr = child.stderr.take();
        let reader = std::thread::spawn(move || {
            let mut text = String::new();
            if let Some(mut e) = stderr {
                use std::io::Read as _;
                let _ = e.by_ref().take(64 << 10).read_to_string(&mut text);
            }
            text
        });
        let t0 = Instant::now();
        let status = loop {
            match child.try_wait() {
                Ok(Some(s)) => break Some(s),
                Ok(None) if t0.elapsed() < SWIPL_PROBE_LIMIT => {
                    std::thread::sleep(Duration::from_millis(20));
                }
                _ => {
                    let _ = child.kill();
                    let _ = child.wait();
                    break None;
                }
            }
        };
        let err = reader.join().unwrap_or_default();
        let tail: Vec<&str> = err.lines().rev().take(6).collect();
        let tail: Vec<&str> = tail.into_iter().rev().collect();
        let tail = tail.join("\n");
        match status.and_then(|s| s.code()) {
            Some(0) => Ok(()),
            Some(3) => Err(unavailable(match &cfg.scasp_lib {
                Some(lib) => format!(
                    "--engine swipl: `{shown}` does not find library(scasp) in {}; \
                     VECSRA_SCASP_LIB / --scasp-lib must name s(CASP)'s prolog/ directory",
                    lib.display()
                ),
                None => format!(
                    "--engine swipl: `{shown}` has no library(scasp); set VECSRA_SCASP_LIB \
                     or --scasp-lib to the prolog/ directory of s(CASP) 1.1.4 (for example \
                     a checkout of github.com/SWI-Prolog/sCASP), or install the pack with \
                     `swipl pack install scasp`"
                ),
            })),
            None if status.is_none() => Err(unavailable(format!(
                "--engine swipl: `{shown} {} --check` did not finish within {} s",
                self.args.join(" "),
                SWIPL_PROBE_LIMIT.as_secs()
            ))),
            code => Err(unavailable(format!(
                "--engine swipl: `{shown} {} --check` failed ({}): it must load \
                 library(scasp) and answer a trivial query; its stderr ended with:\n{tail}",
                self.args.join(" "),
                match code {
                    Some(c) => format!("exit {c}"),
                    None => "killed by a signal".to_string(),
                }
            ))),
        }
    }

    /// `program engine --server`: a `vecsra-cli` binary serving its bundled engine.
    pub fn cli_binary(program: impl Into<PathBuf>) -> EngineCommand {
        EngineCommand {
            program: program.into(),
            args: vec!["engine".into(), "--server".into()],
        }
    }
}

struct Proc {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    /// The reply line being read (reused).
    reader: LineReader,
    stderr_tail: Arc<Mutex<StderrTail>>,
    stderr_task: tokio::task::JoinHandle<()>,
}

/// An engine child process over pipes.
pub struct PipeReasoner {
    cmd: EngineCommand,
    rt: tokio::runtime::Runtime,
    proc: Option<Proc>,
    programs: Vec<ProgramSpec>,
    /// Hash of the last fact text sent per (program, predicate).
    sent: super::SentFacts,
    next_id: u64,
    /// The bounds and deadlines of every reply.
    limits: ReplyLimits,
    /// How many children have been spawned.
    spawns: u32,
    /// Fact deltas the engine refused (its tables drifted), each followed by a full send.
    resyncs: u32,
    /// Fact changes sent as deltas.
    deltas: u32,
}

impl PipeReasoner {
    /// A reasoner that will start `cmd` (lazily, at the first request).
    ///
    /// # Errors
    /// When the async runtime cannot be created.
    pub fn new(cmd: EngineCommand) -> Result<PipeReasoner, CoreError> {
        let rt = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .map_err(|source| CoreError::EngineSpawn {
                program: cmd.program.display().to_string(),
                source,
            })?;
        Ok(PipeReasoner {
            cmd,
            rt,
            proc: None,
            programs: Vec::new(),
            sent: Default::default(),
            next_id: 1,
            limits: ReplyLimits::default(),
            spawns: 0,
            resyncs: 0,
            deltas: 0,
        })
    }

    /// The same reasoner with other reply bounds and deadlines.
    pub fn with_limits(mut self, limits: ReplyLimits) -> PipeReasoner {
        self.limits = limits;
        self
    }

    /// The reply bounds and deadlines in force.
    pub fn limits(&self) -> &ReplyLimits {
        &self.limits
    }

    /// The process id of the running child, if any.
    pub fn child_pid(&self) -> Option<u32> {
        self.proc.as_ref().and_then(|p| p.child.id())
    }

    /// How many engine processes have been started so far.
    pub fn spawns(&self) -> u32 {
        self.spawns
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
    pub fn with_whole_facts(mut self, whole: bool) -> PipeReasoner {
        self.sent.set_whole(whole);
        self
    }

    fn spawn(&mut self) -> Result<(), CoreError> {
        let cmd = self.cmd.clone();
        let proc = self.rt.block_on(async move {
            let mut c = tokio::process::Command::new(&cmd.program);
            // The bundled engine allocates with mimalloc, which by default advises its
            // arenas for transparent huge pages: the server's per-request buffers (fact
            // versions, solver stacks, answers) then fault in fresh 2 MiB pages that the
            // kernel zeroes (`clear_page_erms`, a fifth of the server's CPU per decision).
            // Without huge pages the same memory is reused from 4 KiB pages. A value the
            // user set is kept.
            if std::env::var_os(ENGINE_THP_VAR).is_none() {
                c.env(ENGINE_THP_VAR, "0");
            }
            c.args(&cmd.args)
                .stdin(Stdio::piped())
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .kill_on_drop(true);
            let mut child = c.spawn().map_err(|source| CoreError::EngineSpawn {
                program: cmd.program.display().to_string(),
                source,
            })?;
            let stdin = child.stdin.take().expect("piped stdin");
            let stdout = child.stdout.take().expect("piped stdout");
            let stderr = child.stderr.take().expect("piped stderr");
            let tail = Arc::new(Mutex::new(StderrTail::default()));
            let tail2 = tail.clone();
            let stderr_task = tokio::spawn(async move {
                let mut stderr = stderr;
                let mut buf = vec![0u8; 8192];
                loop {
                    match stderr.read(&mut buf).await {
                        Ok(0) | Err(_) => break,
                        Ok(n) => {
                            if let Ok(mut t) = tail2.lock() {
                                t.push(&buf[..n]);
                            }
                        }
                    }
                }
            });
            Ok::<Proc, CoreError>(Proc {
                child,
                stdin,
                stdout: BufReader::with_capacity(1 << 16, stdout),
                reader: LineReader::default(),
                stderr_tail: tail,
                stderr_task,
            })
        })?;
        self.proc = Some(proc);
        self.spawns += 1;
        self.sent.clear();
        Ok(())
    }

    /// Sends one request and waits for the response with the same id.
    fn request(&mut self, req: Request<'_>, deadline: Duration) -> Result<Reply, CoreError> {
        let (id, line, op) = self.line(req);
        let mut r = self.exchange(&line, &[(id, op, deadline)])?;
        Ok(r.pop().expect("one response").0)
    }

    /// The next id, the line of `req` and its op's name.
    fn line(&mut self, req: Request<'_>) -> (u64, String, &'static str) {
        let id = self.next_id;
        self.next_id += 1;
        (id, proto::request_line(id, &req), req.op())
    }

    /// Writes `lines` (one or more requests) and reads the responses of `expect` in order:
    /// `(id, op, deadline)`, each deadline counted from the previous response. Returns each
    /// response with the time it was read. The requests are written while the responses
    /// are read: a child that answers before it has read everything (an error) cannot
    /// block against us.
    fn exchange(
        &mut self,
        lines: &str,
        expect: &[(u64, &str, Duration)],
    ) -> Result<Vec<(Reply, std::time::Instant)>, CoreError> {
        if self.proc.is_none() {
            self.spawn()?;
        }
        let mut proc = self.proc.take().expect("spawned above");
        let limits = self.limits;
        let res = self.rt.block_on(async {
            let Proc {
                stdin,
                stdout,
                reader,
                ..
            } = &mut proc;
            let mut write = Some(async {
                stdin.write_all(lines.as_bytes()).await?;
                stdin.flush().await
            });
            let mut out = Vec::with_capacity(expect.len());
            for &(id, op, deadline) in expect {
                reader.begin_reply();
                let read = async {
                    loop {
                        reader.next_line();
                        loop {
                            // EOF or a broken pipe: the child is gone
                            let chunk = match stdout.fill_buf().await {
                                Ok([]) | Err(_) => return Err(None),
                                Ok(c) => c,
                            };
                            let (n, t) = reader
                                .take(chunk, limits.max_reply_bytes)
                                .map_err(|f| Some(f.during(op)))?;
                            stdout.consume(n);
                            if t == Take::Line {
                                break;
                            }
                        }
                        let head: ReplyHead =
                            parse_reply(&reader.line, &limits).map_err(|f| Some(f.during(op)))?;
                        match &head.id {
                            Some(proto::Id::Num(n)) if *n == id => {
                                let line = std::mem::take(&mut reader.line);
                                return Ok(Reply { head, line });
                            }
                            None => {
                                return Err(Some(CoreError::Protocol {
                                    during: op.to_string(),
                                    message: format!(
                                        "response without an id: {}",
                                        excerpt(&reader.line)
                                    ),
                                }));
                            }
                            _ => continue, // a late answer to an older request
                        }
                    }
                };
                let outcome = match write.take() {
                    Some(w) => {
                        let both = async {
                            // a failed write means the child is gone: its stdout ends too
                            let (_, r) = tokio::join!(w, read);
                            r
                        };
                        tokio::time::timeout(deadline, both).await
                    }
                    None => tokio::time::timeout(deadline, read).await,
                };
                match outcome {
                    Ok(Ok(v)) => out.push((v, std::time::Instant::now())),
                    Ok(Err(Some(e))) => return Err(e),
                    Ok(Err(None)) => return Err(died(&mut proc, op).await),
                    Err(_) => {
                        let _ = proc.child.start_kill();
                        let _ =
                            tokio::time::timeout(Duration::from_secs(2), proc.child.wait()).await;
                        return Err(CoreError::EngineTimeout {
                            during: op.to_string(),
                            ms: deadline.as_millis() as u64,
                        });
                    }
                }
            }
            Ok(out)
        });
        match res {
            Ok(v) => {
                proc.reader.begin_reply();
                self.proc = Some(proc);
                Ok(v)
            }
            Err(e) => {
                // Protocol errors leave the stream in an unknown state: drop the child too.
                drop(proc);
                Err(e)
            }
        }
    }

    /// The `facts` request of `change` (`None` when nothing changed): its id and line.
    fn facts_line(&mut self, change: &super::FactChange<'_>) -> Option<(u64, String)> {
        let req = change.request()?;
        let (id, line, _) = self.line(req);
        Some((id, line))
    }

    fn load_one(&mut self, program: &ProgramSpec) -> Result<LoadInfo, CoreError> {
        let deadline = self.limits.load_deadline();
        let r = self.request(proto::load_req(program), deadline)?;
        let body: proto::LoadResp = r.ok_body(&self.limits, "load")?;
        self.sent.loaded(&program.name, &body);
        Ok(body.into())
    }

    /// [`Reasoner::decide`] once; a refused fact delta is its error.
    fn decide_once(
        &mut self,
        program: &str,
        facts: &[(String, String)],
        query: &str,
        opts: &QueryOptions,
    ) -> Result<Decided, CoreError> {
        let t0 = Instant::now();
        let change = self.sent.change(program, facts);
        let preds_sent = change.changed.len();
        let facts_req = self.facts_line(&change);
        let capable = self.sent.capable();
        let (qid, qline, _) = self.line(proto::agent_query(program, query, opts, capable));
        let qdeadline = self.limits.query_deadline(opts.timeout);
        let fdeadline = self.limits.facts_deadline();
        let (fv, t1, qv) = match facts_req {
            Some((fid, mut lines)) => {
                lines.push_str(&qline);
                let mut r = self.exchange(
                    &lines,
                    &[(fid, "facts", fdeadline), (qid, "query", qdeadline)],
                )?;
                let (qv, _) = r.pop().expect("two responses");
                let (fv, t1) = r.pop().expect("two responses");
                (Some(fv), t1, qv)
            }
            None => {
                let mut r = self.exchange(&qline, &[(qid, "query", qdeadline)])?;
                (None, t0, r.pop().expect("one response").0)
            }
        };
        if let Some(fv) = fv {
            let resp: proto::FactsResp = fv.ok_body(&self.limits, "facts")?;
            self.deltas += u32::from(change.is_delta());
            self.sent.record(change, &resp);
        }
        let result = proto::agent_result(qv.ok_body::<QueryResp>(&self.limits, "query")?, opts);
        Ok(Decided::timed(result, t0, t1, preds_sent))
    }
}

/// The answers of one query with their models (see [`PipeReasoner::answers`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Answers {
    /// How the search ended.
    pub status: QueryStatus,
    /// Each answer's bindings as printed text, in the engine's order.
    pub bindings: Vec<std::collections::BTreeMap<String, String>>,
    /// Each answer's model as sorted literal texts (`p(a)`, `-p(a)`, `not p(a)`,
    /// `not -p(a)`), when models were asked for.
    pub models: Vec<Vec<String>>,
    /// What the engine reports for the query, milliseconds.
    pub engine_ms: f64,
}

impl PipeReasoner {
    /// Asks `query` of `program` for up to `max_answers` answers (0: all), with their models
    /// when `with_models` is set (the differential replay, [`crate::differential`]).
    ///
    /// # Errors
    /// As [`Reasoner::query`]; a response that is not a query response is a protocol error.
    pub fn answers(
        &mut self,
        program: &str,
        query: &str,
        max_answers: u64,
        with_models: bool,
        timeout: Duration,
    ) -> Result<Answers, CoreError> {
        let req = Request::Query(QueryReq {
            name: program.into(),
            query: Some(query.into()),
            max_answers,
            timeout_ms: Some(millis(timeout)),
            model: with_models,
            tree: TreeOpt::Off,
            tree_format: None,
            human: None,
            ..QueryReq::default()
        });
        let r = self.request(req, self.limits.query_deadline(timeout))?;
        let r: QueryResp = r.ok_body(&self.limits, "query")?;
        let mut bindings = Vec::with_capacity(r.answers.len());
        let mut models = Vec::new();
        for mut a in r.answers {
            bindings.push(proto::binding_texts(&mut a));
            if with_models {
                let mut m: Vec<String> = a
                    .model
                    .unwrap_or_default()
                    .iter()
                    .map(proto::model_literal)
                    .collect();
                m.sort();
                m.dedup();
                models.push(m);
            }
        }
        Ok(Answers {
            status: r.status,
            bindings,
            models,
            engine_ms: r.ms,
        })
    }
}

async fn died(proc: &mut Proc, during: &str) -> CoreError {
    let status = match tokio::time::timeout(Duration::from_secs(2), proc.child.wait()).await {
        Ok(Ok(s)) => s.to_string(),
        Ok(Err(e)) => format!("unknown: {e}"),
        Err(_) => {
            let _ = proc.child.start_kill();
            "hung after closing its output".to_string()
        }
    };
    // Let the drain task read what is left of stderr.
    let _ = tokio::time::timeout(Duration::from_millis(500), &mut proc.stderr_task).await;
    let stderr_tail = proc
        .stderr_tail
        .lock()
        .map(|t| t.text())
        .unwrap_or_default();
    CoreError::EngineDied {
        status,
        during: during.to_string(),
        stderr_tail: if stderr_tail.is_empty() {
            "(nothing)".into()
        } else {
            stderr_tail
        },
    }
}

impl Reasoner for PipeReasoner {
    fn backend(&self) -> String {
        format!(
            "pipe:{} {}",
            self.cmd.program.display(),
            self.cmd.args.join(" ")
        )
    }

    fn load(&mut self, program: &ProgramSpec) -> Result<LoadInfo, CoreError> {
        self.sent.forget(&program.name);
        let info = self.load_one(program)?;
        self.programs.retain(|p| p.name != program.name);
        self.programs.push(program.clone());
        Ok(info)
    }

    fn replace_facts(
        &mut self,
        program: &str,
        facts: &[(String, String)],
    ) -> Result<usize, CoreError> {
        for attempt in 0..2 {
            let change = self.sent.change(program, facts);
            let Some((id, line)) = self.facts_line(&change) else {
                return Ok(0);
            };
            let n = change.changed.len();
            let deadline = self.limits.facts_deadline();
            let mut r = self.exchange(&line, &[(id, "facts", deadline)])?;
            let reply = r.pop().expect("one response").0;
            match reply.ok_body::<proto::FactsResp>(&self.limits, "facts") {
                Ok(resp) => {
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
        let r = self.request(req, self.limits.query_deadline(opts.timeout))?;
        let body: QueryResp = r.ok_body(&self.limits, "query")?;
        Ok(proto::agent_result(body, opts))
    }

    /// The `facts` and `query` requests are written together (pipelined): the engine
    /// runs the query right after the change, without waiting for this process to read
    /// the change's response and send the query. The same requests, in the same order,
    /// as [`Reasoner::replace_facts`] then [`Reasoner::query`]; when the change fails, its
    /// error is returned (the query's response, read all the same, is dropped).
    ///
    /// When the engine refuses a fact delta (its version or checksum is not what this
    /// client believed: `version_mismatch`, `checksum_mismatch`), the query's response is
    /// dropped and the decision is made again with every predicate sent whole.
    fn decide(
        &mut self,
        program: &str,
        facts: &[(String, String)],
        query: &str,
        opts: &QueryOptions,
    ) -> Result<Decided, CoreError> {
        let delta = self.sent.sends_deltas(program);
        match self.decide_once(program, facts, query, opts) {
            Err(e) if delta && super::is_drift(&e) => {
                self.sent.drifted(program);
                self.resyncs += 1;
                self.decide_once(program, facts, query, opts)
            }
            r => r,
        }
    }

    fn restart(&mut self) -> Result<(), CoreError> {
        if let Some(mut p) = self.proc.take() {
            let _ = p.child.start_kill();
            // (the timer must be made inside the runtime: built outside, it panics)
            let _ = self.rt.block_on(async {
                tokio::time::timeout(Duration::from_secs(2), p.child.wait()).await
            });
        }
        self.spawn()?;
        let programs = self.programs.clone();
        for p in &programs {
            self.load_one(p)?;
        }
        Ok(())
    }
}

impl Drop for PipeReasoner {
    fn drop(&mut self) {
        if let Some(mut p) = self.proc.take() {
            let _ = self.rt.block_on(async {
                let bye = async {
                    p.stdin
                        .write_all(b"{\"id\":0,\"op\":\"shutdown\"}\n")
                        .await?;
                    p.stdin.flush().await
                };
                let _ = tokio::time::timeout(Duration::from_millis(200), bye).await;
                drop(p.stdin);
                tokio::time::timeout(Duration::from_millis(500), p.child.wait()).await
            });
            // `kill_on_drop` ends it if it is still running.
        }
    }
}

#[cfg(test)]
mod tests {
    use super::proto::Envelope;
    use super::*;

    fn query_result(line: &str) -> QueryResult {
        let r: QueryResp = parse_reply(line.as_bytes(), &ReplyLimits::default()).unwrap();
        r.into()
    }

    #[test]
    fn query_response_parses() {
        let r = query_result(
            r#"{"id":3,"ok":true,"status":"complete","answers":[{"n":1,"bindings":{"A":{"type":"compound","functor":"move","args":[{"type":"atom","value":"forward"}]}},"text":{"A":"move(forward)"},"tree":["query","",[]],"steps":1840,"ms":0.31}],"ms":0.35}"#,
        );
        assert_eq!(r.status, QueryStatus::Complete);
        let a = r.answer.unwrap();
        assert_eq!(a.bindings["A"], "move(forward)");
        assert_eq!(a.steps, Some(1840));
        assert_eq!(a.tree.unwrap().lines(), ["query"]);
        assert!((r.engine_ms - 0.35).abs() < 1e-9);
        // typed bindings when there is no text
        let r = query_result(
            r#"{"id":3,"ok":true,"answers":[{"bindings":{"A":{"type":"compound","functor":"move","args":[{"type":"atom","value":"forward"}]}}}]}"#,
        );
        assert_eq!(r.answer.unwrap().bindings["A"], "move(forward)");
    }

    #[test]
    fn request_lines_put_id_and_op_first() {
        let p1 = "p/1".to_string();
        let text = "p(\"a\").\n".to_string();
        let l = Envelope {
            id: 7,
            req: proto::facts_req("kb", [(&p1, &text)]),
        }
        .line();
        assert_eq!(
            l,
            "{\"id\":7,\"op\":\"facts\",\"name\":\"kb\",\"replace\":[\"p/1\"],\"text\":\"p(\\\"a\\\").\\n\"}\n"
        );
        assert_eq!(
            Envelope {
                id: 1,
                req: Request::Ping {}
            }
            .line(),
            "{\"id\":1,\"op\":\"ping\"}\n"
        );
    }

    #[test]
    fn no_answer_is_not_an_error() {
        let r = query_result(r#"{"id":3,"ok":true,"status":"timeout","answers":[]}"#);
        assert_eq!(r.status, QueryStatus::Timeout);
        assert!(r.answer.is_none());
    }

    #[test]
    fn refusals_are_typed() {
        let reply = |l: &str| Reply {
            head: parse_reply(l.as_bytes(), &ReplyLimits::default()).unwrap(),
            line: l.as_bytes().to_vec(),
        };
        let e = reply(r#"{"id":1,"ok":false,"error":{"kind":"syntax_error","message":"bad","diagnostics":[{"kind":"syntax_error","line":3,"column":4,"message":"here"}]}}"#)
            .check("load")
            .unwrap_err();
        match e {
            CoreError::EngineRequest { kind, message, .. } => {
                assert_eq!(kind, "syntax_error");
                assert_eq!(message, "bad\n  3:4: here");
            }
            e => panic!("{e}"),
        }
        // a refusal without an error object is not the protocol: an engine failure
        let e = reply(r#"{"id":1,"ok":false}"#).check("query").unwrap_err();
        assert!(e.is_engine_failure(), "{e}");
        // a reply without `ok` does not even have a head
        assert!(parse_reply::<ReplyHead>(br#"{"id":1}"#, &ReplyLimits::default()).is_err());
        // a body of the wrong shape is a bad reply
        let e = reply(r#"{"id":1,"ok":true,"status":"exploded"}"#)
            .ok_body::<QueryResp>(&ReplyLimits::default(), "query")
            .unwrap_err();
        assert!(matches!(e, CoreError::BadReply { .. }), "{e}");
    }

    #[test]
    fn a_missing_engine_is_a_spawn_error() {
        let mut r =
            PipeReasoner::new(EngineCommand::scasp_binary("/nonexistent/vecsra-scasp")).unwrap();
        let err = r.load(&ProgramSpec::new("k", "p.", &[])).unwrap_err();
        assert!(matches!(err, CoreError::EngineSpawn { .. }), "{err}");
    }

    /// A scripted engine: answers `load`, `facts` (an error when the text holds `bad`) and
    /// `query` (binding `A` to the request's id), and logs each request's op to `log`. It
    /// reads the request after a `facts` before answering it: a client that waited for
    /// the `facts` response before sending its query would hang (and time out).
    fn scripted_engine(log: &std::path::Path) -> EngineCommand {
        let script = format!(
            r#"pending=
while true; do
  if [ -n "$pending" ]; then l=$pending; pending=; else IFS= read -r l || exit 0; fi
  id=$(printf '%s' "$l" | sed 's/^{{"id":\([0-9]*\).*/\1/')
  op=$(printf '%s' "$l" | sed 's/^{{"id":[0-9]*,"op":"\([a-z]*\)".*/\1/')
  echo "$op" >> {log}
  case "$op" in
    load) echo "{{\"id\":$id,\"ok\":true,\"warnings\":[],\"stats\":{{\"compile_ms\":0}}}}" ;;
    facts) IFS= read -r pending
      case "$l" in
      *bad*) echo "{{\"id\":$id,\"ok\":false,\"error\":{{\"kind\":\"facts_error\",\"message\":\"no\"}}}}" ;;
      *) echo "{{\"id\":$id,\"ok\":true,\"facts\":1,\"version\":1}}" ;;
      esac ;;
    query) echo "{{\"id\":$id,\"ok\":true,\"status\":\"complete\",\"answers\":[{{\"n\":1,\"text\":{{\"A\":\"q$id\"}},\"steps\":3}}],\"ms\":0.1}}" ;;
    *) exit 0 ;;
  esac
done"#,
            log = log.display()
        );
        EngineCommand {
            program: "/bin/sh".into(),
            args: vec!["-c".into(), script],
        }
    }

    #[test]
    fn decide_sends_facts_and_query_together_in_order() {
        let log = std::env::temp_dir().join(format!("vecsra-pipe-decide-{}", std::process::id()));
        let _ = std::fs::remove_file(&log);
        let mut r = PipeReasoner::new(scripted_engine(&log)).unwrap();
        r.load(&ProgramSpec::new("k", "p.", &["at/2"])).unwrap();
        let opts = QueryOptions::default();
        let facts = vec![("at/2".to_string(), "at(a, 1).\n".to_string())];
        let d = r.decide("k", &facts, "q(A)", &opts).unwrap();
        assert_eq!(d.timings.preds_sent, 1);
        // load is request 1, facts 2, query 3
        assert_eq!(d.result.answer.unwrap().bindings["A"], "q3");
        // unchanged facts: the query alone
        let d = r.decide("k", &facts, "q(A)", &opts).unwrap();
        assert_eq!(d.timings.preds_sent, 0);
        assert_eq!(d.result.answer.unwrap().bindings["A"], "q4");
        // a refused change is the error, and is not recorded as sent
        let bad = vec![("at/2".to_string(), "bad(".to_string())];
        let e = r.decide("k", &bad, "q(A)", &opts).unwrap_err();
        assert!(
            matches!(e, CoreError::EngineRequest { ref during, .. } if during == "facts"),
            "{e}"
        );
        let d = r.decide("k", &bad, "q(A)", &opts).unwrap_err();
        assert!(matches!(d, CoreError::EngineRequest { .. }));
        // the stream is still in step: the next decision reads its own responses (the
        // engine still holds the facts last taken: nothing to send)
        let d = r.decide("k", &facts, "q(A)", &opts).unwrap();
        assert_eq!(d.timings.preds_sent, 0);
        assert_eq!(d.result.answer.unwrap().bindings["A"], "q9");
        let other = vec![("at/2".to_string(), "at(b, 2).\n".to_string())];
        let d = r.decide("k", &other, "q(A)", &opts).unwrap();
        assert_eq!(d.timings.preds_sent, 1);
        assert_eq!(d.result.answer.unwrap().bindings["A"], "q11");
        drop(r);
        let ops = std::fs::read_to_string(&log).unwrap();
        let ops: Vec<&str> = ops.lines().filter(|l| *l != "shutdown").collect();
        assert_eq!(
            ops,
            [
                "load", "facts", "query", "query", "facts", "query", "facts", "query", "query",
                "facts", "query"
            ]
        );
        let _ = std::fs::remove_file(&log);
    }

    #[test]
    fn a_dying_engine_reports_its_stderr() {
        // `sh -c` stands in for a process that crashes at start-up: the client must turn
        // the closed pipe into `EngineDied` with the stderr text and the exit status.
        let mut r = PipeReasoner::new(EngineCommand {
            program: "/bin/sh".into(),
            args: vec![
                "-c".into(),
                "echo 'fatal: out of cheese' >&2; exit 3".into(),
            ],
        })
        .unwrap();
        let err = r.load(&ProgramSpec::new("k", "p.", &[])).unwrap_err();
        match err {
            CoreError::EngineDied {
                status,
                stderr_tail,
                during,
            } => {
                assert!(status.contains('3'), "{status}");
                assert!(stderr_tail.contains("out of cheese"), "{stderr_tail}");
                assert_eq!(during, "load");
            }
            e => panic!("unexpected {e}"),
        }
    }
}
