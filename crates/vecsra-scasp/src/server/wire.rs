//! The protocol's types on the engine's side (docs/protocol.md): the messages are the serde
//! types of `vecsra_proto`, the one set the agent's clients use too, re-exported here with a
//! query's answers encoded straight from the engine's ([`AnswerOut`], `server::encode`,
//! into [`Raw`] JSON objects of the shape `vecsra_proto::AnswerWire` reads), and the typed
//! JSON encoding of terms ([`JsonTerm`]).
//!
//! Requests are read by `vecsra_proto::parse_request` ([`parse_line`]): the envelope (`id`,
//! `op`) first, then the op's own struct with `deny_unknown_fields`, so that a misspelt field
//! is a `bad_request` naming the field instead of being silently ignored. Responses
//! serialize with their keys in the order the fields are declared: `id`, `ok`, then the body.

use crate::syntax::ast::{Number, Term};
use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Serialize, Serializer};
use serde_json::Value;

pub use vecsra_proto::{
    AuthResp, CancelResp, Diagnostic, ErrorBody, FactsReq, FactsResp,
    Forall, Format, Id, LoadReq, LoadResp, LoadStats, Parsed, PingResp, ProgramStats,
    QueryReq, Request, ShutdownResp, StatsResp, Status, TreeFormat, TreeOpt, Unknown, unknown_op,
};

/// Largest integer magnitude written as a JSON number (`±2^53`); larger ones are strings.
pub const MAX_SAFE_INT: i64 = 1 << 53;

/// An answer as the server sends it: its JSON object, encoded when it was found.
pub type Raw = Box<serde_json::value::RawValue>;

/// A response line of the server (`vecsra_proto::Response` with encoded answers).
pub type Response = vecsra_proto::Response<Raw>;

/// A response body of the server.
pub type Body = vecsra_proto::Body<Raw>;

/// A `query` response body of the server: each answer encoded as it was found
/// ([`AnswerOut`]), so that the encoding counts against the query's time budget and the
/// answer's own terms and tree are freed at once.
pub type QueryResp = vecsra_proto::QueryResp<Raw>;

/// Reads one request line (`vecsra_proto::parse_request`). Never fails: problems become an
/// [`ErrorBody`] of kind `bad_request` or `unknown_op`.
pub fn parse_line(line: &str) -> Parsed {
    vecsra_proto::parse_request(line)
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
    /// A compact tree's nodes at most this many levels below its root (all when `None`).
    pub tree_depth: Option<u32>,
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
            // one level deeper per argument: on a heap-grown stack when the thread's runs
            // low (a connection thread's is small, `server::tcp`)
            Term::Compound(f, args) => crate::stack::grow(|| {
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
            }),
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
        assert_eq!(e.id, None);
        assert_eq!(e.req.unwrap_err().kind, "bad_request");
        let e = parse_line(r#"[1,2]"#);
        assert_eq!(e.req.unwrap_err().kind, "bad_request");
        let e = parse_line(r#"{"id":5,"op":"frobnicate"}"#);
        assert_eq!(e.id, Some(Id::Num(5)));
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
            Some(Id::Num(2)),
            Body::Facts(FactsResp {
                facts: 2,
                version: 7,
                checksum: Some(vecsra_proto::Checksum(0xab)),
            }),
        );
        assert_eq!(
            r.to_line(),
            r#"{"id":2,"ok":true,"facts":2,"version":7,"checksum":"00000000000000ab"}"#
        );
        let r = Response::err(None, ErrorBody::new("bad_request", "x"));
        assert_eq!(
            r.to_line(),
            r#"{"id":null,"ok":false,"error":{"kind":"bad_request","message":"x"}}"#
        );
    }
}
