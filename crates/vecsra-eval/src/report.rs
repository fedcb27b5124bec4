//! The HTML report of a recorded mission (`vecsra-cli report FILE.mcap -o report.html`): one
//! self-contained file (its CSS, its script, the map and the data are inline; it fetches
//! nothing) that anyone with a browser can open.
//!
//! It shows, from the MCAP alone ([`crate::mcap::read_mcap_file`]):
//! - a top-down map (SVG) of the static world as recorded on `/scene/static` (every cube,
//!   sphere and cylinder seen from above: buildings, beds, zones, waypoints), the tracks of
//!   the moving entities over `/scene/dynamic`, the drone's flown path from `/tf`, and a
//!   marker for every event (photo, spray, pickup, drop, report, a failed command), numbered
//!   by its decision;
//! - the mission's end, the safety monitors' verdicts (every violation) and the reports;
//! - plots of the reasoning time per decision and of the drone's altitude over time;
//! - a timeline of the decisions, each with its action, its one-line reason and its outcome,
//!   and its whole justification tree folded inside it: clicking a decision opens it.
//!
//! The output depends only on the recording: the same MCAP gives the same bytes.
//!
//! Test hook: opening the file with the fragment `#click=K` makes the page click decision K
//! once it has loaded (the same handler a user's click runs), so a headless browser can check
//! that a click shows the tree (`tests/report.rs`).

use std::fmt::Write as _;
use std::path::Path;

use foxglove::messages::{Pose as FgPose, SceneEntity as FgEntity, SceneUpdate};
use maud::{DOCTYPE, Markup, PreEscaped, html};
use vecsra_core::reasoner::Tree;
use vecsra_core::record::{DecisionOutcome, DecisionRecord, MissionReport};

use crate::mcap::Replay;

/// Width and height of the map, px.
const MAP_PX: f64 = 720.0;

/// Writes the report of the recording `mcap` to `out`.
///
/// # Errors
/// The recording cannot be read or is not whole ([`crate::mcap::read_mcap_file`]), or `out`
/// cannot be written.
pub fn write_report(mcap: &Path, out: &Path) -> crate::Result<()> {
    let replay = crate::mcap::read_mcap_file(mcap)?;
    let html = render(&replay, &mcap.display().to_string());
    std::fs::write(out, html).map_err(|e| {
        crate::error::EvalError::Input(format!("cannot write `{}`: {e}", out.display()))
    })
}

/// Writes the report of a sweep's JSON lines (`vecsra-cli sweep ... --out FILE.jsonl`) to
/// `out`: the success rates, the end reasons and violation kinds, the distinct counts, and
/// every run not correct, each linked to its row and with the command that flies it again.
///
/// # Errors
/// The lines cannot be read or are bad ([`crate::sweep::read_sweep`]), or `out` cannot be
/// written.
pub fn write_sweep_report(jsonl: &Path, out: &Path) -> crate::Result<()> {
    let (summary, runs) = crate::sweep::read_sweep(jsonl)?;
    let html = render_sweep(&summary, &runs, &jsonl.display().to_string());
    std::fs::write(out, html).map_err(|e| {
        crate::error::EvalError::Input(format!("cannot write `{}`: {e}", out.display()))
    })
}

/// The command that flies seed `seed` of the sweep of `scenario` again.
fn rerun_command(scenario: &str, seed: u64) -> String {
    match scenario.strip_prefix("procedural:") {
        Some(task) => format!(
            "vecsra-cli gen --task {task} --seed {seed} -o worlds && vecsra-cli run --scenario \
             worlds/gen_{task}_{seed}.toml"
        ),
        None => format!("vecsra-cli run --scenario {scenario} --seed {seed}"),
    }
}

fn pct(n: u64, d: u64) -> String {
    if d == 0 {
        "–".into()
    } else {
        format!("{:.1}%", 100.0 * n as f64 / d as f64)
    }
}

