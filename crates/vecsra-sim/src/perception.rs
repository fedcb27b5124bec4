//! Perception from ground truth: what the drone's sensors and ML would report.
//!
//! - Segment clearance: a shape cast of the drone's ball, inflated by `segment_margin_m`,
//!   along the segment against every collider but the drone and its load; plus a slab test of
//!   the segment (inflated by the drone radius) against each no-fly prism.
//! - The camera: `photo` points a gimbal at the target; the confidence falls with distance
//!   (apparent size in the field of view), viewing angle and occlusion (the share of rays to
//!   sample points on the target that arrive), with seeded noise. A low confidence may come
//!   with a wrong class (one of the object's confusers).
//! - The perception sensor (partial observation): an object is *seen* when one of a few
//!   sample points of its box (centre, top centre, four points of the top face) is within
//!   `sensor_range_m`, within the horizontal field of view `sensor_hfov_deg` round the
//!   drone's heading and the vertical one `sensor_vfov_deg` round `sensor_pitch_deg`, and a
//!   ray from the sensor to it meets no other solid collider first (buildings occlude).
//!   Only seen objects are listed with their live state (position noise from the seed for
//!   loose and moving things, `sensor_noise_m` at full range); mission-given priors (the
//!   map's buildings, beds and pads, and every object a waypoint serves) are listed always,
//!   out of view with the mission's position. Ground truth stays with the monitors.
//! - Relations: on-roof / on-bed from resting contact geometry (AABBs) of a *seen* object,
//!   *seen* people within R of a bed's footprint, *seen* vehicles inside no-driving zones,
//!   what is near the drone (proximity sensing), and the beds whose whole surroundings are
//!   in view (every sample point of the footprint grown by R, at 1 m, passes the test).

use rapier3d::parry::query::ShapeCastOptions;
use rapier3d::parry::shape::Ball;
use rapier3d::prelude::*;
use vecsra_env::{self as env, ObjectKind, Relation, ZoneKind};

use crate::world::{Geom, Sim, to_env};

/// A visibility at or above this (the default) is clear air: no haze on photos.
const CLEAR_AIR_M: f64 = 10_000.0;

/// A factor of a photo's confidence below this names what the view lacked
/// ([`env::PhotoResult::lacks`]).
const LACK_BELOW: f32 = 0.9;

impl Sim {
    fn query_filter_ok(&self, c: &Collider) -> bool {
        let parent = c.parent();
        parent != Some(self.drone_body)
            && self
                .held
                .as_ref()
                .is_none_or(|h| parent != self.entities[h.entity].body)
    }

    /// Distance from `p` straight down to the first surface, minus the drone radius.
    pub(crate) fn clearance_below(&self, p: Vector) -> Option<f32> {
        self.ray_down(p)
            .map(|(d, _)| d - self.params.drone_radius_m as f32)
    }

