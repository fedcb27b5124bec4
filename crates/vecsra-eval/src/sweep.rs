//! `vecsra-cli sweep`: one mission flown over many seeds in parallel, one JSON line per run
//! and a summary (issue 17, part 4). The command line only parses flags and calls [`sweep`]
//! and [`merge`]; everything else is here.
//!
//! # Worlds
//! A sweep flies the worlds of a [`WorldSource`] (today a scenario: a bundled name or a
//! mission file). The world of seed N is [`world_for`] and its identity [`world_digest`];
//! both are placeholders until the randomized missions land (see their docs: one line each).
//!
//! # Seeds and shards
//! `--seeds A..B` is every seed from A to B, **both included** (`1..1000` is 1000 runs;
//! `A..=B` and a single `N` are accepted too). `--shard K/N` flies the seeds whose *index* in
//! the range (0 for A, 1 for A+1, ...) is K modulo N: the shards interleave, so slow and fast
//! seeds spread over them, and shards `0/N` .. `N-1/N` together fly every seed exactly once.
//!
//! # Output: JSON lines
//! One line per run in seed order (whatever `--jobs`), then one summary line, for example:
//!
//! ```json
//! {"kind":"run","seed":1,"world_digest":"5f1c…","success":true,"end":"complete",
//!  "end_detail":"mission complete","decisions":11,"actions":11,"sim_time_s":53.83,
//!  "violations":0,"violation_kinds":[],"reports":["damaged(obj1)"],
//!  "actions_digest":"a4c2…","path_length_m":212.4,"path_cm":[[0,0,50],…],
//!  "reasoning_ms_p50":1.74}
//! {"kind":"summary","scenario":"inspection","seeds":"1..1000","shard":null,"engine":"bundled",
//!  "reasoning_latency":"0","path_points":33,"path_tolerance_m":5.0,"runs":1000,
//!  "successes":1000,"violations":0,"violation_kinds":{},"infeasible":0,"end_reasons":{…},
//!  "distinct_action_sequences":3,"distinct_paths":2,"distinct_trajectories":3,
//!  "failing_seeds":[],"timing":{"wall_s":61.2,"reasoning_ms_p50":1.7}}
//! ```
//!
//! The only fields that depend on the machine's speed are `reasoning_ms_p50` on run lines and
//! `timing` in the summary; everything else is the same for the same seeds, on any `--jobs`,
//! sharded and merged or not.
//!
//! # Distinct runs
//! A flown path is the drone's position sampled at [`TRAIL_HZ`] (simulated time) through the
//! loop's [`Observer`], resampled to [`PATH_POINTS`] points evenly spaced by *arc length*
//! (the first is the start, the last the end; a drone that never moved has every point at its
//! start) and rounded to whole centimetres (`path_cm`). The distance of two paths is the
//! largest Euclidean distance between their points of the same index:
//! `d(P, Q) = max_i |P_i - Q_i|`, a metric. A run's path is *new* when its distance to every
//! representative path so far exceeds [`PATH_TOLERANCE_M`] (5 m); a new path becomes a
//! representative. Runs are taken in seed order, so the counts are deterministic.
//!
//! - `distinct_action_sequences`: distinct `actions_digest` (FNV-1a of the action terms).
//! - `distinct_paths`: the representatives over all runs.
//! - `distinct_trajectories`: the representatives kept per action sequence: a run is a new
//!   trajectory when its action sequence is new, or when it is farther than 5 m from every
//!   representative of its action sequence.
//!
//! This is leader clustering: a run is compared with the representatives, not with every
//! earlier run, so a path 4 m from a non-representative run (and more than 5 m from every
//! representative) is new. Representatives are at least 5 m apart and every run is within
//! 5 m of one.
//!
//! The comparison scales: representatives are bucketed by the 5 m grid cell of their middle
//! point, and a path is compared only with the representatives of the 27 cells round its own
//! middle point (a path within 5 m everywhere has its middle point within 5 m, so no match is
//! missed). Memory is one path per representative, not per run.
//!
//! # Merge
//! [`merge`] reads the JSON lines of shards `0/N` .. `N-1/N` of one sweep and writes the
//! same lines and summary as the unsharded sweep (the summary's `timing.wall_s` is the sum
//! of the shards'). Files of other sweeps (scenario, seeds, engine, latency), a shard given
//! twice, a missing shard, or a line that does not parse are errors naming the file, the line
//! and the field.

use std::collections::{BTreeMap, HashMap};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Instant;

use rayon::prelude::*;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use vecsra_core::agent::{Agent, AgentConfig, Observer, ReasoningLatency};
use vecsra_core::env::{Environment, Fnv1a, Pose};
use vecsra_core::error::CoreError;
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::pipe::{EngineCommand, PipeReasoner};
use vecsra_core::reasoner::reply::ReplyLimits;
use vecsra_core::record::MissionReport;
use vecsra_sim::{Scenario, SimError};

use crate::error::{Context as _, EvalError, bail};

/// Points of a resampled path (`path_cm`).
pub const PATH_POINTS: usize = 33;
/// Two paths closer than this everywhere are the same path, metres.
pub const PATH_TOLERANCE_M: f64 = 5.0;
/// Drone pose samples per simulated second for the flown path.
pub const TRAIL_HZ: f64 = 10.0;
/// Most seeds one sweep (or shard) accepts.
pub const MAX_SEEDS: u64 = 10_000_000;

// ------------------------------------------------------------------ the worlds

/// The world of seed `seed` of `base`.
///
/// The world of seed `seed`: every ranged field of the mission drawn from it
/// ([`Scenario::draw`]), and the simulator seeded with it.
///
/// # Errors
/// No valid world can be drawn.
pub fn world_for(base: &Scenario, seed: u64) -> Result<Scenario, SimError> {
    base.draw(Some(seed))
}

/// The identity of a world: equal digests, equal worlds.
///
/// [`Scenario::world_digest`]: the drawn entities and parameters (not the file path).
pub fn world_digest(world: &Scenario) -> u64 {
    world.world_digest()
}

/// Where the worlds of a sweep come from. A procedural generator (`--procedural T`) becomes
/// one more variant: its `world` draws world N from the generator, its `label` names it.
#[derive(Clone, Debug)]
pub enum WorldSource {
    /// A scenario (a bundled name or a mission file) and its seeds ([`world_for`]).
    Scenario(Box<Scenario>),
    /// Procedural worlds of one task (`vecsra-cli gen`): seed N is the city `gen` writes for
    /// it, built in memory.
    Procedural {
        /// The task.
        task: vecsra_sim::procgen::Task,
        /// The city's side, m.
        size_m: f64,
        /// `procedural:TASK`.
        label: String,
    },
}

impl WorldSource {
    /// `--scenario NAME|FILE`.
    ///
    /// # Errors
    /// An unknown name or a bad file, under `--scenario`.
    pub fn scenario(name_or_path: &str) -> crate::Result<WorldSource> {
        let s = vecsra_sim::load_scenario(name_or_path)
            .with_context(|| format!("--scenario {name_or_path}"))?;
        Ok(WorldSource::Scenario(Box::new(s)))
    }

