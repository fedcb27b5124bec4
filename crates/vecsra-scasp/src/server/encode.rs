//! Answer encoding of the protocol (docs/scasp-engine.md §4.5, §5.6): one answer's `bindings`,
//! `text`, `constraints`, `model` and `tree` written straight from the [`OwnedAnswer`]
//! into the response line, with no intermediate `serde_json::Value`.
//!
//! The output is the CLI's `--json` encoding (`output::json`) with the protocol's integers
//! (`{"type":"int","value":n}`, a string beyond ±2^53) and, for `tree_format:"compact"`,
//! the compact nodes `[text, marks, children]`. As before, the keys of term and node
//! objects come out in alphabetical order (they used to pass through a `serde_json::Map`). The tree is filtered by reference
//! ([`filter_ref`]): no node or term is cloned, and nothing is built for a tree, a model or
//! a format that was not asked for.

use super::wire::{AnswerOut, JsonTerm};
use crate::justify::{Literal, Node, NodeKind, OwnedAnswer, classical_name, rename};
use crate::output::model::Names;
use crate::output::tree::{self, FilteredRef, TreeMode, filter_ref};
use crate::syntax::ast::{Term, VarId};
use serde::ser::{SerializeMap, SerializeSeq, SerializeStruct};
use serde::{Serialize, Serializer};

impl AnswerOut {
    /// Answer `n` of a query: the names are computed once (as `--json` and the plain text
    /// name variables, docs/scasp-engine.md §5.4); everything else is encoded when the response is written.
    pub fn new(
        n: u64,
        answer: OwnedAnswer,
        model: bool,
        tree: Option<(TreeMode, bool)>,
        steps: u64,
        ms: f64,
    ) -> AnswerOut {
        let with_tree = tree.is_some();
        // `Names::new` walks the bindings, the model and (with a tree) the whole recorded
        // tree. The JSON naming differs from the text one only for constrained variables,
        // and is consulted only for variables in JSON terms: the bindings, the model, the
        // `--json` tree and the constraints (of variables in the bindings and the model).
        // The agent's answer (ground bindings, no model, compact tree) needs none.
        let has_var = |t: &Term| {
            let mut any = false;
            t.for_each_var(&mut |_| any = true);
            any
        };
        let constrained = answer
            .vars
            .iter()
            .any(|v| !v.excl.is_empty() || !v.clp.is_empty());
        let json_terms_have_vars = model
            || matches!(tree, Some((_, false)))
            || answer.query_vars.iter().any(|(_, t)| has_var(t))
            || answer.model.iter().any(|l| has_var(&l.atom));
        AnswerOut {
            n,
            text_names: Names::new(&answer, with_tree, false),
            json_names: (constrained && json_terms_have_vars)
                .then(|| Names::new(&answer, with_tree, true)),
            answer,
            model,
            tree,
            tree_depth: None,
            human: None,
            steps,
            ms,
        }
    }
}

impl AnswerOut {
    /// The answer's JSON object, encoded now.
    pub fn to_raw(&self) -> Box<serde_json::value::RawValue> {
        let text = serde_json::to_string(self).unwrap_or_else(|e| {
            format!(
                r#"{{"n":{},"error":"cannot encode the answer: {}"}}"#,
                self.n,
                e.to_string().replace(['"', '\\'], "'")
            )
        });
        serde_json::value::RawValue::from_string(text).unwrap_or_default()
    }
}

impl AnswerOut {
    /// The names for printed text (`text`, compact tree nodes, `--human`).
    pub fn text_names(&self) -> &Names {
        &self.text_names
    }

    /// The names for typed JSON terms (`bindings`, `model`, `--json` trees, constraints).
    pub fn json_names(&self) -> &Names {
        self.json_names.as_ref().unwrap_or(&self.text_names)
    }
}

/// A term in the protocol's typed JSON, variables named by `names` (`_` ones unnamed).
struct PTerm<'a> {
    t: &'a Term,
    names: &'a Names,
    sorted: bool,
}

impl Serialize for PTerm<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let names = self.names;
        let var_name = |v: VarId| names.is_named(v).then(|| names.name(v));
        JsonTerm {
            term: self.t,
            var_name: &var_name,
            sorted: self.sorted,
        }
        .serialize(s)
    }
}

