//! `roadgrip`: the umbrella command. Each stage is a subcommand with the same arguments as its
//! own binary; `roadgrip run [SCENARIO.ron]` chains every stage that exists on a scenario (the
//! embedded default when none is given) into a fresh run directory; `roadgrip sweep STUDY.ron`
//! runs a parameter study on this machine or as a Slurm job array (crate roadgrip-chain).

use clap::{Parser, Subcommand};
use roadgrip_chain::study::{self, file::SlurmResources, Backend, SweepOptions};
use roadgrip_chain::ChainError;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "roadgrip",
    version,
    about = "A pneumatic tire on a real asphalt surface, dry and wet"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Tire cross-section and 3D mesh with rebar (stage tire-mesh).
    TireMesh(Box<roadgrip_tiremesh::cli::Args>),
    /// Inflate and load the tire on a flat road: footprint, load-deflection (stage tire-static).
    TireStatic(Box<roadgrip_structure::cli::Args>),
    /// Roll the tire on the road (stage tire-roll; `steady`: free rolling, braking, traction,
    /// cornering; `transient`: over a pavement texture in time).
    TireRoll(Box<roadgrip_rolling::cli::Args>),
    /// Heat sources of the rolling tire on the cross-section (stage dissipate).
    Dissipate(Box<roadgrip_dissipation::cli::Args>),
    /// Run the chain of stages on a scenario (default: the embedded PIARC 165R15 case).
    Run {
        /// Scenario file (RON); the embedded default when omitted.
        scenario: Option<PathBuf>,
        /// Run directory; default `runs/<scenario>-<unix time>`.
        #[arg(long)]
        out: Option<PathBuf>,
        /// No progress display (for scripts and CI logs).
        #[arg(long)]
        quiet: bool,
        /// Leave a stage out of the chain (repeatable), e.g. `--skip tire-static --skip
        /// tire-roll --skip tire-roll-transient --skip dissipate --skip hydroplane-tire` for a
        /// quick run; the run record lists it as skipped.
        #[arg(long, value_name = "STAGE")]
        skip: Vec<String>,
    },
    /// The thermo-mechanical loop on a scenario: steady rolling -> dissipate -> tire-heat ->
    /// the rubber at those temperatures -> rolling again, until temperatures and mu_x settle.
    Loop {
        /// Scenario file (RON); the embedded default when omitted.
        scenario: Option<PathBuf>,
        /// Loop directory (created if missing; rerunning resumes at the first incomplete pass).
        #[arg(long)]
        out: PathBuf,
        /// Passes run at most (at least 2).
        #[arg(long, default_value_t = roadgrip_chain::thermo_loop::DEFAULT_MAX_PASSES)]
        max_passes: usize,
        /// Share of the step to the temperature a pass produced that the next pass takes
        /// (0-1; 1: the plain staggered iteration).
        #[arg(long, default_value_t = roadgrip_chain::thermo_loop::DEFAULT_RELAXATION)]
        relaxation: f64,
        /// No progress on stderr.
        #[arg(long)]
        quiet: bool,
        /// Skip the pictures.
        #[arg(long)]
        no_plots: bool,
    },
    /// A parameter study: the cases of STUDY.ron on this machine or as one Slurm job array,
    /// shared upstream work computed once, results.csv, regressions.csv, plots, report.md.
    Sweep(SweepArgs),
    /// One case of a planned study (what each Slurm array task runs).
    #[command(hide = true)]
    SweepCase {
        /// The study directory (holding plan.ron).
        dir: PathBuf,
        /// The case's index in the plan.
        index: usize,
    },
    /// Stage 1: rheometer isotherms -> WLF shift -> Prony series (same as `prony-fit`).
    PronyFit(Box<roadgrip_prony::cli::Args>),
    /// Pavement surface from a mix, a height map, a laser profile or a CT stack.
    PaveSurface(Box<roadgrip_pavement::cli::Args>),
    /// Stage 5: axisymmetric heat transfer of the tire cross-section (tire-heat).
    TireHeat(Box<roadgrip_thermal::Args>),
    /// Stage 6: empirical hydroplaning speeds and the VOF water-film solver.
    Hydroplane(roadgrip_coupling::cli::Args),
}

#[derive(clap::Args)]
struct SweepArgs {
    /// The study file (RON; see docs/studies.md and data/studies/).
    study: PathBuf,
    /// Run the cases on this machine (the default).
    #[arg(long, conflicts_with = "slurm")]
    local: bool,
    /// Submit the cases as one Slurm job array and follow it.
    #[arg(long)]
    slurm: bool,
    /// Cases run at once by --local (default: the number of cores).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    jobs: Option<u32>,
    /// List the cases and the upstream work; run nothing.
    #[arg(long)]
    dry_run: bool,
    /// The study directory (created if missing; rerunning resumes).
    #[arg(long)]
    out: PathBuf,
    /// Slurm partition of the array (overrides the study's `slurm.partition`).
    #[arg(long, requires = "slurm")]
    partition: Option<String>,
    /// Slurm time limit per task, e.g. 00:10:00.
    #[arg(long, requires = "slurm")]
    time: Option<String>,
    /// Slurm CPUs per task.
    #[arg(long, requires = "slurm")]
    cpus_per_task: Option<u32>,
    /// Slurm memory per task, e.g. 2G.
    #[arg(long, requires = "slurm")]
    mem: Option<String>,
    /// No progress display.
    #[arg(long)]
    quiet: bool,
}

