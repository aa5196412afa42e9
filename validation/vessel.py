"""The elastic vessel (seed § 3.1, Fig. 5): the speed of a pressure wave in a 3D elastic tube,
measured with configs/vessel-pressure-wave.yaml's solvers and coupling, against Moens–Korteweg
and Womersley.

    scripts/validate vessel [--sweep] [--study] [--reuse]      (both when neither is given)

--sweep   five wall stiffnesses E = 1e5 ... 1e7 Pa -> out/validation/vessel.csv
          (young_modulus,measured_speed,moens_korteweg_speed,womersley_speed,relative_error_mk,
          relative_error_womersley,mean_iterations,wall_s, and uncertainty, wall_speed,
          plane_strain_speed, thin_wall_speed, time split columns), vessel-wave-speed.png
          (speed against E with the analytical curves) and vessel-stations.png (E = 3e5: the wall
          displacement passing the stations).
--study   at E = 3e5: a coarser mesh, finer wall rings in the lumen, longer and
          shorter time steps, and the benchmark's own 3 ms step pulse -> out/validation/vessel-study.csv
--jobs N  coupled runs at once (default 2).
--reuse   takes a run's existing output instead of running it again.

The sweep's tube and pulse. Moens–Korteweg is the long-wave limit: a wave that is not long
against the radius travels slower, c² = c_MK² 2 I1(ka) / (ka I0(ka)) for wavenumber k (Lamb
1898: the fluid's radial inertia), and the benchmark's 3 ms step pulse is about 16 mm long,
ka ≈ 2 (case "benchmark" of the study measures it). The sweep drives the tube with a smooth pulse
p = P (1 - cos(2π t / T)) / 2 for t < T = 10 ms (at E = 3e5: about 50 mm long, ka ≈ 0.6,
Lamb's factor 0.97), in a tube twice as long (L = 100 mm; stations every 10 mm from z = 25 to
75 mm): within about 15 mm of the clamped ends the wall is held (in the 50 mm benchmark tube the
first and last 7.5 mm segments measured 14 % slower than the middle ones). The resistance outlet
(R = ρ c / (π a²)) lets the wave leave. The amplitude P is the benchmark's 1333.2 Pa at E = 1e7
and in proportion to E below it (13.3 Pa at 1e5): every run inflates the wall by 0.07 %, so the
wave is linear, as the theories below are. At 1333.2 Pa a soft wall is not: the blood moves at
u = p / (ρ c), 2.6 % of c at the half peak at E = 3e5 and 7.8 % at 1e5, and the inflated radius
adds 0.7 % and 1.9 %; a long wave's half peak then travels at u + c (1D simple-wave theory), about
3 % and 10 % faster (study cases amplitude-3e5 and amplitude-1e5 measure it).

Stiffer walls carry faster waves: a run at E scales the time (Δt, the pulse, the end time) by
sqrt(3e5 / E) = c(3e5) / c(E), which keeps the pulse's length in space, the steps per pulse and
c Δt / h alike. Each run lasts T + 17 ms (scaled), so the peak passes the last station.

Method. A station's front arrives when its radial wall displacement (Displacement_x at (a, 0, z))
first reaches half of that station's peak (linear interpolation between windows). The speed is
the least-squares slope of station position against arrival time; its uncertainty the slope's
standard error. Also reported, as a check of the wall model: wall_speed, Bramwell–Hill's
c = sqrt(a p / (2 ρ u)) from the wall's own distensibility, the pressure p on the wall (the
fluid's watch point at r = a) and the radial displacement u at each station's peak (median over
the stations).

Analytical speeds (a = 5 mm inner radius, h = 1 mm wall, b = a + h; ρ the blood's):
  moens_korteweg  the thick-wall form: Bramwell & Hill (1922) c = sqrt(A / (ρ dA/dp)) with the
                  distensibility of Lamé's thick cylinder under internal pressure with no axial
                  stress (Timoshenko & Goodier, Theory of Elasticity, § 30),
                  c² = E (b² - a²) / (2 ρ ((1 - ν) a² + (1 + ν) b²)), which tends to the thin-wall
                  c0 = sqrt(E h / (2 ρ a)) for h << a. No axial stress because a pulse shorter than
                  the tube inflates a stretch of wall that can shorten freely (its axial strain
                  leaves as a wall wave at sqrt(E / ρs)); the measured wall_speed confirms it (within
                  0.5 % of this form at every E, 3.3 % below the plane-strain one).
  plane_strain    the same with no axial strain, c² = E (b² - a²) / (2 ρ (1 + ν) ((1 - 2ν) a² + b²)):
                  the wall's static response to a uniform pressure between clamped ends.
  womersley       the real phase speed 1 / Re(1 / c) of Womersley's (1957) complex
                  c = c0 sqrt(1 - F10(α)), F10 = 2 J1(i^{3/2} α) / (i^{3/2} α J0(i^{3/2} α)),
                  α = a sqrt(ω ρ / μ), at the pulse's dominant frequency f = 1 / T, with the
                  thin-wall c0 (his thin, long-wave tube).
  linear_theory   what this method would measure in the exact linear solution for this pulse:
                  the long-wave thick-wall speed corrected, frequency by frequency, for the wall's
                  radial inertia, the fluid's radial inertia (Lamb) and viscosity (Womersley); see
                  linear_theory_speed(). Between 2.1 % (E = 1e7) and 2.8 % (1e5) below
                  moens_korteweg: the part of the gap that is physics, not discretization. The
                  rest, relative_error_linear_theory, is the solvers'.
Exit 0 when every stiffness is within 5 % of the thick-wall Moens–Korteweg speed.
"""
import argparse
import cmath
import concurrent.futures
import csv
import math
import os
import statistics
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402
import numpy as np  # noqa: E402
from scipy.special import ive, jv  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SYSTOLE = os.path.join(ROOT, "build", "bin", "systole")
OUT = os.path.join(ROOT, "out", "validation")
SCENE = os.path.join(ROOT, "configs", "vessel-pressure-wave.yaml")
STIFFNESSES = [1.0e5, 3.0e5, 1.0e6, 3.0e6, 1.0e7]
BENCHMARK_E = 3.0e5
PULSE = 0.010       # [s] the sweep's raised-cosine pulse at E = 3e5
LENGTH = 0.1        # [m] the sweep's tube
STATIONS = [0.025, 0.035, 0.045, 0.055, 0.065, 0.075]  # [m] the sweep's
END = 0.027         # [s] at E = 3e5: the pulse's peak has passed z = 75 mm
TOLERANCE = 0.05    # against the thick-wall Moens–Korteweg speed

