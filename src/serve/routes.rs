//! The routes: the page and its script, the scene list and texts, and the
//! three runs (an edit's drawing, an engine run's stream, the results zip),
//! every failure a JSON [`ApiError`].
//!
//! | route | answer |
//! |---|---|
//! | `GET /`, `GET /app.js` | the page ([`INDEX_HTML`], [`APP_JS`]) |
//! | `GET /api/scenes` | `[{id, file, stem}]`, the command line's scenes |
//! | `GET /api/scenes/{id}` | that file's text, read now |
//! | `POST /api/run` | scene text → drawing (`drawing.rs`), its phases in `Server-Timing` |
//! | `POST /api/engine` | scene text → engine run's JSON lines |
//! | `POST /api/results` | scene text → zip of the files `run` writes |
//! | `GET /api/status` | runs in flight and the limits |
//!
//! Scene text comes only in request bodies. The header `x-scene: ID` names
//! the catalog file the text was opened from (errors then name that file;
//! otherwise `untitled.ron`); `x-client` names the page, whose newer
//! request cancels its older one.

use super::api_error::ApiError;
use super::catalog::Catalog;
use super::drawing::drawing_bytes;
use super::edit_timing::EditTiming;
use super::engine_stream::engine_response;
use super::queue::RunQueue;
use super::results_zip::results_zip;
use super::server::ServeLimits;
use crate::run::{run_analytic_cancellable, run_analytic_unsearched};
use crate::scene::parse_scene;
use axum::body::Body;
use axum::extract::{Path, State};
use axum::http::{header, HeaderMap, HeaderName, StatusCode};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use futures_util::StreamExt as _;
use serde_json::json;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Instant;

/// The page.
pub const INDEX_HTML: &str = include_str!("assets/index.html");
/// The page's script.
pub const APP_JS: &str = include_str!("assets/app.js");

/// What every request shares.
#[derive(Debug)]
pub(super) struct AppState {
    pub catalog: Catalog,
    pub queue: Arc<RunQueue>,
    pub limits: ServeLimits,
    pub anonymous: AtomicU64,
}

/// The router over `state`, with the body read timeout and the panic
/// catcher (the body cap is [`scene_input`]'s).
pub(super) fn router(state: Arc<AppState>) -> Router {
    let limits = state.limits;
    Router::new()
        .route("/", get(|| async { Html(INDEX_HTML) }))
        .route(
            "/app.js",
            get(|| async { ([(header::CONTENT_TYPE, "text/javascript; charset=utf-8")], APP_JS) }),
        )
        .route("/api/scenes", get(scenes))
        .route("/api/scenes/{id}", get(scene_text))
        .route("/api/status", get(status))
        .route("/api/run", post(run_edit))
        .route("/api/engine", post(run_engine))
        .route("/api/results", post(run_results))
        .fallback(|| async { ApiError::new(StatusCode::NOT_FOUND, "not_found", "no such page") })
        .method_not_allowed_fallback(|| async {
            ApiError::new(StatusCode::METHOD_NOT_ALLOWED, "bad_request", "method not allowed here")
        })
        .with_state(state)
        .layer(tower_http::timeout::RequestBodyTimeoutLayer::new(limits.body_timeout))
        .layer(tower_http::catch_panic::CatchPanicLayer::custom(|_| {
            ApiError::new(
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                "the server panicked answering this request; this is a bug, please report it",
            )
            .into_response()
        }))
}

async fn scenes(State(s): State<Arc<AppState>>) -> Json<serde_json::Value> {
    Json(json!(s.catalog.entries()))
}

async fn scene_text(State(s): State<Arc<AppState>>, Path(id): Path<String>) -> Result<Response, ApiError> {
    let entry = id
        .parse::<usize>()
        .ok()
        .and_then(|i| s.catalog.get(i))
        .ok_or_else(|| ApiError::new(StatusCode::NOT_FOUND, "not_found", format!("no scene {id:?}")))?
        .clone();
    let text = tokio::task::spawn_blocking(move || entry.read())
        .await
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, "internal", e.to_string()))??;
    Ok(([(header::CONTENT_TYPE, "text/plain; charset=utf-8")], text).into_response())
}

async fn status(State(s): State<Arc<AppState>>) -> Json<serde_json::Value> {
    Json(json!({
        "running": s.queue.running(),
        "runs": s.limits.runs,
        "queue": s.limits.queue,
        "body_bytes": s.limits.body_bytes,
    }))
}

