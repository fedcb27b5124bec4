//! `vecsra-eval`: what is done *with* missions rather than inside one, as library code that
//! the command line only calls (docs/architecture.md, `crates/vecsra-eval`):
//!
//! - [`eval`]: the paper's evaluation (the task table over seeds and engines, side by side,
//!   and the three labelled ablations) and the latency table of recorded decisions;
//! - [`mcap`]: the MCAP recording of a mission for Foxglove, and its reading back;
//! - [`sweep`]: one mission over many seeds in parallel, as JSON lines and a summary, with
//!   the shards of a cluster job merged back;
//! - [`benchmarks`]: the figures file, `docs/benchmarks.md`, measured in one run.
//!
//! The differential replay of decisions on several engines is
//! `vecsra_core::differential` (it needs no simulator).

pub mod benchmarks;
pub mod error;
pub mod eval;
pub mod mcap;
pub mod progress;
pub mod report;
pub mod sweep;

pub use error::{EvalError, Result};
