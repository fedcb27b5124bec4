//! Operator tables (docs/scasp-engine.md §1.2): SWI-Prolog's defaults plus the s(CASP) additions.
//!
//! Three tables exist because the oracle reads and writes with different operator sets:
//! [`OpTable::reader`] (SWI defaults, s(CASP) operators, `::` and the `#` directive
//! operators), [`OpTable::scasp_writer`] (what models, bindings and trees print with: SWI
//! defaults plus `not` and the `#` CLP(Q) comparisons) and [`OpTable::swi`] (plain SWI
//! defaults; the `.rules` listing is written with it, so `not(p)` and `#>(A,3)` print
//! canonically there).

use rustc_hash::FxHashMap;

/// Operator type (associativity and position).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OpType {
    /// Prefix, non-associative.
    Fx,
    /// Prefix, right-associative.
    Fy,
    /// Infix, non-associative.
    Xfx,
    /// Infix, right-associative.
    Xfy,
    /// Infix, left-associative.
    Yfx,
    /// Postfix, non-associative.
    Xf,
    /// Postfix, left-associative.
    Yf,
}

/// An operator definition: priority and type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OpDef {
    /// Priority 1..1200.
    pub pri: u32,
    /// Type.
    pub ty: OpType,
}

impl OpDef {
    /// Maximum priority of the left argument (infix/postfix).
    pub fn left_max(&self) -> u32 {
        match self.ty {
            OpType::Yfx | OpType::Yf => self.pri,
            _ => self.pri - 1,
        }
    }
    /// Maximum priority of the right argument (infix/prefix).
    pub fn right_max(&self) -> u32 {
        match self.ty {
            OpType::Xfy | OpType::Fy => self.pri,
            _ => self.pri - 1,
        }
    }
}

/// An operator table: prefix, infix and postfix definitions by name.
#[derive(Clone, Debug, Default)]
pub struct OpTable {
    prefix: FxHashMap<String, OpDef>,
    infix: FxHashMap<String, OpDef>,
    postfix: FxHashMap<String, OpDef>,
}

const SWI_OPS: &[(u32, OpType, &[&str])] = &[
    (1200, OpType::Xfx, &[":-", "-->", "=>"]),
    (1200, OpType::Fx, &[":-", "?-"]),
    (
        1150,
        OpType::Fx,
        &[
            "dynamic",
            "discontiguous",
            "initialization",
            "meta_predicate",
            "module_transparent",
            "multifile",
            "public",
            "thread_local",
            "table",
        ],
    ),
    (1105, OpType::Xfy, &["|"]),
    (1100, OpType::Xfy, &[";"]),
    (1050, OpType::Xfy, &["->", "*->"]),
    (1000, OpType::Xfy, &[","]),
    (990, OpType::Xfx, &[":="]),
    (900, OpType::Fy, &["\\+"]),
    (
        700,
        OpType::Xfx,
        &[
            "=", "\\=", "==", "\\==", "@<", "@>", "@=<", "@>=", "=..", "is", "=:=", "=\\=", "<",
            ">", "=<", ">=", ">:<", ":<", "as", "=@=", "\\=@=",
        ],
    ),
    (600, OpType::Xfy, &[":"]),
    (500, OpType::Yfx, &["+", "-", "/\\", "\\/", "xor"]),
    (500, OpType::Fx, &["?"]),
    (
        400,
        OpType::Yfx,
        &[
            "*", "/", "//", "rem", "mod", "div", "<<", ">>", "divmod", "rdiv",
        ],
    ),
    (200, OpType::Xfx, &["**"]),
    (200, OpType::Xfy, &["^"]),
    (200, OpType::Fy, &["-", "+", "\\"]),
    (100, OpType::Yfx, &["."]),
    (1, OpType::Fx, &["$"]),
];

const SCASP_WRITE_OPS: &[(u32, OpType, &[&str])] = &[
    (900, OpType::Fy, &["not"]),
    (700, OpType::Xfx, &["#=", "#<>", "#<", "#>", "#=<", "#>="]),
];

// DIVERGENCE: `.=.`, `.<>.`, ... (the Ciao spellings of the CLP(Q) comparisons) are a syntax
// error for the oracle; the engine reads them as aliases of `#=`, `#<>`, ... (docs/scasp-engine.md §1.2). Also,
// `#compute 3 {q}.` is a syntax error here, where the oracle reports an invalid directive.
const SCASP_READ_OPS: &[(u32, OpType, &[&str])] = &[
    (900, OpType::Fy, &["not"]),
    (
        700,
        OpType::Xfx,
        &[
            "#=", "#<>", "#<", "#>", "#=<", "#>=", ".=.", ".<>.", ".<.", ".>.", ".=<.", ".>=.",
        ],
    ),
    (950, OpType::Xfx, &["::"]),
    (1200, OpType::Fx, &["#"]),
    (1150, OpType::Fx, &["show", "pred"]),
    (350, OpType::Fx, &["include", "abducible", "compute"]),
];

impl OpTable {
    fn add_all(&mut self, ops: &[(u32, OpType, &[&str])]) {
        for (pri, ty, names) in ops {
            for n in *names {
                self.add(n, OpDef { pri: *pri, ty: *ty });
            }
        }
    }

    /// Adds (or replaces) an operator.
    pub fn add(&mut self, name: &str, def: OpDef) {
        let map = match def.ty {
            OpType::Fx | OpType::Fy => &mut self.prefix,
            OpType::Xfx | OpType::Xfy | OpType::Yfx => &mut self.infix,
            OpType::Xf | OpType::Yf => &mut self.postfix,
        };
        map.insert(name.to_string(), def);
    }

    /// SWI-Prolog 9's default operator table.
    pub fn swi() -> Self {
        let mut t = OpTable::default();
        t.add_all(SWI_OPS);
        t
    }

    /// The table terms are read with: SWI defaults plus the s(CASP) operators (docs/scasp-engine.md §1.2).
    pub fn reader() -> Self {
        let mut t = Self::swi();
        t.add_all(SCASP_READ_OPS);
        t
    }

    /// The table models, bindings and trees are written with.
    pub fn scasp_writer() -> Self {
        let mut t = Self::swi();
        t.add_all(SCASP_WRITE_OPS);
        t
    }

    /// The prefix definition of `name`.
    pub fn prefix(&self, name: &str) -> Option<OpDef> {
        self.prefix.get(name).copied()
    }
    /// The infix definition of `name`.
    pub fn infix(&self, name: &str) -> Option<OpDef> {
        self.infix.get(name).copied()
    }
    /// The postfix definition of `name`.
    pub fn postfix(&self, name: &str) -> Option<OpDef> {
        self.postfix.get(name).copied()
    }
    /// True when `name` is an operator of any kind.
    pub fn is_op(&self, name: &str) -> bool {
        self.prefix.contains_key(name)
            || self.infix.contains_key(name)
            || self.postfix.contains_key(name)
    }
    /// The highest priority of `name` as an operator (0 if none).
    pub fn max_pri(&self, name: &str) -> u32 {
        [self.prefix(name), self.infix(name), self.postfix(name)]
            .iter()
            .flatten()
            .map(|d| d.pri)
            .max()
            .unwrap_or(0)
    }
}
