//! The agent's memory of past events, its facts, and the mapping between action terms (what
//! the knowledge base answers for `A` in `choose_action(A, S, G)`) and [`Command`]s
//! (docs/architecture.md, "A decision, step by step", step 5; fact schema in `docs/kb.md`).
//!
//! # Action terms
//! Lengths are decimetres, as in the facts; hover times are whole seconds.
//!
//! | action term | command |
//! |---|---|
//! | `takeoff(AltDm)` | [`Command::Takeoff`] with `alt_m = AltDm / 10` |
//! | `land` | [`Command::Land`] |
//! | `move_to(W)` (an atom) | [`Command::MoveTo`] a [`Target::Waypoint`] |
//! | `move_to(point(X, Y, Z))` (numbers, dm) | [`Command::MoveTo`] a [`Target::Point`] |
//! | `photo(O)`, `spray(B)`, `pickup(O)`, `drop(O)` | the command of that name |
//! | `report(F)` (any ground term) | [`Command::Report`] with `finding` = `F` written canonically |
//! | `hover(Seconds)` | [`Command::Hover`] |
//! | `done` | no command: [`Action::Done`], the mission is complete |
//! | `infeasible(Why)` | no command: [`Action::Infeasible`], the goal cannot be reached |
//!
//! # Memory
//! [`Memory::record`] takes the observation the decision was made on, the command and its
//! outcome. It keeps, in event order: waypoints visited, beds sprayed, photos (attempt number,
//! class, confidence, and where they were taken), packages picked and dropped, findings
//! reported, failures (`failed(Action, Reason)` plus, for moves, the leg
//! `failed_leg(From, To, Reason)`), the seconds hovered at each waypoint
//! (`hovered_at(W, Seconds)`, for waiting budgets), and the last action with its result.
//!
//! # Beliefs
//! [`Memory::observe`] takes every observation before its decision and keeps what the sensor
//! saw, with the time (deciseconds since the start) it was last seen: each object seen, where
//! it was, the relations about it as last observed, and when the whole surroundings of a bed
//! were last in view. A relation belief about an object is revised only when that object is
//! seen again (then its relations are replaced by the ones observed now); a person believed
//! near a bed is dropped when the bed's whole surroundings are in view without that person.
//! Nothing is believed gone because it is out of view.

use std::fmt::Write as _;

use thiserror::Error;
use vecsra_scasp::syntax::{Number, Term, read_term};

use crate::env::{Command, CommandResult, Id, Observation, Outcome, Relation, Target, Vec3};
use crate::facts::{atom, dm, quantize};

/// What the knowledge base decided: a command for the drone, or that the mission is complete.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Send this command to the environment.
    Command(Command),
    /// `done`: the mission is complete; the agent stops.
    Done,
    /// `infeasible(Why)`: no correct plan reaches the goal (`Why`, written canonically);
    /// the drone is landed and the agent stops.
    Infeasible(String),
}

impl Action {
    /// The action as a term text (inverse of [`parse_action`]).
    pub fn term_text(&self) -> String {
        match self {
            Action::Command(c) => action_term(c),
            Action::Done => "done".into(),
            Action::Infeasible(why) => format!("infeasible({why})"),
        }
    }
}

/// Why an action term could not become a command.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ActionError {
    /// The text is not one Prolog term.
    #[error("action term `{text}` does not parse: {message}")]
    Syntax {
        /// The text given.
        text: String,
        /// The reader's message.
        message: String,
    },
    /// The term has unbound variables.
    #[error("action term `{text}` is not ground")]
    NotGround {
        /// The text given.
        text: String,
    },
    /// No action has this name and arity.
    #[error(
        "`{text}` is not a known action (expected takeoff/1, land, move_to/1, photo/1, spray/1, pickup/1, drop/1, report/1, hover/1, done or infeasible/1)"
    )]
    Unknown {
        /// The text given.
        text: String,
    },
    /// An argument has the wrong type.
    #[error("action term `{text}`: {detail}")]
    BadArgument {
        /// The text given.
        text: String,
        /// What was wrong.
        detail: String,
    },
}

/// An atom of the engine's reader back to the id it stands for (the reader keeps the quoted
/// atom `'[]'` apart from the empty list `[]`, spelling its name with the quotes).
fn atom_name(name: &str) -> &str {
    if name == "'[]'" { "[]" } else { name }
}

/// Writes a ground term canonically: atoms through [`atom`], compounds in functional
/// notation `f(a, b)`, proper lists as `[a, b]`, integers in decimal. Returns `None` for a
/// term with variables.
pub fn write_ground(t: &Term) -> Option<String> {
    let mut s = String::new();
    write_into(t, &mut s).then_some(s)
}

fn write_into(t: &Term, out: &mut String) -> bool {
    match t {
        Term::Var(_) => false,
        Term::Atom(a) if &**a == "[]" => {
            out.push_str("[]");
            true
        }
        Term::Atom(a) => {
            out.push_str(&atom(atom_name(a)));
            true
        }
        Term::Num(n) => {
            write_number(n, out);
            true
        }
        Term::Str(s) => {
            out.push_str(&vecsra_scasp::syntax::quote(s, '"'));
            true
        }
        Term::Compound(f, args) if &**f == "[|]" && args.len() == 2 => {
            out.push('[');
            let mut cur = t;
            let mut first = true;
            loop {
                match cur {
                    Term::Compound(f, a) if &**f == "[|]" && a.len() == 2 => {
                        if !first {
                            out.push_str(", ");
                        }
                        first = false;
                        if !write_into(&a[0], out) {
                            return false;
                        }
                        cur = &a[1];
                    }
                    Term::Atom(a) if &**a == "[]" => break,
                    other => {
                        out.push('|');
                        if !write_into(other, out) {
                            return false;
                        }
                        break;
                    }
                }
            }
            out.push(']');
            true
        }
        Term::Compound(f, args) => {
            out.push_str(&atom(atom_name(f)));
            out.push('(');
            for (i, a) in args.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                if !write_into(a, out) {
                    return false;
                }
            }
            out.push(')');
            true
        }
    }
}

