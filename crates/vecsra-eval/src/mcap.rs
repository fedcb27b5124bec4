//! The MCAP recording of a mission (`vecsra-cli run ... --mcap FILE`, issue 7; docs/architecture.md,
//! "A decision, step by step", step 6): a file that Foxglove opens as a 3D replay.
//!
//! # Channels
//! Every timestamp (`log_time`, `publish_time` and the timestamps inside the messages) is
//! **simulated time** in nanoseconds since the start of the mission (Foxglove shows it as a
//! date in January 1970). Messages are written in time order.
//!
//! | topic | schema (encoding) | message encoding | when |
//! |---|---|---|---|
//! | `/scene/static` | `foxglove.SceneUpdate` (protobuf) | protobuf | first snapshot, then whenever a static entity, zone or waypoint changes |
//! | `/scene/dynamic` | `foxglove.SceneUpdate` (protobuf) | protobuf | every snapshot |
//! | `/tf` | `foxglove.FrameTransform` (protobuf) | protobuf | every snapshot, and [`MOVER_HZ`] times per simulated second in between |
//! | `/movers` | `foxglove.FrameTransforms` (protobuf) | protobuf | every snapshot, and [`MOVER_HZ`] times per simulated second in between |
//! | `/map/roadmap` | `foxglove.SceneUpdate` (protobuf) | protobuf | once, at the start |
//! | `/map/no_fly` | `foxglove.SceneUpdate` (protobuf) | protobuf | once, at the start |
//! | `/log` | `foxglove.Log` (protobuf) | protobuf | one per decision |
//! | `/decision` | `vecsra.DecisionRecord` (jsonschema) | json | one per decision |
//! | `/decision/facts` | `vecsra.DecisionFacts` (jsonschema) | json | one per decision |
//! | `/mission` | `vecsra.MissionReport` (jsonschema) | json | once, at the end |
//! | `/events` | `vecsra.Event` (jsonschema) | json | one per photo, spray, pickup, drop, report or failed command, at its decision |
//! | `/camera` | `foxglove.SceneUpdate` (protobuf) | protobuf | one per photo: the camera's view cone from the drone to the object, for as long as the photo takes |
//!
//! A *snapshot* is a [`Scene`]: the recorder, an [`Observer`] of the agent's loop, takes one
//! each time the agent observes the world and each time a command finishes. Between
//! snapshots the simulator samples every mover (the drone, vehicles, trucks, people, debris,
//! packages, unknown objects) at [`MOVER_HZ`] of simulated time, between physics steps
//! (`vecsra_sim::Sim::sample_movers`; sampling only reads the world, so the flight is the
//! same with it or without). Each sample is one `/tf` message (the drone) and one `/movers`
//! message (every other mover), so everything, each drawn in its own frame, moves smoothly in
//! the replay instead of jumping from decision to decision.
//!
//! Memory is bounded however long the mission: the simulator keeps at most
//! `vecsra_sim::MAX_MOVER_FRAMES` frames (five minutes at 20 Hz) between two snapshots, the
//! recorder writes its queue out at every decision, and the `mcap` writer streams chunks to
//! the file. Only a single command (or reasoning wait) longer than that cap loses samples
//! (those after the cap, until the command ends); their count is the `movers` metadata
//! record's `dropped_frames` (with `hz`).
//!
//! - `/scene/static` holds the entities that cannot move (ground, roads, buildings, beds, the
//!   pad), the zones (translucent prisms: red no-fly, orange no-driving, blue search) and the
//!   waypoints (small grey spheres). Each update first deletes everything on the topic, so the
//!   latest message alone is the whole static world (Foxglove shows the latest message of a
//!   topic after a seek).
//! - `/scene/dynamic` holds every moving entity (debris, vehicles, trucks, people, packages,
//!   unknown objects, the drone), again whole in each update. The drone is drawn in frame
//!   `drone`, every other mover in its frame `mover/<id>` (frame-locked, so the transforms
//!   move them). A carried package is drawn where the world has it and is tied to the drone
//!   by a yellow tether line; its entity carries the metadata `held = true`.
//! - `/tf` is the transform `world` → `drone` (the drone's pose).
//! - `/movers` holds the transforms `world` → `mover/<id>` of every other mover, all of one
//!   instant in one message; `/scene/dynamic` draws each such entity frame-locked in its
//!   frame.
//! - `/map/roadmap` is the roadmap the planner flies over (`vecsra_sim::roadmap`): one entity
//!   `roadmap` with every edge as a line, every node as a small sphere (waypoints larger
//!   and whiter than the generated `rm_…` nodes) and the counts as metadata (`nodes`,
//!   `edges`).
//! - `/map/no_fly` is one entity `no_fly/<id>` per no-fly zone: the zone's prism (a red cube
//!   and its edges) and, thinner, the prism grown by the margin the planner keeps
//!   (metadata `planner_margin_m`).
//! - `/log` is one line per decision: `#K t=12.3s move_to(w1) — reason [outcome]`, level info,
//!   warning when the command failed, error for "no legal plan" and engine failures.
//! - `/decision` is the [`DecisionRecord`] exactly as `vecsra-core` made it (serde JSON): the
//!   facts (full text for the first decision, then a hash plus the lines added and removed),
//!   the query, every slicing attempt, the answer, the justification tree, the one-line reason,
//!   the per-stage timings and the outcome.
//! - `/decision/facts` is the whole fact set of the decision, rebuilt from those diffs:
//!   `{"step": 3, "sim_time_s": 12.5, "hash": "…", "count": 120, "facts": ["drone_at(…).", …]}`
//!   (lines in the order of the rebuild, which is the emission order of the first decision
//!   followed by additions; `hash` is the record's hash of the emitted text).
//! - `/mission` is the [`MissionReport`].
//!
//! A metadata record `vecsra` holds `scenario`, `seed`, `goal` and `writer`; one named `movers`
//! holds the sample rate `hz` and the `dropped_frames` count (see above).
//!
//! # Reading back
//! [`read_mcap`] reads a file with every check the `mcap` crate offers (magic at both ends,
//! chunk CRCs before use, the data-section and summary-section CRCs, nothing after the end
//! magic), checks the summary statistics against what it read, and decodes the channels
//! above. A truncated or corrupted file is an error, never a partial result.
//! [`Replay::check`] then checks the replay itself: every decision present once, in order,
//! with its log line, and the scene and transform channels non-empty.

use std::collections::{BTreeMap, HashMap};
use std::fmt;
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;
use std::sync::Arc;

use foxglove::messages::{
    Color, CubePrimitive, CylinderPrimitive, FrameTransform, FrameTransforms, KeyValuePair,
    LinePrimitive, Log, Point3, Pose as FgPose, Quaternion, SceneEntity as FgEntity,
    SceneEntityDeletion, SceneUpdate, SpherePrimitive, TextPrimitive, Timestamp, Vector3,
    line_primitive, log, scene_entity_deletion,
};
use foxglove::{Decode, Encode};
use mcap::records::MessageHeader;
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};
use serde::{Deserialize, Serialize};
use vecsra_core::agent::Observer;
use vecsra_core::env::{
    self, CommandResult, Environment, ObjectKind, Scene, SceneEntity, Shape, ZoneKind,
};
use vecsra_core::record::{DecisionOutcome, DecisionRecord, MissionReport};

/// Topic of the static part of the scene.
pub const TOPIC_SCENE_STATIC: &str = "/scene/static";
/// Topic of the moving part of the scene.
pub const TOPIC_SCENE_DYNAMIC: &str = "/scene/dynamic";
/// Topic of the drone's transform.
pub const TOPIC_TF: &str = "/tf";
/// Topic of the one-line decision log.
pub const TOPIC_LOG: &str = "/log";
/// Topic of the full decision records (JSON).
pub const TOPIC_DECISION: &str = "/decision";
/// Topic of the rebuilt fact sets (JSON).
pub const TOPIC_FACTS: &str = "/decision/facts";
/// Topic of the mission report (JSON).
pub const TOPIC_MISSION: &str = "/mission";
/// Topic of the mission's events (JSON): photos, sprays, pickups, drops, reports, failures.
pub const TOPIC_EVENTS: &str = "/events";
/// Topic of the camera's view cone, drawn while a photo is taken.
pub const TOPIC_CAMERA: &str = "/camera";
/// Topic of the transforms of every mover but the drone (`world` → `mover/<id>`).
pub const TOPIC_MOVERS: &str = "/movers";
/// Topic of the roadmap the planner flies over (published once, at the start).
pub const TOPIC_MAP_ROADMAP: &str = "/map/roadmap";
/// Topic of the no-fly zones and the margin the planner keeps from them (published once).
pub const TOPIC_MAP_NO_FLY: &str = "/map/no_fly";

/// The fixed frame.
pub const FRAME_WORLD: &str = "world";
/// The drone's frame.
pub const FRAME_DRONE: &str = "drone";

/// The frame of mover `id` (every moving entity but the drone, which has [`FRAME_DRONE`]).
pub fn mover_frame(id: &str) -> String {
    format!("mover/{id}")
}

/// Mover pose samples per simulated second (the drone on `/tf`, every other mover on
/// `/movers`) between snapshots.
pub const MOVER_HZ: f64 = 20.0;

/// What waits in the recorder's time-ordered queue.
enum Pending {
    /// A whole snapshot.
    Scene(Box<Scene>),
    /// A mover frame: the movers' ids (the drone first) and their poses.
    Frame(Arc<[String]>, Vec<env::Pose>),
}

/// Schema name of [`TOPIC_DECISION`].
pub const SCHEMA_DECISION: &str = "vecsra.DecisionRecord";
/// Schema name of [`TOPIC_FACTS`].
pub const SCHEMA_FACTS: &str = "vecsra.DecisionFacts";
/// Schema name of [`TOPIC_MISSION`].
pub const SCHEMA_MISSION: &str = "vecsra.MissionReport";
/// Schema name of [`TOPIC_EVENTS`].
pub const SCHEMA_EVENT: &str = "vecsra.Event";

/// Every topic the writer creates, with its schema name and message encoding.
pub const CHANNELS: [(&str, &str, &str); 12] = [
    (TOPIC_SCENE_STATIC, "foxglove.SceneUpdate", "protobuf"),
    (TOPIC_SCENE_DYNAMIC, "foxglove.SceneUpdate", "protobuf"),
    (TOPIC_TF, "foxglove.FrameTransform", "protobuf"),
    (TOPIC_LOG, "foxglove.Log", "protobuf"),
    (TOPIC_DECISION, SCHEMA_DECISION, "json"),
    (TOPIC_FACTS, SCHEMA_FACTS, "json"),
    (TOPIC_MISSION, SCHEMA_MISSION, "json"),
    (TOPIC_EVENTS, SCHEMA_EVENT, "json"),
    (TOPIC_CAMERA, "foxglove.SceneUpdate", "protobuf"),
    (TOPIC_MOVERS, "foxglove.FrameTransforms", "protobuf"),
    (TOPIC_MAP_ROADMAP, "foxglove.SceneUpdate", "protobuf"),
    (TOPIC_MAP_NO_FLY, "foxglove.SceneUpdate", "protobuf"),
];

