//! Wire types of the JSON-lines protocol (docs/scasp-engine.md §5.6): one serde struct per
//! request and per response body, the error object, and the typed JSON encoding of terms.
//!
//! Requests are parsed in two steps: the envelope (`id`, `op`) from a
//! [`serde_json::Value`], then the op's own struct with `deny_unknown_fields`, so that a
//! misspelt field is a `bad_request` naming the field instead of being silently ignored.
//! Responses serialize with their keys in the order the fields are declared: `id`, `ok`,
//! then the body.

use crate::syntax::ast::{Number, Term};
use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Deserialize, Serialize, Serializer};
use serde_json::Value;

/// Largest integer magnitude written as a JSON number (`±2^53`); larger ones are strings.
pub const MAX_SAFE_INT: i64 = 1 << 53;

// ------------------------------------------------------------------------------ requests

/// `load`: compile a program and keep it under `name`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadReq {
    /// The program name (`"kb"` when absent); a later `load` with the same name replaces it.
    #[serde(default)]
    pub name: Option<String>,
    /// The program text. Exactly one of `text` and `files` must be given.
    #[serde(default)]
    pub text: Option<String>,
    /// Files to read, concatenated in order, as the CLI does with several inputs.
    #[serde(default)]
    pub files: Option<Vec<String>>,
    /// Predicates whose facts `facts` requests may change (`"name/arity"`).
    #[serde(default)]
    pub dynamic: Vec<String>,
    /// Compile options.
    #[serde(default)]
    pub options: LoadOptions,
}

/// Options of `load`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadOptions {
    /// The default forall algorithm of queries on this program: `"all"` or `"prev"`.
    #[serde(default)]
    pub forall: Option<String>,
    /// What to do with calls of undefined predicates: `"warning"` (default), `"error"`,
    /// `"silent"` (warnings are still reported; `error` makes them fail the load).
    #[serde(default)]
    pub unknown: Option<String>,
}

/// `facts`: change the facts of dynamic predicates.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FactsReq {
    /// The program (`"kb"` when absent).
    #[serde(default)]
    pub name: Option<String>,
    /// Predicates (`"name/arity"`) whose facts are all replaced by those of `text`.
    #[serde(default)]
    pub replace: Vec<String>,
    /// Facts to add (appended after the current facts of their predicate).
    #[serde(default)]
    pub add: Option<String>,
    /// Facts to remove (each removes every identical fact).
    #[serde(default)]
    pub remove: Option<String>,
    /// The new facts of the `replace` predicates (may be empty: they become empty).
    #[serde(default)]
    pub text: Option<String>,
}

/// The `tree` option of a query: `false`, `true` (= `"mid"`), `"mid"`, `"pos"`, `"long"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TreeOpt {
    /// No tree.
    #[default]
    Off,
    /// The default filter (`--tree`).
    Mid,
    /// Positive literals only (`--tree --pos`).
    Pos,
    /// Everything (`--tree --long`).
    Long,
}

impl<'de> Deserialize<'de> for TreeOpt {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Value::deserialize(d)?;
        match &v {
            Value::Bool(false) | Value::Null => Ok(TreeOpt::Off),
            Value::Bool(true) => Ok(TreeOpt::Mid),
            Value::String(s) if s == "mid" => Ok(TreeOpt::Mid),
            Value::String(s) if s == "pos" => Ok(TreeOpt::Pos),
            Value::String(s) if s == "long" => Ok(TreeOpt::Long),
            _ => Err(serde::de::Error::custom(format!(
                "field `tree`: expected false, true, \"mid\", \"pos\" or \"long\", got {v}"
            ))),
        }
    }
}

