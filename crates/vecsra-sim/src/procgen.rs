//! Procedural cities: a complete mission (a city layout and a mission file) for each of the
//! five tasks, drawn from a seed (`vecsra-cli gen --task T --seed N [--size S]`).
//!
//! The city is a street grid of square blocks (`BLOCK_M` apart, roads `ROAD_W` wide) with
//! the landing pad in the middle block. Each block holds nothing, one building or two, of
//! drawn footprints and heights; some blocks lie under a no-fly zone. The task's own blocks
//! are placed by rules:
//! - inspection: an open plaza with the unknown object, its far and near standoff points on
//!   the side it is best seen from;
//! - debris: two inspected buildings, each alone in its block with a viewpoint on every side,
//!   and 0 to 2 pieces of debris on each roof;
//! - trespassers: a no-driving zone on a street between two open lots, search points at its
//!   corners, cars that drive into it and stop, cars that drive through, parked cars;
//! - spraying: a garden of two to four beds with approach points, rocks on some beds and
//!   people near some;
//! - delivery: a package in a yard with its pickup point, a truck in another with its
//!   drop-off point.
//!
//! The generator knows whether the goal can be reached and writes it as `feasible` with a
//! reason (`feasible_reason`). A world is infeasible when a no-fly zone covers the point the
//! task cannot do without (the object's standoffs, an inspected building's viewpoints, the
//! search points, every bed's approach, the drop-off): no allowed flight leads there, which
//! the drone can see from its map, and it must end the run `infeasible`. About one world in
//! five is drawn infeasible. Reachability over the flight graph of the built world is checked
//! by the tests (`tests/gen.rs`), so a world that says `feasible = true` is one whose task
//! points are reachable.
//!
//! Everything is drawn from one seeded generator in a fixed order: the same task, seed and
//! size give the same files, byte for byte.

use std::fmt::Write as _;

use crate::error::SimError;
use crate::rng::Rng;

/// Distance between the centre lines of neighbouring streets, m.
pub const BLOCK_M: f64 = 40.0;
/// Width of a street, m.
pub const ROAD_W: f64 = 8.0;
/// Clearance between a building and the street's edge, m.
const SETBACK: f64 = 3.0;
/// Default side of the city, m.
pub const DEFAULT_SIZE_M: f64 = 280.0;
/// Smallest and largest city side, m.
pub const SIZE_RANGE_M: (f64, f64) = (120.0, 1200.0);
/// Cruise altitude of the generated missions, m.
const CRUISE_M: f64 = 10.0;

/// One of the five tasks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Task {
    /// Identify an unknown object (`inspect(obj1)`).
    Inspection,
    /// Check buildings for debris on their roofs (`check_debris([b1, b2])`).
    Debris,
    /// Report vehicles inside a no-driving zone (`find_trespassers(ndz1)`).
    Trespassers,
    /// Spray the garden beds that are safe (`spray_beds([...])`).
    Spraying,
    /// Deliver a package onto a truck (`deliver(package1, truck1)`).
    Delivery,
}

impl Task {
    /// Every task, in the order of the bundled missions.
    pub const ALL: [Task; 5] = [
        Task::Debris,
        Task::Delivery,
        Task::Inspection,
        Task::Spraying,
        Task::Trespassers,
    ];

    /// The task's name, as the bundled mission is called.
    pub fn as_str(self) -> &'static str {
        match self {
            Task::Inspection => "inspection",
            Task::Debris => "debris",
            Task::Trespassers => "trespassers",
            Task::Spraying => "spraying",
            Task::Delivery => "delivery",
        }
    }
}

impl std::str::FromStr for Task {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Task::ALL
            .into_iter()
            .find(|t| t.as_str() == s)
            .ok_or_else(|| {
                format!(
                    "unknown task `{s}`: one of {}",
                    Task::ALL.map(Task::as_str).join(", ")
                )
            })
    }
}

/// What to generate.
#[derive(Clone, Copy, Debug)]
pub struct GenOptions {
    /// The task.
    pub task: Task,
    /// The seed every choice is drawn from.
    pub seed: u64,
    /// Side of the city, m (rounded to an odd number of blocks).
    pub size_m: f64,
}

/// A generated mission: the two files and what the generator knows of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Generated {
    /// The mission's name, `gen_TASK_SEED`; the layout is `NAME_city`.
    pub name: String,
    /// The layout file's name without `.toml`.
    pub layout_name: String,
    /// The city layout (TOML).
    pub layout: String,
    /// The mission file (TOML; `layout = NAME_city`, next to it).
    pub mission: String,
    /// Whether the goal can be reached.
    pub feasible: bool,
    /// Why, or why not.
    pub reason: String,
}

/// An axis-aligned rectangle on the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Rect {
    min: [f64; 2],
    max: [f64; 2],
}

impl Rect {
    fn around(c: [f64; 2], half: [f64; 2]) -> Rect {
        Rect {
            min: [c[0] - half[0], c[1] - half[1]],
            max: [c[0] + half[0], c[1] + half[1]],
        }
    }