const EVENT_SCHEMA_JSON: &str = r#"{
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "title": "vecsra.Event",
  "description": "Something a decision did that a replay marks: a photo, spray, pickup, drop or report, or a command that failed",
  "type": "object",
  "required": ["step", "time_s", "end_s", "kind", "action", "outcome"],
  "properties": {
    "step": {"type": "integer", "description": "the decision's number"},
    "time_s": {"type": "number", "description": "simulated time of the decision, s"},
    "end_s": {"type": "number", "description": "simulated time when its command ended, s"},
    "kind": {"type": "string", "enum": ["photo", "spray", "pickup", "drop", "report", "failure"]},
    "action": {"type": "string", "description": "the action as the knowledge base chose it"},
    "outcome": {"type": "string", "description": "done, or the failure"}
  }
}"#;

/// The event a decision makes for [`TOPIC_EVENTS`], if any: `(kind, outcome)`.
pub fn event_of(rec: &DecisionRecord) -> Option<(&'static str, String)> {
    let action = rec.answer.as_ref().map(|a| a.action.as_str()).unwrap_or("");
    let (done, outcome) = match &rec.outcome {
        DecisionOutcome::Acted { outcome, .. } => (
            outcome.is_done(),
            if outcome.is_done() {
                "done".to_string()
            } else {
                format!("{:?}", outcome.result)
            },
        ),
        _ => return None,
    };
    if !done {
        return Some(("failure", outcome));
    }
    [
        ("photo(", "photo"),
        ("spray(", "spray"),
        ("pickup(", "pickup"),
        ("drop(", "drop"),
        ("report(", "report"),
    ]
    .iter()
    .find(|(p, _)| action.starts_with(p))
    .map(|(_, k)| (*k, outcome))
}

const DECISION_SCHEMA_JSON: &str = r#"{
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "title": "vecsra.DecisionRecord",
  "description": "One decision of a vecsra mission (vecsra_core::record::DecisionRecord)",
  "type": "object",
  "required": ["step", "sim_time_s", "sim_time_after_s", "query", "facts", "slice", "reason", "timings", "outcome"],
  "properties": {
    "step": {"type": "integer", "description": "1-based decision number"},
    "sim_time_s": {"type": "number", "description": "simulated time of the decision"},
    "sim_time_after_s": {"type": "number", "description": "simulated time after its action"},
    "query": {"type": "string"},
    "facts": {
      "type": "object",
      "properties": {
        "hash": {"type": "string"},
        "count": {"type": "integer"},
        "text": {"type": "string"},
        "added": {"type": "array", "items": {"type": "string"}},
        "removed": {"type": "array", "items": {"type": "string"}}
      }
    },
    "slice": {
      "type": "object",
      "properties": {
        "enabled": {"type": "boolean"},
        "rules": {"type": "array", "items": {"type": "integer"}},
        "facts_total": {"type": "integer"},
        "attempts": {"type": "array", "items": {"type": "object"}}
      }
    },
    "answer": {
      "type": ["object", "null"],
      "properties": {
        "action": {"type": "string"},
        "bindings": {"type": "object", "additionalProperties": {"type": "string"}},
        "steps": {"type": "integer"}
      }
    },
    "justification": {"description": "the justification tree"},
    "human": {"type": "string"},
    "reason": {"type": "string"},
    "timings": {
      "type": "object",
      "properties": {
        "observe_ms": {"type": "number"},
        "emit_ms": {"type": "number"},
        "slice_ms": {"type": "number"},
        "reason_ms": {"type": "number"},
        "act_ms": {"type": "number"},
        "engine_ms": {"type": "number"}
      }
    },
    "outcome": {"type": "object", "properties": {"kind": {"type": "string"}}}
  }
}"#;

const FACTS_SCHEMA_JSON: &str = r#"{
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "title": "vecsra.DecisionFacts",
  "description": "The whole fact set of one decision, rebuilt from the record's diffs",
  "type": "object",
  "required": ["step", "sim_time_s", "hash", "count", "facts"],
  "properties": {
    "step": {"type": "integer"},
    "sim_time_s": {"type": "number"},
    "hash": {"type": "string", "description": "FNV-1a hash of the emitted fact text"},
    "count": {"type": "integer"},
    "facts": {"type": "array", "items": {"type": "string"}}
  }
}"#;

const MISSION_SCHEMA_JSON: &str = r#"{
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "title": "vecsra.MissionReport",
  "description": "The end of a vecsra mission (vecsra_core::record::MissionReport)",
  "type": "object",
  "required": ["scenario", "seed", "goal", "success", "end", "actions", "decisions", "sim_time_s"],
  "properties": {
    "scenario": {"type": "string"},
    "seed": {"type": "integer"},
    "goal": {"type": "string"},
    "success": {"type": "boolean"},
    "end": {"type": "object"},
    "actions": {"type": "array", "items": {"type": "string"}},
    "decisions": {"type": "integer"},
    "sim_time_s": {"type": "number"},
    "reasoning_ms": {"type": "object"},
    "violations": {"type": "array"},
    "reports": {"type": "array"}
  }
}"#;

/// An error writing an MCAP file.
#[derive(Debug)]
pub enum McapWriteError {
    /// Creating or writing the file failed.
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The `mcap` writer failed.
    Mcap(mcap::McapError),
    /// A protobuf message could not be encoded.
    Encode(String),
    /// A JSON message could not be serialized.
    Json(serde_json::Error),
    /// A mover frame has another number of poses than the trail has movers.
    MoverFrame {
        /// The frame's simulated time.
        time_s: f64,
        /// Its poses.
        poses: usize,
        /// The trail's movers.
        movers: usize,
    },
    /// A sim time was negative or not finite.
    BadTime {
        /// What was being written.
        what: &'static str,
        /// The time.
        time_s: f64,
    },
}

impl fmt::Display for McapWriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            McapWriteError::Io { path, source } => write!(f, "cannot write `{path}`: {source}"),
            McapWriteError::Mcap(e) => write!(f, "MCAP writer: {e}"),
            McapWriteError::Encode(e) => write!(f, "protobuf encoding: {e}"),
            McapWriteError::Json(e) => write!(f, "JSON encoding: {e}"),
            McapWriteError::MoverFrame {
                time_s,
                poses,
                movers,
            } => write!(
                f,
                "a mover frame at {time_s} s has {poses} poses for {movers} movers"
            ),
            McapWriteError::BadTime { what, time_s } => {
                write!(f, "{what} has an invalid simulated time {time_s}")
            }
        }
    }
}

impl std::error::Error for McapWriteError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            McapWriteError::Io { source, .. } => Some(source),
            McapWriteError::Mcap(e) => Some(e),
            McapWriteError::Json(e) => Some(e),
            _ => None,
        }
    }
}

impl From<mcap::McapError> for McapWriteError {
    fn from(e: mcap::McapError) -> Self {
        McapWriteError::Mcap(e)
    }
}

impl From<serde_json::Error> for McapWriteError {
    fn from(e: serde_json::Error) -> Self {
        McapWriteError::Json(e)
    }
}

/// What the file is a recording of (the `vecsra` metadata record).
#[derive(Clone, Debug, PartialEq)]
pub struct RunInfo {
    /// Scenario name.
    pub scenario: String,
    /// The seed.
    pub seed: u64,
    /// The goal term.
    pub goal: String,
    /// The world flown (issue 17), written as the metadata record `world` (e.g. `digest`,
    /// `toml`); `None` writes no such record.
    pub world: Option<BTreeMap<String, String>>,
}

/// Simulated seconds to MCAP nanoseconds.
fn nanos(what: &'static str, time_s: f64) -> Result<u64, McapWriteError> {
    if !time_s.is_finite() || time_s < 0.0 {
        return Err(McapWriteError::BadTime { what, time_s });
    }
    Ok((time_s * 1e9).round() as u64)
}

fn stamp(ns: u64) -> Timestamp {
    Timestamp::new((ns / 1_000_000_000) as u32, (ns % 1_000_000_000) as u32)
}

fn encode<T: Encode>(msg: &T) -> Result<Vec<u8>, McapWriteError> {
    let mut buf = Vec::with_capacity(msg.encoded_len().unwrap_or(256));
    msg.encode(&mut buf)
        .map_err(|e| McapWriteError::Encode(e.to_string()))?;
    Ok(buf)
}

fn vec3(x: f64, y: f64, z: f64) -> Vector3 {
    Vector3 { x, y, z }
}

fn to_point(v: &Vector3) -> Point3 {
    Point3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

fn colour(c: [f32; 4]) -> Color {
    Color {
        r: f64::from(c[0]),
        g: f64::from(c[1]),
        b: f64::from(c[2]),
        a: f64::from(c[3]),
    }
}

fn fg_pose(p: &env::Pose) -> FgPose {
    FgPose {
        position: Some(vec3(p.position.x, p.position.y, p.position.z)),
        orientation: Some(Quaternion {
            x: p.rotation[0],
            y: p.rotation[1],
            z: p.rotation[2],
            w: p.rotation[3],
        }),
    }
}

fn identity_pose() -> FgPose {
    FgPose {
        position: Some(vec3(0.0, 0.0, 0.0)),
        orientation: Some(Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }),
    }
}

/// Half of a shape's height (for placing labels).
fn half_height(shape: &Shape) -> f64 {
    match shape {
        Shape::Box { half_extents } => half_extents.z,
        Shape::Sphere { radius } => *radius,
        Shape::Cylinder { half_height, .. } => *half_height,
    }
}

fn kv(key: &str, value: impl Into<String>) -> KeyValuePair {
    KeyValuePair {
        key: key.into(),
        value: value.into(),
    }
}

fn label(text: &str, at: (f64, f64, f64)) -> TextPrimitive {
    TextPrimitive {
        pose: Some(FgPose {
            position: Some(vec3(at.0, at.1, at.2)),
            orientation: identity_pose().orientation,
        }),
        billboard: true,
        font_size: 12.0,
        scale_invariant: true,
        color: Some(Color {
            r: 1.0,
            g: 1.0,
            b: 1.0,
            a: 0.9,
        }),
        text: text.into(),
    }
}