/// `query`: solve a query against a loaded program.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QueryReq {
    /// The program (`"kb"` when absent).
    #[serde(default)]
    pub name: Option<String>,
    /// The query text: one or more literals, with or without `?-` and the final `.`.
    /// When absent, the program's own `?- Q.` is solved (bindings then print sorted by
    /// name, as for a file query).
    #[serde(default)]
    pub query: Option<String>,
    /// Stop after this many answers; 0 = all. Default 1.
    #[serde(default = "one")]
    pub max_answers: u64,
    /// Wall-clock budget in milliseconds.
    #[serde(default)]
    pub timeout_ms: Option<u64>,
    /// Goal-expansion budget.
    #[serde(default)]
    pub max_steps: Option<u64>,
    /// Include the partial model of each answer. Default true.
    #[serde(default = "yes")]
    pub model: bool,
    /// Include the justification tree.
    #[serde(default)]
    pub tree: TreeOpt,
    /// `"json"` (default, docs/scasp-engine.md §4.5 nodes) or `"compact"` (`[text, marks, children]`).
    #[serde(default)]
    pub tree_format: Option<String>,
    /// Add the `--human` rendering of each answer.
    #[serde(default)]
    pub human: bool,
    /// Run the NMR check (default true).
    #[serde(default = "yes")]
    pub nmr: bool,
    /// forall algorithm for this query (`"all"` or `"prev"`), else the program's.
    #[serde(default)]
    pub forall: Option<String>,
    /// `"text"` adds the exact CLI text of the answers; `"json"` (default) does not.
    #[serde(default)]
    pub format: Option<String>,
}

fn one() -> u64 {
    1
}
fn yes() -> bool {
    true
}

/// `cancel`: stop request `target` (running or still queued).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CancelReq {
    /// The `id` of the request to cancel.
    pub target: Value,
}

/// Requests without parameters (`ping`, `stats`, `shutdown`).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoArgs {}

/// A parsed request body.
#[derive(Clone, Debug)]
pub enum Request {
    /// `load`.
    Load(LoadReq),
    /// `facts`.
    Facts(FactsReq),
    /// `query`.
    Query(Box<QueryReq>),
    /// `cancel`.
    Cancel(CancelReq),
    /// `ping`.
    Ping,
    /// `stats`.
    Stats,
    /// `shutdown`.
    Shutdown,
}

/// One input line, split into its id and its request (or the error that answers it).
#[derive(Debug)]
pub struct Envelope {
    /// The request's `id` (`null` when the line is not a JSON object with an id).
    pub id: Value,
    /// The request, or the error to answer with.
    pub req: Result<Request, ErrorBody>,
}

/// Parses one line of input. Never fails: problems become a [`ErrorBody`] of kind
/// `bad_request` or `unknown_op`.
pub fn parse_line(line: &str) -> Envelope {
    let v: Value = match serde_json::from_str(line) {
        Ok(v) => v,
        Err(e) => {
            return Envelope {
                id: Value::Null,
                req: Err(ErrorBody::new(
                    "bad_request",
                    format!("malformed JSON: {e}"),
                )),
            };
        }
    };
    let Value::Object(mut obj) = v else {
        return Envelope {
            id: Value::Null,
            req: Err(ErrorBody::new(
                "bad_request",
                "a request must be a JSON object",
            )),
        };
    };
    let id = obj.remove("id").unwrap_or(Value::Null);
    let id_ok = matches!(id, Value::Number(_) | Value::String(_));
    if !id_ok {
        let msg = if id.is_null() {
            "field `id`: missing (a number or a string)".to_string()
        } else {
            format!("field `id`: expected a number or a string, got {id}")
        };
        return Envelope {
            id: Value::Null,
            req: Err(ErrorBody::new("bad_request", msg)),
        };
    }
    let op = match obj.remove("op") {
        Some(Value::String(s)) => s,
        Some(other) => {
            return Envelope {
                id,
                req: Err(ErrorBody::new(
                    "bad_request",
                    format!("field `op`: expected a string, got {other}"),
                )),
            };
        }
        None => {
            return Envelope {
                id,
                req: Err(ErrorBody::new("bad_request", "field `op`: missing")),
            };
        }
    };
    let rest = Value::Object(obj);
    fn body<T: serde::de::DeserializeOwned>(op: &str, v: Value) -> Result<T, ErrorBody> {
        serde_json::from_value(v)
            .map_err(|e| ErrorBody::new("bad_request", format!("op `{op}`: {e}")))
    }
    let req = match op.as_str() {
        "load" => body::<LoadReq>(&op, rest).map(Request::Load),
        "facts" => body::<FactsReq>(&op, rest).map(Request::Facts),
        "query" => body::<QueryReq>(&op, rest).map(|q| Request::Query(Box::new(q))),
        "cancel" => body::<CancelReq>(&op, rest).map(Request::Cancel),
        "ping" => body::<NoArgs>(&op, rest).map(|_| Request::Ping),
        "stats" => body::<NoArgs>(&op, rest).map(|_| Request::Stats),
        "shutdown" => body::<NoArgs>(&op, rest).map(|_| Request::Shutdown),
        _ => Err(ErrorBody::new(
            "unknown_op",
            format!(
                "unknown op `{op}` (expected load, facts, query, cancel, ping, stats or shutdown)"
            ),
        )),
    };
    Envelope { id, req }
}

