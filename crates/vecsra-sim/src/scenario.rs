//! Scenario files: one shared city layout plus one mission file per task (see
//! `scenarios/README.md` for the format).
//!
//! Files are read with serde and `deny_unknown_fields`; every error names the file, the line,
//! the column and the field. After parsing, the mission's overrides are applied to the layout,
//! every cross reference is checked (`on = "b1"`, waypoint targets, deliveries) and every
//! object id the goal term mentions must exist, all before a world is built.
//!
//! Fields may be ranged ([`Ranged`], issue 17): a loaded [`Scenario`] is the world the files
//! state; [`Scenario::draw`] gives the stated world or one drawn from a seed.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use toml::Spanned;
use vecsra_env::{WaypointRole, ZoneKind};

use crate::error::SimError;
pub use crate::ranged::{Choice, Ranged};
use crate::rng::Rng;

macro_rules! params {
    ($($(#[$doc:meta])* $name:ident = $default:expr;)*) => {
        /// Numeric parameters of the world and its perception, with defaults; a layout and a
        /// mission may each override any of them in a `[params]` table.
        #[derive(Clone, Debug, PartialEq, Serialize)]
        pub struct Params {
            $($(#[$doc])* pub $name: f64,)*
        }

        impl Default for Params {
            fn default() -> Self {
                Self { $($name: $default,)* }
            }
        }

        /// A `[params]` table: any subset of [`Params`], each value plain or ranged.
        #[derive(Clone, Debug, Default, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct ParamsPatch {
            $($(#[$doc])* pub $name: Option<Ranged<f64>>,)*
        }

        impl ParamsPatch {
            /// The parameters this patch sets, by name.
            pub fn entries(&self) -> Vec<(&'static str, &Ranged<f64>)> {
                let mut out = Vec::new();
                $(if let Some(v) = &self.$name { out.push((stringify!($name), v)); })*
                out
            }
        }

        impl Params {
            /// Applies the values a patch sets (the stated ones).
            pub fn apply(&mut self, patch: &ParamsPatch) {
                $(if let Some(v) = &patch.$name { self.$name = v.stated; })*
            }

            /// Sets a parameter by name; false for an unknown name.
            pub fn set(&mut self, name: &str, value: f64) -> bool {
                match name {
                    $(stringify!($name) => self.$name = value,)*
                    _ => return false,
                }
                true
            }

            /// All parameters by name, sorted.
            pub fn to_map(&self) -> BTreeMap<String, f64> {
                let mut m = BTreeMap::new();
                $(m.insert(stringify!($name).to_string(), self.$name);)*
                m
            }
        }
    };
}

params! {
    /// Maximum horizontal speed, m/s.
    max_speed_h = 8.0;
    /// Maximum vertical speed, m/s.
    max_speed_v = 3.0;
    /// Maximum horizontal acceleration, m/s².
    max_accel_h = 4.0;
    /// Maximum vertical acceleration, m/s².
    max_accel_v = 3.0;
    /// Maximum thrust over the drone's weight.
    max_thrust_ratio = 2.5;
    /// Radius of the drone's ball collider, m.
    drone_radius_m = 0.4;
    /// Mass of the drone, kg.
    drone_mass_kg = 1.5;
    /// Extra radius added to the drone's collider for segment clearance, m.
    segment_margin_m = 0.4;
    /// Longest waypoint-to-waypoint segment listed in observations, m.
    segment_max_m = 110.0;
    /// `near(drone, X)` holds within this distance, m.
    near_radius_m = 4.0;
    /// The drone is at a waypoint within this distance, m.
    at_radius_m = 1.0;
    /// `person_within(bed, person, R)` radius R, m.
    person_radius_m = 5.0;
    /// The photo confidence the mission deems sufficient (informational for the KB), 0..100.
    photo_threshold = 80.0;
    /// Camera field of view, degrees.
    camera_fov_deg = 60.0;
    /// Spread of the photo confidence noise (about one standard deviation), points.
    photo_noise = 3.0;
    /// Beyond this distance a photo sees nothing, m.
    camera_range_m = 150.0;
    /// The perception sensor (what yields objects and relations): range, m.
    sensor_range_m = 80.0;
    /// Its horizontal field of view, degrees, centred on the drone's heading (360: all round).
    sensor_hfov_deg = 360.0;
    /// Its vertical field of view, degrees, centred on `sensor_pitch_deg`.
    sensor_vfov_deg = 100.0;
    /// Elevation of the sensor's axis, degrees (negative: below the horizon).
    sensor_pitch_deg = -40.0;
    /// Spread of the perceived position of a moving or loose object at the sensor's range, m.
    sensor_noise_m = 0.3;
    /// How old a full view of a bed's surroundings may be for the KB to rely on it, s.
    belief_max_age_s = 30.0;
    /// A spray needs the drone within this horizontal distance of the bed's footprint, m.
    spray_reach_m = 1.5;
    /// A spray needs the drone's underside at most this high above the bed, m.
    spray_max_height_m = 4.0;
    /// A pickup needs the drone within this horizontal distance of the package, m.
    pickup_reach_m = 1.5;
    /// A pickup needs the drone's underside at most this high above the package, m.
    pickup_max_height_m = 3.0;
    /// Usual cruise altitude (informational for the KB), m.
    cruise_alt_m = 10.0;
    /// A package counts as delivered within this distance of its drop-off point, m.
    delivery_tolerance_m = 1.0;
    /// Contact with a surface faster than this counts as a collision even when landing, m/s.
    touchdown_max_speed = 2.5;
    /// Weather: ambient light relative to full daylight (1). Dimmer light needs the object
    /// larger in the frame for the same photo confidence (the size scale grows as
    /// `1/sqrt(light)`) and makes the photo noisier by the same factor.
    light = 1.0;
    /// Weather: meteorological visibility, m (10000: clear air). Below 10000 the sensor and
    /// the camera see no farther, and a photo at distance d loses `(d/visibility)^2` of its
    /// confidence to haze.
    visibility_m = 10000.0;
    /// Weather: mean wind speed, m/s (a steady push on the drone, drag over its area).
    wind_mps = 0.0;
    /// Weather: the direction the wind blows towards, degrees counter-clockwise from east.
    wind_dir_deg = 0.0;
    /// Weather: gust amplitude, m/s, varying smoothly with time from the world's seed.
    gust_mps = 0.0;
}

/// The parameters that describe the weather, not the mission or the drone: the world holds
/// them, the monitors see their effect, and the agent is not told them
/// ([`Params::mission_map`]). A drone meets them only through its photos, its sensor and its
/// flight.
pub const WEATHER_PARAMS: [&str; 5] = [
    "light",
    "visibility_m",
    "wind_mps",
    "wind_dir_deg",
    "gust_mps",
];

impl Params {
    /// The parameters the mission gives the agent: all but the weather ([`WEATHER_PARAMS`]).
    pub fn mission_map(&self) -> BTreeMap<String, f64> {
        let mut m = self.to_map();
        for w in WEATHER_PARAMS {
            m.remove(w);
        }
        m
    }
}

/// A position: `[x, y]` (resting on the ground, or on `on`) or `[x, y, z]` (the centre).
type PosSpec = Ranged<Vec<f64>>;

/// How many copies of an entity (see `scenarios/README.md`): absent means one.
type CountSpec = Option<Ranged<u32>>;

/// A ground rectangle or a road.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct GroundSpec {
    /// Size of the ground plane (x, y), m.
    pub size: [f64; 2],
}

/// The drone's identity and start.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DroneSpec {
    /// Its id (default `drone`).
    #[serde(default = "default_drone_id")]
    pub id: String,
    /// The pad object it starts landed on.
    pub pad: Spanned<String>,
}

fn default_drone_id() -> String {
    "drone".into()
}

/// The landing pad.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PadSpec {
    /// Its id.
    pub id: String,
    /// Centre on the ground (x, y).
    pub pos: [f64; 2],
    /// Side length, m.
    #[serde(default = "default_pad_size")]
    pub size: f64,
}

fn default_pad_size() -> f64 {
    2.0
}

/// A road (drawn only; no collider).
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RoadSpec {
    /// Its id.
    pub id: String,
    /// One end (x, y).
    pub from: [f64; 2],
    /// The other end (x, y).
    pub to: [f64; 2],
    /// Width, m.
    #[serde(default = "default_road_width")]
    pub width: f64,
}

fn default_road_width() -> f64 {
    8.0
}

/// A static building: a box on the ground.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BuildingSpec {
    /// Its id.
    pub id: String,
    /// Footprint centre (x, y); may be ranged.
    pub center: Ranged<[f64; 2]>,
    /// Footprint size (x, y), m.
    pub size: [f64; 2],
    /// Height, m; may be ranged.
    pub height: Ranged<f64>,
    /// Colour `#rrggbb`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub colour: Option<String>,
}

/// A garden bed: a low static box.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct BedSpec {
    /// Its id.
    pub id: String,
    /// Footprint centre (x, y); may be ranged.
    pub center: Ranged<[f64; 2]>,
    /// Footprint size (x, y), m.
    pub size: [f64; 2],
    /// Height, m.
    #[serde(default = "default_bed_height")]
    pub height: f64,
}

