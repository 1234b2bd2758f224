//! What the serve tests share: a server started in-process on a loopback
//! port, plain HTTP requests through `ureq`, raw sockets for hostile
//! clients, and a small DevTools-protocol client driving headless Chromium
//! over its websocket.
#![allow(dead_code, reason = "each test file uses the parts it needs")]

pub mod cdp;
#[path = "../common/chromium.rs"]
pub mod chromium;

use benchdragon::serve::{ServeLimits, ServeOptions, Server};
use std::path::PathBuf;
use std::time::Duration;

/// The repository's scenes folder.
pub fn scenes_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes")
}

/// A scene file of the repository by stem.
pub fn scene(stem: &str) -> PathBuf {
    scenes_dir().join(format!("{stem}.ron"))
}

/// A server on 127.0.0.1, a free port, offering `scenes`, with `limits`.
pub fn start(scenes: Vec<PathBuf>, limits: ServeLimits) -> Server {
    Server::start(ServeOptions {
        scenes,
        limits,
        ..ServeOptions::default()
    })
    .expect("start the server")
}

/// An HTTP agent that returns error statuses as responses.
pub fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .http_status_as_error(false)
        .timeout_global(Some(Duration::from_secs(60)))
        .build()
        .into()
}

/// POSTs `body` to `path` of `server`; returns the status and the body.
pub fn post(server: &Server, path: &str, headers: &[(&str, &str)], body: &str) -> (u16, Vec<u8>) {
    let mut req = agent().post(format!("{}{}", server.url(), path.trim_start_matches('/')));
    for (k, v) in headers {
        req = req.header(*k, *v);
    }
    let mut resp = req.send(body).expect("the server answers");
    let status = resp.status().as_u16();
    let bytes = resp
        .body_mut()
        .with_config()
        .limit(64 << 20)
        .read_to_vec()
        .expect("the body");
    (status, bytes)
}

/// GETs `path` as JSON.
pub fn get_json(server: &Server, path: &str) -> serde_json::Value {
    let mut resp = agent()
        .get(format!("{}{}", server.url(), path.trim_start_matches('/')))
        .call()
        .expect("the server answers");
    serde_json::from_slice(&resp.body_mut().read_to_vec().expect("the body")).expect("JSON")
}

/// The JSON header of a drawing (`/api/run`'s answer).
pub fn drawing_header(bytes: &[u8]) -> serde_json::Value {
    assert_eq!(&bytes[..4], b"BDR1", "a drawing starts with its magic");
    let n = u32::from_le_bytes(bytes[4..8].try_into().unwrap()) as usize;
    serde_json::from_slice(&bytes[8..8 + n]).expect("the drawing's header")
}

/// A normal question-1 edit must still be answered with a drawing.
pub fn still_answers(server: &Server) {
    let text = std::fs::read_to_string(scene("q1_coil_in")).unwrap();
    let (status, body) = post(server, "/api/run", &[], &text);
    assert_eq!(
        status,
        200,
        "a normal request is answered: {}",
        String::from_utf8_lossy(&body)
    );
    assert_eq!(drawing_header(&body)["frames"], 301);
}

/// Whether this run is in continuous integration (`CI` set to `true` or `1`).
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v.eq_ignore_ascii_case("true") || v == "1")
}

/// A line on the real standard error (the harness captures `eprintln!`).
pub fn note(line: &str) {
    use std::io::Write as _;
    let _ = writeln!(std::io::stderr(), "{line}");
}