fn empty_entity(ns: u64, frame: &str, id: String) -> FgEntity {
    FgEntity {
        timestamp: Some(stamp(ns)),
        frame_id: frame.into(),
        id,
        lifetime: None,
        frame_locked: false,
        metadata: vec![],
        arrows: vec![],
        cubes: vec![],
        spheres: vec![],
        cylinders: vec![],
        lines: vec![],
        triangles: vec![],
        texts: vec![],
        models: vec![],
    }
}

/// One scene entity as a Foxglove entity (`pose` overrides where it is drawn).
fn entity(ns: u64, e: &SceneEntity, frame: &str, pose: FgPose, held: bool) -> FgEntity {
    let mut out = empty_entity(ns, frame, format!("obj/{}", e.id));
    out.frame_locked = frame != FRAME_WORLD;
    out.metadata = vec![
        kv("id", e.id.clone()),
        kv("kind", e.kind.as_str()),
        kv("moving", e.moving.to_string()),
    ];
    if held {
        out.metadata.push(kv("held", "true"));
    }
    let color = Some(colour(e.colour));
    match &e.shape {
        Shape::Box { half_extents } => out.cubes.push(CubePrimitive {
            pose: Some(pose),
            size: Some(vec3(
                2.0 * half_extents.x,
                2.0 * half_extents.y,
                2.0 * half_extents.z,
            )),
            color,
        }),
        Shape::Sphere { radius } => out.spheres.push(SpherePrimitive {
            pose: Some(pose),
            size: Some(vec3(2.0 * radius, 2.0 * radius, 2.0 * radius)),
            color,
        }),
        Shape::Cylinder {
            radius,
            half_height,
        } => out.cylinders.push(CylinderPrimitive {
            pose: Some(pose),
            size: Some(vec3(2.0 * radius, 2.0 * radius, 2.0 * half_height)),
            bottom_scale: 1.0,
            top_scale: 1.0,
            color,
        }),
    }
    if !matches!(e.kind, ObjectKind::Ground | ObjectKind::Road) {
        let p = pose.position.unwrap_or_default();
        out.texts
            .push(label(&e.id, (p.x, p.y, p.z + half_height(&e.shape) + 0.8)));
    }
    out
}

fn zone_entity(ns: u64, z: &env::Zone) -> FgEntity {
    let mut out = empty_entity(ns, FRAME_WORLD, format!("zone/{}", z.id));
    out.metadata = vec![kv("id", z.id.clone()), kv("kind", z.kind.as_str())];
    let (r, g, b) = match z.kind {
        ZoneKind::NoFly => (0.9, 0.1, 0.1),
        ZoneKind::NoDriving => (1.0, 0.55, 0.0),
        _ => (0.2, 0.4, 1.0),
    };
    let cx = 0.5 * (z.min[0] + z.max[0]);
    let cy = 0.5 * (z.min[1] + z.max[1]);
    out.cubes.push(CubePrimitive {
        pose: Some(FgPose {
            position: Some(vec3(cx, cy, 0.5 * z.ceiling_m)),
            orientation: identity_pose().orientation,
        }),
        size: Some(vec3(
            (z.max[0] - z.min[0]).abs(),
            (z.max[1] - z.min[1]).abs(),
            z.ceiling_m.abs(),
        )),
        color: Some(Color { r, g, b, a: 0.15 }),
    });
    out.texts.push(label(
        &format!("{} ({})", z.id, z.kind.as_str()),
        (cx, cy, z.ceiling_m + 0.5),
    ));
    out
}

fn waypoint_entity(ns: u64, w: &env::Waypoint) -> FgEntity {
    let mut out = empty_entity(ns, FRAME_WORLD, format!("wp/{}", w.id));
    out.metadata = vec![kv("id", w.id.clone()), kv("role", w.role.as_str())];
    if let Some(t) = &w.target {
        out.metadata.push(kv("target", t.clone()));
    }
    let p = &w.position;
    out.spheres.push(SpherePrimitive {
        pose: Some(FgPose {
            position: Some(vec3(p.x, p.y, p.z)),
            orientation: identity_pose().orientation,
        }),
        size: Some(vec3(0.6, 0.6, 0.6)),
        color: Some(Color {
            r: 0.7,
            g: 0.7,
            b: 0.7,
            a: 0.6,
        }),
    });
    out.texts.push(label(&w.id, (p.x, p.y, p.z + 0.7)));
    out
}

fn delete_all(ns: u64) -> SceneEntityDeletion {
    SceneEntityDeletion {
        timestamp: Some(stamp(ns)),
        r#type: scene_entity_deletion::Type::All as i32,
        id: String::new(),
    }
}

/// The drone's pose in the world: its scene entity's pose, or its state's position.
fn drone_pose(scene: &Scene) -> env::Pose {
    scene
        .entities
        .iter()
        .find(|e| e.kind == ObjectKind::Drone)
        .map(|e| e.pose)
        .unwrap_or(env::Pose {
            position: scene.drone.position,
            rotation: [0.0, 0.0, 0.0, 1.0],
        })
}

/// `p` (world frame) in the frame of `pose`: the inverse rotation of `p - pose.position`.
fn to_local(pose: &env::Pose, p: &env::Vec3) -> Point3 {
    let [qx, qy, qz, qw] = pose.rotation;
    let d = [
        p.x - pose.position.x,
        p.y - pose.position.y,
        p.z - pose.position.z,
    ];
    // Rotate by the conjugate (-qx, -qy, -qz, qw): v' = v + 2w(u x v) + 2u x (u x v), u = -q.xyz.
    let u = [-qx, -qy, -qz];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let t = cross(u, d);
    let t = [2.0 * t[0], 2.0 * t[1], 2.0 * t[2]];
    let c = cross(u, t);
    Point3 {
        x: d[0] + qw * t[0] + c[0],
        y: d[1] + qw * t[1] + c[1],
        z: d[2] + qw * t[2] + c[2],
    }
}

/// The messages of one snapshot: the static and dynamic scene updates, the drone's transform
/// and the other movers' transforms.
fn scene_messages(
    ns: u64,
    scene: &Scene,
) -> (SceneUpdate, SceneUpdate, FrameTransform, FrameTransforms) {
    let mut statics = SceneUpdate {
        deletions: vec![delete_all(ns)],
        entities: vec![],
    };
    let mut dynamics = SceneUpdate {
        deletions: vec![delete_all(ns)],
        entities: vec![],
    };
    let mut movers = FrameTransforms { transforms: vec![] };
    let drone = drone_pose(scene);
    let holding = scene.drone.holding.as_deref();
    for e in &scene.entities {
        if e.kind == ObjectKind::Drone {
            dynamics
                .entities
                .push(entity(ns, e, FRAME_DRONE, identity_pose(), false));
            continue;
        }
        if !e.moving {
            statics
                .entities
                .push(entity(ns, e, FRAME_WORLD, fg_pose(&e.pose), false));
            continue;
        }
        // A mover is drawn in its own frame, which `/movers` moves at MOVER_HZ.
        let frame = mover_frame(&e.id);
        let held = holding == Some(e.id.as_str());
        let mut fe = entity(ns, e, &frame, identity_pose(), held);
        if held {
            fe.lines.push(LinePrimitive {
                r#type: line_primitive::Type::LineStrip as i32,
                pose: Some(identity_pose()),
                thickness: 0.05,
                scale_invariant: false,
                points: vec![
                    Point3 {
                        x: 0.0,
                        y: 0.0,
                        z: 0.0,
                    },
                    to_local(&e.pose, &drone.position),
                ],
                color: Some(Color {
                    r: 1.0,
                    g: 0.9,
                    b: 0.1,
                    a: 1.0,
                }),
                colors: vec![],
                indices: vec![],
            });
        }
        dynamics.entities.push(fe);
        movers.transforms.push(frame_transform(ns, &frame, &e.pose));
    }
    statics
        .entities
        .extend(scene.zones.iter().map(|z| zone_entity(ns, z)));
    statics
        .entities
        .extend(scene.waypoints.iter().map(|w| waypoint_entity(ns, w)));
    let tf = frame_transform(ns, FRAME_DRONE, &drone);
    (statics, dynamics, tf, movers)
}

/// The transform `world` → `child` for a pose.
fn frame_transform(ns: u64, child: &str, pose: &env::Pose) -> FrameTransform {
    FrameTransform {
        timestamp: Some(stamp(ns)),
        parent_frame_id: FRAME_WORLD.into(),
        child_frame_id: child.into(),
        translation: Some(vec3(pose.position.x, pose.position.y, pose.position.z)),
        rotation: Some(Quaternion {
            x: pose.rotation[0],
            y: pose.rotation[1],
            z: pose.rotation[2],
            w: pose.rotation[3],
        }),
    }
}

fn line_list(points: Vec<Point3>, thickness: f64, color: Color) -> LinePrimitive {
    LinePrimitive {
        r#type: line_primitive::Type::LineList as i32,
        pose: Some(identity_pose()),
        thickness,
        scale_invariant: true,
        points,
        color: Some(color),
        colors: vec![],
        indices: vec![],
    }
}

