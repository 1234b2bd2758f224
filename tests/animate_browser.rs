//! The animation page in a real browser, and the picture of the question-2
//! contact.
//!
//! Contract: the page made by `animation_html` for 40 s of question 1 (two
//! models) draws the dragon on its canvas in Debian's headless Chromium
//! (many non-white pixels, all 223 boards of each model) and opens at the
//! time in its address (`#t=5`); moving its time slider moves the dragon
//! (the head moves, the shown time changes, screenshots at two times
//! differ); wheel zoom, drag pan and play/pause respond, and playing
//! advances the time. On the question-2 page the touching pair is drawn red
//! from the contact on, and not before. The picture of the analytic state
//! at the question-2 contact has one polygon per board, two of them (boards
//! 0 and 8, 0-based) red.
//!
//! Screenshots and pages are kept for people to look at in
//! `$TMPDIR/benchdragon-animate-browser/` (printed by the tests). Without
//! `/usr/bin/chromium` (or the binary named by `BENCHDRAGON_CHROMIUM`) the
//! browser checks print why they were skipped (the others still run),
//! except with `CI=true`, where they fail: CI must not pass untested.

use benchdragon::analytic::{first_contact, AnalyticModel, ContactOptions, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::output::{
    animation_html, dragon_picture, Animation, AnimationContact, AnimationModel, DragonPicture, ImageFormat,
};
use benchdragon::path::Spiral;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[path = "serve_common/cdp.rs"]
#[allow(dead_code, reason = "this file drives the page through a few of its calls")]
mod cdp;
#[path = "common/chromium.rs"]
mod chromium;
use chromium::{chromium_binary, chromium_present};

const WINDOW: (u32, u32) = (1000, 800);

/// The folder that keeps this run's screenshots and pages.
fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join("benchdragon-animate-browser").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the output folder");
    dir
}

/// A line on the real standard error: the test harness captures `eprintln!`
/// of passing tests, and these lines must be seen.
fn note(line: &str) {
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// Whether this run is in continuous integration (`CI` set to `true` or
/// `1`, as CI services and `.ci/run` do).
fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v.eq_ignore_ascii_case("true") || v == "1")
}

/// Runs headless Chromium on `url` with `extra` arguments and a fresh
/// profile; returns its standard output. Fails after 90 s.
fn chromium(dir: &Path, run: &str, extra: &[String], url: &str) -> String {
    let profile = dir.join(format!("profile-{run}"));
    let stdout = dir.join(format!("{run}.stdout"));
    let stderr = dir.join(format!("{run}.stderr"));
    let mut child = Command::new(chromium_binary())
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--window-size={},{}", WINDOW.0, WINDOW.1))
        .args(extra)
        .arg(url)
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&stdout).expect("stdout file"))
        .stderr(std::fs::File::create(&stderr).expect("stderr file"))
        .spawn()
        .expect("start chromium");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for chromium") {
            break status;
        }
        if start.elapsed() > Duration::from_secs(90) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium ({run}) took over 90 s; see {}", stderr.display());
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let _ = std::fs::remove_dir_all(&profile);
    assert!(
        status.success(),
        "chromium ({run}) failed: {status}; see {}",
        stderr.display()
    );
    std::fs::read_to_string(&stdout).expect("chromium's output")
}

/// Screenshot of `page` at `#fragment` into `dir/<name>.png`; returns the bytes.
fn screenshot(dir: &Path, page: &Path, fragment: &str, name: &str) -> Vec<u8> {
    let png = dir.join(format!("{name}.png"));
    let url = format!("file://{}#{fragment}", page.display());
    chromium(dir, name, &[format!("--screenshot={}", png.display())], &url);
    let bytes = std::fs::read(&png).expect("the screenshot");
    assert_eq!(
        png_size(&bytes),
        Some(WINDOW),
        "screenshot {} is a PNG of the window",
        png.display()
    );
    bytes
}

/// The page's self-test JSON at `#fragment` (which holds `selftest`), after
/// at most 10 s of the browser's virtual time.
fn selftest(dir: &Path, page: &Path, fragment: &str, name: &str) -> Value {
    let url = format!("file://{}#{fragment}", page.display());
    let args = ["--dump-dom".to_string(), "--virtual-time-budget=10000".to_string()];
    let dom = chromium(dir, name, &args, &url);
    let open = "<pre id=\"selftest\">";
    let start = dom.find(open).expect("the page has its self-test element") + open.len();
    let end = start + dom[start..].find("</pre>").expect("the self-test element ends");
    let text = dom[start..end]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&");
    assert!(
        !text.is_empty(),
        "the page wrote no self-test result; is its script broken?"
    );
    let v: Value = serde_json::from_str(&text).expect("the self-test result is JSON");
    std::fs::write(dir.join(format!("{name}.json")), format!("{v:#}\n")).expect("keep the self-test result");
    v
}

