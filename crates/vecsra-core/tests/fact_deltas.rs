//! Fact deltas (issue 18 item 1, docs/protocol.md §2.1) give the same decisions as whole
//! re-sends: every recorded decision of the five missions, sliced and with the whole
//! knowledge base, replayed in order (twice, so the jump from the last decision back to the
//! first is a change too) through two clients of the engine's server over TCP, one sending
//! only the facts that changed and one every predicate whole at every decision; their
//! answers, statuses and justification trees must be identical, and the first must really
//! have sent deltas, none of them refused. The replay asks for the top of each tree only
//! (issue 18 item 3, `tree_depth`): it must be the top of the whole tree and give the same
//! one-line reason.

use vecsra_core::agent::one_line_reason;
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::tcp::{TcpEndpoint, TcpReasoner};
use vecsra_core::reasoner::{QueryOptions, REASON_DEPTH, Reasoner, TreeNeed, cut_tree};
use vecsra_core::replay::{self, Variant};
use vecsra_scasp::server::tcp::{TcpOptions, TcpServer, TcpServerHandle};

const TASKS: [&str; 5] = [
    "inspection",
    "debris",
    "trespassers",
    "spraying",
    "delivery",
];

fn server() -> TcpServerHandle {
    let mut o = TcpOptions::new("127.0.0.1:0");
    o.log = false;
    TcpServer::bind(o).unwrap().spawn().unwrap()
}

fn client(h: &TcpServerHandle, whole: bool) -> TcpReasoner {
    TcpReasoner::new(TcpEndpoint {
        addr: h.local_addr().to_string(),
        token: None,
    })
    .with_whole_facts(whole)
}

#[test]
fn delta_fed_decisions_equal_whole_resends_on_every_decision_of_the_five_missions() {
    let kb = KnowledgeBase::bundled().unwrap();
    let h = server();
    let mut deltas = client(&h, false);
    let mut whole = client(&h, true);
    let dp = replay::load_programs(&mut deltas, &kb).unwrap();
    let wp = replay::load_programs(&mut whole, &kb).unwrap();
    let opts = replay::options();
    assert_eq!(opts.tree, TreeNeed::Reason);
    let full_opts = QueryOptions {
        tree: TreeNeed::Full,
        ..opts.clone()
    };
    let mut compared = 0;
    for task in TASKS {
        let scenario = vecsra_sim::load_scenario(task).unwrap();
        let mut sim = vecsra_sim::Sim::new(&scenario, scenario.seed).unwrap();
        let mut rec_engine = client(&h, false);
        let (rec, report) = replay::record(task, &mut sim, &mut rec_engine, &kb).unwrap();
        assert!(report.success, "{task}: {}", report.end.describe());
        assert_eq!(rec_engine.resyncs(), 0, "{task}");
        for variant in [Variant::Sliced, Variant::Full] {
            let di = replay::items(&dp, &rec, variant, 0);
            let wi = replay::items(&wp, &rec, variant, 0);
            for pass in 0..2 {
                for (n, (a, b)) in di.iter().zip(&wi).enumerate() {
                    let x = deltas.decide(a.program, &a.facts, &a.query, &opts).unwrap();
                    let y = whole.decide(b.program, &b.facts, &b.query, &opts).unwrap();
                    let at = format!("{task} {variant:?} pass {pass} decision {n}");
                    assert_eq!(x.result.status, y.result.status, "{at}");
                    let (xa, ya) = (x.result.answer.unwrap(), y.result.answer.unwrap());
                    assert_eq!(xa.bindings, ya.bindings, "{at}");
                    assert_eq!(xa.steps, ya.steps, "{at}");
                    assert_eq!(
                        serde_json::to_string(&xa.tree).unwrap(),
                        serde_json::to_string(&ya.tree).unwrap(),
                        "{at}"
                    );
                    // the top of the tree the engine sent (`tree_depth`) is the top of the
                    // whole tree, and gives the same one-line reason
                    let full = deltas.query(a.program, &a.query, &full_opts).unwrap();
                    let mut whole_tree = full.answer.unwrap().tree.unwrap();
                    let reason = one_line_reason(Some(&whole_tree));
                    assert_eq!(one_line_reason(xa.tree.as_ref()), reason, "{at}");
                    assert!(!reason.starts_with('('), "{at}: {reason}");
                    cut_tree(&mut whole_tree, REASON_DEPTH);
                    assert_eq!(
                        serde_json::to_string(&xa.tree).unwrap(),
                        serde_json::to_string(&Some(whole_tree)).unwrap(),
                        "{at}"
                    );
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 100, "{compared} decisions compared");
    assert!(
        deltas.deltas() as usize * 2 > compared,
        "only {} of {compared} decisions were sent as deltas",
        deltas.deltas()
    );
    assert_eq!(deltas.resyncs(), 0);
    assert_eq!(whole.deltas(), 0);
}
