//! One short function per command: parse what clap left, call the library,
//! print. The work is in `run`, `sweep` and `output`, where tests and
//! benches reach it.

use super::progress::{engine_bar, engine_with_bar, progress, spinner};
use super::{FileFlags, Model};
use crate::cancel::CancelToken;
use crate::numeric::readable;
use crate::output::{
    analytic_check_warning, animation_html, check_name, check_out_folder, comparison_files, contact_disagreement,
    dragon_picture, human_comparison, human_summary, json_value, output_file_target, report_animation, scene_files,
    summary_json, table_contact_warning, write_output_file, write_report, write_reports, Animation, AnimationModel,
    DragonPicture, FileOptions, ImageFormat, ReportFolder, DEFAULT_PICTURE_SIZE,
};
use crate::run::{check_engine_cost, compare_scene, run_analytic, state_at};
use crate::scene::{load_scene, read_scene_file, Override, Scene};
use crate::sweep::{grid_size, sweep_to_folder, ShardSpec, SweepDone};
use anyhow::Context;
use std::path::{Path, PathBuf};

/// Checks every scene's output names and (for the engine) cost before any
/// run: no scene runs unless all can be written.
fn check_scenes(loaded: &[Scene], out: &Path, model: Model) -> anyhow::Result<()> {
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
    Ok(())
}

/// `run`: every scene, then every folder at once.
pub(super) fn run(
    scenes: &[PathBuf],
    out: &Path,
    model: Model,
    flags: FileFlags,
    json: bool,
    quiet: bool,
) -> anyhow::Result<()> {
    check_out_folder(out).context("--out")?;
    let loaded = scenes.iter().map(|p| load_scene(p)).collect::<Result<Vec<_>, _>>()?;
    check_scenes(&loaded, out, model)?;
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
        let options = FileOptions::with_flags(&report.outputs, flags.labels, flags.pictures, flags.animate);
        let files = scene_files(&report, Some(scene.path.as_ref()), options)
            .with_context(|| format!("writing the output of {}", scene.file))?;
        outputs.push((report, files));
    }
    // All folders at once: none is replaced unless every one is complete.
    let folders: Vec<ReportFolder> = outputs
        .iter_mut()
        .map(|(report, files)| (report.scene.clone(), std::mem::take(files)))
        .collect();
    let dirs = write_reports(out, &folders).context("writing the output")?;
    for (((report, _), dir), scene) in outputs.iter().zip(dirs).zip(&loaded) {
        // A warning, so even with --quiet.
        if let Some(warning) = table_contact_warning(report, &scene.file) {
            eprintln!("{warning}");
        }
        if let Some(warning) = analytic_check_warning(report, &scene.file) {
            eprintln!("{warning}");
        }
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

/// `compare`: both models on the same samples, into `OUT/STEM-compare/`.
pub(super) fn compare(scene: &Path, out: &Path, json: bool, quiet: bool) -> anyhow::Result<()> {
    check_out_folder(out).context("--out")?;
    let scene = load_scene(scene)?;
    let name = format!("{}-compare", scene.stem);
    check_name(&name).with_context(|| format!("{}: its output folder {}", scene.file, name))?;
    check_engine_cost(&scene)?;
    let (bar, moved) = engine_bar(&scene, quiet);
    let result = compare_scene(&scene, &moved, &CancelToken::default());
    bar.finish_and_clear();
    let c = result?;
    let files = comparison_files(&c.summary, &c.comparison).context("writing the comparison")?;
    let dir = write_report(out, &name, &files).context("writing the output")?;
    if !quiet {
        eprintln!("{}\n  written to {}", human_comparison(&c.summary), dir.display());
    }
    // Said even with --quiet: the two answers to question 2 differ.
    if let Some(warning) = contact_disagreement(&c.summary) {
        eprintln!("{warning}");
    }
    if json {
        println!("{}", json_value(&c.summary));
    }
    Ok(())
}

/// `render`: the dragon at one time, or at the first contact.
pub(super) fn render(scene: &Path, time: Option<f64>, out: &Path) -> anyhow::Result<()> {
    let format = ImageFormat::from_path(out)
        .with_context(|| format!("--out {}: the picture's name must end in .svg or .png", out.display()))?;
    output_file_target(out, &[scene]).context("--out")?;
    let scene = load_scene(scene)?;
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
            (state_at(&scene, t)?, None)
        }
        None => {
            let report = run_analytic(&scene)?;
            match report.contact {
                Some(c) => (c.state, Some(c.boards)),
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
    write_output_file(out, &bytes).context("writing the picture")?;
    eprintln!("t = {} s drawn to {}", state.t, out.display());
    Ok(())
}

/// `animate`: the page that plays a scene (with the engine over it).
pub(super) fn animate(scene: &Path, out: &Path, engine: bool) -> anyhow::Result<()> {
    if !out.extension().is_some_and(|e| e.eq_ignore_ascii_case("html")) {
        anyhow::bail!("--out {}: the page's name must end in .html", out.display());
    }
    output_file_target(out, &[scene]).context("--out")?;
    let scene = load_scene(scene)?;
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
    write_output_file(out, html.as_bytes()).context("writing the animation")?;
    eprintln!("{} samples animated in {}", report.states.len(), out.display());
    Ok(())
}

/// `sweep`: one scene over a grid (or one shard of it), into `OUT/STEM-sweep/`.
pub(super) fn sweep(
    scene: &Path,
    sets: &[Override],
    out: &Path,
    shard: Option<ShardSpec>,
    resume: bool,
    print: bool,
    quiet: bool,
) -> anyhow::Result<()> {
    check_out_folder(out).context("--out")?;
    let total = grid_size(sets)?;
    let shard = shard
        .map(|s| s.resolve(total, &|v| std::env::var(v).ok()))
        .transpose()?;
    let stem = scene
        .file_stem()
        .map_or("scene".into(), |s| s.to_string_lossy().into_owned());
    let name = format!("{stem}-sweep");
    check_name(&name).with_context(|| format!("{}: its output folder {name}", scene.display()))?;
    let file = scene.display().to_string();
    let source = read_scene_file(scene)?;
    let bar = progress(shard.map_or(total, |s| s.len(total)) as u64, "grid points", quiet);
    let done = sweep_to_folder(&source, &file, sets, &out.join(&name), shard, resume, &|n| bar.inc(n))?;
    bar.finish_and_clear();
    match done {
        SweepDone::Shard(run) => eprintln!(
            "{} grid points in {} ({} found written)",
            run.points,
            run.path.display(),
            run.resumed
        ),
        SweepDone::Whole { run, csv } => {
            eprintln!(
                "{} grid points written to {}",
                run.points,
                out.join(&name).join("sweep.csv").display()
            );
            if print {
                print!("{}", String::from_utf8_lossy(&csv));
            }
        }
    }
    Ok(())
}

/// `sweep-merge`: the shards of a sweep folder into its `sweep.csv` and `sweep.svg`.
pub(super) fn sweep_merge(folder: &Path, print: bool) -> anyhow::Result<()> {
    let merged = crate::sweep::sweep_merge(folder)?;
    eprintln!(
        "{} shards, {} grid points merged into {}",
        merged.shards,
        merged.points,
        folder.join("sweep.csv").display()
    );
    if print {
        print!("{}", String::from_utf8_lossy(&merged.csv));
    }
    Ok(())
}
