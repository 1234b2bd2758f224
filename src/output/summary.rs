//! The JSON summary of a run and the human summary table.

use super::{AnalyticCheck, Report, SearchStop, TableContact};
use crate::compare::ErrorSite;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;

/// The summary as JSON: `scene`, `study`, `model`, `report` rows and, for a
/// contact study, `collision_time` (s) and `colliding_boards` (from 1),
/// for a table of free motion (`Trajectory`, `Turnaround`) `first_contact`
/// (`{"t": s, "boards": [from 1, from 1], "at_start": bool}`, `null` when
/// none touch, or `{"t": null, "searched_to": s, "intervals": n, "stopped":
/// "work_limit" | "stalled"}` when the search stopped before the span's end),
/// then the study's figures and the engine's, by their names, and for an
/// engine run that samples a trajectory `analytic_check` (its samples
/// against the analytic model's: `max_position_error`,
/// `max_speed_error` and where they occurred, as `compare` names them).
pub fn summary_json(report: &Report) -> Value {
    let mut m = Map::new();
    m.insert("scene".into(), json!(report.scene));
    m.insert("name".into(), json!(report.name));
    m.insert("study".into(), json!(report.study));
    m.insert("model".into(), json!(report.model));
    m.insert("samples".into(), json!(report.states.len()));
    m.insert("handles".into(), json!(report.dragon.handle_count()));
    m.insert("report".into(), json!(report.rows));
    if report.study == "first_contact" {
        match &report.contact {
            Some(c) => {
                m.insert("collision_time".into(), json!(c.time));
                m.insert("colliding_boards".into(), json!([c.boards.0 + 1, c.boards.1 + 1]));
            }
            None => {
                m.insert("collision_time".into(), Value::Null);
                m.insert("colliding_boards".into(), Value::Null);
            }
        }
    }
    match report.table_contact {
        TableContact::NotSearched => {}
        TableContact::Clear => {
            m.insert("first_contact".into(), Value::Null);
        }
        TableContact::Found { time, boards, at_start } => {
            m.insert(
                "first_contact".into(),
                json!({"t": time, "boards": [boards.0 + 1, boards.1 + 1], "at_start": at_start}),
            );
        }
        TableContact::Unsettled {
            searched_to,
            intervals,
            reason,
        } => {
            m.insert(
                "first_contact".into(),
                json!({"t": null, "searched_to": searched_to, "intervals": intervals, "stopped": reason.as_str()}),
            );
        }
    }
    m.extend(figures(report));
    if let Some(check) = &report.analytic_check {
        m.insert("analytic_check".into(), json!(check));
    }
    if let Some(loads) = super::loads_summary(report) {
        m.insert("loads".into(), loads);
    }
    let mut v = Value::Object(m);
    unsigned_zeros(&mut v);
    v
}

/// `value` as JSON with every signed zero written `0.0`: serde_json
/// writes `-0.0` for a negative zero (a `time.start` of `-0.0`, a product
/// of a zero and a negative number), which is 0 and reads as a bug.
pub fn json_value<T: serde::Serialize>(value: &T) -> Value {
    let mut v = serde_json::to_value(value).expect("summaries hold only numbers, strings and lists");
    unsigned_zeros(&mut v);
    v
}

/// Replaces every `-0.0` in `v` by `0.0`; no other number changes.
fn unsigned_zeros(v: &mut Value) {
    match v {
        Value::Number(n) if n.as_f64().is_some_and(|x| x == 0.0 && x.is_sign_negative()) => {
            *v = Value::from(0.0);
        }
        Value::Array(a) => a.iter_mut().for_each(unsigned_zeros),
        Value::Object(o) => o.values_mut().for_each(unsigned_zeros),
        _ => {}
    }
}

/// The study's figures and the engine's, as `summary.json`'s top-level keys.
fn figures(report: &Report) -> Map<String, Value> {
    let mut m = Map::new();
    for value in [json!(report.figures), json!(report.engine)] {
        if let Value::Object(o) = value {
            m.extend(o);
        }
    }
    if let Some(p) = &report.head_profile {
        m.insert("head_profile".into(), json!(p));
    }
    m
}

