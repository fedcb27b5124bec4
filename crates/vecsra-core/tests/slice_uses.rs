//! The fact slice's use analysis (docs/architecture.md step 3, `slice::RuleSlice::fact_uses`)
//! against the engine, in process: a sliced query must choose the same action as the full
//! program. Cases: every `kb/tests/*.pl` state with and without 200 irrelevant objects
//! added, and a small knowledge base where an object far from the drone matters only through
//! a rule several calls away from the query, under negation.

mod common;

use common::{exchange, kb_dir, pl_files};

use serde_json::{Value, json};
use vecsra_core::facts::{FactSet, dynamic_predicates};
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::slice::{FactUse, FactUses, PredKey, RuleSlice};

fn query_pred() -> PredKey {
    PredKey::parse("choose_action/3").unwrap()
}

/// Decisions run in one batch through the engine's JSON-lines service, in process
/// (docs/scasp-engine.md §5.6): programs `slice` and `full` loaded once, then per decision the
/// facts of every dynamic predicate replaced and the query asked (first answer, no model).
struct Batch {
    reqs: Vec<Value>,
    queries: Vec<usize>,
}

impl Batch {
    fn new(slice: &RuleSlice, full: &RuleSlice) -> Batch {
        let dynamic = dynamic_predicates();
        let mut reqs = Vec::new();
        for (name, s) in [("slice", slice), ("full", full)] {
            reqs.push(json!({"op": "load", "name": name, "text": s.text, "dynamic": dynamic}));
        }
        Batch {
            reqs,
            queries: Vec::new(),
        }
    }

    /// Queues one decision; its index in [`Batch::run`]'s answers.
    fn push(&mut self, program: &str, facts: &FactSet, query: &str) -> usize {
        self.reqs.push(json!({
            "op": "facts", "name": program, "replace": dynamic_predicates(),
            "text": facts.to_program_text()
        }));
        self.reqs.push(json!({
            "op": "query", "name": program, "query": query, "max_answers": 1,
            "model": false, "timeout_ms": 60000
        }));
        self.queries.push(self.reqs.len() - 1);
        self.queries.len() - 1
    }

    /// The first answer's `A` of each queued decision, or `(none)`.
    fn run(mut self) -> Vec<String> {
        for (i, r) in self.reqs.iter_mut().enumerate() {
            r["id"] = json!(i);
        }
        let resp = exchange(&self.reqs);
        assert_eq!(resp.len(), self.reqs.len());
        for r in &resp {
            assert_eq!(r["ok"], json!(true), "{r}");
        }
        self.queries
            .iter()
            .map(|&i| {
                resp[i]["answers"][0]["text"]["A"]
                    .as_str()
                    .unwrap_or("(none)")
                    .to_string()
            })
            .collect()
    }
}

/// The facts a slice sends when `drop_positive(pred, fact)` says a positive fact is out of
/// the radius: protected facts always, unused never.
fn sliced(
    facts: &FactSet,
    uses: &FactUses,
    mut drop_positive: impl FnMut(&vecsra_core::facts::Fact) -> bool,
) -> FactSet {
    facts.filtered_indexed(|pred, i, f| match uses.get(pred, i) {
        FactUse::Protected => true,
        FactUse::Positive => !drop_positive(f),
        FactUse::Unused => false,
    })
}

/// `n` objects of kind debris far east of everything, with their distances.
fn clutter(n: usize) -> String {
    let mut s = String::new();
    for i in 0..n {
        s.push_str(&format!(
            "object(clutter{i}, debris).\ndistance(clutter{i}, {}).\nposition(clutter{i}, 1500, {i}, 2).\n",
            1300 + i
        ));
    }
    s
}