/// Width and height of a PNG, from its signature and IHDR chunk.
fn png_size(bytes: &[u8]) -> Option<(u32, u32)> {
    const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    if bytes.len() < 24 || bytes[..8] != SIGNATURE || &bytes[12..16] != b"IHDR" {
        return None;
    }
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    Some((be(16), be(20)))
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("self-test field {key} in {v}"))
}

/// Question 1's spiral and dragon, the head at point A (θ = 32π).
fn question_one() -> (Spiral, DragonSpec) {
    (Spiral::coil_in(0.55), DragonSpec::contest())
}

fn head(path: &Spiral, integrator: HeadIntegrator, t_max: f64) -> HeadMotion {
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    HeadMotion::new(
        path,
        HeadSpec {
            q0,
            speed: 1.0,
            integrator,
            t_min: 0.0,
            t_max,
        },
    )
}

#[test]
fn the_animation_page_draws_the_dragon_and_its_slider_moves_it() {
    let dir = out_dir("question-1");
    let (path, dragon) = question_one();
    let times: Vec<f64> = (0..=80).map(|i| 0.5 * f64::from(i)).collect();
    let closed = AnalyticModel::new(&path, &dragon, head(&path, HeadIntegrator::ClosedForm, 40.0))
        .trajectory(&times)
        .expect("closed-form trajectory");
    let rk4 = AnalyticModel::new(&path, &dragon, head(&path, HeadIntegrator::Rk4 { step: 0.01 }, 40.0))
        .trajectory(&times)
        .expect("RK4 trajectory");
    let models = [
        AnimationModel {
            label: "analytic",
            frames: &closed,
            contact: None,
        },
        AnimationModel {
            label: "analytic (RK4 head)",
            frames: &rk4,
            contact: None,
        },
    ];
    let anim = Animation {
        path: Some(&path),
        ..Animation::new("Question 1, t = 0..40 s", &dragon, &models)
    };
    let page = dir.join("question-1.html");
    std::fs::write(&page, animation_html(&anim).expect("the page")).expect("write the page");
    note(&format!("animate_browser: page and screenshots in {}", dir.display()));
    if !chromium_present() {
        return;
    }

    let at_5 = screenshot(&dir, &page, "t=5", "question-1-t5");
    let at_30 = screenshot(&dir, &page, "t=30", "question-1-t30");
    assert_ne!(at_5, at_30, "the dragon moves between t = 5 s and t = 30 s");
    screenshot(
        &dir,
        &page,
        "t=20&colour=speed&view=head&zoom=3",
        "question-1-t20-speed-colours",
    );

    let r = selftest(&dir, &page, "t=5&selftest", "question-1-selftest");
    eprintln!("self-test: {r}");
    assert_eq!(r["frameCount"], 81);
    assert_eq!(r["models"], 2);
    assert_eq!(num(&r, "t0"), 5.0, "the page opens at the time in its address");
    assert_eq!(r["label0"], "t = 5 s");
    assert_eq!(num(&r, "boards0"), 2.0 * 223.0, "every board of both models is drawn");
    let canvas = r["canvas"].as_array().expect("canvas size");
    let pixels = canvas[0].as_f64().unwrap() * canvas[1].as_f64().unwrap();
    assert!(
        num(&r, "ink0") > 0.02 * pixels,
        "the canvas is drawn: {} of {pixels} pixels",
        r["ink0"]
    );
    assert_eq!(num(&r, "red0"), 0.0, "nothing is red without a contact");
    assert!(
        (num(&r, "t1") - 25.0).abs() < 1e-6,
        "the slider moved the time to 25 s: {}",
        r["t1"]
    );
    assert_eq!(r["label1"], "t = 25 s");
    let (h0, h1) = (&r["head0"], &r["head1"]);
    let moved =
        (h0[0].as_f64().unwrap() - h1[0].as_f64().unwrap()).hypot(h0[1].as_f64().unwrap() - h1[1].as_f64().unwrap());
    assert!(moved > 5.0, "the head moved {moved} m between the slider positions");
    assert!(num(&r, "zoomRatio") > 1.5, "the wheel zooms in: {}", r["zoomRatio"]);
    let pan = &r["panPixels"];
    assert!(
        (pan[0].as_f64().unwrap() - 100.0).abs() < 1e-6 && (pan[1].as_f64().unwrap() - 50.0).abs() < 1e-6,
        "a drag of (100, 50) px pans the view by as much: {pan}"
    );
    assert_eq!(
        (r["playing"].as_bool(), r["playLabel"].as_str()),
        (Some(true), Some("Pause"))
    );
    assert_eq!(r["pausedLabel"], "Play");
    // Playback in real time, through the DevTools protocol: under
    // `--virtual-time-budget` the page's timers run ahead of its animation
    // frames, and on a loaded machine no frame came before the check (CI,
    // 22 December). Here the page has 30 s of wall time to advance.
    let url = format!("file://{}#t=5&play", page.display());
    let mut browser = cdp::Browser::open(&dir, &url, WINDOW);
    let t = browser.wait_for(
        "playing to advance the time past 5 s",
        "window.benchdragon && window.benchdragon.currentTime() > 5.0 + 1e-9 && window.benchdragon.currentTime()",
        Duration::from_secs(30),
    );
    let label = browser.eval("document.getElementById('play').textContent");
    assert_eq!(label, "Pause", "#play starts playback (t = {t})");
    drop(browser);
    // The head at 5 s as the library has it, to 0.1 mm (the page's resolution).
    let p5 = &closed[10].position[0];
    assert!((h0[0].as_f64().unwrap() - p5.x).abs() < 2e-4 && (h0[1].as_f64().unwrap() - p5.y).abs() < 2e-4);
}

