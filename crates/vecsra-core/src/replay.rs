//! Replaying a mission's decisions for latency figures (issue 7): the machinery shared by
//! `cargo bench -p vecsra-core --bench decision` (criterion) and `vecsra-cli eval
//! --bench-table` (the README's table).
//!
//! A mission is flown once by the real agent ([`record`]); every decision's observation and
//! the memory the agent had then are kept. Replaying sends each decision's facts to a
//! [`Reasoner`] (only the predicates that changed since the previous decision, as the agent
//! does) and asks its `choose_action` query, on the rule slice with the first fact slice
//! (radius [`RADIUS_M`] around the drone) or on the whole knowledge base with every fact.
//! [`with_clutter`] adds irrelevant objects to an observation, for the growth sweep.
//!
//! Times are wall-clock per decision (facts plus query), summarized by nearest rank over
//! every decision of every pass ([`Percentiles`]).

use std::time::{Duration, Instant};

use serde::Serialize;

use crate::agent::{Agent, AgentConfig, query_pred};
use crate::env::{
    Command, Environment, Mission, ObjectKind, ObjectObs, Observation, Outcome, Report, Scene,
    Vec3, Violation,
};
use crate::error::CoreError;
use crate::facts::{dynamic_predicates, emit_facts, query_text};
use crate::kb::KnowledgeBase;
use crate::memory::Memory;
use crate::reasoner::{ProgramSpec, QueryOptions, Reasoner, TreeNeed};
use crate::record::{MissionReport, Percentiles};
use crate::slice::{FactSlicer, RuleSlice, SliceLevel};

/// The first fact-slice radius of the replayed sliced decisions, metres (the agent's
/// default, [`AgentConfig::default`]).
pub const RADIUS_M: f64 = 40.0;

/// One decision's inputs.
#[derive(Clone, Debug)]
pub struct Decision {
    /// What the agent observed.
    pub obs: Observation,
    /// The agent's memory at that point.
    pub memory: Memory,
}

/// A recorded mission.
#[derive(Clone, Debug)]
pub struct Recording {
    /// The task's name (the scenario's).
    pub task: String,
    /// The mission.
    pub mission: Mission,
    /// Its decisions in order.
    pub decisions: Vec<Decision>,
}

/// An environment that passes through and keeps each observation with the memory the
/// agent has at that point (rebuilt the way the agent builds it).
struct Capture<'e> {
    inner: &'e mut dyn Environment,
    memory: Memory,
    last: Option<Observation>,
    decisions: Vec<Decision>,
}

impl Environment for Capture<'_> {
    fn mission(&self) -> Mission {
        self.inner.mission()
    }
    fn observe(&mut self) -> Observation {
        let obs = self.inner.observe();
        self.memory.observe(&obs);
        self.decisions.push(Decision {
            obs: obs.clone(),
            memory: self.memory.clone(),
        });
        self.last = Some(obs.clone());
        obs
    }
    fn execute(&mut self, command: &Command) -> Outcome {
        let out = self.inner.execute(command);
        if let Some(obs) = &self.last {
            self.memory.record(obs, command, &out);
        }
        out
    }
    fn scene(&self) -> Scene {
        self.inner.scene()
    }
    fn sim_time(&self) -> f64 {
        self.inner.sim_time()
    }
    fn safety_report(&self) -> Vec<Violation> {
        self.inner.safety_report()
    }
    fn reports(&self) -> Vec<Report> {
        self.inner.reports()
    }
    fn pass_time(&mut self, seconds: f64) -> f64 {
        self.inner.pass_time(seconds)
    }
}

/// Flies the mission of `env` with the default agent over `reasoner`, keeping every
/// decision.
///
/// # Errors
/// Engine or knowledge-base failures.
pub fn record(
    task: &str,
    env: &mut dyn Environment,
    reasoner: &mut dyn Reasoner,
    kb: &KnowledgeBase,
) -> Result<(Recording, MissionReport), CoreError> {
    let mission = env.mission();
    let mut agent = Agent::new(reasoner, kb, AgentConfig::default())?;
    let mut cap = Capture {
        inner: env,
        memory: Memory::new(),
        last: None,
        decisions: Vec::new(),
    };
    let report = agent.run(&mut cap, &mut ())?;
    Ok((
        Recording {
            task: task.into(),
            mission,
            decisions: cap.decisions,
        },
        report,
    ))
}

