//! Ranged fields (issue 17): a field of a mission or layout file may give a range or a
//! choice instead of a value, always next to its stated value:
//!
//! ```toml
//! speed_mps = { value = 1.2, range = [1.0, 1.5] }        # a number
//! count = { value = 1, range = [1, 3] }                  # how many copies of an entity
//! pos = { value = [70.0, 60.0], x = [60.0, 80.0], y = [50.0, 70.0] }  # a point, per axis
//! kind = { value = "car", one_of = ["car", "truck"] }    # any field: one of a list
//! ```
//!
//! The plain form (`speed_mps = 1.2`) is a field without a range. [`Ranged::stated`] is the
//! value the file states (the world of `Scenario::draw(None)`); [`Ranged::draw`] picks one
//! from the range or list, deterministically from the generator it is given. The checks run
//! while the file is parsed, so a bad range is reported at its line and column like any
//! other error: the bounds must be finite with `lo <= hi`, and the stated value must lie
//! inside the range (or be one of the list).

use std::fmt::Debug;
use std::ops::{Deref, Range};

use serde::de::{self, DeserializeOwned, IntoDeserializer as _};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use toml::Spanned;

use crate::rng::Rng;

/// A value the file gives, with what it may be drawn from instead.
#[derive(Clone, Debug, PartialEq)]
pub struct Ranged<T> {
    /// The value in use: the stated one, or the one drawn.
    pub value: T,
    /// The stated value.
    pub stated: T,
    /// What it may be drawn from (`None`: a plain value).
    pub choice: Option<Choice<T>>,
    /// Where the field is in its file (bytes).
    pub span: Range<usize>,
}

/// What a ranged field is drawn from.
#[derive(Clone, Debug, PartialEq)]
pub enum Choice<T> {
    /// Uniformly between two bounds (per axis for points), inclusive.
    Between(T, T),
    /// One of a list, each equally likely.
    OneOf(Vec<T>),
}

impl<T> Deref for Ranged<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.value
    }
}

impl<T: Clone> Ranged<T> {
    /// A plain value (no range) at no place in a file.
    pub fn plain(value: T) -> Self {
        Self {
            stated: value.clone(),
            value,
            choice: None,
            span: 0..0,
        }
    }

    /// The value in use.
    pub fn get_ref(&self) -> &T {
        &self.value
    }

    /// Where the field is in its file.
    pub fn span(&self) -> Range<usize> {
        self.span.clone()
    }

    /// Whether the field has a range or a list.
    pub fn is_ranged(&self) -> bool {
        self.choice.is_some()
    }
}

impl<T: Drawable> Ranged<T> {
    /// Sets the value in use: the stated one (`rng` `None`) or one drawn from the range.
    pub fn draw(&mut self, rng: Option<&mut Rng>) {
        self.value = match (&self.choice, rng) {
            (Some(Choice::Between(lo, hi)), Some(rng)) => T::between(lo, hi, rng),
            (Some(Choice::OneOf(list)), Some(rng)) if !list.is_empty() => {
                let i = ((rng.unit() * list.len() as f64) as usize).min(list.len() - 1);
                list[i].clone()
            }
            _ => self.stated.clone(),
        };
    }
}

impl<T: Serialize> Serialize for Ranged<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.value.serialize(s)
    }
}

/// A type a ranged field can hold.
pub trait Drawable: Clone + Debug + PartialEq + DeserializeOwned {
    /// Uniformly between `lo` and `hi` (per axis), inclusive.
    fn between(lo: &Self, hi: &Self, rng: &mut Rng) -> Self;

    /// The bounds of a `range`/`x`/`y`/`z` table around the stated `value`.
    ///
    /// # Errors
    /// A message for a range this type cannot have or bounds that are not ordered.
    fn bounds(value: &Self, t: &Table<Self>) -> Result<(Self, Self), String>;

    /// Whether `v` lies between `lo` and `hi`.
    fn inside(v: &Self, lo: &Self, hi: &Self) -> bool;
}