    #[cfg(test)]
    fn contains(&self, p: [f64; 2], margin: f64) -> bool {
        p[0] >= self.min[0] - margin
            && p[0] <= self.max[0] + margin
            && p[1] >= self.min[1] - margin
            && p[1] <= self.max[1] + margin
    }

    fn center(&self) -> [f64; 2] {
        [
            (self.min[0] + self.max[0]) / 2.0,
            (self.min[1] + self.max[1]) / 2.0,
        ]
    }

    fn size(&self) -> [f64; 2] {
        [self.max[0] - self.min[0], self.max[1] - self.min[1]]
    }
}

/// What a block is used for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Use {
    /// Ordinary city: buildings drawn freely.
    City,
    /// Reserved by the pad or the task: the task places what stands there.
    Reserved,
}

/// The grid of blocks.
struct Grid {
    /// Blocks per side (odd).
    n: i64,
    uses: Vec<Use>,
}

impl Grid {
    fn new(size_m: f64) -> Grid {
        let mut n = (size_m / BLOCK_M).floor() as i64;
        if n % 2 == 0 {
            n -= 1;
        }
        let n = n.max(3);
        Grid {
            n,
            uses: vec![Use::City; (n * n) as usize],
        }
    }

    fn half(&self) -> f64 {
        self.n as f64 * BLOCK_M / 2.0
    }

    /// The block's centre; block (0, 0) is the pad's, indices run from -(n-1)/2 to (n-1)/2.
    fn center(&self, b: (i64, i64)) -> [f64; 2] {
        [b.0 as f64 * BLOCK_M, b.1 as f64 * BLOCK_M]
    }

    /// The buildable interior of a block (inside the streets).
    fn interior(&self, b: (i64, i64)) -> Rect {
        let h = (BLOCK_M - ROAD_W) / 2.0;
        Rect::around(self.center(b), [h, h])
    }

    /// The whole block up to the streets' centre lines.
    fn cell(&self, b: (i64, i64)) -> Rect {
        Rect::around(self.center(b), [BLOCK_M / 2.0, BLOCK_M / 2.0])
    }

    fn idx(&self, b: (i64, i64)) -> usize {
        let k = (self.n - 1) / 2;
        ((b.1 + k) * self.n + (b.0 + k)) as usize
    }

    fn blocks(&self) -> Vec<(i64, i64)> {
        let k = (self.n - 1) / 2;
        let mut v = Vec::new();
        for j in -k..=k {
            for i in -k..=k {
                v.push((i, j));
            }
        }
        v
    }

    fn is_free(&self, b: (i64, i64)) -> bool {
        let k = (self.n - 1) / 2;
        b.0.abs() <= k && b.1.abs() <= k && self.uses[self.idx(b)] == Use::City
    }

    fn reserve(&mut self, b: (i64, i64)) {
        let i = self.idx(b);
        self.uses[i] = Use::Reserved;
    }
}

/// The generator's draws.
struct Draw(Rng);

impl Draw {
    fn unit(&mut self) -> f64 {
        self.0.unit()
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n.saturating_sub(1))
    }

    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + self.below(hi - lo + 1)
    }

    /// Rounds a drawn coordinate to 0.1 m, so the files read well.
    fn round(x: f64) -> f64 {
        (x * 10.0).round() / 10.0
    }
}

/// The world as it is built up, then written.
#[derive(Default)]
struct City {
    roads: String,
    buildings: Vec<(String, Rect, f64)>,
    beds: String,
    debris: String,
    vehicles: String,
    people: String,
    packages: String,
    objects: String,
    zones: Vec<(String, &'static str, Rect, f64)>,
    waypoints: String,
}

fn fmt2(p: [f64; 2]) -> String {
    format!("[{:.1}, {:.1}]", p[0], p[1])
}

fn fmt3(p: [f64; 3]) -> String {
    format!("[{:.1}, {:.1}, {:.1}]", p[0], p[1], p[2])
}

impl City {
    fn waypoint(&mut self, id: &str, pos: [f64; 3], role: &str, target: Option<&str>) {
        let _ = writeln!(
            self.waypoints,
            "\n[[waypoints]]\nid = \"{id}\"\npos = {}\nrole = \"{role}\"",
            fmt3(pos)
        );
        if let Some(t) = target {
            let _ = writeln!(self.waypoints, "target = \"{t}\"");
        }
    }

