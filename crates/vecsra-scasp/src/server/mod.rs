//! The JSON-lines server: `vecsra-scasp --server` (docs/scasp-engine.md §5.6, §6.6, §6.7).
//!
//! A long-lived engine for the agent: it loads rule bases once, swaps their dynamic facts
//! every control cycle and answers queries with limits, over stdin/stdout. This module is a
//! thin layer over the library: [`wire`] has the protocol types (those of `vecsra_proto`, the
//! one set the clients use too), [`transport`] the threads (reader, bounded queue,
//! out-of-band `ping`/`cancel`), [`handler`] the engine calls, [`limits`] the memory bounds,
//! and [`crate::dynamic`] the versioned fact tables.
//!
//! # Protocol
//!
//! UTF-8 JSON objects, one per line (LF; a CR before it is ignored; blank lines are
//! skipped). Requests on stdin, responses on stdout, free-form logging on stderr. Every
//! request has an `id` (a number or a string) that its response echoes, and an `op`.
//! Requests are handled one at a time, in order; `ping` and `cancel` are answered at once
//! by the reader thread, even while a query runs (for parallel queries, run several
//! servers or use the library with one machine per thread). Every response has `"ok"`:
//! `true` with the op's fields, or `false` with an `error` object
//! `{"kind", "message"[, "pred"][, "diagnostics"]}`. Unknown fields are `bad_request`s
//! that name the field.
//!
//! Bounds (docs/reliability.md §3): memory per request, per session and in total
//! ([`limits`], `--max-request-bytes`, `--max-connection-bytes`, `--max-memory-bytes`; a
//! request past one is answered `memory_limit`), the queue of pipelined requests
//! (`--max-queue`), the line length. A client that is gone (its stdout closed) cancels its
//! requests.
//!
//! Nothing ends the process but `shutdown`, the end of input and a client that is gone: a
//! malformed line is answered `{"id":null,"ok":false,"error":{"kind":"bad_request",...}}`, an unknown op
//! with kind `unknown_op`, a program with errors with its diagnostics, a query that runs
//! away with the answers found so far and its status, and an internal failure (a panic)
//! with kind `internal`.
//!
//! ## Ops
//!
//! - `load` — `name` (default `"kb"`; a later load replaces it), `text` *or* `files`
//!   (read in order, as the CLI merges several files), `dynamic` (`["curr_x/1", ...]`:
//!   predicates whose facts `facts` may change; the text's facts of them are the initial
//!   table), `options` (`forall`: `"all"`/`"prev"`, the program's default; `unknown`:
//!   `"warning"` (default), `"error"`, `"silent"`). Answer: `name`, `warnings`
//!   (diagnostics, e.g. `{"kind":"undefined_predicate","pred":"q/0",...}`), `stats`
//!   (`rules`, `duals`, `checks`, `preds`, `compile_ms`), `dynamic`, `version` (0).
//!   Errors: `syntax_error` (with `file`, `line`, `column`, `message` in `diagnostics`),
//!   `invalid_directive`, `unsupported`, `io_error`, `bad_request`.
//! - `facts` — `name`, `replace` (predicates whose facts are all replaced by those of
//!   `text`; every fact of `text` must belong to one of them), `add` (facts appended),
//!   `remove` (facts deleted, every identical copy). Only dynamic predicates; only facts.
//!   The change is atomic (an error changes nothing), bumps `version`, and never touches
//!   the rules. Answer: `facts` (facts now held by the changed predicates), `version`.
//!   Errors: `not_dynamic` (with `pred`), `syntax_error`, `unsupported`, `no_program`.
//! - `query` — `name`, `query` (literals, with or without `?-` and `.`; absent: the
//!   program's own `?- Q.`), `max_answers` (default 1, 0 = all), `timeout_ms`,
//!   `max_steps`, `model` (default true), `tree` (`false`, `true`/`"mid"`, `"pos"`,
//!   `"long"`), `tree_format` (`"json"`: the `--json` nodes, `"compact"`:
//!   `[text, marks, children]`), `human` (adds each answer's `--human` text), `nmr`
//!   (default true), `forall` (`"all"`/`"prev"`), `format` (`"text"` adds the exact CLI
//!   output as `text`). Answer: `status` — `complete` (search exhausted or `max_answers`
//!   reached), `timeout`, `limit` (steps or the heap cap) or `cancelled` —, `answers`
//!   (also when not complete), `version` (the fact version the query saw), `steps`, `ms`.
//!   Each answer: `n`, `bindings` (every named query variable as a typed term, an unbound
//!   one as a `var`, as `--json` does), `text` (the bound or constrained ones as the CLI
//!   prints them), `constraints` (`not_in` / `clpq`), `model`,
//!   `tree`, `human`, `steps`, `ms`. A query sees exactly one fact version. Errors:
//!   `existence_error` (with `pred`), `syntax_error`, `no_query`, `no_program`.
//! - `cancel` — `target`: the id of a running or queued request; it stops at its next
//!   limit check (every 1024 steps) and answers `cancelled` with the answers so far (a
//!   queued query answers `cancelled` without running). Answer: `target`, `cancelled`
//!   (false when the target had already finished or never existed).
//! - `ping` — answer: `pong`, `busy` (the id being handled, or null).
//! - `stats` — answer: `programs` (`name`, `version`, `facts`, `stats`, `queries`),
//!   `requests`, `queries`, `uptime_ms`, `rss_kb`, `peak_rss_kb` (`/proc/self/status`).
//! - `shutdown` — answer `bye`, then the server exits (status 0) after its queue.
//!
//! ## Terms
//!
//! As `--json` (docs/scasp-engine.md §4.5) except integers: `{"type":"atom","value":"a"}`,
//! `{"type":"int","value":3}` (a string value outside ±2^53),
//! `{"type":"rational","numerator":3,"denominator":2}`, `{"type":"number","value":2.5}`
//! (floats), `{"type":"string","value":"s"}`, `{"type":"var","name":"X"}` (no name for
//! singletons), `{"type":"compound","functor":"f","args":[...]}`; proper lists (also
//! `[]`) are JSON arrays. Model items are `{"truth":..,"value":term}` with truth `true`,
//! `false` (`-p`), `"likely"` (`not -p`), `"unlikely"` (`not p`). The keys of term, model
//! and tree objects come out in alphabetical order (JSON objects are unordered).
//!
//! ## Example exchange
//!
//! `→` is a line the client writes, `←` the line the server answers (here the client
//! waits for each answer before writing the next line; `tests/server.rs` replays this
//! exchange, ignoring the values of `ms`, `compile_ms`, `uptime_ms`, `rss_kb` and
//! `peak_rss_kb`).
//!
//! ```text
//! → {"id":1,"op":"load","name":"kb","text":"goal(10).\ncurr_x(3).\naction(right) :- curr_x(X), goal(G), X < G.\naction(stop) :- curr_x(X), goal(X).\nsafe(A) :- action(A), not blocked(A).\nblocked(right) :- obstacle(right).\n","dynamic":["curr_x/1","obstacle/1"]}
//! ← {"id":1,"ok":true,"name":"kb","warnings":[],"stats":{"rules":7,"duals":22,"checks":0,"preds":23,"compile_ms":0.975},"dynamic":["curr_x/1","obstacle/1"],"version":0,"checksum":"286478db1862cebc"}
//! → {"id":2,"op":"query","query":"safe(A)","tree":"mid","tree_format":"compact"}
//! ← {"id":2,"ok":true,"status":"complete","answers":[{"n":1,"bindings":{"A":{"type":"atom","value":"right"}},"text":{"A":"right"},"constraints":{},"model":[{"truth":true,"value":{"args":[{"type":"atom","value":"right"}],"functor":"action","type":"compound"}},{"truth":"unlikely","value":{"args":[{"type":"atom","value":"right"}],"functor":"blocked","type":"compound"}},{"truth":true,"value":{"args":[{"type":"int","value":3}],"functor":"curr_x","type":"compound"}},{"truth":true,"value":{"args":[{"type":"int","value":10}],"functor":"goal","type":"compound"}},{"truth":"unlikely","value":{"args":[{"type":"atom","value":"right"}],"functor":"obstacle","type":"compound"}},{"truth":true,"value":{"args":[{"type":"atom","value":"right"}],"functor":"safe","type":"compound"}}],"tree":["query","",[["safe(right)","",[["action(right)","",[["curr_x(3)","",[]],["goal(10)","",[]],["3<10","",[]]]],["not blocked(right)","",[["not obstacle(right)","",[]]]]]]]],"steps":19,"ms":0.14}],"version":0,"steps":19,"ms":0.434,"solve_ms":0.127}
//! → {"id":3,"op":"facts","replace":["curr_x/1"],"text":"curr_x(10)."}
//! ← {"id":3,"ok":true,"facts":1,"version":1,"checksum":"ae171ab789384896"}
//! → {"id":4,"op":"query","query":"safe(A)"}
//! ← {"id":4,"ok":true,"status":"complete","answers":[{"n":1,"bindings":{"A":{"type":"atom","value":"stop"}},"text":{"A":"stop"},"constraints":{},"model":[{"truth":true,"value":{"args":[{"type":"atom","value":"stop"}],"functor":"action","type":"compound"}},{"truth":"unlikely","value":{"args":[{"type":"atom","value":"stop"}],"functor":"blocked","type":"compound"}},{"truth":true,"value":{"args":[{"type":"int","value":10}],"functor":"curr_x","type":"compound"}},{"truth":true,"value":{"args":[{"type":"int","value":10}],"functor":"goal","type":"compound"}},{"truth":true,"value":{"args":[{"type":"atom","value":"stop"}],"functor":"safe","type":"compound"}}],"steps":17,"ms":0.098}],"version":1,"steps":17,"ms":0.33,"solve_ms":0.066}
//! → {"id":5,"op":"facts","replace":["curr_x/1"],"text":"curr_x(4).","add":"obstacle(right)."}
//! ← {"id":5,"ok":true,"facts":2,"version":2,"checksum":"dc4a956d983e5f70"}
//! → {"id":6,"op":"query","query":"safe(A)","model":false}
//! ← {"id":6,"ok":true,"status":"complete","answers":[],"version":2,"steps":16,"ms":0.134,"solve_ms":0.063}
//! → {"id":7,"op":"query","query":"blocked(B)","max_answers":0,"model":false}
//! ← {"id":7,"ok":true,"status":"complete","answers":[{"n":1,"bindings":{"B":{"type":"atom","value":"right"}},"text":{"B":"right"},"constraints":{},"steps":6,"ms":0.048}],"version":2,"steps":6,"ms":0.164,"solve_ms":0.028}
//! → {"id":8,"op":"query","query":"action(A), not safe(A)","model":false,"nmr":false}
//! ← {"id":8,"ok":true,"status":"complete","answers":[{"n":1,"bindings":{"A":{"type":"atom","value":"right"}},"text":{"A":"right"},"constraints":{},"steps":19,"ms":0.089}],"version":2,"steps":19,"ms":0.219,"solve_ms":0.058}
//! → {"id":9,"op":"query","name":"kb","query":"foo(X)"}
//! ← {"id":9,"ok":false,"error":{"kind":"existence_error","pred":"foo/1","message":"scasp_predicate `foo/1' does not exist","diagnostics":[{"kind":"existence_error","severity":"error","pred":"foo/1","file":"query","line":1,"column":1,"message":"scasp_predicate `foo/1' does not exist"}]}}
//! → {"id":10,"op":"load","name":"nat","text":"nat(0).\nnat(s(X)) :- nat(X).\n"}
//! ← {"id":10,"ok":true,"name":"nat","warnings":[],"stats":{"rules":3,"duals":6,"checks":0,"preds":8,"compile_ms":0.285},"dynamic":[],"version":0,"checksum":"0000000000000000"}
//! → {"id":11,"op":"query","name":"nat","query":"nat(N)","max_answers":3,"model":false}
//! ← {"id":11,"ok":true,"status":"complete","answers":[{"n":1,"bindings":{"N":{"type":"int","value":0}},"text":{"N":"0"},"constraints":{},"steps":4,"ms":0.039},{"n":2,"bindings":{"N":{"args":[{"type":"int","value":0}],"functor":"s","type":"compound"}},"text":{"N":"s(0)"},"constraints":{},"steps":8,"ms":0.07},{"n":3,"bindings":{"N":{"args":[{"args":[{"type":"int","value":0}],"functor":"s","type":"compound"}],"functor":"s","type":"compound"}},"text":{"N":"s(s(0))"},"constraints":{},"steps":12,"ms":0.064}],"version":0,"steps":24,"ms":0.285,"solve_ms":0.024}
//! → {"id":12,"op":"query","name":"nat","query":"nat(N), N = a","max_answers":0,"max_steps":5000}
//! ← {"id":12,"ok":true,"status":"limit","answers":[],"version":0,"steps":5001,"ms":6.343,"solve_ms":6.245}
//! → {"id":13,"op":"load","name":"bad","text":"p(X) :- q(X.\n"}
//! ← {"id":13,"ok":false,"error":{"kind":"syntax_error","message":"bad:1:11: Syntax error: Operator expected","diagnostics":[{"kind":"syntax_error","severity":"error","file":"bad","line":1,"column":11,"message":"Operator expected"}]}}
//! → {"id":14,"op":"facts","replace":["goal/1"],"text":"goal(3)."}
//! ← {"id":14,"ok":false,"error":{"kind":"not_dynamic","pred":"goal/1","message":"goal/1 was not declared dynamic at load"}}
//! → {"id":15,"op":"cancel","target":11}
//! ← {"id":15,"ok":true,"target":11,"cancelled":false}
//! → {"id":16,"op":"ping"}
//! ← {"id":16,"ok":true,"pong":true,"busy":null}
//! → {"id":19,"op":"stats"}
//! ← {"id":19,"ok":true,"programs":[{"name":"kb","version":2,"facts":2,"stats":{"rules":7,"duals":22,"checks":0,"preds":23,"compile_ms":0.975},"queries":5},{"name":"nat","version":0,"facts":0,"stats":{"rules":3,"duals":6,"checks":0,"preds":8,"compile_ms":0.285},"queries":2}],"requests":17,"queries":7,"uptime_ms":22.857,"rss_kb":10584,"peak_rss_kb":10584}
//! → {"id":17,"op":"launch"}
//! ← {"id":17,"ok":false,"error":{"kind":"unknown_op","message":"unknown op `launch` (expected load, facts, query, cancel, ping, stats or shutdown)"}}
//! → this is not JSON
//! ← {"id":null,"ok":false,"error":{"kind":"bad_request","message":"malformed JSON: expected ident at line 1 column 2"}}
//! → {"id":18,"op":"shutdown"}
//! ← {"id":18,"ok":true,"bye":true}
//! ```
//!
//! A control cycle is one `facts` and one or a few `query` requests; the rules are
//! compiled at `load`. See `benches/server.rs` for the cost of a cycle over real pipes.

