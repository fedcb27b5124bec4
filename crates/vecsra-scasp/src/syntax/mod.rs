//! The reader: lexer, operator-precedence parser and owned terms (docs/scasp-engine.md §1.1, §1.2).

internal_mods!(ast, fastfact, lexer, ops, parser);

pub use crate::error::Diagnostic;
pub use crate::output::write::{arg_to_string, atom_text, quote};
pub use ast::{Number, ReadClause, SrcPos, Term, VarId};
pub use ops::OpTable;
pub use parser::{read_clauses, read_term};
