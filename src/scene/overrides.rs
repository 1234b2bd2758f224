//! `--set field=value` overrides of a scene's numbers, for sweeps.
//!
//! A field is a dotted path through the scene (`path.pitch`, `head.speed`,
//! `dragon.body_count`); enum variants are passed through, so `path.pitch`
//! reaches the pitch of `Spiral(pitch: …)`. Values are one number, a list
//! `a,b,c`, or a range `start:end:step` (end included).

use super::config::SceneConfig;
use serde_json::Value;

/// One swept field and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    /// Dotted field path.
    pub field: String,
    /// Values to take.
    pub values: Vec<f64>,
}

/// Largest number of values one `--set` may expand to.
pub const MAX_SWEEP_VALUES: usize = 100_000;

/// Parses `field=value`, `field=a,b,c` or `field=start:end:step`.
pub fn parse_set(text: &str) -> Result<Override, String> {
    let (field, spec) = text
        .split_once('=')
        .ok_or_else(|| format!("`{text}`: expected FIELD=VALUE, FIELD=A,B,C or FIELD=START:END:STEP"))?;
    let num = |s: &str| -> Result<f64, String> {
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| format!("`{text}`: `{s}` is not a number"))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!("`{text}`: `{s}` is not finite"))
        }
    };
    let parts: Vec<&str> = spec.split(':').collect();
    let values = match parts.as_slice() {
        [one] => {
            if one.split(',').count() > MAX_SWEEP_VALUES {
                return Err(format!("`{text}`: more than {MAX_SWEEP_VALUES} values"));
            }
            one.split(',').map(num).collect::<Result<Vec<_>, _>>()?
        }
        [a, b, c] => {
            let (start, end, step) = (num(a)?, num(b)?, num(c)?);
            if step <= 0.0 || end < start {
                return Err(format!("`{text}`: a range needs START ≤ END and STEP > 0"));
            }
            // Counted in f64 and checked before the cast, so a huge range
            // neither wraps nor saturates.
            let count = ((end - start) / step + 1e-9).floor() + 1.0;
            if count.is_nan() || count > MAX_SWEEP_VALUES as f64 {
                return Err(format!("`{text}`: {count:.3e} values; at most {MAX_SWEEP_VALUES}"));
            }
            let n = count as usize;
            // Multiply rather than accumulate, so 0.40 + 20·0.01 is 0.60, not 0.6000000001.
            (0..n).map(|k| round_to_step(start + k as f64 * step, step)).collect()
        }
        _ => return Err(format!("`{text}`: expected FIELD=START:END:STEP")),
    };
    if field.trim().is_empty() {
        return Err(format!("`{text}`: the field name is empty"));
    }
    Ok(Override {
        field: field.trim().to_string(),
        values,
    })
}

/// Rounds `x` to 12 significant digits of the step, removing the float noise
/// of `start + k·step`.
fn round_to_step(x: f64, step: f64) -> f64 {
    let scale = 10f64.powi(12 - step.abs().log10().ceil() as i32);
    (x * scale).round() / scale
}

/// Largest value an integer field takes from `--set` (2^53: every whole
/// number up to it is exact in f64; a board count is refused far below).
pub const MAX_SET_INTEGER: f64 = 9_007_199_254_740_992.0;

/// The configuration with each `(field, value)` set; an error is
/// `(field, what is wrong)` when the field does not exist or is not a
/// number.
pub fn apply_overrides(config: &SceneConfig, sets: &[(String, f64)]) -> Result<SceneConfig, (String, String)> {
    let first = || sets.first().map(|s| s.0.clone()).unwrap_or_default();
    let mut v = serde_json::to_value(config).map_err(|e| (first(), e.to_string()))?;
    for (field, value) in sets {
        let fail = |message: String| (field.clone(), message);
        let mut node = &mut v;
        for part in field.split('.') {
            node = descend(node, part).ok_or_else(|| fail(format!("the scene has no field `{part}` there")))?;
        }
        match node {
            // Integer fields (a board count) take integral values only.
            Value::Number(n) if n.is_u64() || n.is_i64() => {
                if value.fract() != 0.0 || *value < 0.0 || *value > MAX_SET_INTEGER {
                    return Err(fail(format!(
                        "the field takes a whole number from 0 to {MAX_SET_INTEGER:e}, got {value:e}"
                    )));
                }
                *node = serde_json::json!(*value as u64);
            }
            Value::Number(_) => *node = serde_json::json!(value),
            other => return Err(fail(format!("the field holds {other}, not a number"))),
        }
    }
    serde_json::from_value(v).map_err(|e| (first(), e.to_string()))
}