internal_mods!(encode, handler, limits);
internal_mods!(
    // `wire::{OrderedMap, term_json}` serve `encode`'s tests, `transport::Ctx::id` the
    // `server` bench
    #[cfg_attr(
        not(feature = "bench-internals"),
        allow(dead_code, reason = "items used by tests and benches only")
    )]
    transport,
    wire,
);
pub mod tcp;

pub(crate) use handler::EngineService;
pub(crate) use limits::{MemoryGuard, ServerFlags};
pub(crate) use transport::{MAX_LINE, ServeOptions, serve_with, serve_with_options};

/// The environment variable of mimalloc's transparent-huge-pages option. When it is not
/// set, [`no_transparent_huge_pages`] turns huge pages off for the process.
pub const THP_VAR: &str = "MIMALLOC_ALLOW_THP";

/// Turns transparent huge pages off for this process (Linux `PR_SET_THP_DISABLE`) unless
/// [`THP_VAR`] is set. mimalloc asks for huge pages on its arenas, so every fresh 2 MiB
/// page the server touched was zeroed whole by the kernel (`clear_page_erms`): about a
/// fifth of the server's CPU per decision; with 4 KiB pages the same memory is reused.
/// The binaries call it at start; a no-op elsewhere.
pub fn no_transparent_huge_pages() {
    #[cfg(target_os = "linux")]
    if std::env::var_os(THP_VAR).is_none() {
        // SAFETY: prctl with PR_SET_THP_DISABLE only sets a flag of this process; its
        // failure (an old kernel) changes nothing and is ignored.
        unsafe {
            libc::prctl(libc::PR_SET_THP_DISABLE, 1 as libc::c_ulong, 0, 0, 0);
        }
    }
}

