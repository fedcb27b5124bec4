//! CLP(Q): linear constraints over the rationals (docs/scasp-engine.md §3.9, the `clpq/`
//! conformance programs).
//!
//! # Model
//!
//! The store holds linear constraints `e op 0` (`op` one of `=`, `<`, `=<`) over *store
//! variables* ([`ClpVar`], ids chosen by the caller: the solver maps each heap variable that
//! takes part in a constraint to one id, for example its heap index). A constraint is posted
//! with [`ClpStore::post`], which normalizes `lhs op rhs` to `lhs - rhs op 0`, checks that the
//! whole connected part of the store stays satisfiable (Gaussian elimination of equalities,
//! then Fourier–Motzkin elimination over exact rationals, strictness tracked), and reports
//! the variables that the constraints now fix to one value: the solver must bind each of
//! them to that number (SWI's `clpq` does the same: `X #>= 3, X #=< 3` binds `X` to `3`).
//!
//! `#<>` is not stored: the oracle applies it as a choice, first `lhs #< rhs`, then
//! `lhs #> rhs` ([`CmpOp::Ne`], [`ClpStore::ne_alternatives`]). **quirk** (`clpq/08`): with a
//! number on the left and an already constrained variable on the right (`5 #<> Y`) the
//! oracle's solver raises a type error that s(CASP) turns into failure;
//! [`ClpStore::ne_fails_quirk`] tells when.
//!
//! # Backtracking
//!
//! The store is append-only between marks: [`ClpStore::mark`] returns a [`ClpMark`] and
//! [`ClpStore::undo_to`] truncates back to it (constraints and fixed values), so the solver
//! stores a mark in each choice point. [`TrailedClp`] wraps the store for a solver that
//! records only trail lengths: each post is stamped with the trail length and undone when the
//! trail is cut back below it.
//!
//! # Printing
//!
//! The oracle prints a constrained variable as `X | {c1,c2}` where the constraints are the
//! projection of the store onto `X` alone (SWI `dump/3`), sorted in *descending* standard
//! order: so a lower bound (`X#>3`, `X#>=3`) always comes before an upper bound (`X#<10`,
//! `X#=<10`). Relations between several variables are never printed (`clpq/06`).
//! **quirk**: after each answer s(CASP) 1.1.4 runs `inline_constraints(t(Bindings, Model))`
//! (`t(Bindings, Model, Stack)` with `--tree`; `main.pl`, `analyze_variables/3`): it visits the
//! attributed variables of that one term in order of first occurrence (`term_attvars/2`:
//! the query's bindings in query order first, then the model, then the justification),
//! projects each onto itself and deletes its attributes before the next. Deleting cuts the
//! links to the other variables of its group, so a later variable of the same connected group
//! shows nothing: `clpq/02` prints `needed(D | {D#>=0,D#=<20},_)` although `E #=< 20` was
//! posted on the second argument; `clpq/06` prints `leg(X | {X#>=0},Y)` and leaves `Y` out
//! of the bindings. [`Projector`] reproduces this for a caller that holds the store: create
//! **one per answer** and ask it for the variables in that order (bindings, model, tree —
//! the tree read as the oracle's stack, newest goal first); a variable asked for again gets
//! the same answer. The answer printer applies the same rule after the store is gone, from
//! each variable's projection and group (`justify::VarInfo::clp_group`,
//! `output::model::Names`). The `--json` output does not inline constraints this way (it runs with
//! `inline_constraints(false)`), so plain [`ClpStore::projection`] is the right call there.
//!
//! `inf/2` and `sup/2` always fail in the oracle (a module-visibility bug, `clpq/07`), so the
//! store offers no bound queries beyond [`ClpStore::projection`].

use crate::arith::{self, Number};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::collections::{BTreeMap, BTreeSet};
use thiserror::Error;

/// A variable of the store. The solver chooses the ids (any `u32`, typically a heap index).
pub type ClpVar = u32;

/// Errors of the CLP(Q) layer. Each one makes the constraint goal fail.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum ClpError {
    /// A product or quotient of two non-constant expressions (the oracle delays such
    /// constraints until they become linear; this engine fails instead).
    #[error("non-linear constraint")]
    NonLinear,
    /// Division by zero inside a constraint expression.
    #[error("division by zero in a constraint")]
    ZeroDivisor,
    /// A float that is not finite (`inf`, `nan`) in a constraint.
    #[error("non-finite number in a constraint")]
    NotFinite,
    /// Fourier–Motzkin elimination grew beyond [`MAX_ROWS`] rows.
    #[error("constraint system too large ({0} rows)")]
    TooComplex(usize),
    /// The deadline set with [`with_deadline`] passed during an elimination.
    #[error("time limit reached in the constraint store")]
    Timeout,
}

thread_local! {
    /// The deadline the eliminations of this thread check ([`with_deadline`]).
    static DEADLINE: std::cell::Cell<Option<std::time::Instant>> =
        const { std::cell::Cell::new(None) };
}

/// Runs `f` with `deadline` checked inside the Fourier–Motzkin eliminations (an elimination
/// past it gives [`ClpError::Timeout`]); the previous deadline is restored afterwards.
pub fn with_deadline<R>(deadline: Option<std::time::Instant>, f: impl FnOnce() -> R) -> R {
    let old = DEADLINE.with(|d| d.replace(deadline));
    let r = f();
    DEADLINE.with(|d| d.set(old));
    r
}

fn past_deadline() -> bool {
    DEADLINE
        .with(|d| d.get())
        .is_some_and(|t| std::time::Instant::now() >= t)
}

/// Upper limit on the rows that one elimination may produce before giving up.
pub const MAX_ROWS: usize = 20_000;

/// The comparison of a CLP(Q) goal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum CmpOp {
    /// `#=`
    Eq,
    /// `#<>`
    #[allow(dead_code, reason = "built only by `CmpOp::from_name`, which only tests use")]
    Ne,
    /// `#<`
    Lt,
    /// `#>`
    Gt,
    /// `#=<`
    Le,
    /// `#>=`
    Ge,
}