// ----------------------------------------------------------------------------- responses

/// A response line: `{"id":..,"ok":..,<body>}`.
#[derive(Debug, Serialize)]
pub struct Response {
    /// The request's id (`null` for malformed lines).
    pub id: Value,
    /// True on success.
    pub ok: bool,
    /// The body.
    #[serde(flatten)]
    pub body: Body,
}

impl Response {
    /// A success response.
    pub fn ok(id: Value, body: Body) -> Response {
        Response { id, ok: true, body }
    }
    /// An error response.
    pub fn err(id: Value, e: ErrorBody) -> Response {
        Response {
            id,
            ok: false,
            body: Body::Error(ErrorWrap { error: e }),
        }
    }
    /// The response as one line of JSON, without the final newline.
    pub fn to_line(&self) -> String {
        let mut v = Vec::new();
        self.write_line(&mut v);
        String::from_utf8(v).unwrap_or_default()
    }

    /// Appends the response as one line of JSON (no final newline) to `out`. An encoding
    /// failure (not expected: every body is plain data) appends an `internal` error line.
    pub fn write_line(&self, out: &mut Vec<u8>) {
        let start = out.len();
        if let Err(e) = serde_json::to_writer(&mut *out, self) {
            out.truncate(start);
            out.extend_from_slice(
                format!(
                    r#"{{"id":null,"ok":false,"error":{{"kind":"internal","message":"cannot encode response: {}"}}}}"#,
                    e.to_string().replace('"', "'")
                )
                .as_bytes(),
            );
        }
    }
}

/// Response bodies, one per op.
#[derive(Debug, Serialize)]
#[serde(untagged)]
pub enum Body {
    /// `load`.
    Load(LoadResp),
    /// `facts`.
    Facts(FactsResp),
    /// `query`.
    Query(QueryResp),
    /// `cancel`.
    Cancel(CancelResp),
    /// `ping`.
    Ping(PingResp),
    /// `stats`.
    Stats(StatsResp),
    /// `shutdown`.
    Shutdown(ShutdownResp),
    /// Any failure.
    Error(ErrorWrap),
}

/// `{"error":{...}}`.
#[derive(Debug, Serialize)]
pub struct ErrorWrap {
    /// The error.
    pub error: ErrorBody,
}

/// A structured error.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct ErrorBody {
    /// Machine-readable kind: `bad_request`, `unknown_op`, `syntax_error`,
    /// `invalid_directive`, `load_error`, `io_error`, `no_program`, `not_dynamic`,
    /// `facts_error`, `query_error`, `existence_error`, `internal`.
    pub kind: String,
    /// Predicate indicator, for `existence_error` / `not_dynamic`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pred: Option<String>,
    /// The human-readable message (for load errors: the CLI's stderr lines).
    pub message: String,
    /// Every diagnostic of a failed `load` or `facts` (errors and warnings).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub diagnostics: Vec<DiagOut>,
}

impl ErrorBody {
    /// An error of `kind` with `message`.
    pub fn new(kind: &str, message: impl Into<String>) -> ErrorBody {
        ErrorBody {
            kind: kind.to_string(),
            message: message.into(),
            ..Default::default()
        }
    }
}

/// One diagnostic: `{"kind":"syntax_error","file":..,"line":..,"column":..,"message":..}`,
/// `{"kind":"undefined_predicate","pred":"member/2","message":..}`, ...
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct DiagOut {
    /// `syntax_error`, `invalid_directive`, `undefined_predicate`, `unsupported`,
    /// `existence_error`, `no_query`, `io_error`.
    pub kind: String,
    /// `"error"` or `"warning"`.
    pub severity: &'static str,
    /// Predicate indicator (`undefined_predicate`, `existence_error`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pred: Option<String>,
    /// File (or program name) of the position.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Line, from 1.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub line: Option<u32>,
    /// Column, from 1 (characters).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub column: Option<u32>,
    /// The message (for syntax errors: the text after `Syntax error: `).
    pub message: String,
}

