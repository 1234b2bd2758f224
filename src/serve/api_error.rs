//! Every error the server answers with: an HTTP status and a JSON body
//! `{"error": message, "kind": …, "line": …, "column": …, "field": …}`
//! whose message is the one the CLI prints for the same scene text
//! (`file:line: field `x`: what is wrong`). No error reaches a client as a
//! dropped connection.

use crate::numeric::readable_numbers;
use crate::scene::SceneError;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde_json::json;

/// A failed request: its status and what to tell the client.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    /// HTTP status.
    pub status: StatusCode,
    /// Short machine-readable kind: `scene`, `busy`, `superseded`,
    /// `cancelled`, `budget`, `too_large`, `bad_request`, `not_found`,
    /// `internal`.
    pub kind: &'static str,
    /// What the CLI would print.
    pub message: String,
    /// 1-based line of the scene text the error is about, if known.
    pub line: Option<usize>,
    /// 1-based column, for syntax errors.
    pub column: Option<usize>,
    /// Dotted scene field, e.g. `path.pitch`.
    pub field: Option<String>,
}

impl ApiError {
    /// An error with no place in a scene.
    pub fn new(status: StatusCode, kind: &'static str, message: impl Into<String>) -> Self {
        Self {
            status,
            kind,
            message: message.into(),
            line: None,
            column: None,
            field: None,
        }
    }

    /// The JSON body.
    pub fn body(&self) -> serde_json::Value {
        json!({
            "error": self.message,
            "kind": self.kind,
            "line": self.line,
            "column": self.column,
            "field": self.field,
        })
    }
}

impl From<SceneError> for ApiError {
    fn from(e: SceneError) -> Self {
        let message = readable_numbers(&e.to_string());
        match e {
            SceneError::Syntax { line, col, .. } => Self {
                line: Some(line),
                column: Some(col),
                ..Self::new(StatusCode::UNPROCESSABLE_ENTITY, "scene", message)
            },
            SceneError::Invalid { line, field, .. } => Self {
                line,
                field: Some(field),
                ..Self::new(StatusCode::UNPROCESSABLE_ENTITY, "scene", message)
            },
            SceneError::Cancelled { .. } => Self::new(StatusCode::CONFLICT, "cancelled", message),
            SceneError::Io { .. } => Self::new(StatusCode::INTERNAL_SERVER_ERROR, "io", message),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (self.status, axum::Json(self.body())).into_response()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scene_error_keeps_its_line_and_field() {
        let text = "Scene(\n  path: Spiral(pitch: -1.0),\n  head: (start: Turn(16.0)),\n  time: (start: 0.0, end: 1.0, step: 1.0),\n  study: Trajectory(report_times: [0.0]),\n)";
        let e = crate::scene::parse_scene(text, "x.ron").unwrap_err();
        let api = ApiError::from(e);
        assert_eq!(api.status, StatusCode::UNPROCESSABLE_ENTITY);
        assert_eq!(api.field.as_deref(), Some("path.pitch"));
        assert_eq!(api.line, Some(2));
        assert!(
            api.message.starts_with("x.ron:2: field `path.pitch`"),
            "{}",
            api.message
        );
    }
}
