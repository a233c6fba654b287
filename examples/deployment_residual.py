#!/usr/bin/env python3
"""Residual vibration of the WI deployment against its duration T: the amplitude of the tip's
U2 after the joints have come to rest, for T = 2 ... 30 s (all three joints' cycloidal
profiles take T). The minima lie one period of the link's first bending mode apart (1.32 s at
n = 6), and fall as T grows; the fastest deployments diverge (the small-angle model beyond its
range).

    PYTHONPATH=build/python python3 examples/deployment_residual.py [scenes/deployment.toml] [-o residual.png]

Needs matplotlib (Debian: python3-matplotlib) for the figure.
"""
import argparse
import math
import sys

import numpy as np

import rfem


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="scenes/deployment.toml")
    parser.add_argument("-o", "--output", default="residual.png")
    # 0.1 s apart: the minima are 1.3 s apart, and 0.5 s would alias them
    parser.add_argument("--points", type=int, default=281)
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("deployment_residual.py: the figure needs matplotlib (apt install python3-matplotlib)")

    base = rfem.load(args.scene)
    durations = np.linspace(2.0, 30.0, args.points)
    settle = 10.0  # seconds of free vibration observed after the maneuver
    scenes = []
    for T in durations:
        values = {"time.end": T + settle}
        for j in range(3):
            values[f"base.joints[{j}].profile.duration"] = T
        scenes.append(base.with_overrides(values))
    results = rfem.run_many(scenes)
    residual = [np.abs(r.U2[r.t >= T]).max() if r.ok else np.nan for T, r in zip(durations, results)]
    omega1 = rfem.Model(base).natural_frequencies(1)[0]
    period = 2 * math.pi / omega1

    fig, ax = plt.subplots(figsize=(9, 5))
    ax.semilogy(durations, residual, "o-", ms=2, lw=1)
    failed = [T for T, r in zip(durations, results) if not r.ok]
    if failed:  # the small-angle model diverges on the fastest deployments
        ax.axvspan(min(failed), max(failed), color="red", alpha=0.12, label="diverged")
        ax.legend()
    for k in range(1, int(durations[-1] / period) + 1):
        ax.axvline(k * period, color="grey", lw=0.6, ls="--")
    ax.set_xlabel("maneuver duration T [s]")
    ax.set_ylabel("residual |U2| after the maneuver [m]")
    ax.set_title(f"{args.scene}: residual vibration against the duration T of all three joint profiles\n"
                 f"dashed: whole periods of the first mode of the clamped link at rest ({period:.2f} s)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}; first period {period:.3f} s")
    for T, a in zip(durations, residual):
        print(f"T = {T:6.2f} s  residual {a:.3e} m")


if __name__ == "__main__":
    main()
