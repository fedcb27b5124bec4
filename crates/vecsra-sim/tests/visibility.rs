//! Partial observation: the sensor reports an object, and a relation about it, only when it
//! is within `sensor_range_m`, inside the field of view (`sensor_hfov_deg` round the heading,
//! `sensor_vfov_deg` round `sensor_pitch_deg`) and in line of sight (buildings occlude);
//! mission-given priors (the map, served objects) are listed always, and never as seen.

mod common;

use std::path::PathBuf;

use common::*;
use vecsra_env::{Environment, Observation, Relation};
use vecsra_sim::{Sim, load_scenario};

/// A small world: a tall wall east of the pad, beds with a person next to each, vehicles in
/// no-driving zones, and a shed with debris on its roof.
const LAYOUT: &str = r#"
name = "sensorworld"
[ground]
size = [400.0, 400.0]
[drone]
pad = "helipad"
[pad]
id = "helipad"
pos = [0.0, 0.0]
size = 2.0

# The wall hides everything straight east of the pad beyond x = 32.
[[buildings]]
id = "wall"
center = [30.0, 0.0]
size = [4.0, 20.0]
height = 30.0

[[buildings]]
id = "shed"
center = [-10.0, 30.0]
size = [6.0, 6.0]
height = 8.0

[[debris]]
id = "roof_rock"
pos = [-10.0, 30.0]
on = "shed"
radius = 0.4
mass_kg = 10.0

[[beds]]
id = "bed_open"
center = [15.0, 0.0]
size = [4.0, 2.0]

[[beds]]
id = "bed_hidden"
center = [45.0, -3.0]
size = [4.0, 2.0]

[[beds]]
id = "bed_far"
center = [100.0, -63.0]
size = [4.0, 2.0]

[[beds]]
id = "bed_west"
center = [-20.0, -3.0]
size = [4.0, 2.0]

[[people]]
id = "p_open"
pos = [15.0, 3.0]

[[people]]
id = "p_hidden"
pos = [45.0, 0.0]

[[people]]
id = "p_far"
pos = [100.0, -60.0]

[[people]]
id = "p_west"
pos = [-20.0, 0.0]

[[vehicles]]
id = "car_hidden"
kind = "car"
pos = [50.0, 5.0]
yaw_deg = 0.0

[[vehicles]]
id = "car_open"
kind = "car"
pos = [40.0, -25.0]
yaw_deg = 0.0

[[zones]]
id = "ndz_hidden"
kind = "no_driving"
min = [40.0, -10.0]
max = [60.0, 12.0]
ceiling_m = 10.0

[[zones]]
id = "ndz_open"
kind = "no_driving"
min = [30.0, -35.0]
max = [50.0, -15.0]
ceiling_m = 10.0

[[waypoints]]
id = "pad"
pos = [0.0, 0.0, 10.0]
role = "pad"
target = "helipad"

[[waypoints]]
id = "w_ne"
pos = [30.0, 30.0, 10.0]

[[waypoints]]
id = "w_east"
pos = [60.0, 20.0, 10.0]

# A low leg across car_hidden (behind the wall from the pad).
[[waypoints]]
id = "low_s"
pos = [50.0, -4.0, 1.6]

[[waypoints]]
id = "low_n"
pos = [50.0, 14.0, 1.6]
"#;

