//! The `scasp` command line (docs/scasp-engine.md §5, §5.5): option parsing and the front end.
//!
//! Options follow s(CASP) 1.1.4 (`-s0`, `-n5`, `--tree`, `--json=-`, ...) plus the
//! engine's own (`--dump-rules`, `--prelude`, `--max-steps`, `--timeout`). The parser is
//! hand-written because the oracle's syntax (`-s0`, `--json[=FILE]`) does not fit a
//! derive-based parser. [`load`] reads the input files (and the prelude), compiles them and
//! collects diagnostics in the oracle's order and shape.

use crate::compile::{CompileOptions, CompileOutput, OlonSearch, compile_with};
use crate::error::{DiagKind, Diagnostic};
use crate::program::{IncludeError, MAX_INCLUDE_FILE_BYTES, Program, parse_program, parse_query};

/// Which justification tree filter (`--mid`/`--short`, `--pos`, `--long`).
pub use crate::output::tree::TreeMode;

/// `--unknown`: what to do with calls of undefined predicates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Unknown {
    /// Warn at load (default).
    #[default]
    Warning,
    /// Silently fail.
    Fail,
    /// Abort with an error.
    Error,
}

/// `--forall`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ForallAlgo {
    /// The default (unsound for several variables, docs/scasp-engine.md §3.6.4).
    #[default]
    All,
    /// The sound `prev` algorithm.
    Prev,
}

/// Default `--max-depth`: a proof deeper than this many goals stops with a resource-limit
/// error instead of growing until memory runs out. (Each goal's checks visit its ancestors
/// of the same predicate unless its first argument is a constant, so a derivation this deep
/// already takes the reference system hours.) The library and the server set no depth limit.
pub const DEFAULT_MAX_DEPTH: u32 = 100_000;

/// Default `--timeout` of a query run from the command line, in seconds (`--timeout=0` or
/// `--timeout=inf`: none). Every program of the reference's own suite and of the conformance
/// suite answers well within it.
pub const DEFAULT_TIMEOUT_SECS: f64 = 60.0;

/// A `--timeout` at or above this many seconds (about 31 years) means no limit: such a
/// deadline cannot be reached, and larger values do not fit a deadline at all.
pub const MAX_TIMEOUT_SECS: f64 = 1e9;

/// Default `--max-memory`, in MiB (0: none): bounds the heap cells, the big numbers on the
/// heap and the terms a `findall/3` collects, each to this size (docs/reliability.md).
pub const DEFAULT_MAX_MEMORY_MIB: u64 = 4096;

/// Largest `--max-memory` accepted, in MiB (1 TiB).
pub const MAX_MEMORY_MIB: u64 = 1 << 20;

