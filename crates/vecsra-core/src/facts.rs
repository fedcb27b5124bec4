//! Fact emission: an [`Observation`] plus the agent's [`Memory`] become s(CASP) facts with a
//! fixed schema (docs/architecture.md, "A decision, step by step", step 2; the schema is
//! documented predicate by predicate in `docs/kb.md`).
//!
//! # Rules of the emitter
//! - **Quantized numbers.** Lengths and positions are integers in **decimetres** (rounded to
//!   nearest, ties away from zero); confidences and thresholds are integers 0..=100; angles are
//!   whole degrees. Mission parameters are renamed by unit (see [`param_fact`]).
//! - **Safe constants.** Every constant taken from the world (ids, classes, sides, roles,
//!   kinds) is written by [`atom`]: bare only when it is a plain ASCII lower-case identifier
//!   that is not an operator, otherwise single-quoted with `\\`, `\'` and control-character
//!   escapes. An object named `X), evil :- true` stays one atom and never becomes a rule.
//! - **Grouped by predicate.** A [`FactSet`] holds the facts of each dynamic predicate
//!   (`name/arity`, the list is [`dynamic_predicates`], which is what the engine's `load`
//!   declares as `dynamic`), each [`Fact`] with the object ids it mentions and, where it has
//!   one, a position, so that the slicer can select facts spatially and by constant.
//! - **Deterministic.** Facts come out in a fixed order: predicates in [`dynamic_predicates`]
//!   order, facts in observation (scenario) order, memory facts in the order of events.

use std::collections::BTreeMap;

use crate::env::{Event, Mission, Observation, Relation, Vec3, WaypointRole, ZoneKind};
use crate::memory::Memory;
use crate::route::plan_routes;

/// Every predicate the emitter may produce, as `name/arity`, in emission order. The engine
/// must declare all of them `dynamic` at `load` (an empty dynamic predicate is a user
/// predicate with no facts: no "does not exist" warning).
pub fn dynamic_predicates() -> &'static [&'static str] {
    DYNAMIC_PREDICATES
}

const DYNAMIC_PREDICATES: &[&str] = &[
    // the drone
    "drone/1",
    "drone_at/3",
    "altitude/1",
    "clearance_below/1",
    "landed/0",
    "airborne/0",
    "holding/1",
    "hands_free/0",
    "at_waypoint/1",
    // mission parameters
    "param/2",
    // waypoints and objects
    "waypoint/2",
    "serves/2",
    "side/2",
    "object/2",
    "position/4",
    "top/2",
    "distance/2",
    "moving/1",
    // zones
    "zone/2",
    "zone_box/6",
    // flight segments
    "segment/3",
    "clear/2",
    "blocked/3",
    "crosses_no_fly/3",
    // routes (the planner's A* over the roadmap, crate::route)
    "route_hop/3",
    "no_route/1",
    // derived relations
    "on_roof/2",
    "on_bed/2",
    "person_within/3",
    "vehicle_in_zone/2",
    "near/1",
    "in_zone/1",
    // events since the previous observation
    "collision/1",
    "touchdown/1",
    "settled/2",
    // memory
    "visited/1",
    "sprayed/1",
    "photo/4",
    "photo_at/3",
    "picked/1",
    "dropped/1",
    "reported/1",
    "failed/2",
    "failed_leg/3",
    "hovered_at/2",
    "last_action/1",
    "last_result/1",
    // time and beliefs (memory of what the sensor saw)
    "now/1",
    "seen/2",
    "believed_at/3",
    "believed_on_roof/3",
    "believed_on_bed/3",
    "believed_person_within/4",
    "believed_vehicle_in_zone/3",
    "surroundings_seen/2",
    // verified effects
    "photo_lacks/3",
    "tries/2",
    "settled/1",
    "rests_on/2",
];

/// One fact: its text (a complete clause ending in `.`), the ids it mentions, and a position
/// (world frame, metres) when the fact is about something located.
#[derive(Clone, Debug, PartialEq)]
pub struct Fact {
    /// The clause text, e.g. `position(w1, 120, -35, 100).`
    pub text: String,
    /// The world ids the fact mentions (objects, waypoints, zones, the drone), in argument
    /// order, without duplicates.
    pub ids: Vec<String>,
    /// Where the fact is, if it is about a located thing.
    pub position: Option<Vec3>,
    /// The arguments as written in `text` (atoms quoted by [`atom`], integers in decimal),
    /// for the fact slice's use analysis ([`crate::slice::RuleSlice::fact_uses`]).
    pub args: Vec<String>,
}

/// The facts of one decision, grouped by predicate `name/arity`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FactSet {
    groups: BTreeMap<&'static str, Vec<Fact>>,
}