/// Adds `n` irrelevant debris objects on a grid east of the bundled city (x 130..195 m,
/// y -190..190 m, on the ground), with their distances to the drone.
pub fn with_clutter(obs: &Observation, n: usize) -> Observation {
    let mut o = obs.clone();
    let side = (n as f64).sqrt().ceil().max(1.0) as usize;
    let step = 65.0 / side as f64;
    for i in 0..n {
        let position = Vec3::new(
            130.0 + (i % side) as f64 * step,
            -190.0 + (i / side) as f64 * (380.0 / side as f64),
            0.25,
        );
        let d = position.distance(&obs.drone.position);
        o.objects.push(ObjectObs {
            id: format!("clutter{i}"),
            kind: ObjectKind::Debris,
            position,
            half_extents: Vec3::new(0.25, 0.25, 0.25),
            top_z: 0.5,
            velocity: Vec3::default(),
            distance_m: (d - 0.25).max(0.0),
            held: false,
            seen: true,
        });
    }
    o
}

/// Which program a replayed decision asks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Variant {
    /// The rule slice with the first fact slice.
    Sliced,
    /// The whole knowledge base with every fact.
    Full,
}

impl Variant {
    /// `sliced` or `full`.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Sliced => "sliced",
            Variant::Full => "full",
        }
    }

    fn program(self) -> &'static str {
        match self {
            Variant::Sliced => "slice",
            Variant::Full => "full",
        }
    }
}

/// What one replayed decision sends: the program, the facts per dynamic predicate, the
/// query, and how many facts that is.
#[derive(Clone, Debug)]
pub struct Item {
    /// `slice` or `full`.
    pub program: &'static str,
    /// `(name/arity, facts text)` for every dynamic predicate of the program.
    pub facts: Vec<(String, String)>,
    /// The `choose_action` query.
    pub query: String,
    /// Facts in `facts`.
    pub fact_count: usize,
}

/// The two programs in a reasoner, with their dynamic predicates.
#[derive(Clone, Debug)]
pub struct Programs {
    slice: std::sync::Arc<RuleSlice>,
    slice_dynamic: Vec<String>,
    full_dynamic: Vec<String>,
}

impl Programs {
    /// The fraction of the knowledge base's clauses the rule slice keeps.
    pub fn kept_rule_fraction(&self) -> f64 {
        self.slice.keep.len() as f64 / self.slice.total_clauses.max(1) as f64
    }
}

/// Loads `slice` (the rule slice) and `full` (the whole knowledge base) into `reasoner`.
///
/// # Errors
/// The engine refuses a program.
pub fn load_programs(
    reasoner: &mut dyn Reasoner,
    kb: &KnowledgeBase,
) -> Result<Programs, CoreError> {
    let dynamic: Vec<String> = dynamic_predicates().iter().map(|s| s.to_string()).collect();
    let slice = RuleSlice::cached(kb, &query_pred());
    let full = RuleSlice::full(kb, &query_pred());
    let slice_dynamic = slice.dynamic_in_slice(&dynamic);
    reasoner.load(&ProgramSpec {
        name: "slice".into(),
        text: slice.text.clone(),
        dynamic: slice_dynamic.clone(),
        forall: crate::agent::AGENT_FORALL,
    })?;
    reasoner.load(&ProgramSpec {
        name: "full".into(),
        text: full.text.clone(),
        dynamic: dynamic.clone(),
        forall: crate::agent::AGENT_FORALL,
    })?;
    Ok(Programs {
        slice,
        slice_dynamic,
        full_dynamic: dynamic,
    })
}