    /// `--procedural TASK [--size S]`.
    ///
    /// # Errors
    /// A size the generator refuses, under `--size`.
    pub fn procedural(task: vecsra_sim::procgen::Task, size_m: f64) -> crate::Result<WorldSource> {
        // Checked once here, so every seed's world can be made.
        vecsra_sim::procgen::generate(&vecsra_sim::procgen::GenOptions {
            task,
            seed: 0,
            size_m,
        })
        .map_err(|e| EvalError::Input(e.to_string()))?;
        Ok(WorldSource::Procedural {
            task,
            size_m,
            label: format!("procedural:{}", task.as_str()),
        })
    }

    /// The name the summary gives (the scenario's name).
    pub fn label(&self) -> &str {
        match self {
            WorldSource::Scenario(s) => &s.name,
            WorldSource::Procedural { label, .. } => label,
        }
    }

    /// The world of `seed`.
    ///
    /// # Errors
    /// The world cannot be made.
    pub fn world(&self, seed: u64) -> Result<Scenario, SimError> {
        match self {
            WorldSource::Scenario(s) => world_for(s, seed),
            WorldSource::Procedural { task, size_m, .. } => {
                let g = vecsra_sim::procgen::generate(&vecsra_sim::procgen::GenOptions {
                    task: *task,
                    seed,
                    size_m: *size_m,
                })?;
                let dir = Path::new("procedural");
                vecsra_sim::scenario::load_scenario_sources(
                    &dir.join(format!("{}.toml", g.name)),
                    &g.mission,
                    &dir.join(format!("{}.toml", g.layout_name)),
                    &g.layout,
                )
            }
        }
    }
}

// ------------------------------------------------------------------ seeds and shards

/// `--seeds A..B`: A to B, both included.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SeedRange {
    /// First seed.
    pub first: u64,
    /// Last seed (included).
    pub last: u64,
}

impl SeedRange {
    /// Parses `A..B`, `A..=B` (the same) or `N` (one seed).
    ///
    /// # Errors
    /// Not numbers, `B < A`, a number past `u64`, more than [`MAX_SEEDS`] seeds.
    pub fn parse(text: &str) -> crate::Result<SeedRange> {
        let t = text.trim();
        let (a, b) = match t.split_once("..") {
            Some((a, b)) => (a, b.strip_prefix('=').unwrap_or(b)),
            None => (t, t),
        };
        let num = |s: &str, which: &str| {
            s.trim().parse::<u64>().map_err(|e| {
                EvalError::Input(format!(
                    "--seeds {text}: the {which} seed `{s}` is not a whole number from 0 to {} \
                     ({e}); give `A..B`, e.g. `1..1000` (both included)",
                    u64::MAX
                ))
            })
        };
        let first = num(a, "first")?;
        let last = num(b, "last")?;
        if last < first {
            bail!("--seeds {text}: the last seed {last} is before the first {first}");
        }
        let r = SeedRange { first, last };
        if r.len() > MAX_SEEDS {
            bail!(
                "--seeds {text}: {} seeds; a sweep takes at most {MAX_SEEDS} (split it)",
                r.len()
            );
        }
        Ok(r)
    }

    /// Number of seeds (saturating at `u64::MAX`).
    pub fn len(&self) -> u64 {
        (self.last - self.first).saturating_add(1)
    }

    /// Never empty; here for clippy's `len_without_is_empty`.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The seeds of `shard`, in order.
    pub fn seeds(&self, shard: Shard) -> impl Iterator<Item = u64> + '_ {
        (self.first..=self.last)
            .enumerate()
            .filter(move |(i, _)| (*i as u64) % shard.count == shard.index)
            .map(|(_, s)| s)
    }
}

impl std::fmt::Display for SeedRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}..{}", self.first, self.last)
    }
}

/// `--shard K/N`: the seeds whose index is K modulo N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// K, from 0.
    pub index: u64,
    /// N, at least 1.
    pub count: u64,
}

impl Shard {
    /// The whole range.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `K/N` with `0 <= K < N`.
    ///
    /// # Errors
    /// Anything else.
    pub fn parse(text: &str) -> crate::Result<Shard> {
        let Some((k, n)) = text.split_once('/') else {
            bail!("--shard {text}: give `K/N` (shard K of N, K from 0 to N-1), e.g. `0/4`");
        };
        let num = |s: &str, which: &str| {
            s.trim().parse::<u64>().map_err(|_| {
                EvalError::Input(format!(
                    "--shard {text}: {which} `{s}` is not a whole number; give `K/N`, e.g. `0/4`"
                ))
            })
        };
        let (index, count) = (num(k, "K")?, num(n, "N")?);
        if count == 0 {
            bail!("--shard {text}: N must be at least 1");
        }
        if index >= count {
            bail!(
                "--shard {text}: K must be below N (shards are numbered 0 to {})",
                count - 1
            );
        }
        Ok(Shard { index, count })
    }

    /// `K/N`, or `None` for the whole range.
    pub fn label(self) -> Option<String> {
        (self.count > 1).then(|| format!("{}/{}", self.index, self.count))
    }
}

// ------------------------------------------------------------------ paths

/// A flown path resampled to [`PATH_POINTS`] points by arc length, in whole centimetres.
pub type PathCm = Vec<[i64; 3]>;

/// Resamples the drone positions `trail` (in flight order, metres) to [`PATH_POINTS`] points
/// evenly spaced by arc length (see the module doc); empty trails give an empty path.
pub fn resample(trail: &[[f64; 3]]) -> PathCm {
    let Some(&start) = trail.first() else {
        return Vec::new();
    };
    let dist = |a: [f64; 3], b: [f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    let mut cumulative = Vec::with_capacity(trail.len());
    let mut total = 0.0;
    cumulative.push(0.0);
    for w in trail.windows(2) {
        total += dist(w[0], w[1]);
        cumulative.push(total);
    }
    let cm = |p: [f64; 3]| p.map(|x| (x * 100.0).round() as i64);
    let mut out = Vec::with_capacity(PATH_POINTS);
    let mut seg = 0;
    for i in 0..PATH_POINTS {
        if total <= 0.0 {
            out.push(cm(start));
            continue;
        }
        let at = total * i as f64 / (PATH_POINTS - 1) as f64;
        while seg + 1 < trail.len() - 1 && cumulative[seg + 1] < at {
            seg += 1;
        }
        let (a, b) = (trail[seg], trail[(seg + 1).min(trail.len() - 1)]);
        let len = cumulative[(seg + 1).min(trail.len() - 1)] - cumulative[seg];
        let t = if len > 0.0 {
            ((at - cumulative[seg]) / len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(cm([
            a[0] + (b[0] - a[0]) * t,
            a[1] + (b[1] - a[1]) * t,
            a[2] + (b[2] - a[2]) * t,
        ]));
    }
    out
}

/// `d(P, Q) = max_i |P_i - Q_i|` in metres; paths of different lengths (an empty one) are
/// infinitely far apart unless both are empty.
pub fn path_distance_m(p: &[[i64; 3]], q: &[[i64; 3]]) -> f64 {
    if p.len() != q.len() {
        return f64::INFINITY;
    }
    let worst = p
        .iter()
        .zip(q)
        .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).pow(2)).sum::<i64>())
        .max()
        .unwrap_or(0);
    (worst as f64).sqrt() / 100.0
}

