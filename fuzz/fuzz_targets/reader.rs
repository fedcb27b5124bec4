//! cargo-fuzz target: arbitrary bytes through the s(CASP) lexer, reader and (once a program
//! reads) the compiler; any panic is a bug (issue 3, docs/scasp-engine.md §7.3).
#![no_main]

use libfuzzer_sys::fuzz_target;
use vecsra_scasp::compile::{CompileOptions, compile, dump_rules};
use vecsra_scasp::program::{NoFiles, parse_program_with, parse_query};
use vecsra_scasp::syntax::lexer::Lexer;
use vecsra_scasp::syntax::{read_clauses, read_term};

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    let mut lexer = Lexer::new(&src);
    for _ in 0..=src.len() + 1 {
        match lexer.next_token() {
            Ok(Some(_)) => {}
            Ok(None) | Err(_) => break,
        }
    }
    let _ = read_clauses("fuzz.pl", &src);
    let _ = read_term("fuzz.pl", &src);
    let _ = parse_query("fuzz", &src);
    let (prog, _diags) = parse_program_with("fuzz.pl", &src, &NoFiles);
    let out = compile(&prog, &CompileOptions::default());
    let _ = dump_rules(&out);
});
