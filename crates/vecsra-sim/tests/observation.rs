//! The observation and the scene: complete, serializable, and consistent with the world.

mod common;

use common::*;
use vecsra_env::{Environment, ObjectKind, Observation, Relation, Scene, WaypointRole};

#[test]
fn observation_lists_everything_the_kb_needs() {
    let mut s = sim("spraying");
    let obs = s.observe();
    assert_eq!(obs.drone.id, "drone");
    assert!(obs.drone.landed && obs.drone.holding.is_none());
    assert!(obs.drone.clearance_below_m < 0.05, "{:?}", obs.drone);
    // Every waypoint has a segment from the drone.
    for w in &obs.waypoints {
        assert!(
            obs.segments
                .iter()
                .any(|g| g.from == "drone" && g.to == w.id),
            "{}",
            w.id
        );
    }
    // The roadmap's edges: no longer than segment_max_m, each pair once, between waypoints.
    let max = s.mission().params["segment_max_m"];
    assert!(obs.segments.iter().all(|g| g.from == "drone"));
    assert!(obs.roadmap.iter().all(|g| g.length_m <= max + 1e-6));
    assert!(
        obs.roadmap
            .iter()
            .all(|g| obs.waypoint(&g.from).is_some() && obs.waypoint(&g.to).is_some())
    );
    let mut pairs: Vec<(&str, &str)> = obs
        .roadmap
        .iter()
        .map(|g| {
            (
                g.from.as_str().min(g.to.as_str()),
                g.from.as_str().max(g.to.as_str()),
            )
        })
        .collect();
    let n = pairs.len();
    pairs.sort();
    pairs.dedup();
    assert_eq!(pairs.len(), n);
    assert!(obs.segment("w_n", "w_garden").is_some());
    assert_eq!(
        obs.waypoint("bed1_ap").unwrap().role,
        WaypointRole::Approach
    );
    assert_eq!(
        obs.waypoint("bed1_ap").unwrap().target.as_deref(),
        Some("bed1")
    );
    assert_eq!(obs.waypoint("b1_e").unwrap().side.as_deref(), Some("e"));
    let kinds = |k: ObjectKind| obs.objects.iter().filter(|o| o.kind == k).count();
    assert_eq!(kinds(ObjectKind::Bed), 3);
    assert_eq!(kinds(ObjectKind::Truck), 1);
    assert_eq!(kinds(ObjectKind::Package), 1);
    assert_eq!(kinds(ObjectKind::Unknown), 1);
    // People and vehicles are not mission input: listed only while the sensor sees them.
    let range = s.mission().params["sensor_range_m"];
    for o in obs
        .objects
        .iter()
        .filter(|o| matches!(o.kind, ObjectKind::Person | ObjectKind::Vehicle))
    {
        assert!(o.seen && o.distance_m <= range, "{o:?}");
    }
    assert!(
        obs.object("car_loop").is_none(),
        "about 100 m away, beyond the range"
    );
    assert!(kinds(ObjectKind::Ground) == 0 && kinds(ObjectKind::Road) == 0);
    let b1 = obs.object("b1").unwrap();
    assert!((b1.top_z - 12.0).abs() < 1e-3);
    assert!(
        obs.relations
            .iter()
            .any(|r| matches!(r, Relation::Near { object, .. } if object == "helipad"))
    );
    let json = serde_json::to_string(&obs).unwrap();
    // serde_json parses floats to within one ulp (no `float_roundtrip`): compare the rest.
    let back: Observation = serde_json::from_str(&json).unwrap();
    assert_eq!(back.segments.len(), obs.segments.len());
    assert_eq!(back.relations, obs.relations);
    assert_eq!(back.waypoints, obs.waypoints);
    // Events are drained.
    ok(&mut s, takeoff());
    ok(&mut s, vecsra_env::Command::Land);
    assert!(!s.observe().events.is_empty());
    assert!(s.observe().events.is_empty());
}

#[test]
fn moving_things_move_and_the_scene_describes_the_world() {
    let mut s = sim("trespassers");
    let walker0 = s.observe().object("walker").unwrap().position;
    ok(&mut s, vecsra_env::Command::Hover { seconds: 5.0 });
    let obs = s.observe();
    let walker1 = obs.object("walker").unwrap().position;
    // Within 0.5 m: the perceived position carries the sensor's noise.
    assert!(
        (walker0.distance(&walker1) - 6.0).abs() < 0.5,
        "1.2 m/s for 5 s: {walker0:?} -> {walker1:?}"
    );
    assert!(obs.object("walker").unwrap().velocity.x.abs() > 1.0);
    let scene = s.scene();
    assert!(
        scene
            .entities
            .iter()
            .any(|e| e.kind == ObjectKind::Ground && e.id == "ground")
    );
    assert!(
        scene
            .entities
            .iter()
            .any(|e| e.kind == ObjectKind::Drone && e.id == "drone")
    );
    assert!(scene.entities.iter().any(|e| e.kind == ObjectKind::Road));
    for o in &obs.objects {
        assert!(scene.entities.iter().any(|e| e.id == o.id), "{}", o.id);
    }
    assert_eq!(scene.zones.len(), 2);
    let json = serde_json::to_string(&scene).unwrap();
    let back: Scene = serde_json::from_str(&json).unwrap();
    assert_eq!(back.entities.len(), scene.entities.len());
    assert_eq!(
        back.entities.iter().map(|e| &e.id).collect::<Vec<_>>(),
        scene.entities.iter().map(|e| &e.id).collect::<Vec<_>>()
    );
    let m = s.mission();
    assert_eq!(m.goal, "find_trespassers(ndz1)");
    assert_eq!(m.seed, 37);
}