fn point(v: &env::Vec3) -> Point3 {
    Point3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

/// The roadmap ([`TOPIC_MAP_ROADMAP`]): one entity `roadmap` with every edge as a line and
/// every node as a small sphere (the generated `rm_…` nodes smaller and bluer than the
/// waypoints), its node and edge counts as metadata.
pub fn roadmap_update(ns: u64, graph: &env::MapGraph) -> SceneUpdate {
    let mut e = empty_entity(ns, FRAME_WORLD, "roadmap".into());
    e.metadata = vec![
        kv("nodes", graph.nodes.len().to_string()),
        kv("edges", graph.edges.len().to_string()),
    ];
    let points: Vec<Point3> = graph
        .edges
        .iter()
        .filter_map(|&(a, b)| Some([graph.nodes.get(a)?, graph.nodes.get(b)?]))
        .flat_map(|[a, b]| [point(&a.1), point(&b.1)])
        .collect();
    e.lines.push(line_list(
        points,
        1.0,
        Color {
            r: 0.3,
            g: 0.85,
            b: 0.95,
            a: 0.45,
        },
    ));
    for (id, p) in &graph.nodes {
        let generated = id.starts_with("rm_");
        let d = if generated { 0.4 } else { 0.7 };
        e.spheres.push(SpherePrimitive {
            pose: Some(FgPose {
                position: Some(vec3(p.x, p.y, p.z)),
                orientation: identity_pose().orientation,
            }),
            size: Some(vec3(d, d, d)),
            color: Some(Color {
                r: if generated { 0.3 } else { 0.9 },
                g: 0.85,
                b: 0.95,
                a: 0.8,
            }),
        });
    }
    SceneUpdate {
        deletions: vec![delete_all(ns)],
        entities: vec![e],
    }
}

/// The twelve edges of the box from `lo` to `hi`, as a line list.
fn box_edges(lo: [f64; 3], hi: [f64; 3]) -> Vec<Point3> {
    let c = |i: usize| Point3 {
        x: if i & 1 == 0 { lo[0] } else { hi[0] },
        y: if i & 2 == 0 { lo[1] } else { hi[1] },
        z: if i & 4 == 0 { lo[2] } else { hi[2] },
    };
    let mut v = Vec::with_capacity(24);
    for i in 0..8usize {
        for bit in [1usize, 2, 4] {
            if i & bit == 0 {
                v.push(c(i));
                v.push(c(i | bit));
            }
        }
    }
    v
}

/// The no-fly zones ([`TOPIC_MAP_NO_FLY`]): one entity `no_fly/<id>` per zone, with the
/// zone's prism (a translucent red cube and its edges) and, thinner, the prism grown by
/// `inflation_m`, the margin the planner keeps from it.
pub fn no_fly_update(ns: u64, zones: &[env::Zone], inflation_m: f64) -> SceneUpdate {
    let red = |a: f64| Color {
        r: 1.0,
        g: 0.15,
        b: 0.1,
        a,
    };
    let entities = zones
        .iter()
        .filter(|z| z.kind == ZoneKind::NoFly)
        .map(|z| {
            let mut e = empty_entity(ns, FRAME_WORLD, format!("no_fly/{}", z.id));
            e.metadata = vec![
                kv("id", z.id.clone()),
                kv("kind", z.kind.as_str()),
                kv("ceiling_m", z.ceiling_m.to_string()),
                kv("planner_margin_m", inflation_m.to_string()),
            ];
            let lo = [z.min[0].min(z.max[0]), z.min[1].min(z.max[1]), 0.0];
            let hi = [z.min[0].max(z.max[0]), z.min[1].max(z.max[1]), z.ceiling_m];
            e.cubes.push(CubePrimitive {
                pose: Some(FgPose {
                    position: Some(vec3(
                        0.5 * (lo[0] + hi[0]),
                        0.5 * (lo[1] + hi[1]),
                        0.5 * (lo[2] + hi[2]),
                    )),
                    orientation: identity_pose().orientation,
                }),
                size: Some(vec3(hi[0] - lo[0], hi[1] - lo[1], (hi[2] - lo[2]).abs())),
                color: Some(red(0.12)),
            });
            e.lines.push(line_list(box_edges(lo, hi), 3.0, red(0.95)));
            if inflation_m > 0.0 {
                let m = inflation_m;
                e.lines.push(line_list(
                    box_edges(
                        [lo[0] - m, lo[1] - m, 0.0],
                        [hi[0] + m, hi[1] + m, hi[2] + m],
                    ),
                    1.0,
                    red(0.5),
                ));
            }
            e.texts.push(label(
                &format!("{} (no-fly, {:.0} m)", z.id, z.ceiling_m),
                (0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), hi[2] + 1.5),
            ));
            e
        })
        .collect();
    SceneUpdate {
        deletions: vec![delete_all(ns)],
        entities,
    }
}

/// What identifies the static part of a scene (to publish it only when it changes).
fn static_key(scene: &Scene) -> String {
    let statics: Vec<&SceneEntity> = scene.entities.iter().filter(|e| !e.moving).collect();
    serde_json::to_string(&(&statics, &scene.zones, &scene.waypoints)).unwrap_or_default()
}

/// The log line of a decision and its level.
pub fn log_line(rec: &DecisionRecord) -> (String, log::Level) {
    let (outcome, level) = match &rec.outcome {
        DecisionOutcome::Acted { outcome, .. } => match &outcome.result {
            CommandResult::Done => (
                format!("done in {:.1}s", outcome.duration_s),
                log::Level::Info,
            ),
            CommandResult::Failed(why) => (
                format!("failed: {} after {:.1}s", why.tag(), outcome.duration_s),
                log::Level::Warning,
            ),
        },
        DecisionOutcome::Done => ("mission complete".to_string(), log::Level::Info),
        DecisionOutcome::Infeasible { reason } => {
            (format!("infeasible: {reason}"), log::Level::Warning)
        }
        DecisionOutcome::NoLegalPlan { .. } => ("no legal plan".to_string(), log::Level::Error),
        DecisionOutcome::EngineFailure {
            error, restarted, ..
        } => (
            format!(
                "engine failure ({}): {error}",
                if *restarted {
                    "restarted"
                } else {
                    "not restarted"
                }
            ),
            log::Level::Error,
        ),
        DecisionOutcome::Aborted { error, .. } => (format!("aborted: {error}"), log::Level::Error),
    };
    (
        format!(
            "#{} t={:.1}s {} — {} [{}]",
            rec.step,
            rec.sim_time_s,
            rec.action_text(),
            rec.reason,
            outcome
        ),
        level,
    )
}

/// The rebuilt fact set of one decision ([`TOPIC_FACTS`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecisionFacts {
    /// The decision.
    pub step: u32,
    /// Its simulated time.
    pub sim_time_s: f64,
    /// The record's hash of the emitted fact text.
    pub hash: String,
    /// The record's fact count.
    pub count: usize,
    /// Every fact line.
    pub facts: Vec<String>,
}

struct Channels {
    scene_static: u16,
    scene_dynamic: u16,
    tf: u16,
    log: u16,
    decision: u16,
    facts: u16,
    mission: u16,
    events: u16,
    camera: u16,
    movers: u16,
    roadmap: u16,
    no_fly: u16,
}

/// Writes a mission as MCAP; see the module docs for the channels.
///
/// Feed it snapshots ([`McapRecorder::scene`], usually through a [`SceneTap`]) and decision
/// records ([`McapRecorder::decision`]) in the order they happen, then call
/// [`McapRecorder::finish`]. Snapshots are held back until the decision made at or after their
/// time has been written, so the file stays in time order.
pub struct McapRecorder<W: Write + Seek> {
    writer: mcap::Writer<W>,
    channels: Channels,
    sequence: u32,
    pending: Vec<(u64, Pending)>,
    last_scene_ns: Option<u64>,
    last_static: Option<String>,
    fact_lines: Vec<String>,
    last_ns: u64,
    error: Option<McapWriteError>,
    path: String,
    /// The camera's field of view, degrees (the mission's `camera_fov_deg`).
    camera_fov_deg: f64,
    /// The latest snapshot, to place the camera's view cone.
    last_seen_scene: Option<Box<Scene>>,
    /// True once the map topics are written.
    map_written: bool,
    /// Mover frames the world dropped (over its bound between two takes).
    dropped_frames: u64,
}

/// The camera's field of view when the mission does not say, degrees.
const DEFAULT_CAMERA_FOV_DEG: f64 = 60.0;

impl McapRecorder<BufWriter<File>> {
    /// Creates `path` and starts the recording.
    ///
    /// # Errors
    /// The file cannot be created, or the header cannot be written.
    pub fn create(path: &Path, info: &RunInfo) -> Result<Self, McapWriteError> {
        let file = File::create(path).map_err(|source| McapWriteError::Io {
            path: path.display().to_string(),
            source,
        })?;
        let mut rec = McapRecorder::new(BufWriter::new(file), info)?;
        rec.path = path.display().to_string();
        Ok(rec)
    }
}

impl<W: Write + Seek> McapRecorder<W> {
    /// Starts a recording on `w`: header, schemas, channels and the `vecsra` metadata.
    ///
    /// # Errors
    /// The underlying writer fails.
    pub fn new(w: W, info: &RunInfo) -> Result<Self, McapWriteError> {
        let opts = mcap::WriteOptions::new()
            .profile("")
            .library(concat!("vecsra-cli ", env!("CARGO_PKG_VERSION")))
            // Single-threaded zstd: deterministic bytes and no worker threads.
            .compression_threads(0);
        let mut writer = mcap::Writer::with_options(w, opts)?;
        let none = BTreeMap::new();
        let proto = |writer: &mut mcap::Writer<W>,
                     schema: Option<foxglove::Schema>,
                     topic: &str|
         -> Result<u16, McapWriteError> {
            let schema = schema.ok_or_else(|| {
                McapWriteError::Encode(format!("no schema for the messages of {topic}"))
            })?;
            let sid = writer.add_schema(&schema.name, &schema.encoding, &schema.data)?;
            Ok(writer.add_channel(sid, topic, "protobuf", &none)?)
        };
        let scene_static = proto(&mut writer, SceneUpdate::get_schema(), TOPIC_SCENE_STATIC)?;
        let scene_dynamic = proto(&mut writer, SceneUpdate::get_schema(), TOPIC_SCENE_DYNAMIC)?;
        let tf = proto(&mut writer, FrameTransform::get_schema(), TOPIC_TF)?;
        let log = proto(&mut writer, Log::get_schema(), TOPIC_LOG)?;
        let json = |writer: &mut mcap::Writer<W>,
                    name: &str,
                    schema: &str,
                    topic: &str|
         -> Result<u16, McapWriteError> {
            let sid = writer.add_schema(name, "jsonschema", schema.as_bytes())?;
            Ok(writer.add_channel(sid, topic, "json", &none)?)
        };
        let decision = json(
            &mut writer,
            SCHEMA_DECISION,
            DECISION_SCHEMA_JSON,
            TOPIC_DECISION,
        )?;
        let facts = json(&mut writer, SCHEMA_FACTS, FACTS_SCHEMA_JSON, TOPIC_FACTS)?;
        let mission = json(
            &mut writer,
            SCHEMA_MISSION,
            MISSION_SCHEMA_JSON,
            TOPIC_MISSION,
        )?;
        let events = json(&mut writer, SCHEMA_EVENT, EVENT_SCHEMA_JSON, TOPIC_EVENTS)?;
        let camera = proto(&mut writer, SceneUpdate::get_schema(), TOPIC_CAMERA)?;
        let movers = proto(&mut writer, FrameTransforms::get_schema(), TOPIC_MOVERS)?;
        let roadmap = proto(&mut writer, SceneUpdate::get_schema(), TOPIC_MAP_ROADMAP)?;
        let no_fly = proto(&mut writer, SceneUpdate::get_schema(), TOPIC_MAP_NO_FLY)?;
        writer.write_metadata(&mcap::records::Metadata {
            name: "vecsra".into(),
            metadata: BTreeMap::from([
                ("scenario".to_string(), info.scenario.clone()),
                ("seed".to_string(), info.seed.to_string()),
                ("goal".to_string(), info.goal.clone()),
                (
                    "writer".to_string(),
                    concat!("vecsra-cli ", env!("CARGO_PKG_VERSION")).to_string(),
                ),
            ]),
        })?;
        if let Some(world) = &info.world {
            writer.write_metadata(&mcap::records::Metadata {
                name: "world".into(),
                metadata: world.clone(),
            })?;
        }
        Ok(McapRecorder {
            writer,
            channels: Channels {
                scene_static,
                scene_dynamic,
                tf,
                log,
                decision,
                facts,
                mission,
                events,
                camera,
                movers,
                roadmap,
                no_fly,
            },
            map_written: false,
            dropped_frames: 0,
            camera_fov_deg: DEFAULT_CAMERA_FOV_DEG,
            last_seen_scene: None,
            sequence: 0,
            pending: vec![],
            last_scene_ns: None,
            last_static: None,
            fact_lines: vec![],
            last_ns: 0,
            error: None,
            path: String::new(),
        })
    }

