//! The number tower and `is/2` evaluation, as s(CASP) 1.1.4 on SWI-Prolog 9.0.4 sees them
//! (docs/scasp-engine.md §3.7, §5.2 for printing, §3.10 for the standard order of numbers).
//!
//! The value type is [`Number`] (defined with the owned terms in `syntax::ast`, re-exported
//! here): small integer (`i64`), big integer, rational (never with denominator 1) and double.
//! Everything in this module works on numbers only, so it does not care how terms are stored:
//! the solver walks an expression term, evaluates the arguments of a compound first, and
//! calls [`eval_functor`] with the functor name and the argument values.
//!
//! Semantics follow SWI-Prolog with the flags that the oracle's `main/2` sets
//! (`prefer_rationals=true`, `rational_syntax=natural`, `iso=false`):
//! - integer `+ - *` never overflow: they promote to big integers;
//! - `/` of two integers is an integer when exact, else a rational (`7/2` gives `7r2`,
//!   printed `7/2`); with [`ArithFlags::prefer_rationals`] off it gives a float instead;
//! - `2 ** 3` is `8`, `2 ** -1` is `1r2` (a float `0.5` without `prefer_rationals`),
//!   `2 ** 0.5` a float; `^` wants integers (or a rational base) and `2 ^ -1` is `1r2` with
//!   `prefer_rationals` and an error without it;
//! - a float operation whose result is infinite or NaN from finite inputs is an error
//!   (SWI's `float_overflow=error`, `float_undefined=error`), as is every division by zero;
//! - an evaluation error makes the goal fail; the error value says why (for `--verbose`
//!   style diagnostics and tests).
//!
//! Comparison ([`compare`]) is exact across types (a finite float is compared as the exact
//! rational it denotes). [`standard_order`] is Prolog's standard order of terms restricted
//! to numbers: by value, and a float before an integer of the same value.
//!
//! Printing ([`format_number`], [`format_float`]) reproduces SWI `print/1`: floats with the
//! shortest digits that read back, always with `.0` or an exponent, exponent form when the
//! decimal exponent is ≥ 15 or < -4 (`1.0e+15`, `1.0e-5`), `1.0Inf`, `-1.0Inf`, `1.5NaN`,
//! `-0.0`; rationals `1/3`, `-1/2` (the oracle prints rationals in natural syntax).
//!
//! Deliberately not evaluable (they are not deterministic): `random/1`, `random_float`,
//! `cputime`, `realtime`. DIVERGENCE: SWI evaluates them; here they are unknown functions,
//! so `X is random(10)` fails (the project requires same input ⇒ same output).

use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use thiserror::Error;

pub use crate::syntax::ast::Number;

/// Why an arithmetic evaluation failed. In s(CASP) every such error makes the goal fail.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum ArithError {
    /// An argument has the wrong type, e.g. a float where an integer is needed
    /// (`type_error(integer, 1.5)`).
    #[error("type error: `{expected}' expected, found `{found}'")]
    Type {
        /// What the function needs (`integer`, `evaluable`, ...).
        expected: &'static str,
        /// The offending value, printed.
        found: String,
    },
    /// Division (or `mod`, `rem`, `//`, `div`, `rdiv`, `0 ^ -1`) by zero.
    #[error("arithmetic: evaluation error: zero_divisor")]
    ZeroDivisor,
    /// The result is not a number (`sqrt(-1)`, `log(0)`, `inf - inf`, `asin(2)`).
    #[error("arithmetic: evaluation error: undefined")]
    Undefined,
    /// A float result overflowed (`1.0e308 * 10`), or an integer is too large for a float.
    #[error("arithmetic: evaluation error: float_overflow")]
    FloatOverflow,
    /// An integer result would be unreasonably large (`2 ^ (2 ^ 40)`, `1 << 10^12`).
    #[error("arithmetic: resource error: the result of `{0}' is too large")]
    TooLarge(&'static str),
    /// The argument is outside the function's domain (`msb(0)`, negative shift count for
    /// `popcount`, `2 ^ -1` without `prefer_rationals`).
    #[error("arithmetic: domain error: `{domain}' expected, found `{found}'")]
    Domain {
        /// The domain (`not_less_than_zero`, `not_less_than_one`, ...).
        domain: &'static str,
        /// The offending value, printed.
        found: String,
    },
    /// `name/arity` is not an arithmetic function.
    #[error("arithmetic: evaluable `{name}/{arity}' does not exist")]
    UnknownFunction {
        /// The functor name.
        name: String,
        /// The number of arguments.
        arity: usize,
    },
    /// The expression contains an unbound variable (raised by the caller that walks terms).
    #[error("arguments are not sufficiently instantiated")]
    #[allow(dead_code, reason = "not constructed by the evaluator; part of its documented error set")]
    Instantiation,
    /// The expression contains a non-number that is not evaluable (an atom, a string...).
    #[error("type error: `evaluable' expected, found `{0}'")]
    #[allow(dead_code, reason = "not constructed by the evaluator; part of its documented error set")]
    NotEvaluable(String),
    /// The deadline of [`ArithFlags::deadline`] passed during an expensive evaluation.
    #[error("time limit reached during arithmetic evaluation")]
    Timeout,
}

impl ArithError {
    /// True for the errors that stop a query instead of failing its goal: a result above
    /// the size bound ([`ArithError::TooLarge`]) and the deadline ([`ArithError::Timeout`]).
    pub fn is_resource(&self) -> bool {
        matches!(self, ArithError::TooLarge(_) | ArithError::Timeout)
    }
}

/// The Prolog flags that change arithmetic, and the resource bounds of an evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArithFlags {
    /// SWI `prefer_rationals`: `/` and `**`/`^` with integers give rationals where inexact.
    /// The oracle sets it (`set_prolog_flag(prefer_rationals, true)` in s(CASP)'s `main/2`).
    pub prefer_rationals: bool,
    /// Largest bit size of an integer (or of a rational's numerator and denominator) that an
    /// evaluation builds; a result estimated above it is refused before it is computed, with
    /// [`ArithError::TooLarge`]. [`MAX_INT_BITS`] by default.
    pub max_int_bits: u64,
    /// Expensive evaluations (powers, products and shifts of large integers) check this
    /// deadline before and while they compute, with [`ArithError::Timeout`].
    pub deadline: Option<std::time::Instant>,
}

impl ArithFlags {
    /// The flags of the oracle (s(CASP) 1.1.4 command line): `prefer_rationals=true`.
    pub const ORACLE: ArithFlags = ArithFlags {
        prefer_rationals: true,
        max_int_bits: MAX_INT_BITS,
        deadline: None,
    };
    /// Plain SWI-Prolog 9 defaults: `prefer_rationals=false`.
    #[cfg(any(test, feature = "bench-internals"))]
    pub const SWI_DEFAULT: ArithFlags = ArithFlags {
        prefer_rationals: false,
        max_int_bits: MAX_INT_BITS,
        deadline: None,
    };
}

impl Default for ArithFlags {
    fn default() -> Self {
        ArithFlags::ORACLE
    }
}

/// Default largest bit size of an integer result that evaluation will build (8 Mbit, about
/// 2.5 million decimal digits, 1 MiB); beyond it [`ArithError::TooLarge`], a resource error
/// that stops the query. SWI's limit is its stack size. [`ArithFlags::max_int_bits`] sets
/// another bound.
pub const MAX_INT_BITS: u64 = 1 << 23;

/// Operand size (bits) from which a multiplication, power or shift counts as expensive:
/// the deadline is checked before it (and between the squarings of a power).
pub const EXPENSIVE_BITS: u64 = 1 << 16;

fn check_deadline(flags: ArithFlags) -> Result<(), ArithError> {
    match flags.deadline {
        Some(d) if std::time::Instant::now() >= d => Err(ArithError::Timeout),
        _ => Ok(()),
    }
}

