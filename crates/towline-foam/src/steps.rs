//! The run's steps, in order:
//!
//! 1. `blockMesh` — background mesh;
//! 2. `surfaceFeatureExtract` — vehicle feature edges;
//! 3. `snappyHexMesh -overwrite` — castellate, snap, layers (into `constant/polyMesh`);
//! 4. `checkMesh` — quality report (the cell count comes from its log);
//! 5. `topoSet` — the propeller disk's cell zone (propeller on only);
//! 6. `copyInitial` — `0.orig/` → `0/` (done by towline itself);
//! 7. `potentialFoam -writephi -pName pPotential` — potential-flow initial U (not for SRF,
//!    see [`crate::design::Solver`]; `pPotential` in [`crate::writers::fields`]);
//! 8. `decomposePar -force` — only with more than one rank;
//! 9. the solver: `simpleFoam` / `SRFSimpleFoam`, or on N ranks the launcher's command
//!    ([`crate::launcher`]: `mpirun -np N <solver> -parallel`, with Open MPI's
//!    `--allow-run-as-root` and `--oversubscribe` only where needed, or `srun -n N …`);
//! 10. `reconstructPar -latestTime` — only with more than one rank;
//! 11. `writeCellCentres` — `postProcess -func writeCellCentres -latestTime` (cell centres
//!     `C` next to the final fields, for importers).

use crate::launcher::Launcher;

/// What a step does.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Action {
    /// Run an external program in the case directory.
    Command {
        /// Program name (looked up on PATH).
        program: String,
        /// Arguments.
        args: Vec<String>,
    },
    /// Copy `0.orig/` to a fresh `0/`.
    CopyInitial,
}

/// One step of the run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Step {
    /// Name; the log is `log.<name>`, the done-marker `.towline/done.<name>`.
    pub name: String,
    /// What it does.
    pub action: Action,
    /// Whether this is the flow solver (its log feeds the progress events).
    pub solver: bool,
}

impl Step {
    fn command(name: &str, program: &str, args: &[&str]) -> Self {
        Self {
            name: name.into(),
            action: Action::Command { program: program.into(), args: args.iter().map(|s| s.to_string()).collect() },
            solver: false,
        }
    }

    /// The command line in words (for the manifest and messages).
    pub fn command_line(&self) -> Vec<String> {
        match &self.action {
            Action::Command { program, args } => std::iter::once(program.clone()).chain(args.iter().cloned()).collect(),
            Action::CopyInitial => vec!["cp".into(), "-r".into(), "0.orig".into(), "0".into()],
        }
    }
}

/// What the steps of a case depend on (from its design or its manifest).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StepInputs<'a> {
    /// The solver application (`simpleFoam`, `SRFSimpleFoam`).
    pub solver: &'a str,
    /// Whether the propeller disk needs topoSet.
    pub topo_set: bool,
    /// Whether potentialFoam initialises U.
    pub potential_init: bool,
}

/// The steps of a case on `np` ranks (module docs), the solver started by `launcher` when `np`
/// is above 1 (`None`: a plain `mpirun -np N`).
pub fn plan(m: &StepInputs, np: usize, launcher: Option<&Launcher>) -> Vec<Step> {
    let np = np.max(1);
    let mut out = vec![
        Step::command("blockMesh", "blockMesh", &[]),
        Step::command("surfaceFeatureExtract", "surfaceFeatureExtract", &[]),
        Step::command("snappyHexMesh", "snappyHexMesh", &["-overwrite"]),
        Step::command("checkMesh", "checkMesh", &[]),
    ];
    if m.topo_set {
        out.push(Step::command("topoSet", "topoSet", &[]));
    }
    out.push(Step { name: "copyInitial".into(), action: Action::CopyInitial, solver: false });
    if m.potential_init {
        out.push(Step::command("potentialFoam", "potentialFoam", &["-writephi", "-pName", crate::writers::fields::POTENTIAL_PRESSURE]));
    }
    let solver = m.solver;
    if np > 1 {
        out.push(Step::command("decomposePar", "decomposePar", &["-force"]));
        let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
        let plain = Launcher::Other { words: vec!["mpirun".into()] };
        let words = launcher.unwrap_or(&plain).command(np, solver, cores);
        let args: Vec<&str> = words[1..].iter().map(String::as_str).collect();
        let mut s = Step::command(solver, &words[0], &args);
        s.solver = true;
        out.push(s);
        out.push(Step::command("reconstructPar", "reconstructPar", &["-latestTime"]));
    } else {
        let mut s = Step::command(solver, solver, &[]);
        s.solver = true;
        out.push(s);
    }
    out.push(Step::command("writeCellCentres", "postProcess", &["-func", "writeCellCentres", "-latestTime"]));
    out
}
