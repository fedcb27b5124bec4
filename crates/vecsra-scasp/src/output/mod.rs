//! Printing (docs/scasp-engine.md §4.3–4.5, §5.1–5.4).
//!
//! [`run_query`] is what the command line calls after loading: it solves the query and
//! prints the answers in the selected format (plain text, `--tree`, `--json`, `--human`).

pub mod human;
pub mod json;
pub mod model;
pub mod tree;
pub mod write;

use crate::compile::code::{CompiledProgram, QueryTpl};
use crate::justify::answer_bytes_left;
use crate::solve::machine::LimitReason;
use crate::Status;
use crate::solve::{ForallAlgo, Limits, Machine, MachineOptions};
use crate::syntax::ast::VarId;
use std::io::Write;
use std::sync::Arc;
use std::time::Instant;
pub use tree::TreeMode;

/// Output options of the command line.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// `-sN`: stop after N answers (0 = all).
    pub max_answers: usize,
    /// `--tree` (with its mode) or none.
    pub tree: Option<TreeMode>,
    /// `--json=-`.
    pub json: bool,
    /// `--human`.
    pub human: bool,
    /// `--width` (80 when not given).
    pub width: usize,
    /// `--forall`.
    pub forall: ForallAlgo,
    /// Limits (`--max-steps`, `--timeout`).
    pub limits: Limits,
    /// `--no-probes`.
    pub no_probes: bool,
    /// `--dcc`: dynamic consistency checking (`solve::dcc`).
    pub dcc: bool,
    /// `--max-int-bits` ([`Machine::set_max_int_bits`]).
    pub max_int_bits: u64,
    /// The big-number part of `--max-memory`, in bits ([`Machine::set_max_num_bits`]).
    pub max_num_bits: u64,
    /// The findall part of `--max-memory`, in term nodes
    /// ([`Machine::set_max_findall_nodes`]).
    pub max_findall_nodes: usize,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            max_answers: 0,
            tree: None,
            json: false,
            human: false,
            width: 80,
            forall: ForallAlgo::All,
            limits: Limits::default(),
            no_probes: false,
            dcc: false,
            max_int_bits: crate::arith::MAX_INT_BITS,
            max_num_bits: crate::solve::machine::DEFAULT_MAX_NUM_BITS,
            max_findall_nodes: crate::solve::machine::DEFAULT_MAX_FINDALL_NODES,
        }
    }
}

/// What a builtin's resource limit was, for the CLI's error line.
pub fn limit_text(r: &LimitReason) -> String {
    match r {
        LimitReason::Arith(crate::arith::ArithError::TooLarge(op)) => {
            format!("an integer result of `{op}' would be larger than the bound of --max-int-bits")
        }
        LimitReason::Arith(e) => e.to_string(),
        LimitReason::Findall { nodes } => {
            format!("findall/3 collected more than {nodes} term nodes")
        }
        LimitReason::NumberMemory { bits } => format!(
            "the big numbers of the query hold more than {} MiB; see --max-memory",
            bits / 8 / (1 << 20)
        ),
        LimitReason::AnswerMemory { bytes } => format!(
            "the answer's terms, tree and model would take more than the {} MiB the heap \
             leaves of the memory bound; see --max-memory",
            bytes / (1 << 20)
        ),
    }
}

/// How many times the bytes an answer is counted as in text mode
/// ([`crate::justify::try_build_answer`]) its `--json` form takes: a term node becomes a
/// `serde_json` object of three entries and then its text.
const JSON_COST: u64 = 8;

/// Bytes of one piece of [`BoundedBuf`].
const TEXT_CHUNK: usize = 1 << 20;

/// A text buffer that refuses to grow past its bound, in pieces of [`TEXT_CHUNK`] bytes
/// (no reallocation that would hold the text twice).
struct BoundedBuf {
    chunks: Vec<Vec<u8>>,
    left: u64,
}

