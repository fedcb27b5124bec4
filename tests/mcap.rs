//! End-to-end test of `vecsra-cli run --mcap FILE` (issue 7): fly the delivery mission, read the
//! file back with the `mcap` crate (not with vecsra's own reader) and check the schemas, the
//! channels, the message counts, that every decision is present in order with its log line,
//! and that timestamps are simulated time; then check that a truncated and a corrupted copy
//! are rejected by a validating reader. Every message of every channel is decoded with the
//! schema the file publishes for it (protobuf messages by walking their wire format against
//! the published `FileDescriptorSet`, JSON messages against the published JSON Schema), not
//! only with the `foxglove` crate's types; every mover is sampled at 20 Hz of simulated time
//! and moves smoothly; the roadmap and the no-fly zones are drawn once.

mod common;

use std::collections::{BTreeMap, HashMap};
use std::process::Command;

use foxglove::Decode;
use mcap::read::Options;
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};

use common::{in_ci, workspace_bin};

/// A message: topic, schema name, `schema encoding/message encoding`, log time, data.
type Msg = (String, String, String, u64, Vec<u8>);

/// Every message of a file, with its topic, read with chunk CRCs checked; `Err` for any damage.
fn read_all(bytes: &[u8]) -> Result<Vec<Msg>, String> {
    // A first pass checks every record and the data- and summary-section CRCs.
    let mut reader = LinearReader::new_with_options(
        LinearReaderOptions::default()
            .with_validate_data_section_crc(true)
            .with_validate_summary_section_crc(true)
            .with_validate_chunk_crcs(true)
            .with_check_finishes_after_end_magic(true)
            // Bounded, as the eval's own reader is: a corrupted chunk can decompress to a
            // garbage record length, which must be an error, not an allocation that aborts.
            .with_record_length_limit(1 << 26),
    );
    let mut pos = 0;
    while let Some(event) = reader.next_event() {
        match event.map_err(|e| e.to_string())? {
            LinearReadEvent::ReadRequest(n) => {
                let n = n.min(bytes.len() - pos);
                reader.insert(n).copy_from_slice(&bytes[pos..pos + n]);
                pos += n;
                reader.notify_read(n);
            }
            LinearReadEvent::Record { opcode, data } => {
                mcap::parse_record(opcode, data).map_err(|e| e.to_string())?;
            }
        }
    }
    let summary = mcap::Summary::read(bytes)
        .map_err(|e| format!("summary: {e}"))?
        .ok_or("no summary")?;
    let stats = summary.stats.ok_or("no statistics")?;
    let mut out = Vec::new();
    let stream = mcap::MessageStream::new_with_options(bytes, Options::ValidateChunkCrcs.into())
        .map_err(|e| e.to_string())?;
    for m in stream {
        let m = m.map_err(|e| e.to_string())?;
        let (schema, enc) = m
            .channel
            .schema
            .as_ref()
            .map(|s| (s.name.clone(), s.encoding.clone()))
            .unwrap_or_default();
        out.push((
            m.channel.topic.clone(),
            schema,
            format!("{enc}/{}", m.channel.message_encoding),
            m.log_time,
            m.data.into_owned(),
        ));
    }
    if out.len() as u64 != stats.message_count {
        return Err(format!(
            "{} messages read, statistics say {}",
            out.len(),
            stats.message_count
        ));
    }
    Ok(out)
}

/// The metadata record `name` of a file, if any.
fn metadata(bytes: &[u8], name: &str) -> Option<BTreeMap<String, String>> {
    let mut reader = LinearReader::new();
    let mut pos = 0;
    while let Some(event) = reader.next_event() {
        match event.ok()? {
            LinearReadEvent::ReadRequest(n) => {
                let n = n.min(bytes.len() - pos);
                reader.insert(n).copy_from_slice(&bytes[pos..pos + n]);
                pos += n;
                reader.notify_read(n);
            }
            LinearReadEvent::Record { opcode, data } => {
                if let Ok(mcap::records::Record::Metadata(m)) = mcap::parse_record(opcode, data)
                    && m.name == name
                {
                    return Some(m.metadata);
                }
            }
        }
    }
    None
}