/// Parsed command line.
#[derive(Clone, Debug)]
pub struct CliOptions {
    /// Input files.
    pub files: Vec<String>,
    /// Answers to compute: `Some(0)` = all, `None` = one then ask (interactive default).
    pub answers: Option<u64>,
    /// `--tree`.
    pub tree: bool,
    /// Tree filter.
    pub tree_mode: TreeMode,
    /// `--human`.
    pub human: bool,
    /// `--json[=FILE]`: `Some("-")` for stdout.
    pub json: Option<String>,
    /// `--width=N` (80 by default; 0 = one line).
    pub width: usize,
    /// `--query=Q`.
    pub query: Option<String>,
    /// `--dump-rules[=FILE]`: `Some("-")` prints the compiled rules on stdout and exits.
    pub dump_rules: Option<String>,
    /// `--unknown=...`.
    pub unknown: Unknown,
    /// `--forall=...`.
    pub forall: ForallAlgo,
    /// `--prelude=lists`.
    pub prelude: Vec<String>,
    /// `--max-steps=N`.
    pub max_steps: Option<u64>,
    /// `--max-depth=N` (0: no limit); [`DEFAULT_MAX_DEPTH`] when not given.
    pub max_depth: u32,
    /// `--timeout=SECONDS` (fractions allowed); `None`: no limit. [`DEFAULT_TIMEOUT_SECS`]
    /// when not given.
    pub timeout: Option<f64>,
    /// `--max-memory=MIB` (0: none); [`DEFAULT_MAX_MEMORY_MIB`] when not given.
    pub max_memory_mib: u64,
    /// `--max-int-bits=N`: the largest integer arithmetic builds, in bits (0: none);
    /// [`crate::arith::MAX_INT_BITS`] when not given.
    pub max_int_bits: u64,
    /// `--plaindual`.
    pub plain_dual: bool,
    /// `--no-probes`: no failure, negation or continuation probes (`compile::probe`) and no
    /// forall backjumping (`solve::forall`); same output, more steps.
    pub no_probes: bool,
    /// `--no-nmr`.
    pub no_nmr: bool,
    /// `--assume`.
    pub assume: bool,
    /// `--server`: run the JSON-lines protocol instead.
    pub server: bool,
    /// `--listen ADDR:PORT`: serve the JSON-lines protocol over TCP (`server::tcp`).
    pub listen: Option<String>,
    /// `--token-file FILE`: the shared token TCP clients must present.
    pub token_file: Option<String>,
    /// `--max-line-bytes N` (TCP).
    pub max_line_bytes: Option<usize>,
    /// `--max-program-bytes N` (TCP).
    pub max_program_bytes: Option<usize>,
    /// `--idle-timeout-ms N` (TCP).
    pub idle_timeout_ms: Option<u64>,
    /// `--max-connections N` (TCP).
    pub max_connections: Option<usize>,
    /// `--version`.
    pub version: bool,
    /// `-h`/`--help`.
    pub help: bool,
    /// `--warning`: extra warnings from the solver.
    pub warnings: bool,
    /// `--stats`: print reading and compiling times and program sizes on stderr.
    pub stats: bool,
    /// `--complete-olon`: the complete odd-loop analysis (docs/scasp-engine.md §2.4).
    pub complete_olon: bool,
    /// `--dcc`: dynamic consistency checking (docs/scasp-engine.md §3.13). As in the
    /// reference system it selects `--forall=prev`, and another `--forall` is an error.
    pub dcc: bool,
}

impl Default for CliOptions {
    fn default() -> Self {
        CliOptions {
            files: Vec::new(),
            answers: None,
            tree: false,
            tree_mode: TreeMode::Mid,
            human: false,
            json: None,
            width: 80,
            query: None,
            dump_rules: None,
            unknown: Unknown::Warning,
            forall: ForallAlgo::All,
            prelude: Vec::new(),
            max_steps: None,
            max_depth: DEFAULT_MAX_DEPTH,
            timeout: Some(DEFAULT_TIMEOUT_SECS),
            max_memory_mib: DEFAULT_MAX_MEMORY_MIB,
            max_int_bits: crate::arith::MAX_INT_BITS,
            plain_dual: false,
            no_probes: false,
            no_nmr: false,
            assume: false,
            server: false,
            listen: None,
            token_file: None,
            max_line_bytes: None,
            max_program_bytes: None,
            idle_timeout_ms: None,
            max_connections: None,
            version: false,
            help: false,
            warnings: false,
            stats: false,
            complete_olon: false,
            dcc: false,
        }
    }
}

