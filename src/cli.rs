//! The command line: parse, load and check every scene, run, then write.
//! Nothing is written unless every scene ran.

use crate::output::{human_summary, report_files, summary_json, write_report};
use crate::run::run_analytic;
use crate::scene::{load_scene, Labels};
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
    /// Run scenes and write their results into OUT/<scene file stem>/.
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
    },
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
        } => {
            let loaded = scenes.iter().map(|p| load_scene(p)).collect::<Result<Vec<_>, _>>()?;
            let mut outputs = Vec::new();
            for scene in &loaded {
                let report = run_analytic(scene)?;
                let files = report_files(&report, labels.unwrap_or(report.outputs.labels))
                    .with_context(|| format!("preparing the output of {}", scene.file))?;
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
    }
}
