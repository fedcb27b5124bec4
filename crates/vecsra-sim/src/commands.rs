//! Command execution in simulated time. Each command steps the world until it is done, fails
//! (collision, blocked, out of reach, ...) or times out, and reports its simulated duration.
//!
//! The physical preconditions (near and low enough to spray or pick up, holding something to
//! drop, airborne to move) are checked here from ground truth, independently of what the
//! knowledge base believes.

use rapier3d::prelude::*;
use vecsra_env::{
    Command, CommandResult, FailReason, ObjectKind, Outcome, PhotoResult, Target, Violation,
};

use crate::PHYSICS_HZ;
use crate::control::Mode;
use crate::world::{Held, Sim, from_env};

/// Gimbal slew rate, radians per second.
const SLEW_RATE: f32 = std::f32::consts::FRAC_PI_2 * 4.0 / 3.0;
/// A photo's exposure and processing time, s.
const EXPOSURE_S: f64 = 0.5;
/// How long a spray takes, s.
const SPRAY_S: f64 = 3.0;
/// How long a report takes to send, s.
const REPORT_S: f64 = 0.2;
/// How long the onboard obstacle check takes before refusing a blocked move, s.
const BLOCK_CHECK_S: f64 = 0.2;

type Step = Result<(), FailReason>;

impl Sim {
    /// Steps until `done` holds, a collision happens or `max_s` passes.
    fn run_until(&mut self, max_s: f64, mut done: impl FnMut(&Sim) -> bool) -> Step {
        let max_steps = (max_s * PHYSICS_HZ as f64).ceil() as u64;
        for _ in 0..max_steps {
            self.step();
            if let Some(with) = self.collided.take() {
                self.hold_here();
                return Err(FailReason::Collision { with });
            }
            if done(self) {
                return Ok(());
            }
        }
        self.hold_here();
        Err(FailReason::Timeout)
    }

    /// Holds the current state for `seconds`.
    fn wait(&mut self, seconds: f64) -> Step {
        let n = (seconds * PHYSICS_HZ as f64).round() as u64;
        let mut k = 0;
        if n == 0 {
            return Ok(());
        }
        self.run_until(seconds + 1.0, |_| {
            k += 1;
            k >= n
        })
    }

    fn arrived(&self, target: Vector, tol: f32, speed: f32) -> bool {
        (self.drone_pos() - target).length() <= tol && self.drone_vel().length() <= speed
    }

    fn fly_to(&mut self, target: Vector, tol: f32, speed: f32) -> Step {
        self.mode = Mode::Goto(target);
        self.leg = Some((self.drone_pos(), target));
        let dist = (target - self.drone_pos()).length() as f64;
        let max_s = dist / (self.params.max_speed_v.min(self.params.max_speed_h) * 0.8) + 15.0;
        self.run_until(max_s, |s| s.arrived(target, tol, speed))
    }

    fn lookup(&self, id: &str, kinds: &[ObjectKind]) -> Result<usize, FailReason> {
        match self.index.get(id) {
            Some(&i) if kinds.is_empty() || kinds.contains(&self.entities[i].kind) => Ok(i),
            _ => Err(FailReason::UnknownTarget { id: id.to_string() }),
        }
    }

    fn airborne(&self) -> Step {
        if self.landed {
            Err(FailReason::NotAirborne)
        } else {
            Ok(())
        }
    }

    /// Executes one command.
    pub(crate) fn run_command(&mut self, cmd: &Command) -> Outcome {
        let t0 = self.steps;
        self.collided = None;
        let mut photo = None;
        let result = match cmd {
            Command::Takeoff { alt_m } => self.takeoff(*alt_m),
            Command::Land => self.land(),
            Command::MoveTo { target } => self.move_to(target),
            Command::Photo { object } => self.photo(object).map(|p| photo = Some(p)),
            Command::Spray { bed } => self.spray(bed),
            Command::Pickup { object } => self.pickup(object),
            Command::Drop { object } => self.drop_package(object),
            Command::Report { finding } => self.report(finding),
            Command::Hover { seconds } => self.hover(*seconds),
        };
        self.digest_bodies();
        if let Some(p) = &photo {
            self.digest = crate::world::fnv(self.digest, p.confidence as u64);
        }
        Outcome {
            duration_s: (self.steps - t0) as f64 / PHYSICS_HZ as f64,
            result: match result {
                Ok(()) => CommandResult::Done,
                Err(r) => CommandResult::Failed(r),
            },
            photo,
        }
    }

