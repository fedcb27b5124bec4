//! Loading the knowledge base: every `kb/*.pl` file, read with the engine's own reader
//! (`vecsra_scasp::syntax`, docs/scasp-engine.md §1.1) so that syntax errors are reported as
//! `file:line:column` before any engine is started (docs/architecture.md, "The knowledge base").
//!
//! Files are read in name order and kept as written: the text of each clause is the exact
//! source span from its first token up to the next clause (so comments after a clause travel
//! with it). A rule slice ([`crate::slice`]) is a subset of these spans in source order, which
//! is what the engine is sent and what `--dump-programs` writes.

use std::path::{Path, PathBuf};

use vecsra_scasp::syntax::{ReadClause, read_clauses};

use crate::error::CoreError;

/// One knowledge-base file.
#[derive(Clone, Debug)]
pub struct KbFile {
    /// Its path.
    pub path: PathBuf,
    /// The name used in diagnostics (the path relative to the working directory when
    /// possible, as given otherwise).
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

impl KnowledgeBase {
    /// The repository's `kb/` directory (where the bundled knowledge base lives).
    pub fn default_dir() -> PathBuf {
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../kb"))
    }

    /// Loads every `*.pl` file of `dir` (not recursive), in name order.
    ///
    /// # Errors
    /// [`CoreError::KbIo`] when the directory or a file cannot be read,
    /// [`CoreError::KbSyntax`] for the first syntax error (with the count of further ones),
    /// [`CoreError::KbInvalid`] when there is no `.pl` file or no `choose_action/3` rule.
    pub fn load_dir(dir: &Path) -> Result<Self, CoreError> {
        let entries = std::fs::read_dir(dir).map_err(|source| CoreError::KbIo {
            path: dir.to_path_buf(),
            source,
        })?;
        let mut paths: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file() && p.extension().is_some_and(|x| x == "pl"))
            .collect();
        paths.sort();
        let mut sources = Vec::new();
        for path in paths {
            let text = std::fs::read_to_string(&path).map_err(|source| CoreError::KbIo {
                path: path.clone(),
                source,
            })?;
            let name = display_name(&path);
            sources.push((path, name, text));
        }
        Self::from_files(dir, sources)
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
        Self::from_files(Path::new(label), files)
    }

    fn from_files(dir: &Path, sources: Vec<(PathBuf, String, String)>) -> Result<Self, CoreError> {
        if sources.is_empty() {
            return Err(CoreError::KbInvalid {
                dir: dir.to_path_buf(),
                message: "no `.pl` file found; point `--kb` at the directory holding the \
                          knowledge base"
                    .into(),
            });
        }
        let mut files = Vec::new();
        let mut clauses = Vec::new();
        let mut errors = Vec::new();
        for (path, name, text) in sources {
            let (read, diags) = read_clauses(&name, &text);
            errors.extend(diags.into_iter().filter(|d| d.is_error()));
            let fi = files.len();
            let starts: Vec<usize> = read.iter().map(|c| c.pos.offset as usize).collect();
            for (i, rc) in read.into_iter().enumerate() {
                let start = starts[i];
                let end = starts.get(i + 1).copied().unwrap_or(text.len());
                clauses.push(KbClause {
                    file: fi,
                    read: rc,
                    span: start..end,
                });
            }
            files.push(KbFile { path, name, text });
        }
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

    /// The whole knowledge base as one program text.
    pub fn full_text(&self) -> String {
        let all: Vec<usize> = (0..self.clauses.len()).collect();
        self.text_of(&all)
    }
}

fn display_name(path: &Path) -> String {
    if let Ok(cwd) = std::env::current_dir()
        && let Ok(rel) = path.strip_prefix(&cwd)
    {
        return rel.display().to_string();
    }
    // Show `kb/x.pl` for the bundled directory rather than a long `../..` path.
    if let (Some(parent), Some(file)) = (path.parent(), path.file_name())
        && let Some(dir) = parent.file_name()
    {
        return format!("{}/{}", dir.to_string_lossy(), file.to_string_lossy());
    }
    path.display().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn clause_spans_cover_the_source() {
        let src = "% head\nchoose_action(A, S, G) :- s(A). % c\nq :- not r.\n";
        let kb = KnowledgeBase::from_sources("mem", &[("a.pl", src)]).unwrap();
        assert_eq!(kb.clauses.len(), 2);
        assert_eq!(kb.clause_text(0), "choose_action(A, S, G) :- s(A). % c\n");
        assert_eq!(kb.clause_text(1), "q :- not r.\n");
        assert!(kb.full_text().contains("% ---- a.pl ----\nchoose_action"));
    }
}
