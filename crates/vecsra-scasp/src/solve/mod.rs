//! The solver (docs/scasp-engine.md §3): the machine and its parts.

pub mod builtins;
pub mod chs;
pub mod clp;
pub mod dcc;
pub mod facts;
pub mod findall;
pub mod forall;
pub mod machine;

pub use machine::{ForallAlgo, Limits, Machine, MachineOptions, Stop};
