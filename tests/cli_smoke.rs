//! End-to-end smoke test: the built `vecsra-cli` binary starts and prints its help.

use std::path::PathBuf;
use std::process::Command;

/// Path of a workspace binary, building it first if needed.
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

#[test]
fn cli_help_lists_run() {
    let out = Command::new(workspace_bin("vecsra-cli"))
        .arg("--help")
        .output()
        .expect("vecsra-cli runs");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("run"),
        "help text lacks the run command:\n{text}"
    );
}