impl CmpOp {
    /// The operator for a goal name: `#=`, `#<>`, `#<`, `#>`, `#=<`, `#>=` and the Ciao
    /// spellings `.=.`, `.<>.`, `.<.`, `.>.`, `.=<.`, `.>=.` (docs/scasp-engine.md §1.2).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn from_name(name: &str) -> Option<CmpOp> {
        Some(match name {
            "#=" | ".=." => CmpOp::Eq,
            "#<>" | ".<>." => CmpOp::Ne,
            "#<" | ".<." => CmpOp::Lt,
            "#>" | ".>." => CmpOp::Gt,
            "#=<" | ".=<." => CmpOp::Le,
            "#>=" | ".>=." => CmpOp::Ge,
            _ => return None,
        })
    }

    /// The printed name (`#=`, `#<>`, `#<`, `#>`, `#=<`, `#>=`).
    pub fn name(self) -> &'static str {
        match self {
            CmpOp::Eq => "#=",
            CmpOp::Ne => "#<>",
            CmpOp::Lt => "#<",
            CmpOp::Gt => "#>",
            CmpOp::Le => "#=<",
            CmpOp::Ge => "#>=",
        }
    }

    /// The alternatives of the negation of the constraint, in the oracle's order
    /// (`dual_clpq_/2`): `<` ↦ `>=`, `=<` ↦ `>`, `>` ↦ `=<`, `>=` ↦ `<`, `<>` ↦ `=`, and
    /// `=` ↦ `>` or else `<`.
    pub fn duals(self) -> &'static [CmpOp] {
        match self {
            CmpOp::Lt => &[CmpOp::Ge],
            CmpOp::Le => &[CmpOp::Gt],
            CmpOp::Gt => &[CmpOp::Le],
            CmpOp::Ge => &[CmpOp::Lt],
            CmpOp::Ne => &[CmpOp::Eq],
            CmpOp::Eq => &[CmpOp::Gt, CmpOp::Lt],
        }
    }


    /// True when `a op b` holds for two numbers.
    #[cfg(test)]
    pub fn holds(self, a: &BigRational, b: &BigRational) -> bool {
        match self {
            CmpOp::Eq => a == b,
            CmpOp::Ne => a != b,
            CmpOp::Lt => a < b,
            CmpOp::Gt => a > b,
            CmpOp::Le => a <= b,
            CmpOp::Ge => a >= b,
        }
    }
}

/// A linear expression `c + Σ kᵢ·xᵢ` with exact rational coefficients (no zero coefficient
/// is stored).
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct LinExpr {
    terms: BTreeMap<ClpVar, BigRational>,
    constant: BigRational,
}

impl LinExpr {
    /// The expression `x`.
    pub fn var(x: ClpVar) -> LinExpr {
        let mut terms = BTreeMap::new();
        terms.insert(x, BigRational::one());
        LinExpr {
            terms,
            constant: BigRational::zero(),
        }
    }

    /// A constant expression.
    pub fn constant(c: BigRational) -> LinExpr {
        LinExpr {
            terms: BTreeMap::new(),
            constant: c,
        }
    }

    /// A constant from a number of the tower. Floats become the simplest rational that reads
    /// back as the same float (`1.5` ↦ `3/2`, `0.1` ↦ `1/10`, as the oracle's `clpq/09`
    /// shows); infinities and NaN are an error.
    pub fn number(n: &Number) -> Result<LinExpr, ClpError> {
        let r = match n {
            Number::Float(f) => arith::rationalize(*f).ok_or(ClpError::NotFinite)?,
            other => other
                .to_rational()
                .expect("integers and rationals convert to rationals"),
        };
        Ok(LinExpr::constant(r))
    }

    /// The variables with non-zero coefficients, ascending.
    pub fn vars(&self) -> impl Iterator<Item = ClpVar> + '_ {
        self.terms.keys().copied()
    }

    /// The coefficient of `x` (zero when absent).
    pub fn coeff(&self, x: ClpVar) -> BigRational {
        self.terms
            .get(&x)
            .cloned()
            .unwrap_or_else(BigRational::zero)
    }

    /// The value when the expression has no variables.
    pub fn as_constant(&self) -> Option<&BigRational> {
        self.terms.is_empty().then_some(&self.constant)
    }

    fn add_term(&mut self, x: ClpVar, k: &BigRational) {
        if k.is_zero() {
            return;
        }
        let e = self.terms.entry(x).or_insert_with(BigRational::zero);
        *e += k;
        if e.is_zero() {
            self.terms.remove(&x);
        }
    }

    /// `self + other`.
    pub fn add(&self, other: &LinExpr) -> LinExpr {
        let mut r = self.clone();
        for (x, k) in &other.terms {
            r.add_term(*x, k);
        }
        r.constant += &other.constant;
        r
    }

    /// `self - other`.
    pub fn sub(&self, other: &LinExpr) -> LinExpr {
        self.add(&other.scale(&-BigRational::one()))
    }

    /// `-self`.
    pub fn neg(&self) -> LinExpr {
        self.scale(&-BigRational::one())
    }

    /// `k · self`.
    pub fn scale(&self, k: &BigRational) -> LinExpr {
        if k.is_zero() {
            return LinExpr::default();
        }
        LinExpr {
            terms: self.terms.iter().map(|(x, c)| (*x, c * k)).collect(),
            constant: &self.constant * k,
        }
    }

    /// `self · other`; one side must be constant.
    pub fn mul(&self, other: &LinExpr) -> Result<LinExpr, ClpError> {
        if let Some(k) = other.as_constant() {
            Ok(self.scale(k))
        } else if let Some(k) = self.as_constant() {
            Ok(other.scale(k))
        } else {
            Err(ClpError::NonLinear)
        }
    }

    /// `self / other`; `other` must be a non-zero constant.
    pub fn div(&self, other: &LinExpr) -> Result<LinExpr, ClpError> {
        match other.as_constant() {
            Some(k) if k.is_zero() => Err(ClpError::ZeroDivisor),
            Some(k) => Ok(self.scale(&k.recip())),
            None => Err(ClpError::NonLinear),
        }
    }

    /// Replaces `x` by `e` (`self[x := e]`).
    fn substitute(&self, x: ClpVar, e: &LinExpr) -> LinExpr {
        match self.terms.get(&x) {
            None => self.clone(),
            Some(k) => {
                let mut r = self.clone();
                r.terms.remove(&x);
                r.add(&e.scale(k))
            }
        }
    }
}

/// A stored row `e op 0` with `op` one of `=`, `<`, `=<`.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Row {
    e: LinExpr,
    kind: RowKind,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum RowKind {
    Eq,
    Lt,
    Le,
}

/// A position in the store's history, for [`ClpStore::undo_to`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct ClpMark {
    rows: usize,
    fixed: usize,
}

/// One bound of a projection: `var op value` with `op` one of `#<`, `#>`, `#=<`, `#>=`
/// (or `#=` in [`Projection::constraints`] for a fixed variable).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bound {
    /// The comparison, the variable on its left.
    pub op: CmpOp,
    /// The bound.
    pub value: BigRational,
}

impl Bound {
    /// The bound as a number of the tower (an integer when the denominator is 1).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn value_number(&self) -> Number {
        Number::rational(self.value.clone())
    }

    /// The bound as the oracle prints it after the variable name `name`: `X#>3`,
    /// `X#>=3/2`, `Z#>= -10`, `Z#< -5/2` (a space before a negative number).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn render(&self, name: &str) -> String {
        let v = arith::format_number(&self.value_number());
        let sep = if v.starts_with('-') { " " } else { "" };
        format!("{name}{}{sep}{v}", self.op.name())
    }
}