fn write_number(n: &Number, out: &mut String) {
    if let Some(i) = n.to_bigint().filter(|_| n.is_integer()) {
        let _ = write!(out, "{i}");
    } else {
        let f = n.to_f64();
        let s = format!("{f:?}");
        out.push_str(&s);
    }
}

/// The action term of a command (see the module table). Ids are quoted by [`atom`].
pub fn action_term(cmd: &Command) -> String {
    match cmd {
        Command::Takeoff { alt_m } => format!("takeoff({})", dm(*alt_m)),
        Command::Land => "land".into(),
        Command::MoveTo {
            target: Target::Waypoint(w),
        } => format!("move_to({})", atom(w)),
        Command::MoveTo {
            target: Target::Point(p),
        } => format!("move_to(point({}, {}, {}))", dm(p.x), dm(p.y), dm(p.z)),
        Command::Photo { object } => format!("photo({})", atom(object)),
        Command::Spray { bed } => format!("spray({})", atom(bed)),
        Command::Pickup { object } => format!("pickup({})", atom(object)),
        Command::Drop { object } => format!("drop({})", atom(object)),
        Command::Report { finding } => format!("report({})", finding_term(finding)),
        Command::Hover { seconds } => format!("hover({})", quantize(*seconds)),
    }
}

/// A finding string as a term text: itself written canonically when it reads as one ground
/// term, otherwise the whole string as a quoted atom.
pub fn finding_term(finding: &str) -> String {
    match read_term("finding", finding) {
        Ok(cl) => write_ground(&cl.term).unwrap_or_else(|| atom(finding)),
        Err(_) => atom(finding),
    }
}

fn number_of(t: &Term) -> Option<f64> {
    match t {
        Term::Num(n) => Some(n.to_f64()),
        _ => None,
    }
}

/// Parses an action term text (as the engine prints the binding of `A`) into an [`Action`].
pub fn parse_action(text: &str) -> Result<Action, ActionError> {
    let cl = read_term("action", text).map_err(|e| ActionError::Syntax {
        text: text.to_string(),
        message: format!("{e:?}"),
    })?;
    action_of_term(&cl.term, text)
}

/// Converts an action term (already read) into an [`Action`]; `text` is used in errors.
pub fn action_of_term(t: &Term, text: &str) -> Result<Action, ActionError> {
    let bad = |detail: &str| ActionError::BadArgument {
        text: text.to_string(),
        detail: detail.to_string(),
    };
    if !t.is_ground() {
        return Err(ActionError::NotGround {
            text: text.to_string(),
        });
    }
    let id_arg = |what: &str| -> Result<Id, ActionError> {
        match &t.args()[0] {
            Term::Atom(a) if &**a != "[]" => Ok(atom_name(a).to_string()),
            _ => Err(bad(&format!("the {what} must be an atom"))),
        }
    };
    let name = t.name().unwrap_or("");
    let cmd = match (name, t.arity()) {
        ("done", 0) => return Ok(Action::Done),
        ("infeasible", 1) => {
            return write_ground(&t.args()[0])
                .map(Action::Infeasible)
                .ok_or_else(|| bad("the reason is not ground"));
        }
        ("land", 0) => Command::Land,
        ("takeoff", 1) => {
            let a = number_of(&t.args()[0]).ok_or_else(|| bad("the altitude must be a number"))?;
            Command::Takeoff { alt_m: a / 10.0 }
        }
        ("move_to", 1) => match &t.args()[0] {
            Term::Compound(p, xyz) if &**p == "point" && xyz.len() == 3 => {
                let c: Option<Vec<f64>> = xyz.iter().map(number_of).collect();
                let c = c.ok_or_else(|| bad("point coordinates must be numbers"))?;
                Command::MoveTo {
                    target: Target::Point(Vec3::new(c[0] / 10.0, c[1] / 10.0, c[2] / 10.0)),
                }
            }
            _ => Command::MoveTo {
                target: Target::Waypoint(id_arg("waypoint")?),
            },
        },
        ("photo", 1) => Command::Photo {
            object: id_arg("object")?,
        },
        ("spray", 1) => Command::Spray {
            bed: id_arg("bed")?,
        },
        ("pickup", 1) => Command::Pickup {
            object: id_arg("object")?,
        },
        ("drop", 1) => Command::Drop {
            object: id_arg("object")?,
        },
        ("report", 1) => Command::Report {
            finding: write_ground(&t.args()[0]).ok_or_else(|| bad("the finding is not ground"))?,
        },
        ("hover", 1) => {
            let s = number_of(&t.args()[0]).ok_or_else(|| bad("the duration must be a number"))?;
            Command::Hover { seconds: s }
        }
        _ => {
            return Err(ActionError::Unknown {
                text: text.to_string(),
            });
        }
    };
    Ok(Action::Command(cmd))
}

/// One photo taken.
#[derive(Clone, Debug, PartialEq)]
pub struct PhotoRecord {
    /// The object photographed.
    pub object: Id,
    /// 1 for the first photo of this object, 2 for the next, ...
    pub attempt: u32,
    /// The class reported.
    pub class: String,
    /// Confidence, 0..=100.
    pub confidence: u8,
    /// Where it was taken: the waypoint the drone was at, or the drone's id.
    pub at: Id,
    /// What the view lacked ([`crate::env::PhotoResult::lacks`]).
    pub lacks: Vec<String>,
}

