//! Tidiness checks that run with the test suite: every Rust source file opens with a `//!` doc;
//! every path that `docs/architecture.md` and the other docs name in backticks exists; and
//! every citation of a doc in `docs/` holds (see [`citation_errors`]).

use std::collections::{BTreeSet, HashMap};
use std::fs;
use std::path::{Path, PathBuf};

/// Docs that a command writes (the README names it) and that may be absent from a checkout
/// (none: `docs/benchmarks.md` is committed, written by `vecsra-cli benchmarks`).
const GENERATED_DOCS: &[&str] = &[];

/// Extensions of the files whose citations are checked.
const CITING_FILES: &[&str] = &["rs", "md", "pl", "toml", "py", "sh"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The files under `dir` whose name ends with one of `exts`, skipping build output, hidden
/// folders, fuzzing data and installed Node packages.
fn files_with(dir: &Path, exts: &[&str], out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if path.is_dir() {
            if name.starts_with("target") || name.starts_with('.') {
                continue;
            }
            // Fuzzing data, and the Node check's installed packages (tests/foxglove).
            if matches!(name.as_ref(), "corpus" | "artifacts" | "node_modules") {
                continue;
            }
            files_with(&path, exts, out);
        } else if exts.iter().any(|e| name.ends_with(&format!(".{e}"))) {
            out.push(path);
        }
    }
}

fn rel(p: &Path) -> String {
    p.strip_prefix(root()).unwrap_or(p).display().to_string()
}

#[test]
fn every_rust_file_opens_with_a_module_doc() {
    let mut files = Vec::new();
    for dir in ["crates", "src", "tests"] {
        files_with(&root().join(dir), &["rs"], &mut files);
    }
    assert!(!files.is_empty());
    let missing: Vec<_> = files
        .iter()
        .filter(|p| {
            let text = fs::read_to_string(p).unwrap_or_default();
            !text.trim_start().starts_with("//!")
        })
        .map(|p| rel(p))
        .collect();
    assert!(
        missing.is_empty(),
        "files without a leading `//!` doc: {missing:?}"
    );
}

/// The text of `doc` without its fenced code blocks.
fn without_code_blocks(doc: &str) -> String {
    let mut out = String::new();
    let mut fenced = false;
    for line in doc.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        } else if !fenced {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// The repository paths `doc` names in inline backticks (`crates/...`, `docs/...`, ...) that
/// do not exist. Globs and command lines are not paths.
fn missing_paths(doc: &str, exists: impl Fn(&str) -> bool) -> Vec<String> {
    let mut missing = Vec::new();
    for line in without_code_blocks(doc).lines() {
        for (i, chunk) in line.split('`').enumerate() {
            // Odd chunks are inside backticks.
            let is_path = [
                "crates/",
                "docs/",
                "engines/",
                "kb/",
                "scenarios/",
                "tests/",
            ]
            .iter()
            .any(|p| chunk.starts_with(p));
            let plain = !chunk.contains(['*', ' ', '{', '<']);
            if i % 2 == 1 && is_path && plain && !exists(chunk.trim_end_matches('/')) {
                missing.push(chunk.to_string());
            }
        }
    }
    missing
}

#[test]
fn architecture_doc_names_only_existing_paths() {
    let doc = fs::read_to_string(root().join("docs/architecture.md"))
        .expect("docs/architecture.md exists");
    let missing = missing_paths(&doc, path_exists);
    assert!(
        missing.is_empty(),
        "docs/architecture.md names paths that do not exist: {missing:?}"
    );
}

#[test]
fn docs_name_only_existing_paths() {
    let mut missing = Vec::new();
    for (name, _) in docs_in(&root().join("docs")) {
        if name == "style.md" {
            continue; // its first part names files of other repositories
        }
        let text = fs::read_to_string(root().join("docs").join(&name)).expect("doc");
        for p in missing_paths(&text, path_exists) {
            missing.push(format!("docs/{name}: {p}"));
        }
    }
    assert!(missing.is_empty(), "paths that do not exist: {missing:?}");
}

fn path_exists(p: &str) -> bool {
    let generated = p
        .strip_prefix("docs/")
        .is_some_and(|n| GENERATED_DOCS.contains(&n));
    generated || root().join(p).exists()
}

// ------------------------------------------------------------------------------ citations

/// What a doc in `docs/` offers to citations: its numbered sections (`§3.6.4` names the
/// heading `#### 3.6.4 Title`; `§2` names `## 2. Title`) and, for the style guide, its
/// numbered habits (`docs/style.md habit 8`).
#[derive(Debug, Default)]
struct DocIndex {
    sections: BTreeSet<String>,
    habits: BTreeSet<String>,
}

impl DocIndex {
    fn of(text: &str) -> DocIndex {
        let mut ix = DocIndex::default();
        for line in without_code_blocks(text).lines() {
            if let Some(h) = line.strip_prefix('#') {
                let title = h.trim_start_matches('#').trim_start();
                let num = title.split_whitespace().next().unwrap_or("");
                let num = num.trim_end_matches('.');
                if is_section_number(num) {
                    ix.sections.insert(num.to_string());
                }
            } else if let Some((n, _)) = line.split_once(". ")
                && !n.is_empty()
                && n.bytes().all(|b| b.is_ascii_digit())
            {
                ix.habits.insert(n.to_string());
            }
        }
        ix
    }
}

/// `3`, `3.6`, `3.6.4`: digits separated by single dots.
fn is_section_number(s: &str) -> bool {
    !s.is_empty()
        && s.split('.')
            .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
}

/// The docs of folder `dir` (`NAME.md` → its index).
fn docs_in(dir: &Path) -> HashMap<String, DocIndex> {
    let mut out = HashMap::new();
    for entry in fs::read_dir(dir).expect("docs/ exists").flatten() {
        let name = entry.file_name().to_string_lossy().to_string();
        if name.ends_with(".md") {
            let text = fs::read_to_string(entry.path()).expect("doc");
            out.insert(name, DocIndex::of(&text));
        }
    }
    out
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '/')
}

