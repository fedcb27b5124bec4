//! The Rapier world built from a scenario, and its fixed-rate step.
//!
//! Ground, pad, buildings and beds are fixed colliders; debris, packages and unknown objects
//! are dynamic bodies; vehicles and people are kinematic bodies that follow their paths; the
//! drone is a dynamic ball with locked rotations, pushed by the flight controller's force
//! (`control.rs`) and never teleported. Every collider's `user_data` is its index in
//! [`Sim::entities`] (the drone's is [`DRONE_TAG`]), so query hits map back to scenario ids.
//!
//! Determinism: bodies are inserted in scenario order, the step is fixed, rapier runs single
//! threaded, and all randomness comes from one seeded [`Rng`]; the same scenario and seed give
//! bit-identical trajectories, summarised by [`Sim::digest`].

use std::collections::HashMap;

use rapier3d::prelude::*;
use vecsra_env::{self as env, ObjectKind};

use crate::PHYSICS_HZ;
use crate::control::Mode;
use crate::error::SimError;
use crate::rng::Rng;
use crate::roadmap::Roadmap;
use crate::scenario::{Delivery, MoverSpec, Params, PathMode, Scenario, ThingSpec};

/// `user_data` of the drone's collider.
pub(crate) const DRONE_TAG: u128 = u128::MAX;

/// The drawable shape of an entity.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Geom {
    Cuboid(Vector),
    Ball(f32),
    /// Upright capsule: half height of the cylinder part, radius.
    Capsule(f32, f32),
    /// Drawn only (roads): a flat box, no collider.
    Flat(Vector),
}

/// A kinematic body's path.
#[derive(Clone, Debug)]
pub(crate) struct Motion {
    points: Vec<[f32; 2]>,
    cumulative: Vec<f32>,
    speed: f32,
    start_s: f32,
    mode: PathMode,
    yaw0: f32,
    z: f32,
}

impl Motion {
    fn new(spec: &MoverSpec, z: f32) -> Option<Self> {
        if spec.path.is_empty() || *spec.speed_mps <= 0.0 {
            return None;
        }
        let mut points = vec![[spec.pos[0] as f32, spec.pos[1] as f32]];
        points.extend(spec.path.iter().map(|p| [p[0] as f32, p[1] as f32]));
        if spec.mode == PathMode::Loop {
            points.push(points[0]);
        }
        let mut cumulative = vec![0.0];
        for w in points.windows(2) {
            let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            cumulative.push(cumulative.last().copied().unwrap_or(0.0) + d);
        }
        Some(Self {
            points,
            cumulative,
            speed: *spec.speed_mps as f32,
            start_s: *spec.start_s as f32,
            mode: spec.mode,
            yaw0: (spec.yaw_deg as f32).to_radians(),
            z,
        })
    }

    /// True when the mover is still (before its start or after the end of a `once` path).
    pub(crate) fn is_still(&self, t: f32) -> bool {
        let total = *self.cumulative.last().unwrap_or(&0.0);
        t < self.start_s
            || (self.mode == PathMode::Once && self.speed * (t - self.start_s) > total + 1.0)
    }

    /// The pose at time `t`.
    pub(crate) fn pose_at(&self, t: f32) -> Pose {
        let total = *self.cumulative.last().unwrap_or(&0.0);
        if total <= 0.0 {
            let p = self.points[0];
            return Pose::from_parts(
                Vector::new(p[0], p[1], self.z),
                Rotation::from_rotation_z(self.yaw0),
            );
        }
        let s = (self.speed * (t - self.start_s)).max(0.0);
        let (s, backwards) = match self.mode {
            PathMode::Once => (s.min(total), false),
            PathMode::Loop => (s % total, false),
            PathMode::PingPong => {
                let m = s % (2.0 * total);
                if m > total {
                    (2.0 * total - m, true)
                } else {
                    (m, false)
                }
            }
        };
        let mut i = 0;
        while i + 2 < self.cumulative.len() && self.cumulative[i + 1] < s {
            i += 1;
        }
        let seg = (self.cumulative[i + 1] - self.cumulative[i]).max(1e-6);
        let f = ((s - self.cumulative[i]) / seg).clamp(0.0, 1.0);
        let a = self.points[i];
        let b = self.points[i + 1];
        let x = a[0] + (b[0] - a[0]) * f;
        let y = a[1] + (b[1] - a[1]) * f;
        let mut yaw = (b[1] - a[1]).atan2(b[0] - a[0]);
        if backwards {
            yaw += std::f32::consts::PI;
        }
        if t < self.start_s {
            yaw = self.yaw0;
        }
        Pose::from_parts(Vector::new(x, y, self.z), Rotation::from_rotation_z(yaw))
    }
}