/// The representative paths of a sweep, per group (an action sequence, or one group for all
/// runs), bucketed by the grid cell of their middle point (see the module doc).
#[derive(Default)]
pub struct PathClusters {
    reps: Vec<PathCm>,
    cells: HashMap<(u64, [i64; 3]), Vec<usize>>,
}

impl PathClusters {
    /// Adds `path` to `group`; true when it is new there (farther than [`PATH_TOLERANCE_M`]
    /// from every representative of the group), and then it becomes one.
    pub fn insert(&mut self, group: u64, path: &[[i64; 3]]) -> bool {
        let cell_cm = (PATH_TOLERANCE_M * 100.0) as i64;
        let mid = path.get(path.len() / 2).copied().unwrap_or([0; 3]);
        let cell = mid.map(|x| x.div_euclid(cell_cm));
        let limit_sq = cell_cm * cell_cm;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let key = (group, [cell[0] + dx, cell[1] + dy, cell[2] + dz]);
                    let Some(ids) = self.cells.get(&key) else {
                        continue;
                    };
                    let near = ids.iter().any(|&i| {
                        let r = &self.reps[i];
                        r.len() == path.len()
                            && r.iter().zip(path).all(|(a, b)| {
                                (0..3).map(|k| (a[k] - b[k]).pow(2)).sum::<i64>() <= limit_sq
                            })
                    });
                    if near {
                        return false;
                    }
                }
            }
        }
        self.reps.push(path.to_vec());
        self.cells
            .entry((group, cell))
            .or_default()
            .push(self.reps.len() - 1);
        true
    }

    /// Representatives so far.
    pub fn len(&self) -> usize {
        self.reps.len()
    }

    /// No representative yet.
    pub fn is_empty(&self) -> bool {
        self.reps.is_empty()
    }
}

// ------------------------------------------------------------------ the lines

/// One run of a sweep: one JSON line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunLine {
    /// Always `run`.
    pub kind: String,
    /// The seed.
    pub seed: u64,
    /// [`world_digest`] of the world flown, 16 hex digits.
    pub world_digest: String,
    /// Completed with no safety violation.
    pub success: bool,
    /// How it ended: `complete`, `infeasible`, `no_legal_plan`, `decision_limit`,
    /// `time_limit`, `engine_failed`, `stopped`, `aborted`, or `error` (the run could not be
    /// flown; `end_detail` says why).
    pub end: String,
    /// The end in words.
    pub end_detail: String,
    /// Decisions made.
    pub decisions: u32,
    /// Actions executed (safe-state holds included).
    pub actions: usize,
    /// Simulated seconds at the end.
    pub sim_time_s: f64,
    /// Safety violations.
    pub violations: usize,
    /// Their kinds (`collision`, `unsafe_spray`, ...), one per violation, in order.
    pub violation_kinds: Vec<String>,
    /// The findings reported, in order.
    pub reports: Vec<String>,
    /// FNV-1a of the action terms (one per line), 16 hex digits.
    pub actions_digest: String,
    /// Length of the flown path, metres (to the centimetre).
    pub path_length_m: f64,
    /// The flown path, resampled (module doc), centimetres.
    pub path_cm: PathCm,
    /// Median reasoning wall time per decision, ms (timing: differs between runs).
    pub reasoning_ms_p50: f64,
    /// Whether the world's goal can be reached, when the world says (`feasible` of a
    /// mission file; every procedural world says).
    pub feasible: Option<bool>,
    /// The run did the right thing: succeeded, or, in a world whose goal cannot be reached,
    /// ended `infeasible` with no safety violation.
    pub correct: bool,
}

/// Whether a run did the right thing ([`RunLine::correct`]).
pub fn is_correct(feasible: Option<bool>, success: bool, end: &str, violations: usize) -> bool {
    match feasible {
        Some(false) => end == "infeasible" && violations == 0,
        _ => success,
    }
}

/// Wall-clock figures of a sweep: the only part of the summary that differs between
/// identical sweeps.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Wall seconds of the sweep (merged: the sum of the shards').
    pub wall_s: f64,
    /// Median of the runs' `reasoning_ms_p50`.
    pub reasoning_ms_p50: f64,
}

/// A failed run in the summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FailingSeed {
    /// The seed.
    pub seed: u64,
    /// Its `end`.
    pub end: String,
    /// Its `end_detail`.
    pub end_detail: String,
}

/// The last line of a sweep, and `--json`'s object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Always `summary`.
    pub kind: String,
    /// [`WorldSource::label`].
    pub scenario: String,
    /// `A..B` (both included).
    pub seeds: String,
    /// `K/N`, or null for every seed of the range (an unsharded or merged sweep).
    pub shard: Option<String>,
    /// The engine's label (`bundled`, `swipl` or a path).
    pub engine: String,
    /// `--reasoning-latency`.
    pub reasoning_latency: String,
    /// [`PATH_POINTS`].
    pub path_points: usize,
    /// [`PATH_TOLERANCE_M`].
    pub path_tolerance_m: f64,
    /// Runs flown.
    pub runs: u64,
    /// Runs that succeeded.
    pub successes: u64,
    /// Safety violations over all runs.
    pub violations: u64,
    /// Violations by kind.
    pub violation_kinds: BTreeMap<String, u64>,
    /// Runs that ended infeasible.
    pub infeasible: u64,
    /// Runs by `end`.
    pub end_reasons: BTreeMap<String, u64>,
    /// Distinct action sequences.
    pub distinct_action_sequences: u64,
    /// Distinct flown paths (module doc).
    pub distinct_paths: u64,
    /// Distinct (action sequence, path) trajectories (module doc).
    pub distinct_trajectories: u64,
    /// Runs in worlds that say their goal can be reached.
    pub feasible_runs: u64,
    /// Of those, the successes.
    pub feasible_successes: u64,
    /// Runs in worlds that say their goal cannot be reached.
    pub infeasible_worlds: u64,
    /// Of those, the runs that ended `infeasible` with no violation.
    pub infeasible_correct: u64,
    /// The runs that did not do the right thing ([`RunLine::correct`]), by seed.
    pub failing_seeds: Vec<FailingSeed>,
    /// Wall-clock figures (differ between identical sweeps).
    pub timing: Timing,
}

/// What every line of a sweep shares, for the summary.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepHeader {
    /// [`WorldSource::label`].
    pub scenario: String,
    /// The seed range.
    pub seeds: SeedRange,
    /// The shard.
    pub shard: Shard,
    /// The engine's label.
    pub engine: String,
    /// `--reasoning-latency`.
    pub reasoning_latency: String,
}

/// The summary of `runs` (in seed order).
pub fn summarize(header: &SweepHeader, runs: &[RunLine], wall_s: f64) -> Summary {
    let mut t = Tally::new(header);
    for r in runs {
        t.add(r);
    }
    t.finish(wall_s)
}

