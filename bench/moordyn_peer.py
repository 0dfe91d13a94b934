#!/usr/bin/env python3
"""towline against MoorDyn 2.7 (PyPI `moordyn`) on the paper's Table 1 cable (issue 2, item 7).

Case: 6 m cable, 60 segments, d = 0.01 m, m' = 0.0628 kg/m, EA = 110 kN, Cn = 1.8, Ct = 0.025
(wetted-surface reference in both codes), internal damping zeta = 1 (MoorDyn's BA = -1 and
towline's damping_ratio = 1 are the same convention), buoy of 1e-4 kg and 1.5e-4 m3 with
CdA = 0.0034 m2 and Ca = 0.5, relative stream 4 m/s, 20 s simulated, starting straight.

Both codes hold the tow point still in a uniform 4 m/s current along +x (MoorDyn reads it from
`current_profile.txt`). Towing MoorDyn's coupled end through still water instead is equivalent at
steady state, but from a straight start at rest MoorDyn then jerks node 0 to 4 m/s and goes to NaN
at t = 1.2 ms with RK4 at 1e-4 s; towline's straight start moves every node with the tow point. Each code is timed on its stepping loop only (MoorDyn: the Step loop;
towline: `wall_time_s` of summary.json, which excludes file writing), both in this process tree,
median of `--repeats` runs. Prints wall seconds per simulated second, the ratios, and the final
shapes' differences against the converged (static) towline solution.
"""
import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import moordyn

L, N, U, T_END = 6.0, 60, 4.0, 20.0
DEPTH_Z = -20.0

MOORDYN_FILE = """--------------------- MoorDyn Input File ------------------------------------
towline benchmark: paper Table 1 cable with buoy
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA     BA/-zeta    EI     Cd    Ca    CdAx   CaAx
(name)     (m)     (kg/m)     (N)    (N-s/-)    (N-m^2) (-)  (-)   (-)    (-)
cable      0.01    0.0628   110e3    -1.0       0.0    1.8   1.0   0.025  0.0
---------------------- POINTS --------------------------------
ID  Attachment  X     Y    Z     Mass   Volume  CdA    Ca
(#)  (-)        (m)   (m)  (m)   (kg)   (m^3)   (m^2)  (-)
1   Coupled     0     0   {z}    0      0       0      0
2   Free        {l}   0   {z}    1e-4   1.5e-4  0.0034 0.5
---------------------- LINES --------------------------------------
ID   LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs
(#)  (name)    (#)      (#)      (m)       (-)      (-)
1    cable     1        2        {l}       {n}      -
---------------------- OPTIONS -----------------------------------------
{dt}     dtM
RK4      tScheme
9.81     g
1024     rho
200      WtrDpth
1        disableOutput
1        disableOutTime
0        writeLog
1        Currents
------------------------- need this line -------------------------------------
"""


def run_moordyn(dt, folder):
    path = os.path.join(folder, "cable.txt")
    with open(path, "w") as f:
        f.write(MOORDYN_FILE.format(z=DEPTH_Z, l=L, n=N, dt=dt))
    with open(os.path.join(folder, "current_profile.txt"), "w") as f:
        f.write("current profile\nz ux uy uz\n(m) (m/s) (m/s) (m/s)\n")
        f.write(f"-1000 {U} 0 0\n0 {U} 0 0\n")
    # A coupling interval that is an exact number of sub-steps (MoorDyn pitfall 4).
    sub = max(1, round(0.01 / dt))
    dt_couple = sub * dt
    steps = round(T_END / dt_couple)
    devnull = os.open(os.devnull, os.O_WRONLY)
    saved = os.dup(1)
    os.dup2(devnull, 1)  # MoorDyn prints a banner to C stdout
    try:
        s = moordyn.Create(path)
        x = [0.0, 0.0, DEPTH_Z]
        v = [0.0, 0.0, 0.0]
        # Init_NoIC: MoorDyn's initial-condition solve ignores currents (MoorDyn pitfall 2).
        moordyn.Init_NoIC(s, x, v)
        t = 0.0
        start = time.perf_counter()
        for k in range(steps):
            moordyn.Step(s, x, v, t, dt_couple)
            t += dt_couple
        wall = time.perf_counter() - start
        line = moordyn.GetLine(s, 1)
        tow = x
        shape = [[p - q for p, q in zip(moordyn.GetLineNodePos(line, i), tow)] for i in range(N + 1)]
        moordyn.Close(s)
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
    return wall, shape