/// The `.md` path tokens of `line`, with their byte offsets.
fn md_tokens(line: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = line[from..].find(".md") {
        let end = from + i + 3;
        let after = line[end..].chars().next();
        from = end;
        if after.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_') {
            continue; // `.mdx`, `.md_`: not a markdown file
        }
        let start = line[..end - 3]
            .char_indices()
            .rev()
            .take_while(|&(_, c)| is_path_char(c))
            .last()
            .map_or(end - 3, |(i, _)| i);
        if start < end - 3 {
            out.push((start, &line[start..end]));
        }
    }
    out
}

/// The doc of `docs/` that the relative path `tok` in file `path` names, if it names one.
fn relative_doc(path: &str, tok: &str) -> Option<String> {
    if !tok.starts_with("../") {
        return None;
    }
    let mut parts: Vec<&str> = path.split('/').collect();
    parts.pop(); // the file's own name
    for c in tok.split('/') {
        match c {
            ".." => {
                parts.pop()?;
            }
            "." => {}
            c => parts.push(c),
        }
    }
    match parts.as_slice() {
        ["docs", name] => Some(name.to_string()),
        _ => None,
    }
}

/// Every broken citation of `files` (`(path from the root, text)`), given the docs that
/// exist (`docs`, by file name) and those that a command writes (`generated`):
///
/// - a path to a doc of `docs/` is written `docs/NAME.md` from the repository root; the file
///   must exist (or be a generated doc). The bare name (`scasp-engine.md`, `ARCHITECTURE.md`)
///   or a relative path that does not lead to `docs/` from the citing file is an error (one
///   that does is a path the code reads, as `include_str!` does);
/// - a path outside the repository (absolute, or through `shared/`) is an error;
/// - `§N.M` names a numbered heading of the doc named last before it on the same line; in a
///   doc itself, a `§` with no doc before it names that doc's own heading; anywhere else it
///   is an error;
/// - `style.md habit N` names a numbered habit of the style guide.
fn citation_errors(
    files: &[(String, String)],
    docs: &HashMap<String, DocIndex>,
    generated: &[&str],
) -> Vec<String> {
    let known = |name: &str| docs.contains_key(name) || generated.contains(&name);
    let mut errors = Vec::new();
    for (path, text) in files {
        let own_doc = path
            .strip_prefix("docs/")
            .filter(|n| !n.contains('/'))
            .map(str::to_string);
        for (ln, line) in text.lines().enumerate() {
            let at = format!("{path}:{}", ln + 1);
            // (byte offset, doc name) of each doc citation on the line
            let mut cited: Vec<(usize, String)> = Vec::new();
            for (off, tok) in md_tokens(line) {
                let before = line[..off].chars().next_back();
                if before == Some(':') {
                    continue; // a URL
                }
                let name = tok.rsplit('/').next().unwrap_or(tok);
                if tok.starts_with('/') || tok.contains("shared/") {
                    errors.push(format!("{at}: `{tok}` is outside the repository"));
                } else if let Some(n) = tok.strip_prefix("docs/").filter(|n| !n.contains('/')) {
                    if !known(n) {
                        errors.push(format!("{at}: `{tok}` does not exist"));
                    }
                    cited.push((off, n.to_string()));
                } else if let Some(n) = relative_doc(path, tok) {
                    // a path the code reads (`include_str!("../../../docs/protocol.md")`)
                    if !known(&n) {
                        errors.push(format!("{at}: `{tok}` does not exist"));
                    }
                } else if tok.contains("/docs/") && !tok.contains("/docs/book/") {
                    errors.push(format!(
                        "{at}: `{tok}`: cite it from the repository root, as `docs/{name}`"
                    ));
                } else if !tok.contains('/')
                    && (known(tok) || docs.keys().any(|d| d.eq_ignore_ascii_case(tok)))
                {
                    errors.push(format!(
                        "{at}: `{tok}`: cite it as `docs/{}`",
                        tok.to_ascii_lowercase()
                    ));
                }
            }
            for (off, _) in line.match_indices('§') {
                let num: String = line[off + '§'.len_utf8()..]
                    .trim_start()
                    .chars()
                    .take_while(|c| c.is_ascii_digit() || *c == '.')
                    .collect();
                let num = num.trim_end_matches('.');
                let doc = cited
                    .iter()
                    .rev()
                    .find(|(o, _)| *o < off)
                    .map(|(_, d)| d.clone())
                    .or_else(|| own_doc.clone());
                let Some(doc) = doc else {
                    errors.push(format!(
                        "{at}: `§{num}` names no doc: write `docs/NAME.md §{num}`"
                    ));
                    continue;
                };
                match docs.get(&doc) {
                    None => {} // missing docs are reported above; generated ones are not indexed
                    Some(_) if !is_section_number(num) => {
                        errors.push(format!("{at}: `§` without a section number"));
                    }
                    Some(ix) if !ix.sections.contains(num) => {
                        errors.push(format!("{at}: docs/{doc} has no section {num}"));
                    }
                    Some(_) => {}
                }
            }
            for (off, _) in line.match_indices("style.md") {
                let rest = line[off + "style.md".len()..].trim_start_matches('`');
                let Some(n) = rest.trim_start().strip_prefix("habit ") else {
                    continue;
                };
                let n: String = n.chars().take_while(|c| c.is_ascii_digit()).collect();
                let habits = docs.get("style.md").map(|d| &d.habits);
                if !habits.is_some_and(|h| h.contains(&n)) {
                    errors.push(format!("{at}: docs/style.md has no habit {n}"));
                }
            }
        }
    }
    errors
}

