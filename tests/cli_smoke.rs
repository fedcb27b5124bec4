//! End-to-end smoke test: the built `vecsra-cli` binary starts and prints its help.

mod common;

use common::workspace_bin;
use std::process::Command;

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