    fn put(&mut self, channel_id: u16, ns: u64, data: &[u8]) -> Result<(), McapWriteError> {
        self.sequence += 1;
        // Keep the file in time order even if a caller's clock steps back.
        let ns = ns.max(self.last_ns);
        self.last_ns = ns;
        self.writer.write_to_known_channel(
            &MessageHeader {
                channel_id,
                sequence: self.sequence,
                log_time: ns,
                publish_time: ns,
            },
            data,
        )?;
        Ok(())
    }

    fn remember<T>(&mut self, r: Result<T, McapWriteError>) {
        if let Err(e) = r
            && self.error.is_none()
        {
            self.error = Some(e);
        }
    }

    /// Queues a snapshot of the world (written with the next decision, or at the end).
    /// A snapshot at the same simulated time as the previous one is dropped (no time passed).
    pub fn scene(&mut self, scene: &Scene) {
        self.last_seen_scene = Some(Box::new(scene.clone()));
        match nanos("scene", scene.time_s) {
            Ok(ns) => {
                // A mover frame at the snapshot's time gives way to the snapshot.
                while let Some((t, Pending::Frame(..))) = self.pending.last()
                    && *t >= ns
                {
                    self.pending.pop();
                }
                let last = self.pending.last().map(|(t, _)| *t).or(self.last_scene_ns);
                if last.is_none_or(|l| l < ns) {
                    self.pending
                        .push((ns, Pending::Scene(Box::new(scene.clone()))));
                }
            }
            Err(e) => self.remember::<()>(Err(e)),
        }
    }

    /// Queues the mover frames of `trail` (see [`MOVER_HZ`]); frames not after the last
    /// queued message are skipped.
    pub fn mover_frames(&mut self, trail: env::MoverTrail) {
        self.dropped_frames += trail.dropped;
        if trail.ids.is_empty() {
            return;
        }
        let ids: Arc<[String]> = trail.ids.into();
        for frame in trail.frames {
            if frame.poses.len() != ids.len() {
                self.remember::<()>(Err(McapWriteError::MoverFrame {
                    time_s: frame.time_s,
                    poses: frame.poses.len(),
                    movers: ids.len(),
                }));
                return;
            }
            match nanos("mover frame", frame.time_s) {
                Ok(ns) => {
                    let last = self.pending.last().map(|(t, _)| *t).or(self.last_scene_ns);
                    if last.is_none_or(|l| l < ns) {
                        self.pending
                            .push((ns, Pending::Frame(Arc::clone(&ids), frame.poses)));
                    }
                }
                Err(e) => self.remember::<()>(Err(e)),
            }
        }
    }

    fn write_frame(
        &mut self,
        ns: u64,
        ids: &[String],
        poses: &[env::Pose],
    ) -> Result<(), McapWriteError> {
        self.last_scene_ns = Some(ns);
        let mut it = ids.iter().zip(poses);
        if let Some((_, drone)) = it.next() {
            let data = encode(&frame_transform(ns, FRAME_DRONE, drone))?;
            self.put(self.channels.tf, ns, &data)?;
        }
        let movers = FrameTransforms {
            transforms: it
                .map(|(id, pose)| frame_transform(ns, &mover_frame(id), pose))
                .collect(),
        };
        if !movers.transforms.is_empty() {
            let data = encode(&movers)?;
            self.put(self.channels.movers, ns, &data)?;
        }
        Ok(())
    }

    /// Writes the map topics ([`TOPIC_MAP_ROADMAP`], [`TOPIC_MAP_NO_FLY`]) once, at simulated
    /// time `time_s`: the roadmap of `graph` (none drawn without one) and the no-fly zones
    /// of `zones`. Later calls do nothing.
    pub fn map(&mut self, time_s: f64, graph: Option<&env::MapGraph>, zones: &[env::Zone]) {
        if self.map_written || self.error.is_some() {
            return;
        }
        self.map_written = true;
        let r = (|| {
            let ns = nanos("map", time_s)?;
            let empty = env::MapGraph::default();
            let graph = graph.unwrap_or(&empty);
            let data = encode(&roadmap_update(ns, graph))?;
            self.put(self.channels.roadmap, ns, &data)?;
            let data = encode(&no_fly_update(ns, zones, graph.inflation_m))?;
            self.put(self.channels.no_fly, ns, &data)
        })();
        self.remember(r);
    }

    fn write_scene(&mut self, ns: u64, scene: &Scene) -> Result<(), McapWriteError> {
        self.last_scene_ns = Some(ns);
        let (statics, dynamics, tf, movers) = scene_messages(ns, scene);
        let key = static_key(scene);
        if self.last_static.as_deref() != Some(key.as_str()) {
            let data = encode(&statics)?;
            self.put(self.channels.scene_static, ns, &data)?;
            self.last_static = Some(key);
        }
        // The frames first, then the entities drawn in them.
        let data = encode(&tf)?;
        self.put(self.channels.tf, ns, &data)?;
        if !movers.transforms.is_empty() {
            let data = encode(&movers)?;
            self.put(self.channels.movers, ns, &data)?;
        }
        let data = encode(&dynamics)?;
        self.put(self.channels.scene_dynamic, ns, &data)
    }

    fn flush_scenes(&mut self, until_ns: Option<u64>) -> Result<(), McapWriteError> {
        let split = match until_ns {
            Some(t) => self.pending.partition_point(|(ns, _)| *ns <= t),
            None => self.pending.len(),
        };
        let ready: Vec<(u64, Pending)> = self.pending.drain(..split).collect();
        for (ns, item) in &ready {
            match item {
                Pending::Scene(scene) => self.write_scene(*ns, scene)?,
                Pending::Frame(ids, poses) => self.write_frame(*ns, ids, poses)?,
            }
        }
        Ok(())
    }

    fn write_decision(&mut self, rec: &DecisionRecord) -> Result<(), McapWriteError> {
        let ns = nanos("decision", rec.sim_time_s)?;
        self.flush_scenes(Some(ns))?;
        let (message, level) = log_line(rec);
        let log_msg = Log {
            timestamp: Some(stamp(ns)),
            level: level as i32,
            message,
            name: "vecsra.agent".into(),
            file: String::new(),
            line: rec.step,
        };
        let data = encode(&log_msg)?;
        self.put(self.channels.log, ns, &data)?;
        let data = serde_json::to_vec(rec)?;
        self.put(self.channels.decision, ns, &data)?;
        // Rebuild the whole fact set from the record's diffs (record.rs).
        if let Some(text) = &rec.facts.text {
            self.fact_lines = text.lines().map(str::to_string).collect();
        } else {
            let removed: std::collections::HashSet<&str> =
                rec.facts.removed.iter().map(String::as_str).collect();
            self.fact_lines.retain(|l| !removed.contains(l.as_str()));
            self.fact_lines.extend(rec.facts.added.iter().cloned());
        }
        let facts = DecisionFacts {
            step: rec.step,
            sim_time_s: rec.sim_time_s,
            hash: rec.facts.hash.clone(),
            count: rec.facts.count,
            facts: self.fact_lines.clone(),
        };
        let data = serde_json::to_vec(&facts)?;
        self.put(self.channels.facts, ns, &data)?;
        if let Some((kind, outcome)) = event_of(rec) {
            let action = rec.answer.as_ref().map_or("", |a| a.action.as_str());
            let ev = serde_json::json!({
                "step": rec.step,
                "time_s": rec.sim_time_s,
                "end_s": rec.sim_time_after_s,
                "kind": kind,
                "action": action,
                "outcome": outcome,
            });
            self.put(self.channels.events, ns, &serde_json::to_vec(&ev)?)?;
            if kind == "photo"
                && let Some(cone) = self.view_cone(ns, rec, action)
            {
                let data = encode(&cone)?;
                self.put(self.channels.camera, ns, &data)?;
            }
        }
        Ok(())
    }

    /// The camera's view cone for a photo of the object the action names: four edges from
    /// the drone toward it, as wide as the camera's field of view, shown while the photo is
    /// taken.
    fn view_cone(&self, ns: u64, rec: &DecisionRecord, action: &str) -> Option<SceneUpdate> {
        let target = action.strip_prefix("photo(")?.strip_suffix(')')?;
        let scene = self.last_seen_scene.as_ref()?;
        let drone = scene.drone.position;
        let obj = scene
            .entities
            .iter()
            .find(|e| e.id == target)?
            .pose
            .position;
        let d = [obj.x - drone.x, obj.y - drone.y, obj.z - drone.z];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        if len < 1e-6 {
            return None;
        }
        let f = [d[0] / len, d[1] / len, d[2] / len];
        // Two axes across the view: right (horizontal) and up.
        let mut r = [f[1], -f[0], 0.0];
        let rl = (r[0] * r[0] + r[1] * r[1]).sqrt();
        if rl < 1e-6 {
            r = [1.0, 0.0, 0.0];
        } else {
            r = [r[0] / rl, r[1] / rl, 0.0];
        }
        let u = [
            r[1] * f[2] - r[2] * f[1],
            r[2] * f[0] - r[0] * f[2],
            r[0] * f[1] - r[1] * f[0],
        ];
        let half = len * (self.camera_fov_deg.to_radians() / 2.0).tan();
        let apex = vec3(drone.x, drone.y, drone.z);
        let mut points = Vec::new();
        let mut corners = Vec::new();
        for (a, b) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
            let c = vec3(
                obj.x + half * (a * r[0] + b * u[0]),
                obj.y + half * (a * r[1] + b * u[1]),
                obj.z + half * (a * r[2] + b * u[2]),
            );
            points.push(to_point(&apex));
            points.push(to_point(&c));
            corners.push(c);
        }
        for k in 0..4 {
            points.push(to_point(&corners[k]));
            points.push(to_point(&corners[(k + 1) % 4]));
        }
        let mut e = empty_entity(ns, FRAME_WORLD, format!("camera/{}", rec.step));
        let secs = (rec.sim_time_after_s - rec.sim_time_s).max(0.5);
        e.lifetime = Some(foxglove::messages::Duration::new(
            secs.trunc() as i32,
            (secs.fract() * 1e9) as u32,
        ));
        e.metadata = vec![kv("target", target), kv("step", rec.step.to_string())];
        e.lines.push(LinePrimitive {
            r#type: line_primitive::Type::LineList as i32,
            pose: Some(identity_pose()),
            thickness: 2.0,
            scale_invariant: true,
            points,
            color: Some(Color {
                r: 1.0,
                g: 0.85,
                b: 0.1,
                a: 0.9,
            }),
            colors: vec![],
            indices: vec![],
        });
        Some(SceneUpdate {
            deletions: vec![],
            entities: vec![e],
        })
    }

    /// Writes a decision: its log line, its record and its fact set, after the snapshots taken
    /// up to its time.
    pub fn decision(&mut self, rec: &DecisionRecord) {
        if self.error.is_some() {
            return;
        }
        let r = self.write_decision(rec);
        self.remember(r);
    }

    /// Writes the remaining snapshots and the mission report, and closes the file (summary,
    /// indexes, footer).
    ///
    /// # Errors
    /// The first error met while recording, or one while finishing.
    pub fn finish(mut self, report: &MissionReport) -> Result<W, McapWriteError> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.flush_scenes(None)?;
        let ns = nanos("mission report", report.sim_time_s)?;
        let data = serde_json::to_vec(report)?;
        self.put(self.channels.mission, ns, &data)?;
        self.writer.write_metadata(&mcap::records::Metadata {
            name: "movers".into(),
            metadata: BTreeMap::from([
                ("hz".to_string(), MOVER_HZ.to_string()),
                (
                    "dropped_frames".to_string(),
                    self.dropped_frames.to_string(),
                ),
            ]),
        })?;
        self.writer.finish()?;
        let mut w = self.writer.into_inner();
        w.flush().map_err(|source| McapWriteError::Io {
            path: self.path.clone(),
            source,
        })?;
        Ok(w)
    }
}

