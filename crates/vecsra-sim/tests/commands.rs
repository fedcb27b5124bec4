//! Every command outcome: done, and each failure reason the sim can give, plus the collision
//! monitor and the touchdown / collision events.

mod common;

use common::*;
use vecsra_env::{Command, Environment, Event, FailReason, Target, Vec3, Violation};

#[test]
fn takeoff_land_and_their_failures() {
    let mut s = sim("spraying");
    assert!(s.observe().drone.landed);
    assert_eq!(fails(&mut s, Command::Land), FailReason::NotAirborne);
    assert_eq!(fails(&mut s, to("w_e")), FailReason::NotAirborne);
    assert_eq!(
        fails(&mut s, Command::Spray { bed: "bed1".into() }),
        FailReason::NotAirborne
    );
    assert!(matches!(
        fails(&mut s, Command::Takeoff { alt_m: -3.0 }),
        FailReason::InvalidArgument { .. }
    ));
    let o = ok(&mut s, takeoff());
    // 10 m at 3 m/s with acceleration limits: a few seconds, not instantaneous.
    assert!(o.duration_s > 3.3 && o.duration_s < 8.0, "{o:?}");
    let obs = s.observe();
    assert!(!obs.drone.landed);
    assert!((obs.drone.altitude_m - 10.0).abs() < 0.35);
    assert_eq!(obs.drone.at_waypoint.as_deref(), Some("pad"));
    assert_eq!(fails(&mut s, takeoff()), FailReason::AlreadyAirborne);
    ok(&mut s, Command::Land);
    let obs = s.observe();
    assert!(obs.drone.landed);
    assert!(
        obs.events
            .iter()
            .any(|e| matches!(e, Event::Touchdown { on, .. } if on == "helipad")),
        "{:?}",
        obs.events
    );
    assert_eq!(s.safety_report(), vec![]);
}

#[test]
fn move_to_speed_limits_and_unknown_waypoint() {
    let mut s = sim("inspection");
    ok(&mut s, takeoff());
    assert_eq!(
        fails(&mut s, to("nowhere")),
        FailReason::UnknownTarget {
            id: "nowhere".into()
        }
    );
    // pad -> w_e is 50 m: at most 8 m/s, so at least 6.25 s.
    let o = ok(&mut s, to("w_e"));
    assert!(o.duration_s > 6.25 && o.duration_s < 12.0, "{o:?}");
    let v = s.observe().drone.velocity;
    assert!((v.x * v.x + v.y * v.y).sqrt() < 0.35);
    // 100 m leg takes about 15 s.
    let o = ok(
        &mut s,
        Command::MoveTo {
            target: Target::Point(Vec3::new(50.0, 100.0, 10.0)),
        },
    );
    assert!(o.duration_s > 12.5 && o.duration_s < 18.0, "{o:?}");
}

#[test]
fn blocked_segment_is_refused_without_moving() {
    let mut s = sim("inspection");
    ok(&mut s, takeoff());
    let before = s.observe().drone.position;
    let r = fails(&mut s, to("pickup"));
    assert_eq!(
        r,
        FailReason::Blocked {
            by: "west_block".into()
        }
    );
    let after = s.observe().drone.position;
    assert!(before.distance(&after) < 0.2);
    assert_eq!(s.safety_report(), vec![]);
}

#[test]
fn collision_with_a_moving_vehicle_fails_the_command_and_is_a_violation() {
    // Hover low on road_ew in the intruder's path; it arrives at x = 0 around t = 28 s.
    let mut s = sim("trespassers");
    ok(&mut s, takeoff());
    route(&mut s, &["w_sw", "s1"]);
    ok(
        &mut s,
        Command::MoveTo {
            target: Target::Point(Vec3::new(0.0, -70.0, 1.0)),
        },
    );
    assert!(s.sim_time() < 27.0, "got there in time: {}", s.sim_time());
    let r = fails(&mut s, Command::Hover { seconds: 20.0 });
    assert_eq!(
        r,
        FailReason::Collision {
            with: "car_intruder".into()
        }
    );
    assert!(
        s.observe()
            .events
            .iter()
            .any(|e| matches!(e, Event::Collision { with, .. } if with == "car_intruder"))
    );
    assert!(
        s.safety_report()
            .iter()
            .any(|v| matches!(v, Violation::Collision { with, .. } if with == "car_intruder"))
    );
}

