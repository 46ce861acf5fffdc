"""Figures of cylinder runs (scripts/validate.sh dfg_2d1 | dfg_2d2 | cylinder), from the files a
towtank run writes: forces.csv, probes.csv (front, rear), samples/wake_centreline.csv.

usage:
  cylinder_figures.py steady RUN [--rear X] [--area A]   c_D, c_L, front - rear pressure, recirculation
                                                    length behind the rear point X (u < 0 on the wake centreline);
                                                    A: the reference area of the pressure and viscous drag parts
                                                    (default 1: a 2D run per unit span, L_ref = 1)
  cylinder_figures.py shedding RUN --from T         Strouhal number (lift zero crossings), mean and
                                                    amplitude of c_D and c_L over whole periods after T, and
                                                    the pressure difference half a period after the last lift maximum
  cylinder_figures.py pulse RUN --scale S             DFG 2D-3: the largest c_D and c_L and their times, and the
                                                    pressure difference at the end; times divided by S (10: in seconds)
  cylinder_figures.py convergence F1 F2 F3          observed order, Richardson extrapolation and the
                                                    fine-grid convergence index (Roache; refinement ratio 2)
                                                    of values on the coarse, medium and fine grids
Prints key = value lines. Only the Python standard library: run with /usr/bin/python3.
"""
import csv
import math
import sys


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    return {name: [float(r[k]) for r in rows[1:]] for k, name in enumerate(head)}


def recirculation_end(sample, rear):
    x, u = sample["x"], sample["u"]
    for k in range(1, len(x)):
        if x[k] > rear and u[k - 1] < 0 <= u[k]:
            return x[k - 1] + (x[k] - x[k - 1]) * (-u[k - 1]) / (u[k] - u[k - 1])
    return float("nan")


def steady(run, rear, area=1.0):
    forces = table(f"{run}/forces.csv")
    print(f"c_D = {forces['cx'][-1]:.6f}")
    print(f"c_L = {forces['cy'][-1]:.6f}")
    print(f"c_D_pressure = {forces['fx_pressure'][-1] / (0.5 * area):.6f}")
    print(f"c_D_viscous = {forces['fx_viscous'][-1] / (0.5 * area):.6f}")
    try:
        probes = table(f"{run}/probes.csv")
        print(f"delta_p = {probes['front_p'][-1] - probes['rear_p'][-1]:.6f}")
    except FileNotFoundError:
        pass
    end = recirculation_end(table(f"{run}/samples/wake_centreline.csv"), rear)
    print(f"recirculation_length = {end - rear:.6f}")


def crossings(t, f, rising):
    """Times where f crosses its mean upwards (rising) or downwards, linearly interpolated."""
    mean = sum(f) / len(f)
    out = []
    for k in range(1, len(t)):
        a, b = f[k - 1] - mean, f[k] - mean
        if (rising and a < 0 <= b) or (not rising and a > 0 >= b):
            out.append(t[k - 1] + (t[k] - t[k - 1]) * a / (a - b))
    return out


def shedding(run, start):
    forces = table(f"{run}/forces.csv")
    keep = [k for k, t in enumerate(forces["time"]) if t >= start]
    t = [forces["time"][k] for k in keep]
    cl, cd = [forces["cy"][k] for k in keep], [forces["cx"][k] for k in keep]
    up = crossings(t, cl, True)
    if len(up) < 3:
        print("periods = 0 (no shedding after t = %g)" % start)
        return
    period = (up[-1] - up[0]) / (len(up) - 1)
    window = [k for k, tk in enumerate(t) if up[0] <= tk <= up[-1]]
    print(f"periods = {len(up) - 1}")
    print(f"strouhal = {1 / period:.6f}")
    print(f"c_D_mean = {sum(cd[k] for k in window) / len(window):.6f}")
    print(f"c_D_amplitude = {(max(cd[k] for k in window) - min(cd[k] for k in window)) / 2:.6f}")
    print(f"c_L_amplitude = {(max(cl[k] for k in window) - min(cl[k] for k in window)) / 2:.6f}")
    print(f"c_L_mean = {sum(cl[k] for k in window) / len(window):.6f}")  # 0 for a symmetric body
    print(f"c_D_max = {max(cd[k] for k in window):.6f}")
    print(f"c_L_max = {max(cl[k] for k in window):.6f}")
    try:
        probes = table(f"{run}/probes.csv")
    except FileNotFoundError:
        return
    # Schaefer & Turek: Delta p at t0 + 1/(2 f), t0 the time of a lift maximum (the last one
    # that leaves half a period of history after it).
    peaks = [t[k] for k in range(1, len(t) - 1) if cl[k - 1] < cl[k] >= cl[k + 1] and t[k] + period / 2 <= t[-1]]
    at = peaks[-1] + period / 2
    pt = probes["time"]
    j = next(k for k in range(1, len(pt)) if pt[k] >= at)
    w = (at - pt[j - 1]) / (pt[j] - pt[j - 1])
    dp = [probes["front_p"][k] - probes["rear_p"][k] for k in (j - 1, j)]
    print(f"delta_p_half_period_after_lift_max = {dp[0] + w * (dp[1] - dp[0]):.6f}")


def pulse(run, scale):
    forces = table(f"{run}/forces.csv")
    t, cd, cl = forces["time"], forces["cx"], forces["cy"]
    k = max(range(len(t)), key=lambda i: cd[i])
    print(f"c_D_max = {cd[k]:.6f}")
    print(f"t_c_D_max = {t[k] / scale:.6f}")
    k = max(range(len(t)), key=lambda i: cl[i])
    print(f"c_L_max = {cl[k]:.6f}")
    print(f"t_c_L_max = {t[k] / scale:.6f}")
    probes = table(f"{run}/probes.csv")
    print(f"delta_p_end = {probes['front_p'][-1] - probes['rear_p'][-1]:.6f}")


def convergence(f1, f2, f3):
    """f1 coarse, f2 medium, f3 fine; refinement ratio 2."""
    e21, e32 = f2 - f1, f3 - f2
    if e32 == 0 or e21 / e32 <= 0:
        print("order = nan (not monotone)")
        print(f"gci_fine = {abs(e32) / abs(f3) if f3 else float('nan'):.6f}")
        return
    p = math.log(e21 / e32) / math.log(2)
    extrapolated = f3 + e32 / (2 ** p - 1)
    print(f"order = {p:.3f}")
    print(f"extrapolated = {extrapolated:.6f}")
    print(f"gci_fine = {1.25 * abs(e32 / f3) / (2 ** p - 1):.6f}")


def main():
    mode = sys.argv[1]
    if mode == "steady":
        rear = float(sys.argv[sys.argv.index("--rear") + 1]) if "--rear" in sys.argv else 0.5
        area = float(sys.argv[sys.argv.index("--area") + 1]) if "--area" in sys.argv else 1.0
        steady(sys.argv[2], rear, area)
    elif mode == "shedding":
        shedding(sys.argv[2], float(sys.argv[sys.argv.index("--from") + 1]))
    elif mode == "pulse":
        pulse(sys.argv[2], float(sys.argv[sys.argv.index("--scale") + 1]) if "--scale" in sys.argv else 1.0)
    elif mode == "convergence":
        convergence(*(float(v) for v in sys.argv[2:5]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