/// `true`, `false` (`-p`), `"likely"` (`not -p`), `"unlikely"` (`not p`).
struct Truth {
    neg: bool,
    classical: bool,
}

impl Serialize for Truth {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match (self.neg, self.classical) {
            (false, false) => s.serialize_bool(true),
            (false, true) => s.serialize_bool(false),
            (true, true) => s.serialize_str("likely"),
            (true, false) => s.serialize_str("unlikely"),
        }
    }
}

struct Model<'a> {
    lits: &'a [Literal],
    names: &'a Names,
}

impl Serialize for Model<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut q = s.serialize_seq(Some(self.lits.len()))?;
        for l in self.lits {
            q.serialize_element(&ModelItem {
                truth: Truth {
                    neg: l.neg,
                    classical: l.classical,
                },
                value: PTerm {
                    t: &l.atom,
                    names: self.names,
                    sorted: true,
                },
            })?;
        }
        q.end()
    }
}

struct ModelItem<'a> {
    truth: Truth,
    value: PTerm<'a>,
}

impl Serialize for ModelItem<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_struct("ModelItem", 2)?;
        m.serialize_field("truth", &self.truth)?;
        m.serialize_field("value", &self.value)?;
        m.end()
    }
}

/// `bindings`: every named query variable, in order, as a typed term.
struct Bindings<'a>(&'a OwnedAnswer, &'a Names);

impl Serialize for Bindings<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.query_vars.len()))?;
        for (k, t) in &self.0.query_vars {
            m.serialize_entry(
                k,
                &PTerm {
                    t,
                    names: self.1,
                    sorted: true,
                },
            )?;
        }
        m.end()
    }
}

/// `text`: the bound or constrained query variables as the CLI prints them.
struct Texts<'a>(&'a OwnedAnswer, &'a Names);

impl Serialize for Texts<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.bindings.len()))?;
        for (k, t) in &self.0.bindings {
            m.serialize_entry(k, &self.1.term(t))?;
        }
        m.end()
    }
}

/// `constraints`: named constrained variables of the bindings and the model, by name
/// (as `output::json::answer_json` collects them).
struct Constraints<'a>(&'a OwnedAnswer, &'a Names);

enum Constraint<'a> {
    NotIn(&'a [Term]),
    Clpq(&'a [(String, Term)]),
}

struct ConstraintOut<'a>(Constraint<'a>, &'a Names);

impl Serialize for ConstraintOut<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let names = self.1;
        let mut m = s.serialize_map(Some(2))?;
        match self.0 {
            Constraint::NotIn(set) => {
                let items: Vec<PTerm<'_>> = set
                    .iter()
                    .map(|t| PTerm {
                        t,
                        names,
                        sorted: true,
                    })
                    .collect();
                m.serialize_entry("set", &items)?;
                m.serialize_entry("type", "not_in")?;
            }
            Constraint::Clpq(cs) => {
                let items: Vec<ClpItem<'_>> = cs
                    .iter()
                    .map(|(op, t)| ClpItem {
                        op,
                        value: PTerm {
                            t,
                            names,
                            sorted: true,
                        },
                    })
                    .collect();
                m.serialize_entry("constraints", &items)?;
                m.serialize_entry("type", "clpq")?;
            }
        }
        m.end()
    }
}

struct ClpItem<'a> {
    op: &'a str,
    value: PTerm<'a>,
}

impl Serialize for ClpItem<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_struct("Clp", 2)?;
        m.serialize_field("type", self.op)?;
        m.serialize_field("value", &self.value)?;
        m.end()
    }
}