/// The projection of the store onto one variable.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Projection {
    /// The tightest lower bound and whether it is strict (`X #> l`) or not (`X #>= l`).
    pub lower: Option<(BigRational, bool)>,
    /// The tightest upper bound and whether it is strict (`X #< u`) or not (`X #=< u`).
    pub upper: Option<(BigRational, bool)>,
}

impl Projection {
    /// The value when the bounds pin the variable (`l = u`, both non-strict).
    pub fn fixed(&self) -> Option<&BigRational> {
        match (&self.lower, &self.upper) {
            (Some((l, false)), Some((u, false))) if l == u => Some(l),
            _ => None,
        }
    }

    /// True when every value allowed by `self` is allowed by `other` (interval inclusion:
    /// `self` entails `other`). Used for the subsumption test of the coinductive checks,
    /// where the oracle asks whether one variable's projected store entails another's.
    pub fn is_subset_of(&self, other: &Projection) -> bool {
        let lower_ok = match (&other.lower, &self.lower) {
            (None, _) => true,
            (Some(_), None) => false,
            (Some((ol, os)), Some((sl, ss))) => sl > ol || (sl == ol && (*ss || !*os)),
        };
        let upper_ok = match (&other.upper, &self.upper) {
            (None, _) => true,
            (Some(_), None) => false,
            (Some((ou, os)), Some((su, ss))) => su < ou || (su == ou && (*ss || !*os)),
        };
        lower_ok && upper_ok
    }

    /// The constraints to print, in the oracle's order (descending standard order of the
    /// constraint terms: the lower bound, then the upper bound). Empty when unconstrained.
    /// A fixed variable gives `[#= v]` (the solver binds such variables instead).
    pub fn constraints(&self) -> Vec<Bound> {
        if let Some(v) = self.fixed() {
            return vec![Bound {
                op: CmpOp::Eq,
                value: v.clone(),
            }];
        }
        let mut out = Vec::new();
        if let Some((l, strict)) = &self.lower {
            out.push(Bound {
                op: if *strict { CmpOp::Gt } else { CmpOp::Ge },
                value: l.clone(),
            });
        }
        if let Some((u, strict)) = &self.upper {
            out.push(Bound {
                op: if *strict { CmpOp::Lt } else { CmpOp::Le },
                value: u.clone(),
            });
        }
        out
    }

    /// The oracle's text for the constraint set: `{X#>3,X#=<10}`; `None` when
    /// unconstrained.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn render(&self, name: &str) -> Option<String> {
        let cs = self.constraints();
        if cs.is_empty() {
            return None;
        }
        let parts: Vec<String> = cs.iter().map(|b| b.render(name)).collect();
        Some(format!("{{{}}}", parts.join(",")))
    }
}

/// What a successful [`ClpStore::post`] changed.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Posted {
    /// Variables that the store now fixes, with their values, ascending by variable. The
    /// solver binds each to [`Number::rational`] of the value (an integer when whole).
    pub fixed: Vec<(ClpVar, BigRational)>,
}

/// The CLP(Q) constraint store. See the module documentation.
#[derive(Clone, Debug, Default)]
pub struct ClpStore {
    rows: Vec<Row>,
    /// Variables fixed by the store, in the order they were found.
    fixed: Vec<(ClpVar, BigRational)>,
    /// Work done by the posts so far (rows visited by the satisfiability check and by each
    /// projection; never undone): the solver counts it as steps.
    work: u64,
}

