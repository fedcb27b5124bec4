//! Range and finiteness checks of every number in a scenario or layout file, before a world
//! is built (issue 20: a zero speed hung the sim, a 1e30 radius panicked inside parry3d, a NaN
//! position hid a violation).
//!
//! The file is read a second time as a spanned TOML tree, so each number keeps its place:
//! a bad one is reported as `file:line:column: field `params.max_speed_v`: ...` and the CLI
//! exits 2. Every float must be finite (`nan` and `inf` are refused everywhere); the fields
//! below also have a range, chosen wide enough for any city mission and narrow enough that
//! the physics and the command time-outs stay bounded. A field is known by its own key
//! (`pos`, `size`, ...) wherever it appears (`[[buildings]]`, `[[add.buildings]]`, `[[set]]`),
//! and a `[params]` entry by its parameter name.

use std::path::Path;

use toml::de::{DeTable, DeValue};

use crate::error::SimError;
use crate::scenario::input_error;

/// The largest coordinate, in metres from the origin (the bundled city is 400 m across).
pub const MAX_COORD_M: f64 = 10_000.0;

/// An allowed range: `lo` (exclusive when `open`) up to `hi` (inclusive).
#[derive(Clone, Copy, Debug)]
struct Range {
    lo: f64,
    open: bool,
    hi: f64,
    unit: &'static str,
}

const fn closed(lo: f64, hi: f64, unit: &'static str) -> Range {
    Range {
        lo,
        open: false,
        hi,
        unit,
    }
}

const fn positive(hi: f64, unit: &'static str) -> Range {
    Range {
        lo: 0.0,
        open: true,
        hi,
        unit,
    }
}

impl Range {
    fn contains(&self, v: f64) -> bool {
        (if self.open { v > self.lo } else { v >= self.lo }) && v <= self.hi
    }

    fn describe(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        if self.open {
            format!("greater than {} and at most {}{unit}", self.lo, self.hi)
        } else {
            format!("between {} and {}{unit}", self.lo, self.hi)
        }
    }
}

/// The range of a `[params]` entry (see `scenario::Params` for what each means).
fn param_range(name: &str) -> Option<Range> {
    Some(match name {
        "max_speed_h" => closed(0.5, 50.0, "m/s"),
        "max_speed_v" => closed(0.5, 20.0, "m/s"),
        "max_accel_h" | "max_accel_v" => closed(0.5, 50.0, "m/s²"),
        "max_thrust_ratio" => positive(20.0, "times the weight"),
        "drone_radius_m" => closed(0.05, 5.0, "m"),
        "drone_mass_kg" => closed(0.05, 100.0, "kg"),
        "segment_margin_m" => closed(0.0, 20.0, "m"),
        "segment_max_m" => closed(1.0, MAX_COORD_M, "m"),
        "near_radius_m" => closed(0.1, 1_000.0, "m"),
        "at_radius_m" => closed(0.05, 50.0, "m"),
        "person_radius_m" => closed(0.0, 1_000.0, "m"),
        "photo_threshold" => closed(0.0, 100.0, ""),
        "camera_fov_deg" => closed(1.0, 179.0, "degrees"),
        "photo_noise" => closed(0.0, 100.0, "points"),
        "camera_range_m" => closed(1.0, MAX_COORD_M, "m"),
        "sensor_range_m" => closed(1.0, MAX_COORD_M, "m"),
        "sensor_hfov_deg" => closed(1.0, 360.0, "degrees"),
        "sensor_vfov_deg" => closed(1.0, 180.0, "degrees"),
        "sensor_pitch_deg" => closed(-90.0, 90.0, "degrees"),
        "sensor_noise_m" => closed(0.0, 100.0, "m"),
        "belief_max_age_s" => closed(0.0, 100_000.0, "s"),
        "spray_reach_m" | "spray_max_height_m" | "pickup_reach_m" | "pickup_max_height_m" => {
            closed(0.0, 100.0, "m")
        }
        "cruise_alt_m" => closed(1.0, 1_000.0, "m"),
        "delivery_tolerance_m" => closed(0.01, 1_000.0, "m"),
        "touchdown_max_speed" => closed(0.1, 100.0, "m/s"),
        _ => return None,
    })
}

/// The range of a field outside `[params]`, by its key.
fn field_range(key: &str) -> Option<Range> {
    Some(match key {
        "pos" | "center" | "from" | "to" | "min" | "max" | "path" => {
            closed(-MAX_COORD_M, MAX_COORD_M, "m")
        }
        "size" => positive(2.0 * MAX_COORD_M, "m"),
        "height" | "width" | "radius" => positive(2_000.0, "m"),
        "ceiling_m" => positive(MAX_COORD_M, "m"),
        "mass_kg" => positive(1e6, "kg"),
        "speed_mps" => closed(0.0, 100.0, "m/s"),
        "start_s" => closed(0.0, 86_400.0, "s"),
        "yaw_deg" | "facing_deg" => closed(-360.0, 360.0, "degrees"),
        "max_sim_s" => positive(86_400.0, "s"),
        "max_decisions" => closed(1.0, 100_000.0, ""),
        _ => return None,
    })
}

