//! The actuator disk towline writes delivers its design thrust, in the right direction:
//! the case's `fvOptions` and `topoSetDict` on a slip-walled channel at the body-frame onset
//! (−4 m/s along x), and the x-momentum balance over the channel,
//!
//! ```text
//! F/ρ = Σ_boundary φ U  +  ∮ p n dA      (force of the disk on the fluid, m⁴/s²)
//! ```
//!
//! must equal −T/ρ x̂: the disk pushes the fluid aft (a jet), with the thrust T. Skipped, with
//! the reason printed, when OpenFOAM is not installed.

mod common;

use std::path::Path;
use towline_core::Vec3;
use towline_foam::log_parser::parse_vector;
use towline_foam::runner::command::{CommandRunner, SystemRunner};
use towline_foam::{write_case, CaseSpec, Propeller};

/// Replaces the body of `patch { ... }` in a field file's boundaryField.
fn set_patch(text: &str, patch: &str, body: &str) -> String {
    let key = format!("\n    {patch}\n    {{");
    let start = text.find(&key).unwrap_or_else(|| panic!("no patch {patch}")) + key.len();
    let end = start + text[start..].find("\n    }").unwrap();
    format!("{}\n        {body}{}", &text[..start], &text[end..])
}

fn edit(dir: &Path, rel: &str, f: impl Fn(String) -> String) {
    let p = dir.join(rel);
    let t = std::fs::read_to_string(&p).unwrap();
    std::fs::write(&p, f(t)).unwrap();
}

const CHANNEL: &str = r#"FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ( (-6 -1 -1) (-2.5 -1 -1) (-2.5 1 -1) (-6 1 -1) (-6 -1 1) (-2.5 -1 1) (-2.5 1 1) (-6 1 1) );
blocks ( hex (0 1 2 3 4 5 6 7) (35 20 20) simpleGrading (1 1 1) );
boundary ( inlet { type patch; faces ((1 2 6 5)); } outlet { type patch; faces ((0 4 7 3)); }
    sides { type patch; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
"#;

const BALANCE: &str = r#"functions
{
    momIn { type surfaceFieldValue; libs ("libfieldFunctionObjects.so"); regionType patch; name inlet;
        operation weightedSum; weightField phi; fields (U); writeFields false; log true; writeControl timeStep; writeInterval 1; }
    momOut { $momIn; name outlet; }
    pIn { type surfaceFieldValue; libs ("libfieldFunctionObjects.so"); regionType patch; name inlet;
        operation areaIntegrate; fields (p); writeFields false; log true; writeControl timeStep; writeInterval 1; }
    pOut { $pIn; name outlet; }
}
"#;

#[test]
#[cfg_attr(not(has_openfoam), ignore = "needs Debian's openfoam (apt-get install openfoam)")]
fn disk_thrust_matches_the_design_and_makes_a_jet() {
    let dir = common::scratch("disk");
    let thrust = 150.0;
    let mut spec = CaseSpec { cells: 20_000, propeller: Some(Propeller::with_thrust(thrust)), ..CaseSpec::default() };
    spec.controls.iterations = 150;
    write_case(&dir, &spec).unwrap();

    // The channel replaces the vehicle's mesh; the disk, its cell zone and the numerics stay.
    std::fs::write(dir.join("system/blockMeshDict"), CHANNEL).unwrap();
    edit(&dir, "constant/fvOptions", |t| {
        let i = t.find("upstreamPoint   (").unwrap();
        let j = i + t[i..].find(';').unwrap();
        format!("{}upstreamPoint   (-2.6 0 0){}", &t[..i], &t[j..])
    });
    edit(&dir, "system/controlDict", |t| format!("{}{BALANCE}", &t[..t.find("functions").unwrap()]));
    edit(&dir, "0.orig/U", |t| {
        let t = set_patch(&t, "inlet", "type fixedValue; value uniform (-4 0 0);");
        let t = set_patch(&t, "outlet", "type zeroGradient;");
        set_patch(&t, "sides", "type slip;")
    });
    edit(&dir, "0.orig/p", |t| {
        let t = set_patch(&t, "inlet", "type zeroGradient;");
        let t = set_patch(&t, "outlet", "type fixedValue; value uniform 0;");
        set_patch(&t, "sides", "type slip;")
    });
    for f in ["k", "omega", "nut"] {
        edit(&dir, &format!("0.orig/{f}"), |t| set_patch(&t, "sides", "type slip;"));
    }

    let mut runner = SystemRunner::new();
    let mut run = |program: &str, lines: &mut Vec<String>| {
        let exit = runner.run(program, &[], &dir, &dir.join(format!("log.{program}")), &mut |l| lines.push(l.to_string())).unwrap();
        assert!(exit.success(), "{program}: {}", lines.iter().rev().take(20).cloned().collect::<Vec<_>>().join("\n"));
    };
    let mut topo = Vec::new();
    run("blockMesh", &mut Vec::new());
    run("topoSet", &mut topo);
    assert!(topo.iter().any(|l| l.contains("cellZoneSet propellerDisk now size")), "no disk cells");
    std::fs::create_dir_all(dir.join("0")).unwrap();
    for f in ["U", "p", "k", "omega", "nut"] {
        std::fs::copy(dir.join("0.orig").join(f), dir.join("0").join(f)).unwrap();
    }
    let mut log = Vec::new();
    run("simpleFoam", &mut log);

    // The last values each function object logged.
    let last = |prefix: &str| {
        log.iter().rev().find(|l| l.trim_start().starts_with(prefix)).map(|l| l.split('=').nth(1).unwrap().trim().to_string()).unwrap()
    };
    let mom_in = parse_vector(&last("weightedSum(inlet) of U")).unwrap();
    let mom_out = parse_vector(&last("weightedSum(outlet) of U")).unwrap();
    let p_in: f64 = last("areaIntegrate(inlet) of p").parse().unwrap();
    let p_out: f64 = last("areaIntegrate(outlet) of p").parse().unwrap();
    let force = (mom_in + mom_out + Vec3::new(p_in - p_out, 0.0, 0.0)) * spec.density;
    println!("disk force on the fluid {force:?} N for a design thrust of {thrust} N");
    assert!((force.x + thrust).abs() < 0.03 * thrust, "{force:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
