//! Against real OpenFOAM output (compiled as ignored where OpenFOAM is not installed): a
//! warped, graded 10×4×4 blockMesh case, once plain and once with refineMesh polyhedra, in binary
//! and ASCII. Checks that
//! - the cell centres computed here equal OpenFOAM's `C` (postProcess -func writeCellCentres);
//! - sampling a stored non-linear field at OpenFOAM's cell centres returns the stored values to
//!   1e-6 relative (5e-6 from the 6-digit ASCII VTK), read from the case, from the decomposed case (decomposePar) and from
//!   foamToVTK's legacy binary, legacy ASCII and XML output (with either cell scheme).

mod common;
use common::*;
use std::path::Path;
use towline_core::Vec3;
use towline_import::foam::field::{read_vector_field, InternalField};
use towline_import::foam::polymesh::read_polymesh;
use towline_import::mesh::geometry::MeshGeometry;
use towline_import::{CellScheme, ImportOptions, ImportedField, TimeSelection};

fn f(c: &Vec3) -> Vec3 {
    Vec3::new(4.0 + (3.0 * c.x).sin(), c.y * c.y - 0.2, c.x * c.z + 0.5)
}

fn write_dicts(case: &Path, binary: bool) {
    std::fs::create_dir_all(case.join("system")).unwrap();
    std::fs::create_dir_all(case.join("constant")).unwrap();
    std::fs::create_dir_all(case.join("0")).unwrap();
    let fmt = if binary { "binary" } else { "ascii" };
    std::fs::write(case.join("system/controlDict"), format!("FoamFile {{ version 2.0; format ascii; class dictionary; object controlDict; }}\napplication simpleFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;\nwriteControl timeStep; writeInterval 1; writeFormat {fmt}; writePrecision 16; writeCompression off; timeFormat general; timePrecision 6;\n")).unwrap();
    std::fs::write(case.join("system/blockMeshDict"), "FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\nconvertToMeters 1;\nvertices ( (0 0 0) (1 0 0.05) (1.1 0.4 0) (0 0.45 -0.02) (0.02 0 0.4) (1 0.03 0.42) (1.05 0.4 0.4) (-0.05 0.4 0.38) );\nblocks ( hex (0 1 2 3 4 5 6 7) (10 4 4) simpleGrading (2 1 0.5) );\nboundary ( walls { type wall; faces ( (0 3 2 1) (4 5 6 7) (0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) ); } );\n").unwrap();
    std::fs::write(case.join("system/fvSchemes"), "FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }\nddtSchemes { default steadyState; } gradSchemes { default Gauss linear; } divSchemes { default none; } laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; } snGradSchemes { default corrected; }\n").unwrap();
    std::fs::write(case.join("system/fvSolution"), "FoamFile { version 2.0; format ascii; class dictionary; object fvSolution; }\n")
        .unwrap();
    std::fs::write(case.join("system/decomposeParDict"), "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2; method simple; simpleCoeffs { n (2 1 1); delta 0.001; }\n").unwrap();
    std::fs::write(case.join("system/topoSetDict"), "FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }\nactions ( { name c0; type cellSet; action new; source boxToCell; box (0 0 0) (0.35 0.25 0.25); } );\n").unwrap();
    std::fs::write(case.join("system/refineMeshDict"), "FoamFile { version 2.0; format ascii; class dictionary; object refineMeshDict; }\nset c0; coordinateSystem global; globalCoeffs { tan1 (1 0 0); tan2 (0 1 0); } directions ( tan1 tan2 normal ); useHexTopology no; geometricCut yes; writeMesh no;\n").unwrap();
}

/// The one file with extension `ext` directly in `dir` (foamToVTK names files by time index).
fn only_file(dir: &Path, ext: &str) -> std::path::PathBuf {
    let found: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == ext))
        .collect();
    assert_eq!(found.len(), 1, "{found:?}");
    found[0].clone()
}

fn check_samples(what: &str, field: &ImportedField, c: &[Vec3], tol: f64) {
    let mut worst = 0.0f64;
    for x in c {
        let want = f(x);
        let got = field.sample(x).unwrap_or_else(|| panic!("{what}: cell centre {x:?} not found"));
        worst = worst.max((got - want).norm() / want.norm());
    }
    assert!(worst < tol, "{what}: worst relative error {worst:e}");
    eprintln!("{what}: worst relative error at OpenFOAM cell centres {worst:.2e}");
}

