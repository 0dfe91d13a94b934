#!/usr/bin/env python3
"""MoorDyn 2.7 (PyPI `moordyn`) transients for towline's validation test (docs/validation.md,
"Transients against MoorDyn"): writes the fixtures that
crates/towline-core/tests/transients_match_moordyn.rs reads, so the test runs without PyPI.

Run it with the benchmark's virtual environment (bash bench/run.sh creates it):

    bench/.venv/bin/python scripts/moordyn_transient_fixture.py

Both cases use the paper's Table 1 cable (6 m, 60 segments, d 0.01 m, m' 0.0628 kg/m, EA 110 kN,
Cn 1.8, Ct 0.025 on the wetted surface, zeta = 1 internal damping) with its buoy (1e-4 kg,
1.5e-4 m3, CdA 0.0034 m2 in every direction, Ca 0.5): MoorDyn's free point has the isotropic
drag law 0.5 rho CdA |w| w. The tow point is MoorDyn's coupled point 20 m deep (no seabed or free
surface in reach). MoorDyn runs RK4 at dtM = 5e-5 s with a 0.01 s coupling interval.

- sudden_start: the tow point held still in a uniform 4 m/s current along +x; the line starts
  from MoorDyn's own initial geometry between (0, 0, -20) and (6, 0, -20) (a catenary between the
  ends, its pitfall 3), at rest; 10 s.
- circle: still water; the tow point starts at rest at (0, 0, -20) and accelerates along a
  circle of radius 10 m turning to port (centre (0, 10, -20)) to 2 m/s with a smoothstep speed
  ramp over 3 s, then holds 2 m/s; the line starts from (0,0,-20)-(-6,0,-20), at rest; 15 s.

Each fixture is a CSV: the first block `node,x,y,z` is the line at t = 0 (frame of the test:
x, y, z with the tow point's depth removed, so the tow point starts at the origin); the second
block `t,end_x,end_y,end_z,fx,fy,fz,tow_x,tow_y,tow_z` every 0.1 s: the free end, the force the
line exerts on the tow point (N), the tow point.
"""
import math
import os
import sys
import tempfile

import moordyn

L, N = 6.0, 60
Z0 = -20.0
DT_M = 5e-5
DT_COUPLE = 0.01
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "crates", "towline-core", "tests", "fixtures")

INPUT = """--------------------- MoorDyn Input File ------------------------------------
towline transient fixture
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA     BA/-zeta    EI     Cd    Ca    CdAx   CaAx
(name)     (m)     (kg/m)     (N)    (N-s/-)    (N-m^2) (-)  (-)   (-)    (-)
cable      0.01    0.0628   110e3    -1.0       0.0    1.8   1.0   0.025  0.0
---------------------- POINTS --------------------------------
ID  Attachment  X     Y    Z     Mass   Volume  CdA    Ca
(#)  (-)        (m)   (m)  (m)   (kg)   (m^3)   (m^2)  (-)
1   Coupled     0     0   {z}    0      0       0      0
2   Free        {xe}  0   {z}    1e-4   1.5e-4  0.0034 0.5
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
{currents}        Currents
------------------------- need this line -------------------------------------
"""


def smoothstep(s):
    s = min(max(s, 0.0), 1.0)
    return s * s * (3.0 - 2.0 * s)


def circle_path(t, radius=10.0, speed=2.0, ramp=3.0):
    """Arc length, position and velocity of the tow point on the circle (relative to its start)."""
    # s(t) = V [∫ S]; ∫0^u S = u^3 - u^4/2 over the ramp (u = t/ramp), then V (t - ramp/2).
    if t < ramp:
        u = t / ramp
        s = speed * ramp * (u ** 3 - 0.5 * u ** 4)
        v = speed * smoothstep(u)
    else:
        s = speed * (t - 0.5 * ramp)
        v = speed
    th = s / radius
    pos = (radius * math.sin(th), radius * (1.0 - math.cos(th)), 0.0)
    vel = (v * math.cos(th), v * math.sin(th), 0.0)
    return pos, vel


def run(name, currents, x_end, duration, tow):
    folder = tempfile.mkdtemp(prefix="towline-moordyn-")
    path = os.path.join(folder, "line.txt")
    with open(path, "w") as f:
        f.write(INPUT.format(z=Z0, xe=x_end, l=L, n=N, dt=DT_M, currents=1 if currents else 0))
    if currents:
        with open(os.path.join(folder, "current_profile.txt"), "w") as f:
            f.write("current profile\nz ux uy uz\n(m) (m/s) (m/s) (m/s)\n-1000 4 0 0\n0 4 0 0\n")
    devnull = os.open(os.devnull, os.O_WRONLY)
    saved = os.dup(1)
    os.dup2(devnull, 1)
    rows = []
    try:
        s = moordyn.Create(path)
        p, v = tow(0.0)
        moordyn.Init_NoIC(s, [p[0], p[1], p[2] + Z0], list(v))
        line = moordyn.GetLine(s, 1)
        start = [moordyn.GetLineNodePos(line, i) for i in range(N + 1)]
        t = 0.0
        steps = round(duration / DT_COUPLE)
        every = round(0.1 / DT_COUPLE)
        force = [0.0, 0.0, 0.0]
        for k in range(steps + 1):
            p, v = tow(t)
            if k % every == 0:
                end = moordyn.GetLineNodePos(line, N)
                # Step returns the force of the line on the coupled point at the interval's end.
                rows.append((round(t, 6), end[0], end[1], end[2] - Z0, force[0], force[1], force[2], p[0], p[1], p[2]))
            if k == steps:
                break
            force = list(moordyn.Step(s, [p[0], p[1], p[2] + Z0], list(v), t, DT_COUPLE))
            t += DT_COUPLE
        moordyn.Close(s)
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, f"moordyn_{name}.csv"), "w") as f:
        f.write(f"# MoorDyn {getattr(moordyn, '__version__', '2.7')} RK4 dtM {DT_M} s; scripts/moordyn_transient_fixture.py\n")
        f.write("node,x,y,z\n")
        for i, q in enumerate(start):
            f.write(f"{i},{q[0]!r},{q[1]!r},{q[2] - Z0!r}\n")
        f.write("t,end_x,end_y,end_z,fx,fy,fz,tow_x,tow_y,tow_z\n")
        for r in rows:
            f.write(",".join(repr(x) for x in r) + "\n")
    print(f"{name}: {len(rows)} rows; end at t = {rows[-1][0]}: {rows[-1][1:4]}; tow force {rows[-1][4:7]}")


def main():
    run("sudden_start", True, L, 10.0, lambda t: ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    run("circle", False, -L, 15.0, circle_path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