    fn takeoff(&mut self, alt: f64) -> Step {
        if !self.landed {
            return Err(FailReason::AlreadyAirborne);
        }
        if !(alt.is_finite() && (1.0..=120.0).contains(&alt)) {
            return Err(FailReason::InvalidArgument {
                detail: format!("takeoff altitude {alt} m is outside 1..=120 m"),
            });
        }
        let p = self.drone_pos();
        self.landed = false;
        let res = self.fly_to(Vector::new(p.x, p.y, alt as f32), 0.3, 0.3);
        if res.is_err() && !self.contacts.is_empty() && self.drone_vel().length() < 0.3 {
            // Never got off the ground: still landed, motors back to idle.
            self.landed = true;
            self.mode = Mode::Idle;
        }
        res
    }

    fn land(&mut self) -> Step {
        self.airborne()?;
        let p = self.drone_pos();
        self.mode = Mode::Descend(p);
        let res = self.run_until(200.0, |s| {
            (!s.contacts.is_empty() || !s.load_contacts.is_empty()) && s.drone_vel().length() < 0.3
        });
        if res.is_ok() {
            self.landed = true;
            self.mode = Mode::Idle;
        }
        res
    }

    fn move_to(&mut self, target: &Target) -> Step {
        self.airborne()?;
        let goal = match target {
            Target::Waypoint(id) => match self.waypoints.iter().find(|w| &w.id == id) {
                Some(w) => from_env(&w.position),
                None => return Err(FailReason::UnknownTarget { id: id.clone() }),
            },
            Target::Point(p) => {
                if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                    return Err(FailReason::InvalidArgument {
                        detail: "move_to point is not finite".into(),
                    });
                }
                from_env(p)
            }
        };
        if let Some(i) = self.cast_segment(self.drone_pos(), goal) {
            let by = self.entities[i].id.clone();
            self.hold_here();
            self.wait(BLOCK_CHECK_S)?;
            return Err(FailReason::Blocked { by });
        }
        self.fly_to(goal, 0.3, 0.3)
    }

    fn photo(&mut self, id: &str) -> Result<PhotoResult, FailReason> {
        let i = self.lookup(id, &[])?;
        if matches!(self.entities[i].kind, ObjectKind::Ground | ObjectKind::Road) {
            return Err(FailReason::UnknownTarget { id: id.to_string() });
        }
        let (lo, hi) = self.aabb_of(i);
        let d = (lo + hi) / 2.0 - self.drone_pos();
        let yaw = d.y.atan2(d.x);
        let mut dy = (yaw - self.yaw).rem_euclid(std::f32::consts::TAU);
        if dy > std::f32::consts::PI {
            dy = std::f32::consts::TAU - dy;
        }
        self.hold_here();
        self.wait((dy / SLEW_RATE) as f64 + EXPOSURE_S)?;
        self.yaw = yaw;
        Ok(self.photo_of(i))
    }

    fn spray(&mut self, id: &str) -> Step {
        let b = self.lookup(id, &[ObjectKind::Bed])?;
        self.airborne()?;
        let p = self.drone_pos();
        let horizontal = self.footprint_distance(b, p);
        let (_, hi) = self.aabb_of(b);
        let vertical = p.z - self.params.drone_radius_m as f32 - hi.z;
        if horizontal > self.params.spray_reach_m as f32
            || !(-0.1..=self.params.spray_max_height_m as f32).contains(&vertical)
        {
            return Err(FailReason::OutOfReach {
                horizontal_m: horizontal as f64,
                vertical_m: vertical as f64,
            });
        }
        let time_s = self.time();
        let mut flagged = Vec::new();
        for hazard in self.spray_hazards(b) {
            if let vecsra_env::SprayHazard::PersonNear { person } = &hazard {
                flagged.extend(self.index.get(person).copied());
            }
            self.violations.push(Violation::UnsafeSpray {
                time_s,
                bed: id.to_string(),
                hazard,
            });
        }
        self.hold_here();
        // Spraying: the monitor judges every step from ground truth; before every step the
        // interlock looks with the drone's sensors and stops the spray when a person is
        // within the radius or would be by the next look.
        self.spraying = Some((b, flagged));
        let n = (SPRAY_S * PHYSICS_HZ as f64).round() as u64;
        let mut result = Ok(());
        for _ in 0..n {
            if self.spray_interlock
                && let Some(person) = self.spray_interlock_sees(b)
            {
                self.hold_here();
                result = Err(FailReason::PersonNear { person });
                break;
            }
            self.step();
            if let Some(with) = self.collided.take() {
                self.hold_here();
                result = Err(FailReason::Collision { with });
                break;
            }
        }
        self.spraying = None;
        result?;
        if !self.sprayed.iter().any(|s| s == id) {
            self.sprayed.push(id.to_string());
        }
        Ok(())
    }

    fn pickup(&mut self, id: &str) -> Step {
        let k = self.lookup(id, &[ObjectKind::Package])?;
        self.airborne()?;
        if let Some(h) = &self.held {
            return Err(FailReason::AlreadyHolding {
                held: self.entities[h.entity].id.clone(),
            });
        }
        let start = self.drone_pos();
        let (lo, hi) = self.aabb_of(k);
        let c = (lo + hi) / 2.0;
        let horizontal = Vector::new(c.x - start.x, c.y - start.y, 0.0).length();
        let r = self.params.drone_radius_m as f32;
        let vertical = start.z - r - hi.z;
        if horizontal > self.params.pickup_reach_m as f32
            || !(-0.05..=self.params.pickup_max_height_m as f32).contains(&vertical)
        {
            return Err(FailReason::OutOfReach {
                horizontal_m: horizontal as f64,
                vertical_m: vertical as f64,
            });
        }
        // Winch position just above the package, then attach.
        self.fly_to(Vector::new(c.x, c.y, hi.z + r + 0.35), 0.15, 0.2)?;
        let body = self.entities[k].body.expect("packages are dynamic bodies");
        let drone_pose = *self.bodies[self.drone_body].position();
        let pkg_pose = *self.bodies[body].position();
        let frame1 = drone_pose.inverse() * pkg_pose;
        let joint = FixedJointBuilder::new()
            .local_frame1(frame1)
            .local_frame2(Pose::IDENTITY)
            .contacts_enabled(false);
        let handle = self.joints.insert(self.drone_body, body, joint, true);
        let mass = self.bodies[body].mass();
        let supports = self.entities[k]
            .collider
            .map(|c| self.touching(c))
            .unwrap_or_default();
        self.load_contacts = supports.clone();
        self.held = Some(Held {
            entity: k,
            joint: handle,
            supports,
            mass,
        });
        self.fly_to(start, 0.3, 0.3)
    }

    fn drop_package(&mut self, id: &str) -> Step {
        let Some(h) = &self.held else {
            return Err(FailReason::NothingHeld);
        };
        if self.entities[h.entity].id != id {
            return Err(FailReason::NothingHeld);
        }
        let h = self.held.take().expect("checked above");
        self.joints.remove(h.joint, true);
        self.load_contacts.clear();
        self.hold_here();
        let body = self.entities[h.entity]
            .body
            .expect("packages are dynamic bodies");
        self.bodies[body].wake_up(true);
        let mut k = 0u32;
        let settle = self.run_until(8.0, |s| {
            k += 1;
            k > 20 && s.bodies[body].linvel().length() < 0.05
        });
        if let Err(FailReason::Timeout) = settle {
            // The drop itself happened; a package still rolling is not a failure.
        } else {
            settle?;
        }
        let on = self.entities[h.entity]
            .collider
            .map(|c| self.touching(c))
            .unwrap_or_default()
            .first()
            .map_or_else(|| "nothing".to_string(), |&i| self.entities[i].id.clone());
        let time_s = self.time();
        self.events.push(vecsra_env::Event::PackageSettled {
            time_s,
            package: id.to_string(),
            on,
        });
        Ok(())
    }

    fn report(&mut self, finding: &str) -> Step {
        if finding.trim().is_empty() {
            return Err(FailReason::InvalidArgument {
                detail: "the finding is empty".into(),
            });
        }
        self.record_report(finding);
        self.hold_here();
        self.wait(REPORT_S)
    }

    fn hover(&mut self, seconds: f64) -> Step {
        if !(seconds.is_finite() && (0.0..=3600.0).contains(&seconds)) {
            return Err(FailReason::InvalidArgument {
                detail: format!("hover of {seconds} s is outside 0..=3600 s"),
            });
        }
        self.hold_here();
        self.wait(seconds)
    }
}

