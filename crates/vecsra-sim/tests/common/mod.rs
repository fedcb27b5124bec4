//! Shared helpers of the sim's integration tests (included with `mod common;`).
#![allow(dead_code)]

use vecsra_env::{Command, CommandResult, Environment, FailReason, Outcome, Target};
use vecsra_sim::{Sim, load_scenario};

/// A fresh world of a bundled scenario with its own seed.
pub fn sim(name: &str) -> Sim {
    let sc = load_scenario(name).expect("bundled scenario loads");
    Sim::new(&sc, sc.seed).expect("world builds")
}

/// Executes a command and asserts it is done.
pub fn ok(sim: &mut Sim, c: Command) -> Outcome {
    let o = sim.execute(&c);
    assert!(o.is_done(), "{c:?} failed: {o:?}");
    o
}

/// Executes a command and returns its failure reason (panics when it succeeds).
pub fn fails(sim: &mut Sim, c: Command) -> FailReason {
    let o = sim.execute(&c);
    match o.result {
        CommandResult::Failed(r) => r,
        CommandResult::Done => panic!("{c:?} unexpectedly succeeded: {o:?}"),
    }
}

/// `move_to` a waypoint.
pub fn to(w: &str) -> Command {
    Command::MoveTo {
        target: Target::Waypoint(w.into()),
    }
}

/// Takes off to 10 m.
pub fn takeoff() -> Command {
    Command::Takeoff { alt_m: 10.0 }
}

/// Flies a route of waypoints, asserting every leg is done.
pub fn route(sim: &mut Sim, wps: &[&str]) {
    for w in wps {
        ok(sim, to(w));
    }
}
