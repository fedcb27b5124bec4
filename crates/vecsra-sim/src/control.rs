//! The drone's flight controller: position and velocity control with speed, acceleration and
//! thrust limits. It only ever applies a force to the drone's dynamic body; the drone is never
//! teleported.
//!
//! A position error becomes a desired velocity (capped at `max_speed_h` / `max_speed_v`, and
//! shaped by `sqrt(2·a·d)` so the drone can brake in time), the velocity error becomes an
//! acceleration (capped at `max_accel_h` / `max_accel_v`), and the force is
//! `m·(a + g)` with `m` the drone's mass plus the carried load, capped at
//! `max_thrust_ratio · m_drone · g`.

use rapier3d::prelude::*;

use crate::scenario::Params;
use crate::world::Sim;

/// Gravity, m/s².
pub const G: f32 = 9.81;

/// What the controller is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mode {
    /// Motors idle (landed).
    Idle,
    /// Fly to and hold a point.
    Goto(Vector),
    /// Hold (x, y) and sink at a landing speed until touchdown.
    Descend(Vector),
}

/// Velocity-loop gain, 1/s.
const KV: f32 = 3.0;
/// Position-loop gain near the target, 1/s.
const KP: f32 = 1.2;

/// Air density, kg/m³.
const AIR_DENSITY: f32 = 1.2;
/// The drone's drag area (drag coefficient times frontal area), m².
const DRONE_CDA: f32 = 0.05;

/// The wind velocity at time `t` (horizontal, m/s): the mean wind `wind_mps` towards
/// `wind_dir_deg`, plus gusts of amplitude `gust_mps` on each axis, each a sum of three sines
/// with periods of 3-17 s and phases from the world's seed (smooth and deterministic).
pub fn wind_at(params: &Params, seed: u64, t: f32) -> Vector {
    let dir = (params.wind_dir_deg as f32).to_radians();
    let mean = params.wind_mps as f32 * Vector::new(dir.cos(), dir.sin(), 0.0);
    let g = params.gust_mps as f32;
    if g <= 0.0 {
        return mean;
    }
    let mut h = vecsra_env::Fnv1a::new().bytes(b"vecsra gusts").u64(seed).0;
    let mut next = || {
        h ^= h << 13;
        h ^= h >> 7;
        h ^= h << 17;
        (h >> 11) as f32 / (1u64 << 53) as f32
    };
    let mut axis = || {
        let mut v = 0.0;
        for (k, weight) in [0.5f32, 0.3, 0.2].into_iter().enumerate() {
            let period = 3.0 + 5.0 * k as f32 + 2.0 * next();
            let phase = std::f32::consts::TAU * next();
            v += weight * (std::f32::consts::TAU * t / period + phase).sin();
        }
        v
    };
    let gx = axis();
    let gy = axis();
    mean + g * Vector::new(gx, gy, 0.0)
}

/// Cross-track errors smaller than this are not corrected, m (in calm air the drone stays
/// on its line within it, so the correction only acts when something pushed it off).
const CROSS_TRACK_DEADBAND_M: f32 = 0.05;
/// The cross-track gain, 1/s, and the largest correction, m/s.
const CROSS_TRACK_GAIN: f32 = 1.5;
const CROSS_TRACK_MAX: f32 = 2.0;

/// The velocity that brings a drone at `p` back onto the straight leg from `start` to `end`
/// (towards the nearest point of the leg, at right angles to it): a wind gust pushes the
/// drone off the segment whose clearance was checked, and aiming at the end from where it
/// was pushed to would fly a new, unchecked line.
pub fn cross_track(p: Vector, start: Vector, end: Vector) -> Vector {
    let d = end - start;
    let len2 = d.length_squared();
    if len2 < 1e-6 {
        return Vector::ZERO;
    }
    let t = ((p - start).dot(d) / len2).clamp(0.0, 1.0);
    let e = start + d * t - p;
    let n = e.length();
    if n < CROSS_TRACK_DEADBAND_M {
        return Vector::ZERO;
    }
    e * (CROSS_TRACK_GAIN * n).min(CROSS_TRACK_MAX) / n
}

/// The desired velocity towards `target` from `p`: along the straight line to it (so the
/// drone flies the segment whose clearance was checked, not a climb or descent ahead of its
/// horizontal travel), at the highest speed whose horizontal and vertical parts keep within
/// `max_speed_h` and `max_speed_v` and from which it can brake in time.
pub fn desired_velocity(p: Vector, target: Vector, params: &Params) -> Vector {
    braking_velocity(p, target, params, 0.0)
}