#[test]
#[cfg_attr(not(has_openfoam), ignore = "needs Debian's openfoam (apt-get install openfoam)")]
fn real_openfoam_cases_match_cell_centres_and_values() {
    for (binary, poly) in [(true, false), (false, true), (true, true)] {
        let dir = TempDir::new(&format!("real-{binary}-{poly}"));
        let case = dir.path();
        write_dicts(case, binary);
        foam(case, &["blockMesh"]);
        if poly {
            foam(case, &["topoSet"]);
            foam(case, &["refineMesh", "-overwrite"]);
        }
        foam(case, &["postProcess", "-func", "writeCellCentres", "-time", "0"]);
        let c = match read_vector_field(&case.join("0/C")).unwrap() {
            InternalField::Values(v) => v,
            InternalField::Uniform(_) => panic!("C is uniform"),
        };
        let mesh = read_polymesh(&case.join("constant/polyMesh")).unwrap();
        assert_eq!(mesh.binary, binary);
        let (fo, _) = mesh.mesh.cell_faces();
        let polyhedra = (0..mesh.mesh.n_cells).filter(|&k| fo[k + 1] - fo[k] > 6).count();
        assert_eq!(polyhedra > 0, poly, "{polyhedra} cells with more than 6 faces");
        let g = MeshGeometry::new(&mesh.mesh);
        assert_eq!(g.cell_centres.len(), c.len());
        let worst = g.cell_centres.iter().zip(&c).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
        assert!(worst < 1e-12, "cell centres differ from OpenFOAM's C by {worst:e} m");
        eprintln!("binary={binary}: {} cells ({polyhedra} polyhedra), centres match C to {worst:.1e} m", c.len());

        // A non-linear field at the cell centres, at time 1.
        std::fs::remove_file(case.join("0/C")).ok();
        for comp in ["Cx", "Cy", "Cz"] {
            std::fs::remove_file(case.join("0").join(comp)).ok();
        }
        write_vector_field(&case.join("1/U"), binary, "U", &c.iter().map(f).collect::<Vec<_>>());
        let opts = ImportOptions::default();
        let field = ImportedField::from_openfoam(case, TimeSelection::Latest, &opts, onset()).unwrap();
        check_samples("case", &field, &c, 1e-9);

        // foamToVTK: legacy binary, legacy ASCII, XML.
        foam(case, &["foamToVTK", "-legacy", "-fields", "(U)", "-time", "1"]);
        let legacy = only_file(&case.join("VTK"), "vtk");
        let v = ImportedField::from_vtk(&legacy, &opts, onset()).unwrap();
        assert!(v.info().source.format.contains("BINARY"));
        check_samples("foamToVTK -legacy", &v, &c, 1e-6);
        std::fs::remove_dir_all(case.join("VTK")).unwrap();
        foam(case, &["foamToVTK", "-legacy", "-ascii", "-fields", "(U)", "-time", "1"]);
        let legacy = only_file(&case.join("VTK"), "vtk");
        let v = ImportedField::from_vtk(&legacy, &opts, onset()).unwrap();
        // foamToVTK -ascii writes 6 significant digits, points and values alike.
        check_samples("foamToVTK -legacy -ascii", &v, &c, 5e-6);
        std::fs::remove_dir_all(case.join("VTK")).unwrap();
        foam(case, &["foamToVTK", "-fields", "(U)", "-time", "1"]);
        let vtm = only_file(&case.join("VTK"), "vtm");
        let v = ImportedField::from_vtk(&vtm, &opts, onset()).unwrap();
        check_samples("foamToVTK (XML .vtm)", &v, &c, 1e-6);
        let vtu = vtm.with_extension("").join("internal.vtu");
        let v = ImportedField::from_vtk(&vtu, &opts, onset()).unwrap();
        check_samples("foamToVTK (XML internal.vtu)", &v, &c, 1e-6);
        // VTK cell data default to least squares; cellPoint on request (zero-gradient
        // boundaries, a VTK file has no boundary conditions) also returns them at the centres.
        assert!(v.info().scheme.contains("least-squares"), "{}", v.info().scheme);
        let cp = ImportOptions { cell_scheme: Some(CellScheme::CellPoint), ..ImportOptions::default() };
        let v = ImportedField::from_vtk(&vtu, &cp, onset()).unwrap();
        assert!(v.info().scheme.starts_with("cellPoint"), "{}", v.info().scheme);
        check_samples("foamToVTK (XML internal.vtu), cellPoint", &v, &c, 1e-6);

        // Decomposed, with the reconstructed result removed.
        foam(case, &["decomposePar", "-time", "1"]);
        std::fs::remove_dir_all(case.join("1")).unwrap();
        let field = ImportedField::from_openfoam(case, TimeSelection::Latest, &opts, onset()).unwrap();
        assert!(field.info().source.format.contains("2 processors"), "{}", field.info().source.format);
        check_samples("decomposed", &field, &c, 1e-9);
    }
}
