#!/usr/bin/env python3
"""Before/after bars of the 2D Taylor-Hood fluid: ms per solve (systole-bench-fluid-2d CSVs)
and wall seconds per simulated second of a coupled run.

    plot2d.py OUT.png --solve LABEL=FILE.csv ... --run LABEL=SECONDS ... [--solve-title T]
              [--run-title T]     (matplotlib: /usr/bin/python3 where pyenv's python lacks it)

Each --solve CSV gives one bar per row (case / linear solver); each --run one bar.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--solve", action="append", default=[], help="LABEL=FILE.csv")
    parser.add_argument("--run", action="append", default=[], help="LABEL=SECONDS")
    parser.add_argument("--run-title", default="coupled run")
    parser.add_argument("--solve-title", default="")
    args = parser.parse_args()

    bars = []
    for item in args.solve:
        label, path = item.split("=", 1)
        with open(path) as f:
            for row in csv.DictReader(f):
                bars.append((f"{row['case']}\n{label}\n{row['linear']}", float(row["ms_per_solve"])))
    runs = [(label, float(value)) for label, value in (r.split("=", 1) for r in args.run)]

    panels = (1 if bars else 0) + (1 if runs else 0)
    fig, axes = plt.subplots(1, panels, figsize=(5 * panels + 2, 4.5), squeeze=False)
    column = 0
    if bars:
        ax = axes[0][column]
        column += 1
        ax.bar(range(len(bars)), [v for _, v in bars], color="tab:blue")
        ax.set_xticks(range(len(bars)), [l for l, _ in bars], fontsize=7)
        ax.set_ylabel("ms per fluid solve (one time step)")
        ax.set_yscale("log")
        ax.set_title(args.solve_title, fontsize=9)
        for i, (_, v) in enumerate(bars):
            ax.text(i, v, f"{v:.0f}" if v >= 10 else f"{v:.1f}", ha="center", va="bottom", fontsize=8)
    if runs:
        ax = axes[0][column]
        ax.bar(range(len(runs)), [v for _, v in runs], color="tab:orange")
        ax.set_xticks(range(len(runs)), [l for l, _ in runs], fontsize=8)
        ax.set_ylabel("seconds per simulated second")
        ax.set_title(args.run_title, fontsize=9)
        for i, (_, v) in enumerate(runs):
            ax.text(i, v, f"{v:.1f}", ha="center", va="bottom", fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
