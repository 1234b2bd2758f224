//! Caps on what a scene may ask to be reported: report handles each at
//! most once, report times × handles within the table's cells, and a
//! trajectory workbook's cells. Before them, 1,000,000 report handles took
//! 3.9 GB, 200,000 report times 3.0 GB, and a 597-body workbook of 16,383
//! samples 6 GB, all accepted. The caps' arithmetic is redone here from the
//! published constants, not taken from the crate's messages.

use benchdragon::scene::{parse_scene, MAX_TABLE_CELLS, MAX_XLSX_CELLS};

/// The standard dragon's handles: head, 221 bodies, tail, and the tail's
/// rear handle.
const HANDLES: usize = 224;

fn scene(time_end: f64, study: &str, outputs: &str) -> String {
    format!(
        "Scene(\n  path: Spiral(pitch: 0.55),\n  head: (start: Turn(16.0)),\n  time: (start: 0.0, end: {time_end:?}, step: 1.0),\n  \
         study: {study},\n  outputs: ({outputs}),\n)"
    )
}

fn refused_at(text: &str, field: &str, words: &[&str]) {
    let e = parse_scene(text, "limits.ron").unwrap_err().to_string();
    assert!(
        e.contains(&format!("field `{field}`")) && e.contains("limits.ron:"),
        "{e}"
    );
    for w in words {
        assert!(e.contains(w), "{w:?} missing in {e}");
    }
}

#[test]
fn a_report_handle_listed_twice_is_refused_and_every_handle_once_is_accepted() {
    let all: Vec<String> = (0..HANDLES).map(|h| h.to_string()).collect();
    let once = format!("Trajectory(report_handles: Some([{}]))", all.join(", "));
    parse_scene(&scene(10.0, &once, "trajectory_csv: false"), "limits.ron").unwrap();
    let twice = format!("Trajectory(report_handles: Some([{}, 5]))", all.join(", "));
    refused_at(
        &scene(10.0, &twice, "trajectory_csv: false"),
        "study.report_handles",
        &["handle 5", "twice"],
    );
    let contact = "FirstContact(report_handles: Some([0, 1, 0]))";
    refused_at(
        &scene(10.0, contact, "trajectory_csv: false"),
        "study.report_handles",
        &["handle 0"],
    );
}

#[test]
fn report_times_are_capped_at_the_tables_cells() {
    let most = MAX_TABLE_CELLS / HANDLES; // 44,642 for 10,000,000 cells
    assert_eq!(most, 44_642);
    let times = |n: usize| {
        let t: Vec<String> = (0..n).map(|k| format!("{:?}", k as f64 * 1e-3)).collect();
        format!("Trajectory(report_times: [{}])", t.join(", "))
    };
    parse_scene(&scene(100.0, &times(most), "trajectory_csv: false"), "limits.ron").unwrap();
    refused_at(
        &scene(100.0, &times(most + 1), "trajectory_csv: false"),
        "study.report_times",
        &["44643 report times", "10000000", "44642"],
    );
}

#[test]
fn a_trajectory_workbook_is_capped_at_its_cells() {
    // 3 rows per handle (x, y, speed) and a column per sample: question 1's
    // 301 samples are 202,272 cells.
    let most = MAX_XLSX_CELLS / (3 * HANDLES); // 2,976 samples
    assert_eq!(most, 2_976);
    // Samples at 0, 1, …, end s: end + 1 of them.
    parse_scene(&scene((most - 1) as f64, "Trajectory()", "xlsx: \"r\""), "limits.ron").unwrap();
    refused_at(
        &scene(most as f64, "Trajectory()", "xlsx: \"r\""),
        "outputs.xlsx",
        &["2977 samples × 224 handles", "2000544", "2000000"],
    );
    // Without the workbook the same span is fine.
    parse_scene(
        &scene(most as f64, "Trajectory()", "trajectory_csv: true"),
        "limits.ron",
    )
    .unwrap();
}
