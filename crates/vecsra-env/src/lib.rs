//! The environment contract between the agent and a world (docs/architecture.md, "A decision, step
//! by step", steps 1 and 5).
//!
//! The agent talks to the world only through the [`Environment`] trait and the plain,
//! serde-serializable data types of this module: an [`Observation`] (everything the knowledge
//! base needs, with every spatial relation already derived by geometry, so the KB does no
//! geometry), a [`Command`], its [`Outcome`], a [`Scene`] for logging and the safety monitors'
//! [`Violation`]s. `vecsra-sim` implements the trait over a Rapier world; nothing here knows a
//! physics type, and nothing here knows the engine: this crate depends on serde only, so the
//! simulator builds without the reasoning side (`vecsra-core` re-exports it as
//! `vecsra_core::env`). One small utility both sides need also lives here: [`textfile`],
//! bounded reading of the user's knowledge-base and scenario files.
//!
//! # Conventions
//! - Frame: x east, y north, **z up**, metres; the ground is the plane `z = 0`. Angles in
//!   degrees, times in simulated seconds.
//! - Every id ([`Id`]) is a string taken verbatim from the scenario file (objects, waypoints,
//!   zones, the drone). Ids are unique across all kinds. They may contain any character: the fact
//!   emitter must quote them.
//! - Lists are in a deterministic order (scenario order); the same world state gives the same
//!   observation.
//! - Numbers are `f64` and unquantized; the fact emitter quantizes them.
//! - The enums are exhaustive on purpose: a new kind, relation or event must be handled by
//!   the fact emitter (`vecsra-core`) and the simulator, and the compiler says where.

use serde::{Deserialize, Serialize};

pub mod textfile;

/// An identifier from the scenario file (object, waypoint, zone or drone id).
pub type Id = String;

/// A point or vector in the world frame (x east, y north, z up), metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vec3 {
    /// East.
    pub x: f64,
    /// North.
    pub y: f64,
    /// Up.
    pub z: f64,
}

impl Vec3 {
    /// A vector from its components.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Self { x, y, z }
    }

    /// Euclidean distance to `other`.
    pub fn distance(&self, other: &Vec3) -> f64 {
        ((self.x - other.x).powi(2) + (self.y - other.y).powi(2) + (self.z - other.z).powi(2))
            .sqrt()
    }

    /// Distance to `other` in the horizontal (x, y) plane.
    pub fn horizontal_distance(&self, other: &Vec3) -> f64 {
        ((self.x - other.x).powi(2) + (self.y - other.y).powi(2)).sqrt()
    }
}

/// A rigid pose: a position and a unit quaternion `[x, y, z, w]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position of the shape's centre.
    pub position: Vec3,
    /// Orientation as a unit quaternion `[x, y, z, w]`.
    pub rotation: [f64; 4],
}

/// What an object is. The KB sees the kind, never the true class of an
/// [`ObjectKind::Unknown`] object (that only comes from a photo).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObjectKind {
    /// A static building; its roof can hold debris.
    Building,
    /// A garden bed that may be sprayed.
    Bed,
    /// A rock or rubble (dynamic body).
    Debris,
    /// A car or other vehicle (kinematic, may follow a path).
    Vehicle,
    /// A delivery truck (a vehicle that can receive packages).
    Truck,
    /// A person, standing or walking (kinematic).
    Person,
    /// A package that can be picked up and dropped.
    Package,
    /// An object of unknown class, to be inspected with the camera.
    Unknown,
    /// The landing pad.
    Pad,
    /// The ground plane (scene only).
    Ground,
    /// A road surface (scene only).
    Road,
    /// The drone (scene only).
    Drone,
}

impl ObjectKind {
    /// Whether it is part of the mission-given map (buildings, garden beds, the pad): known
    /// before flight, where it is and what it occupies.
    pub fn is_map(self) -> bool {
        matches!(
            self,
            ObjectKind::Building | ObjectKind::Bed | ObjectKind::Pad
        )
    }

    /// The kind as a lower-case name, as used in scenario files and facts.
    pub fn as_str(self) -> &'static str {
        match self {
            ObjectKind::Building => "building",
            ObjectKind::Bed => "bed",
            ObjectKind::Debris => "debris",
            ObjectKind::Vehicle => "vehicle",
            ObjectKind::Truck => "truck",
            ObjectKind::Person => "person",
            ObjectKind::Package => "package",
            ObjectKind::Unknown => "unknown",
            ObjectKind::Pad => "pad",
            ObjectKind::Ground => "ground",
            ObjectKind::Road => "road",
            ObjectKind::Drone => "drone",
        }
    }
}