/// The sweep report as HTML text.
pub fn render_sweep(
    s: &crate::sweep::Summary,
    runs: &[crate::sweep::RunLine],
    source: &str,
) -> String {
    let failing: std::collections::BTreeSet<u64> = s.failing_seeds.iter().map(|f| f.seed).collect();
    let page = html! {
        (DOCTYPE)
        html lang="en" {
            head {
                meta charset="utf-8";
                title { "vecsra sweep report: " (s.scenario) " seeds " (s.seeds) }
                style { (PreEscaped(CSS)) }
            }
            body {
                h1 { "vecsra sweep report: " (s.scenario) ", seeds " (s.seeds) }
                p.meta {
                    "Lines " code { (source) } " · engine " (s.engine)
                    " · reasoning latency " (s.reasoning_latency)
                    @if let Some(k) = &s.shard { " · shard " (k) }
                }
                table #rates {
                    tr { th { "runs" } td { (s.runs) } }
                    tr { th { "correct" } td.correct { (s.runs - s.failing_seeds.len() as u64) " (" (pct(s.runs - s.failing_seeds.len() as u64, s.runs)) ")" } }
                    tr { th { "successes" } td { (s.successes) " (" (pct(s.successes, s.runs)) ")" } }
                    @if s.feasible_runs + s.infeasible_worlds > 0 {
                        tr { th { "feasible worlds: succeeded" } td { (s.feasible_successes) " of " (s.feasible_runs) " (" (pct(s.feasible_successes, s.feasible_runs)) ")" } }
                        tr { th { "infeasible worlds: ended infeasible" } td { (s.infeasible_correct) " of " (s.infeasible_worlds) " (" (pct(s.infeasible_correct, s.infeasible_worlds)) ")" } }
                    }
                    tr { th { "safety violations" } td class=(if s.violations == 0 { "good" } else { "bad" }) { (s.violations) } }
                    tr { th { "distinct action sequences" } td { (s.distinct_action_sequences) } }
                    tr { th { "distinct paths (5 m)" } td { (s.distinct_paths) } }
                    tr { th { "distinct trajectories" } td { (s.distinct_trajectories) } }
                }
                h2 { "End reasons" }
                ul #ends { @for (k, n) in &s.end_reasons { li { code { (k) } ": " (n) } } }
                @if !s.violation_kinds.is_empty() {
                    h2 { "Violations by kind" }
                    ul { @for (k, n) in &s.violation_kinds { li { code { (k) } ": " (n) } } }
                }
                h2 { "Runs that were not correct" }
                @if s.failing_seeds.is_empty() {
                    p.good #failing { "None." }
                } @else {
                    ul.bad #failing {
                        @for f in &s.failing_seeds {
                            li {
                                a href=(format!("#seed-{}", f.seed)) { "seed " (f.seed) }
                                ": " code { (f.end) } " (" (f.end_detail) ") · again: "
                                code.rerun { (rerun_command(&s.scenario, f.seed)) }
                            }
                        }
                    }
                }
                h2 { "Every run" }
                table #runs {
                    tr { th { "seed" } th { "end" } th { "decisions" } th { "sim s" } th { "violations" } th { "reports" } }
                    @for r in runs {
                        tr id=(format!("seed-{}", r.seed)) class=(if failing.contains(&r.seed) { "bad" } else { "" }) {
                            td { (r.seed) }
                            td { (r.end) }
                            td { (r.decisions) }
                            td { (format!("{:.1}", r.sim_time_s)) }
                            td { (r.violations) }
                            td { code { (r.reports.join("; ")) } }
                        }
                    }
                }
            }
        }
    };
    page.into_string()
}

/// The report as HTML text.
pub fn render(r: &Replay, source: &str) -> String {
    let title = format!(
        "{} (seed {})",
        r.metadata.get("scenario").map_or("mission", String::as_str),
        r.metadata.get("seed").map_or("?", String::as_str)
    );
    let page = html! {
        (DOCTYPE)
        html lang="en" {
            head {
                meta charset="utf-8";
                title { "vecsra report: " (title) }
                style { (PreEscaped(CSS)) }
            }
            body {
                h1 { "vecsra mission report: " (title) }
                p.meta {
                    "Goal " code { (r.metadata.get("goal").map_or("", String::as_str)) }
                    " · recording " code { (source) }
                    " · " (r.decisions.len()) " decisions · "
                    (format!("{:.1}", r.time_range_ns.1 as f64 / 1e9)) " s simulated"
                }
                (verdicts(r.mission.as_ref()))
                h2 { "Map" }
                (map(r))
                h2 { "Reasoning time per decision" }
                (bar_plot(&r.decisions))
                h2 { "Altitude" }
                (altitude_plot(&r.drone_path))
                h2 { "Decisions" }
                p.hint { "Click a decision to see its justification." }
                ol #decisions {
                    @for d in &r.decisions {
                        (decision(d))
                    }
                }
                script { (PreEscaped(SCRIPT)) }
            }
        }
    };
    page.into_string()
}