/// The replay items of a recording for one variant, with `clutter` irrelevant objects added
/// to every observation.
pub fn items(progs: &Programs, rec: &Recording, variant: Variant, clutter: usize) -> Vec<Item> {
    rec.decisions
        .iter()
        .map(|d| {
            let obs = if clutter > 0 {
                with_clutter(&d.obs, clutter)
            } else {
                d.obs.clone()
            };
            let facts = emit_facts(&obs, &d.memory, &rec.mission);
            let query = query_text(&obs, &rec.mission);
            let (set, preds) = match variant {
                Variant::Sliced => {
                    let slicer = FactSlicer::new(&obs, &rec.mission.goal);
                    let uses = progs.slice.fact_uses(&facts);
                    let set = progs.slice.slice_facts(
                        &facts,
                        &uses,
                        &slicer,
                        SliceLevel::Radius { radius_m: RADIUS_M },
                    );
                    (set, &progs.slice_dynamic)
                }
                Variant::Full => (facts, &progs.full_dynamic),
            };
            let payload: Vec<(String, String)> = preds
                .iter()
                .map(|p| (p.clone(), set.predicate_text(p)))
                .collect();
            Item {
                program: variant.program(),
                fact_count: payload.iter().map(|(_, t)| t.lines().count()).sum(),
                facts: payload,
                query,
            }
        })
        .collect()
}

/// The query options of replayed decisions (30 s limit, no `--human` text, the tree's top
/// only: what the one-line reason of a decision needs, [`TreeNeed::Reason`]).
pub fn options() -> QueryOptions {
    QueryOptions {
        timeout: Duration::from_secs(30),
        human: false,
        tree: TreeNeed::Reason,
    }
}

/// Replays one decision; the engine's steps to its first answer.
///
/// # Errors
/// Engine failures, or a decision without an answer (the recorded mission had one).
pub fn decide(
    reasoner: &mut dyn Reasoner,
    item: &Item,
    opts: &QueryOptions,
) -> Result<u64, CoreError> {
    decide_timed(reasoner, item, opts).map(|(steps, _)| steps)
}

/// [`decide`], with the solver's own time to the first answer when the engine reports it
/// (`solve_ms`, docs/protocol.md §2).
///
/// # Errors
/// As [`decide`].
pub fn decide_timed(
    reasoner: &mut dyn Reasoner,
    item: &Item,
    opts: &QueryOptions,
) -> Result<(u64, Option<f64>), CoreError> {
    let d = reasoner.decide(item.program, &item.facts, &item.query, opts)?;
    let solve = d.result.solve_ms;
    match d.result.answer {
        Some(a) => Ok((a.steps.unwrap_or(0), solve)),
        None => Err(CoreError::InProcess {
            message: format!(
                "replayed decision `{}` on `{}` found no action ({:?})",
                item.query, item.program, d.result.status
            ),
        }),
    }
}

/// One line of the latency table.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The task, or `delivery +N objects`.
    pub case: String,
    /// `pipe` or `inproc`.
    pub backend: String,
    /// Sliced or full.
    pub variant: Variant,
    /// Decisions per pass.
    pub decisions: usize,
    /// The most facts one decision sent.
    pub facts_max: usize,
    /// Median engine steps to the first answer.
    pub steps_p50: u64,
    /// Wall time per decision, ms.
    pub ms: Percentiles,
    /// The engine's own solve time per decision (query start to first answer, without the
    /// fact update and the answer's encoding), ms; zero when the engine does not report it.
    pub solve_ms: Percentiles,
    /// Fact lines one decision sends as deltas (docs/protocol.md §2.1), over the passes
    /// ([`fact_lines`]).
    pub fact_lines: Percentiles,
    /// Fact lines one decision sends when every changed predicate goes whole (an engine
    /// without checksums).
    pub fact_lines_whole: Percentiles,
}

/// The fact lines each decision of `passes` passes over `items` sends, as deltas and with
/// every changed predicate whole, as the clients compute them (an engine that takes every
/// change is assumed).
pub fn fact_lines(items: &[Item], passes: usize) -> (Vec<f64>, Vec<f64>) {
    use crate::reasoner::SentFacts;
    use crate::reasoner::proto::{Checksum, FactsResp, LoadResp};
    let mut deltas = SentFacts::default();
    let mut whole = SentFacts::default();
    let (mut d, mut w) = (Vec::new(), Vec::new());
    let mut version = 0;
    for it in items {
        let load = LoadResp {
            checksum: Some(Checksum::EMPTY),
            ..LoadResp::default()
        };
        deltas.loaded(it.program, &load);
        whole.loaded(it.program, &LoadResp::default());
    }
    for _ in 0..passes.max(1) {
        for it in items {
            version += 1;
            let c = deltas.change(it.program, &it.facts);
            d.push(c.lines() as f64);
            let resp = FactsResp {
                facts: 0,
                version,
                checksum: Some(c.checksum),
            };
            deltas.record(c, &resp);
            let c = whole.change(it.program, &it.facts);
            w.push(c.lines() as f64);
            whole.record(c, &FactsResp::default());
        }
    }
    (d, w)
}