/// Checks that no two of `fields` (dotted, as [`apply_overrides`] takes
/// them) reach the same number of `config`: the same name twice, or two
/// names of one field (`path.pitch` and `path.Spiral.pitch`). Otherwise
/// the last would silently win while the sweep reported both. An error is
/// `(field, what is wrong)` for the later one; a field that reaches
/// nothing is left to [`apply_overrides`].
pub fn check_distinct_fields(config: &SceneConfig, fields: &[&str]) -> Result<(), (String, String)> {
    let Ok(v) = serde_json::to_value(config) else {
        return Ok(());
    };
    let mut seen: Vec<(&str, Vec<&str>)> = Vec::with_capacity(fields.len());
    for &field in fields {
        let Some(place) = place_of(&v, field) else {
            continue;
        };
        if let Some((earlier, _)) = seen.iter().find(|(_, p)| *p == place) {
            let why = if *earlier == field {
                "is given twice".to_string()
            } else {
                format!("sets the field `{}`, as --set {earlier} does", place.join("."))
            };
            return Err((
                field.to_string(),
                format!(
                    "{why}; give each field one --set, with all its values in it (a list A,B,C or a range \
                     START:END:STEP)"
                ),
            ));
        }
        seen.push((field, place));
    }
    Ok(())
}

/// The keys `field` takes through `node` to the value it names, enum
/// variants included (`path.pitch` → `path`, `Spiral`, `pitch`), as
/// [`descend`] goes; `None` where it reaches nothing.
fn place_of<'a>(mut node: &'a Value, field: &str) -> Option<Vec<&'a str>> {
    let mut keys = Vec::new();
    for part in field.split('.') {
        loop {
            let obj = node.as_object()?;
            if let Some((k, child)) = obj.get_key_value(part) {
                keys.push(k.as_str());
                node = child;
                break;
            }
            if obj.len() != 1 {
                return None;
            }
            let (k, inner) = obj.iter().next()?;
            keys.push(k.as_str());
            node = inner;
        }
    }
    Some(keys)
}

/// The child `key` of `node`, looking through enum variants ({"Spiral": {..}}).
fn descend<'a>(node: &'a mut Value, key: &str) -> Option<&'a mut Value> {
    let obj = node.as_object_mut()?;
    if obj.contains_key(key) {
        return obj.get_mut(key);
    }
    if obj.len() == 1 {
        let inner = obj.values_mut().next()?;
        return descend(inner, key);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_includes_its_end_without_float_noise() {
        let o = parse_set("path.pitch=0.40:0.60:0.01").unwrap();
        assert_eq!(o.values.len(), 21);
        assert_eq!(o.values[20], 0.6);
        assert_eq!(o.values[3], 0.43);
    }

    #[test]
    fn bad_sets_are_explained() {
        assert!(parse_set("path.pitch").is_err());
        assert!(parse_set("path.pitch=a").is_err());
        assert!(parse_set("path.pitch=1:0:0.1").is_err());
        assert!(parse_set("path.pitch=nan").is_err());
        assert!(parse_set("path.pitch=0:1e300:1e-300").unwrap_err().contains("at most"));
    }

    #[test]
    fn a_field_set_twice_under_any_of_its_names_is_refused() {
        let config = crate::scene::parse_config(
            "Scene(dragon: Standard(), path: Spiral(pitch: 0.55), head: (start: Turn(16.0)), \
             time: (start: 0.0, end: 1.0, step: 1.0), study: Trajectory())",
            "t.ron",
        )
        .unwrap();
        check_distinct_fields(&config, &["path.pitch", "head.speed", "no.such"]).unwrap();
        let (field, why) = check_distinct_fields(&config, &["path.pitch", "head.speed", "path.pitch"]).unwrap_err();
        assert_eq!(field, "path.pitch");
        assert!(why.starts_with("is given twice; give each field one --set"), "{why}");
        let (field, why) = check_distinct_fields(&config, &["path.pitch", "path.Spiral.pitch"]).unwrap_err();
        assert_eq!(field, "path.Spiral.pitch");
        assert!(
            why.starts_with("sets the field `path.Spiral.pitch`, as --set path.pitch does"),
            "{why}"
        );
    }
}