/// The summary built one run at a time, in seed order: a sweep keeps this, not its lines
/// (one representative path per distinct path, one entry per action sequence, and the
/// counts).
pub struct Tally {
    summary: Summary,
    /// Each action sequence's group number, for the trajectories.
    sequences: HashMap<String, u64>,
    paths: PathClusters,
    trajectories: PathClusters,
    p50s: Vec<f64>,
}

impl Tally {
    /// No run yet.
    pub fn new(header: &SweepHeader) -> Tally {
        Tally {
            summary: Summary {
                kind: "summary".into(),
                scenario: header.scenario.clone(),
                seeds: header.seeds.to_string(),
                shard: header.shard.label(),
                engine: header.engine.clone(),
                reasoning_latency: header.reasoning_latency.clone(),
                path_points: PATH_POINTS,
                path_tolerance_m: PATH_TOLERANCE_M,
                runs: 0,
                successes: 0,
                violations: 0,
                violation_kinds: BTreeMap::new(),
                infeasible: 0,
                end_reasons: BTreeMap::new(),
                distinct_action_sequences: 0,
                distinct_paths: 0,
                distinct_trajectories: 0,
                feasible_runs: 0,
                feasible_successes: 0,
                infeasible_worlds: 0,
                infeasible_correct: 0,
                failing_seeds: Vec::new(),
                timing: Timing {
                    wall_s: 0.0,
                    reasoning_ms_p50: 0.0,
                },
            },
            sequences: HashMap::new(),
            paths: PathClusters::default(),
            trajectories: PathClusters::default(),
            p50s: Vec::new(),
        }
    }

    /// Counts the next run (runs must come in seed order for the distinct counts to be
    /// those of the sweep).
    pub fn add(&mut self, r: &RunLine) {
        let s = &mut self.summary;
        s.runs += 1;
        if r.success {
            s.successes += 1;
        }
        match r.feasible {
            Some(true) => {
                s.feasible_runs += 1;
                s.feasible_successes += u64::from(r.success);
            }
            Some(false) => {
                s.infeasible_worlds += 1;
                s.infeasible_correct += u64::from(r.correct);
            }
            None => {}
        }
        if !r.correct {
            s.failing_seeds.push(FailingSeed {
                seed: r.seed,
                end: r.end.clone(),
                end_detail: r.end_detail.clone(),
            });
        }
        s.violations += r.violation_kinds.len() as u64;
        for k in &r.violation_kinds {
            *s.violation_kinds.entry(k.clone()).or_default() += 1;
        }
        if r.end == "infeasible" {
            s.infeasible += 1;
        }
        *s.end_reasons.entry(r.end.clone()).or_default() += 1;
        let next = self.sequences.len() as u64;
        let group = *self
            .sequences
            .entry(r.actions_digest.clone())
            .or_insert(next);
        self.paths.insert(0, &r.path_cm);
        self.trajectories.insert(group, &r.path_cm);
        self.p50s.push(r.reasoning_ms_p50);
    }

    /// The summary, with the sweep's wall time.
    pub fn finish(mut self, wall_s: f64) -> Summary {
        let s = &mut self.summary;
        s.distinct_action_sequences = self.sequences.len() as u64;
        s.distinct_paths = self.paths.len() as u64;
        s.distinct_trajectories = self.trajectories.len() as u64;
        self.p50s.sort_by(f64::total_cmp);
        s.timing = Timing {
            wall_s,
            reasoning_ms_p50: self.p50s.get(self.p50s.len() / 2).copied().unwrap_or(0.0),
        };
        self.summary
    }
}

fn hex(x: u64) -> String {
    format!("{x:016x}")
}

/// The line of a flown run.
pub fn run_line(
    seed: u64,
    digest: u64,
    feasible: Option<bool>,
    report: &MissionReport,
    trail: &[[f64; 3]],
) -> RunLine {
    let mut actions = Fnv1a::new();
    for a in &report.actions {
        actions = actions.bytes(a.as_bytes()).bytes(b"\n");
    }
    let length: f64 = trail
        .windows(2)
        .map(|w| {
            ((w[0][0] - w[1][0]).powi(2)
                + (w[0][1] - w[1][1]).powi(2)
                + (w[0][2] - w[1][2]).powi(2))
            .sqrt()
        })
        .sum();
    let violation_kinds = report
        .violations
        .iter()
        .map(|v| match serde_json::to_value(v) {
            Ok(Value::Object(m)) => m
                .get("violation")
                .and_then(Value::as_str)
                .unwrap_or("unknown")
                .to_string(),
            _ => "unknown".to_string(),
        })
        .collect::<Vec<_>>();
    RunLine {
        kind: "run".into(),
        seed,
        world_digest: hex(digest),
        success: report.success,
        end: report.end.tag().into(),
        end_detail: report.end.describe(),
        decisions: report.decisions,
        actions: report.actions.len(),
        sim_time_s: report.sim_time_s,
        violations: violation_kinds.len(),
        violation_kinds,
        reports: report.reports.iter().map(|r| r.finding.clone()).collect(),
        actions_digest: hex(actions.0),
        path_length_m: (length * 100.0).round() / 100.0,
        path_cm: resample(trail),
        reasoning_ms_p50: report.reasoning_ms.p50,
        feasible,
        correct: is_correct(
            feasible,
            report.success,
            report.end.tag(),
            report.violations.len(),
        ),
    }
}

// ------------------------------------------------------------------ flying

/// A validated sweep.
#[derive(Clone, Debug)]
pub struct SweepOptions {
    /// The worlds.
    pub source: WorldSource,
    /// The seeds.
    pub seeds: SeedRange,
    /// The slice of them to fly.
    pub shard: Shard,
    /// Parallel runs (each with its own engine); `None`: one per core.
    pub jobs: Option<usize>,
    /// The engine, started afresh for every run (no state carries from run to run).
    pub engine: EngineCommand,
    /// Its label.
    pub engine_label: String,
    /// The knowledge base.
    pub kb: KnowledgeBase,
    /// Slicing on.
    pub slicing: bool,
    /// Per-query engine time limit.
    pub timeout: std::time::Duration,
    /// Engine reply bounds.
    pub limits: ReplyLimits,
    /// Simulated time per decision (fixed values keep sweeps deterministic).
    pub reasoning_latency: ReasoningLatency,
}

impl SweepOptions {
    /// The summary's header.
    pub fn header(&self) -> SweepHeader {
        SweepHeader {
            scenario: self.source.label().to_string(),
            seeds: self.seeds,
            shard: self.shard,
            engine: self.engine_label.clone(),
            reasoning_latency: self.reasoning_latency.label(),
        }
    }
}

/// Collects the drone's positions from the pose trail, at every observation and step.
struct Trail(Vec<[f64; 3]>);

impl Trail {
    fn take(&mut self, env: &mut dyn Environment) {
        self.0.extend(
            env.take_pose_trail()
                .iter()
                .map(|(_, p): &(f64, Pose)| [p.position.x, p.position.y, p.position.z]),
        );
    }
}

