//! Command-line arguments (docs/scenario.md).

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// towline — predicts what an underwater towed cable does in the flow field of the vehicle
/// that tows it (lumped-mass cable, Gu & Wang 2024).
#[derive(Debug, Parser)]
#[command(name = "towline", version = towline_app::version::long_version(), about, long_about = None)]
pub struct Cli {
    /// Threads for parallel work (field builds, flow export, sweeps, studies); default one per
    /// core, or RAYON_NUM_THREADS. A study's -j sets its own.
    #[arg(long, global = true, value_name = "N")]
    pub threads: Option<usize>,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate a scenario and write summary.json, final_shape.csv, timeseries.csv and
    /// cable.pvd into the output folder.
    Run(RunArgs),
    /// Run a scenario from many tow points sharing one flow field (default: the paper's twelve).
    Sweep(SweepArgs),
    /// A tow-point study: tow points × conditions × cables × varied keys, in parallel, each run
    /// classified free / transition / attached (docs/study.md). Without STUDY, the paper's study.
    Study(StudyArgs),
    /// Write DIR/report.html for a run's or a study's folder: one self-contained page with the
    /// scenario, the provenance, the tables and the plots (docs/study.md "Report").
    Report(ReportArgs),
    /// Write the vehicle's surface as a watertight, outward-oriented binary STL (body frame of
    /// docs/theory.md, metres), for OpenFOAM's snappyHexMesh and ParaView.
    Geometry(GeometryArgs),
    /// Sample, export or integrate the scenario's flow field.
    #[command(subcommand)]
    Flow(FlowCommand),
    /// Print the shell completion script for SHELL (bash, zsh, fish, elvish, powershell).
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print the man page (roff), e.g. `towline man > towline.1`.
    Man,
    /// OpenFOAM, the high-fidelity flow engine: write a SUBOFF case for a scenario, run it.
    #[command(subcommand)]
    Foam(FoamCommand),
}

/// `towline foam …`
#[derive(Debug, Subcommand)]
pub enum FoamCommand {
    /// Write a complete OpenFOAM case (STL, blockMesh, snappyHexMesh, simpleFoam k-ω SST,
    /// actuation disk, SRFSimpleFoam for turns, forces, probes) for the scenario's vehicle state.
    Case(FoamCaseArgs),
    /// Mesh and solve a case written by `towline foam case`: blockMesh … simpleFoam, serially or
    /// on N MPI ranks, one log per step, resuming after the last finished step.
    Run(FoamRunArgs),
}

/// `towline foam case [SCENARIO] --out DIR [--cells N] [--np N]`
#[derive(Debug, Args)]
pub struct FoamCaseArgs {
    /// Scenario file (TOML). Without it, the bundled default scenario.
    pub scenario: Option<PathBuf>,
    /// The case folder to write (must be empty, new, or an earlier towline case).
    #[arg(long)]
    pub out: PathBuf,
    /// Target cell count: about 20 000 for a smoke test, 1 000 000 for production.
    #[arg(long, default_value_t = 250_000)]
    pub cells: usize,
    /// MPI ranks the case is decomposed for (decomposeParDict, hierarchical).
    #[arg(long, default_value_t = 1)]
    pub np: usize,
    /// Solver iterations (default: the case's 500, ended earlier by the residual controls).
    #[arg(long)]
    pub iterations: Option<usize>,
    /// The MPI launcher for more than one rank: "mpirun" (Open MPI's flags added only when
    /// needed), "srun", or any command with {np} for the rank count; default TOWLINE_MPIRUN,
    /// else mpirun (docs/openfoam.md "MPI").
    #[arg(long, value_name = "CMD")]
    pub mpirun: Option<String>,
    /// Solve the whole domain even when the state is mirror-symmetric (straight running, angle
    /// of attack); by default such a state is solved on the half y ≥ 0 with the centreplane a
    /// symmetry plane (docs/openfoam.md "Symmetric states on the half domain").
    #[arg(long)]
    pub full_mesh: bool,
    /// Override a scenario key, e.g. --set vehicle.speed=3.05.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Write even where the destination holds files towline did not write (docs/outputs.md):
    /// towline then writes beside them and replaces only its own files.
    #[arg(long)]
    pub force: bool,
}

