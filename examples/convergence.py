#!/usr/bin/env python3
"""Rigid-element discretisation converging: the tip traces of WII (the paper's spin-up) for
n = 3, 6, 12, 24, and the largest difference of each from the next finer one.

    PYTHONPATH=build/python python3 examples/convergence.py [scenes/spinup.toml] [-o convergence.png]

Needs matplotlib (Debian: python3-matplotlib) for the figure.
"""
import argparse
import sys

import numpy as np

import rfem


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="scenes/spinup.toml")
    parser.add_argument("-o", "--output", default="convergence.png")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("convergence.py: the figure needs matplotlib (apt install python3-matplotlib)")

    base = rfem.load(args.scene)
    ns = [3, 6, 12, 24]
    results = rfem.run_many([base.with_overrides({"beam.n": n}) for n in ns])  # on every core
    traces = [("U2", "U2 [m]"), ("U3", "U3 [m]"), ("theta", "theta [rad]"), ("U", "U [m]")]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for ax, (name, label) in zip(axes.flat, traces):
        for n, r in zip(ns, results):
            ax.plot(r.t, getattr(r, name), label=f"n = {n}", lw=1.2)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes[0, 0].legend()
    fig.suptitle(f"{base.title}: tip traces as n doubles ({base.variant}, {base.method})")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    for name, _ in traces:
        diffs = [np.abs(getattr(a, name) - getattr(b, name)).max() / np.abs(getattr(b, name)).max()
                 for a, b in zip(results, results[1:])]
        ratios = [d0 / d1 for d0, d1 in zip(diffs, diffs[1:])]
        print(f"{name:6s} max |n - 2n| / peak: " + ", ".join(f"{d:.2e}" for d in diffs) +
              "   ratios " + ", ".join(f"{q:.1f}" for q in ratios) + "  (4: second order)")


if __name__ == "__main__":
    main()