/// The scene text of a request and the file name its errors carry. A body
/// announced or found larger than the cap is refused (`too_large`) without
/// reading further; one that does not arrive in time is a `bad_request`.
async fn scene_input(s: &AppState, headers: &HeaderMap, body: Body) -> Result<(String, String), ApiError> {
    let cap = s.limits.body_bytes;
    let too_large = || {
        ApiError::new(
            StatusCode::PAYLOAD_TOO_LARGE,
            "too_large",
            format!("the scene text is larger than the server's cap of {cap} bytes"),
        )
    };
    let announced = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if announced.is_some_and(|n| n > cap as u64) {
        return Err(too_large());
    }
    let mut bytes = Vec::with_capacity(announced.map_or(0, |n| n as usize));
    let mut stream = body.into_data_stream();
    while let Some(chunk) = stream.next().await {
        let chunk = chunk.map_err(|e| {
            ApiError::new(
                StatusCode::BAD_REQUEST,
                "bad_request",
                format!(
                    "the request body could not be read (it must arrive within {} s): {e}",
                    s.limits.body_timeout.as_secs_f64()
                ),
            )
        })?;
        if bytes.len() + chunk.len() > cap {
            return Err(too_large());
        }
        bytes.extend_from_slice(&chunk);
    }
    let file = headers
        .get("x-scene")
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<usize>().ok())
        .and_then(|i| s.catalog.get(i))
        .map_or_else(|| "untitled.ron".to_string(), |e| e.file.clone());
    let text = String::from_utf8(bytes).map_err(|e| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            "bad_request",
            format!(
                "{file}: the scene text is not UTF-8 (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })?;
    Ok((file, text))
}

/// The page's id, or a fresh one for a request without it (so anonymous
/// requests never cancel each other).
fn client(s: &AppState, headers: &HeaderMap) -> String {
    match headers.get("x-client").and_then(|v| v.to_str().ok()) {
        Some(id) if !id.is_empty() => format!("page:{id}"),
        _ => format!("request:{}", s.anonymous.fetch_add(1, Ordering::Relaxed)),
    }
}

async fn run_edit(State(s): State<Arc<AppState>>, headers: HeaderMap, body: Body) -> Result<Response, ApiError> {
    let (file, text) = scene_input(&s, &headers, body).await?;
    let ticket = s.queue.begin(&client(&s, &headers), "edit");
    let asked = Instant::now();
    let (bytes, timing) = s
        .queue
        .run(ticket.token(), s.limits.analytic_budget, move |cancel| {
            let started = Instant::now();
            let scene = parse_scene(&text, &file)?;
            let parsed = Instant::now();
            // The live drawing shows the smallest clearance; the table's
            // contact search is left to the download (its summary.json).
            let report = run_analytic_unsearched(&scene, cancel)?;
            let ran = Instant::now();
            let bytes = drawing_bytes(&scene, &report);
            let timing = EditTiming {
                wait: started - asked,
                parse: parsed - started,
                model: ran - parsed,
                draw: ran.elapsed(),
            };
            Ok((bytes, timing))
        })
        .await?;
    ticket.finish();
    Ok((
        [
            (header::CONTENT_TYPE, "application/octet-stream".to_string()),
            (header::CACHE_CONTROL, "no-store".to_string()),
            (HeaderName::from_static("server-timing"), timing.header_value()),
        ],
        bytes,
    )
        .into_response())
}

async fn run_engine(State(s): State<Arc<AppState>>, headers: HeaderMap, body: Body) -> Result<Response, ApiError> {
    let (file, text) = scene_input(&s, &headers, body).await?;
    let ticket = s.queue.begin(&client(&s, &headers), "engine");
    Ok(engine_response(
        Arc::clone(&s.queue),
        ticket,
        s.limits.engine_budget,
        text,
        file,
    ))
}

async fn run_results(State(s): State<Arc<AppState>>, headers: HeaderMap, body: Body) -> Result<Response, ApiError> {
    let (file, text) = scene_input(&s, &headers, body).await?;
    let ticket = s.queue.begin(&client(&s, &headers), "results");
    let (stem, bytes) = s
        .queue
        .run(ticket.token(), s.limits.analytic_budget, move |cancel| {
            let scene = parse_scene(&text, &file)?;
            let report = run_analytic_cancellable(&scene, cancel)?;
            Ok((scene.stem.clone(), results_zip(&scene, &report)?))
        })
        .await?;
    ticket.finish();
    let safe: String = stem
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    let disposition = format!("attachment; filename=\"{safe}.zip\"");
    Ok((
        [
            (header::CONTENT_TYPE, "application/zip".to_string()),
            (header::CONTENT_DISPOSITION, disposition),
        ],
        bytes,
    )
        .into_response())
}
