//! The default interpolation of OpenFOAM cases (cellPoint) returns what OpenFOAM's own `probes`
//! function object (`interpolationScheme cellPoint`) returns, to round-off, on cases solved here
//! by simpleFoam:
//!
//! - a warped, graded blockMesh box refined in one corner by refineMesh (split-hex polyhedra
//!   whose faces have points on their edges), written in binary, with a `fixedValue` inlet, an
//!   `inletOutlet` outlet, a warped `noSlip` floor, `slip` walls and a `symmetryPlane` side;
//!   also decomposed (decomposePar), against the serial probes and, where `mpirun` works,
//!   against probes run in parallel;
//! - a snappyHexMesh mesh around a sphere (a `noSlip` wall), written in ASCII.
//!
//! The probes are random points, points near every patch, in polyhedra, at mesh points and
//! face centres. Where OpenFOAM finds no cell (beside warped boundary faces) there is nothing to
//! compare. Needs Debian's `openfoam`: without it the tests are compiled as ignored
//! (build/tools.rs), and with TOWLINE_REQUIRE_OPENFOAM=1 (CI) a missing one stops the build.

mod common;
use common::*;
use std::path::Path;
use towline_core::Vec3;
use towline_import::foam::polymesh::read_polymesh;
use towline_import::mesh::geometry::MeshGeometry;
use towline_import::mesh::tets::face_base_points;
use towline_import::mesh::NO_CELL;
use towline_import::{CellScheme, ImportOptions, ImportedField, TimeSelection};

const HEAD: &str = "FoamFile { version 2.0; format ascii; class dictionary; object dict; }\n";

fn write(case: &Path, name: &str, text: &str) {
    let p = case.join(name);
    std::fs::create_dir_all(p.parent().unwrap()).unwrap();
    std::fs::write(p, format!("{HEAD}{text}")).unwrap();
}

/// controlDict, fvSchemes, fvSolution and the laminar properties of a simpleFoam case.
fn write_system(case: &Path, format: &str, iterations: usize) {
    write(case, "system/controlDict", &format!("application simpleFoam; startFrom startTime; startTime 0; stopAt endTime; endTime {iterations}; deltaT 1;\nwriteControl timeStep; writeInterval {iterations}; writeFormat {format}; writePrecision 17; writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable false;\n"));
    write(case, "system/fvSchemes", "ddtSchemes { default steadyState; }\ngradSchemes { default Gauss linear; }\ndivSchemes { default none; div(phi,U) bounded Gauss linearUpwind grad(U); div((nuEff*dev2(T(grad(U))))) Gauss linear; }\nlaplacianSchemes { default Gauss linear limited corrected 0.5; }\ninterpolationSchemes { default linear; }\nsnGradSchemes { default limited corrected 0.5; }\n");
    write(case, "system/fvSolution", "solvers { p { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0.05; } U { solver smoothSolver; smoother GaussSeidel; tolerance 1e-9; relTol 0.1; } }\nSIMPLE { nNonOrthogonalCorrectors 1; consistent yes; }\nrelaxationFactors { equations { U 0.9; } }\n");
    write(case, "system/decomposeParDict", "numberOfSubdomains 2; method simple; simpleCoeffs { n (2 1 1); delta 0.001; }\n");
    write(case, "constant/transportProperties", "transportModel Newtonian; nu 0.005;\n");
    write(case, "constant/turbulenceProperties", "simulationType laminar;\n");
}

/// `0/U` and `0/p` with the given per-patch entries.
fn write_fields(case: &Path, u_patches: &str, p_patches: &str) {
    write(
        case,
        "0/U",
        &format!("dimensions [0 1 -1 0 0 0 0];\ninternalField uniform (1 0 0);\nboundaryField\n{{\n{u_patches}}}\n")
            .replace("dict;", "U;")
            .replace("class dictionary", "class volVectorField"),
    );
    write(
        case,
        "0/p",
        &format!("dimensions [0 2 -2 0 0 0 0];\ninternalField uniform 0;\nboundaryField\n{{\n{p_patches}}}\n")
            .replace("dict;", "p;")
            .replace("class dictionary", "class volScalarField"),
    );
}

