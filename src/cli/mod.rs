//! The command line: parse, load and check every scene, run, then write.
//! Nothing is written unless every scene ran.

use crate::numeric::readable_numbers;
use crate::output::{ImageFormat, Labels};
use crate::scene::{parse_set, Override};
use crate::sweep::{parse_shard, ShardSpec};
use clap::{Parser, Subcommand};
use std::path::PathBuf;

mod commands;
mod progress;

/// The run command's flags that choose files beyond the scene's `outputs`.
#[derive(Clone, Copy, Debug)]
pub struct FileFlags {
    /// `--labels`.
    pub labels: Option<Labels>,
    /// `--pictures`.
    pub pictures: Option<ImageFormat>,
    /// `--animate`.
    pub animate: bool,
}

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
        /// No progress bar, and no summary line on stderr.
        #[arg(long, short)]
        quiet: bool,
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
        #[arg(long, conflicts_with = "shard")]
        print: bool,
        /// No progress bar.
        #[arg(long, short)]
        quiet: bool,
        /// Run only shard K of N (K from 1; point i goes to shard i mod N + 1)
        /// into OUT/STEM-sweep/shard-K-of-N.csv; `env/N` takes K from
        /// SLURM_ARRAY_TASK_ID (1 to N) or JOB_COMPLETION_INDEX (0 to N-1).
        /// Merge the shards with `sweep-merge`. See docs/cluster.md.
        #[arg(long, value_parser = parse_shard)]
        shard: Option<ShardSpec>,
        /// Continue a killed sweep or shard from the points already written.
        #[arg(long)]
        resume: bool,
    },
    /// Check the shards in a sweep folder (OUT/STEM-sweep) and write its
    /// sweep.csv and sweep.svg, the bytes the unsharded sweep writes.
    SweepMerge {
        /// The sweep folder, OUT/STEM-sweep.
        folder: PathBuf,
        /// Also print the sweep's CSV to stdout.
        #[arg(long)]
        print: bool,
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
    match Cli::parse().command {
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
            let flags = FileFlags {
                labels,
                pictures,
                animate,
            };
            commands::run(&scenes, &out, model, flags, json, quiet)
        }
        Command::Compare {
            scene,
            out,
            json,
            quiet,
        } => commands::compare(&scene, &out, json, quiet),
        Command::Render { scene, time, out } => commands::render(&scene, time, &out),
        Command::Animate { scene, out, engine } => commands::animate(&scene, &out, engine),
        Command::Sweep {
            scene,
            sets,
            out,
            print,
            quiet,
            shard,
            resume,
        } => commands::sweep(&scene, &sets, &out, shard, resume, print, quiet),
        Command::SweepMerge { folder, print } => commands::sweep_merge(&folder, print),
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