/// A pair of bounds `[lo, hi]`.
type Pair = [f64; 2];

fn check_pair(name: &str, [lo, hi]: Pair) -> Result<Pair, String> {
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(format!("`{name}` bounds must be finite numbers"));
    }
    if lo > hi {
        return Err(format!(
            "`{name}` = [{lo}, {hi}]: the lower bound is above the upper one"
        ));
    }
    Ok([lo, hi])
}

/// The `range` of a number or count (`what`), checked.
fn scalar_range<T>(t: &Table<T>, what: &str) -> Result<Pair, String> {
    if t.x.is_some() || t.y.is_some() || t.z.is_some() {
        return Err(format!(
            "`x`, `y` and `z` are for points; give {what}'s bounds as `range = [lo, hi]`"
        ));
    }
    check_pair(
        "range",
        t.range
            .ok_or("give `range = [lo, hi]` or `one_of = [...]`")?,
    )
}

fn uniform(lo: f64, hi: f64, rng: &mut Rng) -> f64 {
    if lo == hi {
        lo
    } else {
        lo + (hi - lo) * rng.unit()
    }
}

impl Drawable for f64 {
    fn between(lo: &Self, hi: &Self, rng: &mut Rng) -> Self {
        uniform(*lo, *hi, rng)
    }

    fn bounds(_: &Self, t: &Table<Self>) -> Result<(Self, Self), String> {
        let [lo, hi] = scalar_range(t, "a number")?;
        Ok((lo, hi))
    }

    fn inside(v: &Self, lo: &Self, hi: &Self) -> bool {
        lo <= v && v <= hi
    }
}

impl Drawable for u32 {
    fn between(lo: &Self, hi: &Self, rng: &mut Rng) -> Self {
        let n = u64::from(hi - lo) + 1;
        lo + (rng.next_u64() % n) as u32
    }

    fn bounds(_: &Self, t: &Table<Self>) -> Result<(Self, Self), String> {
        let [lo, hi] = scalar_range(t, "a count")?;
        let whole = |v: f64| v >= 0.0 && v.fract() == 0.0 && v <= f64::from(u32::MAX);
        if !(whole(lo) && whole(hi)) {
            return Err(format!(
                "`range` = [{lo}, {hi}]: a count's bounds must be whole numbers, 0 or more"
            ));
        }
        Ok((lo as u32, hi as u32))
    }

    fn inside(v: &Self, lo: &Self, hi: &Self) -> bool {
        lo <= v && v <= hi
    }
}

impl Drawable for String {
    fn between(lo: &Self, _: &Self, _: &mut Rng) -> Self {
        lo.clone()
    }

    fn bounds(_: &Self, _: &Table<Self>) -> Result<(Self, Self), String> {
        Err("a name has no range; give `one_of = [...]`".into())
    }

    fn inside(v: &Self, lo: &Self, hi: &Self) -> bool {
        v == lo && v == hi
    }
}

/// Per-axis bounds of a point from `x`, `y`, `z` (an axis not given keeps its stated value).
fn axis_bounds(value: &[f64], t: &Table<impl Sized>) -> Result<(Vec<f64>, Vec<f64>), String> {
    if t.range.is_some() {
        return Err(
            "a point's range is given per axis: `x = [lo, hi]`, `y = [lo, hi]`, `z = [lo, hi]`"
                .into(),
        );
    }
    let axes = [("x", t.x), ("y", t.y), ("z", t.z)];
    if axes.iter().all(|(_, a)| a.is_none()) {
        return Err("give at least one of `x`, `y`, `z` as [lo, hi], or `one_of = [...]`".into());
    }
    let mut lo = value.to_vec();
    let mut hi = value.to_vec();
    for (i, (name, a)) in axes.into_iter().enumerate() {
        if let Some(a) = a {
            if i >= value.len() {
                return Err(format!(
                    "`{name}` is given but the point has {} coordinates",
                    value.len()
                ));
            }
            let [l, h] = check_pair(name, a)?;
            lo[i] = l;
            hi[i] = h;
        }
    }
    Ok((lo, hi))
}