fn default_bed_height() -> f64 {
    0.3
}

/// A dynamic object: debris, a package or an unknown object.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ThingSpec {
    /// Its id (copies 2.. of a counted entity get `_2`, `_3`, ...).
    pub id: String,
    /// How many copies (may be ranged; default one).
    #[serde(default, skip_serializing)]
    pub count: CountSpec,
    /// Position (see [`PosSpec`]); may be ranged.
    pub pos: PosSpec,
    /// Rest on top of this building, bed, vehicle or truck (then `pos` is `[x, y]`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub on: Option<Spanned<String>>,
    /// Box size (x, y, z), m; ignored when `radius` is set.
    #[serde(default = "default_thing_size")]
    pub size: [f64; 3],
    /// Make it a sphere of this radius instead of a box (rocks).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Mass, kg.
    #[serde(default = "default_thing_mass")]
    pub mass_kg: f64,
    /// True class (unknown objects; default: the kind).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub class: Option<String>,
    /// Classes a low-confidence photo may report instead.
    #[serde(default)]
    pub confusers: Vec<String>,
    /// The direction (degrees from east) the object is best seen from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub facing_deg: Option<Ranged<f64>>,
}

fn default_thing_size() -> [f64; 3] {
    [0.5, 0.5, 0.5]
}

fn default_thing_mass() -> f64 {
    1.0
}

/// How a mover follows its path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PathMode {
    /// Drive to the end and stop.
    #[default]
    Once,
    /// Restart from the first point.
    Loop,
    /// Walk back and forth.
    PingPong,
}

/// A kinematic mover: a vehicle, truck or person.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MoverSpec {
    /// Its id (copies 2.. of a counted entity get `_2`, `_3`, ...).
    pub id: String,
    /// How many copies (may be ranged; default one).
    #[serde(default, skip_serializing)]
    pub count: CountSpec,
    /// `car` or `truck` for vehicles; ignored for people.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    /// Start position on the ground (x, y); may be ranged.
    pub pos: Ranged<[f64; 2]>,
    /// Heading when parked, degrees from east.
    #[serde(default)]
    pub yaw_deg: f64,
    /// Size (length, width, height), m; people use (diameter, diameter, height).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 3]>,
    /// Further path points after `pos` (x, y); each may be ranged.
    #[serde(default)]
    pub path: Vec<Ranged<[f64; 2]>>,
    /// Speed along the path, m/s; may be ranged.
    #[serde(default = "zero")]
    pub speed_mps: Ranged<f64>,
    /// When it starts moving, simulated s; may be ranged.
    #[serde(default = "zero")]
    pub start_s: Ranged<f64>,
    /// How it follows the path.
    #[serde(default)]
    pub mode: PathMode,
}

fn zero() -> Ranged<f64> {
    Ranged::plain(0.0)
}

/// A zone.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ZoneSpec {
    /// Its id.
    pub id: String,
    /// `no_fly`, `no_driving` or `search`.
    pub kind: ZoneKind,
    /// South-west corner (x, y).
    pub min: [f64; 2],
    /// North-east corner (x, y).
    pub max: [f64; 2],
    /// Upper bound, m.
    #[serde(default = "default_ceiling")]
    pub ceiling_m: f64,
    /// A displacement of the whole zone (x, y), usually ranged round `[0, 0]`: a drawn world
    /// moves `min` and `max` by it (and the waypoints that serve the zone follow).
    #[serde(default, skip_serializing)]
    pub shift: Option<Ranged<[f64; 2]>>,
}

fn default_ceiling() -> f64 {
    500.0
}

/// A named point in the air.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointSpec {
    /// Its id.
    pub id: String,
    /// Position (x, y, z). A waypoint with a `target` moves with it: when the target is
    /// drawn elsewhere, the waypoint is shifted by the same horizontal displacement.
    pub pos: [f64; 3],
    /// What it is for.
    #[serde(default = "default_role")]
    pub role: WaypointRole,
    /// The object or zone it serves.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<Spanned<String>>,
    /// Building side for viewpoints.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub side: Option<String>,
}

fn default_role() -> WaypointRole {
    WaypointRole::Transit
}

/// An entity with an id.
pub trait Named {
    /// Its id.
    fn id(&self) -> &str;
    /// Renames it (a counted copy).
    fn rename(&mut self, id: String);
}

macro_rules! named {
    ($($t:ty),*) => {$(
        impl Named for $t {
            fn id(&self) -> &str {
                &self.id
            }
            fn rename(&mut self, id: String) {
                self.id = id;
            }
        }
    )*};
}
named!(
    RoadSpec,
    BuildingSpec,
    ZoneSpec,
    WaypointSpec,
    BedSpec,
    ThingSpec,
    MoverSpec
);