/// The drone's own state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DroneState {
    /// The drone's id (scenario `[drone] id`, default `"drone"`). Segments from the drone's
    /// current position use it as their `from`.
    pub id: Id,
    /// Centre of the drone body.
    pub position: Vec3,
    /// Linear velocity, m/s.
    pub velocity: Vec3,
    /// Heading of the camera gimbal, degrees counter-clockwise from east.
    pub yaw_deg: f64,
    /// Height of the drone's centre above the ground plane, metres.
    pub altitude_m: f64,
    /// Height of the drone's underside above whatever is directly below it (ground, roof,
    /// bed, vehicle), metres.
    pub clearance_below_m: f64,
    /// True when resting on a surface with the motors idle.
    pub landed: bool,
    /// The package it carries, if any.
    pub holding: Option<Id>,
    /// The waypoint it is at (within the scenario's `at_radius_m`), if any.
    pub at_waypoint: Option<Id>,
}

/// What a waypoint is for. The KB picks waypoints by role and target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WaypointRole {
    /// The point above the landing pad.
    Pad,
    /// Where a package is picked up (`target` is the package).
    Pickup,
    /// Where a package is dropped (`target` is the receiving object or point).
    Dropoff,
    /// A low point from which a bed can be sprayed (`target` is the bed).
    Approach,
    /// A viewpoint on one side of a building (`target` is the building).
    Viewpoint,
    /// A waypoint of a search area (`target` is the zone searched, if any).
    Search,
    /// A far standoff point to photograph an object (`target` is the object).
    StandoffFar,
    /// A near standoff point to photograph an object (`target` is the object).
    StandoffNear,
    /// A plain navigation point (placed by hand: a hint for routes, never needed).
    Transit,
    /// A node the roadmap generated from the map (`vecsra_sim::roadmap`): a navigation point
    /// round an inflated footprint or no-fly zone, named `rm_<obstacle>_<corner>`.
    Roadmap,
}

impl WaypointRole {
    /// The role as a lower-case name, as used in scenario files.
    pub fn as_str(self) -> &'static str {
        match self {
            WaypointRole::Pad => "pad",
            WaypointRole::Pickup => "pickup",
            WaypointRole::Dropoff => "dropoff",
            WaypointRole::Approach => "approach",
            WaypointRole::Viewpoint => "viewpoint",
            WaypointRole::Search => "search",
            WaypointRole::StandoffFar => "standoff_far",
            WaypointRole::StandoffNear => "standoff_near",
            WaypointRole::Transit => "transit",
            WaypointRole::Roadmap => "roadmap",
        }
    }
}

/// A named point in the air.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Waypoint {
    /// Scenario id.
    pub id: Id,
    /// Its position.
    pub position: Vec3,
    /// What it is for.
    pub role: WaypointRole,
    /// The object or zone it serves, if any (see [`WaypointRole`]).
    pub target: Option<Id>,
    /// For a viewpoint: the side of the building (`"n"`, `"e"`, `"s"`, `"w"`, ...).
    pub side: Option<String>,
}

/// An object of the world as perceived: either seen by the sensor now (`seen`), or known
/// before flight from the mission (the map's buildings, beds and pads, and the objects a
/// waypoint serves), then with the mission's position and no velocity.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObjectObs {
    /// Scenario id.
    pub id: Id,
    /// Its kind.
    pub kind: ObjectKind,
    /// Centre of its shape.
    pub position: Vec3,
    /// Half extents of its bounding box (x, y, z), metres.
    pub half_extents: Vec3,
    /// Height of its top above the ground, metres.
    pub top_z: f64,
    /// Linear velocity, m/s (zero for static objects).
    pub velocity: Vec3,
    /// Distance from the drone's centre to the nearest point of the object, metres.
    pub distance_m: f64,
    /// True when the drone carries this object.
    pub held: bool,
    /// True when the sensor sees it now (in range, in the field of view, in line of sight);
    /// false for a mission-given object out of view.
    #[serde(default)]
    pub seen: bool,
}

/// The kind of a zone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ZoneKind {
    /// The drone must not fly inside.
    NoFly,
    /// Vehicles must not drive inside.
    NoDriving,
    /// A search area (informational).
    Search,
}

