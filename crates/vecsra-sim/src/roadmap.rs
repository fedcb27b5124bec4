//! The roadmap: a visibility graph built from the mission-given map, for route planning.
//!
//! A real drone is given the map of its mission: the building footprints (with their
//! heights), the garden beds and the no-fly zones. [`Roadmap::build`] turns it into a graph:
//!
//! - **Obstacles.** Every building and bed is a box from the ground to its height; every
//!   no-fly zone a prism from the ground to its ceiling. Each is inflated by the drone's
//!   swept ball (its radius plus the segment margin, exactly what the simulator's own check
//!   of a move sweeps) plus a safety clearance ([`RoadmapConfig::clearance_m`]), as a parry3d
//!   [`RoundShape`] of the box: the Minkowski sum of the box and a ball.
//! - **Nodes.** The mission's waypoints, in scenario order (hand-placed `transit` waypoints
//!   are hints: used when present, never needed), then the generated nodes: at each flight
//!   level ([`RoadmapConfig::levels_m`]), the four corners of every building that reaches up
//!   to the level and of every no-fly zone, just outside the inflated shape. A generated node
//!   is named `rm_<obstacle>_<corner>` (`rm_tower_ne`; `rm_tower_ne_25m` at a second level of
//!   25 m), in a fixed order (levels, then obstacles in scenario order, then `ne`, `nw`, `sw`,
//!   `se`); one inside another inflated obstacle, off the ground or within a metre of an
//!   earlier node is dropped.
//! - **Edges.** Every pair of nodes at most `segment_max_m` apart whose straight leg (a
//!   parry3d [`Segment`]) meets no inflated obstacle. A waypoint the mission placed within an
//!   obstacle's safety clearance (a low approach point above a bed) is allowed its own legs
//!   against that obstacle inflated by the swept ball alone, so the simulator's check of the
//!   move agrees.
//!
//! The graph is static: it knows the map, not what the drone will meet (a vehicle, a person,
//! an obstacle off the map). The simulator lists its edges in every observation with their
//! clearance against what the drone sees then, and the agent plans over that
//! (`vecsra_core::route`). [`Roadmap::shortest_route`] and [`Roadmap::reachable`] answer
//! the same question over the map alone, without flying: for a world generator that must
//! check a layout can be flown.

use parry3d::math::{Pose, Vector};
use parry3d::query;
use parry3d::shape::{Cuboid, RoundShape, Segment};
use pathfinding::prelude::astar;
use vecsra_env::{self as env, Vec3, WaypointRole, ZoneKind};

use crate::scenario::{Params, Scenario};

/// How the roadmap is built.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadmapConfig {
    /// The radius of the drone's swept ball: its radius plus the segment margin, m.
    pub ball_m: f64,
    /// The safety clearance kept from every obstacle beyond the swept ball, m.
    pub clearance_m: f64,
    /// The altitudes of the generated nodes, m (the first is the cruise altitude).
    pub levels_m: Vec<f64>,
    /// The longest edge, m.
    pub max_edge_m: f64,
}

impl RoadmapConfig {
    /// The default for a world's parameters: the swept ball of `drone_radius_m +
    /// segment_margin_m`, a clearance of 1 m, one level at `cruise_alt_m`, edges up to
    /// `segment_max_m`.
    pub fn from_params(p: &Params) -> RoadmapConfig {
        RoadmapConfig {
            ball_m: p.drone_radius_m + p.segment_margin_m,
            clearance_m: 1.0,
            levels_m: vec![p.cruise_alt_m],
            max_edge_m: p.segment_max_m,
        }
    }

    /// The inflation of an obstacle: the swept ball plus the clearance.
    pub fn inflation_m(&self) -> f64 {
        self.ball_m + self.clearance_m
    }
}

/// What an obstacle of the map is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ObstacleKind {
    /// A building or a garden bed: solid, from the ground to its height.
    Solid,
    /// A no-fly zone: from the ground to its ceiling.
    NoFly,
}

/// One obstacle of the map, an axis-aligned box.
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    /// The building, bed or zone id.
    pub id: String,
    /// Solid or no-fly.
    pub kind: ObstacleKind,
    /// South-west bottom corner (x, y, 0).
    pub min: Vec3,
    /// North-east top corner.
    pub max: Vec3,
}

impl Obstacle {
    fn centre(&self) -> Vector {
        Vector::new(
            ((self.min.x + self.max.x) / 2.0) as f32,
            ((self.min.y + self.max.y) / 2.0) as f32,
            ((self.min.z + self.max.z) / 2.0) as f32,
        )
    }

    fn half(&self) -> Vector {
        Vector::new(
            ((self.max.x - self.min.x) / 2.0).max(0.0) as f32,
            ((self.max.y - self.min.y) / 2.0).max(0.0) as f32,
            ((self.max.z - self.min.z) / 2.0).max(0.0) as f32,
        )
    }