/// Serves the protocol on `input`/`output` with a fresh [`EngineService`] until
/// `shutdown` or the end of input.
pub fn serve<R, W>(input: R, output: W) -> std::io::Result<()>
where
    R: std::io::BufRead + Send,
    W: std::io::Write + Send,
{
    let mut svc = EngineService::new();
    serve_with(&mut svc, input, output)
}

/// Serves the protocol on stdin/stdout until `shutdown` or the end of input, with the
/// default bounds (`vecsra-cli engine --server` runs it).
pub fn serve_stdio() -> std::io::Result<()> {
    serve_stdio_with(&ServerFlags::default())
}

/// Serves the protocol on stdin/stdout until `shutdown`, the end of input or a client that
/// is gone (what `vecsra-scasp --server` runs), within the memory bounds of `flags`
/// (`server::limits`): one session, whose requests may read the server's files (`load` with
/// `files`, `#include`): its client is the local process that started it.
pub fn serve_stdio_with(flags: &ServerFlags) -> std::io::Result<()> {
    let memory = flags.memory();
    let input = std::io::BufReader::with_capacity(1 << 16, std::io::stdin());
    let mut svc = EngineService::new().with_limits(memory, Some(MemoryGuard::new(memory)));
    let opts = ServeOptions {
        max_line: memory.max_line(MAX_LINE),
        max_queue: flags.queue.unwrap_or(transport::DEFAULT_MAX_QUEUE),
        max_queue_bytes: usize::try_from(memory.connection)
            .unwrap_or(usize::MAX)
            .min(transport::DEFAULT_MAX_QUEUE_BYTES),
        output_gone: Some(stdout_gone),
        ..ServeOptions::default()
    };
    serve_with_options(&mut svc, input, std::io::stdout(), &opts)
}

/// True when the reader of this process's stdout is gone (a pipe whose read end is closed,
/// a socket the peer shut down): `poll` reports an error or a hang-up on it.
fn stdout_gone() -> bool {
    #[cfg(unix)]
    {
        let mut p = libc::pollfd {
            fd: 1,
            events: 0,
            revents: 0,
        };
        // SAFETY: one valid pollfd, no timeout; poll only reads and writes `p`.
        let n = unsafe { libc::poll(&mut p, 1, 0) };
        n == 1 && (p.revents & (libc::POLLERR | libc::POLLHUP | libc::POLLNVAL)) != 0
    }
    #[cfg(not(unix))]
    {
        false
    }
}