/// Replays `items` `passes` times through `reasoner` and summarizes.
///
/// # Errors
/// As [`decide`].
pub fn sample(
    reasoner: &mut dyn Reasoner,
    backend: &str,
    case: &str,
    variant: Variant,
    items: &[Item],
    passes: usize,
) -> Result<Row, CoreError> {
    let opts = options();
    let lines = fact_lines(items, passes);
    let mut ms = Vec::new();
    let mut steps = Vec::new();
    let mut solve = Vec::new();
    for _ in 0..passes.max(1) {
        for it in items {
            let t = Instant::now();
            let (n, s) = decide_timed(reasoner, it, &opts)?;
            ms.push(t.elapsed().as_secs_f64() * 1000.0);
            steps.push(n);
            solve.extend(s);
        }
    }
    steps.sort_unstable();
    Ok(Row {
        case: case.into(),
        backend: backend.into(),
        variant,
        decisions: items.len(),
        facts_max: items.iter().map(|i| i.fact_count).max().unwrap_or(0),
        steps_p50: steps
            .get(steps.len().saturating_sub(1) / 2)
            .copied()
            .unwrap_or(0),
        ms: Percentiles::of(&ms),
        solve_ms: Percentiles::of(&solve),
        fact_lines: Percentiles::of(&lines.0),
        fact_lines_whole: Percentiles::of(&lines.1),
    })
}

/// The irrelevant-object counts of the growth sweep.
pub const GROWTH: [usize; 4] = [10, 100, 1_000, 10_000];

/// What [`table`] measures.
#[derive(Clone, Debug)]
pub struct TableSpec {
    /// Passes over each case's decisions.
    pub passes: usize,
    /// Growth sweep sizes (over the `delivery` recording).
    pub growth: Vec<usize>,
    /// The full program is swept only up to this many objects.
    pub full_growth_max: usize,
}

impl Default for TableSpec {
    fn default() -> Self {
        TableSpec {
            passes: 5,
            growth: GROWTH.to_vec(),
            full_growth_max: 10_000,
        }
    }
}

/// Every row of the table: per task, each backend × sliced/full; then the growth sweep over
/// the `delivery` recording (when there is one) on each backend. Each backend is a label
/// (`pipe`, `inproc`), a reasoner and the programs loaded into it ([`load_programs`]);
/// `progress` hears each case before it runs.
///
/// # Errors
/// As [`decide`].
pub fn table(
    recordings: &[Recording],
    backends: &mut [(&str, &mut dyn Reasoner, &Programs)],
    spec: &TableSpec,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<Row>, CoreError> {
    let mut rows = Vec::new();
    for rec in recordings {
        for variant in [Variant::Sliced, Variant::Full] {
            for (label, reasoner, progs) in backends.iter_mut() {
                progress(&format!("{} {label} {}", rec.task, variant.name()));
                let its = items(progs, rec, variant, 0);
                rows.push(sample(
                    &mut **reasoner,
                    label,
                    &rec.task,
                    variant,
                    &its,
                    spec.passes,
                )?);
            }
        }
    }
    if let Some(rec) = recordings.iter().find(|r| r.task == "delivery") {
        for &n in &spec.growth {
            for variant in [Variant::Sliced, Variant::Full] {
                if variant == Variant::Full && n > spec.full_growth_max {
                    continue;
                }
                for (label, reasoner, progs) in backends.iter_mut() {
                    let case = format!("delivery +{n} objects");
                    progress(&format!("{case} {label} {}", variant.name()));
                    let its = items(progs, rec, variant, n);
                    rows.push(sample(
                        &mut **reasoner,
                        label,
                        &case,
                        variant,
                        &its,
                        spec.passes,
                    )?);
                }
            }
        }
    }
    Ok(rows)
}

/// The rows as a Markdown table.
pub fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "| case | backend | program | decisions | facts sent (max) | steps p50 | p50 ms | p99 ms | mean ms |\n\
         |---|---|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {:.3} | {:.3} | {:.3} |\n",
            r.case,
            r.backend,
            r.variant.name(),
            r.decisions,
            r.facts_max,
            r.steps_p50,
            r.ms.p50,
            r.ms.p99,
            r.ms.mean
        ));
    }
    s
}

