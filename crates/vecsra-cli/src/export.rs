//! `export-kb DIR` and `export-scenarios DIR`: write the copies embedded in the binary (the
//! bundled knowledge base, the bundled missions with their city layout and the ablation
//! files) into a directory for editing; `--kb DIR`, `--scenario DIR/NAME.toml` and
//! `eval --ablations DIR/ablations` then use the edited copies.
//!
//! Nothing is overwritten without `--force`: when any target exists, the command names the
//! files and writes none of them.

use std::path::{Path, PathBuf};

use anyhow::{Context as _, bail};

/// The bundled knowledge base as `(path below DIR, text)`: `agent.pl`, `nav.pl`, ...
pub fn kb_files() -> Vec<(PathBuf, &'static str)> {
    vecsra_core::kb::BUNDLED_KB
        .iter()
        .map(|(n, t)| (PathBuf::from(n), *t))
        .collect()
}

/// The bundled scenario files as `(path below DIR, text)`: `city.toml`, `delivery.toml`, ...,
/// `ablations/navigation.toml`, ...
pub fn scenario_files() -> Vec<(PathBuf, &'static str)> {
    vecsra_sim::bundle::FILES
        .iter()
        .map(|(n, t)| (PathBuf::from(n.strip_prefix("scenarios/").unwrap_or(n)), *t))
        .collect()
}

/// Writes `files` below `dir` (created if missing); returns the paths written.
///
/// # Errors
/// `dir` is not a directory; a target exists (without `force`) or is a directory; a write
/// fails.
pub fn export(dir: &Path, files: &[(PathBuf, &str)], force: bool) -> anyhow::Result<Vec<PathBuf>> {
    let shown = dir.display();
    if dir.exists() && !dir.is_dir() {
        bail!("{shown}: exists and is not a directory");
    }
    let targets: Vec<PathBuf> = files.iter().map(|(rel, _)| dir.join(rel)).collect();
    if let Some(d) = targets.iter().find(|t| t.is_dir()) {
        bail!("{}: is a directory; cannot write a file there", d.display());
    }
    let existing: Vec<String> = targets
        .iter()
        .filter(|t| t.exists())
        .map(|t| t.display().to_string())
        .collect();
    if !existing.is_empty() && !force {
        bail!(
            "{shown}: {} file(s) already exist ({}); nothing was written. Pass --force to \
             overwrite them",
            existing.len(),
            existing.join(", ")
        );
    }
    for ((_, text), target) in files.iter().zip(&targets) {
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("{}: cannot create the directory", parent.display()))?;
        }
        std::fs::write(target, text)
            .with_context(|| format!("{}: cannot write the file", target.display()))?;
    }
    Ok(targets)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn export_refuses_to_overwrite_without_force() {
        let dir = std::env::temp_dir().join(format!("vecsra-export-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let files = kb_files();
        let written = export(&dir, &files, false).unwrap();
        assert_eq!(written.len(), files.len());
        std::fs::write(dir.join("agent.pl"), "% edited\n").unwrap();
        let e = export(&dir, &files, false).unwrap_err().to_string();
        assert!(e.contains("already exist") && e.contains("--force"), "{e}");
        assert_eq!(
            std::fs::read_to_string(dir.join("agent.pl")).unwrap(),
            "% edited\n"
        );
        export(&dir, &files, true).unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join("agent.pl")).unwrap(),
            files[0].1
        );
        let kb = vecsra_core::kb::KnowledgeBase::load_dir(&dir).unwrap();
        assert_eq!(
            kb.clauses.len(),
            vecsra_core::kb::KnowledgeBase::bundled()
                .unwrap()
                .clauses
                .len()
        );
        let s = scenario_files();
        assert!(
            s.iter()
                .any(|(p, _)| p == Path::new("ablations/nav_crane.toml"))
        );
        let sdir = dir.join("scen");
        export(&sdir, &s, false).unwrap();
        let sc = vecsra_sim::load_scenario_file(&sdir.join("delivery.toml")).unwrap();
        assert_eq!(sc.goal, "deliver(package1, truck1)");
        std::fs::write(dir.join("afile"), "x").unwrap();
        let e = export(&dir.join("afile"), &files, true)
            .unwrap_err()
            .to_string();
        assert!(e.contains("exists and is not a directory"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
