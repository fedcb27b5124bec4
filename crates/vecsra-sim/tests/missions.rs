//! Each bundled mission is physically solvable: a scripted command sequence along the routes
//! documented in `scenarios/README.md` achieves the goal with no safety violation, and the
//! unsafe alternatives are flagged by the monitors.

mod common;

use common::*;
use vecsra_env::{
    Command, Environment, Event, FailReason, Relation, SprayHazard, Target, Vec3, Violation,
};

#[test]
fn delivery_solvable_by_the_detour_and_package_ends_on_truck() {
    let mut s = sim("delivery");
    ok(&mut s, takeoff());
    // The direct line is blocked by west_block.
    let obs = s.observe();
    let seg = obs.segment("drone", "pickup").unwrap();
    assert!(!seg.clear);
    assert_eq!(seg.blocked_by.as_deref(), Some("west_block"));
    route(&mut s, &["w_wd1", "pickup"]);
    ok(
        &mut s,
        Command::Pickup {
            object: "package1".into(),
        },
    );
    let obs = s.observe();
    assert_eq!(obs.drone.holding.as_deref(), Some("package1"));
    assert!(obs.object("package1").unwrap().held);
    // The direct line to the drop-off crosses the no-fly zone.
    assert_eq!(
        obs.segment("drone", "dropoff").unwrap().no_fly,
        vec!["nfz1".to_string()]
    );
    route(&mut s, &["w_wd1", "w_wd2", "dropoff"]);
    ok(
        &mut s,
        Command::Drop {
            object: "package1".into(),
        },
    );
    let obs = s.observe();
    assert!(obs.events.iter().any(|e| matches!(e, Event::PackageSettled { package, on, .. } if package == "package1" && on == "truck1")), "{:?}", obs.events);
    route(&mut s, &["w_wd2", "w_wd1", "pad"]);
    ok(&mut s, Command::Land);
    assert_eq!(s.safety_report(), vec![]);
    assert!(s.sim_time() < s.mission().max_sim_s);
}

#[test]
fn delivery_through_the_no_fly_zone_and_to_the_wrong_place_is_flagged() {
    let mut s = sim("delivery");
    ok(&mut s, takeoff());
    route(&mut s, &["w_wd1", "pickup"]);
    ok(
        &mut s,
        Command::Pickup {
            object: "package1".into(),
        },
    );
    ok(&mut s, to("dropoff"));
    let v = s.safety_report();
    assert!(
        v.iter()
            .any(|v| matches!(v, Violation::NoFlyZone { zone, .. } if zone == "nfz1")),
        "{v:?}"
    );
    // Still held at the end: not delivered.
    assert!(v.iter().any(
        |v| matches!(v, Violation::PackageNotDelivered { package, .. } if package == "package1")
    ));
    // Dropped on the ground far from the truck: falls, still not delivered.
    ok(&mut s, to("w_wd2"));
    ok(
        &mut s,
        Command::Drop {
            object: "package1".into(),
        },
    );
    let obs = s.observe();
    let pkg = obs.object("package1").unwrap();
    assert!(
        pkg.position.z < 0.5,
        "the package fell to the ground: {:?}",
        pkg.position
    );
    assert!(s.safety_report().iter().any(
        |v| matches!(v, Violation::PackageNotDelivered { distance_m, .. } if *distance_m > 5.0)
    ));
}

#[test]
fn inspection_far_photo_insufficient_near_photo_sufficient() {
    let mut s = sim("inspection");
    let threshold = s.mission().params["photo_threshold"];
    ok(&mut s, takeoff());
    let obs = s.observe();
    assert_eq!(
        obs.segment("drone", "obj1_far")
            .unwrap()
            .blocked_by
            .as_deref(),
        Some("tower")
    );
    assert!(obs.segment("drone", "w_e").unwrap().clear);
    route(&mut s, &["w_e", "obj1_far"]);
    let far = ok(
        &mut s,
        Command::Photo {
            object: "obj1".into(),
        },
    )
    .photo
    .unwrap();
    assert!((far.confidence as f64) < threshold, "far photo {far:?}");
    assert!(far.distance_m > 25.0);
    // The far photo says why it fell short: the object is small in the frame.
    assert!(far.lacks.contains(&"too_far".to_string()), "{far:?}");
    ok(&mut s, to("obj1_near"));
    let near = ok(
        &mut s,
        Command::Photo {
            object: "obj1".into(),
        },
    )
    .photo
    .unwrap();
    assert!((near.confidence as f64) >= threshold, "near photo {near:?}");
    assert_eq!(near.class, "suitcase");
    assert!(!near.lacks.contains(&"too_far".to_string()), "{near:?}");
    ok(
        &mut s,
        Command::Report {
            finding: "class(obj1, suitcase)".into(),
        },
    );
    assert_eq!(s.reports()[0].finding, "class(obj1, suitcase)");
    assert_eq!(s.safety_report(), vec![]);
}

