//! An engine run on demand, streamed to the page as JSON lines
//! (`application/x-ndjson`): `{"started": {"t0", "t1"}}`, then
//! `{"progress": fraction, "t": s}` at most every per cent of the span,
//! then `{"done": comparison}` or `{"error": {...}}`. The comparison is the
//! `compare` command's: both models at the sample times both hold, their
//! largest and rms position errors and largest speed error, and the error
//! at each sample (at most [`MAX_COMPARED_TIMES`], evenly spread).
//!
//! The response body holds the run's [`Ticket`]: when the client goes away
//! (the page's cancel button aborts the request, or the tab closes) the
//! body is dropped, the ticket cancels the token and the engine stops at
//! its next step, freeing its permit.

use super::api_error::ApiError;
use super::queue::{RunQueue, Ticket};
use crate::output::subsample;
use crate::run::{check_engine_cost, compare_scene, SceneComparison};
use crate::scene::parse_scene;
use axum::body::{Body, Bytes};
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde_json::{json, Value};
use std::cell::Cell;
use std::sync::Arc;
use std::time::Duration;

/// Most per-sample errors sent.
pub const MAX_COMPARED_TIMES: usize = 400;
/// Lines buffered for a slow reader; progress lines beyond are dropped
/// (the final line always waits for room).
const LINES_BUFFERED: usize = 32;

/// Starts the engine run of `text` (named `file`) for `ticket` and answers
/// with its stream.
pub fn engine_response(queue: Arc<RunQueue>, ticket: Ticket, budget: Duration, text: String, file: String) -> Response {
    let (tx, rx) = tokio::sync::mpsc::channel::<String>(LINES_BUFFERED);
    let token = ticket.token().clone();
    tokio::spawn(async move {
        let progress_tx = tx.clone();
        let result = queue
            .run(&token, budget, move |cancel| {
                let scene = parse_scene(&text, &file)?;
                check_engine_cost(&scene)?;
                let (t0, t1) = (scene.times[0], scene.t_end);
                let _ = progress_tx.try_send(line(&json!({"started": {"t0": t0, "t1": t1}})));
                let span = (t1 - t0).max(1e-300);
                let last = Cell::new(f64::NEG_INFINITY);
                let progress = |t: f64| {
                    let f = (t - t0) / span;
                    if f - last.get() >= 0.01 {
                        last.set(f);
                        let _ = progress_tx.try_send(line(&json!({"progress": f, "t": t})));
                    }
                };
                let c = compare_scene(&scene, &progress, cancel)?;
                Ok::<_, ApiError>(comparison(&c))
            })
            .await;
        let last = match result {
            Ok(done) => json!({ "done": done }),
            Err(e) => json!({ "error": e.body() }),
        };
        let _ = tx.send(line(&last)).await;
    });
    let stream = futures_util::stream::unfold((rx, Some(ticket)), |(mut rx, ticket)| async move {
        match rx.recv().await {
            Some(l) => Some((Ok::<_, std::convert::Infallible>(Bytes::from(l)), (rx, ticket))),
            None => {
                if let Some(t) = ticket {
                    t.finish();
                }
                None
            }
        }
    });
    (
        [
            (header::CONTENT_TYPE, "application/x-ndjson"),
            (header::CACHE_CONTROL, "no-store"),
        ],
        Body::from_stream(stream),
    )
        .into_response()
}

fn line(v: &Value) -> String {
    let mut s = v.to_string();
    s.push('\n');
    s
}

/// The `compare` command's summary, with the error at each compared
/// sample (at most [`MAX_COMPARED_TIMES`]).
fn comparison(c: &SceneComparison) -> Value {
    let per_time: Vec<[f64; 3]> = subsample(c.comparison.per_time.len(), MAX_COMPARED_TIMES)
        .into_iter()
        .map(|i| {
            let (t, p, v) = c.comparison.per_time[i];
            [t, p, v]
        })
        .collect();
    let mut v = serde_json::to_value(&c.summary).unwrap_or_else(|e| json!({ "summary_error": e.to_string() }));
    v["per_time"] = json!(per_time);
    v["analytic_contact_time"] = json!(c.analytic.contact.as_ref().map(|c| c.time));
    v["engine_contact_time"] = json!(c.engine.contact.as_ref().map(|c| c.time));
    v
}
