#!/usr/bin/env python3
"""Report of the OpenFOAM validation run (scripts/openfoam_validation.sh; issue 5 item 6).

For the cases under OUT (aff1-3.05, aff1-5.14, aff8-4-propeller, aff8-4-no-propeller):
- resistance from each case's forces function object against the DTMB tow tank (Table 14) and
  the built-in model;
- Cp on the HU taps (probes 2 mm off the wall, cellPoint; reference p at x/L = 0.875,
  r/Rmax = 2.7 as in the experiment) against the AFF-8 wind-tunnel data;
- the built-in model's flow against OpenFOAM's on planes x/L = 0.904, 0.978 and 0.1 m behind
  the sail (towline flow sample on both), RMS over the plane and a vertical profile plot;
- the paper's cables from the twelve tow points in the AFF-8 OpenFOAM flows against the same
  sweeps in the built-in flow (out/paper-comparison).
Writes OUT/report.md and SVG plots OUT/*.svg. Standard library only.

    python3 scripts/openfoam_validation_report.py [OUT]
"""
import csv, json, math, os, subprocess, sys

from suboff_hull import hull_radius

OUT = sys.argv[1] if len(sys.argv) > 1 else "out/foam-validation"
T = os.environ.get("TOWLINE", "target/release/towline")
L, RMAX = 4.356, 0.254
env = dict(os.environ, WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))
CASES = {
    "aff1-3.05": ("suboff-aff1", 3.0455, False),
    "aff1-5.14": ("suboff-aff1", 5.1444, False),
    "aff8-4-propeller": ("suboff-aff8", 4.0, True),
    "aff8-4-no-propeller": ("suboff-aff8", 4.0, False),
}
TANK = {3.0455: 87.4, 5.1444: 242.2}
report = ["# OpenFOAM validation run (issue 5 item 6)\n", "Produced by `bash scripts/openfoam_validation.sh` and this script.\n"]


def run(args, **kw):
    return subprocess.run(args, env=env, check=True, capture_output=True, text=True, **kw)


def scenario(path, vehicle, speed, flow_lines):
    with open(path, "w") as f:
        f.write(f'name = "validation"\n[vehicle]\nmodel = "{vehicle}"\nspeed = {speed}\n[flow]\n{flow_lines}\n')
    return path


def forces(sc):
    return json.loads(run([T, "flow", "forces", sc]).stdout)


def svg_plot(path, title, xlabel, ylabel, series):
    """series: list of (label, [(x, y)], colour, dashed, points_only)."""
    W, H, ml, mr, mt, mb = 760, 480, 70, 20, 40, 50
    xs = [p[0] for s in series for p in s[1]]
    ys = [p[1] for s in series for p in s[1]]
    if not xs:
        return
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    if x1 == x0:
        x1 += 1
    if y1 == y0:
        y1 += 1
    pad = 0.05 * (y1 - y0)
    y0, y1 = y0 - pad, y1 + pad
    X = lambda x: ml + (x - x0) / (x1 - x0) * (W - ml - mr)
    Y = lambda y: H - mb - (y - y0) / (y1 - y0) * (H - mt - mb)
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>', f'<text x="{W/2}" y="22" text-anchor="middle" font-size="15">{title}</text>',
         f'<rect x="{ml}" y="{mt}" width="{W-ml-mr}" height="{H-mt-mb}" fill="none" stroke="black"/>']
    for k in range(6):
        xv = x0 + (x1 - x0) * k / 5
        yv = y0 + (y1 - y0) * k / 5
        o.append(f'<text x="{X(xv):.1f}" y="{H-mb+16}" text-anchor="middle">{xv:.3g}</text>')
        o.append(f'<text x="{ml-6}" y="{Y(yv)+4:.1f}" text-anchor="end">{yv:.3g}</text>')
    o.append(f'<text x="{W/2}" y="{H-12}" text-anchor="middle">{xlabel}</text>')
    o.append(f'<text x="16" y="{H/2}" text-anchor="middle" transform="rotate(-90 16 {H/2})">{ylabel}</text>')
    for i, (label, pts, colour, dashed, dots) in enumerate(series):
        if dots:
            for x, y in pts:
                o.append(f'<circle cx="{X(x):.1f}" cy="{Y(y):.1f}" r="3.5" fill="{colour}"/>')
        else:
            d = " ".join(f"{X(x):.1f},{Y(y):.1f}" for x, y in pts)
            dash = ' stroke-dasharray="6,4"' if dashed else ""
            o.append(f'<polyline points="{d}" fill="none" stroke="{colour}" stroke-width="2"{dash}/>')
        ly = mt + 18 + 18 * i
        o.append(f'<line x1="{W-mr-230}" y1="{ly-4}" x2="{W-mr-205}" y2="{ly-4}" stroke="{colour}" stroke-width="3"/>')
        o.append(f'<text x="{W-mr-200}" y="{ly}">{label}</text>')
    o.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(o))