/// Probe points: random in the mesh's box, near each boundary face (a sample), inside polyhedra,
/// at mesh points and at internal face centres.
fn probe_points(case: &Path) -> Vec<Vec3> {
    let fm = read_polymesh(&case.join("constant/polyMesh")).unwrap();
    let m = &fm.mesh;
    let g = MeshGeometry::new(m);
    let (fo, ff) = m.cell_faces();
    let mut seed = 2024u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut lo, mut hi) = (Vec3::repeat(f64::INFINITY), Vec3::repeat(f64::NEG_INFINITY));
    for p in &m.points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let mut pts = Vec::new();
    for _ in 0..400 {
        pts.push(lo + (hi - lo).component_mul(&Vec3::new(rnd(), rnd(), rnd())));
    }
    for patch in &fm.patches {
        let step = (patch.n_faces / 60).max(1);
        for f in (patch.start_face..patch.start_face + patch.n_faces).step_by(step) {
            let (c, xf) = (g.cell_centres[m.owner[f] as usize], g.face_centres[f]);
            for t in [0.02, 0.3, 0.8] {
                pts.push(xf + (c - xf) * t);
            }
            let v = m.points[m.face(f)[0] as usize];
            pts.push(xf + (v - xf) * 0.9 + (c - xf) * 0.05);
        }
    }
    for c in 0..m.n_cells {
        if fo[c + 1] - fo[c] > 6 && rnd() < 0.3 {
            let f = ff[fo[c] + (rnd() * (fo[c + 1] - fo[c]) as f64) as usize] as usize;
            let q = g.face_centres[f] + (m.points[m.face(f)[0] as usize] - g.face_centres[f]) * rnd();
            pts.push(g.cell_centres[c] + (q - g.cell_centres[c]) * rnd());
        }
    }
    for k in 0..150 {
        pts.push(m.points[(k * 7919) % m.points.len()]);
        let f = (k * 104729) % m.n_faces();
        if m.neighbour[f] != NO_CELL {
            pts.push(g.face_centres[f]);
        }
    }
    pts
}

fn write_probes(case: &Path, points: &[Vec3]) {
    let mut s = String::from("functions\n{\n    check\n    {\n        type probes;\n        libs (\"libsampling.so\");\n        interpolationScheme cellPoint;\n        fields (U);\n        probeLocations\n        (\n");
    for p in points {
        s += &format!("            ({:.17e} {:.17e} {:.17e})\n", p.x, p.y, p.z);
    }
    s += "        );\n    }\n}\n";
    write(case, "system/probesDict", &s);
}

/// The last row of `postProcessing/check/<time>/U`: one value per probe, `None` where OpenFOAM
/// found no cell.
fn read_probe_values(case: &Path, time: &str, n: usize) -> Vec<Option<Vec3>> {
    let path = case.join("postProcessing/check").join(time).join("U");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let found: Vec<bool> = text.lines().filter(|l| l.starts_with("# Probe ")).map(|l| !l.contains("Not Found")).collect();
    assert_eq!(found.len(), n, "probe count in {}", path.display());
    let row = text.lines().rfind(|l| !l.starts_with('#') && !l.trim().is_empty()).expect("a data row");
    let values: Vec<Vec3> = row
        .split('(')
        .skip(1)
        .map(|v| {
            let c: Vec<f64> = v.split(')').next().unwrap().split_whitespace().map(|x| x.parse().unwrap()).collect();
            Vec3::new(c[0], c[1], c[2])
        })
        .collect();
    assert_eq!(values.len(), n);
    values.into_iter().zip(found).map(|(v, f)| f.then_some(v)).collect()
}

/// Worst difference (in units of `u_ref`) between `field` and OpenFOAM's probes, and how many
/// were compared.
fn compare(what: &str, field: &ImportedField, points: &[Vec3], values: &[Option<Vec3>], u_ref: f64) -> (f64, usize) {
    let (mut worst, mut at, mut n) = (0.0f64, 0, 0);
    for (i, (p, v)) in points.iter().zip(values).enumerate() {
        let Some(want) = v else { continue };
        let got =
            field.sample(p).unwrap_or_else(|| panic!("{what}: probe {i} at {p:?}, found by OpenFOAM, is outside the importer's mesh"));
        let d = (got - want).norm() / u_ref;
        n += 1;
        if d > worst {
            (worst, at) = (d, i);
        }
    }
    eprintln!("{what}: {n} of {} probes compared, worst difference {worst:.2e} U (probe {at} at {:?})", points.len(), points[at]);
    (worst, n)
}

fn latest_time(case: &Path) -> String {
    towline_import::foam::case::time_directories(case).unwrap().last().unwrap().1.clone()
}

