//! Hostile clients against `benchdragon serve`, each followed by a normal
//! question-1 edit that must still be answered with a drawing.
//!
//! Contract: a body over the cap is refused with a JSON `too_large` error
//! (413) whether announced by its length or streamed without one; a flood
//! of edits beyond the queue gets JSON `busy` answers (503), never a
//! dropped connection, and at most `runs` run at once; connections over the
//! cap get a JSON `busy` answer; a client that sends its headers or its
//! body too slowly is cut off after the timeouts; a client that stops
//! reading its answer does not hold up others; a scene over the scene
//! limits is refused before any work with the CLI's message; a run past
//! the time budget is answered with a JSON `budget` error; an engine run
//! whose client goes away stops (its permit comes back); every error is
//! a JSON body.

mod serve_common;

use benchdragon::serve::{ServeLimits, Server};
use serde_json::Value;
use serve_common::{drawing_header, get_json, post, scene, start, still_answers};
use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::{Duration, Instant};

fn q1() -> String {
    std::fs::read_to_string(scene("q1_coil_in")).unwrap()
}

fn quick() -> ServeLimits {
    ServeLimits {
        runs: 2,
        queue: 2,
        header_timeout: Duration::from_millis(500),
        body_timeout: Duration::from_millis(500),
        write_timeout: Duration::from_millis(500),
        ..ServeLimits::default()
    }
}

fn json(bytes: &[u8]) -> Value {
    serde_json::from_slice(bytes)
        .unwrap_or_else(|e| panic!("a JSON error body ({e}): {}", String::from_utf8_lossy(bytes)))
}

fn connect(server: &Server) -> TcpStream {
    let s = TcpStream::connect(server.addr()).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(20))).unwrap();
    s
}

/// Reads a whole HTTP/1.1 answer (the server closes or the body ends);
/// returns the status and the body.
fn read_answer(s: &mut TcpStream) -> (u16, Vec<u8>) {
    let mut buf = Vec::new();
    let mut chunk = [0u8; 8192];
    loop {
        match s.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => buf.extend_from_slice(&chunk[..n]),
            Err(e) => panic!("reading the answer: {e} after {} bytes", buf.len()),
        }
        if let Some(end) = find(&buf, b"\r\n\r\n") {
            let head = String::from_utf8_lossy(&buf[..end]).to_lowercase();
            if let Some(len) = head.lines().find_map(|l| {
                l.strip_prefix("content-length:")
                    .map(|v| v.trim().parse::<usize>().unwrap())
            }) {
                if buf.len() >= end + 4 + len {
                    break;
                }
            }
        }
    }
    let end = find(&buf, b"\r\n\r\n").expect("an HTTP answer");
    let status = String::from_utf8_lossy(&buf[9..12]).parse().unwrap();
    (status, buf[end + 4..].to_vec())
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

#[test]
fn a_huge_body_is_refused_with_json_and_the_server_still_answers() {
    let server = start(vec![], quick());
    // Announced: refused on the length alone, before the body is read.
    let mut s = connect(&server);
    write!(
        s,
        "POST /api/run HTTP/1.1\r\nhost: x\r\ncontent-length: 100000000\r\n\r\nScene("
    )
    .unwrap();
    let (status, body) = read_answer(&mut s);
    assert_eq!(status, 413);
    let e = json(&body);
    assert_eq!(e["kind"], "too_large");
    assert!(e["error"].as_str().unwrap().contains("2097152 bytes"), "{e}");
    // Streamed without a length: cut at the cap.
    let mut s = connect(&server);
    write!(
        s,
        "POST /api/run HTTP/1.1\r\nhost: x\r\ntransfer-encoding: chunked\r\n\r\n"
    )
    .unwrap();
    let chunk = vec![b' '; 1 << 20];
    for _ in 0..3 {
        if write!(s, "{:x}\r\n", chunk.len()).is_err() || s.write_all(&chunk).is_err() || s.write_all(b"\r\n").is_err()
        {
            break;
        }
    }
    let (status, body) = read_answer(&mut s);
    assert_eq!((status, json(&body)["kind"].clone()), (413, Value::from("too_large")));
    still_answers(&server);
}

