//! A loaded rule base with changing facts (docs/scasp-engine.md §6.6): the server's `load` and
//! `facts` requests, behind versioned immutable snapshots.
//!
//! [`DynProgram`] keeps the program as read at `load`, split into its *rules* and the
//! *fact tables* of the predicates declared dynamic (every body-less clause of a dynamic
//! predicate in the load text is a table fact; its clauses with bodies stay rules). A
//! `facts` change edits the tables and bumps [`DynProgram::version`]; the next query takes a
//! [`Snapshot`] — an `Arc` of a [`CompiledProgram`] built for exactly one version — so a
//! query always sees one consistent state, and a query running on another thread keeps the
//! snapshot it started with. Rules are read once; fact texts are read on their own.
//!
//! A dynamic predicate's table facts follow its rules (docs/scasp-engine.md §6.6), for positive calls and in
//! its dual. Dynamic predicates are user predicates even when their table is empty.
//!
//! The rules are compiled once, at load, with empty tables (OLON analysis, NMR check,
//! duals of the rules, indexes: none of them depends on the facts). A version is that
//! compiled base, shared by `Arc`, plus a region built from the current tables only
//! (`compile::region`): the facts' clauses, the duals of the facts, their indexes and fact
//! tables. Its cost is proportional to the facts, not to the program.
//!
//! A control cycle resends whole predicates of which only a few rows changed. Every plain
//! fact read (one the reader's fast path takes, `syntax::fastfact`) is kept by its exact
//! clause text ([`DynProgram`]'s fact cache): the same text at a clause start of a later
//! fact text is the same fact (the fast path reads a clause from its bytes alone, with the
//! fixed reader operators), so it is not read, checked and rewritten again — only its
//! position is new. A text with any other clause is read by the general reader, as before.
//!
//! When no one holds the current snapshot any more (the server lets go of it before it
//! asks for the next one), the next version is made from that snapshot's program: edited
//! in place when every table keeps its number of facts (`compile::region::patch_version`),
//! else put together from its pieces (`compile::region::rebuild_version`). Either way only
//! the facts that are not the same shared rows are lowered again, and the result equals a
//! fresh build (tested field by field, under random edits).

use crate::compile::code::CompiledProgram;
use crate::compile::dual::DualOpts;
use crate::compile::region::{
    TableFact, VersionNames, build_version_named, patch_version, prepare_base, rebuild_version,
};
use crate::compile::{CompileOptions, compile};
use crate::error::{DiagKind, Diagnostic, Severity};
use crate::program::{NoFiles, Program, Query, Rule, SourceLoader, parse_program_with};
use crate::syntax::ast::{ReadClause, SrcPos, Term};
use crate::syntax::fastfact::{At, reader_ops, try_fact};
use rustc_hash::FxHashMap;
use std::sync::Arc;
use std::time::Instant;
use vecsra_proto::fact_hash;

/// How undefined predicates are reported at load (the CLI's `--unknown`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum UnknownPolicy {
    /// Report them as warnings (default).
    #[default]
    Warning,
    /// Make them errors: the load fails.
    Error,
    /// Do not report them.
    Silent,
}

/// Why a fact change was refused (nothing was changed).
#[derive(Clone, Debug, PartialEq)]
pub enum FactsError {
    /// A predicate indicator that is not `name/arity`.
    BadIndicator(String),
    /// A predicate that was not declared dynamic at load (`name/arity`), with where its
    /// fact is when it comes from a fact text.
    NotDynamic {
        /// The predicate indicator.
        pred: String,
        /// `file:line:col` of the offending fact, if any.
        at: Option<String>,
    },
    /// The fact text has errors (syntax errors, rules, directives, queries).
    Text(Vec<Diagnostic>),
    /// The change was made against another version than the program's.
    VersionMismatch {
        /// The version the change was made against.
        base: u64,
        /// The program's version.
        current: u64,
    },
    /// The change would leave the fact tables with another checksum than the one given.
    ChecksumMismatch {
        /// The checksum the change asked for.
        expected: u64,
        /// The checksum the tables would have.
        actual: u64,
    },
}

impl std::fmt::Display for FactsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FactsError::BadIndicator(s) => {
                write!(f, "`{s}' is not a predicate indicator name/arity")
            }
            FactsError::NotDynamic { pred, at: Some(at) } => {
                write!(f, "{at}: {pred} was not declared dynamic at load")
            }
            FactsError::NotDynamic { pred, at: None } => {
                write!(f, "{pred} was not declared dynamic at load")
            }
            FactsError::Text(d) => {
                write!(
                    f,
                    "{}",
                    d.iter()
                        .map(Diagnostic::render)
                        .collect::<Vec<_>>()
                        .join("\n")
                )
            }
            FactsError::VersionMismatch { base, current } => write!(
                f,
                "field `base`: the change is against fact version {base}, the program is at \
                 version {current}; nothing changed (send the facts in full)"
            ),
            FactsError::ChecksumMismatch { expected, actual } => write!(
                f,
                "field `checksum`: the change would leave the facts with checksum {actual:016x}, \
                 not {expected:016x}; nothing changed (send the facts in full)"
            ),
        }
    }
}

impl std::error::Error for FactsError {}

/// A compiled state of a [`DynProgram`]: one fact version.
#[derive(Debug)]
pub struct Snapshot {
    /// The fact version it was built for.
    pub version: u64,
    /// The compiled program.
    pub program: Arc<CompiledProgram>,
    /// Wall time of building the version (the fact region; at load, the rules' compile
    /// too), in milliseconds.
    #[cfg_attr(
        not(feature = "bench-internals"),
        allow(dead_code, reason = "read by tests and benches only")
    )]
    pub compile_ms: f64,
}

/// Counts of a compiled program (the `load` response's `stats`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProgramCounts {
    /// User clauses (rules and table facts).
    pub rules: usize,
    /// Dual clauses (clauses of negative predicates).
    pub duals: usize,
    /// NMR sub-checks.
    pub checks: usize,
    /// Predicates (both polarities).
    pub preds: usize,
}

/// Counts of `p`.
pub fn counts(p: &CompiledProgram) -> ProgramCounts {
    use crate::compile::code::{Polarity, PredKind};
    let mut c = ProgramCounts {
        preds: p.pred_count(),
        ..Default::default()
    };
    for i in 0..p.pred_count() {
        let pr = p.pred(crate::compile::code::PredId(i as u32));
        match (pr.kind, pr.polarity) {
            (PredKind::User, Polarity::Pos) => c.rules += pr.clauses.len(),
            (PredKind::Chk(_), _) => {
                if pr.polarity == Polarity::Neg {
                    c.checks += 1;
                }
                c.duals += pr.clauses.len();
            }
            (_, Polarity::Neg) => c.duals += pr.clauses.len(),
            _ => {}
        }
    }
    c
}

