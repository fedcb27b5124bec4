//! The drone's route planner: A* over what the drone knows (docs/architecture.md, "A
//! decision, step by step", step 2).
//!
//! The graph is the observation's: its nodes are the waypoints (the mission's and the
//! roadmap's generated ones, see `vecsra_sim::roadmap`) plus the drone where it is; its
//! edges are the roadmap's edges that are clear now ([`Observation::roadmap`]) and the legs
//! from the drone that are clear and cross no no-fly zone ([`Observation::segments`]). The
//! memory's failed legs are avoided edges, exactly as `kb/nav.pl`'s `avoided/2` says: a leg
//! that collided, was refused as blocked or timed out is avoided in both directions; from
//! the drone, the target of a leg that failed from the waypoint it is at, and the target of
//! the move that just failed. Costs are [`env::leg_cost`] (length plus height change), the
//! heuristic [`env::cost_bound`].
//!
//! For each target (every waypoint of the mission: not the roadmap's own nodes) the planner
//! gives the first hop of its cheapest route, or that none exists; the fact emitter writes
//! them as `route_hop(T, H, Cost)` and `no_route(T)`, and the knowledge base keeps the last
//! word (`next_hop/3` still checks `flyable/2` for the hop). A landed drone plans from the
//! waypoint above it (where its take-off ends), so that a mission can be found infeasible
//! before it flies.

use pathfinding::prelude::astar;
use rustc_hash::FxHashMap;

use crate::env::{self, Id, Observation, WaypointRole};
use crate::memory::Memory;

/// The reasons that make a leg avoided (`kb/nav.pl`'s `leg_failure/1`).
pub const LEG_FAILURES: [&str; 3] = ["collision", "blocked", "timeout"];

/// The planned way to one target.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteHop {
    /// The target waypoint.
    pub target: Id,
    /// The cheapest route from the drone (its first node is the drone's id, or the
    /// waypoint a landed drone takes off to) to the target, both included; empty when no
    /// route leads there.
    pub route: Vec<Id>,
    /// Its cost, dm ([`env::leg_cost`] summed).
    pub cost: u64,
}

impl RouteHop {
    /// The first waypoint to fly to, when a route exists.
    pub fn hop(&self) -> Option<&Id> {
        self.route.get(1)
    }

    /// The number of legs (0 when there is no route).
    pub fn legs(&self) -> usize {
        self.route.len().saturating_sub(1)
    }
}

/// The graph of one decision.
#[derive(Debug)]
pub struct RouteGraph {
    ids: Vec<Id>,
    pos: Vec<env::Vec3>,
    adjacency: Vec<Vec<(usize, u64)>>,
    index: FxHashMap<Id, usize>,
    start: usize,
}

