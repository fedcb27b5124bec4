//! The one error type of `vecsra-sim`.

use std::path::PathBuf;

/// Everything that can go wrong loading a scenario or building its world.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// A scenario or layout file could not be read.
    #[error("{}: cannot read the file: {source}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// A scenario, layout or ablation file is missing or unreadable (a directory, a device,
    /// too large, not UTF-8).
    #[error("{}: {problem}", file.display())]
    File {
        /// The file.
        file: PathBuf,
        /// What is wrong (shown in the message, so not also a `source`).
        problem: vecsra_env::textfile::TextFileError,
    },
    /// A scenario or layout file is malformed or inconsistent.
    #[error("{}:{line}:{column}: field `{field}`: {message}", file.display())]
    Input {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The field at fault (dotted path, e.g. `buildings.height`).
        field: String,
        /// What is wrong and what to do.
        message: String,
    },
    /// A procedural world could not be generated (bad generator options).
    #[error("gen: {0}")]
    Generate(String),
    /// No valid world could be drawn from a seed (`Scenario::draw`).
    #[error("scenario `{scenario}`, seed {seed}: cannot draw the world: {message}")]
    Draw {
        /// The scenario.
        scenario: String,
        /// The seed.
        seed: u64,
        /// Why.
        message: String,
    },
    /// No bundled scenario has this name and no file has this path.
    #[error(
        "unknown scenario `{name}`: not a file and not one of the bundled scenarios ({available})"
    )]
    UnknownScenario {
        /// The name asked for.
        name: String,
        /// The bundled names, comma separated.
        available: String,
    },
}
