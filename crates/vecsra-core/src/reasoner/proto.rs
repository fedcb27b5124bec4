//! The engine protocol as the agent's clients speak it (docs/protocol.md): one set of serde
//! types for every request, every response body, the status, the error object, terms and
//! the justification tree. [`super::pipe`] and [`super::tcp`] write [`Envelope`]s and read
//! replies in two typed steps: the head ([`ReplyHead`]: `id`, `ok`, `error`) of every line,
//! then, for the reply awaited, the body of its op ([`LoadResp`], [`FactsResp`],
//! [`QueryResp`]). Fields the client does not use are skipped without being kept. Every
//! line is read within [`super::reply::ReplyLimits`] first, so the recursive serde parse never
//! nests past the depth bound.
//!
//! One replayed exchange (the agent's first decision; `docs/protocol.md` §8 has a longer one):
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

use serde::de::{self, IgnoredAny, MapAccess, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

pub use super::QueryStatus as Status;
use super::reply::{ReplyLimits, parse_reply};
use super::{Answer, LoadInfo, ProgramSpec, QueryOptions, QueryResult};
use crate::error::CoreError;

// ------------------------------------------------------------------------------ requests

/// A request line: `{"id":..,"op":..,<the op's fields>}` (id and op first).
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

/// Every request the agent's clients send (docs/protocol.md §2, §6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum Request<'a> {
    /// Present the token (TCP).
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
        target: u64,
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

/// `load`: compile `text` as program `name` with its dynamic predicates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LoadReq<'a> {
    /// The program's name.
    pub name: Cow<'a, str>,
    /// The program text.
    pub text: Cow<'a, str>,
    /// `name/arity` of the predicates `facts` may change.
    pub dynamic: Cow<'a, [String]>,
    /// Compile options.
    pub options: LoadOptions,
}

/// The `options` of a `load`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct LoadOptions {
    /// The program's forall algorithm.
    pub forall: super::Forall,
}

/// `facts`: the facts of `replace` become those of `text`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FactsReq<'a> {
    /// The program.
    pub name: Cow<'a, str>,
    /// The predicates replaced.
    pub replace: Vec<Cow<'a, str>>,
    /// Their new facts.
    pub text: Cow<'a, str>,
}

/// The `tree` option of a query.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TreeOpt {
    /// No tree (`false`).
    #[default]
    Off,
    /// The default filter (`"mid"`).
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
        struct V;
        impl Visitor<'_> for V {
            type Value = TreeOpt;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("false, true, \"mid\", \"pos\" or \"long\"")
            }
            fn visit_bool<E: de::Error>(self, b: bool) -> Result<TreeOpt, E> {
                Ok(if b { TreeOpt::Mid } else { TreeOpt::Off })
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<TreeOpt, E> {
                match s {
                    "mid" => Ok(TreeOpt::Mid),
                    "pos" => Ok(TreeOpt::Pos),
                    "long" => Ok(TreeOpt::Long),
                    _ => Err(E::invalid_value(de::Unexpected::Str(s), &self)),
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// The `tree_format` of a query.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TreeFormat {
    /// `[text, marks, children]` nodes ([`Tree`]).
    Compact,
    /// `--json` nodes.
    Json,
}

/// `query`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct QueryReq<'a> {
    /// The program.
    pub name: Cow<'a, str>,
    /// The literals asked.
    pub query: Cow<'a, str>,
    /// Answers wanted (0: all).
    pub max_answers: u64,
    /// The engine-side time limit.
    pub timeout_ms: u64,
    /// Include each answer's model.
    pub model: bool,
    /// Include the justification tree.
    pub tree: TreeOpt,
    /// The tree's form, when a tree is asked for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tree_format: Option<TreeFormat>,
    /// Include the `--human` text (not sent when `None`: the reference driver refuses it
    /// in some requests).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub human: Option<bool>,
}

// ----------------------------------------------------------------------------- responses

/// A response's id: the request's (a number here; the server echoes strings too), or
/// `null` for a line the server could not read.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Id {
    /// A numeric id.
    Num(u64),
    /// A string id.
    Str(String),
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

/// The error object (docs/protocol.md §5).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ErrorBody {
    /// Machine-readable kind (`syntax_error`, `no_program`, `auth_failed`, ...).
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

/// One diagnostic of a `load` or `facts`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Diagnostic {
    /// `syntax_error`, `undefined_predicate`, ...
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
    /// Column, from 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column: Option<u32>,
    /// The message.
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

/// Compile statistics of a `load` (the client reads only the time).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LoadStats {
    /// Reading and compiling, milliseconds.
    #[serde(default)]
    pub compile_ms: f64,
}