/// The usage text for `-h`.
pub const USAGE: &str = "\
Usage: vecsra-scasp [options] file ...
  -sN, -nN            compute N answers (0 = all)
  --tree, -t          print the justification tree (--pos, --long, --mid, --short filters)
  --human             print query, tree and model in English (uses #pred)
  --json[=FILE]       print answers as JSON (- = stdout)
  --width=N           line width for models (default 80, minimum 8)
  --query=Q           solve Q instead of the program's ?- query
  --dump-rules        print the compiled program (user rules, duals, NMR check) and exit
  --unknown=MODE      undefined predicates: warning (default), fail, error
  --forall=ALGO       forall algorithm: all (default) or prev
  --dcc               check the denials while solving (dynamic consistency checking;
                      selects --forall=prev)
  --prelude=lists     add member/2, append/3 and length/2
  --max-steps=N       stop a query after N steps (goals, CHS checks, CLP(Q) rows)
  --max-depth=N       stop a query whose proof is deeper than N goals (default 100000, 0 = none)
  --timeout=SECONDS   stop a query after SECONDS (default 60; 0 or inf = none)
  --max-memory=MIB    bound the heap, the big numbers and each findall/3 to MIB MiB
                      (default 4096, 0 = none)
  --max-int-bits=N    largest integer arithmetic builds, in bits (default 8388608, 0 = none)
  --plaindual         duals without the positive prefix
  --no-nmr            do not run the NMR check
  --no-probes         no probes of any kind and no forall backjumping (same answers
                      and trees, more steps)
  --complete-olon     find every odd loop (SCCs) instead of the reference system's search
  --server            speak the JSON-lines protocol on stdin/stdout
  --stats             print reading/compiling times and program sizes on stderr
  --listen ADDR:PORT  speak it over TCP (loopback only unless --token-file is given)
  --token-file FILE   shared token each TCP connection presents in its first line
  --max-line-bytes N  longest TCP request line (default 16 MiB)
  --max-program-bytes N  largest load/facts text over TCP (default 8 MiB)
  --idle-timeout-ms N close TCP connections silent for N ms (default 300000)
  --max-connections N TCP connections served at once (default 32)
  --version           print the version
";

/// An option error: the oracle's `ERROR: Unknown option: --bogus (-h for help)` or a bad value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OptError(pub String);

fn num<T: std::str::FromStr>(opt: &str, v: &str) -> Result<T, OptError> {
    v.parse().map_err(|_| {
        OptError(format!(
            "ERROR: Invalid value for option {opt}: {v} (-h for help)"
        ))
    })
}

/// An integer option value in `lo..=hi`; out of range (or not an integer of that range,
/// such as `18446744073709551616`), a clear error naming the option and the range.
fn num_in(opt: &str, v: &str, lo: u64, hi: u64) -> Result<u64, OptError> {
    match v.trim().parse::<u64>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(OptError(format!(
            "ERROR: Invalid value for option {opt}: {v} (an integer from {lo} to {hi}) \
             (-h for help)"
        ))),
    }
}

/// Parses a `--timeout` value: seconds (fractions allowed) or `inf`/`infinite`/`none`;
/// `None` for no limit (0, `inf`, or at least [`MAX_TIMEOUT_SECS`]).
pub fn parse_timeout(v: &str) -> Result<Option<f64>, OptError> {
    let bad = || {
        OptError(format!(
            "ERROR: Invalid value for option --timeout: {v} (seconds, 0 or inf for no limit) \
             (-h for help)"
        ))
    };
    let t = match v.trim() {
        "inf" | "infinite" | "infinity" | "none" => return Ok(None),
        s => s.parse::<f64>().map_err(|_| bad())?,
    };
    if t.is_nan() || t < 0.0 {
        return Err(bad());
    }
    if t == 0.0 || t >= MAX_TIMEOUT_SECS {
        return Ok(None);
    }
    Ok(Some(t))
}

/// The deadline `secs` seconds from now; `None` when it cannot be represented (no limit).
pub fn deadline_after(secs: f64) -> Option<std::time::Instant> {
    let d = std::time::Duration::try_from_secs_f64(secs).ok()?;
    std::time::Instant::now().checked_add(d)
}

/// Largest `--max-line-bytes` and `--max-program-bytes` accepted (4 GiB).
pub const MAX_TCP_BYTES: u64 = 1 << 32;

/// Largest `--idle-timeout-ms` accepted (30 days).
pub const MAX_IDLE_MS: u64 = 30 * 24 * 3600 * 1000;