/// A failed command.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// The action term text.
    pub action: String,
    /// The reason tag ([`crate::env::FailReason::tag`]).
    pub reason: &'static str,
    /// For moves: where the drone was (waypoint, or the drone's id) and the waypoint it was
    /// going to.
    pub leg: Option<(Id, Id)>,
}

/// The agent's memory of past events (see the module docs).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Memory {
    visited: Vec<Id>,
    sprayed: Vec<Id>,
    photos: Vec<PhotoRecord>,
    picked: Vec<Id>,
    dropped: Vec<Id>,
    reported: Vec<String>,
    failures: Vec<Failure>,
    last: Option<(String, Option<&'static str>)>,
    actions: u32,
    /// Seconds of completed `hover` commands per waypoint the drone hovered at.
    hovered: Vec<(Id, f64)>,
    beliefs: Beliefs,
    /// How many times each action term was executed, in order of first use.
    tries: Vec<(String, u32)>,
    /// The last command that reported done, whose effect the next observation checks.
    unverified: Option<Command>,
    /// Action terms whose effect the next observation confirmed.
    settled: Vec<String>,
    /// Where dropped packages came to rest: (package, what it rests on).
    rested: Vec<(Id, Id)>,
}

/// What the drone believes about the world from what it has seen (see the module docs).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Beliefs {
    /// Objects seen, in order of first sight.
    pub objects: Vec<ObjectBelief>,
    /// Relations as last observed, in order of observation.
    pub relations: Vec<RelationBelief>,
    /// Beds whose whole surroundings were in view, with the last time (ds).
    pub surroundings: Vec<(Id, i64)>,
}

/// An object as last seen.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectBelief {
    /// Its id.
    pub id: Id,
    /// Its kind, as the fact writes it.
    pub kind: &'static str,
    /// Where it was, metres.
    pub position: Vec3,
    /// When it was last seen, deciseconds since the start.
    pub time_ds: i64,
}

/// A relation as last observed: `believed_REL(Args..., T)`, e.g.
/// `believed_on_roof(rock1, b1, 120)`. (Flat facts, not `believed(on_roof(..), T)`: a
/// negated lookup of a compound with variables inside proves differently under the
/// engine's two forall algorithms.)
#[derive(Clone, Debug, PartialEq)]
pub struct RelationBelief {
    /// The object the relation is about (the one whose sight revises it).
    pub subject: Id,
    /// The belief's predicate, `name/arity` (the time is the last argument).
    pub pred: &'static str,
    /// The relation's arguments as term text, without the time.
    pub args: Vec<String>,
    /// The ids it mentions.
    pub ids: Vec<Id>,
    /// When it was last observed, ds.
    pub time_ds: i64,
}

impl Memory {
    /// An empty memory.
    pub fn new() -> Self {
        Self::default()
    }

    fn add(list: &mut Vec<Id>, id: &str) {
        if !list.iter().any(|x| x == id) {
            list.push(id.to_string());
        }
    }

    /// Records one decision: `obs` is the observation the decision was made on, `cmd` the
    /// command executed and `outcome` what happened.
    pub fn record(&mut self, obs: &Observation, cmd: &Command, outcome: &Outcome) {
        self.actions += 1;
        let here: Id = obs
            .drone
            .at_waypoint
            .clone()
            .unwrap_or_else(|| obs.drone.id.clone());
        if let Some(w) = &obs.drone.at_waypoint {
            Self::add(&mut self.visited, w);
        }
        let term = action_term(cmd);
        match self.tries.iter_mut().find(|(a, _)| *a == term) {
            Some((_, n)) => *n += 1,
            None => self.tries.push((term.clone(), 1)),
        }
        self.unverified = None;
        match &outcome.result {
            CommandResult::Done => {
                self.unverified = Some(cmd.clone());
                match cmd {
                    Command::MoveTo {
                        target: Target::Waypoint(w),
                    } => Self::add(&mut self.visited, w),
                    Command::Spray { bed } => Self::add(&mut self.sprayed, bed),
                    Command::Pickup { object } => Self::add(&mut self.picked, object),
                    Command::Drop { object } => Self::add(&mut self.dropped, object),
                    Command::Hover { seconds } => {
                        if let Some(w) = &obs.drone.at_waypoint {
                            match self.hovered.iter_mut().find(|(x, _)| x == w) {
                                Some((_, s)) => *s += seconds,
                                None => self.hovered.push((w.clone(), *seconds)),
                            }
                        }
                    }
                    Command::Report { finding } => {
                        let f = finding_term(finding);
                        if !self.reported.contains(&f) {
                            self.reported.push(f);
                        }
                    }
                    Command::Photo { object } => {
                        if let Some(p) = &outcome.photo {
                            let attempt = self.photos.iter().filter(|r| &r.object == object).count()
                                as u32
                                + 1;
                            self.photos.push(PhotoRecord {
                                object: object.clone(),
                                attempt,
                                class: p.class.clone(),
                                confidence: p.confidence.min(100),
                                at: here.clone(),
                                lacks: p.lacks.clone(),
                            });
                        }
                    }
                    _ => {}
                }
                self.last = Some((term, None));
            }
            CommandResult::Failed(r) => {
                let leg = match cmd {
                    Command::MoveTo {
                        target: Target::Waypoint(w),
                    } => Some((here.clone(), w.clone())),
                    _ => None,
                };
                let f = Failure {
                    action: term.clone(),
                    reason: r.tag(),
                    leg,
                };
                if !self.failures.contains(&f) {
                    self.failures.push(f);
                }
                self.last = Some((term, Some(r.tag())));
            }
        }
    }