fn inside_axes(v: &[f64], lo: &[f64], hi: &[f64]) -> bool {
    v.len() == lo.len()
        && v.len() == hi.len()
        && v.iter()
            .zip(lo.iter().zip(hi))
            .all(|(v, (l, h))| l <= v && v <= h)
}

macro_rules! point {
    ($n:literal) => {
        impl Drawable for [f64; $n] {
            fn between(lo: &Self, hi: &Self, rng: &mut Rng) -> Self {
                std::array::from_fn(|i| uniform(lo[i], hi[i], rng))
            }

            fn bounds(value: &Self, t: &Table<Self>) -> Result<(Self, Self), String> {
                let (lo, hi) = axis_bounds(value, t)?;
                Ok((
                    std::array::from_fn(|i| lo[i]),
                    std::array::from_fn(|i| hi[i]),
                ))
            }

            fn inside(v: &Self, lo: &Self, hi: &Self) -> bool {
                inside_axes(v, lo, hi)
            }
        }
    };
}
point!(2);
point!(3);

impl Drawable for Vec<f64> {
    fn between(lo: &Self, hi: &Self, rng: &mut Rng) -> Self {
        lo.iter()
            .zip(hi)
            .map(|(l, h)| uniform(*l, *h, rng))
            .collect()
    }

    fn bounds(value: &Self, t: &Table<Self>) -> Result<(Self, Self), String> {
        axis_bounds(value, t)
    }

    fn inside(v: &Self, lo: &Self, hi: &Self) -> bool {
        inside_axes(v, lo, hi)
    }
}

/// The table form of a ranged field.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table<T> {
    /// The stated value.
    value: T,
    /// Bounds of a number or a count.
    range: Option<Pair>,
    /// Bounds of a point's x.
    x: Option<Pair>,
    /// Bounds of a point's y.
    y: Option<Pair>,
    /// Bounds of a point's z.
    z: Option<Pair>,
    /// A list to pick from.
    one_of: Option<Vec<T>>,
}

/// Either form, before the checks.
struct Form<T>(T, Option<Choice<T>>);

impl<'de, T: Drawable> Deserialize<'de> for Form<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(std::marker::PhantomData<T>);
        macro_rules! plain {
            ($($f:ident: $t:ty),*) => {$(
                fn $f<E: de::Error>(self, v: $t) -> Result<Form<T>, E> {
                    T::deserialize(v.into_deserializer()).map(|v| Form(v, None))
                }
            )*};
        }
        impl<'de, T: Drawable> de::Visitor<'de> for V<T> {
            type Value = Form<T>;

            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a value, or a table { value = ..., range/x/y/z/one_of = ... }")
            }

            plain!(visit_i64: i64, visit_u64: u64, visit_f64: f64, visit_bool: bool);

            fn visit_str<E: de::Error>(self, v: &str) -> Result<Form<T>, E> {
                T::deserialize(v.into_deserializer()).map(|v| Form(v, None))
            }

            fn visit_seq<A: de::SeqAccess<'de>>(self, seq: A) -> Result<Form<T>, A::Error> {
                T::deserialize(de::value::SeqAccessDeserializer::new(seq)).map(|v| Form(v, None))
            }

            fn visit_map<A: de::MapAccess<'de>>(self, map: A) -> Result<Form<T>, A::Error> {
                let t = Table::<T>::deserialize(de::value::MapAccessDeserializer::new(map))?;
                let choice = match (
                    &t.one_of,
                    t.range.is_some() || t.x.is_some() || t.y.is_some() || t.z.is_some(),
                ) {
                    (Some(_), true) => {
                        return Err(de::Error::custom(
                            "give either `one_of` or bounds (`range`, `x`, `y`, `z`), not both",
                        ));
                    }
                    (Some(list), false) => {
                        if list.is_empty() {
                            return Err(de::Error::custom("`one_of` must not be empty"));
                        }
                        if !list.contains(&t.value) {
                            return Err(de::Error::custom(format!(
                                "the stated value {:?} is not one of `one_of` {:?}",
                                t.value, list
                            )));
                        }
                        Choice::OneOf(list.clone())
                    }
                    (None, _) => {
                        let (lo, hi) = T::bounds(&t.value, &t).map_err(de::Error::custom)?;
                        if !T::inside(&t.value, &lo, &hi) {
                            return Err(de::Error::custom(format!(
                                "the stated value {:?} is outside the range {:?} to {:?}",
                                t.value, lo, hi
                            )));
                        }
                        Choice::Between(lo, hi)
                    }
                };
                Ok(Form(t.value, Some(choice)))
            }
        }
        d.deserialize_any(V(std::marker::PhantomData))
    }
}