impl ClpStore {
    /// An empty store.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn new() -> ClpStore {
        ClpStore::default()
    }

    /// The current position, for [`ClpStore::undo_to`].
    pub fn mark(&self) -> ClpMark {
        ClpMark {
            rows: self.rows.len(),
            fixed: self.fixed.len(),
        }
    }

    /// Forgets everything posted after `m`.
    pub fn undo_to(&mut self, m: ClpMark) {
        self.rows.truncate(m.rows);
        self.fixed.truncate(m.fixed);
    }

    /// True when nothing has been posted (since creation or the last full undo).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Work done by the posts so far: the rows each satisfiability check and each projection
    /// of a post went over (monotonic; undoing a post keeps its work).
    pub fn work(&self) -> u64 {
        self.work
    }

    /// The value the store fixed for `x`, if any.
    pub fn fixed_value(&self, x: ClpVar) -> Option<&BigRational> {
        self.fixed.iter().find(|(v, _)| *v == x).map(|(_, q)| q)
    }

    /// True when `x` takes part in a constraint of the store that still has variables (what
    /// SWI calls a `clpq` attributed variable). Fixed variables are not constrained.
    pub fn is_constrained(&self, x: ClpVar) -> bool {
        if self.fixed_value(x).is_some() {
            return false;
        }
        self.active_rows()
            .iter()
            .any(|r| r.e.terms.contains_key(&x))
    }

    /// Posts `lhs op rhs` for `op` other than [`CmpOp::Ne`] (which is a choice: use
    /// [`ClpStore::ne_alternatives`]). Returns `Ok(None)` when the store becomes
    /// unsatisfiable (the goal fails; the store is unchanged), `Ok(Some(posted))` otherwise.
    pub fn post(
        &mut self,
        lhs: &LinExpr,
        op: CmpOp,
        rhs: &LinExpr,
    ) -> Result<Option<Posted>, ClpError> {
        let e = self.substitute_fixed(&lhs.sub(rhs));
        let row = match op {
            CmpOp::Eq => Row {
                e,
                kind: RowKind::Eq,
            },
            CmpOp::Lt => Row {
                e,
                kind: RowKind::Lt,
            },
            CmpOp::Le => Row {
                e,
                kind: RowKind::Le,
            },
            CmpOp::Gt => Row {
                e: e.neg(),
                kind: RowKind::Lt,
            },
            CmpOp::Ge => Row {
                e: e.neg(),
                kind: RowKind::Le,
            },
            CmpOp::Ne => {
                // Stored disequalities do not exist in this design; treat a ground one directly
                // and refuse a non-ground one (the caller must branch).
                return match e.as_constant() {
                    Some(c) if c.is_zero() => Ok(None),
                    Some(_) => Ok(Some(Posted::default())),
                    None => Err(ClpError::NonLinear),
                };
            }
        };
        if let Some(c) = row.e.as_constant() {
            return Ok(if row_holds(row.kind, c) {
                Some(Posted::default())
            } else {
                None
            });
        }
        let mark = self.mark();
        self.rows.push(row);
        let component = self.component_of(&self.rows[self.rows.len() - 1].e.vars().collect());
        let rows = self.rows_over(&component);
        self.work += (self.rows.len() + rows.len() * component.len()) as u64;
        match satisfiable(&rows) {
            Ok(true) => {}
            Ok(false) => {
                self.undo_to(mark);
                return Ok(None);
            }
            Err(e) => {
                self.undo_to(mark);
                return Err(e);
            }
        }
        // Find the variables that are now pinned to one value.
        let mut posted = Posted::default();
        loop {
            let active = self.active_rows();
            let vars: BTreeSet<ClpVar> = active
                .iter()
                .flat_map(|r| r.e.vars())
                .filter(|v| component.contains(v))
                .collect();
            let mut found = None;
            self.work += (active.len() * (1 + vars.len())) as u64;
            for v in vars {
                match project_rows(&active, v) {
                    Ok(p) => {
                        if let Some(val) = p.fixed() {
                            found = Some((v, val.clone()));
                            break;
                        }
                    }
                    Err(e) => {
                        self.undo_to(mark);
                        return Err(e);
                    }
                }
            }
            match found {
                Some((v, val)) => {
                    self.fixed.push((v, val.clone()));
                    posted.fixed.push((v, val));
                }
                None => break,
            }
        }
        posted.fixed.sort_by_key(|(v, _)| *v);
        Ok(Some(posted))
    }

    /// Tells the store that the solver bound `x` to the number `value` (a unification of a
    /// constrained variable). Same result convention as [`ClpStore::post`].
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn bind(&mut self, x: ClpVar, value: &Number) -> Result<Option<Posted>, ClpError> {
        self.post(&LinExpr::var(x), CmpOp::Eq, &LinExpr::number(value)?)
    }

    /// The two branches of `lhs #<> rhs`, in the oracle's order: `lhs #< rhs`, then
    /// `lhs #> rhs`.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn ne_alternatives() -> [CmpOp; 2] {
        [CmpOp::Lt, CmpOp::Gt]
    }

    /// **quirk** (`clpq/08`): `lhs #<> rhs` fails outright in the oracle when `lhs` is a
    /// number and `rhs` contains a variable that is already constrained.
    pub fn ne_fails_quirk(&self, lhs: &LinExpr, rhs: &LinExpr) -> bool {
        lhs.as_constant().is_some() && rhs.vars().any(|v| self.is_constrained(v))
    }

    /// True when the store entails `lhs op rhs` (every solution satisfies it).
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn entails(&self, lhs: &LinExpr, op: CmpOp, rhs: &LinExpr) -> Result<bool, ClpError> {
        for d in op.duals() {
            let mut copy = self.clone();
            if copy.post(lhs, *d, rhs)?.is_some() {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// The projection of the store onto `x` alone (the constraints `dump/3` would give for
    /// `[x]`). A fixed variable has equal non-strict bounds.
    pub fn projection(&self, x: ClpVar) -> Result<Projection, ClpError> {
        if let Some(v) = self.fixed_value(x) {
            return Ok(Projection {
                lower: Some((v.clone(), false)),
                upper: Some((v.clone(), false)),
            });
        }
        let comp = self.component_of(&[x].into_iter().collect());
        let rows = self.rows_over(&comp);
        project_rows(&rows, x)
    }

    /// True when the projection of `a` entails the projection of `b` (every value `a` may
    /// take, `b` may take too): the oracle's `entails/2` on two variables.
    pub fn var_entails(&self, a: ClpVar, b: ClpVar) -> Result<bool, ClpError> {
        Ok(self.projection(a)?.is_subset_of(&self.projection(b)?))
    }

    /// A printer for one term (see the module doc's printing quirk).
    pub fn projector(&self) -> Projector<'_> {
        Projector {
            store: self,
            answers: Vec::new(),
        }
    }

    /// The connected group of `x`: the variables linked to it through constraints that are
    /// still active. Empty when `x` is unconstrained.
    pub fn group_of(&self, x: ClpVar) -> BTreeSet<ClpVar> {
        let c = self.component_of(&[x].into_iter().collect());
        if c.len() == 1 && !self.is_constrained(x) {
            BTreeSet::new()
        } else {
            c
        }
    }

    fn substitute_fixed(&self, e: &LinExpr) -> LinExpr {
        let mut e = e.clone();
        for (v, val) in &self.fixed {
            if e.terms.contains_key(v) {
                e = e.substitute(*v, &LinExpr::constant(val.clone()));
            }
        }
        e
    }

    /// Rows with the fixed variables replaced by their values; rows that became constant are
    /// dropped (they hold: the store was satisfiable when the value was fixed).
    fn active_rows(&self) -> Vec<Row> {
        self.rows
            .iter()
            .filter_map(|r| {
                let e = self.substitute_fixed(&r.e);
                (!e.terms.is_empty()).then_some(Row { e, kind: r.kind })
            })
            .collect()
    }

    fn component_of(&self, seed: &BTreeSet<ClpVar>) -> BTreeSet<ClpVar> {
        let rows = self.active_rows();
        let mut comp = seed.clone();
        loop {
            let before = comp.len();
            for r in &rows {
                if r.e.vars().any(|v| comp.contains(&v)) {
                    comp.extend(r.e.vars());
                }
            }
            if comp.len() == before {
                return comp;
            }
        }
    }

    fn rows_over(&self, comp: &BTreeSet<ClpVar>) -> Vec<Row> {
        self.active_rows()
            .into_iter()
            .filter(|r| r.e.vars().any(|v| comp.contains(&v)))
            .collect()
    }
}

/// A [`ClpStore`] whose posts are undone by trail length, for a solver that keeps one trail
/// and stores only its length in a choice point.
///
/// Protocol: call [`TrailedClp::post`] with the trail length *before* the solver pushes the
/// trail entry that records this post (push exactly one entry per successful post, so the
/// trail grows with every post); on backtracking to a choice point whose trail length is `T`,
/// call [`TrailedClp::undo_to_trail`] with `T`: every post stamped `>= T` is undone.
#[derive(Clone, Debug, Default)]
pub struct TrailedClp {
    store: ClpStore,
    stamps: Vec<(u32, ClpMark)>,
}

impl TrailedClp {
    /// An empty store.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn new() -> TrailedClp {
        TrailedClp::default()
    }

    /// The store (for projection, entailment, fixed values).
    pub fn store(&self) -> &ClpStore {
        &self.store
    }

    /// [`ClpStore::post`], stamped with the current trail length.
    pub fn post(
        &mut self,
        trail_len: u32,
        lhs: &LinExpr,
        op: CmpOp,
        rhs: &LinExpr,
    ) -> Result<Option<Posted>, ClpError> {
        let mark = self.store.mark();
        let r = self.store.post(lhs, op, rhs)?;
        if r.is_some() && self.store.mark() != mark {
            self.stamps.push((trail_len, mark));
        }
        Ok(r)
    }

    /// [`ClpStore::bind`], stamped with the current trail length.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn bind(
        &mut self,
        trail_len: u32,
        x: ClpVar,
        value: &Number,
    ) -> Result<Option<Posted>, ClpError> {
        self.post(
            trail_len,
            &LinExpr::var(x),
            CmpOp::Eq,
            &LinExpr::number(value)?,
        )
    }

    /// Undoes every post stamped with a trail length `>= trail_len`.
    pub fn undo_to_trail(&mut self, trail_len: u32) {
        while let Some((t, m)) = self.stamps.last().copied() {
            if t < trail_len {
                break;
            }
            self.store.undo_to(m);
            self.stamps.pop();
        }
    }

    /// True when nothing is posted.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn is_empty(&self) -> bool {
        self.store.is_empty()
    }
}

