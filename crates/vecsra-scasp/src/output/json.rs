//! `--json` output, as the oracle writes it (docs/scasp-engine.md §4.5): terms, model terms with
//! a truth value, trees and constraints.

use crate::justify::{Literal, Node, NodeKind, OwnedAnswer, classical_name, rename};
use crate::output::model::Names;
use crate::output::tree::{TreeMode, filter};
use crate::syntax::ast::{Number, Term, VarId};
use num_traits::ToPrimitive;
use serde_json::{Map, Value, json};

fn int_value(b: &num_bigint::BigInt) -> Value {
    match b.to_i64() {
        Some(i) => json!(i),
        None => json!(b.to_f64().unwrap_or(0.0)),
    }
}

/// A term as JSON (lists become arrays; integers are rationals with denominator 1).
pub fn term_json(t: &Term, names: &Names) -> Value {
    crate::stack::grow(|| {
        match t {
            Term::Var(v) => var_json(*v, names),
            Term::Atom(a) if &**a == "[]" => Value::Array(vec![]),
            Term::Atom(a) => json!({"type":"atom","value":&**a}),
            Term::Str(s) => json!({"type":"string","value":&**s}),
            Term::Num(n) => match n {
                Number::Int(i) => json!({"type":"rational","numerator":i,"denominator":1}),
                Number::Big(b) => {
                    json!({"type":"rational","numerator":int_value(b),"denominator":1})
                }
                Number::Rat(r) => {
                    json!({"type":"rational","numerator":int_value(r.numer()),"denominator":int_value(r.denom())})
                }
                Number::Float(f) => json!({"type":"number","value":f}),
            },
            Term::Compound(f, args) => {
                if &**f == "[|]" && args.len() == 2 {
                    let mut items = Vec::new();
                    let mut cur = t;
                    loop {
                        match cur {
                            Term::Compound(g, a) if &**g == "[|]" && a.len() == 2 => {
                                items.push(term_json(&a[0], names));
                                cur = &a[1];
                            }
                            Term::Atom(n) if &**n == "[]" => break,
                            other => {
                                // partial list: write the tail as a cons cell chain
                                let _ = other;
                                return compound_json("[|]", args, names);
                            }
                        }
                    }
                    return Value::Array(items);
                }
                compound_json(f, args, names)
            }
        }
    })
}

/// `{"type":"compound","functor":F,"args":[..]}`, built in place: `json!` would serialize
/// the argument values again at each level (quadratic in the depth of the term).
fn compound_json(f: &str, args: &[Term], names: &Names) -> Value {
    let mut m = Map::new();
    m.insert("type".into(), Value::String("compound".into()));
    m.insert("functor".into(), Value::String(f.into()));
    m.insert(
        "args".into(),
        Value::Array(args.iter().map(|x| term_json(x, names)).collect()),
    );
    Value::Object(m)
}

fn var_json(v: VarId, names: &Names) -> Value {
    if names.is_named(v) {
        json!({"type":"var","name":names.name(v)})
    } else {
        json!({"type":"var"})
    }
}

fn truth(neg: bool, classical: bool) -> Value {
    match (neg, classical) {
        (false, false) => json!(true),
        (false, true) => json!(false),
        (true, true) => json!("likely"),
        (true, false) => json!("unlikely"),
    }
}

/// A model literal as `{"truth":..,"value":..}`.
pub fn literal_json(l: &Literal, names: &Names) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("truth".into(), truth(l.neg, l.classical));
    m.insert("value".into(), term_json(&l.atom, names));
    m
}