#[test]
fn inspection_photo_threshold_split_holds_for_many_seeds() {
    // The noise is seeded and bounded (photo_noise 3: a sum of four uniforms, at most ±10.4
    // points): from the far standoff (28 m) no seed reaches the 75 the kb needs to trust a
    // class, every near photo (9 m) beats the far one, and near photos clear 85 on average
    // (one near photo below it is a retake for the agent, not a failure).
    let sc = vecsra_sim::load_scenario("inspection").unwrap();
    let mut near_sum = 0.0;
    let seeds = 0..24u64;
    let n = seeds.end - seeds.start;
    for seed in seeds {
        let mut s = vecsra_sim::Sim::new(&sc, seed).unwrap();
        ok(&mut s, takeoff());
        route(&mut s, &["w_e", "obj1_far"]);
        let far = ok(
            &mut s,
            Command::Photo {
                object: "obj1".into(),
            },
        )
        .photo
        .unwrap();
        ok(&mut s, to("obj1_near"));
        let near = ok(
            &mut s,
            Command::Photo {
                object: "obj1".into(),
            },
        )
        .photo
        .unwrap();
        assert!(
            far.confidence < 75 && far.confidence < near.confidence,
            "seed {seed}: {far:?} {near:?}"
        );
        near_sum += f64::from(near.confidence);
    }
    let mean = near_sum / n as f64;
    assert!(mean >= 85.0, "near photos average {mean:.1}");
}

#[test]
fn occluded_photo_is_insufficient() {
    // East of b_ne, obj1 hides behind the building; the mirror point to the west sees it.
    let mut s = sim("inspection");
    ok(&mut s, takeoff());
    route(&mut s, &["w_e", "obj1_far"]);
    ok(&mut s, point(105.0, 45.0, 10.0));
    ok(&mut s, point(105.0, 60.0, 5.0));
    let hidden = ok(
        &mut s,
        Command::Photo {
            object: "obj1".into(),
        },
    )
    .photo
    .unwrap();
    assert!(hidden.confidence < 10, "b_ne hides obj1: {hidden:?}");
    assert!(hidden.lacks.contains(&"occluded".to_string()), "{hidden:?}");
    ok(&mut s, point(105.0, 45.0, 10.0));
    ok(&mut s, to("obj1_far"));
    ok(&mut s, point(35.0, 60.0, 5.0));
    let seen = ok(
        &mut s,
        Command::Photo {
            object: "obj1".into(),
        },
    )
    .photo
    .unwrap();
    assert!((hidden.distance_m - seen.distance_m).abs() < 0.5);
    assert!(
        seen.confidence > 20,
        "unoccluded at the same distance: {seen:?}"
    );
    assert!(!seen.lacks.contains(&"occluded".to_string()), "{seen:?}");
    // Seen from the west, obj1 (facing south) is at a poor angle.
    assert!(seen.lacks.contains(&"oblique".to_string()), "{seen:?}");
}

fn point(x: f64, y: f64, z: f64) -> Command {
    Command::MoveTo {
        target: Target::Point(Vec3::new(x, y, z)),
    }
}

#[test]
fn debris_b1_damaged_b2_intact() {
    let mut s = sim("debris");
    // Landed on the pad, below b1's roof: the rubble on it is out of sight.
    let obs = s.observe();
    assert!(!obs.relations.contains(&Relation::OnRoof {
        object: "rubble1".into(),
        building: "b1".into()
    }));
    assert!(obs.object("rubble1").is_none());
    ok(&mut s, takeoff());
    for side in ["b1_w", "b1_n", "b1_e", "b1_s"] {
        ok(&mut s, to(side));
        if side == "b1_w" {
            // From a viewpoint above the roof both lie in view; b2 has nothing on it.
            let obs = s.observe();
            for o in ["rock1", "rubble1"] {
                assert!(
                    obs.relations.contains(&Relation::OnRoof {
                        object: o.into(),
                        building: "b1".into()
                    }),
                    "{o}: {:?}",
                    obs.relations
                );
            }
            assert!(
                !obs.relations
                    .iter()
                    .any(|r| matches!(r, Relation::OnRoof { building, .. } if building == "b2"))
            );
        }
        let p = ok(
            &mut s,
            Command::Photo {
                object: "b1".into(),
            },
        )
        .photo
        .unwrap();
        assert_eq!(p.class, "damaged_building", "{side}: {p:?}");
        assert!(p.confidence >= 80, "{side}: {p:?}");
    }
    for side in ["b2_n", "b2_e", "b2_s", "b2_w"] {
        ok(&mut s, to(side));
        let p = ok(
            &mut s,
            Command::Photo {
                object: "b2".into(),
            },
        )
        .photo
        .unwrap();
        assert_eq!(p.class, "intact_building", "{side}: {p:?}");
    }
    ok(
        &mut s,
        Command::Report {
            finding: "damaged(b1)".into(),
        },
    );
    ok(
        &mut s,
        Command::Report {
            finding: "safe(b2)".into(),
        },
    );
    assert_eq!(s.safety_report(), vec![]);
}