/// The figures of issue 18 as ratios of one run (`eval --bench-table --json`, `ratios`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Ratios {
    /// A sliced decision through pipes over the engine's own solve time: the median over
    /// the tasks of their p50 decision over their p50 solve time (target <= 2).
    pub pipe_over_solve: Option<f64>,
    /// The same in process (target <= 1.3).
    pub inproc_over_solve: Option<f64>,
    /// The sliced p50 decision over pipes at 10,000 clutter objects over the one at 100
    /// (target <= 1.2).
    pub clutter_10k_over_100: Option<f64>,
    /// The same on the whole program with every fact (unsliced; target <= 1.2).
    pub clutter_10k_over_100_full: Option<f64>,
    /// The fraction of the knowledge base's clauses the rule slice of the replayed
    /// decisions keeps (the predicate-level slice of `choose_action/3`).
    pub kept_rule_fraction: f64,
    /// The same for the goal-directed slices the agent loads (`RuleSlice::cached_goal`),
    /// the median over the recorded missions' goals.
    pub kept_rule_fraction_goal: Option<f64>,
    /// Fact lines sent as deltas over those sent with every changed predicate whole, over
    /// every decision of the tasks (sliced, pipe).
    pub fact_lines_delta_over_whole: Option<f64>,
}

/// The median over `recordings` of the fraction of the knowledge base's clauses that the
/// goal-directed rule slice of each mission's goal keeps.
pub fn goal_kept_fraction(kb: &KnowledgeBase, recordings: &[Recording]) -> Option<f64> {
    let mut f: Vec<f64> = recordings
        .iter()
        .map(|r| {
            let q = format!("{}(A, S, {})", crate::DECISION_PREDICATE, r.mission.goal);
            let s = RuleSlice::cached_goal(kb, &query_pred(), &q);
            s.keep.len() as f64 / s.total_clauses.max(1) as f64
        })
        .collect();
    f.sort_by(f64::total_cmp);
    (!f.is_empty()).then(|| f[(f.len() - 1) / 2])
}

/// The [`Ratios`] of `rows` (tasks are the rows whose case is not a clutter case), with
/// the slice's kept rule fraction.
pub fn ratios(rows: &[Row], kept_rule_fraction: f64) -> Ratios {
    let over_solve = |backend: &str| {
        let mut r: Vec<f64> = rows
            .iter()
            .filter(|r| {
                r.backend == backend
                    && r.variant == Variant::Sliced
                    && !r.case.contains(" objects")
                    && r.solve_ms.p50 > 0.0
            })
            .map(|r| r.ms.p50 / r.solve_ms.p50)
            .collect();
        r.sort_by(f64::total_cmp);
        (!r.is_empty()).then(|| r[(r.len() - 1) / 2])
    };
    let growth = |variant: Variant| {
        let find = |n: usize| {
            rows.iter().find(|r| {
                r.backend == "pipe"
                    && r.variant == variant
                    && r.case == format!("delivery +{n} objects")
            })
        };
        Some(find(10_000)?.ms.p50 / find(100)?.ms.p50.max(1e-9))
    };
    Ratios {
        pipe_over_solve: over_solve("pipe"),
        inproc_over_solve: over_solve("inproc"),
        clutter_10k_over_100: growth(Variant::Sliced),
        clutter_10k_over_100_full: growth(Variant::Full),
        kept_rule_fraction,
        kept_rule_fraction_goal: None,
        fact_lines_delta_over_whole: {
            let tasks = || {
                rows.iter().filter(|r| {
                    r.backend == "pipe"
                        && r.variant == Variant::Sliced
                        && !r.case.contains(" objects")
                })
            };
            let d: f64 = tasks().map(|r| r.fact_lines.mean).sum();
            let w: f64 = tasks().map(|r| r.fact_lines_whole.mean).sum();
            (w > 0.0).then(|| d / w)
        },
    }
}

