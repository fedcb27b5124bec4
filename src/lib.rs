//! The `vecsra` root package: it holds no code of its own. It exists so that the end-to-end
//! tests in `tests/` (which run the built `vecsra-cli` on scenarios) live at the workspace root.
//!
//! Must not: contain logic. Everything lives in the crates under `crates/`.
