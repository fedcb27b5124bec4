//! The protocol types of `vecsra_proto` (docs/protocol.md), re-exported, and what the agent's
//! clients add to them: the reply awaited ([`Reply`]: its typed head, its error as a
//! [`CoreError`], its typed body read within [`ReplyLimits`]), the agent's requests, and the
//! text of terms as the engine prints them. [`super::pipe`] and [`super::tcp`] write
//! [`Request`] lines and read every reply in two typed steps: the head of every line, then
//! the body of the op awaited. Every line is bounded first ([`super::reply`]), so the
//! recursive serde parse never nests past the depth bound.

use std::borrow::Cow;
use std::collections::BTreeMap;

pub use vecsra_proto::*;

use super::reply::{ReplyLimits, parse_reply};
use super::{Answer, LoadInfo, ProgramSpec, QueryOptions, QueryResult};
use crate::error::CoreError;

/// The term as the engine prints it (`move_to(w1)`, `[a,b]`, `'A b'`, `X`).
pub fn term_text(t: &Term) -> String {
    use vecsra_scasp::syntax::atom_text;
    let list = |items: &[Term]| items.iter().map(term_text).collect::<Vec<_>>().join(",");
    match t {
        Term::List(items) => format!("[{}]", list(items)),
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
            Tagged::Compound { functor, args } => {
                format!("{}({})", atom_text(functor), list(args))
            }
        },
    }
}

/// An answer's bindings as printed text: its `text`, else each typed binding printed.
pub fn binding_texts(a: &mut AnswerWire) -> BTreeMap<String, String> {
    match (a.text.take(), &a.bindings) {
        (Some(t), _) => t,
        (None, Some(b)) => b.iter().map(|(k, t)| (k.clone(), term_text(t))).collect(),
        (None, None) => BTreeMap::new(),
    }
}

/// A model item as a literal (`p(a)`, `-p(a)`, `not -p(a)`, `not p(a)`), variables unnamed.
pub fn model_literal(item: &ModelItem) -> String {
    let t = term_text(&item.value.clone().anonymous());
    match &item.truth {
        Truth::Bool(true) => t,
        Truth::Bool(false) => format!("-{t}"),
        Truth::Word(w) if w == "likely" => format!("not -{t}"),
        Truth::Word(w) if w == "unlikely" => format!("not {t}"),
        Truth::Word(w) => format!("{w:?}:{t}"),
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
            diagnostics: err.diagnostics.clone(),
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
        text: Some(Cow::Borrowed(&p.text)),
        files: None,
        dynamic: Cow::Borrowed(&p.dynamic),
        options: LoadOptions {
            forall: Some(p.forall),
            unknown: None,
        },
    })
}

/// The `facts` request setting each of `preds` to its text.
#[cfg(test)]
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
        text: Some(Cow::Owned(text)),
        ..FactsReq::default()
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
        text: Some(Cow::Owned(text)),
        ..FactsReq::default()
    })
}

/// The agent's `query`: the first answer, no model, the default tree in compact form (the
/// agent records every decision's justification), `--human` when asked.
///
/// With [`super::TreeNeed::Reason`], an engine that takes it (`capable`) is asked for the
/// top [`super::REASON_DEPTH`] levels of the tree only (`tree_depth`).
pub(crate) fn agent_query<'a>(
    name: &'a str,
    query: &'a str,
    opts: &QueryOptions,
    capable: bool,
) -> Request<'a> {
    Request::Query(QueryReq {
        name: Cow::Borrowed(name),
        query: Some(Cow::Borrowed(query)),
        max_answers: 1,
        timeout_ms: Some(millis(opts.timeout)),
        model: false,
        tree: TreeOpt::Mid,
        tree_format: Some(TreeFormat::Compact),
        tree_depth: (capable && opts.tree == super::TreeNeed::Reason)
            .then_some(super::REASON_DEPTH),
        human: Some(opts.human),
        ..QueryReq::default()
    })
}

/// The query's result with its tree cut to what `opts` asked for (an engine that cannot
/// cut it sends it whole).
pub(crate) fn agent_result(r: QueryResp, opts: &QueryOptions) -> QueryResult {
    let mut res: QueryResult = r.into();
    if opts.tree == super::TreeNeed::Reason
        && let Some(t) = res.answer.as_mut().and_then(|a| a.tree.as_mut())
    {
        super::cut_tree(t, super::REASON_DEPTH);
    }
    res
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
            bindings: binding_texts(&mut a),
            tree: a.tree.take(),
            human: a.human.take().or_else(|| a.tree_human.take()),
            steps: a.steps,
        });
        QueryResult {
            status: r.status,
            answer,
            engine_ms: r.ms,
            solve_ms: r.solve_ms,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reasoner::reply::{ReplyLimits, parse_reply};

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
            tree: super::super::TreeNeed::Full,
        };
        let top = QueryOptions {
            tree: super::super::TreeNeed::Reason,
            ..opts.clone()
        };
        let reqs: Vec<Request> = vec![
            load_req(&spec),
            facts_req("kb", [(&q1, &facts)]),
            agent_query("kb", "p(A)", &opts, true),
            Request::Query(QueryReq {
                name: "kb".into(),
                query: Some("p(A)".into()),
                max_answers: 0,
                timeout_ms: Some(5000),
                model: true,
                tree: TreeOpt::Off,
                tree_format: None,
                human: None,
                ..QueryReq::default()
            }),
            agent_query("nope", "p(A)", &opts, true),
            Request::Cancel {
                target: Id::Num(99),
            },
            Request::Ping {},
            Request::Stats {},
            agent_query("kb", "p(A)", &top, true),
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
        for i in [0, 1, 2, 3, 5, 6, 7, 8, 9] {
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
                binding_texts(&mut a)["A"].clone()
            })
            .collect();
        assert_eq!(texts, ["a", "c"]);
        match replies[4].check("query").unwrap_err() {
            CoreError::EngineRequest { kind, .. } => assert_eq!(kind, "no_program"),
            e => panic!("{e}"),
        }
        // the top of the tree only (`tree_depth`): what the whole tree's top is
        let top: QueryResult = replies[8]
            .body::<QueryResp>(&limits, "query")
            .unwrap()
            .into();
        let mut cut = tree.clone();
        super::super::cut_tree(&mut cut, super::super::REASON_DEPTH);
        assert_eq!(top.answer.unwrap().tree, Some(cut));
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
        assert_eq!(term_text(&t), "f(['A b'],X,123456789012345678901,3)");
        assert_eq!(
            term_text(&t.anonymous()),
            "f(['A b'],_,123456789012345678901,3)"
        );
        let item: ModelItem =
            serde_json::from_str(r#"{"truth":"likely","value":{"type":"var","name":"Z"}}"#)
                .unwrap();
        assert_eq!(model_literal(&item), "not -_");
    }
}