def sample(sc, points):
    pts = os.path.join(OUT, "points.csv")
    res = os.path.join(OUT, "values.csv")
    with open(pts, "w") as f:
        f.write("x,y,z\n" + "".join(f"{x},{y},{z}\n" for x, y, z in points))
    run([T, "flow", "sample", sc, "--points", pts, "--out", res])
    with open(res) as f:
        return [r for r in csv.DictReader(f)]


present = [c for c in CASES if os.path.exists(os.path.join(OUT, c, "towline-case.json")) and os.path.isdir(os.path.join(OUT, c, "postProcessing"))]

# 1. Resistance.
report.append("\n## Resistance\n\n| case | cells | OpenFOAM R (N) | friction | pressure | built-in model R (N) | tow tank (N) | OpenFOAM vs tank |\n|---|---|---|---|---|---|---|---|")
for c in present:
    vehicle, u, prop = CASES[c]
    sc = scenario(os.path.join(OUT, f"{c}.toml"), vehicle, u, f'model = "openfoam"\ncase = "{os.path.abspath(os.path.join(OUT, c))}"')
    f = forces(sc)
    sb = scenario(os.path.join(OUT, f"{c}-builtin.toml"), vehicle, u, f'model = "suboff"\npropeller = {str(prop).lower()}')
    fb = forces(sb)
    cells = "?"
    try:
        log = open(os.path.join(OUT, c, "log.checkMesh")).read()
        cells = next(l.split()[-1] for l in log.splitlines() if l.strip().startswith("cells:"))
    except (OSError, StopIteration):
        pass
    tank = TANK.get(u)
    rel = f"{100 * (f['resistance'] / tank - 1):+.1f}%" if tank and vehicle == "suboff-aff1" else "–"
    report.append(f"| {c} | {cells} | {f['resistance']:.1f} | {f['friction']:.1f} | {f['pressure']:.1f} | {fb['resistance']:.1f} | {tank if (tank and vehicle == 'suboff-aff1') else '–'} | {rel} |")
report.append("\n(With the propeller on, OpenFOAM's hull force includes the thrust deduction the disk induces; the built-in model's resistance is that of the towed hull.)\n")

# 2. Cp on the HU taps.
taps = {}
with open("data/refdata/suboff_groves1989_table7_hull_tap_offsets.csv") as f:
    for r in csv.DictReader(l for l in f if not l.startswith("#")):
        taps[r["tap"]] = (float(r["x_m"]), float(r["R_m"]))
data = {}
with open("data/refdata/suboff_aff8_surface_cp.csv") as f:
    for r in csv.DictReader(l for l in f if not l.startswith("#")):
        if r["tap"].startswith("HU"):
            data[r["tap"]] = (float(r["x_over_L"]), float(r["Cp"]))