/// One entity of a list: what drawing needs to know of it (fixed entities draw nothing).
pub trait Spec: Named + Clone {
    /// How many copies it stands for.
    fn count(&self) -> Option<&Ranged<u32>> {
        None
    }
    /// Draws its ranged fields (`None`: the stated values).
    fn draw(&mut self, _rng: Option<&mut Rng>) {}
    /// Whether it has a ranged field (other than `count`).
    fn is_ranged(&self) -> bool {
        false
    }
    /// Its horizontal displacement from the stated position.
    fn displacement(&self) -> [f64; 2] {
        [0.0, 0.0]
    }
}

fn offset(now: &[f64], stated: &[f64]) -> [f64; 2] {
    [now[0] - stated[0], now[1] - stated[1]]
}

impl Spec for RoadSpec {}
impl Spec for BuildingSpec {
    fn draw(&mut self, mut rng: Option<&mut Rng>) {
        self.center.draw(rng.as_deref_mut());
        self.height.draw(rng);
    }
    fn is_ranged(&self) -> bool {
        self.center.is_ranged() || self.height.is_ranged()
    }
    fn displacement(&self) -> [f64; 2] {
        offset(&self.center.value, &self.center.stated)
    }
}
impl Spec for ZoneSpec {
    fn draw(&mut self, rng: Option<&mut Rng>) {
        if let Some(shift) = &mut self.shift {
            shift.draw(rng);
            let d = offset(&shift.value, &shift.stated);
            for (m, dd) in self.min.iter_mut().zip(d) {
                *m += dd;
            }
            for (m, dd) in self.max.iter_mut().zip(d) {
                *m += dd;
            }
        }
    }
    fn is_ranged(&self) -> bool {
        self.shift.as_ref().is_some_and(Ranged::is_ranged)
    }
    fn displacement(&self) -> [f64; 2] {
        self.shift
            .as_ref()
            .map_or([0.0, 0.0], |s| offset(&s.value, &s.stated))
    }
}
impl Spec for WaypointSpec {}

impl Spec for BedSpec {
    fn draw(&mut self, rng: Option<&mut Rng>) {
        self.center.draw(rng);
    }
    fn is_ranged(&self) -> bool {
        self.center.is_ranged()
    }
    fn displacement(&self) -> [f64; 2] {
        offset(&self.center.value, &self.center.stated)
    }
}

impl Spec for ThingSpec {
    fn count(&self) -> Option<&Ranged<u32>> {
        self.count.as_ref()
    }
    fn draw(&mut self, mut rng: Option<&mut Rng>) {
        self.pos.draw(rng.as_deref_mut());
        if let Some(f) = &mut self.facing_deg {
            f.draw(rng);
        }
    }
    fn is_ranged(&self) -> bool {
        self.pos.is_ranged() || self.facing_deg.as_ref().is_some_and(Ranged::is_ranged)
    }
    fn displacement(&self) -> [f64; 2] {
        offset(&self.pos.value, &self.pos.stated)
    }
}

impl Spec for MoverSpec {
    fn count(&self) -> Option<&Ranged<u32>> {
        self.count.as_ref()
    }
    fn draw(&mut self, mut rng: Option<&mut Rng>) {
        self.pos.draw(rng.as_deref_mut());
        for p in &mut self.path {
            p.draw(rng.as_deref_mut());
        }
        self.speed_mps.draw(rng.as_deref_mut());
        self.start_s.draw(rng);
    }
    fn is_ranged(&self) -> bool {
        self.pos.is_ranged()
            || self.path.iter().any(Ranged::is_ranged)
            || self.speed_mps.is_ranged()
            || self.start_s.is_ranged()
    }
    fn displacement(&self) -> [f64; 2] {
        offset(&self.pos.value, &self.pos.stated)
    }
}

/// The copies a list of entities stands for: each entity `count` times (drawn, or stated
/// when `rng` is `None`), copy k >= 2 named `{id}_{k}`, each copy's fields drawn on its own.
fn expand<T: Spec>(list: &[T], mut rng: Option<&mut Rng>) -> Vec<T> {
    let mut out = Vec::new();
    for e in list {
        let n = match e.count() {
            Some(c) => {
                let mut c = c.clone();
                c.draw(rng.as_deref_mut());
                c.value
            }
            None => 1,
        };
        for k in 1..=n {
            let mut copy = e.clone();
            if k > 1 {
                copy.rename(format!("{}_{k}", e.id()));
            }
            copy.draw(rng.as_deref_mut());
            out.push(copy);
        }
    }
    out
}