fn sweep(a: SweepArgs) -> Result<(), ChainError> {
    let backend = if a.slurm {
        Backend::Slurm(SlurmResources {
            partition: a.partition,
            time: a.time,
            cpus_per_task: a.cpus_per_task,
            mem: a.mem,
        })
    } else {
        Backend::Local {
            jobs: a
                .jobs
                .map_or_else(rayon::current_num_threads, |n| n as usize),
        }
    };
    let outcome = study::sweep(&SweepOptions {
        study: a.study,
        out: a.out.clone(),
        backend,
        dry_run: a.dry_run,
        quiet: a.quiet,
    })?;
    if outcome.failed > 0 {
        return Err(ChainError::Backend(format!(
            "{} of {} cases did not complete (see {})",
            outcome.failed,
            outcome.cases,
            a.out.join("report.md").display()
        )));
    }
    Ok(())
}

fn main() -> ExitCode {
    roadgrip_state::interrupt::install_handler();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run {
            scenario,
            out,
            quiet,
            skip,
        } => roadgrip_chain::run::run(scenario.as_deref(), out, quiet, &skip),
        Command::Loop {
            scenario,
            out,
            max_passes,
            relaxation,
            quiet,
            no_plots,
        } => {
            let opts = roadgrip_chain::thermo_loop::LoopOptions {
                max_passes,
                relaxation,
                quiet,
                plots: !no_plots,
            };
            roadgrip_chain::thermo_loop::run_loop(scenario.as_deref(), &out, &opts).map(|r| {
                println!(
                    "roadgrip loop: settled after {} passes; results in {}",
                    r.passes.len(),
                    out.display()
                );
                if let Ok(s) = roadgrip_chain::summary_file::read(&out.join("summary.csv")) {
                    print!("{}", s.to_screen());
                }
            })
        }
        Command::Sweep(args) => sweep(args),
        Command::SweepCase { dir, index } => {
            study::run_task(&dir, index).and_then(|r| match r.outcome {
                roadgrip_state::RunOutcome::Completed => Ok(()),
                other => Err(ChainError::Backend(format!("case {}: {other:?}", r.id))),
            })
        }
        Command::TireMesh(args) => roadgrip_tiremesh::cli::run(&args)
            .map(|s| print!("{}", s.to_screen()))
            .map_err(|e| ChainError::Stage {
                stage: "tire-mesh".into(),
                message: e.to_string(),
            }),
        Command::TireStatic(args) => {
            roadgrip_structure::cli::run_with(&args, Some(&roadgrip_chain::TireMesher))
                .map(|s| print!("{}", s.to_screen()))
                .map_err(|e| ChainError::Stage {
                    stage: "tire-static".into(),
                    message: e.to_string(),
                })
        }
        Command::TireRoll(args) => roadgrip_rolling::cli::run(&args)
            .map(|(s, _, _)| print!("{}", s.to_screen()))
            .map_err(|e| ChainError::Stage {
                stage: "tire-roll".into(),
                message: e.to_string(),
            }),
        Command::Dissipate(args) => roadgrip_dissipation::run(&args.config(), &args.out)
            .map(|s| print!("{}", s.to_screen()))
            .map_err(|e| ChainError::Stage {
                stage: "dissipate".into(),
                message: e.to_string(),
            }),
        Command::PronyFit(args) => roadgrip_prony::cli::run_and_print(&args)
            .map(|_| ())
            .map_err(|e| ChainError::Stage {
                stage: "prony-fit".into(),
                message: e.to_string(),
            }),
        Command::PaveSurface(args) => roadgrip_pavement::cli::run(&args)
            .map(|s| print!("{}", s.to_screen()))
            .map_err(|e| ChainError::Stage {
                stage: "pave-surface".into(),
                message: e.to_string(),
            }),
        Command::TireHeat(args) => roadgrip_thermal::run(&args)
            .map(|s| print!("{}", s.to_screen()))
            .map_err(|e| ChainError::Stage {
                stage: "tire-heat".into(),
                message: e.to_string(),
            }),
        Command::Hydroplane(args) => roadgrip_coupling::cli::run(&args)
            .map(|s| print!("{}", s.to_screen()))
            .map_err(|e| ChainError::Stage {
                stage: "hydroplane".into(),
                message: e.to_string(),
            }),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("roadgrip: error: {e}");
            ExitCode::FAILURE
        }
    }
}