impl Serialize for Constraints<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let (a, names) = (self.0, self.1);
        let mut seen: Vec<VarId> = Vec::new();
        let terms = a
            .query_vars
            .iter()
            .map(|(_, t)| t)
            .chain(a.model.iter().map(|l| &l.atom));
        for t in terms {
            t.for_each_var(&mut |v| {
                if !seen.contains(&v) {
                    seen.push(v);
                }
            });
        }
        let mut items: Vec<(String, Constraint<'_>)> = Vec::new();
        for v in seen {
            let Some(info) = names.info(v) else { continue };
            if !names.is_named(v) {
                continue;
            }
            let c = if !info.excl.is_empty() {
                Constraint::NotIn(&info.excl)
            } else if !info.clp.is_empty() {
                Constraint::Clpq(&info.clp)
            } else {
                continue;
            };
            let name = names.name(v);
            // a JSON object: one entry per name, the last one wins
            match items.iter_mut().find(|(n, _)| *n == name) {
                Some(slot) => slot.1 = c,
                None => items.push((name, c)),
            }
        }
        items.sort_by(|x, y| x.0.cmp(&y.0));
        let mut m = s.serialize_map(Some(items.len()))?;
        for (k, c) in items {
            m.serialize_entry(&k, &ConstraintOut(c, names))?;
        }
        m.end()
    }
}

/// A `--json` tree node: `{"children":[..],"node":{..}}` (`output::json::node_json`).
struct JsonNode<'a> {
    f: &'a FilteredRef<'a>,
    names: &'a Names,
}

struct JsonNodeHead<'a> {
    n: &'a Node,
    names: &'a Names,
}

struct JsonChildren<'a> {
    kids: &'a [FilteredRef<'a>],
    names: &'a Names,
}

impl Serialize for JsonNode<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_struct("Node", 2)?;
        m.serialize_field(
            "children",
            &JsonChildren {
                kids: &self.f.children,
                names: self.names,
            },
        )?;
        m.serialize_field(
            "node",
            &JsonNodeHead {
                n: self.f.node,
                names: self.names,
            },
        )?;
        m.end()
    }
}

impl Serialize for JsonChildren<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut q = s.serialize_seq(Some(self.kids.len()))?;
        for k in self.kids {
            q.serialize_element(&JsonNode {
                f: k,
                names: self.names,
            })?;
        }
        q.end()
    }
}

impl Serialize for JsonNodeHead<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let n = self.n;
        let names = self.names;
        let mut m = s.serialize_map(None)?;
        match n.kind {
            NodeKind::Query | NodeKind::Builtin(_) | NodeKind::Forall | NodeKind::Findall => {
                m.serialize_entry("truth", &true)?;
                m.serialize_entry(
                    "value",
                    &PTerm {
                        t: &n.term,
                        names,
                        sorted: true,
                    },
                )?;
            }
            _ => {
                let renamed;
                let (classical, atom) = match n.term.name().and_then(classical_name) {
                    Some(base) if n.pred.is_some() => {
                        renamed = rename(&n.term, base);
                        (true, &renamed)
                    }
                    _ => (false, &n.term),
                };
                // alphabetical: assume, chs, proved, source_file, source_line, truth, value
                match n.kind {
                    NodeKind::Assume => m.serialize_entry("assume", &true)?,
                    NodeKind::Chs => m.serialize_entry("chs", &true)?,
                    NodeKind::Proved => m.serialize_entry("proved", &true)?,
                    _ => {}
                }
                if let Some(o) = &n.origin {
                    m.serialize_entry("source_file", &*o.file)?;
                    m.serialize_entry("source_line", &o.line)?;
                }
                m.serialize_entry(
                    "truth",
                    &Truth {
                        neg: n.neg,
                        classical,
                    },
                )?;
                m.serialize_entry(
                    "value",
                    &PTerm {
                        t: atom,
                        names,
                        sorted: true,
                    },
                )?;
            }
        }
        m.end()
    }
}

/// A compact tree node `[text, marks, children]` (docs/scasp-engine.md §4.5).
struct CompactNode<'a> {
    f: &'a FilteredRef<'a>,
    names: &'a Names,
    mode: TreeMode,
    /// Levels of children still written (`u32::MAX`: all).
    depth: u32,
}

