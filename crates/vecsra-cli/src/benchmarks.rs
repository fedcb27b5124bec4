//! `vecsra-cli benchmarks [--out docs/benchmarks.md]`: the flags, then
//! [`vecsra_eval::benchmarks::figures`] with a progress bar, and the file written.

use std::path::PathBuf;

use anyhow::Context as _;
use vecsra_core::differential::EngineSpec;
use vecsra_core::reasoner::pipe::EngineCommand;
use vecsra_eval::benchmarks::{FigureOptions, Progress, figures};

/// `benchmarks` flags.
#[derive(Debug, clap::Args)]
pub struct BenchmarksArgs {
    /// The file to write (`-` for stdout)
    #[arg(long, default_value = "docs/benchmarks.md", value_name = "FILE")]
    pub out: PathBuf,
    /// Seeds per task of the side-by-side task table
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub runs: u32,
    /// Passes over the recorded decisions per row of the latency table
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub passes: usize,
    /// Seeds per task of the sweep section (`1..N`; 0 leaves the section out)
    #[arg(long, default_value_t = 100, value_name = "N")]
    pub sweep_seeds: u64,
    /// Procedural worlds per task of the sweep section (default: as many as `--sweep-seeds`)
    #[arg(long, value_name = "N")]
    pub procedural_seeds: Option<u64>,
    /// Parallel runs of the sweep section (default: one per core)
    #[arg(long, value_name = "N")]
    pub sweep_jobs: Option<usize>,
    /// Leave out the figures that need the reference s(CASP)
    #[arg(long)]
    pub skip_reference: bool,
    #[command(flatten)]
    pub swipl: crate::cli::SwiplArgs,
}

/// The terminal's bar for [`figures`] (hidden when stderr is not a terminal).
#[derive(Default)]
struct Bar(Option<indicatif::ProgressBar>);

impl Progress for Bar {
    fn begin(&mut self, len: u64, what: &str) {
        self.0 = Some(vecsra_eval::progress::bar(len, what));
    }
    fn at(&mut self, pos: u64) {
        if let Some(b) = &self.0 {
            b.set_position(pos);
        }
    }
    fn note(&mut self, what: &str) {
        if let Some(b) = &self.0 {
            b.set_message(what.to_string());
            b.tick();
        }
    }
    fn end(&mut self) {
        if let Some(b) = self.0.take() {
            b.finish_and_clear();
        }
    }
}

/// Runs every section and writes the file; exit 0, or 1 when the engines disagree on a
/// decision or a mission fails (the file is written all the same).
///
/// # Errors
/// Bad flags, a missing reference (unless skipped), engine or scenario failures, an
/// unwritable output.
pub fn benchmarks_command(args: BenchmarksArgs) -> anyhow::Result<u8> {
    let bundled = EngineSpec {
        label: "bundled".into(),
        command: EngineCommand::cli_binary(
            std::env::current_exe().context("cannot find this program's own path")?,
        ),
    };
    let reference = if args.skip_reference {
        None
    } else {
        Some(EngineSpec {
            label: "swipl".into(),
            command: args.swipl.command().context(
                "the reference s(CASP) is needed for section 1 (or give --skip-reference)",
            )?,
        })
    };
    let opts = FigureOptions {
        bundled,
        reference,
        runs: args.runs,
        passes: args.passes,
        sweep_seeds: args.sweep_seeds,
        procedural_seeds: args.procedural_seeds,
        sweep_jobs: args.sweep_jobs,
        profile: if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        },
    };
    let (mut doc, ok) = figures(&opts, &mut Bar::default())?;
    // the engine's own section (`cargo run --release -p vecsra-scasp --example
    // bench_engine`) is written by that command; keep it
    if let Ok(old) = std::fs::read_to_string(&args.out)
        && let Some(section) = engine_section(&old)
    {
        doc = format!("{}\n\n{section}\n", doc.trim_end_matches('\n'));
    }
    if args.out.as_os_str() == "-" {
        print!("{doc}");
    } else {
        if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        std::fs::write(&args.out, &doc)
            .with_context(|| format!("writing {}", args.out.display()))?;
        eprintln!("wrote {}", args.out.display());
    }
    Ok(if ok { 0 } else { 1 })
}

/// The section between `<!-- engine-bench:begin -->` and `<!-- engine-bench:end -->`
/// (markers included), when `doc` has one.
fn engine_section(doc: &str) -> Option<&str> {
    const BEGIN: &str = "<!-- engine-bench:begin -->";
    const END: &str = "<!-- engine-bench:end -->";
    let b = doc.find(BEGIN)?;
    let e = doc[b..].find(END)? + b + END.len();
    Some(&doc[b..e])
}

#[cfg(test)]
mod tests {
    use super::engine_section;

    #[test]
    fn the_engine_section_is_found_with_its_markers() {
        let doc =
            "# B\n\n## 3\nx\n<!-- engine-bench:begin -->\n## 4\n| a |\n<!-- engine-bench:end -->\n";
        assert_eq!(
            engine_section(doc),
            Some("<!-- engine-bench:begin -->\n## 4\n| a |\n<!-- engine-bench:end -->")
        );
        assert_eq!(engine_section("# B\n"), None);
        assert_eq!(
            engine_section("<!-- engine-bench:end --><!-- engine-bench:begin -->"),
            None
        );
    }
}
