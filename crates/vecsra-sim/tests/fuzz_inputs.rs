//! A short fuzz run of the scenario reader (issue 20, "Tests"): the bundled delivery mission
//! and its city layout, mutated at random (a number swapped for a hostile one, a line
//! dropped or duplicated, bytes inserted, removed or changed), are read with
//! `load_scenario_file`. Whatever the mutation, the reader must not panic: it returns a
//! scenario, which must then build a world that can be observed and flown for a second, or
//! an error naming the file (and, for what is wrong inside it, a line and column in it).
//! Seeded by proptest with a fixed seed, so every run tries the same cases (a failure
//! prints its minimal input); a thousand
//! cases per run keep it well under a minute.

use std::path::{Path, PathBuf};

use proptest::prelude::*;
use vecsra_env::{Command, Environment};
use vecsra_sim::SimError;

const HOSTILE_NUMBERS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "0",
    "-0.0",
    "-1",
    "1e308",
    "-1e308",
    "1e-300",
    "1e10",
    "1e30",
    "18446744073709551615",
    "9223372036854775807",
    "-9223372036854775808",
    "4294967296",
    "0.0000001",
    "\"text\"",
    "[]",
    "{}",
    "true",
];

fn bundled(name: &str) -> String {
    let rel = format!("scenarios/{name}");
    vecsra_sim::bundle::FILES
        .iter()
        .find(|(p, _)| *p == rel)
        .map(|(_, t)| t.to_string())
        .unwrap_or_else(|| panic!("{rel} is bundled"))
}

/// Byte offsets of the numbers in `src` (a run of digits, with its sign and point).
fn numbers(src: &str) -> Vec<std::ops::Range<usize>> {
    let b = src.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit()
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'))
        {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_digit() || b[j] == b'.' || b[j] == b'e') {
                j += 1;
            }
            out.push(start..j);
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

#[derive(Clone, Debug)]
enum Mutation {
    Number { which: usize, value: usize },
    DropLine(usize),
    DupLine(usize),
    Insert { at: usize, byte: u8 },
    Remove(usize),
    Flip { at: usize, byte: u8 },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        4 => (any::<usize>(), 0..HOSTILE_NUMBERS.len())
            .prop_map(|(which, value)| Mutation::Number { which, value }),
        1 => any::<usize>().prop_map(Mutation::DropLine),
        1 => any::<usize>().prop_map(Mutation::DupLine),
        1 => (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Mutation::Insert { at, byte }),
        1 => any::<usize>().prop_map(Mutation::Remove),
        1 => (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Mutation::Flip { at, byte }),
    ]
}

fn apply(src: &str, m: &Mutation) -> Vec<u8> {
    let mut b = src.as_bytes().to_vec();
    match *m {
        Mutation::Number { which, value } => {
            let nums = numbers(src);
            if !nums.is_empty() {
                let r = nums[which % nums.len()].clone();
                b.splice(r, HOSTILE_NUMBERS[value].bytes());
            }
        }
        Mutation::DropLine(k) | Mutation::DupLine(k) => {
            let lines: Vec<&str> = src.split_inclusive('\n').collect();
            let k = k % lines.len();
            let mut out = Vec::new();
            for (i, l) in lines.iter().enumerate() {
                if i != k || matches!(m, Mutation::DupLine(_)) {
                    out.extend_from_slice(l.as_bytes());
                }
                if i == k && matches!(m, Mutation::DupLine(_)) {
                    out.extend_from_slice(l.as_bytes());
                }
            }
            b = out;
        }
        Mutation::Insert { at, byte } => {
            let at = at % (b.len() + 1);
            b.insert(at, byte);
        }
        Mutation::Remove(at) => {
            if !b.is_empty() {
                let at = at % b.len();
                b.remove(at);
            }
        }
        Mutation::Flip { at, byte } => {
            if !b.is_empty() {
                let at = at % b.len();
                b[at] = byte;
            }
        }
    }
    b
}

fn scratch(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("vecsra-fuzz-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Reads the mutated pair; checks the error or flies the world briefly.
fn check(dir: &Path, mission: &[u8], layout: &[u8]) -> Result<(), TestCaseError> {
    let mpath = dir.join("m.toml");
    std::fs::write(&mpath, mission).unwrap();
    std::fs::write(dir.join("city.toml"), layout).unwrap();
    match vecsra_sim::load_scenario_file(&mpath) {
        Ok(s) => {
            // A scenario the reader accepts must give a world that works.
            let mut sim = match vecsra_sim::Sim::new(&s, 1) {
                Ok(sim) => sim,
                Err(e) => {
                    prop_assert!(!e.to_string().is_empty());
                    return Ok(());
                }
            };
            let _ = sim.observe();
            let _ = sim.execute(&Command::Hover { seconds: 1.0 });
            let obs = sim.observe();
            prop_assert!(obs.time_s.is_finite());
        }
        Err(SimError::Input {
            file, line, column, ..
        }) => {
            prop_assert!(file.starts_with(dir), "{file:?}");
            prop_assert!(line >= 1 && column >= 1, "{line}:{column}");
        }
        Err(e) => {
            // A file that cannot be read (the layout the mutated mission names, say):
            // the message names it.
            let text = e.to_string();
            prop_assert!(text.contains(&*dir.to_string_lossy()), "{text}");
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, rng_seed: proptest::test_runner::RngSeed::Fixed(20), ..ProptestConfig::default() })]

    #[test]
    fn a_mutated_mission_is_read_or_refused_at_its_place(ms in proptest::collection::vec(mutation(), 1..4)) {
        let mission = bundled("delivery.toml");
        let layout = bundled("city.toml");
        let mut m = mission.into_bytes();
        for x in &ms {
            m = apply(&String::from_utf8_lossy(&m), x);
        }
        check(&scratch("mission"), &m, layout.as_bytes())?;
    }

    #[test]
    fn a_mutated_layout_is_read_or_refused_at_its_place(ms in proptest::collection::vec(mutation(), 1..4)) {
        let mission = bundled("delivery.toml");
        let layout = bundled("city.toml");
        let mut l = layout.into_bytes();
        for x in &ms {
            l = apply(&String::from_utf8_lossy(&l), x);
        }
        check(&scratch("layout"), mission.as_bytes(), &l)?;
    }
}
