//! The reader: lexer, operator-precedence parser and owned terms (docs/scasp-engine.md §1.1, §1.2).

pub mod ast;
pub mod fastfact;
pub mod lexer;
pub mod ops;
pub mod parser;

pub use ast::{Number, ReadClause, SrcPos, Term, VarId};
pub use parser::{read_clauses, read_term};