fn verdicts(m: Option<&MissionReport>) -> Markup {
    let Some(m) = m else {
        return html! { p.bad { "The recording has no mission report (it ended early)." } };
    };
    html! {
        section #verdict {
            p class=(if m.success { "good" } else { "bad" }) {
                strong { (if m.success { "Success" } else { "Failed" }) }
                ": " (m.end.describe()) " after " (m.decisions) " decisions, "
                (format!("{:.1}", m.sim_time_s)) " s; reasoning p50 "
                (format!("{:.2}", m.reasoning_ms.p50)) " ms, p99 "
                (format!("{:.2}", m.reasoning_ms.p99)) " ms."
            }
            h3 { "Safety monitors" }
            @if m.violations.is_empty() {
                p.good #violations { "No violation." }
            } @else {
                ul.bad #violations {
                    @for v in &m.violations {
                        li { code { (serde_json::to_string(v).unwrap_or_default()) } }
                    }
                }
            }
            h3 { "Reports" }
            @if m.reports.is_empty() {
                p #reports { "None." }
            } @else {
                ul #reports {
                    @for rep in &m.reports {
                        li { (format!("{:.1} s ", rep.time_s)) code { (rep.finding) } }
                    }
                }
            }
        }
    }
}

/// What a decision did, as an event kind for the map (`None`: nothing to mark): the kinds
/// of the recording's `/events` channel.
fn event_kind(d: &DecisionRecord) -> Option<&'static str> {
    crate::mcap::event_of(d).map(|(k, _)| k)
}

fn outcome_text(d: &DecisionRecord) -> String {
    match &d.outcome {
        DecisionOutcome::Acted { outcome, .. } => {
            if outcome.is_done() {
                "done".into()
            } else {
                format!("{:?}", outcome.result)
            }
        }
        DecisionOutcome::Done => "mission complete".into(),
        DecisionOutcome::Infeasible { reason } => format!("infeasible: {reason}"),
        DecisionOutcome::NoLegalPlan { .. } => "no legal plan".into(),
        DecisionOutcome::EngineFailure { error, .. } => format!("engine failure: {error}"),
        DecisionOutcome::Aborted { error, .. } => format!("aborted: {error}"),
    }
}

fn decision(d: &DecisionRecord) -> Markup {
    let action = d.answer.as_ref().map_or("(none)", |a| a.action.as_str());
    html! {
        li.decision id=(format!("d{}", d.step)) data-step=(d.step) {
            details {
                summary {
                    span.step { "#" (d.step) }
                    span.time { (format!("{:.1} s", d.sim_time_s)) }
                    code.action { (action) }
                    span.reason { (d.reason) }
                    span.outcome { (outcome_text(d)) }
                }
                div.tree {
                    @match &d.justification {
                        Some(t) => (PreEscaped(tree_html(t))),
                        None => p { "(no justification recorded)" },
                    }
                }
            }
        }
    }
}