#[test]
#[cfg_attr(not(has_openfoam), ignore = "needs Debian's openfoam (apt-get install openfoam)")]
fn cell_point_samples_match_openfoam_probes_on_a_refined_block_serial_and_decomposed() {
    let dir = TempDir::new("cellpoint-block");
    let case = dir.path();
    write_system(case, "binary", 40);
    // y faces planar (the symmetry plane at y = 0), the floor and the rest warped.
    write(case, "system/blockMeshDict", "convertToMeters 1;\nvertices ( (0 0 0) (2 0 0.05) (2 0.5 0.12) (0 0.5 0) (0.02 0 0.5) (2 0 0.52) (2.05 0.5 0.5) (-0.05 0.5 0.47) );\nblocks ( hex (0 1 2 3 4 5 6 7) (16 5 8) simpleGrading (2 1 0.4) );\nboundary (\n inlet { type patch; faces ((0 4 7 3)); }\n outlet { type patch; faces ((1 2 6 5)); }\n floor { type wall; faces ((0 3 2 1)); }\n lids { type patch; faces ((4 5 6 7) (3 7 6 2)); }\n symm { type symmetryPlane; faces ((0 1 5 4)); }\n);\n");
    write(
        case,
        "system/topoSetDict",
        "actions ( { name c0; type cellSet; action new; source boxToCell; box (0.3 -1 -1) (0.9 0.25 0.2); } );\n",
    );
    write(case, "system/refineMeshDict", "set c0; coordinateSystem global; globalCoeffs { tan1 (1 0 0); tan2 (0 1 0); } directions ( tan1 tan2 normal ); useHexTopology no; geometricCut yes; writeMesh no;\n");
    write_fields(
        case,
        "    inlet { type fixedValue; value uniform (1 0.1 0); }\n    outlet { type inletOutlet; inletValue uniform (0 0 0); value uniform (1 0 0); }\n    floor { type noSlip; }\n    lids { type slip; }\n    symm { type symmetryPlane; }\n",
        "    inlet { type zeroGradient; }\n    outlet { type fixedValue; value uniform 0; }\n    floor { type zeroGradient; }\n    lids { type zeroGradient; }\n    symm { type symmetryPlane; }\n",
    );
    foam(case, &["blockMesh"]);
    foam(case, &["topoSet"]);
    foam(case, &["refineMesh", "-overwrite"]);
    foam(case, &["simpleFoam"]);
    let time = latest_time(case);
    let points = probe_points(case);
    write_probes(case, &points);
    foam(case, &["postProcess", "-dict", "system/probesDict", "-time", &time, "-fields", "(U)"]);
    let values = read_probe_values(case, &time, points.len());

    // refineMesh leaves points on the edges of the faces next to refined cells: fans from the
    // first point of such faces would have flat tetrahedra, so OpenFOAM starts them elsewhere.
    let fm = read_polymesh(&case.join("constant/polyMesh")).unwrap();
    let moved = face_base_points(&fm.mesh, &MeshGeometry::new(&fm.mesh).cell_centres).iter().filter(|&&b| b != 0).count();
    eprintln!("{moved} faces have their tet base point elsewhere than at their first point");
    assert!(moved > 0);
    let field = ImportedField::from_openfoam(case, TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
    assert!(field.info().scheme.starts_with("cellPoint"), "{}", field.info().scheme);
    assert!(field.info().source.format.contains("binary"));
    let (worst, n) = compare("refined block (binary)", &field, &points, &values, 1.0);
    assert!(n > 500, "{n} probes compared");
    assert!(worst < 1e-9, "cellPoint against OpenFOAM's probes: {worst:e}");
    // The least-squares scheme is second order too, but not OpenFOAM's.
    let lsq = ImportOptions { cell_scheme: Some(CellScheme::LeastSquares), ..ImportOptions::default() };
    let lsq = ImportedField::from_openfoam(case, TimeSelection::Latest, &lsq, onset()).unwrap();
    let worst_lsq = points.iter().zip(&values).filter_map(|(p, v)| Some((lsq.sample(p)? - (*v)?).norm())).fold(0.0, f64::max);
    eprintln!("refined block, least squares: worst difference {worst_lsq:.2e} U");
    assert!(worst_lsq > 1e3 * worst.max(1e-12));

    // Decomposed, read without the reconstructed time: the serial probes, and the parallel ones.
    foam(case, &["decomposePar", "-time", &time]);
    std::fs::rename(case.join(&time), case.join("reconstructed")).unwrap();
    let merged = ImportedField::from_openfoam(case, TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
    assert!(merged.info().source.format.contains("2 processors"), "{}", merged.info().source.format);
    let (worst, _) = compare("refined block, decomposed, against the serial probes", &merged, &points, &values, 1.0);
    assert!(worst < 1e-9, "{worst:e}");
    let parallel = std::process::Command::new("mpirun")
        .args(["-np", "2", "--oversubscribe", "postProcess", "-parallel", "-dict", "system/probesDict", "-time", &time, "-fields", "(U)"])
        .current_dir(case)
        .env("WM_PROJECT_DIR", "/usr/share/openfoam")
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
        .output();
    match parallel {
        Ok(o) if o.status.success() => {
            let values = read_probe_values(case, &time, points.len());
            let (worst, _) = compare("refined block, decomposed, against probes run in parallel", &merged, &points, &values, 1.0);
            assert!(worst < 1e-9, "{worst:e}");
        }
        // Debian's openfoam brings Open MPI: a failing mpirun is a failure, not a skip.
        Ok(o) => panic!(
            "the parallel probes: mpirun failed: {}",
            String::from_utf8_lossy(&o.stderr).lines().take(3).collect::<Vec<_>>().join(" / ")
        ),
        Err(e) => panic!("the parallel probes: mpirun: {e}"),
    }
}

#[test]
#[cfg_attr(not(has_openfoam), ignore = "needs Debian's openfoam (apt-get install openfoam)")]
fn cell_point_samples_match_openfoam_probes_on_a_snappy_mesh_around_a_sphere() {
    let dir = TempDir::new("cellpoint-snappy");
    let case = dir.path();
    write_system(case, "ascii", 30);
    write(case, "system/blockMeshDict", "convertToMeters 1;\nvertices ( (-1 -0.5 -0.5) (1.5 -0.5 -0.5) (1.5 0.5 -0.5) (-1 0.5 -0.5) (-1 -0.5 0.5) (1.5 -0.5 0.5) (1.5 0.5 0.5) (-1 0.5 0.5) );\nblocks ( hex (0 1 2 3 4 5 6 7) (15 6 6) simpleGrading (1 1 1) );\nboundary (\n inlet { type patch; faces ((0 4 7 3)); }\n outlet { type patch; faces ((1 2 6 5)); }\n far { type patch; faces ((0 3 2 1) (4 5 6 7) (0 1 5 4) (3 7 6 2)); }\n);\n");
    write(case, "system/snappyHexMeshDict", "castellatedMesh true; snap true; addLayers false;\ngeometry { ball { type searchableSphere; centre (0 0.02 0.01); radius 0.22; } }\ncastellatedMeshControls { maxLocalCells 100000; maxGlobalCells 200000; minRefinementCells 0; maxLoadUnbalance 0.1; nCellsBetweenLevels 2; features (); refinementSurfaces { ball { level (2 2); patchInfo { type wall; } } } resolveFeatureAngle 30; refinementRegions { } locationInMesh (1.21 0.31 0.29); allowFreeStandingZoneFaces true; }\nsnapControls { nSmoothPatch 3; tolerance 2.0; nSolveIter 30; nRelaxIter 5; nFeatureSnapIter 10; implicitFeatureSnap false; explicitFeatureSnap false; multiRegionFeatureSnap false; }\naddLayersControls { relativeSizes true; layers { } expansionRatio 1.0; finalLayerThickness 0.3; minThickness 0.1; nGrow 0; featureAngle 60; nRelaxIter 3; nSmoothSurfaceNormals 1; nSmoothNormals 3; nSmoothThickness 10; maxFaceThicknessRatio 0.5; maxThicknessToMedialRatio 0.3; minMedialAxisAngle 90; nBufferCellsNoExtrude 0; nLayerIter 50; }\nmeshQualityControls { maxNonOrtho 65; maxBoundarySkewness 20; maxInternalSkewness 4; maxConcave 80; minVol 1e-13; minTetQuality 1e-15; minArea -1; minTwist 0.02; minDeterminant 0.001; minFaceWeight 0.05; minVolRatio 0.01; minTriangleTwist -1; nSmoothScale 4; errorReduction 0.75; }\nmergeTolerance 1e-6;\n");
    foam(case, &["blockMesh"]);
    foam(case, &["snappyHexMesh", "-overwrite"]);
    write_fields(
        case,
        "    inlet { type fixedValue; value uniform (1 0 0); }\n    outlet { type inletOutlet; inletValue uniform (0 0 0); value uniform (1 0 0); }\n    far { type slip; }\n    ball { type noSlip; }\n",
        "    inlet { type zeroGradient; }\n    outlet { type fixedValue; value uniform 0; }\n    far { type zeroGradient; }\n    ball { type zeroGradient; }\n",
    );
    foam(case, &["simpleFoam"]);
    let time = latest_time(case);
    let points = probe_points(case);
    write_probes(case, &points);
    foam(case, &["postProcess", "-dict", "system/probesDict", "-time", &time, "-fields", "(U)"]);
    let values = read_probe_values(case, &time, points.len());
    let field = ImportedField::from_openfoam(case, TimeSelection::Latest, &ImportOptions::default(), onset()).unwrap();
    let (worst, n) = compare("snappyHexMesh around a sphere (ascii)", &field, &points, &values, 1.0);
    assert!(n > 500, "{n} probes compared");
    assert!(worst < 1e-9, "cellPoint against OpenFOAM's probes: {worst:e}");
}