impl Write for BoundedBuf {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        if b.len() as u64 > self.left {
            return Err(std::io::Error::other("the text passes the memory bound"));
        }
        self.left -= b.len() as u64;
        let n = b.len();
        let mut b = b;
        while !b.is_empty() {
            if self.chunks.last().is_none_or(|c| c.len() == TEXT_CHUNK) {
                self.chunks.push(Vec::with_capacity(TEXT_CHUNK));
            }
            let c = self.chunks.last_mut().expect("a chunk");
            let k = (TEXT_CHUNK - c.len()).min(b.len());
            c.extend_from_slice(&b[..k]);
            b = &b[k..];
        }
        Ok(n)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// The pieces of the JSON text of `v` (`--width=0`: one line, else pretty, as the oracle prints it), or `None` when the text would pass `limit`
/// bytes (`None`: no bound).
fn bounded_json_text(v: &serde_json::Value, width: usize, limit: Option<u64>) -> Option<Vec<Vec<u8>>> {
    let mut b = BoundedBuf {
        chunks: Vec::new(),
        left: limit.unwrap_or(u64::MAX),
    };
    let r = if width == 0 {
        serde_json::to_writer(&mut b, v)
    } else {
        serde_json::to_writer_pretty(&mut b, v)
    };
    r.ok()?;
    Some(b.chunks)
}

fn query_var_name(q: &QueryTpl, v: VarId) -> Option<String> {
    q.var_names
        .get(v.0 as usize)
        .and_then(|n| n.as_ref())
        .map(|s| s.to_string())
}

/// Solves `query` and prints its answers to `out` (diagnostics to `err`). Returns the exit
/// status (0 after solving, whether or not there are answers).
pub fn run_query(
    prog: Arc<CompiledProgram>,
    query: Arc<QueryTpl>,
    o: &RunOptions,
    out: &mut dyn Write,
    err: &mut dyn Write,
) -> std::io::Result<i32> {
    let start = Instant::now();
    let mut m = Machine::new(
        prog.clone(),
        query.clone(),
        MachineOptions {
            forall: o.forall,
            limits: o.limits.clone(),
            generic_duals: o.tree == Some(TreeMode::Long),
            no_probes: o.no_probes,
        },
    );
    m.set_dcc(o.dcc);
    m.set_max_int_bits(o.max_int_bits);
    m.set_max_num_bits(o.max_num_bits);
    m.set_max_findall_nodes(o.max_findall_nodes);
    let qnames = |v: VarId| query_var_name(&query, v);
    if !o.json {
        let var = |v: VarId| qnames(v).unwrap_or_else(|| "_".into());
        if o.human {
            writeln!(out, "{}", human::query_text(&prog, &query))?;
        } else {
            writeln!(out, "% Query")?;
            writeln!(out, "{}", write::format_query(&query.literals, &var))?;
        }
    }
    let mut n = 0usize;
    let mut json_answers = Vec::new();
    // the solver driver of the library API (`api::Answers`): it stops after `-sN` answers
    let mut answers = crate::api::Answers::drive(prog.clone(), m, o.max_answers);
    if o.json {
        // the JSON answers are all kept until the document is written
        answers.keep_answers(JSON_COST);
    }
    loop {
        let t0 = Instant::now();
        let Some(Ok(answer)) = answers.next() else {
            break;
        };
        n += 1;
        let a = &answer.data;
        let secs = t0.elapsed().as_secs_f64();
        if o.json {
            json_answers.push(json::answer_json(
                n,
                a,
                o.tree.is_some(),
                o.tree.unwrap_or_default(),
            ));
        } else {
            let with_tree = o.tree.is_some();
            let names = model::Names::new(a, with_tree, false);
            writeln!(out, "{}", model::answer_header(n, secs))?;
            if o.human {
                write!(out, "{}", human::answer_text(&prog, a, &names, o.tree))?;
            } else {
                if let Some(mode) = o.tree {
                    writeln!(out, "% Justification")?;
                    writeln!(out, "{}", tree::tree_text(&a.tree, &names, mode))?;
                }
                writeln!(out, "% Model")?;
                writeln!(out, "{}", model::model_table_of(&a.model, &names, o.width))?;
                writeln!(out, "{}", model::bindings_text(a, &names))?;
            }
            writeln!(out)?;
        }
    }
    let mut status = answers.status().unwrap_or(Status::Complete);
    let mut doc_limit = None;
    if o.json {
        let doc = json::document(&query.literals, &qnames, &json_answers);
        // the pretty text indents every level of every term and tree: it is not bounded
        // by the nodes the answers were counted as (cubic in a deep chain), so it is
        // counted as it is written, within what the bound leaves after the answers
        let limit = answer_bytes_left(answers.machine())
            .map(|b| b.saturating_sub(answers.kept_bytes()));
        match bounded_json_text(&doc, o.width, limit) {
            Some(text) => {
                for c in &text {
                    out.write_all(c)?;
                }
                writeln!(out)?;
            }
            None => {
                doc_limit = Some(LimitReason::AnswerMemory {
                    bytes: limit.unwrap_or(u64::MAX),
                });
                status = Status::Limit;
            }
        }
    }
    let reason = doc_limit.as_ref().or(answers.machine().limit_reason.as_ref());
    match (status, reason) {
        (Status::Limit, Some(r)) => writeln!(
            err,
            "ERROR: s(CASP): resource limit reached ({}) after {n} answer(s)",
            limit_text(r)
        )?,
        (Status::Limit, None) => writeln!(
            err,
            "ERROR: s(CASP): resource limit reached (steps, memory or proof depth; see \
             --max-steps, --max-memory, --max-depth) after {n} answer(s)"
        )?,
        (Status::Timeout, _) => writeln!(
            err,
            "Warning: s(CASP): time limit reached after {n} answer(s)"
        )?,
        (Status::Cancelled, _) => writeln!(err, "Warning: s(CASP): cancelled after {n} answer(s)")?,
        _ => {}
    }
    let stopped = status != Status::Complete;
    // a query stopped by a limit has not shown that there are no models
    if n == 0 && !o.json && !stopped {
        writeln!(
            err,
            "Warning: s(CASP): No models ({:.3} seconds)",
            start.elapsed().as_secs_f64()
        )?;
    }
    // the resource limit is an error (exit code 1); a time limit stays a warning
    Ok(if status == Status::Limit { 1 } else { 0 })
}
