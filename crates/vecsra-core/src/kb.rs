//! Loading the knowledge base: every `kb/*.pl` file, read with the engine's own reader
//! (`vecsra_scasp::syntax`, docs/scasp-engine.md §1.1) so that syntax errors are reported as
//! `file:line:column` before any engine is started (docs/architecture.md, "The knowledge base").
//!
//! Files are read in name order and kept as written: the text of each clause is the exact
//! source span from its first token up to the next clause (so comments after a clause travel
//! with it). A rule slice ([`crate::slice`]) is a subset of these spans in source order, which
//! is what the engine is sent and what `--dump-programs` writes.
//!
//! The repository's `kb/*.pl` are embedded in the binary ([`BUNDLED_KB`]) and used unless
//! `--kb DIR` names another directory, so an installed binary needs no checkout.

use std::path::{Path, PathBuf};

use vecsra_scasp::syntax::{ReadClause, read_clauses};

use crate::error::CoreError;
use crate::textfile::{MAX_TEXT_FILE_BYTES, read_text};

/// One knowledge-base file.
#[derive(Clone, Debug)]
pub struct KbFile {
    /// Its path.
    pub path: PathBuf,
    /// The name used in diagnostics and in the programs sent and dumped: `kb/NAME.pl` for
    /// the bundled knowledge base, else the path (relative to the working directory when it
    /// is below it, as given otherwise).
    pub name: String,
    /// Its text.
    pub text: String,
}

/// One clause (rule, fact, denial or directive) of the knowledge base.
#[derive(Clone, Debug)]
pub struct KbClause {
    /// Index of its file in [`KnowledgeBase::files`].
    pub file: usize,
    /// The clause as read.
    pub read: ReadClause,
    /// Byte range of its source text in the file.
    pub span: std::ops::Range<usize>,
}

/// The knowledge base: its files and their clauses, in file then source order.
#[derive(Clone, Debug)]
pub struct KnowledgeBase {
    /// The directory it was loaded from (or a label for in-memory sources).
    pub dir: PathBuf,
    /// Its files, in name order.
    pub files: Vec<KbFile>,
    /// All clauses, in file then source order.
    pub clauses: Vec<KbClause>,
}

/// The bundled knowledge base (`kb/*.pl` of the repository), embedded in every binary at
/// build time: `(file name, text)` in name order. [`KnowledgeBase::bundled`] loads it;
/// `vecsra-cli export-kb DIR` writes it out for editing. A test checks that this list names
/// every `kb/*.pl` file, so a new file cannot be left out.
pub const BUNDLED_KB: &[(&str, &str)] = &[
    ("agent.pl", include_str!("../../../kb/agent.pl")),
    ("nav.pl", include_str!("../../../kb/nav.pl")),
    ("task_debris.pl", include_str!("../../../kb/task_debris.pl")),
    (
        "task_delivery.pl",
        include_str!("../../../kb/task_delivery.pl"),
    ),
    (
        "task_inspect.pl",
        include_str!("../../../kb/task_inspect.pl"),
    ),
    (
        "task_spraying.pl",
        include_str!("../../../kb/task_spraying.pl"),
    ),
    (
        "task_trespassers.pl",
        include_str!("../../../kb/task_trespassers.pl"),
    ),
];

/// The label of the bundled knowledge base in messages (its files are named `kb/NAME.pl`).
pub const BUNDLED_KB_LABEL: &str = "kb (bundled)";

impl KnowledgeBase {
    /// The bundled knowledge base ([`BUNDLED_KB`]); its files are named `kb/agent.pl`, ... in
    /// diagnostics and in the programs the agent sends and dumps, wherever the binary runs.
    ///
    /// # Errors
    /// As [`KnowledgeBase::from_sources`] (only if the bundled files were broken).
    pub fn bundled() -> Result<Self, CoreError> {
        let files = BUNDLED_KB
            .iter()
            .map(|(n, t)| {
                let name = format!("kb/{n}");
                (PathBuf::from(&name), name, t.to_string())
            })
            .collect();
        Self::from_files(Path::new(BUNDLED_KB_LABEL), files, false)
    }

    /// `--kb DIR` when given, else the bundled knowledge base.
    ///
    /// # Errors
    /// As [`KnowledgeBase::load_dir`].
    pub fn load_or_bundled(dir: Option<&Path>) -> Result<Self, CoreError> {
        match dir {
            Some(d) => Self::load_dir(d),
            None => Self::bundled(),
        }
    }

