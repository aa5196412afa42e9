"""Turek & Hron (2006) FSI1-3: runs configs/turek-hron-fsi{1,2,3}.yaml, gathers each run's
quantities.csv (the scenes name the benchmark's quantities, references and tolerances) into
out/validation/turek-hron.csv and plots, per case, the tip displacement uy(A) and the lift
against time with the published mean +- amplitude marked: out/validation/turek-hron-<case>.png.

    scripts/validate turek-hron [--cases fsi1,fsi3] [--reuse]

--reuse takes a case's existing output (its quantities are recomputed with `systole
quantities`) instead of running it again. Exit 0 when every quantity with a tolerance passes.
"""
import argparse
import csv
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SYSTOLE = os.path.join(ROOT, "build", "bin", "systole")
OUT = os.path.join(ROOT, "out", "validation")
SCENES = {
    "fsi1": "configs/turek-hron-fsi1.yaml",
    "fsi2": "configs/turek-hron-fsi2.yaml",
    "fsi3": "configs/turek-hron-fsi3.yaml",
}
CASES = list(SCENES)


def scene_of(case):
    return os.path.join(ROOT, SCENES[case])


def output_dir(scene):
    with open(scene) as f:
        directory = yaml.safe_load(f)["output"]["dir"]
    return os.path.join(ROOT, directory)


def run_case(case, reuse):
    scene = scene_of(case)
    out = output_dir(scene)
    if reuse and os.path.exists(os.path.join(out, "iterations.csv")):
        print(f"turek-hron {case}: reusing {out}", flush=True)
        subprocess.run([SYSTOLE, "quantities", scene], cwd=ROOT)
    else:
        print(f"turek-hron {case}: running {os.path.relpath(scene, ROOT)}", flush=True)
        run = subprocess.run([SYSTOLE, "run", scene], cwd=ROOT)
        if run.returncode != 0:
            print(f"turek-hron {case}: the run failed (exit {run.returncode})", file=sys.stderr)
    return out


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_columns(path, *names):
    rows = read_rows(path)
    return [[float(r[n]) for r in rows] for n in names]


def reference(rows, name):
    for r in rows:
        if r["name"] == name and r["reference"]:
            return float(r["reference"])
    return None


def band(axis, rows, what, scale):
    """The published value (steady) or mean +- amplitude (periodic) as dashed lines."""
    steady = reference(rows, what)
    mean, amplitude = reference(rows, what + "-mean"), reference(rows, what + "-amplitude")
    if steady is not None:
        axis.axhline(steady * scale, color="k", ls="--", lw=0.8, label="Turek & Hron 2006")
    elif mean is not None and amplitude is not None:
        for value in (mean - amplitude, mean + amplitude):
            axis.axhline(value * scale, color="k", ls="--", lw=0.8)
        axis.axhline(mean * scale, color="k", ls=":", lw=0.8, label="Turek & Hron 2006: mean ± amplitude")


def plot(case, out, rows):
    watch = os.path.join(out, "watch-A.csv")
    forces = os.path.join(out, "fluid", "forces-body.csv")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    if os.path.exists(watch):
        t, uy = read_columns(watch, "time", "Displacement_y")
        top.plot(t, [1000 * v for v in uy], lw=1, label="Systole")
    band(top, rows, "uy", 1.0)  # references are given in mm
    top.set_ylabel("tip displacement uy(A) [mm]")
    top.legend(loc="upper left", fontsize=8)
    if os.path.exists(forces):
        t, fy = read_columns(forces, "time", "fy")
        bottom.plot(t, fy, lw=1, color="C1", label="Systole")
    band(bottom, rows, "lift", 1.0)
    bottom.set_ylabel("lift [N/m]")
    bottom.set_xlabel("time [s]")
    bottom.legend(loc="upper left", fontsize=8)
    fig.suptitle(f"Turek–Hron {case.upper()}")
    fig.tight_layout()
    path = os.path.join(OUT, f"turek-hron-{case}.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", default=",".join(CASES), help="comma-separated subset of " + ",".join(CASES))
    parser.add_argument("--reuse", action="store_true", help="take existing outputs instead of running")
    args = parser.parse_args()
    cases = [c for c in args.cases.split(",") if c]
    unknown = [c for c in cases if c not in CASES]
    if unknown:
        parser.error(f"unknown case(s) {', '.join(unknown)}; have {', '.join(CASES)}")
    os.makedirs(OUT, exist_ok=True)
    table, all_pass = [], True
    for case in cases:
        out = run_case(case, args.reuse)
        path = os.path.join(out, "quantities.csv")
        rows = read_rows(path) if os.path.exists(path) else []
        if not rows:
            print(f"turek-hron {case}: no quantities in {path}", file=sys.stderr)
            all_pass = False
        for r in rows:
            table.append({"case": case, "quantity": r["name"], "ours": r["value"], "reference": r["reference"],
                          "relative_error": r["relative_error"], "tolerance": r["tolerance"], "pass": r["pass"]})
            if r["tolerance"] and r["pass"] != "1":
                all_pass = False
        print(f"turek-hron {case}: plot {os.path.relpath(plot(case, out, rows), ROOT)}")
    csv_path = os.path.join(OUT, "turek-hron.csv")
    with open(csv_path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["case", "quantity", "ours", "reference", "relative_error",
                                               "tolerance", "pass"])
        writer.writeheader()
        writer.writerows(table)
    print(f"\n{'case':6} {'quantity':16} {'ours':>12} {'reference':>12} {'error':>9} {'tol':>6}  pass")
    for r in table:
        error = f"{100 * float(r['relative_error']):+.2f}%" if r["relative_error"] else ""
        tol = f"{100 * float(r['tolerance']):.0f}%" if r["tolerance"] else ""
        verdict = {"1": "yes", "0": "NO", "": ""}[r["pass"]]
        ours = f"{float(r['ours']):.5g}" if r["ours"] else "-"
        print(f"{r['case']:6} {r['quantity']:16} {ours:>12} {r['reference']:>12} {error:>9} {tol:>6}  {verdict}")
    print(f"\nwrote {os.path.relpath(csv_path, ROOT)}")
    return 0 if all_pass else 1


if __name__ == "__main__":
    sys.exit(main())
