//! The JSON-lines server (scasp-engine.md §5.6). Protocol documentation: see below (WIP).

pub mod transport;
pub mod wire;