/// SWI-Prolog's `max_tagged_integer` on 64-bit machines (9.0.4): 2^60 - 1.
pub const MAX_TAGGED_INTEGER: i64 = (1 << 60) - 1;
/// SWI-Prolog's `min_tagged_integer` on 64-bit machines (9.0.4): -2^60.
pub const MIN_TAGGED_INTEGER: i64 = -(1 << 60);

// ---------------------------------------------------------------------------------------
// Construction helpers
// ---------------------------------------------------------------------------------------

fn big(b: BigInt) -> Number {
    Number::big(b)
}

fn rat(r: BigRational) -> Number {
    Number::rational(r)
}

/// A float result, checked the way SWI checks it: an infinite or NaN result from finite
/// inputs is an error.
fn float_result(f: f64, inputs_finite: bool) -> Result<Number, ArithError> {
    if inputs_finite {
        if f.is_nan() {
            return Err(ArithError::Undefined);
        }
        if f.is_infinite() {
            return Err(ArithError::FloatOverflow);
        }
    }
    Ok(Number::Float(f))
}

fn all_finite(args: &[Number]) -> bool {
    args.iter().all(|a| match a {
        Number::Float(f) => f.is_finite(),
        _ => true,
    })
}

/// The value as a float, as SWI converts it for mixed arithmetic: an integer or rational
/// too large for a double is a float overflow.
pub fn to_float(n: &Number) -> Result<f64, ArithError> {
    let f = match n {
        Number::Int(i) => *i as f64,
        Number::Big(b) => b.to_f64().unwrap_or(f64::INFINITY),
        Number::Rat(r) => rational_to_f64(r),
        Number::Float(f) => return Ok(*f),
    };
    if f.is_finite() {
        Ok(f)
    } else {
        Err(ArithError::FloatOverflow)
    }
}

/// A rational as the nearest double (computed through scaled integers so that huge
/// numerators and denominators do not overflow on the way).
fn rational_to_f64(r: &BigRational) -> f64 {
    if let (Some(n), Some(d)) = (r.numer().to_f64(), r.denom().to_f64())
        && n.is_finite()
        && d.is_finite()
        && n.abs() < 9.007_199_254_740_992e15
        && d < 9.007_199_254_740_992e15
    {
        return n / d;
    }
    // Scale so that the quotient has 64 significant bits, then divide as integers.
    let nb = r.numer().bits() as i64;
    let db = r.denom().bits() as i64;
    let shift = 64 - (nb - db);
    let (num, den) = if shift >= 0 {
        (r.numer() << (shift as usize), r.denom().clone())
    } else {
        (r.numer().clone(), r.denom() << ((-shift) as usize))
    };
    let q = num / den;
    let qf = q.to_f64().unwrap_or(f64::NAN);
    qf * 2f64.powi(-(shift.clamp(-2000, 2000) as i32))
}

/// The exact rational value of a finite float; `None` for infinities and NaN.
pub fn float_to_rational(f: f64) -> Option<BigRational> {
    BigRational::from_float(f)
}

/// The simplest rational that converts back to the same double (SWI `rationalize/1`);
/// `None` for infinities and NaN. `0.1` gives `1/10`, `1.5` gives `3/2`.
pub fn rationalize(f: f64) -> Option<BigRational> {
    if !f.is_finite() {
        return None;
    }
    if f == f.trunc() && f.abs() < 9.007_199_254_740_992e15 {
        return Some(BigRational::from_integer(BigInt::from(f as i64)));
    }
    let exact = BigRational::from_float(f)?;
    // Stern–Brocot / continued fraction walk until the convergent reads back as `f`.
    let neg = exact.is_negative();
    let x = exact.abs();
    let (mut p0, mut q0, mut p1, mut q1) =
        (BigInt::zero(), BigInt::one(), BigInt::one(), BigInt::zero());
    let mut rest = x.clone();
    for _ in 0..200 {
        let a = rest.floor().to_integer();
        let p2 = &a * &p1 + &p0;
        let q2 = &a * &q1 + &q0;
        let cand = BigRational::new(p2.clone(), q2.clone());
        if rational_to_f64(&cand) == f.abs() {
            return Some(if neg { -cand } else { cand });
        }
        let frac = &rest - BigRational::from_integer(a);
        if frac.is_zero() {
            return Some(if neg { -cand } else { cand });
        }
        rest = frac.recip();
        p0 = p1;
        q0 = q1;
        p1 = p2;
        q1 = q2;
    }
    Some(if neg { -exact } else { exact })
}

fn shown(n: &Number) -> String {
    format_number(n)
}

fn type_err(expected: &'static str, n: &Number) -> ArithError {
    ArithError::Type {
        expected,
        found: shown(n),
    }
}

fn need_int(n: &Number) -> Result<BigInt, ArithError> {
    n.to_bigint().ok_or_else(|| type_err("integer", n))
}

/// Numeric value class of a pair for the usual contagion: int < rational < float.
fn rank(n: &Number) -> u8 {
    match n {
        Number::Int(_) | Number::Big(_) => 0,
        Number::Rat(_) => 1,
        Number::Float(_) => 2,
    }
}

fn to_rat(n: &Number) -> BigRational {
    n.to_rational()
        .expect("to_rat is only called on integers and rationals")
}

fn check_bits(flags: ArithFlags, b: &BigInt, what: &'static str) -> Result<(), ArithError> {
    if b.bits() > flags.max_int_bits {
        Err(ArithError::TooLarge(what))
    } else {
        Ok(())
    }
}

/// The bound of `flags` on a result, checked on any integer or rational `n`.
fn check_result(flags: ArithFlags, n: Number, what: &'static str) -> Result<Number, ArithError> {
    match &n {
        Number::Big(b) => check_bits(flags, b, what)?,
        Number::Rat(r) => {
            check_bits(flags, r.numer(), what)?;
            check_bits(flags, r.denom(), what)?;
        }
        _ => {}
    }
    Ok(n)
}

/// Bit size of the integer `n` (of the larger of a rational's numerator and denominator),
/// 64 for the others.
pub fn number_bits(n: &Number) -> u64 {
    match n {
        Number::Big(b) => b.bits(),
        Number::Rat(r) => r.numer().bits().max(r.denom().bits()),
        _ => 64,
    }
}

