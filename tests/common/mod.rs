//! Helpers shared by the end-to-end tests: the path of a workspace binary, built on demand.

use std::path::PathBuf;
use std::process::Command;

/// Path of the workspace binary `name` (package of the same name), building it first.
pub fn workspace_bin(name: &str) -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let status = Command::new(env!("CARGO"))
        .args(["build", "--quiet", "-p", name, "--bin", name])
        .current_dir(&root)
        .status()
        .expect("cargo build runs");
    assert!(status.success(), "building {name} failed");
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    target.join("debug").join(name)
}
