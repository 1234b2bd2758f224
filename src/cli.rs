//! The command line: parse, load and check every scene, run, then write.
//! Nothing is written unless every scene ran.

use crate::analytic::{AnalyticModel, HeadMotion};
use crate::compare::{compare_states, comparison_csv, locate};
use crate::output::{
    animation_html, dragon_picture, error_plot, human_summary, report_animation, report_files, report_pictures,
    summary_json, write_file_atomic, write_report, Animation, AnimationModel, DragonPicture, ImageFormat,
    DEFAULT_PICTURE_SIZE,
};
use crate::run::{run_analytic, run_engine_with_progress};
use crate::scene::{load_scene, parse_set, Labels, Override};
use crate::sweep::{sweep, sweep_csv, sweep_figure};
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
    let result = run_engine_with_progress(scene, &|t| bar.set_position((1000.0 * (t - t0) / span) as u64));
    bar.finish_and_clear();
    result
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
            let loaded = scenes.iter().map(|p| load_scene(p)).collect::<Result<Vec<_>, _>>()?;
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
                let mut files = report_files(&report, labels.unwrap_or(report.outputs.labels))
                    .with_context(|| format!("preparing the output of {}", scene.file))?;
                let drawable = !report.states.is_empty();
                if let Some(format) = pictures.or(report.outputs.pictures).filter(|_| drawable) {
                    files.extend(
                        report_pictures(&report, Some(scene.path.as_ref()), format)
                            .with_context(|| format!("drawing the pictures of {}", scene.file))?,
                    );
                }
                if (animate || report.outputs.animation) && drawable {
                    let html = report_animation(&report, Some(scene.path.as_ref()))
                        .with_context(|| format!("making the animation of {}", scene.file))?;
                    files.push(("animation.html".to_string(), html.into_bytes()));
                }
                outputs.push((report, files));
            }
            for (report, files) in &outputs {
                let dir = write_report(&out, &report.scene, files)
                    .with_context(|| format!("writing the output of scene {}", report.scene))?;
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
            let scene = load_scene(&scene)?;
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
            let dir = write_report(&out, &format!("{}-compare", scene.stem), &files)?;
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
                .with_context(|| format!("{}: the picture's name must end in .svg or .png", out.display()))?;
            let scene = load_scene(&scene)?;
            let (state, highlight) = match time {
                Some(t) => {
                    let head = HeadMotion::new(
                        scene.path.as_ref(),
                        scene.head_q0,
                        scene.head_speed,
                        scene.integrator,
                        scene.times[0],
                        scene.t_end.max(t),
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
            write_file_atomic(&out, &bytes)?;
            eprintln!("t = {} s drawn to {}", state.t, out.display());
            Ok(())
        }
        Command::Animate { scene, out, engine } => {
            let scene = load_scene(&scene)?;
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
            write_file_atomic(&out, html.as_bytes())?;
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
            let file = scene.display().to_string();
            let source = std::fs::read_to_string(&scene).with_context(|| format!("{file}: cannot read the scene"))?;
            let total = crate::sweep::grid(&sets).len() as u64;
            let bar = progress(total, "grid points", quiet);
            let points = sweep(&source, &file, &sets, &|| bar.inc(1))?;
            bar.finish_and_clear();
            let csv = sweep_csv(&points).context("writing sweep.csv")?;
            let stem = scene
                .file_stem()
                .map_or("scene".into(), |s| s.to_string_lossy().into_owned());
            let mut files = vec![("sweep.csv".to_string(), csv.clone())];
            if points.len() > 1 {
                files.push((
                    "sweep.svg".to_string(),
                    sweep_figure(&points).context("drawing sweep.svg")?,
                ));
            }
            let dir = write_report(&out, &format!("{stem}-sweep"), &files)?;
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
    }
}
