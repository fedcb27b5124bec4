//! The engine protocol (docs/protocol.md) as serde types, one set for both sides: every
//! request ([`Request`], read by a server with [`parse_request`]), the response line a server
//! writes ([`Response`]: `id`, `ok`, then the op's [`Body`]), the reply head every client reads
//! first ([`ReplyHead`]: `id`, `ok`, `error`), the body of each op's response ([`LoadResp`],
//! [`FactsResp`], [`QueryResp`], [`CancelResp`], [`PingResp`], [`StatsResp`],
//! [`ShutdownResp`], [`AuthResp`]), the status of a query ([`Status`]), the error object
//! ([`ErrorBody`]), terms and the justification [`Tree`]. Serde only, no engine: the agent's
//! clients (`vecsra_core::reasoner::pipe` and `tcp`) and the engine's server
//! (`vecsra_scasp::server`) both depend on it.
//!
//! A reader of untrusted replies must bound them before handing them to serde (the nesting
//! of a reply is what serde recurses on): `vecsra_core::reasoner::reply` does
//! (docs/reliability.md §2.1). Dropping and walking a [`Tree`] are iterative. A server bounds
//! its request lines before [`parse_request`] (docs/reliability.md §3).
//!
//! The clients skip fields of a response they do not use, so a server may add fields; a
//! request has only the fields the server knows: the server refuses unknown ones
//! (`deny_unknown_fields`), and a client does not write the fields it leaves at their
//! defaults.
//!
//! One replayed exchange (the agent's first decision; docs/protocol.md §8 has a longer one):
//!
//! ```text
//! → {"id":1,"op":"load","name":"slice","text":"choose_action(A,S,G) :- ...","dynamic":["at/2"],"options":{"forall":"prev"}}
//! ← {"id":1,"ok":true,"name":"slice","warnings":[],"stats":{"rules":40,"duals":52,"checks":0,"preds":60,"compile_ms":1.9},"dynamic":["at/2"],"version":0}
//! → {"id":2,"op":"facts","name":"slice","replace":["at/2"],"text":"at(drone,w1).\n"}
//! ← {"id":2,"ok":true,"facts":1,"version":1}
//! → {"id":3,"op":"query","name":"slice","query":"choose_action(A, s, g)","max_answers":1,"timeout_ms":2000,"model":false,"tree":"mid","tree_format":"compact","human":false}
//! ← {"id":3,"ok":true,"status":"complete","answers":[{"n":1,"bindings":{"A":{"type":"atom","value":"hover"}},"text":{"A":"hover"},"tree":["query","",[["choose_action(hover,s,g)","",[]]]],"steps":12,"ms":0.2}],"version":1,"steps":12,"ms":0.3}
//! → {"id":4,"op":"query","name":"kb","query":"p(X)","timeout_ms":5000,"max_answers":0,"model":true,"tree":false}
//! ← {"id":4,"ok":false,"error":{"kind":"no_program","message":"no program named `kb`"}}
//! ```
//!
//! The test `an_exchange_replays` parses these lines with these types.

use std::borrow::Cow;
use std::collections::BTreeMap;

use serde::de::{self, IgnoredAny, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// How a query ended (docs/protocol.md §3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// The search finished (or found the answers asked for).
    Complete,
    /// The engine's time limit was hit.
    Timeout,
    /// A step or memory limit was hit.
    Limit,
    /// The query was cancelled.
    Cancelled,
}

/// The forall algorithm a program is loaded with (docs/scasp-engine.md §3.6).
///
/// The agent runs [`Forall::Prev`], the sound algorithm the design recommends for VECSR-A
/// (docs/scasp-engine.md §3.6.4, §8 item 1): on every `kb/tests` state and every decision of
/// the bundled missions both algorithms give the same answers, models and trees. The
/// reference s(CASP) backend (`engines/swipl`) has no such switch and always runs its
/// default, `all`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Forall {
    /// The reference's default (`--forall=all`): exact compatibility, unsound on some
    /// multi-variable foralls (docs/scasp-engine.md §3.6.4).
    All,
    /// `--forall=prev`: one variable at a time, sound.
    #[default]
    Prev,
}

impl Forall {
    /// The protocol's name of the algorithm (`load` option `forall`).
    pub fn name(self) -> &'static str {
        match self {
            Forall::All => "all",
            Forall::Prev => "prev",
        }
    }
}

// ------------------------------------------------------------------------------ requests

/// A client's request line: `{"id":..,"op":..,<the op's fields>}` (id and op first). The
/// server reads any id a client may send ([`parse_request`]); the agent's clients number
/// their requests.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Envelope<'a> {
    /// The request's id, echoed by its response.
    pub id: u64,
    /// The request.
    #[serde(flatten)]
    pub req: Request<'a>,
}

impl Envelope<'_> {
    /// The request as one line, newline included.
    pub fn line(&self) -> String {
        request_line(self.id, &self.req)
    }
}

/// The line of request `req` with id `id`, newline included (as [`Envelope::line`], without
/// moving the request).
pub fn request_line(id: u64, req: &Request<'_>) -> String {
    #[derive(Serialize)]
    struct Ref<'r, 'a> {
        id: u64,
        #[serde(flatten)]
        req: &'r Request<'a>,
    }
    // plain data: serializing cannot fail
    let mut l = serde_json::to_string(&Ref { id, req }).unwrap_or_default();
    l.push('\n');
    l
}

/// Every request of the protocol (docs/protocol.md §2, §6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum Request<'a> {
    /// Present the token (TCP, the first line of a connection).
    Auth {
        /// The shared token.
        token: Cow<'a, str>,
    },
    /// Compile a program.
    Load(LoadReq<'a>),
    /// Change the facts of dynamic predicates.
    Facts(FactsReq<'a>),
    /// Ask a query.
    Query(QueryReq<'a>),
    /// Stop a running or queued request.
    Cancel {
        /// Its id.
        target: Id,
    },
    /// Is the server alive (and what is it doing)?
    Ping {},
    /// The server's statistics.
    Stats {},
    /// End the session (stdio: the server).
    Shutdown {},
}

impl Request<'_> {
    /// The op's name.
    pub fn op(&self) -> &'static str {
        match self {
            Request::Auth { .. } => "auth",
            Request::Load(_) => "load",
            Request::Facts(_) => "facts",
            Request::Query(_) => "query",
            Request::Cancel { .. } => "cancel",
            Request::Ping {} => "ping",
            Request::Stats {} => "stats",
            Request::Shutdown {} => "shutdown",
        }
    }
}

/// The program name of a request without `name`.
pub const DEFAULT_PROGRAM: &str = "kb";

fn kb<'a>() -> Cow<'a, str> {
    Cow::Borrowed(DEFAULT_PROGRAM)
}

fn one() -> u64 {
    1
}

fn yes() -> bool {
    true
}

fn is_true(b: &bool) -> bool {
    *b
}

/// A program name: absent or `null` is [`DEFAULT_PROGRAM`].
fn de_name<'de, D: Deserializer<'de>>(d: D) -> Result<Cow<'static, str>, D::Error> {
    Ok(Option::<String>::deserialize(d)?.map_or_else(kb, Cow::Owned))
}

/// An option named by a string on the wire.
trait WireName: Sized {
    /// What the field accepts, for the error.
    const EXPECTED: &'static str;
    /// The value named `s`.
    fn from_wire(s: &str) -> Option<Self>;
}