#[test]
fn the_question_two_contact_is_drawn_red_in_the_picture_and_on_the_page() {
    let dir = out_dir("question-2");
    let (path, dragon) = question_one();
    let model = AnalyticModel::new(&path, &dragon, head(&path, HeadIntegrator::ClosedForm, 440.0));
    let opts = ContactOptions {
        t_start: 405.0,
        t_end: 440.0,
        ..ContactOptions::default()
    };
    let contact = first_contact(&model, opts)
        .expect("contact search")
        .expect("a contact before 440 s");
    let (time, boards, state) = (contact.time, contact.boards, contact.state);
    assert_eq!(
        boards,
        (0, 8),
        "question 2's first contact is between boards 0 and 8 (0-based)"
    );

    let picture = DragonPicture {
        path: Some(&path),
        highlight: Some(boards),
        title: Some("Question 2: first contact"),
        ..DragonPicture::new(&dragon, &state)
    };
    let svg = String::from_utf8(dragon_picture(&picture, ImageFormat::Svg, (1000, 1000)).expect("SVG")).unwrap();
    let polygons: Vec<&str> = svg.split("<polygon ").skip(1).collect();
    assert_eq!(polygons.len(), 223, "one polygon per board");
    let red: Vec<usize> = polygons
        .iter()
        .enumerate()
        .filter(|(_, p)| p.split("/>").next().unwrap_or("").contains("fill=\"#FF0000\""))
        .map(|(i, _)| i)
        .collect();
    assert_eq!(red.len(), 2, "the touching pair is red");
    assert!(svg.contains("t = 412.473838 s"), "the title gives the contact time");
    std::fs::write(dir.join("question-2-contact.svg"), &svg).expect("keep the SVG");
    let png = dragon_picture(&picture, ImageFormat::Png, (1000, 1000)).expect("PNG");
    assert_eq!(png_size(&png), Some((1000, 1000)));
    std::fs::write(dir.join("question-2-contact.png"), &png).expect("keep the PNG");

    let times: Vec<f64> = (0..=24)
        .map(|i| 400.0 + 0.5 * f64::from(i))
        .filter(|&t| t < time)
        .collect();
    let mut frames = model.trajectory(&times).expect("trajectory before the contact");
    frames.push(state.clone());
    let models = [AnimationModel {
        label: "analytic",
        frames: &frames,
        contact: Some(AnimationContact { time, boards }),
    }];
    let anim = Animation {
        path: Some(&path),
        ..Animation::new("Question 2: first contact", &dragon, &models)
    };
    let page = dir.join("question-2.html");
    std::fs::write(&page, animation_html(&anim).expect("the page")).expect("write the page");
    note(&format!(
        "animate_browser: pictures, page and screenshots in {}",
        dir.display()
    ));
    if !chromium_present() {
        return;
    }
    let before = selftest(&dir, &page, "t=405&selftest", "question-2-before");
    assert_eq!(num(&before, "boards0"), 223.0);
    assert_eq!(num(&before, "red0"), 0.0, "no red before the contact: {before}");
    let after = selftest(&dir, &page, &format!("t={time}&selftest"), "question-2-at-contact");
    assert!((num(&after, "t0") - time).abs() < 1e-9);
    assert!(num(&after, "red0") > 50.0, "the touching pair is drawn red: {after}");
    screenshot(&dir, &page, &format!("t={time}"), "question-2-at-contact");
    screenshot(
        &dir,
        &page,
        &format!("t={time}&view=head&zoom=4"),
        "question-2-at-contact-zoomed",
    );
}