/// Projects the store onto the variables of one answer, in order, reproducing the oracle's
/// habit of cutting a group's links once one of its variables has been printed (module doc):
/// create one per answer and visit the bindings (query order), then the model, then the tree.
#[derive(Debug)]
pub struct Projector<'a> {
    store: &'a ClpStore,
    answers: Vec<(ClpVar, Vec<Bound>)>,
}

impl Projector<'_> {
    /// The constraints to print for `x` (empty: print the plain variable). Asking again for
    /// the same variable gives the same answer, so a variable occurring twice in the term
    /// prints the same both times.
    pub fn project(&mut self, x: ClpVar) -> Result<Vec<Bound>, ClpError> {
        if let Some((_, a)) = self.answers.iter().find(|(v, _)| *v == x) {
            return Ok(a.clone());
        }
        if self.store.fixed_value(x).is_some() {
            return Ok(Vec::new());
        }
        let group = self.store.group_of(x);
        let blocked = self
            .answers
            .iter()
            .any(|(v, _)| *v != x && group.contains(v));
        let result = if blocked {
            Vec::new()
        } else {
            self.store.projection(x)?.constraints()
        };
        self.answers.push((x, result.clone()));
        Ok(result)
    }

    /// [`Projector::project`] rendered as the oracle prints it: `Some("{X#>3,X#=<10}")`, or
    /// `None` when there is nothing to print.
    #[cfg(any(test, feature = "bench-internals"))]
    pub fn render(&mut self, x: ClpVar, name: &str) -> Result<Option<String>, ClpError> {
        let cs = self.project(x)?;
        if cs.is_empty() {
            return Ok(None);
        }
        let parts: Vec<String> = cs.iter().map(|b| b.render(name)).collect();
        Ok(Some(format!("{{{}}}", parts.join(","))))
    }
}

// ---------------------------------------------------------------------------------------
// Elimination
// ---------------------------------------------------------------------------------------

/// Does the constant row `c kind 0` hold?
fn row_holds(kind: RowKind, c: &BigRational) -> bool {
    match kind {
        RowKind::Eq => c.is_zero(),
        RowKind::Lt => c.is_negative(),
        RowKind::Le => !c.is_positive(),
    }
}

/// Solves the equalities by substitution, keeping `keep` (if any) when another variable can
/// be eliminated instead. Returns the inequalities left (over the remaining variables), the
/// value of `keep` if an equality pins it, or `None` if a constant row fails.
fn eliminate_equalities(
    rows: &[Row],
    keep: Option<ClpVar>,
) -> Option<(Vec<Row>, Option<BigRational>)> {
    let mut eqs: Vec<LinExpr> = Vec::new();
    let mut ineqs: Vec<Row> = Vec::new();
    for r in rows {
        if r.kind == RowKind::Eq {
            eqs.push(r.e.clone());
        } else {
            ineqs.push(r.clone());
        }
    }
    let mut keep_value = None;
    while let Some(e) = eqs.pop() {
        if let Some(c) = e.as_constant() {
            if !c.is_zero() {
                return None;
            }
            continue;
        }
        // Pick the variable to eliminate: not `keep` if possible.
        let x = e
            .vars()
            .find(|v| Some(*v) != keep)
            .or_else(|| e.vars().next())
            .expect("non-constant expression has a variable");
        let k = e.coeff(x);
        // x = -(e - k x) / k
        let mut rest = e.clone();
        rest.terms.remove(&x);
        let def = rest.scale(&(-k.recip()));
        if Some(x) == keep {
            // Only `keep` is left in this equation: it is pinned.
            if let Some(v) = def.as_constant() {
                keep_value = Some(v.clone());
            }
        }
        for other in eqs.iter_mut() {
            *other = other.substitute(x, &def);
        }
        for r in ineqs.iter_mut() {
            r.e = r.e.substitute(x, &def);
        }
    }
    let mut out = Vec::with_capacity(ineqs.len());
    for r in ineqs {
        if let Some(c) = r.e.as_constant() {
            if !row_holds(r.kind, c) {
                return None;
            }
        } else {
            out.push(r);
        }
    }
    Some((out, keep_value))
}

/// Normalizes a row so that its first coefficient is ±1 (for duplicate detection).
fn normalize(r: &Row) -> Row {
    let first = r.e.terms.values().next().cloned();
    match first {
        Some(k) if !k.is_zero() => Row {
            e: r.e.scale(&k.abs().recip()),
            kind: r.kind,
        },
        _ => r.clone(),
    }
}

/// Removes duplicate rows and, among rows with the same coefficients, keeps the tightest.
fn simplify(rows: Vec<Row>) -> Vec<Row> {
    let mut best: BTreeMap<Vec<(ClpVar, BigRational)>, (BigRational, RowKind)> = BTreeMap::new();
    for r in rows {
        let r = normalize(&r);
        let key: Vec<(ClpVar, BigRational)> =
            r.e.terms.iter().map(|(v, k)| (*v, k.clone())).collect();
        let c = r.e.constant.clone();
        match best.get_mut(&key) {
            None => {
                best.insert(key, (c, r.kind));
            }
            Some((bc, bk)) => {
                // e + c kind 0: a larger c is tighter; at equal c, strict is tighter.
                if c > *bc || (c == *bc && r.kind == RowKind::Lt) {
                    *bc = c;
                    *bk = r.kind;
                }
            }
        }
    }
    best.into_iter()
        .map(|(key, (c, kind))| Row {
            e: LinExpr {
                terms: key.into_iter().collect(),
                constant: c,
            },
            kind,
        })
        .collect()
}

