//! The bundled scenario files (`scenarios/*.toml` and `scenarios/ablations/*.toml` of the
//! repository), embedded in every binary at build time, so that an installed binary finds
//! its missions, their city layout and the evaluation's ablation files with no checkout.
//!
//! A bundled file has a path of its own, `bundled:scenarios/delivery.toml`: it goes wherever a
//! path goes (a mission's `layout = "../city"` resolves against it, messages name it) and
//! never collides with a file on disk. [`read_source`] reads either kind. `vecsra-cli
//! export-scenarios DIR` writes the bundle out for editing.

use std::path::{Component, Path, PathBuf};

use vecsra_env::textfile::{MAX_TEXT_FILE_BYTES, read_text};

use crate::error::SimError;

/// The prefix of bundled paths.
pub const PREFIX: &str = "bundled:";

/// Every bundled file as `(path below the repository root, text)`, sorted by path. A test
/// checks that this names every `scenarios/*.toml` and `scenarios/ablations/*.toml`.
pub const FILES: &[(&str, &str)] = &[
    (
        "scenarios/ablations/constraints.toml",
        include_str!("../../../scenarios/ablations/constraints.toml"),
    ),
    (
        "scenarios/ablations/interaction.toml",
        include_str!("../../../scenarios/ablations/interaction.toml"),
    ),
    (
        "scenarios/ablations/nav_crane.toml",
        include_str!("../../../scenarios/ablations/nav_crane.toml"),
    ),
    (
        "scenarios/ablations/navigation.toml",
        include_str!("../../../scenarios/ablations/navigation.toml"),
    ),
    (
        "scenarios/city.toml",
        include_str!("../../../scenarios/city.toml"),
    ),
    (
        "scenarios/debris.toml",
        include_str!("../../../scenarios/debris.toml"),
    ),
    (
        "scenarios/delivery.toml",
        include_str!("../../../scenarios/delivery.toml"),
    ),
    (
        "scenarios/inspection.toml",
        include_str!("../../../scenarios/inspection.toml"),
    ),
    (
        "scenarios/spraying.toml",
        include_str!("../../../scenarios/spraying.toml"),
    ),
    (
        "scenarios/trespassers.toml",
        include_str!("../../../scenarios/trespassers.toml"),
    ),
];

/// The bundled path of `rel` (e.g. `scenarios/ablations` → `bundled:scenarios/ablations`).
pub fn path(rel: &str) -> PathBuf {
    PathBuf::from(format!("{PREFIX}{rel}"))
}

/// For a bundled path, the normalised path below the repository root (`.` and `..`
/// resolved); `None` for a path on disk. `Some(None)` is a bundled path that climbs above
/// the root.
fn bundled_rel(p: &Path) -> Option<Option<String>> {
    let s = p.to_str()?;
    let rest = s.strip_prefix(PREFIX)?;
    let mut parts: Vec<&str> = Vec::new();
    for c in Path::new(rest).components() {
        match c {
            Component::Normal(n) => parts.push(n.to_str()?),
            Component::CurDir => {}
            Component::ParentDir => {
                if parts.pop().is_none() {
                    return Some(None);
                }
            }
            Component::RootDir | Component::Prefix(_) => return Some(None),
        }
    }
    Some(Some(parts.join("/")))
}

/// Whether `p` is a bundled path (whether or not a bundled file has it).
pub fn is_bundled(p: &Path) -> bool {
    bundled_rel(p).is_some()
}

/// A bundled path with `.` and `..` resolved; other paths unchanged.
pub fn normalize(p: &Path) -> PathBuf {
    match bundled_rel(p) {
        Some(Some(rel)) => path(&rel),
        _ => p.to_path_buf(),
    }
}

/// The text of bundled file `p`, if `p` is a bundled path naming one.
pub fn lookup(p: &Path) -> Option<&'static str> {
    let rel = bundled_rel(p)??;
    FILES.iter().find(|(n, _)| *n == rel).map(|(_, t)| *t)
}

/// Whether a file (bundled or on disk) exists at `p`.
pub fn exists(p: &Path) -> bool {
    if is_bundled(p) {
        lookup(p).is_some()
    } else {
        p.exists()
    }
}

/// Reads a scenario or ablation file: from the bundle for a bundled path, else from disk (a
/// regular UTF-8 file of at most [`MAX_TEXT_FILE_BYTES`]).
///
/// # Errors
/// [`SimError::File`] naming what is wrong (missing, a directory, a device, too large, not
/// UTF-8).
pub fn read_source(p: &Path) -> Result<String, SimError> {
    if is_bundled(p) {
        return lookup(p).map(str::to_string).ok_or_else(|| SimError::File {
            file: normalize(p),
            problem: vecsra_env::textfile::TextFileError::NotFound,
        });
    }
    read_text(p, MAX_TEXT_FILE_BYTES).map_err(|problem| SimError::File {
        file: p.to_path_buf(),
        problem,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_paths_resolve_dots() {
        assert!(lookup(Path::new("bundled:scenarios/ablations/../city.toml")).is_some());
        assert!(lookup(Path::new("bundled:scenarios/./delivery.toml")).is_some());
        assert!(lookup(Path::new("bundled:../scenarios/city.toml")).is_none());
        assert!(lookup(Path::new("scenarios/city.toml")).is_none());
        assert_eq!(
            normalize(Path::new("bundled:scenarios/ablations/../city.toml")),
            PathBuf::from("bundled:scenarios/city.toml")
        );
        let e = read_source(Path::new("bundled:scenarios/nope.toml")).unwrap_err();
        assert_eq!(e.to_string(), "bundled:scenarios/nope.toml: does not exist");
    }

    #[test]
    fn the_bundle_lists_every_scenario_file() {
        // Tests may look at the checkout; the binary never does.
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let mut on_disk = Vec::new();
        for sub in ["scenarios", "scenarios/ablations"] {
            for e in std::fs::read_dir(root.join(sub)).unwrap() {
                let n = e.unwrap().file_name().to_string_lossy().into_owned();
                if n.ends_with(".toml") {
                    on_disk.push(format!("{sub}/{n}"));
                }
            }
        }
        on_disk.sort();
        let bundled: Vec<String> = FILES.iter().map(|(n, _)| n.to_string()).collect();
        assert_eq!(
            bundled, on_disk,
            "bundle::FILES must list every scenario file"
        );
        for (n, t) in FILES {
            assert_eq!(&std::fs::read_to_string(root.join(n)).unwrap(), t, "{n}");
        }
    }
}
