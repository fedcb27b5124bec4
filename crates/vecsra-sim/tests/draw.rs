//! Randomized worlds (issue 17): `Scenario::draw(None)` is the stated world (for the bundled
//! missions, today's hand-made one); `draw(Some(n))` is deterministic, spreads what is ranged
//! across its range, keeps the waypoints with their targets and is valid; bad ranges and
//! worlds that cannot be drawn are refused with their place.

use std::path::PathBuf;

use vecsra_sim::scenario::{BUNDLED, Scenario};
use vecsra_sim::{SimError, load_scenario, load_scenario_file};

/// The stated world of the bundled city as it was before ranges (shared by all five
/// missions; the inspection mission states `photo_threshold = 80`, the default), with the
/// weather parameters at their calm defaults (light 1, visibility 10000 m, no wind or gusts).
const STATED_DIGEST: u64 = 0x30f7_1915_11aa_ee70;

fn obj<'a>(sc: &'a Scenario, id: &str) -> &'a [f64] {
    let e = &sc.entities;
    e.objects
        .iter()
        .chain(&e.debris)
        .chain(&e.packages)
        .find(|t| t.id == id)
        .map(|t| t.pos.value.as_slice())
        .unwrap_or_else(|| panic!("no thing `{id}`"))
}

fn waypoint(sc: &Scenario, id: &str) -> [f64; 3] {
    sc.entities
        .waypoints
        .iter()
        .find(|w| w.id == id)
        .unwrap_or_else(|| panic!("no waypoint `{id}`"))
        .pos
}

fn count(sc: &Scenario, prefix: &str) -> usize {
    let e = &sc.entities;
    e.ids()
        .iter()
        .filter(|(id, _)| {
            *id == prefix || id.strip_prefix(prefix).is_some_and(|r| r.starts_with('_'))
        })
        .count()
}

#[test]
fn draw_none_is_the_stated_world() {
    for name in BUNDLED {
        let sc = load_scenario(name).unwrap();
        assert!(sc.is_ranged(), "{name}: the bundled city has ranges");
        let d = sc.draw(None).unwrap();
        assert_eq!(d.world_toml().unwrap(), sc.world_toml().unwrap(), "{name}");
        assert_eq!(d.seed, sc.seed);
        assert_eq!(d.params, sc.params);
        assert_eq!(
            sc.world_digest(),
            STATED_DIGEST,
            "{name}: the stated world changed"
        );
        // Today's values, spot-checked.
        assert_eq!(obj(&sc, "obj1"), [70.0, 60.0]);
        assert_eq!(waypoint(&sc, "obj1_near"), [68.0, 52.0, 4.0]);
        assert_eq!(sc.params.photo_noise, 3.0);
        assert_eq!(count(&sc, "rock1"), 1);
        assert_eq!(count(&sc, "rock_b2"), 0);
        assert_eq!(count(&sc, "car_intruder"), 1);
    }
}