/// Compile statistics of a `load`.
#[derive(Clone, Debug, Default, Serialize)]
pub struct LoadStats {
    /// User clauses (rules and facts, including dynamic facts given in the text).
    pub rules: usize,
    /// Generated dual clauses.
    pub duals: usize,
    /// NMR sub-checks.
    pub checks: usize,
    /// Predicates (both polarities).
    pub preds: usize,
    /// Wall time of reading and compiling, in milliseconds.
    pub compile_ms: f64,
}

/// `load` response body.
#[derive(Debug, Serialize)]
pub struct LoadResp {
    /// The program name.
    pub name: String,
    /// Warnings (the load succeeded).
    pub warnings: Vec<DiagOut>,
    /// Compile statistics.
    pub stats: LoadStats,
    /// The dynamic predicates, as declared.
    pub dynamic: Vec<String>,
    /// The fact version (starts at 0).
    pub version: u64,
}

/// `facts` response body.
#[derive(Debug, Serialize)]
pub struct FactsResp {
    /// Facts now held by the changed predicates (all dynamic predicates together).
    pub facts: usize,
    /// The new fact version.
    pub version: u64,
}

/// Final state of a query.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// Search exhausted or `max_answers` reached.
    Complete,
    /// `timeout_ms` ran out.
    Timeout,
    /// `max_steps` or the memory cap ran out.
    Limit,
    /// A `cancel` stopped it.
    Cancelled,
}

/// `query` response body.
#[derive(Debug, Serialize)]
pub struct QueryResp {
    /// How the search ended.
    pub status: Status,
    /// The answers found (also when not `complete`), each encoded as it was found
    /// ([`AnswerOut`]): the encoding counts against the query's time budget, and the
    /// answer's own terms and tree are freed at once.
    pub answers: Vec<Box<serde_json::value::RawValue>>,
    /// The fact version the query saw.
    pub version: u64,
    /// Goal expansions of the whole query.
    pub steps: u64,
    /// Wall time of the whole query in milliseconds.
    pub ms: f64,
    /// With `"format":"text"`: the CLI's stdout for these answers (`% Query` section
    /// and every answer), exactly as `vecsra-scasp -sN` prints it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub text: Option<String>,
}

/// One answer, encoded when the response line is written (`server::encode`): `n`,
/// `bindings` (every named query variable → its value as a typed JSON term, in binding
/// order; an unbound one as `{"type":"var","name":..}`, as `--json` lists them), `text`
/// (the bound or constrained query variables as the CLI prints them: `move(forward)`,
/// `X | {X ∉ [a,b]}`), `constraints` (docs/scasp-engine.md §4.5 `not_in` / `clpq` of constrained query
/// variables), `model` (when asked: `{"truth":..,"value":term}` items as the CLI prints
/// them), `tree` (when asked), `human` (when asked), `steps` (goal expansions since the
/// previous answer) and `ms` (wall time since the query start or the previous answer).
pub struct AnswerOut {
    /// Answer number, from 1.
    pub n: u64,
    /// The answer.
    pub answer: crate::justify::OwnedAnswer,
    /// Variable names for printed text (`text`, compact tree nodes, `human`).
    pub text_names: crate::output::model::Names,
    /// Variable names for the typed JSON terms (constrained singletons named, as `--json`);
    /// `None` when `text_names` serve (see [`AnswerOut::json_names`]).
    pub json_names: Option<crate::output::model::Names>,
    /// Include the partial model.
    pub model: bool,
    /// Include the justification tree: filter, and compact (`[text, marks, children]`)
    /// rather than `--json` nodes.
    pub tree: Option<(crate::output::tree::TreeMode, bool)>,
    /// The `--human` text of the answer (when asked).
    pub human: Option<String>,
    /// Goal expansions spent up to this answer since the previous one.
    pub steps: u64,
    /// Wall time from the query start (or the previous answer) to this answer, ms.
    pub ms: f64,
}

impl std::fmt::Debug for AnswerOut {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AnswerOut")
            .field("n", &self.n)
            .field("bindings", &self.answer.bindings)
            .field("steps", &self.steps)
            .field("ms", &self.ms)
            .finish_non_exhaustive()
    }
}

