//! The reader: lexer, operator-precedence parser and owned terms (scasp-engine.md §1.1, §1.2).

pub mod ast;