fn node_json(n: &Node, names: &Names) -> Value {
    crate::stack::grow(|| {
        let mut m = Map::new();
        match n.kind {
            NodeKind::Query | NodeKind::Builtin(_) | NodeKind::Forall | NodeKind::Findall => {
                m.insert("truth".into(), json!(true));
                m.insert("value".into(), term_json(&n.term, names));
            }
            _ => {
                let (classical, atom) = match n.term.name().and_then(classical_name) {
                    Some(base) if n.pred.is_some() => (true, rename(&n.term, base)),
                    _ => (false, n.term.clone()),
                };
                m.insert("truth".into(), truth(n.neg, classical));
                m.insert("value".into(), term_json(&atom, names));
                match n.kind {
                    NodeKind::Chs => {
                        m.insert("chs".into(), json!(true));
                    }
                    NodeKind::Assume => {
                        m.insert("assume".into(), json!(true));
                    }
                    NodeKind::Proved => {
                        m.insert("proved".into(), json!(true));
                    }
                    _ => {}
                }
                if let Some(o) = &n.origin {
                    m.insert("source_file".into(), json!(&*o.file));
                    m.insert("source_line".into(), json!(o.line));
                }
            }
        }
        // built in place: `json!` would serialize the children again at each level
        let mut o = Map::new();
        o.insert("node".into(), Value::Object(m));
        o.insert(
            "children".into(),
            Value::Array(n.children.iter().map(|c| node_json(c, names)).collect()),
        );
        Value::Object(o)
    })
}

/// One answer object.
pub fn answer_json(n: usize, a: &OwnedAnswer, with_tree: bool, mode: TreeMode) -> Value {
    let names = Names::new(a, with_tree, true);
    let mut o = Map::new();
    o.insert("answer".into(), json!(n));
    o.insert("time".into(), json!(0));
    let mut b = Map::new();
    for (name, t) in &a.query_vars {
        b.insert(
            name.clone(),
            json!({"truth":true,"value":term_json(t, &names)}),
        );
    }
    o.insert("bindings".into(), Value::Object(b));
    o.insert(
        "model".into(),
        Value::Array(
            a.model
                .iter()
                .map(|l| Value::Object(literal_json(l, &names)))
                .collect(),
        ),
    );
    if with_tree {
        let roots = filter(&a.tree, mode);
        if let Some(r) = roots.first() {
            o.insert("tree".into(), node_json(r, &names));
        }
    }
    let mut c = Map::new();
    let mut seen: Vec<VarId> = Vec::new();
    let mut terms: Vec<&Term> = a.query_vars.iter().map(|(_, t)| t).collect();
    terms.extend(a.model.iter().map(|l| &l.atom));
    for t in terms {
        t.for_each_var(&mut |v| {
            if !seen.contains(&v) {
                seen.push(v);
            }
        });
    }
    for v in seen {
        if let Some(info) = names.info(v) {
            if !info.excl.is_empty() && names.is_named(v) {
                c.insert(
                    names.name(v),
                    json!({"type":"not_in","set":info.excl.iter().map(|t| term_json(t, &names)).collect::<Vec<_>>()}),
                );
            } else if !info.clp.is_empty() && names.is_named(v) {
                c.insert(
                    names.name(v),
                    json!({"type":"clpq","constraints":info.clp.iter().map(|(op, t)| json!({"type":op,"value":term_json(t, &names)})).collect::<Vec<_>>()}),
                );
            }
        }
    }
    o.insert("constraints".into(), Value::Object(c));
    Value::Object(o)
}

/// The whole output document.
pub fn document(
    query: &[Term],
    query_names: &dyn Fn(VarId) -> Option<String>,
    answers: &[Value],
) -> Value {
    let qn = |t: &Term| query_term_json(t, query_names);
    json!({"solver":"1.1.4","query":query.iter().map(qn).collect::<Vec<_>>(),"answers":answers})
}

fn query_term_json(t: &Term, names: &dyn Fn(VarId) -> Option<String>) -> Value {
    crate::stack::grow(|| match t {
        Term::Var(v) => match names(*v) {
            Some(n) => json!({"type":"var","name":n}),
            None => json!({"type":"var"}),
        },
        Term::Compound(f, args) if &**f != "[|]" => {
            let mut m = Map::new();
            m.insert("type".into(), Value::String("compound".into()));
            m.insert("functor".into(), Value::String(f.to_string()));
            m.insert(
                "args".into(),
                Value::Array(args.iter().map(|x| query_term_json(x, names)).collect()),
            );
            Value::Object(m)
        }
        other => {
            let empty = Names::empty();
            term_json(other, &empty)
        }
    })
}