    /// Distance from `p` to the box (0 inside).
    pub fn distance_to(&self, p: &Vec3) -> f64 {
        let dx = (self.min.x - p.x).max(0.0).max(p.x - self.max.x);
        let dy = (self.min.y - p.y).max(0.0).max(p.y - self.max.y);
        let dz = (self.min.z - p.z).max(0.0).max(p.z - self.max.z);
        (dx * dx + dy * dy + dz * dz).sqrt()
    }

    /// Whether the straight leg from `a` to `b` meets the box inflated by `r` (the box
    /// rounded by a ball of radius `r`).
    pub fn blocks(&self, a: &Vec3, b: &Vec3, r: f64) -> bool {
        // The leg's bounding box misses the grown box's: no need to ask parry.
        let r = r.max(0.0);
        if a.x.max(b.x) < self.min.x - r
            || a.x.min(b.x) > self.max.x + r
            || a.y.max(b.y) < self.min.y - r
            || a.y.min(b.y) > self.max.y + r
            || a.z.max(b.z) < self.min.z - r
            || a.z.min(b.z) > self.max.z + r
        {
            return false;
        }
        let shape = RoundShape {
            inner_shape: Cuboid::new(self.half()),
            border_radius: r as f32,
        };
        let seg = Segment::new(to_v(a), to_v(b));
        match query::intersection_test(
            &Pose::IDENTITY,
            &seg,
            &Pose::from_translation(self.centre()),
            &shape,
        ) {
            Ok(hit) => hit.intersecting,
            // Every shape here is a support map: parry answers; were it not to, be safe.
            Err(_) => true,
        }
    }
}

fn to_v(p: &Vec3) -> Vector {
    Vector::new(p.x as f32, p.y as f32, p.z as f32)
}

/// A node of the roadmap.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadmapNode {
    /// A waypoint id, or a generated `rm_...` id.
    pub id: String,
    /// Where it is.
    pub position: Vec3,
    /// True for a generated node (not a waypoint of the mission).
    pub generated: bool,
}

/// An edge of the roadmap: a straight leg clear of the map's inflated obstacles.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadmapEdge {
    /// One end (a node index, the smaller one).
    pub a: usize,
    /// The other end.
    pub b: usize,
    /// Its length, m.
    pub length_m: f64,
    /// Its cost ([`env::leg_cost`]), dm.
    pub cost: u64,
}

/// A route over the roadmap.
#[derive(Clone, Debug, PartialEq)]
pub struct Route {
    /// The node ids from the start to the end, both included.
    pub nodes: Vec<String>,
    /// Its cost, dm ([`env::leg_cost`] summed over its legs).
    pub cost: u64,
    /// Its length, m.
    pub length_m: f64,
}

impl Route {
    /// The number of legs.
    pub fn legs(&self) -> usize {
        self.nodes.len().saturating_sub(1)
    }
}

/// The roadmap of a scenario (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Roadmap {
    /// The configuration it was built with.
    pub config: RoadmapConfig,
    /// The map's obstacles, in scenario order (buildings, beds, then no-fly zones).
    pub obstacles: Vec<Obstacle>,
    /// The nodes: the mission's waypoints in scenario order, then the generated nodes.
    pub nodes: Vec<RoadmapNode>,
    /// The edges, by `(a, b)` with `a < b`, in that order.
    pub edges: Vec<RoadmapEdge>,
    adjacency: Vec<Vec<(usize, u64)>>,
}

impl Roadmap {
    /// Builds the roadmap of a scenario with [`RoadmapConfig::from_params`].
    pub fn build(scenario: &Scenario) -> Roadmap {
        Roadmap::build_with(scenario, &RoadmapConfig::from_params(&scenario.params))
    }