macro_rules! entity_lists {
    ($($(#[$doc:meta])* $list:ident: $ty:ty,)*) => {
        /// The entity lists a layout holds and a mission may add to.
        #[derive(Clone, Debug, Default, Deserialize, Serialize)]
        #[serde(deny_unknown_fields)]
        pub struct Entities {
            $($(#[$doc])* #[serde(default)] pub $list: Vec<$ty>,)*
        }

        /// A city layout file: a name, the ground, `[params]`, the drone and its pad, and the
        /// entity lists of [`Entities`].
        #[derive(Clone, Debug, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct LayoutFile {
            /// Layout name.
            pub name: String,
            /// Ground plane.
            pub ground: Option<GroundSpec>,
            /// Parameter overrides.
            #[serde(default)]
            pub params: ParamsPatch,
            /// The drone.
            pub drone: DroneSpec,
            /// The landing pad.
            pub pad: PadSpec,
            $($(#[$doc])* #[serde(default)] pub $list: Vec<$ty>,)*
        }

        impl LayoutFile {
            /// Takes the entity lists out of the layout.
            pub fn take_entities(&mut self) -> Entities {
                Entities { $($list: std::mem::take(&mut self.$list),)* }
            }
        }

        impl Entities {
            /// Every entity's id with the field it is given in (`buildings.id`), list by list.
            pub fn ids(&self) -> Vec<(&str, &'static str)> {
                let mut out = Vec::new();
                $(out.extend(self.$list.iter().map(|e| (e.id(), concat!(stringify!($list), ".id"))));)*
                out
            }

            /// Appends the entities of `other`, list by list.
            pub fn extend(&mut self, other: Entities) {
                $(self.$list.extend(other.$list);)*
            }

            /// Removes the entity `id`; false when there is none.
            pub fn remove(&mut self, id: &str) -> bool {
                let mut found = false;
                $(
                    let before = self.$list.len();
                    self.$list.retain(|x| x.id() != id);
                    found |= self.$list.len() != before;
                )*
                found
            }

            /// The copies these entities stand for (see [`expand`]).
            fn expand(&self, mut rng: Option<&mut Rng>) -> Entities {
                Entities {
                    $($list: expand(&self.$list, rng.as_deref_mut()),)*
                }
            }

            /// The horizontal displacement of every entity from its stated position.
            fn displacements(&self) -> HashMap<String, [f64; 2]> {
                let mut out = HashMap::new();
                $(for e in &self.$list {
                    let d = e.displacement();
                    if d != [0.0, 0.0] {
                        out.insert(e.id().to_string(), d);
                    }
                })*
                out
            }

            /// Whether any field of any entity is ranged.
            pub fn is_ranged(&self) -> bool {
                false $(|| self.$list.iter().any(|e| e.is_ranged() || e.count().is_some_and(Ranged::is_ranged)))*
            }
        }
    };
}

entity_lists! {
    /// Roads.
    roads: RoadSpec,
    /// Buildings.
    buildings: BuildingSpec,
    /// Garden beds.
    beds: BedSpec,
    /// Rocks and rubble.
    debris: ThingSpec,
    /// Cars and trucks.
    vehicles: MoverSpec,
    /// People.
    people: MoverSpec,
    /// Packages.
    packages: ThingSpec,
    /// Unknown objects to inspect.
    objects: ThingSpec,
    /// Zones.
    zones: ZoneSpec,
    /// Waypoints.
    waypoints: WaypointSpec,
}

/// Mission limits.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// At most this many decisions.
    pub max_decisions: u32,
    /// At most this many simulated seconds.
    pub max_sim_s: f64,
}

/// A change to one entity of the layout.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetSpec {
    /// The entity changed.
    pub id: Spanned<String>,
    /// New position (same form as the entity's own `pos`/`center`); may be ranged.
    pub pos: Option<Ranged<Vec<f64>>>,
    /// New start time (movers); may be ranged.
    pub start_s: Option<Ranged<f64>>,
    /// New speed (movers); may be ranged.
    pub speed_mps: Option<Ranged<f64>>,
    /// New path (movers).
    pub path: Option<Vec<Ranged<[f64; 2]>>>,
    /// New count (debris, packages, objects, vehicles, people); may be ranged.
    pub count: Option<Ranged<u32>>,
}
/// Where a package must end up.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeliverySpec {
    /// The package.
    pub package: Spanned<String>,
    /// The receiving object (its top centre) or waypoint (the ground below it).
    pub to: Spanned<String>,
}

/// A mission file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MissionFile {
    /// Scenario name.
    pub name: String,
    /// One-paragraph description.
    #[serde(default)]
    pub description: String,
    /// The layout file name (without `.toml`), next to the mission file.
    pub layout: String,
    /// The goal as an s(CASP) term.
    pub goal: Spanned<String>,
    /// Seed of the world's random generator.
    pub seed: u64,
    /// Limits.
    pub limits: Limits,
    /// Parameter overrides (on top of the layout's).
    #[serde(default)]
    pub params: ParamsPatch,
    /// Layout entities removed.
    #[serde(default)]
    pub remove: Vec<Spanned<String>>,
    /// Changes to layout entities.
    #[serde(default)]
    pub set: Vec<SetSpec>,
    /// Entities added to the layout.
    #[serde(default)]
    pub add: Entities,
    /// Packages that must end at a drop-off (checked by the safety monitors).
    #[serde(default)]
    pub deliveries: Vec<DeliverySpec>,
    /// Whether the goal can be reached, as its author (or `vecsra-cli gen`) knows it; a
    /// sweep checks that an infeasible mission ends `infeasible`.
    pub feasible: Option<bool>,
    /// Why the goal can or cannot be reached.
    pub feasible_reason: Option<String>,
}

/// A resolved delivery requirement.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Delivery {
    /// The package.
    pub package: String,
    /// Its drop-off object or waypoint.
    pub to: String,
}

/// A loaded, validated scenario: layout with the mission's overrides applied.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Scenario name.
    pub name: String,
    /// Description.
    pub description: String,
    /// The mission file.
    pub path: PathBuf,
    /// The goal term.
    pub goal: String,
    /// Default seed.
    pub seed: u64,
    /// Limits.
    pub limits: Limits,
    /// Parameters (defaults, then layout, then mission).
    pub params: Params,
    /// Ground size.
    pub ground_size: [f64; 2],
    /// The drone.
    pub drone_id: String,
    /// The pad.
    pub pad: PadSpec,
    /// The world's entities.
    pub entities: Entities,
    /// Delivery requirements.
    pub deliveries: Vec<Delivery>,
    /// Whether the goal can be reached, if the mission says (`feasible`), with the reason.
    pub feasible: Option<(bool, String)>,
    /// The entities as the files give them, before counts are expanded and ranges drawn.
    pub template: Entities,
    /// The ranged parameters (the layout's, then the mission's), by name.
    pub ranged_params: BTreeMap<String, Ranged<f64>>,
    /// The seed the world was drawn from (`None`: the stated world).
    pub drawn_from: Option<u64>,
}

/// The names of the bundled missions (not layouts), sorted; their files are embedded
/// ([`crate::bundle`]).
pub const BUNDLED: [&str; 5] = [
    "debris",
    "delivery",
    "inspection",
    "spraying",
    "trespassers",
];

/// The bundled scenarios as `(name, goal)`, sorted by name.
pub fn bundled_scenarios() -> Result<Vec<(String, String)>, SimError> {
    BUNDLED
        .iter()
        .map(|n| load_scenario(n).map(|s| (s.name, s.goal)))
        .collect()
}

/// Loads a scenario by bundled name (e.g. `delivery`, from the copy embedded in the binary)
/// or by path to a mission file (its layout is read from the same directory). A bundled name
/// wins over a file of the same name without `.toml`; `./delivery` names the file.
///
/// # Errors
/// [`SimError::UnknownScenario`] for a name that is neither bundled nor a path,
/// [`SimError::File`] for a path that cannot be read (missing, a directory, a device, not
/// UTF-8), [`SimError::Input`] for anything wrong inside the files.
pub fn load_scenario(name_or_path: &str) -> Result<Scenario, SimError> {
    if BUNDLED.contains(&name_or_path) {
        return load_scenario_file(&crate::bundle::path(&format!(
            "scenarios/{name_or_path}.toml"
        )));
    }
    let path = Path::new(name_or_path);
    let looks_like_path = name_or_path.ends_with(".toml")
        || name_or_path.contains('/')
        || name_or_path.contains(std::path::MAIN_SEPARATOR);
    if looks_like_path || crate::bundle::exists(path) {
        return load_scenario_file(path);
    }
    Err(SimError::UnknownScenario {
        name: name_or_path.to_string(),
        available: BUNDLED.join(", "),
    })
}

/// Loads a mission file and its layout from explicit paths (on disk, or bundled paths such
/// as `bundled:scenarios/delivery.toml`).
///
/// # Errors
/// As [`load_scenario`].
pub fn load_scenario_file(path: &Path) -> Result<Scenario, SimError> {
    let path = crate::bundle::normalize(path);
    let msrc = crate::bundle::read_source(&path)?;
    let mission: MissionFile = parse_text(&path, &msrc)?;
    let layout_path = layout_path_of(&path, &mission);
    let lsrc = crate::bundle::read_source(&layout_path)?;
    let layout: LayoutFile = parse_text(&layout_path, &lsrc)?;
    // Ranged fields are checked as they are parsed; their bounds are checked here as numbers.
    crate::validate::numbers(&path, &msrc)?;
    crate::validate::numbers(&layout_path, &lsrc)?;
    resolve(&path, &msrc, mission, &layout_path, &lsrc, layout)
}