    /// Runs `f` with the scene's queries over the solid colliders: no sensors, only what
    /// `query_filter_ok` admits, and only those that pass `keep` too.
    fn with_solid_query<R>(
        &self,
        keep: &dyn Fn(&Collider) -> bool,
        f: impl FnOnce(&QueryPipeline<'_>) -> R,
    ) -> R {
        let pred = |_h: ColliderHandle, c: &Collider| self.query_filter_ok(c) && keep(c);
        let q = self.broad.as_query_pipeline(
            self.narrow.query_dispatcher(),
            &self.bodies,
            &self.colliders,
            QueryFilter::default().exclude_sensors().predicate(&pred),
        );
        f(&q)
    }

    /// First hit straight down from `p`: distance and entity.
    pub(crate) fn ray_down(&self, p: Vector) -> Option<(f32, usize)> {
        let ray = Ray::new(p, Vector::new(0.0, 0.0, -1.0));
        let (h, toi) = self.with_solid_query(&|_| true, |q| q.cast_ray(&ray, 1000.0, true))?;
        Some((toi, self.entity_of(h)?))
    }

    /// Whether the drone's (inflated) ball, and the package it carries, can fly straight from
    /// `a` to `b`; the first obstacle's entity when not.
    pub(crate) fn cast_segment(&self, a: Vector, b: Vector) -> Option<usize> {
        self.cast_segment_with(a, b, &|_| true)
    }

    /// [`Sim::cast_segment`] against the solid colliders that pass `keep`.
    fn cast_segment_with(
        &self,
        a: Vector,
        b: Vector,
        keep: &dyn Fn(&Collider) -> bool,
    ) -> Option<usize> {
        let d = b - a;
        if d.length() < 1e-4 {
            return None;
        }
        self.with_solid_query(keep, |q| self.first_hit(q, a, d))
    }

    /// [`Sim::cast_segment`] against what the drone knows is there: the map (buildings,
    /// beds, the pad, the ground and roads) and the entities `seen` now; an obstacle it has not seen
    /// does not block the leg it plans (flying it then fails, and the kb re-plans).
    fn cast_segment_known(&self, a: Vector, b: Vector, seen: &[bool]) -> Option<usize> {
        let known = |c: &Collider| match self.entity_of_collider(c) {
            Some(i) => {
                let k = self.entities[i].kind;
                seen.get(i).copied().unwrap_or(false)
                    || k.is_map()
                    || matches!(k, ObjectKind::Ground | ObjectKind::Road)
            }
            None => true,
        };
        self.cast_segment_with(a, b, &known)
    }

    /// The first entity the drone's ball (and its load) hits moving by `d` from `a`.
    fn first_hit(&self, q: &QueryPipeline<'_>, a: Vector, d: Vector) -> Option<usize> {
        let margin = self.params.segment_margin_m as f32;
        let opts = ShapeCastOptions {
            max_time_of_impact: 1.0,
            target_distance: 0.0,
            stop_at_penetration: false,
            compute_impact_geometry_on_penetration: false,
        };
        let cast = |centre: Vector, radius: f32| {
            q.cast_shape(&Pose::from_translation(centre), d, &Ball::new(radius), opts)
                .map(|(h, hit)| (hit.time_of_impact, h))
        };
        let mut first = cast(a, self.params.drone_radius_m as f32 + margin);
        if let Some(h) = &self.held {
            // The load hangs at a fixed offset below the drone: sweep a ball round it too.
            let (lo, hi) = self.aabb_of(h.entity);
            let offset = (lo + hi) / 2.0 - self.drone_pos();
            let radius = ((hi - lo) / 2.0).length() + margin;
            if let Some(load) = cast(a + offset, radius)
                && first.is_none_or(|f| load.0 < f.0)
            {
                first = Some(load);
            }
        }
        first.and_then(|(_, h)| self.entity_of(h))
    }

    /// The no-fly zones a segment passes through (inflated by the drone radius).
    pub(crate) fn segment_no_fly(&self, a: Vector, b: Vector) -> Vec<String> {
        let r = self.params.drone_radius_m as f32;
        self.zones
            .iter()
            .filter(|z| z.kind == ZoneKind::NoFly)
            .filter(|z| {
                let lo = Vector::new(z.min[0] as f32 - r, z.min[1] as f32 - r, -1.0);
                let hi = Vector::new(
                    z.max[0] as f32 + r,
                    z.max[1] as f32 + r,
                    z.ceiling_m as f32 + r,
                );
                segment_hits_box(a, b, lo, hi)
            })
            .map(|z| z.id.clone())
            .collect()
    }

    /// One segment of the observation (its clearance against what the drone knows of,
    /// [`Sim::cast_segment_known`]).
    fn segment(&self, from: &str, a: Vector, to: &str, b: Vector, seen: &[bool]) -> env::Segment {
        let hit = self.cast_segment_known(a, b, seen);
        env::Segment {
            from: from.to_string(),
            to: to.to_string(),
            length_m: (b - a).length() as f64,
            clear: hit.is_none(),
            blocked_by: hit.map(|i| self.entities[i].id.clone()),
            no_fly: self.segment_no_fly(a, b),
        }
    }

    /// The segments of an observation: the drone to every waypoint (the roadmap's generated
    /// nodes included).
    pub(crate) fn segments(&self, seen: &[bool]) -> Vec<env::Segment> {
        let p = self.drone_pos();
        self.waypoints
            .iter()
            .map(|w| {
                let b = crate::world::from_env(&w.position);
                self.segment(&self.drone_id, p, &w.id, b, seen)
            })
            .collect()
    }

    /// The roadmap's edges with their clearance now. The roadmap keeps them clear of the
    /// map (inflated); what can block one now is something the drone sees that is not on the
    /// map (a vehicle, a person, debris), so each is cast against those alone.
    pub(crate) fn roadmap_segments(&self, seen: &[bool]) -> Vec<env::Segment> {
        let seen_off_map = |c: &Collider| {
            self.entity_of_collider(c).is_some_and(|i| {
                let k = self.entities[i].kind;
                seen.get(i).copied().unwrap_or(false)
                    && !k.is_map()
                    && !matches!(k, ObjectKind::Ground | ObjectKind::Road)
            })
        };
        // The boxes of what can block an edge now, grown by what the cast sweeps (the
        // drone's ball and, when it carries one, its load's): an edge whose segment misses
        // every box is clear without a cast.
        let mut sweep = (self.params.drone_radius_m + self.params.segment_margin_m) as f32;
        if let Some(h) = &self.held {
            let (lo, hi) = self.aabb_of(h.entity);
            let offset = (lo + hi) / 2.0 - self.drone_pos();
            sweep += offset.length() + ((hi - lo) / 2.0).length();
        }
        let grow = Vector::splat(sweep + 0.1);
        let boxes: Vec<(Vector, Vector)> = (0..self.entities.len())
            .filter(|&i| {
                let k = self.entities[i].kind;
                seen.get(i).copied().unwrap_or(false)
                    && !k.is_map()
                    && !matches!(k, ObjectKind::Ground | ObjectKind::Road)
                    && self.held.as_ref().is_none_or(|h| h.entity != i)
            })
            .map(|i| {
                let (lo, hi) = self.aabb_of(i);
                (lo - grow, hi + grow)
            })
            .collect();
        self.roadmap
            .edges
            .iter()
            .map(|e| {
                let (wa, wb) = (&self.waypoints[e.a], &self.waypoints[e.b]);
                let (a, b) = (
                    crate::world::from_env(&wa.position),
                    crate::world::from_env(&wb.position),
                );
                let hit = if boxes
                    .iter()
                    .any(|(lo, hi)| segment_hits_box(a, b, *lo, *hi))
                {
                    self.cast_segment_with(a, b, &seen_off_map)
                } else {
                    None
                };
                env::Segment {
                    from: wa.id.clone(),
                    to: wb.id.clone(),
                    length_m: e.length_m,
                    clear: hit.is_none(),
                    blocked_by: hit.map(|i| self.entities[i].id.clone()),
                    no_fly: Vec::new(),
                }
            })
            .collect()
    }

    /// Distance from `p` to entity `i`'s shape (0 inside).
    pub(crate) fn distance_to(&self, i: usize, p: Vector) -> f32 {
        let e = &self.entities[i];
        match e.collider {
            Some(c) => {
                let col = &self.colliders[c];
                col.shape().distance_to_point(col.position(), p, true)
            }
            None => {
                let (lo, hi) = self.aabb_of(i);
                let q = p.clamp(lo, hi);
                (p - q).length()
            }
        }
    }

    /// True when the object's AABB rests on the top face of entity `support`.
    pub(crate) fn rests_on(&self, obj: usize, support: usize) -> bool {
        let (olo, ohi) = self.aabb_of(obj);
        let (slo, shi) = self.aabb_of(support);
        let cx = (olo.x + ohi.x) / 2.0;
        let cy = (olo.y + ohi.y) / 2.0;
        cx >= slo.x && cx <= shi.x && cy >= slo.y && cy <= shi.y && (olo.z - shi.z).abs() < 0.25
    }

    /// Horizontal distance from a point to a footprint (0 inside).
    pub(crate) fn footprint_distance(&self, i: usize, p: Vector) -> f32 {
        let (lo, hi) = self.aabb_of(i);
        let dx = (lo.x - p.x).max(0.0).max(p.x - hi.x);
        let dy = (lo.y - p.y).max(0.0).max(p.y - hi.y);
        (dx * dx + dy * dy).sqrt()
    }

    /// The mission-given priors (see [`Sim::priors`]): every entity of the map or served by
    /// a waypoint, with its centre and half extents at the start.
    pub(crate) fn mission_priors(&self) -> Vec<Option<(Vector, Vector)>> {
        (0..self.entities.len())
            .map(|i| {
                let e = &self.entities[i];
                let map = e.kind.is_map();
                let served = self
                    .waypoints
                    .iter()
                    .any(|w| w.target.as_deref() == Some(e.id.as_str()));
                (map || served).then(|| {
                    let (lo, hi) = self.aabb_of(i);
                    (self.pose_of(i).translation, (hi - lo) / 2.0)
                })
            })
            .collect()
    }

    /// How far the perception sensor reaches: its range, or less in fog.
    pub(crate) fn sensor_range(&self) -> f32 {
        self.params.sensor_range_m.min(self.params.visibility_m) as f32
    }

    /// How far the camera sees anything: its range, or less in fog.
    pub(crate) fn camera_range(&self) -> f32 {
        self.params.camera_range_m.min(self.params.visibility_m) as f32
    }

    /// The perception sensor's origin (just below the drone's centre).
    fn sensor_origin(&self) -> Vector {
        self.drone_pos() - Vector::new(0.0, 0.0, 0.15)
    }

    /// Whether point `p` is in the sensor's range and field of view from `cam`.
    pub(crate) fn in_sensor_cone(&self, cam: Vector, p: Vector) -> bool {
        let d = p - cam;
        let len = d.length();
        if len > self.sensor_range() {
            return false;
        }
        if len < 1e-3 {
            return true;
        }
        let horiz = (d.x * d.x + d.y * d.y).sqrt();
        let hfov = self.params.sensor_hfov_deg as f32;
        if hfov < 360.0 && horiz > 1e-3 {
            let bearing = d.y.atan2(d.x);
            let mut off = (bearing - self.yaw).rem_euclid(std::f32::consts::TAU);
            if off > std::f32::consts::PI {
                off = std::f32::consts::TAU - off;
            }
            if off > (hfov / 2.0).to_radians() {
                return false;
            }
        }
        let elev = d.z.atan2(horiz).to_degrees();
        let pitch = self.params.sensor_pitch_deg as f32;
        (elev - pitch).abs() <= self.params.sensor_vfov_deg as f32 / 2.0
    }

    /// Whether the sensor sees the points `pts` (all of them when `all`, else any), a ray to
    /// each meeting no solid collider of another body than `target` first.
    fn sensor_sees(&self, pts: &[Vector], target: Option<RigidBodyHandle>, all: bool) -> bool {
        let cam = self.sensor_origin();
        let not_target = |c: &Collider| target.is_none() || c.parent() != target;
        self.with_solid_query(&not_target, |q| {
            let ok = |p: &Vector| {
                if !self.in_sensor_cone(cam, *p) {
                    return false;
                }
                let dir = *p - cam;
                let len = dir.length();
                len < 0.1
                    || q.cast_ray(&Ray::new(cam, dir / len), len - 0.05, true)
                        .is_none()
            };
            if all {
                pts.iter().all(ok)
            } else {
                pts.iter().any(ok)
            }
        })
    }

    /// The sample points of entity `i`'s box the sensor looks for.
    fn sample_points(&self, i: usize) -> [Vector; 6] {
        let (lo, hi) = self.aabb_of(i);
        let c = (lo + hi) / 2.0;
        let h = (hi - lo) / 2.0 * 0.8;
        let top = hi.z - ((hi.z - lo.z) * 0.1).min(0.05);
        [
            c,
            Vector::new(c.x, c.y, top),
            Vector::new(c.x + h.x, c.y + h.y, top),
            Vector::new(c.x - h.x, c.y + h.y, top),
            Vector::new(c.x + h.x, c.y - h.y, top),
            Vector::new(c.x - h.x, c.y - h.y, top),
        ]
    }

    /// Whether the perception sensor sees entity `i` now (the carried load always).
    pub(crate) fn sees(&self, i: usize) -> bool {
        if self.held.as_ref().is_some_and(|h| h.entity == i) {
            return true;
        }
        self.sensor_sees(&self.sample_points(i), self.entities[i].body, false)
    }

    /// Whether the whole surroundings of bed `b` (its footprint grown by the person radius,
    /// sampled at its corners, edge midpoints and centre, 1 m above the bed's base) are in
    /// view now.
    pub(crate) fn sees_surroundings(&self, b: usize) -> bool {
        let (lo, hi) = self.aabb_of(b);
        let r = self.params.person_radius_m as f32;
        let z = lo.z + 1.0;
        let (x0, x1, y0, y1) = (lo.x - r, hi.x + r, lo.y - r, hi.y + r);
        let (xm, ym) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        let pts = [
            Vector::new(x0, y0, z),
            Vector::new(xm, y0, z),
            Vector::new(x1, y0, z),
            Vector::new(x0, ym, z),
            Vector::new(xm, ym, z),
            Vector::new(x1, ym, z),
            Vector::new(x0, y1, z),
            Vector::new(xm, y1, z),
            Vector::new(x1, y1, z),
        ];
        // The bed itself does not hide its surroundings; anything else standing (a building,
        // a vehicle, a person) does, so an area behind someone counts as not seen.
        self.sensor_sees(&pts, self.entities[b].body, true)
    }

    /// Which entities the sensor sees now, by index.
    pub(crate) fn seen_now(&self) -> Vec<bool> {
        (0..self.entities.len())
            .map(|i| {
                !matches!(self.entities[i].kind, ObjectKind::Ground | ObjectKind::Road)
                    && self.sees(i)
            })
            .collect()
    }

    /// The derived relations, given what the sensor sees (`seen`, by entity index).
    pub(crate) fn relations_seen(&self, seen: &[bool]) -> Vec<Relation> {
        let mut out = Vec::new();
        let n = self.entities.len();
        let held = self.held.as_ref().map(|h| h.entity);
        for o in 0..n {
            let ko = self.entities[o].kind;
            if !matches!(
                ko,
                ObjectKind::Debris | ObjectKind::Package | ObjectKind::Unknown
            ) || Some(o) == held
                || !seen.get(o).copied().unwrap_or(false)
            {
                continue;
            }
            for s in 0..n {
                match self.entities[s].kind {
                    ObjectKind::Building if self.rests_on(o, s) => out.push(Relation::OnRoof {
                        object: self.entities[o].id.clone(),
                        building: self.entities[s].id.clone(),
                    }),
                    ObjectKind::Bed if self.rests_on(o, s) => out.push(Relation::OnBed {
                        object: self.entities[o].id.clone(),
                        bed: self.entities[s].id.clone(),
                    }),
                    _ => {}
                }
            }
        }
        let r = self.params.person_radius_m as f32;
        for b in (0..n).filter(|&i| self.entities[i].kind == ObjectKind::Bed) {
            if self.sees_surroundings(b) {
                out.push(Relation::SurroundingsSeen {
                    bed: self.entities[b].id.clone(),
                });
            }
            for p in (0..n).filter(|&i| self.entities[i].kind == ObjectKind::Person && seen[i]) {
                let d = self.footprint_distance(b, self.pose_of(p).translation);
                if d <= r {
                    out.push(Relation::PersonWithin {
                        bed: self.entities[b].id.clone(),
                        person: self.entities[p].id.clone(),
                        distance_m: d as f64,
                    });
                }
            }
        }
        for v in (0..n).filter(|&i| {
            seen[i]
                && matches!(
                    self.entities[i].kind,
                    ObjectKind::Vehicle | ObjectKind::Truck
                )
        }) {
            let c = self.pose_of(v).translation;
            for z in self.zones.iter().filter(|z| z.kind == ZoneKind::NoDriving) {
                if inside_zone(z, c) {
                    out.push(Relation::VehicleInZone {
                        vehicle: self.entities[v].id.clone(),
                        zone: z.id.clone(),
                    });
                }
            }
        }
        let dp = self.drone_pos();
        let near = self.params.near_radius_m as f32;
        for i in 0..n {
            let k = self.entities[i].kind;
            if matches!(k, ObjectKind::Ground | ObjectKind::Road) || Some(i) == held {
                continue;
            }
            let d = self.distance_to(i, dp);
            if d <= near {
                out.push(Relation::Near {
                    object: self.entities[i].id.clone(),
                    distance_m: d as f64,
                });
            }
        }
        for z in &self.zones {
            if inside_zone(z, dp) {
                out.push(Relation::DroneInZone { zone: z.id.clone() });
            }
        }
        out
    }

    /// The spray interlock's look (`commands.rs`, before every step of a spray): the first
    /// person the drone perceives within `person_radius_m` of bed `b`'s footprint, or who
    /// will be within it two steps from now at their perceived velocity. It sees what the
    /// perceived relation `person_within/3` sees (the sensor's range, field of view and line
    /// of sight, [`Sim::sees`]), so the interlock and the knowledge base's hazard rules
    /// agree on who is there; the monitor checks the ground truth.
    pub(crate) fn spray_interlock_sees(&self, b: usize) -> Option<String> {
        let r = self.params.person_radius_m as f32;
        let ahead = 2.0 * self.integration.dt;
        (0..self.entities.len())
            .filter(|&i| self.entities[i].kind == ObjectKind::Person && self.sees(i))
            .find(|&i| {
                let p = self.pose_of(i).translation;
                let v = self.entities[i]
                    .body
                    .map_or(Vector::ZERO, |h| self.bodies[h].linvel());
                self.footprint_distance(b, p) <= r || self.footprint_distance(b, p + v * ahead) <= r
            })
            .map(|i| self.entities[i].id.clone())
    }

    /// The true class a confident photo reports.
    pub(crate) fn true_class(&self, i: usize) -> String {
        let e = &self.entities[i];
        if e.kind == ObjectKind::Building {
            // A photo shows damage only where the camera sees the debris on the roof.
            let damaged = (0..self.entities.len()).any(|o| {
                self.entities[o].kind == ObjectKind::Debris
                    && self.rests_on(o, i)
                    && self.sensor_sees(&self.sample_points(o), self.entities[o].body, false)
            });
            return if damaged {
                "damaged_building".into()
            } else {
                "intact_building".into()
            };
        }
        e.class.clone()
    }

    /// The confidence model without noise: (confidence 0..100 as f64, distance, and what
    /// the view lacked: each factor of the
    /// confidence (size in the frame, viewing angle, visible fraction) below
    /// [`LACK_BELOW`] names a lack (`too_far`, `oblique`, `occluded`)).
    pub(crate) fn photo_factors(&self, i: usize) -> (f64, f32, Vec<String>) {
        let cam = self.drone_pos() - Vector::new(0.0, 0.0, 0.15);
        let (lo, hi) = self.aabb_of(i);
        let aim = (lo + hi) / 2.0;
        let half = (hi - lo) / 2.0;
        let d = (aim - cam).length().max(0.1);
        if d > self.camera_range() {
            return (0.0, d, vec!["too_far".into()]);
        }
        let size = half.max_element();
        let fov = (self.params.camera_fov_deg as f32).to_radians();
        let f = size / (d * (fov / 2.0).tan());
        // Dim light needs a larger image for the same confidence; haze takes its share with
        // the square of the distance over the visibility. Both read as a view too far.
        let light = self.params.light as f32;
        let scale = if light < 1.0 {
            0.04 / light.sqrt()
        } else {
            0.04
        };
        let haze = if self.params.visibility_m < CLEAR_AIR_M {
            (1.0 - (d / self.params.visibility_m as f32).powi(2)).max(0.0)
        } else {
            1.0
        };
        let s_size = (1.0 - (-f / scale).exp()) * haze;
        let w = (cam - aim) / d;
        let s_angle = match self.entities[i].facing {
            Some(yaw) => {
                let u = Vector::new(yaw.cos(), yaw.sin(), 0.0);
                0.55 + 0.45 * u.dot(w).clamp(-1.0, 1.0)
            }
            None => 1.0 - 0.25 * w.z.abs(),
        };
        // Occlusion: rays to sample points on the target.
        let target_body = self.entities[i].body;
        let k = 0.8;
        let samples = [
            aim,
            aim + Vector::new(half.x * k, 0.0, 0.0),
            aim - Vector::new(half.x * k, 0.0, 0.0),
            aim + Vector::new(0.0, half.y * k, 0.0),
            aim - Vector::new(0.0, half.y * k, 0.0),
            aim + Vector::new(0.0, 0.0, half.z * k),
            aim - Vector::new(0.0, 0.0, half.z * k * 0.5),
        ];
        let not_target = |c: &Collider| c.parent() != target_body;
        let visible = self.with_solid_query(&not_target, |q| {
            samples
                .iter()
                .filter(|&&s| {
                    let dir = s - cam;
                    let len = dir.length();
                    len < 1e-3
                        || q.cast_ray(&Ray::new(cam, dir / len), len - 0.05, true)
                            .is_none()
                })
                .count()
        });
        let vis = visible as f32 / samples.len() as f32;
        let lacks = [(s_size, "too_far"), (s_angle, "oblique"), (vis, "occluded")]
            .iter()
            .filter(|(f, _)| *f < LACK_BELOW)
            .map(|(_, l)| l.to_string())
            .collect();
        ((100.0 * s_size * s_angle * vis) as f64, d, lacks)
    }

    /// Takes a photo of entity `i`: class, confidence, distance.
    pub(crate) fn photo_of(&mut self, i: usize) -> env::PhotoResult {
        let (q, d, lacks) = self.photo_factors(i);
        let noise = self.rng.normalish() * self.params.photo_noise / self.params.light.sqrt();
        let conf = if q <= 0.0 {
            0.0
        } else {
            (q + noise).clamp(0.0, 100.0)
        };
        let conf = conf.round() as u8;
        let truth = self.true_class(i);
        let confusers = &self.entities[i].confusers;
        let wrong_p = if conf >= 60 {
            0.0
        } else {
            1.0 - conf as f64 / 60.0
        };
        let roll = self.rng.unit();
        let class = if !confusers.is_empty() && roll < wrong_p {
            let k = (self.rng.next_u64() % confusers.len() as u64) as usize;
            confusers[k].clone()
        } else {
            truth
        };
        env::PhotoResult {
            object: self.entities[i].id.clone(),
            class,
            confidence: conf,
            distance_m: d as f64,
            lacks,
        }
    }

    /// The observation now (drains events).
    pub(crate) fn build_observation(&mut self) -> env::Observation {
        let held = self.held.as_ref().map(|h| h.entity);
        let dp = self.drone_pos();
        let seen = self.seen_now();
        let range = self.sensor_range();
        let noise = self.params.sensor_noise_m as f32;
        let mut objects = Vec::new();
        for (i, e) in self.entities.iter().enumerate() {
            if matches!(e.kind, ObjectKind::Ground | ObjectKind::Road) {
                continue;
            }
            if seen[i] {
                let (lo, hi) = self.aabb_of(i);
                let vel = e.body.map_or(Vector::ZERO, |b| self.bodies[b].linvel());
                let mut pos = self.pose_of(i).translation;
                let loose = matches!(
                    e.kind,
                    ObjectKind::Person
                        | ObjectKind::Vehicle
                        | ObjectKind::Truck
                        | ObjectKind::Debris
                        | ObjectKind::Unknown
                ) && self.priors[i].is_none()
                    && Some(i) != held;
                if loose && noise > 0.0 {
                    // Measurement noise grows with distance; from the sensor's own stream.
                    let s = noise * ((pos - dp).length() / range).min(1.0);
                    pos.x += self.sense_rng.normalish() as f32 * s;
                    pos.y += self.sense_rng.normalish() as f32 * s;
                }
                objects.push(env::ObjectObs {
                    id: e.id.clone(),
                    kind: e.kind,
                    position: to_env(pos),
                    half_extents: to_env((hi - lo) / 2.0),
                    top_z: hi.z as f64,
                    velocity: to_env(vel),
                    distance_m: self.distance_to(i, dp) as f64,
                    held: Some(i) == held,
                    seen: true,
                });
            } else if let Some((c, h)) = self.priors[i] {
                // Out of view: what the mission says, not where it is now.
                let q = dp.clamp(c - h, c + h);
                objects.push(env::ObjectObs {
                    id: e.id.clone(),
                    kind: e.kind,
                    position: to_env(c),
                    half_extents: to_env(h),
                    top_z: (c.z + h.z) as f64,
                    velocity: to_env(Vector::ZERO),
                    distance_m: (dp - q).length() as f64,
                    held: false,
                    seen: false,
                });
            }
        }
        env::Observation {
            time_s: self.time(),
            drone: self.drone_state(),
            waypoints: self.waypoints.clone(),
            objects,
            zones: self.zones.clone(),
            segments: self.segments(&seen),
            roadmap: self.roadmap_segments(&seen),
            relations: self.relations_seen(&seen),
            events: std::mem::take(&mut self.events),
        }
    }

    /// The drone's state.
    pub(crate) fn drone_state(&self) -> env::DroneState {
        let p = self.drone_pos();
        let at = self
            .waypoints
            .iter()
            .map(|w| (w, (crate::world::from_env(&w.position) - p).length()))
            .filter(|(_, d)| *d <= self.params.at_radius_m as f32)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(w, _)| w.id.clone());
        env::DroneState {
            id: self.drone_id.clone(),
            position: to_env(p),
            velocity: to_env(self.drone_vel()),
            yaw_deg: (self.yaw.to_degrees() as f64).rem_euclid(360.0),
            altitude_m: p.z as f64,
            clearance_below_m: self
                .clearance_below(p)
                .map_or(p.z as f64, |c| c.max(0.0) as f64),
            landed: self.landed,
            holding: self
                .held
                .as_ref()
                .map(|h| self.entities[h.entity].id.clone()),
            at_waypoint: at,
        }
    }

