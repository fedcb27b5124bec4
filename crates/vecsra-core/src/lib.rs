//! `vecsra-core`: the agent's core.
//!
//! Owns knowledge-base loading, fact emission (typed, safely quoted), program slicing, the
//! `Reasoner` trait and its backends (the engine as a child process over pipes, an in-process
//! backend for benches), the decision loop, the memory of past events and the decision record.
//! It talks to the world only through an `Environment` trait over plain data types, which
//! `vecsra-sim` implements.
//!
//! Must not: depend on `vecsra-sim` (the dependency goes the other way) or know JSON wire
//! formats beyond the engine protocol it speaks.

//!
//! Entry points: [`kb::KnowledgeBase::load_dir`], [`agent::Agent::new`] with a
//! [`reasoner::Reasoner`] (usually [`reasoner::pipe::PipeReasoner`]), then
//! [`agent::Agent::run`] over an [`env::Environment`]; every decision arrives as a
//! [`record::DecisionRecord`] and the mission ends with a [`record::MissionReport`].

pub mod agent;
pub mod differential;
pub mod error;
pub mod facts;
pub mod kb;
pub mod memory;
pub mod reasoner;
pub mod record;
pub mod replay;
pub mod route;
pub mod slice;
pub mod whynot;

pub use error::CoreError;
/// The environment contract (the `vecsra-env` crate, which the simulator implements without
/// depending on this one).
pub use vecsra_env as env;
/// Bounded, precise reading of user text files (re-exported from `vecsra-env`).
pub use vecsra_env::textfile;

/// The query the agent asks each control cycle, as in the VECSR-A paper.
pub const DECISION_PREDICATE: &str = "choose_action";

#[cfg(test)]
mod tests {
    #[test]
    fn smoke_decision_predicate() {
        assert_eq!(super::DECISION_PREDICATE, "choose_action");
    }
}