#[test]
fn a_flood_of_edits_gets_drawings_or_busy_answers_never_a_dropped_connection() {
    let server = start(vec![], quick());
    let text = q1();
    let done = std::sync::atomic::AtomicBool::new(false);
    let (answers, most): (Vec<(u16, Vec<u8>)>, u64) = std::thread::scope(|scope| {
        let watch = scope.spawn(|| {
            let mut most = 0;
            while !done.load(std::sync::atomic::Ordering::Relaxed) {
                most = most.max(get_json(&server, "/api/status")["running"].as_u64().unwrap());
                std::thread::sleep(Duration::from_millis(2));
            }
            most
        });
        let handles: Vec<_> = (0..24)
            .map(|_| scope.spawn(|| post(&server, "/api/run", &[], &text)))
            .collect();
        let answers = handles.into_iter().map(|h| h.join().unwrap()).collect();
        done.store(true, std::sync::atomic::Ordering::Relaxed);
        (answers, watch.join().unwrap())
    });
    assert!((1..=2).contains(&most), "at most 2 runs at once, saw {most}");
    let mut served = 0;
    let mut busy = 0;
    for (status, body) in &answers {
        match status {
            200 => {
                assert_eq!(drawing_header(body)["frames"], 301);
                served += 1;
            }
            503 => {
                let e = json(body);
                assert_eq!(e["kind"], "busy", "{e}");
                assert!(e["error"].as_str().unwrap().contains("busy"));
                busy += 1;
            }
            s => panic!("unexpected status {s}: {}", String::from_utf8_lossy(body)),
        }
    }
    assert!(served >= 2 && busy >= 1, "{served} served, {busy} refused as busy");
    serve_common::note(&format!("flood of 24 edits: {served} served, {busy} refused as busy"));
    still_answers(&server);
}

