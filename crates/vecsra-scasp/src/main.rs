//! The `vecsra-scasp` binary: the s(CASP) command line (docs/scasp-engine.md §5), which is
//! the library's [`vecsra_scasp::run_command_line`]; this file only picks the allocator.

use std::process::ExitCode;

// The solver, the answer encoder and the fact reader allocate many small objects per
// decision; with glibc's allocator a quarter of a decision went to its bookkeeping.
#[global_allocator]
static GLOBAL: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> ExitCode {
    vecsra_scasp::run_command_line()
}