/// Loads a mission and its layout from texts held in memory (a generated world,
/// [`crate::procgen`]); the paths only name them in messages, and the mission's `layout` must
/// name `layout_path`'s file.
///
/// # Errors
/// [`SimError::Input`] for anything wrong inside the texts, as for files.
pub fn load_scenario_sources(
    mission_path: &Path,
    mission_src: &str,
    layout_path: &Path,
    layout_src: &str,
) -> Result<Scenario, SimError> {
    let mission: MissionFile = parse_text(mission_path, mission_src)?;
    let expected = layout_path_of(mission_path, &mission);
    if expected != crate::bundle::normalize(layout_path) {
        return Err(input_error(
            mission_path,
            mission_src,
            0..0,
            "layout".into(),
            format!(
                "the layout `{}` is not the one given ({})",
                mission.layout,
                layout_path.display()
            ),
        ));
    }
    let layout: LayoutFile = parse_text(layout_path, layout_src)?;
    crate::validate::numbers(mission_path, mission_src)?;
    crate::validate::numbers(layout_path, layout_src)?;
    resolve(
        mission_path,
        mission_src,
        mission,
        layout_path,
        layout_src,
        layout,
    )
}

/// The layout file a mission names: `NAME.toml` next to the mission file.
fn layout_path_of(mission_path: &Path, mission: &MissionFile) -> PathBuf {
    crate::bundle::normalize(
        &mission_path
            .parent()
            .unwrap_or(Path::new("."))
            .join(format!("{}.toml", mission.layout)),
    )
}

fn parse_text<T: serde::de::DeserializeOwned>(path: &Path, src: &str) -> Result<T, SimError> {
    match toml::from_str::<T>(src) {
        Ok(v) => Ok(v),
        Err(e) => {
            let span = e.span().unwrap_or(0..0);
            let field = field_at(src, &span, e.message());
            Err(input_error(path, src, span, field, e.message().to_string()))
        }
    }
}

/// A located input error.
pub(crate) fn input_error(
    path: &Path,
    src: &str,
    span: Range<usize>,
    field: String,
    message: String,
) -> SimError {
    let (line, column) = line_col(src, span.start);
    SimError::Input {
        file: path.to_path_buf(),
        line,
        column,
        field,
        message: message.trim().trim_end_matches('.').to_string(),
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(src.len());
    let before = &src[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = src[line_start..offset].chars().count() + 1;
    (line, column)
}

/// The dotted field name an error at `span` refers to: a field named in the message, else
/// the key of the line, prefixed with the enclosing table header.
fn field_at(src: &str, span: &Range<usize>, message: &str) -> String {
    let start = span.start.min(src.len());
    let before = &src[..start];
    let header = before
        .lines()
        .rev()
        .find_map(|l| {
            let t = l.trim();
            t.starts_with('[')
                .then(|| t.trim_matches(|c| c == '[' || c == ']').trim().to_string())
        })
        .unwrap_or_default();
    let from_msg = message
        .split_once("field `")
        .and_then(|(_, rest)| rest.split_once('`'))
        .map(|(f, _)| f.to_string());
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line_end = src[start..].find('\n').map_or(src.len(), |i| start + i);
    let line = &src[line_start..line_end];
    let from_line = line
        .split_once('=')
        .map(|(k, _)| k.trim().trim_start_matches('{').trim().to_string())
        .filter(|k| !k.is_empty() && !k.starts_with('['));
    // A field named in the message inside an inline table (`pos = { value = ..., x = ... }`)
    // is a field of the line's key.
    let in_inline = line
        .split_once('=')
        .is_some_and(|(_, v)| v.trim_start().starts_with('{'));
    let key = match (from_msg, from_line) {
        (Some(m), Some(l)) if in_inline && m != l => format!("{l}.{m}"),
        (m, l) => m.or(l).unwrap_or_default(),
    };
    match (header.is_empty(), key.is_empty()) {
        (true, true) => "(top level)".into(),
        (true, false) => key,
        (false, true) => header,
        (false, false) => format!("{header}.{key}"),
    }
}

/// Which file a check failure points into.
struct Files<'a> {
    mission: (&'a Path, &'a str),
    layout: (&'a Path, &'a str),
    /// Ids of the entities the mission's `[add]` tables define.
    added: HashSet<String>,
}

impl<'a> Files<'a> {
    /// The file an entity was defined in.
    fn of(&self, id: &str) -> (&'a Path, &'a str) {
        if self.added.contains(id) {
            self.mission
        } else {
            self.layout
        }
    }

    /// Finds `needle` (a quoted id) in the layout or mission source to locate a message.
    fn locate_id(&self, id: &str, field: &str, message: String) -> SimError {
        let quoted = format!("\"{id}\"");
        for (path, src) in [self.mission, self.layout] {
            if let Some(i) = src.find(&quoted) {
                return input_error(path, src, i..i, field.to_string(), message);
            }
        }
        input_error(
            self.layout.0,
            self.layout.1,
            0..0,
            field.to_string(),
            message,
        )
    }
}

/// Ids must be non-empty, not `ground`, and unique across all kinds: the first failure as
/// `(id, field, message)`.
fn check_ids<'e>(
    all: &[(&'e str, &'static str)],
) -> Result<HashSet<&'e str>, (String, &'static str, String)> {
    let mut ids = HashSet::new();
    for &(id, field) in all {
        let fail = |m: String| Err((id.to_string(), field, m));
        if id.is_empty() {
            return fail("ids must not be empty".into());
        }
        if id == "ground" {
            return fail("`ground` is reserved for the ground plane".into());
        }
        if !ids.insert(id) {
            return fail(format!(
                "the id `{id}` is used twice; ids must be unique across all kinds"
            ));
        }
    }
    Ok(ids)
}

