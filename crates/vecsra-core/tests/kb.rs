//! The knowledge base's decisions on hand-written states: every `kb/tests/*.pl` file holds
//! facts in the schema of `docs/kb.md`, one `?- choose_action(A, S, G).` query and the
//! expected first action in a `% expect: TERM` comment. Each is run through the engine the
//! way the agent runs it (docs/scasp-engine.md §5.6, in process through
//! `vecsra_scasp::server::serve`): the KB is loaded once with the emitter's dynamic
//! predicates, then per file a `facts` request replaces every dynamic predicate with the
//! file's facts (so a file can only use predicates of the schema) and the query's first
//! answer's `A` is compared, as an action, with the expectation.

mod common;

use common::{exchange, kb_dir, pl_files};
use std::path::Path;

use serde_json::{Value, json};
use vecsra_core::facts::dynamic_predicates;
use vecsra_core::memory::parse_action;

fn kb_text() -> String {
    let mut s = String::new();
    for p in pl_files(&kb_dir()) {
        s.push_str(&std::fs::read_to_string(&p).unwrap());
        s.push('\n');
    }
    s
}

struct Case {
    name: String,
    facts: String,
    query: String,
    expect: String,
}

fn read_case(path: &Path) -> Case {
    let text = std::fs::read_to_string(path).unwrap();
    let name = path.file_name().unwrap().to_string_lossy().to_string();
    let expect = text
        .lines()
        .find_map(|l| l.strip_prefix("% expect:"))
        .unwrap_or_else(|| panic!("{name}: no `% expect:` line"))
        .trim()
        .to_string();
    let query = text
        .lines()
        .find_map(|l| l.strip_prefix("?-"))
        .unwrap_or_else(|| panic!("{name}: no query"))
        .trim()
        .trim_end_matches('.')
        .to_string();
    let facts: String = text
        .lines()
        .filter(|l| !l.starts_with("?-"))
        .map(|l| format!("{l}\n"))
        .collect();
    Case {
        name,
        facts,
        query,
        expect,
    }
}

