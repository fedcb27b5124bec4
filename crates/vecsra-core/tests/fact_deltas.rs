//! Fact deltas (issue 18 item 1, docs/protocol.md §2.1) give the same decisions as whole
//! re-sends: every recorded decision of the five missions and of generated sweep worlds
//! (`vecsra_sim::procgen`, seed 1 of each task), sliced and with the whole knowledge base,
//! replayed in order (twice, so the jump from the last decision back to the first is a
//! change too) through two clients of the engine's server over TCP, one sending only the
//! facts that changed and one every predicate whole at every decision; their answers,
//! statuses and justification trees must be identical, and the first must really have sent
//! deltas, none of them refused. The replay asks for the top of each tree only (issue 18
//! item 3, `tree_depth`): it must be the top of the whole tree and give the same one-line
//! reason. The in-process engine, fed the same deltas (its versions made in place,
//! `Program::edit_facts_in_place`), must answer the same too.

use std::path::Path;

use vecsra_core::agent::one_line_reason;
use vecsra_core::kb::KnowledgeBase;
use vecsra_core::reasoner::inproc::InProcReasoner;
use vecsra_core::reasoner::tcp::{TcpEndpoint, TcpReasoner};
use vecsra_core::reasoner::{QueryOptions, REASON_DEPTH, Reasoner, TreeNeed, cut_tree};
use vecsra_core::replay::{self, Programs, Recording, Variant};
use vecsra_scasp::server::tcp::{TcpOptions, TcpServer, TcpServerHandle};
use vecsra_sim::procgen::{DEFAULT_SIZE_M, GenOptions, Task, generate};

const TASKS: [&str; 5] = [
    "inspection",
    "debris",
    "trespassers",
    "spraying",
    "delivery",
];

/// The seeds of the generated worlds, per task.
const SEEDS: [u64; 1] = [1];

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

/// The two clients and their programs.
struct Pair {
    deltas: TcpReasoner,
    whole: TcpReasoner,
    /// The in-process engine, fed deltas too (its versions made in place).
    inproc: InProcReasoner,
    dp: Programs,
    wp: Programs,
    ip: Programs,
    compared: usize,
}

impl Pair {
    fn new(h: &TcpServerHandle, kb: &KnowledgeBase) -> Pair {
        let mut deltas = client(h, false);
        let mut whole = client(h, true);
        let dp = replay::load_programs(&mut deltas, kb).unwrap();
        let wp = replay::load_programs(&mut whole, kb).unwrap();
        let mut inproc = InProcReasoner::new();
        let ip = replay::load_programs(&mut inproc, kb).unwrap();
        Pair {
            deltas,
            whole,
            inproc,
            dp,
            wp,
            ip,
            compared: 0,
        }
    }

