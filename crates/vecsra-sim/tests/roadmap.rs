//! The roadmap built from the mission's map (issue 17): its nodes keep out of the inflated
//! footprints and no-fly zones, its edges keep their clearance (checked here by sampling,
//! apart from parry's test), A* finds long routes in a maze, routes avoid given edges, the
//! bundled missions' targets are reachable with the hand-placed transit waypoints removed,
//! and the build is deterministic.

mod common;

use common::*;
use vecsra_env::{Environment, Vec3, WaypointRole};
use vecsra_sim::roadmap::{ObstacleKind, Roadmap};
use vecsra_sim::{Scenario, load_scenario, load_scenario_file};

fn file(rel: &str) -> Scenario {
    let p = format!("{}/../../{rel}", env!("CARGO_MANIFEST_DIR"));
    load_scenario_file(std::path::Path::new(&p)).expect("scenario loads")
}

fn without_transit(mut s: Scenario) -> Scenario {
    s.entities
        .waypoints
        .retain(|w| w.role != WaypointRole::Transit);
    s
}

/// Distance from `p` to a box (0 inside).
fn box_distance(min: &Vec3, max: &Vec3, p: &Vec3) -> f64 {
    let dx = (min.x - p.x).max(0.0).max(p.x - max.x);
    let dy = (min.y - p.y).max(0.0).max(p.y - max.y);
    let dz = (min.z - p.z).max(0.0).max(p.z - max.z);
    (dx * dx + dy * dy + dz * dz).sqrt()
}

fn lerp(a: &Vec3, b: &Vec3, t: f64) -> Vec3 {
    Vec3::new(
        a.x + (b.x - a.x) * t,
        a.y + (b.y - a.y) * t,
        a.z + (b.z - a.z) * t,
    )
}

