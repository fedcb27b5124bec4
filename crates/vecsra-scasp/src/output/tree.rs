//! Justification trees for printing (docs/scasp-engine.md §4.2, §4.3): the default (`--mid`)
//! and `--pos` filters, `--long` (unfiltered), and the plain text layout with `←` and `∧`.

use crate::compile::code::BuiltinId;
use crate::justify::{Node, NodeKind, classical_name, rename};
use crate::output::model::Names;
use crate::syntax::ast::Term;
use std::sync::Arc;

/// Which nodes a printed tree keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TreeMode {
    /// `--mid` / `--short` (the default).
    #[default]
    Mid,
    /// `--pos`: also drop negated goals other than global constraints.
    Pos,
    /// `--long`: everything, raw names.
    Long,
}

fn kept(n: &Node, mode: TreeMode) -> bool {
    match n.kind {
        NodeKind::Query => true,
        NodeKind::Chs | NodeKind::Proved | NodeKind::Assume => true,
        NodeKind::Goal | NodeKind::Undefined | NodeKind::Rows(_) => {
            if n.global {
                true
            } else if n.neg {
                !n.aux && mode != TreeMode::Pos
            } else {
                !n.aux
            }
        }
        NodeKind::Builtin(b) => matches!(
            b,
            BuiltinId::Is
                | BuiltinId::NotIs
                | BuiltinId::Lt
                | BuiltinId::Gt
                | BuiltinId::Le
                | BuiltinId::Ge
        ),
        NodeKind::Forall => false,
        NodeKind::Findall => true,
    }
}

/// The filtered tree (a dropped node is replaced by its filtered children).
pub fn filter(n: &Node, mode: TreeMode) -> Vec<Node> {
    crate::stack::grow(|| {
        if mode == TreeMode::Long {
            return vec![n.clone()];
        }
        let mut children = Vec::new();
        for c in &n.children {
            children.extend(filter(c, mode));
        }
        if kept(n, mode) {
            if n.nmr && children.is_empty() {
                return Vec::new();
            }
            let mut m = n.clone();
            m.children = children;
            vec![m]
        } else {
            children
        }
    })
}

/// A node of a filtered tree that borrows the recorded one: what [`filter`] builds, without
/// cloning the nodes and their terms (the server encodes every answer's tree this way).
#[derive(Debug)]
pub struct FilteredRef<'a> {
    /// The recorded node.
    pub node: &'a Node,
    /// Its filtered children (replacing `node.children`).
    pub children: Vec<FilteredRef<'a>>,
}

/// Drops deep filtered trees without recursion, as [`Node`]'s `Drop` does.
impl Drop for FilteredRef<'_> {
    fn drop(&mut self) {
        if self.children.iter().all(|c| c.children.is_empty()) {
            return;
        }
        let mut work: Vec<FilteredRef<'_>> = std::mem::take(&mut self.children);
        while let Some(mut n) = work.pop() {
            work.append(&mut n.children);
        }
    }
}

/// [`filter`] by reference: the same nodes, in the same order, as borrowed [`FilteredRef`]s.
pub fn filter_ref(n: &Node, mode: TreeMode) -> Vec<FilteredRef<'_>> {
    crate::stack::grow(|| {
        fn whole(n: &Node) -> FilteredRef<'_> {
            FilteredRef {
                node: n,
                children: n.children.iter().map(whole).collect(),
            }
        }
        if mode == TreeMode::Long {
            return vec![whole(n)];
        }
        let mut children = Vec::new();
        for c in &n.children {
            children.extend(filter_ref(c, mode));
        }
        if kept(n, mode) {
            if n.nmr && children.is_empty() {
                return Vec::new();
            }
            vec![FilteredRef { node: n, children }]
        } else {
            children
        }
    })
}

/// The atom of a node as the default tree prints it (`-p(a)` becomes `-(p(a))`).
fn display_atom(n: &Node, mode: TreeMode) -> Term {
    if mode == TreeMode::Long {
        return n.term.clone();
    }
    if let Some(name) = n.term.name()
        && let Some(base) = classical_name(name)
        && n.pred.is_some()
    {
        return Term::Compound(Arc::from("-"), vec![rename(&n.term, base)]);
    }
    n.term.clone()
}

/// Text of the literal of a goal node: `p(a)`, `not ¬ p(a)` ...
pub fn node_literal(n: &Node, names: &Names, mode: TreeMode) -> String {
    let t = display_atom(n, mode);
    let body = match &t {
        Term::Compound(f, a)
            if &**f == "-" && a.len() == 1 && n.pred.is_some() && mode != TreeMode::Long =>
        {
            format!("¬ {}", names.term(&a[0]))
        }
        _ => names.term(&t),
    };
    if n.neg { format!("not {body}") } else { body }
}

/// Text of one node.
pub fn node_text(n: &Node, names: &Names, mode: TreeMode) -> String {
    match n.kind {
        NodeKind::Query => "query".into(),
        NodeKind::Chs => format!("chs({})", node_literal(n, names, mode)),
        NodeKind::Proved => format!("proved({})", node_literal(n, names, mode)),
        NodeKind::Assume => format!("assume({})", node_literal(n, names, mode)),
        NodeKind::Goal | NodeKind::Undefined | NodeKind::Rows(_) => node_literal(n, names, mode),
        NodeKind::Builtin(_) | NodeKind::Forall | NodeKind::Findall => names.term(&n.term),
    }
}

/// The plain text tree (docs/scasp-engine.md §4.3), without the `% Justification` heading.
pub fn tree_text(root: &Node, names: &Names, mode: TreeMode) -> String {
    let roots = filter(root, mode);
    let mut lines: Vec<String> = Vec::new();
    for r in &roots {
        emit(r, 1, names, mode, &mut lines);
    }
    if let Some(l) = lines.last_mut() {
        l.push('.');
    }
    lines.join("\n")
}

fn emit(n: &Node, depth: usize, names: &Names, mode: TreeMode, lines: &mut Vec<String>) {
    crate::stack::grow(|| {
        let pad = " ".repeat(3 * depth);
        let text = node_text(n, names, mode);
        if n.children.is_empty() {
            lines.push(format!("{pad}{text}"));
            return;
        }
        lines.push(format!("{pad}{text} ←"));
        let k = n.children.len();
        for (i, c) in n.children.iter().enumerate() {
            emit(c, depth + 1, names, mode, lines);
            if i + 1 < k
                && let Some(l) = lines.last_mut()
            {
                l.push_str(" ∧");
            }
        }
    })
}