impl RouteGraph {
    /// The graph of an observation, without the legs the memory avoids.
    pub fn new(obs: &Observation, memory: &Memory) -> RouteGraph {
        let did = obs.drone.id.as_str();
        let mut ids: Vec<Id> = vec![obs.drone.id.clone()];
        let mut pos = vec![obs.drone.position];
        for w in &obs.waypoints {
            ids.push(w.id.clone());
            pos.push(w.position);
        }
        let mut index: FxHashMap<Id, usize> = FxHashMap::default();
        for (i, id) in ids.iter().enumerate().rev() {
            index.insert(id.clone(), i);
        }
        // Avoided legs, as unordered pairs of ids; `from_drone` are avoided from the drone.
        let mut avoided: Vec<(&str, &str)> = Vec::new();
        let mut from_drone: Vec<&str> = Vec::new();
        let at = obs.drone.at_waypoint.as_deref();
        for f in memory.failures() {
            let Some((a, b)) = &f.leg else { continue };
            if !LEG_FAILURES.contains(&f.reason) {
                continue;
            }
            avoided.push((a, b));
            if Some(a.as_str()) == at {
                from_drone.push(b);
            }
            if Some(b.as_str()) == at {
                from_drone.push(a);
            }
        }
        if let Some(f) = memory.last_failure()
            && LEG_FAILURES.contains(&f.reason)
            && let Some((_, b)) = &f.leg
        {
            from_drone.push(b);
        }
        let is_avoided = |a: &str, b: &str| {
            avoided
                .iter()
                .any(|&(x, y)| (x == a && y == b) || (x == b && y == a))
                || ((a == did && from_drone.contains(&b)) || (b == did && from_drone.contains(&a)))
        };
        let mut adjacency = vec![Vec::new(); ids.len()];
        let mut add = |a: &str, b: &str, both: bool| {
            let (Some(&i), Some(&j)) = (index.get(a), index.get(b)) else {
                return;
            };
            if i == j || is_avoided(a, b) {
                return;
            }
            let c = env::leg_cost(&pos[i], &pos[j]);
            adjacency[i].push((j, c));
            if both {
                adjacency[j].push((i, c));
            }
        };
        for s in &obs.segments {
            if s.from == did && s.clear && s.no_fly.is_empty() {
                add(did, &s.to, false);
            }
        }
        for s in &obs.roadmap {
            if s.clear && s.no_fly.is_empty() && s.from != did && s.to != did {
                add(&s.from, &s.to, true);
            }
        }
        // A landed drone plans from the waypoint its take-off climbs to (the nearest one
        // straight above it), when there is one.
        let mut start = 0;
        if obs.drone.landed {
            let p = &obs.drone.position;
            if let Some((i, _)) = obs
                .waypoints
                .iter()
                .enumerate()
                .filter(|(_, w)| w.position.horizontal_distance(p) <= 1.0 && w.position.z > p.z)
                .min_by(|a, b| a.1.position.z.total_cmp(&b.1.position.z))
            {
                start = i + 1;
            }
        }
        RouteGraph {
            ids,
            pos,
            adjacency,
            index,
            start,
        }
    }

    /// The id routes start at: the drone's, or the waypoint a landed drone takes off to.
    pub fn start(&self) -> &Id {
        &self.ids[self.start]
    }

    /// The cheapest route from the start to `target` by A* (ids, both ends included, and
    /// its cost), `None` when no route leads there.
    pub fn shortest_route(&self, target: &str) -> Option<(Vec<Id>, u64)> {
        let &t = self.index.get(target)?;
        let goal = self.pos[t];
        let (path, cost) = astar(
            &self.start,
            |&n| self.adjacency[n].iter().copied(),
            |&n| env::cost_bound(&self.pos[n], &goal),
            |&n| n == t,
        )?;
        Some((path.iter().map(|&i| self.ids[i].clone()).collect(), cost))
    }
}