    /// Loads every `*.pl` file of `dir` (not recursive), in name order. Each file must be a
    /// regular UTF-8 file of at most [`MAX_TEXT_FILE_BYTES`]; diagnostics name it by its path
    /// (relative to the working directory when it is below it).
    ///
    /// # Errors
    /// [`CoreError::KbPath`] when `dir` is missing or not a directory, or a `.pl` entry is
    /// not a readable regular UTF-8 file; [`CoreError::KbIo`] when the directory cannot be
    /// listed; [`CoreError::KbSyntax`] for the first syntax error (with the count of further
    /// ones); [`CoreError::KbInvalid`] when there is no `.pl` file or no `choose_action/3`
    /// rule; [`CoreError::KbReserved`] for a clause of a predicate the agent emits as facts.
    pub fn load_dir(dir: &Path) -> Result<Self, CoreError> {
        match std::fs::metadata(dir) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(CoreError::KbPath {
                    path: dir.to_path_buf(),
                    message: "does not exist; give `--kb` the directory holding the knowledge \
                              base's `.pl` files (or leave `--kb` out for the bundled one)"
                        .into(),
                });
            }
            Err(source) => {
                return Err(CoreError::KbIo {
                    path: dir.to_path_buf(),
                    source,
                });
            }
            Ok(m) if !m.is_dir() => {
                return Err(CoreError::KbPath {
                    path: dir.to_path_buf(),
                    message: "is not a directory; give `--kb` the directory holding the \
                              knowledge base's `.pl` files"
                        .into(),
                });
            }
            Ok(_) => {}
        }
        let entries = std::fs::read_dir(dir).map_err(|source| CoreError::KbIo {
            path: dir.to_path_buf(),
            source,
        })?;
        let mut paths = Vec::new();
        for e in entries {
            let e = e.map_err(|source| CoreError::KbIo {
                path: dir.to_path_buf(),
                source,
            })?;
            let p = e.path();
            if p.extension().is_some_and(|x| x == "pl") {
                paths.push(p);
            }
        }
        paths.sort();
        let mut sources = Vec::new();
        for path in paths {
            let text = read_text(&path, MAX_TEXT_FILE_BYTES).map_err(|e| CoreError::KbPath {
                path: path.clone(),
                message: e.to_string(),
            })?;
            let name = display_name(&path);
            sources.push((path, name, text));
        }
        Self::from_files(dir, sources, true)
    }

    /// Builds a knowledge base from in-memory sources `(name, text)` (tests, benches).
    ///
    /// # Errors
    /// As [`KnowledgeBase::load_dir`].
    pub fn from_sources(label: &str, sources: &[(&str, &str)]) -> Result<Self, CoreError> {
        let files = sources
            .iter()
            .map(|(n, t)| (PathBuf::from(n), n.to_string(), t.to_string()))
            .collect();
        Self::from_files(Path::new(label), files, false)
    }

    fn from_files(
        dir: &Path,
        sources: Vec<(PathBuf, String, String)>,
        on_disk: bool,
    ) -> Result<Self, CoreError> {
        if sources.is_empty() {
            return Err(CoreError::KbInvalid {
                dir: dir.to_path_buf(),
                message: "no `.pl` file found; point `--kb` at the directory holding the \
                          knowledge base"
                    .into(),
            });
        }
        let mut reader = Reader::default();
        for (path, _, text) in &sources {
            if let Ok(c) = std::fs::canonicalize(path) {
                reader.seen.insert(c);
            }
            reader.total += text.len() as u64;
        }
        for (path, name, text) in sources {
            reader.add(path, name, text, on_disk, 0)?;
        }
        let Reader {
            files,
            clauses,
            errors,
            ..
        } = reader;
        if let Some(first) = errors.first() {
            let (file, line, column) = match &first.pos {
                Some(p) => (p.file.to_string(), p.line, p.col),
                None => (String::from("?"), 0, 0),
            };
            return Err(CoreError::KbSyntax {
                file,
                line,
                column,
                message: first.message.clone(),
                more: errors.len() - 1,
            });
        }
        let kb = KnowledgeBase {
            dir: dir.to_path_buf(),
            files,
            clauses,
        };
        let has_choose = kb.clauses.iter().any(|c| {
            crate::slice::clause_head(&c.read.term)
                .is_some_and(|h| h.is_functor("choose_action", 3))
        });
        if !has_choose {
            return Err(CoreError::KbInvalid {
                dir: dir.to_path_buf(),
                message: "no rule defines `choose_action/3`, the predicate the agent queries"
                    .into(),
            });
        }
        // A predicate the agent emits as facts each decision is the core's: a kb clause for
        // it would be mixed with (or, on an engine that replaces a dynamic predicate's
        // clauses, wiped by) the facts, so it is refused where it is written.
        for c in &kb.clauses {
            let Some(head) = crate::slice::clause_head(&c.read.term) else {
                continue;
            };
            let Some(name) = head.name() else { continue };
            let ind = format!("{name}/{}", head.arity());
            if crate::facts::dynamic_predicates().contains(&ind.as_str()) {
                return Err(CoreError::KbReserved {
                    file: kb.files[c.file].name.clone(),
                    line: c.read.pos.line,
                    column: c.read.pos.col,
                    message: format!(
                        "`{ind}` is a fact table the agent writes each decision (docs/kb.md, \
                         \"Fact schema\"); a rule or fact for it would clash with those facts: \
                         name the predicate differently"
                    ),
                });
            }
        }
        Ok(kb)
    }

    /// The exact source text of clause `i`.
    pub fn clause_text(&self, i: usize) -> &str {
        let c = &self.clauses[i];
        &self.files[c.file].text[c.span.clone()]
    }

    /// The text of the clauses selected by `keep` (indices into [`Self::clauses`], in
    /// increasing order), each file introduced by a comment naming it.
    pub fn text_of(&self, keep: &[usize]) -> String {
        let mut out = String::new();
        let mut last_file = usize::MAX;
        for &i in keep {
            let c = &self.clauses[i];
            if c.file != last_file {
                if !out.is_empty() && !out.ends_with('\n') {
                    out.push('\n');
                }
                out.push_str(&format!("% ---- {} ----\n", self.files[c.file].name));
                last_file = c.file;
            }
            let t = self.clause_text(i);
            out.push_str(t);
            if !t.ends_with('\n') {
                out.push('\n');
            }
        }
        out
    }

    /// Where line `line`, column `column` (both from 1) of [`Self::text_of`]`(keep)` comes
    /// from: the file name, line and column in the knowledge base. `None` when the position
    /// is on a file-header comment or past the text.
    pub fn locate(
        &self,
        keep: &[usize],
        line: usize,
        column: usize,
    ) -> Option<(&str, usize, usize)> {
        // Mirrors `text_of` line by line.
        let mut cur = 1; // the slice line the next text starts on
        let mut last_file = usize::MAX;
        for &i in keep {
            let c = &self.clauses[i];
            if c.file != last_file {
                cur += 1; // the `% ---- name ----` header
                last_file = c.file;
                if line < cur {
                    return None;
                }
            }
            let t = self.clause_text(i);
            let lines = t.matches('\n').count() + usize::from(!t.ends_with('\n'));
            if line < cur + lines {
                let f = &self.files[c.file];
                let before = &f.text[..c.span.start];
                let start_line = before.matches('\n').count() + 1;
                let start_col = before.len() - before.rfind('\n').map_or(0, |p| p + 1) + 1;
                let k = line - cur;
                let col = if k == 0 {
                    column + start_col - 1
                } else {
                    column
                };
                return Some((&f.name, start_line + k, col));
            }
            cur += lines;
        }
        None
    }

    /// The whole knowledge base as one program text.
    pub fn full_text(&self) -> String {
        let all: Vec<usize> = (0..self.clauses.len()).collect();
        self.text_of(&all)
    }
}