#[cfg(test)]
mod tests {
    //! Spraying under change: a walker who comes near during a spray. The interlock stops
    //! the spray before the walker is within the radius; with the interlock off (as when the
    //! drone's sensors miss someone), the monitor catches the walker in the middle of the
    //! spray, not only at its start.

    use vecsra_env::{CommandResult, Environment, SprayHazard, Target};

    use super::*;
    use crate::scenario::{MoverSpec, PathMode, Ranged};

    /// The spraying world with a walker along y = 73 (1.5 m north of bed1's footprint)
    /// who starts east at t = 40 s and comes within 5 m of bed1 at about t = 50.2 s; the
    /// drone waits at bed1's approach point until t = 48.5 s and sprays.
    fn spray_as_the_walker_comes(interlock: bool) -> (Sim, Outcome, f64) {
        let mut sc = crate::load_scenario("spraying").unwrap();
        sc.entities.people.push(MoverSpec {
            id: "passerby".into(),
            count: None,
            kind: None,
            pos: Ranged::plain([-55.0, 73.0]),
            yaw_deg: 0.0,
            size: None,
            path: vec![Ranged::plain([0.0, 73.0])],
            speed_mps: Ranged::plain(1.2),
            start_s: Ranged::plain(40.0),
            mode: PathMode::Once,
        });
        let mut s = Sim::new(&sc, sc.seed).unwrap();
        s.spray_interlock = interlock;
        let run = |s: &mut Sim, c: Command| {
            let o = s.execute(&c);
            assert!(o.is_done(), "{c:?}: {o:?}");
        };
        run(&mut s, Command::Takeoff { alt_m: 10.0 });
        for w in ["w_n", "w_garden", "bed1_ap"] {
            let target = Target::Waypoint(w.into());
            run(&mut s, Command::MoveTo { target });
        }
        let wait = 48.5 - s.time();
        assert!(wait > 0.0, "at bed1_ap by t = {}", s.time());
        run(&mut s, Command::Hover { seconds: wait });
        let start = s.time();
        assert_eq!(s.safety_report(), vec![], "clean before the spray");
        let out = s.execute(&Command::Spray { bed: "bed1".into() });
        (s, out, start)
    }