/// Fourier–Motzkin: eliminates every variable except `keep` from the inequalities. Returns
/// `None` when a constant row fails (infeasible), else the rows left (all over `keep`).
fn fourier_motzkin(mut rows: Vec<Row>, keep: Option<ClpVar>) -> Result<Option<Vec<Row>>, ClpError> {
    loop {
        rows = simplify(rows);
        for r in &rows {
            if let Some(c) = r.e.as_constant()
                && !row_holds(r.kind, c)
            {
                return Ok(None);
            }
        }
        rows.retain(|r| r.e.as_constant().is_none());
        // Choose the variable with the fewest new rows.
        let vars: BTreeSet<ClpVar> = rows
            .iter()
            .flat_map(|r| r.e.vars())
            .filter(|v| Some(*v) != keep)
            .collect();
        let Some(x) = vars.iter().copied().min_by_key(|v| {
            let pos = rows.iter().filter(|r| r.e.coeff(*v).is_positive()).count();
            let neg = rows.iter().filter(|r| r.e.coeff(*v).is_negative()).count();
            pos * neg
        }) else {
            return Ok(Some(rows));
        };
        let mut pos = Vec::new();
        let mut neg = Vec::new();
        let mut rest = Vec::new();
        for r in rows {
            let k = r.e.coeff(x);
            if k.is_positive() {
                pos.push(r);
            } else if k.is_negative() {
                neg.push(r);
            } else {
                rest.push(r);
            }
        }
        if past_deadline() {
            return Err(ClpError::Timeout);
        }
        for (i, p) in pos.iter().enumerate() {
            if i % 64 == 63 && past_deadline() {
                return Err(ClpError::Timeout);
            }
            let kp = p.e.coeff(x);
            for n in &neg {
                let kn = -n.e.coeff(x);
                // kn*p + kp*n eliminates x (both multipliers positive).
                let e = p.e.scale(&kn).add(&n.e.scale(&kp));
                let kind = if p.kind == RowKind::Lt || n.kind == RowKind::Lt {
                    RowKind::Lt
                } else {
                    RowKind::Le
                };
                rest.push(Row { e, kind });
            }
            if rest.len() > MAX_ROWS {
                return Err(ClpError::TooComplex(rest.len()));
            }
        }
        rows = rest;
    }
}

/// Is the system satisfiable over the rationals?
fn satisfiable(rows: &[Row]) -> Result<bool, ClpError> {
    let Some((ineqs, _)) = eliminate_equalities(rows, None) else {
        return Ok(false);
    };
    Ok(fourier_motzkin(ineqs, None)?.is_some())
}

