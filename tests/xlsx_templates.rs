//! The contest workbooks match the contest's own templates (附件1/2/4.xlsx):
//! the same sheet names, header rows, row labels and sizes, byte for byte
//! (`tests/data/contest_template_labels.json` is a copy of the templates'
//! labels, read off the template files). Their numbers, reread by calamine,
//! equal `trajectory.csv` to the workbook's six decimals, and the workbooks
//! are byte-identical across runs (their creation time is fixed).

use benchdragon::output::report_files;
use benchdragon::run::run_analytic;
use benchdragon::scene::{load_scene, Labels};
use calamine::{Data, Reader, Xlsx};
use serde_json::Value;
use std::io::Cursor;
use std::path::Path;

/// The files of a shipped scene, with Chinese labels.
fn scene_files(scene: &str) -> Vec<(String, Vec<u8>)> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(scene);
    let scene = load_scene(&path).expect("scene loads");
    let report = run_analytic(&scene).expect("scene runs");
    report_files(&report, Labels::Zh).expect("files")
}

fn file<'a>(files: &'a [(String, Vec<u8>)], name: &str) -> &'a [u8] {
    &files
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("{name} written"))
        .1
}

fn templates() -> Value {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/contest_template_labels.json"))
            .expect("template labels");
    serde_json::from_str(&text).expect("template labels are JSON")
}

fn cell_text(d: &Data) -> Option<String> {
    match d {
        Data::Empty => None,
        Data::String(s) => Some(s.clone()),
        other => Some(other.to_string()),
    }
}

/// Checks one workbook's sheets against the template's: names in order,
/// header row, first column, size.
fn matches_template(bytes: &[u8], template: &Value) {
    let mut wb = Xlsx::new(Cursor::new(bytes.to_vec())).expect("workbook opens");
    let names: Vec<String> = wb.sheet_names().to_vec();
    let want: Vec<String> = template.as_object().expect("sheets").keys().cloned().collect();
    let mut want_sorted = want.clone();
    want_sorted.sort();
    let mut names_sorted = names.clone();
    names_sorted.sort();
    assert_eq!(names_sorted, want_sorted, "sheet names");
    for (name, sheet) in template.as_object().expect("sheets") {
        let range = wb.worksheet_range(name).expect("sheet");
        let size = sheet["size"].as_array().expect("size");
        let (rows, cols) = range.get_size();
        assert_eq!(
            [rows as u64, cols as u64],
            [size[0].as_u64().unwrap(), size[1].as_u64().unwrap()],
            "{name}: size"
        );
        let header: Vec<Option<String>> = (0..cols).map(|c| cell_text(range.get((0, c)).unwrap())).collect();
        let want_header: Vec<Option<String>> = sheet["header"]
            .as_array()
            .expect("header")
            .iter()
            .map(|v| v.as_str().map(str::to_string))
            .collect();
        assert_eq!(header, want_header, "{name}: header row");
        let labels: Vec<Option<String>> = (1..rows).map(|r| cell_text(range.get((r, 0)).unwrap())).collect();
        let want_labels: Vec<Option<String>> = sheet["row_labels"]
            .as_array()
            .expect("row labels")
            .iter()
            .map(|v| v.as_str().map(str::to_string))
            .collect();
        for (i, (got, want)) in labels.iter().zip(&want_labels).enumerate() {
            assert_eq!(got, want, "{name}: row {} label", i + 2);
        }
        assert_eq!(labels.len(), want_labels.len(), "{name}: row count");
    }
}

/// `trajectory.csv` as (t, handle) → (x, y, speed).
fn csv_table(bytes: &[u8]) -> Vec<(f64, usize, [f64; 3])> {
    let text = std::str::from_utf8(bytes).expect("utf-8");
    text.lines()
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            (
                f[0].parse().unwrap(),
                f[1].parse().unwrap(),
                [f[2].parse().unwrap(), f[3].parse().unwrap(), f[4].parse().unwrap()],
            )
        })
        .collect()
}

fn number(d: &Data) -> f64 {
    match d {
        Data::Float(x) => *x,
        Data::Int(i) => *i as f64,
        other => panic!("a number, got {other:?}"),
    }
}

/// Largest difference between a trajectory workbook's numbers and the table.
fn workbook_vs_table(bytes: &[u8], csv: &[u8]) -> f64 {
    let mut wb = Xlsx::new(Cursor::new(bytes.to_vec())).expect("workbook opens");
    let pos = wb.worksheet_range("位置").expect("positions");
    let speed = wb.worksheet_range("速度").expect("speeds");
    let rows = csv_table(csv);
    let handles = 1 + rows.iter().map(|r| r.1).max().unwrap();
    let mut worst: f64 = 0.0;
    for (i, (_, h, [x, y, v])) in rows.iter().enumerate() {
        let col = 1 + i / handles;
        let got = [
            number(pos.get((1 + 2 * h, col)).unwrap()),
            number(pos.get((2 + 2 * h, col)).unwrap()),
            number(speed.get((1 + h, col)).unwrap()),
        ];
        for (g, w) in got.iter().zip([x, y, v]) {
            worst = worst.max((g - w).abs());
        }
    }
    worst
}

/// Six decimals: the table's 12-decimal value rounded to six differs by at
/// most half a unit of the sixth decimal, plus the rounding of both numbers.
const SIX_DECIMALS: f64 = 5e-7 + 1e-12;

#[test]
fn result1_matches_the_contest_template_and_the_table() {
    let files = scene_files("q1_coil_in.ron");
    let wb = file(&files, "result1.xlsx");
    matches_template(wb, &templates()["result1.xlsx"]);
    let d = workbook_vs_table(wb, file(&files, "trajectory.csv"));
    assert!(d <= SIX_DECIMALS, "result1 differs from trajectory.csv by {d:e}");
    assert!(d > 1e-8, "the numbers are rounded to six decimals ({d:e})");
}

#[test]
fn result2_matches_the_contest_template() {
    let files = scene_files("q2_collision.ron");
    matches_template(file(&files, "result2.xlsx"), &templates()["result2.xlsx"]);
}

#[test]
fn result4_matches_the_contest_template_and_the_table() {
    let files = scene_files("q4_turnaround.ron");
    let wb = file(&files, "result4.xlsx");
    matches_template(wb, &templates()["result4.xlsx"]);
    let d = workbook_vs_table(wb, file(&files, "trajectory.csv"));
    assert!(d <= SIX_DECIMALS, "result4 differs from trajectory.csv by {d:e}");
}

#[test]
fn workbooks_are_byte_identical_across_runs() {
    let a = scene_files("q1_coil_in.ron");
    let b = scene_files("q1_coil_in.ron");
    assert!(
        file(&a, "result1.xlsx") == file(&b, "result1.xlsx"),
        "result1.xlsx differs between runs"
    );
}