/// `towline foam run DIR [--np N] [--fresh]`
#[derive(Debug, Args)]
pub struct FoamRunArgs {
    /// The case folder.
    pub dir: PathBuf,
    /// MPI ranks (mpirun -np N … -parallel); 1 runs serially.
    #[arg(long, default_value_t = 1)]
    pub np: usize,
    /// Start again from blockMesh instead of resuming after the last finished step.
    #[arg(long)]
    pub fresh: bool,
    /// The MPI launcher for more than one rank: "mpirun" (Open MPI's flags added only when
    /// needed), "srun", or any command with {np} for the rank count; default TOWLINE_MPIRUN,
    /// else mpirun (docs/openfoam.md "MPI").
    #[arg(long, value_name = "CMD")]
    pub mpirun: Option<String>,
    /// No progress display.
    #[arg(long)]
    pub quiet: bool,
}

/// `towline flow …`
#[derive(Debug, Subcommand)]
pub enum FlowCommand {
    /// Velocity relative to the body (body frame) and Cp (the static pressure with the built-in
    /// model) at the points of a CSV file.
    Sample(FlowSampleArgs),
    /// The field on a grid around the vehicle as VTK (.vti image data or .vtu unstructured),
    /// with velocity, vorticity and Cp, for ParaView.
    Export(FlowExportArgs),
    /// The vehicle's resistance (friction and pressure parts) and propeller thrust, as JSON.
    Forces(FlowForcesArgs),
    /// Velocity and vorticity along lines behind the sail at several heights above the hull
    /// top (the paper's Fig. 11), as CSV, and optionally a plot.
    Lines(FlowLinesArgs),
}

/// `towline flow lines SCENARIO --out F.csv [--plot P.svg] [--heights H,H,…]`
#[derive(Debug, Args)]
pub struct FlowLinesArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Output CSV: line,height,x,y,z,u,v,w,vorticity_x,vorticity_y,vorticity_z,vorticity.
    #[arg(long)]
    pub out: PathBuf,
    /// Also draw the vorticity magnitude and |u|/U along each line into this SVG.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Heights above the hull top, m (default 0.03,0.06,0.10,0.15,0.20,0.30).
    #[arg(long, value_delimiter = ',')]
    pub heights: Vec<f64>,
    /// Body-frame x where the lines start, m (default the sail's trailing edge, −1.293).
    #[arg(long, allow_hyphen_values = true)]
    pub from: Option<f64>,
    /// Body-frame x where they end, m (default 1.5 m aft of the start).
    #[arg(long, allow_hyphen_values = true)]
    pub to: Option<f64>,
    /// Points per line (default 301).
    #[arg(long)]
    pub points: Option<usize>,
    /// Override a scenario key.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Write even where the destination holds files towline did not write (docs/outputs.md):
    /// towline then writes beside them and replaces only its own files.
    #[arg(long)]
    pub force: bool,
}

/// `towline flow sample SCENARIO --points P.csv --out V.csv`
#[derive(Debug, Args)]
pub struct FlowSampleArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// CSV with columns x,y,z (body frame, m).
    #[arg(long)]
    pub points: PathBuf,
    /// Output CSV: x,y,z,u,v,w,cp,inside.
    #[arg(long)]
    pub out: PathBuf,
    /// Override a scenario key.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Write even where the destination holds files towline did not write (docs/outputs.md):
    /// towline then writes beside them and replaces only its own files.
    #[arg(long)]
    pub force: bool,
}

/// `towline flow export SCENARIO --out F.vti|F.vtu [--spacing H]`
#[derive(Debug, Args)]
pub struct FlowExportArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Output file, `.vti` or `.vtu`.
    #[arg(long)]
    pub out: PathBuf,
    /// Grid spacing, m.
    #[arg(long, default_value_t = 0.05)]
    pub spacing: f64,
    /// Write the arrays as text instead of zlib-compressed binary.
    #[arg(long)]
    pub ascii: bool,
    /// Override a scenario key.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Write even where the destination holds files towline did not write (docs/outputs.md):
    /// towline then writes beside them and replaces only its own files.
    #[arg(long)]
    pub force: bool,
}