impl<W: Write + Seek> McapRecorder<W> {
    /// Starts the mover samples of `env` at [`MOVER_HZ`] and writes the map topics; call
    /// before the mission.
    pub fn start(&mut self, env: &mut dyn Environment) {
        if let Some(fov) = env.mission().params.get("camera_fov_deg")
            && fov.is_finite()
            && *fov > 0.0
        {
            self.camera_fov_deg = *fov;
        }
        env.start_mover_trail(MOVER_HZ);
        let scene = env.scene();
        self.map(scene.time_s, env.map_graph().as_ref(), &scene.zones);
    }

    /// Queues the mover frames `env` sampled since the last call, then takes a snapshot.
    pub fn snapshot(&mut self, env: &mut dyn Environment) {
        let trail = env.take_mover_trail();
        let scene = env.scene();
        self.mover_frames(trail);
        self.scene(&scene);
    }
}

/// The recorder watches the loop: a snapshot after every observation and every command,
/// every decision record as it is made (recording errors are kept for [`McapRecorder::finish`]).
impl<W: Write + Seek> Observer for McapRecorder<W> {
    fn on_observe(&mut self, env: &mut dyn Environment) {
        self.snapshot(env);
    }

    fn on_step(&mut self, env: &mut dyn Environment) {
        self.snapshot(env);
    }

    fn on_decision(&mut self, record: &DecisionRecord) {
        self.decision(record);
    }
}

/// Records a whole mission: starts the pose samples of `env`, runs `run` with the recorder
/// as an [`Observer`] of the loop, takes the last snapshot and closes the file with the report
/// `run` returns.
///
/// # Errors
/// Whatever `run` fails with, or a recording error (converted with `From`).
pub fn record_mission<W, E, F>(
    mut recorder: McapRecorder<W>,
    env: &mut dyn Environment,
    run: F,
) -> Result<(MissionReport, W), E>
where
    W: Write + Seek,
    E: From<McapWriteError>,
    F: FnOnce(&mut dyn Environment, &mut McapRecorder<W>) -> Result<MissionReport, E>,
{
    recorder.start(env);
    let report = run(env, &mut recorder)?;
    recorder.snapshot(env);
    let w = recorder.finish(&report)?;
    Ok((report, w))
}

/// An error reading an MCAP file back.
#[derive(Debug)]
pub enum McapReadError {
    /// The `mcap` reader rejected the file (truncated, bad magic, bad CRC, bad record).
    Mcap(mcap::McapError),
    /// The file has no summary section with statistics.
    NoSummary,
    /// The summary's statistics disagree with the messages read.
    Statistics(String),
    /// Two records give one schema or channel id different contents.
    Conflict(String),
    /// A message could not be decoded.
    Decode {
        /// The topic.
        topic: String,
        /// The message's sequence number.
        sequence: u32,
        /// Why.
        detail: String,
    },
    /// The replay is incomplete or inconsistent ([`Replay::check`]).
    Replay(String),
}

impl fmt::Display for McapReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            McapReadError::Mcap(e) => write!(f, "not a valid MCAP file: {e}"),
            McapReadError::NoSummary => {
                write!(
                    f,
                    "the MCAP file has no summary statistics (was it finished?)"
                )
            }
            McapReadError::Statistics(s) => write!(f, "MCAP statistics disagree: {s}"),
            McapReadError::Conflict(s) => write!(f, "conflicting MCAP records: {s}"),
            McapReadError::Decode {
                topic,
                sequence,
                detail,
            } => write!(f, "cannot decode message {sequence} on {topic}: {detail}"),
            McapReadError::Replay(s) => write!(f, "incomplete replay: {s}"),
        }
    }
}

impl std::error::Error for McapReadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            McapReadError::Mcap(e) => Some(e),
            _ => None,
        }
    }
}

impl From<mcap::McapError> for McapReadError {
    fn from(e: mcap::McapError) -> Self {
        McapReadError::Mcap(e)
    }
}

/// A channel as read back.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelInfo {
    /// Its topic.
    pub topic: String,
    /// Its schema's name (empty without a schema).
    pub schema: String,
    /// Its schema's encoding.
    pub schema_encoding: String,
    /// Its message encoding.
    pub message_encoding: String,
    /// Messages on it.
    pub messages: u64,
}

/// The contents of a recording, decoded.
#[derive(Clone, Debug)]
pub struct Replay {
    /// Channels by topic.
    pub channels: BTreeMap<String, ChannelInfo>,
    /// All messages.
    pub messages: u64,
    /// Log time of the first and last message, nanoseconds of simulated time.
    pub time_range_ns: (u64, u64),
    /// The `vecsra` metadata record.
    pub metadata: BTreeMap<String, String>,
    /// Every decision record, in file order.
    pub decisions: Vec<DecisionRecord>,
    /// Every rebuilt fact set, in file order.
    pub facts: Vec<DecisionFacts>,
    /// Every log line, in file order.
    pub log: Vec<String>,
    /// The mission report, if present.
    pub mission: Option<MissionReport>,
    /// Scene updates decoded (static and dynamic).
    pub scene_updates: u64,
    /// Entities over all dynamic updates.
    pub dynamic_entities: u64,
    /// Drone transforms decoded.
    pub transforms: u64,
    /// The last `/scene/static` update: the whole static world (the map).
    pub static_scene: Option<SceneUpdate>,
    /// Every `/scene/dynamic` update with its simulated time, s.
    pub dynamic_scenes: Vec<(f64, SceneUpdate)>,
    /// The drone's position from every `/tf` message: simulated time, s, and x, y, z.
    pub drone_path: Vec<(f64, [f64; 3])>,
    /// Every `/events` message.
    pub events: Vec<EventRecord>,
    /// `/camera` updates decoded.
    pub camera_cones: u64,
    /// Every other mover's poses from `/movers`, by id (the frame `mover/<id>`): simulated
    /// time, s, and the pose.
    pub mover_paths: BTreeMap<String, Vec<(f64, env::Pose)>>,
    /// The `/map/roadmap` update.
    pub roadmap: Option<SceneUpdate>,
    /// The `/map/no_fly` update.
    pub no_fly: Option<SceneUpdate>,
}

/// One `/events` message.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EventRecord {
    /// The decision's number.
    pub step: u32,
    /// Simulated time of the decision, s.
    pub time_s: f64,
    /// Simulated time its command ended, s.
    pub end_s: f64,
    /// `photo`, `spray`, `pickup`, `drop`, `report` or `failure`.
    pub kind: String,
    /// The action.
    pub action: String,
    /// `done`, or the failure.
    pub outcome: String,
}

impl Replay {
    /// Messages on `topic` (0 when absent).
    pub fn count(&self, topic: &str) -> u64 {
        self.channels.get(topic).map_or(0, |c| c.messages)
    }

    /// Checks that the replay is whole: every channel of [`CHANNELS`] present with its schema,
    /// decisions numbered 1..=N in order with one log line and one fact set each, at least one
    /// scene update and transform, and a mission report that counts N decisions.
    ///
    /// # Errors
    /// [`McapReadError::Replay`] naming the first problem.
    pub fn check(&self) -> Result<(), McapReadError> {
        let bad = |s: String| Err(McapReadError::Replay(s));
        for (topic, schema, enc) in CHANNELS {
            match self.channels.get(topic) {
                None => return bad(format!("channel {topic} is missing")),
                Some(c) if c.schema != schema || c.message_encoding != enc => {
                    return bad(format!(
                        "channel {topic} has schema `{}` / encoding `{}`, expected `{schema}` / `{enc}`",
                        c.schema, c.message_encoding
                    ));
                }
                Some(_) => {}
            }
        }
        for (i, d) in self.decisions.iter().enumerate() {
            if d.step as usize != i + 1 {
                return bad(format!("decision {} is followed by decision {}", i, d.step));
            }
        }
        let n = self.decisions.len();
        if self.log.len() != n || self.facts.len() != n {
            return bad(format!(
                "{n} decisions but {} log lines and {} fact sets",
                self.log.len(),
                self.facts.len()
            ));
        }
        for (d, f) in self.decisions.iter().zip(&self.facts) {
            if d.step != f.step || d.facts.hash != f.hash || d.facts.count != f.count {
                return bad(format!("fact set of decision {} does not match it", d.step));
            }
        }
        if self.scene_updates == 0 || self.transforms == 0 {
            return bad("no scene updates or transforms".into());
        }
        for topic in [TOPIC_MAP_ROADMAP, TOPIC_MAP_NO_FLY] {
            if self.count(topic) != 1 {
                return bad(format!(
                    "{} messages on {topic}, expected one",
                    self.count(topic)
                ));
            }
        }
        // Every mover drawn in its own frame has that frame's transforms.
        for (_, u) in &self.dynamic_scenes {
            for e in &u.entities {
                if let Some(id) = e.frame_id.strip_prefix("mover/")
                    && !self.mover_paths.contains_key(id)
                {
                    return bad(format!(
                        "{} is drawn in {}, which has no transform",
                        e.id, e.frame_id
                    ));
                }
            }
        }
        // One event per decision that makes one, in order, and a view cone per photo.
        let expected: Vec<(u32, &str)> = self
            .decisions
            .iter()
            .filter_map(|d| event_of(d).map(|(k, _)| (d.step, k)))
            .collect();
        let got: Vec<(u32, &str)> = self
            .events
            .iter()
            .map(|e| (e.step, e.kind.as_str()))
            .collect();
        if expected != got {
            return bad(format!(
                "the events {got:?} are not the decisions' events {expected:?}"
            ));
        }
        let photos = got.iter().filter(|(_, k)| *k == "photo").count() as u64;
        if self.camera_cones > photos {
            return bad(format!(
                "{} camera cones for {photos} photos",
                self.camera_cones
            ));
        }
        match &self.mission {
            None => bad("the mission report is missing".into()),
            Some(m) if m.decisions as usize != n => bad(format!(
                "the mission report counts {} decisions, the file holds {n}",
                m.decisions
            )),
            Some(_) => Ok(()),
        }
    }
}