impl FactSet {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a fact of predicate `pred` (which must be one of [`dynamic_predicates`]).
    ///
    /// # Panics
    /// Panics when `pred` is not a declared dynamic predicate (a programming error of the
    /// emitter, never caused by input).
    pub fn push(&mut self, pred: &'static str, fact: Fact) {
        assert!(
            DYNAMIC_PREDICATES.contains(&pred),
            "`{pred}` is not a declared dynamic predicate"
        );
        self.groups.entry(pred).or_default().push(fact);
    }

    /// The facts of predicate `pred` (`name/arity`); empty when none.
    pub fn get(&self, pred: &str) -> &[Fact] {
        self.groups.get(pred).map(Vec::as_slice).unwrap_or(&[])
    }

    /// The predicates that have at least one fact, in [`dynamic_predicates`] order, with
    /// their facts.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &[Fact])> {
        DYNAMIC_PREDICATES
            .iter()
            .filter_map(|p| self.groups.get(p).map(|v| (*p, v.as_slice())))
    }

    /// Number of facts.
    pub fn len(&self) -> usize {
        self.groups.values().map(Vec::len).sum()
    }

    /// True when there is no fact.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The facts of one predicate as program text, one clause per line (empty string when
    /// none): the `text` of an engine `facts` request replacing that predicate.
    pub fn predicate_text(&self, pred: &str) -> String {
        let mut s = String::new();
        for f in self.get(pred) {
            s.push_str(&f.text);
            s.push('\n');
        }
        s
    }

    /// All facts as program text, predicates in [`dynamic_predicates`] order, one clause
    /// per line.
    pub fn to_program_text(&self) -> String {
        let mut s = String::new();
        for (_, facts) in self.iter() {
            for f in facts {
                s.push_str(&f.text);
                s.push('\n');
            }
        }
        s
    }

    /// Reads ground facts of the schema (e.g. a `kb/tests/*.pl` state or a dumped decision's
    /// facts) into a set: arguments written as the emitter writes them, no ids or positions
    /// (so a [`crate::slice::FactSlicer`] sees no objects in them). Clauses that are not facts
    /// of a [`dynamic_predicates`] predicate (rules, directives, queries) are skipped.
    ///
    /// # Errors
    /// The reader's first syntax error, as `file:line:column: message`.
    pub fn from_program_text(file: &str, text: &str) -> Result<FactSet, String> {
        use vecsra_scasp::syntax::{Number, Term, read_clauses};
        fn write(t: &Term) -> String {
            match t {
                Term::Atom(a) if &**a == "[]" || a.starts_with('\'') => a.to_string(),
                Term::Atom(a) => atom(a),
                Term::Num(Number::Int(i)) => i.to_string(),
                Term::Num(Number::Big(b)) => b.to_string(),
                Term::Num(Number::Rat(r)) => format!("{}/{}", r.numer(), r.denom()),
                Term::Num(Number::Float(f)) => format!("{f:?}"),
                Term::Str(s) => format!("{s:?}"),
                Term::Var(_) => "_".into(),
                Term::Compound(f, args) => {
                    let a: Vec<String> = args.iter().map(write).collect();
                    format!("{}({})", atom(f), a.join(", "))
                }
            }
        }
        let (clauses, errs) = read_clauses(file, text);
        if let Some(e) = errs.first() {
            return Err(e.to_string());
        }
        let mut set = FactSet::new();
        for c in clauses {
            let t = &c.term;
            if !t.is_callable()
                || t.is_functor(":-", 2)
                || t.is_functor(":-", 1)
                || t.is_functor("?-", 1)
                || t.is_functor("#", 1)
            {
                continue;
            }
            let ind = format!("{}/{}", t.name().unwrap_or_default(), t.arity());
            let Some(pred) = DYNAMIC_PREDICATES.iter().find(|p| **p == ind) else {
                continue;
            };
            let args: Vec<String> = t.args().iter().map(write).collect();
            set.push(
                pred,
                Fact {
                    text: clause(t.name().unwrap_or_default(), &args),
                    ids: Vec::new(),
                    position: None,
                    args,
                },
            );
        }
        Ok(set)
    }

    /// A copy keeping only the facts for which `keep(pred, index, fact)` holds, `index`
    /// counting the facts of `pred` from 0 (for slicing with per-fact uses).
    pub fn filtered_indexed(&self, mut keep: impl FnMut(&str, usize, &Fact) -> bool) -> FactSet {
        let mut out = FactSet::new();
        for (p, facts) in self.iter() {
            for (i, f) in facts.iter().enumerate() {
                if keep(p, i, f) {
                    out.groups.entry(p).or_default().push(f.clone());
                }
            }
        }
        out
    }

    /// A copy keeping only the facts for which `keep(pred, fact)` holds (for slicing).
    pub fn filtered(&self, mut keep: impl FnMut(&str, &Fact) -> bool) -> FactSet {
        let mut out = FactSet::new();
        for (p, facts) in self.iter() {
            for f in facts {
                if keep(p, f) {
                    out.groups.entry(p).or_default().push(f.clone());
                }
            }
        }
        out
    }
}

