//! Honest time (issue 16, item 6): with `--reasoning-latency 1300` (the paper's engine took
//! 1.24-1.32 s per action), every decision costs 1.3 s of simulated time before its action.
//! The people and vehicles of the world move on while the drone waits on its answer, the
//! drone hovers in place meanwhile, and the safety monitors still find nothing.
//!
//! The real agent flies the bundled `trespassers` mission (a car that drives into the
//! no-driving zone, a walker, a jogger and a looping car) in the real sim, reasoning with
//! the bundled engine in process; a pass-through environment watches every wait.

use std::time::Duration;

use vecsra_core::agent::{Agent, AgentConfig, ReasoningLatency};
use vecsra_core::env::{
    Command, Environment, Mission, Observation, Outcome, Report, Scene, Vec3, Violation,
};
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::inproc::InProcReasoner;
use vecsra_core::record::EndReason;

/// One wait on the reasoner: the drone and every mover before and after it.
struct Wait {
    asked_s: f64,
    passed_s: f64,
    landed: bool,
    drone: (Vec3, Vec3),
    movers: Vec<(String, Vec3, Vec3)>,
}

/// Passes everything through to the sim and records each `pass_time`.
struct Watch<'e> {
    inner: &'e mut dyn Environment,
    waits: Vec<Wait>,
}

const MOVERS: [&str; 4] = ["car_intruder", "car_loop", "walker", "jogger"];

fn positions(scene: &Scene) -> Vec<(String, Vec3)> {
    MOVERS
        .iter()
        .map(|id| {
            let e = scene
                .entities
                .iter()
                .find(|e| e.id == *id)
                .unwrap_or_else(|| panic!("{id} is in the scene"));
            (id.to_string(), e.pose.position)
        })
        .collect()
}

impl Environment for Watch<'_> {
    fn mission(&self) -> Mission {
        self.inner.mission()
    }
    fn observe(&mut self) -> Observation {
        self.inner.observe()
    }
    fn execute(&mut self, command: &Command) -> Outcome {
        self.inner.execute(command)
    }
    fn scene(&self) -> Scene {
        self.inner.scene()
    }
    fn sim_time(&self) -> f64 {
        self.inner.sim_time()
    }
    fn safety_report(&self) -> Vec<Violation> {
        self.inner.safety_report()
    }
    fn reports(&self) -> Vec<Report> {
        self.inner.reports()
    }
    fn pass_time(&mut self, seconds: f64) -> f64 {
        let before = self.inner.scene();
        let passed_s = self.inner.pass_time(seconds);
        let after = self.inner.scene();
        self.waits.push(Wait {
            asked_s: seconds,
            passed_s,
            landed: before.drone.landed,
            drone: (before.drone.position, after.drone.position),
            movers: positions(&before)
                .into_iter()
                .zip(positions(&after))
                .map(|((id, a), (_, b))| (id, a, b))
                .collect(),
        });
        passed_s
    }
}

#[test]
fn with_1300_ms_per_decision_the_world_moves_while_the_drone_hovers_safely() {
    let scenario = vecsra_sim::load_scenario("trespassers").unwrap();
    let mut sim = vecsra_sim::Sim::new(&scenario, scenario.seed).unwrap();
    let kb = KnowledgeBase::bundled().unwrap();
    let mut reasoner = InProcReasoner::new();
    let config = AgentConfig {
        reasoning_latency: ReasoningLatency::Fixed(Duration::from_millis(1300)),
        ..AgentConfig::default()
    };
    let mut agent = Agent::new(&mut reasoner, &kb, config).unwrap();
    let mut watch = Watch {
        inner: &mut sim,
        waits: Vec::new(),
    };
    let report = agent.run(&mut watch, &mut ()).unwrap();
    let waits = watch.waits;

    assert_eq!(report.end, EndReason::Complete, "{report:?}");
    assert_eq!(report.violations, vec![], "the monitors hold");
    assert!(report.success);
    assert!(
        report
            .reports
            .iter()
            .any(|r| r.finding.contains("car_intruder")),
        "{:?}",
        report.reports
    );
    // One wait per decision, each exactly 78 physics steps.
    assert_eq!(waits.len() as u32, report.decisions);
    for w in &waits {
        assert_eq!(w.asked_s, 1.3);
        assert!((w.passed_s - 1.3).abs() < 1e-9, "{}", w.passed_s);
    }
    // The drone hovers in place (or stays landed) while it waits.
    let airborne: Vec<&Wait> = waits.iter().filter(|w| !w.landed).collect();
    assert!(airborne.len() >= 5, "{} airborne waits", airborne.len());
    for w in &waits {
        let drift = w.drone.0.distance(&w.drone.1);
        assert!(drift < 0.05, "the drone drifted {drift} m while waiting");
    }
    // Every mover covers ground during some wait; the intruder drives into the zone while
    // the drone waits on answers.
    for id in MOVERS {
        let most = waits
            .iter()
            .flat_map(|w| w.movers.iter().filter(|m| m.0 == id))
            .map(|m| m.1.distance(&m.2))
            .fold(0.0, f64::max);
        assert!(most > 1.0, "{id} moved at most {most} m during a wait");
    }
    // The waits are mission time: at least 1.3 s per decision on top of the actions.
    assert!(report.sim_time_s >= 1.3 * f64::from(report.decisions));
}