/// Refuses (or checks the deadline before) a product of operands of `bits_a` and `bits_b`
/// bits.
fn guard_product(
    flags: ArithFlags,
    bits_a: u64,
    bits_b: u64,
    what: &'static str,
) -> Result<(), ArithError> {
    let est = bits_a.saturating_add(bits_b);
    if est > flags.max_int_bits.saturating_add(1) {
        return Err(ArithError::TooLarge(what));
    }
    if est > EXPENSIVE_BITS {
        check_deadline(flags)?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Comparison and standard order
// ---------------------------------------------------------------------------------------

/// Numeric comparison across types, exact (SWI compares a float with an integer or rational
/// by the exact value of the float). `None` when either side is NaN.
pub fn compare(a: &Number, b: &Number) -> Option<Ordering> {
    match (a, b) {
        (Number::Int(x), Number::Int(y)) => Some(x.cmp(y)),
        (Number::Float(x), Number::Float(y)) => x.partial_cmp(y),
        (Number::Float(x), other) => cmp_float_exact(*x, other),
        (other, Number::Float(y)) => cmp_float_exact(*y, other).map(Ordering::reverse),
        _ => Some(to_rat(a).cmp(&to_rat(b))),
    }
}

fn cmp_float_exact(f: f64, other: &Number) -> Option<Ordering> {
    if f.is_nan() {
        return None;
    }
    if f == f64::INFINITY {
        return Some(Ordering::Greater);
    }
    if f == f64::NEG_INFINITY {
        return Some(Ordering::Less);
    }
    let fr = BigRational::from_float(f)?;
    Some(fr.cmp(&to_rat(other)))
}

/// The arithmetic comparisons of `is`-style goals: `<`, `>`, `=<`, `>=`, `=:=`, `=\=`.
/// Comparisons with NaN are false except `=\=`.
pub fn compare_op(op: &str, a: &Number, b: &Number) -> Result<bool, ArithError> {
    let c = compare(a, b);
    let r = match op {
        "<" => c == Some(Ordering::Less),
        ">" => c == Some(Ordering::Greater),
        "=<" => matches!(c, Some(Ordering::Less | Ordering::Equal)),
        ">=" => matches!(c, Some(Ordering::Greater | Ordering::Equal)),
        "=:=" => c == Some(Ordering::Equal),
        "=\\=" => c != Some(Ordering::Equal),
        _ => {
            return Err(ArithError::UnknownFunction {
                name: op.to_string(),
                arity: 2,
            });
        }
    };
    Ok(r)
}

/// Prolog's standard order of terms restricted to numbers (docs/scasp-engine.md §3.10): by value; when the values
/// are equal a float comes before an integer (`1.0 @< 1`). NaN sorts before every other
/// number; `-0.0` and `0.0` compare by value (equal), then as identical floats.
pub fn standard_order(a: &Number, b: &Number) -> Ordering {
    let fa = matches!(a, Number::Float(_));
    let fb = matches!(b, Number::Float(_));
    match compare(a, b) {
        Some(Ordering::Equal) | None => {}
        Some(o) => return o,
    }
    let nan_a = matches!(a, Number::Float(f) if f.is_nan());
    let nan_b = matches!(b, Number::Float(f) if f.is_nan());
    match (nan_a, nan_b) {
        (true, false) => return Ordering::Less,
        (false, true) => return Ordering::Greater,
        _ => {}
    }
    match (fa, fb) {
        (true, false) => Ordering::Less,
        (false, true) => Ordering::Greater,
        (true, true) => {
            // Equal values: -0.0 before 0.0, NaNs by bits, so the order is total.
            let (Number::Float(x), Number::Float(y)) = (a, b) else {
                return Ordering::Equal;
            };
            x.is_sign_positive()
                .cmp(&y.is_sign_positive())
                .then(x.to_bits().cmp(&y.to_bits()))
        }
        (false, false) => Ordering::Equal,
    }
}

// ---------------------------------------------------------------------------------------
// Printing
// ---------------------------------------------------------------------------------------

/// A number as SWI-Prolog `print/1` writes it under the oracle's flags (see the module doc).
pub fn format_number(n: &Number) -> String {
    match n {
        Number::Int(i) => i.to_string(),
        Number::Big(b) => b.to_string(),
        Number::Rat(r) => format!("{}/{}", r.numer(), r.denom()),
        Number::Float(f) => format_float(*f),
    }
}

/// A double as SWI-Prolog prints it: shortest round-trip digits, always a `.0` or an
/// exponent, exponent form (`1.0e+15`, `1.0e-5`) when the decimal exponent is ≥ 15 or < -4,
/// `1.0Inf`, `-1.0Inf`, NaN as `1.5NaN` (the mantissa of the NaN read as `1.m`).
pub fn format_float(f: f64) -> String {
    if f.is_nan() {
        let bits = f.to_bits();
        let mant = bits & ((1u64 << 52) - 1);
        let m = 1.0 + (mant as f64) / ((1u64 << 52) as f64);
        let sign = if bits >> 63 == 1 { "-" } else { "" };
        return format!("{sign}{}NaN", format_float(m));
    }
    if f.is_infinite() {
        return if f > 0.0 { "1.0Inf" } else { "-1.0Inf" }.to_string();
    }
    // `{:e}` gives the shortest round-trip digits: "1.2345e15", "5e-324", "-0e0".
    let e = format!("{f:e}");
    let (mant, exp) = e.split_once('e').unwrap_or((&e, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let (sign, mant) = match mant.strip_prefix('-') {
        Some(m) => ("-", m),
        None => ("", mant),
    };
    let digits: String = mant.chars().filter(|c| *c != '.').collect();
    if f == 0.0 {
        return format!("{sign}0.0");
    }
    if !(-4..15).contains(&exp) {
        let (first, rest) = digits.split_at(1);
        let rest = if rest.is_empty() { "0" } else { rest };
        let esign = if exp >= 0 { "+" } else { "-" };
        format!("{sign}{first}.{rest}e{esign}{}", exp.abs())
    } else if exp < 0 {
        let zeros = "0".repeat((-exp - 1) as usize);
        format!("{sign}0.{zeros}{digits}")
    } else {
        let int_len = exp as usize + 1;
        if digits.len() <= int_len {
            let pad = "0".repeat(int_len - digits.len());
            format!("{sign}{digits}{pad}.0")
        } else {
            let (i, fr) = digits.split_at(int_len);
            format!("{sign}{i}.{fr}")
        }
    }
}

// ---------------------------------------------------------------------------------------
// Evaluation
// ---------------------------------------------------------------------------------------

/// True when `name/arity` is an arithmetic function that [`eval_functor`] knows.
#[cfg(any(test, feature = "bench-internals"))]
pub fn is_evaluable(name: &str, arity: usize) -> bool {
    matches!(
        (name, arity),
        ("pi" | "e" | "inf" | "infinite" | "nan" | "epsilon", 0)
            | (
                "max_tagged_integer" | "min_tagged_integer" | "max_integer" | "min_integer",
                0
            )
            | (
                "-" | "+"
                    | "abs"
                    | "sign"
                    | "\\"
                    | "sqrt"
                    | "sin"
                    | "cos"
                    | "tan"
                    | "asin"
                    | "acos"
                    | "atan"
                    | "sinh"
                    | "cosh"
                    | "tanh"
                    | "asinh"
                    | "acosh"
                    | "atanh"
                    | "exp"
                    | "log"
                    | "log2"
                    | "float"
                    | "integer"
                    | "float_integer_part"
                    | "float_fractional_part"
                    | "truncate"
                    | "trunc"
                    | "round"
                    | "ceiling"
                    | "floor"
                    | "msb"
                    | "lsb"
                    | "popcount"
                    | "succ"
                    | "rational"
                    | "rationalize"
                    | "numerator"
                    | "denominator"
                    | "cot"
                    | "acot",
                1
            )
            | (
                "+" | "-"
                    | "*"
                    | "/"
                    | "//"
                    | "mod"
                    | "rem"
                    | "div"
                    | "min"
                    | "max"
                    | "gcd"
                    | "**"
                    | "^"
                    | ">>"
                    | "<<"
                    | "/\\"
                    | "\\/"
                    | "xor"
                    | "rdiv"
                    | "atan"
                    | "atan2"
                    | "copysign"
                    | "log"
                    | "plus",
                2
            )
    )
}

/// Evaluates the arithmetic function `name/args.len()` on already evaluated arguments, with
/// the oracle's flags ([`ArithFlags::ORACLE`]).
///
/// ```
/// use vecsra_scasp::arith::{eval_functor, format_number, Number};
/// let r = eval_functor("/", &[Number::Int(7), Number::Int(2)]).unwrap();
/// assert_eq!(format_number(&r), "7/2");
/// ```
#[cfg(any(test, feature = "bench-internals"))]
pub fn eval_functor(name: &str, args: &[Number]) -> Result<Number, ArithError> {
    eval_functor_with(ArithFlags::ORACLE, name, args)
}

/// [`eval_functor`] with explicit flags.
pub fn eval_functor_with(
    flags: ArithFlags,
    name: &str,
    args: &[Number],
) -> Result<Number, ArithError> {
    match args {
        [] => eval0(name),
        [a] => eval1(name, a),
        [a, b] => eval2(flags, name, a, b),
        _ => Err(unknown(name, args.len())),
    }
}

fn unknown(name: &str, arity: usize) -> ArithError {
    ArithError::UnknownFunction {
        name: name.to_string(),
        arity,
    }
}

fn eval0(name: &str) -> Result<Number, ArithError> {
    Ok(match name {
        "pi" => Number::Float(std::f64::consts::PI),
        "e" => Number::Float(std::f64::consts::E),
        "inf" | "infinite" => Number::Float(f64::INFINITY),
        "nan" => Number::Float(f64::NAN),
        "epsilon" => Number::Float(f64::EPSILON),
        "max_tagged_integer" => Number::Int(MAX_TAGGED_INTEGER),
        "min_tagged_integer" => Number::Int(MIN_TAGGED_INTEGER),
        "max_integer" => Number::Int(i64::MAX),
        "min_integer" => Number::Int(i64::MIN),
        _ => return Err(unknown(name, 0)),
    })
}

/// Float function of one argument with SWI's error checks.
fn float1(a: &Number, f: impl Fn(f64) -> f64) -> Result<Number, ArithError> {
    let x = to_float(a)?;
    float_result(f(x), x.is_finite())
}

fn neg(a: &Number) -> Number {
    match a {
        Number::Int(i) => match i.checked_neg() {
            Some(n) => Number::Int(n),
            None => big(-BigInt::from(*i)),
        },
        Number::Big(b) => big(-(**b).clone()),
        Number::Rat(r) => rat(-(**r).clone()),
        Number::Float(f) => Number::Float(-f),
    }
}

/// Rounding of a float to an integer (`truncate`, `round`, ...): infinities and NaN are
/// errors.
fn float_to_int(f: f64) -> Result<Number, ArithError> {
    if f.is_nan() {
        return Err(ArithError::Undefined);
    }
    if f.is_infinite() {
        return Err(ArithError::Type {
            expected: "integer",
            found: format_float(f),
        });
    }
    if f.abs() < 9.2e18 {
        return Ok(Number::Int(f as i64));
    }
    let r = BigRational::from_float(f).ok_or(ArithError::Undefined)?;
    Ok(big(r.to_integer()))
}

#[derive(Clone, Copy)]
enum Round {
    Trunc,
    Nearest,
    Ceil,
    Floor,
}

fn round_num(a: &Number, mode: Round) -> Result<Number, ArithError> {
    match a {
        Number::Int(_) | Number::Big(_) => Ok(a.clone()),
        Number::Rat(r) => {
            let v = match mode {
                Round::Trunc => r.trunc(),
                Round::Nearest => r.round(), // half away from zero, like SWI
                Round::Ceil => r.ceil(),
                Round::Floor => r.floor(),
            };
            Ok(big(v.to_integer()))
        }
        Number::Float(f) => {
            let v = match mode {
                Round::Trunc => f.trunc(),
                Round::Nearest => f.round(),
                Round::Ceil => f.ceil(),
                Round::Floor => f.floor(),
            };
            float_to_int(v)
        }
    }
}

fn eval1(name: &str, a: &Number) -> Result<Number, ArithError> {
    match name {
        "-" => Ok(neg(a)),
        "+" => Ok(a.clone()),
        "abs" => Ok(if a.is_negative() && !matches!(a, Number::Float(_)) {
            neg(a)
        } else if let Number::Float(f) = a {
            Number::Float(f.abs())
        } else {
            a.clone()
        }),
        "sign" => Ok(match a {
            Number::Float(f) => {
                if f.is_nan() {
                    Number::Float(*f)
                } else if *f > 0.0 {
                    Number::Float(1.0)
                } else if *f < 0.0 {
                    Number::Float(-1.0)
                } else {
                    Number::Float(0.0)
                }
            }
            _ => match compare(a, &Number::Int(0)) {
                Some(Ordering::Greater) => Number::Int(1),
                Some(Ordering::Less) => Number::Int(-1),
                _ => Number::Int(0),
            },
        }),
        "\\" => Ok(big(!need_int(a)?)),
        "sqrt" => float1(a, f64::sqrt),
        "sin" => float1(a, f64::sin),
        "cos" => float1(a, f64::cos),
        "tan" => float1(a, f64::tan),
        "asin" => float1(a, f64::asin),
        "acos" => float1(a, f64::acos),
        "atan" => float1(a, f64::atan),
        "sinh" => float1(a, f64::sinh),
        "cosh" => float1(a, f64::cosh),
        "tanh" => float1(a, f64::tanh),
        "asinh" => float1(a, f64::asinh),
        "acosh" => float1(a, f64::acosh),
        "atanh" => float1(a, f64::atanh),
        "cot" => float1(a, |x| 1.0 / x.tan()),
        "acot" => float1(a, |x| (1.0 / x).atan()),
        "exp" => float1(a, f64::exp),
        "log" => {
            // log of an exact zero or a negative number is undefined.
            if !matches!(compare(a, &Number::Int(0)), Some(Ordering::Greater)) {
                if let Number::Float(f) = a
                    && (f.is_nan() || *f == f64::INFINITY)
                {
                    return Ok(a.clone());
                }
                return Err(ArithError::Undefined);
            }
            match a {
                Number::Big(b) => Ok(Number::Float(big_log(b))),
                _ => float1(a, f64::ln),
            }
        }
        "log2" => {
            if !matches!(compare(a, &Number::Int(0)), Some(Ordering::Greater)) {
                return Err(ArithError::Undefined);
            }
            match a {
                Number::Big(b) => Ok(Number::Float(big_log(b) / std::f64::consts::LN_2)),
                _ => float1(a, f64::log2),
            }
        }
        "float" => Ok(Number::Float(to_float(a)?)),
        "integer" => round_num(a, Round::Nearest),
        "float_integer_part" => match a {
            Number::Float(f) => Ok(Number::Float(f.trunc())),
            Number::Rat(r) => Ok(big(r.trunc().to_integer())),
            _ => Ok(a.clone()),
        },
        "float_fractional_part" => match a {
            Number::Float(f) => Ok(Number::Float(f - f.trunc())),
            Number::Rat(r) => Ok(rat(r.fract())),
            _ => Ok(Number::Int(0)),
        },
        "truncate" | "trunc" => round_num(a, Round::Trunc),
        "round" => round_num(a, Round::Nearest),
        "ceiling" => round_num(a, Round::Ceil),
        "floor" => round_num(a, Round::Floor),
        "msb" | "lsb" => {
            let i = need_int(a)?;
            if i.sign() != Sign::Plus {
                return Err(ArithError::Domain {
                    domain: "not_less_than_one",
                    found: shown(a),
                });
            }
            Ok(if name == "msb" {
                Number::Int(i.bits() as i64 - 1)
            } else {
                Number::Int(i.trailing_zeros().unwrap_or(0) as i64)
            })
        }
        "popcount" => {
            let i = need_int(a)?;
            if i.is_negative() {
                return Err(ArithError::Domain {
                    domain: "not_less_than_zero",
                    found: shown(a),
                });
            }
            let n: u64 = i
                .to_u64_digits()
                .1
                .iter()
                .map(|d| d.count_ones() as u64)
                .sum();
            Ok(Number::Int(n as i64))
        }
        "succ" => {
            let i = need_int(a)?;
            if i.is_negative() {
                return Err(ArithError::Domain {
                    domain: "not_less_than_zero",
                    found: shown(a),
                });
            }
            Ok(big(i + 1))
        }
        "rational" => match a {
            Number::Float(f) => float_to_rational(*f).map(rat).ok_or(ArithError::Undefined),
            _ => Ok(a.clone()),
        },
        "rationalize" => match a {
            Number::Float(f) => rationalize(*f).map(rat).ok_or(ArithError::Undefined),
            _ => Ok(a.clone()),
        },
        "numerator" | "denominator" => {
            let r = match a {
                Number::Float(_) => return Err(type_err("rational", a)),
                _ => to_rat(a),
            };
            Ok(big(if name == "numerator" {
                r.numer().clone()
            } else {
                r.denom().clone()
            }))
        }
        _ => Err(unknown(name, 1)),
    }
}

fn big_log(b: &BigInt) -> f64 {
    // ln(b) = ln(b / 2^k) + k ln 2 with b / 2^k in double range.
    let bits = b.bits();
    let shift = bits.saturating_sub(60);
    let top = (b >> (shift as usize)).to_f64().unwrap_or(f64::NAN);
    top.ln() + (shift as f64) * std::f64::consts::LN_2
}

/// Integer power `b ^ e` for `e >= 0`, with the size guard and, for large results, the
/// deadline checked between the squarings.
fn int_pow(flags: ArithFlags, b: &BigInt, e: &BigInt) -> Result<BigInt, ArithError> {
    if b.is_zero() || b.is_one() {
        return Ok(if e.is_zero() {
            BigInt::one()
        } else {
            b.clone()
        });
    }
    if *b == BigInt::from(-1) {
        return Ok(if e.is_even() {
            BigInt::one()
        } else {
            BigInt::from(-1)
        });
    }
    let e64 = e.to_u64().ok_or(ArithError::TooLarge("^"))?;
    // the result has floor(e * log2 |b|) + 1 bits
    let log2b = big_log(&b.abs()) / std::f64::consts::LN_2;
    if (e64 as f64 * log2b).floor() >= flags.max_int_bits as f64 {
        return Err(ArithError::TooLarge("^"));
    }
    let est = b.bits().saturating_mul(e64);
    if est <= EXPENSIVE_BITS {
        let e32 = u32::try_from(e64).map_err(|_| ArithError::TooLarge("^"))?;
        return Ok(num_traits::pow::Pow::pow(b, e32));
    }
    // square and multiply, most significant bit first, with the deadline between steps
    check_deadline(flags)?;
    let mut acc = b.clone();
    for i in (0..63 - e64.leading_zeros()).rev() {
        acc = &acc * &acc;
        if e64 >> i & 1 == 1 {
            acc *= b;
        }
        check_deadline(flags)?;
    }
    Ok(acc)
}

fn rat_pow(flags: ArithFlags, b: &BigRational, e: &BigInt) -> Result<BigRational, ArithError> {
    let neg_exp = e.is_negative();
    let ea = e.abs();
    let n = int_pow(flags, b.numer(), &ea)?;
    let d = int_pow(flags, b.denom(), &ea)?;
    if neg_exp {
        if n.is_zero() {
            return Err(ArithError::ZeroDivisor);
        }
        Ok(BigRational::new(d, n))
    } else {
        Ok(BigRational::new(n, d))
    }
}

/// `^` and (with `prefer_rationals`) `**` on integers and rationals.
fn exact_pow(
    flags: ArithFlags,
    op: &'static str,
    a: &Number,
    b: &Number,
) -> Result<Number, ArithError> {
    let e = need_int(b)?;
    match a {
        Number::Rat(r) => Ok(rat(rat_pow(flags, r, &e)?)),
        _ => {
            let base = need_int(a)?;
            if !e.is_negative() {
                return Ok(big(int_pow(flags, &base, &e)?));
            }
            if base.is_zero() {
                return Err(ArithError::ZeroDivisor);
            }
            if base.is_one() || base == BigInt::from(-1) {
                return Ok(big(int_pow(flags, &base, &e.abs())?));
            }
            if flags.prefer_rationals {
                Ok(rat(rat_pow(flags, &BigRational::from_integer(base), &e)?))
            } else if op == "**" {
                float_result(to_float(a)?.powf(to_float(b)?), true)
            } else {
                Err(ArithError::Domain {
                    domain: "not_less_than_zero",
                    found: shown(b),
                })
            }
        }
    }
}

fn shift(flags: ArithFlags, a: &Number, b: &Number, left: bool) -> Result<Number, ArithError> {
    let x = need_int(a)?;
    let s = need_int(b)?;
    let s = s.to_i64().ok_or(ArithError::TooLarge("<<"))?;
    let left = if s < 0 { !left } else { left };
    let s = s.unsigned_abs();
    if left {
        if x.is_zero() {
            return Ok(Number::Int(0));
        }
        if x.bits().saturating_add(s) > flags.max_int_bits {
            return Err(ArithError::TooLarge("<<"));
        }
        if x.bits().saturating_add(s) > EXPENSIVE_BITS {
            check_deadline(flags)?;
        }
        Ok(big(x << (s as usize)))
    } else {
        // Arithmetic shift: rounds toward negative infinity, like SWI.
        if s > x.bits() {
            return Ok(Number::Int(if x.is_negative() { -1 } else { 0 }));
        }
        Ok(big(x >> (s as usize)))
    }
}

fn eval2(flags: ArithFlags, name: &str, a: &Number, b: &Number) -> Result<Number, ArithError> {
    let finite = all_finite(&[a.clone(), b.clone()]);
    let any_float = rank(a) == 2 || rank(b) == 2;
    let exact = rank(a).max(rank(b)); // 0 int, 1 rational, 2 float
    match name {
        "+" | "-" | "*" | "plus" => {
            if any_float {
                let (x, y) = (to_float(a)?, to_float(b)?);
                let r = match name {
                    "+" | "plus" => x + y,
                    "-" => x - y,
                    _ => x * y,
                };
                return float_result(r, finite);
            }
            if let (Number::Int(x), Number::Int(y)) = (a, b) {
                let r = match name {
                    "+" | "plus" => x.checked_add(*y),
                    "-" => x.checked_sub(*y),
                    _ => x.checked_mul(*y),
                };
                if let Some(r) = r {
                    return Ok(Number::Int(r));
                }
            }
            let what = match name {
                "*" => "*",
                "-" => "-",
                _ => "+",
            };
            let (ba, bb) = (number_bits(a), number_bits(b));
            if name == "*" {
                guard_product(flags, ba, bb, what)?;
            }
            if exact == 0 {
                let (x, y) = (need_int(a)?, need_int(b)?);
                let r = match name {
                    "+" | "plus" => x + y,
                    "-" => x - y,
                    _ => x * y,
                };
                check_bits(flags, &r, what)?;
                return Ok(big(r));
            }
            // a rational sum or product multiplies numerators and denominators
            guard_product(flags, ba, bb, what)?;
            let (x, y) = (to_rat(a), to_rat(b));
            check_result(
                flags,
                rat(match name {
                    "+" | "plus" => x + y,
                    "-" => x - y,
                    _ => x * y,
                }),
                what,
            )
        }
        "/" => {
            if any_float {
                let (x, y) = (to_float(a)?, to_float(b)?);
                if y == 0.0 && !y.is_nan() {
                    return Err(ArithError::ZeroDivisor);
                }
                return float_result(x / y, finite);
            }
            let (x, y) = (to_rat(a), to_rat(b));
            if y.is_zero() {
                return Err(ArithError::ZeroDivisor);
            }
            guard_product(flags, number_bits(a), number_bits(b), "/")?;
            let q = x / y;
            if q.is_integer() || flags.prefer_rationals || exact == 1 {
                check_result(flags, rat(q), "/")
            } else {
                float_result(to_float(a)? / to_float(b)?, true)
            }
        }
        "rdiv" => {
            if any_float {
                return Err(type_err("rational", if rank(a) == 2 { a } else { b }));
            }
            let (x, y) = (to_rat(a), to_rat(b));
            if y.is_zero() {
                return Err(ArithError::ZeroDivisor);
            }
            guard_product(flags, number_bits(a), number_bits(b), "rdiv")?;
            check_result(flags, rat(x / y), "rdiv")
        }
        "//" | "mod" | "rem" | "div" | "gcd" => {
            if let (Number::Int(x), Number::Int(y)) = (a, b) {
                if *y == 0 && name != "gcd" {
                    return Err(ArithError::ZeroDivisor);
                }
                let r = match name {
                    "//" => x.checked_div(*y),
                    "rem" => x.checked_rem(*y),
                    "mod" => x.checked_rem_euclid(*y).map(|m| {
                        // Result takes the sign of the divisor.
                        if m != 0 && *y < 0 { m + *y } else { m }
                    }),
                    "div" => x.checked_div_euclid(*y).map(|_| x.div_floor(y)),
                    _ => None,
                };
                if let Some(r) = r {
                    return Ok(Number::Int(r));
                }
            }
            let (x, y) = (need_int(a)?, need_int(b)?);
            if y.is_zero() && name != "gcd" {
                return Err(ArithError::ZeroDivisor);
            }
            if x.bits().max(y.bits()) > EXPENSIVE_BITS {
                check_deadline(flags)?;
            }
            Ok(big(match name {
                "//" => &x / &y,
                "rem" => &x % &y,
                "mod" => x.mod_floor(&y),
                "div" => x.div_floor(&y),
                _ => x.gcd(&y),
            }))
        }
        "min" | "max" => {
            let c = compare(a, b);
            if c.is_none() {
                // NaN wins, as in SWI.
                return Ok(if matches!(a, Number::Float(f) if f.is_nan()) {
                    a.clone()
                } else {
                    b.clone()
                });
            }
            let pick_b = if name == "max" {
                c == Some(Ordering::Less)
            } else {
                c != Some(Ordering::Less)
            };
            Ok(if pick_b { b.clone() } else { a.clone() })
        }
        "**" => {
            if !any_float && (flags.prefer_rationals || (exact == 0 && !b.is_negative())) {
                if exact == 1 && !b.is_integer() {
                    // rational ** rational: float.
                    return float_result(to_float(a)?.powf(to_float(b)?), finite);
                }
                return exact_pow(flags, "**", a, b);
            }
            if !any_float && exact == 1 && b.is_integer() {
                return exact_pow(flags, "**", a, b);
            }
            let (x, y) = (to_float(a)?, to_float(b)?);
            if x == 0.0 && y < 0.0 {
                return Err(ArithError::ZeroDivisor);
            }
            float_result(x.powf(y), finite)
        }
        "^" => {
            if any_float {
                let (x, y) = (to_float(a)?, to_float(b)?);
                if x == 0.0 && y < 0.0 {
                    return Err(ArithError::ZeroDivisor);
                }
                return float_result(x.powf(y), finite);
            }
            if !b.is_integer() {
                return Err(type_err("integer", b));
            }
            exact_pow(flags, "^", a, b)
        }
        ">>" => shift(flags, a, b, false),
        "<<" => shift(flags, a, b, true),
        "/\\" | "\\/" | "xor" => {
            let (x, y) = (need_int(a)?, need_int(b)?);
            Ok(big(match name {
                "/\\" => x & y,
                "\\/" => x | y,
                _ => x ^ y,
            }))
        }
        "atan" | "atan2" => {
            let (x, y) = (to_float(a)?, to_float(b)?);
            if name == "atan2" && x == 0.0 && y == 0.0 {
                return Err(ArithError::Undefined);
            }
            float_result(x.atan2(y), finite)
        }
        "copysign" => Ok(Number::Float(to_float(a)?.copysign(to_float(b)?))),
        "log" => {
            // log(Base, X)
            let (base, x) = (to_float(a)?, to_float(b)?);
            if base <= 0.0 || x <= 0.0 || base == 1.0 {
                return Err(ArithError::Undefined);
            }
            float_result(x.ln() / base.ln(), finite)
        }
        _ => Err(unknown(name, 2)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn i(v: i64) -> Number {
        Number::Int(v)
    }
    fn f(v: f64) -> Number {
        Number::Float(v)
    }
    fn r(n: i64, d: i64) -> Number {
        Number::rational(BigRational::new(BigInt::from(n), BigInt::from(d)))
    }
    fn ev(name: &str, args: &[Number]) -> String {
        match eval_functor(name, args) {
            Ok(n) => format_number(&n),
            Err(e) => format!("error: {e}"),
        }
    }
    fn ev_swi(name: &str, args: &[Number]) -> String {
        match eval_functor_with(ArithFlags::SWI_DEFAULT, name, args) {
            Ok(n) => format_number(&n),
            Err(e) => format!("error: {e}"),
        }
    }

    #[test]
    fn float_printing_matches_terms_expected() {
        // Pairs from conformance/scasp/terms/terms.expected (facts 69-91).
        let cases: &[(f64, &str)] = &[
            (1.0, "1.0"),
            (0.1, "0.1"),
            (-1.5, "-1.5"),
            (1e10, "10000000000.0"),
            (1.0e14, "100000000000000.0"),
            (1.0e15, "1.0e+15"),
            (123456789012345.0, "123456789012345.0"),
            (1234567890123456.0, "1.234567890123456e+15"),
            (1.0e5, "100000.0"),
            (1.0e-4, "0.0001"),
            (1.0e-5, "1.0e-5"),
            (2.0e-3, "0.002"),
            (2.5e-5, "2.5e-5"),
            (1.0e100, "1.0e+100"),
            (std::f64::consts::PI, "3.141592653589793"),
            (0.30000000000000004, "0.30000000000000004"),
            (1.0e23, "1.0e+23"),
            (5.0e-324, "5.0e-324"),
            (1.7976931348623157e308, "1.7976931348623157e+308"),
            (f64::INFINITY, "1.0Inf"),
            (f64::NEG_INFINITY, "-1.0Inf"),
            (f64::NAN, "1.5NaN"),
            (-0.0, "-0.0"),
            (0.0, "0.0"),
            (-244.78, "-244.78"),
            (140.5, "140.5"),
        ];
        for (v, want) in cases {
            assert_eq!(format_float(*v), *want, "printing {v:e}");
        }
        assert_eq!(format_float(-f64::NAN), "-1.5NaN");
    }

    #[test]
    fn rationals_print_in_natural_syntax() {
        assert_eq!(format_number(&r(1, 3)), "1/3");
        assert_eq!(format_number(&r(-2, 4)), "-1/2");
        assert_eq!(format_number(&r(4, 2)), "2");
        assert!(matches!(r(4, 2), Number::Int(2)));
        let big = "123456789012345678901234567890".parse::<BigInt>().unwrap();
        assert_eq!(
            format_number(&Number::big(big)),
            "123456789012345678901234567890"
        );
    }

    #[test]
    fn integer_ops_promote_on_overflow() {
        assert_eq!(ev("+", &[i(i64::MAX), i(1)]), "9223372036854775808");
        assert_eq!(ev("-", &[i(i64::MIN), i(1)]), "-9223372036854775809");
        assert_eq!(
            ev("*", &[i(i64::MAX), i(i64::MAX)]),
            "85070591730234615847396907784232501249"
        );
        assert_eq!(ev("-", &[i(i64::MIN)]), "9223372036854775808");
        assert_eq!(ev("abs", &[i(i64::MIN)]), "9223372036854775808");
        // And demote back.
        let b = eval_functor("+", &[i(i64::MAX), i(1)]).unwrap();
        assert!(matches!(
            eval_functor("-", &[b, i(1)]).unwrap(),
            Number::Int(i64::MAX)
        ));
        assert_eq!(ev("+", &[i(2), i(3)]), "5");
        assert_eq!(ev("*", &[i(-4), i(3)]), "-12");
    }

    #[test]
    fn division_follows_prefer_rationals() {
        assert_eq!(ev("/", &[i(6), i(3)]), "2");
        assert_eq!(ev("/", &[i(7), i(2)]), "7/2");
        assert_eq!(ev("/", &[i(-3), i(6)]), "-1/2");
        assert_eq!(ev_swi("/", &[i(7), i(2)]), "3.5");
        assert_eq!(ev_swi("/", &[i(6), i(3)]), "2");
        assert_eq!(ev("/", &[f(7.0), i(2)]), "3.5");
        assert_eq!(ev("/", &[r(1, 2), i(2)]), "1/4");
        assert!(ev("/", &[i(1), i(0)]).contains("zero_divisor"));
        assert!(ev("/", &[f(1.0), i(0)]).contains("zero_divisor"));
        assert!(ev("/", &[i(1), f(0.0)]).contains("zero_divisor"));
        assert_eq!(ev("rdiv", &[i(1), i(3)]), "1/3");
        assert!(ev("rdiv", &[f(1.0), i(3)]).contains("type error"));
    }

    #[test]
    fn integer_division_family() {
        assert_eq!(ev("//", &[i(7), i(2)]), "3");
        assert_eq!(ev("//", &[i(-7), i(2)]), "-3");
        assert_eq!(ev("div", &[i(-7), i(2)]), "-4");
        assert_eq!(ev("mod", &[i(-7), i(2)]), "1");
        assert_eq!(ev("mod", &[i(7), i(-2)]), "-1");
        assert_eq!(ev("rem", &[i(-7), i(2)]), "-1");
        assert_eq!(ev("rem", &[i(7), i(-2)]), "1");
        assert!(ev("mod", &[i(7), i(0)]).contains("zero_divisor"));
        assert!(ev("//", &[i(7), i(0)]).contains("zero_divisor"));
        assert_eq!(ev("//", &[i(i64::MIN), i(-1)]), "9223372036854775808");
        assert!(ev("mod", &[f(7.0), i(2)]).contains("type error"));
        assert_eq!(ev("gcd", &[i(12), i(-18)]), "6");
        assert_eq!(ev("gcd", &[i(0), i(0)]), "0");
    }

    #[test]
    fn powers() {
        assert_eq!(ev("**", &[i(2), i(3)]), "8");
        assert_eq!(ev("**", &[i(2), i(-1)]), "1/2");
        assert_eq!(ev_swi("**", &[i(2), i(-1)]), "0.5");
        assert_eq!(ev_swi("**", &[i(2), i(3)]), "8");
        assert_eq!(ev("**", &[i(2), f(0.5)]), "1.4142135623730951");
        assert_eq!(ev("**", &[f(2.0), i(3)]), "8.0");
        assert_eq!(ev("^", &[i(2), i(100)]), "1267650600228229401496703205376");
        assert_eq!(ev("^", &[i(2), i(-1)]), "1/2");
        assert!(ev_swi("^", &[i(2), i(-1)]).contains("error"));
        assert_eq!(ev_swi("^", &[i(1), i(-5)]), "1");
        assert_eq!(ev_swi("^", &[i(-1), i(-5)]), "-1");
        assert!(ev("^", &[i(0), i(-1)]).contains("zero_divisor"));
        assert_eq!(ev("^", &[r(2, 3), i(2)]), "4/9");
        assert_eq!(ev("^", &[r(2, 3), i(-2)]), "9/4");
        assert!(ev("^", &[i(2), r(1, 2)]).contains("type error"));
        assert_eq!(ev("^", &[i(0), i(0)]), "1");
        assert!(ev("^", &[i(3), i(1 << 40)]).contains("too large"));
        assert_eq!(ev("^", &[f(2.0), i(2)]), "4.0");
    }

    #[test]
    fn float_functions_and_errors() {
        assert_eq!(ev("sqrt", &[i(4)]), "2.0");
        assert!(ev("sqrt", &[i(-1)]).contains("undefined"));
        assert!(ev("log", &[i(0)]).contains("undefined"));
        assert!(ev("log", &[i(-1)]).contains("undefined"));
        assert_eq!(ev("log", &[f(1.0)]), "0.0");
        assert_eq!(ev("exp", &[i(0)]), "1.0");
        assert!(ev("exp", &[i(1000)]).contains("float_overflow"));
        assert!(ev("*", &[f(1e308), i(10)]).contains("float_overflow"));
        assert!(ev("asin", &[i(2)]).contains("undefined"));
        assert_eq!(ev("sin", &[i(0)]), "0.0");
        assert_eq!(ev("cos", &[i(0)]), "1.0");
        assert_eq!(ev("atan2", &[i(1), i(1)]), "0.7853981633974483");
        assert_eq!(ev("atan", &[i(1), i(1)]), "0.7853981633974483");
        assert_eq!(ev("log", &[i(2), i(8)]), "3.0");
        assert_eq!(ev("log2", &[i(8)]), "3.0");
        let huge = eval_functor("^", &[i(10), i(400)]).unwrap();
        assert!(ev("float", std::slice::from_ref(&huge)).contains("float_overflow"));
        assert!(ev("log", &[huge]).starts_with("921.03403719761"));
        // Infinite inputs are allowed through.
        assert_eq!(ev("+", &[f(f64::INFINITY), i(1)]), "1.0Inf");
        assert_eq!(ev("pi", &[]), "3.141592653589793");
        assert_eq!(ev("e", &[]), "2.718281828459045");
        assert_eq!(ev("inf", &[]), "1.0Inf");
        assert_eq!(ev("nan", &[]), "1.5NaN");
        assert_eq!(ev("max_tagged_integer", &[]), "1152921504606846975");
        assert_eq!(ev("-", &[f(-244.28), f(0.5)]), "-244.78");
        assert_eq!(
            ev("-", &[ev_num("*", &[f(-122.14), i(2)]), f(0.5)]),
            "-244.78"
        );
    }

    fn ev_num(name: &str, args: &[Number]) -> Number {
        eval_functor(name, args).unwrap()
    }

    #[test]
    fn rounding() {
        assert_eq!(ev("integer", &[f(2.5)]), "3");
        assert_eq!(ev("integer", &[f(-2.5)]), "-3");
        assert_eq!(ev("integer", &[r(5, 2)]), "3");
        assert_eq!(ev("round", &[f(2.4)]), "2");
        assert_eq!(ev("truncate", &[f(-2.7)]), "-2");
        assert_eq!(ev("ceiling", &[f(2.1)]), "3");
        assert_eq!(ev("floor", &[f(-2.1)]), "-3");
        assert_eq!(ev("floor", &[r(-1, 2)]), "-1");
        assert_eq!(ev("floor", &[i(5)]), "5");
        assert_eq!(ev("float", &[r(1, 4)]), "0.25");
        assert_eq!(ev("truncate", &[f(1e20)]), "100000000000000000000");
        assert!(ev("truncate", &[f(f64::INFINITY)]).contains("error"));
        assert!(ev("round", &[f(f64::NAN)]).contains("undefined"));
        assert_eq!(ev("float_integer_part", &[f(-2.5)]), "-2.0");
        assert_eq!(ev("float_fractional_part", &[f(2.5)]), "0.5");
    }

    #[test]
    fn bits() {
        assert_eq!(ev(">>", &[i(-8), i(1)]), "-4");
        assert_eq!(ev(">>", &[i(-1), i(100)]), "-1");
        assert_eq!(ev(">>", &[i(5), i(100)]), "0");
        assert_eq!(ev("<<", &[i(1), i(70)]), "1180591620717411303424");
        assert_eq!(ev("/\\", &[i(12), i(10)]), "8");
        assert_eq!(ev("\\/", &[i(12), i(10)]), "14");
        assert_eq!(ev("xor", &[i(12), i(10)]), "6");
        assert_eq!(ev("\\", &[i(5)]), "-6");
        assert_eq!(ev("msb", &[i(1000)]), "9");
        assert!(ev("msb", &[i(0)]).contains("domain"));
        assert!(ev("<<", &[f(1.0), i(2)]).contains("type error"));
        assert!(ev("<<", &[i(1), i(1 << 40)]).contains("too large"));
    }

    #[test]
    fn sign_abs_min_max() {
        assert_eq!(ev("sign", &[i(-3)]), "-1");
        assert_eq!(ev("sign", &[f(-3.0)]), "-1.0");
        assert_eq!(ev("sign", &[r(1, 3)]), "1");
        assert_eq!(ev("abs", &[f(-3.5)]), "3.5");
        assert_eq!(ev("abs", &[r(-1, 3)]), "1/3");
        assert_eq!(ev("max", &[i(1), f(1.0)]), "1");
        assert_eq!(ev("min", &[i(1), f(1.0)]), "1.0");
        assert_eq!(ev("max", &[i(1), i(2)]), "2");
        assert_eq!(ev("min", &[r(1, 2), f(0.4)]), "0.4");
    }

    #[test]
    fn mixed_types() {
        assert_eq!(ev("+", &[i(1), r(1, 2)]), "3/2");
        assert_eq!(ev("+", &[r(1, 2), r(1, 2)]), "1");
        assert_eq!(ev("+", &[r(1, 2), f(0.5)]), "1.0");
        assert_eq!(ev("*", &[i(2), f(1.5)]), "3.0");
        assert!(matches!(
            eval_functor("foo", &[i(1)]),
            Err(ArithError::UnknownFunction { arity: 1, .. })
        ));
        assert!(eval_functor("random", &[i(10)]).is_err());
        assert!(!is_evaluable("random", 1));
        assert!(is_evaluable("+", 2) && is_evaluable("pi", 0) && is_evaluable("-", 1));
        assert!(!is_evaluable("cmpflags", 0));
    }

    #[test]
    fn comparison_is_exact_across_types() {
        assert_eq!(compare(&i(1), &f(1.0)), Some(Ordering::Equal));
        assert_eq!(
            compare(&r(1, 3), &f(0.3333333333333333)),
            Some(Ordering::Greater)
        );
        assert_eq!(
            compare(&i(i64::MAX), &f(9.223_372_036_854_776e18)),
            Some(Ordering::Less)
        );
        assert_eq!(compare(&f(f64::NAN), &i(1)), None);
        assert_eq!(compare(&f(f64::INFINITY), &i(1)), Some(Ordering::Greater));
        assert!(compare_op("<", &i(1), &r(3, 2)).unwrap());
        assert!(compare_op("=<", &f(140.5), &i(150)).unwrap());
        assert!(compare_op(">=", &f(140.5), &i(100)).unwrap());
        assert!(!compare_op(">", &f(140.5), &f(140.5)).unwrap());
        assert!(compare_op("=:=", &i(2), &f(2.0)).unwrap());
        assert!(compare_op("=\\=", &f(f64::NAN), &f(f64::NAN)).unwrap());
        assert!(!compare_op("<", &f(f64::NAN), &i(1)).unwrap());
        assert!(compare_op("<>", &i(1), &i(2)).is_err());
    }

    #[test]
    fn standard_order_of_numbers() {
        assert_eq!(standard_order(&f(1.0), &i(1)), Ordering::Less);
        assert_eq!(standard_order(&i(1), &f(1.0)), Ordering::Greater);
        assert_eq!(standard_order(&i(1), &i(2)), Ordering::Less);
        assert_eq!(standard_order(&f(2.5), &i(2)), Ordering::Greater);
        assert_eq!(standard_order(&r(1, 2), &i(1)), Ordering::Less);
        assert_eq!(standard_order(&f(-0.0), &f(0.0)), Ordering::Less);
        assert_eq!(
            standard_order(&f(f64::NAN), &f(f64::NEG_INFINITY)),
            Ordering::Less
        );
        let mut v = [i(3), f(1.0), r(1, 2), i(1), f(0.5), i(-2)];
        v.sort_by(standard_order);
        let s: Vec<String> = v.iter().map(format_number).collect();
        assert_eq!(s, ["-2", "0.5", "1/2", "1.0", "1", "3"]);
    }

    #[test]
    fn rationalize_gives_simplest() {
        assert_eq!(format_number(&rat(rationalize(1.5).unwrap())), "3/2");
        assert_eq!(format_number(&rat(rationalize(2.25).unwrap())), "9/4");
        assert_eq!(format_number(&rat(rationalize(0.1).unwrap())), "1/10");
        assert_eq!(format_number(&rat(rationalize(-0.1).unwrap())), "-1/10");
        assert_eq!(format_number(&rat(rationalize(3.0).unwrap())), "3");
        assert!(rationalize(f64::NAN).is_none());
        assert_eq!(
            format_number(&rat(float_to_rational(0.1).unwrap())),
            "3602879701896397/36028797018963968"
        );
        assert_eq!(ev("rationalize", &[f(0.25)]), "1/4");
        assert_eq!(ev("numerator", &[r(3, 4)]), "3");
        assert_eq!(ev("denominator", &[i(5)]), "1");
    }

    mod props {
        use super::super::*;
        use proptest::prelude::*;

        fn number() -> impl Strategy<Value = Number> {
            prop_oneof![
                any::<i64>().prop_map(Number::Int),
                (-5i64..5).prop_map(Number::Int),
                prop::sample::select(vec![i64::MAX, i64::MIN, 0, 1, -1]).prop_map(Number::Int),
                (any::<i64>(), 1u32..4).prop_map(|(v, k)| {
                    Number::big(num_traits::pow::Pow::pow(&BigInt::from(v), k))
                }),
                (any::<i32>(), 1i32..1000).prop_map(|(n, d)| {
                    Number::rational(BigRational::new(BigInt::from(n), BigInt::from(d)))
                }),
                any::<f64>().prop_map(Number::Float),
                prop::sample::select(vec![
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NAN,
                    -0.0,
                    0.0,
                    1.5,
                    1e308
                ])
                .prop_map(Number::Float),
            ]
        }

        const FUNS: &[(&str, usize)] = &[
            ("+", 2),
            ("-", 2),
            ("*", 2),
            ("/", 2),
            ("//", 2),
            ("mod", 2),
            ("rem", 2),
            ("div", 2),
            ("min", 2),
            ("max", 2),
            ("gcd", 2),
            ("**", 2),
            ("^", 2),
            (">>", 2),
            ("<<", 2),
            ("/\\", 2),
            ("\\/", 2),
            ("xor", 2),
            ("rdiv", 2),
            ("atan2", 2),
            ("atan", 2),
            ("copysign", 2),
            ("log", 2),
            ("plus", 2),
            ("-", 1),
            ("+", 1),
            ("abs", 1),
            ("sign", 1),
            ("\\", 1),
            ("sqrt", 1),
            ("sin", 1),
            ("exp", 1),
            ("log", 1),
            ("log2", 1),
            ("float", 1),
            ("integer", 1),
            ("truncate", 1),
            ("round", 1),
            ("ceiling", 1),
            ("floor", 1),
            ("msb", 1),
            ("lsb", 1),
            ("popcount", 1),
            ("succ", 1),
            ("rational", 1),
            ("rationalize", 1),
            ("numerator", 1),
            ("denominator", 1),
            ("float_integer_part", 1),
            ("float_fractional_part", 1),
            ("cot", 1),
            ("acot", 1),
            ("pi", 0),
            ("nan", 0),
        ];

        fn canonical(n: &Number) -> bool {
            match n {
                Number::Big(b) => b.to_i64().is_none(),
                Number::Rat(r) => !r.denom().is_one() && r.denom().is_positive(),
                _ => true,
            }
        }

        proptest! {
            #[test]
            fn evaluation_never_panics_and_stays_canonical(
                f in prop::sample::select(FUNS),
                a in number(),
                b in number(),
            ) {
                let args: Vec<Number> = [a, b].into_iter().take(f.1).collect();
                prop_assert!(is_evaluable(f.0, f.1));
                if let Ok(r) = eval_functor(f.0, &args) {
                    prop_assert!(canonical(&r), "{}({:?}) = {:?}", f.0, args, r);
                    let _ = format_number(&r);
                }
                let _ = eval_functor_with(ArithFlags::SWI_DEFAULT, f.0, &args);
            }

            #[test]
            fn exact_addition_inverts(a in number(), b in number()) {
                if !matches!(a, Number::Float(_)) && !matches!(b, Number::Float(_)) {
                    let s = eval_functor("+", &[a.clone(), b.clone()]).unwrap();
                    let back = eval_functor("-", &[s, b]).unwrap();
                    prop_assert_eq!(back, a);
                }
            }

            #[test]
            fn standard_order_is_a_total_order(a in number(), b in number(), c in number()) {
                let ab = standard_order(&a, &b);
                prop_assert_eq!(ab, standard_order(&b, &a).reverse());
                if ab != Ordering::Greater && standard_order(&b, &c) != Ordering::Greater {
                    prop_assert!(standard_order(&a, &c) != Ordering::Greater);
                }
            }

            #[test]
            fn floats_print_and_read_back(x in any::<f64>()) {
                let s = format_float(x);
                if x.is_finite() {
                    prop_assert!(s.contains('.'), "{}", s);
                    let back: f64 = s.replace("e+", "e").parse().unwrap();
                    prop_assert_eq!(back.to_bits(), x.to_bits(), "{}", s);
                }
            }
        }
    }
}
