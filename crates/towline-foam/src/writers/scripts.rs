//! `Allrun`, `Allclean` and `<case>.foam`: the case run as OpenFOAM users run cases, without
//! towline (docs/openfoam.md "Running a case elsewhere"). `Allrun` runs the same steps as
//! `towline foam run`, each into its `log.<step>`, stopping at the first that fails; `Allclean`
//! removes everything a run makes; `<case>.foam` is the empty file ParaView opens a case by.

use crate::steps::{Action, Step};
use std::fmt::Write as _;

/// Quotes a word for the shell when it needs it.
fn sh(word: &str) -> String {
    if !word.is_empty() && word.chars().all(|c| c.is_ascii_alphanumeric() || "-_./=:+,{}".contains(c)) {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', "'\\''"))
    }
}

/// The `Allrun` script of `steps`.
pub fn allrun(steps: &[Step]) -> String {
    let mut s = String::from(
        "#!/bin/sh\n# Written by towline: the steps of `towline foam run` for this case, each into log.<step>.\n# Run from the case folder: ./Allrun\ncd \"${0%/*}\" || exit 1\n\nstep() {\n    name=$1; shift\n    echo \"Running $name\"\n    \"$@\" > \"log.$name\" 2>&1 || { echo \"$name failed: see log.$name\" >&2; exit 1; }\n}\n\n",
    );
    for st in steps {
        match &st.action {
            Action::CopyInitial => s.push_str("rm -rf 0 && cp -r 0.orig 0 || exit 1\n"),
            Action::Command { program, args } => {
                let words: Vec<String> = std::iter::once(program.as_str()).chain(args.iter().map(String::as_str)).map(sh).collect();
                let _ = writeln!(s, "step {} {}", sh(&st.name), words.join(" "));
            }
        }
    }
    s
}

/// The `Allclean` script: removes the mesh, the fields and time folders, the processor folders,
/// the logs and towline's step markers; keeps the case's own files.
pub fn allclean() -> String {
    String::from(
        "#!/bin/sh\n# Written by towline: removes what a run of this case makes, keeps the case itself.\ncd \"${0%/*}\" || exit 1\nrm -rf 0 constant/polyMesh constant/extendedFeatureEdgeMesh constant/triSurface/*.eMesh processor* postProcessing log.* .towline\nfor d in [0-9]*; do\n    case \"$d\" in 0.orig) ;; *) [ -d \"$d\" ] && rm -rf \"$d\" ;; esac\ndone\n",
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::launcher::Launcher;
    use crate::steps::{plan, StepInputs};

    #[test]
    fn allrun_runs_every_step_in_order_and_is_valid_shell() {
        let inputs = StepInputs { solver: "simpleFoam", topo_set: true, potential_init: true };
        let launcher = Launcher::classify(vec!["srun".into()], "srun", || false, false);
        let steps = plan(&inputs, 4, Some(&launcher));
        let text = allrun(&steps);
        let mut at = 0;
        for st in &steps {
            let needle = match &st.action {
                Action::CopyInitial => "cp -r 0.orig 0".to_string(),
                Action::Command { .. } => format!("step {} ", st.name),
            };
            let found = text[at..].find(&needle).unwrap_or_else(|| panic!("{needle:?} missing or out of order:\n{text}"));
            at += found + needle.len();
        }
        assert!(text.contains("step simpleFoam srun -n 4 simpleFoam -parallel"), "{text}");
        for script in [text, allclean()] {
            let o = std::process::Command::new("sh").args(["-n", "-c", &script]).output().expect("sh");
            assert!(o.status.success(), "{}\n{script}", String::from_utf8_lossy(&o.stderr));
        }
    }

    #[test]
    fn words_with_spaces_or_quotes_are_quoted() {
        assert_eq!(sh("simpleFoam"), "simpleFoam");
        assert_eq!(sh("a b"), "'a b'");
        assert_eq!(sh("it's"), "'it'\\''s'");
    }
}