with open(SCENE) as _f:
    BASE = yaml.safe_load(_f)
_fluid = BASE["participants"]["Fluid"]["settings"]
_solid = BASE["participants"]["Solid"]["settings"]
RHO, MU = _fluid["density"], _fluid["viscosity"]
NU = _solid["material"]["poisson"]
RHO_WALL = _solid["material"]["density"]
AMPLITUDE = _fluid["boundaries"]["inlet"]["pressure"]["values"][0]  # [Pa] 1333.2
INNER, WALL = 0.005, 0.001  # [m] as meshes/fluid/vessel-lumen.geo and meshes/solid/vessel-wall.geo


def mk_thin(E):
    return math.sqrt(E * WALL / (2 * RHO * INNER))


def mk_thick(E):
    a, b = INNER, INNER + WALL
    return math.sqrt(E * (b * b - a * a) / (2 * RHO * ((1 - NU) * a * a + (1 + NU) * b * b)))


def mk_plane_strain(E):
    a, b = INNER, INNER + WALL
    return math.sqrt(E * (b * b - a * a) / (2 * RHO * (1 + NU) * ((1 - 2 * NU) * a * a + b * b)))


def womersley_factor(omega):
    """1 - F10(α) at angular frequency ω: Womersley's c² = c0² (1 - F10)."""
    z = cmath.exp(0.75j * math.pi) * INNER * math.sqrt(omega * RHO / MU)  # i^{3/2} α
    return 1 - 2 * jv(1, z) / (z * jv(0, z))


def womersley(E, frequency):
    c = mk_thin(E) * cmath.sqrt(womersley_factor(2 * math.pi * frequency))
    return 1 / (1 / c).real