impl<'de, T: Drawable> Deserialize<'de> for Ranged<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = Spanned::<Form<T>>::deserialize(d)?;
        let span = s.span();
        let Form(value, choice) = s.into_inner();
        Ok(Self {
            stated: value.clone(),
            value,
            choice,
            span,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct T {
        a: Ranged<f64>,
        p: Option<Ranged<[f64; 2]>>,
        n: Option<Ranged<u32>>,
        k: Option<Ranged<String>>,
    }

    fn parse(src: &str) -> Result<T, String> {
        toml::from_str::<T>(src).map_err(|e| e.message().to_string())
    }

    #[test]
    fn plain_and_table_forms() {
        let t = parse("a = 2\np = [1.0, 2.0]\n").unwrap();
        assert_eq!(*t.a, 2.0);
        assert!(!t.a.is_ranged());
        assert_eq!(*t.p.unwrap(), [1.0, 2.0]);
        let t = parse(
            "a = { value = 2.0, range = [1, 3] }\np = { value = [1, 2], y = [0, 5] }\nn = { value = 1, range = [1, 3] }\nk = { value = \"car\", one_of = [\"car\", \"truck\"] }\n",
        )
        .unwrap();
        assert_eq!(t.a.choice, Some(Choice::Between(1.0, 3.0)));
        assert_eq!(
            t.p.unwrap().choice,
            Some(Choice::Between([1.0, 0.0], [1.0, 5.0]))
        );
        let mut n = t.n.unwrap();
        let mut rng = Rng::new(3);
        let drawn: Vec<u32> = (0..50)
            .map(|_| {
                n.draw(Some(&mut rng));
                n.value
            })
            .collect();
        assert!(drawn.iter().all(|v| (1..=3).contains(v)));
        assert!(drawn.contains(&1) && drawn.contains(&3));
        n.draw(None);
        assert_eq!(n.value, 1);
        assert_eq!(
            t.k.unwrap().choice,
            Some(Choice::OneOf(vec!["car".into(), "truck".into()]))
        );
    }

    #[test]
    fn bad_ranges_are_refused() {
        for (src, msg) in [
            ("a = { value = 5.0, range = [1, 3] }", "outside the range"),
            (
                "a = { value = 2.0, range = [3, 1] }",
                "lower bound is above",
            ),
            ("a = { value = 2.0, range = [1, nan] }", "finite"),
            ("a = { range = [1, 3] }", "value"),
            (
                "a = { value = 2.0, rnage = [1, 3] }",
                "unknown field `rnage`",
            ),
            ("a = { value = 2.0 }", "give `range"),
            ("a = { value = 2.0, x = [1, 3] }", "for points"),
            ("a = 1\np = { value = [1, 2], range = [0, 3] }", "per axis"),
            ("a = 1\np = { value = [1, 2], z = [0, 3] }", "2 coordinates"),
            (
                "a = 1\nn = { value = 1, range = [0.5, 3] }",
                "whole numbers",
            ),
            (
                "a = 1\nk = { value = \"bus\", one_of = [\"car\"] }",
                "not one of",
            ),
            (
                "a = { value = 2.0, one_of = [2.0], range = [1, 3] }",
                "not both",
            ),
        ] {
            let e = parse(src).err().unwrap_or_default();
            assert!(e.contains(msg), "{src}: {e}");
        }
    }
}