/// Bounds on `#include` in a knowledge base (docs/kb.md, "Includes").
const MAX_INCLUDE_DEPTH: usize = 32;
/// All knowledge-base text together, included files too.
const MAX_KB_BYTES: u64 = 64 << 20;

/// Reads files into clauses, following `#include` directives.
#[derive(Default)]
struct Reader {
    files: Vec<KbFile>,
    clauses: Vec<KbClause>,
    errors: Vec<vecsra_scasp::syntax::Diagnostic>,
    /// Canonical paths of the files read (an include of one of them adds nothing).
    seen: std::collections::HashSet<PathBuf>,
    /// The include chain being followed (canonical paths), for cycle detection.
    stack: Vec<PathBuf>,
    /// Bytes read so far.
    total: u64,
}

impl Reader {
    /// Adds file `name` (at `path`, holding `text`) and, in place of each include directive,
    /// the file it names (when `on_disk`; an in-memory knowledge base cannot include).
    fn add(
        &mut self,
        path: PathBuf,
        name: String,
        text: String,
        on_disk: bool,
        depth: usize,
    ) -> Result<(), CoreError> {
        let (read, diags) = read_clauses(&name, &text);
        self.errors
            .extend(diags.into_iter().filter(|d| d.is_error()));
        let fi = self.files.len();
        let starts: Vec<usize> = read.iter().map(|c| c.pos.offset as usize).collect();
        let canonical = std::fs::canonicalize(&path).ok();
        self.files.push(KbFile {
            path: path.clone(),
            name: name.clone(),
            text,
        });
        if let Some(c) = &canonical {
            self.stack.push(c.clone());
        }
        for (i, rc) in read.into_iter().enumerate() {
            if let Some(target) = include_target(&rc.term) {
                let at = |message: String| CoreError::KbInclude {
                    file: name.clone(),
                    line: rc.pos.line,
                    column: rc.pos.col,
                    message,
                };
                if !on_disk {
                    return Err(at(format!(
                        "#include {target}: the bundled knowledge base cannot include files;                          export it (`vecsra-cli export-kb DIR`) and use `--kb DIR`"
                    )));
                }
                self.include(&path, &target, depth).map_err(at)?;
                continue;
            }
            let start = starts[i];
            let end = starts
                .get(i + 1)
                .copied()
                .unwrap_or(self.files[fi].text.len());
            self.clauses.push(KbClause {
                file: fi,
                read: rc,
                span: start..end,
            });
        }
        if canonical.is_some() {
            self.stack.pop();
        }
        Ok(())
    }