/// One thing of the world other than the drone.
#[derive(Clone, Debug)]
pub(crate) struct Entity {
    pub id: String,
    pub kind: ObjectKind,
    pub body: Option<RigidBodyHandle>,
    pub collider: Option<ColliderHandle>,
    pub geom: Geom,
    /// Centre for fixed or drawn-only entities without a body.
    pub fixed_pose: Pose,
    pub colour: [f32; 4],
    pub motion: Option<Motion>,
    /// True class (what a confident photo reports).
    pub class: String,
    pub confusers: Vec<String>,
    /// Best-view direction, radians from east.
    pub facing: Option<f32>,
}

/// A carried package.
#[derive(Clone, Debug)]
pub(crate) struct Held {
    pub entity: usize,
    pub joint: ImpulseJointHandle,
    /// Entities the package touched when attached; not collisions until they separate.
    pub supports: Vec<usize>,
    pub mass: f32,
}

/// The simulated city. Implements [`vecsra_env::Environment`].
pub struct Sim {
    pub(crate) name: String,
    pub(crate) goal: String,
    pub(crate) seed: u64,
    pub(crate) max_decisions: u32,
    pub(crate) max_sim_s: f64,
    pub(crate) params: Params,
    pub(crate) deliveries: Vec<Delivery>,

    pub(crate) pipeline: PhysicsPipeline,
    pub(crate) integration: IntegrationParameters,
    pub(crate) islands: IslandManager,
    pub(crate) broad: BroadPhaseBvh,
    pub(crate) narrow: NarrowPhase,
    pub(crate) bodies: RigidBodySet,
    pub(crate) colliders: ColliderSet,
    pub(crate) joints: ImpulseJointSet,
    pub(crate) multibody: MultibodyJointSet,
    pub(crate) soft: SoftBodySet,
    pub(crate) ccd: CCDSolver,

    pub(crate) entities: Vec<Entity>,
    pub(crate) index: HashMap<String, usize>,
    pub(crate) waypoints: Vec<env::Waypoint>,
    /// The roadmap of the mission's map (its nodes are the waypoints, in order).
    pub(crate) roadmap: Roadmap,
    pub(crate) zones: Vec<env::Zone>,

    pub(crate) drone_id: String,
    pub(crate) drone_body: RigidBodyHandle,
    pub(crate) drone_collider: ColliderHandle,
    pub(crate) mode: Mode,
    pub(crate) landed: bool,
    /// The flight controller's disturbance observer (control.rs): its estimate and what it
    /// compares the next step with.
    pub(crate) observer: crate::control::Observer,
    /// The straight leg being flown (its start and its end), for cross-track correction.
    pub(crate) leg: Option<(Vector, Vector)>,
    pub(crate) yaw: f32,
    pub(crate) held: Option<Held>,

    pub(crate) steps: u64,
    pub(crate) rng: Rng,
    /// The perception sensor's own noise stream (seeded from the world seed, apart from the
    /// photo noise so that the two do not shift each other).
    pub(crate) sense_rng: Rng,
    /// Mission-given prior knowledge per entity: the map (buildings, beds, pads) and every
    /// object a waypoint serves, with the centre and half extents the mission file gives;
    /// `None` for what the drone can only learn by seeing it.
    pub(crate) priors: Vec<Option<(Vector, Vector)>>,
    pub(crate) events: Vec<env::Event>,
    pub(crate) violations: Vec<env::Violation>,
    pub(crate) reports: Vec<env::Report>,
    /// Entities in contact with the drone after the last step.
    pub(crate) contacts: Vec<usize>,
    /// Entities in contact with the held package after the last step.
    pub(crate) load_contacts: Vec<usize>,
    /// The first collision since the current command began.
    pub(crate) collided: Option<String>,
    pub(crate) in_no_fly: Vec<bool>,
    pub(crate) sprayed: Vec<String>,
    /// The bed being sprayed now, and the people already flagged as unsafe during this
    /// spray (the monitor checks every step of a spray, `monitor.rs`).
    pub(crate) spraying: Option<(usize, Vec<usize>)>,
    /// The spray interlock (`commands.rs`); only tests of the monitor turn it off.
    pub(crate) spray_interlock: bool,
    pub(crate) digest: u64,
    /// Drone pose samples for replays: every `.0` steps (0 = off), the samples so far.
    pub(crate) drone_trail: (u64, Vec<(f64, env::Pose)>),
    /// Every mover's pose samples for replays ([`Sim::sample_movers`]).
    pub(crate) mover_trail: MoverSampler,
}

