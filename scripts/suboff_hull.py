"""The SUBOFF hull radius of Groves et al. (1989), for the scripts that place points on or above
the hull (the same equations as crates/towline-vehicle/src/geometry/suboff/hull.rs)."""
import math


def hull_radius(s):
    """Groves hull radius at s m aft of the nose, m."""
    ft = 0.3048
    x = s / ft
    rm = 5.0 / 6.0
    if x <= 0:
        return 0.0
    if x <= 3.333333:
        a = 0.3 * x - 1
        v = 1.126395101 * x * a ** 4 + 0.442874707 * x * x * a ** 3 + 1 - a ** 4 * (1.2 * x + 1)
        return rm * max(v, 0) ** (1 / 2.1) * ft
    if x <= 10.645833:
        return rm * ft
    if x <= 13.979167:
        rh, k0, k1 = 0.1175, 10.0, 44.6244
        xi = (13.979167 - x) / 3.333333
        v = (rh ** 2 + rh * k0 * xi ** 2 + (20 - 20 * rh ** 2 - 4 * rh * k0 - k1 / 3) * xi ** 3 + (-45 + 45 * rh ** 2 + 6 * rh * k0 + k1) * xi ** 4
             + (36 - 36 * rh ** 2 - 4 * rh * k0 - k1) * xi ** 5 + (-10 + 10 * rh ** 2 + rh * k0 + k1 / 3) * xi ** 6)
        return rm * math.sqrt(max(v, 0)) * ft
    if x <= 14.291667:
        return 0.1175 * rm * math.sqrt(max(1 - (3.2 * x - 44.733333) ** 2, 0)) * ft
    return 0.0