impl Observer for Trail {
    fn on_observe(&mut self, env: &mut dyn Environment) {
        self.take(env);
    }
    fn on_step(&mut self, env: &mut dyn Environment) {
        self.take(env);
    }
}

/// Flies seed `seed`: a failed mission is a line; a knowledge base the engine rejects is an
/// error (bad input); any other failure is a line with `end` = `error`.
fn fly_one(opts: &SweepOptions, seed: u64) -> crate::Result<RunLine> {
    let failed = |detail: String| RunLine {
        kind: "run".into(),
        seed,
        world_digest: String::new(),
        success: false,
        end: "error".into(),
        end_detail: detail,
        decisions: 0,
        actions: 0,
        sim_time_s: 0.0,
        violations: 0,
        violation_kinds: Vec::new(),
        reports: Vec::new(),
        actions_digest: hex(Fnv1a::new().0),
        path_length_m: 0.0,
        path_cm: Vec::new(),
        reasoning_ms_p50: 0.0,
        feasible: None,
        correct: false,
    };
    let world = match opts.source.world(seed) {
        Ok(w) => w,
        Err(e) => return Ok(failed(format!("making the world of seed {seed}: {e}"))),
    };
    let digest = world_digest(&world);
    let feasible = world.feasible.as_ref().map(|(f, _)| *f);
    let mut sim = match vecsra_sim::Sim::new(&world, world.seed) {
        Ok(s) => s,
        Err(e) => {
            return Ok(RunLine {
                world_digest: hex(digest),
                ..failed(format!("building the world of seed {seed}: {e}"))
            });
        }
    };
    let config = AgentConfig {
        slicing: opts.slicing,
        query_timeout: opts.timeout,
        reasoning_latency: opts.reasoning_latency,
        ..AgentConfig::default()
    };
    let mut trail = Trail(Vec::new());
    sim.start_pose_trail(TRAIL_HZ);
    trail.0.push({
        let p = sim.scene().drone.position;
        [p.x, p.y, p.z]
    });
    let report = PipeReasoner::new(opts.engine.clone()).and_then(|r| {
        let mut reasoner = r.with_limits(opts.limits);
        let mut agent = match Agent::new(&mut reasoner, &opts.kb, config) {
            Ok(a) => a,
            Err(e) if e.is_engine_failure() => {
                return Ok(vecsra_core::agent::engine_failed_before_flight(&sim, &e));
            }
            Err(e) => return Err(e),
        };
        agent.run(&mut sim, &mut trail)
    });
    match report {
        Ok(report) => {
            trail.take(&mut sim);
            Ok(run_line(seed, digest, feasible, &report, &trail.0))
        }
        Err(e @ CoreError::KbRejected { .. }) => {
            Err(e).context("loading the knowledge base into the engine")
        }
        Err(e) => Ok(RunLine {
            world_digest: hex(digest),
            ..failed(format!("seed {seed}: {e}"))
        }),
    }
}

/// Flies the sweep: writes each run's line to `out` in seed order as soon as it and every
/// earlier seed are done, then the summary line (when `lines` is true; else nothing is
/// written to `out`). `progress` is told the runs finished so far (on the calling thread).
/// Returns the summary.
///
/// # Errors
/// A thread pool that cannot start, an engine that rejects the knowledge base, a failed write.
pub fn sweep(
    opts: &SweepOptions,
    out: &mut dyn Write,
    lines: bool,
    progress: &mut dyn FnMut(u64),
) -> crate::Result<Summary> {
    let started = Instant::now();
    let seeds: Vec<u64> = opts.seeds.seeds(opts.shard).collect();
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(j) = opts.jobs {
        if j == 0 {
            bail!("--jobs 0: give at least 1 parallel run");
        }
        pool = pool.num_threads(j);
    }
    let pool = pool.build().context("starting the sweep's threads")?;
    let stop = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<(usize, crate::Result<RunLine>)>();
    let mut tally = Tally::new(&opts.header());
    let mut written_runs = 0usize;
    let written = std::thread::scope(|scope| {
        let seeds = &seeds;
        let stop = &stop;
        let pool = &pool;
        scope.spawn(move || {
            pool.install(|| {
                // Bridged, the workers take the seeds in order, so the lines stream out with
                // few waiting (an indexed split would hold back the second half).
                seeds
                    .iter()
                    .copied()
                    .enumerate()
                    .par_bridge()
                    .for_each_with(tx, |tx, (i, seed)| {
                        if stop.load(Ordering::Relaxed) {
                            return;
                        }
                        let _ = tx.send((i, fly_one(opts, seed)));
                    });
            });
        });
        // Lines leave in seed order: later seeds wait here until the earlier ones are in.
        let mut pending: BTreeMap<usize, RunLine> = BTreeMap::new();
        let mut done = 0u64;
        let result = (|| -> crate::Result<()> {
            for (i, r) in rx.iter() {
                let line = r?;
                done += 1;
                progress(done);
                pending.insert(i, line);
                while let Some(line) = pending.remove(&written_runs) {
                    if lines {
                        writeln!(out, "{}", serde_json::to_string(&line)?)?;
                    }
                    tally.add(&line);
                    written_runs += 1;
                }
            }
            Ok(())
        })();
        if result.is_err() {
            stop.store(true, Ordering::Relaxed);
        }
        result
    });
    written?;
    if written_runs != seeds.len() {
        bail!(
            "the sweep stopped after {written_runs} of {} runs",
            seeds.len()
        );
    }
    let summary = tally.finish(started.elapsed().as_secs_f64());
    if lines {
        writeln!(out, "{}", serde_json::to_string(&summary)?)?;
    }
    out.flush()?;
    Ok(summary)
}

// ------------------------------------------------------------------ merging shards

/// A JSON object's fields, read one by one so that an error names the field.
struct Fields<'a> {
    obj: &'a Map<String, Value>,
    at: &'a str,
}

impl Fields<'_> {
    fn get<T: DeserializeOwned>(&self, name: &str) -> crate::Result<T> {
        let Some(v) = self.obj.get(name) else {
            bail!("{}: field `{name}`: missing", self.at);
        };
        serde_json::from_value(v.clone())
            .map_err(|e| EvalError::Input(format!("{}: field `{name}`: {e}", self.at)))
    }

    fn only(&self, known: &[&str]) -> crate::Result<()> {
        if let Some(k) = self.obj.keys().find(|k| !known.contains(&k.as_str())) {
            bail!("{}: field `{k}`: unknown field", self.at);
        }
        Ok(())
    }
}

const RUN_FIELDS: &[&str] = &[
    "kind",
    "seed",
    "world_digest",
    "success",
    "end",
    "end_detail",
    "decisions",
    "actions",
    "sim_time_s",
    "violations",
    "violation_kinds",
    "reports",
    "actions_digest",
    "path_length_m",
    "path_cm",
    "reasoning_ms_p50",
    "feasible",
    "correct",
];

