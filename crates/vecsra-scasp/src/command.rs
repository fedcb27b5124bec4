//! The s(CASP) command line (docs/scasp-engine.md §5), which the `vecsra-scasp` binary runs.
//!
//! Front end: options, reading, compiling, diagnostics and exit codes (docs/scasp-engine.md §1.7, §5.5);
//! `--dump-rules` prints the compiled program. Solving and answer printing are done by the
//! library's solver and printers.

use crate::cli::{self, CliOptions};
use crate::compile::dump_rules;
use crate::output::{self, RunOptions};
use crate::solve::{ForallAlgo, Limits};
use anyhow::Context;
use std::io::Write;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Duration;

/// Stack of the worker thread. The recursive walks over terms grow their stack on the heap
/// when it runs low (`crate::stack`), so this only sets where they start doing so.
/// Only touched pages are committed.
const STACK_BYTES: usize = 1 << 30;

/// Runs the s(CASP) command line on the process's arguments (`vecsra-scasp --help`) on a
/// worker thread with a large stack, and returns its exit status (0, 1 for an error or a
/// resource limit, 2 for a bad command line).
pub fn run_command_line() -> ExitCode {
    crate::server::no_transparent_huge_pages();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let worker = std::thread::Builder::new()
        .name("scasp".into())
        .stack_size(STACK_BYTES)
        .spawn(move || run(&args));
    let result = match worker {
        Ok(h) => h.join().unwrap_or_else(|_| {
            Err(anyhow::anyhow!(
                "ERROR: vecsra-scasp: internal error (worker panicked)"
            ))
        }),
        Err(e) => Err(anyhow::anyhow!(
            "ERROR: vecsra-scasp: cannot start the worker thread: {e}"
        )),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("{e:#}");
            ExitCode::from(1)
        }
    }
}

fn run(args: &[String]) -> anyhow::Result<ExitCode> {
    // the server's own flags first (`server::limits`), the command line's after
    let mut args = args.to_vec();
    let server_flags = match crate::server::limits::take_flags(&mut args) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("{e}");
            return Ok(ExitCode::from(1));
        }
    };
    let opts: CliOptions = match cli::parse_args(&args) {
        Ok(o) => o,
        Err(e) => {
            // a bad command line is a usage error: status 2, the message names the option
            eprintln!("{}", e.0);
            return Ok(ExitCode::from(2));
        }
    };
    if opts.help {
        print!("{}\n{}", cli::USAGE, crate::server::limits::USAGE);
        return Ok(ExitCode::SUCCESS);
    }
    if opts.version {
        println!(
            "vecsra-scasp {} (s(CASP) {} compatible)",
            env!("CARGO_PKG_VERSION"),
            crate::REFERENCE_VERSION
        );
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(addr) = &opts.listen {
        // The same protocol over TCP, one session per connection (issue 9; server::tcp).
        return listen(addr, &opts, &server_flags);
    }
    if opts.server {
        // JSON-lines protocol on stdin/stdout (docs/scasp-engine.md §5.6; owned by the server module)
        crate::server::serve_stdio_with(&server_flags)?;
        return Ok(ExitCode::SUCCESS);
    }
    if opts.files.is_empty() {
        eprintln!("ERROR: s(CASP): no input files (-h for help)");
        return Ok(ExitCode::from(1));
    }
    let loaded = match cli::load(&opts) {
        Ok(l) => l,
        Err(msg) => {
            eprintln!("{msg}");
            return Ok(ExitCode::from(1));
        }
    };
    let stderr = std::io::stderr();
    {
        let mut e = stderr.lock();
        for d in &loaded.diagnostics {
            writeln!(e, "{}", d.render())?;
        }
    }
    if opts.stats {
        let p = &loaded.output.program;
        eprintln!(
            "% stats: read {:.3} ms, compile {:.3} ms, {} predicates, {} clauses",
            loaded.read_ms,
            loaded.compile_ms,
            p.preds.len(),
            p.clauses.len()
        );
    }
    if let Some(target) = &opts.dump_rules {
        let text = dump_rules(&loaded.output);
        if target == "-" {
            print!("{text}");
        } else {
            std::fs::write(target, text)?;
        }
        return Ok(if loaded.failed || loaded.soft_error {
            ExitCode::from(1)
        } else {
            ExitCode::SUCCESS
        });
    }
    if loaded.failed {
        return Ok(ExitCode::from(1));
    }
    let Some(query) = loaded.output.program.query.clone() else {
        eprintln!("ERROR: s(CASP): the program does not contain ?- Query.");
        return Ok(ExitCode::from(1));
    };
    let soft_error = loaded.soft_error;
    let prog = Arc::new(loaded.output.program);
    let ro = run_options(&opts);
    let stdout = std::io::stdout();
    // `--json=FILE` writes the JSON document to FILE (`-` is stdout)
    let mut out: Box<dyn Write> = match opts.json.as_deref() {
        Some(path) if path != "-" => Box::new(std::io::BufWriter::new(
            std::fs::File::create(path)
                .with_context(|| format!("ERROR: s(CASP): cannot write {path}"))?,
        )),
        _ => Box::new(std::io::BufWriter::new(stdout.lock())),
    };
    let mut err = stderr.lock();
    let code = output::run_query(prog, Arc::new(query), &ro, &mut out, &mut err)?;
    out.flush()?;
    let code = if soft_error && code == 0 { 1 } else { code };
    Ok(ExitCode::from(code.clamp(0, 255) as u8))
}