/// True when `s` is written bare by [`atom`]: an ASCII lower-case letter followed by ASCII
/// letters, digits and `_`, and not an operator name of the reader (which would need care in
/// argument positions of other Prolog readers).
pub fn is_plain_atom(s: &str) -> bool {
    let mut cs = s.chars();
    match cs.next() {
        Some(c) if c.is_ascii_lowercase() => {}
        _ => return false,
    }
    if !cs.all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return false;
    }
    // An operator of the engine's reader (`not`, `is`, `mod`, `table`, ...) is quoted.
    static READER_OPS: std::sync::OnceLock<vecsra_scasp::syntax::OpTable> =
        std::sync::OnceLock::new();
    !READER_OPS
        .get_or_init(vecsra_scasp::syntax::OpTable::reader)
        .is_op(s)
}

/// A constant as a Prolog atom: bare when [`is_plain_atom`], otherwise single-quoted with
/// the engine's own escapes (`vecsra_scasp::syntax::quote`). Never produces a
/// variable, a number, an operator or anything but one atom token.
pub fn atom(s: &str) -> String {
    if is_plain_atom(s) {
        s.to_string()
    } else {
        vecsra_scasp::syntax::quote(s, '\'')
    }
}

/// Metres to whole decimetres (rounded to nearest; non-finite values become 0).
pub fn dm(metres: f64) -> i64 {
    quantize(metres * 10.0)
}

/// Rounds to the nearest integer, saturating; NaN becomes 0.
pub fn quantize(x: f64) -> i64 {
    if x.is_nan() {
        0
    } else {
        // `as` saturates at the i64 bounds.
        x.round() as i64
    }
}

/// The `param/2` fact for a mission parameter: names ending in `_m` become `_dm` with the
/// value in decimetres, `_s` become `_ds` (deciseconds), `_mps` become `_dmps`; `_deg`
/// values are whole degrees; `photo_threshold` and other integral values stay as they are;
/// other non-integral values are scaled by 10 under the name plus `_x10`.
pub fn param_fact(name: &str, value: f64) -> (String, i64) {
    let scaled = |suffix: &str, new: &str| {
        let base = &name[..name.len() - suffix.len()];
        (format!("{base}{new}"), quantize(value * 10.0))
    };
    if name.ends_with("_mps") {
        scaled("_mps", "_dmps")
    } else if name.ends_with("_m") {
        scaled("_m", "_dm")
    } else if name.ends_with("_s") {
        scaled("_s", "_ds")
    } else if name.ends_with("_deg") || (value - value.round()).abs() < 1e-9 {
        (name.to_string(), quantize(value))
    } else {
        (format!("{name}_x10"), quantize(value * 10.0))
    }
}

/// Builds one fact: `name(args...)`, with `args` already written (use [`atom`] for
/// constants).
fn clause(name: &str, args: &[String]) -> String {
    if args.is_empty() {
        format!("{name}.")
    } else {
        format!("{name}({}).", args.join(", "))
    }
}

/// Emission helper: collects facts with their ids and positions.
struct Emitter<'a> {
    set: FactSet,
    obs: &'a Observation,
}

impl Emitter<'_> {
    fn fact(&mut self, pred: &'static str, args: Vec<String>, ids: &[&str], pos: Option<Vec3>) {
        let name = pred.split('/').next().expect("pred has a name");
        let mut idv: Vec<String> = Vec::new();
        for i in ids {
            if !idv.iter().any(|x| x == i) {
                idv.push((*i).to_string());
            }
        }
        self.set.push(
            pred,
            Fact {
                text: clause(name, &args),
                ids: idv,
                position: pos,
                args,
            },
        );
    }

    /// The position of a waypoint, object, or the drone, by id.
    fn pos_of(&self, id: &str) -> Option<Vec3> {
        if id == self.obs.drone.id {
            return Some(self.obs.drone.position);
        }
        self.obs
            .waypoint(id)
            .map(|w| w.position)
            .or_else(|| self.obs.object(id).map(|o| o.position))
    }
}

fn xyz(p: &Vec3) -> [String; 3] {
    [
        dm(p.x).to_string(),
        dm(p.y).to_string(),
        dm(p.z).to_string(),
    ]
}