/// The warning for a table in which boards pass through each other, or
/// `None` when none do (or the study has no such table): one line naming
/// `file`, the time and the boards (from 1), for stderr.
pub fn table_contact_warning(report: &Report, file: &str) -> Option<String> {
    let (time, boards, at_start) = match report.table_contact {
        TableContact::NotSearched | TableContact::Clear => return None,
        TableContact::Found { time, boards, at_start } => (time, boards, at_start),
        TableContact::Unsettled {
            searched_to,
            intervals,
            reason,
        } => {
            let why = match reason {
                SearchStop::WorkLimit => format!("took the {intervals} certified intervals its work limit allows"),
                SearchStop::Stalled => format!(
                    "could not certify the motion past it ({intervals} intervals; a chord near tangency or a \
                     handle that jumps)"
                ),
            };
            return Some(format!(
                "warning: {file}: the search for touching boards stopped at t = {searched_to:.9} s: it {why}; \
                 no boards touch before it, but the {} table after it is not checked (summary.json: first_contact)",
                report.model
            ));
        }
    };
    let when = if at_start {
        format!("already overlap at the start, t = {time:.9} s")
    } else {
        format!("touch at t = {time:.9} s")
    };
    Some(format!(
        "warning: {file}: boards {} and {} {when} and pass through each other after it: the {} table from then \
         on is not physically possible (summary.json: first_contact)",
        boards.0 + 1,
        boards.1 + 1,
        report.model
    ))
}

/// The warning for an engine table off the analytic model: one line naming
/// `file`, each figure past its threshold, the time and the handle where it
/// occurred; `None` when both are within them (or nothing was checked),
/// for stderr.
pub fn analytic_check_warning(report: &Report, file: &str) -> Option<String> {
    let c = report.analytic_check.as_ref()?;
    let at = |site: Option<ErrorSite>| {
        site.map_or(String::new(), |w| {
            format!(
                " at t = {} s, handle {} ({})",
                short_time(w.t),
                w.handle,
                report.dragon.handle_name_en(w.handle)
            )
        })
    };
    let mut off = Vec::new();
    if let (true, Some(e)) = (c.position_off(), c.max_position_error) {
        off.push(format!(
            "{e:.3e} m in position{} (threshold {} m)",
            at(c.max_position_error_at),
            c.position_threshold
        ));
    }
    if let (true, Some(e)) = (c.speed_off(), c.max_speed_error) {
        off.push(format!(
            "{e:.3e} m/s in speed{} (threshold {} m/s)",
            at(c.max_speed_error_at),
            c.speed_threshold
        ));
    }
    (!off.is_empty()).then(|| {
        format!(
            "warning: {file}: the {} table is off the analytic model by {} over its {} samples: its positions and \
             speeds are not the motion the scene sets (summary.json: analytic_check; `compare` writes every \
             sample's errors)",
            report.model,
            off.join(" and by "),
            c.samples
        )
    })
}

