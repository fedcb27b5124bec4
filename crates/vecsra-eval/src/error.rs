//! The one error type of `vecsra-eval` (docs/style.md habit 6): bad input files are
//! [`EvalError::Input`] with their `file:line:column: field ...` message; failures of the
//! core, the simulator or the file system keep their source under a context line.

/// Everything that can go wrong in an evaluation or a recording.
#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    /// A bad ablation file, flag value or recording (the message names file, line and field).
    #[error("{0}")]
    Input(String),
    /// A failure below, with what was being done.
    #[error("{context}: {source}")]
    Failed {
        /// What was being done.
        context: String,
        /// The cause.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync + 'static>,
    },
    /// A failure of the core (engine, knowledge base, ...).
    #[error(transparent)]
    Core(#[from] vecsra_core::CoreError),
    /// Writing a report failed.
    #[error(transparent)]
    Io(#[from] std::io::Error),
    /// A report could not be serialized.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
}

/// The result type of this crate.
pub type Result<T> = std::result::Result<T, EvalError>;

/// `.context(..)` and `.with_context(..)` for any error: wraps it in [`EvalError::Failed`].
pub trait Context<T> {
    /// Wraps the error under `context`.
    fn context(self, context: impl Into<String>) -> Result<T>;
    /// Wraps the error under the context `f` makes (only on error).
    fn with_context<F: FnOnce() -> String>(self, f: F) -> Result<T>;
}

impl<T, E: std::error::Error + Send + Sync + 'static> Context<T> for std::result::Result<T, E> {
    fn context(self, context: impl Into<String>) -> Result<T> {
        self.map_err(|e| EvalError::Failed {
            context: context.into(),
            source: Box::new(e),
        })
    }

    fn with_context<F: FnOnce() -> String>(self, f: F) -> Result<T> {
        self.map_err(|e| EvalError::Failed {
            context: f(),
            source: Box::new(e),
        })
    }
}

/// `return Err(EvalError::Input(format!(..)))`.
macro_rules! bail {
    ($($arg:tt)*) => {
        return Err($crate::error::EvalError::Input(format!($($arg)*)))
    };
}
pub(crate) use bail;
