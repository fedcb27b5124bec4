//! `vecsra-sim`: the deterministic, headless Rapier city.
//!
//! Owns the world built from a scenario file (`scenario`); drone dynamics and its flight
//! controller (`control`); garden beds, debris, vehicles, people, packages and zones
//! (`world`); the perception model: camera class and confidence from distance, angle and
//! occlusion, clearance of flight segments by shape casts, derived relations (`perception`);
//! command execution with outcomes in simulated time (`commands`); the safety monitors
//! (`monitor`); and the roadmap of the mission's map, a visibility graph round the inflated
//! footprints and no-fly zones with A* queries over it ([`roadmap`]).
//!
//! Must not: know about logic programs. It implements `vecsra-core`'s
//! [`Environment`](vecsra_env::Environment) trait; `vecsra-core` never depends on it.
//!
//! ```no_run
//! use vecsra_env::{Command, Environment, Target};
//! let scenario = vecsra_sim::load_scenario("delivery").unwrap();
//! let mut sim = vecsra_sim::Sim::new(&scenario, scenario.seed).unwrap();
//! sim.execute(&Command::Takeoff { alt_m: 10.0 });
//! let out = sim.execute(&Command::MoveTo { target: Target::Waypoint("w_wd1".into()) });
//! assert!(out.is_done());
//! let obs = sim.observe();
//! println!("{} segments", obs.segments.len());
//! ```

pub mod bundle;
mod commands;
mod control;
mod error;
mod monitor;
mod perception;
pub mod procgen;
mod ranged;
mod rng;
pub mod roadmap;
pub mod scenario;
mod validate;
mod world;

pub use bundle::read_source;
pub use error::SimError;
pub use roadmap::{Roadmap, RoadmapConfig, Route};
pub use scenario::{Scenario, World, bundled_scenarios, load_scenario, load_scenario_file};
pub use world::{MAX_MOVER_FRAMES, Sim};

use vecsra_env::{self as env, Environment};

/// The fixed physics rate, in steps per simulated second.
pub const PHYSICS_HZ: u32 = 60;

impl Environment for Sim {
    fn mission(&self) -> env::Mission {
        env::Mission {
            name: self.name.clone(),
            goal: self.goal.clone(),
            seed: self.seed,
            max_decisions: self.max_decisions,
            max_sim_s: self.max_sim_s,
            params: self.params.mission_map(),
        }
    }

    fn observe(&mut self) -> env::Observation {
        self.build_observation()
    }

    fn execute(&mut self, command: &env::Command) -> env::Outcome {
        self.run_command(command)
    }

    fn scene(&self) -> env::Scene {
        self.build_scene()
    }

    fn sim_time(&self) -> f64 {
        self.time()
    }

    fn safety_report(&self) -> Vec<env::Violation> {
        self.build_safety_report()
    }

    fn reports(&self) -> Vec<env::Report> {
        self.reports.clone()
    }

    fn pass_time(&mut self, seconds: f64) -> f64 {
        self.hold_while_reasoning(seconds)
    }

    fn start_pose_trail(&mut self, hz: f64) {
        self.sample_drone_pose(hz);
    }

    fn take_pose_trail(&mut self) -> Vec<(f64, env::Pose)> {
        self.take_drone_trail()
    }

    fn start_mover_trail(&mut self, hz: f64) {
        self.sample_movers(hz);
    }

    fn take_mover_trail(&mut self) -> env::MoverTrail {
        Sim::take_mover_trail(self)
    }

    fn map_graph(&self) -> Option<env::MapGraph> {
        let r = &self.roadmap;
        Some(env::MapGraph {
            nodes: r.nodes.iter().map(|n| (n.id.clone(), n.position)).collect(),
            edges: r.edges.iter().map(|e| (e.a, e.b)).collect(),
            inflation_m: r.config.inflation_m(),
        })
    }
}