impl WireName for Forall {
    const EXPECTED: &'static str = "\"all\" or \"prev\"";
    fn from_wire(s: &str) -> Option<Forall> {
        match s {
            "all" => Some(Forall::All),
            "prev" => Some(Forall::Prev),
            _ => None,
        }
    }
}

/// An optional named value: absent or `null` is `None`; anything but one of the names is
/// an error naming `field`.
fn de_named<'de, D: Deserializer<'de>, T: WireName>(
    d: D,
    field: &str,
) -> Result<Option<T>, D::Error> {
    match Option::<serde_json::Value>::deserialize(d)? {
        None | Some(serde_json::Value::Null) => Ok(None),
        Some(v) => v.as_str().and_then(T::from_wire).map(Some).ok_or_else(|| {
            de::Error::custom(format_args!(
                "field `{field}`: expected {}, got {v}",
                T::EXPECTED
            ))
        }),
    }
}

fn de_load_forall<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Forall>, D::Error> {
    de_named(d, "options.forall")
}

fn de_unknown<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Unknown>, D::Error> {
    de_named(d, "options.unknown")
}

fn de_query_forall<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Forall>, D::Error> {
    de_named(d, "forall")
}

fn de_tree_format<'de, D: Deserializer<'de>>(d: D) -> Result<Option<TreeFormat>, D::Error> {
    de_named(d, "tree_format")
}

fn de_format<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Format>, D::Error> {
    de_named(d, "format")
}

/// `load`: compile a program (`text`, or the server's `files`) as `name` with its dynamic
/// predicates. Fields a request does not know are errors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadReq<'a> {
    /// The program's name ([`DEFAULT_PROGRAM`] when absent); a later load of the name
    /// replaces it.
    #[serde(default = "kb", deserialize_with = "de_name")]
    pub name: Cow<'a, str>,
    /// The program text. Exactly one of `text` and `files` is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub text: Option<Cow<'a, str>>,
    /// Files of the server's to read, in order, as the command line merges several files
    /// (refused by a server that does not read its files: TCP).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub files: Option<Vec<String>>,
    /// `name/arity` of the predicates `facts` may change.
    #[serde(default)]
    pub dynamic: Cow<'a, [String]>,
    /// Compile options.
    #[serde(default)]
    pub options: LoadOptions,
}

impl Default for LoadReq<'_> {
    fn default() -> Self {
        LoadReq {
            name: kb(),
            text: None,
            files: None,
            dynamic: Cow::Borrowed(&[]),
            options: LoadOptions::default(),
        }
    }
}

/// What a program does with calls of predicates it does not define (`load` option
/// `unknown`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Unknown {
    /// A warning at load; the call fails (the default).
    Warning,
    /// The load fails.
    Error,
    /// No warning printed (the diagnostic is still reported); also read as `"fail"`.
    Silent,
}

impl WireName for Unknown {
    const EXPECTED: &'static str = "\"warning\", \"error\" or \"silent\"";
    fn from_wire(s: &str) -> Option<Unknown> {
        match s {
            "warning" => Some(Unknown::Warning),
            "error" => Some(Unknown::Error),
            "silent" | "fail" => Some(Unknown::Silent),
            _ => None,
        }
    }
}

/// The `options` of a `load`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadOptions {
    /// The program's forall algorithm (the engine's default when absent).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "de_load_forall"
    )]
    pub forall: Option<Forall>,
    /// Calls of undefined predicates ([`Unknown::Warning`] when absent).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "de_unknown"
    )]
    pub unknown: Option<Unknown>,
}

/// `facts`: the facts of `replace` become those of `text`; `add` appends facts, `remove`
/// deletes every identical copy. One atomic change.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FactsReq<'a> {
    /// The program ([`DEFAULT_PROGRAM`] when absent).
    #[serde(default = "kb", deserialize_with = "de_name")]
    pub name: Cow<'a, str>,
    /// The predicates replaced (`name/arity`).
    #[serde(default)]
    pub replace: Vec<Cow<'a, str>>,
    /// The new facts of the `replace` predicates (empty: they become empty).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub text: Option<Cow<'a, str>>,
    /// Facts appended.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub add: Option<Cow<'a, str>>,
    /// Facts deleted (every identical copy), before `add`'s are appended.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub remove: Option<Cow<'a, str>>,
    /// The fact version the change is made against: when the program is at another
    /// version the change is refused (`version_mismatch`) and nothing changes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<u64>,
    /// The [`Checksum`] the program's fact tables must have after the change: when they
    /// would not, the change is refused (`checksum_mismatch`) and nothing changes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checksum: Option<Checksum>,
}

impl Default for FactsReq<'_> {
    fn default() -> Self {
        FactsReq {
            name: kb(),
            replace: Vec::new(),
            text: None,
            add: None,
            remove: None,
            base: None,
            checksum: None,
        }
    }
}

/// The checksum of a program's fact tables (docs/protocol.md §2.1): the wrapping sum of
/// [`fact_hash`] over every fact the dynamic predicates hold, so it depends on which facts
/// there are (with their copies), not on their order, and a client that keeps the texts it
/// sent computes it too, one fact at a time. On the wire, 16 lower-case hex digits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Checksum(pub u64);

impl Checksum {
    /// The checksum of no facts.
    pub const EMPTY: Checksum = Checksum(0);

    /// This checksum with the fact of clause text `clause` added.
    #[must_use]
    pub fn with(self, clause: &str) -> Checksum {
        Checksum(self.0.wrapping_add(fact_hash(clause)))
    }

    /// This checksum with the fact of clause text `clause` taken away.
    #[must_use]
    pub fn without(self, clause: &str) -> Checksum {
        Checksum(self.0.wrapping_sub(fact_hash(clause)))
    }

    /// The checksum of the clauses of `facts`, one per line (blank lines skipped).
    pub fn of_lines(facts: &str) -> Checksum {
        facts
            .lines()
            .filter(|l| !l.trim().is_empty())
            .fold(Checksum::EMPTY, Checksum::with)
    }
}

impl std::fmt::Display for Checksum {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:016x}", self.0)
    }
}

impl Serialize for Checksum {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for Checksum {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Checksum, D::Error> {
        let s = Cow::<'de, str>::deserialize(d)?;
        if s.len() != 16 || !s.bytes().all(|b| b.is_ascii_hexdigit()) {
            return Err(de::Error::invalid_value(
                de::Unexpected::Str(&s),
                &"a checksum of 16 hex digits",
            ));
        }
        u64::from_str_radix(&s, 16)
            .map(Checksum)
            .map_err(|_| de::Error::invalid_value(de::Unexpected::Str(&s), &"16 hex digits"))
    }
}

/// The hash of one fact for [`Checksum`]: FNV-1a over the bytes of its clause text from
/// its first to its last character that is not layout (space, tab, CR, LF), ended by its
/// `.`, then mixed (the finalizer of SplitMix64) so that sums of hashes spread.
pub fn fact_hash(clause: &str) -> u64 {
    let t = clause.trim_matches(|c| matches!(c, ' ' | '\t' | '\r' | '\n'));
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in t.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h ^= h >> 30;
    h = h.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    h ^= h >> 27;
    h = h.wrapping_mul(0x94d0_49bb_1331_11eb);
    h ^ (h >> 31)
}

/// The `tree` option of a query.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TreeOpt {
    /// No tree (`false`, or `null`).
    #[default]
    Off,
    /// The default filter (`"mid"`, or `true`).
    Mid,
    /// Positive literals (`"pos"`).
    Pos,
    /// Everything (`"long"`).
    Long,
}

