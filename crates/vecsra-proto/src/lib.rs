//! The engine protocol (docs/protocol.md) as serde types, one set for both sides: every
//! request, the reply head every response line has ([`ReplyHead`]: `id`, `ok`, `error`),
//! the body of each op's response ([`LoadResp`], [`FactsResp`], [`QueryResp`]), the status
//! of a query ([`Status`], which the bundled server writes too), the error object, terms and
//! the justification [`Tree`]. Serde only, no engine: the agent's clients
//! (`vecsra_core::reasoner::pipe` and `tcp`) and the engine's server can both depend on it.
//!
//! A reader of untrusted replies must bound them before handing them to serde (the nesting
//! of a reply is what serde recurses on): `vecsra_core::reasoner::reply` does
//! (docs/reliability.md §2.1). Dropping and walking a [`Tree`] are iterative.
//!
//! The readers skip fields they do not use, so a server may add fields; a client's request
//! has only the fields the server knows (it refuses unknown ones).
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
    pub forall: Forall,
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
                text: "p :- not q.\n".into(),
                dynamic: Cow::Borrowed(&dynamic),
                options: LoadOptions {
                    forall: Forall::Prev,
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
        let mut ops = Vec::new();
        for (i, req) in reqs.into_iter().enumerate() {
            let e = Envelope { id: i as u64, req };
            let line = e.line();
            let prefix = format!("{{\"id\":{i},\"op\":\"{}\"", e.req.op());
            assert!(line.starts_with(&prefix), "{line}");
            assert!(line.ends_with("}\n") && !line[..line.len() - 1].contains('\n'));
            let back: Envelope = serde_json::from_str(&line).unwrap();
            assert_eq!(back, e, "{line}");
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
        assert!(serde_json::from_str::<TreeOpt>("\"tall\"").is_err());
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
        let w = Diagnostic {
            kind: "undefined_predicate".into(),
            pred: Some("member/2".into()),
            ..Default::default()
        };
        assert_eq!(w.warning_text(), "undefined_predicate member/2");
        round_trip(&LoadResp {
            warnings: vec![w],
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
                ms: 0.25,
            });
        }
        // an absent status is `complete`
        let q: QueryResp = serde_json::from_str(r#"{"answers":[]}"#).unwrap();
        assert_eq!(q.status, Status::Complete);
        assert!(serde_json::from_str::<QueryResp>(r#"{"status":"exploded"}"#).is_err());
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