const SUMMARY_FIELDS: &[&str] = &[
    "kind",
    "scenario",
    "seeds",
    "shard",
    "engine",
    "reasoning_latency",
    "path_points",
    "path_tolerance_m",
    "runs",
    "successes",
    "violations",
    "violation_kinds",
    "infeasible",
    "end_reasons",
    "distinct_action_sequences",
    "distinct_paths",
    "distinct_trajectories",
    "feasible_runs",
    "feasible_successes",
    "infeasible_worlds",
    "infeasible_correct",
    "failing_seeds",
    "timing",
];

fn read_run(f: &Fields<'_>) -> crate::Result<RunLine> {
    f.only(RUN_FIELDS)?;
    let line = RunLine {
        kind: f.get("kind")?,
        seed: f.get("seed")?,
        world_digest: f.get("world_digest")?,
        success: f.get("success")?,
        end: f.get("end")?,
        end_detail: f.get("end_detail")?,
        decisions: f.get("decisions")?,
        actions: f.get("actions")?,
        sim_time_s: f.get("sim_time_s")?,
        violations: f.get("violations")?,
        violation_kinds: f.get("violation_kinds")?,
        reports: f.get("reports")?,
        actions_digest: f.get("actions_digest")?,
        path_length_m: f.get("path_length_m")?,
        path_cm: f.get("path_cm")?,
        reasoning_ms_p50: f.get("reasoning_ms_p50")?,
        feasible: f.get("feasible")?,
        correct: f.get("correct")?,
    };
    if line.correct != is_correct(line.feasible, line.success, &line.end, line.violations) {
        bail!(
            "{}: field `correct`: {} does not follow from `feasible`, `success`, `end` and \
             `violations`",
            f.at,
            line.correct
        );
    }
    if line.violations != line.violation_kinds.len() {
        bail!(
            "{}: field `violations`: {} but `violation_kinds` lists {}",
            f.at,
            line.violations,
            line.violation_kinds.len()
        );
    }
    if !line.path_cm.is_empty() && line.path_cm.len() != PATH_POINTS {
        bail!(
            "{}: field `path_cm`: {} points, expected {PATH_POINTS}",
            f.at,
            line.path_cm.len()
        );
    }
    Ok(line)
}

fn read_summary(f: &Fields<'_>) -> crate::Result<Summary> {
    f.only(SUMMARY_FIELDS)?;
    Ok(Summary {
        kind: f.get("kind")?,
        scenario: f.get("scenario")?,
        seeds: f.get("seeds")?,
        shard: f.get("shard")?,
        engine: f.get("engine")?,
        reasoning_latency: f.get("reasoning_latency")?,
        path_points: f.get("path_points")?,
        path_tolerance_m: f.get("path_tolerance_m")?,
        runs: f.get("runs")?,
        successes: f.get("successes")?,
        violations: f.get("violations")?,
        violation_kinds: f.get("violation_kinds")?,
        infeasible: f.get("infeasible")?,
        end_reasons: f.get("end_reasons")?,
        distinct_action_sequences: f.get("distinct_action_sequences")?,
        distinct_paths: f.get("distinct_paths")?,
        distinct_trajectories: f.get("distinct_trajectories")?,
        feasible_runs: f.get("feasible_runs")?,
        feasible_successes: f.get("feasible_successes")?,
        infeasible_worlds: f.get("infeasible_worlds")?,
        infeasible_correct: f.get("infeasible_correct")?,
        failing_seeds: f.get("failing_seeds")?,
        timing: f.get("timing")?,
    })
}

/// One shard's file, read and checked.
struct ShardFile {
    path: PathBuf,
    header: SweepHeader,
    runs: Vec<RunLine>,
    wall_s: f64,
}

/// Reads a sweep's JSON lines (one unsharded or merged sweep, or one shard), with every check
/// `sweep merge` makes; returns its summary (recounted from the lines) and its runs.
///
/// # Errors
/// The file cannot be read, or a line or the summary is bad (`FILE:LINE: field ...`).
pub fn read_sweep(path: &Path) -> crate::Result<(Summary, Vec<RunLine>)> {
    let f = read_shard(path)?;
    let summary = summarize(&f.header, &f.runs, f.wall_s);
    Ok((summary, f.runs))
}

fn read_shard(path: &Path) -> crate::Result<ShardFile> {
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| EvalError::Input(format!("{shown}: cannot read: {e}")))?;
    let mut runs = Vec::new();
    let mut summary: Option<(usize, Summary)> = None;
    for (n, line) in text.lines().enumerate() {
        let at = format!("{shown}:{}", n + 1);
        if line.trim().is_empty() {
            continue;
        }
        if let Some((m, _)) = &summary {
            bail!("{at}: a line after the summary (line {m}); the summary must be last");
        }
        let value: Value = serde_json::from_str(line)
            .map_err(|e| EvalError::Input(format!("{at}: not a JSON line: {e}")))?;
        let Value::Object(obj) = value else {
            bail!("{at}: not a JSON object");
        };
        let f = Fields { obj: &obj, at: &at };
        match f.get::<String>("kind")?.as_str() {
            "run" => runs.push(read_run(&f)?),
            "summary" => summary = Some((n + 1, read_summary(&f)?)),
            other => bail!("{at}: field `kind`: `{other}`, expected `run` or `summary`"),
        }
    }
    let Some((line, s)) = summary else {
        bail!("{shown}: no summary line (was the sweep interrupted?)");
    };
    let at = format!("{shown}:{line}");
    let seeds = SeedRange::parse(&s.seeds)
        .map_err(|e| EvalError::Input(format!("{at}: field `seeds`: {e}")))?;
    let shard = match &s.shard {
        None => Shard::ALL,
        Some(t) => {
            Shard::parse(t).map_err(|e| EvalError::Input(format!("{at}: field `shard`: {e}")))?
        }
    };
    if s.path_points != PATH_POINTS || s.path_tolerance_m != PATH_TOLERANCE_M {
        bail!(
            "{at}: field `path_points`: {} points at {} m, this build compares {PATH_POINTS} \
             at {PATH_TOLERANCE_M} m",
            s.path_points,
            s.path_tolerance_m
        );
    }
    let header = SweepHeader {
        scenario: s.scenario,
        seeds,
        shard,
        engine: s.engine,
        reasoning_latency: s.reasoning_latency,
    };
    let want: Vec<u64> = seeds.seeds(shard).collect();
    let got: Vec<u64> = runs.iter().map(|r| r.seed).collect();
    if want != got {
        let first_bad = want
            .iter()
            .zip(&got)
            .position(|(a, b)| a != b)
            .unwrap_or(want.len().min(got.len()));
        bail!(
            "{at}: field `runs`: shard {} of seeds {seeds} has {} runs, the file {} (first \
             difference at run {}: expected seed {}, found {})",
            shard.label().unwrap_or_else(|| "0/1".into()),
            want.len(),
            got.len(),
            first_bad + 1,
            want.get(first_bad)
                .map_or("none".to_string(), u64::to_string),
            got.get(first_bad)
                .map_or("none".to_string(), u64::to_string)
        );
    }
    if s.runs != runs.len() as u64 {
        bail!(
            "{at}: field `runs`: {} but the file has {} run lines",
            s.runs,
            runs.len()
        );
    }
    Ok(ShardFile {
        path: path.to_path_buf(),
        header,
        runs,
        wall_s: s.timing.wall_s,
    })
}