impl Serialize for TreeOpt {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            TreeOpt::Off => s.serialize_bool(false),
            TreeOpt::Mid => s.serialize_str("mid"),
            TreeOpt::Pos => s.serialize_str("pos"),
            TreeOpt::Long => s.serialize_str("long"),
        }
    }
}

impl<'de> Deserialize<'de> for TreeOpt {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde_json::Value;
        let v = Value::deserialize(d)?;
        match &v {
            Value::Bool(false) | Value::Null => Ok(TreeOpt::Off),
            Value::Bool(true) => Ok(TreeOpt::Mid),
            Value::String(s) if s == "mid" => Ok(TreeOpt::Mid),
            Value::String(s) if s == "pos" => Ok(TreeOpt::Pos),
            Value::String(s) if s == "long" => Ok(TreeOpt::Long),
            _ => Err(de::Error::custom(format_args!(
                "field `tree`: expected false, true, \"mid\", \"pos\" or \"long\", got {v}"
            ))),
        }
    }
}

/// The `tree_format` of a query.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TreeFormat {
    /// `[text, marks, children]` nodes ([`Tree`]).
    Compact,
    /// `--json` nodes (the default).
    Json,
}

impl WireName for TreeFormat {
    const EXPECTED: &'static str = "\"json\" or \"compact\"";
    fn from_wire(s: &str) -> Option<TreeFormat> {
        match s {
            "json" => Some(TreeFormat::Json),
            "compact" => Some(TreeFormat::Compact),
            _ => None,
        }
    }
}

/// The `format` of a query: `text` adds the command line's exact output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// The answers only (the default).
    Json,
    /// The answers and `text`, the command line's output.
    Text,
}

impl WireName for Format {
    const EXPECTED: &'static str = "\"json\" or \"text\"";
    fn from_wire(s: &str) -> Option<Format> {
        match s {
            "json" => Some(Format::Json),
            "text" => Some(Format::Text),
            _ => None,
        }
    }
}

/// `query`. The fields a client leaves at their default are not written (the reference
/// driver refuses some of them).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QueryReq<'a> {
    /// The program ([`DEFAULT_PROGRAM`] when absent).
    #[serde(default = "kb", deserialize_with = "de_name")]
    pub name: Cow<'a, str>,
    /// The literals asked, with or without `?-` and `.` (absent: the program's own `?- Q.`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub query: Option<Cow<'a, str>>,
    /// Answers wanted (0: all; 1 when absent).
    #[serde(default = "one")]
    pub max_answers: u64,
    /// The engine-side time limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub timeout_ms: Option<u64>,
    /// The engine-side step limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<u64>,
    /// Include each answer's model (true when absent).
    #[serde(default = "yes")]
    pub model: bool,
    /// Include the justification tree.
    #[serde(default)]
    pub tree: TreeOpt,
    /// The tree's form, when a tree is asked for.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "de_tree_format"
    )]
    pub tree_format: Option<TreeFormat>,
    /// With a compact tree: keep only the nodes at most this many levels below its root
    /// (the deeper ones are left out; docs/protocol.md §3). All of them when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tree_depth: Option<u32>,
    /// Include the `--human` text (not sent when `None`: the reference driver refuses it
    /// in some requests).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub human: Option<bool>,
    /// Run the NMR check (true when absent; written only when false).
    #[serde(default = "yes", skip_serializing_if = "is_true")]
    pub nmr: bool,
    /// The forall algorithm of this query (the program's when absent).
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "de_query_forall"
    )]
    pub forall: Option<Forall>,
    /// `text` adds the command line's output as `text`.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "de_format"
    )]
    pub format: Option<Format>,
}

impl Default for QueryReq<'_> {
    /// The protocol's defaults: program `kb`, its own query, one answer, no limits, with
    /// the model, no tree, the NMR check on.
    fn default() -> Self {
        QueryReq {
            name: kb(),
            query: None,
            max_answers: 1,
            timeout_ms: None,
            max_steps: None,
            model: true,
            tree: TreeOpt::Off,
            tree_format: None,
            tree_depth: None,
            human: None,
            nmr: true,
            forall: None,
            format: None,
        }
    }
}

/// A request line as the server reads it: its id (`None` when the line has no readable
/// id) and the request, or the error that answers it.
#[derive(Debug)]
pub struct Parsed {
    /// The request's `id`.
    pub id: Option<Id>,
    /// The request, or the error to answer with (`bad_request`, `unknown_op`).
    pub req: Result<Request<'static>, ErrorBody>,
}

/// The ops a server answers, as the `unknown_op` message lists them.
pub const OPS: &str = "load, facts, query, cancel, ping, stats or shutdown";

/// The error answering op `op`, which the server does not know.
pub fn unknown_op(op: &str) -> ErrorBody {
    ErrorBody::new("unknown_op", format!("unknown op `{op}` (expected {OPS})"))
}

/// Reads one request line (docs/protocol.md §1, §2). Never fails: a line that is not JSON,
/// not an object, has no number or string `id`, no string `op`, a field the op does not
/// know or a field of the wrong type is a [`Parsed`] holding a `bad_request` that says so;
/// an op the server does not know is an `unknown_op`. `auth` is read (its handling is the
/// TCP server's).
pub fn parse_request(line: &str) -> Parsed {
    use serde_json::Value;
    let bad = |id: Option<Id>, msg: String| Parsed {
        id,
        req: Err(ErrorBody::new("bad_request", msg)),
    };
    let v: Value = match serde_json::from_str(line) {
        Ok(v) => v,
        Err(e) => return bad(None, format!("malformed JSON: {e}")),
    };
    let Value::Object(mut obj) = v else {
        return bad(None, "a request must be a JSON object".into());
    };
    let id = match obj.remove("id") {
        None | Some(Value::Null) => {
            return bad(None, "field `id`: missing (a number or a string)".into());
        }
        Some(v @ (Value::Number(_) | Value::String(_))) => match serde_json::from_value(v) {
            Ok(id) => id,
            Err(e) => return bad(None, format!("field `id`: {e}")),
        },
        Some(v) => {
            return bad(
                None,
                format!("field `id`: expected a number or a string, got {v}"),
            );
        }
    };
    let op = match obj.remove("op") {
        Some(Value::String(s)) => s,
        Some(other) => {
            return bad(
                Some(id),
                format!("field `op`: expected a string, got {other}"),
            );
        }
        None => return bad(Some(id), "field `op`: missing".into()),
    };
    let rest = Value::Object(obj);
    fn body<T: serde::de::DeserializeOwned>(op: &str, v: Value) -> Result<T, ErrorBody> {
        serde_json::from_value(v)
            .map_err(|e| ErrorBody::new("bad_request", format!("op `{op}`: {e}")))
    }
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Target {
        target: Id,
    }
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Token {
        token: String,
    }
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct NoArgs {}
    let req = match op.as_str() {
        "load" => body::<LoadReq>(&op, rest).map(Request::Load),
        "facts" => body::<FactsReq>(&op, rest).map(Request::Facts),
        "query" => body::<QueryReq>(&op, rest).map(Request::Query),
        "cancel" => body::<Target>(&op, rest).map(|t| Request::Cancel { target: t.target }),
        "auth" => body::<Token>(&op, rest).map(|t| Request::Auth {
            token: Cow::Owned(t.token),
        }),
        "ping" => body::<NoArgs>(&op, rest).map(|_| Request::Ping {}),
        "stats" => body::<NoArgs>(&op, rest).map(|_| Request::Stats {}),
        "shutdown" => body::<NoArgs>(&op, rest).map(|_| Request::Shutdown {}),
        _ => Err(unknown_op(&op)),
    };
    Parsed { id: Some(id), req }
}