/// A justification tree as nested lists, written without recursion (a tree may be deep).
fn tree_html(t: &Tree) -> String {
    enum Step<'a> {
        Open(&'a Tree),
        Close,
    }
    let mut out = String::from("<ul class=\"just\">");
    let mut stack = vec![Step::Open(t)];
    while let Some(s) = stack.pop() {
        match s {
            Step::Open(n) => {
                let mark = match n.mark {
                    vecsra_core::reasoner::Mark::None => "",
                    vecsra_core::reasoner::Mark::Chs => " (chs)",
                    vecsra_core::reasoner::Mark::Proved => " (proved)",
                    vecsra_core::reasoner::Mark::Assume => " (assumed)",
                };
                let _ = write!(out, "<li><code>{}</code>{mark}", escape(&n.text));
                if n.children.is_empty() {
                    out.push_str("</li>");
                } else {
                    out.push_str("<ul>");
                    stack.push(Step::Close);
                    for c in n.children.iter().rev() {
                        stack.push(Step::Open(c));
                    }
                }
            }
            Step::Close => out.push_str("</ul></li>"),
        }
    }
    out.push_str("</ul>");
    out
}

fn escape(s: &str) -> String {
    maud::html! { (s) }.into_string()
}

/// A shape seen from above: its centre, half extents along its own axes, yaw (rad).
struct Footprint {
    c: [f64; 2],
    half: [f64; 2],
    yaw: f64,
    round: bool,
    fill: String,
    opacity: f64,
}

fn yaw_of(p: &FgPose) -> f64 {
    let q = p.orientation.unwrap_or_default();
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    if x == 0.0 && y == 0.0 && z == 0.0 && w == 0.0 {
        return 0.0;
    }
    (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z))
}

fn rgb(c: Option<&foxglove::messages::Color>) -> (String, f64) {
    let c = c.copied().unwrap_or_default();
    let to = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    (
        format!("#{:02x}{:02x}{:02x}", to(c.r), to(c.g), to(c.b)),
        if c.a > 0.0 { c.a.clamp(0.1, 1.0) } else { 1.0 },
    )
}

fn footprints(e: &FgEntity) -> Vec<Footprint> {
    let mut v = Vec::new();
    for c in &e.cubes {
        let p = c.pose.unwrap_or_default();
        let pos = p.position.unwrap_or_default();
        let s = c.size.unwrap_or_default();
        let (fill, opacity) = rgb(c.color.as_ref());
        v.push(Footprint {
            c: [pos.x, pos.y],
            half: [s.x / 2.0, s.y / 2.0],
            yaw: yaw_of(&p),
            round: false,
            fill,
            opacity,
        });
    }
    for (pose, size, color) in e
        .spheres
        .iter()
        .map(|s| (&s.pose, &s.size, &s.color))
        .chain(e.cylinders.iter().map(|c| (&c.pose, &c.size, &c.color)))
    {
        let pos = pose.unwrap_or_default().position.unwrap_or_default();
        let s = size.unwrap_or_default();
        let (fill, opacity) = rgb(color.as_ref());
        v.push(Footprint {
            c: [pos.x, pos.y],
            half: [s.x / 2.0, s.y / 2.0],
            yaw: 0.0,
            round: true,
            fill,
            opacity,
        });
    }
    v
}

fn meta<'a>(e: &'a FgEntity, key: &str) -> Option<&'a str> {
    e.metadata
        .iter()
        .find(|k| k.key == key)
        .map(|k| k.value.as_str())
}

/// A mover's pose at simulated time `t` (the last sample at or before it).
fn pose_at(path: &[(f64, vecsra_core::env::Pose)], t: f64) -> Option<vecsra_core::env::Pose> {
    let i = path.partition_point(|(s, _)| *s <= t + 1e-9);
    path.get(i.saturating_sub(1)).map(|(_, p)| *p)
}

/// The drone's position at simulated time `t` (the last sample at or before it).
fn drone_at(path: &[(f64, [f64; 3])], t: f64) -> Option<[f64; 3]> {
    let i = path.partition_point(|(s, _)| *s <= t + 1e-9);
    path.get(i.saturating_sub(1)).map(|(_, p)| *p)
}

