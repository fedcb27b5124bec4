//! Tests that drive the engine's internal stages (compile options, the machine, the fact
//! versions, the reader's lexer) over whole corpora. They are unit tests of the crate, not
//! integration tests, because they need what the facade hides; the integration tests in
//! `tests/` see only the facade (`api`, `server`, `syntax`), as every other crate does.

#[path = "../../tests/common/mod.rs"]
pub(crate) mod common;

mod backjump;
mod dcc;
mod fact_tables;
mod probe_differential;
mod reader;

use crate::output::tree::TreeMode;

/// The output modes compared: (name, tree, human, json).
pub(crate) fn modes() -> Vec<(&'static str, Option<TreeMode>, bool, bool)> {
    vec![
        ("plain", None, false, false),
        ("tree", Some(TreeMode::Mid), false, false),
        ("pos", Some(TreeMode::Pos), false, false),
        ("long", Some(TreeMode::Long), false, false),
        ("human", Some(TreeMode::Mid), true, false),
        ("json", Some(TreeMode::Mid), false, true),
    ]
}

/// A folder of this test process under the temp dir, for generated files.
pub(crate) fn scratch_dir() -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("vecsra-scasp-unit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// Fails with every difference found (one text each) when there is any.
pub(crate) fn assert_no_differences(failures: &[String]) {
    assert!(
        failures.is_empty(),
        "{} differences:\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}
