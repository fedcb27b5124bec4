//! `vecsra-cli engine --server`: the bundled s(CASP) engine served over stdin/stdout with the
//! JSON-lines protocol of docs/scasp-engine.md §5.6, by the engine crate's own server
//! (`vecsra_scasp::server::serve_stdio`). The agent's default reasoner re-executes this
//! binary with these arguments (`vecsra_core::reasoner::pipe::EngineCommand::cli_binary`).

use anyhow::Context as _;

/// Stack of the serving thread, as `vecsra-scasp` uses: reading and printing walk terms
/// recursively; only touched pages are committed.
const STACK_BYTES: usize = 1 << 30;

/// Serves the engine protocol on stdin/stdout until `shutdown` or the end of input.
pub fn serve() -> anyhow::Result<()> {
    let worker = std::thread::Builder::new()
        .name("scasp-server".into())
        .stack_size(STACK_BYTES)
        .spawn(vecsra_scasp::server::serve_stdio)
        .context("cannot start the engine thread")?;
    match worker.join() {
        Ok(r) => r.context("engine server"),
        Err(_) => anyhow::bail!("the engine server panicked"),
    }
}