/// Reads and validates a whole recording; see the module docs.
///
/// # Errors
/// Any structural problem ([`McapReadError::Mcap`]: truncated, corrupted), missing or
/// inconsistent statistics, conflicting records, or an undecodable message.
pub fn read_mcap(bytes: &[u8]) -> Result<Replay, McapReadError> {
    let options = LinearReaderOptions::default()
        .with_prevalidate_chunk_crcs(true)
        .with_validate_data_section_crc(true)
        .with_validate_summary_section_crc(true)
        .with_check_finishes_after_end_magic(true)
        .with_record_length_limit(1 << 30);
    let mut reader = LinearReader::new_with_options(options);
    let mut pos = 0usize;
    let mut schemas: HashMap<u16, (String, String)> = HashMap::new();
    let mut channels: HashMap<u16, (String, u16, String)> = HashMap::new();
    let mut counts: HashMap<u16, u64> = HashMap::new();
    let mut messages: Vec<(u16, u32, u64, Vec<u8>)> = Vec::new();
    let mut metadata = BTreeMap::new();
    let mut stats = None;
    while let Some(event) = reader.next_event() {
        match event? {
            LinearReadEvent::ReadRequest(n) => {
                let n = n.min(bytes.len() - pos);
                reader.insert(n).copy_from_slice(&bytes[pos..pos + n]);
                pos += n;
                reader.notify_read(n);
            }
            LinearReadEvent::Record { opcode, data } => match mcap::parse_record(opcode, data)? {
                mcap::records::Record::Schema { header, .. } => {
                    let v = (header.name.clone(), header.encoding.clone());
                    if let Some(old) = schemas.insert(header.id, v.clone())
                        && old != v
                    {
                        return Err(McapReadError::Conflict(format!(
                            "schema {} is both {old:?} and {v:?}",
                            header.id
                        )));
                    }
                }
                mcap::records::Record::Channel(c) => {
                    let v = (c.topic.clone(), c.schema_id, c.message_encoding.clone());
                    if let Some(old) = channels.insert(c.id, v.clone())
                        && old != v
                    {
                        return Err(McapReadError::Conflict(format!(
                            "channel {} is both {old:?} and {v:?}",
                            c.id
                        )));
                    }
                }
                mcap::records::Record::Message { header, data } => {
                    if !channels.contains_key(&header.channel_id) {
                        return Err(McapReadError::Conflict(format!(
                            "message {} is on unknown channel {}",
                            header.sequence, header.channel_id
                        )));
                    }
                    *counts.entry(header.channel_id).or_default() += 1;
                    messages.push((
                        header.channel_id,
                        header.sequence,
                        header.log_time,
                        data.into_owned(),
                    ));
                }
                mcap::records::Record::Metadata(m) if m.name == "vecsra" => {
                    metadata = m.metadata;
                }
                mcap::records::Record::Statistics(s) => stats = Some(s),
                _ => {}
            },
        }
    }
    let stats = stats.ok_or(McapReadError::NoSummary)?;
    if stats.message_count != messages.len() as u64 {
        return Err(McapReadError::Statistics(format!(
            "{} messages counted, {} read",
            stats.message_count,
            messages.len()
        )));
    }
    for (id, n) in &counts {
        let said = stats.channel_message_counts.get(id).copied().unwrap_or(0);
        if said != *n {
            return Err(McapReadError::Statistics(format!(
                "channel {id}: {said} messages counted, {n} read"
            )));
        }
    }
    let mut replay = Replay {
        channels: BTreeMap::new(),
        messages: messages.len() as u64,
        time_range_ns: (stats.message_start_time, stats.message_end_time),
        metadata,
        decisions: vec![],
        facts: vec![],
        log: vec![],
        mission: None,
        scene_updates: 0,
        dynamic_entities: 0,
        transforms: 0,
        static_scene: None,
        dynamic_scenes: vec![],
        drone_path: vec![],
        events: vec![],
        camera_cones: 0,
        mover_paths: BTreeMap::new(),
        roadmap: None,
        no_fly: None,
    };
    for (id, (topic, sid, enc)) in &channels {
        let (schema, schema_encoding) = schemas.get(sid).cloned().unwrap_or_default();
        replay.channels.insert(
            topic.clone(),
            ChannelInfo {
                topic: topic.clone(),
                schema,
                schema_encoding,
                message_encoding: enc.clone(),
                messages: counts.get(id).copied().unwrap_or(0),
            },
        );
    }
    for (cid, sequence, log_time, data) in &messages {
        let t_s = *log_time as f64 / 1e9;
        let topic = channels[cid].0.as_str();
        let fail = |detail: String| McapReadError::Decode {
            topic: topic.to_string(),
            sequence: *sequence,
            detail,
        };
        match topic {
            TOPIC_SCENE_STATIC | TOPIC_SCENE_DYNAMIC => {
                let u = SceneUpdate::decode(data.as_slice()).map_err(|e| fail(e.to_string()))?;
                replay.scene_updates += 1;
                if topic == TOPIC_SCENE_DYNAMIC {
                    replay.dynamic_entities += u.entities.len() as u64;
                    replay.dynamic_scenes.push((t_s, u));
                } else {
                    replay.static_scene = Some(u);
                }
            }
            TOPIC_TF => {
                let tf =
                    FrameTransform::decode(data.as_slice()).map_err(|e| fail(e.to_string()))?;
                replay.transforms += 1;
                let p = tf.translation.unwrap_or_default();
                replay.drone_path.push((t_s, [p.x, p.y, p.z]));
            }
            TOPIC_LOG => {
                let l = Log::decode(data.as_slice()).map_err(|e| fail(e.to_string()))?;
                replay.log.push(l.message);
            }
            TOPIC_DECISION => replay
                .decisions
                .push(serde_json::from_slice(data).map_err(|e| fail(e.to_string()))?),
            TOPIC_FACTS => replay
                .facts
                .push(serde_json::from_slice(data).map_err(|e| fail(e.to_string()))?),
            TOPIC_MISSION => {
                replay.mission =
                    Some(serde_json::from_slice(data).map_err(|e| fail(e.to_string()))?)
            }
            TOPIC_EVENTS => replay
                .events
                .push(serde_json::from_slice(data).map_err(|e| fail(e.to_string()))?),
            TOPIC_CAMERA => {
                SceneUpdate::decode(data.as_slice()).map_err(|e| fail(e.to_string()))?;
                replay.camera_cones += 1;
            }
            TOPIC_MOVERS => {
                let tfs =
                    FrameTransforms::decode(data.as_slice()).map_err(|e| fail(e.to_string()))?;
                for tf in tfs.transforms {
                    let Some(id) = tf.child_frame_id.strip_prefix("mover/") else {
                        return Err(fail(format!("a transform to `{}`", tf.child_frame_id)));
                    };
                    let p = tf.translation.unwrap_or_default();
                    let q = tf.rotation.unwrap_or_default();
                    replay.mover_paths.entry(id.to_string()).or_default().push((
                        t_s,
                        env::Pose {
                            position: env::Vec3::new(p.x, p.y, p.z),
                            rotation: [q.x, q.y, q.z, q.w],
                        },
                    ));
                }
            }
            TOPIC_MAP_ROADMAP | TOPIC_MAP_NO_FLY => {
                let u = SceneUpdate::decode(data.as_slice()).map_err(|e| fail(e.to_string()))?;
                if topic == TOPIC_MAP_ROADMAP {
                    replay.roadmap = Some(u);
                } else {
                    replay.no_fly = Some(u);
                }
            }
            _ => {}
        }
    }
    Ok(replay)
}