/// The projection of a (satisfiable) system onto `x`.
fn project_rows(rows: &[Row], x: ClpVar) -> Result<Projection, ClpError> {
    let Some((ineqs, pinned)) = eliminate_equalities(rows, Some(x)) else {
        return Ok(Projection::default());
    };
    if let Some(v) = pinned {
        return Ok(Projection {
            lower: Some((v.clone(), false)),
            upper: Some((v, false)),
        });
    }
    let Some(left) = fourier_motzkin(ineqs, Some(x))? else {
        return Ok(Projection::default());
    };
    let mut p = Projection::default();
    for r in left {
        // k x + c kind 0
        let k = r.e.coeff(x);
        if k.is_zero() {
            continue;
        }
        let bound = -(&r.e.constant) / &k;
        let strict = r.kind == RowKind::Lt;
        if k.is_positive() {
            // x < or =< bound
            let tighter = match &p.upper {
                None => true,
                Some((u, s)) => bound < *u || (bound == *u && strict && !s),
            };
            if tighter {
                p.upper = Some((bound, strict));
            }
        } else {
            let tighter = match &p.lower {
                None => true,
                Some((l, s)) => bound > *l || (bound == *l && strict && !s),
            };
            if tighter {
                p.lower = Some((bound, strict));
            }
        }
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(BigInt::from(n), BigInt::from(d))
    }
    fn v(x: ClpVar) -> LinExpr {
        LinExpr::var(x)
    }
    fn c(n: i64) -> LinExpr {
        LinExpr::constant(q(n, 1))
    }
    fn cq(n: i64, d: i64) -> LinExpr {
        LinExpr::constant(q(n, d))
    }
    fn post(s: &mut ClpStore, l: &LinExpr, op: CmpOp, r: &LinExpr) -> Option<Posted> {
        s.post(l, op, r).expect("linear")
    }
    fn shown(s: &ClpStore, x: ClpVar, name: &str) -> Option<String> {
        s.projection(x).unwrap().render(name)
    }

    const X: ClpVar = 1;
    const Y: ClpVar = 2;
    const Z: ClpVar = 3;
    const W: ClpVar = 4;

    #[test]
    fn eliminations_stop_at_the_deadline() {
        let build = |s: &mut ClpStore| -> Result<(), ClpError> {
            s.post(&v(X).sub(&v(Y)), CmpOp::Ge, &c(0))?;
            s.post(&v(Y).sub(&v(X)), CmpOp::Ge, &c(-1))?;
            Ok(())
        };
        assert_eq!(build(&mut ClpStore::new()), Ok(()));
        let now = Some(std::time::Instant::now());
        assert_eq!(
            with_deadline(now, || build(&mut ClpStore::new())),
            Err(ClpError::Timeout)
        );
        // the deadline is scoped
        assert_eq!(build(&mut ClpStore::new()), Ok(()));
    }

    #[test]
    fn test30_bounds_and_dual() {
        // safe(X) :- X #> 3, not unsafe(X).  unsafe(X) :- X #> 10.  (dual: X #=< 10)
        let mut s = ClpStore::new();
        assert!(
            post(&mut s, &v(X), CmpOp::Gt, &c(3))
                .unwrap()
                .fixed
                .is_empty()
        );
        assert_eq!(CmpOp::Gt.duals(), &[CmpOp::Le]);
        post(&mut s, &v(X), CmpOp::Le, &c(10)).unwrap();
        assert_eq!(shown(&s, X, "X").as_deref(), Some("{X#>3,X#=<10}"));
        // half(3, Y) :- Y #= 3 / 2.
        let rhs = c(3).div(&c(2)).unwrap();
        let p = post(&mut s, &v(Y), CmpOp::Eq, &rhs).unwrap();
        assert_eq!(p.fixed, vec![(Y, q(3, 2))]);
        assert_eq!(arith::format_number(&Number::rational(q(3, 2))), "3/2");
        assert!(s.is_constrained(X) && !s.is_constrained(Y));
    }

    #[test]
    fn clpq01_ne_is_a_choice() {
        let mut s = ClpStore::new();
        post(&mut s, &v(X), CmpOp::Ge, &c(30)).unwrap();
        post(&mut s, &v(X), CmpOp::Le, &c(120)).unwrap();
        let [first, second] = ClpStore::ne_alternatives();
        let m = s.mark();
        post(&mut s, &v(X), first, &c(100)).unwrap();
        assert_eq!(shown(&s, X, "A").as_deref(), Some("{A#>=30,A#<100}"));
        s.undo_to(m);
        post(&mut s, &v(X), second, &c(100)).unwrap();
        assert_eq!(shown(&s, X, "A").as_deref(), Some("{A#>100,A#=<120}"));
    }

    #[test]
    fn clpq02_rational_coefficient_and_projection_quirk() {
        let mut s = ClpStore::new();
        // needed(10, E): E #= 10 * 3/4 + 5
        let rhs = c(10).mul(&c(3)).unwrap().div(&c(4)).unwrap().add(&c(5));
        let p = post(&mut s, &v(Z), CmpOp::Eq, &rhs).unwrap();
        assert_eq!(p.fixed, vec![(Z, q(25, 2))]);
        // can_fly(D): D #>= 0, E #= D*3/4 + 5, E #=< 20
        post(&mut s, &v(X), CmpOp::Ge, &c(0)).unwrap();
        let rhs = v(X).mul(&c(3)).unwrap().div(&c(4)).unwrap().add(&c(5));
        post(&mut s, &v(Y), CmpOp::Eq, &rhs).unwrap();
        post(&mut s, &v(Y), CmpOp::Le, &c(20)).unwrap();
        assert_eq!(shown(&s, X, "D").as_deref(), Some("{D#>=0,D#=<20}"));
        // The true projection of E is [5, 20] ...
        assert_eq!(shown(&s, Y, "E").as_deref(), Some("{E#>=5,E#=<20}"));
        // ... but in the term needed(D, E) the oracle prints E plain once D is printed.
        let mut pr = s.projector();
        assert_eq!(
            pr.render(X, "D").unwrap().as_deref(),
            Some("{D#>=0,D#=<20}")
        );
        assert_eq!(pr.render(Y, "E").unwrap(), None);
        assert_eq!(
            pr.render(X, "D").unwrap().as_deref(),
            Some("{D#>=0,D#=<20}")
        );
    }

    #[test]
    fn clpq05_linear_systems_fix_values() {
        let mut s = ClpStore::new();
        post(&mut s, &v(X).add(&v(Y)), CmpOp::Eq, &c(10)).unwrap();
        let p = post(&mut s, &v(X).sub(&v(Y)), CmpOp::Eq, &c(2)).unwrap();
        assert_eq!(p.fixed, vec![(X, q(6, 1)), (Y, q(4, 1))]);
        let (a, b) = (10, 11);
        post(
            &mut s,
            &v(a).scale(&q(3, 1)).add(&v(b).scale(&q(2, 1))),
            CmpOp::Eq,
            &c(7),
        )
        .unwrap();
        let p = post(&mut s, &v(a).sub(&v(b)), CmpOp::Eq, &c(1)).unwrap();
        assert_eq!(p.fixed, vec![(a, q(9, 5)), (b, q(4, 5))]);
        // W #= 2*S - T with S = 10/3, T = 7/3 (already numbers when posted)
        let p = post(
            &mut s,
            &v(W),
            CmpOp::Eq,
            &cq(10, 3).scale(&q(2, 1)).sub(&cq(7, 3)),
        )
        .unwrap();
        assert_eq!(p.fixed, vec![(W, q(13, 3))]);
        assert_eq!(s.fixed_value(X), Some(&q(6, 1)));
    }

    #[test]
    fn clpq06_relations_are_not_printed() {
        let mut s = ClpStore::new();
        post(&mut s, &v(Y), CmpOp::Eq, &v(X).add(&c(10))).unwrap();
        post(&mut s, &v(X), CmpOp::Ge, &c(0)).unwrap();
        post(&mut s, &v(Z), CmpOp::Lt, &v(W)).unwrap();
        let mut pr = s.projector();
        assert_eq!(pr.render(X, "X").unwrap().as_deref(), Some("{X#>=0}"));
        assert_eq!(pr.render(Y, "Y").unwrap(), None);
        assert_eq!(pr.render(Z, "P").unwrap(), None);
        assert_eq!(pr.render(W, "Q").unwrap(), None);
        assert!(s.is_constrained(Z) && s.is_constrained(W));
    }

    #[test]
    fn clpq08_ne_operand_order_quirk() {
        let mut s = ClpStore::new();
        post(&mut s, &v(Y), CmpOp::Ge, &c(0)).unwrap();
        assert!(s.ne_fails_quirk(&c(5), &v(Y)));
        assert!(!s.ne_fails_quirk(&v(Y), &c(5)));
        assert!(!s.ne_fails_quirk(&c(5), &v(Z)));
        let m = s.mark();
        post(&mut s, &v(Y), CmpOp::Lt, &c(5)).unwrap();
        assert_eq!(shown(&s, Y, "Y").as_deref(), Some("{Y#>=0,Y#<5}"));
        s.undo_to(m);
        post(&mut s, &v(Y), CmpOp::Gt, &c(5)).unwrap();
        assert_eq!(shown(&s, Y, "Y").as_deref(), Some("{Y#>5}"));
        // free: 5 #<> Y gives 5 #< Y (Y > 5) first.
        let mut f = ClpStore::new();
        post(&mut f, &c(5), CmpOp::Lt, &v(Z)).unwrap();
        assert_eq!(shown(&f, Z, "Y").as_deref(), Some("{Y#>5}"));
    }

    #[test]
    fn clpq09_floats_become_rationals_and_negatives_print_spaced() {
        let mut s = ClpStore::new();
        post(
            &mut s,
            &v(X),
            CmpOp::Ge,
            &LinExpr::number(&Number::Float(1.5)).unwrap(),
        )
        .unwrap();
        post(
            &mut s,
            &v(X),
            CmpOp::Lt,
            &LinExpr::number(&Number::Float(2.25)).unwrap(),
        )
        .unwrap();
        assert_eq!(shown(&s, X, "X").as_deref(), Some("{X#>=3/2,X#<9/4}"));
        let p = post(&mut s, &v(Y), CmpOp::Eq, &c(-7).div(&c(3)).unwrap()).unwrap();
        assert_eq!(p.fixed, vec![(Y, q(-7, 3))]);
        post(&mut s, &v(Z), CmpOp::Lt, &c(-5).div(&c(2)).unwrap()).unwrap();
        post(&mut s, &v(Z), CmpOp::Ge, &c(-10)).unwrap();
        assert_eq!(shown(&s, Z, "Z").as_deref(), Some("{Z#>= -10,Z#< -5/2}"));
        assert!(LinExpr::number(&Number::Float(f64::INFINITY)).is_err());
    }

    #[test]
    fn unsatisfiable_systems_fail_and_leave_the_store_unchanged() {
        let mut s = ClpStore::new();
        post(&mut s, &v(X), CmpOp::Lt, &v(Y)).unwrap();
        post(&mut s, &v(Y), CmpOp::Lt, &v(Z)).unwrap();
        let m = s.mark();
        assert!(post(&mut s, &v(Z), CmpOp::Lt, &v(X)).is_none());
        assert_eq!(s.mark(), m);
        // Strictness matters: X =< Y, Y =< X is fine (X = Y), X < Y on top is not.
        let mut t = ClpStore::new();
        post(&mut t, &v(X), CmpOp::Le, &v(Y)).unwrap();
        post(&mut t, &v(Y), CmpOp::Le, &v(X)).unwrap();
        assert!(post(&mut t, &v(X), CmpOp::Lt, &v(Y)).is_none());
        assert!(post(&mut t, &v(X), CmpOp::Gt, &c(4)).is_some());
        assert!(post(&mut t, &v(Y), CmpOp::Le, &c(4)).is_none());
        // Ground constraints are checked directly.
        assert!(post(&mut t, &c(1), CmpOp::Lt, &c(2)).is_some());
        assert!(post(&mut t, &c(2), CmpOp::Lt, &c(2)).is_none());
        assert!(post(&mut t, &c(2), CmpOp::Ne, &c(3)).is_some());
        assert!(t.post(&v(X), CmpOp::Ne, &c(3)).is_err());
    }

    #[test]
    fn bounds_that_meet_fix_the_variable() {
        let mut s = ClpStore::new();
        post(&mut s, &v(X), CmpOp::Ge, &c(3)).unwrap();
        let p = post(&mut s, &v(X), CmpOp::Le, &c(3)).unwrap();
        assert_eq!(p.fixed, vec![(X, q(3, 1))]);
        // Implied through a sum.
        let mut t = ClpStore::new();
        post(&mut t, &v(X).add(&v(Y)), CmpOp::Le, &c(2)).unwrap();
        post(&mut t, &v(X), CmpOp::Ge, &c(1)).unwrap();
        let p = post(&mut t, &v(Y), CmpOp::Ge, &c(1)).unwrap();
        assert_eq!(p.fixed, vec![(X, q(1, 1)), (Y, q(1, 1))]);
        assert!(!t.is_constrained(X));
        // Binding a constrained variable checks it.
        let mut u = ClpStore::new();
        post(&mut u, &v(X), CmpOp::Gt, &c(3)).unwrap();
        assert!(u.bind(X, &Number::Int(2)).unwrap().is_none());
        assert!(u.bind(X, &Number::Int(5)).unwrap().is_some());
        assert_eq!(u.fixed_value(X), Some(&q(5, 1)));
    }

    #[test]
    fn undo_restores_earlier_states() {
        let mut s = ClpStore::new();
        let m0 = s.mark();
        post(&mut s, &v(X), CmpOp::Gt, &c(0)).unwrap();
        let m1 = s.mark();
        post(&mut s, &v(X), CmpOp::Le, &c(1)).unwrap();
        post(&mut s, &v(X), CmpOp::Ge, &c(1)).unwrap();
        assert_eq!(s.fixed_value(X), Some(&q(1, 1)));
        s.undo_to(m1);
        assert_eq!(s.fixed_value(X), None);
        assert_eq!(shown(&s, X, "X").as_deref(), Some("{X#>0}"));
        s.undo_to(m0);
        assert!(s.is_empty());
        assert_eq!(shown(&s, X, "X"), None);
    }

    #[test]
    fn entailment() {
        let mut s = ClpStore::new();
        post(&mut s, &v(X), CmpOp::Ge, &c(30)).unwrap();
        post(&mut s, &v(X), CmpOp::Le, &c(100)).unwrap();
        assert!(s.entails(&v(X), CmpOp::Gt, &c(20)).unwrap());
        assert!(!s.entails(&v(X), CmpOp::Gt, &c(50)).unwrap());
        assert!(s.entails(&v(X), CmpOp::Ne, &c(200)).unwrap());
        assert!(!s.entails(&v(X), CmpOp::Eq, &c(50)).unwrap());
        // The store itself is untouched.
        assert_eq!(shown(&s, X, "X").as_deref(), Some("{X#>=30,X#=<100}"));
    }

    #[test]
    fn projection_inclusion() {
        let mut s = ClpStore::new();
        post(&mut s, &v(X), CmpOp::Gt, &c(3)).unwrap();
        post(&mut s, &v(X), CmpOp::Le, &c(10)).unwrap();
        post(&mut s, &v(Y), CmpOp::Gt, &c(3)).unwrap();
        post(&mut s, &v(Z), CmpOp::Ge, &c(3)).unwrap();
        assert!(s.var_entails(X, Y).unwrap());
        assert!(!s.var_entails(Y, X).unwrap());
        assert!(s.var_entails(Y, Z).unwrap());
        assert!(!s.var_entails(Z, Y).unwrap());
        assert!(s.var_entails(X, W).unwrap());
        assert!(!s.var_entails(W, X).unwrap());
    }

    #[test]
    fn trailed_undo_follows_trail_lengths() {
        let mut t = TrailedClp::new();
        // trail length 0: post, solver pushes one entry (trail 1)
        t.post(0, &v(X), CmpOp::Gt, &c(0)).unwrap().unwrap();
        // choice point records trail length 1
        t.post(1, &v(X), CmpOp::Lt, &c(5)).unwrap().unwrap();
        t.post(2, &v(X), CmpOp::Ge, &c(5)).unwrap(); // fails: nothing stamped
        assert_eq!(
            t.store().projection(X).unwrap().render("X").as_deref(),
            Some("{X#>0,X#<5}")
        );
        t.undo_to_trail(1);
        assert_eq!(
            t.store().projection(X).unwrap().render("X").as_deref(),
            Some("{X#>0}")
        );
        t.undo_to_trail(0);
        assert!(t.is_empty());
        assert!(t.bind(0, Y, &Number::Int(3)).unwrap().is_some());
    }

    #[test]
    fn expressions() {
        assert_eq!(v(X).mul(&v(Y)), Err(ClpError::NonLinear));
        assert_eq!(v(X).div(&c(0)), Err(ClpError::ZeroDivisor));
        assert_eq!(c(1).div(&v(X)), Err(ClpError::NonLinear));
        let e = v(X).scale(&q(2, 1)).add(&v(Y)).sub(&v(X).scale(&q(2, 1)));
        assert_eq!(e.vars().collect::<Vec<_>>(), vec![Y]);
        assert_eq!(e.coeff(X), q(0, 1));
        assert_eq!(CmpOp::from_name(".>=."), Some(CmpOp::Ge));
        assert_eq!(CmpOp::from_name("#<>").map(CmpOp::name), Some("#<>"));
        assert_eq!(CmpOp::Eq.duals(), &[CmpOp::Gt, CmpOp::Lt]);
        assert!(CmpOp::Le.holds(&q(1, 2), &q(1, 2)));
    }

    #[test]
    fn projection_through_several_variables() {
        // X + Q =< 5, Q >= 0  =>  X =< 5 ; 2X - Y >= 1, Y >= 3 => X >= 2
        let mut s = ClpStore::new();
        post(&mut s, &v(X).add(&v(Y)), CmpOp::Le, &c(5)).unwrap();
        post(&mut s, &v(Y), CmpOp::Ge, &c(0)).unwrap();
        assert_eq!(shown(&s, X, "X").as_deref(), Some("{X#=<5}"));
        let mut t = ClpStore::new();
        post(&mut t, &v(X).scale(&q(2, 1)).sub(&v(Y)), CmpOp::Ge, &c(1)).unwrap();
        post(&mut t, &v(Y), CmpOp::Ge, &c(3)).unwrap();
        assert_eq!(shown(&t, X, "X").as_deref(), Some("{X#>=2}"));
    }
}