#[test]
fn a_newer_edit_from_the_same_page_supersedes_a_queued_one() {
    let server = start(vec![], ServeLimits { runs: 1, ..quick() });
    let text = q1();
    let page = [("x-client", "one-page")];
    let answers: Vec<u16> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..3)
            .map(|i| {
                let (text, server, page) = (&text, &server, &page);
                scope.spawn(move || {
                    std::thread::sleep(Duration::from_millis(30 * i));
                    let (status, body) = post(server, "/api/run", page, text);
                    if status != 200 {
                        // A queued edit is superseded; one already running
                        // when the newer one arrives (the first, whenever it
                        // takes over 30 ms, as on a loaded machine) is
                        // cancelled: both are the server keeping only the
                        // newest edit of a page.
                        let e = json(&body);
                        assert!(
                            e["kind"] == "superseded" || e["kind"] == "cancelled" || e["kind"] == "busy",
                            "{e}"
                        );
                    }
                    status
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(
        *answers.last().unwrap(),
        200,
        "the newest edit is answered: {answers:?}"
    );
    still_answers(&server);
}

#[test]
fn connections_over_the_cap_get_a_json_busy_answer() {
    let server = start(
        vec![],
        ServeLimits {
            connections: 4,
            header_timeout: Duration::from_secs(5),
            ..quick()
        },
    );
    let idle: Vec<TcpStream> = (0..4).map(|_| connect(&server)).collect();
    std::thread::sleep(Duration::from_millis(100));
    let mut over = connect(&server);
    let (status, body) = read_answer(&mut over);
    assert_eq!((status, json(&body)["kind"].clone()), (503, Value::from("busy")));
    drop(idle);
    std::thread::sleep(Duration::from_millis(100));
    still_answers(&server);
}

#[test]
fn slow_headers_and_slow_bodies_are_cut_off() {
    let server = start(vec![], quick());
    // Headers that never end: the connection is closed after the timeout.
    let mut s = connect(&server);
    let t = Instant::now();
    s.write_all(b"POST /api/run HTTP/1.1\r\nhost: x\r\n").unwrap();
    let mut rest = Vec::new();
    let _ = s.read_to_end(&mut rest);
    let waited = t.elapsed();
    assert!(
        waited < Duration::from_secs(5),
        "a slow header is cut off after the 0.5 s timeout (took {waited:?})"
    );
    // A body that stops halfway: a JSON error after the body timeout.
    let mut s = connect(&server);
    write!(
        s,
        "POST /api/run HTTP/1.1\r\nhost: x\r\ncontent-length: 100\r\n\r\nScene("
    )
    .unwrap();
    let t = Instant::now();
    let (status, body) = read_answer(&mut s);
    assert!(t.elapsed() < Duration::from_secs(5));
    assert_eq!((status, json(&body)["kind"].clone()), (400, Value::from("bad_request")));
    still_answers(&server);
}

#[test]
fn a_client_that_stops_reading_does_not_hold_up_others() {
    let server = start(
        vec![],
        ServeLimits {
            connections: 3,
            ..quick()
        },
    );
    let text = q1();
    // Two clients ask for a 580 kB drawing and never read it.
    let stalled: Vec<TcpStream> = (0..2)
        .map(|_| {
            let mut s = connect(&server);
            write!(
                s,
                "POST /api/run HTTP/1.1\r\nhost: x\r\ncontent-length: {}\r\n\r\n{text}",
                text.len()
            )
            .unwrap();
            s
        })
        .collect();
    std::thread::sleep(Duration::from_millis(1500));
    // Their writes timed out and their connections were freed: with a cap of
    // three, two more clients are served side by side.
    std::thread::scope(|scope| {
        let a = scope.spawn(|| still_answers(&server));
        let b = scope.spawn(|| still_answers(&server));
        a.join().unwrap();
        b.join().unwrap();
    });
    drop(stalled);
}

#[test]
fn a_scene_over_the_limits_is_refused_before_any_work() {
    let server = start(vec![], quick());
    // 10^9 samples of 224 handles: over the table's cell limit.
    let text = q1().replace("step: 1.0", "step: 0.0000003");
    let t = Instant::now();
    let (status, body) = post(&server, "/api/run", &[], &text);
    assert!(
        t.elapsed() < Duration::from_secs(2),
        "refused at once ({:?})",
        t.elapsed()
    );
    assert_eq!(status, 422);
    let e = json(&body);
    assert_eq!(e["field"], "time.step", "{e}");
    assert!(
        e["error"]
            .as_str()
            .unwrap()
            .starts_with("untitled.ron:23: field `time.step`"),
        "{e}"
    );
    // An engine run over the engine's step limit: refused as the CLI does.
    let long = q1().replace("end: 300.0", "end: 1.0e7");
    let (status, body) = post(&server, "/api/engine", &[], &long);
    assert_eq!(status, 200, "the stream starts");
    let last: Value = String::from_utf8_lossy(&body)
        .lines()
        .last()
        .map(|l| serde_json::from_str(l).unwrap())
        .unwrap();
    assert_eq!(last["error"]["kind"], "scene", "{last}");
    still_answers(&server);
}

#[test]
fn a_run_past_the_budget_is_answered_with_a_json_error() {
    let server = start(
        vec![],
        ServeLimits {
            analytic_budget: Duration::from_millis(50),
            ..quick()
        },
    );
    // Question 4 with its shortening study: seconds of work.
    let text = std::fs::read_to_string(scene("q4_turnaround")).unwrap();
    let (status, body) = post(&server, "/api/run", &[], &text);
    assert_eq!(status, 503);
    let e = json(&body);
    assert_eq!(e["kind"], "budget", "{e}");
    // A 50 ms budget is too short even for question 1 under load; the
    // server answers all the same, with the same error or a drawing.
    let (status, body) = post(&server, "/api/run", &[], &q1());
    assert!(status == 200 || json(&body)["kind"] == "budget");
}

#[test]
fn an_engine_run_whose_client_leaves_stops() {
    let server = start(vec![], quick());
    let text = q1();
    let mut s = connect(&server);
    write!(
        s,
        "POST /api/engine HTTP/1.1\r\nhost: x\r\ncontent-length: {}\r\n\r\n{text}",
        text.len()
    )
    .unwrap();
    // Wait for the first progress line, then leave.
    let mut seen = Vec::new();
    let mut chunk = [0u8; 4096];
    while find(&seen, b"\"progress\"").is_none() {
        let n = s.read(&mut chunk).unwrap();
        assert!(n > 0, "the stream ended early: {}", String::from_utf8_lossy(&seen));
        seen.extend_from_slice(&chunk[..n]);
    }
    assert_eq!(get_json(&server, "/api/status")["running"], 1);
    drop(s);
    let t = Instant::now();
    while get_json(&server, "/api/status")["running"] != 0 {
        assert!(t.elapsed() < Duration::from_secs(10), "the engine run did not stop");
        std::thread::sleep(Duration::from_millis(20));
    }
    still_answers(&server);
}

#[test]
fn unknown_routes_and_methods_are_json_errors() {
    let server = start(vec![scene("q1_coil_in")], quick());
    let (status, body) = post(&server, "/api/nothing", &[], "");
    assert_eq!((status, json(&body)["kind"].clone()), (404, Value::from("not_found")));
    let (status, body) = post(&server, "/api/scenes", &[], "");
    assert_eq!((status, json(&body)["kind"].clone()), (405, Value::from("bad_request")));
    let (status, body) = post(&server, "/api/run", &[], "not a scene");
    assert_eq!(status, 422);
    assert!(json(&body)["error"].as_str().unwrap().starts_with("untitled.ron:1:"));
    // Not UTF-8.
    let mut s = connect(&server);
    s.write_all(b"POST /api/run HTTP/1.1\r\nhost: x\r\ncontent-length: 2\r\n\r\n\xff\xfe")
        .unwrap();
    let (status, body) = read_answer(&mut s);
    assert_eq!((status, json(&body)["kind"].clone()), (400, Value::from("bad_request")));
    // The scene's own name in errors, given its catalog id.
    let (status, body) = post(&server, "/api/run", &[("x-scene", "0")], "Scene(");
    assert_eq!(status, 422);
    assert!(json(&body)["error"].as_str().unwrap().contains("q1_coil_in.ron:1:"));
    still_answers(&server);
}

#[test]
fn the_results_zip_holds_the_files_run_writes() {
    let server = start(vec![scene("q2_collision")], quick());
    let text = std::fs::read_to_string(scene("q2_collision")).unwrap();
    let (status, body) = post(&server, "/api/results", &[("x-scene", "0")], &text);
    assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body[..body.len().min(300)]));
    let loaded = benchdragon::scene::parse_scene(&text, "q2_collision.ron").unwrap();
    let report = benchdragon::run::run_analytic(&loaded).unwrap();
    let options = benchdragon::output::FileOptions {
        labels: report.outputs.labels,
        pictures: report.outputs.pictures,
        animation: report.outputs.animation,
    };
    let files = benchdragon::output::scene_files(&report, Some(loaded.path.as_ref()), options).unwrap();
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(body)).expect("a zip");
    assert_eq!(zip.len(), files.len());
    for (name, bytes) in &files {
        let mut entry = zip.by_name(&format!("q2_collision/{name}")).expect(name);
        let mut got = Vec::new();
        entry.read_to_end(&mut got).unwrap();
        assert!(&got == bytes, "{name} is the file run writes");
    }
}