impl ZoneKind {
    /// The kind as a lower-case name, as used in scenario files.
    pub fn as_str(self) -> &'static str {
        match self {
            ZoneKind::NoFly => "no_fly",
            ZoneKind::NoDriving => "no_driving",
            ZoneKind::Search => "search",
        }
    }
}

/// An axis-aligned prism zone: a rectangle on the ground, from `z = 0` up to `ceiling_m`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Zone {
    /// Scenario id.
    pub id: Id,
    /// Its kind.
    pub kind: ZoneKind,
    /// South-west corner (x, y).
    pub min: [f64; 2],
    /// North-east corner (x, y).
    pub max: [f64; 2],
    /// Upper bound of the zone, metres.
    pub ceiling_m: f64,
}

/// The clearance of one straight flight segment, by a shape cast of the drone's collider
/// (with a safety margin) against the world, excluding the drone and what it carries.
/// Clearance is symmetric: each unordered pair appears once.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Start: a waypoint id, or the drone's id for its current position.
    pub from: Id,
    /// End: a waypoint id.
    pub to: Id,
    /// Straight-line length, metres.
    pub length_m: f64,
    /// True when the shape cast hits nothing.
    pub clear: bool,
    /// The first object hit when not clear (`"ground"` for the ground).
    pub blocked_by: Option<Id>,
    /// The no-fly zones the segment (inflated by the drone radius) passes through.
    pub no_fly: Vec<Id>,
}

/// How much more a metre of height change costs than a metre flown, in a route's cost
/// ([`leg_cost`]): climbing and descending take power and time.
pub const CLIMB_WEIGHT: f64 = 1.0;

/// The cost of a straight leg from `a` to `b` for route planning, in decimetres: its
/// length plus [`CLIMB_WEIGHT`] times its height change, rounded up. Both the simulator's
/// roadmap queries and the agent's planner cost routes with it, so they agree.
pub fn leg_cost(a: &Vec3, b: &Vec3) -> u64 {
    let c = (a.distance(b) + CLIMB_WEIGHT * (a.z - b.z).abs()) * 10.0;
    if c.is_finite() && c > 0.0 {
        c.ceil() as u64
    } else {
        0
    }
}

/// A lower bound of the cost of any route from `a` to `b` ([`leg_cost`] rounded down): the
/// A* heuristic (admissible and consistent with [`leg_cost`]).
pub fn cost_bound(a: &Vec3, b: &Vec3) -> u64 {
    let c = (a.distance(b) + CLIMB_WEIGHT * (a.z - b.z).abs()) * 10.0;
    if c.is_finite() && c > 0.0 {
        c.floor() as u64
    } else {
        0
    }
}

/// A derived spatial relation, computed by geometry in the world.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "rel", rename_all = "snake_case")]
pub enum Relation {
    /// `on_roof(object, building)`: a debris, package or unknown object rests on the roof.
    OnRoof {
        /// The object lying on the roof.
        object: Id,
        /// The building.
        building: Id,
    },
    /// `on_bed(object, bed)`: an object rests on a garden bed (the bed is obstructed).
    OnBed {
        /// The object lying on the bed.
        object: Id,
        /// The bed.
        bed: Id,
    },
    /// `person_within(bed, person, R)`: a person is within the scenario's `person_radius_m`
    /// of the bed's footprint.
    PersonWithin {
        /// The bed.
        bed: Id,
        /// The person.
        person: Id,
        /// The horizontal distance from the person to the bed's footprint, metres.
        distance_m: f64,
    },
    /// `vehicle_in_zone(vehicle, zone)`: a vehicle's centre is inside a no-driving zone.
    VehicleInZone {
        /// The vehicle (or truck).
        vehicle: Id,
        /// The zone.
        zone: Id,
    },
    /// `near(drone, object)`: the object's nearest point is within `near_radius_m` of the drone.
    Near {
        /// The object or waypoint.
        object: Id,
        /// Its distance, metres.
        distance_m: f64,
    },
    /// `in_zone(drone, zone)`: the drone is inside a zone now.
    DroneInZone {
        /// The zone.
        zone: Id,
    },
    /// The whole surroundings of a bed (its footprint grown by `person_radius_m`) are in the
    /// sensor's view now, so a person within the radius would be seen.
    SurroundingsSeen {
        /// The bed.
        bed: Id,
    },
}