    /// Follows `#include target` of the file at `from`: relative to that file's directory,
    /// trying `target.asp`, `target.pl` and `target` as the engine does.
    fn include(&mut self, from: &Path, target: &str, depth: usize) -> Result<(), String> {
        if depth + 1 > MAX_INCLUDE_DEPTH {
            return Err(format!(
                "#include {target}: includes nested deeper than {MAX_INCLUDE_DEPTH} levels"
            ));
        }
        let base = from.parent().unwrap_or(Path::new(""));
        let cand = base.join(target);
        let found = [".asp", ".pl", ""]
            .iter()
            .map(|ext| PathBuf::from(format!("{}{ext}", cand.display())))
            .find(|p| std::fs::symlink_metadata(p).is_ok())
            .ok_or_else(|| {
                format!(
                    "#include {target}: not found (looked for {0}.asp, {0}.pl and {0})",
                    cand.display()
                )
            })?;
        let canonical = std::fs::canonicalize(&found)
            .map_err(|e| format!("#include {target}: {}: {e}", found.display()))?;
        if let Some(k) = self.stack.iter().position(|p| *p == canonical) {
            let chain: Vec<String> = self.stack[k..]
                .iter()
                .chain(std::iter::once(&canonical))
                .map(|p| display_name(p))
                .collect();
            return Err(format!(
                "#include {target}: an include cycle: {}",
                chain.join(" → ")
            ));
        }
        if !self.seen.insert(canonical.clone()) {
            // Already part of the knowledge base: including it again adds nothing.
            return Ok(());
        }
        let left = MAX_KB_BYTES.saturating_sub(self.total);
        let text = read_text(&found, left.min(MAX_TEXT_FILE_BYTES)).map_err(|e| {
            let more = if left < MAX_TEXT_FILE_BYTES {
                format!(" (the knowledge base may hold {MAX_KB_BYTES} bytes in all)")
            } else {
                String::new()
            };
            format!("#include {target}: {}: {e}{more}", found.display())
        })?;
        self.total += text.len() as u64;
        let name = display_name(&canonical);
        self.add(found, name, text, true, depth + 1)
            .map_err(|e| e.to_string())
    }
}

/// The file an include directive names: `#include F.`, `#include(F).` or `:- include(F).`.
fn include_target(t: &vecsra_scasp::syntax::Term) -> Option<String> {
    use vecsra_scasp::syntax::Term;
    let inner = match t {
        Term::Compound(n, a) if a.len() == 1 && (&**n == "#" || &**n == ":-") => &a[0],
        _ => return None,
    };
    match inner {
        Term::Compound(n, a) if a.len() == 1 && &**n == "include" => match &a[0] {
            Term::Atom(f) | Term::Str(f) => Some(f.to_string()),
            _ => None,
        },
        _ => None,
    }
}

