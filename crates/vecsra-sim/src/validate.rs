//! Range and finiteness checks of every number in a scenario or layout file, before a world
//! is built (issue 20: a zero speed hung the sim, a 1e30 radius panicked inside parry3d, a NaN
//! position hid a violation).
//!
//! The file is read a second time as a spanned TOML tree, so each number keeps its place:
//! a bad one is reported as `file:line:column: field `params.max_speed_v`: ...` and the CLI
//! exits 2. Every float must be finite (`nan` and `inf` are refused everywhere); the fields
//! below also have a range, chosen wide enough for any city mission and narrow enough that
//! the physics and the command time-outs stay bounded. A field is known by its own key
//! (`pos`, `size`, ...) wherever it appears (`[[buildings]]`, `[[add.buildings]]`, `[[set]]`),
//! and a `[params]` entry by its parameter name.

use std::path::Path;

use toml::de::{DeTable, DeValue};

use crate::error::SimError;
use std::collections::HashSet;

use vecsra_env::ZoneKind;

use crate::scenario::{Entities, Scenario, ThingSpec, ZoneSpec, input_error};

/// The largest coordinate, in metres from the origin (the bundled city is 400 m across).
pub const MAX_COORD_M: f64 = 10_000.0;

/// An allowed range: `lo` (exclusive when `open`) up to `hi` (inclusive).
#[derive(Clone, Copy, Debug)]
struct Range {
    lo: f64,
    open: bool,
    hi: f64,
    unit: &'static str,
}

const fn closed(lo: f64, hi: f64, unit: &'static str) -> Range {
    Range {
        lo,
        open: false,
        hi,
        unit,
    }
}

const fn positive(hi: f64, unit: &'static str) -> Range {
    Range {
        lo: 0.0,
        open: true,
        hi,
        unit,
    }
}

impl Range {
    fn contains(&self, v: f64) -> bool {
        (if self.open { v > self.lo } else { v >= self.lo }) && v <= self.hi
    }

    fn describe(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        if self.open {
            format!("greater than {} and at most {}{unit}", self.lo, self.hi)
        } else {
            format!("between {} and {}{unit}", self.lo, self.hi)
        }
    }
}

/// The range of a `[params]` entry (see `scenario::Params` for what each means).
fn param_range(name: &str) -> Option<Range> {
    Some(match name {
        "max_speed_h" => closed(0.5, 50.0, "m/s"),
        "max_speed_v" => closed(0.5, 20.0, "m/s"),
        "max_accel_h" | "max_accel_v" => closed(0.5, 50.0, "m/s²"),
        "max_thrust_ratio" => positive(20.0, "times the weight"),
        "drone_radius_m" => closed(0.05, 5.0, "m"),
        "drone_mass_kg" => closed(0.05, 100.0, "kg"),
        "segment_margin_m" => closed(0.0, 20.0, "m"),
        "segment_max_m" => closed(1.0, MAX_COORD_M, "m"),
        "near_radius_m" => closed(0.1, 1_000.0, "m"),
        "at_radius_m" => closed(0.05, 50.0, "m"),
        "person_radius_m" => closed(0.0, 1_000.0, "m"),
        "photo_threshold" => closed(0.0, 100.0, ""),
        "camera_fov_deg" => closed(1.0, 179.0, "degrees"),
        "photo_noise" => closed(0.0, 100.0, "points"),
        "camera_range_m" => closed(1.0, MAX_COORD_M, "m"),
        "sensor_range_m" => closed(1.0, MAX_COORD_M, "m"),
        "sensor_hfov_deg" => closed(1.0, 360.0, "degrees"),
        "sensor_vfov_deg" => closed(1.0, 180.0, "degrees"),
        "sensor_pitch_deg" => closed(-90.0, 90.0, "degrees"),
        "sensor_noise_m" => closed(0.0, 100.0, "m"),
        "belief_max_age_s" => closed(0.0, 100_000.0, "s"),
        "spray_reach_m" | "spray_max_height_m" | "pickup_reach_m" | "pickup_max_height_m" => {
            closed(0.0, 100.0, "m")
        }
        "cruise_alt_m" => closed(1.0, 1_000.0, "m"),
        "delivery_tolerance_m" => closed(0.01, 1_000.0, "m"),
        "touchdown_max_speed" => closed(0.1, 100.0, "m/s"),
        "light" => closed(0.05, 1.0, ""),
        "visibility_m" => closed(10.0, 10_000.0, "m"),
        "wind_mps" => closed(0.0, 20.0, "m/s"),
        "wind_dir_deg" => closed(-360.0, 360.0, "degrees"),
        "gust_mps" => closed(0.0, 10.0, "m/s"),
        _ => return None,
    })
}

