//! Progress bars and spinners on stderr, hidden with `--quiet` or when
//! stdout is not a terminal.

use crate::cancel::CancelToken;
use crate::output::Report;
use crate::run::{run_engine_with_progress, EngineFigures};
use crate::scene::{Scene, SceneError, Study};
use indicatif::ProgressBar;

/// A progress bar on stderr, hidden with `--quiet` or when stdout is not a
/// terminal.
pub(super) fn progress(total: u64, what: &str, quiet: bool) -> ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stdout().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    let style = indicatif::ProgressStyle::with_template(&format!("{{bar:40}} {{pos}}/{{len}} {what} ({{eta}} left)"))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}

/// A spinner on stderr that ticks by itself, hidden like [`progress`].
pub(super) fn spinner(message: &str, quiet: bool) -> ProgressBar {
    let bar = progress(0, "", quiet);
    if !bar.is_hidden() {
        bar.set_style(indicatif::ProgressStyle::default_spinner());
        bar.set_message(message.to_string());
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
    }
    bar
}

/// A progress bar over `scene`'s time span for the engine (a spinner
/// while a contact search runs), and the callback that moves it.
pub(super) fn engine_bar(scene: &Scene, quiet: bool) -> (ProgressBar, impl Fn(f64) + '_) {
    let (t0, t1) = (scene.times[0], scene.t_end);
    let bar = progress(1000, &format!("‰ of {} simulated by the engine", scene.stem), quiet);
    if matches!(scene.study, Study::FirstContact { .. }) {
        bar.set_message("searching for the first contact");
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
    }
    let span = (t1 - t0).max(1e-300);
    let moved = bar.clone();
    (bar, move |t| moved.set_position((1000.0 * (t - t0) / span) as u64))
}

/// Runs the engine model on `scene` with a progress bar over its time span.
pub(super) fn engine_with_bar(scene: &Scene, quiet: bool) -> Result<(Report, EngineFigures), SceneError> {
    let (bar, moved) = engine_bar(scene, quiet);
    let result = run_engine_with_progress(scene, &moved, &CancelToken::default());
    bar.finish_and_clear();
    result
}
