//! `--human` output (docs/scasp-engine.md §4.4): `#pred` templates fill the justification with
//! text; literals without a template use the default sentences. **quirk**: the model part
//! ignores the templates (1.1.4 prints `flies holds for tweety` there).

use crate::compile::code::{CompiledProgram, PredKind, QueryTpl, Template, TextPart};
use crate::justify::{Literal, Node, NodeKind, OwnedAnswer, classical_name, rename};
use crate::output::model::{Names, bindings_text};
use crate::output::tree::{TreeMode, filter};
use crate::syntax::ast::{Term, VarId};
use rustc_hash::FxHashMap;

/// One-way matching of a template pattern against a term.
fn matches(p: &Term, t: &Term, b: &mut FxHashMap<VarId, Term>) -> bool {
    crate::stack::grow(|| match (p, t) {
        (Term::Var(v), _) => {
            if let Some(x) = b.get(v) {
                return x == t;
            }
            b.insert(*v, t.clone());
            true
        }
        (Term::Compound(f, xs), Term::Compound(g, ys)) => {
            f == g && xs.len() == ys.len() && xs.iter().zip(ys).all(|(x, y)| matches(x, y, b))
        }
        _ => p == t,
    })
}

fn value_text(t: &Term, names: &Names) -> String {
    match t {
        Term::Var(v) => {
            let n = names.info(*v);
            match n {
                Some(info) if !info.excl.is_empty() => {
                    let items: Vec<String> = info.excl.iter().map(|x| names.arg(x)).collect();
                    if items.len() == 1 {
                        format!("{} not equal to {}", names.name(*v), items[0])
                    } else {
                        let (last, first) = items.split_last().expect("items");
                        format!("{} not {}, or {}", names.name(*v), first.join(", "), last)
                    }
                }
                _ => "anything".into(),
            }
        }
        _ => names.arg(t),
    }
}

fn fill(tpl: &Template, b: &FxHashMap<VarId, Term>, names: &Names) -> String {
    let mut s = String::new();
    for p in &tpl.parts {
        match p {
            TextPart::Lit(l) => s.push_str(l),
            TextPart::Var { var, ty } => {
                let v = b.get(&VarId(*var));
                let txt = v
                    .map(|t| value_text(t, names))
                    .unwrap_or_else(|| "anything".into());
                match ty {
                    Some(ty) if v.map(|t| matches!(t, Term::Var(_))).unwrap_or(true) => {
                        s.push_str(&format!("a {ty}"));
                    }
                    _ => s.push_str(&txt),
                }
            }
        }
    }
    s
}

fn default_atom_text(atom: &Term, names: &Names) -> String {
    match atom {
        Term::Compound(f, args) => {
            let a: Vec<String> = args.iter().map(|x| value_text(x, names)).collect();
            let list = if a.len() == 1 {
                a[0].clone()
            } else {
                let (last, first) = a.split_last().expect("args");
                format!("{}, and {}", first.join(", "), last)
            };
            format!("{f} holds for {list}")
        }
        Term::Atom(a) => format!("{a} holds"),
        other => names.term(other),
    }
}

/// Text of a literal (`neg`, classical, atom) with or without templates.
fn literal_sentence(
    prog: &CompiledProgram,
    neg: bool,
    classical: bool,
    atom: &Term,
    names: &Names,
    use_tpl: bool,
) -> String {
    crate::stack::grow(|| {
        if use_tpl {
            let raw_classical = if classical {
                Some(Term::Compound("-".into(), vec![atom.clone()]))
            } else {
                None
            };
            for tpl in prog.templates.iter() {
                let mut b = FxHashMap::default();
                let cand: Vec<Term> = match (&raw_classical, neg) {
                    (Some(c), false) => vec![c.clone()],
                    (Some(c), true) => vec![Term::Compound("not".into(), vec![c.clone()])],
                    (None, false) => vec![atom.clone()],
                    (None, true) => vec![Term::Compound("not".into(), vec![atom.clone()])],
                };
                if cand.iter().any(|c| matches(&tpl.pattern, c, &mut b)) {
                    return fill(tpl, &b, names);
                }
            }
        }
        let inner = if use_tpl && (neg || classical) {
            literal_sentence(prog, false, false, atom, names, true)
        } else {
            default_atom_text(atom, names)
        };
        match (neg, classical) {
            (false, false) => inner,
            (true, false) => format!("there is no evidence that {inner}"),
            (false, true) => format!("it is not the case that {inner}"),
            (true, true) => format!("it may be the case that {inner}"),
        }
    })
}