#[test]
fn kb_states_choose_the_same_action_sliced_and_with_clutter() {
    let kb = KnowledgeBase::load_dir(&kb_dir()).unwrap();
    let slice = RuleSlice::compute(&kb, &query_pred());
    let full = RuleSlice::full(&kb, &query_pred());
    let mut batch = Batch::new(&slice, &full);
    let dir = pl_files(&kb_dir().join("tests"));
    assert!(dir.len() >= 20, "kb/tests has the decision states");
    let mut dropped = 0;
    let mut groups: Vec<(String, Vec<usize>)> = Vec::new();
    for path in dir {
        let text = std::fs::read_to_string(&path).unwrap();
        let query = text
            .lines()
            .find_map(|l| l.strip_prefix("?-"))
            .unwrap()
            .trim()
            .trim_end_matches('.')
            .to_string();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let base = FactSet::from_program_text(&name, &text).unwrap();
        let with = FactSet::from_program_text(&name, &format!("{text}\n{}", clutter(200))).unwrap();
        let mut group = vec![batch.push("full", &base, &query)];
        for facts in [&base, &with] {
            let uses = slice.fact_uses(facts);
            dropped += uses.count(FactUse::Unused);
            // The clutter is never protected: the spatial slicer may drop all of it.
            for (i, f) in facts.get("object/2").iter().enumerate() {
                if f.args[0].starts_with("clutter") {
                    assert_ne!(
                        uses.get("object/2", i),
                        FactUse::Protected,
                        "{name}: {}",
                        f.text
                    );
                }
            }
            // Unused facts dropped, every positive fact kept.
            group.push(batch.push("slice", &sliced(facts, &uses, |_| false), &query));
            // And every positive fact about the clutter dropped too.
            let s = sliced(facts, &uses, |f| {
                f.args.first().is_some_and(|a| a.starts_with("clutter"))
            });
            assert!(!s.to_program_text().contains("clutter"), "{name}");
            assert!(s.len() <= base.len(), "{name}");
            group.push(batch.push("slice", &s, &query));
        }
        groups.push((name, group));
    }
    assert!(dropped > 0, "the analysis drops something");
    let answers = batch.run();
    for (name, group) in groups {
        let want = &answers[group[0]];
        for (k, i) in group.iter().enumerate() {
            assert_eq!(
                &answers[*i], want,
                "{name}: variant {k} differs from the full program"
            );
        }
    }
}

/// An object matters only through a rule four calls from the query, under negation and
/// joined with a waypoint fact; the drone is far from it.
const FAR_KB: &str = "
choose_action(A, S, G) :- suggest(A, S, G), legal_action(A, S).
choose_action(A, S, _) :- legal_action(A, S).
suggest(move_to(W), _, patrol) :- waypoint(W, transit), step1(W).
step1(W) :- step2(W).
step2(W) :- step3(W).
step3(W) :- not hazard_at(W).
hazard_at(W) :- serves(W, C), object(C, crane), top(C, H), H > 50.
legal_action(move_to(W), _) :- waypoint(W, _).
legal_action(photo(O), _) :- object(O, _), near(O).
";

#[test]
fn an_object_used_only_through_a_far_rule_under_negation_is_kept() {
    let kb = KnowledgeBase::from_sources("mem", &[("far.pl", FAR_KB)]).unwrap();
    let slice = RuleSlice::compute(&kb, &query_pred());
    let full = RuleSlice::full(&kb, &query_pred());
    let facts = FactSet::from_program_text(
        "far",
        "waypoint(w1, transit).\nwaypoint(w2, transit).\nserves(w1, crane7).\n\
         object(crane7, crane).\ntop(crane7, 80).\nobject(crane9, crane).\ntop(crane9, 90).\n\
         object(box1, debris).\nnear(box1).\n",
    )
    .unwrap();
    let uses = slice.fact_uses(&facts);
    let use_of = |pred: &str, first: &str| {
        let i = facts
            .get(pred)
            .iter()
            .position(|f| f.args[0] == first)
            .unwrap();
        uses.get(pred, i)
    };
    // crane7 stands at w1: its facts decide `not hazard_at(w1)`.
    assert_eq!(use_of("object/2", "crane7"), FactUse::Protected);
    assert_eq!(use_of("top/2", "crane7"), FactUse::Protected);
    assert_eq!(use_of("serves/2", "w1"), FactUse::Protected);
    // crane9 serves no waypoint: its hazard conjunction has no instance, and it is not near
    // for the photo rule: nothing can use its facts. box1 is near: the photo rule (positive)
    // can use it.
    assert_eq!(use_of("top/2", "crane9"), FactUse::Unused);
    assert_eq!(use_of("object/2", "crane9"), FactUse::Unused);
    assert_eq!(use_of("object/2", "box1"), FactUse::Positive);

    let query = "choose_action(A, drone, patrol)";
    let mut batch = Batch::new(&slice, &full);
    let want = batch.push("full", &facts, query);
    // Every positive fact about the far cranes dropped, as a small radius would.
    let s = sliced(&facts, &uses, |f| {
        f.args.first().is_some_and(|a| a.starts_with("crane"))
    });
    let got = batch.push("slice", &s, query);
    // The control: without the protected crane fact the sliced answer would change.
    let broken = s.filtered(|p, f| !(p == "object/2" && f.args[0] == "crane7"));
    let control = batch.push("slice", &broken, query);
    let answers = batch.run();
    assert_eq!(answers[want], "move_to(w2)", "w1 has a tall crane");
    assert_eq!(answers[got], answers[want]);
    assert_eq!(answers[control], "move_to(w1)");
}