/// `--listen ADDR:PORT`: binds, prints `listening on ADDR` on stderr, serves forever.
fn listen(
    addr: &str,
    o: &CliOptions,
    flags: &crate::server::ServerFlags,
) -> anyhow::Result<ExitCode> {
    use crate::server::tcp::{TcpOptions, TcpServer, Token};
    let mut t = TcpOptions::new(addr);
    t.memory = flags.memory();
    if let Some(q) = flags.queue {
        t.max_queue = q;
    }
    if let Some(f) = &o.token_file {
        t.token = Some(Token::from_file(std::path::Path::new(f))?);
    }
    // the ranges are checked by `cli::parse_args` (each at least 1)
    if let Some(n) = o.max_line_bytes {
        t.max_line_bytes = n;
    }
    if let Some(n) = o.max_program_bytes {
        t.max_program_bytes = n;
    }
    if let Some(n) = o.idle_timeout_ms {
        t.idle_timeout = Duration::from_millis(n);
    }
    if let Some(n) = o.max_connections {
        t.max_connections = n;
    }
    let server = TcpServer::bind(t).map_err(|e| anyhow::anyhow!("ERROR: {e}"))?;
    eprintln!("vecsra-scasp: listening on {}", server.local_addr());
    server.run()?;
    Ok(ExitCode::SUCCESS)
}

/// Bytes counted per term node a `findall/3` collects, for `--max-memory` (an owned term
/// node with its share of the argument vector).
const FINDALL_NODE_BYTES: u64 = 64;

/// The solver/printer options of the command line.
fn run_options(o: &CliOptions) -> RunOptions {
    // `--max-memory`: the heap cells, the big numbers and each findall's terms, each
    // bounded by the same number of bytes (docs/reliability.md, engine limits)
    let mem = (o.max_memory_mib > 0).then(|| o.max_memory_mib.saturating_mul(1 << 20));
    let limits = Limits {
        max_steps: o.max_steps,
        deadline: o.timeout.and_then(cli::deadline_after),
        max_depth: (o.max_depth > 0).then_some(o.max_depth),
        max_cells: mem
            .map(|b| (b / std::mem::size_of::<crate::term::Cell>() as u64) as usize),
        ..Limits::default()
    };
    RunOptions {
        // without -sN the oracle shows one answer and asks for more on stdin
        max_answers: o.answers.unwrap_or(1) as usize,
        tree: o.tree.then_some(o.tree_mode),
        json: o.json.is_some(),
        human: o.human,
        width: o.width,
        forall: match o.forall {
            cli::ForallAlgo::All => ForallAlgo::All,
            cli::ForallAlgo::Prev => ForallAlgo::Prev,
        },
        limits,
        no_probes: o.no_probes,
        dcc: o.dcc,
        max_int_bits: if o.max_int_bits == 0 {
            u64::MAX
        } else {
            o.max_int_bits
        },
        max_num_bits: mem.map_or(u64::MAX, |b| b.saturating_mul(8)),
        max_findall_nodes: mem.map_or(usize::MAX, |b| (b / FINDALL_NODE_BYTES) as usize),
    }
}