/// The body of a `load` response.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LoadResp {
    /// Warnings of the load.
    #[serde(default)]
    pub warnings: Vec<Diagnostic>,
    /// Compile statistics.
    #[serde(default)]
    pub stats: LoadStats,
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
}

/// The body of a `query` response.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct QueryResp {
    /// How the search ended (`complete` when absent).
    #[serde(default = "complete")]
    pub status: Status,
    /// The answers found.
    #[serde(default)]
    pub answers: Vec<AnswerWire>,
    /// Wall time of the query, milliseconds.
    #[serde(default)]
    pub ms: f64,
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

impl AnswerWire {
    /// The bindings as printed text: `text`, else each typed binding printed.
    pub fn binding_texts(&mut self) -> BTreeMap<String, String> {
        match (self.text.take(), &self.bindings) {
            (Some(t), _) => t,
            (None, Some(b)) => b.iter().map(|(k, t)| (k.clone(), t.text())).collect(),
            (None, None) => BTreeMap::new(),
        }
    }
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
    /// The term as the engine prints it (`move_to(w1)`, `[a,b]`, `X`).
    pub fn text(&self) -> String {
        use vecsra_scasp::output::write::atom_text;
        match self {
            Term::List(items) => format!(
                "[{}]",
                items.iter().map(Term::text).collect::<Vec<_>>().join(",")
            ),
            Term::Tagged(t) => match t {
                Tagged::Atom { value } => atom_text(value),
                Tagged::Int { value } | Tagged::Number { value } => value.to_string(),
                Tagged::Rational {
                    numerator,
                    denominator,
                } => {
                    let d = denominator.to_string();
                    if d == "1" {
                        numerator.to_string()
                    } else {
                        format!("{numerator}/{d}")
                    }
                }
                Tagged::Var { name } => name.clone().unwrap_or_else(|| "_".into()),
                Tagged::String { value } => format!("{value:?}"),
                Tagged::Compound { functor, args } => format!(
                    "{}({})",
                    atom_text(functor),
                    args.iter().map(Term::text).collect::<Vec<_>>().join(",")
                ),
            },
        }
    }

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

/// A justification tree (docs/protocol.md §3), read from the compact form `[text, marks,
/// children]` (or the `--json` node form `{"node":..,"children":[..]}`) and written in the
/// compact form. Dropping and printing are iterative, so a deep tree costs no stack; reading
/// one is bounded by the reply's nesting bound ([`super::reply`]).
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

/// A `--json` tree node's literal.
#[derive(Deserialize)]
struct JsonNode {
    value: Term,
    #[serde(default)]
    truth: Option<Truth>,
    #[serde(default)]
    chs: bool,
    #[serde(default)]
    proved: bool,
    #[serde(default)]
    assume: bool,
}

impl<'de> Deserialize<'de> for Tree {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Tree;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a tree node [text, marks, children] or {\"node\":..,\"children\":..}")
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
            fn visit_map<A: MapAccess<'de>>(self, mut a: A) -> Result<Tree, A::Error> {
                let mut node: Option<JsonNode> = None;
                let mut children = Vec::new();
                while let Some(k) = a.next_key::<Cow<'de, str>>()? {
                    match &*k {
                        "node" => node = Some(a.next_value()?),
                        "children" => children = a.next_value()?,
                        _ => {
                            a.next_value::<IgnoredAny>()?;
                        }
                    }
                }
                let n = node.ok_or_else(|| de::Error::missing_field("node"))?;
                let value = n.value.text();
                let text = match &n.truth {
                    Some(Truth::Bool(false)) => format!("not {value}"),
                    Some(Truth::Word(w)) if w == "likely" => format!("not -{value}"),
                    Some(Truth::Word(w)) if w == "unlikely" => format!("-{value}"),
                    _ => value,
                };
                let mark = if n.chs {
                    Mark::Chs
                } else if n.proved {
                    Mark::Proved
                } else if n.assume {
                    Mark::Assume
                } else {
                    Mark::None
                };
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

// ---------------------------------------------------------------------- the clients' glue

/// The reply awaited, found: its head and its line (the body is read by [`Reply::body`]).
#[derive(Debug)]
pub(crate) struct Reply {
    /// `id`, `ok`, `error`.
    pub head: ReplyHead,
    /// The whole line.
    pub line: Vec<u8>,
}

impl Reply {
    /// `Ok` for `"ok":true`, else the engine's error with its diagnostics
    /// ([`CoreError::EngineRequest`]); a refusal without an error object is a protocol error.
    pub(crate) fn check(&self, during: &str) -> Result<(), CoreError> {
        if self.head.ok {
            return Ok(());
        }
        let Some(err) = &self.head.error else {
            return Err(CoreError::Protocol {
                during: during.to_string(),
                message: format!(
                    "a refusal without an error object: {}",
                    super::reply::excerpt(&self.line)
                ),
            });
        };
        let mut message = err.message.clone();
        for d in &err.diagnostics {
            let pos = match (d.line, d.column) {
                (Some(l), Some(c)) => format!("{l}:{c}: "),
                _ => String::new(),
            };
            message.push_str(&format!("\n  {pos}{}", d.message));
        }
        Err(CoreError::EngineRequest {
            during: during.to_string(),
            kind: err.kind.clone(),
            message,
        })
    }