/// Checks every number of `src` (already parsed successfully as a mission or layout file).
///
/// # Errors
/// [`SimError::Input`] at the first number that is not finite or out of its field's range.
pub fn numbers(path: &Path, src: &str) -> Result<(), SimError> {
    // The file parsed once already; a failure here is reported like any TOML error.
    let doc = DeTable::parse(src).map_err(|e| {
        input_error(
            path,
            src,
            e.span().unwrap_or(0..0),
            "(top level)".into(),
            e.message().to_string(),
        )
    })?;
    let mut keys = Vec::new();
    walk_table(doc.get_ref(), &mut keys, &mut |keys, span, text, value| {
        let field = keys.join(".");
        if !value.is_finite() {
            return Err(input_error(
                path,
                src,
                span,
                field,
                format!("must be a finite number, found {text}"),
            ));
        }
        let last = keys.last().map_or("", String::as_str);
        let range = if keys.len() == 2 && keys[0] == "params" {
            param_range(last)
        } else {
            field_range(last)
        };
        match range {
            Some(r) if !r.contains(value) => Err(input_error(
                path,
                src,
                span,
                field,
                format!("must be {}, found {text}", r.describe()),
            )),
            _ => Ok(()),
        }
    })
}

type Check<'c> =
    dyn FnMut(&[String], std::ops::Range<usize>, &str, f64) -> Result<(), SimError> + 'c;

fn walk_table(
    t: &DeTable<'_>,
    keys: &mut Vec<String>,
    check: &mut Check<'_>,
) -> Result<(), SimError> {
    for (k, v) in t {
        keys.push(k.get_ref().to_string());
        walk_value(v.get_ref(), v.span(), keys, check)?;
        keys.pop();
    }
    Ok(())
}

fn walk_value(
    v: &DeValue<'_>,
    span: std::ops::Range<usize>,
    keys: &mut Vec<String>,
    check: &mut Check<'_>,
) -> Result<(), SimError> {
    match v {
        DeValue::Float(f) => {
            let text = f.as_str();
            let value = text.replace('_', "").parse::<f64>().unwrap_or(f64::NAN);
            check(keys, span, text, value)
        }
        DeValue::Integer(i) => {
            let digits = i.as_str().replace('_', "");
            let value = i64::from_str_radix(&digits, i.radix())
                .map(|n| n as f64)
                .or_else(|_| u64::from_str_radix(&digits, i.radix()).map(|n| n as f64))
                .unwrap_or(f64::INFINITY);
            check(keys, span, &i.to_string(), value)
        }
        DeValue::Array(a) => {
            for item in a {
                walk_value(item.get_ref(), item.span(), keys, check)?;
            }
            Ok(())
        }
        DeValue::Table(t) => walk_table(t, keys, check),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(src: &str) -> Result<(), String> {
        numbers(Path::new("m.toml"), src).map_err(|e| e.to_string())
    }

    #[test]
    fn nan_and_inf_are_refused_with_their_place() {
        assert_eq!(
            check("[params]\nmax_speed_h = nan\n").unwrap_err(),
            "m.toml:2:15: field `params.max_speed_h`: must be a finite number, found nan"
        );
        let e = check("[[packages]]\nid = \"p\"\npos = [1.0, -inf]\n").unwrap_err();
        assert!(
            e.starts_with("m.toml:3:13: field `packages.pos`: must be a finite"),
            "{e}"
        );
    }

    #[test]
    fn ranges_follow_the_field() {
        assert!(check("[params]\nmax_speed_v = 3.0\ndrone_radius_m = 0.4\n").is_ok());
        let e = check("[params]\nmax_speed_v = 0\n").unwrap_err();
        assert!(
            e.contains("`params.max_speed_v`: must be between 0.5 and 20 m/s, found 0"),
            "{e}"
        );
        let e = check("[[add.buildings]]\nheight = -2.0\n").unwrap_err();
        assert!(
            e.contains("`add.buildings.height`: must be greater than 0"),
            "{e}"
        );
        let e = check("[[set]]\nid = \"car1\"\nspeed_mps = -1.0\n").unwrap_err();
        assert!(e.contains("m.toml:3:13: field `set.speed_mps`"), "{e}");
        // Unknown keys are left to serde; ids and seeds are not ranged.
        assert!(check("seed = 18446744073709551615\n").is_ok());
    }
}