/// A program loaded for serving: rules, dynamic fact tables, a version, and the compiled
/// snapshot of the current version. Cloning is cheap apart from the fact tables (the
/// compiled rules are shared).
#[derive(Clone, Debug)]
pub struct DynProgram {
    /// The rules compiled once, with empty tables (prepared for fact regions); no query
    /// (queries are compiled on their own).
    base: Arc<CompiledProgram>,
    /// `--plaindual`.
    dual_opts: DualOpts,
    /// Names of the facts' dual rows, interned once for every version.
    names: VersionNames,
    /// The program's own `?- Q.`, if any.
    query: Option<Query>,
    /// Declared dynamic predicates, in declaration order.
    dynamic: Vec<(String, u32)>,
    /// Table facts per dynamic predicate (same order as `dynamic`).
    tables: Vec<Vec<TableFact>>,
    /// The [`fact_hash`] of each table fact (same shape as `tables`).
    hashes: Vec<Vec<u64>>,
    /// The tables' checksum: the wrapping sum of `hashes` (`vecsra_proto::Checksum`).
    checksum: u64,
    version: u64,
    current: Option<Arc<Snapshot>>,
    /// Plain facts read before, by their clause text (first byte to the end `.`).
    fact_cache: FxHashMap<Box<str>, CachedFact>,
    /// Per dynamic predicate changed since the current snapshot was built: its table as
    /// of that build (for [`patch_version`], which edits that snapshot in place when no
    /// one else holds it).
    built: Vec<Option<Vec<TableFact>>>,
    /// Versions made by editing the previous one in place.
    patched: u64,
    /// The names extend the current snapshot's ([`VersionNames::absorb`]).
    names_extend: bool,
}

/// A fact of the fact cache: its dynamic predicate (index into `dynamic`) and the fact.
#[derive(Clone, Debug)]
struct CachedFact {
    slot: usize,
    rule: Arc<Rule>,
    hash: u64,
}

/// One `facts` change ([`DynProgram::apply`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct FactEdit<'a> {
    /// Predicates (`name/arity`) whose facts all become those of `text`.
    pub replace: &'a [String],
    /// The new facts of the `replace` predicates.
    pub text: Option<&'a str>,
    /// Facts appended (after `remove`'s are deleted).
    pub add: Option<&'a str>,
    /// Facts deleted, every identical copy (variables compared by position).
    pub remove: Option<&'a str>,
    /// The version the change is against (refused at any other).
    pub base: Option<u64>,
    /// The checksum the tables must have after the change (refused otherwise).
    pub checksum: Option<u64>,
}

/// A fact read from a fact text: its dynamic predicate, the fact and its [`fact_hash`].
type ReadFact = (usize, TableFact, u64);

/// The clause starting at byte `offset` of `text`: through the first `.` that the end of
/// the text or a layout character follows (the whole rest when there is none).
fn clause_at(text: &str, offset: usize) -> &str {
    let rest = text.get(offset..).unwrap_or("");
    let b = rest.as_bytes();
    let mut i = 0;
    while let Some(k) = b[i..].iter().position(|&c| c == b'.') {
        let end = i + k + 1;
        if end == b.len() || is_layout(b[end]) || b[end] == b'\r' {
            return &rest[..end];
        }
        i = end;
    }
    rest
}

/// Facts the cache holds at most beyond twice the tables' facts before the ones no table
/// holds are dropped.
const CACHE_SLACK: usize = 1024;

fn is_layout(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\n')
}

/// Parses `name/arity` (the name may be quoted: `'-p'/1`).
pub fn parse_indicator(s: &str) -> Option<(String, u32)> {
    let s = s.trim();
    let (n, a) = s.rsplit_once('/')?;
    let arity: u32 = a.trim().parse().ok()?;
    let mut n = n.trim().to_string();
    if n.len() >= 2 && n.starts_with('\'') && n.ends_with('\'') {
        n = n[1..n.len() - 1].to_string();
    }
    if n.is_empty() {
        return None;
    }
    // A classically negated predicate is written `-p/1` and stored as `'-p'`.
    Some((n, arity))
}

fn indicator(k: &(String, u32)) -> String {
    crate::compile::pred_indicator(&k.0, k.1 as usize)
}

fn key_of(t: &Term) -> (String, u32) {
    (t.name().unwrap_or("").to_string(), t.arity() as u32)
}