fn world(name: &str, params: &str) -> Sim {
    let dir: PathBuf =
        std::env::temp_dir().join(format!("vecsra-visibility-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("sensorworld.toml"), LAYOUT).unwrap();
    let mission = format!(
        "name = \"{name}\"\nlayout = \"sensorworld\"\ngoal = \"find_trespassers(ndz_open)\"\nseed = 5\n\n[limits]\nmax_decisions = 5\nmax_sim_s = 300.0\n\n[params]\n{params}\n"
    );
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, mission).unwrap();
    let sc = load_scenario(path.to_str().unwrap()).expect("test world loads");
    Sim::new(&sc, sc.seed).expect("world builds")
}

fn listed(obs: &Observation, id: &str) -> bool {
    obs.objects.iter().any(|o| o.id == id)
}

fn person_within(obs: &Observation, bed: &str, person: &str) -> bool {
    obs.relations.iter().any(|r| {
        matches!(r, Relation::PersonWithin { bed: b, person: p, .. } if b == bed && p == person)
    })
}

fn vehicle_in(obs: &Observation, v: &str, z: &str) -> bool {
    obs.relations.contains(&Relation::VehicleInZone {
        vehicle: v.into(),
        zone: z.into(),
    })
}

fn on_roof(obs: &Observation, o: &str, b: &str) -> bool {
    obs.relations.contains(&Relation::OnRoof {
        object: o.into(),
        building: b.into(),
    })
}

/// Nothing about an object the sensor does not see: not the object, not a relation.
fn unseen(obs: &Observation, id: &str) {
    assert!(!listed(obs, id), "{id} listed: {:?}", obs.object(id));
    let about = |r: &Relation| match r {
        Relation::PersonWithin { person, .. } => person == id,
        Relation::VehicleInZone { vehicle, .. } => vehicle == id,
        Relation::OnRoof { object, .. } | Relation::OnBed { object, .. } => object == id,
        _ => false,
    };
    assert!(
        !obs.relations.iter().any(about),
        "relation about unseen {id}: {:?}",
        obs.relations
    );
}

#[test]
fn range_and_occlusion_hide_objects_and_relations() {
    let mut s = world("occlusion", "sensor_range_m = 80.0");
    let obs = s.observe();
    // In the open, within range: seen, with its relation.
    assert!(
        person_within(&obs, "bed_open", "p_open"),
        "{:?}",
        obs.relations
    );
    assert!(obs.object("p_open").unwrap().seen);
    assert!(
        vehicle_in(&obs, "car_open", "ndz_open"),
        "{:?}",
        obs.relations
    );
    // Behind the wall.
    unseen(&obs, "p_hidden");
    unseen(&obs, "car_hidden");
    // Beyond the sensor's range (116 m, in the open).
    unseen(&obs, "p_far");
    // On a roof above the drone (landed on the pad): the roof hides it.
    unseen(&obs, "roof_rock");
    // The map is mission-given: listed, but not as seen when out of view.
    let far_bed = obs.object("bed_far").expect("beds are map priors");
    assert!(!far_bed.seen);
    assert!(obs.object("wall").is_some());

    // From above, the roof is in view and so is the rock on it.
    ok(&mut s, takeoff());
    let obs = s.observe();
    assert!(on_roof(&obs, "roof_rock", "shed"), "{:?}", obs.relations);
    unseen(&obs, "p_hidden");

    // Round the wall, what it hid comes into view.
    route(&mut s, &["w_ne", "w_east"]);
    let obs = s.observe();
    assert!(
        vehicle_in(&obs, "car_hidden", "ndz_hidden"),
        "{:?}",
        obs.relations
    );
    assert!(person_within(&obs, "bed_hidden", "p_hidden"));
}

#[test]
fn the_field_of_view_hides_what_is_behind_the_drone() {
    // Heading east (yaw 0 at the start), a 90° sensor does not see west of the pad.
    let mut s = world("fov", "sensor_hfov_deg = 90.0");
    let obs = s.observe();
    unseen(&obs, "p_west");
    assert!(!person_within(&obs, "bed_west", "p_west"));
    assert!(person_within(&obs, "bed_open", "p_open"));
    // The same world all round: the west is in view.
    let mut all = world("fov_all", "sensor_hfov_deg = 360.0");
    assert!(person_within(&all.observe(), "bed_west", "p_west"));
    // A sensor looking up only (the band 10°..30° above the horizon) sees nothing on the
    // ground.
    let mut up = world("fov_up", "sensor_vfov_deg = 20.0\nsensor_pitch_deg = 20.0");
    let obs = up.observe();
    unseen(&obs, "p_open");
    unseen(&obs, "car_open");
}

#[test]
fn a_bed_whose_surroundings_are_hidden_is_not_reported_as_in_view() {
    let mut s = world("surroundings", "sensor_range_m = 80.0");
    let obs = s.observe();
    let in_view = |obs: &Observation, b: &str| {
        obs.relations
            .contains(&Relation::SurroundingsSeen { bed: b.into() })
    };
    assert!(!in_view(&obs, "bed_hidden"), "behind the wall");
    assert!(!in_view(&obs, "bed_far"), "out of range");
    ok(&mut s, takeoff());
    let obs = s.observe();
    assert!(in_view(&obs, "bed_west"), "{:?}", obs.relations);
}

/// The legs the drone plans are checked against what it knows is there (the map and what
/// it sees): an obstacle it has not seen does not block a leg in its observation; once seen,
/// it does.
#[test]
fn an_unseen_obstacle_does_not_block_a_planned_leg() {
    let mut s = world("legs", "sensor_range_m = 80.0");
    let leg = |obs: &Observation| {
        obs.segments
            .iter()
            .chain(&obs.roadmap)
            .find(|g| g.from == "low_s" && g.to == "low_n" || g.from == "low_n" && g.to == "low_s")
            .cloned()
            .expect("the low leg is a segment")
    };
    let obs = s.observe();
    unseen(&obs, "car_hidden");
    let g = leg(&obs);
    assert_ne!(g.blocked_by.as_deref(), Some("car_hidden"), "{g:?}");
    ok(&mut s, takeoff());
    route(&mut s, &["w_ne", "w_east"]);
    let obs = s.observe();
    assert!(obs.object("car_hidden").is_some_and(|o| o.seen));
    let g = leg(&obs);
    assert_eq!(g.blocked_by.as_deref(), Some("car_hidden"), "{g:?}");
}
