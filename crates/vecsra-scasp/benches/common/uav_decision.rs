//! The `uav_cycle.pl` control cycle shared by the server benches (`benches/server.rs`,
//! `benches/tcp.rs`) and the examples (`examples/cycles.rs`, `examples/roundtrip.rs`): the
//! program, its dynamic predicates, the agent's query and the state facts of cycle `i`.
//! Included with `#[path]` (a file in a subfolder is no bench target of its own).

/// The rule base with its own facts.
pub const PROGRAM: &str = include_str!("../programs/uav_cycle.pl");

/// The predicates whose facts each cycle replaces.
pub const DYNAMIC: [&str; 5] = [
    "drone_at/3",
    "battery/1",
    "is_landed/1",
    "holding/1",
    "sprayed/1",
];

/// The forall algorithm (docs/scasp-engine.md §3.6) the agent loads its programs with
/// (`vecsra_core::agent::AGENT_FORALL`): the `load` option `forall`.
pub const FORALL: &str = "prev";

/// The decision query.
pub const QUERY: &str = "choose_action(A, s0, goal(spray_all))";

/// The state facts of cycle `i` (16 variants).
pub fn state(i: u64) -> String {
    let k = i % 16;
    let sprayed = ["bed0", "bed7", "bed14", "bed3", "bed9"];
    let mut s = format!(
        "drone_at({}, {}, 12).\nbattery({}).\nis_landed(false).\nholding(nothing).\n",
        (k as i64) * 17 - 100,
        (k as i64) * 11 - 60,
        90 - k
    );
    for b in sprayed.iter().take(3 + (k % 3) as usize) {
        s.push_str(&format!("sprayed({b}).\n"));
    }
    s
}