/// Reads and validates the recording in `path` ([`read_mcap`] then [`Replay::check`]).
///
/// # Errors
/// The file cannot be read, or either check fails.
pub fn read_mcap_file(path: &Path) -> crate::Result<Replay> {
    let bytes = std::fs::read(path).map_err(|e| {
        crate::error::EvalError::Input(format!("cannot read `{}`: {e}", path.display()))
    })?;
    let replay = read_mcap(&bytes)
        .map_err(|e| crate::error::EvalError::Input(format!("`{}`: {e}", path.display())))?;
    replay
        .check()
        .map_err(|e| crate::error::EvalError::Input(format!("`{}`: {e}", path.display())))?;
    Ok(replay)
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;
    use std::io::Cursor;

    use super::*;
    use vecsra_core::env::{Command, Target};
    use vecsra_core::facts::{emit_facts, query_text};
    use vecsra_core::memory::Memory;
    use vecsra_core::record::{
        AnswerRecord, EndReason, FactsRecord, Percentiles, SliceRecord, StageTimings,
    };

    /// A scripted flight in the real delivery city: each step is a real observation, the real
    /// emitted facts and query, and a real command outcome; only the answer is scripted.
    /// A scripted flight that calls the observer's hooks as the agent's loop does.
    fn scripted(
        env: &mut dyn Environment,
        observer: &mut dyn Observer,
    ) -> (MissionReport, Vec<BTreeSet<String>>) {
        let mission = env.mission();
        let mut memory = Memory::new();
        let plan = [
            ("takeoff(10)", Command::Takeoff { alt_m: 10.0 }),
            (
                "move_to(w_wd1)",
                Command::MoveTo {
                    target: Target::Waypoint("w_wd1".into()),
                },
            ),
            ("hover(1)", Command::Hover { seconds: 1.0 }),
        ];
        let mut prev: Option<String> = None;
        let mut fact_sets = vec![];
        let mut actions = vec![];
        for (i, (action, cmd)) in plan.iter().enumerate() {
            let obs = env.observe();
            observer.on_observe(env);
            memory.observe(&obs);
            let text = emit_facts(&obs, &memory, &mission).to_program_text();
            fact_sets.push(text.lines().map(str::to_string).collect());
            let t0 = env.sim_time();
            let outcome = env.execute(cmd);
            observer.on_step(env);
            let rec = DecisionRecord {
                step: i as u32 + 1,
                sim_time_s: t0,
                sim_time_after_s: env.sim_time(),
                query: query_text(&obs, &mission),
                facts: FactsRecord::new(&text, prev.as_deref()),
                slice: SliceRecord {
                    enabled: false,
                    rules: [0, 0],
                    facts_total: text.lines().count(),
                    attempts: vec![],
                },
                answer: Some(AnswerRecord {
                    action: action.to_string(),
                    bindings: BTreeMap::from([("A".to_string(), action.to_string())]),
                    steps: None,
                }),
                justification: Some(vecsra_core::reasoner::Tree::leaf(
                    "choose_action",
                    vecsra_core::reasoner::Mark::None,
                )),
                human: None,
                reason: "scripted".into(),
                timings: StageTimings::default(),
                latency_s: 0.0,
                outcome: DecisionOutcome::Acted {
                    command: cmd.clone(),
                    outcome,
                },
            };
            prev = Some(text);
            actions.push(action.to_string());
            observer.on_decision(&rec);
        }
        let report = MissionReport {
            scenario: mission.name.clone(),
            seed: mission.seed,
            goal: mission.goal.clone(),
            success: false,
            end: EndReason::Stopped,
            actions,
            decisions: plan.len() as u32,
            sim_time_s: env.sim_time(),
            reasoning_ms: Percentiles::default(),
            violations: env.safety_report(),
            reports: env.reports(),
            engine_restarts: 0,
            widened: 0,
            slice_mismatches: vec![],
        };
        (report, fact_sets)
    }

    fn recording() -> (Vec<u8>, Vec<BTreeSet<String>>) {
        let scenario = vecsra_sim::load_scenario("delivery").expect("bundled scenario");
        let mut sim = vecsra_sim::Sim::new(&scenario, scenario.seed).expect("sim builds");
        let info = RunInfo {
            scenario: "delivery".into(),
            seed: scenario.seed,
            goal: sim.mission().goal,
            world: None,
        };
        let rec = McapRecorder::new(Cursor::new(Vec::new()), &info).expect("recorder");
        let mut sets = vec![];
        let (_, w) = record_mission::<_, McapWriteError, _>(rec, &mut sim, |env, sink| {
            let (report, s) = scripted(env, sink);
            sets = s;
            Ok(report)
        })
        .expect("recording");
        (w.into_inner(), sets)
    }

    #[test]
    fn a_scripted_flight_reads_back_whole() {
        let (bytes, sets) = recording();
        let replay = read_mcap(&bytes).expect("valid file");
        replay.check().expect("whole replay");
        for (topic, schema, enc) in CHANNELS {
            let c = &replay.channels[topic];
            assert_eq!(
                (c.schema.as_str(), c.message_encoding.as_str()),
                (schema, enc)
            );
        }
        assert_eq!(replay.channels[TOPIC_LOG].schema_encoding, "protobuf");
        assert_eq!(
            replay.channels[TOPIC_DECISION].schema_encoding,
            "jsonschema"
        );
        assert_eq!(replay.decisions.len(), 3);
        assert_eq!(replay.count(TOPIC_LOG), 3);
        assert!(replay.log[1].starts_with("#2 t=") && replay.log[1].contains("move_to(w_wd1)"));
        // Snapshots: one per observation and one per command, minus repeats at equal times.
        let snaps = replay.count(TOPIC_SCENE_DYNAMIC);
        assert!((4..=6).contains(&snaps), "{snaps} snapshots");
        // Plus the drone's pose at MOVER_HZ between them.
        assert!(
            replay.count(TOPIC_TF) > snaps + 10,
            "{} poses",
            replay.count(TOPIC_TF)
        );
        assert!(replay.count(TOPIC_SCENE_STATIC) >= 1);
        assert!(
            replay.dynamic_entities >= snaps,
            "the drone is in every update"
        );
        // The rebuilt fact sets are exactly the emitted ones.
        for (f, want) in replay.facts.iter().zip(&sets) {
            let got: BTreeSet<String> = f.facts.iter().cloned().collect();
            assert_eq!(&got, want, "facts of decision {}", f.step);
        }
        assert_eq!(replay.metadata["scenario"], "delivery");
        let m = replay.mission.as_ref().expect("mission report");
        assert_eq!(m.actions, ["takeoff(10)", "move_to(w_wd1)", "hover(1)"]);
        assert!(
            replay.time_range_ns.1 > replay.time_range_ns.0,
            "sim time advances"
        );
        assert_eq!(
            replay.time_range_ns.1,
            (m.sim_time_s * 1e9).round() as u64,
            "timestamps are simulated time"
        );
    }

    #[test]
    fn a_point_in_a_movers_frame() {
        // A mover at (10, 0, 0) turned 90° left: the world point (10, 5, 0) is 5 m ahead.
        let h = std::f64::consts::FRAC_PI_4;
        let pose = env::Pose {
            position: env::Vec3::new(10.0, 0.0, 0.0),
            rotation: [0.0, 0.0, h.sin(), h.cos()],
        };
        let p = to_local(&pose, &env::Vec3::new(10.0, 5.0, 1.0));
        assert!((p.x - 5.0).abs() < 1e-9 && p.y.abs() < 1e-9 && (p.z - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_box_has_twelve_edges_each_along_one_axis() {
        let pts = box_edges([0.0, 0.0, 0.0], [1.0, 2.0, 3.0]);
        assert_eq!(pts.len(), 24);
        let mut lengths: Vec<f64> = pts
            .chunks(2)
            .map(|e| {
                let d = [e[1].x - e[0].x, e[1].y - e[0].y, e[1].z - e[0].z];
                assert_eq!(d.iter().filter(|v| **v != 0.0).count(), 1, "{e:?}");
                d.iter().sum()
            })
            .collect();
        lengths.sort_by(f64::total_cmp);
        assert_eq!(
            lengths,
            [1.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0, 3.0, 3.0, 3.0, 3.0]
        );
    }

    #[test]
    fn a_mover_frame_that_does_not_match_its_ids_is_an_error() {
        let info = RunInfo {
            scenario: "x".into(),
            seed: 1,
            goal: "g".into(),
            world: None,
        };
        let mut rec = McapRecorder::new(Cursor::new(Vec::new()), &info).unwrap();
        rec.mover_frames(env::MoverTrail {
            ids: vec!["drone".into(), "car".into()],
            frames: vec![env::MoverFrame {
                time_s: 0.05,
                poses: vec![env::Pose {
                    position: env::Vec3::default(),
                    rotation: [0.0, 0.0, 0.0, 1.0],
                }],
            }],
            dropped: 0,
        });
        let report = MissionReport {
            scenario: "x".into(),
            seed: 1,
            goal: "g".into(),
            success: false,
            end: EndReason::Stopped,
            actions: vec![],
            decisions: 0,
            sim_time_s: 0.0,
            reasoning_ms: Percentiles::default(),
            violations: vec![],
            reports: vec![],
            engine_restarts: 0,
            widened: 0,
            slice_mismatches: vec![],
        };
        let err = rec.finish(&report).expect_err("an error").to_string();
        assert!(err.contains("1 poses for 2 movers"), "{err}");
    }

    #[test]
    fn the_scripted_flight_samples_every_mover_and_draws_the_map() {
        let (bytes, _) = recording();
        let replay = read_mcap(&bytes).unwrap();
        for id in ["car_loop", "walker", "truck1", "package1"] {
            let path = &replay.mover_paths[id];
            assert!(
                path.windows(2).all(|w| w[1].0 - w[0].0 <= 0.05 + 1e-9),
                "{id} every 50 ms"
            );
        }
        let roadmap = replay.roadmap.as_ref().expect("the roadmap");
        assert!(!roadmap.entities[0].lines[0].points.is_empty());
        let no_fly = replay.no_fly.as_ref().expect("the no-fly zones");
        assert!(no_fly.entities.iter().any(|e| e.id == "no_fly/nfz1"));
    }

    #[test]
    fn recording_is_deterministic() {
        assert_eq!(recording().0, recording().0);
    }

    #[test]
    fn truncated_files_are_rejected() {
        let (bytes, _) = recording();
        let mut cuts: Vec<usize> = (0..bytes.len()).step_by(bytes.len() / 97 + 1).collect();
        cuts.extend(bytes.len().saturating_sub(40)..bytes.len());
        for cut in cuts {
            assert!(
                read_mcap(&bytes[..cut]).is_err(),
                "a file cut at {cut} of {} bytes was accepted",
                bytes.len()
            );
        }
    }

    #[test]
    fn corrupted_files_are_rejected() {
        let (bytes, _) = recording();
        let mut at: Vec<usize> = (0..bytes.len()).step_by(bytes.len() / 211 + 1).collect();
        at.extend(bytes.len().saturating_sub(64)..bytes.len());
        at.extend(0..16);
        for i in at {
            let mut bad = bytes.clone();
            bad[i] ^= 0x5a;
            assert!(
                read_mcap(&bad).is_err(),
                "a file with byte {i} of {} flipped was accepted",
                bytes.len()
            );
        }
        let mut extra = bytes.clone();
        extra.push(0);
        assert!(read_mcap(&extra).is_err(), "trailing bytes were accepted");
    }

    #[test]
    fn check_names_a_missing_decision() {
        let (bytes, _) = recording();
        let mut replay = read_mcap(&bytes).unwrap();
        replay.decisions.remove(1);
        let err = replay.check().unwrap_err().to_string();
        assert!(
            err.contains("decision 1 is followed by decision 3"),
            "{err}"
        );
    }

    #[test]
    fn negative_times_are_errors() {
        let info = RunInfo {
            scenario: "x".into(),
            seed: 1,
            goal: "g".into(),
            world: None,
        };
        let mut rec = McapRecorder::new(Cursor::new(Vec::new()), &info).unwrap();
        let scenario = vecsra_sim::load_scenario("delivery").unwrap();
        let sim = vecsra_sim::Sim::new(&scenario, scenario.seed).unwrap();
        let mut scene = sim.scene();
        scene.time_s = -1.0;
        rec.scene(&scene);
        let report = MissionReport {
            scenario: "x".into(),
            seed: 1,
            goal: "g".into(),
            success: false,
            end: EndReason::Stopped,
            actions: vec![],
            decisions: 0,
            sim_time_s: 0.0,
            reasoning_ms: Percentiles::default(),
            violations: vec![],
            reports: vec![],
            engine_restarts: 0,
            widened: 0,
            slice_mismatches: vec![],
        };
        let err = rec.finish(&report).expect_err("an error").to_string();
        assert!(err.contains("invalid simulated time -1"), "{err}");
    }
}
