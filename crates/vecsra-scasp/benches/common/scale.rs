//! The `uav_cycle.pl` decision over a larger world, generated when a bench or test needs it
//! (`benches/programs.rs`, `src/internal_tests/fact_tables.rs`, `examples/scale_world.rs`), so that no
//! generated program is committed.
//! Included with `#[path]` (a file in a subfolder is no bench target of its own).
//!
//! [`uav_cycle`]`(beds, objects)` writes the facts of a world with `beds` garden beds and
//! `objects` objects, then the rules of `benches/programs/uav_cycle.pl` (from its `dist2/3`
//! on). The positions are drawn as the project's first generator drew them (Python's
//! `random.seed(5)`, then `random.randint(-400, 400)` per coordinate), so the programs are the
//! ones every earlier figure was measured on: [`Mt19937`] is Python's Mersenne Twister,
//! seeded as Python seeds it from a small integer. `uav_cycle(15, 21)` is the world of
//! `uav_cycle.pl` itself (after its two comment lines); a test checks that.

use std::fmt::Write as _;

/// The rule base whose rules follow the generated facts.
const RULES_FROM: &str = include_str!("../programs/uav_cycle.pl");

/// Where the rules start in [`RULES_FROM`] (the facts before it are the 15/21 world).
const FIRST_RULE: &str = "dist2(A, B, D)";

/// The seed every generated world uses.
const SEED: u32 = 5;

/// The `uav_cycle` decision with `beds` garden beds and `objects` objects (s(CASP) text).
pub fn uav_cycle(beds: usize, objects: usize) -> String {
    let mut out = world_facts(beds, objects);
    let rules = &RULES_FROM[RULES_FROM
        .find(FIRST_RULE)
        .expect("uav_cycle.pl has dist2/3")..];
    out.push_str(rules);
    out.push('\n');
    out
}

/// The facts of the world with `beds` garden beds and `objects` objects, one a line (valid
/// s(CASP) and valid ASP).
pub fn world_facts(beds: usize, objects: usize) -> String {
    let mut rng = Mt19937::python_seeded(SEED);
    let mut out = String::from(
        "drone_at(0, 0, 12).\nholding(nothing).\nbattery(83).\nis_landed(false).\n\
         spray_range(30).\nperson_radius(50).\n",
    );
    for i in 0..beds {
        let (x, y) = (rng.randint(-400, 400), rng.randint(-400, 400));
        writeln!(out, "bed(bed{i}).\nat(bed{i}, {x}, {y}, 0).").unwrap();
        if i % 3 == 0 {
            writeln!(out, "target(bed{i}).").unwrap();
        }
        if i % 7 == 0 {
            writeln!(out, "sprayed(bed{i}).").unwrap();
        }
    }
    const KINDS: [&str; 7] = ["rock", "car", "truck", "person", "tree", "van", "bench"];
    for i in 0..objects {
        let (x, y) = (rng.randint(-400, 400), rng.randint(-400, 400));
        writeln!(
            out,
            "object(o{i}, {}).\nat(o{i}, {x}, {y}, 0).",
            KINDS[i % 7]
        )
        .unwrap();
    }
    for i in (0..beds).step_by(5) {
        writeln!(out, "on(o{i}, bed{i}).").unwrap();
    }
    out
}

/// The generated program a bench file name such as `scale/uav_cycle_100_1000.pl` stands for
/// (`beds` = 100, `objects` = 1,000), or `None` for any other name.
pub fn program_for(file: &str) -> Option<String> {
    let sizes = file.strip_prefix("scale/uav_cycle_")?.strip_suffix(".pl")?;
    let (beds, objects) = sizes.split_once('_')?;
    Some(uav_cycle(beds.parse().ok()?, objects.parse().ok()?))
}

/// MT19937, the 32-bit Mersenne Twister, with the two draws of Python's `random` module that
/// the generator uses.
pub struct Mt19937 {
    state: [u32; 624],
    next: usize,
}

impl Mt19937 {
    /// The generator of Python's `random.seed(seed)` for a non-negative integer below 2^32:
    /// `init_by_array` over the one-word key `[seed]`.
    pub fn python_seeded(seed: u32) -> Mt19937 {
        let mut mt = Mt19937::init_genrand(19_650_218);
        let key = [seed];
        let s = &mut mt.state;
        let (mut i, mut j) = (1usize, 0usize);
        for _ in 0..624.max(key.len()) {
            let prev = s[i - 1] ^ (s[i - 1] >> 30);
            s[i] = (s[i] ^ prev.wrapping_mul(1_664_525))
                .wrapping_add(key[j])
                .wrapping_add(j as u32);
            i += 1;
            j += 1;
            if i >= 624 {
                s[0] = s[623];
                i = 1;
            }
            if j >= key.len() {
                j = 0;
            }
        }
        for _ in 0..623 {
            let prev = s[i - 1] ^ (s[i - 1] >> 30);
            s[i] = (s[i] ^ prev.wrapping_mul(1_566_083_941)).wrapping_sub(i as u32);
            i += 1;
            if i >= 624 {
                s[0] = s[623];
                i = 1;
            }
        }
        s[0] = 0x8000_0000;
        mt
    }

    fn init_genrand(seed: u32) -> Mt19937 {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            let prev = state[i - 1] ^ (state[i - 1] >> 30);
            state[i] = prev.wrapping_mul(1_812_433_253).wrapping_add(i as u32);
        }
        Mt19937 { state, next: 624 }
    }

    /// The next 32-bit output (`genrand_uint32`).
    pub fn next_u32(&mut self) -> u32 {
        if self.next >= 624 {
            self.twist();
        }
        let mut y = self.state[self.next];
        self.next += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }

    fn twist(&mut self) {
        let s = &mut self.state;
        for k in 0..624 {
            let y = (s[k] & 0x8000_0000) | (s[(k + 1) % 624] & 0x7fff_ffff);
            let mag = if y & 1 == 1 { 0x9908_b0df } else { 0 };
            s[k] = s[(k + 397) % 624] ^ (y >> 1) ^ mag;
        }
        self.next = 0;
    }

    /// Python's `randint(low, high)` (both ends included) for a range of at most 2^32 values:
    /// rejection sampling over `getrandbits(k)`, `k` the bit length of the range's size.
    pub fn randint(&mut self, low: i64, high: i64) -> i64 {
        let n = (high - low + 1) as u64;
        let k = 64 - n.leading_zeros();
        loop {
            let r = u64::from(self.next_u32() >> (32 - k));
            if r < n {
                return low + r as i64;
            }
        }
    }
}