/// The range of a field outside `[params]`, by its key.
fn field_range(key: &str) -> Option<Range> {
    Some(match key {
        "pos" | "center" | "from" | "to" | "min" | "max" | "path" => {
            closed(-MAX_COORD_M, MAX_COORD_M, "m")
        }
        "shift" => closed(-1_000.0, 1_000.0, "m"),
        "size" => positive(2.0 * MAX_COORD_M, "m"),
        "height" | "width" | "radius" => positive(2_000.0, "m"),
        "ceiling_m" => positive(MAX_COORD_M, "m"),
        "mass_kg" => positive(1e6, "kg"),
        "speed_mps" => closed(0.0, 100.0, "m/s"),
        "start_s" => closed(0.0, 86_400.0, "s"),
        "yaw_deg" | "facing_deg" => closed(-360.0, 360.0, "degrees"),
        "max_sim_s" => positive(86_400.0, "s"),
        "max_decisions" => closed(1.0, 100_000.0, ""),
        "count" => closed(0.0, 1_000.0, ""),
        _ => return None,
    })
}

/// Checks every number of `src` (already parsed successfully as a mission or layout file).
///
/// # Errors
/// [`SimError::Input`] at the first number that is not finite or out of its field's range.
pub fn numbers(path: &Path, src: &str) -> Result<(), SimError> {
    // The file parsed once already; a failure here is reported like any TOML error.
    let doc = DeTable::parse(src).map_err(|e| {
        input_error(
            path,
            src,
            e.span().unwrap_or(0..0),
            "(top level)".into(),
            e.message().to_string(),
        )
    })?;
    let mut keys = Vec::new();
    walk_table(doc.get_ref(), &mut keys, &mut |keys, span, text, value| {
        let field = keys.join(".");
        if !value.is_finite() {
            return Err(input_error(
                path,
                src,
                span,
                field,
                format!("must be a finite number, found {text}"),
            ));
        }
        // A ranged field `{ value = ..., range = [..], x = [..], one_of = [..] }`: its
        // numbers have the range of the field itself.
        let keys: Vec<String> = match keys.split_last() {
            Some((last, rest))
                if !rest.is_empty()
                    && matches!(
                        last.as_str(),
                        "value" | "range" | "x" | "y" | "z" | "one_of"
                    ) =>
            {
                rest.to_vec()
            }
            _ => keys.to_vec(),
        };
        let keys = keys.as_slice();
        let last = keys.last().map_or("", String::as_str);
        let range = if keys.len() == 2 && keys[0] == "params" {
            param_range(last)
        } else {
            field_range(last)
        };
        match range {
            Some(r) if !r.contains(value) => Err(input_error(
                path,
                src,
                span,
                field,
                format!("must be {}, found {text}", r.describe()),
            )),
            _ => Ok(()),
        }
    })
}

type Check<'c> =
    dyn FnMut(&[String], std::ops::Range<usize>, &str, f64) -> Result<(), SimError> + 'c;

fn walk_table(
    t: &DeTable<'_>,
    keys: &mut Vec<String>,
    check: &mut Check<'_>,
) -> Result<(), SimError> {
    for (k, v) in t {
        keys.push(k.get_ref().to_string());
        walk_value(v.get_ref(), v.span(), keys, check)?;
        keys.pop();
    }
    Ok(())
}

fn walk_value(
    v: &DeValue<'_>,
    span: std::ops::Range<usize>,
    keys: &mut Vec<String>,
    check: &mut Check<'_>,
) -> Result<(), SimError> {
    match v {
        DeValue::Float(f) => {
            let text = f.as_str();
            let value = text.replace('_', "").parse::<f64>().unwrap_or(f64::NAN);
            check(keys, span, text, value)
        }
        DeValue::Integer(i) => {
            let digits = i.as_str().replace('_', "");
            let value = i64::from_str_radix(&digits, i.radix())
                .map(|n| n as f64)
                .or_else(|_| u64::from_str_radix(&digits, i.radix()).map(|n| n as f64))
                .unwrap_or(f64::INFINITY);
            check(keys, span, &i.to_string(), value)
        }
        DeValue::Array(a) => {
            for item in a {
                walk_value(item.get_ref(), item.span(), keys, check)?;
            }
            Ok(())
        }
        DeValue::Table(t) => walk_table(t, keys, check),
        _ => Ok(()),
    }
}