#[test]
fn kb_tests_choose_the_expected_first_action() {
    let cases: Vec<Case> = pl_files(&kb_dir().join("tests"))
        .iter()
        .map(|p| read_case(p))
        .collect();
    assert!(cases.len() >= 20, "only {} kb tests", cases.len());
    let dynamic: Vec<&str> = dynamic_predicates().to_vec();
    let mut reqs = vec![json!({
        "id": 0, "op": "load", "name": "kb", "text": kb_text(), "dynamic": dynamic,
        "options": {"unknown": "warning"}
    })];
    for (i, c) in cases.iter().enumerate() {
        let id = 1 + 2 * i as u64;
        reqs.push(
            json!({"id": id, "op": "facts", "name": "kb", "replace": dynamic, "text": c.facts}),
        );
        reqs.push(json!({
            "id": id + 1, "op": "query", "name": "kb", "query": c.query, "max_answers": 1,
            "model": false, "timeout_ms": 60000
        }));
    }
    let resp = exchange(&reqs);
    assert_eq!(resp.len(), reqs.len(), "{resp:?}");
    let load = &resp[0];
    assert_eq!(load["ok"], json!(true), "load: {load}");
    // The KB uses only defined predicates: every undefined one would be a load warning.
    let undefined: Vec<&Value> = load["warnings"]
        .as_array()
        .map(|w| {
            w.iter()
                .filter(|w| w["kind"] == "undefined_predicate")
                .collect()
        })
        .unwrap_or_default();
    assert!(undefined.is_empty(), "undefined predicates: {undefined:?}");

    let mut failures = Vec::new();
    for (i, c) in cases.iter().enumerate() {
        let f = &resp[1 + 2 * i];
        assert_eq!(f["ok"], json!(true), "{}: facts refused: {f}", c.name);
        let q = &resp[2 + 2 * i];
        assert_eq!(q["ok"], json!(true), "{}: query failed: {q}", c.name);
        let Some(a) = q["answers"][0]["text"]["A"].as_str() else {
            failures.push(format!("{}: no answer (expected {})", c.name, c.expect));
            continue;
        };
        let got = parse_action(a).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let want = parse_action(&c.expect).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        if got != want {
            failures.push(format!("{}: expected {}, got {a}", c.name, c.expect));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The answers of a response without what may differ between two algorithms that agree:
/// each answer's time (`ms`) and machine steps (`steps`).
fn without_costs(answers: &Value) -> Value {
    let mut a = answers.clone();
    for ans in a.as_array_mut().into_iter().flatten() {
        if let Some(o) = ans.as_object_mut() {
            o.remove("ms");
            o.remove("steps");
        }
    }
    a
}

/// The agent runs `forall=prev` (`vecsra_core::agent::AGENT_FORALL`), the sound algorithm,
/// while the reference's default is `all` (docs/scasp-engine.md §3.6.4): on every `kb/tests` state
/// both must give the same answers — bindings, constraints, models and justification trees,
/// all of them, not only the first — so switching costs the KB nothing in compatibility.
#[test]
fn kb_tests_answer_the_same_under_both_forall_algorithms() {
    let cases: Vec<Case> = pl_files(&kb_dir().join("tests"))
        .iter()
        .map(|p| read_case(p))
        .collect();
    let dynamic: Vec<&str> = dynamic_predicates().to_vec();
    let mut reqs = vec![json!({
        "id": 0, "op": "load", "name": "kb", "text": kb_text(), "dynamic": dynamic
    })];
    for (i, c) in cases.iter().enumerate() {
        let id = 1 + 3 * i as u64;
        reqs.push(
            json!({"id": id, "op": "facts", "name": "kb", "replace": dynamic, "text": c.facts}),
        );
        for (k, algo) in ["all", "prev"].iter().enumerate() {
            reqs.push(json!({
                "id": id + 1 + k as u64, "op": "query", "name": "kb", "query": c.query,
                "max_answers": 0, "tree": true, "forall": algo, "timeout_ms": 60000
            }));
        }
    }
    let resp = exchange(&reqs);
    assert_eq!(resp.len(), reqs.len(), "{resp:?}");
    let mut answers = 0;
    for (i, c) in cases.iter().enumerate() {
        let (all, prev) = (&resp[2 + 3 * i], &resp[3 + 3 * i]);
        assert_eq!(all["ok"], json!(true), "{}: {all}", c.name);
        assert_eq!(prev["ok"], json!(true), "{}: {prev}", c.name);
        assert_eq!(all["status"], prev["status"], "{}", c.name);
        assert_eq!(
            without_costs(&all["answers"]),
            without_costs(&prev["answers"]),
            "{}: the answers differ between forall=all and forall=prev",
            c.name
        );
        answers += all["answers"].as_array().map_or(0, Vec::len);
    }
    assert!(
        answers >= cases.len(),
        "only {answers} answers over {} states",
        cases.len()
    );
}

/// Hostile world names travel through emission, the engine and `parse_action` intact: for
/// each name, a delivery state whose package, pickup waypoint and drop-off receiver carry
/// the name must make the KB pick that very package up, or fly to that very waypoint.
#[test]
fn hostile_ids_survive_the_round_trip_through_the_engine() {
    use vecsra_core::env::*;
    use vecsra_core::facts::{emit_facts, query_text};
    use vecsra_core::memory::{Action, Memory};

    let names = [
        "X), evil :- true",
        "pkg 'one'",
        "Upper",
        "ünïcødé\\",
        "new\nline",
        ":-",
        "[]",
        "",
    ];
    let wp = |id: &str, role: WaypointRole, target: Option<&str>, p: Vec3| Waypoint {
        id: id.into(),
        position: p,
        role,
        target: target.map(str::to_string),
        side: None,
    };
    let obj = |id: &str, kind: ObjectKind| ObjectObs {
        id: id.into(),
        kind,
        position: Vec3::default(),
        half_extents: Vec3::new(0.2, 0.2, 0.2),
        top_z: 0.4,
        velocity: Vec3::default(),
        distance_m: 3.0,
        held: false,
        seen: true,
    };
    let seg = |from: &str, to: &str| Segment {
        from: from.into(),
        to: to.into(),
        length_m: 20.0,
        clear: true,
        blocked_by: None,
        no_fly: vec![],
    };
    let mut params = std::collections::BTreeMap::new();
    params.insert("cruise_alt_m".to_string(), 10.0);
    params.insert("photo_threshold".to_string(), 80.0);
    // The pickup is legal within the winch's reach of the package's perceived position.
    params.insert("pickup_reach_m".to_string(), 1.5);
    params.insert("pickup_max_height_m".to_string(), 3.0);
    params.insert("drone_radius_m".to_string(), 0.4);
    let dynamic: Vec<&str> = dynamic_predicates().to_vec();
    let mut reqs =
        vec![json!({"id": 0, "op": "load", "name": "kb", "text": kb_text(), "dynamic": dynamic})];
    let mut expected = Vec::new();
    for (i, name) in names.iter().enumerate() {
        let pickup_wp = format!("{name}@pickup");
        for at_pickup in [true, false] {
            let drone_id = format!("{name} drone");
            let obs = Observation {
                time_s: 0.0,
                drone: DroneState {
                    id: drone_id.clone(),
                    // Away from the pickup, the package (at the origin) is out of reach.
                    position: Vec3::new(0.0, if at_pickup { 0.0 } else { -10.0 }, 3.0),
                    velocity: Vec3::default(),
                    yaw_deg: 0.0,
                    altitude_m: 3.0,
                    clearance_below_m: 2.6,
                    landed: false,
                    holding: None,
                    at_waypoint: at_pickup.then(|| pickup_wp.clone()),
                },
                waypoints: vec![
                    wp(
                        "pad",
                        WaypointRole::Pad,
                        Some("helipad"),
                        Vec3::new(20.0, 0.0, 10.0),
                    ),
                    wp(
                        &pickup_wp,
                        WaypointRole::Pickup,
                        Some(name),
                        Vec3::new(0.0, 0.0, 3.0),
                    ),
                    wp(
                        "drop",
                        WaypointRole::Dropoff,
                        Some("truck'1"),
                        Vec3::new(0.0, 20.0, 6.0),
                    ),
                ],
                objects: vec![
                    obj(name, ObjectKind::Package),
                    obj("truck'1", ObjectKind::Truck),
                ],
                zones: vec![],
                segments: vec![
                    seg(&drone_id, "pad"),
                    seg(&drone_id, &pickup_wp),
                    seg(&drone_id, "drop"),
                ],
                roadmap: vec![],
                relations: vec![],
                events: vec![],
            };
            let mission = Mission {
                name: "hostile".into(),
                goal: format!(
                    "deliver({}, {})",
                    vecsra_core::facts::atom(name),
                    vecsra_core::facts::atom("truck'1")
                ),
                seed: 0,
                max_decisions: 10,
                max_sim_s: 100.0,
                params: params.clone(),
            };
            let facts = emit_facts(&obs, &Memory::new(), &mission);
            let id = 1 + 4 * i as u64 + if at_pickup { 0 } else { 2 };
            reqs.push(json!({"id": id, "op": "facts", "name": "kb", "replace": dynamic, "text": facts.to_program_text()}));
            reqs.push(json!({"id": id + 1, "op": "query", "name": "kb", "query": query_text(&obs, &mission), "model": false, "timeout_ms": 60000}));
            expected.push(Action::Command(if at_pickup {
                Command::Pickup {
                    object: name.to_string(),
                }
            } else {
                Command::MoveTo {
                    target: Target::Waypoint(pickup_wp.clone()),
                }
            }));
        }
    }
    let resp = exchange(&reqs);
    assert_eq!(resp[0]["ok"], json!(true), "{}", resp[0]);
    for (k, want) in expected.iter().enumerate() {
        let f = &resp[1 + 2 * k];
        assert_eq!(f["ok"], json!(true), "case {k}: facts refused: {f}");
        let q = &resp[2 + 2 * k];
        let a = q["answers"][0]["text"]["A"]
            .as_str()
            .unwrap_or_else(|| panic!("case {k}: no answer: {q}"));
        let got = parse_action(a).unwrap_or_else(|e| panic!("case {k}: {e}"));
        assert_eq!(&got, want, "case {k}: engine said {a}");
    }
}