#[test]
fn draw_some_is_deterministic_spread_inside_its_ranges_and_followed() {
    let sc = load_scenario("inspection").unwrap();
    let a = sc.draw(Some(5)).unwrap();
    let b = sc.draw(Some(5)).unwrap();
    assert_eq!(a.world_toml().unwrap(), b.world_toml().unwrap());
    assert_eq!(a.world_digest(), b.world_digest());
    assert_eq!(a.seed, 5);
    assert_eq!(a.drawn_from, Some(5));
    let mut digests = std::collections::HashSet::new();
    let (mut xs, mut ys, mut noise) = (Vec::new(), Vec::new(), Vec::new());
    let mut rocks = std::collections::BTreeSet::new();
    let mut intruders = std::collections::BTreeSet::new();
    for n in 1..=40u64 {
        let w = sc.draw(Some(n)).unwrap();
        digests.insert(w.world_digest());
        let o = obj(&w, "obj1");
        assert!(
            (55.0..=85.0).contains(&o[0]) && (45.0..=75.0).contains(&o[1]),
            "{o:?}"
        );
        xs.push(o[0]);
        ys.push(o[1]);
        // The standoffs keep their place relative to the object.
        let near = waypoint(&w, "obj1_near");
        let far = waypoint(&w, "obj1_far");
        assert!((near[0] - o[0] + 2.0).abs() < 1e-9 && (near[1] - o[1] + 8.0).abs() < 1e-9);
        assert!((far[0] - o[0] + 10.0).abs() < 1e-9 && (far[1] - o[1] + 25.0).abs() < 1e-9);
        assert_eq!((near[2], far[2]), (4.0, 10.0));
        // The pickup stays above the package, the drop-off above the truck.
        let p = obj(&w, "package1");
        let pick = waypoint(&w, "pickup");
        assert!((pick[0] - p[0]).abs() < 1e-9 && (pick[1] - p[1]).abs() < 1e-9);
        assert!((2.0..=4.0).contains(&w.params.photo_noise));
        noise.push(w.params.photo_noise);
        rocks.insert(count(&w, "rock1"));
        intruders.insert(count(&w, "car_intruder"));
        // Two intruders do not stop inside each other.
        let ends: Vec<[f64; 2]> = w
            .entities
            .vehicles
            .iter()
            .filter(|v| v.id.starts_with("car_intruder"))
            .map(|v| v.path.last().unwrap().value)
            .collect();
        if let [a, b] = ends.as_slice() {
            assert!((a[0] - b[0]).hypot(a[1] - b[1]) > 5.0, "seed {n}: {ends:?}");
        }
        // Things on b1's roof stay on it, wherever b1 is drawn.
        let b1 = w.entities.buildings.iter().find(|b| b.id == "b1").unwrap();
        let c = b1.center.value;
        assert!((c[0] - 80.0).abs() <= 15.0 && c[1].abs() <= 15.0, "{c:?}");
        for t in w
            .entities
            .debris
            .iter()
            .filter(|t| t.id.starts_with("rock1"))
        {
            assert!(
                (t.pos.value[0] - c[0]).abs() <= 5.5 && (t.pos.value[1] - c[1]).abs() <= 5.5,
                "seed {n}: {:?} on b1 at {c:?}",
                t.pos.value
            );
        }
        // b1's viewpoints follow it.
        let n_side = waypoint(&w, "b1_n");
        assert!((n_side[0] - c[0]).abs() < 1e-9 && (n_side[1] - c[1] - 14.0).abs() < 1e-9);
        // The rock on bed2 moves with the bed.
        let bed2 = w.entities.beds.iter().find(|b| b.id == "bed2").unwrap();
        let rb = obj(&w, "rock_bed");
        assert!(
            (rb[0] - bed2.center.value[0]).abs() <= 2.65
                && (rb[1] - bed2.center.value[1]).abs() <= 1.15
        );
    }
    assert_eq!(digests.len(), 40, "every seed draws another world");
    let spread = |v: &[f64]| {
        v.iter().copied().fold(f64::MIN, f64::max) - v.iter().copied().fold(f64::MAX, f64::min)
    };
    assert!(spread(&xs) >= 10.0 && spread(&ys) >= 10.0, "{xs:?} {ys:?}");
    assert!(spread(&noise) >= 1.0);
    assert_eq!(rocks.into_iter().collect::<Vec<_>>(), [1, 2, 3]);
    assert_eq!(intruders.into_iter().collect::<Vec<_>>(), [1, 2]);
}

#[test]
fn drawn_worlds_are_valid_and_build() {
    for name in BUNDLED {
        let sc = load_scenario(name).unwrap();
        for n in 1..=10u64 {
            let w = sc.draw(Some(n)).unwrap();
            // Nothing drawn inside a building: every waypoint that moved is clear of them.
            for wp in &w.entities.waypoints {
                for b in &w.entities.buildings {
                    let inside = (wp.pos[0] - b.center[0]).abs() < b.size[0] / 2.0
                        && (wp.pos[1] - b.center[1]).abs() < b.size[1] / 2.0
                        && wp.pos[2] < *b.height;
                    assert!(!inside, "{name} seed {n}: {} inside {}", wp.id, b.id);
                }
            }
            vecsra_sim::Sim::new(&w, w.seed).unwrap();
        }
    }
}

