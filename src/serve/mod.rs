//! `benchdragon serve`: a local web server with one page on which a person
//! edits a scene and watches the dragon, its clearances and its speeds
//! change at once (analytic model on every edit), runs the engine on demand
//! with its progress streamed, and downloads the files `run` writes.
//!
//! Layers: `server.rs` binds, accepts and bounds connections; `routes.rs`
//! maps requests to runs; `queue.rs` admits at most one run per core and a
//! bounded queue, cancelling a client's older run; `run_pools.rs` gives each
//! run slot its own rayon pool; `drawing.rs` packs a
//! result into compact binary arrays for the page; `edit_timing.rs` says
//! where an edit's time went (its `Server-Timing` header); `engine_stream.rs` streams
//! an engine run as JSON lines; `results_zip.rs` packs a run's files;
//! `api_error.rs` turns every failure into a JSON body with the CLI's
//! message; `catalog.rs` holds the scene files named on the command line,
//! the only files the server reads. The page's HTML and script live in
//! `assets/`, compiled in.

mod api_error;
mod catalog;
mod drawing;
mod edit_timing;
mod engine_stream;
mod queue;
mod results_zip;
mod routes;
mod run_pools;
mod server;

pub use self::api_error::ApiError;
pub use self::catalog::{Catalog, CatalogEntry};
pub use self::drawing::{drawing_bytes, DRAWING_MAGIC, MAX_DRAWN_FRAMES};
pub use self::edit_timing::EditTiming;
pub use self::queue::{RunQueue, Ticket};
pub use self::results_zip::results_zip;
pub use self::server::{serve, ServeLimits, ServeOptions, Server};