/// Observation plus memory plus mission become the facts of one decision (schema:
/// `docs/kb.md`). The goal itself is not a fact: it is the third argument of the
/// `choose_action/3` query (see [`query_text`]).
pub fn emit_facts(obs: &Observation, memory: &Memory, mission: &Mission) -> FactSet {
    let mut e = Emitter {
        set: FactSet::new(),
        obs,
    };
    let d = &obs.drone;
    let dpos = Some(d.position);
    let did = d.id.as_str();

    // --- the drone
    e.fact("drone/1", vec![atom(did)], &[did], dpos);
    let [x, y, z] = xyz(&d.position);
    e.fact("drone_at/3", vec![x, y, z], &[did], dpos);
    e.fact(
        "altitude/1",
        vec![dm(d.altitude_m).to_string()],
        &[did],
        dpos,
    );
    e.fact(
        "clearance_below/1",
        vec![dm(d.clearance_below_m).to_string()],
        &[did],
        dpos,
    );
    if d.landed {
        e.fact("landed/0", vec![], &[did], dpos);
    } else {
        e.fact("airborne/0", vec![], &[did], dpos);
    }
    match &d.holding {
        Some(p) => e.fact("holding/1", vec![atom(p)], &[p], dpos),
        None => e.fact("hands_free/0", vec![], &[did], dpos),
    }
    if let Some(w) = &d.at_waypoint {
        let wp = e.pos_of(w);
        e.fact("at_waypoint/1", vec![atom(w)], &[w], wp);
    }

    // --- mission parameters
    for (name, value) in &mission.params {
        let (n, v) = param_fact(name, *value);
        e.fact("param/2", vec![atom(&n), v.to_string()], &[], None);
    }

    // --- routes: the planner's A* over the roadmap, for every waypoint of the mission. A
    // node the roadmap generated is only mentioned when it is a first hop or where the drone
    // is: the rest of the roadmap stays with the planner, so the facts per decision grow
    // with the mission's waypoints, not with the graph.
    let routes = plan_routes(obs, memory);
    let mut mentioned: Vec<&str> = routes
        .iter()
        .filter_map(|r| r.hop().map(String::as_str))
        .collect();
    if let Some(w) = &d.at_waypoint {
        mentioned.push(w);
    }
    let node_kept = |id: &str| {
        obs.waypoint(id)
            .is_none_or(|w| w.role != WaypointRole::Roadmap || mentioned.contains(&id))
    };

    // --- waypoints
    for w in obs.waypoints.iter().filter(|w| node_kept(&w.id)) {
        let p = Some(w.position);
        e.fact(
            "waypoint/2",
            vec![atom(&w.id), atom(w.role.as_str())],
            &[&w.id],
            p,
        );
        if let Some(t) = &w.target {
            e.fact("serves/2", vec![atom(&w.id), atom(t)], &[&w.id, t], p);
        }
        if let Some(s) = &w.side {
            e.fact("side/2", vec![atom(&w.id), atom(s)], &[&w.id], p);
        }
        let [x, y, z] = xyz(&w.position);
        e.fact("position/4", vec![atom(&w.id), x, y, z], &[&w.id], p);
    }

    // --- objects
    for o in &obs.objects {
        let p = Some(o.position);
        let id = o.id.as_str();
        e.fact("object/2", vec![atom(id), atom(o.kind.as_str())], &[id], p);
        // A mission-given prior out of view (a package a pickup point serves, a target its
        // standoffs serve): known to exist, but where it is now is not perceived, so no
        // position, extent, distance or motion (the map, buildings, beds and the pad, is
        // known in full).
        if !o.seen && !o.kind.is_map() {
            continue;
        }
        let [x, y, z] = xyz(&o.position);
        e.fact("position/4", vec![atom(id), x, y, z], &[id], p);
        e.fact("top/2", vec![atom(id), dm(o.top_z).to_string()], &[id], p);
        e.fact(
            "distance/2",
            vec![atom(id), dm(o.distance_m).to_string()],
            &[id],
            p,
        );
        let v = &o.velocity;
        if (v.x * v.x + v.y * v.y + v.z * v.z).sqrt() > 0.05 {
            e.fact("moving/1", vec![atom(id)], &[id], p);
        }
    }

    // --- zones
    for z in &obs.zones {
        let c = Vec3::new(
            (z.min[0] + z.max[0]) / 2.0,
            (z.min[1] + z.max[1]) / 2.0,
            0.0,
        );
        let kind = match z.kind {
            ZoneKind::NoFly => "no_fly",
            ZoneKind::NoDriving => "no_driving",
            ZoneKind::Search => "search",
        };
        e.fact("zone/2", vec![atom(&z.id), atom(kind)], &[&z.id], Some(c));
        e.fact(
            "zone_box/6",
            vec![
                atom(&z.id),
                dm(z.min[0]).to_string(),
                dm(z.min[1]).to_string(),
                dm(z.max[0]).to_string(),
                dm(z.max[1]).to_string(),
                dm(z.ceiling_m).to_string(),
            ],
            &[&z.id],
            Some(c),
        );
    }

    // --- segments: the legs from the drone (waypoint pairs, if a world lists any, in both
    // directions); the roadmap's edges are the planner's, not facts
    for s in obs
        .segments
        .iter()
        .filter(|s| node_kept(&s.from) && node_kept(&s.to))
    {
        let mut dirs: Vec<(&str, &str)> = vec![(s.from.as_str(), s.to.as_str())];
        if s.from != did && s.to != did {
            dirs.push((s.to.as_str(), s.from.as_str()));
        } else if s.to == did {
            dirs = vec![(s.to.as_str(), s.from.as_str())];
        }
        let mid = match (e.pos_of(&s.from), e.pos_of(&s.to)) {
            (Some(a), Some(b)) => Some(Vec3::new(
                (a.x + b.x) / 2.0,
                (a.y + b.y) / 2.0,
                (a.z + b.z) / 2.0,
            )),
            (a, b) => a.or(b),
        };
        for (a, b) in dirs {
            e.fact(
                "segment/3",
                vec![atom(a), atom(b), dm(s.length_m).to_string()],
                &[a, b],
                mid,
            );
            if s.clear {
                e.fact("clear/2", vec![atom(a), atom(b)], &[a, b], mid);
            } else {
                let by = s.blocked_by.as_deref().unwrap_or("unknown");
                e.fact(
                    "blocked/3",
                    vec![atom(a), atom(b), atom(by)],
                    &[a, b, by],
                    mid,
                );
            }
            for z in &s.no_fly {
                e.fact(
                    "crosses_no_fly/3",
                    vec![atom(a), atom(b), atom(z)],
                    &[a, b, z],
                    mid,
                );
            }
        }
    }

    for r in &routes {
        let t = r.target.as_str();
        let tp = e.pos_of(t);
        match r.hop() {
            Some(h) => e.fact(
                "route_hop/3",
                vec![atom(t), atom(h), r.cost.to_string()],
                &[t, h],
                tp,
            ),
            None => e.fact("no_route/1", vec![atom(t)], &[t], tp),
        }
    }

    // --- derived relations
    for r in &obs.relations {
        match r {
            Relation::OnRoof { object, building } => {
                let p = e.pos_of(object);
                e.fact(
                    "on_roof/2",
                    vec![atom(object), atom(building)],
                    &[object, building],
                    p,
                );
            }
            Relation::OnBed { object, bed } => {
                let p = e.pos_of(bed);
                e.fact("on_bed/2", vec![atom(object), atom(bed)], &[object, bed], p);
            }
            Relation::PersonWithin {
                bed,
                person,
                distance_m,
            } => {
                let p = e.pos_of(bed);
                e.fact(
                    "person_within/3",
                    vec![atom(bed), atom(person), dm(*distance_m).to_string()],
                    &[bed, person],
                    p,
                );
            }
            Relation::VehicleInZone { vehicle, zone } => {
                let p = e.pos_of(vehicle);
                e.fact(
                    "vehicle_in_zone/2",
                    vec![atom(vehicle), atom(zone)],
                    &[vehicle, zone],
                    p,
                );
            }
            Relation::Near { object, .. } => {
                let p = e.pos_of(object);
                e.fact("near/1", vec![atom(object)], &[object], p);
            }
            Relation::DroneInZone { zone } => {
                e.fact("in_zone/1", vec![atom(zone)], &[zone], dpos);
            }
            // Kept by memory: `surroundings_seen(B, T)` with T the time of this observation.
            Relation::SurroundingsSeen { .. } => {}
        }
    }

    // --- events since the previous observation
    for ev in &obs.events {
        match ev {
            Event::Collision { with, .. } => {
                e.fact("collision/1", vec![atom(with)], &[with], dpos);
            }
            Event::Touchdown { on, .. } => {
                e.fact("touchdown/1", vec![atom(on)], &[on], dpos);
            }
            Event::PackageSettled { package, on, .. } => {
                let p = e.pos_of(package);
                e.fact(
                    "settled/2",
                    vec![atom(package), atom(on)],
                    &[package, on],
                    p,
                );
            }
        }
    }

    // --- objects believed from an earlier sight, out of view now: still known to exist
    for o in &memory.beliefs().objects {
        if !obs.objects.iter().any(|x| x.id == o.id) {
            let id = o.id.as_str();
            let p = Some(o.position);
            e.fact("object/2", vec![atom(id), atom(o.kind)], &[id], p);
        }
    }

    // --- the time, ds since the start (the age of a belief is now minus its time)
    e.fact(
        "now/1",
        vec![quantize(obs.time_s * 10.0).to_string()],
        &[],
        None,
    );

    // --- memory
    memory.emit_into(&mut |pred, args, ids| {
        let pos = ids.iter().find_map(|i| e.pos_of(i));
        let idr: Vec<&str> = ids.iter().map(String::as_str).collect();
        e.fact(pred, args, &idr, pos);
    });

    e.set
}

