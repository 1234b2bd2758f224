//! The command line: parse, load and check every scene, run, then write.
//! Nothing is written unless every scene ran.

use crate::analytic::{AnalyticModel, HeadMotion};
use crate::compare::{compare_states, comparison_csv, locate};
use crate::numeric::{readable, readable_numbers};
use crate::output::{
    animation_html, check_name, check_out_folder, dragon_picture, error_plot, file_target, human_summary,
    report_animation, scene_files, summary_json, write_file_atomic, write_report, write_reports, Animation,
    AnimationModel, DragonPicture, FileOptions, ImageFormat, ReportFolder, DEFAULT_PICTURE_SIZE,
};
use crate::run::{check_engine_cost, run_analytic, run_engine_with_progress};
use crate::scene::{load_scene, parse_set, read_scene_file, Labels, Override};
use crate::sweep::{grid_size, sweep, sweep_csv, sweep_figure};
use anyhow::Context;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// benchdragon: the bench dragon on its path, by an analytic model and a
/// rapier2d engine model.
#[derive(Debug, Parser)]
#[command(version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run scenes and write their results into OUT/STEM/ (STEM: the scene
    /// file's name without .ron).
    Run {
        /// Scene files (RON).
        #[arg(required = true)]
        scenes: Vec<PathBuf>,
        /// Output folder.
        #[arg(long, short)]
        out: PathBuf,
        /// Also print each scene's summary to stdout as one JSON line.
        #[arg(long)]
        json: bool,
        /// Label language of the contest workbooks (overrides the scene's).
        #[arg(long, value_enum)]
        labels: Option<Labels>,
        /// No human summary on stderr.
        #[arg(long, short)]
        quiet: bool,
        /// Which model runs the scenes.
        #[arg(long, value_enum, default_value_t = Model::Analytic)]
        model: Model,
        /// Also draw pictures in this format: the dragon at the start and at
        /// the end (or the first contact, the pair in red), trajectories of
        /// the report handles and every handle's speed.
        #[arg(long, value_enum)]
        pictures: Option<ImageFormat>,
        /// Also write animation.html, a self-contained page that plays the run.
        #[arg(long)]
        animate: bool,
    },
    /// Draw the dragon of a scene at one time as an SVG or PNG picture.
    Render {
        /// Scene file (RON).
        scene: PathBuf,
        /// Time (s); default: the first contact of a contact study (the pair
        /// in red), else the scene's start.
        #[arg(long = "at", short = 't', visible_alias = "time")]
        time: Option<f64>,
        /// Picture file; its extension (.svg or .png) chooses the format.
        #[arg(long, short)]
        out: PathBuf,
    },
    /// Write the animation page of a scene: one HTML file that plays it.
    Animate {
        /// Scene file (RON).
        scene: PathBuf,
        /// HTML file to write.
        #[arg(long, short)]
        out: PathBuf,
        /// Also run the engine model and draw it over the analytic one.
        #[arg(long)]
        engine: bool,
    },
    /// Run a scene with both models on the same samples and measure the
    /// difference; writes OUT/STEM-compare/ (STEM: the scene file's name
    /// without .ron).
    Compare {
        /// Scene file (RON).
        scene: PathBuf,
        /// Output folder.
        #[arg(long, short)]
        out: PathBuf,
        /// Also print the summary to stdout as one JSON line.
        #[arg(long)]
        json: bool,
    },
    /// Run one scene over a grid of values in parallel; writes
    /// OUT/STEM-sweep/sweep.csv (STEM: the scene file's name without .ron).
    Sweep {
        /// Scene file (RON).
        scene: PathBuf,
        /// FIELD=START:END:STEP, FIELD=A,B,C or FIELD=VALUE, e.g.
        /// path.pitch=0.40:0.60:0.01; repeat for a grid.
        #[arg(long = "set", required = true, value_parser = parse_set)]
        sets: Vec<Override>,
        /// Output folder.
        #[arg(long, short)]
        out: PathBuf,
        /// Also print the sweep's CSV to stdout.
        #[arg(long)]
        print: bool,
        /// No progress bar.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Serve the live formation explorer: a local page that reruns a scene
    /// at every edit and draws it; prints the URL to open.
    Serve {
        /// Scene files, or folders of them, offered on the page (the only
        /// files the server reads; it writes none).
        scenes: Vec<PathBuf>,
        /// Address to listen on; another than 127.0.0.1 lets other machines in.
        #[arg(long, default_value = "127.0.0.1")]
        host: std::net::IpAddr,
        /// Port (0: a free one).
        #[arg(long, default_value_t = 0)]
        port: u16,
    },
}