/// A scratch copy of the city with `from` replaced by `to`, and a mission file.
fn scratch(name: &str, mission: &str, from: &str, to: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vecsra-draw-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let city = vecsra_sim::read_source(&vecsra_sim::bundle::path("scenarios/city.toml")).unwrap();
    assert!(city.contains(from), "{from}");
    // The tower stays where it is stated (these tests draw obj1 against it).
    assert!(city.contains(TOWER), "{TOWER}");
    let city = city.replacen(TOWER, "center = [25.0, 25.0]", 1);
    std::fs::write(dir.join("city.toml"), city.replacen(from, to, 1)).unwrap();
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, mission).unwrap();
    path
}

const MISSION: &str = "name = \"t\"\nlayout = \"city\"\ngoal = \"inspect(obj1)\"\nseed = 1\n\n[limits]\nmax_decisions = 5\nmax_sim_s = 10.0\n";
const TOWER: &str = "center = { value = [25.0, 25.0], x = [15.0, 35.0], y = [15.0, 35.0] }";
const OBJ1: &str = "pos = { value = [70.0, 60.0], x = [55.0, 85.0], y = [45.0, 75.0] }";

#[test]
fn bad_ranges_are_refused_at_their_place() {
    let line_of =
        |src: &str, needle: &str| src[..src.find(needle).unwrap()].matches('\n').count() + 1;
    for (case, bad, field, msg) in [
        (
            "outside",
            "pos = { value = [90.0, 60.0], x = [60.0, 80.0] }",
            "objects.pos",
            "outside the range",
        ),
        (
            "reversed",
            "pos = { value = [70.0, 60.0], x = [80.0, 60.0] }",
            "objects.pos",
            "lower bound is above",
        ),
        (
            "unknown",
            "pos = { value = [70.0, 60.0], x = [60.0, 80.0], spread = 3 }",
            "objects.pos",
            "unknown field `spread`",
        ),
        (
            "novalue",
            "pos = { x = [60.0, 80.0] }",
            "objects.pos",
            "missing field `value`",
        ),
        (
            "nan",
            "pos = { value = [70.0, 60.0], x = [60.0, nan] }",
            "objects.pos",
            "finite",
        ),
        (
            "count",
            "count = { value = 0, range = [0, 2] }\npos = [70.0, 60.0]",
            "objects.count",
            "at least 1",
        ),
    ] {
        let p = scratch(case, MISSION, OBJ1, bad);
        let src = std::fs::read_to_string(p.with_file_name("city.toml")).unwrap();
        match load_scenario_file(&p) {
            Err(SimError::Input {
                file,
                line,
                field: f,
                message,
                ..
            }) => {
                assert_eq!(file, p.with_file_name("city.toml"), "{case}");
                assert_eq!(
                    line,
                    line_of(&src, bad.lines().next().unwrap()),
                    "{case}: {message}"
                );
                assert!(f.starts_with(field), "{case}: field {f}");
                assert!(message.contains(msg), "{case}: {message}");
            }
            other => panic!("{case}: expected an input error, got {other:?}"),
        }
    }
    // A parameter's bounds are checked like its value.
    let p = scratch(
        "param",
        MISSION,
        "photo_noise = { value = 3.0, range = [2.0, 4.0] }",
        "photo_noise = { value = 3.0, range = [2.0, 400.0] }",
    );
    let e = load_scenario_file(&p).unwrap_err().to_string();
    assert!(
        e.contains("field `params.photo_noise.range`: must be between 0 and 100"),
        "{e}"
    );
}