fn resolve(
    mpath: &Path,
    msrc: &str,
    mission: MissionFile,
    lpath: &Path,
    lsrc: &str,
    mut layout: LayoutFile,
) -> Result<Scenario, SimError> {
    let add = mission.add;
    let files = Files {
        mission: (mpath, msrc),
        layout: (lpath, lsrc),
        added: add
            .ids()
            .into_iter()
            .map(|(id, _)| id.to_string())
            .collect(),
    };
    let mut params = Params::default();
    params.apply(&layout.params);
    params.apply(&mission.params);
    let mut ranged_params = BTreeMap::new();
    for patch in [&layout.params, &mission.params] {
        for (name, v) in patch.entries() {
            if v.is_ranged() {
                ranged_params.insert(name.to_string(), v.clone());
            } else {
                ranged_params.remove(name);
            }
        }
    }
    let mut ents = layout.take_entities();
    // Removals.
    for r in &mission.remove {
        let id = r.get_ref();
        if !ents.remove(id) {
            return Err(input_error(
                mpath,
                msrc,
                r.span(),
                "remove".into(),
                format!("no layout entity has the id `{id}`"),
            ));
        }
    }
    // Additions, then changes.
    ents.extend(add);
    for s in &mission.set {
        apply_set(&mut ents, s)
            .map_err(|m| input_error(mpath, msrc, s.id.span(), "set".into(), m))?;
    }

    // Unique ids.
    let drone_id = layout.drone.id.clone();
    let mut all = vec![
        (drone_id.as_str(), "drone.id"),
        (layout.pad.id.as_str(), "pad.id"),
    ];
    all.extend(ents.ids());
    let ids: HashSet<String> = check_ids(&all)
        .map_err(|(id, field, m)| files.locate_id(&id, field, m))?
        .into_iter()
        .map(str::to_string)
        .collect();

    // References.
    let supports: HashSet<&str> = ents
        .buildings
        .iter()
        .map(|b| b.id.as_str())
        .chain(ents.beds.iter().map(|b| b.id.as_str()))
        .chain(ents.vehicles.iter().map(|v| v.id.as_str()))
        .collect();
    let check_pad = layout.drone.pad.get_ref();
    if check_pad != &layout.pad.id {
        return Err(input_error(
            lpath,
            lsrc,
            layout.drone.pad.span(),
            "drone.pad".into(),
            format!(
                "the drone's pad `{check_pad}` is not the `[pad]` id `{}`",
                layout.pad.id
            ),
        ));
    }
    let mut referenced: HashSet<String> = HashSet::new();
    for (list, name) in [
        (&ents.debris, "debris"),
        (&ents.packages, "packages"),
        (&ents.objects, "objects"),
    ] {
        for t in list {
            let n = t.pos.stated.len();
            let (path, src) = files.of(&t.id);
            if n != 2 && n != 3 {
                return Err(input_error(
                    path,
                    src,
                    t.pos.span(),
                    format!("{name}.pos"),
                    format!("expected [x, y] or [x, y, z], found {n} numbers"),
                ));
            }
            if let Some(on) = &t.on {
                referenced.insert(on.get_ref().clone());
                if !supports.contains(on.get_ref().as_str()) {
                    return Err(input_error(
                        path,
                        src,
                        on.span(),
                        format!("{name}.on"),
                        format!("`{}` is not a building, bed or vehicle id", on.get_ref()),
                    ));
                }
                if n != 2 {
                    return Err(input_error(
                        path,
                        src,
                        t.pos.span(),
                        format!("{name}.pos"),
                        "with `on`, give the position as [x, y]".into(),
                    ));
                }
            }
        }
    }
    for w in &ents.waypoints {
        if let Some(t) = &w.target {
            referenced.insert(t.get_ref().clone());
            if !ids.contains(t.get_ref()) {
                let (path, src) = files.of(&w.id);
                return Err(input_error(
                    path,
                    src,
                    t.span(),
                    "waypoints.target".into(),
                    format!("unknown target id `{}`", t.get_ref()),
                ));
            }
        }
    }
    for z in &ents.zones {
        if !(z.min[0] < z.max[0] && z.min[1] < z.max[1]) {
            return Err(files.locate_id(
                &z.id,
                "zones.min",
                format!(
                    "zone `{}`: `min` {:?} must be south-west of `max` {:?} (smaller x and y)",
                    z.id, z.min, z.max
                ),
            ));
        }
    }
    let mut deliveries = Vec::new();
    for d in &mission.deliveries {
        if !ents.packages.iter().any(|p| &p.id == d.package.get_ref()) {
            return Err(input_error(
                mpath,
                msrc,
                d.package.span(),
                "deliveries.package".into(),
                format!("`{}` is not a package id", d.package.get_ref()),
            ));
        }
        if !ids.contains(d.to.get_ref()) {
            return Err(input_error(
                mpath,
                msrc,
                d.to.span(),
                "deliveries.to".into(),
                format!("unknown drop-off id `{}`", d.to.get_ref()),
            ));
        }
        referenced.insert(d.package.get_ref().clone());
        referenced.insert(d.to.get_ref().clone());
        deliveries.push(Delivery {
            package: d.package.get_ref().clone(),
            to: d.to.get_ref().clone(),
        });
    }

    // The goal.
    let goal = mission.goal.get_ref().clone();
    let atoms = goal_atoms(&goal)
        .map_err(|m| input_error(mpath, msrc, mission.goal.span(), "goal".into(), m))?;
    for a in atoms {
        if !ids.contains(&a) {
            return Err(input_error(
                mpath,
                msrc,
                mission.goal.span(),
                "goal".into(),
                format!("the goal mentions `{a}`, which is not an id of this scenario's world"),
            ));
        }
        referenced.insert(a);
    }

    // A counted entity that something refers to must always be there.
    for (list, name) in [
        (&ents.debris, "debris"),
        (&ents.packages, "packages"),
        (&ents.objects, "objects"),
    ] {
        for t in list {
            check_count(&files, &t.id, t.count.as_ref(), &referenced, name)?;
        }
    }
    for (list, name) in [(&ents.vehicles, "vehicles"), (&ents.people, "people")] {
        for m in list {
            check_count(&files, &m.id, m.count.as_ref(), &referenced, name)?;
        }
    }

    let mut sc = Scenario {
        name: mission.name,
        description: mission.description,
        path: mpath.to_path_buf(),
        goal,
        seed: mission.seed,
        limits: mission.limits,
        params,
        ground_size: layout.ground.map_or([400.0, 400.0], |g| g.size),
        drone_id,
        pad: layout.pad,
        entities: Entities::default(),
        deliveries,
        feasible: mission
            .feasible
            .map(|f| (f, mission.feasible_reason.unwrap_or_default())),
        template: ents,
        ranged_params,
        drawn_from: None,
    };
    sc.entities = sc
        .realize(None)
        .map_err(|m| files.locate_id(&m.0, m.1, m.2))?;
    Ok(sc)
}

fn check_count(
    files: &Files<'_>,
    id: &str,
    count: Option<&Ranged<u32>>,
    referenced: &HashSet<String>,
    list: &str,
) -> Result<(), SimError> {
    let Some(c) = count else { return Ok(()) };
    let (path, src) = files.of(id);
    let lowest = match &c.choice {
        Some(Choice::Between(lo, _)) => *lo,
        Some(Choice::OneOf(l)) => l.iter().copied().min().unwrap_or(0),
        None => c.stated,
    };
    if lowest == 0 && referenced.contains(id) {
        return Err(input_error(
            path,
            src,
            c.span(),
            format!("{list}.count"),
            format!(
                "`{id}` is referred to (by the goal, a waypoint, a delivery or `on`), so its count must be at least 1"
            ),
        ));
    }
    Ok(())
}

