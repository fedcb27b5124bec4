//! Helpers shared by the end-to-end tests: the path of a workspace binary, built on demand
//! once per test process (a `cargo build` per call would serialize every test on cargo's
//! lock even when nothing changed).

#![allow(dead_code)] // each test crate uses its own subset

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;
use std::sync::{Mutex, OnceLock};

/// Path of the workspace binary `name` (package of the same name), building it first the
/// first time it is asked for in this process.
pub fn workspace_bin(name: &str) -> PathBuf {
    static BUILT: OnceLock<Mutex<HashMap<String, PathBuf>>> = OnceLock::new();
    let built = BUILT.get_or_init(Default::default);
    // Held while building, so concurrent tests wait for one build instead of racing.
    let mut map = built.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(p) = map.get(name) {
        return p.clone();
    }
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
    let path = target.join("debug").join(name);
    map.insert(name.to_string(), path.clone());
    path
}

/// The reference s(CASP) for the tests that run it: `swipl` and the library's `prolog/`
/// directory.
pub struct Reference {
    /// `VECSRA_SWIPL`, else `swipl`.
    pub swipl: PathBuf,
    /// `VECSRA_SCASP_LIB`, else the vendored copy at `../shared/vendor/scasp/prolog`.
    pub lib: PathBuf,
}

/// Running under CI (`CI=true`): a missing reference fails the test instead of skipping it.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true" || v == "1")
}

/// The swipl binary if it runs (`VECSRA_SWIPL`, else `swipl` on `PATH`).
pub fn swipl() -> Option<PathBuf> {
    let candidate = std::env::var_os("VECSRA_SWIPL")
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("swipl"));
    let ok = Command::new(&candidate)
        .args(["-g", "halt"])
        .stdin(std::process::Stdio::null())
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    ok.then_some(candidate)
}

/// The reference s(CASP), or `None` after printing why the calling test is skipped. Under CI
/// a missing swipl or library is a failure (the test panics with what to install or set).
pub fn reference(test: &str) -> Option<Reference> {
    let lib = std::env::var_os("VECSRA_SCASP_LIB")
        .filter(|v| !v.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/vendor/scasp/prolog")
        });
    let why = match swipl() {
        None => "swipl does not run (install swi-prolog-nox or set VECSRA_SWIPL)".to_string(),
        Some(swipl) if lib.join("scasp.pl").is_file() => {
            return Some(Reference { swipl, lib });
        }
        Some(_) => format!(
            "no s(CASP) library at {} (set VECSRA_SCASP_LIB to s(CASP)'s prolog/ directory)",
            lib.display()
        ),
    };
    if in_ci() {
        panic!("{test}: CI=true and {why}");
    }
    eprintln!("skipped {test}: {why}");
    None
}