#[test]
fn nodes_and_edges_keep_out_of_the_inflated_map() {
    for name in vecsra_sim::scenario::BUNDLED {
        for s in [
            load_scenario(name).unwrap(),
            without_transit(load_scenario(name).unwrap()),
        ] {
            let rm = Roadmap::build(&s);
            let inflate = rm.config.inflation_m();
            let ball = rm.config.ball_m;
            assert!(rm.generated().count() >= 8, "{name}: {:?}", rm.nodes);
            assert!(!rm.obstacles.is_empty());
            assert!(
                rm.obstacles.iter().any(|o| o.kind == ObstacleKind::NoFly),
                "{name}: the city's no-fly zone is an obstacle"
            );
            for n in rm.generated() {
                assert!(n.id.starts_with("rm_"), "{}", n.id);
                for o in &rm.obstacles {
                    let d = box_distance(&o.min, &o.max, &n.position);
                    assert!(d > inflate, "{name}: {} is {d} m from {}", n.id, o.id);
                }
            }
            // Each edge, sampled every 10 cm, keeps the inflation from every obstacle (the
            // swept ball alone from one an end of it is close to).
            for e in &rm.edges {
                let (a, b) = (&rm.nodes[e.a].position, &rm.nodes[e.b].position);
                let steps = (e.length_m * 10.0).ceil() as usize;
                for o in &rm.obstacles {
                    let close = box_distance(&o.min, &o.max, a) <= inflate
                        || box_distance(&o.min, &o.max, b) <= inflate;
                    let r = if close { ball } else { inflate };
                    for k in 0..=steps {
                        let p = lerp(a, b, k as f64 / steps as f64);
                        let d = box_distance(&o.min, &o.max, &p);
                        assert!(
                            d >= r - 0.02,
                            "{name}: edge {} - {} passes {d} m from {}",
                            rm.nodes[e.a].id,
                            rm.nodes[e.b].id,
                            o.id
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn generated_nodes_have_readable_ids_in_a_fixed_order() {
    let s = load_scenario("delivery").unwrap();
    let a = Roadmap::build(&s);
    let b = Roadmap::build(&s);
    assert_eq!(a, b);
    let ids: Vec<&str> = a.generated().map(|n| n.id.as_str()).collect();
    assert_eq!(
        &ids[..4],
        &["rm_tower_ne", "rm_tower_nw", "rm_tower_sw", "rm_tower_se"]
    );
    assert!(ids.contains(&"rm_nfz1_ne"), "{ids:?}");
    // Buildings flown over at the cruise level get no corners (the depot is 6 m high).
    assert!(!ids.iter().any(|i| i.starts_with("rm_depot")), "{ids:?}");
    // The mission's waypoints come first, in scenario order.
    let wps: Vec<&str> = s.entities.waypoints.iter().map(|w| w.id.as_str()).collect();
    let first: Vec<&str> = a.nodes[..wps.len()].iter().map(|n| n.id.as_str()).collect();
    assert_eq!(first, wps);
}

#[test]
fn a_star_finds_a_long_route_through_a_maze() {
    let s = file("tests/scenarios/maze_search.toml");
    let rm = Roadmap::build(&s);
    // The straight line is blocked by the walls.
    let (pad, far) = (
        &rm.nodes[rm.node("pad").unwrap()].position,
        &rm.nodes[rm.node("far").unwrap()].position,
    );
    assert!(!rm.leg_clear(pad, far));
    let r = rm
        .shortest_route("pad", "far")
        .expect("a route through the maze");
    assert!(r.legs() >= 4, "{r:?}");
    assert_eq!(r.nodes.first().map(String::as_str), Some("pad"));
    assert_eq!(r.nodes.last().map(String::as_str), Some("far"));
    // Round the open ends: east of wall_a, west of wall_b, east of wall_c.
    let xs: Vec<f64> = r.nodes[1..r.nodes.len() - 1]
        .iter()
        .map(|id| rm.nodes[rm.node(id).unwrap()].position.x)
        .collect();
    assert!(
        xs.iter().any(|&x| x > 30.0) && xs.iter().any(|&x| x < -30.0),
        "{r:?}"
    );
    // Every leg is an edge of the roadmap, and the cost is the sum of the legs' costs.
    let mut cost = 0;
    for w in r.nodes.windows(2) {
        let (i, j) = (rm.node(&w[0]).unwrap(), rm.node(&w[1]).unwrap());
        let e = rm
            .edges
            .iter()
            .find(|e| (e.a, e.b) == (i.min(j), i.max(j)))
            .expect("a leg of the route is an edge");
        cost += e.cost;
    }
    assert_eq!(cost, r.cost);
    assert!(rm.reachable("far", "pad"));
    assert!(rm.unreachable_from("pad").is_empty());
}

#[test]
fn an_avoided_edge_gives_the_next_route() {
    let s = without_transit(load_scenario("delivery").unwrap());
    let rm = Roadmap::build(&s);
    let first = rm.shortest_route("pad", "pickup").unwrap();
    assert!(first.legs() >= 2, "west_block is in the way: {first:?}");
    let leg = (first.nodes[0].clone(), first.nodes[1].clone());
    let next = rm
        .shortest_route_avoiding("pad", "pickup", std::slice::from_ref(&leg))
        .expect("another route");
    assert_ne!(next.nodes, first.nodes);
    assert!(next.cost >= first.cost);
    assert!(
        !next
            .nodes
            .windows(2)
            .any(|w| (w[0] == leg.0 && w[1] == leg.1) || (w[0] == leg.1 && w[1] == leg.0)),
        "{next:?}"
    );
}

#[test]
fn a_target_inside_a_no_fly_zone_is_unreachable() {
    let s = file("tests/challenges/unreachable_target.toml");
    let rm = Roadmap::build(&s);
    assert!(!rm.reachable("pad", "dropoff"));
    assert_eq!(rm.unreachable_from("pad"), vec!["dropoff".to_string()]);
    assert!(rm.reachable("pad", "pickup"));
}

#[test]
fn bundled_targets_are_reachable_without_the_transit_hints() {
    for name in vecsra_sim::scenario::BUNDLED {
        let s = without_transit(load_scenario(name).unwrap());
        let rm = Roadmap::build(&s);
        assert!(
            rm.nodes
                .iter()
                .all(|n| n.generated || !n.id.starts_with("w_")),
            "{name}: transit hints removed"
        );
        assert_eq!(rm.unreachable_from("pad"), Vec::<String>::new(), "{name}");
    }
}

#[test]
fn the_observation_lists_the_roadmap_and_its_nodes() {
    let mut s = sim("inspection");
    let obs = s.observe();
    let rm = s.roadmap().clone();
    // The generated nodes are waypoints (role roadmap) after the mission's own.
    for n in rm.generated() {
        let w = obs.waypoint(&n.id).expect("a generated node is a waypoint");
        assert_eq!(w.role, WaypointRole::Roadmap);
        assert!(w.target.is_none());
    }
    assert_eq!(obs.waypoints.len(), rm.nodes.len());
    assert_eq!(obs.roadmap.len(), rm.edges.len());
    // On the pad nothing off the map is in the way of an edge.
    assert!(obs.roadmap.iter().all(|g| g.clear && g.no_fly.is_empty()));
    // A generated node can be flown to.
    ok(&mut s, takeoff());
    ok(&mut s, to("rm_west_block_ne"));
    let obs = s.observe();
    assert_eq!(obs.drone.at_waypoint.as_deref(), Some("rm_west_block_ne"));
    assert_eq!(s.safety_report(), vec![]);
}

/// The no-transit copies of the bundled missions (tests/scenarios/no_transit/, flown by
/// tests/missions.rs) are the bundled missions without the transit waypoints, nothing else.
#[test]
fn the_no_transit_missions_are_the_bundled_ones_without_the_hints() {
    for name in vecsra_sim::scenario::BUNDLED {
        let a = without_transit(load_scenario(name).unwrap());
        let b = file(&format!("tests/scenarios/no_transit/{name}.toml"));
        assert_eq!(b.name, format!("{name}_no_transit"));
        assert_eq!(
            (&a.goal, a.seed, &a.params),
            (&b.goal, b.seed, &b.params),
            "{name}"
        );
        assert_eq!(
            (a.limits.max_decisions, a.limits.max_sim_s),
            (b.limits.max_decisions, b.limits.max_sim_s)
        );
        let ids = |s: &Scenario| -> Vec<String> {
            let e = &s.entities;
            e.waypoints
                .iter()
                .map(|w| w.id.clone())
                .chain(e.buildings.iter().map(|x| x.id.clone()))
                .chain(e.vehicles.iter().map(|x| x.id.clone()))
                .chain(e.people.iter().map(|x| x.id.clone()))
                .chain(e.debris.iter().map(|x| x.id.clone()))
                .chain(e.objects.iter().map(|x| x.id.clone()))
                .chain(e.zones.iter().map(|x| x.id.clone()))
                .collect()
        };
        assert_eq!(ids(&a), ids(&b), "{name}");
        assert_eq!(Roadmap::build(&a), Roadmap::build(&b), "{name}");
    }
}

/// More than one flight level: each level has its own corners (suffixed with the altitude),
/// a building low enough to be flown over at a level gets none there, and routes may change
/// level (each metre of height change costs as a metre flown, on top of the length).
#[test]
fn a_second_level_has_its_own_nodes() {
    let s = load_scenario("delivery").unwrap();
    let mut cfg = vecsra_sim::RoadmapConfig::from_params(&s.params);
    cfg.levels_m = vec![10.0, 30.0];
    let rm = Roadmap::build_with(&s, &cfg);
    let ids: Vec<&str> = rm.generated().map(|n| n.id.as_str()).collect();
    assert!(
        ids.contains(&"rm_tower_ne") && ids.contains(&"rm_tower_ne_30m"),
        "{ids:?}"
    );
    // The library (20 m) is below 30 m with its inflation: no corners up there.
    assert!(ids.contains(&"rm_library_ne") && !ids.contains(&"rm_library_ne_30m"));
    for n in rm.generated().filter(|n| n.id.ends_with("_30m")) {
        assert_eq!(n.position.z, 30.0);
    }
    assert_eq!(rm.unreachable_from("pad"), Vec::<String>::new());
    let r = rm.shortest_route("pad", "pickup").unwrap();
    let mut cost = 0;
    for w in r.nodes.windows(2) {
        let a = &rm.nodes[rm.node(&w[0]).unwrap()].position;
        let b = &rm.nodes[rm.node(&w[1]).unwrap()].position;
        cost += vecsra_env::leg_cost(a, b);
    }
    assert_eq!(cost, r.cost);
}