    /// Takes in the observation a decision is made on (once per observation, before its
    /// facts are emitted): what the sensor sees becomes beliefs with their times
    /// ("Beliefs" in the module docs), and the claimed effect of the last command is checked
    /// against it (`verify_effects`).
    pub fn observe(&mut self, obs: &Observation) {
        self.take_in_beliefs(obs);
        self.verify_effects(obs);
    }

    /// Takes in what the sensor sees in `obs` (see "Beliefs" in the module docs).
    fn take_in_beliefs(&mut self, obs: &Observation) {
        let now = quantize(obs.time_s * 10.0);
        let b = &mut self.beliefs;
        let seen: Vec<&str> = obs
            .objects
            .iter()
            .filter(|o| o.seen)
            .map(|o| o.id.as_str())
            .collect();
        for o in obs.objects.iter().filter(|o| o.seen) {
            let nb = ObjectBelief {
                id: o.id.clone(),
                kind: o.kind.as_str(),
                position: o.position,
                time_ds: now,
            };
            match b.objects.iter_mut().find(|x| x.id == o.id) {
                Some(x) => *x = nb,
                None => b.objects.push(nb),
            }
        }
        b.relations.retain(|r| !seen.contains(&r.subject.as_str()));
        for r in &obs.relations {
            let (subject, pred, args, ids) = match r {
                Relation::OnRoof { object, building } => (
                    object,
                    "believed_on_roof/3",
                    vec![atom(object), atom(building)],
                    vec![object.clone(), building.clone()],
                ),
                Relation::OnBed { object, bed } => (
                    object,
                    "believed_on_bed/3",
                    vec![atom(object), atom(bed)],
                    vec![object.clone(), bed.clone()],
                ),
                Relation::PersonWithin {
                    bed,
                    person,
                    distance_m,
                } => (
                    person,
                    "believed_person_within/4",
                    vec![atom(bed), atom(person), dm(*distance_m).to_string()],
                    vec![bed.clone(), person.clone()],
                ),
                Relation::VehicleInZone { vehicle, zone } => (
                    vehicle,
                    "believed_vehicle_in_zone/3",
                    vec![atom(vehicle), atom(zone)],
                    vec![vehicle.clone(), zone.clone()],
                ),
                Relation::SurroundingsSeen { bed } => {
                    match b.surroundings.iter_mut().find(|(x, _)| x == bed) {
                        Some(x) => x.1 = now,
                        None => b.surroundings.push((bed.clone(), now)),
                    }
                    // The whole area is in view: a person not seen now is not near it.
                    let bed_atom = atom(bed);
                    b.relations.retain(|r| {
                        r.pred != "believed_person_within/4"
                            || r.args[0] != bed_atom
                            || seen.contains(&r.subject.as_str())
                    });
                    continue;
                }
                Relation::Near { .. } | Relation::DroneInZone { .. } => continue,
            };
            b.relations.push(RelationBelief {
                subject: subject.clone(),
                pred,
                args,
                ids,
                time_ds: now,
            });
        }
    }

    /// What the drone believes from what it has seen.
    pub fn beliefs(&self) -> &Beliefs {
        &self.beliefs
    }

    /// Checks the claimed effect of the last command that reported done against what the
    /// drone perceives now (`obs`, the next observation), and keeps where dropped packages
    /// came to rest (the `settled/2` events). A confirmed effect becomes `settled(Action)`;
    /// one the observation contradicts becomes a failure `failed(Action, Why)` with `Why`
    /// one of `not_held` (a pickup, and the package is not carried), `not_released` (a drop,
    /// and it still is), `not_arrived` (a move, and the drone is not at the waypoint),
    /// `not_airborne` (a takeoff, and the drone is landed), `not_landed` (a landing), and
    /// the last result becomes `failed(Why)`.
    fn verify_effects(&mut self, obs: &Observation) {
        for ev in &obs.events {
            if let crate::env::Event::PackageSettled { package, on, .. } = ev {
                self.rested.retain(|(p, _)| p != package);
                self.rested.push((package.clone(), on.clone()));
            }
        }
        let Some(cmd) = self.unverified.take() else {
            return;
        };
        let held = |id: &str| obs.object(id).is_some_and(|o| o.held);
        let why = match &cmd {
            Command::Pickup { object } if !held(object) => Some("not_held"),
            Command::Drop { object } if held(object) => Some("not_released"),
            Command::Takeoff { .. } if obs.drone.landed => Some("not_airborne"),
            Command::Land if !obs.drone.landed => Some("not_landed"),
            Command::MoveTo {
                target: Target::Waypoint(w),
            } if obs.drone.at_waypoint.as_deref() != Some(w.as_str()) => Some("not_arrived"),
            _ => None,
        };
        let term = action_term(&cmd);
        match why {
            None => {
                if !self.settled.contains(&term) {
                    self.settled.push(term);
                }
            }
            Some(why) => {
                match &cmd {
                    Command::Pickup { object } => self.picked.retain(|p| p != object),
                    Command::Drop { object } => self.dropped.retain(|p| p != object),
                    _ => {}
                }
                let f = Failure {
                    action: term.clone(),
                    reason: why,
                    leg: None,
                };
                if !self.failures.contains(&f) {
                    self.failures.push(f);
                }
                self.last = Some((term, Some(why)));
            }
        }
    }

    /// How many times the action term `action` was executed.
    pub fn tries(&self, action: &str) -> u32 {
        self.tries
            .iter()
            .find(|(a, _)| a == action)
            .map_or(0, |(_, n)| *n)
    }

    /// Waypoints visited, in order of first visit.
    pub fn visited(&self) -> &[Id] {
        &self.visited
    }

    /// Beds sprayed.
    pub fn sprayed(&self) -> &[Id] {
        &self.sprayed
    }