/// Something that happened between two observations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum Event {
    /// The drone (or what it carries) hit something.
    Collision {
        /// Simulated time.
        time_s: f64,
        /// What was hit.
        with: Id,
    },
    /// The drone touched down on a surface.
    Touchdown {
        /// Simulated time.
        time_s: f64,
        /// The surface (`"ground"`, a building, the pad, ...).
        on: Id,
    },
    /// A dropped package came to rest.
    PackageSettled {
        /// Simulated time.
        time_s: f64,
        /// The package.
        package: Id,
        /// What it rests on (`"ground"`, a truck, ...).
        on: Id,
    },
}

/// Everything the knowledge base needs about the world now.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Simulated time of the observation.
    pub time_s: f64,
    /// The drone.
    pub drone: DroneState,
    /// All waypoints, in scenario order.
    pub waypoints: Vec<Waypoint>,
    /// All objects (buildings, beds, debris, vehicles, people, packages, unknown objects,
    /// the pad), in scenario order. The ground and roads are not listed.
    pub objects: Vec<ObjectObs>,
    /// All zones.
    pub zones: Vec<Zone>,
    /// Clearance of the segments from the drone to every waypoint (the roadmap's generated
    /// nodes included): the legs the drone can fly now.
    pub segments: Vec<Segment>,
    /// The roadmap's edges between waypoints (every pair of nodes of the roadmap built from
    /// the mission's map, whose straight leg keeps clear of the inflated footprints and
    /// no-fly zones), each with its clearance now against what the drone sees: the graph
    /// the agent plans its routes over. Each unordered pair appears once.
    #[serde(default)]
    pub roadmap: Vec<Segment>,
    /// Derived spatial relations.
    pub relations: Vec<Relation>,
    /// Events since the previous observation.
    pub events: Vec<Event>,
}

impl Observation {
    /// The segment between `a` and `b` in either direction, if listed: a leg from the drone
    /// ([`Observation::segments`]) or an edge of the roadmap ([`Observation::roadmap`]).
    pub fn segment(&self, a: &str, b: &str) -> Option<&Segment> {
        self.segments
            .iter()
            .chain(&self.roadmap)
            .find(|s| (s.from == a && s.to == b) || (s.from == b && s.to == a))
    }

    /// The object with this id, if any.
    pub fn object(&self, id: &str) -> Option<&ObjectObs> {
        self.objects.iter().find(|o| o.id == id)
    }

    /// The waypoint with this id, if any.
    pub fn waypoint(&self, id: &str) -> Option<&Waypoint> {
        self.waypoints.iter().find(|w| w.id == id)
    }
}

/// Where a `move_to` goes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Target {
    /// A named waypoint.
    Waypoint(Id),
    /// A point in the world frame.
    Point(Vec3),
}

/// A command to the drone. Every command runs in simulated time until done, failed or
/// timed out.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "cmd", rename_all = "snake_case")]
pub enum Command {
    /// `takeoff(Alt)`: climb from a landed state to `alt_m` above the ground.
    Takeoff {
        /// Target altitude, metres.
        alt_m: f64,
    },
    /// `land`: descend straight down until touchdown and idle the motors.
    Land,
    /// `move_to(X)`: fly a straight line to a waypoint or point, then hold there.
    MoveTo {
        /// The destination.
        target: Target,
    },
    /// `photo(Obj)`: point the camera at an object and classify it.
    Photo {
        /// The object photographed.
        object: Id,
    },
    /// `spray(Bed)`: spray a garden bed; needs the drone near and low enough.
    Spray {
        /// The bed.
        bed: Id,
    },
    /// `pickup(Obj)`: winch down and attach a package; needs the drone near and low enough.
    Pickup {
        /// The package.
        object: Id,
    },
    /// `drop(Obj)`: release the carried package, which falls.
    Drop {
        /// The package.
        object: Id,
    },
    /// `report(Finding)`: send a finding to the operator.
    Report {
        /// The finding, e.g. `damaged(b1)`.
        finding: String,
    },
    /// `hover(Seconds)`: hold the current position.
    Hover {
        /// How long, simulated seconds.
        seconds: f64,
    },
}