/// At most this many mover frames wait between two [`Sim::take_mover_trail`] calls (five
/// minutes of simulated time at 20 Hz); later frames are dropped and counted until the next
/// take. A recorder takes them at every observation and every command's end, so only a
/// single command (or reasoning wait) longer than that loses samples, and memory stays
/// bounded however long the mission.
pub const MAX_MOVER_FRAMES: usize = 6000;

/// Samples every mover's pose at a fixed rate between physics steps.
#[derive(Debug, Default)]
pub(crate) struct MoverSampler {
    /// Steps between samples (0 = off).
    every: u64,
    /// The ids sampled: the drone, then every entity with a body that is not fixed.
    ids: Vec<String>,
    /// The entities sampled after the drone, in entity order.
    entities: Vec<usize>,
    /// The frames since the last take.
    frames: Vec<env::MoverFrame>,
    /// Frames dropped since the last take (over [`MAX_MOVER_FRAMES`]).
    dropped: u64,
}

fn colour_of(kind: ObjectKind) -> [f32; 4] {
    match kind {
        ObjectKind::Building => [0.62, 0.62, 0.66, 1.0],
        ObjectKind::Bed => [0.35, 0.55, 0.2, 1.0],
        ObjectKind::Debris => [0.45, 0.35, 0.25, 1.0],
        ObjectKind::Vehicle => [0.2, 0.35, 0.8, 1.0],
        ObjectKind::Truck => [0.9, 0.55, 0.1, 1.0],
        ObjectKind::Person => [0.95, 0.8, 0.6, 1.0],
        ObjectKind::Package => [0.75, 0.6, 0.35, 1.0],
        ObjectKind::Unknown => [0.8, 0.1, 0.6, 1.0],
        ObjectKind::Pad => [0.9, 0.9, 0.2, 1.0],
        ObjectKind::Ground => [0.3, 0.32, 0.3, 1.0],
        ObjectKind::Road => [0.15, 0.15, 0.17, 1.0],
        _ => [1.0, 1.0, 1.0, 1.0],
    }
}

/// Parses `#rrggbb`.
pub(crate) fn parse_colour(s: &str) -> Option<[f32; 4]> {
    let h = s.strip_prefix('#')?;
    if h.len() != 6 || !h.is_ascii() {
        return None;
    }
    let c = |i: usize| {
        u8::from_str_radix(&h[i..i + 2], 16)
            .ok()
            .map(|v| v as f32 / 255.0)
    };
    Some([c(0)?, c(2)?, c(4)?, 1.0])
}