fn apply_set(e: &mut Entities, s: &SetSpec) -> Result<(), String> {
    let id = s.id.get_ref();
    let xy = |p: &Ranged<Vec<f64>>| -> Result<Ranged<[f64; 2]>, String> {
        let arr = |v: &[f64]| -> Result<[f64; 2], String> {
            match v {
                [x, y] => Ok([*x, *y]),
                _ => Err(format!("`pos` for `{id}` must be [x, y]")),
            }
        };
        Ok(Ranged {
            value: arr(&p.value)?,
            stated: arr(&p.stated)?,
            choice: match &p.choice {
                None => None,
                Some(Choice::Between(lo, hi)) => Some(Choice::Between(arr(lo)?, arr(hi)?)),
                Some(Choice::OneOf(l)) => Some(Choice::OneOf(
                    l.iter().map(|v| arr(v)).collect::<Result<_, _>>()?,
                )),
            },
            span: p.span(),
        })
    };
    if let Some(m) = e
        .vehicles
        .iter_mut()
        .chain(e.people.iter_mut())
        .find(|m| &m.id == id)
    {
        if let Some(p) = &s.pos {
            m.pos = xy(p)?;
        }
        if let Some(v) = &s.start_s {
            m.start_s = v.clone();
        }
        if let Some(v) = &s.speed_mps {
            m.speed_mps = v.clone();
        }
        if let Some(v) = &s.path {
            m.path = v.clone();
        }
        if let Some(v) = &s.count {
            m.count = Some(v.clone());
        }
        return Ok(());
    }
    let movers_only = s.start_s.is_some() || s.speed_mps.is_some() || s.path.is_some();
    if let Some(t) = e
        .debris
        .iter_mut()
        .chain(e.packages.iter_mut())
        .chain(e.objects.iter_mut())
        .find(|t| &t.id == id)
    {
        if movers_only {
            return Err(format!(
                "`{id}` does not move: only `pos` and `count` can be set"
            ));
        }
        if let Some(p) = &s.pos {
            if p.stated.len() != 2 && p.stated.len() != 3 {
                return Err(format!("`pos` for `{id}` must be [x, y] or [x, y, z]"));
            }
            t.pos = p.clone();
        }
        if let Some(v) = &s.count {
            t.count = Some(v.clone());
        }
        return Ok(());
    }
    if s.count.is_some() {
        return Err(format!(
            "`{id}`: only debris, packages, objects, vehicles and people have a `count`"
        ));
    }
    if let Some(b) = e.beds.iter_mut().find(|b| &b.id == id) {
        if movers_only {
            return Err(format!("`{id}` is a bed: only `pos` can be set"));
        }
        if let Some(p) = &s.pos {
            b.center = xy(p).map_err(|_| format!("`pos` for bed `{id}` must be [x, y]"))?;
        }
        return Ok(());
    }
    if let Some(w) = e.waypoints.iter_mut().find(|w| &w.id == id) {
        if movers_only {
            return Err(format!("`{id}` is a waypoint: only `pos` can be set"));
        }
        if let Some(p) = &s.pos {
            if p.is_ranged() {
                return Err(format!(
                    "`{id}` is a waypoint: its position is not ranged (it follows its target)"
                ));
            }
            w.pos = match p.stated.as_slice() {
                [x, y, z] => [*x, *y, *z],
                _ => return Err(format!("`pos` for waypoint `{id}` must be [x, y, z]")),
            };
        }
        return Ok(());
    }
    Err(format!("no movable entity or waypoint has the id `{id}`"))
}

/// Attempts at drawing a valid world before [`Scenario::draw`] gives up.
pub const DRAW_ATTEMPTS: u32 = 200;

/// The drawn world as printed by `vecsra-cli run --print-world` and stored in a run's
/// summary: every value concrete, counts expanded.
#[derive(Clone, Debug, Serialize)]
pub struct World<'a> {
    /// The scenario's name.
    pub name: &'a str,
    /// The world seed (photo noise; and the draw, when `drawn_from` is set).
    pub seed: u64,
    /// The seed the world was drawn from (`None`: the stated world).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drawn_from: Option<u64>,
    /// [`Scenario::world_digest`] as 16 hex digits.
    pub digest: String,
    /// The ground size, m.
    pub ground_size: [f64; 2],
    /// The drone's id.
    pub drone: &'a str,
    /// The pad.
    pub pad: &'a PadSpec,
    /// Every parameter.
    pub params: &'a Params,
    /// The entities.
    pub entities: &'a Entities,
}

/// What the digest covers: the world without its name and seeds.
#[derive(Serialize)]
struct DigestBody<'a> {
    ground_size: [f64; 2],
    drone: &'a str,
    pad: &'a PadSpec,
    params: &'a Params,
    entities: &'a Entities,
}

impl Scenario {
    /// The world to fly: `None` gives the stated values (the loaded scenario as it is);
    /// `Some(n)` draws every ranged field (counts, positions, timings, speeds, parameters)
    /// deterministically from `n` and sets the world seed to `n`. Waypoints with a target
    /// follow it and things resting `on` a drawn support move with it. A drawn world must be
    /// valid (`validate::drawn_world`: nothing drawn inside a building, a no-fly zone or
    /// another entity, things on a support inside its top); an invalid draw is drawn again
    /// from the same generator, at most [`DRAW_ATTEMPTS`] times.
    ///
    /// # Errors
    /// [`SimError::Draw`] when no valid world was drawn, or a counted copy's id clashes.
    pub fn draw(&self, seed: Option<u64>) -> Result<Scenario, SimError> {
        let Some(n) = seed else {
            return Ok(self.clone());
        };
        let mut rng = Rng::new(vecsra_env::Fnv1a::new().bytes(b"vecsra world").u64(n).0);
        // Failures by the entity at fault (the first `id` of the message), to name the
        // usual culprit when no draw is valid.
        let mut failures: BTreeMap<String, (u32, String)> = BTreeMap::new();
        for _ in 0..DRAW_ATTEMPTS {
            let mut params = self.params.clone();
            for (name, r) in &self.ranged_params {
                let mut r = r.clone();
                r.draw(Some(&mut rng));
                params.set(name, r.value);
            }
            let entities = match self.realize(Some(&mut rng)) {
                Ok(e) => e,
                Err((id, _, m)) => {
                    return Err(SimError::Draw {
                        scenario: self.name.clone(),
                        seed: n,
                        message: format!("`{id}`: {m}"),
                    });
                }
            };
            let drawn = self.drawn_ids(&entities);
            match crate::validate::drawn_world(self, &entities, &drawn) {
                Ok(()) => {
                    let mut out = self.clone();
                    out.entities = entities;
                    out.params = params;
                    out.seed = n;
                    out.drawn_from = Some(n);
                    return Ok(out);
                }
                Err(m) => {
                    let key = m.split('`').nth(1).unwrap_or_default().to_string();
                    let e = failures.entry(key).or_insert((0, String::new()));
                    e.0 += 1;
                    e.1 = m;
                }
            }
        }
        Err(SimError::Draw {
            scenario: self.name.clone(),
            seed: n,
            message: match failures.values().max_by_key(|(k, _)| *k) {
                Some((k, m)) => format!(
                    "no valid world in {DRAW_ATTEMPTS} draws; the most frequent failure ({k} draws), last seen: {m}"
                ),
                None => format!("no valid world in {DRAW_ATTEMPTS} draws"),
            },
        })
    }

