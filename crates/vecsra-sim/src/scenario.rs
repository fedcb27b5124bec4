//! Scenario files: one shared city layout plus one mission file per task (see
//! `scenarios/README.md` for the format).
//!
//! Files are read with serde and `deny_unknown_fields`; every error names the file, the line,
//! the column and the field. After parsing, the mission's overrides are applied to the layout,
//! every cross reference is checked (`on = "b1"`, waypoint targets, deliveries) and every
//! object id the goal term mentions must exist, all before a world is built.

use std::collections::{BTreeMap, HashSet};
use std::ops::Range;
use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;
use vecsra_env::{WaypointRole, ZoneKind};

use crate::error::SimError;

macro_rules! params {
    ($($(#[$doc:meta])* $name:ident = $default:expr;)*) => {
        /// Numeric parameters of the world and its perception, with defaults; a layout and a
        /// mission may each override any of them in a `[params]` table.
        #[derive(Clone, Debug, PartialEq)]
        pub struct Params {
            $($(#[$doc])* pub $name: f64,)*
        }

        impl Default for Params {
            fn default() -> Self {
                Self { $($name: $default,)* }
            }
        }

        /// A `[params]` table: any subset of [`Params`].
        #[derive(Clone, Debug, Default, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct ParamsPatch {
            $($(#[$doc])* pub $name: Option<f64>,)*
        }

        impl Params {
            /// Applies the values a patch sets.
            pub fn apply(&mut self, patch: &ParamsPatch) {
                $(if let Some(v) = patch.$name { self.$name = v; })*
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
}

/// A position: `[x, y]` (resting on the ground, or on `on`) or `[x, y, z]` (the centre).
type PosSpec = Spanned<Vec<f64>>;

/// A ground rectangle or a road.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroundSpec {
    /// Size of the ground plane (x, y), m.
    pub size: [f64; 2],
}

/// The drone's identity and start.
#[derive(Clone, Debug, Deserialize)]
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
#[derive(Clone, Debug, Deserialize)]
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
#[derive(Clone, Debug, Deserialize)]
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
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BuildingSpec {
    /// Its id.
    pub id: String,
    /// Footprint centre (x, y).
    pub center: [f64; 2],
    /// Footprint size (x, y), m.
    pub size: [f64; 2],
    /// Height, m.
    pub height: f64,
    /// Colour `#rrggbb`.
    pub colour: Option<String>,
}

/// A garden bed: a low static box.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedSpec {
    /// Its id.
    pub id: String,
    /// Footprint centre (x, y).
    pub center: [f64; 2],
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
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThingSpec {
    /// Its id.
    pub id: String,
    /// Position (see [`PosSpec`]).
    pub pos: PosSpec,
    /// Rest on top of this building, bed, vehicle or truck (then `pos` is `[x, y]`).
    pub on: Option<Spanned<String>>,
    /// Box size (x, y, z), m; ignored when `radius` is set.
    #[serde(default = "default_thing_size")]
    pub size: [f64; 3],
    /// Make it a sphere of this radius instead of a box (rocks).
    pub radius: Option<f64>,
    /// Mass, kg.
    #[serde(default = "default_thing_mass")]
    pub mass_kg: f64,
    /// True class (unknown objects; default: the kind).
    pub class: Option<String>,
    /// Classes a low-confidence photo may report instead.
    #[serde(default)]
    pub confusers: Vec<String>,
    /// The direction (degrees from east) the object is best seen from.
    pub facing_deg: Option<f64>,
}

fn default_thing_size() -> [f64; 3] {
    [0.5, 0.5, 0.5]
}

fn default_thing_mass() -> f64 {
    1.0
}

/// How a mover follows its path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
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
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoverSpec {
    /// Its id.
    pub id: String,
    /// `car` or `truck` for vehicles; ignored for people.
    #[serde(default)]
    pub kind: Option<String>,
    /// Start position on the ground (x, y).
    pub pos: [f64; 2],
    /// Heading when parked, degrees from east.
    #[serde(default)]
    pub yaw_deg: f64,
    /// Size (length, width, height), m; people use (diameter, diameter, height).
    pub size: Option<[f64; 3]>,
    /// Further path points after `pos` (x, y).
    #[serde(default)]
    pub path: Vec<[f64; 2]>,
    /// Speed along the path, m/s.
    #[serde(default)]
    pub speed_mps: f64,
    /// When it starts moving, simulated s.
    #[serde(default)]
    pub start_s: f64,
    /// How it follows the path.
    #[serde(default)]
    pub mode: PathMode,
}

/// A zone.
#[derive(Clone, Debug, Deserialize)]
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
}

fn default_ceiling() -> f64 {
    500.0
}

/// A named point in the air.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointSpec {
    /// Its id.
    pub id: String,
    /// Position (x, y, z).
    pub pos: [f64; 3],
    /// What it is for.
    #[serde(default = "default_role")]
    pub role: WaypointRole,
    /// The object or zone it serves.
    pub target: Option<Spanned<String>>,
    /// Building side for viewpoints.
    pub side: Option<String>,
}

fn default_role() -> WaypointRole {
    WaypointRole::Transit
}

/// The entity lists a layout holds and a mission may add to.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entities {
    /// Roads.
    #[serde(default)]
    pub roads: Vec<RoadSpec>,
    /// Buildings.
    #[serde(default)]
    pub buildings: Vec<BuildingSpec>,
    /// Garden beds.
    #[serde(default)]
    pub beds: Vec<BedSpec>,
    /// Rocks and rubble.
    #[serde(default)]
    pub debris: Vec<ThingSpec>,
    /// Cars and trucks.
    #[serde(default)]
    pub vehicles: Vec<MoverSpec>,
    /// People.
    #[serde(default)]
    pub people: Vec<MoverSpec>,
    /// Packages.
    #[serde(default)]
    pub packages: Vec<ThingSpec>,
    /// Unknown objects to inspect.
    #[serde(default)]
    pub objects: Vec<ThingSpec>,
    /// Zones.
    #[serde(default)]
    pub zones: Vec<ZoneSpec>,
    /// Waypoints.
    #[serde(default)]
    pub waypoints: Vec<WaypointSpec>,
}

/// A city layout file.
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
    /// Roads.
    #[serde(default)]
    pub roads: Vec<RoadSpec>,
    /// Buildings.
    #[serde(default)]
    pub buildings: Vec<BuildingSpec>,
    /// Garden beds.
    #[serde(default)]
    pub beds: Vec<BedSpec>,
    /// Rocks and rubble.
    #[serde(default)]
    pub debris: Vec<ThingSpec>,
    /// Cars and trucks.
    #[serde(default)]
    pub vehicles: Vec<MoverSpec>,
    /// People.
    #[serde(default)]
    pub people: Vec<MoverSpec>,
    /// Packages.
    #[serde(default)]
    pub packages: Vec<ThingSpec>,
    /// Unknown objects to inspect.
    #[serde(default)]
    pub objects: Vec<ThingSpec>,
    /// Zones.
    #[serde(default)]
    pub zones: Vec<ZoneSpec>,
    /// Waypoints.
    #[serde(default)]
    pub waypoints: Vec<WaypointSpec>,
}

/// Mission limits.
#[derive(Clone, Debug, Deserialize)]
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
    /// New position (same form as the entity's own `pos`/`center`).
    pub pos: Option<Vec<f64>>,
    /// New start time (movers).
    pub start_s: Option<f64>,
    /// New speed (movers).
    pub speed_mps: Option<f64>,
    /// New path (movers).
    pub path: Option<Vec<[f64; 2]>>,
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
#[derive(Clone, Debug, PartialEq)]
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
    let key = from_msg.or(from_line).unwrap_or_default();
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

fn resolve(
    mpath: &Path,
    msrc: &str,
    mission: MissionFile,
    lpath: &Path,
    lsrc: &str,
    layout: LayoutFile,
) -> Result<Scenario, SimError> {
    let add = mission.add;
    let mut added = HashSet::new();
    added.extend(add.roads.iter().map(|e| e.id.clone()));
    added.extend(add.buildings.iter().map(|e| e.id.clone()));
    added.extend(add.beds.iter().map(|e| e.id.clone()));
    added.extend(add.debris.iter().map(|e| e.id.clone()));
    added.extend(add.vehicles.iter().map(|e| e.id.clone()));
    added.extend(add.people.iter().map(|e| e.id.clone()));
    added.extend(add.packages.iter().map(|e| e.id.clone()));
    added.extend(add.objects.iter().map(|e| e.id.clone()));
    added.extend(add.zones.iter().map(|e| e.id.clone()));
    added.extend(add.waypoints.iter().map(|e| e.id.clone()));
    let files = Files {
        mission: (mpath, msrc),
        layout: (lpath, lsrc),
        added,
    };
    let mut params = Params::default();
    params.apply(&layout.params);
    params.apply(&mission.params);
    let mut ents = Entities {
        roads: layout.roads,
        buildings: layout.buildings,
        beds: layout.beds,
        debris: layout.debris,
        vehicles: layout.vehicles,
        people: layout.people,
        packages: layout.packages,
        objects: layout.objects,
        zones: layout.zones,
        waypoints: layout.waypoints,
    };
    // Removals.
    for r in &mission.remove {
        let id = r.get_ref();
        if !remove_entity(&mut ents, id) {
            return Err(input_error(
                mpath,
                msrc,
                r.span(),
                "remove".into(),
                format!("no layout entity has the id `{id}`"),
            ));
        }
    }
    // Additions.
    ents.roads.extend(add.roads);
    ents.buildings.extend(add.buildings);
    ents.beds.extend(add.beds);
    ents.debris.extend(add.debris);
    ents.vehicles.extend(add.vehicles);
    ents.people.extend(add.people);
    ents.packages.extend(add.packages);
    ents.objects.extend(add.objects);
    ents.zones.extend(add.zones);
    ents.waypoints.extend(add.waypoints);
    // Changes.
    for s in &mission.set {
        apply_set(&mut ents, s)
            .map_err(|m| input_error(mpath, msrc, s.id.span(), "set".into(), m))?;
    }

    // Unique ids.
    let drone_id = layout.drone.id.clone();
    let mut ids: HashSet<String> = HashSet::new();
    let mut all = vec![
        (drone_id.clone(), "drone.id"),
        (layout.pad.id.clone(), "pad.id"),
    ];
    all.extend(ents.roads.iter().map(|e| (e.id.clone(), "roads.id")));
    all.extend(
        ents.buildings
            .iter()
            .map(|e| (e.id.clone(), "buildings.id")),
    );
    all.extend(ents.beds.iter().map(|e| (e.id.clone(), "beds.id")));
    all.extend(ents.debris.iter().map(|e| (e.id.clone(), "debris.id")));
    all.extend(ents.vehicles.iter().map(|e| (e.id.clone(), "vehicles.id")));
    all.extend(ents.people.iter().map(|e| (e.id.clone(), "people.id")));
    all.extend(ents.packages.iter().map(|e| (e.id.clone(), "packages.id")));
    all.extend(ents.objects.iter().map(|e| (e.id.clone(), "objects.id")));
    all.extend(ents.zones.iter().map(|e| (e.id.clone(), "zones.id")));
    all.extend(
        ents.waypoints
            .iter()
            .map(|e| (e.id.clone(), "waypoints.id")),
    );
    for (id, field) in &all {
        if id.is_empty() {
            return Err(files.locate_id(id, field, "ids must not be empty".into()));
        }
        if id == "ground" {
            return Err(files.locate_id(
                id,
                field,
                "`ground` is reserved for the ground plane".into(),
            ));
        }
        if !ids.insert(id.clone()) {
            return Err(files.locate_id(
                id,
                field,
                format!("the id `{id}` is used twice; ids must be unique across all kinds"),
            ));
        }
    }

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
    for (list, name) in [
        (&ents.debris, "debris"),
        (&ents.packages, "packages"),
        (&ents.objects, "objects"),
    ] {
        for t in list {
            let n = t.pos.get_ref().len();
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
                let (path, src) = files.of(&t.id);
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
        if let Some(t) = &w.target
            && !ids.contains(t.get_ref())
        {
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
    }

    Ok(Scenario {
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
        entities: ents,
        deliveries,
        feasible: mission
            .feasible
            .map(|f| (f, mission.feasible_reason.unwrap_or_default())),
    })
}

fn remove_entity(e: &mut Entities, id: &str) -> bool {
    macro_rules! rm {
        ($($list:ident),*) => {{
            let mut found = false;
            $(
                let before = e.$list.len();
                e.$list.retain(|x| x.id != id);
                found |= e.$list.len() != before;
            )*
            found
        }};
    }
    rm!(
        roads, buildings, beds, debris, vehicles, people, packages, objects, zones, waypoints
    )
}

fn apply_set(e: &mut Entities, s: &SetSpec) -> Result<(), String> {
    let id = s.id.get_ref();
    let xy = |p: &Vec<f64>| -> Result<[f64; 2], String> {
        match p.as_slice() {
            [x, y] => Ok([*x, *y]),
            _ => Err(format!("`pos` for `{id}` must be [x, y]")),
        }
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
        if let Some(v) = s.start_s {
            m.start_s = v;
        }
        if let Some(v) = s.speed_mps {
            m.speed_mps = v;
        }
        if let Some(v) = &s.path {
            m.path = v.clone();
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
            return Err(format!("`{id}` does not move: only `pos` can be set"));
        }
        if let Some(p) = &s.pos {
            if p.len() != 2 && p.len() != 3 {
                return Err(format!("`pos` for `{id}` must be [x, y] or [x, y, z]"));
            }
            t.pos = Spanned::new(0..0, p.clone());
        }
        return Ok(());
    }
    if let Some(w) = e.waypoints.iter_mut().find(|w| &w.id == id) {
        if movers_only {
            return Err(format!("`{id}` is a waypoint: only `pos` can be set"));
        }
        if let Some(p) = &s.pos {
            w.pos = match p.as_slice() {
                [x, y, z] => [*x, *y, *z],
                _ => return Err(format!("`pos` for waypoint `{id}` must be [x, y, z]")),
            };
        }
        return Ok(());
    }
    Err(format!("no movable entity or waypoint has the id `{id}`"))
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
