//! The weather (issue 17): wind and gusts push the drone and its controller holds its points
//! anyway, dim light and fog lower the photo confidence, fog shortens the sensor, and the
//! agent is not told any of it.

mod common;

use common::*;
use vecsra_env::{Command, Environment};
use vecsra_sim::scenario::WEATHER_PARAMS;
use vecsra_sim::{Sim, load_scenario};

fn with(name: &str, params: &[(&str, f64)]) -> Sim {
    let mut sc = load_scenario(name).unwrap();
    for (k, v) in params {
        assert!(sc.params.set(k, *v), "{k}");
    }
    Sim::new(&sc, sc.seed).unwrap()
}

fn photo_confidence(s: &mut Sim) -> u8 {
    ok(s, takeoff());
    route(s, &["w_e", "obj1_far"]);
    ok(
        s,
        Command::Photo {
            object: "obj1".into(),
        },
    )
    .photo
    .unwrap()
    .confidence
}

#[test]
fn in_a_strong_gusty_wind_the_drone_still_reaches_and_holds_its_points() {
    for dir in [0.0, 135.0, 250.0] {
        let mut s = with(
            "delivery",
            &[("wind_mps", 7.0), ("wind_dir_deg", dir), ("gust_mps", 2.0)],
        );
        ok(&mut s, takeoff());
        route(&mut s, &["w_wd1", "pickup"]);
        // The pickup needs the drone within 0.15 m of its winch point: only a controller that
        // cancels the push gets there.
        ok(
            &mut s,
            Command::Pickup {
                object: "package1".into(),
            },
        );
        ok(&mut s, Command::Hover { seconds: 10.0 });
        let at = s.observe().drone.position;
        let pickup = [-70.0, 0.0];
        let off = (at.x - pickup[0]).hypot(at.y - pickup[1]);
        assert!(
            off < 1.0,
            "wind towards {dir}°: {off:.2} m off the pickup point"
        );
    }
}

#[test]
fn the_wind_moves_the_flight_and_calm_air_does_not() {
    let flown = |params: &[(&str, f64)]| {
        let mut s = with("inspection", params);
        ok(&mut s, takeoff());
        ok(&mut s, to("w_e"));
        s.digest()
    };
    let calm = flown(&[]);
    assert_eq!(calm, flown(&[("wind_dir_deg", 90.0)]), "no wind, no push");
    assert_ne!(calm, flown(&[("wind_mps", 5.0)]), "a wind pushes the drone");
}

#[test]
fn dim_light_and_fog_lower_the_photo_confidence() {
    let clear = photo_confidence(&mut with("inspection", &[]));
    let dusk = photo_confidence(&mut with("inspection", &[("light", 0.3)]));
    let fog = photo_confidence(&mut with("inspection", &[("visibility_m", 40.0)]));
    assert!(dusk + 10 < clear, "dusk {dusk} against daylight {clear}");
    assert!(fog + 10 < clear, "fog {fog} against clear air {clear}");
}

#[test]
fn fog_shortens_what_the_sensor_sees() {
    let seen = |params: &[(&str, f64)]| {
        let mut s = with("trespassers", params);
        ok(&mut s, takeoff());
        s.observe().objects.iter().filter(|o| o.seen).count()
    };
    let clear = seen(&[]);
    let fog = seen(&[("visibility_m", 20.0)]);
    assert!(fog < clear, "fog {fog} against clear {clear}");
}

#[test]
fn the_agent_is_not_told_the_weather() {
    let s = with("spraying", &[("wind_mps", 5.0), ("light", 0.5)]);
    let params = s.mission().params;
    for w in WEATHER_PARAMS {
        assert!(!params.contains_key(w), "{w} is given to the agent");
    }
    assert!(params.contains_key("photo_threshold"));
}