fn node_sentence(prog: &CompiledProgram, n: &Node, names: &Names) -> String {
    if n.nmr {
        return "The global constraints hold".into();
    }
    if let Some(pid) = n.pred
        && let PredKind::Chk(i) = prog.pred(pid).kind
    {
        return format!("the global constraint number {i} holds");
    }
    match n.kind {
        NodeKind::Builtin(b) => {
            let a = n.term.args();
            let (x, y) = match a {
                [x, y] => (names.arg(x), names.arg(y)),
                _ => return names.term(&n.term),
            };
            match b.name() {
                ">" => format!("{x} is greater than {y}"),
                ">=" => format!("{x} is greater than or equal to {y}"),
                "<" => format!("{x} is less than {y}"),
                "=<" => format!("{x} is less than or equal to {y}"),
                _ => names.term(&n.term),
            }
        }
        NodeKind::Query | NodeKind::Forall | NodeKind::Findall => names.term(&n.term),
        _ => {
            let (classical, atom) = match n.term.name().and_then(classical_name) {
                Some(base) => (true, rename(&n.term, base)),
                None => (false, n.term.clone()),
            };
            let s = literal_sentence(prog, n.neg, classical, &atom, names, true);
            match n.kind {
                NodeKind::Chs => format!("it is assumed that {s}"),
                NodeKind::Assume => format!("we assume that {s}"),
                NodeKind::Proved => format!("{s}, justified above"),
                _ => s,
            }
        }
    }
}

fn emit(prog: &CompiledProgram, n: &Node, depth: usize, names: &Names, lines: &mut Vec<String>) {
    crate::stack::grow(|| {
        let pad = " ".repeat(3 * depth);
        let text = node_sentence(prog, n, names);
        if n.children.is_empty() {
            lines.push(format!("{pad}{text}"));
            return;
        }
        lines.push(format!("{pad}{text}, because"));
        let k = n.children.len();
        for (i, c) in n.children.iter().enumerate() {
            emit(prog, c, depth + 1, names, lines);
            if i + 1 < k
                && let Some(l) = lines.last_mut()
            {
                l.push_str(", and");
            }
        }
    })
}

/// `% Query` block text of `--human`.
pub fn query_text(prog: &CompiledProgram, q: &QueryTpl) -> String {
    let names = Names::empty();
    let lits: Vec<String> = q
        .literals
        .iter()
        .map(|t| {
            let (neg, inner) = match t {
                Term::Compound(f, a) if &**f == "not" && a.len() == 1 => (true, a[0].clone()),
                _ => (false, t.clone()),
            };
            let (classical, atom) = match inner.name().and_then(classical_name) {
                Some(base) => (true, rename(&inner, base)),
                None => (false, inner.clone()),
            };
            literal_sentence(prog, neg, classical, &atom, &names, true)
        })
        .collect();
    format!(
        "% Query\nI would like to know if\n   {}?",
        lits.join(", and\n   ")
    )
}

/// The justification, model and bindings of one answer in `--human` form.
pub fn answer_text(
    prog: &CompiledProgram,
    a: &OwnedAnswer,
    names: &Names,
    tree: Option<TreeMode>,
) -> String {
    let mut s = String::new();
    if let Some(mode) = tree {
        s.push_str("% Justification\n");
        let roots = filter(&a.tree, mode);
        let mut lines = Vec::new();
        for r in &roots {
            for c in &r.children {
                emit(prog, c, 1, names, &mut lines);
            }
        }
        for l in lines {
            s.push_str(&l);
            s.push('\n');
        }
        s.push('\n');
    }
    s.push_str("% Model\n");
    for l in &a.model {
        s.push_str(&format!("   • {}\n", model_sentence(prog, l, names)));
    }
    s.push_str(&bindings_text(a, names));
    s.push('\n');
    s
}

fn model_sentence(prog: &CompiledProgram, l: &Literal, names: &Names) -> String {
    literal_sentence(prog, l.neg, l.classical, &l.atom, names, false)
}