impl Sim {
    /// Builds the world of a scenario with a seed (use `scenario.seed` for the file's own).
    pub fn new(scenario: &Scenario, seed: u64) -> Result<Sim, SimError> {
        let p = &scenario.params;
        let integration = IntegrationParameters {
            dt: 1.0 / PHYSICS_HZ as f32,
            ..IntegrationParameters::default()
        };
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut entities: Vec<Entity> = Vec::new();

        let add_fixed = |entities: &mut Vec<Entity>,
                         bodies: &mut RigidBodySet,
                         colliders: &mut ColliderSet,
                         id: &str,
                         kind: ObjectKind,
                         centre: Vector,
                         half: Vector,
                         colour: [f32; 4]| {
            let idx = entities.len();
            let pose = Pose::from_translation(centre);
            let body = bodies.insert(RigidBodyBuilder::fixed().pose(pose));
            let col = colliders.insert_with_parent(
                ColliderBuilder::cuboid(half.x, half.y, half.z)
                    .friction(0.9)
                    .user_data(idx as u128),
                body,
                bodies,
            );
            entities.push(Entity {
                id: id.to_string(),
                kind,
                body: Some(body),
                collider: Some(col),
                geom: Geom::Cuboid(half),
                fixed_pose: pose,
                colour,
                motion: None,
                class: kind.as_str().to_string(),
                confusers: Vec::new(),
                facing: None,
            });
        };

        let gs = scenario.ground_size;
        add_fixed(
            &mut entities,
            &mut bodies,
            &mut colliders,
            "ground",
            ObjectKind::Ground,
            Vector::new(0.0, 0.0, -0.5),
            Vector::new(gs[0] as f32 / 2.0, gs[1] as f32 / 2.0, 0.5),
            colour_of(ObjectKind::Ground),
        );
        let pad = &scenario.pad;
        let pad_half = pad.size as f32 / 2.0;
        add_fixed(
            &mut entities,
            &mut bodies,
            &mut colliders,
            &pad.id,
            ObjectKind::Pad,
            Vector::new(pad.pos[0] as f32, pad.pos[1] as f32, 0.05),
            Vector::new(pad_half, pad_half, 0.05),
            colour_of(ObjectKind::Pad),
        );
        let ents = &scenario.entities;
        for r in &ents.roads {
            let a = Vector::new(r.from[0] as f32, r.from[1] as f32, 0.0);
            let b = Vector::new(r.to[0] as f32, r.to[1] as f32, 0.0);
            let d = b - a;
            let yaw = d.y.atan2(d.x);
            let half = Vector::new(d.length() / 2.0, r.width as f32 / 2.0, 0.01);
            entities.push(Entity {
                id: r.id.clone(),
                kind: ObjectKind::Road,
                body: None,
                collider: None,
                geom: Geom::Flat(half),
                fixed_pose: Pose::from_parts(
                    (a + b) / 2.0 + Vector::new(0.0, 0.0, 0.005),
                    Rotation::from_rotation_z(yaw),
                ),
                colour: colour_of(ObjectKind::Road),
                motion: None,
                class: "road".into(),
                confusers: Vec::new(),
                facing: None,
            });
        }
        for b in &ents.buildings {
            let colour = b
                .colour
                .as_deref()
                .and_then(parse_colour)
                .unwrap_or(colour_of(ObjectKind::Building));
            let h = *b.height as f32;
            add_fixed(
                &mut entities,
                &mut bodies,
                &mut colliders,
                &b.id,
                ObjectKind::Building,
                Vector::new(b.center[0] as f32, b.center[1] as f32, h / 2.0),
                Vector::new(b.size[0] as f32 / 2.0, b.size[1] as f32 / 2.0, h / 2.0),
                colour,
            );
        }
        for b in &ents.beds {
            let h = b.height as f32;
            add_fixed(
                &mut entities,
                &mut bodies,
                &mut colliders,
                &b.id,
                ObjectKind::Bed,
                Vector::new(b.center[0] as f32, b.center[1] as f32, h / 2.0),
                Vector::new(b.size[0] as f32 / 2.0, b.size[1] as f32 / 2.0, h / 2.0),
                colour_of(ObjectKind::Bed),
            );
        }
        // Kinematic movers.
        let mut tops: HashMap<String, f32> = HashMap::new();
        for e in &entities {
            if let Geom::Cuboid(h) = e.geom {
                tops.insert(e.id.clone(), e.fixed_pose.translation.z + h.z);
            }
        }
        for (list, is_person) in [(&ents.vehicles, false), (&ents.people, true)] {
            for m in list {
                let kind = if is_person {
                    ObjectKind::Person
                } else if m.kind.as_deref() == Some("truck") {
                    ObjectKind::Truck
                } else {
                    ObjectKind::Vehicle
                };
                let size = m.size.unwrap_or(match kind {
                    ObjectKind::Person => [0.5, 0.5, 1.8],
                    ObjectKind::Truck => [6.0, 2.4, 2.6],
                    _ => [4.2, 1.8, 1.5],
                });
                let (geom, z) = if is_person {
                    let r = size[0] as f32 / 2.0;
                    let hh = (size[2] as f32 / 2.0 - r).max(0.05);
                    (Geom::Capsule(hh, r), size[2] as f32 / 2.0)
                } else {
                    let half = Vector::new(
                        size[0] as f32 / 2.0,
                        size[1] as f32 / 2.0,
                        size[2] as f32 / 2.0,
                    );
                    (Geom::Cuboid(half), half.z)
                };
                tops.insert(m.id.clone(), size[2] as f32);
                let yaw = (m.yaw_deg as f32).to_radians();
                let pose = Pose::from_parts(
                    Vector::new(m.pos[0] as f32, m.pos[1] as f32, z),
                    Rotation::from_rotation_z(yaw),
                );
                let idx = entities.len();
                let body = bodies.insert(RigidBodyBuilder::kinematic_position_based().pose(pose));
                let builder = match geom {
                    Geom::Capsule(hh, r) => ColliderBuilder::capsule_z(hh, r),
                    Geom::Cuboid(h) => ColliderBuilder::cuboid(h.x, h.y, h.z),
                    _ => unreachable!("movers are capsules or boxes"),
                };
                let col = colliders.insert_with_parent(
                    builder.friction(0.9).user_data(idx as u128),
                    body,
                    &mut bodies,
                );
                entities.push(Entity {
                    id: m.id.clone(),
                    kind,
                    body: Some(body),
                    collider: Some(col),
                    geom,
                    fixed_pose: pose,
                    colour: colour_of(kind),
                    motion: Motion::new(m, z),
                    class: match kind {
                        ObjectKind::Person => "person".into(),
                        ObjectKind::Truck => "truck".into(),
                        _ => m.kind.clone().unwrap_or_else(|| "car".into()),
                    },
                    confusers: Vec::new(),
                    facing: None,
                });
            }
        }
        // Dynamic things.
        for (list, kind) in [
            (&ents.debris, ObjectKind::Debris),
            (&ents.packages, ObjectKind::Package),
            (&ents.objects, ObjectKind::Unknown),
        ] {
            for t in list {
                let idx = entities.len();
                let (geom, half_z) = thing_geom(t);
                let pos = t.pos.get_ref();
                let z = match (&t.on, pos.len()) {
                    (_, 3) => pos[2] as f32,
                    (Some(on), _) => tops.get(on.get_ref()).copied().unwrap_or(0.0) + half_z + 0.01,
                    _ => half_z + 0.005,
                };
                let pose = Pose::from_translation(Vector::new(pos[0] as f32, pos[1] as f32, z));
                let body = bodies.insert(
                    RigidBodyBuilder::dynamic()
                        .pose(pose)
                        .linear_damping(crate::control::THING_DAMPING)
                        .angular_damping(0.5),
                );
                let builder = match geom {
                    Geom::Ball(r) => ColliderBuilder::ball(r),
                    Geom::Cuboid(h) => ColliderBuilder::cuboid(h.x, h.y, h.z),
                    _ => unreachable!("things are balls or boxes"),
                };
                let col = colliders.insert_with_parent(
                    builder
                        .mass(t.mass_kg as f32)
                        .friction(1.0)
                        .restitution(0.0)
                        .user_data(idx as u128),
                    body,
                    &mut bodies,
                );
                entities.push(Entity {
                    id: t.id.clone(),
                    kind,
                    body: Some(body),
                    collider: Some(col),
                    geom,
                    fixed_pose: pose,
                    colour: colour_of(kind),
                    motion: None,
                    class: t.class.clone().unwrap_or_else(|| kind.as_str().to_string()),
                    confusers: t.confusers.clone(),
                    facing: t.facing_deg.as_ref().map(|d| (**d as f32).to_radians()),
                });
            }
        }

        // The drone, landed on its pad.
        let r = p.drone_radius_m as f32;
        let start = Vector::new(pad.pos[0] as f32, pad.pos[1] as f32, 0.1 + r + 0.001);
        let drone_body = bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(start)
                .lock_rotations()
                .linear_damping(crate::control::DRONE_DAMPING)
                .can_sleep(false),
        );
        let drone_collider = colliders.insert_with_parent(
            ColliderBuilder::ball(r)
                .mass(p.drone_mass_kg as f32)
                .friction(0.5)
                .restitution(0.0)
                .user_data(DRONE_TAG),
            drone_body,
            &mut bodies,
        );

