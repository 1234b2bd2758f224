//! The explorer page of `benchdragon serve` in headless Chromium, driven
//! through the DevTools protocol against a server started in-process on a
//! loopback port.
//!
//! Contract: opening question 2 shows its first contact at the time the
//! analytic model gives for that text (to the page's 6 decimals); changing
//! the pitch control rewrites the scene text and the shown contact time
//! changes to the model's time for the new pitch. Typing an invalid value
//! shows the CLI's message (`file:line: field `path.pitch`: …`) with that
//! line marked in the editor's gutter, while the last good result stays
//! drawn. Dragging a spline point on the canvas rewrites it in the text and
//! the drawn path moves to pass through the point's new place (the spline
//! interpolates its points). Running the engine streams progress and ends
//! with the comparison against the analytic model drawn and its figures
//! shown (errors within the engine's measured micrometres); cancelling an
//! engine run stops it on the server (no run left in flight).
//!
//! Without `/usr/bin/chromium` (or `BENCHDRAGON_CHROMIUM`) the checks print
//! why they were skipped, except with `CI=true`, where they fail.
//! Screenshots are kept in `$TMPDIR/benchdragon-serve-browser/`.

mod serve_common;

use benchdragon::serve::{ServeLimits, Server};
use serde_json::Value;
use serve_common::cdp::Browser;
use serve_common::chromium::chromium_present;
use serve_common::{note, scene, start};
use std::path::PathBuf;
use std::time::Duration;

const WAIT: Duration = Duration::from_secs(30);