    /// Builds the roadmap of a scenario with a given configuration.
    pub fn build_with(scenario: &Scenario, config: &RoadmapConfig) -> Roadmap {
        let e = &scenario.entities;
        let mut obstacles = Vec::new();
        // Buildings and beds: solid boxes from the ground to their height.
        let solid = |id: &str, c: [f64; 2], size: [f64; 2], height: f64| Obstacle {
            id: id.to_string(),
            kind: ObstacleKind::Solid,
            min: Vec3::new(c[0] - size[0] / 2.0, c[1] - size[1] / 2.0, 0.0),
            max: Vec3::new(c[0] + size[0] / 2.0, c[1] + size[1] / 2.0, height),
        };
        for b in &e.buildings {
            obstacles.push(solid(&b.id, b.center.value, b.size, b.height.value));
        }
        for b in &e.beds {
            obstacles.push(solid(&b.id, b.center.value, b.size, b.height));
        }
        for z in e.zones.iter().filter(|z| z.kind == ZoneKind::NoFly) {
            obstacles.push(Obstacle {
                id: z.id.clone(),
                kind: ObstacleKind::NoFly,
                min: Vec3::new(z.min[0], z.min[1], 0.0),
                max: Vec3::new(z.max[0], z.max[1], z.ceiling_m),
            });
        }

        let mut nodes: Vec<RoadmapNode> = e
            .waypoints
            .iter()
            .map(|w| RoadmapNode {
                id: w.id.clone(),
                position: Vec3::new(w.pos[0], w.pos[1], w.pos[2]),
                generated: false,
            })
            .collect();
        let mut taken: std::collections::HashSet<String> = scenario_ids(scenario);
        let inflate = config.inflation_m();
        // Generated nodes sit this far outside each face of the box (so a leg between two
        // corners of the same side keeps a metre beyond the inflation).
        let offset = inflate + 1.0;
        let (gx, gy) = (scenario.ground_size[0] / 2.0, scenario.ground_size[1] / 2.0);
        for (li, &level) in config.levels_m.iter().enumerate() {
            if !level.is_finite() || level <= config.ball_m {
                continue;
            }
            for o in &obstacles {
                // A building below the level (with its inflation) is flown over there.
                if o.kind == ObstacleKind::Solid && o.max.z + inflate < level {
                    continue;
                }
                let corners = [
                    ("ne", o.max.x + offset, o.max.y + offset),
                    ("nw", o.min.x - offset, o.max.y + offset),
                    ("sw", o.min.x - offset, o.min.y - offset),
                    ("se", o.max.x + offset, o.min.y - offset),
                ];
                for (name, x, y) in corners {
                    let p = Vec3::new(x, y, level);
                    if x.abs() > gx || y.abs() > gy {
                        continue;
                    }
                    if obstacles.iter().any(|q| q.distance_to(&p) <= inflate) {
                        continue;
                    }
                    if nodes.iter().any(|n| n.position.distance(&p) < 1.0) {
                        continue;
                    }
                    let base = if li == 0 {
                        format!("rm_{}_{name}", o.id)
                    } else {
                        format!("rm_{}_{name}_{}m", o.id, level.round() as i64)
                    };
                    let mut id = base.clone();
                    let mut k = 2;
                    while taken.contains(&id) {
                        id = format!("{base}_{k}");
                        k += 1;
                    }
                    taken.insert(id.clone());
                    nodes.push(RoadmapNode {
                        id,
                        position: p,
                        generated: true,
                    });
                }
            }
        }

        let mut edges = Vec::new();
        for i in 0..nodes.len() {
            for j in i + 1..nodes.len() {
                let (a, b) = (&nodes[i].position, &nodes[j].position);
                let length_m = a.distance(b);
                if length_m > config.max_edge_m || length_m < 1e-3 {
                    continue;
                }
                if leg_blocked(&obstacles, config, a, b) {
                    continue;
                }
                edges.push(RoadmapEdge {
                    a: i,
                    b: j,
                    length_m,
                    cost: env::leg_cost(a, b),
                });
            }
        }
        let mut adjacency = vec![Vec::new(); nodes.len()];
        for e in &edges {
            adjacency[e.a].push((e.b, e.cost));
            adjacency[e.b].push((e.a, e.cost));
        }
        Roadmap {
            config: config.clone(),
            obstacles,
            nodes,
            edges,
            adjacency,
        }
    }

    /// The index of the node with this id.
    pub fn node(&self, id: &str) -> Option<usize> {
        self.nodes.iter().position(|n| n.id == id)
    }

    /// The generated nodes.
    pub fn generated(&self) -> impl Iterator<Item = &RoadmapNode> {
        self.nodes.iter().filter(|n| n.generated)
    }

    /// Whether the straight leg from `a` to `b` keeps clear of every inflated obstacle of
    /// the map (the test of the roadmap's edges).
    pub fn leg_clear(&self, a: &Vec3, b: &Vec3) -> bool {
        !leg_blocked(&self.obstacles, &self.config, a, b)
    }

    /// The cheapest route over the roadmap from node `from` to node `to` (ids), by A*
    /// with the cost [`env::leg_cost`]; `None` when either is not a node or no route
    /// leads there.
    pub fn shortest_route(&self, from: &str, to: &str) -> Option<Route> {
        self.shortest_route_avoiding(from, to, &[])
    }

