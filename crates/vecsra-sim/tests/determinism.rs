//! Determinism: the same scenario and seed give a bit-identical trajectory, checked by a
//! digest against a committed golden constant (a change to the physics, the controller or the
//! perception model changes it on purpose: re-bless by updating `GOLDEN` and say why in the
//! commit).

mod common;

use common::*;
use vecsra_env::{Command, Environment};
use vecsra_sim::{Sim, load_scenario};

/// Digest of [`script`] on `delivery` with its own seed (7).
const GOLDEN: u64 = 0x02d7_c338_c239_d8a1;

fn script(s: &mut Sim) -> (u64, String) {
    let mut log = String::new();
    let cmds = [
        takeoff(),
        to("w_wd1"),
        to("pickup"),
        Command::Pickup {
            object: "package1".into(),
        },
        to("w_wd1"),
        to("w_wd2"),
        to("dropoff"),
        Command::Photo {
            object: "truck1".into(),
        },
        Command::Drop {
            object: "package1".into(),
        },
        to("w_wd2"),
        Command::Hover { seconds: 3.0 },
    ];
    for c in cmds {
        let o = s.execute(&c);
        log.push_str(&format!("{:?}\n", o));
    }
    log.push_str(&serde_json::to_string(&s.observe()).unwrap());
    (s.digest(), log)
}

#[test]
fn same_seed_same_digest_and_matches_golden() {
    let sc = load_scenario("delivery").unwrap();
    let (d1, log1) = script(&mut Sim::new(&sc, sc.seed).unwrap());
    let (d2, log2) = script(&mut Sim::new(&sc, sc.seed).unwrap());
    assert_eq!(d1, d2);
    assert_eq!(log1, log2, "observations and outcomes are identical too");
    assert_eq!(d1, GOLDEN, "trajectory digest changed: {d1:#018x}");
}

#[test]
fn another_seed_changes_the_photo_noise_only() {
    let sc = load_scenario("inspection").unwrap();
    let photo = |seed| {
        let mut s = Sim::new(&sc, seed).unwrap();
        ok(&mut s, takeoff());
        route(&mut s, &["w_e", "obj1_far"]);
        let p = ok(
            &mut s,
            Command::Photo {
                object: "obj1".into(),
            },
        )
        .photo
        .unwrap();
        (p.confidence, s.observe().drone.position)
    };
    let runs: Vec<_> = (0..4).map(photo).collect();
    assert!(
        runs.iter().all(|r| r.1 == runs[0].1),
        "flight is seed-independent"
    );
    assert!(
        runs.iter().any(|r| r.0 != runs[0].0),
        "noise depends on the seed: {runs:?}"
    );
}

/// Sampling every mover for a replay reads state only: the flight is bit-identical with it
/// on, and the samples are on the 20 Hz grid of simulated time with every mover in each.
#[test]
fn sampling_the_movers_changes_nothing() {
    let sc = load_scenario("delivery").unwrap();
    let mut s = Sim::new(&sc, sc.seed).unwrap();
    s.start_mover_trail(20.0);
    let (digest, _) = script(&mut s);
    assert_eq!(digest, GOLDEN, "sampling changed the flight");
    let trail = s.take_mover_trail();
    assert_eq!(trail.ids[0], "drone");
    for kind in ["car_loop", "truck1", "walker", "package1"] {
        assert!(
            trail.ids.iter().any(|i| i == kind),
            "{kind} in {:?}",
            trail.ids
        );
    }
    assert_eq!(trail.dropped, 0);
    let n = trail.frames.len();
    assert!((n as f64 - s.sim_time() * 20.0).abs() <= 1.0, "{n} frames");
    for (k, f) in trail.frames.iter().enumerate() {
        assert_eq!(f.time_s, (k + 1) as f64 * 3.0 / 60.0);
        assert_eq!(f.poses.len(), trail.ids.len());
    }
    assert!(s.take_mover_trail().frames.is_empty(), "a take drains");
}

/// Frames waiting between two takes are bounded: a long wait keeps the first
/// `MAX_MOVER_FRAMES` and counts the rest.
#[test]
fn the_mover_trail_is_bounded() {
    let sc = load_scenario("delivery").unwrap();
    let mut s = Sim::new(&sc, sc.seed).unwrap();
    s.start_mover_trail(20.0);
    let cap = vecsra_sim::MAX_MOVER_FRAMES;
    s.pass_time(cap as f64 / 20.0 + 10.0);
    let trail = s.take_mover_trail();
    assert_eq!(trail.frames.len(), cap);
    assert_eq!(trail.dropped, 200);
    s.pass_time(1.0);
    let trail = s.take_mover_trail();
    assert_eq!((trail.frames.len(), trail.dropped), (20, 0));
}