/// The models.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Model {
    /// Root finding on the path (exact to round-off).
    Analytic,
    /// rapier2d rigid bodies and joints.
    Engine,
}

/// A progress bar on stderr, hidden with `--quiet` or when stdout is not a
/// terminal.
fn progress(total: u64, what: &str, quiet: bool) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if quiet || !std::io::stdout().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(total);
    let style = indicatif::ProgressStyle::with_template(&format!("{{bar:40}} {{pos}}/{{len}} {what} ({{eta}} left)"))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}

/// A spinner on stderr that ticks by itself, hidden like [`progress`].
fn spinner(message: &str, quiet: bool) -> indicatif::ProgressBar {
    let bar = progress(0, "", quiet);
    if !bar.is_hidden() {
        bar.set_style(indicatif::ProgressStyle::default_spinner());
        bar.set_message(message.to_string());
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
    }
    bar
}

/// A figure of a report by its key (`null` when the report has none).
fn figure(report: &crate::output::Report, key: &str) -> serde_json::Value {
    report
        .figures
        .iter()
        .find(|(k, _)| k == key)
        .map_or(serde_json::Value::Null, |(_, v)| v.clone())
}

/// Runs the engine model on `scene` with a progress bar over its time span
/// (a spinner while a contact search runs).
fn engine_with_bar(
    scene: &crate::scene::Scene,
    quiet: bool,
) -> Result<(crate::output::Report, crate::run::EngineFigures), crate::scene::SceneError> {
    let (t0, t1) = (scene.times[0], scene.t_end);
    let bar = progress(1000, &format!("‰ of {} simulated by the engine", scene.stem), quiet);
    if matches!(scene.study, crate::scene::Study::FirstContact { .. }) {
        bar.set_message("searching for the first contact");
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
    }
    let span = (t1 - t0).max(1e-300);
    let result = run_engine_with_progress(
        scene,
        &|t| bar.set_position((1000.0 * (t - t0) / span) as u64),
        &crate::cancel::CancelToken::default(),
    );
    bar.finish_and_clear();
    result
}

/// An error as the binary prints it: its chain of causes joined by `: `
/// (as anyhow's `{:#}`), less any cause whose text the message before it
/// already ends with (an I/O error whose reason is part of its message and
/// also its source), with numbers of more than 20 digits in exponent form
/// ([`readable_numbers`]), wherever the message was formatted.
pub fn error_message(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let m = cause.to_string();
        if !text.is_empty() && text.ends_with(&m) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&m);
    }
    readable_numbers(&text)
}