    /// The body of the reply as `T` (within `limits`); a body of the wrong shape is a bad
    /// reply.
    pub(crate) fn body<T>(&self, limits: &ReplyLimits, during: &str) -> Result<T, CoreError>
    where
        T: serde::de::DeserializeOwned + Send,
    {
        parse_reply(&self.line, limits).map_err(|f| f.during(during))
    }

    /// [`Reply::check`], then the body.
    pub(crate) fn ok_body<T>(&self, limits: &ReplyLimits, during: &str) -> Result<T, CoreError>
    where
        T: serde::de::DeserializeOwned + Send,
    {
        self.check(during)?;
        self.body(limits, during)
    }
}

/// The `load` request of `p`.
pub(crate) fn load_req(p: &ProgramSpec) -> Request<'_> {
    Request::Load(LoadReq {
        name: Cow::Borrowed(&p.name),
        text: Cow::Borrowed(&p.text),
        dynamic: Cow::Borrowed(&p.dynamic),
        options: LoadOptions { forall: p.forall },
    })
}

/// The `facts` request setting each of `preds` to its text.
pub(crate) fn facts_req<'a>(
    program: &'a str,
    preds: impl IntoIterator<Item = (&'a String, &'a String)>,
) -> Request<'a> {
    let (replace, text) = super::facts_request_parts(preds);
    Request::Facts(FactsReq {
        name: Cow::Borrowed(program),
        replace: replace
            .into_iter()
            .map(|p| Cow::Borrowed(p.as_str()))
            .collect(),
        text: Cow::Owned(text),
    })
}

/// [`facts_req`] owning its texts.
pub(crate) fn facts_req_owned<'a>(
    program: &str,
    preds: impl IntoIterator<Item = (&'a String, &'a String)>,
) -> Request<'static> {
    let (replace, text) = super::facts_request_parts(preds);
    Request::Facts(FactsReq {
        name: Cow::Owned(program.to_string()),
        replace: replace.into_iter().map(|p| Cow::Owned(p.clone())).collect(),
        text: Cow::Owned(text),
    })
}

/// The agent's `query`: the first answer, no model, the default tree in compact form (the
/// agent records every decision's justification), `--human` when asked.
pub(crate) fn agent_query<'a>(name: &'a str, query: &'a str, opts: &QueryOptions) -> Request<'a> {
    Request::Query(QueryReq {
        name: Cow::Borrowed(name),
        query: Cow::Borrowed(query),
        max_answers: 1,
        timeout_ms: millis(opts.timeout),
        model: false,
        tree: TreeOpt::Mid,
        tree_format: Some(TreeFormat::Compact),
        human: Some(opts.human),
    })
}