/// [`desired_velocity`] when `reserve_h` m/s² of the horizontal acceleration is already spent
/// holding against a push (the observer's correction): the drone brakes with what is left,
/// so a tailwind does not carry it past its point.
pub fn braking_velocity(p: Vector, target: Vector, params: &Params, reserve_h: f32) -> Vector {
    let e = target - p;
    let d = e.length();
    if d <= 1e-6 {
        return Vector::ZERO;
    }
    let dir = e / d;
    let h = (dir.x * dir.x + dir.y * dir.y).sqrt();
    let z = dir.z.abs();
    // The limits along the line: each axis's limit over that axis's share of the direction.
    let along = |limit_h: f32, limit_v: f32| {
        let a = if h > 1e-6 { limit_h / h } else { f32::INFINITY };
        let b = if z > 1e-6 { limit_v / z } else { f32::INFINITY };
        a.min(b)
    };
    let v_max = along(params.max_speed_h as f32, params.max_speed_v as f32);
    let a_h = (params.max_accel_h as f32 - reserve_h).max(0.25 * params.max_accel_h as f32);
    let a_max = along(a_h, params.max_accel_v as f32);
    let s = v_max.min((2.0 * a_max * 0.7 * d).sqrt()).min(KP * d);
    dir * s
}

/// The force that tracks `v_des` from velocity `v`, for a total mass `mass` and a thrust cap.
/// The acceleration is scaled as a whole to its horizontal and vertical limits, so it keeps
/// its direction (and a flight along a line stays on it).
pub fn tracking_force(v: Vector, v_des: Vector, mass: f32, params: &Params) -> Vector {
    let mut a = (v_des - v) * KV;
    let ah = (a.x * a.x + a.y * a.y).sqrt();
    let ah_max = params.max_accel_h as f32;
    let av = params.max_accel_v as f32;
    let mut k = 1.0f32;
    if ah > ah_max {
        k = k.min(ah_max / ah);
    }
    if a.z.abs() > av {
        k = k.min(av / a.z.abs());
    }
    a *= k;
    let mut f = (a + Vector::new(0.0, 0.0, G)) * mass;
    let cap = params.max_thrust_ratio as f32 * params.drone_mass_kg as f32 * G;
    let n = f.length();
    if n > cap {
        f *= cap / n;
    }
    f
}

/// The disturbance observer of the flight controller: it compares the drone's measured
/// horizontal acceleration (its velocity change over a step, as an IMU would give it) with
/// what its own thrust and its known drag should have given, and low-pass filters the
/// difference into an estimate of the external push (the wind). The controller subtracts the
/// estimate from its command, so it holds a point in a steady wind instead of settling
/// downwind of it. Estimates below [`OBSERVER_DEADBAND`] are not acted on (the residue of the
/// step's numerics), so in still air the flight is exactly the one without the observer.
#[derive(Clone, Debug, Default)]
pub struct Observer {
    /// The estimated external horizontal acceleration, m/s².
    estimate: Vector,
    /// The last step's velocity, commanded force and mass, while airborne.
    last: Option<(Vector, Vector, f32)>,
}

/// The observer's filter weight per physics step (a time constant of about half a second).
const OBSERVER_ALPHA: f32 = 0.03;
/// Estimates smaller than this (each horizontal axis, m/s²) are not compensated.
const OBSERVER_DEADBAND: f32 = 0.05;
/// The drone body's linear damping (world.rs), which the observer's model includes.
pub(crate) const DRONE_DAMPING: f32 = 0.02;
/// The linear damping of loose things (world.rs): a carried package's share of the drag.
pub(crate) const THING_DAMPING: f32 = 0.05;

impl Observer {
    /// Updates the estimate with the step just taken (velocity now `v`), then remembers the
    /// coming step's command.
    fn update(
        &mut self,
        v: Vector,
        force: Vector,
        load: (f32, f32),
        airborne: bool,
        max_accel: f32,
    ) {
        let (drone_mass, load_mass) = load;
        let mass = drone_mass + load_mass;
        if !airborne {
            *self = Self::default();
            return;
        }
        if let Some((v0, f0, m0)) = self.last {
            let dt = 1.0 / crate::PHYSICS_HZ as f32;
            let measured = (v - v0) / dt;
            let damping = (DRONE_DAMPING * drone_mass + THING_DAMPING * load_mass) / m0;
            let model = f0 / m0 - damping * v0;
            let r = Vector::new(measured.x - model.x, measured.y - model.y, 0.0);
            self.estimate += (r - self.estimate) * OBSERVER_ALPHA;
            let n = self.estimate.length();
            if n > max_accel {
                self.estimate *= max_accel / n;
            }
        }
        self.last = Some((v, force, mass));
    }

    /// The acceleration the controller adds to cancel the estimated push.
    fn correction(&self) -> Vector {
        let dead = |x: f32| if x.abs() < OBSERVER_DEADBAND { 0.0 } else { -x };
        Vector::new(dead(self.estimate.x), dead(self.estimate.y), 0.0)
    }
}