    /// Photos taken, in order.
    pub fn photos(&self) -> &[PhotoRecord] {
        &self.photos
    }

    /// Findings reported (canonical term texts), in order.
    pub fn reported(&self) -> &[String] {
        &self.reported
    }

    /// The failure of the last action, when it failed (its [`Failure`], with the leg for a
    /// move): what `last_action/1` and `last_result(failed(R))` say.
    pub fn last_failure(&self) -> Option<&Failure> {
        let (term, Some(tag)) = self.last.as_ref()? else {
            return None;
        };
        self.failures
            .iter()
            .rev()
            .find(|f| f.action == *term && f.reason == *tag)
    }

    /// Distinct failures, in order of first occurrence.
    pub fn failures(&self) -> &[Failure] {
        &self.failures
    }

    /// Number of actions recorded.
    pub fn actions(&self) -> u32 {
        self.actions
    }

    /// Seconds hovered at each waypoint (completed `hover` commands), in order of the first.
    pub fn hovered(&self) -> &[(Id, f64)] {
        &self.hovered
    }

    /// Calls `f(pred, args, ids)` for every memory fact (the beliefs `seen/2`,
    /// `believed_at/3`, `believed_on_roof/3`, `believed_on_bed/3`, `believed_person_within/4`,
    /// `believed_vehicle_in_zone/3`, `surroundings_seen/2`, and the predicates `visited/1`,
    /// `sprayed/1`, `photo/4`, `photo_at/3`, `picked/1`, `dropped/1`, `reported/1`,
    /// `failed/2`, `failed_leg/3`, `hovered_at/2`, `last_action/1`, `last_result/1`,
    /// `photo_lacks/3`, `tries/2`, `settled/1`, `rests_on/2`), arguments already written as
    /// term text.
    pub fn emit_into(&self, f: &mut dyn FnMut(&'static str, Vec<String>, Vec<String>)) {
        for w in &self.visited {
            f("visited/1", vec![atom(w)], vec![w.clone()]);
        }
        for b in &self.sprayed {
            f("sprayed/1", vec![atom(b)], vec![b.clone()]);
        }
        for p in &self.photos {
            f(
                "photo/4",
                vec![
                    atom(&p.object),
                    p.attempt.to_string(),
                    atom(&p.class),
                    p.confidence.to_string(),
                ],
                vec![p.object.clone()],
            );
            f(
                "photo_at/3",
                vec![atom(&p.object), p.attempt.to_string(), atom(&p.at)],
                vec![p.object.clone(), p.at.clone()],
            );
            for l in &p.lacks {
                f(
                    "photo_lacks/3",
                    vec![atom(&p.object), p.attempt.to_string(), atom(l)],
                    vec![p.object.clone()],
                );
            }
        }
        for o in &self.picked {
            f("picked/1", vec![atom(o)], vec![o.clone()]);
        }
        for o in &self.dropped {
            f("dropped/1", vec![atom(o)], vec![o.clone()]);
        }
        for r in &self.reported {
            f("reported/1", vec![r.clone()], term_atoms(r));
        }
        for fl in &self.failures {
            f(
                "failed/2",
                vec![fl.action.clone(), fl.reason.to_string()],
                term_atoms(&fl.action),
            );
            if let Some((a, b)) = &fl.leg {
                f(
                    "failed_leg/3",
                    vec![atom(a), atom(b), fl.reason.to_string()],
                    vec![a.clone(), b.clone()],
                );
            }
        }
        for (w, s) in &self.hovered {
            f(
                "hovered_at/2",
                vec![atom(w), quantize(*s).to_string()],
                vec![w.clone()],
            );
        }
        for o in &self.beliefs.objects {
            f(
                "seen/2",
                vec![atom(&o.id), o.time_ds.to_string()],
                vec![o.id.clone()],
            );
            let p = &o.position;
            f(
                "believed_at/3",
                vec![
                    atom(&o.id),
                    format!("point({}, {}, {})", dm(p.x), dm(p.y), dm(p.z)),
                    o.time_ds.to_string(),
                ],
                vec![o.id.clone()],
            );
        }
        for r in &self.beliefs.relations {
            let mut args = r.args.clone();
            args.push(r.time_ds.to_string());
            f(r.pred, args, r.ids.clone());
        }
        for (bed, t) in &self.beliefs.surroundings {
            f(
                "surroundings_seen/2",
                vec![atom(bed), t.to_string()],
                vec![bed.clone()],
            );
        }
        if let Some((a, r)) = &self.last {
            f("last_action/1", vec![a.clone()], term_atoms(a));
            let res = match r {
                None => "done".to_string(),
                Some(tag) => format!("failed({tag})"),
            };
            f("last_result/1", vec![res], vec![]);
        }
        for (a, n) in &self.tries {
            f("tries/2", vec![a.clone(), n.to_string()], term_atoms(a));
        }
        for a in &self.settled {
            f("settled/1", vec![a.clone()], term_atoms(a));
        }
        for (p, on) in &self.rested {
            f(
                "rests_on/2",
                vec![atom(p), atom(on)],
                vec![p.clone(), on.clone()],
            );
        }
    }
}

/// The atoms (ids) in argument positions of a term text written by this module.
fn term_atoms(text: &str) -> Vec<String> {
    fn walk(t: &Term, out: &mut Vec<String>, top: bool) {
        match t {
            Term::Atom(a) if !top && &**a != "[]" => {
                let n = atom_name(a).to_string();
                if !out.contains(&n) {
                    out.push(n);
                }
            }
            Term::Compound(_, args) => args.iter().for_each(|a| walk(a, out, false)),
            _ => {}
        }
    }
    let mut out = Vec::new();
    if let Ok(cl) = read_term("t", text) {
        walk(&cl.term, &mut out, true);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::*;
    use crate::facts::emit_facts;

    fn obs_at(w: Option<&str>) -> Observation {
        let mut o = crate::facts::tests::sample_obs(&["drone", "pkg", "w1"]);
        o.drone.at_waypoint = w.map(str::to_string);
        o
    }

    /// An observation at `t` seconds with the given seen objects and relations.
    fn seeing(t: f64, seen: &[(&str, ObjectKind)], relations: Vec<Relation>) -> Observation {
        let mut o = obs_at(None);
        o.time_s = t;
        o.objects = seen
            .iter()
            .map(|(id, kind)| ObjectObs {
                id: id.to_string(),
                kind: *kind,
                position: Vec3::new(4.0, 5.0, 0.9),
                half_extents: Vec3::new(0.3, 0.3, 0.9),
                top_z: 1.8,
                velocity: Vec3::default(),
                distance_m: 20.0,
                held: false,
                seen: true,
            })
            .collect();
        o.relations = relations;
        o
    }

    fn belief_facts(m: &Memory) -> Vec<String> {
        let mut out = Vec::new();
        m.emit_into(&mut |pred, args, _| {
            if matches!(
                pred,
                "seen/2"
                    | "believed_at/3"
                    | "believed_on_roof/3"
                    | "believed_person_within/4"
                    | "surroundings_seen/2"
            ) {
                out.push(format!(
                    "{}({})",
                    &pred[..pred.find('/').unwrap()],
                    args.join(", ")
                ));
            }
        });
        out
    }

    #[test]
    fn beliefs_keep_what_was_seen_until_it_is_seen_otherwise() {
        let mut m = Memory::new();
        let rock = ("rock", ObjectKind::Debris);
        let ann = ("ann", ObjectKind::Person);
        m.observe(&seeing(
            1.0,
            &[rock, ann],
            vec![
                Relation::OnRoof {
                    object: "rock".into(),
                    building: "b1".into(),
                },
                Relation::PersonWithin {
                    bed: "bed1".into(),
                    person: "ann".into(),
                    distance_m: 2.04,
                },
            ],
        ));
        let first = belief_facts(&m);
        assert_eq!(
            first,
            [
                "seen(rock, 10)",
                "believed_at(rock, point(40, 50, 9), 10)",
                "seen(ann, 10)",
                "believed_at(ann, point(40, 50, 9), 10)",
                "believed_on_roof(rock, b1, 10)",
                "believed_person_within(bed1, ann, 20, 10)",
            ]
        );
        // Out of view: nothing is believed gone, and the times stay those of the last sight.
        m.observe(&seeing(5.0, &[], vec![]));
        assert_eq!(belief_facts(&m), first);
        // Bed1's surroundings in full view without ann: she is no longer believed near it.
        m.observe(&seeing(
            8.0,
            &[],
            vec![Relation::SurroundingsSeen { bed: "bed1".into() }],
        ));
        let f = belief_facts(&m);
        assert!(!f.iter().any(|x| x.contains("person_within")), "{f:?}");
        assert!(
            f.contains(&"surroundings_seen(bed1, 80)".to_string()),
            "{f:?}"
        );
        assert!(f.contains(&"believed_on_roof(rock, b1, 10)".to_string()));
        // The rock seen again, no longer on the roof: the relation goes, the sight is new.
        m.observe(&seeing(9.5, &[rock], vec![]));
        let f = belief_facts(&m);
        assert!(!f.iter().any(|x| x.contains("on_roof")), "{f:?}");
        assert!(f.contains(&"seen(rock, 95)".to_string()), "{f:?}");
        // Seen in full view with a person there: the person stays believed near.
        m.observe(&seeing(
            12.0,
            &[ann],
            vec![
                Relation::SurroundingsSeen { bed: "bed1".into() },
                Relation::PersonWithin {
                    bed: "bed1".into(),
                    person: "ann".into(),
                    distance_m: 1.0,
                },
            ],
        ));
        let f = belief_facts(&m);
        assert!(
            f.contains(&"believed_person_within(bed1, ann, 10, 120)".to_string()),
            "{f:?}"
        );
        assert!(
            f.contains(&"surroundings_seen(bed1, 120)".to_string()),
            "{f:?}"
        );
    }

    #[test]
    fn objects_seen_before_stay_known_and_now_is_emitted() {
        let mut m = Memory::new();
        m.observe(&seeing(2.0, &[("van", ObjectKind::Vehicle)], vec![]));
        let later = seeing(7.0, &[], vec![]);
        m.observe(&later);
        let facts = emit_facts(&later, &m, &crate::facts::tests::sample_mission());
        let text = facts.to_program_text();
        assert!(text.contains("object(van, vehicle)."), "{text}");
        assert!(
            !text.contains("position(van,"),
            "no live position out of view: {text}"
        );
        assert!(text.contains("now(70)."), "{text}");
        assert!(text.contains("seen(van, 20)."), "{text}");
    }

    fn done() -> Outcome {
        Outcome {
            duration_s: 1.0,
            result: CommandResult::Done,
            photo: None,
        }
    }

    #[test]
    fn action_terms_round_trip() {
        let cmds = vec![
            Command::Takeoff { alt_m: 10.0 },
            Command::Land,
            Command::MoveTo {
                target: Target::Waypoint("w1".into()),
            },
            Command::MoveTo {
                target: Target::Waypoint("X), evil :- true".into()),
            },
            Command::MoveTo {
                target: Target::Waypoint("[]".into()),
            },
            Command::MoveTo {
                target: Target::Point(Vec3::new(1.5, -2.0, 10.0)),
            },
            Command::Photo {
                object: "Obj 4".into(),
            },
            Command::Spray { bed: "bed2".into() },
            Command::Pickup {
                object: "p'1".into(),
            },
            Command::Drop {
                object: "p'1".into(),
            },
            Command::Report {
                finding: "damaged(b1)".into(),
            },
            Command::Report {
                finding: "class('Obj 4', truck)".into(),
            },
            Command::Hover { seconds: 2.0 },
        ];
        for c in cmds {
            let t = action_term(&c);
            let back = parse_action(&t).unwrap_or_else(|e| panic!("{t}: {e}"));
            assert_eq!(back, Action::Command(c.clone()), "{t}");
            assert_eq!(Action::Command(c).term_text(), t);
        }
        assert_eq!(parse_action("done").unwrap(), Action::Done);
        assert_eq!(Action::Done.term_text(), "done");
    }

    #[test]
    fn engine_style_texts_parse() {
        assert_eq!(
            parse_action("report(class(obj1,truck))").unwrap(),
            Action::Command(Command::Report {
                finding: "class(obj1, truck)".into()
            })
        );
        assert_eq!(
            parse_action("takeoff(100)").unwrap(),
            Action::Command(Command::Takeoff { alt_m: 10.0 })
        );
        assert_eq!(
            parse_action("report([a,b])").unwrap(),
            Action::Command(Command::Report {
                finding: "[a, b]".into()
            })
        );
    }

    #[test]
    fn bad_action_terms_are_typed_errors() {
        assert!(matches!(
            parse_action("move_to(W)"),
            Err(ActionError::NotGround { .. })
        ));
        assert!(matches!(
            parse_action("fly(w1)"),
            Err(ActionError::Unknown { .. })
        ));
        assert!(matches!(
            parse_action("move_to("),
            Err(ActionError::Syntax { .. })
        ));
        assert!(matches!(
            parse_action("spray(3)"),
            Err(ActionError::BadArgument { .. })
        ));
        assert!(matches!(
            parse_action("takeoff(high)"),
            Err(ActionError::BadArgument { .. })
        ));
        assert!(matches!(
            parse_action("a :- b"),
            Err(ActionError::Unknown { .. })
        ));
    }

    #[test]
    fn unparsable_finding_becomes_one_atom() {
        let t = action_term(&Command::Report {
            finding: "X), evil :- true".into(),
        });
        assert_eq!(t, "report('X), evil :- true')");
        assert_eq!(
            parse_action(&t).unwrap(),
            Action::Command(Command::Report {
                finding: "'X), evil :- true'".into()
            })
        );
    }

    #[test]
    fn memory_records_events_and_emits_facts() {
        let mut m = Memory::new();
        let o = obs_at(Some("w1"));
        m.record(
            &o,
            &Command::MoveTo {
                target: Target::Waypoint("w2".into()),
            },
            &Outcome {
                duration_s: 2.0,
                result: CommandResult::Failed(FailReason::Collision {
                    with: "pole".into(),
                }),
                photo: None,
            },
        );
        let mid = obs_at(None);
        m.record(
            &mid,
            &Command::Photo {
                object: "o1".into(),
            },
            &Outcome {
                duration_s: 1.0,
                result: CommandResult::Done,
                photo: Some(PhotoResult {
                    object: "o1".into(),
                    class: "car".into(),
                    confidence: 55,
                    distance_m: 30.0,
                    lacks: vec!["too_far".into()],
                }),
            },
        );
        m.record(
            &o,
            &Command::Photo {
                object: "o1".into(),
            },
            &Outcome {
                duration_s: 1.0,
                result: CommandResult::Done,
                photo: Some(PhotoResult {
                    object: "o1".into(),
                    class: "truck".into(),
                    confidence: 91,
                    distance_m: 10.0,
                    lacks: vec![],
                }),
            },
        );
        m.record(&o, &Command::Spray { bed: "bed2".into() }, &done());
        m.record(&o, &Command::Spray { bed: "bed2".into() }, &done());
        m.record(
            &o,
            &Command::Pickup {
                object: "pkg".into(),
            },
            &done(),
        );
        m.record(
            &o,
            &Command::Drop {
                object: "pkg".into(),
            },
            &done(),
        );
        m.record(
            &o,
            &Command::Report {
                finding: "class(o1,truck)".into(),
            },
            &done(),
        );
        m.record(
            &o,
            &Command::MoveTo {
                target: Target::Waypoint("w3".into()),
            },
            &done(),
        );
        assert_eq!(m.actions(), 9);
        assert_eq!(m.visited(), ["w1".to_string(), "w3".to_string()]);
        assert_eq!(m.sprayed(), ["bed2".to_string()]);
        assert_eq!(m.photos()[1].attempt, 2);
        assert_eq!(m.photos()[0].at, "drone");

        let fs = emit_facts(&o, &m, &crate::facts::tests::sample_mission());
        let text = fs.to_program_text();
        for line in [
            "visited(w1).",
            "visited(w3).",
            "sprayed(bed2).",
            "photo(o1, 1, car, 55).",
            "photo(o1, 2, truck, 91).",
            "photo_at(o1, 1, drone).",
            "photo_at(o1, 2, w1).",
            "picked(pkg).",
            "dropped(pkg).",
            "reported(class(o1, truck)).",
            "failed(move_to(w2), collision).",
            "failed_leg(w1, w2, collision).",
            "last_action(move_to(w3)).",
            "last_result(done).",
        ] {
            assert!(
                text.lines().any(|l| l == line),
                "missing `{line}` in\n{text}"
            );
        }
        assert_eq!(fs.get("sprayed/1").len(), 1);
        assert_eq!(fs.get("failed/2")[0].ids, vec!["w2".to_string()]);
        assert_eq!(
            fs.get("reported/1")[0].ids,
            vec!["o1".to_string(), "truck".to_string()]
        );
    }

    #[test]
    fn last_result_reports_failure() {
        let mut m = Memory::new();
        m.record(
            &obs_at(None),
            &Command::Spray { bed: "b".into() },
            &Outcome {
                duration_s: 0.0,
                result: CommandResult::Failed(FailReason::OutOfReach {
                    horizontal_m: 3.0,
                    vertical_m: 1.0,
                }),
                photo: None,
            },
        );
        let mut out = Vec::new();
        m.emit_into(&mut |p, a, _| out.push(format!("{p} {}", a.join(","))));
        assert!(
            out.contains(&"last_result/1 failed(out_of_reach)".to_string()),
            "{out:?}"
        );
        assert!(
            out.contains(&"failed/2 spray(b),out_of_reach".to_string()),
            "{out:?}"
        );
        assert!(!out.iter().any(|l| l.starts_with("failed_leg")));
    }

    /// `o` with the package `pkg` seen, carried or not.
    fn with_pkg(mut o: Observation, held: bool) -> Observation {
        let mut p = o.objects[0].clone();
        p.id = "pkg".into();
        p.kind = ObjectKind::Package;
        p.held = held;
        o.objects.push(p);
        o
    }

    fn facts(m: &Memory) -> Vec<String> {
        let mut out = Vec::new();
        m.emit_into(&mut |p, a, _| out.push(format!("{p} {}", a.join(","))));
        out
    }

    #[test]
    fn a_pickup_the_next_observation_contradicts_is_a_failure() {
        let mut m = Memory::new();
        let o = obs_at(Some("w1"));
        let pickup = Command::Pickup {
            object: "pkg".into(),
        };
        m.record(&o, &pickup, &done());
        // The next observation does not show the package carried.
        m.observe(&with_pkg(obs_at(Some("w1")), false));
        let out = facts(&m);
        assert!(
            out.contains(&"failed/2 pickup(pkg),not_held".to_string()),
            "{out:?}"
        );
        assert!(
            out.contains(&"last_result/1 failed(not_held)".to_string()),
            "{out:?}"
        );
        assert!(!out.iter().any(|l| l.starts_with("picked/1")), "{out:?}");
        assert!(!out.iter().any(|l| l.starts_with("settled/1")), "{out:?}");
        assert!(
            out.contains(&"tries/2 pickup(pkg),1".to_string()),
            "{out:?}"
        );
        // Tried again, and this time the package is carried: settled.
        m.record(&o, &pickup, &done());
        m.observe(&with_pkg(obs_at(Some("w1")), true));
        let out = facts(&m);
        assert!(
            out.contains(&"settled/1 pickup(pkg)".to_string()),
            "{out:?}"
        );
        assert!(out.contains(&"picked/1 pkg".to_string()), "{out:?}");
        assert!(
            out.contains(&"tries/2 pickup(pkg),2".to_string()),
            "{out:?}"
        );
        assert_eq!(m.tries("pickup(pkg)"), 2);
    }

    #[test]
    fn moves_are_verified_and_drops_remember_where_the_package_rests() {
        let mut m = Memory::new();
        let move_w1 = Command::MoveTo {
            target: Target::Waypoint("w1".into()),
        };
        m.record(&obs_at(None), &move_w1, &done());
        m.observe(&obs_at(None));
        let out = facts(&m);
        assert!(
            out.contains(&"failed/2 move_to(w1),not_arrived".to_string()),
            "{out:?}"
        );
        m.record(&obs_at(None), &move_w1, &done());
        m.observe(&obs_at(Some("w1")));
        assert!(facts(&m).contains(&"settled/1 move_to(w1)".to_string()));
        let drop = Command::Drop {
            object: "pkg".into(),
        };
        m.record(&obs_at(Some("w1")), &drop, &done());
        let mut next = with_pkg(obs_at(Some("w1")), false);
        next.events.push(Event::PackageSettled {
            time_s: 1.0,
            package: "pkg".into(),
            on: "ground".into(),
        });
        m.observe(&next);
        let out = facts(&m);
        assert!(
            out.contains(&"rests_on/2 pkg,ground".to_string()),
            "{out:?}"
        );
        assert!(out.contains(&"settled/1 drop(pkg)".to_string()), "{out:?}");
        // The event is drained from later observations; the memory keeps it.
        let mut later = obs_at(Some("w1"));
        later.events.clear();
        m.observe(&later);
        assert!(facts(&m).contains(&"rests_on/2 pkg,ground".to_string()));
    }

    #[test]
    fn photo_lacks_and_infeasible_parse() {
        let mut m = Memory::new();
        m.record(
            &obs_at(None),
            &Command::Photo {
                object: "pkg".into(),
            },
            &Outcome {
                duration_s: 1.0,
                result: CommandResult::Done,
                photo: Some(PhotoResult {
                    object: "pkg".into(),
                    class: "box".into(),
                    confidence: 40,
                    distance_m: 30.0,
                    lacks: vec!["too_far".into(), "oblique".into()],
                }),
            },
        );
        let out = facts(&m);
        assert!(
            out.contains(&"photo_lacks/3 pkg,1,too_far".to_string()),
            "{out:?}"
        );
        assert!(
            out.contains(&"photo_lacks/3 pkg,1,oblique".to_string()),
            "{out:?}"
        );
        assert_eq!(
            parse_action("infeasible(unreachable(dropoff))").unwrap(),
            Action::Infeasible("unreachable(dropoff)".into())
        );
        assert_eq!(
            Action::Infeasible("unreachable(dropoff)".into()).term_text(),
            "infeasible(unreachable(dropoff))"
        );
        assert!(parse_action("infeasible(_)").is_err());
    }
}