/// A duration in whole milliseconds (saturating).
pub(crate) fn millis(d: std::time::Duration) -> u64 {
    u64::try_from(d.as_millis()).unwrap_or(u64::MAX)
}

impl From<LoadResp> for LoadInfo {
    fn from(r: LoadResp) -> LoadInfo {
        LoadInfo {
            warnings: r.warnings.iter().map(Diagnostic::warning_text).collect(),
            compile_ms: r.stats.compile_ms,
        }
    }
}

impl From<QueryResp> for QueryResult {
    /// The first answer's bindings as text, its tree and `--human` text moved out.
    fn from(r: QueryResp) -> QueryResult {
        let answer = r.answers.into_iter().next().map(|mut a| Answer {
            bindings: a.binding_texts(),
            tree: a.tree.take(),
            human: a.human.take().or_else(|| a.tree_human.take()),
            steps: a.steps,
        });
        QueryResult {
            status: r.status,
            answer,
            engine_ms: r.ms,
        }
    }
}

impl ModelItem {
    /// The literal as text (`p(a)`, `-p(a)`, `not -p(a)`, `not p(a)`), variables unnamed.
    pub fn literal(&self) -> String {
        let t = self.value.clone().anonymous().text();
        match &self.truth {
            Truth::Bool(true) => t,
            Truth::Bool(false) => format!("-{t}"),
            Truth::Word(w) if w == "likely" => format!("not -{t}"),
            Truth::Word(w) if w == "unlikely" => format!("not {t}"),
            Truth::Word(w) => format!("{w:?}:{t}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reasoner::reply::{ReplyLimits, parse_reply};

    fn round_trip<T>(v: &T) -> T
    where
        T: Serialize + serde::de::DeserializeOwned + PartialEq + std::fmt::Debug + Send,
    {
        let line = serde_json::to_string(v).unwrap();
        let back: T = parse_reply(line.as_bytes(), &ReplyLimits::default()).unwrap();
        assert_eq!(&back, v, "{line}");
        back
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
                text: "p :- not q.\n".into(),
                dynamic: Cow::Borrowed(&dynamic),
                options: LoadOptions {
                    forall: super::super::Forall::Prev,
                },
            }),
            Request::Facts(FactsReq {
                name: "slice".into(),
                replace: vec!["at/2".into()],
                text: "at(d, \"w\").\n".into(),
            }),
            Request::Query(QueryReq {
                name: "slice".into(),
                query: "p(X)".into(),
                max_answers: 1,
                timeout_ms: 1000,
                model: false,
                tree: TreeOpt::Mid,
                tree_format: Some(TreeFormat::Compact),
                human: Some(true),
            }),
            Request::Query(QueryReq {
                name: "full".into(),
                query: "q".into(),
                max_answers: 0,
                timeout_ms: 5,
                model: true,
                tree: TreeOpt::Off,
                tree_format: None,
                human: None,
            }),
            Request::Cancel { target: 3 },
            Request::Ping {},
            Request::Stats {},
            Request::Shutdown {},
        ];
        for (i, req) in reqs.into_iter().enumerate() {
            let e = Envelope { id: i as u64, req };
            let line = e.line();
            let prefix = format!("{{\"id\":{i},\"op\":\"{}\"", e.req.op());
            assert!(line.starts_with(&prefix), "{line}");
            assert!(line.ends_with("}\n") && !line[..line.len() - 1].contains('\n'));
            let back: Envelope = serde_json::from_str(&line).unwrap();
            assert_eq!(back, e, "{line}");
        }
    }

    #[test]
    fn every_response_round_trips() {
        round_trip(&ReplyHead {
            id: Some(Id::Num(3)),
            ok: true,
            error: None,
        });
        round_trip(&ReplyHead {
            id: None,
            ok: false,
            error: Some(ErrorBody {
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
            }),
        });
        round_trip(&ReplyHead {
            id: Some(Id::Str("c".into())),
            ok: true,
            error: None,
        });
        round_trip(&LoadResp {
            warnings: vec![Diagnostic {
                kind: "undefined_predicate".into(),
                pred: Some("member/2".into()),
                ..Default::default()
            }],
            stats: LoadStats { compile_ms: 1.5 },
        });
        round_trip(&FactsResp {
            facts: 4,
            version: 9,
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
                            term(r#"{"type":"compound","functor":"f","args":[{"type":"int","value":1}]}"#),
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
                ms: 0.25,
            });
        }
    }