def linear_theory_speed(E):
    """The speed this method would measure in an exact linear solution: the sweep's pulse at the inlet,
    each frequency carried with the axisymmetric tube's dispersion relation
        c(ω)² = (K - m ω²) a / (2 ρ) · (1 - F10(α)) · 2 I1(ka) / (ka I0(ka)),
    K = p / u of Lamé's thick cylinder (the thick-wall form above), m = ρs (b² - a²) / (2a) the wall's
    radial inertia per unit inner area, Womersley's viscous factor, Lamb's (1898) radial inertia of the
    fluid; then the half-peak arrivals at the stations and their least-squares slope, as measured.
    Frequencies above 12 / T or 0.9 of the wall's radial resonance sqrt(K / m) are left out (the
    pulse's spectrum there is below 0.4 % of its peak, 1e-5 of its energy; a cut at 0.7 or 0.97 of
    the resonance moves the speed by under 0.05 %)."""
    a, b = INNER, INNER + WALL
    K = E * (b * b - a * a) / (a * ((1 - NU) * a * a + (1 + NU) * b * b))
    m = RHO_WALL * (b * b - a * a) / (2 * a)
    pulse, dt, n = PULSE * time_scale(E), PULSE * time_scale(E) / 1000, 2**16
    t = np.arange(n) * dt
    spectrum = np.fft.rfft(np.where(t < pulse, AMPLITUDE * (1 - np.cos(2 * np.pi * t / pulse)) / 2, 0.0))
    omega = 2 * np.pi * np.fft.rfftfreq(n, dt)
    z = np.array(STATIONS)
    displacement = np.zeros((len(z), len(omega)), complex)
    for j, w in enumerate(omega):
        if w > 2 * np.pi * 12 / pulse or w > 0.9 * math.sqrt(K / m):
            continue
        if w == 0:
            displacement[:, j] = spectrum[j] / K
            continue
        viscous = womersley_factor(w)
        stiffness = K - m * w * w
        k = w / math.sqrt(stiffness * a / (2 * RHO))
        for _ in range(40):  # fixed point in k: Lamb's factor depends on ka
            ka = (k * a).real
            k = w / cmath.sqrt(stiffness * a / (2 * RHO) * viscous * 2 * ive(1, ka) / (ka * ive(0, ka)))
        displacement[:, j] = spectrum[j] / stiffness * np.exp(-1j * k * z)  # e^{i(ωt - kz)}, Im k < 0
    u = np.fft.irfft(displacement, n, axis=1)
    return fitted_speed([(zi, half_peak_arrival(list(t), list(row))) for zi, row in zip(STATIONS, u)])[0]


def sweep_amplitude(E):
    """The sweep's pulse amplitude: the benchmark's 1333.2 Pa at E = 1e7, in proportion to E below,
    so that every run inflates the wall by the same 0.07 % (3.6 µm) and the wave stays linear."""
    return AMPLITUDE * E / STIFFNESSES[-1]


def time_scale(E):
    return mk_thick(BENCHMARK_E) / mk_thick(E)


def station_name(z):
    return f"z{round(z * 1000):d}"