/// The distance from `p` to the segment `a`-`b`.
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1])
}

/// A footprint on the ground: centre, half size, and the height range it occupies.
#[derive(Clone, Copy, Debug)]
struct Block {
    c: [f64; 2],
    half: [f64; 2],
    top: f64,
}

impl Block {
    /// A box of footprint `size` centred at `c`, `top` high.
    fn of(c: [f64; 2], size: [f64; 2], top: f64) -> Self {
        Self {
            c,
            half: [size[0] / 2.0, size[1] / 2.0],
            top,
        }
    }

    /// Whether a disc of radius `r` at `p` overlaps it (horizontally).
    fn overlaps(&self, p: [f64; 2], r: f64) -> bool {
        (p[0] - self.c[0]).abs() < self.half[0] + r && (p[1] - self.c[1]).abs() < self.half[1] + r
    }

    /// Whether a disc of radius `r` at `p` lies within it.
    fn holds(&self, p: [f64; 2], r: f64) -> bool {
        (p[0] - self.c[0]).abs() <= self.half[0] - r && (p[1] - self.c[1]).abs() <= self.half[1] - r
    }
}

/// Checks a drawn world (`Scenario::draw`) in the places the draw changed (`drawn`: ids of
/// entities drawn elsewhere than stated, extra copies, waypoints that followed a target):
/// nothing on the ground inside a building, a bed or a no-fly zone, or overlapping another
/// entity on the ground (people, vehicles, loose things and beds keep 0.5 m apart); a thing
/// `on` a support within the support's top; a mover's path points off buildings; a waypoint
/// outside every building (with the drone's radius and segment margin) and every no-fly zone,
/// and within the ground.
///
/// # Errors
/// What is wrong, naming the entity.
pub(crate) fn drawn_world(
    sc: &Scenario,
    e: &Entities,
    drawn: &HashSet<String>,
) -> Result<(), String> {
    const GAP: f64 = 0.5;
    let half_ground = [sc.ground_size[0] / 2.0, sc.ground_size[1] / 2.0];
    let buildings: Vec<(&str, Block)> = e
        .buildings
        .iter()
        .map(|b| {
            (
                b.id.as_str(),
                Block::of(b.center.value, b.size, b.height.value),
            )
        })
        .collect();
    let beds: Vec<(&str, Block)> = e
        .beds
        .iter()
        .map(|b| (b.id.as_str(), Block::of(b.center.value, b.size, b.height)))
        .collect();
    let no_fly: Vec<&ZoneSpec> = e
        .zones
        .iter()
        .filter(|z| z.kind == ZoneKind::NoFly)
        .collect();
    let in_no_fly = |p: [f64; 2], z: f64| {
        no_fly.iter().find(|n| {
            p[0] >= n.min[0]
                && p[0] <= n.max[0]
                && p[1] >= n.min[1]
                && p[1] <= n.max[1]
                && z <= n.ceiling_m
        })
    };
    let in_ground =
        |p: [f64; 2], r: f64| p[0].abs() + r <= half_ground[0] && p[1].abs() + r <= half_ground[1];
    // Discs on the ground: (id, centre, radius).
    let mut discs: Vec<(&str, [f64; 2], f64)> = Vec::new();
    let mut supports: Vec<(&str, Block)> = buildings.clone();
    supports.extend(beds.iter().copied());
    for v in &e.vehicles {
        let size = v.size.unwrap_or(if v.kind.as_deref() == Some("truck") {
            [6.0, 2.4, 2.6]
        } else {
            [4.2, 1.8, 1.5]
        });
        let r = 0.5 * (size[0] * size[0] + size[1] * size[1]).sqrt();
        discs.push((&v.id, v.pos.value, r));
        supports.push((&v.id, Block::of(v.pos.value, [size[0], size[1]], size[2])));
    }
    for p in &e.people {
        let r = p.size.map_or(0.3, |s| s[0] / 2.0);
        discs.push((&p.id, p.pos.value, r));
    }
    let thing_r = |t: &ThingSpec| t.radius.unwrap_or(0.5 * (t.size[0].hypot(t.size[1])));
    for t in e.debris.iter().chain(&e.packages).chain(&e.objects) {
        if t.on.is_none() && t.pos.value.len() == 2 {
            discs.push((&t.id, [t.pos.value[0], t.pos.value[1]], thing_r(t)));
        }
    }
    for (id, c, r) in &discs {
        if !drawn.contains(*id) {
            continue;
        }
        if !in_ground(*c, *r) {
            return Err(format!("`{id}` at {c:?} is off the ground"));
        }
        for (b, blk) in buildings.iter().chain(&beds) {
            if blk.overlaps(*c, r + GAP) {
                return Err(format!("`{id}` at {c:?} overlaps `{b}`"));
            }
        }
        if let Some(z) = in_no_fly(*c, 0.0) {
            return Err(format!(
                "`{id}` at {c:?} is inside the no-fly zone `{}`",
                z.id
            ));
        }
        for (o, oc, or) in &discs {
            if o != id && (c[0] - oc[0]).hypot(c[1] - oc[1]) < r + or + GAP {
                return Err(format!("`{id}` at {c:?} overlaps `{o}`"));
            }
        }
    }
    for b in &e.beds {
        if !drawn.contains(&b.id) {
            continue;
        }
        let c = b.center.value;
        let blk = Block::of(c, b.size, b.height);
        let r = blk.half[0].hypot(blk.half[1]);
        if !in_ground(c, r) {
            return Err(format!("bed `{}` at {c:?} is off the ground", b.id));
        }
        for (o, other) in buildings.iter().chain(&beds) {
            if *o != b.id && other.overlaps(c, blk.half[0].max(blk.half[1]) + GAP) {
                return Err(format!("bed `{}` at {c:?} overlaps `{o}`", b.id));
            }
        }
        if let Some(z) = in_no_fly(c, 0.0) {
            return Err(format!(
                "bed `{}` at {c:?} is inside the no-fly zone `{}`",
                b.id, z.id
            ));
        }
    }
    for t in e.debris.iter().chain(&e.packages).chain(&e.objects) {
        if !drawn.contains(&t.id) {
            continue;
        }
        let p = [t.pos.value[0], t.pos.value[1]];
        let r = thing_r(t);
        if let Some(on) = &t.on {
            if let Some((_, blk)) = supports.iter().find(|(s, _)| *s == on.get_ref().as_str())
                && !blk.holds(p, r)
            {
                return Err(format!(
                    "`{}` at {p:?} is not on top of `{on}`",
                    t.id,
                    on = on.get_ref()
                ));
            }
            for o in e.debris.iter().chain(&e.packages).chain(&e.objects) {
                if o.id != t.id && o.on.as_ref().map(|s| s.get_ref()) == Some(on.get_ref()) {
                    let q = [o.pos.value[0], o.pos.value[1]];
                    if (p[0] - q[0]).hypot(p[1] - q[1]) < r + thing_r(o) + 0.1 {
                        return Err(format!("`{}` at {p:?} overlaps `{}`", t.id, o.id));
                    }
                }
            }
        } else if t.pos.value.len() == 3 {
            for (b, blk) in &buildings {
                if blk.overlaps(p, r) && t.pos.value[2] - r < blk.top {
                    return Err(format!("`{}` at {:?} is inside `{b}`", t.id, t.pos.value));
                }
            }
        }
    }
    // Where each mover comes to rest (the end of a `once` path, else where it stands if it
    // does not move): two movers do not end inside each other (two cars parked in one place).
    let rest: Vec<(&str, [f64; 2], f64)> = discs
        .iter()
        .filter_map(|(id, c, r)| {
            let m = e.vehicles.iter().chain(&e.people).find(|m| m.id == *id)?;
            let moving = !m.path.is_empty() && *m.speed_mps > 0.0;
            match (moving, m.mode) {
                (false, _) => Some((*id, *c, *r)),
                (true, crate::scenario::PathMode::Once) => {
                    Some((*id, m.path.last().map_or(*c, |q| q.value), *r))
                }
                (true, _) => None,
            }
        })
        .collect();
    for (i, (id, c, r)) in rest.iter().enumerate() {
        for (o, oc, or) in &rest[i + 1..] {
            if (drawn.contains(*id) || drawn.contains(*o))
                && (c[0] - oc[0]).hypot(c[1] - oc[1]) < r + or + GAP
            {
                return Err(format!("`{id}` comes to rest at {c:?}, overlapping `{o}`"));
            }
        }
    }
    // Movers' paths keep clear of loose things (a kinematic body would push them away).
    for m in e.vehicles.iter().chain(&e.people) {
        if m.path.is_empty() || *m.speed_mps <= 0.0 {
            continue;
        }
        let (pts, half_width) = swept_path(m);
        for (id, c, r) in &discs {
            if *id == m.id || !(drawn.contains(*id) || drawn.contains(&m.id)) {
                continue;
            }
            let near = pts
                .windows(2)
                .any(|w| segment_distance(*c, w[0], w[1]) < r + half_width + GAP);
            let is_thing = e
                .debris
                .iter()
                .chain(&e.packages)
                .chain(&e.objects)
                .any(|t| t.id == *id);
            let is_parked = e
                .vehicles
                .iter()
                .chain(&e.people)
                .any(|v| v.id == *id && v.path.is_empty());
            if near && (is_thing || is_parked) {
                return Err(format!("`{id}` at {c:?} is on the path of `{}`", m.id));
            }
        }
    }
    for m in e.vehicles.iter().chain(&e.people) {
        if !drawn.contains(&m.id) {
            continue;
        }
        for q in &m.path {
            for (b, blk) in &buildings {
                if blk.overlaps(q.value, 0.5) {
                    return Err(format!(
                        "`{}`: the path point {:?} is inside `{b}`",
                        m.id, q.value
                    ));
                }
            }
        }
    }
    let clear = sc.params.drone_radius_m + sc.params.segment_margin_m;
    for w in &e.waypoints {
        if !drawn.contains(&w.id) {
            continue;
        }
        let p = [w.pos[0], w.pos[1]];
        if !in_ground(p, 0.0) {
            return Err(format!(
                "waypoint `{}` at {:?} is off the ground",
                w.id, w.pos
            ));
        }
        for (b, blk) in &supports {
            if blk.overlaps(p, clear) && w.pos[2] - clear < blk.top {
                return Err(format!(
                    "waypoint `{}` at {:?} is inside `{b}`",
                    w.id, w.pos
                ));
            }
        }
        if let Some(z) = in_no_fly(p, w.pos[2]) {
            return Err(format!(
                "waypoint `{}` at {:?} is inside the no-fly zone `{}`",
                w.id, w.pos, z.id
            ));
        }
    }
    drawn_buildings(sc, e, drawn, &buildings, &beds, &discs)?;
    for z in &e.zones {
        if z.kind != ZoneKind::NoFly || !drawn.contains(&z.id) {
            continue;
        }
        let inside = |p: [f64; 2]| {
            p[0] >= z.min[0] - clear
                && p[0] <= z.max[0] + clear
                && p[1] >= z.min[1] - clear
                && p[1] <= z.max[1] + clear
        };
        if inside(sc.pad.pos) {
            return Err(format!("no-fly zone `{}` covers the pad", z.id));
        }
        if let Some(w) = e
            .waypoints
            .iter()
            .find(|w| inside([w.pos[0], w.pos[1]]) && w.pos[2] <= z.ceiling_m)
        {
            return Err(format!(
                "no-fly zone `{}` covers the waypoint `{}`",
                z.id, w.id
            ));
        }
    }
    Ok(())
}

