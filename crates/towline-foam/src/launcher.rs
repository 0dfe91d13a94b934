//! How a parallel solver is started (docs/openfoam.md "MPI"): Open MPI's `mpirun`, Slurm's
//! `srun`, or any other launcher given as a command line. `--mpirun CMD` (or the environment
//! variable `TOWLINE_MPIRUN`) chooses it; the default is `mpirun`.
//!
//! Open MPI refuses to run as root without `--allow-run-as-root` and refuses more ranks than
//! cores without `--oversubscribe`; those flags are Open MPI's own (MPICH and Intel MPI reject
//! them), so they are added only for Open MPI and only when needed. Slurm's `srun` takes the
//! rank count as `-n N` and the cores from the allocation. Any other command is used as given,
//! with `{np}` replaced by the rank count (or `-np N` appended when it has no `{np}`).

use crate::error::{FoamError, Result};

/// The environment variable that names the MPI launcher when `--mpirun` is not given.
pub const ENV: &str = "TOWLINE_MPIRUN";

/// A way to start `N` ranks of a solver.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Launcher {
    /// Open MPI's `mpirun` (or `mpiexec`), with the words given after it.
    OpenMpi {
        /// The program and its own arguments.
        words: Vec<String>,
        /// Whether this process runs as root (then `--allow-run-as-root` is needed).
        root: bool,
    },
    /// Slurm's `srun`, with the words given after it.
    Srun {
        /// The program and its own arguments.
        words: Vec<String>,
    },
    /// Another launcher: its words, `{np}` replaced by the rank count, or `-np N` appended.
    Other {
        /// The program and its arguments.
        words: Vec<String>,
    },
}

impl Launcher {
    /// The launcher named by `command` (`--mpirun`), else by [`ENV`], else `mpirun`; an `mpirun`
    /// or `mpiexec` is asked `--version` to tell Open MPI from the others.
    pub fn choose(command: Option<&str>) -> Result<Self> {
        let from_env = std::env::var(ENV).ok().filter(|v| !v.trim().is_empty());
        let (text, origin) = match (command, from_env.as_deref()) {
            (Some(c), _) => (c.to_string(), "--mpirun"),
            (None, Some(e)) => (e.to_string(), ENV),
            (None, None) => ("mpirun".to_string(), "the default"),
        };
        let words: Vec<String> = text.split_whitespace().map(str::to_string).collect();
        let Some(program) = words.first() else {
            return Err(FoamError::spec(origin, &text, "names no program; give e.g. \"mpirun\", \"srun\" or \"mpiexec -n {np}\""));
        };
        let base = std::path::Path::new(program).file_name().and_then(|n| n.to_str()).unwrap_or(program).to_string();
        Ok(Self::classify(words.clone(), &base, || is_open_mpi(program), running_as_root()))
    }

    /// The launcher for `words` whose program's file name is `base`; `open_mpi` tells whether an
    /// `mpirun`/`mpiexec` is Open MPI's.
    pub fn classify(words: Vec<String>, base: &str, open_mpi: impl FnOnce() -> bool, root: bool) -> Self {
        if words.iter().any(|w| w.contains("{np}")) {
            return Self::Other { words };
        }
        match base {
            "srun" => Self::Srun { words },
            "mpirun" | "mpiexec" | "orterun" => {
                if open_mpi() {
                    Self::OpenMpi { words, root }
                } else {
                    Self::Other { words }
                }
            }
            _ => Self::Other { words },
        }
    }

    /// The command line (program first) that starts `np` ranks of `solver` on a machine of
    /// `cores` cores.
    pub fn command(&self, np: usize, solver: &str, cores: usize) -> Vec<String> {
        let n = np.to_string();
        let mut out: Vec<String> = match self {
            Self::OpenMpi { words, root } => {
                let mut w = words.clone();
                if *root {
                    w.push("--allow-run-as-root".into());
                }
                w.extend(["-np".into(), n]);
                if np > cores {
                    w.push("--oversubscribe".into());
                }
                w
            }
            Self::Srun { words } => {
                let mut w = words.clone();
                w.extend(["-n".into(), n]);
                w
            }
            Self::Other { words } => {
                if words.iter().any(|w| w.contains("{np}")) {
                    words.iter().map(|w| w.replace("{np}", &n)).collect()
                } else {
                    let mut w = words.clone();
                    w.extend(["-np".into(), n]);
                    w
                }
            }
        };
        out.extend([solver.to_string(), "-parallel".into()]);
        out
    }
}

/// Whether `program --version` says it is Open MPI's.
fn is_open_mpi(program: &str) -> bool {
    std::process::Command::new(program).arg("--version").output().is_ok_and(|o| {
        let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
        text.contains("Open MPI") || text.contains("OpenRTE")
    })
}

/// Whether this process runs as root (effective uid 0, from /proc; false where unknown).
fn running_as_root() -> bool {
    std::fs::read_to_string("/proc/self/status")
        .is_ok_and(|s| s.lines().find(|l| l.starts_with("Uid:")).and_then(|l| l.split_whitespace().nth(2)).is_some_and(|euid| euid == "0"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(s: &str) -> Vec<String> {
        s.split_whitespace().map(str::to_string).collect()
    }

    #[test]
    fn open_mpi_gets_its_own_flags_only_when_needed() {
        let as_root = Launcher::classify(words("mpirun"), "mpirun", || true, true);
        assert_eq!(as_root.command(2, "simpleFoam", 16), words("mpirun --allow-run-as-root -np 2 simpleFoam -parallel"));
        let user = Launcher::classify(words("mpirun --bind-to core"), "mpirun", || true, false);
        assert_eq!(user.command(4, "simpleFoam", 2), words("mpirun --bind-to core -np 4 --oversubscribe simpleFoam -parallel"));
    }

    #[test]
    fn other_launchers_get_no_open_mpi_flags() {
        let mpich = Launcher::classify(words("mpiexec"), "mpiexec", || false, true);
        assert_eq!(mpich.command(8, "simpleFoam", 2), words("mpiexec -np 8 simpleFoam -parallel"));
        let srun = Launcher::classify(words("/usr/bin/srun --mpi=pmix"), "srun", || unreachable!("srun is not asked"), true);
        assert_eq!(srun.command(64, "SRFSimpleFoam", 2), words("/usr/bin/srun --mpi=pmix -n 64 SRFSimpleFoam -parallel"));
        let template = Launcher::classify(words("mpiexec.hydra -n {np} -ppn 32"), "mpiexec.hydra", || unreachable!(), false);
        assert_eq!(template.command(3, "simpleFoam", 2), words("mpiexec.hydra -n 3 -ppn 32 simpleFoam -parallel"));
    }

    #[test]
    fn an_empty_launcher_is_an_error_that_names_where_it_came_from() {
        let e = Launcher::choose(Some("  ")).unwrap_err().to_string();
        assert!(e.contains("--mpirun") && e.contains("names no program"), "{e}");
    }
}