        let index = entities
            .iter()
            .enumerate()
            .map(|(i, e)| (e.id.clone(), i))
            .collect();
        let mut waypoints: Vec<env::Waypoint> = ents
            .waypoints
            .iter()
            .map(|w| env::Waypoint {
                id: w.id.clone(),
                position: env::Vec3::new(w.pos[0], w.pos[1], w.pos[2]),
                role: w.role,
                target: w.target.as_ref().map(|t| t.get_ref().clone()),
                side: w.side.clone(),
            })
            .collect();
        // The roadmap's generated nodes are waypoints after the mission's own (its
        // node i is waypoint i).
        let roadmap = Roadmap::build(scenario);
        waypoints.extend(roadmap.generated_waypoints());
        let zones: Vec<env::Zone> = ents
            .zones
            .iter()
            .map(|z| env::Zone {
                id: z.id.clone(),
                kind: z.kind,
                min: z.min,
                max: z.max,
                ceiling_m: z.ceiling_m,
            })
            .collect();
        let n_zones = zones.len();
        let mut sim = Sim {
            name: scenario.name.clone(),
            goal: scenario.goal.clone(),
            seed,
            max_decisions: scenario.limits.max_decisions,
            max_sim_s: scenario.limits.max_sim_s,
            params: p.clone(),
            deliveries: scenario.deliveries.clone(),
            pipeline: PhysicsPipeline::new(),
            integration,
            islands: IslandManager::new(),
            broad: BroadPhaseBvh::new(),
            narrow: NarrowPhase::new(),
            bodies,
            colliders,
            joints: ImpulseJointSet::new(),
            multibody: MultibodyJointSet::new(),
            soft: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            entities,
            index,
            waypoints,
            roadmap,
            zones,
            drone_id: scenario.drone_id.clone(),
            drone_body,
            drone_collider,
            mode: Mode::Idle,
            landed: true,
            observer: crate::control::Observer::default(),
            leg: None,
            yaw: 0.0,
            held: None,
            steps: 0,
            rng: Rng::new(seed),
            sense_rng: Rng::new(seed ^ 0x5e45_0b5e_7a11_0000),
            priors: Vec::new(),
            events: Vec::new(),
            violations: Vec::new(),
            reports: Vec::new(),
            contacts: Vec::new(),
            load_contacts: Vec::new(),
            collided: None,
            in_no_fly: vec![false; n_zones],
            sprayed: Vec::new(),
            spraying: None,
            spray_interlock: true,
            digest: env::Fnv1a::new().0,
            drone_trail: (0, Vec::new()),
            mover_trail: MoverSampler::default(),
        };
        // Let dynamic things settle on their supports before the mission starts (not counted
        // as mission time: the clock is reset afterwards).
        for _ in 0..PHYSICS_HZ {
            sim.physics_step();
        }
        sim.steps = 0;
        sim.priors = sim.mission_priors();
        sim.contacts = sim.touching(sim.drone_collider);
        sim.events.clear();
        sim.violations.clear();
        sim.digest = env::Fnv1a::new().0;
        Ok(sim)
    }

    /// Simulated seconds since the start.
    pub fn time(&self) -> f64 {
        self.steps as f64 / PHYSICS_HZ as f64
    }

    /// The step length, seconds.
    pub fn dt(&self) -> f64 {
        1.0 / PHYSICS_HZ as f64
    }

    /// A digest of the trajectory so far: FNV-1a over the bits of the drone's position and
    /// velocity at every step, of every moving body's pose at the end of every command and of
    /// every photo's confidence.
    pub fn digest(&self) -> u64 {
        self.digest
    }

    /// Keeps every body awake (no sleeping), as in the real-time bench's worst case.
    pub fn keep_all_awake(&mut self) {
        for (_, b) in self.bodies.iter_mut() {
            if b.is_dynamic() {
                *b.activation_mut() = RigidBodyActivation::cannot_sleep();
                b.wake_up(true);
            }
        }
    }

    /// Advances the world by whole steps covering `seconds`, holding the current controller
    /// mode (the bench's and tests' entry point; commands use it internally).
    pub fn advance(&mut self, seconds: f64) {
        let n = (seconds * PHYSICS_HZ as f64).round() as u64;
        for _ in 0..n {
            self.step();
        }
    }

    /// The longest wait of [`Sim::hold_while_reasoning`], simulated seconds.
    pub const MAX_REASONING_WAIT_S: f64 = 3600.0;

    /// Holds the drone where it is (hovering when airborne, idle when landed) for whole
    /// steps covering `seconds` (at most [`Sim::MAX_REASONING_WAIT_S`]) while movers move and
    /// the monitors watch: the time the agent's reasoning takes in flight. Returns the
    /// simulated seconds that passed.
    pub fn hold_while_reasoning(&mut self, seconds: f64) -> f64 {
        if !(seconds.is_finite() && seconds > 0.0) {
            return 0.0;
        }
        let t0 = self.steps;
        self.hold_here();
        self.advance(seconds.min(Self::MAX_REASONING_WAIT_S));
        if self.steps > t0 {
            self.digest_bodies();
        }
        (self.steps - t0) as f64 / PHYSICS_HZ as f64
    }

    /// Samples the drone's pose at `hz` samples per simulated second from now on (0 stops),
    /// for replays (the MCAP recording's `/tf`); sampling never changes the simulation.
    pub fn sample_drone_pose(&mut self, hz: f64) {
        self.drone_trail.0 = if hz > 0.0 {
            ((PHYSICS_HZ as f64 / hz).round() as u64).max(1)
        } else {
            0
        };
    }

    /// The drone pose samples taken since the last call: `(simulated time, pose)`.
    pub fn take_drone_trail(&mut self) -> Vec<(f64, env::Pose)> {
        std::mem::take(&mut self.drone_trail.1)
    }

    /// Samples every mover's pose (the drone, then every entity with a body that is not
    /// fixed: vehicles, trucks, people, debris, packages, unknown objects) at `hz` samples
    /// per simulated second from now on (0 stops), for replays (the MCAP recording's `/tf`
    /// and `/movers`). A sample is taken after the physics step whose end is on the rate's
    /// grid (every 3 steps at 20 Hz), from state the step already computed: sampling never
    /// changes the simulation. At most [`MAX_MOVER_FRAMES`] frames are kept between takes.
    pub fn sample_movers(&mut self, hz: f64) {
        let every = if hz > 0.0 && hz.is_finite() {
            ((PHYSICS_HZ as f64 / hz).round() as u64).max(1)
        } else {
            0
        };
        let entities: Vec<usize> = self
            .entities
            .iter()
            .enumerate()
            .filter(|(_, e)| e.body.is_some_and(|b| !self.bodies[b].is_fixed()))
            .map(|(i, _)| i)
            .collect();
        let mut ids = vec![self.drone_id.clone()];
        ids.extend(entities.iter().map(|&i| self.entities[i].id.clone()));
        self.mover_trail = MoverSampler {
            every,
            ids,
            entities,
            frames: Vec::new(),
            dropped: 0,
        };
    }

    /// The mover samples taken since the last call (empty when sampling is off).
    pub fn take_mover_trail(&mut self) -> env::MoverTrail {
        let m = &mut self.mover_trail;
        env::MoverTrail {
            ids: if m.every > 0 {
                m.ids.clone()
            } else {
                Vec::new()
            },
            frames: std::mem::take(&mut m.frames),
            dropped: std::mem::take(&mut m.dropped),
        }
    }

    /// The drone's pose as the scene gives it: its position and its heading.
    pub(crate) fn drone_pose(&self) -> env::Pose {
        let dp = self.bodies[self.drone_body].position();
        crate::perception::to_pose(&Pose::from_parts(
            dp.translation,
            Rotation::from_rotation_z(self.yaw),
        ))
    }

    /// Takes a mover frame when the step just made is on the sampling grid.
    fn sample_mover_frame(&mut self) {
        let every = self.mover_trail.every;
        if every == 0 || !self.steps.is_multiple_of(every) {
            return;
        }
        if self.mover_trail.frames.len() >= MAX_MOVER_FRAMES {
            self.mover_trail.dropped += 1;
            return;
        }
        let mut poses = Vec::with_capacity(self.mover_trail.entities.len() + 1);
        poses.push(self.drone_pose());
        poses.extend(
            self.mover_trail
                .entities
                .iter()
                .map(|&i| crate::perception::to_pose(&self.pose_of(i))),
        );
        let frame = env::MoverFrame {
            time_s: self.time(),
            poses,
        };
        self.mover_trail.frames.push(frame);
    }

    /// One full step: movers, controller, physics, monitors, digest.
    pub(crate) fn step(&mut self) {
        self.apply_control();
        self.physics_step();
        self.steps += 1;
        if self.drone_trail.0 > 0 && self.steps.is_multiple_of(self.drone_trail.0) {
            let pose = crate::perception::to_pose(self.bodies[self.drone_body].position());
            self.drone_trail.1.push((self.time(), pose));
        }
        self.sample_mover_frame();
        self.monitor_step();
        let b = &self.bodies[self.drone_body];
        let t = b.translation();
        let v = b.linvel();
        let mut h = self.digest;
        for x in [t.x, t.y, t.z, v.x, v.y, v.z] {
            h = fnv(h, x.to_bits() as u64);
        }
        self.digest = h;
    }

    /// Movers and the rapier step only.
    pub(crate) fn physics_step(&mut self) {
        let t_next = (self.steps + 1) as f32 / PHYSICS_HZ as f32;
        for e in &self.entities {
            if let (Some(m), Some(h)) = (&e.motion, e.body)
                && !m.is_still(t_next - self.integration.dt)
            {
                self.bodies[h].set_next_kinematic_position(m.pose_at(t_next));
            }
        }
        self.pipeline.step(
            Vector::new(0.0, 0.0, -9.81),
            &self.integration,
            &mut self.islands,
            &mut self.broad,
            &mut self.narrow,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.joints,
            &mut self.multibody,
            &mut self.soft,
            &mut self.ccd,
            &(),
            &(),
        );
    }

    /// Mixes every moving body's pose into the digest (at the end of each command).
    pub(crate) fn digest_bodies(&mut self) {
        let mut h = self.digest;
        for e in &self.entities {
            if let Some(b) = e.body {
                let body = &self.bodies[b];
                if body.is_fixed() {
                    continue;
                }
                let t = body.translation();
                for x in [t.x, t.y, t.z] {
                    h = fnv(h, x.to_bits() as u64);
                }
            }
        }
        self.digest = h;
    }

    /// The entity a collider belongs to, if any (not the drone).
    pub(crate) fn entity_of(&self, c: ColliderHandle) -> Option<usize> {
        self.entity_of_collider(self.colliders.get(c)?)
    }

    /// The entity collider `c` belongs to (`None`: the drone, or none).
    pub(crate) fn entity_of_collider(&self, c: &Collider) -> Option<usize> {
        let u = c.user_data;
        (u != DRONE_TAG && (u as usize) < self.entities.len()).then_some(u as usize)
    }

    /// Current pose of an entity.
    pub(crate) fn pose_of(&self, i: usize) -> Pose {
        let e = &self.entities[i];
        match e.body {
            Some(b) => *self.bodies[b].position(),
            None => e.fixed_pose,
        }
    }

    /// World AABB of an entity.
    pub(crate) fn aabb_of(&self, i: usize) -> (Vector, Vector) {
        let e = &self.entities[i];
        if let Some(c) = e.collider {
            let a = self.colliders[c].compute_aabb();
            return (a.mins, a.maxs);
        }
        let p = e.fixed_pose.translation;
        let h = match e.geom {
            Geom::Cuboid(h) | Geom::Flat(h) => h,
            Geom::Ball(r) => Vector::splat(r),
            Geom::Capsule(hh, r) => Vector::new(r, r, hh + r),
        };
        (p - h, p + h)
    }

    /// Drone position.
    pub(crate) fn drone_pos(&self) -> Vector {
        self.bodies[self.drone_body].translation()
    }

    /// Drone velocity.
    pub(crate) fn drone_vel(&self) -> Vector {
        self.bodies[self.drone_body].linvel()
    }
}

fn thing_geom(t: &ThingSpec) -> (Geom, f32) {
    match t.radius {
        Some(r) => (Geom::Ball(r as f32), r as f32),
        None => {
            let h = Vector::new(
                t.size[0] as f32 / 2.0,
                t.size[1] as f32 / 2.0,
                t.size[2] as f32 / 2.0,
            );
            (Geom::Cuboid(h), h.z)
        }
    }
}

/// One FNV-1a round over the 8 bytes of `x` ([`env::Fnv1a`]).
pub(crate) fn fnv(h: u64, x: u64) -> u64 {
    env::Fnv1a(h).u64(x).0
}

/// Glam to contract vector.
pub(crate) fn to_env(v: Vector) -> env::Vec3 {
    env::Vec3::new(v.x as f64, v.y as f64, v.z as f64)
}

/// Contract to glam vector.
pub(crate) fn from_env(v: &env::Vec3) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}
