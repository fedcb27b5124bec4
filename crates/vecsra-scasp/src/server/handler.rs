//! The engine behind the protocol (docs/scasp-engine.md §5.6, §6.6): programs by name, `load`,
//! `facts`, `query` with limits, `stats`, `shutdown`.
//!
//! Each program is a [`DynProgram`]; a query takes its current [`Snapshot`] and compiles
//! the query text against it (parsed once per text and `nmr` flag, compiled again only when
//! the snapshot's compiled program changes), runs a
//! [`Machine`] with the request's limits plus the request's cancel flag, and encodes each
//! answer ([`super::encode`]): `bindings` in the protocol's typed JSON, `text` as the CLI
//! prints bindings, `model`/`tree`/`constraints` as the CLI's `--json` writes them with the
//! protocol's integers `{"type":"int",...}` (docs/scasp-engine.md §4.5 last paragraph), written straight into
//! the response line when it is sent.

use super::limits::{MemoryGuard, MemoryLimits, mib};
use super::transport::{Ctx, Service, shutdown_body};
use super::wire::{
    AnswerOut, Body, CancelResp, Diagnostic as DiagOut, ErrorBody, FactsReq, FactsResp, Forall,
    Format, LoadReq, LoadResp, LoadStats, PingResp, ProgramStats, QueryReq, QueryResp, Request,
    StatsResp, Status, TreeFormat, TreeOpt, Unknown,
};
use crate::compile::code::{CompiledProgram, QueryTpl};
use crate::compile::compile_query;
use crate::dynamic::{DynProgram, FactEdit, FactsError, Snapshot, UnknownPolicy, counts};
use vecsra_proto::Checksum;
use crate::error::{DiagKind, Diagnostic, Severity};
use crate::justify::{OwnedAnswer, answer_bytes_left, try_build_answer};
use crate::output::model::Names;
use crate::output::tree::TreeMode;
use crate::output::{human, model, tree, write};
use crate::program::{BoundedFs, NoFiles, SourceLoader, parse_query, read_source};
use crate::solve::{ForallAlgo, Limits, Machine, MachineOptions};
use crate::syntax::ast::VarId;
use rustc_hash::FxHashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Default heap cap of a query, in cells (16 bytes each): 16 Mi cells = 256 MiB (at most a
/// quarter of the request bound, `server::limits`).
pub const DEFAULT_MAX_CELLS: usize = 16 << 20;
const QUERY_CACHE: usize = 256;
/// Answers of one query whose freeing waits until its response is written (the rest are
/// freed at once, so that a query with many answers does not hold them all).
const SPENT_KEPT: usize = 8;

/// A query text of a program: parsed once, compiled again only when the program the
/// snapshot holds changes (a fact version that keeps the compiled program reuses it).
struct CachedQuery {
    /// The parsed query and whether its bindings print sorted (the program's own query).
    parsed: (crate::program::Query, bool),
    /// The query compiled against a snapshot program, when it still is the current one.
    compiled: Option<CompiledOn>,
}

/// A query compiled against one snapshot program.
struct CompiledOn {
    /// The snapshot program it was compiled against.
    base: Arc<CompiledProgram>,
    /// The program to run it on (`base`, or `base` with the query's new symbols).
    prog: Arc<CompiledProgram>,
    query: Arc<QueryTpl>,
}

/// Cached queries by text (`None`: the program's own query), one per `nmr` flag.
type QueryCache = FxHashMap<Option<String>, [Option<CachedQuery>; 2]>;

struct Entry {
    /// The estimated size of the program (`server::limits`), counted against the
    /// connection's bound while it is held.
    bytes: u64,
    prog: DynProgram,
    forall: ForallAlgo,
    stats: LoadStats,
    queries: u64,
    cache: QueryCache,
}

impl Entry {
    /// The program's current snapshot. When a fact change made it stale, the compiled
    /// queries let go of the previous version first: into `retired` (freed after the
    /// response), or dropped when the new version can be made by editing that one in
    /// place (`DynProgram::can_patch`; it does so when no one else holds it).
    fn fresh_snapshot(&mut self, retired: &mut Vec<CompiledOn>) -> Arc<Snapshot> {
        if self.prog.is_stale() {
            let patch = self.prog.can_patch();
            for c in self.cache.values_mut().flatten().flatten() {
                if let Some(on) = c.compiled.take()
                    && !patch
                {
                    retired.push(on);
                }
            }
        }
        self.prog.snapshot()
    }
}

/// The protocol's request handler over the engine.
#[derive(Default)]
pub struct EngineService {
    programs: Vec<(String, Entry)>,
    /// The memory bounds of a request and of this session (`server::limits`).
    limits: MemoryLimits,
    /// The process's bound and the watchdog of running queries (none: only the request and
    /// session bounds hold).
    guard: Option<Arc<MemoryGuard>>,
    queries: u64,
    /// No file-system access: `load` with `files` and `#include` are refused (network
    /// clients, `server::tcp`).
    no_files: bool,
    /// The answers of the last query, already encoded: freed after the response is written
    /// (an answer holds its whole recorded tree; freeing it is not the client's wait).
    spent: Vec<AnswerOut>,
    /// Compiled queries (and with them the fact versions they ran on) replaced by the last
    /// query: freed after its response is written too.
    retired: Vec<CompiledOn>,
    /// The program whose facts the last request changed: its new version is built when the
    /// server is idle ([`Service::idle`]), before its next query asks for it.
    stale: Option<String>,
}

/// A diagnostic in protocol form.
pub fn diag_out(d: &Diagnostic) -> DiagOut {
    let (kind, pred) = match &d.kind {
        DiagKind::Syntax => ("syntax_error", None),
        DiagKind::InvalidDirective => ("invalid_directive", None),
        DiagKind::UndefinedPredicate { pred } => ("undefined_predicate", Some(pred.clone())),
        DiagKind::Unsupported => ("unsupported", None),
        DiagKind::ExistenceError { pred } => ("existence_error", Some(pred.clone())),
        DiagKind::NoQuery => ("no_query", None),
        DiagKind::Io => ("io_error", None),
    };
    DiagOut {
        kind: kind.to_string(),
        severity: Some(
            if d.severity == Severity::Error {
                "error"
            } else {
                "warning"
            }
            .to_string(),
        ),
        pred,
        file: d.pos.as_ref().map(|p| p.file.to_string()),
        line: d.pos.as_ref().map(|p| p.line),
        column: d.pos.as_ref().map(|p| p.col),
        message: d.message.clone(),
    }
}

/// The error answering a failed load or fact text: kind of the first error, message of
/// all errors as the CLI prints them, every diagnostic.
fn diags_error(diags: &[Diagnostic], default_kind: &str) -> ErrorBody {
    let first = diags.iter().find(|d| d.is_error()).or(diags.first());
    let kind = first
        .map(|d| diag_out(d).kind)
        .unwrap_or_else(|| default_kind.to_string());
    let message = diags
        .iter()
        .filter(|d| d.is_error())
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join("\n");
    ErrorBody {
        kind,
        pred: first.and_then(|d| diag_out(d).pred),
        message,
        diagnostics: diags.iter().map(diag_out).collect(),
    }
}

fn forall_of(f: Option<Forall>) -> Option<ForallAlgo> {
    f.map(|f| match f {
        Forall::All => ForallAlgo::All,
        Forall::Prev => ForallAlgo::Prev,
    })
}

/// The error of a request past a memory bound.
fn memory_error(message: String) -> ErrorBody {
    ErrorBody::new("memory_limit", message)
}

fn tree_mode(t: TreeOpt) -> Option<TreeMode> {
    match t {
        TreeOpt::Off => None,
        TreeOpt::Mid => Some(TreeMode::Mid),
        TreeOpt::Pos => Some(TreeMode::Pos),
        TreeOpt::Long => Some(TreeMode::Long),
    }
}

impl EngineService {
    /// An empty server state.
    pub fn new() -> EngineService {
        EngineService::default()
    }

    /// A server state that never reads the server's files: `load` takes only `text`, and
    /// an `#include` in it is an error saying so (for clients on a network, who must not
    /// read the server's file system).
    pub fn without_files() -> EngineService {
        EngineService {
            no_files: true,
            ..EngineService::default()
        }
    }

    /// This state with the memory bounds `limits` and, when given, the process's `guard`
    /// (`server::limits`).
    pub fn with_limits(
        mut self,
        limits: MemoryLimits,
        guard: Option<Arc<MemoryGuard>>,
    ) -> EngineService {
        self.limits = limits;
        self.guard = guard;
        self
    }

    /// Checks that `text_bytes` more bytes of text (`what`: the request and field) fit the
    /// request, session and process bounds; `replacing`: the held program the text replaces.
    fn admit_text(
        &self,
        what: &str,
        text_bytes: u64,
        replacing: Option<&str>,
    ) -> Result<u64, ErrorBody> {
        let l = &self.limits;
        let est = MemoryLimits::load_estimate(text_bytes);
        if est > l.request {
            return Err(memory_error(format!(
                "{what}: {text_bytes} bytes of text need about {} once compiled, over the \
                 bound of one request, {} (--max-request-bytes; at most {} bytes of text)",
                mib(est),
                mib(l.request),
                l.max_text_bytes()
            )));
        }
        let held: u64 = self
            .programs
            .iter()
            .filter(|(n, _)| Some(n.as_str()) != replacing)
            .map(|(_, e)| e.bytes)
            .sum();
        if held.saturating_add(est) > l.connection {
            return Err(memory_error(format!(
                "{what}: about {} more beside the {} of programs this connection holds is \
                 over its bound of {} (--max-connection-bytes)",
                mib(est),
                mib(held),
                mib(l.connection)
            )));
        }
        if let Some(g) = &self.guard
            && let Err(rss) = g.admit(est)
        {
            return Err(memory_error(format!(
                "{what}: about {} more beside the server's {} resident is over its bound of \
                 {} (--max-memory-bytes); try again later",
                mib(est),
                mib(rss),
                mib(l.total)
            )));
        }
        Ok(est)
    }

    /// [`EngineService::entry`] and the list of compiled queries to free after the
    /// response.
    fn entry_and_retired(
        &mut self,
        name: &str,
    ) -> Result<(&mut Entry, &mut Vec<CompiledOn>), ErrorBody> {
        let EngineService {
            programs, retired, ..
        } = self;
        match programs.iter_mut().find(|(n, _)| n == name) {
            Some((_, e)) => Ok((e, retired)),
            None => Err(ErrorBody::new(
                "no_program",
                format!("no program named `{name}' is loaded"),
            )),
        }
    }

    fn entry(&mut self, name: &str) -> Result<&mut Entry, ErrorBody> {
        self.programs
            .iter_mut()
            .find(|(n, _)| n == name)
            .map(|(_, e)| e)
            .ok_or_else(|| {
                ErrorBody::new("no_program", format!("no program named `{name}' is loaded"))
            })
    }

    fn load(&mut self, r: LoadReq<'static>) -> Result<Body, ErrorBody> {
        let name = r.name.into_owned();
        let unknown = match r.options.unknown {
            None | Some(Unknown::Warning) => UnknownPolicy::Warning,
            Some(Unknown::Error) => UnknownPolicy::Error,
            Some(Unknown::Silent) => UnknownPolicy::Silent,
        };
        let forall = forall_of(r.options.forall).unwrap_or_default();
        let (sources, est): (Vec<(String, String)>, u64) = match (r.text, r.files) {
            (Some(t), None) => {
                let est = self.admit_text("field `text`", t.len() as u64, Some(&name))?;
                (vec![(name.clone(), t.into_owned())], est)
            }
            (None, Some(_)) if self.no_files => {
                return Err(ErrorBody::new(
                    "bad_request",
                    "field `files`: this server does not read its own files; send `text`",
                ));
            }
            (None, Some(files)) if !files.is_empty() => {
                // sizes first: nothing is read past the bound
                let mut total = 0u64;
                for f in &files {
                    total = total.saturating_add(std::fs::metadata(f).map_or(0, |m| m.len()));
                }
                let est = self.admit_text("field `files`", total, Some(&name))?;
                let mut v = Vec::new();
                let mut left = self.limits.max_text_bytes();
                for f in files {
                    match read_source(std::path::Path::new(&f), left) {
                        Ok(t) => {
                            left = left.saturating_sub(t.len() as u64);
                            v.push((f, t));
                        }
                        Err(e) => {
                            return Err(ErrorBody {
                                kind: "io_error".into(),
                                message: format!("ERROR: s(CASP): Input file {e}"),
                                ..Default::default()
                            });
                        }
                    }
                }
                (v, est)
            }
            (Some(_), Some(_)) => {
                return Err(ErrorBody::new(
                    "bad_request",
                    "fields `text` and `files`: give exactly one",
                ));
            }
            _ => {
                return Err(ErrorBody::new(
                    "bad_request",
                    "field `text` or `files`: missing",
                ));
            }
        };
        // the includes may bring what the request bound leaves
        let text_bytes: u64 = sources.iter().map(|s| s.1.len() as u64).sum();
        let fs = BoundedFs {
            max_file_bytes: crate::program::MAX_INCLUDE_FILE_BYTES,
            max_total_bytes: self.limits.max_text_bytes().saturating_sub(text_bytes),
        };
        let loader: &dyn SourceLoader = if self.no_files { &NoFiles } else { &fs };
        let t0 = Instant::now();
        let dynamic: Vec<String> = r.dynamic.into_owned();
        let (prog, warnings) = DynProgram::load_sources(&sources, &dynamic, unknown, loader)
            .map_err(|d| diags_error(&d, "load_error"))?;
        drop(sources);
        let mut prog = prog;
        let snap = prog.snapshot();
        let c = counts(&snap.program);
        let stats = LoadStats {
            rules: c.rules as u64,
            duals: c.duals as u64,
            checks: c.checks as u64,
            preds: c.preds as u64,
            compile_ms: dur_ms(t0.elapsed()),
        };
        let resp = LoadResp {
            name: name.clone(),
            warnings: warnings.iter().map(diag_out).collect(),
            stats,
            dynamic: prog.dynamic(),
            version: prog.version(),
            checksum: Some(Checksum(prog.checksum())),
        };
        let entry = Entry {
            bytes: est,
            prog,
            forall,
            stats,
            queries: 0,
            cache: FxHashMap::default(),
        };
        match self.programs.iter_mut().find(|(n, _)| *n == name) {
            Some(slot) => slot.1 = entry,
            None => self.programs.push((name, entry)),
        }
        Ok(Body::Load(resp))
    }

    fn facts(&mut self, r: FactsReq<'static>) -> Result<Body, ErrorBody> {
        let new_bytes = [&r.text, &r.add]
            .iter()
            .map(|t| t.as_ref().map_or(0, |t| t.len() as u64))
            .sum();
        if self.entry(&r.name).is_ok() {
            // the facts a change brings are bounded as a load's text (not counted in the
            // session's programs: a replacement frees what it replaces)
            self.admit_text("op `facts`", new_bytes, Some(&r.name))?;
        }
        let e = self.entry(&r.name)?;
        if r.replace.is_empty() && r.add.is_none() && r.remove.is_none() {
            if r.text.is_some() {
                return Err(ErrorBody::new(
                    "bad_request",
                    "field `replace`: missing (`text` replaces the facts of the predicates it lists)",
                ));
            }
            return Err(ErrorBody::new(
                "bad_request",
                "fields `replace`, `add`, `remove`: give at least one",
            ));
        }
        let replace: Vec<String> = r.replace.iter().map(|p| p.to_string()).collect();
        let n = e
            .prog
            .apply(&FactEdit {
                replace: &replace,
                text: r.text.as_deref(),
                add: r.add.as_deref(),
                remove: r.remove.as_deref(),
                base: r.base,
                checksum: r.checksum.map(|c| c.0),
            })
            .map_err(|err| match err {
                FactsError::VersionMismatch { .. } => {
                    ErrorBody::new("version_mismatch", err.to_string())
                }
                FactsError::ChecksumMismatch { .. } => {
                    ErrorBody::new("checksum_mismatch", err.to_string())
                }
                FactsError::BadIndicator(s) => ErrorBody::new(
                    "bad_request",
                    format!("field `replace`: `{s}' is not a predicate indicator name/arity"),
                ),
                FactsError::NotDynamic { ref pred, .. } => ErrorBody {
                    kind: "not_dynamic".into(),
                    pred: Some(pred.clone()),
                    message: err.to_string(),
                    ..Default::default()
                },
                FactsError::Text(d) => diags_error(&d, "facts_error"),
            })?;
        let version = e.prog.version();
        let checksum = Checksum(e.prog.checksum());
        self.stale = Some(r.name.into_owned());
        Ok(Body::Facts(FactsResp {
            facts: n as u64,
            version,
            checksum: Some(checksum),
        }))
    }

    fn query(&mut self, q: QueryReq<'static>, ctx: &Ctx<'_>) -> Result<Body, ErrorBody> {
        let start = Instant::now();
        let deadline = q.timeout_ms.map(|ms| start + Duration::from_millis(ms));
        let forall_req = forall_of(q.forall);
        let text_format = q.format == Some(Format::Text);
        let compact = q.tree_format == Some(TreeFormat::Compact);
        if q.tree_depth.is_some() && !compact {
            return Err(ErrorBody::new(
                "bad_request",
                "field `tree_depth`: only with `\"tree_format\":\"compact\"`",
            ));
        }
        let human_text = q.human.unwrap_or(false);
        if let Some(g) = &self.guard
            && let Err(rss) = g.admit(0)
        {
            return Err(memory_error(format!(
                "op `query`: the server's {} resident is over its bound of {} \
                 (--max-memory-bytes); try again later",
                mib(rss),
                mib(self.limits.total)
            )));
        }
        let max_cells = self.limits.max_cells(DEFAULT_MAX_CELLS);
        let max_answer_bytes = self.limits.max_answer_bytes();
        let watching = self.guard.as_ref().map(|g| g.watch(ctx.cancel.clone()));
        let (e, retired) = self.entry_and_retired(&q.name)?;
        let snap = e.fresh_snapshot(retired);
        let (prog, qt, old) = compiled_query(e, &snap, q.query.as_deref(), q.nmr)?;
        e.queries += 1;
        let forall = forall_req.unwrap_or(e.forall);
        self.retired.extend(old.and_then(|c| c.compiled));
        self.queries += 1;
        let limits = Limits {
            max_steps: q.max_steps,
            deadline,
            cancel: Some(ctx.cancel.clone()),
            max_cells: Some(max_cells),
            max_depth: None,
        };
        let mode = tree_mode(q.tree);
        let mut answers = Vec::new();
        let mut text = text_format.then(|| {
            let var = |v: VarId| query_var_name(&qt, v).unwrap_or_else(|| "_".into());
            if human_text {
                format!("{}\n", human::query_text(&prog, &qt))
            } else {
                format!("% Query\n{}\n", write::format_query(&qt.literals, &var))
            }
        });
        let status;
        let mut steps_total = 0;
        let mut solve_ms = None;
        if ctx.cancel.load(std::sync::atomic::Ordering::SeqCst) {
            status = Status::Cancelled;
        } else {
            let generic_duals = mode == Some(TreeMode::Long);
            let opts = MachineOptions {
                forall,
                limits,
                generic_duals,
                no_probes: false,
            };
            let t_solve = Instant::now();
            let mut m = Machine::new(prog.clone(), qt.clone(), opts);
            let mut last_steps = 0;
            let mut answer_bytes = 0usize;
            let mut t_prev = Instant::now();
            loop {
                let stop = m.next_answer();
                if solve_ms.is_none() {
                    solve_ms = Some(dur_ms(t_solve.elapsed()));
                }
                steps_total = m.steps;
                match stop.status() {
                    None => {}
                    // stopped by the memory watchdog: a limit, not the client's cancel
                    Some(Status::Cancelled) if watching.as_ref().is_some_and(|w| w.tripped()) => {
                        status = Status::Limit;
                        break;
                    }
                    Some(s) => {
                        status = s;
                        break;
                    }
                }
                // the answer is built within what the memory bound leaves after the heap
                // (each alone: the response keeps only its encoding, bounded below)
                let a = match try_build_answer(&m, answer_bytes_left(&m)) {
                    Ok((a, _)) => a,
                    Err(_) => {
                        status = Status::Limit;
                        break;
                    }
                };
                let n = answers.len() as u64 + 1;
                let now = Instant::now();
                let ms = dur_ms(now - t_prev);
                t_prev = now;
                if let Some(t) = text.as_mut() {
                    cli_answer_text(t, &prog, &a, n, ms / 1e3, mode, human_text);
                }
                let out = encode_answer(&prog, a, n, &q, mode, compact, m.steps - last_steps, ms);
                last_steps = m.steps;
                let raw = out.to_raw();
                answer_bytes += raw.get().len() + text.as_ref().map_or(0, String::len);
                answers.push(raw);
                if self.spent.len() < SPENT_KEPT {
                    self.spent.push(out);
                }
                if q.max_answers != 0 && n >= q.max_answers {
                    status = Status::Complete;
                    break;
                }
                if answer_bytes > max_answer_bytes {
                    // the response would pass the request's bound: the answers so far
                    status = Status::Limit;
                    break;
                }
            }
        }
        Ok(Body::Query(QueryResp {
            status,
            answers,
            version: snap.version,
            steps: steps_total,
            ms: dur_ms(start.elapsed()),
            solve_ms,
            text,
        }))
    }

    fn stats(&self, ctx: &Ctx<'_>) -> Body {
        let (rss, hwm) = proc_status_kb();
        Body::Stats(StatsResp {
            programs: self
                .programs
                .iter()
                .map(|(n, e)| ProgramStats {
                    name: n.clone(),
                    version: e.prog.version(),
                    facts: e.prog.fact_count() as u64,
                    stats: e.stats,
                    queries: e.queries,
                })
                .collect(),
            requests: ctx.requests,
            queries: self.queries,
            uptime_ms: dur_ms(ctx.started.elapsed()),
            rss_kb: rss,
            peak_rss_kb: hwm,
        })
    }
}

/// A duration in milliseconds, rounded to the microsecond.
fn dur_ms(d: Duration) -> f64 {
    (d.as_secs_f64() * 1e6).round() / 1e3
}

fn query_var_name(q: &QueryTpl, v: VarId) -> Option<String> {
    q.var_names
        .get(v.0 as usize)
        .and_then(|n| n.as_ref())
        .map(|s| s.to_string())
}

/// A compiled query: the program to run it on, the query, and the cache entry it replaced.
type Compiled = (Arc<CompiledProgram>, Arc<QueryTpl>, Option<CachedQuery>);

/// The compiled query of `text` (the program's own query when `None`) on `snap`.
fn compiled_query(
    e: &mut Entry,
    snap: &Arc<Snapshot>,
    text: Option<&str>,
    nmr: bool,
) -> Result<Compiled, ErrorBody> {
    let slot = usize::from(nmr);
    let cached = match text {
        Some(t) => e.cache.get(&Some(t.to_string())),
        None => e.cache.get(&None),
    }
    .and_then(|c| c[slot].as_ref());
    let parsed = match cached {
        Some(CachedQuery {
            compiled: Some(c), ..
        }) if Arc::ptr_eq(&c.base, &snap.program) => {
            return Ok((c.prog.clone(), c.query.clone(), None));
        }
        Some(c) => c.parsed.clone(),
        None => match text {
            Some(t) => (
                parse_query("query", t).map_err(|d| diags_error(&[d], "syntax_error"))?,
                false,
            ),
            None => match e.prog.own_query() {
                Some(q) => (q.clone(), true),
                None => {
                    return Err(ErrorBody::new(
                        "no_query",
                        "field `query`: missing, and the program does not contain ?- Query.",
                    ));
                }
            },
        },
    };
    let (qt, ext) = compile_query(&snap.program, &parsed.0, nmr, parsed.1)
        .map_err(|d| diags_error(&[d], "query_error"))?;
    let prog = match ext {
        None => snap.program.clone(),
        Some(symbols) => Arc::new(CompiledProgram {
            symbols,
            ..(*snap.program).clone()
        }),
    };
    let query = Arc::new(qt);
    let key = text.map(str::to_string);
    if !e.cache.contains_key(&key) && e.cache.len() >= QUERY_CACHE {
        e.cache.clear();
    }
    let old = e.cache.entry(key).or_default()[slot].replace(CachedQuery {
        parsed,
        compiled: Some(CompiledOn {
            base: snap.program.clone(),
            prog: prog.clone(),
            query: query.clone(),
        }),
    });
    // the query on the previous fact version (often the last holder of that version), for
    // the caller to free after the response
    Ok((prog, query, old))
}

#[allow(clippy::too_many_arguments)]
fn encode_answer(
    prog: &CompiledProgram,
    a: OwnedAnswer,
    n: u64,
    q: &QueryReq<'_>,
    mode: Option<TreeMode>,
    compact: bool,
    steps: u64,
    ms: f64,
) -> AnswerOut {
    let mut out = AnswerOut::new(n, a, q.model, mode.map(|m| (m, compact)), steps, ms);
    out.tree_depth = q.tree_depth;
    if q.human == Some(true) {
        out.human = Some(human::answer_text(
            prog,
            &out.answer,
            out.text_names(),
            mode,
        ));
    }
    out
}

/// Appends answer `n` as the CLI prints it (docs/scasp-engine.md §5.1).
fn cli_answer_text(
    out: &mut String,
    prog: &CompiledProgram,
    a: &OwnedAnswer,
    n: u64,
    secs: f64,
    mode: Option<TreeMode>,
    human_text: bool,
) {
    let names = Names::new(a, mode.is_some(), false);
    out.push_str(&model::answer_header(n as usize, secs));
    out.push('\n');
    if human_text {
        out.push_str(&human::answer_text(prog, a, &names, mode));
    } else {
        if let Some(m) = mode {
            out.push_str("% Justification\n");
            out.push_str(&tree::tree_text(&a.tree, &names, m));
            out.push('\n');
        }
        out.push_str("% Model\n");
        out.push_str(&model::model_table_of(&a.model, &names, 80));
        out.push('\n');
        out.push_str(&model::bindings_text(a, &names));
        out.push('\n');
    }
    out.push('\n');
}

/// `(VmRSS, VmHWM)` of this process in KiB, from `/proc/self/status` (Linux only).
pub fn proc_status_kb() -> (Option<u64>, Option<u64>) {
    let Ok(s) = std::fs::read_to_string("/proc/self/status") else {
        return (None, None);
    };
    let field = |name: &str| {
        s.lines().find(|l| l.starts_with(name)).and_then(|l| {
            l[name.len()..]
                .trim()
                .trim_end_matches("kB")
                .trim()
                .parse()
                .ok()
        })
    };
    (field("VmRSS:"), field("VmHWM:"))
}

impl Service for EngineService {
    fn after_response(&mut self) {
        self.spent.clear();
        self.retired.clear();
    }

    fn idle(&mut self) {
        // the same version the next query would build (`DynProgram::snapshot` builds a
        // version once): only earlier
        if let Some(name) = self.stale.take()
            && let Some((_, e)) = self.programs.iter_mut().find(|(n, _)| *n == name)
        {
            e.fresh_snapshot(&mut self.retired);
            // idle: the previous version can be freed now
            self.retired.clear();
        }
    }

    fn handle(&mut self, req: Request<'static>, ctx: &Ctx<'_>) -> Result<Body, ErrorBody> {
        // (for callers that never call `after_response`)
        self.spent.clear();
        self.retired.clear();
        self.stale = None;
        match req {
            Request::Load(r) => self.load(r),
            Request::Facts(r) => self.facts(r),
            Request::Query(q) => self.query(q, ctx),
            Request::Stats {} => Ok(self.stats(ctx)),
            Request::Shutdown {} => Ok(shutdown_body()),
            // answered by the transport; kept total for direct callers
            Request::Ping {} => Ok(Body::Ping(PingResp {
                pong: true,
                busy: None,
            })),
            Request::Cancel { target } => Ok(Body::Cancel(CancelResp {
                target,
                cancelled: false,
            })),
            Request::Auth { .. } => Err(super::wire::unknown_op("auth")),
        }
    }
}