/// `towline flow forces SCENARIO`
#[derive(Debug, Args)]
pub struct FlowForcesArgs {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// Override a scenario key.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// `towline geometry VEHICLE --stl OUT.stl [--resolution N]`
#[derive(Debug, Args)]
pub struct GeometryArgs {
    /// `suboff-aff1` (bare hull) or `suboff-aff8` (hull, sail and four stern appendages).
    pub vehicle: String,
    /// Output STL file.
    #[arg(long)]
    pub stl: PathBuf,
    /// Vertices around the hull circumference (a multiple of 4; the other counts scale with it).
    /// The default 128 puts AFF-1's volume and area within 0.05% of the analytic values.
    #[arg(long, default_value_t = 128)]
    pub resolution: usize,
    /// Write even where the destination holds files towline did not write (docs/outputs.md):
    /// towline then writes beside them and replaces only its own files.
    #[arg(long)]
    pub force: bool,
}

/// `towline sweep [SCENARIO] --out DIR [--tow-point P]... [--set KEY=VALUE]...`
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Scenario file (TOML). Without it, the bundled default scenario.
    pub scenario: Option<PathBuf>,
    /// Output folder: one subfolder per tow point, plus sweep.csv and sweep.svg.
    #[arg(long)]
    pub out: PathBuf,
    /// A tow point (a preset such as paper-4, or [x, y, z]); repeat for more. Default: paper-1 … paper-12.
    #[arg(long = "tow-point", value_name = "POINT")]
    pub tow_points: Vec<String>,
    /// Override a scenario key for every run, e.g. --set vehicle.motion.type=angle-of-attack.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Print only the final line.
    #[arg(long)]
    pub quiet: bool,
    /// Write even where the destination holds files towline did not write (docs/outputs.md):
    /// towline then writes beside them and replaces only its own files.
    #[arg(long)]
    pub force: bool,
}

/// `towline study [STUDY] --out DIR [-j N] [--vary KEY=a,b,c]... [--set KEY=VALUE]...`
#[derive(Debug, Args)]
pub struct StudyArgs {
    /// Study file (TOML, docs/study.md). Without it, the bundled paper study: 12 tow points ×
    /// 10 conditions × the two Table 1 cables (240 runs).
    pub study: Option<PathBuf>,
    /// Output folder: study.csv, study.json, region_map.svg, plots/, runs/<id>/. An earlier
    /// study's folder: its finished runs are taken over, not run again.
    #[arg(long)]
    pub out: PathBuf,
    /// Runs at a time (default: one per core).
    #[arg(short = 'j', long = "jobs", value_name = "N")]
    pub jobs: Option<usize>,
    /// Vary a scenario key over values, e.g. --vary cable.diameter=0.01,0.02; repeat for more
    /// (the product of all is run).
    #[arg(long = "vary", value_name = "KEY=a,b,c")]
    pub vary: Vec<String>,
    /// Override a scenario key for every run.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Run only every N-th run from the K-th (K/N, e.g. 3/8): one task of a job array
    /// (docs/study.md "On a cluster"); each shard writes its own --out folder.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Merge the shards' --out folders into this study: their finished runs are taken over,
    /// and any run in none of them is run here.
    #[arg(long, value_name = "DIR", num_args = 1..)]
    pub collect: Vec<PathBuf>,
    /// Print only the final line.
    #[arg(long)]
    pub quiet: bool,
    /// Write even where the destination holds files towline did not write (docs/outputs.md).
    #[arg(long)]
    pub force: bool,
}

/// `towline report DIR`
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// A folder written by `towline run` or `towline study`.
    pub dir: PathBuf,
}

/// `towline run [SCENARIO] [--out DIR] [--set KEY=VALUE]...`
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Scenario file (TOML). Without it, the bundled default scenario runs.
    pub scenario: Option<PathBuf>,
    /// Output folder (default: out/<scenario name>): a new folder or an earlier towline result;
    /// a folder of other files is refused unless --force. A failed run never replaces complete
    /// results: its partial ones go to <DIR>.partial.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Override a scenario key, e.g. --set simulation.integrator=rk4 --set cable.segments=40.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Do not show the progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Write even where the destination holds files towline did not write (docs/outputs.md):
    /// towline then writes beside them and replaces only its own files.
    #[arg(long)]
    pub force: bool,
}
