//! `vecsra-scasp`: an s(CASP)-compatible goal-directed answer set programming engine.
//!
//! Owns the s(CASP) language: reader, compiler (dual rules, NMR check), solver, justification
//! trees, printers, the JSON-lines server and the library API. The binary `vecsra-scasp`
//! offers the s(CASP) command line. The design is `docs/scasp-engine.md`; modules are
//! named after its pipeline stages (docs/scasp-engine.md §6.1): syntax → compile → solve → justify → output.
//!
//! # The facade
//!
//! Other crates see only this (docs/scasp-engine.md §6.7):
//!
//! - [`api`]: load a program ([`api::Engine::load_str`]), replace its dynamic facts
//!   ([`api::Program::replace_facts`]), query it with [`api::QueryLimits`] and read the
//!   [`api::Answer`]s: bindings, model, justification tree (text, typed, natural language).
//! - [`Status`]: how a query ended, the one status type of the library, the command line
//!   and the server (the protocol's, `vecsra_proto::Status`).
//! - [`syntax`]: the reader (`read_clauses`, `read_term`, `Term`, `Diagnostic`, ...) for
//!   tools that read s(CASP) text themselves.
//! - [`server`]: the JSON-lines server's entry points ([`server::serve`],
//!   [`server::serve_stdio`], [`server::tcp`]).
//! - [`run_command_line`]: the `vecsra-scasp` command line.
//!
//! Every other module is internal (`pub(crate)`); the crate's own integration tests use the
//! facade too, and the tests that need internals are unit tests (`internal_tests`). The
//! feature `bench-internals` makes the internal modules `pub` (hidden) for the benches
//! `facts` and `server` only (their `required-features`, docs/architecture.md); nothing else
//! enables it.
//!
//! ```
//! use vecsra_scasp::Status;
//! use vecsra_scasp::api::{Engine, QueryLimits, TreeMode};
//! let prog = Engine::default()
//!     .load_str("kb", "p(a). q(X) :- p(X), not r(X).", &[])
//!     .unwrap();
//! let mut answers = prog.session().query("q(X)", QueryLimits::default()).unwrap();
//! let a = answers.next().unwrap().unwrap();
//! assert_eq!(a.binding_text("X"), "a");
//! assert_eq!(a.tree(TreeMode::Mid).unwrap().text, "query");
//! assert!(answers.next().is_none());
//! assert_eq!(answers.status(), Some(Status::Complete));
//! ```
//!
//! Must not: know anything about drones, the simulator or the agent.

/// Declares modules that are internal to the crate: `pub(crate)`, or `pub` but hidden from
/// the docs with the `bench-internals` feature, which only the benches `facts` and `server`
/// enable (their `required-features`).
macro_rules! internal_mods {
    (#[$a:meta] $($m:ident),* $(,)?) => {$(
        #[$a]
        #[cfg(feature = "bench-internals")]
        #[doc(hidden)]
        pub mod $m;
        #[$a]
        #[cfg(not(feature = "bench-internals"))]
        pub(crate) mod $m;
    )*};
    ($($m:ident),* $(,)?) => {$(
        #[cfg(feature = "bench-internals")]
        #[doc(hidden)]
        pub mod $m;
        #[cfg(not(feature = "bench-internals"))]
        pub(crate) mod $m;
    )*};
}

pub mod api;
pub mod server;
pub mod syntax;

internal_mods!(
    arith,
    cli,
    command,
    compile,
    constraints,
    dynamic,
    error,
    justify,
    output,
    program,
    solve,
    stack,
    symbols,
    term,
);

pub use command::run_command_line;

/// How a query ended: the one status type of every way to drive the solver (the library
/// API's [`api::Answers::status`], the command line's exit path and the server's `status`
/// field), the protocol's own (`vecsra_proto::Status`, docs/protocol.md §3).
pub use vecsra_proto::Status;

/// The version of s(CASP) whose behaviour this engine reproduces.
pub const REFERENCE_VERSION: &str = "1.1.4";

#[cfg(test)]
mod internal_tests;

/// Helpers of the unit tests.
#[cfg(test)]
pub(crate) mod test_util {
    use std::path::PathBuf;

    /// `rel` in this crate's folder (the test data beside the sources).
    pub(crate) fn crate_path(rel: &str) -> PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
    }

    /// The `.pl` programs of `tests/conformance/SUB` (`""`: the top folder), sorted.
    pub(crate) fn conformance_programs(sub: &str) -> Vec<PathBuf> {
        let dir = crate_path("tests/conformance").join(sub);
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .expect("conformance folder")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "pl"))
            .collect();
        files.sort();
        files
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn smoke_reference_version_is_set() {
        assert_eq!(super::REFERENCE_VERSION, "1.1.4");
    }
}