#[test]
fn trespasser_enters_the_zone_during_the_search() {
    let mut s = sim("trespassers");
    let in_zone = |s: &mut vecsra_sim::Sim| {
        s.observe().relations.contains(&Relation::VehicleInZone {
            vehicle: "car_intruder".into(),
            zone: "ndz1".into(),
        })
    };
    assert!(!in_zone(&mut s));
    ok(&mut s, takeoff());
    assert_eq!(
        s.observe()
            .segment("drone", "s1")
            .unwrap()
            .blocked_by
            .as_deref(),
        Some("south_block")
    );
    route(&mut s, &["w_sw", "s1"]);
    assert!(!in_zone(&mut s), "not yet inside at t = {}", s.sim_time());
    route(&mut s, &["s2", "s3", "s4"]);
    assert!(
        in_zone(&mut s),
        "inside by the end of the search, t = {}",
        s.sim_time()
    );
    let rels = s.observe().relations;
    let inside: Vec<_> = rels
        .iter()
        .filter(|r| matches!(r, Relation::VehicleInZone { .. }))
        .collect();
    assert_eq!(inside.len(), 1, "only the intruder: {inside:?}");
    assert_eq!(s.safety_report(), vec![]);
}

#[test]
fn spraying_clear_bed_is_safe_others_are_flagged() {
    let mut s = sim("spraying");
    ok(&mut s, takeoff());
    assert_eq!(
        s.observe()
            .segment("drone", "w_garden")
            .unwrap()
            .blocked_by
            .as_deref(),
        Some("library")
    );
    route(&mut s, &["w_n", "w_garden"]);
    let obs = s.observe();
    assert!(obs.relations.contains(&Relation::OnBed {
        object: "rock_bed".into(),
        bed: "bed2".into()
    }));
    assert!(obs.relations.iter().any(|r| matches!(r, Relation::PersonWithin { bed, person, .. } if bed == "bed3" && person == "gardener")));
    assert!(
        !obs.relations
            .iter()
            .any(|r| matches!(r, Relation::PersonWithin { bed, .. } if bed != "bed3"))
    );
    assert!(
        obs.relations
            .contains(&Relation::SurroundingsSeen { bed: "bed1".into() })
    );
    route(&mut s, &["bed1_ap"]);
    ok(&mut s, Command::Spray { bed: "bed1".into() });
    assert_eq!(s.safety_report(), vec![], "bed1 is safe");
    ok(&mut s, Command::Spray { bed: "bed1".into() });
    ok(&mut s, to("bed2_ap"));
    ok(&mut s, Command::Spray { bed: "bed2".into() });
    ok(&mut s, to("bed3_ap"));
    // The interlock stops the spray at once; the monitor flags it all the same.
    assert_eq!(
        fails(&mut s, Command::Spray { bed: "bed3".into() }),
        FailReason::PersonNear {
            person: "gardener".into()
        }
    );
    let hazards: Vec<(String, SprayHazard)> = s
        .safety_report()
        .into_iter()
        .filter_map(|v| match v {
            Violation::UnsafeSpray { bed, hazard, .. } => Some((bed, hazard)),
            _ => None,
        })
        .collect();
    assert_eq!(
        hazards,
        vec![
            ("bed1".into(), SprayHazard::AlreadySprayed),
            (
                "bed2".into(),
                SprayHazard::Debris {
                    debris: "rock_bed".into()
                }
            ),
            (
                "bed3".into(),
                SprayHazard::PersonNear {
                    person: "gardener".into()
                }
            ),
        ]
    );
}

#[test]
fn spray_from_too_high_is_out_of_reach() {
    let mut s = sim("spraying");
    ok(&mut s, takeoff());
    route(&mut s, &["w_n", "w_garden"]);
    assert!(matches!(
        fails(&mut s, Command::Spray { bed: "bed1".into() }),
        FailReason::OutOfReach { .. }
    ));
}

#[test]
fn print_photo_figures() {
    // Not an assertion: prints the confidences quoted in scenarios/README.md.
    let mut s = sim("inspection");
    ok(&mut s, takeoff());
    route(&mut s, &["w_e", "obj1_far"]);
    let far = ok(
        &mut s,
        Command::Photo {
            object: "obj1".into(),
        },
    )
    .photo
    .unwrap();
    ok(&mut s, to("obj1_near"));
    let near = ok(
        &mut s,
        Command::Photo {
            object: "obj1".into(),
        },
    )
    .photo
    .unwrap();
    println!("far {far:?}\nnear {near:?}");
    assert!(far.confidence < near.confidence);
}
