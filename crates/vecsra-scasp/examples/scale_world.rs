//! Prints the `uav_cycle` decision over a world of BEDS garden beds and OBJECTS objects, as the
//! benches generate it (`benches/common/scale.rs`): in s(CASP) syntax (`scasp`, the default),
//! or the same world with the rules written for clingo (`clingo`), for a comparison with a
//! grounding ASP system (`benches/programs/scale/README.md`).
//!
//! `cargo run -p vecsra-scasp --example scale_world -- BEDS OBJECTS [scasp|clingo] > FILE`

#[allow(dead_code)] // `program_for` is the benches' entry point
#[path = "../benches/common/scale.rs"]
mod scale;

/// The clingo rules, after their two comment lines.
const CLINGO_RULES: &str = include_str!("../benches/programs/scale/uav_cycle.lp");

fn main() -> anyhow::Result<()> {
    let usage = "usage: scale_world BEDS OBJECTS [scasp|clingo]";
    let mut args = std::env::args().skip(1);
    let mut size = || -> anyhow::Result<usize> {
        Ok(args.next().ok_or_else(|| anyhow::anyhow!(usage))?.parse()?)
    };
    let (beds, objects) = (size()?, size()?);
    match args.next().as_deref() {
        None | Some("scasp") => print!("{}", scale::uav_cycle(beds, objects)),
        Some("clingo") => {
            let rules = CLINGO_RULES.splitn(3, '\n').nth(2).unwrap_or_default();
            print!("{}\n{rules}\n", scale::world_facts(beds, objects));
        }
        Some(other) => anyhow::bail!("unknown syntax `{other}`; {usage}"),
    }
    Ok(())
}
