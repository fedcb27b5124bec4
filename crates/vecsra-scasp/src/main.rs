//! The `vecsra-scasp` binary: the s(CASP) command line (scasp-engine.md §5).
//!
//! Front end: options, reading, compiling, diagnostics and exit codes (§1.7, §5.5);
//! `--dump-rules` prints the compiled program. Solving and answer printing are done by the
//! library's solver and printers.

use std::io::Write;
use std::process::ExitCode;
use vecsra_scasp::cli::{self, CliOptions};
use vecsra_scasp::compile::dump_rules;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("{e:#}");
            ExitCode::from(1)
        }
    }
}

fn run(args: &[String]) -> anyhow::Result<ExitCode> {
    let opts: CliOptions = match cli::parse_args(args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{}", e.0);
            return Ok(ExitCode::from(1));
        }
    };
    if opts.help {
        print!("{}", cli::USAGE);
        return Ok(ExitCode::SUCCESS);
    }
    if opts.version {
        println!("vecsra-scasp {} (s(CASP) {} compatible)", env!("CARGO_PKG_VERSION"), vecsra_scasp::REFERENCE_VERSION);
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
    if let Some(target) = &opts.dump_rules {
        let text = dump_rules(&loaded.output);
        if target == "-" {
            print!("{text}");
        } else {
            std::fs::write(target, text)?;
        }
        return Ok(if loaded.failed { ExitCode::from(1) } else { ExitCode::SUCCESS });
    }
    if loaded.failed {
        return Ok(ExitCode::from(1));
    }
    if loaded.output.program.query.is_none() {
        eprintln!("ERROR: s(CASP): the program does not contain ?- Query.");
        return Ok(ExitCode::from(1));
    }
    eprintln!("ERROR: vecsra-scasp: solving is not wired into this binary yet (the compiled program is fine; use --dump-rules)");
    Ok(ExitCode::from(1))
}