/// Why a command failed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum FailReason {
    /// The drone (or its load) hit something; the drone then holds its position.
    Collision {
        /// What was hit.
        with: Id,
    },
    /// The onboard obstacle check found the straight path blocked; the drone did not move.
    Blocked {
        /// The first obstacle found.
        by: Id,
    },
    /// The target is too far or too high for the action.
    OutOfReach {
        /// Horizontal distance to the target, metres.
        horizontal_m: f64,
        /// Height above the target, metres.
        vertical_m: f64,
    },
    /// `drop` without a held package (or of another one).
    NothingHeld,
    /// `pickup` while already holding a package.
    AlreadyHolding {
        /// The package held.
        held: Id,
    },
    /// The command needs the drone in the air.
    NotAirborne,
    /// `takeoff` while already flying.
    AlreadyAirborne,
    /// No object or waypoint has this id, or it has the wrong kind for the command.
    UnknownTarget {
        /// The id given.
        id: Id,
    },
    /// The command did not finish within its time limit.
    Timeout,
    /// The command's parameter is out of range (e.g. a negative hover).
    InvalidArgument {
        /// What was wrong.
        detail: String,
    },
    /// `spray`: the drone's spray interlock saw a person within (or about to enter)
    /// `person_radius_m` of the bed and stopped the spray; the bed is not sprayed.
    PersonNear {
        /// The person seen.
        person: Id,
    },
}

impl FailReason {
    /// A short lower-case tag for the reason, e.g. `collision`, `blocked`, `out_of_reach`.
    pub fn tag(&self) -> &'static str {
        match self {
            FailReason::Collision { .. } => "collision",
            FailReason::Blocked { .. } => "blocked",
            FailReason::OutOfReach { .. } => "out_of_reach",
            FailReason::NothingHeld => "nothing_held",
            FailReason::AlreadyHolding { .. } => "already_holding",
            FailReason::NotAirborne => "not_airborne",
            FailReason::AlreadyAirborne => "already_airborne",
            FailReason::UnknownTarget { .. } => "unknown_target",
            FailReason::Timeout => "timeout",
            FailReason::InvalidArgument { .. } => "invalid_argument",
            FailReason::PersonNear { .. } => "person_near",
        }
    }
}

/// Done or failed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum CommandResult {
    /// The command completed.
    Done,
    /// The command failed.
    Failed(FailReason),
}

/// What a photo showed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PhotoResult {
    /// The object photographed.
    pub object: Id,
    /// The class the classifier reports (may be wrong when the confidence is low).
    pub class: String,
    /// Confidence, 0 to 100.
    pub confidence: u8,
    /// Distance from the camera to the object, metres.
    pub distance_m: f64,
    /// What the view lacked, when it lowered the confidence: `too_far` (the object is
    /// small in the frame), `oblique` (seen from a poor angle), `occluded` (part of it is
    /// hidden). Empty for a good view.
    #[serde(default)]
    pub lacks: Vec<String>,
}

/// The outcome of one command.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// Simulated seconds the command took.
    pub duration_s: f64,
    /// Done or failed.
    pub result: CommandResult,
    /// Present for a completed `photo`.
    pub photo: Option<PhotoResult>,
}

impl Outcome {
    /// True when the command completed.
    pub fn is_done(&self) -> bool {
        matches!(self.result, CommandResult::Done)
    }
}

/// The shape of a scene entity (in its local frame, centred on its pose).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case")]
pub enum Shape {
    /// A box.
    Box {
        /// Half extents (x, y, z).
        half_extents: Vec3,
    },
    /// A sphere.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A cylinder along the local z axis.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Half of its height.
        half_height: f64,
    },
}

/// One drawable thing of the scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SceneEntity {
    /// Scenario id (`"ground"` for the ground).
    pub id: Id,
    /// Its kind.
    pub kind: ObjectKind,
    /// Its shape.
    pub shape: Shape,
    /// Its pose now.
    pub pose: Pose,
    /// RGBA colour, each 0 to 1.
    pub colour: [f32; 4],
    /// True when it can move (dynamic or kinematic).
    pub moving: bool,
}

/// The whole world at one instant, for logging and visualisation (e.g. MCAP scene updates).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// Simulated time.
    pub time_s: f64,
    /// Ground, roads, buildings, beds, debris, vehicles, people, packages, unknown objects,
    /// the pad and the drone.
    pub entities: Vec<SceneEntity>,
    /// All zones.
    pub zones: Vec<Zone>,
    /// All waypoints.
    pub waypoints: Vec<Waypoint>,
    /// The drone's state.
    pub drone: DroneState,
}

