//! Goal-directed rule slicing (`vecsra_core::slice::goal`): the slice of a mission's goal
//! keeps the clauses its calls can use, not every task's.

use vecsra_core::kb::KnowledgeBase;
use vecsra_core::slice::{PredKey, RuleSlice};

fn query() -> PredKey {
    PredKey::parse("choose_action/3").unwrap()
}

/// The bundled goals, with the task file each belongs to.
const GOALS: [(&str, &str); 5] = [
    ("deliver(package1, truck1)", "task_delivery.pl"),
    ("spray_beds([bed1, bed2, bed3])", "task_spraying.pl"),
    ("inspect(obj1)", "task_inspect.pl"),
    ("check_debris([b1, b2])", "task_debris.pl"),
    ("find_trespassers(ndz1)", "task_trespassers.pl"),
];

#[test]
fn a_goal_keeps_its_own_task_and_not_the_others() {
    let kb = KnowledgeBase::bundled().unwrap();
    let all = RuleSlice::compute(&kb, &query());
    for (goal, own) in GOALS {
        let q = format!("choose_action(A, S, {goal})");
        let s = RuleSlice::compute_goal(&kb, &query(), &q);
        let file_of = |i: usize| {
            let f = &kb.files[kb.clauses[i].file];
            f.path.file_name().unwrap().to_string_lossy().into_owned()
        };
        let own_kept = s.keep.iter().filter(|&&i| file_of(i) == own).count();
        assert!(own_kept > 0, "{goal}: none of {own} kept");
        // No other task's steps are kept (what the global constraints call is, whatever the
        // goal: they are checked on every answer).
        for &i in &s.keep {
            let f = file_of(i);
            let head = vecsra_core::slice::clause_head(&kb.clauses[i].read.term);
            if f.starts_with("task_") && f != own {
                assert!(
                    !head.is_some_and(|h| h.is_functor("task_step", 3)),
                    "{goal}: keeps a task step of {f}: {}",
                    kb.text_of(&[i]).trim()
                );
            }
        }
        assert!(
            s.keep.len() < all.keep.len(),
            "{goal}: {} of {} clauses, the predicate slice keeps {}",
            s.keep.len(),
            all.total_clauses,
            all.keep.len()
        );
        eprintln!(
            "{goal}: {} of {} clauses (predicate slice {})",
            s.keep.len(),
            all.total_clauses,
            all.keep.len()
        );
    }
}

#[test]
fn an_unreadable_or_foreign_query_falls_back_to_the_predicate_slice() {
    let kb = KnowledgeBase::bundled().unwrap();
    let all = RuleSlice::compute(&kb, &query());
    for q in ["choose_action(A, S", "other(A, S, g)"] {
        assert_eq!(
            RuleSlice::compute_goal(&kb, &query(), q).keep,
            all.keep,
            "{q}"
        );
    }
}