/// The [`Ratios`] as one line of text (`n/a` for a figure the run did not measure).
pub fn ratios_text(r: &Ratios) -> String {
    let f = |x: Option<f64>| x.map_or("n/a".to_string(), |x| format!("{x:.2}"));
    format!(
        "Ratios: pipe/solve {} (target <= 2), inproc/solve {} (target <= 1.3), clutter \
         10,000/100 sliced {} and unsliced {} (target <= 1.2), kept rule fraction {:.3} \
         (goal-directed slices {}), fact lines sent as deltas / whole {}.",
        f(r.pipe_over_solve),
        f(r.inproc_over_solve),
        f(r.clutter_10k_over_100),
        f(r.clutter_10k_over_100_full),
        r.kept_rule_fraction,
        r.kept_rule_fraction_goal
            .map_or("n/a".to_string(), |x| format!("{x:.3}")),
        r.fact_lines_delta_over_whole
            .map_or("n/a".to_string(), |x| format!("{x:.3}"))
    )
}

/// The two growth targets of issue 7 checked on `rows`: the sliced p50 over pipes at
/// 100 objects (target: at most 1 ms), and the sliced p50 at 10,000 objects over the one at
/// 100 (target: at most 2), on the pipe backend.
pub fn targets(rows: &[Row]) -> Option<(f64, f64)> {
    let find = |n: usize| {
        rows.iter().find(|r| {
            r.backend == "pipe"
                && r.variant == Variant::Sliced
                && r.case == format!("delivery +{n} objects")
        })
    };
    let a = find(100)?;
    let b = find(10_000)?;
    Some((a.ms.p50, b.ms.p50 / a.ms.p50.max(1e-9)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::facts::tests::sample_obs;

    #[test]
    fn clutter_adds_far_debris() {
        let obs = sample_obs(&[
            "d", "p", "w1", "b1", "n", "w2", "z", "x", "bed", "pp", "c", "q", "t",
        ]);
        let o = with_clutter(&obs, 10);
        assert_eq!(o.objects.len(), obs.objects.len() + 10);
        let c = o.objects.last().unwrap();
        assert_eq!(c.kind, ObjectKind::Debris);
        assert!(c.distance_m > 100.0);
        assert!(c.id.starts_with("clutter"));
    }

    #[test]
    fn markdown_has_a_row_per_case() {
        let row = Row {
            case: "delivery".into(),
            backend: "pipe".into(),
            variant: Variant::Sliced,
            decisions: 10,
            facts_max: 100,
            steps_p50: 5000,
            ms: Percentiles::of(&[1.0, 2.0]),
            solve_ms: Percentiles::of(&[0.5, 1.0]),
            fact_lines: Percentiles::of(&[1.0]),
            fact_lines_whole: Percentiles::of(&[4.0]),
        };
        let mut far = row.clone();
        far.case = "delivery +10000 objects".into();
        far.ms = Percentiles::of(&[3.0]);
        let mut near = row.clone();
        near.case = "delivery +100 objects".into();
        let md = markdown(&[row.clone(), near.clone(), far.clone()]);
        assert_eq!(md.lines().count(), 5);
        assert!(md.contains("| delivery | pipe | sliced | 10 | 100 | 5000 |"));
        let r = ratios(&[row.clone(), near.clone(), far.clone()], 0.25);
        // the task row only: p50 1.0 over solve p50 0.5
        assert_eq!(r.pipe_over_solve, Some(2.0));
        assert_eq!(r.inproc_over_solve, None);
        assert_eq!(r.clutter_10k_over_100, Some(3.0));
        assert_eq!(r.clutter_10k_over_100_full, None);
        assert_eq!(r.kept_rule_fraction, 0.25);
        assert_eq!(r.fact_lines_delta_over_whole, Some(0.25));
        let (p50, ratio) = targets(&[near, far]).unwrap();
        assert_eq!(p50, 1.0);
        assert_eq!(ratio, 3.0);
    }
}