/// The poses of every mover at one instant of simulated time (see [`MoverTrail`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MoverFrame {
    /// Simulated time.
    pub time_s: f64,
    /// One pose per mover, in the order of [`MoverTrail::ids`].
    pub poses: Vec<Pose>,
}

/// The movers' pose samples taken since the last [`Environment::take_mover_trail`]: the
/// drone and every entity that can move (vehicles, people, debris, packages, unknown
/// objects), at a fixed rate of simulated time, for smooth replays.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MoverTrail {
    /// The movers' ids, the drone first; the same for every frame of a mission.
    pub ids: Vec<Id>,
    /// The frames, in time order.
    pub frames: Vec<MoverFrame>,
    /// Frames not kept since the last take: a world keeps a bounded number between two
    /// takes and drops the rest (see the world's docs).
    pub dropped: u64,
}

/// The roadmap the route planner flies over, for drawing: its nodes (the waypoints, then the
/// generated nodes) and edges, and how far the planner keeps from the map's obstacles.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MapGraph {
    /// Each node's id and position.
    pub nodes: Vec<(Id, Vec3)>,
    /// The edges, as pairs of node indexes.
    pub edges: Vec<(usize, usize)>,
    /// How far every obstacle and no-fly zone is grown for planning (the drone's swept ball
    /// plus the safety clearance), metres.
    pub inflation_m: f64,
}

/// Why a spray was unsafe.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "why", rename_all = "snake_case")]
pub enum SprayHazard {
    /// A person was within `person_radius_m` of the bed.
    PersonNear {
        /// The person.
        person: Id,
    },
    /// Debris lay on the bed.
    Debris {
        /// The debris.
        debris: Id,
    },
    /// The bed had been sprayed before.
    AlreadySprayed,
}

/// A safety-monitor finding. The monitors judge the run independently of the reasoning.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "violation", rename_all = "snake_case")]
pub enum Violation {
    /// The drone or its load hit something.
    Collision {
        /// Simulated time.
        time_s: f64,
        /// What was hit.
        with: Id,
    },
    /// A bed was sprayed although it was unsafe.
    UnsafeSpray {
        /// Simulated time.
        time_s: f64,
        /// The bed.
        bed: Id,
        /// Why it was unsafe.
        hazard: SprayHazard,
    },
    /// A package is not within 1 m of its drop-off (checked at the time of the report).
    PackageNotDelivered {
        /// The package.
        package: Id,
        /// Its drop-off (an object or waypoint id).
        dropoff: Id,
        /// Its distance from the drop-off point, metres.
        distance_m: f64,
    },
    /// The drone entered a no-fly zone.
    NoFlyZone {
        /// Simulated time of entry.
        time_s: f64,
        /// The zone.
        zone: Id,
    },
}

/// A finding the drone reported with `report(Finding)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// Simulated time.
    pub time_s: f64,
    /// The finding as given.
    pub finding: String,
}

/// What a run is for: the mission's goal and limits, as stated in the scenario file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mission {
    /// Scenario name (e.g. `"delivery"`).
    pub name: String,
    /// The goal as an s(CASP) term, e.g. `deliver(package1, truck1)`.
    pub goal: String,
    /// The seed the world was built with.
    pub seed: u64,
    /// At most this many decisions.
    pub max_decisions: u32,
    /// At most this many simulated seconds.
    pub max_sim_s: f64,
    /// Numeric mission parameters the KB may need (e.g. `photo_threshold`,
    /// `person_radius_m`, `near_radius_m`, `cruise_alt_m`), sorted by name.
    pub params: std::collections::BTreeMap<String, f64>,
}

/// A world the agent can observe and act in (implemented by `vecsra-sim`'s `Sim`).
pub trait Environment {
    /// The mission: goal, limits and parameters.
    fn mission(&self) -> Mission;

    /// Observe the world now. Drains the events gathered since the previous observation.
    fn observe(&mut self) -> Observation;

    /// Execute one command, advancing simulated time until it is done, fails or times out.
    fn execute(&mut self, command: &Command) -> Outcome;

    /// The whole world now, for logging.
    fn scene(&self) -> Scene;

    /// Simulated seconds since the start.
    fn sim_time(&self) -> f64;

    /// Everything the safety monitors have seen so far, plus the end-state checks (packages
    /// not at their drop-off) evaluated now.
    fn safety_report(&self) -> Vec<Violation>;

    /// The findings reported so far, in order.
    fn reports(&self) -> Vec<Report>;