    /// Replays every decision of `rec` through both clients and compares them.
    fn compare(&mut self, rec: &Recording) {
        let opts = replay::options();
        assert_eq!(opts.tree, TreeNeed::Reason);
        let full_opts = QueryOptions {
            tree: TreeNeed::Full,
            ..opts.clone()
        };
        for variant in [Variant::Sliced, Variant::Full] {
            let di = replay::items(&self.dp, rec, variant, 0);
            let wi = replay::items(&self.wp, rec, variant, 0);
            let ii = replay::items(&self.ip, rec, variant, 0);
            for pass in 0..2 {
                for (n, ((a, b), c)) in di.iter().zip(&wi).zip(&ii).enumerate() {
                    let x = self.deltas.decide(a.program, &a.facts, &a.query, &opts);
                    let y = self.whole.decide(b.program, &b.facts, &b.query, &opts);
                    let z = self.inproc.decide(c.program, &c.facts, &c.query, &opts);
                    let (x, y, z) = (x.unwrap(), y.unwrap(), z.unwrap());
                    let at = format!("{} {variant:?} pass {pass} decision {n}", rec.task);
                    assert_eq!(x.result.status, y.result.status, "{at}");
                    assert_eq!(z.result.status, y.result.status, "{at} in process");
                    let za = z.result.answer.as_ref();
                    let ya_ = y.result.answer.as_ref();
                    assert_eq!(
                        za.map(|a| (&a.bindings, a.steps)),
                        ya_.map(|a| (&a.bindings, a.steps)),
                        "{at} in process"
                    );
                    assert_eq!(
                        serde_json::to_string(&za.map(|a| &a.tree)).unwrap(),
                        serde_json::to_string(&ya_.map(|a| &a.tree)).unwrap(),
                        "{at} in process"
                    );
                    let (xa, ya) = match (x.result.answer, y.result.answer) {
                        (Some(xa), Some(ya)) => (xa, ya),
                        (None, None) => continue,
                        (x, y) => panic!("{at}: {x:?} against {y:?}"),
                    };
                    assert_eq!(xa.bindings, ya.bindings, "{at}");
                    assert_eq!(xa.steps, ya.steps, "{at}");
                    let json = |t| serde_json::to_string(t).unwrap();
                    assert_eq!(json(&xa.tree), json(&ya.tree), "{at}");
                    // the top of the tree the engine sent (`tree_depth`) is the top of the
                    // whole tree, and gives the same one-line reason
                    let full = self.deltas.query(a.program, &a.query, &full_opts).unwrap();
                    let mut whole_tree = full.answer.unwrap().tree.unwrap();
                    let reason = one_line_reason(Some(&whole_tree));
                    assert_eq!(one_line_reason(xa.tree.as_ref()), reason, "{at}");
                    assert!(!reason.starts_with('('), "{at}: {reason}");
                    cut_tree(&mut whole_tree, REASON_DEPTH);
                    assert_eq!(json(&xa.tree), json(&Some(whole_tree)), "{at}");
                    self.compared += 1;
                }
            }
        }
    }

    fn check_counts(&self, at_least: usize) {
        assert!(self.compared >= at_least, "{} decisions", self.compared);
        assert!(
            self.deltas.deltas() as usize * 2 > self.compared,
            "only {} of {} decisions were sent as deltas",
            self.deltas.deltas(),
            self.compared
        );
        assert_eq!(self.deltas.resyncs(), 0);
        assert_eq!(self.whole.deltas(), 0);
    }
}

fn record(
    h: &TcpServerHandle,
    kb: &KnowledgeBase,
    task: &str,
    sc: &vecsra_sim::Scenario,
) -> Recording {
    let mut sim = vecsra_sim::Sim::new(sc, sc.seed).unwrap();
    let mut rec_engine = client(h, false);
    let (rec, _) = replay::record(task, &mut sim, &mut rec_engine, kb).unwrap();
    assert_eq!(rec_engine.resyncs(), 0, "{task}");
    rec
}

#[test]
fn delta_fed_decisions_equal_whole_resends_on_every_decision_of_the_five_missions() {
    let kb = KnowledgeBase::bundled().unwrap();
    let h = server();
    let mut pair = Pair::new(&h, &kb);
    for task in TASKS {
        let scenario = vecsra_sim::load_scenario(task).unwrap();
        let rec = record(&h, &kb, task, &scenario);
        pair.compare(&rec);
    }
    pair.check_counts(100);
}

#[test]
fn delta_fed_decisions_equal_whole_resends_on_sweep_worlds() {
    let kb = KnowledgeBase::bundled().unwrap();
    let h = server();
    let mut pair = Pair::new(&h, &kb);
    for task in Task::ALL {
        for seed in SEEDS {
            let g = generate(&GenOptions {
                task,
                seed,
                size_m: DEFAULT_SIZE_M,
            })
            .unwrap();
            let dir = Path::new("procedural");
            let sc = vecsra_sim::scenario::load_scenario_sources(
                &dir.join(format!("{}.toml", g.name)),
                &g.mission,
                &dir.join(format!("{}.toml", g.layout_name)),
                &g.layout,
            )
            .unwrap();
            let rec = record(&h, &kb, &g.name, &sc);
            pair.compare(&rec);
        }
    }
    pair.check_counts(25);
}
