//! `towline`: towed cables in the flow field of the vehicle that tows them.
//!
//! Exit codes: 0 success, 1 a run failed (diverged, did not converge, could not write), 2 bad
//! input (the message names the file, key, value and rule), 130 interrupted (SIGINT/SIGTERM;
//! unfinished outputs removed).

mod cli;
mod completions;
mod flow;
mod foam;
mod geometry;
mod outputs;
mod progress;
mod run;
mod study;
mod sweep;

use clap::Parser;
use std::process::ExitCode;

/// What went wrong, sorted by exit code.
#[derive(Debug)]
pub enum Failure {
    /// Bad input: exit 2, nothing written.
    BadInput(String),
    /// The run failed: exit 1.
    RunFailed(String),
}

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    if let Some(n) = args.threads {
        if let Err(e) = towline_app::threads::use_threads(n) {
            eprintln!("towline: run failed: {e}");
            return ExitCode::from(1);
        }
    }
    // Ctrl-C or SIGTERM: remove this process's unfinished outputs (staging folders, temporary
    // files) before exiting, so an interrupted command leaves nothing behind (docs/outputs.md).
    let _ = ctrlc::set_handler(|| {
        let removed = towline_io::output::temporary::remove_unfinished();
        eprintln!("towline: interrupted; {} unfinished output(s) removed, nothing written", removed.len());
        std::process::exit(130);
    });
    let result = match args.command {
        cli::Command::Run(r) => run::run(&r),
        cli::Command::Sweep(a) => sweep::run(&a),
        cli::Command::Study(a) => study::run(&a),
        cli::Command::Report(a) => {
            towline_app::report::write_report(&a.dir).map(|p| println!("report in {}", p.display())).map_err(outputs::failure)
        }
        cli::Command::Geometry(g) => geometry::run(&g),
        cli::Command::Flow(f) => flow::run(&f),
        cli::Command::Foam(f) => foam::run(&f),
        cli::Command::Completions { shell } => completions::completions(shell),
        cli::Command::Man => completions::man(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::BadInput(m)) => {
            eprintln!("towline: bad input: {m}");
            ExitCode::from(2)
        }
        Err(Failure::RunFailed(m)) => {
            eprintln!("towline: run failed: {m}");
            ExitCode::from(1)
        }
    }
}