/// `cancel` response body.
#[derive(Debug, Serialize)]
pub struct CancelResp {
    /// The cancelled request's id.
    pub target: Value,
    /// True when the target was running or queued (it will answer `cancelled`); false when
    /// it had already finished or never existed.
    pub cancelled: bool,
}

/// `ping` response body.
#[derive(Debug, Serialize)]
pub struct PingResp {
    /// Always true.
    pub pong: bool,
    /// The id of the request being processed, if any.
    pub busy: Option<Value>,
}

/// One loaded program in `stats`.
#[derive(Debug, Serialize)]
pub struct ProgramStats {
    /// Its name.
    pub name: String,
    /// Its fact version.
    pub version: u64,
    /// Facts held in its dynamic predicates.
    pub facts: usize,
    /// Its compile statistics.
    pub stats: LoadStats,
    /// Queries answered on it.
    pub queries: u64,
}

/// `stats` response body.
#[derive(Debug, Serialize)]
pub struct StatsResp {
    /// Loaded programs, by name.
    pub programs: Vec<ProgramStats>,
    /// Requests handled (all ops).
    pub requests: u64,
    /// Queries answered.
    pub queries: u64,
    /// Milliseconds since the server started.
    pub uptime_ms: f64,
    /// Resident set size now, in KiB (`VmRSS`; `null` where unavailable).
    pub rss_kb: Option<u64>,
    /// Peak resident set size, in KiB (`VmHWM`; `null` where unavailable).
    pub peak_rss_kb: Option<u64>,
}

/// `shutdown` response body.
#[derive(Debug, Serialize)]
pub struct ShutdownResp {
    /// Always true.
    pub bye: bool,
}

/// A JSON object with keys in insertion order (serde_json's `Map` sorts them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OrderedMap<T>(pub Vec<(String, T)>);

impl<T: Serialize> Serialize for OrderedMap<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

// --------------------------------------------------------------------------------- terms

/// A term in the protocol's typed JSON (docs/scasp-engine.md §4.5, §5.6), serialized without building a
/// `Value`: `{"type":"atom","value":"a"}`, `{"type":"int","value":3}` (a string value
/// outside ±2^53), `{"type":"rational","numerator":3,"denominator":2}`,
/// `{"type":"number","value":2.5}` (floats; non-finite ones as strings `"inf"`, `"-inf"`,
/// `"nan"`), `{"type":"string","value":"..."}`, `{"type":"var","name":"X"}` (no name for
/// a variable that `var_name` leaves unnamed), `{"type":"compound","functor":"f",
/// "args":[...]}`; proper lists (also `[]`) as JSON arrays.
pub struct JsonTerm<'a> {
    /// The term.
    pub term: &'a Term,
    /// Names of its variables (`None` for anonymous ones).
    pub var_name: &'a dyn Fn(crate::syntax::ast::VarId) -> Option<String>,
    /// Write object keys in alphabetical order (`args`, `functor`, `type`), as the `model`,
    /// `tree` and `constraints` items are written; else in the docs/scasp-engine.md §4.5 order (`type`,
    /// `functor`, `args`), as `bindings` are.
    pub sorted: bool,
}

fn is_cons(t: &Term) -> bool {
    matches!(t, Term::Compound(n, a) if &**n == "[|]" && a.len() == 2)
}

/// True when `t` is a proper list (`[]` or cons cells ending in `[]`).
fn proper_list_items(t: &Term) -> Option<Vec<&Term>> {
    let mut items = Vec::new();
    let mut cur = t;
    loop {
        match cur {
            Term::Atom(a) if &**a == "[]" => return Some(items),
            Term::Compound(_, a) if is_cons(cur) => {
                items.push(&a[0]);
                cur = &a[1];
            }
            _ => return None,
        }
    }
}

struct IntValue<'a>(&'a Number);

impl Serialize for IntValue<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            Number::Int(i) if i.unsigned_abs() <= MAX_SAFE_INT as u64 => s.serialize_i64(*i),
            Number::Int(i) => s.serialize_str(&i.to_string()),
            Number::Big(b) => s.serialize_str(&b.to_string()),
            _ => s.serialize_none(),
        }
    }
}

struct BigNum<'a>(&'a num_bigint::BigInt);