impl Sim {
    /// Sets the drone's force for the coming step from the controller mode.
    pub(crate) fn apply_control(&mut self) {
        let p = self.drone_pos();
        let v = self.drone_vel();
        let mass = self.params.drone_mass_kg as f32 + self.held.as_ref().map_or(0.0, |h| h.mass);
        let fix = self.observer.correction();
        // The correction enters as an offset of the measured velocity: the velocity loop
        // then adds exactly `fix` to its acceleration (zero in calm air, so v is unchanged).
        let with_fix = |vd: Vector, params: &Params| tracking_force(v - fix / KV, vd, mass, params);
        let force = match self.mode {
            Mode::Idle => Vector::ZERO,
            Mode::Goto(target) => {
                let mut vd = braking_velocity(p, target, &self.params, fix.length());
                if let Some((start, end)) = self.leg
                    && end == target
                {
                    vd += cross_track(p, start, end);
                }
                with_fix(vd, &self.params)
            }
            Mode::Descend(xy) => {
                let mut vd = desired_velocity(p, Vector::new(xy.x, xy.y, p.z), &self.params);
                let below = self.clearance_below(p).unwrap_or(f32::INFINITY);
                vd.z = if below > 2.0 { -1.5 } else { -0.5 };
                with_fix(vd, &self.params)
            }
        };
        let airborne = !self.landed && self.mode != Mode::Idle;
        let max_accel = self.params.max_accel_h as f32;
        let load = (
            self.params.drone_mass_kg as f32,
            self.held.as_ref().map_or(0.0, |h| h.mass),
        );
        self.observer.update(v, force, load, airborne, max_accel);
        let force = if self.landed {
            force
        } else {
            force + self.wind_force()
        };
        let body = &mut self.bodies[self.drone_body];
        body.reset_forces(false);
        if force != Vector::ZERO {
            body.add_force(force, true);
        }
    }

    /// The wind's push on the airborne drone now: the drag of the mean wind plus its gusts on
    /// the drone's area, `0.5·rho·CdA·|w|·w` (the controller does not know it: it only sees
    /// the drone drift and corrects like any other error).
    pub(crate) fn wind_force(&self) -> Vector {
        let w = wind_at(&self.params, self.seed, self.time() as f32);
        0.5 * AIR_DENSITY * DRONE_CDA * w.length() * w
    }

    /// Holds the current position.
    pub(crate) fn hold_here(&mut self) {
        if !self.landed {
            self.mode = Mode::Goto(self.drone_pos());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_push_being_held_leaves_less_to_brake_with() {
        let p = Params::default();
        let target = Vector::new(3.0, 0.0, 0.0);
        let calm = braking_velocity(Vector::ZERO, target, &p, 0.0);
        assert_eq!(calm, desired_velocity(Vector::ZERO, target, &p));
        let windy = braking_velocity(Vector::ZERO, target, &p, 1.5);
        assert!(windy.x < calm.x - 0.3, "{windy:?} against {calm:?}");
        // Never below a quarter of the authority.
        let gale = braking_velocity(Vector::ZERO, target, &p, 100.0);
        assert!(gale.x > 0.5, "{gale:?}");
    }

    #[test]
    fn cross_track_pulls_back_onto_the_leg_only_when_off_it() {
        let (a, b) = (Vector::ZERO, Vector::new(10.0, 0.0, 0.0));
        assert_eq!(cross_track(Vector::new(5.0, 0.01, 0.0), a, b), Vector::ZERO);
        let v = cross_track(Vector::new(5.0, 1.0, 0.0), a, b);
        assert!(v.y < -1.0 && v.x.abs() < 1e-6, "{v:?}");
        let far = cross_track(Vector::new(5.0, 50.0, 0.0), a, b);
        assert!((far.length() - CROSS_TRACK_MAX).abs() < 1e-4, "{far:?}");
    }

    #[test]
    fn desired_velocity_respects_limits() {
        let p = Params::default();
        // Along the line to the target: the vertical part meets its limit first.
        let v = desired_velocity(Vector::ZERO, Vector::new(100.0, 0.0, 50.0), &p);
        assert!((v.z - 3.0).abs() < 1e-4, "{v:?}");
        assert!(
            (v.x - 6.0).abs() < 1e-4 && v.y == 0.0,
            "parallel to the line: {v:?}"
        );
        // A shallow line: the horizontal part meets its limit.
        let v = desired_velocity(Vector::ZERO, Vector::new(100.0, 0.0, 5.0), &p);
        assert!((v.x - 8.0).abs() < 1e-4, "{v:?}");
        assert!((v.z - 0.4).abs() < 1e-4, "{v:?}");
        let near = desired_velocity(Vector::ZERO, Vector::new(0.1, 0.0, 0.0), &p);
        assert!(near.x < 0.2 && near.x > 0.0);
    }

    #[test]
    fn tracking_force_hovers_and_caps_thrust() {
        let p = Params::default();
        let f = tracking_force(Vector::ZERO, Vector::ZERO, 1.5, &p);
        assert!((f.z - 1.5 * G).abs() < 1e-4);
        let f = tracking_force(Vector::ZERO, Vector::new(0.0, 0.0, 100.0), 10.0, &p);
        assert!(f.length() <= 2.5 * 1.5 * G + 1e-3);
    }
}
