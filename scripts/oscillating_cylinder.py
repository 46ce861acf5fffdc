#!/usr/bin/env python3
"""Figures of an oscillating_cylinder run (cases/oscillating_cylinder; docs/validation.md).

The cylinder moves as x(t) = -A sin(omega t) (velocity U(t) = -A omega cos(omega t); units of D
and U_max, so A omega = 1) in fluid at rest. From OUTPUT/forces.csv and OUTPUT/probes.csv:

  * the in-line force coefficient cx = F / (rho U_max^2 D / 2) over the periods from --from on:
    its largest and smallest value, and the Morison coefficients that fit it best (least squares)
        cx = -C_D |U| U - C_a (pi / 2) dU/dt,
    C_D the drag coefficient, C_a the added-mass coefficient (the added mass rho pi D^2 / 4 in
    units of rho U_max^2 D / 2 is pi / 2);
  * OUTPUT/profiles.csv (x,phase_deg,y,u,v): u and v along the vertical lines x = -0.6, 0, 0.6,
    1.2 at the phase angles 180, 210, 330 degrees (omega t) of the last full period (NaN where
    the cylinder covers a probe);
  * OUTPUT/forces_fit.csv (t_over_T,cx,morison) and OUTPUT/profile_<phase>.dat (gnuplot blocks,
    one per line x: y u v) for plots.

Usage: oscillating_cylinder.py OUTPUT [--period 5] [--from 2]
Prints `name = value` lines (scripts/validate.sh reads them).
"""
import argparse
import csv
import math
import os
import sys


def table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return rows


def morison_fit(rows):
    """Least squares of cx = C_D a + C_a b over (a, b, cx) rows: the 2 x 2 normal equations."""
    saa = sum(a * a for a, _, _ in rows)
    sab = sum(a * b for a, b, _ in rows)
    sbb = sum(b * b for _, b, _ in rows)
    sac = sum(a * c for a, _, c in rows)
    sbc = sum(b * c for _, b, c in rows)
    det = saa * sbb - sab * sab
    return (sac * sbb - sbc * sab) / det, (saa * sbc - sab * sac) / det


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--period", type=float, default=5.0)
    ap.add_argument("--from", dest="first", type=float, default=2.0, help="periods skipped at the start")
    args = ap.parse_args()
    T = args.period
    omega = 2 * math.pi / T

    forces = table(os.path.join(args.output, "forces.csv"))
    t = [float(r["time"]) for r in forces]
    cx = [float(r["cx"]) for r in forces]
    last = math.floor(t[-1] / T + 1e-9)
    if last <= args.first:
        sys.exit(f"{args.output}: the run ends at t = {t[-1]:g} ({last} periods), not after --from {args.first:g} periods")
    velocity = [-math.cos(omega * s) for s in t]      # U = -A omega cos(omega t), A omega = 1
    acceleration = [omega * math.sin(omega * s) for s in t]
    basis = [(-abs(u) * u, -(math.pi / 2) * du) for u, du in zip(velocity, acceleration)]
    window = [k for k, s in enumerate(t) if args.first * T - 1e-9 <= s <= last * T + 1e-9]
    c_d, c_a = morison_fit([(basis[k][0], basis[k][1], cx[k]) for k in window])
    fit = [c_d * a + c_a * b for a, b in basis]
    span = max(cx[k] for k in window) - min(cx[k] for k in window)
    rms = math.sqrt(sum((cx[k] - fit[k]) ** 2 for k in window) / len(window)) / span
    print(f"# periods {args.first:g} to {last:g} (t = {args.first * T:g} to {last * T:g})")
    print(f"cx_max = {max(cx[k] for k in window):.4f}")
    print(f"cx_min = {min(cx[k] for k in window):.4f}")
    print(f"C_D = {c_d:.4f}")
    print(f"C_a = {c_a:.4f}")
    print(f"morison_rms_residual = {rms:.4f}")
    with open(os.path.join(args.output, "forces_fit.csv"), "w") as f:
        f.write("t_over_T,cx,morison\n")
        for s, c, m in zip(t, cx, fit):
            f.write(f"{s / T:.6f},{c:.6g},{m:.6g}\n")

    probes = table(os.path.join(args.output, "probes.csv"))
    tp = [float(r["time"]) for r in probes]
    names = [k[:-2] for k in probes[0] if k.endswith("_u")]
    count = 1 + max(int(n.split("_y")[1]) for n in names)
    start = (last - 1) * T
    rows = []
    for phase in (180, 210, 330):
        when = start + phase / 360 * T
        row = probes[min(range(len(tp)), key=lambda k: abs(tp[k] - when))]
        for name in names:
            line, index = name.split("_y")
            x = -float(line[2:]) if line.startswith("xm") else float(line[1:])
            y = -1.2 + 2.4 * int(index) / (count - 1)
            rows.append((x, phase, y, float(row[name + "_u"]), float(row[name + "_v"])))
    with open(os.path.join(args.output, "profiles.csv"), "w") as f:
        f.write("x,phase_deg,y,u,v\n")
        for x, phase, y, u, v in rows:
            f.write(f"{x:g},{phase},{y:.4f},{u:.6g},{v:.6g}\n")
    # The same for gnuplot: one file per phase, one block (index 0..3) per line x.
    for phase in (180, 210, 330):
        with open(os.path.join(args.output, f"profile_{phase}.dat"), "w") as f:
            for x in (-0.6, 0.0, 0.6, 1.2):
                f.write(f"# x = {x:g}: y u v\n")
                for xx, ph, y, u, v in rows:
                    if ph == phase and abs(xx - x) < 1e-9:
                        f.write(f"{y:.4f} {u:.6g} {v:.6g}\n")
                f.write("\n\n")


if __name__ == "__main__":
    main()