/// The path relative to the working directory when it is below it, else as given.
fn display_name(path: &Path) -> String {
    if let Ok(cwd) = std::env::current_dir()
        && let Ok(rel) = path.strip_prefix(&cwd)
    {
        return rel.display().to_string();
    }
    path.display().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bundled_kb_loads_with_stable_names() {
        let kb = KnowledgeBase::bundled().unwrap();
        let names: Vec<&str> = kb.files.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names[0], "kb/agent.pl");
        assert!(
            names
                .iter()
                .all(|n| n.starts_with("kb/") && n.ends_with(".pl"))
        );
        assert!(kb.full_text().starts_with("% ---- kb/agent.pl ----\n"));
    }

    #[test]
    fn bundled_kb_lists_every_kb_file() {
        // Tests may look at the checkout; the binary never does.
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../kb");
        let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".pl"))
            .collect();
        on_disk.sort();
        let bundled: Vec<String> = BUNDLED_KB.iter().map(|(n, _)| n.to_string()).collect();
        assert_eq!(bundled, on_disk, "BUNDLED_KB must list every kb/*.pl file");
        for (n, t) in BUNDLED_KB {
            assert_eq!(&std::fs::read_to_string(dir.join(n)).unwrap(), t, "{n}");
        }
    }

    #[test]
    fn kb_paths_say_what_is_wrong() {
        let base = std::env::temp_dir().join(format!("vecsra-kb-paths-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        std::fs::create_dir_all(base.join("sub.pl")).unwrap();
        let e = KnowledgeBase::load_dir(&base.join("nope"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("nope: does not exist"), "{e}");
        std::fs::write(base.join("file"), "x").unwrap();
        let e = KnowledgeBase::load_dir(&base.join("file"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("is not a directory"), "{e}");
        let e = KnowledgeBase::load_dir(&base).unwrap_err().to_string();
        assert!(e.contains("sub.pl: is a directory, not a file"), "{e}");
        std::fs::remove_dir_all(base.join("sub.pl")).unwrap();
        std::fs::write(base.join("a.pl"), b"choose_action(A,B,C).\n% \xfe\n").unwrap();
        let e = KnowledgeBase::load_dir(&base).unwrap_err().to_string();
        assert!(
            e.contains("a.pl: is not UTF-8 text (invalid byte at line 2, column 3)"),
            "{e}"
        );
        let _ = std::fs::remove_dir_all(&base);
    }

    #[test]
    fn syntax_errors_carry_file_line_column() {
        let err = KnowledgeBase::from_sources(
            "mem",
            &[
                ("a.pl", "choose_action(A,S,G) :- x(A).\n"),
                ("b.pl", "ok.\np(X :- .\n"),
            ],
        )
        .unwrap_err();
        match err {
            CoreError::KbSyntax { file, line, .. } => {
                assert_eq!(file, "b.pl");
                assert_eq!(line, 2);
            }
            e => panic!("unexpected {e}"),
        }
    }

    #[test]
    fn missing_choose_action_is_reported() {
        let err = KnowledgeBase::from_sources("mem", &[("a.pl", "p(1).\n")]).unwrap_err();
        assert!(err.to_string().contains("choose_action/3"), "{err}");
    }

    #[test]
    fn a_rule_for_an_emitted_fact_table_is_refused_where_it_is_written() {
        // settled/1 is memory's confirmed effect of an action: a task rule of that name
        // once made the reference engine (which replaces a dynamic predicate's clauses)
        // lose the rule and fly differently from the bundled engine.
        let src = "choose_action(hover(3), _, _).\n\nsettled(B) :- sprayed(B).\n";
        let err = KnowledgeBase::from_sources("mem", &[("task.pl", src)]).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.starts_with("task.pl:3:1: `settled/1` is a fact table"),
            "{msg}"
        );
        // another arity is another predicate
        let ok = "choose_action(hover(3), _, _).\nsettled(B, x, y) :- sprayed(B).\n";
        assert!(KnowledgeBase::from_sources("mem", &[("task.pl", ok)]).is_ok());
    }

    #[test]
    fn includes_are_relative_bounded_and_acyclic() {
        let base = std::env::temp_dir().join(format!("vecsra-kb-inc-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        let kb = base.join("kb");
        std::fs::create_dir_all(kb.join("lib")).unwrap();
        std::fs::create_dir_all(base.join("common")).unwrap();
        // Relative to the including file, not the working directory; a file included twice
        // (here: by main.pl and by lib/nav.pl) is read once.
        std::fs::write(
            kb.join("main.pl"),
            "choose_action(A, S, G) :- nav(A).\n#include 'lib/nav'.\n:- include('../common/util.pl').\n",
        )
        .unwrap();
        std::fs::write(
            kb.join("lib/nav.asp"),
            "nav(go) :- util.\n#include '../../common/util'.\n",
        )
        .unwrap();
        std::fs::write(base.join("common/util.pl"), "util.\n").unwrap();
        let k = KnowledgeBase::load_dir(&kb).unwrap();
        let text = k.full_text();
        assert_eq!(text.matches("util.\n").count(), 2, "{text}"); // `:- util.` body + fact
        assert!(text.contains("nav(go) :- util."), "{text}");
        assert!(
            !text.contains("include"),
            "directives are followed, not sent: {text}"
        );
        assert_eq!(k.files.len(), 3);

        // A cycle is named, with the file and line of the directive.
        std::fs::write(kb.join("lib/nav.asp"), "nav(go).\n\n#include '../main'.\n").unwrap();
        let e = KnowledgeBase::load_dir(&kb).unwrap_err().to_string();
        assert!(e.contains("an include cycle"), "{e}");
        assert!(e.contains("nav.asp:3:1"), "{e}");

        // Missing, a directory, a device, too large for what is left.
        for (target, want) in [
            ("nothing_here", "not found"),
            ("..", "is a directory"),
            ("/dev/zero", "not a regular file"),
        ] {
            std::fs::write(
                kb.join("lib/nav.asp"),
                format!("nav(go).\n#include '{target}'.\n"),
            )
            .unwrap();
            let e = KnowledgeBase::load_dir(&kb).unwrap_err().to_string();
            assert!(e.contains(want), "{target}: {e}");
            assert!(
                e.contains("main.pl:2:1"),
                "the chain starts at main.pl: {e}"
            );
        }

        // The bundled or in-memory knowledge base cannot include.
        let e = KnowledgeBase::from_sources(
            "mem",
            &[("a.pl", "choose_action(a, b, c).\n#include 'x'.\n")],
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("a.pl:2:1") && e.contains("cannot include"),
            "{e}"
        );
        let _ = std::fs::remove_dir_all(&base);
    }

    #[test]
    fn slice_positions_map_back_to_the_kb_file() {
        let kb = KnowledgeBase::from_sources(
            "mem",
            &[
                (
                    "a.pl",
                    "% head\nchoose_action(A, S, G) :- p(A).\n\np(1). p(2).\nq :-\n    r.\n",
                ),
                ("b.pl", "r.\ns :- t.\n"),
            ],
        )
        .unwrap();
        // keep p(2), q, and s (not choose_action, p(1), r)
        let names: Vec<String> = (0..kb.clauses.len())
            .map(|i| kb.clause_text(i).to_string())
            .collect();
        let keep: Vec<usize> = names
            .iter()
            .enumerate()
            .filter(|(_, t)| t.starts_with("p(2)") || t.starts_with("q") || t.starts_with("s"))
            .map(|(i, _)| i)
            .collect();
        let text = kb.text_of(&keep);
        let lines: Vec<&str> = text.lines().collect();
        for (l, want) in [
            ("p(2)", ("a.pl", 4usize, 7usize)),
            ("    r.", ("a.pl", 6, 1)),
            ("s :- t.", ("b.pl", 2, 1)),
        ] {
            let at = lines.iter().position(|x| x.starts_with(l)).unwrap() + 1;
            assert_eq!(kb.locate(&keep, at, 1), Some(want), "{l} in\n{text}");
        }
        // headers and lines past the end have no place in the kb
        assert_eq!(kb.locate(&keep, 1, 1), None);
        assert_eq!(kb.locate(&keep, lines.len() + 1, 1), None);
    }

    #[test]
    fn clause_spans_cover_the_source() {
        let src = "% head\nchoose_action(A, S, G) :- s(A). % c\nq :- not r.\n";
        let kb = KnowledgeBase::from_sources("mem", &[("a.pl", src)]).unwrap();
        assert_eq!(kb.clauses.len(), 2);
        assert_eq!(kb.clause_text(0), "choose_action(A, S, G) :- s(A). % c\n");
        assert_eq!(kb.clause_text(1), "q :- not r.\n");
        assert!(kb.full_text().contains("% ---- a.pl ----\nchoose_action"));
    }
}