impl Serialize for CompactNode<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let n = self.f.node;
        let (text, marks) = match n.kind {
            NodeKind::Chs => (tree::node_literal(n, self.names, self.mode), "c"),
            NodeKind::Proved => (tree::node_literal(n, self.names, self.mode), "p"),
            NodeKind::Assume => (tree::node_literal(n, self.names, self.mode), "a"),
            _ => (tree::node_text(n, self.names, self.mode), ""),
        };
        let mut q = s.serialize_seq(Some(3))?;
        q.serialize_element(&text)?;
        q.serialize_element(marks)?;
        let kids: &[FilteredRef<'_>] = if self.depth == 0 {
            &[]
        } else {
            &self.f.children
        };
        q.serialize_element(&CompactChildren {
            kids,
            names: self.names,
            mode: self.mode,
            depth: self.depth.saturating_sub(1),
        })?;
        q.end()
    }
}

struct CompactChildren<'a> {
    kids: &'a [FilteredRef<'a>],
    names: &'a Names,
    mode: TreeMode,
    depth: u32,
}

impl Serialize for CompactChildren<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut q = s.serialize_seq(Some(self.kids.len()))?;
        for k in self.kids {
            q.serialize_element(&CompactNode {
                f: k,
                names: self.names,
                mode: self.mode,
                depth: self.depth,
            })?;
        }
        q.end()
    }
}

impl Serialize for AnswerOut {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let a = &self.answer;
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("n", &self.n)?;
        m.serialize_entry("bindings", &Bindings(a, self.json_names()))?;
        m.serialize_entry("text", &Texts(a, self.text_names()))?;
        m.serialize_entry("constraints", &Constraints(a, self.json_names()))?;
        if self.model {
            m.serialize_entry(
                "model",
                &Model {
                    lits: &a.model,
                    names: self.json_names(),
                },
            )?;
        }
        if let Some((mode, compact)) = self.tree {
            let roots = filter_ref(&a.tree, mode);
            if let Some(r) = roots.first() {
                if compact {
                    m.serialize_entry(
                        "tree",
                        &CompactNode {
                            f: r,
                            names: self.text_names(),
                            mode,
                            depth: self.tree_depth.unwrap_or(u32::MAX),
                        },
                    )?;
                } else {
                    m.serialize_entry(
                        "tree",
                        &JsonNode {
                            f: r,
                            names: self.json_names(),
                        },
                    )?;
                }
            }
        }
        if let Some(h) = &self.human {
            m.serialize_entry("human", h)?;
        }
        m.serialize_entry("steps", &self.steps)?;
        m.serialize_entry("ms", &self.ms)?;
        m.end()
    }
}

#[cfg(test)]
mod tests {
    //! The encoder against the previous one (the CLI's `--json` `Value`s of
    //! `output::json::answer_json` with integers rewritten, compact nodes built as `Value`s
    //! from `tree::filter`), byte for byte, on every conformance program.
    use super::*;
    use crate::compile::compile_query;
    use crate::dynamic::DynProgram;
    use crate::justify::build_answer;
    use crate::output::json;
    use crate::server::wire::{OrderedMap, term_json};
    use crate::solve::{ForallAlgo, Limits, Machine, MachineOptions, Stop};
    use serde_json::{Map, Value, json as j};
    use std::sync::Arc;

    fn ints_to_protocol(v: &mut Value) {
        match v {
            Value::Array(a) => a.iter_mut().for_each(ints_to_protocol),
            Value::Object(m) => {
                let is_int = m.get("type").and_then(Value::as_str) == Some("rational")
                    && m.get("denominator").and_then(Value::as_i64) == Some(1);
                if is_int {
                    let n = m.remove("numerator").unwrap_or(Value::Null);
                    m.clear();
                    m.insert("type".into(), j!("int"));
                    m.insert("value".into(), n);
                } else {
                    m.values_mut().for_each(ints_to_protocol);
                }
            }
            _ => {}
        }
    }

    fn compact_node(n: &Node, names: &Names, mode: TreeMode) -> Value {
        crate::stack::grow(|| {
            let text = match n.kind {
                NodeKind::Chs | NodeKind::Proved | NodeKind::Assume => {
                    tree::node_literal(n, names, mode)
                }
                _ => tree::node_text(n, names, mode),
            };
            let marks = match n.kind {
                NodeKind::Chs => "c",
                NodeKind::Proved => "p",
                NodeKind::Assume => "a",
                _ => "",
            };
            let children: Vec<Value> = n
                .children
                .iter()
                .map(|c| compact_node(c, names, mode))
                .collect();
            j!([text, marks, children])
        })
    }