impl Serialize for BigNum<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use num_traits::ToPrimitive;
        match self.0.to_i64() {
            Some(i) if i.unsigned_abs() <= MAX_SAFE_INT as u64 => s.serialize_i64(i),
            _ => s.serialize_str(&self.0.to_string()),
        }
    }
}

impl Serialize for JsonTerm<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.term {
            Term::Var(v) => {
                let name = (self.var_name)(*v);
                let mut m = s.serialize_map(None)?;
                if !self.sorted {
                    m.serialize_entry("type", "var")?;
                }
                if let Some(n) = name {
                    m.serialize_entry("name", &n)?;
                }
                if self.sorted {
                    m.serialize_entry("type", "var")?;
                }
                m.end()
            }
            Term::Num(n @ (Number::Int(_) | Number::Big(_))) => {
                let mut m = s.serialize_map(Some(2))?;
                m.serialize_entry("type", "int")?;
                m.serialize_entry("value", &IntValue(n))?;
                m.end()
            }
            Term::Num(Number::Rat(r)) => {
                let mut m = s.serialize_map(Some(3))?;
                if self.sorted {
                    m.serialize_entry("denominator", &BigNum(r.denom()))?;
                    m.serialize_entry("numerator", &BigNum(r.numer()))?;
                    m.serialize_entry("type", "rational")?;
                } else {
                    m.serialize_entry("type", "rational")?;
                    m.serialize_entry("numerator", &BigNum(r.numer()))?;
                    m.serialize_entry("denominator", &BigNum(r.denom()))?;
                }
                m.end()
            }
            Term::Num(Number::Float(f)) => {
                let mut m = s.serialize_map(Some(2))?;
                m.serialize_entry("type", "number")?;
                if f.is_finite() {
                    m.serialize_entry("value", f)?;
                } else if f.is_nan() {
                    m.serialize_entry("value", "nan")?;
                } else if *f > 0.0 {
                    m.serialize_entry("value", "inf")?;
                } else {
                    m.serialize_entry("value", "-inf")?;
                }
                m.end()
            }
            Term::Str(st) => {
                let mut m = s.serialize_map(Some(2))?;
                m.serialize_entry("type", "string")?;
                m.serialize_entry("value", &**st)?;
                m.end()
            }
            Term::Atom(a) if &**a == "[]" => s.serialize_seq(Some(0))?.end(),
            Term::Atom(a) => {
                let mut m = s.serialize_map(Some(2))?;
                m.serialize_entry("type", "atom")?;
                m.serialize_entry("value", &**a)?;
                m.end()
            }
            Term::Compound(f, args) => {
                if let Some(items) = proper_list_items(self.term) {
                    let mut q = s.serialize_seq(Some(items.len()))?;
                    for it in items {
                        q.serialize_element(&JsonTerm {
                            term: it,
                            var_name: self.var_name,
                            sorted: self.sorted,
                        })?;
                    }
                    return q.end();
                }
                let args = JsonArgs {
                    args,
                    var_name: self.var_name,
                    sorted: self.sorted,
                };
                let mut m = s.serialize_map(Some(3))?;
                if self.sorted {
                    m.serialize_entry("args", &args)?;
                    m.serialize_entry("functor", &**f)?;
                    m.serialize_entry("type", "compound")?;
                } else {
                    m.serialize_entry("type", "compound")?;
                    m.serialize_entry("functor", &**f)?;
                    m.serialize_entry("args", &args)?;
                }
                m.end()
            }
        }
    }
}

struct JsonArgs<'a> {
    args: &'a [Term],
    var_name: &'a dyn Fn(crate::syntax::ast::VarId) -> Option<String>,
    sorted: bool,
}

impl Serialize for JsonArgs<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut q = s.serialize_seq(Some(self.args.len()))?;
        for a in self.args {
            q.serialize_element(&JsonTerm {
                term: a,
                var_name: self.var_name,
                sorted: self.sorted,
            })?;
        }
        q.end()
    }
}