#[test]
fn citations_of_docs_hold() {
    let docs = docs_in(&root().join("docs"));
    for name in [
        "architecture.md",
        "scasp-engine.md",
        "style.md",
        "protocol.md",
        "kb.md",
    ] {
        assert!(docs.contains_key(name), "docs/{name} exists");
    }
    let mut paths = Vec::new();
    files_with(&root(), CITING_FILES, &mut paths);
    let files: Vec<(String, String)> = paths
        .iter()
        // this file's examples of broken citations are broken on purpose
        .filter(|p| rel(p) != "tests/tidy.rs")
        .filter_map(|p| Some((rel(p), fs::read_to_string(p).ok()?)))
        .collect();
    assert!(files.len() > 100, "{} files", files.len());
    let errors = citation_errors(&files, &docs, GENERATED_DOCS);
    assert!(
        errors.is_empty(),
        "broken citations:\n{}",
        errors.join("\n")
    );
}

/// The checker on a small world: one doc with sections 1, 1.2 and 3.6.4 and a style guide
/// with habits 1 and 8; every kind of broken citation is reported, and only those.
#[test]
fn the_citation_check_reports_each_kind_of_broken_citation() {
    let mut docs = HashMap::new();
    docs.insert(
        "engine.md".to_string(),
        DocIndex::of("# T\n## 1. A\n### 1.2 B\n```\n## 9. in a code block\n```\n#### 3.6.4 C\n"),
    );
    docs.insert(
        "style.md".to_string(),
        DocIndex::of("# S\n1. one\n8. eight\n"),
    );
    let check = |path: &str, text: &str| {
        citation_errors(
            &[(path.to_string(), text.to_string())],
            &docs,
            &["figures.md"],
        )
    };
    let good = [
        "//! docs/engine.md §1.2, §3.6.4 and §1 (docs/style.md habit 8)",
        "see `docs/engine.md` §1.2 and `docs/figures.md`",
        "kb/README.md and docs/book/src/contributing/style.md are other files",
        "[link](https://example.invalid/engine.md)",
    ];
    for text in good {
        assert_eq!(
            check("crates/a/src/lib.rs", text),
            Vec::<String>::new(),
            "{text}"
        );
    }
    assert!(check("docs/engine.md", "as §3.6.4 says").is_empty());
    assert!(
        check(
            "crates/a/src/lib.rs",
            "include_str!(\"../../../docs/engine.md\")"
        )
        .is_empty()
    );
    let bad = [
        ("//! docs/nothere.md", "does not exist"),
        ("//! docs/engine.md §2.1", "has no section 2.1"),
        ("//! docs/engine.md §9", "has no section 9"),
        ("//! docs/engine.md §1.2, §4", "has no section 4"),
        ("//! (§1.2)", "names no doc"),
        ("//! engine.md §1.2", "cite it as `docs/engine.md`"),
        ("//! ENGINE.md", "cite it as `docs/engine.md`"),
        ("//! ../../docs/engine.md §1.2", "from the repository root"),
        (
            "include_str!(\"../../../docs/nothere.md\")",
            "does not exist",
        ),
        ("//! /work/shared/docs/engine.md", "outside the repository"),
        ("//! shared/docs/engine.md", "outside the repository"),
        ("//! docs/style.md habit 9", "has no habit 9"),
    ];
    for (text, want) in bad {
        let errors = check("crates/a/src/lib.rs", text);
        assert!(
            errors.iter().any(|e| e.contains(want)),
            "{text}: want an error with {want:?}, got {errors:?}"
        );
    }
    // in a doc, a section of another doc needs that doc's name
    assert!(!check("docs/style.md", "see §1.2").is_empty());
}