/// The route to every target (the mission's waypoints, not the roadmap's generated nodes,
/// but the one the drone is at or starts from), in waypoint order.
pub fn plan_routes(obs: &Observation, memory: &Memory) -> Vec<RouteHop> {
    let g = RouteGraph::new(obs, memory);
    let at = obs.drone.at_waypoint.as_deref();
    obs.waypoints
        .iter()
        .filter(|w| w.role != WaypointRole::Roadmap)
        .filter(|w| Some(w.id.as_str()) != at && w.id != *g.start())
        .map(|w| match g.shortest_route(&w.id) {
            Some((route, cost)) => RouteHop {
                target: w.id.clone(),
                route,
                cost,
            },
            None => RouteHop {
                target: w.id.clone(),
                route: Vec::new(),
                cost: 0,
            },
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::*;

    fn wp(id: &str, x: f64, y: f64, role: WaypointRole) -> Waypoint {
        Waypoint {
            id: id.into(),
            position: Vec3::new(x, y, 10.0),
            role,
            target: None,
            side: None,
        }
    }

    fn seg(a: &str, b: &str, clear: bool) -> Segment {
        Segment {
            from: a.into(),
            to: b.into(),
            length_m: 0.0,
            clear,
            blocked_by: (!clear).then(|| "wall".to_string()),
            no_fly: vec![],
        }
    }

    /// The drone at (0, 0, 10); the target `t` at (0, 40) behind a wall; the way round by
    /// `m1` (west, shorter) or `m2` (east, longer).
    fn obs() -> Observation {
        Observation {
            time_s: 0.0,
            drone: DroneState {
                id: "drone".into(),
                position: Vec3::new(0.0, 0.0, 10.0),
                velocity: Vec3::default(),
                yaw_deg: 0.0,
                altitude_m: 10.0,
                clearance_below_m: 9.6,
                landed: false,
                holding: None,
                at_waypoint: None,
            },
            waypoints: vec![
                wp("t", 0.0, 40.0, WaypointRole::Search),
                wp("m1", -10.0, 20.0, WaypointRole::Roadmap),
                wp("m2", 15.0, 20.0, WaypointRole::Roadmap),
            ],
            objects: vec![],
            zones: vec![],
            segments: vec![
                seg("drone", "t", false),
                seg("drone", "m1", true),
                seg("drone", "m2", true),
            ],
            roadmap: vec![
                seg("t", "m1", true),
                seg("t", "m2", true),
                seg("m1", "m2", false),
            ],
            relations: vec![],
            events: vec![],
        }
    }

    fn failed_move(memory: &mut Memory, o: &Observation, to: &str) {
        memory.record(
            o,
            &Command::MoveTo {
                target: Target::Waypoint(to.into()),
            },
            &Outcome {
                duration_s: 0.0,
                result: CommandResult::Failed(FailReason::Blocked { by: "crane".into() }),
                photo: None,
            },
        );
    }

    #[test]
    fn the_first_hop_of_the_cheapest_route_and_replanning_round_a_failed_leg() {
        let o = obs();
        let mut memory = Memory::new();
        let r = plan_routes(&o, &memory);
        // Only the target is planned for (the roadmap's own nodes are not targets).
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].route, ["drone", "m1", "t"]);
        assert_eq!(r[0].hop().map(String::as_str), Some("m1"));
        assert_eq!(
            r[0].cost,
            leg_cost(&o.drone.position, &o.waypoints[1].position)
                + leg_cost(&o.waypoints[1].position, &o.waypoints[0].position)
        );
        // The move to m1 is refused: that leg is avoided, the next route goes by m2.
        failed_move(&mut memory, &o, "m1");
        let r = plan_routes(&o, &memory);
        assert_eq!(r[0].route, ["drone", "m2", "t"]);
        // And when m2's leg fails too, no route is left.
        failed_move(&mut memory, &o, "m2");
        let r = plan_routes(&o, &memory);
        assert!(r[0].route.is_empty() && r[0].hop().is_none(), "{r:?}");
    }

    #[test]
    fn a_failed_leg_between_waypoints_is_avoided_both_ways() {
        let mut o = obs();
        o.drone.at_waypoint = Some("m1".into());
        o.drone.position = o.waypoints[1].position;
        let mut memory = Memory::new();
        failed_move(&mut memory, &o, "t");
        // The drone is at m1 and the leg m1 -> t failed: from the drone (at m1) the leg to
        // t is avoided although it is clear, and the route goes by m2.
        o.segments = vec![seg("drone", "t", true), seg("drone", "m2", true)];
        let r = plan_routes(&o, &memory);
        assert_eq!(r[0].route, ["drone", "m2", "t"]);
        // Elsewhere, the roadmap's edge t - m1 stays avoided in both directions.
        o.drone.at_waypoint = None;
        o.drone.position = Vec3::new(0.0, 0.0, 10.0);
        o.segments = vec![seg("drone", "m1", true)];
        o.roadmap = vec![seg("m1", "t", true)];
        let r = plan_routes(&o, &memory);
        assert!(r[0].route.is_empty(), "{r:?}");
    }

    #[test]
    fn a_landed_drone_plans_from_the_waypoint_above_it() {
        let mut o = obs();
        o.waypoints.push(wp("pad", 0.0, 0.0, WaypointRole::Pad));
        o.drone.landed = true;
        o.drone.position = Vec3::new(0.0, 0.0, 0.4);
        o.segments = vec![];
        o.roadmap.push(seg("pad", "m1", true));
        let g = RouteGraph::new(&o, &Memory::new());
        assert_eq!(g.start(), "pad");
        let r = plan_routes(&o, &Memory::new());
        // The pad is where the plan starts, not a target.
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].route, ["pad", "m1", "t"]);
    }
}
