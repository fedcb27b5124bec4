//! The JSON-lines server (scasp-engine.md §5.6). Protocol documentation: see below (WIP).

pub mod handler;
pub mod transport;
pub mod wire;

pub use handler::EngineService;

/// Serves the protocol on stdin/stdout until `shutdown` or the end of input.
pub fn serve_stdio() -> std::io::Result<()> {
    let input = std::io::BufReader::with_capacity(1 << 16, std::io::stdin());
    let mut svc = EngineService::new();
    transport::serve_with(&mut svc, input, std::io::stdout())
}