names = [t for t in data if t in taps and taps[t][1] > 0.01]
for c in [c for c in present if c.startswith("aff1")][:1]:
    d = os.path.join(OUT, c)
    pts = [(-taps[t][0], 0.0, taps[t][1] + 0.002) for t in names] + [(-0.875 * L, 2.7 * RMAX, 0.0)]
    with open(os.path.join(d, "system", "tapProbes"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object tapProbes; }\n")
        f.write('type probes;\nlibs ("libsampling.so");\nfields (p);\ninterpolationScheme cellPoint;\nprobeLocations (\n')
        f.write("".join(f"    ({x} {y} {z})\n" for x, y, z in pts) + ");\n")
    run(["postProcess", "-func", "tapProbes", "-latestTime", "-case", d])
    base = os.path.join(d, "postProcessing", "tapProbes")
    tdir = sorted(os.listdir(base), key=float)[-1]
    last = [l for l in open(os.path.join(base, tdir, "p")) if not l.startswith("#")][-1].split()[1:]
    p = [float(v) for v in last]
    u = CASES[c][1]
    cp = [(pi - p[-1]) / (0.5 * u * u) for pi in p[:-1]]
    rows, err = [], []
    for t, v in zip(names, cp):
        xl, meas = data[t]
        rows.append((xl, meas, v))
        if 0.3 <= xl <= 0.85:
            err.append(v - meas)
    rms = math.sqrt(sum(e * e for e in err) / len(err)) if err else float("nan")
    report.append(f"\n## Cp on the HU taps ({c}, probes 2 mm off the wall, reference at x/L = 0.875, r/Rmax = 2.7)\n")
    report.append(f"RMS difference from the AFF-8 wind-tunnel taps over x/L 0.3–0.85: **{rms:.4f}** ({len(err)} taps).\n\n| tap | x/L | measured | OpenFOAM |\n|---|---|---|---|")
    for t, (xl, meas, v) in zip(names, rows):
        report.append(f"| {t} | {xl:.3f} | {meas:+.3f} | {v:+.3f} |")
    svg_plot(os.path.join(OUT, "cp-hu-taps.svg"), f"Cp on the upper meridian: OpenFOAM ({c}) and the AFF-8 taps", "x/L", "Cp",
             [("measured (AFF-8 HU taps)", [(r[0], r[1]) for r in rows], "#c00", False, True), ("OpenFOAM AFF-1", [(r[0], r[2]) for r in rows], "#06c", False, False)])

# 3. Wake planes: built-in model against OpenFOAM.
report.append("\n## The built-in model's flow against OpenFOAM's\n\nRMS of ‖Δu‖/U over a plane (y, z in ±0.4 m, 0–0.6 m up for the sail plane; points inside the vehicle left out) and a vertical profile through the top (plots).\n\n| case | plane | RMS of ‖Δu‖/U | largest ‖Δu‖/U |\n|---|---|---|---|")
planes = [("x/L = 0.904", -0.904 * L, -0.4, 0.4), ("x/L = 0.978", -0.978 * L, -0.4, 0.4), ("0.1 m behind the sail", -1.393, 0.0, 0.6)]
for c in [c for c in present if c in ("aff1-3.05", "aff8-4-no-propeller", "aff8-4-propeller")]:
    vehicle, u, prop = CASES[c]
    so = os.path.join(OUT, f"{c}.toml")
    sb = os.path.join(OUT, f"{c}-builtin.toml")
    for name, x, z0, z1 in planes:
        if "sail" in name and vehicle == "suboff-aff1":
            continue
        grid = [(x, -0.4 + 0.8 * i / 20, z0 + (z1 - z0) * k / 20) for i in range(21) for k in range(21)]
        a, b = sample(so, grid), sample(sb, grid)
        diffs = []
        for ra, rb in zip(a, b):
            if ra["inside"] == "1" or rb["inside"] == "1":
                continue
            du = [float(ra[q]) - float(rb[q]) for q in "uvw"]
            diffs.append(math.sqrt(sum(v * v for v in du)) / u)
        rms = math.sqrt(sum(v * v for v in diffs) / len(diffs)) if diffs else float("nan")
        report.append(f"| {c} | {name} | {rms:.3f} | {max(diffs) if diffs else float('nan'):.3f} |")
        # The profile: vertical through the sail's wake; at 45° between the fins elsewhere.
        if "sail" in name:
            line = [(x, 0.0, z0 + (z1 - z0) * k / 60) for k in range(61)]
            radius = lambda r: float(r["z"])
        else:
            line = [(x, 0.6 * k / 60 / math.sqrt(2), 0.6 * k / 60 / math.sqrt(2)) for k in range(61)]
            radius = lambda r: math.hypot(float(r["y"]), float(r["z"]))
        la, lb = sample(so, line), sample(sb, line)
        tag = c + "-" + ("behind-sail" if "sail" in name else "xL" + name.split("=")[1].strip().replace(".", ""))
        svg_plot(os.path.join(OUT, f"wake-{tag}.svg"), f"{c}, {name}: axial velocity " + ("above the hull top" if "sail" in name else "along the 45° ray"),
                 "z (m)" if "sail" in name else "r (m) from the axis", "-u/U",
                 [("OpenFOAM", [(radius(r), -float(r["u"]) / u) for r in la if r["inside"] == "0"], "#06c", False, False),
                  ("built-in model", [(radius(r), -float(r["u"]) / u) for r in lb if r["inside"] == "0"], "#c60", True, False)])

# 4. The paper's cables in the OpenFOAM flows.
report.append("\n## The paper's cables from the twelve tow points: OpenFOAM flow against the built-in flow\n")
for c, builtin in [("aff8-4-propeller", "straight-propeller"), ("aff8-4-no-propeller", "straight-no-propeller")]:
    for cable in ["6m", "0.5m"]:
        fo = os.path.join(OUT, f"sweep-{c}-{cable}", "sweep.csv")
        fb = os.path.join("out", "paper-comparison", cable, builtin, "sweep.csv")
        if not (os.path.exists(fo) and os.path.exists(fb)):
            continue
        ro = {r["tow_point"]: r for r in csv.DictReader(open(fo))}
        rb = {r["tow_point"]: r for r in csv.DictReader(open(fb))}
        report.append(f"\n**{cable} cable, {c}** — cable angle (°) and least clearance (mm), OpenFOAM / built-in\n\n| point | angle OpenFOAM | angle built-in | clearance OpenFOAM | clearance built-in | tension OpenFOAM (N) | tension built-in (N) |\n|---|---|---|---|---|---|---|")
        for k in range(1, 13):
            p = f"paper-{k}"
            if p in ro and p in rb:
                a, b = ro[p], rb[p]
                report.append(f"| {k} | {float(a['cable_angle_deg']):.2f} | {float(b['cable_angle_deg']):.2f} | {1000*float(a['min_clearance'] or 0):.0f} | {1000*float(b['min_clearance'] or 0):.0f} | {float(a['tow_tension']):.1f} | {float(b['tow_tension']):.1f} |")

with open(os.path.join(OUT, "report.md"), "w") as f:
    f.write("\n".join(report) + "\n")
print("\n".join(report))
