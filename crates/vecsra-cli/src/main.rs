//! The `vecsra-cli` binary: the vecsra command line.
//!
//! Owns flags, progress output, summaries, the MCAP file and exit codes. Must not hold logic that
//! a library user would also need: that lives in `vecsra-core` and `vecsra-sim`.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Explainable UAV autonomy with s(CASP): run missions in a simulated city.
#[derive(Debug, Parser)]
#[command(name = "vecsra-cli", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Fly a mission: every action is chosen by s(CASP) reasoning and explained
    Run {
        /// A bundled scenario name (e.g. `delivery`) or a path to a scenario TOML file
        #[arg(long)]
        scenario: String,
    },
}

/// Exit code for bad input (flags, files).
const EXIT_BAD_INPUT: u8 = 2;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Run { scenario } => anyhow::bail!(
            "cannot run scenario `{scenario}`: missions are not available yet in this build \
             (the agent, the simulator and the engine are still being built)"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::CommandFactory;

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