impl DynProgram {
    /// Reads `text` (named `name` in diagnostics) with `dynamic` predicates (plus any the
    /// text declares) and compiles version 0. `loader` resolves `#include`s. On success
    /// returns the program and its warnings; on failure every diagnostic (errors first as
    /// they occur, warnings included).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn load(
        name: &str,
        text: &str,
        dynamic: &[String],
        unknown: UnknownPolicy,
        loader: &dyn SourceLoader,
    ) -> Result<(DynProgram, Vec<Diagnostic>), Vec<Diagnostic>> {
        DynProgram::load_sources(
            &[(name.to_string(), text.to_string())],
            dynamic,
            unknown,
            loader,
        )
    }

    /// Like [`DynProgram::load`] for several sources `(name, text)` read in order and
    /// merged as the CLI merges several input files (the program is named after the
    /// first).
    pub fn load_sources(
        sources: &[(String, String)],
        dynamic: &[String],
        unknown: UnknownPolicy,
        loader: &dyn SourceLoader,
    ) -> Result<(DynProgram, Vec<Diagnostic>), Vec<Diagnostic>> {
        DynProgram::load_sources_with(sources, dynamic, unknown, loader, false)
    }

    /// [`DynProgram::load_sources`] with `--plaindual` duals when `plain_dual`.
    pub fn load_sources_with(
        sources: &[(String, String)],
        dynamic: &[String],
        unknown: UnknownPolicy,
        loader: &dyn SourceLoader,
        plain_dual: bool,
    ) -> Result<(DynProgram, Vec<Diagnostic>), Vec<Diagnostic>> {
        let t0 = Instant::now();
        let mut dyn_keys: Vec<(String, u32)> = Vec::new();
        let mut diags = Vec::new();
        for d in dynamic {
            match parse_indicator(d) {
                Some(k) => {
                    if !dyn_keys.contains(&k) {
                        dyn_keys.push(k)
                    }
                }
                None => diags.push(Diagnostic::error(
                    DiagKind::InvalidDirective,
                    None,
                    format!("field `dynamic`: `{d}' is not a predicate indicator name/arity"),
                )),
            }
        }
        if !diags.is_empty() {
            return Err(diags);
        }
        let mut prog = Program::default();
        for (n, t) in sources {
            let (p, read_diags) = parse_program_with(n, t, loader);
            diags.extend(read_diags);
            prog.append(p);
        }
        if diags.iter().any(Diagnostic::is_error) {
            return Err(diags);
        }
        for k in std::mem::take(&mut prog.dynamic) {
            if !dyn_keys.contains(&k) {
                dyn_keys.push(k);
            }
        }
        let n_dyn = dyn_keys.len();
        let mut tables: Vec<Vec<TableFact>> = vec![Vec::new(); n_dyn];
        let mut hashes: Vec<Vec<u64>> = vec![Vec::new(); n_dyn];
        let source_of = |file: &str| sources.iter().find(|(n, _)| n == file).map(|(_, t)| t);
        let mut rules = Vec::with_capacity(prog.rules.len());
        for r in std::mem::take(&mut prog.rules) {
            let slot = match &r.head {
                Some(h) if r.body.is_empty() && !r.generated => {
                    dyn_keys.iter().position(|k| *k == key_of(h))
                }
                _ => None,
            };
            match slot {
                Some(i) => {
                    // the load text's own facts: hashed by their clause text where it is
                    // one of the sources (an included file's by its term)
                    let h = match source_of(&r.pos.file) {
                        Some(t) => fact_hash(clause_at(t, r.pos.offset as usize)),
                        None => {
                            use std::hash::{Hash, Hasher};
                            let mut st = rustc_hash::FxHasher::default();
                            r.head.hash(&mut st);
                            st.finish()
                        }
                    };
                    hashes[i].push(h);
                    tables[i].push(TableFact::new(r))
                }
                None => rules.push(r),
            }
        }
        prog.rules = rules;
        prog.dynamic = dyn_keys.clone();
        let query = prog.query.take();
        let opts = CompileOptions {
            dynamic: dyn_keys.clone(),
            plain_dual,
            ..Default::default()
        };
        let out = compile(&prog, &opts);
        let cdiags = out.diagnostics;
        let mut base = out.program;
        prepare_base(&mut base);
        let names = VersionNames::new(&base);
        let mut p = DynProgram {
            names,
            base: Arc::new(base),
            dual_opts: DualOpts { plain: plain_dual },
            query,
            dynamic: dyn_keys,
            tables,
            checksum: hashes
                .iter()
                .flatten()
                .fold(0u64, |a, h| a.wrapping_add(*h)),
            hashes,
            version: 0,
            current: None,
            fact_cache: FxHashMap::default(),
            built: vec![None; n_dyn],
            patched: 0,
            names_extend: false,
        };
        let v0 = p.compile_now();
        // the load's figure includes the rules' compile
        p.current = Some(Arc::new(Snapshot {
            version: v0.version,
            program: v0.program.clone(),
            compile_ms: t0.elapsed().as_secs_f64() * 1e3,
        }));
        let mut failed = false;
        for d in cdiags {
            match d.kind {
                DiagKind::UndefinedPredicate { .. } => match unknown {
                    UnknownPolicy::Warning => diags.push(d),
                    UnknownPolicy::Silent => {}
                    UnknownPolicy::Error => {
                        failed = true;
                        diags.push(Diagnostic {
                            severity: Severity::Error,
                            ..d
                        });
                    }
                },
                _ => {
                    failed |= d.is_error();
                    diags.push(d);
                }
            }
        }
        if failed {
            return Err(diags);
        }
        Ok((p, diags))
    }

    /// Like [`DynProgram::load`] for a text without includes and default options.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn load_str(
        name: &str,
        text: &str,
        dynamic: &[&str],
    ) -> Result<DynProgram, Vec<Diagnostic>> {
        let d: Vec<String> = dynamic.iter().map(|s| s.to_string()).collect();
        DynProgram::load(name, text, &d, UnknownPolicy::Warning, &NoFiles).map(|(p, _)| p)
    }

    /// Builds the current version (the fact region over the compiled rules) and makes it
    /// current.
    fn compile_now(&mut self) -> Arc<Snapshot> {
        let t0 = Instant::now();
        self.names.ensure(&self.base, &self.tables);
        let program = match self.patch_current() {
            Some(p) => {
                self.patched += 1;
                p
            }
            None => build_version_named(&self.base, &self.names, &self.tables, self.dual_opts),
        };
        for b in &mut self.built {
            *b = None;
        }
        self.names_extend = self.names.absorb(&program);
        let snap = Arc::new(Snapshot {
            version: self.version,
            program: Arc::new(program),
            compile_ms: t0.elapsed().as_secs_f64() * 1e3,
        });
        self.current = Some(snap.clone());
        snap
    }

    /// The current snapshot's program edited into the version of the current tables
    /// ([`patch_version`]), when no one else holds it and the edit is small. Takes the
    /// current snapshot either way.
    fn patch_current(&mut self) -> Option<CompiledProgram> {
        if !self.can_patch() {
            return None;
        }
        let snap = Arc::try_unwrap(self.current.take()?).ok()?;
        let mut prog = Arc::try_unwrap(snap.program).ok()?;
        let prev: Vec<&[TableFact]> = self
            .built
            .iter()
            .zip(&self.tables)
            .map(|(b, t)| b.as_deref().unwrap_or(t))
            .collect();
        // the same number of facts everywhere: every id stays (the cheaper edit)
        let edit = if prev
            .iter()
            .zip(&self.tables)
            .all(|(p, t)| p.len() == t.len())
        {
            patch_version
        } else {
            rebuild_version
        };
        edit(
            &mut prog,
            &self.base,
            &self.names,
            self.names_extend,
            &prev,
            &self.tables,
            self.dual_opts,
        )
        .then_some(prog)
    }

    /// True when the next version can be made from the current snapshot's program (if no
    /// one else holds it then) instead of from the rules and tables alone
    /// ([`patch_version`], [`rebuild_version`]).
    pub fn can_patch(&self) -> bool {
        self.current.is_some() && self.names_extend
    }

    /// Notes table `i` as the current snapshot has it, before its first change since.
    fn keep_built(&mut self, i: usize, take: bool) {
        if self.built[i].is_none() {
            self.built[i] = Some(if take {
                std::mem::take(&mut self.tables[i])
            } else {
                self.tables[i].clone()
            });
        }
    }

    /// Builds the program of the current tables now, without caching it (what a fact
    /// change costs at the next query; for benches and tests).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn build_version(&mut self) -> CompiledProgram {
        self.names.ensure(&self.base, &self.tables);
        let program = build_version_named(&self.base, &self.names, &self.tables, self.dual_opts);
        self.names.absorb(&program);
        program
    }

    /// The compiled rules shared by every version (empty fact tables).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn base(&self) -> &Arc<CompiledProgram> {
        &self.base
    }

    /// The compiled rules, shared by every version (what a holder of the current version
    /// can hold instead while the next one is made, so that it can be patched in place).
    pub(crate) fn shared_base(&self) -> Arc<CompiledProgram> {
        self.base.clone()
    }

    /// The current fact version (0 after load, +1 per accepted change).
    pub fn version(&self) -> u64 {
        self.version
    }

    /// The dynamic predicates, as `name/arity`.
    pub fn dynamic(&self) -> Vec<String> {
        self.dynamic.iter().map(indicator).collect()
    }

    /// The program's own query (`?- Q.` in the load text), if any.
    pub fn own_query(&self) -> Option<&Query> {
        self.query.as_ref()
    }

    /// The checksum of the fact tables (`vecsra_proto::Checksum`): the wrapping sum of the
    /// [`fact_hash`] of every table fact.
    pub fn checksum(&self) -> u64 {
        self.checksum
    }

    /// Number of table facts, over all dynamic predicates.
    pub fn fact_count(&self) -> usize {
        self.tables.iter().map(Vec::len).sum()
    }

    /// How many versions were made by editing the previous one in place (the others were
    /// built from the rules and the tables).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn patched_versions(&self) -> u64 {
        self.patched
    }

    /// True when a fact change since the last [`DynProgram::snapshot`] makes the next one
    /// build a new version.
    pub fn is_stale(&self) -> bool {
        self.current
            .as_ref()
            .is_none_or(|s| s.version != self.version)
    }

    /// The compiled program of the current version (compiled now if a change made the
    /// previous one stale). The snapshot stays valid after later changes.
    pub fn snapshot(&mut self) -> Arc<Snapshot> {
        match &self.current {
            Some(s) if s.version == self.version => s.clone(),
            _ => self.compile_now(),
        }
    }

    fn slot(&self, k: &(String, u32), at: Option<String>) -> Result<usize, FactsError> {
        self.dynamic
            .iter()
            .position(|d| d == k)
            .ok_or_else(|| FactsError::NotDynamic {
                pred: indicator(k),
                at,
            })
    }

    /// Reads a fact text: every clause must be a fact of a dynamic predicate. Texts of
    /// plain facts only are read through the fact cache ([`DynProgram::read_plain_facts`]),
    /// others by the general reader, with the same result.
    fn read_facts(&mut self, what: &str, text: &str) -> Result<Vec<ReadFact>, FactsError> {
        if let Some(v) = self.read_plain_facts(what, text) {
            return Ok(v);
        }
        Ok(self
            .read_facts_general(what, text)?
            .into_iter()
            .map(|(i, r)| {
                let h = fact_hash(clause_at(text, r.pos.offset as usize));
                (i, TableFact::new(r), h)
            })
            .collect())
    }

    /// Reads `text` when each of its clauses is a plain fact (`syntax::fastfact`) of a
    /// dynamic predicate, each either found in the fact cache by its text or read by the
    /// fast path and checked and rewritten as `parse_program_with` does (then cached);
    /// `None` otherwise (nothing is lost: the caller reads the text again in general).
    ///
    /// A clause is looked up from its first byte through the first `.`, when a layout
    /// character or the end of the text follows: the fast path reads exactly those bytes
    /// to the same fact, whatever precedes and follows them.
    fn read_plain_facts(&mut self, what: &str, text: &str) -> Option<Vec<ReadFact>> {
        let file: Arc<str> = Arc::from(what);
        let b = text.as_bytes();
        let ops = reader_ops();
        let mut out = Vec::new();
        let mut at = At {
            pos: 0,
            line: 1,
            col: 1,
        };
        loop {
            // layout, as the fast path skips it
            while at.pos < b.len() && is_layout(b[at.pos]) {
                if b[at.pos] == b'\n' {
                    at.line += 1;
                    at.col = 1;
                } else {
                    at.col += 1;
                }
                at.pos += 1;
            }
            if at.pos == b.len() {
                return Some(out);
            }
            let pos = SrcPos {
                file: file.clone(),
                line: at.line,
                col: at.col,
                offset: at.pos as u32,
            };
            let end = b[at.pos..].iter().position(|&c| c == b'.')? + at.pos + 1;
            let key = &text[at.pos..end];
            if (end == b.len() || is_layout(b[end]))
                && let Some(c) = self.fact_cache.get(key)
            {
                // cached keys are ASCII without newlines: one column per byte
                out.push((
                    c.slot,
                    TableFact {
                        rule: c.rule.clone(),
                        pos,
                    },
                    c.hash,
                ));
                at.col += key.len() as u32;
                at.pos = end;
                continue;
            }
            let (term, _, next) = try_fact(text, at, ops)?;
            let rule = crate::program::fact_rule(ReadClause {
                term,
                pos: pos.clone(),
                var_names: Vec::new(),
            })?;
            let k = key_of(rule.head.as_ref()?);
            let slot = self.dynamic.iter().position(|d| *d == k)?;
            let rule = Arc::new(rule);
            // a fast fact has no `.` before its end: `key` is the whole clause
            let hash = fact_hash(&text[at.pos..next.pos.max(at.pos)]);
            if next.pos == end && !key.contains('\n') {
                self.fact_cache.insert(
                    key.into(),
                    CachedFact {
                        slot,
                        rule: rule.clone(),
                        hash,
                    },
                );
            }
            out.push((slot, TableFact { rule, pos }, hash));
            at = next;
        }
    }

    /// Drops the cached facts no table holds when the cache has grown well beyond the
    /// tables.
    fn trim_fact_cache(&mut self) {
        if self.fact_cache.len() > 2 * self.fact_count() + CACHE_SLACK {
            self.fact_cache
                .retain(|_, c| Arc::strong_count(&c.rule) > 1);
        }
    }

    /// [`DynProgram::read_facts`] by the general reader.
    fn read_facts_general(&self, what: &str, text: &str) -> Result<Vec<(usize, Rule)>, FactsError> {
        let (p, diags) = parse_program_with(what, text, &NoFiles);
        let mut errs: Vec<Diagnostic> = diags.into_iter().filter(Diagnostic::is_error).collect();
        if let Some(q) = &p.query {
            errs.push(Diagnostic::error(
                DiagKind::Unsupported,
                Some(q.pos.clone()),
                "a fact text cannot contain a query",
            ));
        }
        if !p.show.is_empty()
            || !p.preds.is_empty()
            || !p.abducibles.is_empty()
            || !p.dynamic.is_empty()
        {
            errs.push(Diagnostic::error(
                DiagKind::InvalidDirective,
                None,
                "a fact text cannot contain directives",
            ));
        }
        let mut out = Vec::with_capacity(p.rules.len());
        for r in p.rules {
            match &r.head {
                Some(h) if r.body.is_empty() => {
                    let i = self.slot(&key_of(h), Some(r.pos.to_string()))?;
                    out.push((i, r));
                }
                _ => errs.push(Diagnostic::error(
                    DiagKind::Unsupported,
                    Some(r.pos.clone()),
                    "only facts can be changed: rules and denials are fixed at load",
                )),
            }
        }
        if !errs.is_empty() {
            return Err(FactsError::Text(errs));
        }
        Ok(out)
    }

    /// Applies one change, atomically: the predicates of `replace` lose all their facts and
    /// get those of `text`; then `remove`'s facts (each every identical fact, variables
    /// compared by position) are deleted and `add`'s facts are appended. Facts in `text`
    /// must belong to `replace` predicates. Bumps the version. Returns the number of facts
    /// the changed predicates hold afterwards.
    pub fn change_facts(
        &mut self,
        replace: &[String],
        text: Option<&str>,
        add: Option<&str>,
        remove: Option<&str>,
    ) -> Result<usize, FactsError> {
        self.apply(&FactEdit {
            replace,
            text,
            add,
            remove,
            base: None,
            checksum: None,
        })
    }

    /// Applies `edit` ([`DynProgram::change_facts`]), refused when it is against another
    /// version than the current one (`base`) or would leave the tables with another
    /// checksum than `checksum`. Either way, when it fails nothing changes. Its cost is in
    /// the facts of the predicates it changes (their tables are copied and edited, each
    /// `remove` a hash lookup), not in the facts of the others.
    pub fn apply(&mut self, edit: &FactEdit<'_>) -> Result<usize, FactsError> {
        if let Some(base) = edit.base
            && base != self.version
        {
            return Err(FactsError::VersionMismatch {
                base,
                current: self.version,
            });
        }
        let mut repl = Vec::new();
        for r in edit.replace {
            let k = parse_indicator(r).ok_or_else(|| FactsError::BadIndicator(r.clone()))?;
            let i = self.slot(&k, None)?;
            if !repl.contains(&i) {
                repl.push(i);
            }
        }
        let new = match edit.text {
            Some(t) => self.read_facts("facts", t)?,
            None => Vec::new(),
        };
        for (i, r, _) in &new {
            if !repl.contains(i) {
                return Err(FactsError::NotDynamic {
                    pred: format!("{} (not listed in `replace`)", indicator(&self.dynamic[*i])),
                    at: Some(r.pos.to_string()),
                });
            }
        }
        let adds = match edit.add {
            Some(t) => self.read_facts("add", t)?,
            None => Vec::new(),
        };
        let rems = match edit.remove {
            Some(t) => self.read_facts("remove", t)?,
            None => Vec::new(),
        };
        // All read: the new tables of the touched predicates, beside the current ones.
        let mut touched = repl.clone();
        for (i, _, _) in new.iter().chain(&rems).chain(&adds) {
            if !touched.contains(i) {
                touched.push(*i);
            }
        }
        let mut work: Vec<(usize, Vec<TableFact>, Vec<u64>)> = touched
            .iter()
            .map(|&i| {
                if repl.contains(&i) {
                    (i, Vec::new(), Vec::new())
                } else {
                    (i, self.tables[i].clone(), self.hashes[i].clone())
                }
            })
            .collect();
        let slot_of = |work: &[(usize, Vec<TableFact>, Vec<u64>)], i: usize| {
            work.iter().position(|w| w.0 == i).unwrap_or(0)
        };
        for (i, r, h) in new {
            let w = slot_of(&work, i);
            work[w].1.push(r);
            work[w].2.push(h);
        }
        if !rems.is_empty() {
            let mut gone: FxHashMap<usize, rustc_hash::FxHashSet<&Term>> = FxHashMap::default();
            for (i, r, _) in &rems {
                if let Some(h) = r.rule.head.as_ref() {
                    gone.entry(*i).or_default().insert(h);
                }
            }
            for (i, heads) in gone {
                let w = slot_of(&work, i);
                let (_, facts, hs) = &mut work[w];
                let mut keep = facts.iter().map(|f| {
                    f.rule
                        .head
                        .as_ref()
                        .is_none_or(|h| !heads.contains(h))
                });
                let keep: Vec<bool> = keep.by_ref().collect();
                let mut k = keep.iter();
                facts.retain(|_| *k.next().unwrap_or(&true));
                let mut k = keep.iter();
                hs.retain(|_| *k.next().unwrap_or(&true));
            }
        }
        for (i, r, h) in adds {
            let w = slot_of(&work, i);
            work[w].1.push(r);
            work[w].2.push(h);
        }
        let sum = |v: &[u64]| v.iter().fold(0u64, |a, h| a.wrapping_add(*h));
        let mut checksum = self.checksum;
        for (i, _, hs) in &work {
            checksum = checksum
                .wrapping_sub(sum(&self.hashes[*i]))
                .wrapping_add(sum(hs));
        }
        if let Some(expected) = edit.checksum
            && expected != checksum
        {
            return Err(FactsError::ChecksumMismatch {
                expected,
                actual: checksum,
            });
        }
        // All checked: commit.
        let mut count = 0;
        for (i, facts, hs) in work {
            self.keep_built(i, true);
            count += facts.len();
            self.tables[i] = facts;
            self.hashes[i] = hs;
        }
        self.checksum = checksum;
        self.version += 1;
        self.trim_fact_cache();
        Ok(count)
    }

    /// Replaces all facts of `pred` (`name/arity`) by those of `text` (docs/scasp-engine.md §6.7
    /// `replace_facts`).
    pub fn replace_facts(&mut self, pred: &str, text: &str) -> Result<usize, FactsError> {
        self.change_facts(&[pred.to_string()], Some(text), None, None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compile::code::Polarity;

    const KB: &str = "cur(a).\ncur(b).\nok(X) :- cur(X).\nok(z) :- true.\nq(X) :- not cur(X).\n";

    fn clauses(p: &DynProgram, name: &str, arity: u32) -> usize {
        let s = p.current.as_ref().unwrap();
        let id = s
            .program
            .lookup_pred_named(name, arity, Polarity::Pos)
            .unwrap();
        s.program.pred(id).clauses.len()
    }

    #[test]
    fn indicators() {
        assert_eq!(parse_indicator("curr_x/1"), Some(("curr_x".into(), 1)));
        assert_eq!(parse_indicator("'-p'/2"), Some(("-p".into(), 2)));
        assert_eq!(parse_indicator("p"), None);
        assert_eq!(parse_indicator("/1"), None);
        assert_eq!(parse_indicator("p/x"), None);
    }

    #[test]
    fn swaps_bump_versions_and_keep_old_snapshots() {
        let mut p = DynProgram::load_str("kb", KB, &["cur/1"]).unwrap();
        assert_eq!(p.fact_count(), 2);
        let s0 = p.snapshot();
        assert_eq!(s0.version, 0);
        assert_eq!(clauses(&p, "cur", 1), 2);
        assert_eq!(
            p.replace_facts("cur/1", "cur(c). cur(d). cur(e).").unwrap(),
            3
        );
        assert_eq!(p.version(), 1);
        let s1 = p.snapshot();
        assert_eq!(s1.version, 1);
        assert_eq!(clauses(&p, "cur", 1), 3);
        // the old snapshot is untouched
        let id = s0
            .program
            .lookup_pred_named("cur", 1, Polarity::Pos)
            .unwrap();
        assert_eq!(s0.program.pred(id).clauses.len(), 2);
        // rules of other predicates are kept
        assert_eq!(clauses(&p, "ok", 1), 2);
        // empty table: still a user predicate
        assert_eq!(p.replace_facts("cur/1", "").unwrap(), 0);
        p.snapshot();
        assert_eq!(clauses(&p, "cur", 1), 0);
        let id = p
            .snapshot()
            .program
            .lookup_pred_named("cur", 1, Polarity::Pos)
            .unwrap();
        assert!(p.snapshot().program.pred(id).dynamic);
    }

    #[test]
    fn versions_share_the_rules_and_intern_nothing_twice() {
        let mut p = DynProgram::load_str("kb", KB, &["cur/1"]).unwrap();
        assert_eq!(p.base().symbols.extension_len(), 0);
        let s0 = p.snapshot();
        // `a` and `b` occur only in facts
        assert_eq!(s0.program.symbols.extension_len(), 2);
        p.replace_facts("cur/1", "cur(a). cur(b). cur(c).").unwrap();
        let s1 = p.snapshot();
        // only `c` is new: `a`, `b` and the third row's name are interned once for all
        assert_eq!(s1.program.symbols.extension_len(), 1);
        p.replace_facts("cur/1", "cur(c). cur(b). cur(a).").unwrap();
        let s2 = p.snapshot();
        assert_eq!(s2.program.symbols.extension_len(), 0);
        assert!(Arc::ptr_eq(&s0.program.clauses, &s2.program.clauses));
        assert!(Arc::ptr_eq(&s0.program.preds, &s2.program.preds));
        let id = s2
            .program
            .lookup_pred_named("cur", 1, Polarity::Pos)
            .unwrap();
        assert_eq!(s2.program.pred(id).clauses.len(), 3);
        // the rules of `ok/1` and `q/1` are the base's
        let ok = s2
            .program
            .lookup_pred_named("ok", 1, Polarity::Pos)
            .unwrap();
        assert_eq!(s2.program.pred(ok).clauses, p.base().pred(ok).clauses);
    }

    #[test]
    fn fact_duals_are_generated_only_for_the_rows_that_run() {
        use crate::compile::compile_query;
        use crate::solve::{Machine, MachineOptions, Stop};
        let mut p = DynProgram::load_str("kb", "q(Y) :- not at(b3, Y).\n", &["at/2"]).unwrap();
        let facts: String = (0..10).map(|i| format!("at(b{i}, {i}).\n")).collect();
        p.replace_facts("at/2", &facts).unwrap();
        let s = p.snapshot();
        let q = crate::program::parse_query("q", "q(Y)").unwrap();
        let (qt, _) = compile_query(&s.program, &q, true, false).unwrap();
        let mut m = Machine::new(
            s.program.clone(),
            std::sync::Arc::new(qt),
            MachineOptions::default(),
        );
        assert_eq!(m.next_answer(), Stop::Answer);
        let a = crate::justify::build_answer(&m);
        let names = crate::output::model::Names::new(&a, false, false);
        let y = &a.bindings[0].1;
        assert_eq!(names.term(y), "Y | {Y ∉ [3]}");
        let r = s.program.region.as_ref().unwrap();
        assert_eq!(r.lazy_rows.len(), 10);
        let generated: Vec<bool> = r.lazy_rows.iter().map(|l| l.generated()).collect();
        let mut want = vec![false; 10];
        want[3] = true;
        assert_eq!(generated, want);
    }

    #[test]
    fn add_remove_and_errors_are_atomic() {
        let mut p = DynProgram::load_str("kb", KB, &["cur/1"]).unwrap();
        assert_eq!(
            p.change_facts(&[], None, Some("cur(c)."), Some("cur(a)."))
                .unwrap(),
            2
        );
        assert_eq!(p.version(), 1);
        let before = p.fact_count();
        let e = p.change_facts(&[], None, Some("ok(q)."), None).unwrap_err();
        assert!(matches!(e, FactsError::NotDynamic { .. }), "{e:?}");
        let e = p
            .change_facts(&[], None, Some("cur(X) :- ok(X)."), None)
            .unwrap_err();
        assert!(matches!(e, FactsError::Text(_)));
        let e = p
            .change_facts(&["cur/1".into()], Some("cur(a"), None, None)
            .unwrap_err();
        assert!(
            matches!(e, FactsError::Text(ref d) if d[0].kind == DiagKind::Syntax),
            "{e:?}"
        );
        let e = p
            .change_facts(&["ok/1".into()], Some(""), None, None)
            .unwrap_err();
        assert!(e.to_string().contains("ok/1"), "{e}");
        let e = p
            .change_facts(
                &["cur/1".into()],
                Some("cur(a). "),
                Some("cur(b)."),
                Some("nope(1)."),
            )
            .unwrap_err();
        assert!(matches!(e, FactsError::NotDynamic { .. }));
        assert_eq!(p.fact_count(), before);
        assert_eq!(p.version(), 1);
    }

    /// The rows of every table: head, body, variable names, generated flag, position.
    type Row = (Option<Term>, Vec<Term>, Vec<Arc<str>>, bool, SrcPos);

    #[test]
    fn deltas_against_a_version_and_a_checksum() {
        use vecsra_proto::Checksum;
        let mut p = DynProgram::load_str("t", "ok(X) :- cur(X).\n", &["cur/1"]).unwrap();
        assert_eq!(p.checksum(), 0);
        let sum = |lines: &[&str]| lines.iter().fold(Checksum::EMPTY, |c, l| c.with(l)).0;
        let edit = |text, base, checksum| FactEdit {
            replace: &[],
            text: None,
            add: Some(text),
            remove: None,
            base,
            checksum,
        };
        p.apply(&edit("cur(a).\ncur(b).\n", Some(0), Some(sum(&["cur(a).", "cur(b)."]))))
            .unwrap();
        assert_eq!(p.version(), 1);
        assert_eq!(p.checksum(), sum(&["cur(b).", "cur(a)."]));
        // another base, or a checksum the change would not give: refused, nothing changed
        let e = p.apply(&edit("cur(c).", Some(0), None)).unwrap_err();
        assert_eq!(
            e,
            FactsError::VersionMismatch {
                base: 0,
                current: 1
            }
        );
        let e = p.apply(&edit("cur(c).", Some(1), Some(7))).unwrap_err();
        assert!(matches!(e, FactsError::ChecksumMismatch { expected: 7, .. }), "{e}");
        assert_eq!((p.version(), p.fact_count()), (1, 2));
        // deleted before appended: `a` goes to the end, as a full send of `b, a` puts it
        p.apply(&FactEdit {
            remove: Some("cur(a).\n"),
            ..edit("cur(a).\n", Some(1), Some(sum(&["cur(a).", "cur(b)."])))
        })
        .unwrap();
        // (a fact's source position is in the text it came in: not compared)
        let unplaced = |s: String| {
            s.split(',')
                .filter(|f| !f.contains("\"source_file\"") && !f.contains("\"source_line\""))
                .collect::<Vec<_>>()
                .join(",")
        };
        assert_eq!(unplaced(answers_json(&mut p, "ok(X)")), {
            let mut q = DynProgram::load_str("t", "ok(X) :- cur(X).\n", &["cur/1"]).unwrap();
            q.replace_facts("cur/1", "cur(b).\ncur(a).\n").unwrap();
            unplaced(answers_json(&mut q, "ok(X)"))
        });
        // a fact text's facts hash as the client hashes its lines
        let mut q = DynProgram::load_str("t", "ok(X) :- cur(X).\n", &["cur/1"]).unwrap();
        q.replace_facts("cur/1", "cur(b).  cur('a b').\n").unwrap();
        assert_eq!(q.checksum(), sum(&["cur(b).", "cur('a b')."]));
        q.replace_facts("cur/1", "cur(\"s\"). cur(1.5).\n").unwrap();
        assert_eq!(q.checksum(), sum(&["cur(\"s\").", "cur(1.5)."]));
    }

    fn rows(p: &DynProgram) -> Vec<Vec<Row>> {
        p.tables
            .iter()
            .map(|t| {
                t.iter()
                    .map(|f| {
                        let r = &*f.rule;
                        (
                            r.head.clone(),
                            r.body.clone(),
                            r.var_names.clone(),
                            r.generated,
                            f.pos.clone(),
                        )
                    })
                    .collect()
            })
            .collect()
    }

    /// `replace` of `preds` by `text` with the general reader only (no fact cache): what
    /// the change was before the cache.
    fn change_general(p: &mut DynProgram, preds: &[&str], text: &str) -> Result<(), FactsError> {
        let new = p.read_facts_general("facts", text)?;
        for d in preds {
            let i = p.slot(&parse_indicator(d).unwrap(), None)?;
            p.tables[i].clear();
        }
        for (i, r) in new {
            p.tables[i].push(TableFact::new(r));
        }
        p.version += 1;
        // the next version is built afresh (never an edit of this one)
        p.current = None;
        Ok(())
    }

    /// Every answer of `q` on the current version, as the CLI's `--json` with the `--long`
    /// tree (source positions included).
    fn answers_json(p: &mut DynProgram, q: &str) -> String {
        use crate::compile::compile_query;
        use crate::output::TreeMode;
        use crate::solve::{Machine, MachineOptions, Stop};
        let s = p.snapshot();
        let q = crate::program::parse_query("q", q).unwrap();
        let (qt, ext) = compile_query(&s.program, &q, true, false).unwrap();
        let prog = match ext {
            None => s.program.clone(),
            Some(symbols) => Arc::new(CompiledProgram {
                symbols,
                ..(*s.program).clone()
            }),
        };
        let mut m = Machine::new(prog, Arc::new(qt), MachineOptions::default());
        let mut out = Vec::new();
        for n in 1..=20 {
            if m.next_answer() != Stop::Answer {
                break;
            }
            let a = crate::justify::build_answer(&m);
            out.push(crate::output::json::answer_json(n, &a, true, TreeMode::Long).to_string());
        }
        out.join("\n")
    }

    const ROWS_KB: &str = "near(X) :- at(X, Y), Y < 3.\nfar(X) :- item(X), not at(X, 0).\n\
                           item(a). item(b). item(c). item(d).\nedge(X, Y) :- link(X, Y).\n";

    #[test]
    fn cached_rows_read_exactly_as_the_general_reader() {
        let texts = [
            "at(a, 1).\nat(b, 2).\nat(c, 0).\nlink(a, b).\n",
            // reordered, duplicated, one removed, one new
            "link(a, b).\nat(c, 0).\nat(a, 1).\nat(a, 1).\nat(d, 5).\n",
            // other layout: same clause texts at other lines and columns
            "  at(d, 5).   at(c, 0).\n\n\tlink(a, b). at(a, 1).",
            // a clause split over lines (not cached) and one at the end without newline
            "at(a,\n 1).\nat(b, 2). at(c, 0).",
            // a comment, a variable, a quoted atom: the general reader reads the text
            "at(a, 1). % comment\nat(b, 2).\n",
            "at(X, 7).\nat(b, 2).\n",
            "at('b', 2).\nat(a, 1).\n",
            "/* at(c, 0).\n */ at(a, 1).\n",
            // numbers and negative numbers, nested compounds
            "at(a, -1).\nat(b, 20).\nlink(f(a), g(h(b))).\n",
            "at(a, -1).\nlink(f(a), g(h(b))).\nat(b, 20).\n",
            "",
            "at(c, 0).\n",
        ];
        let preds = ["at/2", "link/2"];
        let mut cached = DynProgram::load_str("kb", ROWS_KB, &preds).unwrap();
        let mut general = DynProgram::load_str("kb", ROWS_KB, &preds).unwrap();
        for round in 0..2 {
            for t in texts {
                let ps: Vec<String> = preds.iter().map(|s| s.to_string()).collect();
                cached.change_facts(&ps, Some(t), None, None).unwrap();
                change_general(&mut general, &preds, t).unwrap();
                assert_eq!(rows(&cached), rows(&general), "round {round}: {t:?}");
                for q in [
                    "near(X)",
                    "far(X)",
                    "not at(a, Y)",
                    "edge(X, Y)",
                    "at(X, Y)",
                ] {
                    assert_eq!(
                        answers_json(&mut cached, q),
                        answers_json(&mut general, q),
                        "round {round}: {t:?} ?- {q}"
                    );
                }
            }
        }
        // the plain clause texts are cached once each
        assert!(cached.fact_cache.contains_key("at(a, 1)."));
        assert!(cached.fact_cache.contains_key("link(f(a), g(h(b)))."));
        assert!(!cached.fact_cache.keys().any(|k| k.contains('\n')));
    }

    #[test]
    fn cached_rows_keep_the_errors_of_the_general_reader() {
        let preds: Vec<String> = ["at/2".to_string()].into();
        let mut p = DynProgram::load_str("kb", ROWS_KB, &["at/2", "link/2"]).unwrap();
        p.change_facts(&preds, Some("at(a, 1).\nat(b, 2).\n"), None, None)
            .unwrap();
        let before = rows(&p);
        for bad in [
            // a cached text followed by something that is not layout
            "at(a, 1).5\n",
            "at(a, 1).at(b, 2).x",
            // a fact of a predicate that is not dynamic, after cached ones
            "at(a, 1).\nitem(e).\n",
            // a fact of a dynamic predicate not listed in `replace`
            "at(a, 1).\nlink(a, b).\n",
            // a rule
            "at(a, 1).\nat(X, 2) :- item(X).\n",
            "at(a, 1",
        ] {
            let e = p.change_facts(&preds, Some(bad), None, None).unwrap_err();
            let q = DynProgram::load_str("kb", ROWS_KB, &["at/2", "link/2"]).unwrap();
            let want = match q.read_facts_general("facts", bad) {
                Err(e) => e,
                Ok(v) => {
                    let (i, r) = &v[v.iter().position(|(i, _)| *i != 0).unwrap()];
                    FactsError::NotDynamic {
                        pred: format!("{} (not listed in `replace`)", indicator(&q.dynamic[*i])),
                        at: Some(r.pos.to_string()),
                    }
                }
            };
            assert_eq!(e, want, "{bad:?}");
            assert_eq!(rows(&p), before, "{bad:?}");
        }
        // add and remove go through the cache too
        p.change_facts(&[], None, Some("at(c, 3).\nat(a, 1).\n"), Some("at(b, 2)."))
            .unwrap();
        let heads: Vec<String> = p.tables[0]
            .iter()
            .map(|f| format!("{:?}", f.rule.head.as_ref().unwrap().args()[0]))
            .collect();
        let want: Vec<String> = ["a", "c", "a"]
            .iter()
            .map(|a| format!("{:?}", Term::atom(a)))
            .collect();
        assert_eq!(heads, want);
    }

    /// Everything a version holds, in a canonical text (maps sorted).
    fn fingerprint(p: &CompiledProgram) -> String {
        use crate::compile::code::PredId;
        use std::fmt::Write;
        let sorted = |mut v: Vec<String>| {
            v.sort();
            v
        };
        let mut out = String::new();
        let r = p.region.as_ref().unwrap();
        writeln!(
            out,
            "syms {} {} over {} {} {}",
            p.symbols.len(),
            p.symbols.functor_count(),
            r.n_over,
            r.base_preds,
            r.base_clauses
        )
        .unwrap();
        for i in 0..p.symbols.len() {
            writeln!(out, "{}", p.symbols.name(crate::symbols::Sym(i as u32))).unwrap();
        }
        for i in 0..p.pred_count() {
            let pr = p.pred(PredId(i as u32));
            let keys = sorted(
                pr.index
                    .by_key
                    .iter()
                    .map(|(k, v)| format!("{k:?}={v:?}"))
                    .collect(),
            );
            writeln!(
                out,
                "pred {i} {:?} {:?} {:?} {:?} ix {} {keys:?} {:?} {} {:?} {} {:?} {} {} {}",
                pr.fun,
                pr.polarity,
                pr.kind,
                pr.clauses,
                pr.index.enabled,
                pr.index.var_clauses,
                pr.is_user,
                pr.printed_name,
                pr.dynamic,
                pr.complement,
                pr.auxiliary,
                pr.slot,
                pr.lazy_row
            )
            .unwrap();
        }
        for (j, c) in r.clauses.iter().enumerate() {
            writeln!(out, "clause {j} {c:?}").unwrap();
        }
        for (j, l) in r.lazy_rows.iter().enumerate() {
            writeln!(
                out,
                "lazy {j} {:?} {:?} {:?} {} {:?}",
                l.row, l.fact, l.first, l.plain, l.key
            )
            .unwrap();
        }
        writeln!(out, "lazy_of {:?}", r.lazy_of).unwrap();
        // the rows' clauses (generated here when they were not yet)
        for k in 0..r.lazy_of.len() as u32 {
            let id = crate::compile::code::ClauseId(crate::compile::code::LAZY_FIRST + k);
            writeln!(out, "lazy clause {k} {:?}", p.clause(id)).unwrap();
        }
        let pbf = sorted(
            r.pred_by_fun
                .iter()
                .map(|(k, v)| format!("{k:?}={v:?}"))
                .collect(),
        );
        writeln!(out, "by_fun {pbf:?}").unwrap();
        let ground = sorted(
            r.facts
                .ground
                .iter()
                .map(|(d, t)| {
                    let t = sorted(t.iter().map(|(h, v)| format!("{h}={v:?}")).collect());
                    format!("{d:?}: {t:?}")
                })
                .collect(),
        );
        writeln!(out, "ground {ground:?}").unwrap();
        let skip = sorted(
            r.facts
                .skip
                .iter()
                .map(|(d, s)| {
                    let k = sorted(
                        s.by_key
                            .iter()
                            .map(|(k, v)| format!("{k:?}={v:?}"))
                            .collect(),
                    );
                    format!(
                        "{d:?}: {:?} {} {k:?} {:?} {:?}",
                        s.clause, s.rows, s.always, s.row_key
                    )
                })
                .collect(),
        );
        writeln!(out, "skip {skip:?}").unwrap();
        out
    }

    #[test]
    fn versions_edited_in_place_equal_fresh_builds() {
        let preds = ["at/2", "link/2"];
        let ps: Vec<String> = preds.iter().map(|s| s.to_string()).collect();
        let mut p = DynProgram::load_str("kb", ROWS_KB, &preds).unwrap();
        let mut general = DynProgram::load_str("kb", ROWS_KB, &preds).unwrap();
        let texts = [
            "at(a, 1).\nat(b, 2).\nat(c, 0).\nlink(a, b).\n",
            // one row changed
            "at(a, 1).\nat(b, 5).\nat(c, 0).\nlink(a, b).\n",
            // a new atom
            "at(a, 1).\nat(b, 5).\nat(d, 0).\nlink(a, b).\n",
            // the same rows elsewhere in the text: positions only
            "\n\nat(a, 1).   at(b, 5).\nat(d, 0).\n\n  link(a, b).\n",
            // back, and a compound first argument
            "at(a, 1).\nat(b, 5).\nat(d, 0).\nlink(f(x), b).\n",
            // rows swapped
            "at(d, 0).\nat(a, 1).\nat(b, 5).\nlink(f(x), b).\n",
            // a variable: another dual shape (built afresh)
            "at(X, 1).\nat(a, 1).\nat(b, 5).\nlink(f(x), b).\n",
            "at(c, 1).\nat(a, 1).\nat(b, 5).\nlink(f(x), b).\n",
            // fewer rows (built afresh), then edits again
            "at(c, 1).\nlink(a, a).\n",
            "at(e, 1).\nlink(a, a).\n",
            "at(e, 1).\nlink(a, e).\n",
            "at(e, 1).\nlink(a, e).\n",
        ];
        for round in 0..2 {
            for t in texts {
                p.change_facts(&ps, Some(t), None, None).unwrap();
                change_general(&mut general, &preds, t).unwrap();
                let s = p.snapshot();
                let fresh = p.build_version();
                assert_eq!(
                    fingerprint(&s.program),
                    fingerprint(&fresh),
                    "round {round}: {t:?}"
                );
                drop((s, fresh));
                // queries run (and generate the rows' duals) between versions
                for q in [
                    "near(X)",
                    "far(X)",
                    "not at(a, Y)",
                    "not at(X, 5)",
                    "edge(X, Y)",
                ] {
                    assert_eq!(
                        answers_json(&mut p, q),
                        answers_json(&mut general, q),
                        "round {round}: {t:?} ?- {q}"
                    );
                }
            }
        }
        assert!(p.patched_versions() >= 12, "{}", p.patched_versions());
        assert_eq!(general.patched_versions(), 0);
        // a version someone still holds is never edited
        p.replace_facts("at/2", "at(a, 1).\nat(e, 2).\n").unwrap();
        let held = p.snapshot();
        let before = fingerprint(&held.program);
        let n = p.patched_versions();
        p.replace_facts("at/2", "at(a, 1).\nat(e, 3).\n").unwrap();
        let next = p.snapshot();
        assert_eq!(p.patched_versions(), n);
        assert_eq!(fingerprint(&held.program), before);
        assert_ne!(fingerprint(&next.program), before);
    }

    #[test]
    fn versions_made_from_the_previous_one_equal_fresh_builds_under_random_edits() {
        // a dynamic predicate with a rule of its own, one without a dual use, --plaindual
        let kb = format!("{ROWS_KB}link(X, X) :- item(X).\nuse(X) :- not link(X, b).\n");
        for plain in [false, true] {
            let preds = ["at/2", "link/2", "mark/1"];
            let dynamic: Vec<String> = preds.iter().map(|s| s.to_string()).collect();
            let load = || {
                DynProgram::load_sources_with(
                    &[("kb".to_string(), kb.clone())],
                    &dynamic,
                    UnknownPolicy::Silent,
                    &NoFiles,
                    plain,
                )
                .unwrap()
                .0
            };
            let (mut p, mut general) = (load(), load());
            let pool = [
                "at(a, 1).",
                "at(b, 2).",
                "at(c, 0).",
                "at(d, 5).",
                "at(a, 7).",
                "at(X, 1).",
                "at(f(a), 2).",
                "link(a, b).",
                "link(b, c).",
                "link(f(x), b).",
                "link(X, c).",
                "mark(a).",
                "mark(b).",
                "mark(n0).",
            ];
            let mut seed = 12345u64;
            let mut next = |m: u64| {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 33) % m
            };
            for step in 0..80 {
                // replace two or all three predicates
                let which: Vec<String> = match next(3) {
                    0 => dynamic.clone(),
                    1 => vec!["at/2".into(), "link/2".into()],
                    _ => vec!["mark/1".into(), "at/2".into()],
                };
                let n = next(9) as usize;
                let mut text = String::new();
                for _ in 0..n {
                    // now and then a fresh atom
                    let r = if next(7) == 0 {
                        format!("mark(n{}).", next(1000))
                    } else {
                        pool[next(pool.len() as u64) as usize].to_string()
                    };
                    let sep = if next(3) == 0 { ' ' } else { '\n' };
                    if which.iter().any(|w| r.starts_with(&w[..w.len() - 2])) {
                        text.push_str(&r);
                        text.push(sep);
                    }
                }
                let w: Vec<&str> = which.iter().map(String::as_str).collect();
                p.change_facts(&which, Some(&text), None, None).unwrap();
                change_general(&mut general, &w, &text).unwrap();
                let s = p.snapshot();
                let fresh = p.build_version();
                assert_eq!(
                    fingerprint(&s.program),
                    fingerprint(&fresh),
                    "plain {plain} step {step}: {text:?}"
                );
                drop((s, fresh));
                if step % 4 == 0 {
                    for q in ["near(X)", "far(X)", "not at(a, Y)", "use(X)", "edge(X, Y)"] {
                        assert_eq!(
                            answers_json(&mut p, q),
                            answers_json(&mut general, q),
                            "plain {plain} step {step}: {text:?} ?- {q}"
                        );
                    }
                }
            }
            assert!(p.patched_versions() >= 60, "{}", p.patched_versions());
        }
    }

    #[test]
    fn the_fact_cache_keeps_only_what_the_tables_hold() {
        let mut p = DynProgram::load_str("kb", ROWS_KB, &["at/2"]).unwrap();
        let n = 300;
        for v in 0..20 {
            let text: String = (0..n)
                .map(|i| format!("at(o{i}, {}).\n", v * n + i))
                .collect();
            p.replace_facts("at/2", &text).unwrap();
            assert!(p.fact_cache.len() <= 2 * p.fact_count() + CACHE_SLACK + n);
        }
        p.replace_facts("at/2", "").unwrap();
        p.replace_facts("at/2", "").unwrap();
        assert!(
            p.fact_cache.len() <= CACHE_SLACK + n,
            "{}",
            p.fact_cache.len()
        );
    }

    #[test]
    fn load_reports_diagnostics() {
        let e = DynProgram::load_str("kb", "p :- q.\np(", &[]).unwrap_err();
        assert!(
            e.iter()
                .any(|d| d.kind == DiagKind::Syntax && d.pos.is_some())
        );
        let (_, w) =
            DynProgram::load("kb", "p :- q.", &[], UnknownPolicy::Warning, &NoFiles).unwrap();
        assert!(
            w.iter()
                .any(|d| matches!(d.kind, DiagKind::UndefinedPredicate { .. })),
            "{w:?}"
        );
        assert!(DynProgram::load("kb", "p :- q.", &[], UnknownPolicy::Error, &NoFiles).is_err());
        // a dynamic predicate is defined even without facts
        let (_, w) = DynProgram::load(
            "kb",
            "p :- q.",
            &["q/0".into()],
            UnknownPolicy::Warning,
            &NoFiles,
        )
        .unwrap();
        assert!(w.is_empty(), "{w:?}");
    }
}
