//! The compiler: normalization, duals, odd loops, NMR check, code generation (scasp-engine.md §2).

pub mod code;