#[test]
fn a_world_that_cannot_be_valid_is_refused() {
    // obj1 drawn anywhere inside the tower's footprint (and so inside the tower).
    let p = scratch(
        "intower",
        MISSION,
        OBJ1,
        "pos = { value = [70.0, 60.0], x = [20.0, 70.0], y = [20.0, 60.0] }",
    );
    let sc = load_scenario_file(&p).unwrap();
    let w = sc.draw(None).unwrap();
    assert_eq!(
        obj(&w, "obj1"),
        [70.0, 60.0],
        "the stated value is used as it is"
    );
    // Most draws are valid (outside the tower), a handful of seeds all draw fine.
    for n in 1..=5 {
        let w = sc.draw(Some(n)).unwrap();
        let o = obj(&w, "obj1");
        assert!(
            !((17.0..=33.0).contains(&o[0]) && (17.0..=33.0).contains(&o[1])),
            "{o:?}"
        );
    }
    let p = scratch(
        "alltower",
        MISSION,
        OBJ1,
        "pos = { value = [70.0, 60.0], one_of = [[70.0, 60.0], [25.0, 25.0]] }",
    );
    let sc = load_scenario_file(&p).unwrap();
    // Some seed picks the tower first; the redraw then picks the good one.
    for n in 1..=10 {
        assert_eq!(obj(&sc.draw(Some(n)).unwrap(), "obj1"), [70.0, 60.0]);
    }
    let p = scratch(
        "never",
        MISSION,
        OBJ1,
        "pos = { value = [70.0, 60.0], x = [24.0, 26.0], y = [24.0, 26.0] }",
    );
    // The stated value is outside the range: refused while reading.
    assert!(load_scenario_file(&p).is_err());
    let p = scratch(
        "never2",
        MISSION,
        OBJ1,
        "pos = { value = [25.0, 25.0], x = [24.0, 26.0], y = [24.0, 26.0] }",
    );
    let sc = load_scenario_file(&p).unwrap();
    match sc.draw(Some(3)) {
        Err(SimError::Draw { seed, message, .. }) => {
            assert_eq!(seed, 3);
            assert!(
                message.contains("obj1") && message.contains("tower"),
                "{message}"
            );
        }
        other => panic!("expected a draw error, got {other:?}"),
    }
}

#[test]
fn buildings_zones_and_facings_are_drawn_and_followed() {
    let sc = load_scenario("trespassers").unwrap();
    let stated_s1 = waypoint(&sc, "s1");
    let mut shifts = std::collections::BTreeSet::new();
    let mut facings = std::collections::BTreeSet::new();
    for n in 1..=30u64 {
        let w = sc.draw(Some(n)).unwrap();
        let z = w.entities.zones.iter().find(|z| z.id == "ndz1").unwrap();
        let d = [z.min[0] - 10.0, z.min[1] + 80.0];
        assert!(d[0].abs() <= 8.0 && d[1].abs() <= 4.0, "seed {n}: {d:?}");
        assert!(
            (z.max[0] - z.min[0] - 40.0).abs() < 1e-9 && (z.max[1] - z.min[1] - 20.0).abs() < 1e-9,
            "the zone moves as a whole"
        );
        // Its search points follow it, and every intruder stops inside it.
        let s1 = waypoint(&w, "s1");
        assert!((s1[0] - stated_s1[0] - d[0]).abs() < 1e-9);
        assert!((s1[1] - stated_s1[1] - d[1]).abs() < 1e-9);
        for v in w
            .entities
            .vehicles
            .iter()
            .filter(|v| v.id.starts_with("car_intruder"))
        {
            let end = v.path.last().unwrap().value;
            assert!(
                end[0] > z.min[0] + 1.9 && end[0] < z.max[0] - 1.9,
                "seed {n}: {end:?}"
            );
        }
        shifts.insert((d[0] * 10.0) as i64);
        let o = w.entities.objects.iter().find(|o| o.id == "obj1").unwrap();
        facings.insert(**o.facing_deg.as_ref().unwrap() as i64);
        // No two buildings overlap, and no waypoint is inside a building.
        let bs = &w.entities.buildings;
        for (i, a) in bs.iter().enumerate() {
            for b in &bs[i + 1..] {
                let apart = (a.center[0] - b.center[0]).abs() >= (a.size[0] + b.size[0]) / 2.0
                    || (a.center[1] - b.center[1]).abs() >= (a.size[1] + b.size[1]) / 2.0;
                assert!(apart, "seed {n}: {} and {} overlap", a.id, b.id);
            }
            for wp in &w.entities.waypoints {
                let inside = (wp.pos[0] - a.center[0]).abs() < a.size[0] / 2.0
                    && (wp.pos[1] - a.center[1]).abs() < a.size[1] / 2.0
                    && wp.pos[2] < *a.height;
                assert!(!inside, "seed {n}: {} inside {}", wp.id, a.id);
            }
        }
    }
    assert!(shifts.len() > 20, "{shifts:?}");
    assert!(facings.len() > 20, "{facings:?}");
}