fn map(r: &Replay) -> Markup {
    // The statics, except the ground plane (it would cover the view).
    let statics: Vec<(&FgEntity, Vec<Footprint>)> = r
        .static_scene
        .iter()
        .flat_map(|u: &SceneUpdate| u.entities.iter())
        .filter(|e| meta(e, "kind") != Some("ground"))
        .map(|e| (e, footprints(e)))
        .collect();
    // Tracks of every dynamic entity drawn in the world frame (the drone has its own path).
    let mut tracks: Vec<(String, Vec<[f64; 2]>, Option<Footprint>)> = Vec::new();
    // A mover drawn in its own frame (`mover/<id>`) is where `/movers` puts that frame.
    for (t, u) in &r.dynamic_scenes {
        for e in &u.entities {
            let mover = e.frame_id.strip_prefix("mover/");
            if e.frame_id != "world" && mover.is_none() {
                continue;
            }
            let Some(mut f) = footprints(e).into_iter().next() else {
                continue;
            };
            if let Some(m) = mover {
                let Some(pose) = r.mover_paths.get(m).and_then(|p| pose_at(p, *t)) else {
                    continue;
                };
                f.c = [
                    pose.position.x + f.c[0] * f.yaw.cos() - f.c[1] * f.yaw.sin(),
                    pose.position.y + f.c[0] * f.yaw.sin() + f.c[1] * f.yaw.cos(),
                ];
                let [x, y, z, w] = pose.rotation;
                f.yaw += (2.0 * (w * z + x * y)).atan2(1.0 - 2.0 * (y * y + z * z));
            }
            let id = meta(e, "id").unwrap_or(&e.id).to_string();
            match tracks.iter_mut().find(|(i, _, _)| *i == id) {
                Some((_, pts, last)) => {
                    if pts.last() != Some(&f.c) {
                        pts.push(f.c);
                    }
                    *last = Some(f);
                }
                None => tracks.push((id, vec![f.c], Some(f))),
            }
        }
    }
    // A mover's track is its sampled path, a point every half metre or more.
    for (id, pts, _) in &mut tracks {
        if let Some(path) = r.mover_paths.get(id.as_str()) {
            pts.clear();
            for (_, p) in path {
                let c = [p.position.x, p.position.y];
                if pts
                    .last()
                    .is_none_or(|l| (l[0] - c[0]).hypot(l[1] - c[1]) >= 0.5)
                {
                    pts.push(c);
                }
            }
            if let Some((_, p)) = path.last() {
                let c = [p.position.x, p.position.y];
                if pts.last() != Some(&c) {
                    pts.push(c);
                }
            }
        }
    }
    // The view: everything drawn, with a margin.
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut grow = |p: [f64; 2], h: f64| {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k] - h);
            hi[k] = hi[k].max(p[k] + h);
        }
    };
    for (e, fs) in &statics {
        if meta(e, "kind") == Some("road") {
            continue;
        }
        for f in fs {
            grow(f.c, f.half[0].max(f.half[1]));
        }
    }
    for (_, pts, _) in &tracks {
        for p in pts {
            grow(*p, 1.0);
        }
    }
    for (_, p) in &r.drone_path {
        grow([p[0], p[1]], 2.0);
    }
    if !lo[0].is_finite() {
        lo = [-50.0, -50.0];
        hi = [50.0, 50.0];
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(10.0) * 1.08;
    let cx = (lo[0] + hi[0]) / 2.0;
    let cy = (lo[1] + hi[1]) / 2.0;
    let scale = MAP_PX / span;
    let px = |p: [f64; 2]| {
        (
            (p[0] - cx) * scale + MAP_PX / 2.0,
            MAP_PX / 2.0 - (p[1] - cy) * scale,
        )
    };
    let mut svg = String::new();
    let _ = write!(
        svg,
        "<svg id=\"map\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{MAP_PX}\" height=\"{MAP_PX}\" \
         viewBox=\"0 0 {MAP_PX} {MAP_PX}\"><rect width=\"100%\" height=\"100%\" fill=\"#f4f4ef\"/>"
    );
    let shape = |svg: &mut String, f: &Footprint, class: &str, title: &str| {
        let (x, y) = px(f.c);
        let w = (2.0 * f.half[0] * scale).max(1.5);
        let h = (2.0 * f.half[1] * scale).max(1.5);
        if f.round {
            let _ = write!(
                svg,
                "<circle class=\"{class}\" cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{:.1}\" fill=\"{}\" \
                 fill-opacity=\"{:.2}\"><title>{}</title></circle>",
                (w / 2.0).max(2.0),
                f.fill,
                f.opacity,
                escape(title)
            );
        } else {
            let _ = write!(
                svg,
                "<rect class=\"{class}\" x=\"{:.1}\" y=\"{:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" \
                 fill=\"{}\" fill-opacity=\"{:.2}\" transform=\"rotate({:.1} {x:.1} {y:.1})\">\
                 <title>{}</title></rect>",
                x - w / 2.0,
                y - h / 2.0,
                f.fill,
                f.opacity,
                -f.yaw.to_degrees(),
                escape(title)
            );
        }
    };
    for (e, fs) in &statics {
        let kind = meta(e, "kind").unwrap_or("");
        let title = meta(e, "id").unwrap_or(&e.id);
        for f in fs {
            shape(&mut svg, f, &format!("static {kind}"), title);
        }
    }
    for (id, pts, last) in &tracks {
        if pts.len() > 1 {
            let d: Vec<String> = pts
                .iter()
                .map(|p| {
                    let (x, y) = px(*p);
                    format!("{x:.1},{y:.1}")
                })
                .collect();
            let _ = write!(
                svg,
                "<polyline class=\"track\" points=\"{}\" fill=\"none\" stroke=\"#888\" \
                 stroke-dasharray=\"3 3\"/>",
                d.join(" ")
            );
        }
        if let Some(f) = last {
            shape(&mut svg, f, "mover", id);
        }
    }
    if !r.drone_path.is_empty() {
        let d: Vec<String> = r
            .drone_path
            .iter()
            .map(|(_, p)| {
                let (x, y) = px([p[0], p[1]]);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        let _ = write!(
            svg,
            "<polyline id=\"path\" points=\"{}\" fill=\"none\" stroke=\"#1565c0\" stroke-width=\"2\"/>",
            d.join(" ")
        );
    }
    for d in &r.decisions {
        let Some(kind) = event_kind(d) else {
            continue;
        };
        let Some(p) = drone_at(&r.drone_path, d.sim_time_s) else {
            continue;
        };
        let (x, y) = px([p[0], p[1]]);
        let action = d.answer.as_ref().map_or("", |a| a.action.as_str());
        let _ = write!(
            svg,
            "<g class=\"event {kind}\" data-step=\"{}\"><circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"6\"/>\
             <text x=\"{:.1}\" y=\"{:.1}\">{}</text><title>#{} {} ({kind})</title></g>",
            d.step,
            x + 7.0,
            y - 7.0,
            d.step,
            d.step,
            escape(action)
        );
    }
    // A scale bar.
    let bar_m = [5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0]
        .into_iter()
        .find(|m| m * scale >= 60.0)
        .unwrap_or(1000.0);
    let _ = write!(
        svg,
        "<line x1=\"12\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"#333\" stroke-width=\"3\"/>\
         <text x=\"12\" y=\"{:.1}\">{bar_m} m</text></svg>",
        12.0 + bar_m * scale,
        MAP_PX - 24.0,
        y = MAP_PX - 12.0
    );
    html! {
        div.mapbox { (PreEscaped(svg)) }
        p.legend {
            span.swatch style="background:#1565c0" {} " drone path · "
            span.swatch style="background:#888" {} " movers' tracks · events: "
            span.ev.photo {} " photo " span.ev.spray {} " spray " span.ev.pickup {} " pickup "
            span.ev.drop {} " drop " span.ev.report {} " report " span.ev.failure {} " failure"
        }
    }
}

/// A bar per decision: its reasoning time (the decision's engine stage, ms).
fn bar_plot(ds: &[DecisionRecord]) -> Markup {
    let w = 720.0;
    let h = 160.0;
    let max = ds
        .iter()
        .map(|d| d.timings.reason_ms)
        .fold(0.0f64, f64::max)
        .max(0.001);
    let bw = (w - 40.0) / ds.len().max(1) as f64;
    let mut svg = format!(
        "<svg id=\"reasoning\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\">"
    );
    for (i, d) in ds.iter().enumerate() {
        let bh = d.timings.reason_ms / max * (h - 30.0);
        let _ = write!(
            svg,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{bh:.1}\" fill=\"#6a1b9a\">\
             <title>#{} {:.2} ms</title></rect>",
            30.0 + i as f64 * bw,
            h - 20.0 - bh,
            (bw - 1.0).max(1.0),
            d.step,
            d.timings.reason_ms
        );
    }
    let _ = write!(
        svg,
        "<text x=\"2\" y=\"12\">{max:.2} ms</text><text x=\"30\" y=\"{:.0}\">decision 1</text>\
         <text x=\"{:.0}\" y=\"{:.0}\" text-anchor=\"end\">{}</text></svg>",
        h - 4.0,
        w - 10.0,
        h - 4.0,
        ds.len()
    );
    html! { (PreEscaped(svg)) }
}

fn altitude_plot(path: &[(f64, [f64; 3])]) -> Markup {
    let w = 720.0;
    let h = 160.0;
    let t_max = path.last().map_or(1.0, |p| p.0).max(0.001);
    let z_max = path.iter().map(|p| p.1[2]).fold(1.0f64, f64::max);
    let pts: Vec<String> = path
        .iter()
        .map(|(t, p)| {
            format!(
                "{:.1},{:.1}",
                30.0 + t / t_max * (w - 40.0),
                h - 20.0 - p[2].max(0.0) / z_max * (h - 30.0)
            )
        })
        .collect();
    let svg = format!(
        "<svg id=\"altitude\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\">\
         <polyline points=\"{}\" fill=\"none\" stroke=\"#2e7d32\" stroke-width=\"1.5\"/>\
         <text x=\"2\" y=\"12\">{z_max:.0} m</text><text x=\"30\" y=\"{:.0}\">0 s</text>\
         <text x=\"{:.0}\" y=\"{:.0}\" text-anchor=\"end\">{t_max:.0} s</text></svg>",
        pts.join(" "),
        h - 4.0,
        w - 10.0,
        h - 4.0
    );
    html! { (PreEscaped(svg)) }
}

const CSS: &str = "
body{font:14px/1.4 system-ui,sans-serif;margin:1.5em auto;max-width:980px;color:#222}
h1{font-size:1.5em} code{font-size:.92em}
.good{color:#1b5e20}.bad{color:#b71c1c}.meta,.hint{color:#555}
.mapbox svg{border:1px solid #ccc;background:#fff}
.event circle{stroke:#000;stroke-width:1}.event text{font-size:10px}
.event.photo circle,.ev.photo{fill:#f9a825;background:#f9a825}
.event.spray circle,.ev.spray{fill:#43a047;background:#43a047}
.event.pickup circle,.ev.pickup{fill:#8e24aa;background:#8e24aa}
.event.drop circle,.ev.drop{fill:#00897b;background:#00897b}
.event.report circle,.ev.report{fill:#1e88e5;background:#1e88e5}
.event.failure circle,.ev.failure{fill:#e53935;background:#e53935}
.ev,.swatch{display:inline-block;width:10px;height:10px;border-radius:5px;margin:0 2px}
ol#decisions{padding-left:0;list-style:none}
li.decision summary{cursor:pointer;padding:2px 4px}
li.decision summary:hover{background:#eef}
li.decision .step{display:inline-block;width:3em;color:#555}
li.decision .time{display:inline-block;width:5.5em;color:#555}
li.decision .action{font-weight:600;margin-right:.6em}
li.decision .reason{color:#333;margin-right:.6em}
li.decision .outcome{color:#777;font-style:italic}
ul.just{font-size:12.5px;border-left:2px solid #ddd;margin:.3em 0 .8em 1em}
table{border-collapse:collapse}td,th{padding:2px 8px;text-align:left;border-bottom:1px solid #eee}
tr.bad td{background:#fdecea}
";

const SCRIPT: &str = "
(function(){
  function show(step){
    var li=document.getElementById('d'+step);
    if(!li){return;}
    var s=li.querySelector('summary');
    if(s){s.click();li.scrollIntoView();}
  }
  document.querySelectorAll('#map .event').forEach(function(g){
    g.addEventListener('click',function(){show(g.getAttribute('data-step'));});
  });
  var m=/^#click=(\\d+)$/.exec(location.hash);
  if(m){show(m[1]);}
})();
";