fn out_dir() -> PathBuf {
    let dir = std::env::temp_dir().join("benchdragon-serve-browser");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The analytic contact time of scene text, as the CLI computes it.
fn model_contact_time(text: &str) -> f64 {
    let s = benchdragon::scene::parse_scene(text, "q2.ron").unwrap();
    benchdragon::run::run_analytic(&s).unwrap().contact.unwrap().time
}

fn server() -> Server {
    let scenes = ["q2_collision", "formation_spline", "q1_coil_in"]
        .into_iter()
        .map(scene)
        .collect();
    start(scenes, ServeLimits::default())
}

/// Sets the editor's text as typing would (an `input` event).
fn type_text(b: &mut Browser, text: &str) {
    b.eval(&format!(
        "(() => {{ const e = document.getElementById('editor'); e.value = {}; e.dispatchEvent(new Event('input')); return true; }})()",
        serde_json::to_string(text).unwrap()
    ));
}

/// Waits for the answer to an edit sent after `seq`.
fn wait_answer(b: &mut Browser, seq: u64) {
    b.wait_for(
        "the server's answer to the edit",
        &format!("bd.seq > {seq} && bd.answered === bd.seq"),
        WAIT,
    );
}

fn seq(b: &mut Browser) -> u64 {
    b.eval("bd.seq").as_u64().unwrap()
}

#[test]
fn the_page_reruns_edits_shows_errors_drags_points_and_runs_the_engine() {
    if !chromium_present() {
        return;
    }
    let server = server();
    let dir = out_dir();
    let mut b = Browser::open(&dir, &format!("{}#scene=q2_collision", server.url()), (1400, 900));
    b.wait_for(
        "the page's first result",
        "bd.ready && bd.result && bd.answered > 0",
        WAIT,
    );

    // Open a scene, change the pitch, see the contact time change.
    let q2 = std::fs::read_to_string(scene("q2_collision")).unwrap();
    let shown: f64 = b
        .wait_for(
            "the contact time",
            "document.getElementById('contact-time').textContent",
            WAIT,
        )
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    let truth = model_contact_time(&q2);
    assert!((shown - truth).abs() < 1e-6, "page {shown} s, model {truth} s");
    // The head board touches board 9 (0-based 0 and 8, as tests/animate_browser.rs draws them).
    assert_eq!(b.eval("bd.result.header.contact.boards"), serde_json::json!([0, 8]));
    assert!(b
        .eval("document.getElementById('summary').textContent")
        .as_str()
        .unwrap()
        .contains("boards 1 and 9"));
    std::fs::write(dir.join("q2.png"), b.screenshot()).unwrap();
    let before = seq(&mut b);
    b.eval("(() => { const i = document.getElementById('ctl-pitch'); i.value = '0.5'; i.dispatchEvent(new Event('input')); return true; })()");
    wait_answer(&mut b, before);
    let text = b.eval("document.getElementById('editor').value");
    let text = text.as_str().unwrap();
    assert!(text.contains("pitch: 0.5,"), "the control rewrote the text: {text}");
    let shown_new: f64 = b
        .eval("document.getElementById('contact-time').textContent")
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    let truth_new = model_contact_time(text);
    assert!(
        (shown_new - truth_new).abs() < 1e-6,
        "page {shown_new} s, model {truth_new} s"
    );
    assert!(
        (shown_new - shown).abs() > 1.0,
        "the contact time moved: {shown} → {shown_new} s"
    );
    note(&format!("pitch 0.55 → 0.5 m: contact {shown} → {shown_new} s"));

    // Type an error, see it at its line, the last good result kept.
    let bad = text.replace("pitch: 0.5,", "pitch: -0.5,");
    let line = bad.lines().position(|l| l.contains("pitch: -0.5")).unwrap() + 1;
    let before = seq(&mut b);
    type_text(&mut b, &bad);
    wait_answer(&mut b, before);
    let error = b.eval("document.getElementById('error').textContent");
    let error = error.as_str().unwrap();
    let expected = format!("q2_collision.ron:{line}: field `path.pitch`");
    assert!(error.contains(&expected), "{error:?} names {expected}");
    let marked = b.eval("Array.from(document.querySelectorAll('#gutter div.bad')).map(d => Number(d.dataset.line))");
    assert_eq!(marked, serde_json::json!([line]), "the gutter marks line {line}");
    assert_eq!(b.eval("bd.result.header.contact.time"), serde_json::json!(truth_new));
    assert!(b
        .eval("document.getElementById('summary').textContent")
        .as_str()
        .unwrap()
        .contains("last good result"));
    // A syntax error names its line and column.
    let before = seq(&mut b);
    type_text(&mut b, &text.replacen("dragon: Standard(),", "dragon: Standard(,", 1));
    wait_answer(&mut b, before);
    let line = b.eval("bd.error.line").as_u64().unwrap() as usize;
    let dragon_line = text.lines().position(|l| l.contains("dragon: Standard(")).unwrap() + 1;
    assert_eq!(line, dragon_line, "{}", b.eval("bd.error.error"));
    std::fs::write(dir.join("error.png"), b.screenshot()).unwrap();

    // Drag a spline point, see the path move through its new place.
    b.eval("bd.openScene(1)");
    b.wait_for(
        "the spline scene's result",
        "bd.sceneId === 1 && bd.result && bd.result.header.name.includes('spline')",
        WAIT,
    );
    let point = b.eval("bd.splinePoints()[2]");
    let (x0, y0) = (point["x"].as_f64().unwrap(), point["y"].as_f64().unwrap());
    let client = b.eval(&format!("bd.clientOf({x0}, {y0})"));
    let (cx, cy) = (client[0].as_f64().unwrap(), client[1].as_f64().unwrap());
    let path_distance = |b: &mut Browser, x: f64, y: f64| -> f64 {
        b.eval(&format!(
            "(() => {{ const p = bd.result.path; let d = Infinity; for (let i = 0; i + 1 < p.length; i += 2) d = Math.min(d, Math.hypot(p[i] - {x}, p[i + 1] - {y})); return d; }})()"
        ))
        .as_f64()
        .unwrap()
    };
    assert!(
        path_distance(&mut b, x0, y0) < 0.05,
        "the path passes through its point"
    );
    let before = seq(&mut b);
    b.mouse("mousePressed", cx, cy);
    for k in 1..=8 {
        b.mouse("mouseMoved", cx, cy - 8.0 * f64::from(k));
    }
    b.mouse("mouseReleased", cx, cy - 64.0);
    wait_answer(&mut b, before);
    b.wait_for("no pending edit", "bd.answered === bd.seq && !bd.error", WAIT);
    let moved = b.eval("bd.splinePoints()[2]");
    let (x1, y1) = (moved["x"].as_f64().unwrap(), moved["y"].as_f64().unwrap());
    let now = b.eval(&format!("bd.clientOf({x1}, {y1})"));
    let (nx, ny) = (now[0].as_f64().unwrap(), now[1].as_f64().unwrap());
    assert!(
        (nx - cx).abs() < 1.5 && (ny - (cy - 64.0)).abs() < 1.5,
        "the point followed the mouse 64 px up: ({x0}, {y0}) → ({x1}, {y1}), drawn at ({nx}, {ny}), mouse at ({cx}, {})",
        cy - 64.0
    );
    let old_gap = path_distance(&mut b, x0, y0);
    let new_gap = path_distance(&mut b, x1, y1);
    assert!(
        new_gap < 0.05 && old_gap > 0.5 * (y1 - y0),
        "the path moved: {new_gap} m from the new point, {old_gap} m from the old"
    );
    std::fs::write(dir.join("spline.png"), b.screenshot()).unwrap();

    // Run the engine and see the comparison.
    b.eval("bd.openScene(2)");
    b.wait_for(
        "question 1",
        "bd.sceneId === 2 && bd.result && bd.answered === bd.seq",
        WAIT,
    );
    let q1 = b.eval("document.getElementById('editor').value");
    let short = q1
        .as_str()
        .unwrap()
        .replace("end: 300.0", "end: 8.0")
        .replace("[0.0, 60.0, 120.0, 180.0, 240.0, 300.0]", "[0.0, 8.0]");
    let before = seq(&mut b);
    type_text(&mut b, &short);
    wait_answer(&mut b, before);
    assert_eq!(b.eval("bd.error"), Value::Null, "the short question 1 runs");
    b.eval("document.getElementById('engine-run').click(), true");
    b.wait_for(
        "the engine's progress",
        "bd.engine && (bd.engine.fraction > 0 || bd.engine.state !== 'running')",
        Duration::from_secs(60),
    );
    let done = b.wait_for(
        "the engine's comparison",
        "bd.engine && bd.engine.state !== 'running' && (bd.engine.done || bd.engine.error || 'failed')",
        Duration::from_secs(120),
    );
    assert!(
        done.is_object() && done.get("samples").is_some(),
        "the engine finished: {done}"
    );
    assert_eq!(done["samples"], 9, "t = 0..8 s compared at every sample");
    let max = done["max_position_error"].as_f64().unwrap();
    // The README's measured engine error at 120 Hz is 4.3e-6 m over 300 s.
    assert!(max > 0.0 && max < 1e-4, "engine vs analytic {max} m");
    let shown_max = b.eval("document.getElementById('engine-max-error').textContent");
    assert_eq!(shown_max.as_str().unwrap(), format!("{max:.3e}"));
    let ink: Value = b.eval(
        "(() => { const c = document.getElementById('compare'); const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0; for (let i = 0; i < d.length; i += 4) if (d[i] < 100 && d[i + 2] > 150) n++; return n; })()",
    );
    assert!(
        ink.as_u64().unwrap() > 50,
        "the error curve is drawn ({ink} blue pixels)"
    );
    std::fs::write(dir.join("engine.png"), b.screenshot()).unwrap();

    // Cancel an engine run: it stops on the server.
    let before = seq(&mut b);
    type_text(&mut b, q1.as_str().unwrap());
    wait_answer(&mut b, before);
    b.eval("document.getElementById('engine-run').click(), true");
    b.wait_for(
        "a long engine run under way",
        "bd.engine && bd.engine.fraction > 0",
        Duration::from_secs(60),
    );
    b.eval("document.getElementById('engine-cancel').click(), true");
    assert_eq!(b.eval("bd.engine.state"), "cancelled");
    let status = serve_common::agent();
    let start = std::time::Instant::now();
    loop {
        let mut r = status
            .get(format!("{}api/status", server.url()))
            .call()
            .expect("status");
        let v: Value = serde_json::from_slice(&r.body_mut().read_to_vec().unwrap()).unwrap();
        if v["running"] == 0 {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "the cancelled engine run still holds its permit"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    note(&format!("screenshots in {}", dir.display()));
}