/// The `[dependencies]` names of a manifest (not dev- or build-dependencies).
fn normal_dependencies(manifest: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut inside = false;
    for line in manifest.lines() {
        let t = line.trim();
        if t.starts_with('[') {
            inside = t == "[dependencies]";
            continue;
        }
        if !inside || t.is_empty() || t.starts_with('#') {
            continue;
        }
        if let Some((name, _)) = t.split_once('=') {
            out.push(name.trim().trim_end_matches(".workspace").to_string());
        }
    }
    out
}

/// docs/architecture.md: the simulator builds without the engine, the core and tokio. Follows
/// the normal dependencies of the workspace's own crates from `vecsra-sim`.
#[test]
fn the_sim_builds_without_the_engine_the_core_and_tokio() {
    let mut seen = std::collections::BTreeSet::new();
    let mut todo = vec!["vecsra-sim".to_string()];
    while let Some(c) = todo.pop() {
        if !seen.insert(c.clone()) {
            continue;
        }
        let manifest = root().join("crates").join(&c).join("Cargo.toml");
        if let Ok(text) = fs::read_to_string(&manifest) {
            todo.extend(normal_dependencies(&text));
        }
    }
    for banned in ["vecsra-scasp", "vecsra-core", "tokio"] {
        assert!(
            !seen.contains(banned),
            "vecsra-sim depends on {banned}: {seen:?}"
        );
    }
    assert!(
        seen.contains("vecsra-env") && seen.contains("rapier3d"),
        "{seen:?}"
    );
}