def variant(name, E=BENCHMARK_E, fluid_h=None, wall_cells=None, dt=None, benchmark=False,
            length=LENGTH, stations=STATIONS, end=END, rings=None, amplitude=None, linear_solver=None):
    """A copy of the scene in out/validation/vessel/<name>.yaml (absolute mesh paths, own .geo
    copies): the sweep's long tube and smooth pulse at E, or with `benchmark` the scene's own
    tube and 3 ms step pulse (run 3 ms longer so the peaks pass z = 40 mm). `wall_cells`: hoop
    cells per quarter, radial cells, axial cells per 50 mm. `rings`: the lumen's wall rings (count,
    first thickness, growth factor). `amplitude`: the smooth pulse's peak [Pa] (default
    sweep_amplitude(E)). `linear_solver`: the fluid's, when not the scene's. Returns (path, dir,
    stations)."""
    s = yaml.safe_load(yaml.safe_dump(BASE))
    fluid, solid = s["participants"]["Fluid"]["settings"], s["participants"]["Solid"]["settings"]
    scale = time_scale(E)
    window = (dt or BASE["time"]["window"]) * scale
    s["time"]["window"] = fluid["time-step"] = window
    inlet = fluid["boundaries"]["inlet"]["pressure"]
    if benchmark:
        length, stations = 0.05, [w["point"][2] for w in BASE["output"]["watch"]]
        s["time"]["end"] = (BASE["time"]["end"] + 0.003) * scale
        inlet["times"] = [t * scale for t in inlet["times"]]
    else:
        s["time"]["end"] = end * scale
        pulse, samples, peak = PULSE * scale, 80, amplitude or sweep_amplitude(E)
        times = [pulse * i / samples for i in range(samples + 1)] + [pulse * 100]
        values = [peak * (1 - math.cos(2 * math.pi * t / pulse)) / 2 for t in times[:-1]] + [0.0]
        fluid["boundaries"]["inlet"]["pressure"] = {"type": "table", "times": times, "values": values}
    fluid["boundaries"]["outlet"]["resistance"] = RHO * mk_thick(E) / (math.pi * INNER**2)
    solid["material"]["young-modulus"] = E
    if linear_solver:
        fluid["linear-solver"] = linear_solver
    directory = os.path.join(OUT, "vessel", name)
    os.makedirs(directory, exist_ok=True)
    hoop, radial, axial = wall_cells or (8, 2, 50)
    h = fluid_h or 0.00125  # the lumen's in-plane size; its axial layers are 1.6 h (2 mm by default)
    lumen = {"L": length, "h": h, "hz": 1.6 * h}
    if rings:
        lumen.update(zip(("layers", "first", "ratio"), rings))
    fluid["mesh"] = geo_copy("fluid/vessel-lumen.geo", directory, lumen)
    solid["mesh"]["file"] = geo_copy("solid/vessel-wall.geo", directory,
                                     {"L": length, "hoop": hoop, "radial": radial,
                                      "axial": round(axial * length / 0.05)})
    s["output"]["watch"] = [{"name": station_name(z), "mesh": "Solid-Wall", "point": [INNER, 0, z]}
                            for z in stations]
    s["output"].pop("quantities", None)  # the shipped scene's stations and threshold
    watch = {}
    for z in stations:
        watch["axis-" + station_name(z)] = [0, 0, z]
        watch["wall-" + station_name(z)] = [INNER, 0, z]  # the nearest vertex is on the wall
    fluid["output"] = {"dir": os.path.join(directory, "fluid"), "every": 0, "watch": watch}
    solid["output"] = {"dir": os.path.join(directory, "solid"), "every": 0}
    s["output"]["dir"] = directory
    path = directory + ".yaml"
    with open(path, "w") as f:
        yaml.safe_dump(s, f, sort_keys=False)
    return path, directory, stations


def geo_copy(geo, directory, constants):
    """meshes/<geo> with its DefineConstant defaults replaced (gmsh's -setnumber, without the CLI)."""
    text = open(os.path.join(ROOT, "meshes", geo)).read()
    for key, value in constants.items():
        marker = f" {key} = "
        start = text.index(marker) + len(marker)
        stop = min(i for i in (text.find(",", start), text.find(" ]", start)) if i > 0)
        text = text[:start] + repr(value) + text[stop:]
    path = os.path.join(directory, os.path.basename(geo))
    with open(path, "w") as f:
        f.write(text)
    return path