/// Merges the files of shards `0/N` .. `N-1/N` of one sweep (or one unsharded file): writes
/// every run line in seed order and the summary to `out` (when `lines`), and returns the
/// summary, the same as the unsharded sweep's but for `timing`.
///
/// # Errors
/// No file, a file that cannot be read or has a bad line (`FILE:LINE: field ...`), files of
/// different sweeps, a shard given twice or missing.
pub fn merge(files: &[PathBuf], out: &mut dyn Write, lines: bool) -> crate::Result<Summary> {
    if files.is_empty() {
        bail!("sweep merge: give the JSON-lines files of the shards");
    }
    let shards = files
        .iter()
        .map(|p| read_shard(p))
        .collect::<crate::Result<Vec<_>>>()?;
    let first = &shards[0];
    let mut by_index: BTreeMap<u64, &ShardFile> = BTreeMap::new();
    for s in &shards {
        let (a, b) = (&first.header, &s.header);
        let differs = [
            ("scenario", a.scenario.clone(), b.scenario.clone()),
            ("seeds", a.seeds.to_string(), b.seeds.to_string()),
            ("engine", a.engine.clone(), b.engine.clone()),
            (
                "reasoning_latency",
                a.reasoning_latency.clone(),
                b.reasoning_latency.clone(),
            ),
            (
                "shard",
                format!("of {}", a.shard.count),
                format!("of {}", b.shard.count),
            ),
        ];
        for (field, x, y) in differs {
            if x != y {
                bail!(
                    "{}: field `{field}`: `{y}`, but {} has `{x}`: the files are not shards of \
                     one sweep",
                    s.path.display(),
                    first.path.display()
                );
            }
        }
        if let Some(other) = by_index.insert(s.header.shard.index, s) {
            bail!(
                "{}: field `shard`: shard {}/{} is also {} (overlapping shards)",
                s.path.display(),
                s.header.shard.index,
                s.header.shard.count,
                other.path.display()
            );
        }
    }
    let count = first.header.shard.count;
    if let Some(missing) = (0..count).find(|k| !by_index.contains_key(k)) {
        bail!(
            "sweep merge: shard {missing}/{count} is missing (give the files of all {count} \
             shards)"
        );
    }
    let mut runs: Vec<RunLine> = shards.iter().flat_map(|s| s.runs.iter().cloned()).collect();
    runs.sort_by_key(|r| r.seed);
    let header = SweepHeader {
        shard: Shard::ALL,
        ..first.header.clone()
    };
    let summary = summarize(&header, &runs, shards.iter().map(|s| s.wall_s).sum());
    if lines {
        for r in &runs {
            writeln!(out, "{}", serde_json::to_string(r)?)?;
        }
        writeln!(out, "{}", serde_json::to_string(&summary)?)?;
    }
    out.flush()?;
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_parse_inclusive_and_reject_bad_ranges() {
        assert_eq!(
            SeedRange::parse("1..1000").unwrap(),
            SeedRange {
                first: 1,
                last: 1000
            }
        );
        assert_eq!(SeedRange::parse("1..1000").unwrap().len(), 1000);
        assert_eq!(
            SeedRange::parse("3..=5").unwrap(),
            SeedRange { first: 3, last: 5 }
        );
        assert_eq!(SeedRange::parse("7").unwrap().len(), 1);
        for (bad, says) in [
            ("5..3", "before the first"),
            ("x..y", "not a whole number"),
            ("1..99999999999999999999", "not a whole number"),
            ("-1..3", "not a whole number"),
            ("", "not a whole number"),
            ("0..18446744073709551615", "at most"),
        ] {
            let e = SeedRange::parse(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("--seeds {bad}:")), "{e}");
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn shards_parse_and_partition_the_seeds() {
        for bad in ["3/2", "0/0", "2/2", "a/2", "1", "1/b", "-1/2"] {
            let e = Shard::parse(bad).unwrap_err().to_string();
            assert!(e.starts_with(&format!("--shard {bad}:")), "{e}");
        }
        let r = SeedRange::parse("10..19").unwrap();
        let s0: Vec<u64> = r.seeds(Shard::parse("0/3").unwrap()).collect();
        let s1: Vec<u64> = r.seeds(Shard::parse("1/3").unwrap()).collect();
        let s2: Vec<u64> = r.seeds(Shard::parse("2/3").unwrap()).collect();
        assert_eq!(s0, [10, 13, 16, 19]);
        assert_eq!(s1, [11, 14, 17]);
        assert_eq!(s2, [12, 15, 18]);
        assert_eq!(r.seeds(Shard::ALL).count(), 10);
        assert_eq!(Shard::parse("0/1").unwrap().label(), None);
    }

    #[test]
    fn resampling_is_by_arc_length() {
        // An L: 10 m east then 10 m north, with a hover (repeated point) in the corner.
        let trail = [
            [0.0, 0.0, 1.0],
            [10.0, 0.0, 1.0],
            [10.0, 0.0, 1.0],
            [10.0, 10.0, 1.0],
        ];
        let p = resample(&trail);
        assert_eq!(p.len(), PATH_POINTS);
        assert_eq!(p[0], [0, 0, 100]);
        assert_eq!(p[PATH_POINTS / 2], [1000, 0, 100]);
        assert_eq!(p[PATH_POINTS - 1], [1000, 1000, 100]);
        assert_eq!(p[8], [500, 0, 100]);
        // Never moved: every point at the start.
        assert!(
            resample(&[[1.0, 2.0, 3.0]])
                .iter()
                .all(|q| *q == [100, 200, 300])
        );
        assert!(resample(&[]).is_empty());
    }

    #[test]
    fn paths_within_five_metres_everywhere_are_one_path() {
        let line = |dy: f64| resample(&[[0.0, dy, 1.0], [100.0, dy, 1.0]]);
        let mut c = PathClusters::default();
        assert!(c.insert(0, &line(0.0)));
        assert!(!c.insert(0, &line(4.9)), "4.9 m apart: the same path");
        assert!(!c.insert(0, &line(-5.0)), "exactly 5 m: the same path");
        assert!(
            c.insert(0, &line(5.1)),
            "5.1 m from the only representative"
        );
        assert!(!c.insert(0, &line(8.0)), "within 5 m of the second");
        assert!(
            c.insert(7, &line(0.0)),
            "another group has its own representatives"
        );
        assert_eq!(c.len(), 3);
        assert!((path_distance_m(&line(0.0), &line(3.0)) - 3.0).abs() < 1e-9);
        // A detour in the middle only: far apart although the ends agree.
        let detour = resample(&[[0.0, 0.0, 1.0], [50.0, 30.0, 1.0], [100.0, 0.0, 1.0]]);
        assert!(path_distance_m(&line(0.0), &detour) > PATH_TOLERANCE_M);
        assert!(c.insert(0, &detour));
    }

    #[test]
    fn the_grid_misses_no_near_path() {
        // Brute force against the bucketed count on many random-ish paths near cell edges.
        let mut x = 12345u64;
        let mut next = || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 33) % 2000) as f64 / 100.0 - 10.0
        };
        let paths: Vec<PathCm> = (0..300)
            .map(|_| {
                let (a, b) = (next(), next());
                resample(&[[a, b, 0.0], [a + 5.0 + next(), b + next(), next()]])
            })
            .collect();
        let mut c = PathClusters::default();
        let mut reps: Vec<&PathCm> = Vec::new();
        for p in &paths {
            let brute = reps
                .iter()
                .all(|r| path_distance_m(r, p) > PATH_TOLERANCE_M);
            assert_eq!(c.insert(0, p), brute);
            if brute {
                reps.push(p);
            }
        }
        assert!(reps.len() > 5 && reps.len() < 300, "{}", reps.len());
    }

    fn line(seed: u64, success: bool, end: &str, actions: &str, dy: f64) -> RunLine {
        RunLine {
            kind: "run".into(),
            seed,
            world_digest: hex(1),
            success,
            end: end.into(),
            end_detail: end.into(),
            decisions: 3,
            actions: 3,
            sim_time_s: 10.0,
            violations: usize::from(!success),
            violation_kinds: if success {
                vec![]
            } else {
                vec!["collision".into()]
            },
            reports: vec![],
            actions_digest: actions.into(),
            path_length_m: 100.0,
            path_cm: resample(&[[0.0, dy, 1.0], [100.0, dy, 1.0]]),
            reasoning_ms_p50: 1.0,
            feasible: None,
            correct: success,
        }
    }

    fn header(shard: Shard) -> SweepHeader {
        SweepHeader {
            scenario: "t".into(),
            seeds: SeedRange { first: 1, last: 4 },
            shard,
            engine: "bundled".into(),
            reasoning_latency: "0".into(),
        }
    }

    #[test]
    fn the_summary_counts() {
        let runs = [
            line(1, true, "complete", "a", 0.0),
            line(2, true, "complete", "a", 1.0), // same actions, same path
            line(3, false, "infeasible", "b", 1.0), // other actions, same path
            line(4, true, "complete", "a", 20.0), // same actions, other path
        ];
        let s = summarize(&header(Shard::ALL), &runs, 1.0);
        assert_eq!(
            (s.runs, s.successes, s.infeasible, s.violations),
            (4, 3, 1, 1)
        );
        assert_eq!(s.distinct_action_sequences, 2);
        assert_eq!(s.distinct_paths, 2);
        assert_eq!(s.distinct_trajectories, 3);
        assert_eq!(s.violation_kinds.get("collision"), Some(&1));
        assert_eq!(s.end_reasons.get("complete"), Some(&3));
        assert_eq!(
            s.failing_seeds,
            [FailingSeed {
                seed: 3,
                end: "infeasible".into(),
                end_detail: "infeasible".into()
            }]
        );
    }

    fn write_shard(dir: &Path, name: &str, shard: Shard, runs: &[RunLine]) -> PathBuf {
        let mut text = String::new();
        let mine: Vec<RunLine> = runs
            .iter()
            .filter(|r| header(shard).seeds.seeds(shard).any(|s| s == r.seed))
            .cloned()
            .collect();
        for r in &mine {
            text.push_str(&serde_json::to_string(r).unwrap());
            text.push('\n');
        }
        text.push_str(&serde_json::to_string(&summarize(&header(shard), &mine, 2.0)).unwrap());
        text.push('\n');
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn merged_shards_are_the_unsharded_sweep_and_bad_sets_are_refused() {
        let dir = std::env::temp_dir().join(format!("vecsra-sweep-merge-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let runs = [
            line(1, true, "complete", "a", 0.0),
            line(2, false, "time_limit", "b", 9.0),
            line(3, true, "complete", "a", 0.0),
            line(4, true, "complete", "c", 30.0),
        ];
        let whole = summarize(&header(Shard::ALL), &runs, 0.0);
        let s0 = write_shard(&dir, "s0.jsonl", Shard { index: 0, count: 2 }, &runs);
        let s1 = write_shard(&dir, "s1.jsonl", Shard { index: 1, count: 2 }, &runs);
        let mut out = Vec::new();
        let merged = merge(&[s1.clone(), s0.clone()], &mut out, true).unwrap();
        assert_eq!(merged.timing.wall_s, 4.0);
        assert_eq!(
            Summary {
                timing: whole.timing.clone(),
                ..merged
            },
            whole
        );
        let text = String::from_utf8(out).unwrap();
        assert_eq!(text.lines().count(), 5);
        let err = |files: &[PathBuf]| merge(files, &mut Vec::new(), true).unwrap_err().to_string();
        assert!(err(std::slice::from_ref(&s0)).contains("shard 1/2 is missing"));
        let e = err(&[s0.clone(), s0.clone(), s1.clone()]);
        assert!(e.contains("overlapping"), "{e}");
        let s3 = write_shard(&dir, "s3.jsonl", Shard { index: 0, count: 3 }, &runs);
        assert!(err(&[s0.clone(), s3]).contains("field `shard`"));
        // A bad line names the file, the line and the field.
        let text = std::fs::read_to_string(&s1).unwrap();
        let bad = dir.join("bad.jsonl");
        std::fs::write(&bad, text.replacen("\"seed\":2", "\"seed\":\"two\"", 1)).unwrap();
        let e = err(&[s0.clone(), bad.clone()]);
        assert!(
            e.starts_with(&format!("{}:1: field `seed`:", bad.display())),
            "{e}"
        );
        std::fs::write(&bad, text.replacen("{", "{\"colour\":1,", 1)).unwrap();
        assert!(err(std::slice::from_ref(&bad)).contains(":1: field `colour`: unknown"));
        std::fs::write(&bad, format!("{text}not json\n")).unwrap();
        assert!(err(std::slice::from_ref(&bad)).contains(":4: a line after the summary (line 3)"));
        let mut lines: Vec<&str> = text.lines().collect();
        lines.remove(0);
        std::fs::write(&bad, lines.join("\n")).unwrap();
        assert!(err(std::slice::from_ref(&bad)).contains("field `runs`"));
        std::fs::write(&bad, "").unwrap();
        assert!(err(&[bad]).contains("no summary line"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn the_world_of_a_seed_is_the_scenario_drawn_from_that_seed() {
        let base = vecsra_sim::load_scenario("inspection").unwrap();
        let w = world_for(&base, 42).unwrap();
        assert_eq!(w.seed, 42);
        // The bundled missions have ranges: seed 42 draws another world, the same each time.
        assert_ne!(world_digest(&w), world_digest(&base));
        assert_eq!(
            world_digest(&w),
            world_digest(&world_for(&base, 42).unwrap())
        );
        assert_ne!(
            world_digest(&w),
            world_digest(&world_for(&base, 43).unwrap())
        );
        let mut other = base.clone();
        other.params.max_speed_h += 1.0;
        assert_ne!(world_digest(&other), world_digest(&base));
        // The digest is the world's, not the goal's: two missions over one city share it.
        let debris = vecsra_sim::load_scenario("debris").unwrap();
        assert_eq!(world_digest(&debris), world_digest(&base));
    }
}
