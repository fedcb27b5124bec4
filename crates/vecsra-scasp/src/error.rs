//! Errors and diagnostics of the reader and compiler (docs/scasp-engine.md §1.7, §5.5).
//!
//! [`Diagnostic`] is one message with a severity, a kind, an optional source position and
//! the text; its `Display` is the oracle's message shape without the `ERROR: `/`Warning: `
//! prefix (the CLI adds it, see [`Diagnostic::render`]). [`Error`] is the crate's error enum
//! for library calls that fail as a whole.

use crate::syntax::ast::SrcPos;
use std::fmt;

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// A warning: loading continues and the exit status is not affected.
    Warning,
    /// An error: loading may continue, but the program is not solved (exit status 1).
    Error,
}

/// What a diagnostic is about (machine-readable, used by the server protocol, docs/scasp-engine.md §5.6).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum DiagKind {
    /// A syntax error (`file:line:col: Syntax error: message`).
    Syntax,
    /// An unknown directive (`sCASP: invalid directive foo`).
    InvalidDirective,
    /// A predicate that is called but never defined (``scasp_predicate `p/1' does not exist``).
    UndefinedPredicate {
        /// The predicate indicator as printed, e.g. `p/1` or `(==)/2`.
        pred: String,
    },
    /// A construct the engine rejects at compile time (`;`, `->`, `write/1`, `not X = 3`, ...).
    Unsupported,
    /// A query goal that is neither defined nor builtin.
    ExistenceError {
        /// The predicate indicator as printed.
        pred: String,
    },
    /// The program has no query and none was given.
    NoQuery,
    /// An include file or input file that cannot be read.
    Io,
}

/// One diagnostic message.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Diagnostic {
    /// Warning or error.
    pub severity: Severity,
    /// What it is about.
    pub kind: DiagKind,
    /// Where, when known.
    pub pos: Option<SrcPos>,
    /// The message text (for syntax errors: the part after `Syntax error: `).
    pub message: String,
}

impl Diagnostic {
    /// A syntax error at `pos`.
    pub fn syntax(pos: SrcPos, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            kind: DiagKind::Syntax,
            pos: Some(pos),
            message: message.into(),
        }
    }
    /// An error of `kind`.
    pub fn error(kind: DiagKind, pos: Option<SrcPos>, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            kind,
            pos,
            message: message.into(),
        }
    }
    /// A warning of `kind`.
    pub fn warning(kind: DiagKind, pos: Option<SrcPos>, message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            kind,
            pos,
            message: message.into(),
        }
    }
    /// True for errors.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
    /// The full line as the CLI prints it on stderr, e.g.
    /// `ERROR: f.pl:4:8: Syntax error: Operator expected` or
    /// ``Warning: scasp_predicate `p/1' does not exist``.
    pub fn render(&self) -> String {
        let prefix = match self.severity {
            Severity::Warning => "Warning: ",
            Severity::Error => "ERROR: ",
        };
        format!("{prefix}{self}")
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.kind, &self.pos) {
            (DiagKind::Syntax, Some(p)) => write!(f, "{p}: Syntax error: {}", self.message),
            (DiagKind::Unsupported | DiagKind::Io, Some(p)) => write!(f, "{p}: {}", self.message),
            _ => write!(f, "{}", self.message),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    #[test]
    fn syntax_error_shape() {
        let d = Diagnostic::syntax(
            SrcPos {
                file: Arc::from("40_syntax_error.pl"),
                line: 4,
                col: 8,
                offset: 0,
            },
            "Operator expected",
        );
        assert_eq!(
            d.render(),
            "ERROR: 40_syntax_error.pl:4:8: Syntax error: Operator expected"
        );
    }
}
