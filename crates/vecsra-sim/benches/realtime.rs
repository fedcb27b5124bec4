//! Real-time factor of the full city at the fixed rate with every body awake (no sleeping):
//! the drone crosses the city while all vehicles and people move. Prints the factor
//! (simulated seconds per wall second, and per second of this thread's CPU time, which a busy
//! shared machine does not inflate), then lets criterion time one simulated second.

use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use vecsra_env::{Command, Environment, Target};
use vecsra_sim::{PHYSICS_HZ, Sim, load_scenario};

fn city() -> Sim {
    let sc = load_scenario("delivery").expect("bundled scenario");
    let mut sim = Sim::new(&sc, sc.seed).expect("world builds");
    sim.keep_all_awake();
    sim.execute(&Command::Takeoff { alt_m: 10.0 });
    sim.execute(&Command::MoveTo {
        target: Target::Waypoint("w_wd1".into()),
    });
    sim
}

/// This thread's CPU time in seconds (Linux `schedstat`), if available.
fn thread_cpu_s() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

fn realtime(c: &mut Criterion) {
    // The headline figure: 120 simulated seconds of the whole city, drone hovering and
    // crossing the city, every body awake.
    let mut sim = city();
    let t = Instant::now();
    let cpu0 = thread_cpu_s();
    let t0 = sim.sim_time();
    for w in ["w_wd2", "w_wd1", "pad", "w_e", "obj1_far", "w_e", "pad"] {
        sim.execute(&Command::MoveTo {
            target: Target::Waypoint(w.into()),
        });
    }
    sim.execute(&Command::Hover { seconds: 30.0 });
    let sim_s = sim.sim_time() - t0;
    let wall = t.elapsed().as_secs_f64();
    let cpu = thread_cpu_s().zip(cpu0).map(|(b, a)| b - a);
    println!(
        "real-time factor: {:.0}x ({sim_s:.1} simulated s in {:.1} ms wall, {PHYSICS_HZ} Hz, all bodies awake)",
        sim_s / wall,
        wall * 1e3
    );
    if let Some(cpu) = cpu {
        println!(
            "real-time factor (thread CPU time): {:.0}x ({:.1} ms CPU)",
            sim_s / cpu,
            cpu * 1e3
        );
    }
    let t = Instant::now();
    let obs = sim.observe();
    println!(
        "observe: {:.2} ms ({} segments, {} relations)",
        t.elapsed().as_secs_f64() * 1e3,
        obs.segments.len(),
        obs.relations.len()
    );

    let mut sim = city();
    c.bench_function("city: one simulated second, all awake", |b| {
        b.iter(|| sim.advance(1.0))
    });
    let mut sim = city();
    c.bench_function("city: observe", |b| b.iter(|| sim.observe()));
}

criterion_group!(benches, realtime);
criterion_main!(benches);
