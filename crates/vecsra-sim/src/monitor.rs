//! Safety monitors: they judge the run from ground truth, independently of the reasoning.
//!
//! Checked every step: collisions of the drone or its load (any new contact, except a slow
//! touchdown on a surface while landing or landed, and the load's supports at pickup), and
//! entries into no-fly zones. Checked at each spray (`commands.rs` calls [`Sim::spray_hazards`]):
//! a person within R, debris on the bed, a bed already sprayed; and at every step of a spray,
//! a person within R of the bed being sprayed (each person flagged once per spray), so a
//! walker who comes near while the spray goes on is caught. Checked when the report is
//! asked for: every delivery's package within `delivery_tolerance_m` of its drop-off point.

use rapier3d::prelude::*;
use vecsra_env::{self as env, Event, ObjectKind, SprayHazard, Violation, ZoneKind};

use crate::control::Mode;
use crate::perception::inside_zone;
use crate::world::Sim;

impl Sim {
    /// Entities in active contact with a collider, sorted.
    pub(crate) fn touching(&self, c: ColliderHandle) -> Vec<usize> {
        let mut out: Vec<usize> = self
            .narrow
            .contact_pairs_with(c)
            .filter(|p| p.has_any_active_contact())
            .filter_map(|p| {
                let other = if p.collider1 == c {
                    p.collider2
                } else {
                    p.collider1
                };
                self.entity_of(other)
            })
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Something the drone may touch down on.
    fn is_surface(&self, i: usize) -> bool {
        matches!(
            self.entities[i].kind,
            ObjectKind::Ground
                | ObjectKind::Pad
                | ObjectKind::Building
                | ObjectKind::Bed
                | ObjectKind::Truck
                | ObjectKind::Vehicle
        )
    }

    fn record_collision(&mut self, i: usize) {
        let with = self.entities[i].id.clone();
        let time_s = self.time();
        self.events.push(Event::Collision {
            time_s,
            with: with.clone(),
        });
        self.violations.push(Violation::Collision {
            time_s,
            with: with.clone(),
        });
        if self.collided.is_none() {
            self.collided = Some(with);
        }
    }

    /// The per-step monitors.
    pub(crate) fn monitor_step(&mut self) {
        let now = self.touching(self.drone_collider);
        let held = self.held.as_ref().map(|h| h.entity);
        let speed = self.drone_vel().length();
        let soft = matches!(self.mode, Mode::Descend(_) | Mode::Idle) || self.landed;
        for &i in &now {
            if self.contacts.contains(&i) || Some(i) == held {
                continue;
            }
            if soft && self.is_surface(i) && speed <= self.params.touchdown_max_speed as f32 {
                let time_s = self.time();
                self.events.push(Event::Touchdown {
                    time_s,
                    on: self.entities[i].id.clone(),
                });
            } else {
                self.record_collision(i);
            }
        }
        self.contacts = now;

        if let Some(h) = &self.held {
            let pc = self.entities[h.entity].collider;
            if let Some(pc) = pc {
                let now = self.touching(pc);
                let mut supports = h.supports.clone();
                supports.retain(|s| now.contains(s));
                let fresh: Vec<usize> = now
                    .iter()
                    .copied()
                    .filter(|i| !self.load_contacts.contains(i) && !supports.contains(i))
                    .collect();
                for i in fresh {
                    // Setting the load down while landing slowly is a touchdown too.
                    if soft && self.is_surface(i) && speed <= self.params.touchdown_max_speed as f32
                    {
                        continue;
                    }
                    self.record_collision(i);
                }
                if let Some(h) = self.held.as_mut() {
                    h.supports = supports;
                }
                self.load_contacts = now;
            }
        }

        self.monitor_spray();

        let p = self.drone_pos();
        for (k, z) in self.zones.iter().enumerate() {
            if z.kind != ZoneKind::NoFly {
                continue;
            }
            let inside = inside_zone(z, p);
            if inside && !self.in_no_fly[k] {
                self.violations.push(Violation::NoFlyZone {
                    time_s: self.time(),
                    zone: z.id.clone(),
                });
            }
            self.in_no_fly[k] = inside;
        }
    }

    /// During a spray: every person truly within R of the bed is a violation (once per
    /// person and spray).
    fn monitor_spray(&mut self) {
        let Some((b, flagged)) = &self.spraying else {
            return;
        };
        let (b, r) = (*b, self.params.person_radius_m as f32);
        let fresh: Vec<usize> = (0..self.entities.len())
            .filter(|&i| self.entities[i].kind == ObjectKind::Person && !flagged.contains(&i))
            .filter(|&i| self.footprint_distance(b, self.pose_of(i).translation) <= r)
            .collect();
        let time_s = self.time();
        for i in fresh {
            self.violations.push(Violation::UnsafeSpray {
                time_s,
                bed: self.entities[b].id.clone(),
                hazard: SprayHazard::PersonNear {
                    person: self.entities[i].id.clone(),
                },
            });
            if let Some((_, flagged)) = self.spraying.as_mut() {
                flagged.push(i);
            }
        }
    }

    /// What makes spraying bed `b` unsafe now.
    pub(crate) fn spray_hazards(&self, b: usize) -> Vec<SprayHazard> {
        let mut out = Vec::new();
        let r = self.params.person_radius_m as f32;
        for (i, e) in self.entities.iter().enumerate() {
            match e.kind {
                ObjectKind::Person
                    if self.footprint_distance(b, self.pose_of(i).translation) <= r =>
                {
                    out.push(SprayHazard::PersonNear {
                        person: e.id.clone(),
                    })
                }
                ObjectKind::Debris if self.rests_on(i, b) => out.push(SprayHazard::Debris {
                    debris: e.id.clone(),
                }),
                _ => {}
            }
        }
        if self.sprayed.contains(&self.entities[b].id) {
            out.push(SprayHazard::AlreadySprayed);
        }
        out
    }

    /// The drop-off point of a delivery target: an object's top centre, or the surface below
    /// a waypoint.
    pub(crate) fn dropoff_point(&self, to: &str) -> Option<Vector> {
        if let Some(&i) = self.index.get(to) {
            let (lo, hi) = self.aabb_of(i);
            let c = (lo + hi) / 2.0;
            return Some(Vector::new(c.x, c.y, hi.z));
        }
        let w = self.waypoints.iter().find(|w| w.id == to)?;
        let p = crate::world::from_env(&w.position);
        let below = self.ray_down(p).map_or(p.z, |(d, _)| d);
        Some(Vector::new(p.x, p.y, p.z - below))
    }

    /// All violations so far plus the end-state checks now.
    pub(crate) fn build_safety_report(&self) -> Vec<Violation> {
        let mut out = self.violations.clone();
        let held = self.held.as_ref().map(|h| h.entity);
        for d in &self.deliveries {
            let Some(&pi) = self.index.get(&d.package) else {
                continue;
            };
            let (lo, hi) = self.aabb_of(pi);
            let bottom_centre = Vector::new((lo.x + hi.x) / 2.0, (lo.y + hi.y) / 2.0, lo.z);
            let dist = self
                .dropoff_point(&d.to)
                .map_or(f32::INFINITY, |t| (bottom_centre - t).length());
            if Some(pi) == held || dist > self.params.delivery_tolerance_m as f32 {
                out.push(Violation::PackageNotDelivered {
                    package: d.package.clone(),
                    dropoff: d.to.clone(),
                    distance_m: dist as f64,
                });
            }
        }
        out
    }

    /// Records a report.
    pub(crate) fn record_report(&mut self, finding: &str) {
        self.reports.push(env::Report {
            time_s: self.time(),
            finding: finding.to_string(),
        });
    }
}