/// The points a mover drives through (its start, its path, and back to its start on a loop)
/// and the half width it sweeps, m.
fn swept_path(m: &crate::scenario::MoverSpec) -> (Vec<[f64; 2]>, f64) {
    let mut pts = vec![m.pos.value];
    pts.extend(m.path.iter().map(|q| q.value));
    if m.mode == crate::scenario::PathMode::Loop {
        pts.push(m.pos.value);
    }
    (pts, m.size.map_or(1.5, |s| 0.5 * s[0].max(s[1])))
}

/// A drawn building (moved or grown) is checked against everything, moved or not: it stays
/// on the ground, 0.5 m clear of other buildings, beds, the pad, no-fly zones and every thing,
/// person and vehicle on the ground; no mover's path crosses it; no waypoint (with the
/// drone's clearance) is inside it, unless the waypoint serves it.
fn drawn_buildings(
    sc: &Scenario,
    e: &Entities,
    drawn: &HashSet<String>,
    buildings: &[(&str, Block)],
    beds: &[(&str, Block)],
    discs: &[(&str, [f64; 2], f64)],
) -> Result<(), String> {
    const GAP: f64 = 0.5;
    let clear = sc.params.drone_radius_m + sc.params.segment_margin_m;
    let half_ground = [sc.ground_size[0] / 2.0, sc.ground_size[1] / 2.0];
    for (id, blk) in buildings {
        if !drawn.contains(*id) {
            continue;
        }
        let c = blk.c;
        if c[0].abs() + blk.half[0] > half_ground[0] || c[1].abs() + blk.half[1] > half_ground[1] {
            return Err(format!("building `{id}` at {c:?} is off the ground"));
        }
        let grown = |o: &Block, gap: f64| {
            (o.c[0] - c[0]).abs() < o.half[0] + blk.half[0] + gap
                && (o.c[1] - c[1]).abs() < o.half[1] + blk.half[1] + gap
        };
        for (o, other) in buildings.iter().chain(beds) {
            if o != id && grown(other, GAP) {
                return Err(format!("building `{id}` at {c:?} overlaps `{o}`"));
            }
        }
        let pad = Block::of(sc.pad.pos, [sc.pad.size, sc.pad.size], 0.0);
        if grown(&pad, 2.0 * clear) {
            return Err(format!("building `{id}` at {c:?} overlaps the pad"));
        }
        for z in &e.zones {
            if z.kind == ZoneKind::NoFly {
                let zb = Block::of(
                    [(z.min[0] + z.max[0]) / 2.0, (z.min[1] + z.max[1]) / 2.0],
                    [z.max[0] - z.min[0], z.max[1] - z.min[1]],
                    z.ceiling_m,
                );
                if grown(&zb, GAP) {
                    return Err(format!(
                        "building `{id}` at {c:?} overlaps the no-fly zone `{}`",
                        z.id
                    ));
                }
            }
        }
        for (o, oc, r) in discs {
            if blk.overlaps(*oc, r + GAP) {
                return Err(format!("building `{id}` at {c:?} overlaps `{o}`"));
            }
        }
        for m in e.vehicles.iter().chain(&e.people) {
            let (pts, half_width) = swept_path(m);
            let crosses = pts.windows(2).any(|w| {
                let len = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
                let n = (len / 0.5).ceil().max(1.0) as usize;
                (0..=n).any(|k| {
                    let t = k as f64 / n as f64;
                    let p = [
                        w[0][0] + t * (w[1][0] - w[0][0]),
                        w[0][1] + t * (w[1][1] - w[0][1]),
                    ];
                    blk.overlaps(p, half_width + GAP)
                })
            });
            if crosses {
                return Err(format!(
                    "building `{id}` at {c:?} is on the path of `{}`",
                    m.id
                ));
            }
        }
        for w in &e.waypoints {
            if blk.overlaps([w.pos[0], w.pos[1]], clear) && w.pos[2] - clear < blk.top {
                return Err(format!(
                    "building `{id}` at {c:?} holds the waypoint `{}`",
                    w.id
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(src: &str) -> Result<(), String> {
        numbers(Path::new("m.toml"), src).map_err(|e| e.to_string())
    }

    #[test]
    fn nan_and_inf_are_refused_with_their_place() {
        assert_eq!(
            check("[params]\nmax_speed_h = nan\n").unwrap_err(),
            "m.toml:2:15: field `params.max_speed_h`: must be a finite number, found nan"
        );
        let e = check("[[packages]]\nid = \"p\"\npos = [1.0, -inf]\n").unwrap_err();
        assert!(
            e.starts_with("m.toml:3:13: field `packages.pos`: must be a finite"),
            "{e}"
        );
    }

    #[test]
    fn ranges_follow_the_field() {
        assert!(check("[params]\nmax_speed_v = 3.0\ndrone_radius_m = 0.4\n").is_ok());
        let e = check("[params]\nmax_speed_v = 0\n").unwrap_err();
        assert!(
            e.contains("`params.max_speed_v`: must be between 0.5 and 20 m/s, found 0"),
            "{e}"
        );
        let e = check("[[add.buildings]]\nheight = -2.0\n").unwrap_err();
        assert!(
            e.contains("`add.buildings.height`: must be greater than 0"),
            "{e}"
        );
        let e = check("[[set]]\nid = \"car1\"\nspeed_mps = -1.0\n").unwrap_err();
        assert!(e.contains("m.toml:3:13: field `set.speed_mps`"), "{e}");
        // Unknown keys are left to serde; ids and seeds are not ranged.
        assert!(check("seed = 18446744073709551615\n").is_ok());
    }
}
