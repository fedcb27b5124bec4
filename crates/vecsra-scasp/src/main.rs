//! The `vecsra-scasp` binary: the s(CASP) command line (not built yet).

fn main() {
    eprintln!("vecsra-scasp: the engine is not implemented yet (see issue 3)");
    std::process::exit(1);
}