    /// The previous encoding, as a line.
    fn old_line(a: &OwnedAnswer, model: bool, mode: Option<TreeMode>, compact: bool) -> String {
        let with_tree = mode.is_some();
        let mut jv = json::answer_json(1, a, with_tree, mode.unwrap_or_default());
        ints_to_protocol(&mut jv);
        let mut obj = match jv {
            Value::Object(m) => m,
            _ => Map::new(),
        };
        let jnames = Names::new(a, with_tree, true);
        let var_name = |v: VarId| jnames.is_named(v).then(|| jnames.name(v));
        let tnames = Names::new(a, with_tree, false);
        let bindings = OrderedMap(
            a.query_vars
                .iter()
                .map(|(k, t)| (k.clone(), term_json(t, &var_name)))
                .collect(),
        );
        let text = OrderedMap(
            a.bindings
                .iter()
                .map(|(k, t)| (k.clone(), tnames.term(t)))
                .collect(),
        );
        let constraints = match obj.remove("constraints") {
            Some(Value::Object(c)) => OrderedMap(c.into_iter().collect()),
            _ => OrderedMap::default(),
        };
        let mut line = format!(
            "{{\"n\":1,\"bindings\":{},\"text\":{},\"constraints\":{}",
            serde_json::to_string(&bindings).unwrap(),
            serde_json::to_string(&text).unwrap(),
            serde_json::to_string(&constraints).unwrap()
        );
        if model {
            line.push_str(&format!(",\"model\":{}", obj["model"]));
        }
        let tree = match mode {
            None => None,
            Some(m) if compact => tree::filter(&a.tree, m)
                .first()
                .map(|r| compact_node(r, &tnames, m)),
            Some(_) => obj.remove("tree"),
        };
        if let Some(t) = tree {
            line.push_str(&format!(",\"tree\":{t}"));
        }
        line.push_str(",\"steps\":7,\"ms\":0.5}");
        line
    }

    #[test]
    fn encoding_equals_the_previous_one_on_the_conformance_programs() {
        let files = crate::test_util::conformance_programs("");
        let (mut programs, mut answers) = (0, 0);
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            let Ok(mut p) = DynProgram::load_str("t", &text, &[]) else {
                continue;
            };
            let Some(q) = p.own_query().cloned() else {
                continue;
            };
            let snap = p.snapshot();
            let Ok((qt, ext)) = compile_query(&snap.program, &q, true, true) else {
                continue;
            };
            let prog = match ext {
                None => snap.program.clone(),
                Some(symbols) => Arc::new(crate::compile::code::CompiledProgram {
                    symbols,
                    ..(*snap.program).clone()
                }),
            };
            let limits = Limits {
                max_steps: Some(100_000),
                ..Limits::default()
            };
            let mut m = Machine::new(
                prog,
                Arc::new(qt),
                MachineOptions {
                    forall: ForallAlgo::All,
                    limits,
                    generic_duals: false,
                    no_probes: false,
                },
            );
            programs += 1;
            for _ in 0..3 {
                if m.next_answer() != Stop::Answer {
                    break;
                }
                let a = build_answer(&m);
                answers += 1;
                for model in [false, true] {
                    for mode in [
                        None,
                        Some(TreeMode::Mid),
                        Some(TreeMode::Pos),
                        Some(TreeMode::Long),
                    ] {
                        for compact in [false, true] {
                            let want = old_line(&a, model, mode, compact);
                            let out = AnswerOut::new(
                                1,
                                a.clone(),
                                model,
                                mode.map(|x| (x, compact)),
                                7,
                                0.5,
                            );
                            let got = serde_json::to_string(&out).unwrap();
                            assert_eq!(
                                got,
                                want,
                                "{} model {model} tree {mode:?} compact {compact}",
                                f.display()
                            );
                        }
                    }
                }
            }
        }
        assert!(
            programs > 30 && answers > 30,
            "{programs} programs, {answers} answers"
        );
    }
}