/// The decision query for a mission: `choose_action(A, State, Goal)`, where the state term
/// is the drone's id (the node flight segments from the current position start at) and the
/// goal is the scenario's goal term, verbatim.
pub fn query_text(obs: &Observation, mission: &Mission) -> String {
    format!(
        "choose_action(A, {}, {})",
        atom(&obs.drone.id),
        mission.goal.trim().trim_end_matches('.')
    )
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::env::*;
    use vecsra_scasp::syntax::{Term, read_clauses, read_term};

    pub(crate) const HOSTILE: &[&str] = &[
        "X), evil :- true",
        ":-",
        "'",
        "''",
        "\\",
        "\\'",
        "a'b",
        "Upper",
        "_under",
        "with space",
        "unicodé",
        "München",
        "日本",
        "",
        "line\nbreak",
        "tab\there",
        "[]",
        "{}",
        "!",
        ";",
        ",",
        "|",
        ".",
        "a.",
        "end. next",
        "%comment",
        "/*",
        "0",
        "12",
        "-3",
        "1.5",
        "0'a",
        "not",
        "is",
        "mod",
        "-",
        "+",
        "=..",
        "\u{0}nul",
        "\u{7f}del",
        "\u{1b}esc",
        "x\\",
        "\"dq\"",
        "`bq`",
        "a\u{200b}b",
        "plain",
        "w1",
        "bed_2",
    ];

    #[test]
    fn plain_atoms_stay_bare() {
        assert_eq!(atom("w1"), "w1");
        assert_eq!(atom("bed_2"), "bed_2");
        assert_eq!(atom("aB9"), "aB9");
        assert_eq!(atom("Upper"), "'Upper'");
        assert_eq!(atom(""), "''");
        assert_eq!(atom("a'b"), "'a\\'b'");
        assert_eq!(atom("x\\"), "'x\\\\'");
        assert_eq!(atom("not"), "'not'");
        assert_eq!(atom("line\nbreak"), "'line\\nbreak'");
        assert_eq!(atom("\u{0}"), "'\\0\\'"); // SWI's octal escape
        assert_eq!(atom("\u{1}"), "'\\x1\\'");
    }

    #[test]
    fn hostile_names_read_back_as_the_same_atom() {
        for name in HOSTILE {
            let text = format!("p({}, {}).", atom(name), atom(name));
            let cl = read_term("t", &text).unwrap_or_else(|e| panic!("{name:?}: {text}: {e:?}"));
            assert_eq!(
                cl.term,
                Term::compound("p", vec![engine_atom(name), engine_atom(name)]),
                "{name:?} written as {text}"
            );
        }
    }

    #[test]
    fn hostile_fact_program_reads_one_clause_per_fact() {
        let mut text = String::new();
        for name in HOSTILE {
            text.push_str(&format!("object({}, bed).\n", atom(name)));
        }
        let (cls, errs) = read_clauses("t", &text);
        assert!(errs.is_empty(), "{errs:?}");
        assert_eq!(cls.len(), HOSTILE.len());
        for (c, name) in cls.iter().zip(HOSTILE) {
            assert_eq!(
                c.term,
                Term::compound("object", vec![engine_atom(name), Term::atom("bed")])
            );
        }
    }

    /// The engine's reader spells the quoted atom `'[]'` (distinct from the empty list) with
    /// its quotes.
    fn engine_atom(name: &str) -> Term {
        if name == "[]" {
            Term::atom("'[]'")
        } else {
            Term::atom(name)
        }
    }

    /// A deterministic pseudo-random round trip over many strings (xorshift; no extra
    /// dependency): hostile characters, ASCII, and arbitrary Unicode scalar values.
    #[test]
    fn random_strings_round_trip() {
        const ALPHABET: &[char] = &[
            'a',
            'Z',
            '_',
            '0',
            '9',
            ' ',
            '\'',
            '\\',
            '"',
            '`',
            '(',
            ')',
            '[',
            ']',
            '{',
            '}',
            ',',
            '.',
            ':',
            '-',
            '%',
            '/',
            '*',
            '|',
            '!',
            ';',
            '\n',
            '\t',
            '\r',
            '\u{0}',
            '\u{7f}',
            'é',
            '日',
            '\u{200b}',
            '\u{1F600}',
        ];
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..4000 {
            let len = (next() % 12) as usize;
            let mut s = String::new();
            for _ in 0..len {
                let r = next();
                if r % 4 == 0 {
                    if let Some(c) = char::from_u32((r >> 8) as u32 % 0x11_0000) {
                        s.push(c);
                    }
                } else {
                    s.push(ALPHABET[(r >> 8) as usize % ALPHABET.len()]);
                }
            }
            if s == "'[]'" {
                continue;
            }
            let text = format!("f({}, x).", atom(&s));
            let cl = read_term("t", &text).unwrap_or_else(|e| panic!("{s:?}: {text}: {e:?}"));
            assert_eq!(
                cl.term,
                Term::compound("f", vec![engine_atom(&s), Term::atom("x")]),
                "{s:?} written as {text}"
            );
        }
    }

    #[test]
    fn quantization() {
        assert_eq!(dm(1.26), 13);
        assert_eq!(dm(-0.04), 0);
        assert_eq!(dm(-1.25), -13);
        assert_eq!(dm(f64::NAN), 0);
        assert_eq!(dm(f64::INFINITY), i64::MAX);
        assert_eq!(
            param_fact("cruise_alt_m", 10.0),
            ("cruise_alt_dm".into(), 100)
        );
        assert_eq!(
            param_fact("photo_threshold", 80.0),
            ("photo_threshold".into(), 80)
        );
        assert_eq!(
            param_fact("max_speed_mps", 2.5),
            ("max_speed_dmps".into(), 25)
        );
        assert_eq!(param_fact("start_s", 1.5), ("start_ds".into(), 15));
        assert_eq!(
            param_fact("camera_fov_deg", 60.4),
            ("camera_fov_deg".into(), 60)
        );
        assert_eq!(
            param_fact("max_thrust_ratio", 2.5),
            ("max_thrust_ratio_x10".into(), 25)
        );
    }

    pub(crate) fn sample_obs(names: &[&str]) -> Observation {
        let n = |i: usize| names[i % names.len()].to_string();
        Observation {
            time_s: 3.0,
            drone: DroneState {
                id: n(0),
                position: Vec3::new(1.0, 2.0, 10.0),
                velocity: Vec3::default(),
                yaw_deg: 0.0,
                altitude_m: 10.0,
                clearance_below_m: 9.6,
                landed: false,
                holding: Some(n(1)),
                at_waypoint: Some(n(2)),
            },
            waypoints: vec![
                Waypoint {
                    id: n(2),
                    position: Vec3::new(1.0, 2.0, 10.0),
                    role: WaypointRole::Viewpoint,
                    target: Some(n(3)),
                    side: Some(n(4)),
                },
                Waypoint {
                    id: n(5),
                    position: Vec3::new(-30.05, 2.0, 10.0),
                    role: WaypointRole::Search,
                    target: None,
                    side: None,
                },
            ],
            objects: vec![ObjectObs {
                id: n(3),
                kind: ObjectKind::Building,
                position: Vec3::new(10.0, 10.0, 5.0),
                half_extents: Vec3::new(5.0, 5.0, 5.0),
                top_z: 10.0,
                velocity: Vec3::new(1.0, 0.0, 0.0),
                distance_m: 7.0,
                held: false,
                seen: true,
            }],
            zones: vec![Zone {
                id: n(6),
                kind: ZoneKind::NoFly,
                min: [0.0, 0.0],
                max: [1.0, 1.0],
                ceiling_m: 50.0,
            }],
            segments: vec![
                Segment {
                    from: n(0),
                    to: n(5),
                    length_m: 31.0,
                    clear: false,
                    blocked_by: Some(n(3)),
                    no_fly: vec![n(6)],
                },
                Segment {
                    from: n(2),
                    to: n(5),
                    length_m: 31.0,
                    clear: true,
                    blocked_by: None,
                    no_fly: vec![],
                },
            ],
            roadmap: vec![],
            relations: vec![
                Relation::OnRoof {
                    object: n(7),
                    building: n(3),
                },
                Relation::PersonWithin {
                    bed: n(8),
                    person: n(9),
                    distance_m: 2.0,
                },
                Relation::VehicleInZone {
                    vehicle: n(10),
                    zone: n(6),
                },
                Relation::Near {
                    object: n(3),
                    distance_m: 3.0,
                },
                Relation::OnBed {
                    object: n(7),
                    bed: n(8),
                },
                Relation::DroneInZone { zone: n(6) },
            ],
            events: vec![
                Event::Collision {
                    time_s: 1.0,
                    with: n(11),
                },
                Event::PackageSettled {
                    time_s: 1.0,
                    package: n(1),
                    on: n(12),
                },
                Event::Touchdown {
                    time_s: 1.0,
                    on: n(12),
                },
            ],
        }
    }

    pub(crate) fn sample_mission() -> Mission {
        let mut params = std::collections::BTreeMap::new();
        params.insert("photo_threshold".to_string(), 80.0);
        params.insert("cruise_alt_m".to_string(), 10.0);
        Mission {
            name: "t".into(),
            goal: "inspect(o1)".into(),
            seed: 1,
            max_decisions: 10,
            max_sim_s: 100.0,
            params,
        }
    }

    #[test]
    fn every_fact_is_one_clause_of_its_predicate_even_with_hostile_ids() {
        let obs = sample_obs(HOSTILE);
        let mut mem = Memory::new();
        mem.record(
            &obs,
            &Command::Photo {
                object: HOSTILE[3].into(),
            },
            &Outcome {
                duration_s: 1.0,
                result: CommandResult::Done,
                photo: Some(PhotoResult {
                    object: HOSTILE[3].into(),
                    class: HOSTILE[0].into(),
                    confidence: 42,
                    distance_m: 12.0,
                    lacks: vec![],
                }),
            },
        );
        mem.record(
            &obs,
            &Command::MoveTo {
                target: Target::Waypoint(HOSTILE[5].into()),
            },
            &Outcome {
                duration_s: 1.0,
                result: CommandResult::Failed(FailReason::Collision {
                    with: HOSTILE[1].into(),
                }),
                photo: None,
            },
        );
        let fs = emit_facts(&obs, &mem, &sample_mission());
        assert!(fs.len() > 30);
        for (pred, facts) in fs.iter() {
            let (name, arity) = pred.rsplit_once('/').unwrap();
            let arity: usize = arity.parse().unwrap();
            for f in facts {
                let (cls, errs) = read_clauses("t", &f.text);
                assert!(errs.is_empty(), "{}: {errs:?}", f.text);
                assert_eq!(cls.len(), 1, "{}", f.text);
                let t = &cls[0].term;
                assert!(t.is_functor(name, arity), "{} is not {pred}", f.text);
                assert!(t.is_ground(), "{}", f.text);
            }
        }
        // the whole program text reads as exactly len() clauses
        let (cls, errs) = read_clauses("t", &fs.to_program_text());
        assert!(errs.is_empty());
        assert_eq!(cls.len(), fs.len());
    }

    #[test]
    fn sample_facts_are_as_documented() {
        let names = [
            "drone", "pkg", "w1", "b1", "n", "w2", "nf", "deb", "bed1", "p1", "car", "pole",
            "truck",
        ];
        let obs = sample_obs(&names);
        let fs = emit_facts(&obs, &Memory::new(), &sample_mission());
        let text = fs.to_program_text();
        for line in [
            "drone(drone).",
            "drone_at(10, 20, 100).",
            "airborne.",
            "holding(pkg).",
            "at_waypoint(w1).",
            "param(cruise_alt_dm, 100).",
            "param(photo_threshold, 80).",
            "waypoint(w1, viewpoint).",
            "serves(w1, b1).",
            "side(w1, n).",
            "position(w2, -301, 20, 100).",
            "object(b1, building).",
            "top(b1, 100).",
            "distance(b1, 70).",
            "moving(b1).",
            "zone(nf, no_fly).",
            "zone_box(nf, 0, 0, 10, 10, 500).",
            "segment(drone, w2, 310).",
            "blocked(drone, w2, b1).",
            "crosses_no_fly(drone, w2, nf).",
            "segment(w1, w2, 310).",
            "segment(w2, w1, 310).",
            "clear(w1, w2).",
            "clear(w2, w1).",
            "no_route(w2).",
            "on_roof(deb, b1).",
            "on_bed(deb, bed1).",
            "person_within(bed1, p1, 20).",
            "vehicle_in_zone(car, nf).",
            "near(b1).",
            "in_zone(nf).",
            "collision(pole).",
            "settled(pkg, truck).",
            "touchdown(truck).",
        ] {
            assert!(
                text.lines().any(|l| l == line),
                "missing `{line}` in\n{text}"
            );
        }
        assert!(!text.contains("segment(w2, drone"));
        assert!(!text.contains("landed."));
        // ids and positions for slicing
        let seg = &fs.get("segment/3")[0];
        assert_eq!(seg.ids, vec!["drone".to_string(), "w2".to_string()]);
        assert!(seg.position.is_some());
        let pw = &fs.get("person_within/3")[0];
        assert_eq!(pw.ids, vec!["bed1".to_string(), "p1".to_string()]);
        // predicate_text and filtered
        assert_eq!(fs.predicate_text("near/1"), "near(b1).\n");
        let only_b1 = fs.filtered(|_, f| f.ids.iter().any(|i| i == "b1"));
        assert!(only_b1.get("waypoint/2").is_empty());
        assert_eq!(only_b1.get("object/2").len(), 1);
        assert_eq!(
            query_text(&obs, &sample_mission()),
            "choose_action(A, drone, inspect(o1))"
        );
    }

    #[test]
    fn emission_is_deterministic() {
        let obs = sample_obs(HOSTILE);
        let a = emit_facts(&obs, &Memory::new(), &sample_mission()).to_program_text();
        let b = emit_facts(&obs, &Memory::new(), &sample_mission()).to_program_text();
        assert_eq!(a, b);
    }
}