/// A sample time (s) to 1e-9 s without trailing zeros: `6`, `12.9` (a
/// time on a 0.1 s grid is `12.900000000000006` in full).
fn short_time(t: f64) -> String {
    let s = format!("{t:.9}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// The analytic check as one line of the human summary.
fn analytic_check_line(c: &AnalyticCheck) -> String {
    let site = |w: Option<ErrorSite>| {
        w.map_or(String::new(), |w| {
            format!(" (t = {} s, handle {})", short_time(w.t), w.handle)
        })
    };
    match (c.max_position_error, c.max_speed_error, &c.reason) {
        (Some(p), Some(v), _) => format!(
            "  against the analytic model over {} samples: max position error {p:.3e} m{}, max speed error {v:.3e} \
             m/s{}\n",
            c.samples,
            site(c.max_position_error_at),
            site(c.max_speed_error_at)
        ),
        (_, _, reason) => format!(
            "  against the analytic model: not checked: {}\n",
            reason.as_deref().unwrap_or("nothing compared")
        ),
    }
}

/// `value` as a `summary.json` file: pretty JSON, keys in alphabetical
/// order at every level, no `-0.0` ([`json_value`]), and a final newline.
pub fn json_file<T: serde::Serialize>(value: &T) -> Vec<u8> {
    // Through a `Value`, whose maps keep their keys sorted.
    let value = json_value(value);
    let mut json = serde_json::to_vec_pretty(&value).expect("a JSON value always serialises");
    json.push(b'\n');
    json
}

/// A plain-text summary for people (written to stderr by the CLI).
pub fn human_summary(report: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} [{}; {} model; {} samples × {} handles]",
        report.scene,
        report.study,
        report.model,
        report.states.len(),
        report.dragon.handle_count()
    );
    if let Some(c) = &report.contact {
        let _ = writeln!(
            s,
            "  first contact at t = {:.9} s between boards {} and {}",
            c.time,
            c.boards.0 + 1,
            c.boards.1 + 1
        );
    } else if report.study == "first_contact" {
        let _ = writeln!(s, "  no contact within the time span");
    }
    if let Some(c) = &report.analytic_check {
        s.push_str(&analytic_check_line(c));
    }
    for (k, v) in &figures(report) {
        let text = v.to_string();
        if text.len() > 240 {
            let _ = writeln!(s, "  {k} = (see summary.json)");
        } else {
            let _ = writeln!(s, "  {k} = {text}");
        }
    }
    if let Some(text) = super::loads_text(report) {
        s.push_str(&text);
    }
    if !report.rows.is_empty() {
        let _ = writeln!(
            s,
            "  {:>10} {:<14} {:>13} {:>13} {:>11}",
            "t (s)", "handle", "x (m)", "y (m)", "speed (m/s)"
        );
        for r in &report.rows {
            let _ = writeln!(
                s,
                "  {:>10.6} {:<14} {:>13.6} {:>13.6} {:>11.6}",
                r.t, r.name, r.x, r.y, r.speed
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compare::ErrorSite;
    use crate::output::plot::test_support::straight_report;
    use crate::output::AnalyticCheck;

    fn site(t: f64, handle: usize, error: f64) -> Option<ErrorSite> {
        Some(ErrorSite {
            t,
            handle,
            error,
            s: 0.0,
            curvature: 0.0,
            curvature_jump_nearby: 0.0,
        })
    }

    fn checked(position: f64, speed: f64) -> AnalyticCheck {
        AnalyticCheck {
            samples: 3,
            max_position_error: Some(position),
            rms_position_error: Some(position / 2.0),
            max_speed_error: Some(speed),
            max_position_error_at: site(12.900000000000006, 5, position),
            max_speed_error_at: site(1.0, 0, speed),
            position_threshold: 2e-2,
            speed_threshold: 0.3,
            reason: None,
        }
    }

    /// A model that could not run the samples: `null` figures with the
    /// reason, no warning, and the reason in the human summary.
    #[test]
    fn an_unchecked_table_says_why_and_does_not_warn() {
        let mut report = straight_report(6, 3);
        report.model = "engine";
        report.analytic_check = Some(AnalyticCheck {
            position_threshold: 2e-2,
            speed_threshold: 0.3,
            reason: Some("the analytic model cannot run the engine's samples: boom".into()),
            ..AnalyticCheck::default()
        });
        let json = summary_json(&report);
        let c = &json["analytic_check"];
        assert!(
            c["max_position_error"].is_null() && c["max_speed_error"].is_null(),
            "{c}"
        );
        assert_eq!(c["reason"], "the analytic model cannot run the engine's samples: boom");
        assert_eq!(analytic_check_warning(&report, "x.ron"), None);
        assert!(human_summary(&report).contains("not checked: the analytic model cannot run"));
    }

    /// Within both thresholds (equal counts as within): no warning; past
    /// one, one line with that figure only; past both, both.
    #[test]
    fn the_warning_names_each_figure_past_its_threshold() {
        let mut report = straight_report(6, 3);
        report.model = "engine";
        report.analytic_check = Some(checked(2e-2, 0.3));
        assert_eq!(analytic_check_warning(&report, "x.ron"), None);
        report.analytic_check = Some(checked(2.5e-2, 0.1));
        let w = analytic_check_warning(&report, "x.ron").unwrap();
        assert!(
            w.starts_with("warning: x.ron: the engine table is off the analytic model by 2.500e-2 m in position at t = 12.9 s, handle 5 (tail) (threshold 0.02 m) over its 3 samples"),
            "{w}"
        );
        assert!(!w.contains("in speed"), "{w}");
        report.analytic_check = Some(checked(1e-3, 0.5));
        let w = analytic_check_warning(&report, "x.ron").unwrap();
        assert!(
            w.contains("by 5.000e-1 m/s in speed at t = 1 s, handle 0 (head) (threshold 0.3 m/s)"),
            "{w}"
        );
        assert!(!w.contains("in position"), "{w}");
        report.analytic_check = Some(checked(1.0, f64::NAN));
        let w = analytic_check_warning(&report, "x.ron").unwrap();
        assert!(
            w.contains("in position") && w.contains(" and by NaN m/s in speed"),
            "{w}"
        );
        assert!(!w.contains('\n'), "one line: {w}");
    }

    #[test]
    fn a_negative_zero_is_written_as_zero_and_nothing_else_changes() {
        let v = json!({"t": -0.0, "rows": [{"x": -0.0, "y": -1e-300, "n": 0}], "z": 0.0, "i": -3});
        let text = String::from_utf8(json_file(&v)).unwrap();
        assert!(!text.contains("-0.0"), "{text}");
        let back: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(back["t"].as_f64().map(f64::is_sign_positive), Some(true));
        assert_eq!(back["rows"][0]["y"], json!(-1e-300));
        assert_eq!(back["rows"][0]["n"], json!(0));
        assert_eq!(back["i"], json!(-3));
    }
}