// ----------------------------------------------------------------------------- responses

/// A request's id as a response echoes it: a number or a string (`null`, [`None`] in a
/// [`ReplyHead`], for a line the server could not read). The agent's clients send
/// non-negative integers ([`Id::Num`]); a server echoes any other number as it came.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Id {
    /// A non-negative integer id.
    Num(u64),
    /// A string id.
    Str(String),
    /// Any other number (negative, fractional).
    Other(serde_json::Number),
}

/// What every response line has: its id, `ok`, and the error when `ok` is false. Read first
/// from every line; the rest of the line is skipped.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReplyHead {
    /// The request's id.
    #[serde(default)]
    pub id: Option<Id>,
    /// True on success.
    pub ok: bool,
    /// The error, when `ok` is false.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<ErrorBody>,
}

/// A response line as a server writes it: `{"id":..,"ok":..,<the body's fields>}`, keys in
/// this order. `A` is the type of a query's answers: [`AnswerWire`] to read them, or what
/// a server encodes them from (the bundled server writes each answer straight from the
/// engine's, in the same shape).
#[derive(Debug, Serialize)]
pub struct Response<A = AnswerWire> {
    /// The request's id (`null` for a line without a readable one).
    pub id: Option<Id>,
    /// True on success.
    pub ok: bool,
    /// The op's fields, or the error.
    #[serde(flatten)]
    pub body: Body<A>,
}

impl<A: Serialize> Response<A> {
    /// A success.
    pub fn ok(id: Option<Id>, body: Body<A>) -> Self {
        Response { id, ok: true, body }
    }

    /// A failure.
    pub fn err(id: Option<Id>, error: ErrorBody) -> Self {
        Response {
            id,
            ok: false,
            body: Body::Error(ErrorReply { error }),
        }
    }

    /// Appends the response as one line of JSON (no final newline) to `out`. An encoding
    /// failure (not expected: every body is plain data) appends an `internal` error line.
    pub fn write_line(&self, out: &mut Vec<u8>) {
        let start = out.len();
        if let Err(e) = serde_json::to_writer(&mut *out, self) {
            out.truncate(start);
            let mut msg = String::from("cannot encode response: ");
            msg.push_str(&e.to_string());
            let line = Response::<AnswerWire>::err(None, ErrorBody::new("internal", msg));
            let _ = serde_json::to_writer(&mut *out, &line);
        }
    }

    /// The response as one line of JSON, without the final newline.
    pub fn to_line(&self) -> String {
        let mut v = Vec::new();
        self.write_line(&mut v);
        String::from_utf8(v).unwrap_or_default()
    }
}

/// The body of a response, one per op, or the error.
#[derive(Debug, Serialize)]
#[serde(untagged)]
pub enum Body<A = AnswerWire> {
    /// `load`.
    Load(LoadResp),
    /// `facts`.
    Facts(FactsResp),
    /// `query`.
    Query(QueryResp<A>),
    /// `cancel`.
    Cancel(CancelResp),
    /// `ping`.
    Ping(PingResp),
    /// `stats`.
    Stats(StatsResp),
    /// `shutdown`.
    Shutdown(ShutdownResp),
    /// `auth`.
    Auth(AuthResp),
    /// Any failure.
    Error(ErrorReply),
}

/// `{"error":{...}}`, the body of a failure.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ErrorReply {
    /// The error.
    pub error: ErrorBody,
}

/// The error object (docs/protocol.md §5).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ErrorBody {
    /// Machine-readable kind (`bad_request`, `syntax_error`, `no_program`, `auth_failed`,
    /// `too_large`, ...).
    pub kind: String,
    /// The predicate at fault, when there is one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pred: Option<String>,
    /// The message.
    #[serde(default)]
    pub message: String,
    /// Every diagnostic of a failed `load` or `facts`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub diagnostics: Vec<Diagnostic>,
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

/// One diagnostic of a `load` or `facts`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Diagnostic {
    /// `syntax_error`, `invalid_directive`, `undefined_predicate`, `unsupported`,
    /// `existence_error`, `no_query`, `io_error`.
    #[serde(default)]
    pub kind: String,
    /// `error` or `warning`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub severity: Option<String>,
    /// The predicate concerned.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pred: Option<String>,
    /// File (or program) of the position.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Line, from 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub line: Option<u32>,
    /// Column, from 1 (characters).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column: Option<u32>,
    /// The message (for syntax errors: the text after `Syntax error: `).
    #[serde(default)]
    pub message: String,
}

impl Diagnostic {
    /// `kind what` as the agent lists load warnings (`undefined_predicate member/2`).
    pub fn warning_text(&self) -> String {
        let kind = if self.kind.is_empty() {
            "warning"
        } else {
            &self.kind
        };
        format!("{kind} {}", self.pred.as_deref().unwrap_or(&self.message))
    }
}

/// Compile statistics of a `load` (the agent reads only the time).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LoadStats {
    /// User clauses (rules and facts, the dynamic facts of the text included).
    #[serde(default)]
    pub rules: u64,
    /// Generated dual clauses.
    #[serde(default)]
    pub duals: u64,
    /// NMR sub-checks.
    #[serde(default)]
    pub checks: u64,
    /// Predicates (both polarities).
    #[serde(default)]
    pub preds: u64,
    /// Reading and compiling, milliseconds.
    #[serde(default)]
    pub compile_ms: f64,
}

/// The body of a `load` response.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LoadResp {
    /// The program's name.
    #[serde(default)]
    pub name: String,
    /// Warnings of the load.
    #[serde(default)]
    pub warnings: Vec<Diagnostic>,
    /// Compile statistics.
    #[serde(default)]
    pub stats: LoadStats,
    /// The dynamic predicates, as declared.
    #[serde(default)]
    pub dynamic: Vec<String>,
    /// The fact version (0 after a load).
    #[serde(default)]
    pub version: u64,
    /// The [`Checksum`] of the fact tables (the load text's own facts of the dynamic
    /// predicates); absent from a server that does not take `base` and `checksum`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checksum: Option<Checksum>,
}

/// The body of a `facts` response.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FactsResp {
    /// Facts the changed predicates now hold.
    #[serde(default)]
    pub facts: u64,
    /// The new fact version.
    #[serde(default)]
    pub version: u64,
    /// The [`Checksum`] of the fact tables after the change; absent from a server that
    /// does not take `base` and `checksum`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checksum: Option<Checksum>,
}

/// The body of a `query` response; `A` is the type of an answer ([`Response`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct QueryResp<A = AnswerWire> {
    /// How the search ended (`complete` when absent).
    #[serde(default = "complete")]
    pub status: Status,
    /// The answers found (with every status).
    #[serde(default = "Vec::new")]
    pub answers: Vec<A>,
    /// The fact version the query saw.
    #[serde(default)]
    pub version: u64,
    /// Goal expansions of the whole query.
    #[serde(default)]
    pub steps: u64,
    /// Wall time of the query, milliseconds.
    #[serde(default)]
    pub ms: f64,
    /// The solver's own time to the first answer (or to the end of a search without one),
    /// milliseconds: without building the fact version, the answer's tree and its
    /// encoding; absent from a server that does not measure it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solve_ms: Option<f64>,
    /// With `"format":"text"`: the command line's output for these answers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub text: Option<String>,
}

/// The body of a `cancel` response.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct CancelResp {
    /// The request cancelled.
    pub target: Id,
    /// True when it was running or queued (it answers `cancelled`); false when it had
    /// finished or never existed.
    pub cancelled: bool,
}

