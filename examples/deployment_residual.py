#!/usr/bin/env python3
"""Residual vibration of the WI deployment against its duration T: the amplitude of the tip's
U2 after the joints have come to rest, for T = 2 ... 30 s (all three joints' cycloidal
profiles take T). Its minima fall where T is near a whole number of periods of the link's first
bending mode.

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
    parser.add_argument("--points", type=int, default=57)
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
    ax.semilogy(durations, residual, "o-", ms=3)
    for k in range(1, int(durations[-1] / period) + 1):
        ax.axvline(k * period, color="grey", lw=0.6, ls="--")
    ax.set_xlabel("maneuver duration T [s]")
    ax.set_ylabel("residual |U2| after the maneuver [m]")
    ax.set_title(f"{base.title}\nresidual vibration; dashed: whole periods of the first mode "
                 f"(clamped link at rest, {period:.2f} s)")
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}; first period {period:.3f} s")
    for T, a in zip(durations, residual):
        print(f"T = {T:6.2f} s  residual {a:.3e} m")


if __name__ == "__main__":
    main()