def run_towline(exe, integrator, dt, folder, steady_start=False, duration=T_END, output_interval=1.0):
    out = os.path.join(folder, f"towline-{integrator}-{dt}-{steady_start}-{output_interval}")
    args = [
        exe, "run", "--quiet", "--out", out,
        # No vehicle: the tow point held still at the origin in a uniform current.
        "--set", "vehicle.model=none",
        "--set", "vehicle.tow_point=[0.0, 0.0, 0.0]",
        "--set", "flow.model=uniform",
        "--set", "vehicle.motion.type=fixed",
        "--set", f"environment.current=[{U}, 0.0, 0.0]",
        "--set", f"simulation.integrator={integrator}",
        "--set", f"simulation.time_step={dt}",
        "--set", f"simulation.duration={duration}",
        "--set", f"simulation.output_interval={output_interval}",
        "--set", f"simulation.vtk={'true' if output_interval < 1.0 else 'false'}",
        "--set", f"initial.shape={'steady' if steady_start else 'straight'}",
    ]
    started = time.perf_counter()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    whole = time.perf_counter() - started
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    summary["whole_process_s"] = whole
    shape = []
    with open(os.path.join(out, "final_shape.csv")) as f:
        next(f)
        for row in f:
            c = row.split(",")
            shape.append([float(c[2]), float(c[3]), float(c[4])])
    tow = shape[0]
    return summary["wall_time_s"], [[p - q for p, q in zip(node, tow)] for node in shape], summary