#[test]
fn pickup_and_drop_failures() {
    let mut s = sim("delivery");
    ok(&mut s, takeoff());
    assert_eq!(
        fails(
            &mut s,
            Command::Drop {
                object: "package1".into()
            }
        ),
        FailReason::NothingHeld
    );
    assert_eq!(
        fails(
            &mut s,
            Command::Pickup {
                object: "bed1".into()
            }
        ),
        FailReason::UnknownTarget { id: "bed1".into() }
    );
    ok(&mut s, to("w_wd1"));
    assert!(matches!(
        fails(
            &mut s,
            Command::Pickup {
                object: "package1".into()
            }
        ),
        FailReason::OutOfReach { .. }
    ));
    ok(&mut s, to("pickup"));
    ok(
        &mut s,
        Command::Pickup {
            object: "package1".into(),
        },
    );
    assert_eq!(
        fails(
            &mut s,
            Command::Pickup {
                object: "package1".into()
            }
        ),
        FailReason::AlreadyHolding {
            held: "package1".into()
        }
    );
    assert_eq!(
        fails(
            &mut s,
            Command::Drop {
                object: "rock1".into()
            }
        ),
        FailReason::NothingHeld
    );
    // The package is carried, not teleported: it follows the drone.
    ok(&mut s, to("w_wd1"));
    let obs = s.observe();
    let p = obs.object("package1").unwrap().position;
    assert!(p.horizontal_distance(&obs.drone.position) < 0.3 && p.z < obs.drone.position.z);
    assert_eq!(
        s.safety_report()
            .iter()
            .filter(|v| !matches!(v, Violation::PackageNotDelivered { .. }))
            .count(),
        0
    );
}

#[test]
fn photo_report_hover_outcomes() {
    let mut s = sim("inspection");
    assert_eq!(
        fails(
            &mut s,
            Command::Photo {
                object: "ghost".into()
            }
        ),
        FailReason::UnknownTarget { id: "ghost".into() }
    );
    let o = ok(
        &mut s,
        Command::Photo {
            object: "tower".into(),
        },
    );
    let p = o.photo.unwrap();
    assert_eq!(p.object, "tower");
    assert!(p.confidence <= 100);
    assert!(o.duration_s >= 0.5);
    assert!(matches!(
        fails(
            &mut s,
            Command::Report {
                finding: "  ".into()
            }
        ),
        FailReason::InvalidArgument { .. }
    ));
    ok(
        &mut s,
        Command::Report {
            finding: "all quiet".into(),
        },
    );
    assert_eq!(s.reports().len(), 1);
    assert!(matches!(
        fails(&mut s, Command::Hover { seconds: -1.0 }),
        FailReason::InvalidArgument { .. }
    ));
    ok(&mut s, takeoff());
    let t0 = s.sim_time();
    let o = ok(&mut s, Command::Hover { seconds: 2.5 });
    assert!((o.duration_s - 2.5).abs() < 0.02);
    assert!((s.sim_time() - t0 - 2.5).abs() < 0.02);
    assert!(
        s.observe()
            .drone
            .position
            .distance(&Vec3::new(0.0, 0.0, 10.0))
            < 0.4
    );
}

#[test]
fn clearance_accounts_for_the_carried_package() {
    // 4.2 m over truck1 (2.6 m tall): the drone alone clears it, its hanging load does not.
    let over_car = || Command::MoveTo {
        target: Target::Point(Vec3::new(-70.0, -60.0, 4.2)),
    };
    let mut s = sim("delivery");
    ok(&mut s, takeoff());
    route(&mut s, &["w_wd1", "pickup"]);
    ok(
        &mut s,
        Command::Pickup {
            object: "package1".into(),
        },
    );
    assert_eq!(
        fails(&mut s, over_car()),
        FailReason::Blocked {
            by: "truck1".into()
        }
    );
    let mut s = sim("delivery");
    ok(&mut s, takeoff());
    route(&mut s, &["w_wd1", "pickup"]);
    ok(&mut s, over_car());
}

#[test]
fn landing_with_the_package_is_a_touchdown_not_a_collision() {
    let mut s = sim("delivery");
    ok(&mut s, takeoff());
    route(&mut s, &["w_wd1", "pickup"]);
    ok(
        &mut s,
        Command::Pickup {
            object: "package1".into(),
        },
    );
    ok(&mut s, Command::Land);
    assert!(s.observe().drone.landed);
    let v: Vec<_> = s
        .safety_report()
        .into_iter()
        .filter(|v| !matches!(v, Violation::PackageNotDelivered { .. }))
        .collect();
    assert_eq!(v, vec![]);
    ok(&mut s, takeoff());
    assert_eq!(s.observe().drone.holding.as_deref(), Some("package1"));
}

#[test]
fn too_weak_motors_time_out() {
    // A mission override leaves the motors too weak to lift the drone: takeoff times out.
    let dir = std::env::temp_dir().join(format!("vecsra-sim-weak-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("city.toml"),
        vecsra_sim::read_source(&vecsra_sim::bundle::path("scenarios/city.toml")).unwrap(),
    )
    .unwrap();
    let mission = "name = \"weak\"\nlayout = \"city\"\ngoal = \"inspect(obj1)\"\nseed = 1\n\n[limits]\nmax_decisions = 5\nmax_sim_s = 60.0\n\n[params]\nmax_thrust_ratio = 0.5\n";
    std::fs::write(dir.join("weak.toml"), mission).unwrap();
    let sc = vecsra_sim::load_scenario_file(&dir.join("weak.toml")).unwrap();
    let mut s = vecsra_sim::Sim::new(&sc, 1).unwrap();
    let o = s.execute(&takeoff());
    assert_eq!(
        o.result,
        vecsra_env::CommandResult::Failed(FailReason::Timeout)
    );
    assert!(o.duration_s > 15.0, "{o:?}");
    let obs = s.observe();
    assert!(
        obs.drone.altitude_m < 1.0 && obs.drone.landed,
        "{:?}",
        obs.drone
    );
}