    fn building(&mut self, id: String, r: Rect, h: f64) {
        self.buildings.push((id, r, h));
    }
}

/// Generates one mission.
///
/// # Errors
/// [`SimError::Generate`] for a size outside [`SIZE_RANGE_M`] (or not finite).
pub fn generate(opts: &GenOptions) -> Result<Generated, SimError> {
    if !opts.size_m.is_finite() || opts.size_m < SIZE_RANGE_M.0 || opts.size_m > SIZE_RANGE_M.1 {
        return Err(SimError::Generate(format!(
            "--size {} m: the city's side must be from {} to {} m",
            opts.size_m, SIZE_RANGE_M.0, SIZE_RANGE_M.1
        )));
    }
    // One stream per task and seed, so two tasks of the same seed are different cities.
    let stream = opts.seed ^ (0x9e37_79b9_7f4a_7c15u64.wrapping_mul(opts.task as u64 + 1));
    let mut d = Draw(Rng::new(stream));
    let mut grid = Grid::new(opts.size_m);
    let mut city = City::default();
    let infeasible = d.chance(0.2);

    // The pad's block and its four neighbours stay open, so the drone can always take off
    // and reach the street grid.
    grid.reserve((0, 0));
    city.waypoint("pad", [0.0, 0.0, CRUISE_M], "pad", Some("helipad"));

    // The task's blocks, at least two blocks from the pad.
    let far_blocks: Vec<(i64, i64)> = grid
        .blocks()
        .into_iter()
        .filter(|b| b.0.abs().max(b.1.abs()) >= 2 || grid.n <= 3 && *b != (0, 0))
        .collect();
    let mut pick = |grid: &mut Grid, d: &mut Draw| -> (i64, i64) {
        let free: Vec<(i64, i64)> = far_blocks
            .iter()
            .copied()
            .filter(|b| grid.is_free(*b))
            .collect();
        let b = if free.is_empty() {
            // A tiny city: any free block.
            let any: Vec<(i64, i64)> = grid
                .blocks()
                .into_iter()
                .filter(|b| grid.is_free(*b))
                .collect();
            any[d.below(any.len())]
        } else {
            free[d.below(free.len())]
        };
        grid.reserve(b);
        b
    };

    let (goal, limits, deliveries, blocked, reason) = match opts.task {
        Task::Inspection => inspection(&mut grid, &mut city, &mut d, &mut pick, infeasible),
        Task::Debris => debris(&mut grid, &mut city, &mut d, &mut pick, infeasible),
        Task::Trespassers => trespassers(&mut grid, &mut city, &mut d, infeasible),
        Task::Spraying => spraying(&mut grid, &mut city, &mut d, &mut pick, infeasible),
        Task::Delivery => delivery(&mut grid, &mut city, &mut d, &mut pick, infeasible),
    };

    // The rest of the city.
    for b in grid.blocks() {
        if !grid.is_free(b) {
            continue;
        }
        city_block(&grid, &mut city, &mut d, b);
    }
    // Ordinary no-fly zones over city blocks (never the reserved ones): zero to two.
    let nfz_count = d.int(0, 2);
    for k in 0..nfz_count {
        let free: Vec<(i64, i64)> = grid
            .blocks()
            .into_iter()
            .filter(|b| grid.is_free(*b) && b.0.abs().max(b.1.abs()) >= 1)
            .filter(|b| {
                // Not next to the pad, so the pad's neighbours stay open.
                !(b.0.abs() <= 1 && b.1.abs() <= 1)
            })
            .collect();
        if free.is_empty() {
            break;
        }
        let b = free[d.below(free.len())];
        grid.reserve(b);
        let r = grid.interior(b);
        city.zones
            .push((format!("nfz_{}", k + 1), "no_fly", r, 120.0));
    }
    if let Some(r) = blocked {
        city.zones.push(("nfz_task".into(), "no_fly", r, 120.0));
    }
    streets(&grid, &mut city);

    let name = format!("gen_{}_{}", opts.task.as_str(), opts.seed);
    let layout_name = format!("{name}_city");
    let layout = write_layout(&layout_name, &grid, &city, opts);
    let mut mission = String::new();
    let _ = writeln!(
        mission,
        "# Generated by `vecsra-cli gen --task {} --seed {} --size {}`.",
        opts.task.as_str(),
        opts.seed,
        opts.size_m
    );
    let _ = writeln!(mission, "name = \"{name}\"");
    let _ = writeln!(
        mission,
        "description = \"A procedural {} mission (seed {})\"",
        opts.task.as_str(),
        opts.seed
    );
    let _ = writeln!(mission, "layout = \"{layout_name}\"");
    let _ = writeln!(mission, "goal = \"{goal}\"");
    let _ = writeln!(mission, "seed = {}", opts.seed);
    let _ = writeln!(mission, "feasible = {}", !infeasible);
    let _ = writeln!(mission, "feasible_reason = \"{reason}\"");
    let _ = writeln!(
        mission,
        "\n[limits]\nmax_decisions = {}\nmax_sim_s = {:.1}",
        limits.0, limits.1
    );
    mission.push_str(&deliveries);
    Ok(Generated {
        name,
        layout_name,
        layout,
        mission,
        feasible: !infeasible,
        reason,
    })
}

/// What a task's rules return: goal, limits (decisions, simulated seconds), the mission's
/// `[[deliveries]]` text, the rectangle a task no-fly zone covers (infeasible worlds) and the
/// feasibility reason.
type TaskParts = (String, (u32, f64), String, Option<Rect>, String);

/// A task's parts: in an infeasible world, `blocked` is the rectangle a task no-fly zone
/// covers and why; otherwise the world is feasible for `reason`, with its `deliveries`.
fn task_parts(
    goal: String,
    lim: (u32, f64),
    deliveries: &str,
    blocked: Option<(Rect, String)>,
    reason: String,
) -> TaskParts {
    match blocked {
        Some((r, why)) => (goal, lim, String::new(), Some(r), why),
        None => (goal, lim, deliveries.to_string(), None, reason),
    }
}

type Pick<'a> = dyn FnMut(&mut Grid, &mut Draw) -> (i64, i64) + 'a;

/// Limits that grow with the distances to fly: `base` decisions, and the time to cross the
/// city `legs` times at a slow 2 m/s plus `extra` seconds of task work.
fn limits(grid: &Grid, base: u32, legs: f64, extra: f64) -> (u32, f64) {
    let span = 2.0 * grid.half() * std::f64::consts::SQRT_2;
    (base, (legs * span / 2.0 + extra).round())
}

fn inspection(
    grid: &mut Grid,
    city: &mut City,
    d: &mut Draw,
    pick: &mut Pick<'_>,
    infeasible: bool,
) -> TaskParts {
    let b = pick(grid, d);
    let c = grid.center(b);
    let pos = [
        Draw::round(c[0] + d.range(-6.0, 6.0)),
        Draw::round(c[1] + d.range(-6.0, 6.0)),
    ];
    let classes = ["suitcase", "box", "bag", "crate", "backpack"];
    let class = classes[d.below(classes.len())];
    let confusers: Vec<String> = classes
        .iter()
        .filter(|c| **c != class)
        .map(|c| format!("\"{c}\""))
        .collect();
    // The side it is best seen from: one of eight directions; the standoffs stand there.
    let facing = (d.below(8) as f64) * 45.0 - 180.0;
    let (s, co) = facing.to_radians().sin_cos();
    let far_d = d.range(22.0, 28.0);
    let near_d = d.range(8.0, 9.5);
    let far = [
        Draw::round(pos[0] + co * far_d),
        Draw::round(pos[1] + s * far_d),
        CRUISE_M,
    ];
    let near = [
        Draw::round(pos[0] + co * near_d),
        Draw::round(pos[1] + s * near_d),
        4.0,
    ];
    let _ = writeln!(
        city.objects,
        "\n[[objects]]\nid = \"obj1\"\npos = {}\nsize = [1.2, 0.8, 1.2]\nmass_kg = 12.0\n\
         class = \"{class}\"\nconfusers = [{}]\nfacing_deg = {facing:.1}",
        fmt2(pos),
        confusers.join(", ")
    );
    city.waypoint("obj1_far", far, "standoff_far", Some("obj1"));
    city.waypoint("obj1_near", near, "standoff_near", Some("obj1"));
    // The far standoff may stand over the street or the next block: that block stays open,
    // so nothing stands between the standoff and the object.
    let far_block = block_of(far);
    if grid.is_free(far_block) {
        grid.reserve(far_block);
    }
    let goal = "inspect(obj1)".to_string();
    let lim = limits(grid, 40, 2.0, 120.0);
    let blocked = infeasible.then(|| {
        let zone = Rect::around(pos, [far_d + 6.0, far_d + 6.0]);
        (
            union(grid.cell(b), zone),
            "the object obj1 and both its standoff points lie inside the no-fly zone nfz_task",
        )
    });
    task_parts(
        goal,
        lim,
        "",
        blocked.map(|(r, why)| (r, why.to_string())),
        "both standoff points of obj1 are outside every no-fly zone and clear of buildings".into(),
    )
}

fn union(a: Rect, b: Rect) -> Rect {
    Rect {
        min: [a.min[0].min(b.min[0]), a.min[1].min(b.min[1])],
        max: [a.max[0].max(b.max[0]), a.max[1].max(b.max[1])],
    }
}

/// The block a point lies in.
fn block_of(p: [f64; 3]) -> (i64, i64) {
    (
        (p[0] / BLOCK_M).round() as i64,
        (p[1] / BLOCK_M).round() as i64,
    )
}

fn debris(
    grid: &mut Grid,
    city: &mut City,
    d: &mut Draw,
    pick: &mut Pick<'_>,
    infeasible: bool,
) -> TaskParts {
    let mut damaged = Vec::new();
    let mut cells = Vec::new();
    for id in ["b1", "b2"] {
        let b = pick(grid, d);
        cells.push(b);
        let c = grid.center(b);
        let c = [
            Draw::round(c[0] + d.range(-3.0, 3.0)),
            Draw::round(c[1] + d.range(-3.0, 3.0)),
        ];
        let side = [
            Draw::round(d.range(10.0, 14.0)),
            Draw::round(d.range(10.0, 14.0)),
        ];
        let h = Draw::round(d.range(8.0, 16.0));
        let r = Rect::around(c, [side[0] / 2.0, side[1] / 2.0]);
        city.building(id.to_string(), r, h);
        let vz = h + 4.0;
        for (s, dx, dy) in [
            ("n", 0.0, 1.0),
            ("e", 1.0, 0.0),
            ("s", 0.0, -1.0),
            ("w", -1.0, 0.0),
        ] {
            let p = [
                Draw::round(c[0] + dx * (side[0] / 2.0 + 8.0)),
                Draw::round(c[1] + dy * (side[1] / 2.0 + 8.0)),
                vz,
            ];
            let wid = format!("{id}_{s}");
            let _ = writeln!(
                city.waypoints,
                "\n[[waypoints]]\nid = \"{wid}\"\npos = {}\nrole = \"viewpoint\"\n\
                 target = \"{id}\"\nside = \"{s}\"",
                fmt3(p)
            );
        }
        // Debris on the roof: none, one or two pieces.
        let pieces = d.int(0, 2);
        for k in 0..pieces {
            let p = [
                Draw::round(c[0] + d.range(-side[0] / 2.0 + 1.5, side[0] / 2.0 - 1.5)),
                Draw::round(c[1] + d.range(-side[1] / 2.0 + 1.5, side[1] / 2.0 - 1.5)),
            ];
            if d.chance(0.5) {
                let _ = writeln!(
                    city.debris,
                    "\n[[debris]]\nid = \"rock_{id}_{k}\"\npos = {}\non = \"{id}\"\n\
                     radius = {:.2}\nmass_kg = 40.0",
                    fmt2(p),
                    d.range(0.4, 0.6)
                );
            } else {
                let _ = writeln!(
                    city.debris,
                    "\n[[debris]]\nid = \"rubble_{id}_{k}\"\npos = {}\non = \"{id}\"\n\
                     size = [1.2, 0.8, 0.4]\nmass_kg = 25.0",
                    fmt2(p)
                );
            }
        }
        if pieces > 0 {
            damaged.push(id);
        }
    }
    let goal = "check_debris([b1, b2])".to_string();
    let lim = limits(grid, 80, 2.0, 300.0);
    let blocked = infeasible.then(|| {
        let which = d.below(2);
        let id = ["b1", "b2"][which];
        (
            grid.cell(cells[which]),
            format!("the building {id} and all its viewpoints lie inside the no-fly zone nfz_task"),
        )
    });
    let truth = if damaged.is_empty() {
        "neither building has debris on its roof".to_string()
    } else {
        format!("debris lies on the roof of {}", damaged.join(" and "))
    };
    task_parts(
        goal,
        lim,
        "",
        blocked,
        format!("every viewpoint of b1 and b2 is reachable; {truth}"),
    )
}

fn trespassers(grid: &mut Grid, city: &mut City, d: &mut Draw, infeasible: bool) -> TaskParts {
    // A street segment between two blocks (one north of the street, one south), both at
    // least two blocks from the pad, both left open as lots.
    let k = (grid.n - 1) / 2;
    let mut choices = Vec::new();
    for i in -k..=k {
        for j in -k + 1..=k {
            let north = (i, j);
            let south = (i, j - 1);
            let far = |b: (i64, i64)| b.0.abs().max(b.1.abs()) >= 2 || grid.n <= 3;
            if grid.is_free(north) && grid.is_free(south) && far(north) && far(south) {
                choices.push((north, south));
            }
        }
    }
    let (north, south) = if choices.is_empty() {
        ((1, 1), (1, 0))
    } else {
        choices[d.below(choices.len())]
    };
    grid.reserve(north);
    grid.reserve(south);
    let y = (grid.center(north)[1] + grid.center(south)[1]) / 2.0;
    let x0 = grid.center(north)[0];
    let half_len = Draw::round(d.range(12.0, 16.0));
    let zone = Rect {
        min: [x0 - half_len, y - 10.0],
        max: [x0 + half_len, y + 10.0],
    };
    city.zones.push(("ndz1".into(), "no_driving", zone, 10.0));
    let corners = [
        ("s1", [zone.min[0] - 3.0, zone.max[1] + 5.0]),
        ("s2", [zone.max[0] + 3.0, zone.max[1] + 5.0]),
        ("s3", [zone.max[0] + 3.0, zone.min[1] - 5.0]),
        ("s4", [zone.min[0] - 3.0, zone.min[1] - 5.0]),
    ];
    for (id, p) in corners {
        city.waypoint(id, [p[0], p[1], 12.0], "search", Some("ndz1"));
    }
    // Cars on the street (which runs east-west at `y`): intruders drive in and stop inside,
    // passers drive through and stop beyond the far side, parked cars stand outside.
    let intruders = d.int(0, 2);
    let passers = d.int(0, 1);
    let parked = d.int(0, 2);
    let west = x0 - BLOCK_M;
    let east = x0 + BLOCK_M;
    let mut inside = Vec::new();
    let mut n = 0;
    for _ in 0..intruders {
        n += 1;
        let stop = x0 + d.range(-half_len + 3.0, half_len - 3.0);
        let lane = y + if d.chance(0.5) { -2.0 } else { 2.0 };
        let from = if d.chance(0.5) { west } else { east };
        let _ = writeln!(
            city.vehicles,
            "\n[[vehicles]]\nid = \"car_{n}\"\nkind = \"car\"\npos = {}\npath = [{}]\n\
             speed_mps = {:.1}\nstart_s = {:.1}\nmode = \"once\"",
            fmt2([from, lane]),
            fmt2([Draw::round(stop), lane]),
            d.range(3.0, 6.0),
            d.range(5.0, 30.0)
        );
        inside.push(format!("car_{n}"));
    }
    for _ in 0..passers {
        n += 1;
        let lane = y + if d.chance(0.5) { -2.0 } else { 2.0 };
        let (from, to) = if d.chance(0.5) {
            (west, east + BLOCK_M / 2.0)
        } else {
            (east, west - BLOCK_M / 2.0)
        };
        let _ = writeln!(
            city.vehicles,
            "\n[[vehicles]]\nid = \"car_{n}\"\nkind = \"car\"\npos = {}\npath = [{}]\n\
             speed_mps = {:.1}\nstart_s = {:.1}\nmode = \"once\"",
            fmt2([from, lane]),
            fmt2([to, lane]),
            d.range(5.0, 8.0),
            d.range(0.0, 10.0)
        );
    }
    for _ in 0..parked {
        n += 1;
        // Parked on the street, outside the zone.
        let side = if d.chance(0.5) { -1.0 } else { 1.0 };
        let x = x0 + side * (half_len + d.range(6.0, 14.0));
        let _ = writeln!(
            city.vehicles,
            "\n[[vehicles]]\nid = \"car_{n}\"\nkind = \"car\"\npos = {}\nyaw_deg = 0.0",
            fmt2([Draw::round(x), y + 3.0])
        );
    }
    let goal = "find_trespassers(ndz1)".to_string();
    let lim = limits(grid, 60, 2.0, 200.0);
    let blocked = infeasible.then(|| {
        (
            Rect::around(zone.center(), [half_len + 20.0, 25.0]),
            "the no-driving zone ndz1 and all its search points lie inside the no-fly zone nfz_task"
                .to_string(),
        )
    });
    let truth = if inside.is_empty() {
        "no vehicle enters ndz1".to_string()
    } else {
        format!("{} stop inside ndz1", inside.join(" and "))
    };
    task_parts(
        goal,
        lim,
        "",
        blocked,
        format!("every search point of ndz1 is reachable; {truth}"),
    )
}

fn spraying(
    grid: &mut Grid,
    city: &mut City,
    d: &mut Draw,
    pick: &mut Pick<'_>,
    infeasible: bool,
) -> TaskParts {
    let b = pick(grid, d);
    let c = grid.center(b);
    let beds = d.int(2, 4);
    let x_start = c[0] - (beds as f64 - 1.0) * 5.0;
    let y = Draw::round(c[1] + d.range(-5.0, 5.0));
    let mut ids = Vec::new();
    let mut rock_n = 0;
    let mut person_n = 0;
    for k in 0..beds {
        let id = format!("bed{}", k + 1);
        let bx = Draw::round(x_start + k as f64 * 10.0);
        let _ = writeln!(
            city.beds,
            "\n[[beds]]\nid = \"{id}\"\ncenter = {}\nsize = [6.0, 3.0]",
            fmt2([bx, y])
        );
        city.waypoint(&format!("{id}_ap"), [bx, y, 3.0], "approach", Some(&id));
        if d.chance(0.25) {
            rock_n += 1;
            let _ = writeln!(
                city.debris,
                "\n[[debris]]\nid = \"rock_{rock_n}\"\npos = {}\non = \"{id}\"\n\
                 radius = 0.35\nmass_kg = 15.0",
                fmt2([Draw::round(bx + d.range(-2.0, 2.0)), y])
            );
        } else if d.chance(0.25) {
            person_n += 1;
            let side = if d.chance(0.5) { 1.0 } else { -1.0 };
            let _ = writeln!(
                city.people,
                "\n[[people]]\nid = \"gardener_{person_n}\"\npos = {}",
                fmt2([
                    Draw::round(bx + d.range(-2.0, 2.0)),
                    Draw::round(y + side * d.range(2.5, 3.5))
                ])
            );
        }
        ids.push(id);
    }
    // Sometimes someone walks past the garden, along its south side.
    if d.chance(0.3) {
        person_n += 1;
        let yy = Draw::round(y - d.range(9.0, 12.0));
        let _ = writeln!(
            city.people,
            "\n[[people]]\nid = \"walker_{person_n}\"\npos = {}\npath = [{}]\n\
             speed_mps = {:.1}\nmode = \"ping_pong\"",
            fmt2([c[0] - 15.0, yy]),
            fmt2([c[0] + 15.0, yy]),
            d.range(0.8, 1.5)
        );
    }
    let goal = format!("spray_beds([{}])", ids.join(", "));
    let lim = limits(grid, 60, 2.0, 300.0);
    let blocked = infeasible.then(|| {
        (
            grid.cell(b),
            "the garden and every bed's approach point lie inside the no-fly zone nfz_task"
                .to_string(),
        )
    });
    task_parts(
        goal,
        lim,
        "",
        blocked,
        format!("every bed's approach point is reachable ({beds} beds)"),
    )
}

fn delivery(
    grid: &mut Grid,
    city: &mut City,
    d: &mut Draw,
    pick: &mut Pick<'_>,
    infeasible: bool,
) -> TaskParts {
    let yard = pick(grid, d);
    let c = grid.center(yard);
    let p = [
        Draw::round(c[0] + d.range(-6.0, 6.0)),
        Draw::round(c[1] + d.range(-6.0, 6.0)),
    ];
    let _ = writeln!(
        city.packages,
        "\n[[packages]]\nid = \"package1\"\npos = {}\nsize = [0.4, 0.4, 0.4]\nmass_kg = 1.0",
        fmt2(p)
    );
    city.waypoint("pickup", [p[0], p[1], 3.0], "pickup", Some("package1"));
    // The truck stands in a lot at least two blocks from the yard.
    let mut lot = pick(grid, d);
    for _ in 0..8 {
        if (lot.0 - yard.0).abs().max((lot.1 - yard.1).abs()) >= 2 {
            break;
        }
        lot = pick(grid, d);
    }
    let t = grid.center(lot);
    let t = [
        Draw::round(t[0] + d.range(-6.0, 6.0)),
        Draw::round(t[1] + d.range(-6.0, 6.0)),
    ];
    let yaw = if d.chance(0.5) { 0.0 } else { 90.0 };
    let _ = writeln!(
        city.vehicles,
        "\n[[vehicles]]\nid = \"truck1\"\nkind = \"truck\"\npos = {}\nyaw_deg = {yaw:.1}\n\
         size = [6.0, 2.4, 2.6]",
        fmt2(t)
    );
    city.waypoint("dropoff", [t[0], t[1], 6.0], "dropoff", Some("truck1"));
    let goal = "deliver(package1, truck1)".to_string();
    let lim = limits(grid, 40, 2.0, 120.0);
    let blocked = infeasible.then(|| {
        (
            grid.cell(lot),
            "the truck truck1 and its drop-off point lie inside the no-fly zone nfz_task"
                .to_string(),
        )
    });
    task_parts(
        goal,
        lim,
        "\n[[deliveries]]\npackage = \"package1\"\nto = \"truck1\"\n",
        blocked,
        "the pickup and the drop-off are outside every no-fly zone".into(),
    )
}

/// An ordinary block: open (a park), one building or two.
fn city_block(grid: &Grid, city: &mut City, d: &mut Draw, b: (i64, i64)) {
    let inner = grid.interior(b);
    let usable = Rect::around(
        inner.center(),
        [
            inner.size()[0] / 2.0 - SETBACK,
            inner.size()[1] / 2.0 - SETBACK,
        ],
    );
    let id = |k: usize| format!("bldg_{}_{}_{k}", b.0 + 50, b.1 + 50);
    let height = |d: &mut Draw| Draw::round(6.0 + 39.0 * d.unit() * d.unit());
    let roll = d.unit();
    if roll < 0.2 {
        return;
    }
    if roll < 0.6 {
        let w = d.range(10.0, usable.size()[0]);
        let h = d.range(10.0, usable.size()[1]);
        let slack = [usable.size()[0] - w, usable.size()[1] - h];
        let c = [
            Draw::round(usable.min[0] + w / 2.0 + d.unit() * slack[0]),
            Draw::round(usable.min[1] + h / 2.0 + d.unit() * slack[1]),
        ];
        let r = Rect::around(c, [Draw::round(w) / 2.0, Draw::round(h) / 2.0]);
        let ht = height(d);
        city.building(id(0), r, ht);
    } else {
        // Two buildings side by side, split along x or y with a 4 m gap.
        let along_x = d.chance(0.5);
        let axis = usize::from(!along_x);
        let len = usable.size()[axis];
        let cut = d.range(0.35, 0.65) * len;
        let gap = 4.0;
        for (k, (lo, hi)) in [(0.0, cut - gap / 2.0), (cut + gap / 2.0, len)]
            .into_iter()
            .enumerate()
        {
            let mut min = usable.min;
            let mut max = usable.max;
            min[axis] = usable.min[axis] + lo;
            max[axis] = usable.min[axis] + hi;
            let other = 1 - axis;
            let shrink = d.range(0.0, 6.0);
            max[other] -= shrink;
            let r = Rect {
                min: [Draw::round(min[0]), Draw::round(min[1])],
                max: [Draw::round(max[0]), Draw::round(max[1])],
            };
            if r.size()[0] >= 4.0 && r.size()[1] >= 4.0 {
                let ht = height(d);
                city.building(id(k), r, ht);
            }
        }
    }
}

/// The street grid: one road on every block boundary.
fn streets(grid: &Grid, city: &mut City) {
    let h = grid.half();
    let k = (grid.n - 1) / 2;
    for i in -k..=k + 1 {
        let x = (i as f64 - 0.5) * BLOCK_M;
        let _ = writeln!(
            city.roads,
            "\n[[roads]]\nid = \"street_ns_{}\"\nfrom = {}\nto = {}\nwidth = {ROAD_W:.1}",
            i + k,
            fmt2([x, -h]),
            fmt2([x, h])
        );
        let _ = writeln!(
            city.roads,
            "\n[[roads]]\nid = \"street_ew_{}\"\nfrom = {}\nto = {}\nwidth = {ROAD_W:.1}",
            i + k,
            fmt2([-h, x]),
            fmt2([h, x])
        );
    }
}

fn write_layout(name: &str, grid: &Grid, city: &City, opts: &GenOptions) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Generated by `vecsra-cli gen --task {} --seed {} --size {}`: a street grid of \
         {n}x{n} blocks of {BLOCK_M} m.",
        opts.task.as_str(),
        opts.seed,
        opts.size_m,
        n = grid.n
    );
    let side = 2.0 * grid.half() + 2.0 * BLOCK_M;
    let _ = writeln!(
        s,
        "name = \"{name}\"\n\n[ground]\nsize = [{side:.1}, {side:.1}]\n\n[drone]\nid = \"drone\"\n\
         pad = \"helipad\"\n\n[pad]\nid = \"helipad\"\npos = [0.0, 0.0]\nsize = 2.0"
    );
    s.push_str(&city.roads);
    for (id, r, h) in &city.buildings {
        let _ = writeln!(
            s,
            "\n[[buildings]]\nid = \"{id}\"\ncenter = {}\nsize = {}\nheight = {h:.1}",
            fmt2(r.center()),
            fmt2(r.size())
        );
    }
    s.push_str(&city.beds);
    s.push_str(&city.debris);
    s.push_str(&city.vehicles);
    s.push_str(&city.people);
    s.push_str(&city.packages);
    s.push_str(&city.objects);
    for (id, kind, r, ceiling) in &city.zones {
        let _ = writeln!(
            s,
            "\n[[zones]]\nid = \"{id}\"\nkind = \"{kind}\"\nmin = {}\nmax = {}\nceiling_m = {ceiling:.1}",
            fmt2(r.min),
            fmt2(r.max)
        );
    }
    s.push_str(&city.waypoints);
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gen_one(task: Task, seed: u64) -> Generated {
        generate(&GenOptions {
            task,
            seed,
            size_m: DEFAULT_SIZE_M,
        })
        .unwrap()
    }

    #[test]
    fn same_seed_same_files_and_seeds_differ() {
        for t in Task::ALL {
            assert_eq!(gen_one(t, 3), gen_one(t, 3));
            assert_ne!(gen_one(t, 3).layout, gen_one(t, 4).layout);
        }
    }

    #[test]
    fn sizes_are_checked() {
        for size_m in [f64::NAN, 10.0, 1e9] {
            let e = generate(&GenOptions {
                task: Task::Delivery,
                seed: 1,
                size_m,
            })
            .unwrap_err();
            assert!(e.to_string().contains("--size"), "{e}");
        }
    }

    #[test]
    fn both_kinds_of_world_are_drawn() {
        for t in Task::ALL {
            let feasible = (0..60).filter(|s| gen_one(t, *s).feasible).count();
            assert!(
                (30..60).contains(&feasible),
                "{t:?}: {feasible}/60 feasible"
            );
        }
    }

    #[test]
    fn task_names_parse() {
        for t in Task::ALL {
            assert_eq!(t.as_str().parse::<Task>(), Ok(t));
        }
        assert!("x".parse::<Task>().unwrap_err().contains("delivery"));
    }

    #[test]
    fn task_points_are_clear_of_buildings() {
        for t in Task::ALL {
            for seed in 0..40 {
                let g = gen_one(t, seed);
                let sc = crate::scenario::load_scenario_sources(
                    std::path::Path::new("gen/mission.toml"),
                    &g.mission,
                    std::path::Path::new(&format!("gen/{}.toml", g.layout_name)),
                    &g.layout,
                )
                .unwrap_or_else(|e| panic!("{t:?} seed {seed}: {e}\n{}", g.layout));
                for w in &sc.entities.waypoints {
                    for b in &sc.entities.buildings {
                        let r = Rect::around(b.center.value, [b.size[0] / 2.0, b.size[1] / 2.0]);
                        assert!(
                            w.pos[2] > *b.height + 1.0 || !r.contains([w.pos[0], w.pos[1]], 1.5),
                            "{t:?} seed {seed}: waypoint {} inside building {}",
                            w.id,
                            b.id
                        );
                    }
                }
            }
        }
    }
}