    #[test]
    fn an_exchange_replays() {
        let doc = include_str!("proto.rs");
        let lines: Vec<&str> = doc
            .lines()
            .filter_map(|l| {
                l.strip_prefix("//! → ")
                    .or_else(|| l.strip_prefix("//! ← "))
            })
            .collect();
        assert_eq!(lines.len(), 8);
        let limits = ReplyLimits::default();
        for (i, l) in lines.iter().enumerate() {
            if i % 2 == 0 {
                let r: Envelope = serde_json::from_str(l).unwrap();
                assert_eq!(r.id, i as u64 / 2 + 1);
            } else {
                let head: ReplyHead = parse_reply(l.as_bytes(), &limits).unwrap();
                assert_eq!(head.id, Some(Id::Num(i as u64 / 2 + 1)));
                assert_eq!(head.ok, i != 7, "{l}");
            }
        }
        let q: QueryResp = parse_reply(lines[5].as_bytes(), &limits).unwrap();
        let mut a = q.answers.into_iter().next().unwrap();
        assert_eq!(a.binding_texts()["A"], "hover");
        assert_eq!(
            a.tree.unwrap().lines(),
            ["query", "   choose_action(hover,s,g)"]
        );
        let l: LoadResp = parse_reply(lines[1].as_bytes(), &limits).unwrap();
        assert!((l.stats.compile_ms - 1.9).abs() < 1e-9);
        let e: ReplyHead = parse_reply(lines[7].as_bytes(), &limits).unwrap();
        assert_eq!(e.error.unwrap().kind, "no_program");
    }

    /// Both sides of the wire with these types: the client's requests of every kind go
    /// through the bundled server (`vecsra_scasp::server::serve`, whose request structs
    /// refuse unknown fields), and every response it writes is read back with the client's
    /// types.
    #[test]
    fn the_bundled_server_reads_every_request_and_the_client_reads_every_response() {
        let spec = ProgramSpec {
            name: "kb".into(),
            text: "p(X) :- q(X), not r(X).\nr(b).\n".into(),
            dynamic: vec!["q/1".into()],
            forall: super::super::Forall::Prev,
        };
        let q1 = "q/1".to_string();
        let facts = "q(a).\nq(b).\nq(c).\n".to_string();
        let opts = QueryOptions {
            timeout: std::time::Duration::from_secs(5),
            human: false,
        };
        let reqs: Vec<Request> = vec![
            load_req(&spec),
            facts_req("kb", [(&q1, &facts)]),
            agent_query("kb", "p(A)", &opts),
            Request::Query(QueryReq {
                name: "kb".into(),
                query: "p(A)".into(),
                max_answers: 0,
                timeout_ms: 5000,
                model: true,
                tree: TreeOpt::Off,
                tree_format: None,
                human: None,
            }),
            agent_query("nope", "p(A)", &opts),
            Request::Cancel { target: 99 },
            Request::Ping {},
            Request::Stats {},
            Request::Shutdown {},
        ];
        let input: String = reqs
            .iter()
            .enumerate()
            .map(|(i, r)| request_line(i as u64 + 1, r))
            .collect();
        let mut out = Vec::new();
        vecsra_scasp::server::serve(std::io::Cursor::new(input), &mut out).unwrap();
        let limits = ReplyLimits::default();
        let mut replies: Vec<Reply> = out
            .split(|&b| b == b'\n')
            .filter(|l| !l.is_empty())
            .map(|l| Reply {
                head: parse_reply(l, &limits).unwrap(),
                line: l.to_vec(),
            })
            .collect();
        replies.sort_by_key(|r| match r.head.id {
            Some(Id::Num(n)) => n,
            _ => u64::MAX,
        });
        assert_eq!(
            replies.len(),
            reqs.len(),
            "{}",
            String::from_utf8_lossy(&out)
        );
        let ok = |i: usize| {
            replies[i]
                .check(reqs[i].op())
                .unwrap_or_else(|e| panic!("{e}"));
        };
        for i in [0, 1, 2, 3, 5, 6, 7, 8] {
            ok(i);
        }
        let load: LoadResp = replies[0].body(&limits, "load").unwrap();
        assert!(load.warnings.is_empty(), "{load:?}");
        let f: FactsResp = replies[1].body(&limits, "facts").unwrap();
        assert_eq!((f.facts, f.version), (3, 1));
        let agent: QueryResult = replies[2]
            .body::<QueryResp>(&limits, "query")
            .unwrap()
            .into();
        assert_eq!(agent.status, Status::Complete);
        let a = agent.answer.unwrap();
        assert_eq!(a.bindings["A"], "a");
        let tree = a.tree.expect("a compact tree");
        assert!(
            tree.walk().any(|(_, t)| t.text == "not r(a)"),
            "{:?}",
            tree.lines()
        );
        let all: QueryResp = replies[3].body(&limits, "query").unwrap();
        let texts: Vec<String> = all
            .answers
            .into_iter()
            .map(|mut a| {
                assert!(a.model.as_ref().is_some_and(|m| !m.is_empty()));
                a.binding_texts()["A"].clone()
            })
            .collect();
        assert_eq!(texts, ["a", "c"]);
        match replies[4].check("query").unwrap_err() {
            CoreError::EngineRequest { kind, .. } => assert_eq!(kind, "no_program"),
            e => panic!("{e}"),
        }
    }