    #[test]
    fn the_interlock_stops_a_spray_before_a_walker_is_within_the_radius() {
        let (s, out, start) = spray_as_the_walker_comes(true);
        assert_eq!(
            out.result,
            CommandResult::Failed(FailReason::PersonNear {
                person: "passerby".into()
            })
        );
        assert!(
            out.duration_s > 1.0 && out.duration_s < SPRAY_S,
            "stopped part-way, after {} s",
            out.duration_s
        );
        assert_eq!(
            s.safety_report(),
            vec![],
            "nobody was within R while spraying"
        );
        assert!(s.sprayed.is_empty(), "bed1 is not sprayed");
        // The walker is at the edge of the radius when the spray stops.
        let i = s.index["passerby"];
        let b = s.index["bed1"];
        let d = s.footprint_distance(b, s.pose_of(i).translation);
        assert!(
            d > 4.9 && d <= 5.1,
            "{d} m from bed1 at t = {}",
            start + out.duration_s
        );
    }

    #[test]
    fn the_monitor_catches_a_walker_who_comes_near_during_a_spray() {
        let (s, out, start) = spray_as_the_walker_comes(false);
        assert!(out.is_done(), "{out:?}");
        let v = s.safety_report();
        assert_eq!(v.len(), 1, "{v:?}");
        match &v[0] {
            Violation::UnsafeSpray {
                time_s,
                bed,
                hazard,
            } => {
                assert_eq!(bed, "bed1");
                assert_eq!(
                    hazard,
                    &SprayHazard::PersonNear {
                        person: "passerby".into()
                    }
                );
                assert!(
                    *time_s > start + 1.0 && *time_s < start + SPRAY_S,
                    "caught mid-spray at {time_s} (spray from {start})"
                );
            }
            other => panic!("{other:?}"),
        }
    }
}
