//! End-to-end test of `vecsra-cli run --mcap FILE` (issue 7): fly the delivery mission, read the
//! file back with the `mcap` crate (not with vecsra's own reader) and check the schemas, the
//! channels, the message counts, that every decision is present in order with its log line,
//! and that timestamps are simulated time; then check that a truncated and a corrupted copy
//! are rejected by a validating reader.

mod common;

use std::collections::BTreeMap;
use std::process::Command;

use foxglove::Decode;
use mcap::read::Options;
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};

use common::workspace_bin;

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
    // The drone's transform also at 10 Hz of simulated time in between: no gap over 0.1 s.
    let tf_times: Vec<u64> = msgs.iter().filter(|m| m.0 == "/tf").map(|m| m.3).collect();
    assert!(
        tf_times.len() as f64 >= sim_time_s * 10.0,
        "{} transforms over {sim_time_s} s",
        tf_times.len()
    );
    let gap = tf_times.windows(2).map(|w| w[1] - w[0]).max().unwrap_or(0);
    assert!(
        gap <= 100_000_001,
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
    for t in named {
        assert!(
            topics.contains(&t),
            "the layout names {t}, which no recording has ({topics:?})"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