/// The body of a `ping` response.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PingResp {
    /// Always true.
    pub pong: bool,
    /// The id of the request being handled, if any.
    #[serde(default)]
    pub busy: Option<Id>,
}

/// One loaded program in `stats`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ProgramStats {
    /// Its name.
    pub name: String,
    /// Its fact version.
    pub version: u64,
    /// Facts held by its dynamic predicates.
    pub facts: u64,
    /// Its compile statistics.
    pub stats: LoadStats,
    /// Queries answered on it.
    pub queries: u64,
}

/// The body of a `stats` response.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StatsResp {
    /// Loaded programs, by name.
    pub programs: Vec<ProgramStats>,
    /// Requests received (all ops).
    pub requests: u64,
    /// Queries answered.
    pub queries: u64,
    /// Milliseconds since the server (or the connection) started.
    pub uptime_ms: f64,
    /// Resident set size now, KiB (`null` where unknown).
    pub rss_kb: Option<u64>,
    /// Peak resident set size, KiB (`null` where unknown).
    pub peak_rss_kb: Option<u64>,
}

/// The body of a `shutdown` response.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShutdownResp {
    /// Always true.
    pub bye: bool,
}

/// The body of an `auth` response.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct AuthResp {
    /// Always true (a refused token is an `auth_failed` error).
    pub auth: bool,
}

fn complete() -> Status {
    Status::Complete
}

/// One answer of a `query` response.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AnswerWire {
    /// The bound or constrained variables as printed text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub text: Option<BTreeMap<String, String>>,
    /// Every named query variable as a typed term.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bindings: Option<BTreeMap<String, Term>>,
    /// The partial model, when asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<Vec<ModelItem>>,
    /// The justification, when asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tree: Option<Tree>,
    /// The `--human` text, when asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub human: Option<String>,
    /// The `--human` text under its older name.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tree_human: Option<String>,
    /// Goal expansions of this answer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<u64>,
}

/// One item of a model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelItem {
    /// `true` (`p`), `false` (`-p`), `"likely"` (`not -p`), `"unlikely"` (`not p`).
    pub truth: Truth,
    /// The literal's atom.
    pub value: Term,
}

/// The truth of a model item or of a `--json` tree node.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Truth {
    /// `true` / `false`.
    Bool(bool),
    /// `"likely"` / `"unlikely"` (or anything else the peer sends).
    Word(String),
}

// --------------------------------------------------------------------------------- terms

/// A number as sent: a JSON number, or a string beyond ±2^53.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Num {
    /// A JSON number.
    Num(serde_json::Number),
    /// Digits in a string.
    Str(String),
}

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Num::Num(n) => write!(f, "{n}"),
            Num::Str(s) => f.write_str(s),
        }
    }
}

/// A term (docs/protocol.md §4): a proper list is a JSON array, anything else an object
/// tagged by `type`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Term {
    /// A proper list.
    List(Vec<Term>),
    /// Any other term.
    Tagged(Tagged),
}

/// A term other than a proper list.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum Tagged {
    /// `a`.
    Atom {
        /// Its name.
        value: String,
    },
    /// An integer.
    Int {
        /// Its value.
        value: Num,
    },
    /// A float.
    Number {
        /// Its value.
        value: Num,
    },
    /// A rational.
    Rational {
        /// Numerator.
        numerator: Num,
        /// Denominator.
        denominator: Num,
    },
    /// A string.
    String {
        /// Its text.
        value: String,
    },
    /// A variable (no name for a singleton).
    Var {
        /// Its name.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
    },
    /// `f(args)`.
    Compound {
        /// The functor.
        functor: String,
        /// The arguments.
        args: Vec<Term>,
    },
}

impl Term {
    /// The term with every variable unnamed (engines name variables differently).
    pub fn anonymous(mut self) -> Term {
        self.forget_names();
        self
    }

    fn forget_names(&mut self) {
        match self {
            Term::List(items) => items.iter_mut().for_each(Term::forget_names),
            Term::Tagged(Tagged::Var { name }) => *name = None,
            Term::Tagged(Tagged::Compound { args, .. }) => {
                args.iter_mut().for_each(Term::forget_names)
            }
            Term::Tagged(_) => {}
        }
    }
}

// ---------------------------------------------------------------------------------- trees

/// The mark of a justification node (the compact form's `marks`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Mark {
    /// `""`: proved by its rule.
    #[default]
    None,
    /// `"c"`: proved by coinduction (`chs`).
    Chs,
    /// `"p"`: proved earlier (`proved`).
    Proved,
    /// `"a"`: an assumed abducible (`assume`).
    Assume,
}

impl Mark {
    /// The compact form's code.
    pub fn code(self) -> &'static str {
        match self {
            Mark::None => "",
            Mark::Chs => "c",
            Mark::Proved => "p",
            Mark::Assume => "a",
        }
    }

    fn of_code(s: &str) -> Option<Mark> {
        Some(match s {
            "" => Mark::None,
            "c" => Mark::Chs,
            "p" => Mark::Proved,
            "a" => Mark::Assume,
            _ => return None,
        })
    }
}

/// A justification tree (docs/protocol.md §3) in the compact form `[text, marks, children]`,
/// read and written. Dropping and walking are iterative, so a deep tree costs no stack;
/// reading one recurses once per level (bound the nesting first).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Tree {
    /// The literal as the plain tree prints it.
    pub text: String,
    /// Its mark.
    pub mark: Mark,
    /// The literals that justify it.
    pub children: Vec<Tree>,
}

impl Tree {
    /// A node without children.
    pub fn leaf(text: impl Into<String>, mark: Mark) -> Tree {
        Tree {
            text: text.into(),
            mark,
            children: Vec::new(),
        }
    }

    /// The literal with its mark, as the plain tree prints it (`chs(p)`, `proved(q)`).
    pub fn label(&self) -> String {
        match self.mark {
            Mark::None => self.text.clone(),
            Mark::Chs => format!("chs({})", self.text),
            Mark::Proved => format!("proved({})", self.text),
            Mark::Assume => format!("assume({})", self.text),
        }
    }

    /// The nodes in depth-first pre-order, with their depth (no recursion).
    pub fn walk(&self) -> impl Iterator<Item = (usize, &Tree)> {
        let mut stack = vec![(0usize, self)];
        std::iter::from_fn(move || {
            let (d, t) = stack.pop()?;
            stack.extend(t.children.iter().rev().map(|c| (d + 1, c)));
            Some((d, t))
        })
    }

    /// The tree's lines, indented three spaces per level.
    pub fn lines(&self) -> Vec<String> {
        self.walk()
            .map(|(d, t)| format!("{}{}", "   ".repeat(d), t.label()))
            .collect()
    }
}

impl Drop for Tree {
    fn drop(&mut self) {
        let mut stack = std::mem::take(&mut self.children);
        while let Some(mut t) = stack.pop() {
            stack.append(&mut t.children);
        }
    }
}

impl Serialize for Tree {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(3)?;
        t.serialize_element(&self.text)?;
        t.serialize_element(self.mark.code())?;
        t.serialize_element(&self.children)?;
        t.end()
    }
}