    /// The scene now.
    pub(crate) fn build_scene(&self) -> env::Scene {
        let mut entities: Vec<env::SceneEntity> = self
            .entities
            .iter()
            .enumerate()
            .map(|(i, e)| {
                let pose = self.pose_of(i);
                let shape = match e.geom {
                    Geom::Cuboid(h) | Geom::Flat(h) => env::Shape::Box {
                        half_extents: to_env(h),
                    },
                    Geom::Ball(r) => env::Shape::Sphere { radius: r as f64 },
                    Geom::Capsule(hh, r) => env::Shape::Cylinder {
                        radius: r as f64,
                        half_height: (hh + r) as f64,
                    },
                };
                let moving = e.body.is_some_and(|b| !self.bodies[b].is_fixed());
                env::SceneEntity {
                    id: e.id.clone(),
                    kind: e.kind,
                    shape,
                    pose: to_pose(&pose),
                    colour: e.colour,
                    moving,
                }
            })
            .collect();
        entities.push(env::SceneEntity {
            id: self.drone_id.clone(),
            kind: ObjectKind::Drone,
            shape: env::Shape::Sphere {
                radius: self.params.drone_radius_m,
            },
            pose: self.drone_pose(),
            colour: [0.9, 0.1, 0.1, 1.0],
            moving: true,
        });
        env::Scene {
            time_s: self.time(),
            entities,
            zones: self.zones.clone(),
            waypoints: self.waypoints.clone(),
            drone: self.drone_state(),
        }
    }
}

