//! `vecsra-scasp`: an s(CASP)-compatible goal-directed answer set programming engine.
//!
//! Owns the s(CASP) language: reader, compiler (dual rules, NMR check), solver, justification
//! trees, printers, the JSON-lines server and the library API. The binary `vecsra-scasp`
//! offers the s(CASP) command line. The design is `docs/scasp-engine.md`; modules are
//! named after its pipeline stages (docs/scasp-engine.md §6.1): syntax → compile → solve → justify → output.
//!
//! Must not: know anything about drones, the simulator or the agent.

pub mod api;
pub mod arith;
pub mod cli;
pub mod compile;
pub mod constraints;
pub mod dynamic;
pub mod error;
pub mod justify;
pub mod output;
pub mod program;
pub mod server;
pub mod solve;
pub mod stack;
pub mod symbols;
pub mod syntax;
pub mod term;

/// The version of s(CASP) whose behaviour this engine reproduces.
pub const REFERENCE_VERSION: &str = "1.1.4";

#[cfg(test)]
mod tests {
    #[test]
    fn smoke_reference_version_is_set() {
        assert_eq!(super::REFERENCE_VERSION, "1.1.4");
    }
}