    #[test]
    fn trees_read_both_forms_and_refuse_bad_marks() {
        let t: Tree =
            serde_json::from_str(r#"["query","",[["p","",[["not q","",[["p","c",[]]]]]]]]"#)
                .unwrap();
        assert_eq!(
            t.lines(),
            ["query", "   p", "      not q", "         chs(p)"]
        );
        let j: Tree = serde_json::from_str(
            r#"{"node":{"truth":true,"value":{"type":"compound","functor":"move_to","args":[{"type":"atom","value":"w1"}]}},
                "children":[{"node":{"truth":false,"value":{"type":"atom","value":"blocked"}},"children":[]}]}"#,
        )
        .unwrap();
        assert_eq!(j.lines(), ["move_to(w1)", "   not blocked"]);
        for bad in [
            r#"["p","x",[]]"#,
            r#"["p",""]"#,
            r#"["p","",[],1]"#,
            r#"[1,"",[]]"#,
        ] {
            assert!(serde_json::from_str::<Tree>(bad).is_err(), "{bad}");
        }
        // written back in the compact form, unchanged
        assert_eq!(
            serde_json::to_string(&t).unwrap(),
            r#"["query","",[["p","",[["not q","",[["p","c",[]]]]]]]]"#
        );
    }

    #[test]
    fn a_deep_tree_within_a_raised_bound_reads_prints_and_drops_without_recursion() {
        let depth = 20_000;
        let line = format!("{}{}", "[\"p\",\"\",[".repeat(depth), "]]".repeat(depth));
        let limits = ReplyLimits {
            max_depth: 2 * depth,
            ..ReplyLimits::default()
        };
        let t: Tree = parse_reply(line.as_bytes(), &limits).unwrap();
        assert_eq!(t.walk().count(), depth);
        assert_eq!(t.walk().last().map(|(d, _)| d), Some(depth - 1));
        drop(t); // iterative: no stack overflow
    }

    #[test]
    fn terms_print_as_the_engine_does() {
        let t: Term = serde_json::from_str(
            r#"{"type":"compound","functor":"f","args":[[{"type":"atom","value":"A b"}],{"type":"var","name":"X"},{"type":"int","value":"123456789012345678901"},{"type":"rational","numerator":3,"denominator":1}]}"#,
        )
        .unwrap();
        assert_eq!(t.text(), "f(['A b'],X,123456789012345678901,3)");
        assert_eq!(t.anonymous().text(), "f(['A b'],_,123456789012345678901,3)");
    }
}