    /// [`Roadmap::shortest_route`] without the edges `avoid` (pairs of node ids, in either
    /// direction).
    pub fn shortest_route_avoiding(
        &self,
        from: &str,
        to: &str,
        avoid: &[(String, String)],
    ) -> Option<Route> {
        let (s, t) = (self.node(from)?, self.node(to)?);
        let avoided: Vec<(usize, usize)> = avoid
            .iter()
            .filter_map(|(a, b)| Some((self.node(a)?, self.node(b)?)))
            .collect();
        let goal = self.nodes[t].position;
        let (path, cost) = astar(
            &s,
            |&n| {
                self.adjacency[n]
                    .iter()
                    .filter(|(m, _)| !avoided.contains(&(n, *m)) && !avoided.contains(&(*m, n)))
                    .copied()
                    .collect::<Vec<_>>()
            },
            |&n| env::cost_bound(&self.nodes[n].position, &goal),
            |&n| n == t,
        )?;
        let length_m = path
            .windows(2)
            .map(|w| {
                self.nodes[w[0]]
                    .position
                    .distance(&self.nodes[w[1]].position)
            })
            .sum();
        Some(Route {
            nodes: path.iter().map(|&i| self.nodes[i].id.clone()).collect(),
            cost,
            length_m,
        })
    }

    /// Whether some route over the roadmap leads from node `from` to node `to`.
    pub fn reachable(&self, from: &str, to: &str) -> bool {
        self.shortest_route(from, to).is_some()
    }

    /// The mission's waypoints that no route over the roadmap reaches from `from` (in
    /// scenario order): empty when every waypoint can be flown to.
    pub fn unreachable_from(&self, from: &str) -> Vec<String> {
        self.nodes
            .iter()
            .filter(|n| !n.generated && n.id != from)
            .filter(|n| !self.reachable(from, &n.id))
            .map(|n| n.id.clone())
            .collect()
    }

    /// The generated nodes as waypoints (role `roadmap`, serving nothing).
    pub fn generated_waypoints(&self) -> Vec<env::Waypoint> {
        self.generated()
            .map(|n| env::Waypoint {
                id: n.id.clone(),
                position: n.position,
                role: WaypointRole::Roadmap,
                target: None,
                side: None,
            })
            .collect()
    }
}

/// Whether the leg from `a` to `b` meets an inflated obstacle. An end within an obstacle's
/// safety clearance (a waypoint the mission placed close to it) tests that obstacle with
/// the swept ball alone.
fn leg_blocked(obstacles: &[Obstacle], config: &RoadmapConfig, a: &Vec3, b: &Vec3) -> bool {
    let full = config.inflation_m();
    obstacles.iter().any(|o| {
        let close = o.distance_to(a) <= full || o.distance_to(b) <= full;
        let r = if close { config.ball_m } else { full };
        o.blocks(a, b, r)
    })
}

/// Every id of the scenario (so generated ids never clash with one).
fn scenario_ids(s: &Scenario) -> std::collections::HashSet<String> {
    let e = &s.entities;
    let mut ids: std::collections::HashSet<String> = std::collections::HashSet::new();
    ids.insert(s.drone_id.clone());
    ids.insert(s.pad.id.clone());
    ids.insert("ground".into());
    ids.extend(e.roads.iter().map(|x| x.id.clone()));
    ids.extend(e.buildings.iter().map(|x| x.id.clone()));
    ids.extend(e.beds.iter().map(|x| x.id.clone()));
    ids.extend(e.debris.iter().map(|x| x.id.clone()));
    ids.extend(e.vehicles.iter().map(|x| x.id.clone()));
    ids.extend(e.people.iter().map(|x| x.id.clone()));
    ids.extend(e.packages.iter().map(|x| x.id.clone()));
    ids.extend(e.objects.iter().map(|x| x.id.clone()));
    ids.extend(e.zones.iter().map(|x| x.id.clone()));
    ids.extend(e.waypoints.iter().map(|x| x.id.clone()));
    ids
}

impl crate::Sim {
    /// The roadmap of the world's map (built at [`crate::Sim::new`]).
    pub fn roadmap(&self) -> &Roadmap {
        &self.roadmap
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_inflated_box_blocks_a_leg_that_grazes_it() {
        let o = Obstacle {
            id: "b".into(),
            kind: ObstacleKind::Solid,
            min: Vec3::new(0.0, 0.0, 0.0),
            max: Vec3::new(10.0, 10.0, 20.0),
        };
        // 1.5 m north of the north face: clear of the box, not of the box grown by 2 m.
        let (a, b) = (Vec3::new(-5.0, 11.5, 10.0), Vec3::new(15.0, 11.5, 10.0));
        assert!(!o.blocks(&a, &b, 1.0));
        assert!(o.blocks(&a, &b, 2.0));
        // Over the roof.
        let (a, b) = (Vec3::new(-5.0, 5.0, 23.0), Vec3::new(15.0, 5.0, 23.0));
        assert!(!o.blocks(&a, &b, 2.0));
        assert!(o.blocks(&a, &b, 3.5));
        assert_eq!(o.distance_to(&Vec3::new(5.0, 13.0, 10.0)), 3.0);
    }
}