impl<'de> Deserialize<'de> for Tree {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Tree;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a tree node [text, marks, children]")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut a: A) -> Result<Tree, A::Error> {
                let text: String = a
                    .next_element()?
                    .ok_or_else(|| de::Error::invalid_length(0, &self))?;
                let marks: Cow<'de, str> = a
                    .next_element()?
                    .ok_or_else(|| de::Error::invalid_length(1, &self))?;
                let mark = Mark::of_code(&marks).ok_or_else(|| {
                    de::Error::invalid_value(de::Unexpected::Str(&marks), &"\"\", c, p or a")
                })?;
                let children: Vec<Tree> = a
                    .next_element()?
                    .ok_or_else(|| de::Error::invalid_length(2, &self))?;
                if a.next_element::<IgnoredAny>()?.is_some() {
                    return Err(de::Error::invalid_length(4, &self));
                }
                Ok(Tree {
                    text,
                    mark,
                    children,
                })
            }
        }
        d.deserialize_any(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip<T>(v: &T)
    where
        T: Serialize + serde::de::DeserializeOwned + PartialEq + std::fmt::Debug,
    {
        let line = serde_json::to_string(v).unwrap();
        let back: T = serde_json::from_str(&line).unwrap();
        assert_eq!(&back, v, "{line}");
    }

    #[test]
    fn every_request_round_trips() {
        let dynamic = vec!["at/2".to_string()];
        let reqs = [
            Request::Auth {
                token: "t0ken".into(),
            },
            Request::Load(LoadReq {
                name: "slice".into(),
                text: Some("p :- not q.\n".into()),
                dynamic: Cow::Borrowed(&dynamic),
                options: LoadOptions {
                    forall: Some(Forall::Prev),
                    unknown: Some(Unknown::Error),
                },
                ..LoadReq::default()
            }),
            Request::Load(LoadReq {
                files: Some(vec!["a.pl".into(), "b.pl".into()]),
                ..LoadReq::default()
            }),
            Request::Facts(FactsReq {
                name: "slice".into(),
                replace: vec!["at/2".into()],
                text: Some("at(d, \"w\").\n".into()),
                ..FactsReq::default()
            }),
            Request::Facts(FactsReq {
                add: Some("at(e, w).".into()),
                remove: Some("at(d, \"w\").".into()),
                ..FactsReq::default()
            }),
            Request::Query(QueryReq {
                name: "slice".into(),
                query: Some("p(X)".into()),
                max_answers: 1,
                timeout_ms: Some(1000),
                model: false,
                tree: TreeOpt::Mid,
                tree_format: Some(TreeFormat::Compact),
                human: Some(true),
                ..QueryReq::default()
            }),
            Request::Query(QueryReq {
                name: "full".into(),
                query: Some("q".into()),
                max_answers: 0,
                timeout_ms: Some(5),
                max_steps: Some(100),
                tree: TreeOpt::Long,
                tree_format: Some(TreeFormat::Json),
                nmr: false,
                forall: Some(Forall::All),
                format: Some(Format::Text),
                ..QueryReq::default()
            }),
            Request::Query(QueryReq::default()),
            Request::Cancel { target: Id::Num(3) },
            Request::Cancel {
                target: Id::Str("q7".into()),
            },
            Request::Ping {},
            Request::Stats {},
            Request::Shutdown {},
        ];
        let mut ops = Vec::new();
        for (i, req) in reqs.into_iter().enumerate() {
            let e = Envelope { id: i as u64, req };
            let line = e.line();
            let prefix = format!("{{\"id\":{i},\"op\":\"{}\"", e.req.op());
            assert!(line.starts_with(&prefix), "{line}");
            assert!(line.ends_with("}\n") && !line[..line.len() - 1].contains('\n'));
            let back: Envelope = serde_json::from_str(&line).unwrap();
            assert_eq!(back, e, "{line}");
            // the server's reader gives the same request and id
            let p = parse_request(line.trim_end());
            assert_eq!(p.id, Some(Id::Num(i as u64)), "{line}");
            assert_eq!(p.req.as_ref(), Ok(&e.req), "{line}");
            ops.push(e.req.op());
        }
        ops.dedup();
        assert_eq!(
            ops,
            [
                "auth", "load", "facts", "query", "cancel", "ping", "stats", "shutdown"
            ]
        );
        for t in [TreeOpt::Off, TreeOpt::Mid, TreeOpt::Pos, TreeOpt::Long] {
            round_trip(&t);
        }
        assert_eq!(
            serde_json::from_str::<TreeOpt>("true").unwrap(),
            TreeOpt::Mid
        );
        assert_eq!(
            serde_json::from_str::<TreeOpt>("null").unwrap(),
            TreeOpt::Off
        );
        assert!(serde_json::from_str::<TreeOpt>("\"tall\"").is_err());
    }

    #[test]
    fn the_agents_requests_are_written_as_before() {
        // the fields a client leaves at their defaults are not written: the reference
        // driver refuses some of them
        let q = Request::Query(QueryReq {
            name: "slice".into(),
            query: Some("p(A)".into()),
            timeout_ms: Some(2000),
            model: false,
            tree: TreeOpt::Mid,
            tree_format: Some(TreeFormat::Compact),
            human: Some(false),
            ..QueryReq::default()
        });
        assert_eq!(
            request_line(3, &q),
            "{\"id\":3,\"op\":\"query\",\"name\":\"slice\",\"query\":\"p(A)\",\"max_answers\":1,\
             \"timeout_ms\":2000,\"model\":false,\"tree\":\"mid\",\"tree_format\":\"compact\",\
             \"human\":false}\n"
        );
        let l = Request::Load(LoadReq {
            name: "kb".into(),
            text: Some("p.".into()),
            options: LoadOptions {
                forall: Some(Forall::Prev),
                unknown: None,
            },
            ..LoadReq::default()
        });
        assert_eq!(
            request_line(1, &l),
            "{\"id\":1,\"op\":\"load\",\"name\":\"kb\",\"text\":\"p.\",\"dynamic\":[],\
             \"options\":{\"forall\":\"prev\"}}\n"
        );
    }

    #[test]
    fn the_server_reads_defaults_and_refuses_bad_fields() {
        let p = parse_request(r#"{"id":"a","op":"query","tree":"pos","max_answers":0}"#);
        assert_eq!(p.id, Some(Id::Str("a".into())));
        let Ok(Request::Query(q)) = p.req else {
            panic!("{p:?}")
        };
        assert_eq!(q.name, DEFAULT_PROGRAM);
        assert_eq!((q.tree, q.max_answers, q.query), (TreeOpt::Pos, 0, None));
        assert!(q.model && q.nmr && q.human.is_none() && q.timeout_ms.is_none());
        let p = parse_request(r#"{"id":-2.5,"op":"facts","name":null,"text":""}"#);
        assert_eq!(
            p.id,
            Some(Id::Other(serde_json::Number::from_f64(-2.5).unwrap()))
        );
        let Ok(Request::Facts(f)) = p.req else {
            panic!("{p:?}")
        };
        assert_eq!((f.name.as_ref(), f.text.as_deref()), ("kb", Some("")));
        let p = parse_request(r#"{"id":1,"op":"load","options":{"unknown":"fail"}}"#);
        let Ok(Request::Load(l)) = p.req else {
            panic!("{p:?}")
        };
        assert_eq!(l.options.unknown, Some(Unknown::Silent));
        assert_eq!((l.text, l.files), (None, None));

        let err = |line: &str| {
            let p = parse_request(line);
            let e = p.req.expect_err(line);
            (p.id, e.kind, e.message)
        };
        let (id, kind, msg) = err("{not json");
        assert_eq!((id, kind.as_str()), (None, "bad_request"));
        assert!(msg.starts_with("malformed JSON: "), "{msg}");
        let (_, kind, msg) = err("[1,2]");
        assert_eq!(
            (kind.as_str(), msg.as_str()),
            ("bad_request", "a request must be a JSON object")
        );
        let (id, _, msg) = err(r#"{"op":"ping"}"#);
        assert_eq!(
            (id, msg.as_str()),
            (None, "field `id`: missing (a number or a string)")
        );
        let (id, _, msg) = err(r#"{"id":[1],"op":"ping"}"#);
        assert_eq!(
            (id, msg.as_str()),
            (None, "field `id`: expected a number or a string, got [1]")
        );
        let (id, _, msg) = err(r#"{"id":4}"#);
        assert_eq!(
            (id, msg.as_str()),
            (Some(Id::Num(4)), "field `op`: missing")
        );
        let (_, _, msg) = err(r#"{"id":4,"op":7}"#);
        assert_eq!(msg, "field `op`: expected a string, got 7");
        let (id, kind, msg) = err(r#"{"id":5,"op":"frobnicate"}"#);
        assert_eq!((id, kind.as_str()), (Some(Id::Num(5)), "unknown_op"));
        assert_eq!(
            msg,
            "unknown op `frobnicate` (expected load, facts, query, cancel, ping, stats or shutdown)"
        );
        for (line, field) in [
            (r#"{"id":5,"op":"query","quer":"p"}"#, "`quer`"),
            (
                r#"{"id":5,"op":"query","tree":7}"#,
                "field `tree`: expected false",
            ),
            (
                r#"{"id":5,"op":"query","format":"xml"}"#,
                "field `format`: expected \"json\" or \"text\", got \"xml\"",
            ),
            (
                r#"{"id":5,"op":"query","tree_format":"svg"}"#,
                "field `tree_format`",
            ),
            (r#"{"id":5,"op":"query","forall":"some"}"#, "field `forall`"),
            (
                r#"{"id":5,"op":"load","options":{"forall":1}}"#,
                "field `options.forall`",
            ),
            (
                r#"{"id":5,"op":"load","options":{"unknown":"loud"}}"#,
                "field `options.unknown`",
            ),
            (r#"{"id":5,"op":"load","options":{"speed":1}}"#, "`speed`"),
            (r#"{"id":5,"op":"load","files":"a.pl"}"#, "invalid type"),
            (r#"{"id":5,"op":"facts","replace":"p/1"}"#, "invalid type"),
            (
                r#"{"id":5,"op":"facts","add":"p.","checksum":"xyz"}"#,
                "16 hex digits",
            ),
            (
                r#"{"id":5,"op":"facts","add":"p.","checksum":"0123456789abcdeg"}"#,
                "16 hex digits",
            ),
            (
                r#"{"id":5,"op":"facts","add":"p.","base":-1}"#,
                "invalid value",
            ),
            (
                r#"{"id":5,"op":"facts","add":"p.","checksum":7}"#,
                "invalid type",
            ),
            (r#"{"id":5,"op":"cancel"}"#, "`target`"),
            (r#"{"id":5,"op":"cancel","target":[1]}"#, "did not match"),
            (r#"{"id":5,"op":"ping","x":1}"#, "`x`"),
            (r#"{"id":5,"op":"auth"}"#, "`token`"),
        ] {
            let (id, kind, msg) = err(line);
            assert_eq!(
                (id, kind.as_str()),
                (Some(Id::Num(5)), "bad_request"),
                "{line}"
            );
            assert!(msg.contains(field), "{line}: {msg}");
            let op = line
                .split("\"op\":\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            assert!(msg.starts_with(&format!("op `{op}`: ")), "{line}: {msg}");
        }
    }

    #[test]
    fn every_response_round_trips() {
        round_trip(&ReplyHead {
            id: Some(Id::Num(3)),
            ok: true,
            error: None,
        });
        let error = ErrorBody {
            kind: "syntax_error".into(),
            pred: Some("p/1".into()),
            message: "bad".into(),
            diagnostics: vec![Diagnostic {
                kind: "syntax_error".into(),
                severity: Some("error".into()),
                pred: None,
                file: Some("kb".into()),
                line: Some(3),
                column: Some(7),
                message: "operator expected".into(),
            }],
        };
        round_trip(&ReplyHead {
            id: None,
            ok: false,
            error: Some(error.clone()),
        });
        round_trip(&ReplyHead {
            id: Some(Id::Str("c".into())),
            ok: true,
            error: None,
        });
        round_trip(&ReplyHead {
            id: Some(Id::Other(serde_json::Number::from(-1))),
            ok: true,
            error: None,
        });
        let w = Diagnostic {
            kind: "undefined_predicate".into(),
            pred: Some("member/2".into()),
            ..Default::default()
        };
        assert_eq!(w.warning_text(), "undefined_predicate member/2");
        let stats = LoadStats {
            rules: 9,
            duals: 35,
            checks: 1,
            preds: 29,
            compile_ms: 1.5,
        };
        let load = LoadResp {
            name: "slice".into(),
            warnings: vec![w],
            stats,
            dynamic: vec!["at/2".into()],
            version: 0,
            checksum: Some(Checksum::EMPTY),
        };
        round_trip(&load);
        round_trip(&FactsResp {
            facts: 4,
            version: 9,
            checksum: Some(Checksum(u64::MAX)),
        });
        round_trip(&FactsResp {
            facts: 4,
            version: 9,
            checksum: None,
        });
        let term = |s: &str| -> Term { serde_json::from_str(s).unwrap() };
        for status in [
            Status::Complete,
            Status::Timeout,
            Status::Limit,
            Status::Cancelled,
        ] {
            round_trip(&QueryResp {
                status,
                answers: vec![AnswerWire {
                    text: Some([("A".to_string(), "f(1)".to_string())].into()),
                    bindings: Some(
                        [(
                            "A".to_string(),
                            term(
                                r#"{"type":"compound","functor":"f","args":[{"type":"int","value":1}]}"#,
                            ),
                        )]
                        .into(),
                    ),
                    model: Some(vec![
                        ModelItem {
                            truth: Truth::Bool(false),
                            value: term(r#"{"type":"atom","value":"q"}"#),
                        },
                        ModelItem {
                            truth: Truth::Word("likely".into()),
                            value: term(
                                r#"[{"type":"rational","numerator":1,"denominator":"3"},{"type":"var"},{"type":"string","value":"s"},{"type":"number","value":2.5}]"#,
                            ),
                        },
                    ]),
                    tree: Some(Tree {
                        text: "query".into(),
                        mark: Mark::None,
                        children: vec![Tree::leaf("p", Mark::Chs), Tree::leaf("q", Mark::Assume)],
                    }),
                    human: Some("p holds".into()),
                    tree_human: None,
                    steps: Some(12),
                }],
                version: 3,
                steps: 40,
                ms: 0.25,
                solve_ms: Some(0.125),
                text: (status == Status::Limit).then(|| "% Query\n?- p.\n".into()),
            });
        }
        // an absent status is `complete`
        let q: QueryResp = serde_json::from_str(r#"{"answers":[]}"#).unwrap();
        assert_eq!(q.status, Status::Complete);
        assert!(serde_json::from_str::<QueryResp>(r#"{"status":"exploded"}"#).is_err());
        let cancel = CancelResp {
            target: Id::Num(7),
            cancelled: true,
        };
        round_trip(&cancel);
        let ping = PingResp {
            pong: true,
            busy: Some(Id::Str("q".into())),
        };
        round_trip(&ping);
        let stats_resp = StatsResp {
            programs: vec![ProgramStats {
                name: "kb".into(),
                version: 2,
                facts: 5,
                stats,
                queries: 3,
            }],
            requests: 10,
            queries: 3,
            uptime_ms: 12.5,
            rss_kb: Some(5000),
            peak_rss_kb: None,
        };
        round_trip(&stats_resp);
        round_trip(&ShutdownResp { bye: true });
        round_trip(&AuthResp { auth: true });
        round_trip(&ErrorReply {
            error: error.clone(),
        });

        // whole response lines: the head first, then the op's body, as the clients read
        // them; keys in the fixed order
        let lines: Vec<(Response, &str)> = vec![
            (
                Response::ok(Some(Id::Num(1)), Body::Load(load.clone())),
                "{\"id\":1,\"ok\":true,\"name\":",
            ),
            (
                Response::ok(
                    Some(Id::Num(2)),
                    Body::Facts(FactsResp {
                        facts: 1,
                        version: 2,
                        checksum: None,
                    }),
                ),
                "{\"id\":2,\"ok\":true,\"facts\":1,\"version\":2}",
            ),
            (
                Response::ok(
                    Some(Id::Num(3)),
                    Body::Query(QueryResp {
                        status: Status::Timeout,
                        answers: vec![],
                        version: 1,
                        steps: 5,
                        ms: 1.0,
                        solve_ms: None,
                        text: None,
                    }),
                ),
                "{\"id\":3,\"ok\":true,\"status\":\"timeout\",\"answers\":[],\"version\":1,\"steps\":5,\"ms\":1.0}",
            ),
            (
                Response::ok(Some(Id::Num(4)), Body::Cancel(cancel.clone())),
                "{\"id\":4,\"ok\":true,\"target\":7,\"cancelled\":true}",
            ),
            (
                Response::ok(
                    Some(Id::Num(5)),
                    Body::Ping(PingResp {
                        pong: true,
                        busy: None,
                    }),
                ),
                "{\"id\":5,\"ok\":true,\"pong\":true,\"busy\":null}",
            ),
            (
                Response::ok(Some(Id::Num(6)), Body::Stats(stats_resp.clone())),
                "{\"id\":6,\"ok\":true,\"programs\":[{\"name\":\"kb\"",
            ),
            (
                Response::ok(Some(Id::Num(7)), Body::Shutdown(ShutdownResp { bye: true })),
                "{\"id\":7,\"ok\":true,\"bye\":true}",
            ),
            (
                Response::ok(None, Body::Auth(AuthResp { auth: true })),
                "{\"id\":null,\"ok\":true,\"auth\":true}",
            ),
            (
                Response::err(Some(Id::Num(9)), error.clone()),
                "{\"id\":9,\"ok\":false,\"error\":{\"kind\":\"syntax_error\",\"pred\":\"p/1\",\"message\":\"bad\",\"diagnostics\":[{\"kind\":\"syntax_error\",\"severity\":\"error\",\"file\":\"kb\",\"line\":3,\"column\":7,\"message\":\"operator expected\"}]}}",
            ),
        ];
        for (r, prefix) in &lines {
            let line = r.to_line();
            assert!(line.starts_with(prefix), "{line}");
            let head: ReplyHead = serde_json::from_str(&line).unwrap();
            assert_eq!((&head.id, head.ok), (&r.id, r.ok), "{line}");
            match &r.body {
                Body::Load(b) => assert_eq!(&serde_json::from_str::<LoadResp>(&line).unwrap(), b),
                Body::Facts(b) => assert_eq!(&serde_json::from_str::<FactsResp>(&line).unwrap(), b),
                Body::Query(b) => assert_eq!(&serde_json::from_str::<QueryResp>(&line).unwrap(), b),
                Body::Cancel(b) => {
                    assert_eq!(&serde_json::from_str::<CancelResp>(&line).unwrap(), b)
                }
                Body::Ping(b) => assert_eq!(&serde_json::from_str::<PingResp>(&line).unwrap(), b),
                Body::Stats(b) => assert_eq!(&serde_json::from_str::<StatsResp>(&line).unwrap(), b),
                Body::Shutdown(b) => {
                    assert_eq!(&serde_json::from_str::<ShutdownResp>(&line).unwrap(), b)
                }
                Body::Auth(b) => assert_eq!(&serde_json::from_str::<AuthResp>(&line).unwrap(), b),
                Body::Error(b) => assert_eq!(head.error.as_ref(), Some(&b.error)),
            }
        }
    }

    #[test]
    fn an_exchange_replays() {
        let doc = include_str!("lib.rs");
        let lines: Vec<&str> = doc
            .lines()
            .filter_map(|l| {
                l.strip_prefix("//! → ")
                    .or_else(|| l.strip_prefix("//! ← "))
            })
            .collect();
        assert_eq!(lines.len(), 8);
        for (i, l) in lines.iter().enumerate() {
            let id = i as u64 / 2 + 1;
            if i % 2 == 0 {
                let r: Envelope = serde_json::from_str(l).unwrap();
                assert_eq!(r.id, id);
            } else {
                let head: ReplyHead = serde_json::from_str(l).unwrap();
                assert_eq!(head.id, Some(Id::Num(id)));
                assert_eq!(head.ok, i != 7, "{l}");
            }
        }
        let q: QueryResp = serde_json::from_str(lines[5]).unwrap();
        let a = &q.answers[0];
        assert_eq!(a.text.as_ref().unwrap()["A"], "hover");
        let t = a.tree.as_ref().unwrap();
        assert_eq!(t.lines(), ["query", "   choose_action(hover,s,g)"]);
        let l: LoadResp = serde_json::from_str(lines[1]).unwrap();
        assert!((l.stats.compile_ms - 1.9).abs() < 1e-9);
        let e: ReplyHead = serde_json::from_str(lines[7]).unwrap();
        assert_eq!(e.error.unwrap().kind, "no_program");
    }

    #[test]
    fn trees_read_the_compact_form_and_refuse_bad_nodes() {
        let text = r#"["query","",[["p","",[["not q","",[["p","c",[]]]]]],["r","p",[]]]]"#;
        let t: Tree = serde_json::from_str(text).unwrap();
        assert_eq!(
            t.lines(),
            [
                "query",
                "   p",
                "      not q",
                "         chs(p)",
                "   proved(r)"
            ]
        );
        assert_eq!(serde_json::to_string(&t).unwrap(), text);
        for bad in [
            r#"["p","x",[]]"#,
            r#"["p",""]"#,
            r#"["p","",[],1]"#,
            r#"[1,"",[]]"#,
            r#"{"node":1}"#,
        ] {
            assert!(serde_json::from_str::<Tree>(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn a_deep_tree_walks_and_drops_without_recursion() {
        let mut t = Tree::leaf("p", Mark::None);
        for _ in 0..200_000 {
            t = Tree {
                text: "p".into(),
                mark: Mark::None,
                children: vec![t],
            };
        }
        assert_eq!(t.walk().count(), 200_001);
        drop(t);
    }

    #[test]
    fn anonymous_terms_forget_variable_names() {
        let t: Term = serde_json::from_str(
            r#"{"type":"compound","functor":"f","args":[[{"type":"var","name":"X"}],{"type":"var","name":"Y"}]}"#,
        )
        .unwrap();
        let none: Term = serde_json::from_str(
            r#"{"type":"compound","functor":"f","args":[[{"type":"var"}],{"type":"var"}]}"#,
        )
        .unwrap();
        assert_ne!(t, none);
        assert_eq!(t.anonymous(), none);
    }
}