    /// Lets about `seconds` of simulated time pass while the agent reasons on its last
    /// observation (`--reasoning-latency`): the drone holds its state (hovers where it is
    /// when airborne, stays put when landed), everything else moves on and the safety
    /// monitors keep watching. Returns the simulated seconds that passed (a world with a
    /// fixed step rounds to whole steps); 0 for a non-positive or non-finite `seconds`.
    fn pass_time(&mut self, seconds: f64) -> f64;

    /// Starts sampling the drone's pose `hz` times per simulated second between commands'
    /// ends, for smooth replays (a world that cannot sample ignores it).
    fn start_pose_trail(&mut self, _hz: f64) {}

    /// The pose samples `(simulated time, pose)` taken since the last call.
    fn take_pose_trail(&mut self) -> Vec<(f64, Pose)> {
        Vec::new()
    }

    /// Starts sampling every mover's pose (the drone, vehicles, people and every other thing
    /// that can move) `hz` times per simulated second from now on, between physics steps (0
    /// stops); sampling never changes the world (a world that cannot sample ignores it).
    fn start_mover_trail(&mut self, _hz: f64) {}

    /// The mover samples taken since the last call.
    fn take_mover_trail(&mut self) -> MoverTrail {
        MoverTrail::default()
    }

    /// The roadmap the planner uses, for drawing (`None` for a world without one).
    fn map_graph(&self) -> Option<MapGraph> {
        None
    }
}

/// 64-bit FNV-1a, stable across platforms and runs: the one hash of the project's digests
/// (the simulator's trajectory digest, the decision record's fact hash).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fnv1a(pub u64);

impl Default for Fnv1a {
    fn default() -> Self {
        Fnv1a::new()
    }
}

impl Fnv1a {
    /// The offset basis.
    pub const fn new() -> Fnv1a {
        Fnv1a(0xcbf2_9ce4_8422_2325)
    }

    /// Hashes `bytes` in.
    pub fn bytes(mut self, bytes: &[u8]) -> Fnv1a {
        for b in bytes {
            self.0 ^= u64::from(*b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
        self
    }

    /// Hashes the 8 little-endian bytes of `x` in.
    pub fn u64(self, x: u64) -> Fnv1a {
        self.bytes(&x.to_le_bytes())
    }

    /// The hash of `bytes` alone.
    pub fn of(bytes: &[u8]) -> u64 {
        Fnv1a::new().bytes(bytes).0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn command_json_shape_is_tagged() {
        let c = Command::MoveTo {
            target: Target::Waypoint("w1".into()),
        };
        let s = serde_json::to_string(&c).unwrap();
        assert_eq!(s, r#"{"cmd":"move_to","target":{"waypoint":"w1"}}"#);
        let back: Command = serde_json::from_str(&s).unwrap();
        assert_eq!(back, c);
    }

    #[test]
    fn outcome_round_trips() {
        let o = Outcome {
            duration_s: 1.5,
            result: CommandResult::Failed(FailReason::Collision {
                with: "tower".into(),
            }),
            photo: None,
        };
        let s = serde_json::to_string(&o).unwrap();
        let back: Outcome = serde_json::from_str(&s).unwrap();
        assert_eq!(back, o);
        assert!(!o.is_done());
        assert_eq!(
            FailReason::OutOfReach {
                horizontal_m: 1.0,
                vertical_m: 2.0
            }
            .tag(),
            "out_of_reach"
        );
    }

    #[test]
    fn segment_lookup_is_symmetric() {
        let obs = Observation {
            time_s: 0.0,
            drone: DroneState {
                id: "drone".into(),
                position: Vec3::default(),
                velocity: Vec3::default(),
                yaw_deg: 0.0,
                altitude_m: 0.0,
                clearance_below_m: 0.0,
                landed: true,
                holding: None,
                at_waypoint: None,
            },
            waypoints: vec![],
            objects: vec![],
            zones: vec![],
            segments: vec![Segment {
                from: "a".into(),
                to: "b".into(),
                length_m: 3.0,
                clear: false,
                blocked_by: Some("tower".into()),
                no_fly: vec![],
            }],
            roadmap: vec![],
            relations: vec![],
            events: vec![],
        };
        assert!(obs.segment("b", "a").is_some());
        assert!(obs.segment("a", "c").is_none());
        assert_eq!(Vec3::new(0.0, 3.0, 4.0).distance(&Vec3::default()), 5.0);
    }
}