def max_diff(a, b):
    return max(math.dist(p, q) for p, q in zip(a, b))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--towline", default=os.path.join(os.path.dirname(__file__), "..", "target", "release", "towline"))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--moordyn-dt", type=float, default=1e-4)
    ap.add_argument("--implicit-dt", type=float, default=1e-2)
    ap.add_argument("--json", help="also write the numbers to this file")
    a = ap.parse_args()
    exe = os.path.abspath(a.towline)
    rk4_dt = a.moordyn_dt
    with tempfile.TemporaryDirectory() as tmp:
        md, rk, im, auto, whole = [], [], [], [], []
        for _ in range(a.repeats):
            w, md_shape = run_moordyn(a.moordyn_dt, tmp)
            md.append(w)
            w, rk_shape, rk_sum = run_towline(exe, "rk4", rk4_dt, tmp)
            rk.append(w)
            w, im_shape, im_sum = run_towline(exe, "implicit", a.implicit_dt, tmp)
            im.append(w)
            w, auto_shape, auto_sum = run_towline(exe, "implicit", "auto", tmp)
            auto.append(w)
            # The whole process as a user runs it: start-up, static solve, stepping, and every
            # output file (frames every 0.05 s with VTK), against MoorDyn's stepping loop alone.
            _, _, w_sum = run_towline(exe, "implicit", "auto", tmp, output_interval=0.05)
            whole.append(w_sum["whole_process_s"])
        _, converged, st_sum = run_towline(exe, "implicit", a.implicit_dt, tmp, steady_start=True, duration=a.implicit_dt)
    per_s = lambda w: statistics.median(w) / T_END
    r = {
        "case": "paper Table 1 cable, 6 m, 60 segments, 4 m/s, 20 s",
        "moordyn_version": getattr(moordyn, "__version__", "2.7"),
        "moordyn_rk4_dt": a.moordyn_dt,
        "towline_rk4_dt": rk4_dt,
        "towline_implicit_dt": a.implicit_dt,
        "moordyn_wall_per_sim_s": per_s(md),
        "towline_rk4_wall_per_sim_s": per_s(rk),
        "towline_implicit_wall_per_sim_s": per_s(im),
        "speedup_rk4_vs_moordyn": per_s(md) / per_s(rk),
        "speedup_implicit_vs_moordyn": per_s(md) / per_s(im),
        "towline_auto_wall_per_sim_s": per_s(auto),
        "speedup_auto_vs_moordyn": per_s(md) / per_s(auto),
        "towline_auto_steps": auto_sum["steps"],
        "towline_whole_process_s": statistics.median(whole),
        "speedup_whole_process_vs_moordyn_loop": statistics.median(md) / statistics.median(whole),
        "shape_diff_auto_vs_converged_m": max_diff(auto_shape, converged),
        "implicit_step_over_rk4_step": a.implicit_dt / rk4_dt,
        "shape_diff_implicit_vs_converged_m": max_diff(im_shape, converged),
        "shape_diff_rk4_vs_converged_m": max_diff(rk_shape, converged),
        "shape_diff_moordyn_vs_converged_m": max_diff(md_shape, converged),
        "shape_diff_moordyn_vs_towline_rk4_m": max_diff(md_shape, rk_shape),
        "towline_rk4_steady": rk_sum["steady"],
        "towline_implicit_steady": im_sum["steady"],
        "towline_peak_rss_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0,
        "raw_wall_s": {"moordyn": md, "towline_rk4": rk, "towline_implicit": im},
    }
    print(f"case: {r['case']} (median of {a.repeats})")
    print(f"{'code':<28}{'dt (s)':>10}{'wall s / sim s':>16}{'speed vs MoorDyn':>18}")
    print(f"{'MoorDyn 2.7 RK4':<28}{a.moordyn_dt:>10.1e}{per_s(md):>16.4f}{1.0:>17.2f}x")
    print(f"{'towline RK4':<28}{rk4_dt:>10.1e}{per_s(rk):>16.4f}{r['speedup_rk4_vs_moordyn']:>17.2f}x")
    print(f"{'towline implicit (gen-alpha)':<28}{a.implicit_dt:>10.1e}{per_s(im):>16.5f}{r['speedup_implicit_vs_moordyn']:>17.1f}x")
    print(f"{'towline implicit, adaptive':<28}{'auto':>10}{per_s(auto):>16.5f}{r['speedup_auto_vs_moordyn']:>17.1f}x  ({auto_sum['steps']} steps)")
    print(f"whole towline process (start-up, static solve, stepping, all files incl. 401 VTK frames): {r['towline_whole_process_s']:.3f} s "
          f"for {T_END:.0f} s simulated; MoorDyn's stepping loop alone {statistics.median(md):.2f} s: {r['speedup_whole_process_vs_moordyn_loop']:.0f}x")
    print(f"final shape, max node distance: implicit vs converged {r['shape_diff_implicit_vs_converged_m']:.2e} m "
          f"({100 * r['shape_diff_implicit_vs_converged_m'] / L:.4f}% of L); RK4 vs converged {r['shape_diff_rk4_vs_converged_m']:.2e} m; "
          f"MoorDyn vs converged {r['shape_diff_moordyn_vs_converged_m']:.2e} m; MoorDyn vs towline RK4 {r['shape_diff_moordyn_vs_towline_rk4_m']:.2e} m")
    print(f"towline peak resident memory (largest child process): {r['towline_peak_rss_mib']:.1f} MiB")
    ok = (
        r["speedup_rk4_vs_moordyn"] >= 5.6
        and r["speedup_implicit_vs_moordyn"] >= 231.0
        and r["speedup_whole_process_vs_moordyn_loop"] >= 100.0
        and r["shape_diff_implicit_vs_converged_m"] <= 1e-3 * L
        and r["shape_diff_auto_vs_converged_m"] <= 1e-3 * L
    )
    print("targets (RK4 >= 5.6x, implicit >= 231x, whole process >= 100x, within 0.1% of L):", "met" if ok else "NOT met")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(r, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
