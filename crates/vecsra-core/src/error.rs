//! The one error type of `vecsra-core` (docs/style.md habit 6).
//!
//! User-input variants carry the file, line and column at fault; engine variants carry what a
//! user needs to diagnose a dead or misbehaving engine (its exit status and the tail of its
//! stderr). Timeouts of a single query are not errors: they are an answer status
//! ([`crate::reasoner::QueryStatus::Timeout`]). A query that does not come back at all within
//! the client's grace period is an error ([`CoreError::EngineTimeout`]), because the child
//! must then be restarted.

use std::path::PathBuf;

/// Everything that can go wrong in the agent core.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CoreError {
    /// A knowledge-base file or directory could not be read.
    #[error("{}: cannot read the knowledge base: {source}", path.display())]
    KbIo {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// A knowledge-base directory or file is unusable: missing, not a directory, a directory
    /// or device where a file should be, too large, or not UTF-8.
    #[error("{}: {message}", path.display())]
    KbPath {
        /// The directory or file.
        path: PathBuf,
        /// What is wrong and what to do.
        message: String,
    },
    /// A knowledge-base file has a syntax error.
    #[error("{file}:{line}:{column}: syntax error: {message}")]
    KbSyntax {
        /// The file as given.
        file: String,
        /// 1-based line.
        line: u32,
        /// 1-based column (characters).
        column: u32,
        /// The reader's message.
        message: String,
        /// How many further syntax errors the knowledge base has.
        more: usize,
    },
    /// An `#include` of a knowledge-base file cannot be followed (missing, not a regular
    /// UTF-8 file, too large, a cycle, too deep).
    #[error("{file}:{line}:{column}: {message}")]
    KbInclude {
        /// The including file, as named in diagnostics.
        file: String,
        /// 1-based line of the directive.
        line: u32,
        /// 1-based column of the directive.
        column: u32,
        /// What is wrong.
        message: String,
    },
    /// A knowledge-base clause defines a predicate the agent writes as facts each decision
    /// (`facts::dynamic_predicates`).
    #[error("{file}:{line}:{column}: {message}")]
    KbReserved {
        /// The file, as named in diagnostics.
        file: String,
        /// 1-based line of the clause.
        line: u32,
        /// 1-based column of the clause.
        column: u32,
        /// What is wrong and what to do.
        message: String,
    },
    /// The knowledge base is readable but unusable (no `.pl` file, no `choose_action/3`).
    #[error("knowledge base {}: {message}", dir.display())]
    KbInvalid {
        /// The knowledge-base directory.
        dir: PathBuf,
        /// What is wrong and what to do.
        message: String,
    },
    /// A `--dump-programs` folder or one of its decision files is unusable for a replay.
    #[error("{}: {message}", path.display())]
    DumpInvalid {
        /// The folder or file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The requested engine is not installed or not found (e.g. `--engine swipl`).
    #[error("{message}")]
    EngineUnavailable {
        /// What is missing and how to provide it.
        message: String,
    },
    /// The engine program could not be started.
    #[error("cannot start the engine `{program}`: {source}")]
    EngineSpawn {
        /// The program path.
        program: String,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// The engine process died (pipe closed, or it exited).
    #[error("the engine died ({status}) during `{during}`; its stderr ended with: {stderr_tail}")]
    EngineDied {
        /// The exit status as text (`exit status: 3`, `signal: 9`, `unknown`).
        status: String,
        /// The request that was in flight (`load`, `facts`, `query`).
        during: String,
        /// The last lines the engine wrote on stderr (may be empty).
        stderr_tail: String,
    },
    /// The engine did not answer a request within the client's deadline.
    #[error("the engine did not answer `{during}` within {ms} ms")]
    EngineTimeout {
        /// The request in flight.
        during: String,
        /// The deadline, milliseconds.
        ms: u64,
    },
    /// The engine answered with something that is not the protocol.
    #[error("engine protocol error during `{during}`: {message}")]
    Protocol {
        /// The request in flight.
        during: String,
        /// What was wrong.
        message: String,
    },
    /// The engine's reply broke a bound or is not a protocol line (too long, too deep, not
    /// UTF-8, not JSON; docs/reliability.md §2): an engine failure.
    #[error("the engine sent a bad reply to `{during}`: {fault}")]
    BadReply {
        /// The request in flight.
        during: String,
        /// What was wrong with the reply.
        fault: crate::reasoner::reply::ReplyFault,
    },
    /// The engine answered a request with an error.
    #[error("the engine rejected `{during}`: {kind}: {message}")]
    EngineRequest {
        /// The request.
        during: String,
        /// The engine's error kind (e.g. `existence_error`, `syntax_error`).
        kind: String,
        /// The engine's message (its diagnostics appended, one per line).
        message: String,
        /// The diagnostics of a refused `load` or `facts`, with their positions in the
        /// program sent ([`CoreError::KbRejected`] maps them back to the knowledge base).
        diagnostics: Vec<vecsra_proto::Diagnostic>,
    },
    /// The engine refused a program built from the knowledge base: each diagnostic at its
    /// knowledge-base file, line and column (bad input, like a syntax error).
    #[error("the engine refused the knowledge base:{}", .diagnostics.iter().map(|d| format!("\n  {d}")).collect::<String>())]
    KbRejected {
        /// What the engine said, placed in the knowledge base.
        diagnostics: Vec<KbDiagnostic>,
    },
    /// An in-process engine call failed.
    #[error("engine: {message}")]
    InProcess {
        /// The engine's error, rendered.
        message: String,
    },
    /// The chosen action could not be turned into a command.
    #[error("the knowledge base chose `{action}`, which is not a known action: {message}")]
    BadAction {
        /// The action term as text.
        action: String,
        /// Why it is not a command.
        message: String,
    },
    /// A file the agent writes (dumped programs, records) could not be written.
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
}

/// One engine diagnostic placed in the knowledge base.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KbDiagnostic {
    /// The knowledge-base file (as named in diagnostics, e.g. `kb/nav.pl`), or the program
    /// name when the position is outside every clause (or absent).
    pub file: String,
    /// Line in that file, from 1 (0: no position).
    pub line: usize,
    /// Column, from 1 (0: no position).
    pub column: usize,
    /// The engine's message.
    pub message: String,
}

impl std::fmt::Display for KbDiagnostic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.line == 0 {
            write!(f, "{}: {}", self.file, self.message)
        } else {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file, self.line, self.column, self.message
            )
        }
    }
}

impl CoreError {
    /// True when the error means the engine process is gone or hung and must be restarted.
    pub fn is_engine_failure(&self) -> bool {
        matches!(
            self,
            CoreError::EngineDied { .. }
                | CoreError::EngineTimeout { .. }
                | CoreError::Protocol { .. }
                | CoreError::BadReply { .. }
        )
    }
}