def run(name, path, directory, reuse):
    if reuse and os.path.exists(os.path.join(directory, "iterations.csv")):
        print(f"vessel {name}: reusing {os.path.relpath(directory, ROOT)}", flush=True)
        return
    print(f"vessel {name}: running {os.path.relpath(path, ROOT)}", flush=True)
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, "run.log"), "w") as log:
        result = subprocess.run([SYSTOLE, "run", path, "--quiet"], cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    if result.returncode != 0:
        print(f"vessel {name}: the run failed (exit {result.returncode}); see {directory}/run.log", file=sys.stderr)


def read_columns(path, *names):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [[float(r[n]) for r in rows] for n in names]


def half_peak_arrival(t, u):
    peak = max(u)
    if u.index(peak) == len(u) - 1:
        return None  # still rising at the end: no peak yet
    for i in range(1, len(u)):
        if u[i] >= 0.5 * peak:
            return t[i - 1] + (0.5 * peak - u[i - 1]) / (u[i] - u[i - 1]) * (t[i] - t[i - 1])
    return None


def measure(directory, stations):
    """speed, its standard error, the wall's Bramwell–Hill speed, and (z, arrival) per station."""
    arrivals, wall = [], []
    for z in stations:
        watch = os.path.join(directory, f"watch-{station_name(z)}.csv")
        if not os.path.exists(watch):
            continue  # the run failed before its first window
        t, u = read_columns(watch, "time", "Displacement_x")
        arrival = half_peak_arrival(t, u)
        if arrival is None:
            continue
        arrivals.append((z, arrival))
        pressure_file = os.path.join(directory, "fluid", f"watch-wall-{station_name(z)}.csv")
        if os.path.exists(pressure_file):
            (p,) = read_columns(pressure_file, "p")
            peak = u.index(max(u))
            wall.append(math.sqrt(INNER * p[peak] / (2 * RHO * u[peak])))
    if len(arrivals) < 3:
        return None, None, None, arrivals
    slope, error = fitted_speed(arrivals)
    return slope, error, statistics.median(wall) if wall else None, arrivals


def fitted_speed(arrivals):
    """Least-squares slope of station position against arrival time, and its standard error."""
    n = len(arrivals)
    zm, tm = sum(z for z, _ in arrivals) / n, sum(t for _, t in arrivals) / n
    stt = sum((t - tm) ** 2 for _, t in arrivals)
    slope = sum((t - tm) * (z - zm) for z, t in arrivals) / stt
    residual = sum((z - zm - slope * (t - tm)) ** 2 for z, t in arrivals)
    return slope, math.sqrt(residual / (n - 2) / stt)


def run_stats(directory):
    (iterations,) = read_columns(os.path.join(directory, "iterations.csv"), "iterations")
    timing = os.path.join(directory, "timing.csv")
    with open(timing, newline="") as f:
        rows = list(csv.DictReader(f))
    split = {key: sum(float(r[key]) for r in rows) / len(rows) for key in rows[0] if key.endswith("_s")}
    return sum(iterations) / len(iterations), sum(float(r["wall_s"]) for r in rows), split


def sweep_name(E):
    return f"E{E:.0e}".replace("+0", "").replace("+", "")


def run_all(cases, reuse, jobs):
    """Runs (name, path, directory) cases, `jobs` at a time: a serial-implicit run keeps about one
    core busy (its solvers take turns), so two at once use this 2-core machine."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for future in [pool.submit(run, name, path, directory, reuse) for name, path, directory in cases]:
            future.result()


def sweep(reuse, jobs):
    rows = []
    cases = {E: variant(sweep_name(E), E) for E in STIFFNESSES}
    start = time.time()
    run_all([(sweep_name(E), path, directory) for E, (path, directory, _) in cases.items()], reuse, jobs)
    elapsed = time.time() - start
    for E in STIFFNESSES:
        name, (path, directory, stations) = sweep_name(E), cases[E]
        speed, error, wall_speed, _ = measure(directory, stations)
        iterations, wall, split = run_stats(directory)
        mk, wo, theory = mk_thick(E), womersley(E, 1 / (PULSE * time_scale(E))), linear_theory_speed(E)
        row = {"young_modulus": E, "measured_speed": speed, "uncertainty": error, "wall_speed": wall_speed,
               "moens_korteweg_speed": mk, "plane_strain_speed": mk_plane_strain(E), "thin_wall_speed": mk_thin(E),
               "womersley_speed": wo, "linear_theory_speed": theory,
               "relative_error_linear_theory": (speed - theory) / theory if speed else None,
               "relative_error_mk": (speed - mk) / mk if speed else None,
               "relative_error_womersley": (speed - wo) / wo if speed else None,
               "mean_iterations": iterations, "wall_s": wall, "directory": directory}
        row.update({"per_window_" + k: v for k, v in split.items()})
        rows.append(row)
        if speed is None:
            print(f"vessel {name}: fewer than 3 stations saw the peak pass", file=sys.stderr)
            continue
        print(f"vessel {name}: c = {speed:.3f} ± {error:.3f} m/s (Moens–Korteweg thick wall {mk:.3f}, "
              f"Womersley {wo:.3f}, linear theory {theory:.3f}, the wall's own {wall_speed:.3f}); {iterations:.2f} iterations per window, "
              f"{wall:.0f} s", flush=True)
    split_columns = [k for k in rows[0] if k.startswith("per_window_")]
    write_csv(os.path.join(OUT, "vessel.csv"),
              ["young_modulus", "measured_speed", "moens_korteweg_speed", "womersley_speed", "relative_error_mk",
               "relative_error_womersley", "mean_iterations", "wall_s", "uncertainty", "wall_speed",
               "plane_strain_speed", "thin_wall_speed", "linear_theory_speed", "relative_error_linear_theory"]
              + split_columns, rows)
    measured = [r for r in rows if r["measured_speed"]]
    plot_speeds(measured)
    benchmark = [r for r in rows if r["young_modulus"] == BENCHMARK_E]
    if benchmark:
        plot_stations(benchmark[0]["directory"])
    print(f"\n{'E [Pa]':>8} {'measured':>9} {'±':>6} {'MK thick':>9} {'error':>7} {'Womersley':>9} {'error':>7} "
          f"{'theory':>7} {'error':>7} {'wall':>6} {'it/win':>6} {'time':>6}")
    for r in measured:
        print(f"{r['young_modulus']:8.0e} {r['measured_speed']:9.3f} {r['uncertainty']:6.3f} "
              f"{r['moens_korteweg_speed']:9.3f} {100 * r['relative_error_mk']:+6.1f}% {r['womersley_speed']:9.3f} "
              f"{100 * r['relative_error_womersley']:+6.1f}% {r['linear_theory_speed']:7.3f} "
              f"{100 * r['relative_error_linear_theory']:+6.1f}% {r['wall_speed'] or 0:6.3f} {r['mean_iterations']:6.2f} "
              f"{r['wall_s']:5.0f}s")
    total = sum(r["wall_s"] for r in rows)
    print(f"sweep: {total:.0f} s of coupled runs" + ("" if reuse else f", {elapsed:.0f} s from start to end ({jobs} at once)"))
    return len(measured) == len(rows) and all(abs(r["relative_error_mk"]) <= TOLERANCE for r in measured)


def study(reuse, swept, jobs):
    """`swept`: the sweep ran in this invocation, so its E = 3e5 run is the study's default."""
    cases = [  # name, E, fluid h, wall cells (hoop per quarter, radial, axial per 50 mm), dt, pulse, rings,
        #        amplitude, fluid linear solver
        # The coarse lumen's first ring is 43 times thinner than its layers: ILU(0) broke down there.
        ("coarse", BENCHMARK_E, 0.0016, (6, 2, 40), None, False, None, None, "lagged-lu"),
        ("default", BENCHMARK_E, None, None, None, False, None, None, None),
        ("rings-fine", BENCHMARK_E, None, None, None, False, (5, 0.00003, 2.5), None, None),  # 0.03 mm first
        ("dt-2e-4", BENCHMARK_E, None, None, 2.0e-4, False, None, None, None),
        ("dt-5e-5", BENCHMARK_E, None, None, 5.0e-5, False, None, None, None),
        ("amplitude-3e5", BENCHMARK_E, None, None, None, False, None, AMPLITUDE, None),  # 1333.2 Pa: 2.2 % strain
        ("amplitude-1e5", 1.0e5, None, None, None, False, None, AMPLITUDE, None),  # 7 % strain
        ("benchmark", BENCHMARK_E, None, None, None, True, None, None, None),
    ]
    rows, runs = [], []
    for name, E, h, cells, dt, benchmark, rings, amplitude, solver in cases:
        run_name = "E3e5" if name == "default" else "study-" + name  # the sweep's run
        runs.append((run_name, *variant(run_name, E, fluid_h=h, wall_cells=cells, dt=dt, benchmark=benchmark,
                                        rings=rings, amplitude=amplitude, linear_solver=solver)))
    run_all([(n, p, d) for n, p, d, _ in runs if not (swept and n == "E3e5")], reuse, jobs)
    for (name, E, h, cells, dt, benchmark, rings, amplitude, _), (_, path, directory, stations) in zip(cases, runs):
        speed, error, wall_speed, _ = measure(directory, stations)
        if speed is None:
            print(f"vessel study {name}: no speed (see {directory}/run.log)", file=sys.stderr)
            continue
        iterations, wall, _ = run_stats(directory)
        rows.append({"case": name, "young_modulus": E,
                     "pulse": "3 ms step, 50 mm tube" if benchmark else "10 ms raised cosine",
                     "amplitude": AMPLITUDE if benchmark else amplitude or sweep_amplitude(E),
                     "linear_theory_speed": None if benchmark else linear_theory_speed(E),
                     "fluid_h": h or 0.00125, "wall_cells": "x".join(map(str, cells or (8, 2, 50))),
                     "wall_rings": "x".join(map(str, rings or (4, 0.00006, 2.5))),
                     "dt": dt or BASE["time"]["window"], "measured_speed": speed, "uncertainty": error,
                     "wall_speed": wall_speed, "mean_iterations": iterations, "wall_s": wall})
        print(f"vessel study {name}: c = {speed:.3f} ± {error:.3f} m/s, {iterations:.2f} iterations per window, "
              f"{wall:.0f} s", flush=True)
    write_csv(os.path.join(OUT, "vessel-study.csv"),
              ["case", "young_modulus", "pulse", "amplitude", "fluid_h", "wall_cells", "wall_rings", "dt",
               "linear_theory_speed", "measured_speed", "uncertainty", "wall_speed",
               "mean_iterations", "wall_s"], rows)
    return rows


def write_csv(path, columns, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {os.path.relpath(path, ROOT)}")


def plot_speeds(rows):
    fig, (axis, ratio) = plt.subplots(2, 1, figsize=(7.5, 7), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    grid = [STIFFNESSES[0] * (STIFFNESSES[-1] / STIFFNESSES[0]) ** (i / 24) for i in range(25)]
    curves = [(mk_thick, "k-", "Moens–Korteweg, thick wall (Lamé, σz = 0)"),
              (mk_plane_strain, "k-.", "thick wall, plane strain"),
              (mk_thin, "k--", "Moens–Korteweg, thin wall"),
              (lambda E: womersley(E, 1 / (PULSE * time_scale(E))), "C2:", "Womersley (thin wall, f = 1/T)"),
              (linear_theory_speed, "C3-", "linear theory of this pulse and method (dispersion: wall and fluid "
                                           "inertia, viscosity)")]
    for f, style, label in curves:
        speeds = [f(E) for E in grid]
        axis.plot(grid, speeds, style, lw=1.1, label=label)
        ratio.plot(grid, [c / mk_thick(E) for c, E in zip(speeds, grid)], style, lw=1.1)
    E = [r["young_modulus"] for r in rows]
    axis.errorbar(E, [r["measured_speed"] for r in rows], yerr=[r["uncertainty"] for r in rows], fmt="o",
                  color="C0", capsize=3, label="Systole: half-peak arrival, 6 stations")
    ratio.errorbar(E, [r["measured_speed"] / r["moens_korteweg_speed"] for r in rows],
                   yerr=[r["uncertainty"] / r["moens_korteweg_speed"] for r in rows], fmt="o", color="C0", capsize=3)
    ratio.plot(E, [r["wall_speed"] / r["moens_korteweg_speed"] for r in rows], "s", color="C1", mfc="none",
               label="the wall's own distensibility (Bramwell–Hill at the peaks)")
    ratio.axhspan(1 - TOLERANCE, 1 + TOLERANCE, color="0.9", zorder=0, label="±5 %")
    axis.set_xscale("log")
    axis.set_yscale("log")
    axis.set_ylabel("wave speed [m/s]")
    axis.set_title("Pressure wave in a 3D elastic vessel (seed Fig. 5, right)")
    axis.legend(fontsize=8)
    axis.grid(True, which="both", lw=0.3)
    ratio.set_xlabel("wall Young's modulus E [Pa]")
    ratio.set_ylabel("speed / thick-wall Moens–Korteweg")
    ratio.legend(fontsize=8, loc="lower left")
    ratio.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    path = os.path.join(OUT, "vessel-wave-speed.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {os.path.relpath(path, ROOT)}")


def plot_stations(directory):
    fig, axis = plt.subplots(figsize=(8, 4))
    for z in STATIONS:
        t, u = read_columns(os.path.join(directory, f"watch-{station_name(z)}.csv"), "time", "Displacement_x")
        axis.plot([1000 * v for v in t], [1000 * v for v in u], lw=1, label=f"z = {1000 * z:g} mm")
    axis.set_xlabel("time [ms]")
    axis.set_ylabel("radial wall displacement [mm]")
    axis.set_title("E = 3e5 Pa, 10 ms pulse: the wave passing the stations")
    axis.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(OUT, "vessel-stations.png")
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {os.path.relpath(path, ROOT)}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sweep", action="store_true", help="the five-stiffness sweep")
    parser.add_argument("--study", action="store_true", help="the mesh and time-step study at E = 3e5")
    parser.add_argument("--reuse", action="store_true", help="take existing outputs instead of running")
    parser.add_argument("--jobs", type=int, default=2, help="coupled runs at once (default 2: one per core)")
    args = parser.parse_args()
    both = not args.sweep and not args.study
    os.makedirs(OUT, exist_ok=True)
    passed = True
    if args.sweep or both:
        passed = sweep(args.reuse, args.jobs)
    if args.study or both:
        study(args.reuse, args.sweep or both, args.jobs)
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