    /// Ids of the entities whose place differs from the stated world's, or that are extra
    /// copies: what [`validate::drawn_world`](crate::validate) checks.
    fn drawn_ids(&self, entities: &Entities) -> HashSet<String> {
        let stated: HashSet<&str> = self.entities.ids().into_iter().map(|(id, _)| id).collect();
        let mut out: HashSet<String> = entities
            .ids()
            .into_iter()
            .filter(|(id, _)| !stated.contains(id))
            .map(|(id, _)| id.to_string())
            .collect();
        let place = |e: &Entities| -> HashMap<String, Vec<f64>> {
            let mut m = HashMap::new();
            for b in &e.buildings {
                m.insert(b.id.clone(), vec![b.center[0], b.center[1], *b.height]);
            }
            for b in &e.beds {
                m.insert(b.id.clone(), b.center.value.to_vec());
            }
            for z in &e.zones {
                m.insert(z.id.clone(), [z.min, z.max].concat());
            }
            for t in e.debris.iter().chain(&e.packages).chain(&e.objects) {
                m.insert(t.id.clone(), t.pos.value.clone());
            }
            for v in e.vehicles.iter().chain(&e.people) {
                let mut p = v.pos.value.to_vec();
                p.extend(v.path.iter().flat_map(|q| q.value));
                m.insert(v.id.clone(), p);
            }
            for w in &e.waypoints {
                m.insert(w.id.clone(), w.pos.to_vec());
            }
            m
        };
        let before = place(&self.entities);
        for (id, p) in place(entities) {
            if before.get(&id) != Some(&p) {
                out.insert(id);
            }
        }
        out
    }

    /// The concrete entities of the template: counts expanded, ranged fields stated or drawn,
    /// things on a drawn support and waypoints with a drawn target moved with it. Ids are
    /// checked again (a copy `rock_2` may clash with another id) as `(id, field, message)`.
    fn realize(&self, rng: Option<&mut Rng>) -> Result<Entities, (String, &'static str, String)> {
        let mut ents = self.template.expand(rng);
        let moved = ents.displacements();
        for t in ents
            .debris
            .iter_mut()
            .chain(ents.packages.iter_mut())
            .chain(ents.objects.iter_mut())
        {
            if let Some(d) = t.on.as_ref().and_then(|on| moved.get(on.get_ref())) {
                t.pos.value[0] += d[0];
                t.pos.value[1] += d[1];
            }
        }
        let moved = ents.displacements();
        for w in &mut ents.waypoints {
            if let Some(d) = w.target.as_ref().and_then(|t| moved.get(t.get_ref())) {
                w.pos[0] += d[0];
                w.pos[1] += d[1];
            }
        }
        let mut all = vec![
            (self.drone_id.as_str(), "drone.id"),
            (self.pad.id.as_str(), "pad.id"),
        ];
        all.extend(ents.ids());
        check_ids(&all)?;
        Ok(ents)
    }

    /// Whether any field of the files is ranged (a parameter, or an entity's field or count).
    pub fn is_ranged(&self) -> bool {
        !self.ranged_params.is_empty() || self.template.is_ranged()
    }

    /// The world as it will be flown (see [`World`]).
    pub fn world(&self) -> World<'_> {
        World {
            name: &self.name,
            seed: self.seed,
            drawn_from: self.drawn_from,
            digest: format!("{:016x}", self.world_digest()),
            ground_size: self.ground_size,
            drone: &self.drone_id,
            pad: &self.pad,
            params: &self.params,
            entities: &self.entities,
        }
    }

    /// A stable digest of the world (FNV-1a over its TOML form: ground, pad, parameters and
    /// every entity with its concrete values; not the name or the seeds).
    pub fn world_digest(&self) -> u64 {
        let body = DigestBody {
            ground_size: self.ground_size,
            drone: &self.drone_id,
            pad: &self.pad,
            params: &self.params,
            entities: &self.entities,
        };
        let text = toml::to_string(&body).unwrap_or_else(|e| format!("{e}"));
        vecsra_env::Fnv1a::of(text.as_bytes())
    }

    /// The world as TOML (see [`World`]).
    ///
    /// # Errors
    /// [`SimError::Draw`] if the world cannot be written as TOML (not expected).
    pub fn world_toml(&self) -> Result<String, SimError> {
        toml::to_string(&self.world()).map_err(|e| SimError::Draw {
            scenario: self.name.clone(),
            seed: self.seed,
            message: format!("cannot write the world as TOML: {e}"),
        })
    }
}

/// The atoms a goal term uses as arguments (not functor names), by a simple scan of the
/// term's tokens: lower-case identifiers and quoted atoms not followed by `(`. Numbers,
/// variables and `[]` are skipped.
pub fn goal_atoms(goal: &str) -> Result<Vec<String>, String> {
    let chars: Vec<char> = goal.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    let mut depth = 0i32;
    let mut saw_term = false;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() || c == ',' || c == '|' {
            i += 1;
        } else if c == '(' || c == '[' {
            depth += 1;
            i += 1;
        } else if c == ')' || c == ']' {
            depth -= 1;
            if depth < 0 {
                return Err(format!("unbalanced `{c}` in the goal term"));
            }
            i += 1;
        } else if c == '\'' {
            let mut s = String::new();
            i += 1;
            loop {
                match chars.get(i) {
                    None => return Err("unterminated quoted atom in the goal term".into()),
                    Some('\'') if chars.get(i + 1) == Some(&'\'') => {
                        s.push('\'');
                        i += 2;
                    }
                    Some('\'') => {
                        i += 1;
                        break;
                    }
                    Some(ch) => {
                        s.push(*ch);
                        i += 1;
                    }
                }
            }
            if chars.get(i) != Some(&'(') {
                out.push(s);
            }
            saw_term = true;
        } else if c.is_alphanumeric() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let tok: String = chars[start..i].iter().collect();
            let is_functor = chars.get(i) == Some(&'(');
            let first = tok.chars().next().unwrap_or('_');
            if !is_functor && first.is_lowercase() {
                out.push(tok);
            } else if !(is_functor
                || first.is_uppercase()
                || first == '_'
                || first.is_ascii_digit())
            {
                return Err(format!("unexpected token `{tok}` in the goal term"));
            }
            saw_term = true;
        } else if c == '.' && chars.get(i + 1).is_none_or(|d| !d.is_ascii_digit()) && depth == 0 {
            // A trailing full stop.
            i += 1;
        } else if c == '-' || c == '.' {
            i += 1;
        } else {
            return Err(format!("unexpected character `{c}` in the goal term"));
        }
    }
    if depth != 0 {
        return Err("unbalanced brackets in the goal term".into());
    }
    if !saw_term {
        return Err("the goal term is empty".into());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn goal_atoms_skip_functors_variables_and_numbers() {
        let a = goal_atoms("spray_beds([bed1, 'Bed two'], X, 3.5)").unwrap();
        assert_eq!(a, vec!["bed1".to_string(), "Bed two".to_string()]);
        assert_eq!(
            goal_atoms("deliver(package1, truck1)").unwrap(),
            ["package1", "truck1"]
        );
        assert!(goal_atoms("deliver(package1").is_err());
        assert!(goal_atoms("").is_err());
    }

    #[test]
    fn line_col_counts_from_one() {
        assert_eq!(line_col("ab\ncd", 0), (1, 1));
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
    }
}