#[test]
fn delivery_replay_has_every_decision() {
    let dir = std::env::temp_dir().join(format!("vecsra-mcap-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("delivery.mcap");
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args([
            "run",
            "--scenario",
            "delivery",
            "--json",
            "--quiet",
            "--mcap",
        ])
        .arg(&file)
        .output()
        .expect("vecsra-cli runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "run failed: {}\n{stdout}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value = serde_json::from_str(stdout.trim()).expect("JSON summary");
    let decisions = summary["decisions"].as_u64().unwrap();
    let actions: Vec<String> = summary["actions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a.as_str().unwrap().to_string())
        .collect();
    let sim_time_s = summary["sim_time_s"].as_f64().unwrap();

    let bytes = std::fs::read(&file).expect("the MCAP file exists");
    let msgs = read_all(&bytes).expect("a valid MCAP file");
    // The world flown (issue 17): its digest and TOML, as in the summary.
    let world = metadata(&bytes, "world").expect("a `world` metadata record");
    assert_eq!(
        Some(world["digest"].as_str()),
        summary["world"]["digest"].as_str()
    );
    assert!(world["toml"].contains("id = \"package1\""), "{world:?}");

    // Schemas and encodings, per topic.
    let mut kinds: BTreeMap<&str, (&str, &str)> = BTreeMap::new();
    let mut counts: BTreeMap<&str, u64> = BTreeMap::new();
    for (topic, schema, enc, _, _) in &msgs {
        kinds.insert(topic, (schema, enc));
        *counts.entry(topic).or_default() += 1;
    }
    let want = [
        ("/scene/static", "foxglove.SceneUpdate", "protobuf/protobuf"),
        (
            "/scene/dynamic",
            "foxglove.SceneUpdate",
            "protobuf/protobuf",
        ),
        ("/tf", "foxglove.FrameTransform", "protobuf/protobuf"),
        ("/log", "foxglove.Log", "protobuf/protobuf"),
        ("/decision", "vecsra.DecisionRecord", "jsonschema/json"),
        ("/decision/facts", "vecsra.DecisionFacts", "jsonschema/json"),
        ("/mission", "vecsra.MissionReport", "jsonschema/json"),
        ("/events", "vecsra.Event", "jsonschema/json"),
        ("/movers", "foxglove.FrameTransforms", "protobuf/protobuf"),
        ("/map/roadmap", "foxglove.SceneUpdate", "protobuf/protobuf"),
        ("/map/no_fly", "foxglove.SceneUpdate", "protobuf/protobuf"),
    ];
    for (topic, schema, enc) in want {
        assert_eq!(kinds.get(topic), Some(&(schema, enc)), "channel {topic}");
    }
    assert_eq!(counts["/log"], decisions);
    assert_eq!(counts["/decision"], decisions);
    assert_eq!(counts["/decision/facts"], decisions);
    assert_eq!(counts["/mission"], 1);
    // A snapshot at the start and after each command (none twice at one simulated time).
    assert!(
        (2..=decisions + 1).contains(&counts["/scene/dynamic"]),
        "{} snapshots for {decisions} decisions",
        counts["/scene/dynamic"]
    );
    // The drone's transform also at 20 Hz of simulated time in between: no gap over 50 ms.
    let tf_times: Vec<u64> = msgs.iter().filter(|m| m.0 == "/tf").map(|m| m.3).collect();
    assert!(
        tf_times.len() as f64 >= sim_time_s * 20.0,
        "{} transforms over {sim_time_s} s",
        tf_times.len()
    );
    let gap = tf_times.windows(2).map(|w| w[1] - w[0]).max().unwrap_or(0);
    assert!(
        gap <= 50_000_000,
        "largest gap between drone poses {gap} ns"
    );
    let farthest = msgs
        .iter()
        .filter(|m| m.0 == "/tf")
        .map(|m| {
            let t = foxglove::messages::FrameTransform::decode(m.4.as_slice()).unwrap();
            assert_eq!(
                (t.parent_frame_id.as_str(), t.child_frame_id.as_str()),
                ("world", "drone")
            );
            let p = t.translation.unwrap();
            (p.x * p.x + p.y * p.y).sqrt()
        })
        .fold(0.0, f64::max);
    assert!(
        farthest > 50.0,
        "the drone flies (farthest {farthest} m from the pad)"
    );
    assert!(counts["/tf"] > counts["/scene/dynamic"]);
    assert!(counts["/scene/static"] >= 1);

    // Time order and simulated time.
    let times: Vec<u64> = msgs.iter().map(|m| m.3).collect();
    assert!(
        times.windows(2).all(|w| w[0] <= w[1]),
        "messages in time order"
    );
    assert_eq!(*times.last().unwrap(), (sim_time_s * 1e9).round() as u64);

    // Every decision, in order, with its log line; the acted ones are the summary's actions.
    let records: Vec<serde_json::Value> = msgs
        .iter()
        .filter(|m| m.0 == "/decision")
        .map(|m| serde_json::from_slice(&m.4).unwrap())
        .collect();
    let logs: Vec<String> = msgs
        .iter()
        .filter(|m| m.0 == "/log")
        .map(|m| {
            foxglove::messages::Log::decode(m.4.as_slice())
                .unwrap()
                .message
        })
        .collect();
    let mut acted = Vec::new();
    for (i, (r, l)) in records.iter().zip(&logs).enumerate() {
        assert_eq!(r["step"].as_u64(), Some(i as u64 + 1));
        assert!(r["facts"]["hash"].is_string() && r["query"].is_string());
        assert!(r["timings"]["reason_ms"].is_number());
        assert!(l.starts_with(&format!("#{} t=", i + 1)), "{l}");
        if r["outcome"]["kind"] == "acted" {
            let a = r["answer"]["action"].as_str().unwrap().to_string();
            assert!(l.contains(&a), "{l} names {a}");
            acted.push(a);
        }
    }
    assert_eq!(acted, actions);
    assert!(records[0]["facts"]["text"].is_string(), "full facts first");
    // The events: the pickup and the drop, each at its decision, with the decision's action.
    let events: Vec<serde_json::Value> = msgs
        .iter()
        .filter(|m| m.0 == "/events")
        .map(|m| serde_json::from_slice(&m.4).unwrap())
        .collect();
    let kinds: Vec<&str> = events.iter().map(|e| e["kind"].as_str().unwrap()).collect();
    assert!(
        kinds.contains(&"pickup") && kinds.contains(&"drop"),
        "{kinds:?}"
    );
    for e in &events {
        let step = e["step"].as_u64().unwrap() as usize;
        assert_eq!(records[step - 1]["answer"]["action"], e["action"], "{e}");
        assert!(e["end_s"].as_f64().unwrap() >= e["time_s"].as_f64().unwrap());
    }
    let mission: serde_json::Value =
        serde_json::from_slice(&msgs.iter().find(|m| m.0 == "/mission").unwrap().4).unwrap();
    assert_eq!(mission["decisions"].as_u64(), Some(decisions));

    // The package is carried in some dynamic update (drawn with a tether).
    let carried = msgs.iter().filter(|m| m.0 == "/scene/dynamic").any(|m| {
        let u = foxglove::messages::SceneUpdate::decode(m.4.as_slice()).unwrap();
        u.entities
            .iter()
            .any(|e| e.metadata.iter().any(|kv| kv.key == "held") && !e.lines.is_empty())
    });
    assert!(carried, "the carried package is drawn");

    // Damage is detected.
    assert!(read_all(&bytes[..bytes.len() - 7]).is_err(), "truncated");
    assert!(
        read_all(&bytes[..bytes.len() / 2]).is_err(),
        "truncated in half"
    );
    let mut bad = bytes.clone();
    // A byte inside the compressed records of the largest chunk (not a length field: the
    // reader trusts a chunk's declared sizes for its buffers, so a flipped size aborts the
    // allocation instead of failing the read).
    let mid = chunk_payload_middle(&bytes).expect("the file has a chunk");
    bad[mid] ^= 0xff;
    assert!(read_all(&bad).is_err(), "corrupted at byte {mid}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The offset of the middle byte of the largest chunk's records in an MCAP file: records
/// follow the 8-byte magic as opcode (1 byte), length (u64 LE), content; a chunk (opcode 6)
/// holds start and end times, the uncompressed size (u64 each), its CRC (u32), the
/// compression name (u32 length, then the name), the records' length (u64), the records.
fn chunk_payload_middle(bytes: &[u8]) -> Option<usize> {
    let u64_at = |i: usize| -> Option<u64> {
        Some(u64::from_le_bytes(bytes.get(i..i + 8)?.try_into().ok()?))
    };
    let mut pos = 8;
    let mut best: Option<(u64, usize)> = None;
    while pos + 9 <= bytes.len() {
        let opcode = bytes[pos];
        if opcode == 0x02 {
            break; // the footer; the end magic follows
        }
        let len = u64_at(pos + 1)?;
        let content = pos + 9;
        if opcode == 0x06 {
            let name_len =
                u32::from_le_bytes(bytes.get(content + 28..content + 32)?.try_into().ok()?);
            let records_len_at = content + 32 + name_len as usize;
            let records_len = u64_at(records_len_at)?;
            if best.is_none_or(|(l, _)| records_len > l) {
                best = Some((records_len, records_len_at + 8 + records_len as usize / 2));
            }
        }
        pos = content.checked_add(usize::try_from(len).ok()?)?;
    }
    best.map(|(_, at)| at)
}

#[test]
fn a_photo_draws_the_camera_cone_and_an_event() {
    let dir = std::env::temp_dir().join(format!("vecsra-mcap-cam-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("inspection.mcap");
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["run", "--scenario", "inspection", "--quiet", "--mcap"])
        .arg(&file)
        .output()
        .expect("vecsra-cli runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let msgs = read_all(&std::fs::read(&file).unwrap()).expect("a valid MCAP file");
    let photos: Vec<serde_json::Value> = msgs
        .iter()
        .filter(|m| m.0 == "/events")
        .map(|m| serde_json::from_slice::<serde_json::Value>(&m.4).unwrap())
        .filter(|e| e["kind"] == "photo")
        .collect();
    assert!(!photos.is_empty(), "the inspection takes photos");
    let cones: Vec<(u64, foxglove::messages::SceneUpdate)> = msgs
        .iter()
        .filter(|m| m.0 == "/camera")
        .map(|m| {
            (
                m.3,
                foxglove::messages::SceneUpdate::decode(m.4.as_slice()).unwrap(),
            )
        })
        .collect();
    assert_eq!(cones.len(), photos.len(), "one cone per photo");
    for ((t, u), p) in cones.iter().zip(&photos) {
        assert_eq!(*t, (p["time_s"].as_f64().unwrap() * 1e9).round() as u64);
        let e = &u.entities[0];
        assert!(
            e.lifetime.is_some(),
            "the cone is shown for the photo's duration"
        );
        // Four edges from the drone and the four sides of the far rectangle.
        assert_eq!(e.lines[0].points.len(), 16);
        assert!(
            e.metadata
                .iter()
                .any(|kv| kv.key == "target" && kv.value == "obj1")
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The Foxglove layout that ships with the project (docs/foxglove/vecsra-layout.json) names
/// only panels that it lays out and topics the recordings have, so it cannot rot silently.
#[test]
fn the_foxglove_layout_names_only_recorded_topics() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("docs/foxglove/vecsra-layout.json")).unwrap();
    let layout: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
    let panels = layout["configById"].as_object().expect("configById");
    // Every panel is placed in the layout tree and every leaf is configured.
    let mut leaves = Vec::new();
    let mut stack = vec![&layout["layout"]];
    while let Some(n) = stack.pop() {
        match n {
            serde_json::Value::String(id) => leaves.push(id.clone()),
            serde_json::Value::Object(o) => {
                stack.push(&o["first"]);
                stack.push(&o["second"]);
            }
            other => panic!("bad layout node {other}"),
        }
    }
    let mut configured: Vec<String> = panels.keys().cloned().collect();
    leaves.sort();
    configured.sort();
    assert_eq!(leaves, configured);
    // Every topic named exists in a recording.
    let dir = std::env::temp_dir().join(format!("vecsra-layout-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("spraying.mcap");
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["run", "--scenario", "spraying", "--quiet", "--mcap"])
        .arg(&file)
        .output()
        .expect("vecsra-cli runs");
    assert!(out.status.success());
    let bytes = std::fs::read(&file).unwrap();
    let summary = mcap::Summary::read(&bytes).unwrap().expect("a summary");
    let topics: Vec<String> = summary.channels.values().map(|c| c.topic.clone()).collect();
    let mut named = Vec::new();
    for (id, cfg) in panels {
        if let Some(t) = cfg["topics"].as_object() {
            named.extend(t.keys().cloned());
        }
        for key in ["topicToRender", "topicPath"] {
            if let Some(p) = cfg[key].as_str() {
                named.push(p.split('.').next().unwrap().to_string());
            }
        }
        if let Some(paths) = cfg["paths"].as_array() {
            for p in paths {
                named.push(
                    p["value"]
                        .as_str()
                        .unwrap()
                        .split('.')
                        .next()
                        .unwrap()
                        .to_string(),
                );
            }
        }
        assert!(id.contains('!'), "panel id {id}");
    }
    assert!(named.len() >= 6, "{named:?}");
    // The 3D panel draws the map too.
    for t in [
        "/scene/static",
        "/scene/dynamic",
        "/camera",
        "/map/roadmap",
        "/map/no_fly",
    ] {
        assert!(
            named.iter().any(|n| n == t),
            "the layout's 3D panel shows {t}"
        );
    }
    for t in named {
        assert!(
            topics.contains(&t),
            "the layout names {t}, which no recording has ({topics:?})"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The messages of a protobuf schema (a `FileDescriptorSet`), by full name (`.foxglove.Pose`),
/// and its enums' values, by full name.
struct Proto {
    messages: HashMap<String, prost_types::DescriptorProto>,
    enums: HashMap<String, Vec<i32>>,
}

impl Proto {
    fn new(schema: &[u8]) -> Result<Proto, String> {
        use prost::Message;
        let set = prost_types::FileDescriptorSet::decode(schema).map_err(|e| e.to_string())?;
        let mut p = Proto {
            messages: HashMap::new(),
            enums: HashMap::new(),
        };
        fn add(p: &mut Proto, scope: &str, m: &prost_types::DescriptorProto) {
            let name = format!("{scope}.{}", m.name());
            for e in &m.enum_type {
                p.enums.insert(
                    format!("{name}.{}", e.name()),
                    e.value.iter().map(|v| v.number()).collect(),
                );
            }
            for n in &m.nested_type {
                add(p, &name, n);
            }
            p.messages.insert(name, m.clone());
        }
        for f in &set.file {
            let scope = if f.package().is_empty() {
                String::new()
            } else {
                format!(".{}", f.package())
            };
            for e in &f.enum_type {
                p.enums.insert(
                    format!("{scope}.{}", e.name()),
                    e.value.iter().map(|v| v.number()).collect(),
                );
            }
            for m in &f.message_type {
                add(&mut p, &scope, m);
            }
        }
        Ok(p)
    }

    /// Decodes `data` as message `name`: every field must be one the schema declares, with
    /// the wire type of its declared type, strings UTF-8, enums declared values, nested
    /// messages decoded the same way. Returns the number of fields read.
    fn decode(&self, name: &str, data: &[u8]) -> Result<usize, String> {
        use prost_types::field_descriptor_proto::Type;
        let m = self
            .messages
            .get(name)
            .ok_or(format!("no message {name} in the schema"))?;
        let varint = |data: &[u8], pos: &mut usize| -> Result<u64, String> {
            let mut v = 0u64;
            for shift in (0..64).step_by(7) {
                let b = *data.get(*pos).ok_or("truncated varint")?;
                *pos += 1;
                v |= u64::from(b & 0x7f) << shift;
                if b & 0x80 == 0 {
                    return Ok(v);
                }
            }
            Err("varint too long".into())
        };
        let mut pos = 0;
        let mut fields = 0;
        while pos < data.len() {
            let key = varint(data, &mut pos)?;
            let (number, wire) = ((key >> 3) as i32, key & 7);
            let f = m
                .field
                .iter()
                .find(|f| f.number() == number)
                .ok_or(format!("{name}: field {number} is not in the schema"))?;
            let ty = f.r#type();
            let want = match ty {
                Type::Double | Type::Fixed64 | Type::Sfixed64 => 1,
                Type::Float | Type::Fixed32 | Type::Sfixed32 => 5,
                Type::String | Type::Bytes | Type::Message => 2,
                Type::Group => return Err(format!("{name}.{}: a group", f.name())),
                _ => 0,
            };
            let packed = wire == 2
                && want != 2
                && f.label() == prost_types::field_descriptor_proto::Label::Repeated;
            if wire != want && !packed {
                return Err(format!(
                    "{name}.{}: wire type {wire}, the schema's type needs {want}",
                    f.name()
                ));
            }
            match wire {
                0 => {
                    let v = varint(data, &mut pos)?;
                    if ty == Type::Enum {
                        let values = self
                            .enums
                            .get(f.type_name())
                            .ok_or(format!("no enum {}", f.type_name()))?;
                        if !values.contains(&(v as i32)) {
                            return Err(format!("{name}.{}: enum value {v}", f.name()));
                        }
                    }
                }
                1 => pos += 8,
                5 => pos += 4,
                2 => {
                    let len = varint(data, &mut pos)? as usize;
                    let body = data
                        .get(pos..pos + len)
                        .ok_or(format!("{name}.{}: truncated", f.name()))?;
                    pos += len;
                    match ty {
                        Type::String => {
                            std::str::from_utf8(body)
                                .map_err(|e| format!("{name}.{}: {e}", f.name()))?;
                        }
                        Type::Message => {
                            self.decode(f.type_name(), body)?;
                        }
                        _ => {}
                    }
                }
                w => return Err(format!("{name}: wire type {w}")),
            }
            if pos > data.len() {
                return Err(format!("{name}.{}: truncated", f.name()));
            }
            fields += 1;
        }
        Ok(fields)
    }
}

/// Checks a JSON value against a JSON Schema of the subset the recordings publish:
/// `type` (a name or a list), `required`, `properties`, `items`, `enum`,
/// `additionalProperties` (as a schema).
fn check_json(schema: &serde_json::Value, v: &serde_json::Value, at: &str) -> Result<(), String> {
    use serde_json::Value;
    let is = |t: &str| match t {
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "number" => v.is_number(),
        "integer" => v.is_i64() || v.is_u64(),
        "boolean" => v.is_boolean(),
        "null" => v.is_null(),
        _ => false,
    };
    match &schema["type"] {
        Value::String(t) if !is(t) => return Err(format!("{at}: not a {t}: {v}")),
        Value::Array(ts) if !ts.iter().any(|t| t.as_str().is_some_and(is)) => {
            return Err(format!("{at}: none of {ts:?}: {v}"));
        }
        _ => {}
    }
    if let Some(values) = schema["enum"].as_array()
        && !values.contains(v)
    {
        return Err(format!("{at}: {v} is not one of {values:?}"));
    }
    if let Some(o) = v.as_object() {
        for r in schema["required"].as_array().into_iter().flatten() {
            let r = r.as_str().unwrap_or_default();
            if !o.contains_key(r) {
                return Err(format!("{at}: `{r}` is required"));
            }
        }
        for (k, x) in o {
            match schema["properties"].get(k) {
                Some(s) => check_json(s, x, &format!("{at}.{k}"))?,
                None => {
                    if schema["additionalProperties"].is_object() {
                        check_json(&schema["additionalProperties"], x, &format!("{at}.{k}"))?;
                    }
                }
            }
        }
    }
    if let (Some(a), Some(items)) = (v.as_array(), schema.get("items")) {
        for (i, x) in a.iter().enumerate() {
            check_json(items, x, &format!("{at}[{i}]"))?;
        }
    }
    Ok(())
}

/// Every channel of a file with its schema: topic → (schema name, encoding, data).
fn schemas(bytes: &[u8]) -> BTreeMap<String, (String, String, Vec<u8>)> {
    let summary = mcap::Summary::read(bytes).unwrap().expect("a summary");
    summary
        .channels
        .values()
        .map(|c| {
            let s = c.schema.as_ref().expect("every channel has a schema");
            (
                c.topic.clone(),
                (s.name.clone(), s.encoding.clone(), s.data.to_vec()),
            )
        })
        .collect()
}

/// Flies `scenario` with `--mcap` and returns the file's bytes.
fn fly(scenario: &str, tag: &str) -> Vec<u8> {
    let dir = std::env::temp_dir().join(format!("vecsra-mcap-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(format!("{scenario}.mcap"));
    let out = Command::new(workspace_bin("vecsra-cli"))
        .args(["run", "--scenario", scenario, "--quiet", "--mcap"])
        .arg(&file)
        .output()
        .expect("vecsra-cli runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let bytes = std::fs::read(&file).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    bytes
}

/// Every message of every channel decodes with the schema the file publishes for it.
#[test]
fn every_channel_decodes_with_its_published_schema() {
    let mut seen = BTreeMap::new();
    // The delivery (pickup, drop, a no-fly zone) and the inspection (photos: /camera).
    for (scenario, tag) in [("delivery", "schema-d"), ("inspection", "schema-i")] {
        let bytes = fly(scenario, tag);
        let channels = schemas(&bytes);
        let mut protos: HashMap<String, Proto> = HashMap::new();
        for (topic, schema, enc, _, data) in read_all(&bytes).expect("a valid MCAP file") {
            let (name, encoding, schema_data) = &channels[&topic];
            assert_eq!(&schema, name);
            match enc.as_str() {
                "protobuf/protobuf" => {
                    assert_eq!(encoding, "protobuf");
                    let proto = protos
                        .entry(name.clone())
                        .or_insert_with(|| Proto::new(schema_data).expect("a FileDescriptorSet"));
                    let fields = proto
                        .decode(&format!(".{name}"), &data)
                        .unwrap_or_else(|e| panic!("{topic}: {e}"));
                    assert!(
                        fields > 0 || topic == "/movers",
                        "{topic}: an empty message"
                    );
                }
                "jsonschema/json" => {
                    assert_eq!(encoding, "jsonschema");
                    let schema: serde_json::Value =
                        serde_json::from_slice(schema_data).expect("a JSON Schema");
                    let v: serde_json::Value =
                        serde_json::from_slice(&data).expect("a JSON message");
                    check_json(&schema, &v, &topic).unwrap_or_else(|e| panic!("{e}"));
                }
                other => panic!("{topic}: unexpected encoding {other}"),
            }
            *seen.entry(topic).or_insert(0u64) += 1;
        }
    }
    let want = [
        "/scene/static",
        "/scene/dynamic",
        "/tf",
        "/movers",
        "/map/roadmap",
        "/map/no_fly",
        "/log",
        "/decision",
        "/decision/facts",
        "/mission",
        "/events",
        "/camera",
    ];
    for t in want {
        assert!(
            seen.get(t).is_some_and(|n| *n > 0),
            "no message decoded on {t}: {seen:?}"
        );
    }
    assert_eq!(seen.len(), want.len(), "{seen:?}");
}

/// A pose from a transform: position.
fn translation(t: &foxglove::messages::FrameTransform) -> [f64; 3] {
    let p = t.translation.unwrap_or_default();
    [p.x, p.y, p.z]
}

/// Every mover (the drone on `/tf`, every other one on `/movers`) has a sample at every
/// 50 ms of simulated time, and the vehicles and people move smoothly: no step between
/// consecutive samples longer than their speed times the time between them.
#[test]
fn every_mover_is_sampled_at_20_hz_and_moves_smoothly() {
    let bytes = fly("delivery", "movers");
    let msgs = read_all(&bytes).expect("a valid MCAP file");
    let end = msgs.iter().map(|m| m.3).max().unwrap();
    // Each mover's samples: (ns, position).
    let mut paths: BTreeMap<String, Vec<(u64, [f64; 3])>> = BTreeMap::new();
    for (topic, _, _, t, data) in &msgs {
        match topic.as_str() {
            "/tf" => {
                let tf = foxglove::messages::FrameTransform::decode(data.as_slice()).unwrap();
                paths
                    .entry("drone".into())
                    .or_default()
                    .push((*t, translation(&tf)));
            }
            "/movers" => {
                let tfs = foxglove::messages::FrameTransforms::decode(data.as_slice()).unwrap();
                for tf in &tfs.transforms {
                    assert_eq!(tf.parent_frame_id, "world");
                    let id = tf
                        .child_frame_id
                        .strip_prefix("mover/")
                        .expect("a mover frame");
                    let ts = tf.timestamp.unwrap();
                    assert_eq!(
                        u64::from(ts.sec()) * 1_000_000_000 + u64::from(ts.nsec()),
                        *t
                    );
                    paths
                        .entry(id.into())
                        .or_default()
                        .push((*t, translation(tf)));
                }
            }
            _ => {}
        }
    }
    // Every moving entity of the scene has its samples; every mover is drawn in its frame.
    let world = metadata(&bytes, "world").expect("the world");
    let world: toml::Table = world["toml"].parse().expect("the world's TOML");
    let entities = world["entities"].as_table().unwrap();
    let mut speeds: BTreeMap<String, f64> = BTreeMap::new();
    for list in ["vehicles", "people"] {
        for m in entities
            .get(list)
            .and_then(|l| l.as_array())
            .into_iter()
            .flatten()
        {
            let id = m["id"].as_str().unwrap().to_string();
            let speed = m.get("speed_mps").and_then(|v| v.as_float()).unwrap_or(0.0);
            speeds.insert(id, speed);
        }
    }
    for id in speeds.keys().chain(["package1".to_string()].iter()) {
        assert!(
            paths.contains_key(id),
            "{id} is not sampled ({:?})",
            paths.keys()
        );
    }
    assert!(
        paths.len() > speeds.len(),
        "the drone and the things are sampled too"
    );
    const PERIOD_S: f64 = 0.05;
    let grid = 50_000_000u64;
    for (id, path) in &paths {
        assert!(
            path.windows(2).all(|w| w[0].0 < w[1].0),
            "{id}: samples in time order, one per instant"
        );
        // Every 50 ms of the mission has its sample, and nothing is farther apart.
        let times: std::collections::BTreeSet<u64> = path.iter().map(|p| p.0).collect();
        for k in 0..=end / grid {
            assert!(
                times.contains(&(k * grid)),
                "{id}: no sample at {} ms",
                k * 50
            );
        }
        let gap = path.windows(2).map(|w| w[1].0 - w[0].0).max().unwrap();
        assert!(gap <= grid, "{id}: {gap} ns between samples");
    }
    // Kinematic movers: no jump, and the ones with a path do move.
    let mut moved = 0;
    for (id, speed) in &speeds {
        let path = &paths[id];
        for w in path.windows(2) {
            let dt = (w[1].0 - w[0].0) as f64 / 1e9;
            let d = (0..3)
                .map(|k| (w[1].1[k] - w[0].1[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            // Never farther than one period at its speed (the kinematic movers keep their
            // speed; f32 poses give the epsilon).
            assert!(
                d <= speed * PERIOD_S + 1e-3,
                "{id} jumps {d:.3} m in {dt} s at {} ns (speed {speed} m/s)",
                w[1].0
            );
        }
        let first = path[0].1;
        let far = path
            .iter()
            .map(|p| ((p.1[0] - first[0]).powi(2) + (p.1[1] - first[1]).powi(2)).sqrt())
            .fold(0.0, f64::max);
        if *speed > 0.0 && far > 10.0 {
            moved += 1;
        }
    }
    assert!(moved >= 2, "vehicles and people move during the mission");
    // Each mover of the dynamic scene is drawn frame-locked in its own frame.
    for (topic, _, _, _, data) in &msgs {
        if topic == "/scene/dynamic" {
            let u = foxglove::messages::SceneUpdate::decode(data.as_slice()).unwrap();
            for e in &u.entities {
                let id = e.id.strip_prefix("obj/").unwrap();
                let want = if paths.contains_key(id) && id != "drone" {
                    format!("mover/{id}")
                } else {
                    "drone".to_string()
                };
                assert_eq!(e.frame_id, want, "{}", e.id);
                assert!(e.frame_locked);
            }
        }
    }
    let samples = metadata(&bytes, "movers").expect("a `movers` metadata record");
    assert_eq!(
        (samples["hz"].as_str(), samples["dropped_frames"].as_str()),
        ("20", "0")
    );
}

/// The roadmap and the no-fly zones are drawn once, at the start, each on its own topic.
#[test]
fn the_roadmap_and_the_no_fly_zones_are_drawn() {
    let bytes = fly("delivery", "map");
    let msgs = read_all(&bytes).expect("a valid MCAP file");
    let on = |topic: &str| -> Vec<(u64, foxglove::messages::SceneUpdate)> {
        msgs.iter()
            .filter(|m| m.0 == topic)
            .map(|m| {
                (
                    m.3,
                    foxglove::messages::SceneUpdate::decode(m.4.as_slice()).unwrap(),
                )
            })
            .collect()
    };
    let roadmap = on("/map/roadmap");
    assert_eq!(roadmap.len(), 1, "the roadmap is published once");
    assert_eq!(roadmap[0].0, 0, "at the start");
    let e = &roadmap[0].1.entities[0];
    let count = |k: &str| -> usize {
        e.metadata
            .iter()
            .find(|kv| kv.key == k)
            .unwrap()
            .value
            .parse()
            .unwrap()
    };
    assert!(
        count("edges") > 10 && count("nodes") > 10,
        "{:?}",
        e.metadata
    );
    assert_eq!(
        e.lines[0].points.len(),
        2 * count("edges"),
        "two points per edge"
    );
    assert_eq!(e.spheres.len(), count("nodes"));
    // The planner's nodes include the corners round nfz1 the mission flies by.
    let world = metadata(&bytes, "world").unwrap();
    assert!(world["toml"].contains("nfz1"));
    let no_fly = on("/map/no_fly");
    assert_eq!(no_fly.len(), 1, "the no-fly zones are published once");
    assert_eq!(no_fly[0].0, 0);
    let ids: Vec<&str> = no_fly[0].1.entities.iter().map(|e| e.id.as_str()).collect();
    assert!(ids.contains(&"no_fly/nfz1"), "{ids:?}");
    for e in &no_fly[0].1.entities {
        assert_eq!(e.cubes.len(), 1, "{}: the zone's prism", e.id);
        assert_eq!(e.lines[0].points.len(), 24, "{}: its twelve edges", e.id);
        assert_eq!(e.lines.len(), 2, "{}: and the planner's margin", e.id);
    }
}

/// Foxglove's own TypeScript reader (`@mcap/core`, with protobufjs decoding each message
/// from the schema the file publishes, as Foxglove does) reads the whole delivery recording:
/// `tests/foxglove/check.mjs`. Needs Node and `npm ci --prefix tests/foxglove`; under CI=true
/// a missing one fails the test, elsewhere it is skipped with a message.
#[test]
fn foxglove_s_reader_decodes_every_channel() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/foxglove");
    let node_ok = Command::new("node")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !node_ok || !root.join("node_modules/@mcap/core").is_dir() {
        let why = "no node, or no `npm ci --prefix tests/foxglove` was run";
        assert!(!in_ci(), "CI=true but {why}");
        eprintln!("skipped: {why}");
        return;
    }
    let dir = std::env::temp_dir().join(format!("vecsra-mcap-node-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("delivery.mcap");
    std::fs::write(&file, fly("delivery", "for-node")).unwrap();
    let check = |f: &std::path::Path| {
        Command::new("node")
            .arg(root.join("check.mjs"))
            .arg(f)
            .output()
            .expect("node runs")
    };
    let out = check(&file);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got: serde_json::Value = serde_json::from_slice(&out.stdout).expect("a JSON line");
    // The same channels, schemas and counts as the Rust reader sees.
    let bytes = std::fs::read(&file).unwrap();
    let msgs = read_all(&bytes).expect("a valid MCAP file");
    assert_eq!(got["messages"].as_u64(), Some(msgs.len() as u64));
    let mut counts: BTreeMap<&str, u64> = BTreeMap::new();
    for m in &msgs {
        *counts.entry(m.0.as_str()).or_default() += 1;
    }
    let topics = got["topics"].as_object().unwrap();
    assert_eq!(topics.len(), counts.len(), "{topics:?}");
    for (topic, n) in &counts {
        assert_eq!(topics[*topic]["messages"].as_u64(), Some(*n), "{topic}");
    }
    // The frames every mover is drawn in.
    let frames: Vec<&str> = got["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    for f in ["drone", "mover/car_loop", "mover/walker", "mover/package1"] {
        assert!(frames.contains(&f), "{f} in {frames:?}");
    }
    // And it refuses damage.
    let cut = dir.join("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() - 7]).unwrap();
    assert!(!check(&cut).status.success(), "a truncated file is refused");
    let _ = std::fs::remove_dir_all(&dir);
}