/// Runs the command line; errors carry their context for `main` to print.
pub fn run() -> anyhow::Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Run {
            scenes,
            out,
            json,
            labels,
            quiet,
            model,
            pictures,
            animate,
        } => {
            check_out_folder(&out).context("--out")?;
            let loaded = scenes.iter().map(|p| load_scene(p)).collect::<Result<Vec<_>, _>>()?;
            // Every output name, and the engine's cost, before any run.
            for (i, scene) in loaded.iter().enumerate() {
                check_name(&scene.stem)
                    .with_context(|| format!("{}: its output folder {}/{}", scene.file, out.display(), scene.stem))?;
                if let Some(other) = loaded[..i].iter().find(|o| o.stem == scene.stem) {
                    anyhow::bail!(
                        "scenes {} and {} would both write {}: rename one of them",
                        other.file,
                        scene.file,
                        out.join(&scene.stem).display()
                    );
                }
                if let Some(x) = &scene.outputs.xlsx {
                    check_name(&format!("{x}.xlsx")).map_err(|e| scene.error("outputs.xlsx", e))?;
                }
                if model == Model::Engine {
                    check_engine_cost(scene)?;
                }
            }
            let mut outputs = Vec::new();
            for scene in &loaded {
                let report = match model {
                    Model::Analytic => {
                        // Most scenes take milliseconds; studies (question 4's
                        // shortening study, say) take seconds: show a spinner.
                        let bar = spinner(
                            &format!("{}: running the {} study", scene.stem, scene.study.kind()),
                            quiet,
                        );
                        let report = run_analytic(scene);
                        bar.finish_and_clear();
                        report?
                    }
                    Model::Engine => engine_with_bar(scene, quiet)?.0,
                };
                let options = FileOptions {
                    labels: labels.unwrap_or(report.outputs.labels),
                    pictures: pictures.or(report.outputs.pictures),
                    animation: animate || report.outputs.animation,
                };
                let files = scene_files(&report, Some(scene.path.as_ref()), options)
                    .with_context(|| format!("writing the output of {}", scene.file))?;
                outputs.push((report, files));
            }
            // All folders at once: none is replaced unless every one is complete.
            let folders: Vec<ReportFolder> = outputs
                .iter_mut()
                .map(|(report, files)| (report.scene.clone(), std::mem::take(files)))
                .collect();
            let dirs = write_reports(&out, &folders).context("writing the output")?;
            for ((report, _), dir) in outputs.iter().zip(dirs) {
                if !quiet {
                    eprint!("{}", human_summary(report));
                    eprintln!("  written to {}", dir.display());
                }
                if json {
                    println!("{}", summary_json(report));
                }
            }
            Ok(())
        }
        Command::Compare { scene, out, json } => {
            check_out_folder(&out).context("--out")?;
            let scene = load_scene(&scene)?;
            let name = format!("{}-compare", scene.stem);
            check_name(&name).with_context(|| format!("{}: its output folder {}", scene.file, name))?;
            check_engine_cost(&scene)?;
            let analytic = run_analytic(&scene)?;
            let (engine, figures) = engine_with_bar(&scene, false)?;
            // Compare at the instants both runs hold.
            let common: Vec<_> = analytic
                .states
                .iter()
                .filter_map(|a| {
                    engine
                        .states
                        .iter()
                        .find(|e| (e.t - a.t).abs() < 1e-9)
                        .map(|e| (a.clone(), e.clone()))
                })
                .collect();
            let (a, e): (Vec<_>, Vec<_>) = common.into_iter().unzip();
            let c = compare_states(&a, &e);
            let path = scene.path.as_ref();
            let worst_position = c.worst_position.and_then(|r| locate(path, &a, &r, r.position_error));
            let worst_speed = c.worst_speed.and_then(|r| locate(path, &a, &r, r.speed_error.abs()));
            let summary = serde_json::json!({
                "scene": scene.stem,
                "study": scene.study.kind(),
                "samples": c.per_time.len(),
                "max_position_error": c.max_position_error,
                "rms_position_error": c.rms_position_error,
                "max_speed_error": c.max_speed_error,
                "max_position_error_at": worst_position,
                "max_speed_error_at": worst_speed,
                "engine_sweeps": {
                    "raised_steps": figures.sweeps.raised_steps,
                    "raises": figures.sweeps.raises,
                    "max_per_substep": figures.sweeps.max_used,
                },
                "max_joint_error": figures.max_joint_error,
                "max_path_error": figures.max_path_error,
                "engine_steps": figures.steps,
                "engine_step_hz": scene.engine.step_hz,
                "analytic_min_pitch": figure(&analytic, "min_pitch"),
                "engine_min_pitch_check": {
                    "confirms": figure(&engine, "engine_confirms"),
                    "margin": figure(&engine, "engine_margin"),
                    "above": figure(&engine, "engine_above"),
                    "below": figure(&engine, "engine_below"),
                },
                "analytic_max_head_speed": figure(&analytic, "max_head_speed"),
                "engine_max_head_speed": figure(&engine, "max_head_speed"),
                "engine_peak_speed_ratio": figure(&engine, "peak_speed_ratio"),
                "engine_peak_handle": figure(&engine, "peak_handle"),
                "analytic_collision_time": analytic.contact.as_ref().map(|c| c.time),
                "engine_collision_time": engine.contact.as_ref().map(|c| c.time),
                "analytic_colliding_boards": analytic.contact.as_ref().map(|c| [c.boards.0, c.boards.1]),
                "engine_colliding_boards": engine.contact.as_ref().map(|c| [c.boards.0, c.boards.1]),
            });
            let mut files = vec![(
                "comparison.csv".to_string(),
                comparison_csv(&c).context("writing comparison.csv")?,
            )];
            let pos: Vec<(f64, f64)> = c.per_time.iter().map(|&(t, p, _)| (t, p)).collect();
            let speed: Vec<(f64, f64)> = c.per_time.iter().map(|&(t, _, v)| (t, v)).collect();
            if pos.iter().any(|p| p.1 > 0.0) {
                files.push((
                    "error.svg".to_string(),
                    error_plot(&pos, &speed, ImageFormat::Svg, (1000, 600)).context("drawing error.svg")?,
                ));
            }
            let mut bytes = serde_json::to_vec_pretty(&summary).context("writing summary.json")?;
            bytes.push(b'\n');
            files.push(("summary.json".to_string(), bytes));
            let dir = write_report(&out, &name, &files).context("writing the output")?;
            let at = worst_position.map_or(String::new(), |w| {
                format!(
                    " at t = {} s, handle {}, s = {:.3} m (curvature {:.4} 1/m{})",
                    w.t,
                    w.handle,
                    w.s,
                    w.curvature,
                    if w.curvature_jump_nearby > 1e-3 {
                        format!(", a jump of {:.4} 1/m within 1.65 m", w.curvature_jump_nearby)
                    } else {
                        String::new()
                    }
                )
            });
            eprintln!(
                "{}: engine vs analytic over {} samples: max position error {:.3e} m{at} (rms {:.3e} m), \
                 max speed error {:.3e} m/s, max joint error {:.3e} m; written to {}",
                scene.stem,
                c.per_time.len(),
                c.max_position_error,
                c.rms_position_error,
                c.max_speed_error,
                figures.max_joint_error,
                dir.display()
            );
            if json {
                println!("{summary}");
            }
            Ok(())
        }
        Command::Render { scene, time, out } => {
            let format = ImageFormat::from_path(&out)
                .with_context(|| format!("--out {}: the picture's name must end in .svg or .png", out.display()))?;
            file_target(&out).context("--out")?;
            let scene = load_scene(&scene)?;
            let (state, highlight) = match time {
                Some(t) => {
                    let (t0, t1) = (scene.times[0], scene.t_end);
                    if !(t >= t0 && t <= t1) {
                        anyhow::bail!(
                            "--at {}: must be a time in the scene's span, {}..={} s (time.start..=time.end of {})",
                            readable(t),
                            readable(t0),
                            readable(t1),
                            scene.file
                        );
                    }
                    let head = HeadMotion::new(
                        scene.path.as_ref(),
                        scene.head_q0,
                        scene.head_speed,
                        scene.integrator,
                        t0,
                        t1,
                    );
                    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head);
                    let st = model.state(t).map_err(|e| crate::run::model_error(&scene, e))?;
                    (st, None)
                }
                None => {
                    let report = run_analytic(&scene)?;
                    match report.contact {
                        Some(c) => (c.state, Some((c.boards.0 - 1, c.boards.1 - 1))),
                        None => (
                            report.states.into_iter().next().context("the scene has no samples")?,
                            None,
                        ),
                    }
                }
            };
            let picture = DragonPicture {
                path: Some(scene.path.as_ref()),
                highlight,
                title: Some(&scene.name),
                ..DragonPicture::new(&scene.dragon, &state)
            };
            let bytes = dragon_picture(&picture, format, DEFAULT_PICTURE_SIZE).context("drawing the picture")?;
            write_file_atomic(&out, &bytes).context("writing the picture")?;
            eprintln!("t = {} s drawn to {}", state.t, out.display());
            Ok(())
        }
        Command::Animate { scene, out, engine } => {
            file_target(&out).context("--out")?;
            let scene = load_scene(&scene)?;
            if engine {
                check_engine_cost(&scene)?;
            }
            let report = run_analytic(&scene)?;
            let html = if engine {
                let (eng, _) = engine_with_bar(&scene, false)?;
                let models = [AnimationModel::from_report(&report), AnimationModel::from_report(&eng)];
                animation_html(&Animation {
                    path: Some(scene.path.as_ref()),
                    ..Animation::new(&report.name, &report.dragon, &models)
                })
            } else {
                report_animation(&report, Some(scene.path.as_ref()))
            }
            .context("making the animation")?;
            write_file_atomic(&out, html.as_bytes()).context("writing the animation")?;
            eprintln!("{} samples animated in {}", report.states.len(), out.display());
            Ok(())
        }
        Command::Sweep {
            scene,
            sets,
            out,
            print,
            quiet,
        } => {
            check_out_folder(&out).context("--out")?;
            let total = grid_size(&sets)?;
            let stem = scene
                .file_stem()
                .map_or("scene".into(), |s| s.to_string_lossy().into_owned());
            let name = format!("{stem}-sweep");
            check_name(&name).with_context(|| format!("{}: its output folder {name}", scene.display()))?;
            let file = scene.display().to_string();
            let source = read_scene_file(&scene)?;
            let bar = progress(total as u64, "grid points", quiet);
            let points = sweep(&source, &file, &sets, &|| bar.inc(1))?;
            bar.finish_and_clear();
            let csv = sweep_csv(&points).context("writing sweep.csv")?;
            let mut files = vec![("sweep.csv".to_string(), csv.clone())];
            if points.len() > 1 {
                files.push((
                    "sweep.svg".to_string(),
                    sweep_figure(&points).context("drawing sweep.svg")?,
                ));
            }
            let dir = write_report(&out, &name, &files).context("writing the output")?;
            eprintln!(
                "{} grid points written to {}",
                points.len(),
                dir.join("sweep.csv").display()
            );
            if print {
                print!("{}", String::from_utf8_lossy(&csv));
            }
            Ok(())
        }
        Command::Serve { scenes, host, port } => crate::serve::serve(crate::serve::ServeOptions {
            scenes,
            host,
            port,
            ..Default::default()
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, thiserror::Error)]
    #[error("scratch.png: {source}")]
    struct Repeats {
        source: std::io::Error,
    }

    #[test]
    fn a_reason_already_in_the_message_is_not_repeated() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "No such file or directory (os error 2)");
        let e = anyhow::Error::new(Repeats { source: io }).context("drawing the pictures");
        assert_eq!(
            error_message(&e),
            "drawing the pictures: scratch.png: No such file or directory (os error 2)"
        );
        let e = anyhow::anyhow!("pitch {} m", 1e300).context("--set path.pitch");
        assert_eq!(error_message(&e), "--set path.pitch: pitch 1e300 m");
    }
}