/// Parses the arguments (without the program name).
pub fn parse_args(args: &[String]) -> Result<CliOptions, OptError> {
    let mut o = CliOptions::default();
    let mut forall_given = false;
    let mut it = args.iter().peekable();
    while let Some(a) = it.next() {
        let a = a.as_str();
        let (key, val) = match a.split_once('=') {
            Some((k, v)) if k.starts_with("--") => (k, Some(v)),
            _ => (a, None),
        };
        let mut need = |name: &str| -> Result<String, OptError> {
            match val {
                Some(v) => Ok(v.to_string()),
                None => it.next().cloned().ok_or_else(|| {
                    OptError(format!("ERROR: Option {name} needs a value (-h for help)"))
                }),
            }
        };
        match key {
            "-t" | "--tree" => o.tree = true,
            "--pos" => o.tree_mode = TreeMode::Pos,
            "--long" => o.tree_mode = TreeMode::Long,
            "--mid" | "--short" => o.tree_mode = TreeMode::Mid,
            "--human" => o.human = true,
            "--json" => o.json = Some(val.unwrap_or("-").to_string()),
            "--width" => {
                let w = num_in("--width", &need("--width")?, 0, 1_000_000)? as usize;
                // 0 means "one line" (JSON). DIVERGENCE: 1..7 crash the oracle; rejected here
                if (1..8).contains(&w) {
                    return Err(OptError(format!(
                        "ERROR: --width must be 0 or at least 8 (got {w})"
                    )));
                }
                o.width = w;
            }
            "--query" => o.query = Some(need("--query")?),
            "--dump-rules" => o.dump_rules = Some(val.unwrap_or("-").to_string()),
            "--unknown" => {
                o.unknown = match need("--unknown")?.as_str() {
                    "warning" => Unknown::Warning,
                    "fail" => Unknown::Fail,
                    "error" => Unknown::Error,
                    v => {
                        return Err(OptError(format!(
                            "ERROR: Invalid value for option --unknown: {v} (-h for help)"
                        )));
                    }
                }
            }
            "--forall" => {
                forall_given = true;
                o.forall = match need("--forall")?.as_str() {
                    "all" => ForallAlgo::All,
                    "prev" => ForallAlgo::Prev,
                    v => {
                        return Err(OptError(format!(
                            "ERROR: Invalid value for option --forall: {v} (-h for help)"
                        )));
                    }
                }
            }
            "--prelude" => {
                let v = need("--prelude")?;
                for p in v.split(',') {
                    if p != "lists" {
                        return Err(OptError(format!(
                            "ERROR: Unknown prelude: {p} (known: lists)"
                        )));
                    }
                    o.prelude.push(p.to_string());
                }
            }
            "--max-steps" => {
                o.max_steps = Some(num_in("--max-steps", &need("--max-steps")?, 0, u64::MAX)?)
            }
            "--max-depth" => {
                o.max_depth =
                    num_in("--max-depth", &need("--max-depth")?, 0, u32::MAX as u64)? as u32
            }
            "--timeout" => o.timeout = parse_timeout(&need("--timeout")?)?,
            "--max-memory" => {
                o.max_memory_mib =
                    num_in("--max-memory", &need("--max-memory")?, 0, MAX_MEMORY_MIB)?
            }
            "--max-int-bits" => {
                o.max_int_bits = num_in("--max-int-bits", &need("--max-int-bits")?, 0, u64::MAX)?
            }
            "--plaindual" => o.plain_dual = true,
            "--no-probes" => o.no_probes = true,
            "--no-nmr" | "--nonmr" => o.no_nmr = true,
            "--assume" => o.assume = true,
            "--server" => o.server = true,
            "--listen" => o.listen = Some(need("--listen")?),
            "--token-file" => o.token_file = Some(need("--token-file")?),
            "--max-line-bytes" => {
                let v = need("--max-line-bytes")?;
                o.max_line_bytes = Some(num_in("--max-line-bytes", &v, 1, MAX_TCP_BYTES)? as usize)
            }
            "--max-program-bytes" => {
                let v = need("--max-program-bytes")?;
                o.max_program_bytes =
                    Some(num_in("--max-program-bytes", &v, 1, MAX_TCP_BYTES)? as usize)
            }
            "--idle-timeout-ms" => {
                let v = need("--idle-timeout-ms")?;
                o.idle_timeout_ms = Some(num_in("--idle-timeout-ms", &v, 1, MAX_IDLE_MS)?)
            }
            "--max-connections" => {
                let v = need("--max-connections")?;
                o.max_connections = Some(num_in("--max-connections", &v, 1, 65_536)? as usize)
            }
            "--version" => o.version = true,
            "-h" | "--help" | "-?" => o.help = true,
            "--warning" | "-w" => o.warnings = true,
            "--stats" => o.stats = true,
            "--complete-olon" => o.complete_olon = true,
            "--dcc" => o.dcc = true,
            "--no-unicode" | "--unicode" | "--color" | "--no-color" => {}
            _ if key.len() > 2
                && (key.starts_with("-s") || key.starts_with("-n"))
                && !key.starts_with("--") =>
            {
                o.answers =
                    Some(num(key, &key[2..]).map_err(|_| {
                        OptError(format!("ERROR: Unknown option: {a} (-h for help)"))
                    })?);
            }
            "-s" | "-n" => {
                let v = it.next().ok_or_else(|| {
                    OptError(format!("ERROR: Option {key} needs a value (-h for help)"))
                })?;
                o.answers = Some(num_in(key, v, 0, u32::MAX as u64)?);
            }
            _ if key.starts_with('-') && key.len() > 1 => {
                return Err(OptError(format!(
                    "ERROR: Unknown option: {a} (-h for help)"
                )));
            }
            _ => o.files.push(a.to_string()),
        }
    }
    if o.dcc {
        // as the reference system: `--dcc` runs with the `prev` forall
        if forall_given && o.forall != ForallAlgo::Prev {
            return Err(OptError(
                "ERROR: s(CASP): Option --dcc can only be used with --forall=prev".into(),
            ));
        }
        o.forall = ForallAlgo::Prev;
    }
    Ok(o)
}