/// The typed JSON of `t` as a [`Value`].
pub fn term_json(
    t: &Term,
    var_name: &dyn Fn(crate::syntax::ast::VarId) -> Option<String>,
) -> Value {
    serde_json::to_value(JsonTerm {
        term: t,
        var_name,
        sorted: false,
    })
    .unwrap_or(Value::Null)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::ast::VarId;
    use num_bigint::BigInt;

    fn js(t: &Term) -> String {
        let names = |v: VarId| {
            if v.0 == 0 {
                Some("X".to_string())
            } else {
                None
            }
        };
        serde_json::to_string(&JsonTerm {
            term: t,
            var_name: &names,
            sorted: false,
        })
        .unwrap()
    }

    #[test]
    fn terms_encode_as_typed_json() {
        assert_eq!(js(&Term::atom("a")), r#"{"type":"atom","value":"a"}"#);
        assert_eq!(js(&Term::int(3)), r#"{"type":"int","value":3}"#);
        assert_eq!(
            js(&Term::int(1 << 60)),
            r#"{"type":"int","value":"1152921504606846976"}"#
        );
        let big = Term::Num(Number::big(BigInt::from(10).pow(30)));
        assert_eq!(
            js(&big),
            r#"{"type":"int","value":"1000000000000000000000000000000"}"#
        );
        let r = Number::ratio(BigInt::from(3), BigInt::from(2)).unwrap();
        assert_eq!(
            js(&Term::Num(r)),
            r#"{"type":"rational","numerator":3,"denominator":2}"#
        );
        assert_eq!(
            js(&Term::Num(Number::Float(2.5))),
            r#"{"type":"number","value":2.5}"#
        );
        assert_eq!(js(&Term::Var(VarId(0))), r#"{"type":"var","name":"X"}"#);
        assert_eq!(js(&Term::Var(VarId(1))), r#"{"type":"var"}"#);
        let l = Term::list(vec![Term::int(1), Term::atom("b")], Term::atom("[]"));
        assert_eq!(
            js(&l),
            r#"[{"type":"int","value":1},{"type":"atom","value":"b"}]"#
        );
        assert_eq!(js(&Term::atom("[]")), "[]");
        let partial = Term::list(vec![Term::int(1)], Term::Var(VarId(0)));
        assert_eq!(
            js(&partial),
            r#"{"type":"compound","functor":"[|]","args":[{"type":"int","value":1},{"type":"var","name":"X"}]}"#
        );
        let f = Term::compound("move", vec![Term::atom("forward")]);
        assert_eq!(
            js(&f),
            r#"{"type":"compound","functor":"move","args":[{"type":"atom","value":"forward"}]}"#
        );
    }

    #[test]
    fn envelope_errors_are_structured() {
        let e = parse_line("{not json");
        assert_eq!(e.id, Value::Null);
        assert_eq!(e.req.unwrap_err().kind, "bad_request");
        let e = parse_line(r#"[1,2]"#);
        assert_eq!(e.req.unwrap_err().kind, "bad_request");
        let e = parse_line(r#"{"id":5,"op":"frobnicate"}"#);
        assert_eq!(e.id, Value::from(5));
        assert_eq!(e.req.unwrap_err().kind, "unknown_op");
        let e = parse_line(r#"{"id":5,"op":"query","quer":"p"}"#);
        let err = e.req.unwrap_err();
        assert_eq!(err.kind, "bad_request");
        assert!(err.message.contains("quer"), "{}", err.message);
        let e = parse_line(r#"{"id":"a","op":"query","query":"p","tree":"pos","max_answers":0}"#);
        let Ok(Request::Query(q)) = e.req else {
            panic!("query")
        };
        assert_eq!(q.tree, TreeOpt::Pos);
        assert_eq!(q.max_answers, 0);
        assert!(q.model && q.nmr);
        let e = parse_line(r#"{"id":1,"op":"query","query":"p","tree":7}"#);
        assert!(e.req.unwrap_err().message.contains("tree"));
        let e = parse_line(r#"{"op":"ping"}"#);
        assert!(e.req.unwrap_err().message.contains("id"));
    }

    #[test]
    fn responses_keep_key_order() {
        let r = Response::ok(
            Value::from(2),
            Body::Facts(FactsResp {
                facts: 2,
                version: 7,
            }),
        );
        assert_eq!(r.to_line(), r#"{"id":2,"ok":true,"facts":2,"version":7}"#);
        let r = Response::err(Value::Null, ErrorBody::new("bad_request", "x"));
        assert_eq!(
            r.to_line(),
            r#"{"id":null,"ok":false,"error":{"kind":"bad_request","message":"x"}}"#
        );
    }
}