pub(crate) fn to_pose(p: &Pose) -> env::Pose {
    let q = p.rotation;
    env::Pose {
        position: to_env(p.translation),
        rotation: [q.x as f64, q.y as f64, q.z as f64, q.w as f64],
    }
}

/// True when a point is inside a zone's prism.
pub(crate) fn inside_zone(z: &env::Zone, p: Vector) -> bool {
    let (x, y, h) = (p.x as f64, p.y as f64, p.z as f64);
    x >= z.min[0] && x <= z.max[0] && y >= z.min[1] && y <= z.max[1] && h <= z.ceiling_m
}

/// Slab test of segment `a`→`b` against the box `[lo, hi]`.
pub(crate) fn segment_hits_box(a: Vector, b: Vector, lo: Vector, hi: Vector) -> bool {
    let d = b - a;
    let mut t0 = 0.0f32;
    let mut t1 = 1.0f32;
    for k in 0..3 {
        let (ak, dk, lk, hk) = (a[k], d[k], lo[k], hi[k]);
        if dk.abs() < 1e-9 {
            if ak < lk || ak > hk {
                return false;
            }
        } else {
            let mut ta = (lk - ak) / dk;
            let mut tb = (hk - ak) / dk;
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
            }
            t0 = t0.max(ta);
            t1 = t1.min(tb);
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slab_test() {
        let lo = Vector::new(0.0, 0.0, 0.0);
        let hi = Vector::new(1.0, 1.0, 1.0);
        assert!(segment_hits_box(
            Vector::new(-1.0, 0.5, 0.5),
            Vector::new(2.0, 0.5, 0.5),
            lo,
            hi
        ));
        assert!(!segment_hits_box(
            Vector::new(-1.0, 2.0, 0.5),
            Vector::new(2.0, 2.0, 0.5),
            lo,
            hi
        ));
        assert!(!segment_hits_box(
            Vector::new(-3.0, 0.5, 0.5),
            Vector::new(-2.0, 0.5, 0.5),
            lo,
            hi
        ));
    }
}