/// The s(CASP) text of `--prelude lists`.
pub const PRELUDE_LISTS: &str = "\
member(X, [X|_]).
member(X, [_|T]) :- member(X, T).
append([], L, L).
append([H|T], L, [H|R]) :- append(T, L, R).
length([], 0).
length([_|T], N) :- length(T, M), N is M + 1.
";

/// The result of loading: compiled output plus diagnostics in print order.
pub struct Loaded {
    /// The compiler's output (also when there were errors).
    pub output: CompileOutput,
    /// All diagnostics: read errors first, then compile warnings and errors.
    pub diagnostics: Vec<Diagnostic>,
    /// True when an error means the program must not be solved (exit status 1).
    pub failed: bool,
    /// Milliseconds spent reading (files, prelude, query) and compiling.
    pub read_ms: f64,
    /// Milliseconds spent compiling.
    pub compile_ms: f64,
    /// True when an error was reported that does not stop solving (an invalid directive:
    /// the oracle continues and exits with status 1 at the end).
    pub soft_error: bool,
}

/// Reads, checks and compiles the input of `opts`.
pub fn load(opts: &CliOptions) -> Result<Loaded, String> {
    let t0 = std::time::Instant::now();
    let mut prog = Program::default();
    let mut diags = Vec::new();
    for f in &opts.files {
        // Missing: the reference's words; anything else that cannot be read says what it is
        // (a directory, a device, not UTF-8, too large) instead of "does not exist".
        let text = crate::program::read_source(std::path::Path::new(f), MAX_INCLUDE_FILE_BYTES)
            .map_err(|e| match e {
                IncludeError::NotFound { .. } => {
                    format!("ERROR: s(CASP): Input file {f} does not exist")
                }
                e => format!("ERROR: s(CASP): Input file {e}"),
            })?;
        let (p, d) = parse_program(f, &text);
        diags.extend(d);
        prog.append(p);
    }
    for p in &opts.prelude {
        if p == "lists" {
            let (pp, d) = parse_program("prelude(lists)", PRELUDE_LISTS);
            diags.extend(d);
            prog.append(pp);
        }
    }
    let mut copts = CompileOptions {
        plain_dual: opts.plain_dual,
        no_nmr: opts.no_nmr,
        ..Default::default()
    };
    if let Some(q) = &opts.query {
        match parse_query("--query", q) {
            Ok(q) => copts.query = Some(q),
            Err(d) => diags.push(d),
        }
    }
    let t1 = std::time::Instant::now();
    let search = if opts.complete_olon {
        OlonSearch::Complete
    } else {
        OlonSearch::Oracle
    };
    let output = compile_with(&prog, &copts, search);
    let t2 = std::time::Instant::now();
    let soft_error = diags.iter().any(|d| d.kind == DiagKind::InvalidDirective);
    let mut failed = diags
        .iter()
        .any(|d| d.is_error() && d.kind != DiagKind::InvalidDirective);
    for d in &output.diagnostics {
        if let DiagKind::UndefinedPredicate { .. } = d.kind {
            match opts.unknown {
                Unknown::Warning => diags.push(d.clone()),
                Unknown::Fail => {}
                Unknown::Error => {
                    let mut e = d.clone();
                    e.severity = crate::error::Severity::Error;
                    diags.push(e);
                    failed = true;
                }
            }
        } else {
            failed |= d.is_error();
            diags.push(d.clone());
        }
    }
    Ok(Loaded {
        output,
        diagnostics: diags,
        failed,
        soft_error,
        read_ms: (t1 - t0).as_secs_f64() * 1e3,
        compile_ms: (t2 - t1).as_secs_f64() * 1e3,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn oracle_options() {
        let o = parse_args(&args("-s0 --tree --json=- --width=3 f.pl")).unwrap_err();
        assert!(o.0.contains("--width"));
        assert_eq!(parse_args(&args("--width=0 f.pl")).unwrap().width, 0);
        let o = parse_args(&args("-s3 --tree --pos --json=- f.pl")).unwrap();
        assert_eq!(o.answers, Some(3));
        assert!(o.tree);
        assert_eq!(o.tree_mode, TreeMode::Pos);
        assert_eq!(o.json.as_deref(), Some("-"));
        assert_eq!(o.files, ["f.pl"]);
        let o = parse_args(&args(
            "--forall=prev --unknown=fail --query=p(X) --dump-rules a.pl",
        ))
        .unwrap();
        assert_eq!(o.forall, ForallAlgo::Prev);
        assert_eq!(o.unknown, Unknown::Fail);
        assert_eq!(o.query.as_deref(), Some("p(X)"));
        assert_eq!(o.dump_rules.as_deref(), Some("-"));
        assert_eq!(
            parse_args(&args("--bogus")).unwrap_err().0,
            "ERROR: Unknown option: --bogus (-h for help)"
        );
    }

    #[test]
    fn default_limits_and_timeout_values() {
        let o = parse_args(&args("f.pl")).unwrap();
        assert_eq!(o.timeout, Some(DEFAULT_TIMEOUT_SECS));
        assert_eq!(o.max_memory_mib, DEFAULT_MAX_MEMORY_MIB);
        assert_eq!(o.max_int_bits, crate::arith::MAX_INT_BITS);
        assert_eq!(o.max_depth, DEFAULT_MAX_DEPTH);
        for (v, t) in [
            ("2.5", Some(2.5)),
            ("0", None),
            ("inf", None),
            ("1e19", None),
            ("1e300", None),
            ("999999999", Some(999_999_999.0)),
        ] {
            assert_eq!(parse_timeout(v).unwrap(), t, "{v}");
        }
        for v in ["-1", "nan", "", "1s"] {
            assert!(parse_timeout(v).unwrap_err().0.contains("--timeout"), "{v}");
        }
        // the largest finite timeout still gives a deadline, never a panic
        assert!(deadline_after(MAX_TIMEOUT_SECS * 0.999).is_some());
        assert!(deadline_after(f64::MAX).is_none());
    }

    #[test]
    fn numeric_flags_are_range_checked() {
        let e = parse_args(&args("--max-line-bytes 18446744073709551615 f.pl")).unwrap_err();
        assert!(
            e.0.contains("--max-line-bytes") && e.0.contains("from 1 to"),
            "{}",
            e.0
        );
        let o = parse_args(&args("--max-line-bytes 4096 --max-connections=3 f.pl")).unwrap();
        assert_eq!(o.max_line_bytes, Some(4096));
        assert_eq!(o.max_connections, Some(3));
        for a in [
            "--max-program-bytes=0",
            "--idle-timeout-ms=0",
            "--max-connections=100000",
            "--max-depth=-1",
            "--max-memory=99999999",
            "-s -3",
        ] {
            assert!(parse_args(&args(&format!("{a} f.pl"))).is_err(), "{a}");
        }
        assert_eq!(
            parse_args(&args("--max-memory=0 f.pl"))
                .unwrap()
                .max_memory_mib,
            0
        );
    }
}
