# turek-hron-fsi2: the Turek & Hron (2006) FSI2 benchmark, a heavy elastic flag behind a cylinder
# in channel flow (Re = 100), swinging in large, periodic oscillations.
#
# Geometry, boundary conditions and coupling as in turek-hron-fsi1.yaml (read that scene's
# comments and docs/fsi-scene.md first); what differs: mean inflow Ū = 1 m/s (peak 1.5), ramped
# U(t) = U (1 - cos(πt/2))/2 for t < 2 s; flag ρs = 10^4 kg/m³ (ten times the fluid's),
# μs = 0.5e6 Pa, νs = 0.4 (E = 1.4e6), Saint Venant–Kirchhoff. The flag's tip swings about
# ±0.08 m: large deformation, and the fluid's mesh follows it (biharmonic mesh motion).
# Δt = 2 ms to t = 15 s; the oscillation builds up from t ≈ 4 s and is periodic well before 13 s.
#
#     scripts/run configs/turek-hron-fsi2.yaml        (117 min measured on 2 cores shared with other runs)
#
# What FSI2 needs beyond FSI1's set-up, each measured on the coarse fluid mesh (the run stopped
# without it):
#   - a linear predictor (coupling.predictor), so a window's first fluid solve sees the flag
#     moving on instead of stopping dead (a pressure spike the heavy flag's Newton failed on at
#     t = 8.4 s);
#   - biharmonic mesh motion without stiffening: the cells next to the flag move with it almost
#     rigidly and the mesh depends on the flag's position only. The harmonic extension from the
#     reference mesh inverted the cells at the tip's corners at t = 9.17 s; solved incrementally
#     (mesh-motion.incremental) it drifted, the worst mean ratio falling to 0.001 by t = 14 s.
#     Biharmonic (coarse mesh): worst J 0.37, worst mean ratio 0.52 over the whole run.
# Measured on this mesh to 15 s (every window converged, 5.07 iterations per window; periodic from
# t = 9.5 s): uy amplitude +4.0 %, frequencies +1.7 % (ux) and -3.5 % (uy), drag mean +3.9 %, lift
# amplitude +5.1 %; worst J 0.37, worst mean ratio 0.45; the fluid takes 98 % of the 0.93 s per
# window. On the coarse fluid mesh (meshes/fluid/turek-hron-fluid-coarse.geo, 21 min): +4.6 %,
# +1.5 %, -3.7 %, +4.4 %, +7.2 %.
#     scripts/validate turek-hron --cases fsi2
#
# Outputs in out/turek-hron-fsi2/: as FSI1's; quantities.csv holds the mean, amplitude and
# frequency of ux(A), uy(A), drag and lift over the periodic state.
#
# Reference (Turek & Hron 2006, finest level): ux(A) = -14.58 ± 12.44 mm (3.8 Hz),
# uy(A) = 1.23 ± 80.6 mm (2.0 Hz), drag 208.83 ± 73.75 N/m, lift 0.88 ± 234.2 N/m.
scene: turek-hron-fsi2
description: Turek-Hron FSI2, a heavy elastic flag swinging in large periodic oscillations behind a cylinder.
effects: [inertia, convection, viscosity, wall-elasticity]

time:
  window: 0.002 # [s]
  end: 15.0     # [s]

participants:
  Fluid:
    solver: systole-fluid
    model: navier-stokes
    mesh: Fluid-Flag
    settings:
      mesh: ../meshes/fluid/turek-hron-fluid.geo
      density: 1000
      viscosity: 1.0
      time-step: 0.002
      element: taylor-hood
      boundaries:
        inlet: {type: velocity-inlet, profile: parabolic, peak: 1.5, time: {type: ramp, duration: 2}}
        outlet: {type: traction-free}
        walls: {type: wall}
        cylinder: {type: wall}
        flag: {type: wall}
      mesh-motion: {method: biharmonic, stiffening: 0}
      interface: {group: flag, write: force}
      output:
        dir: out/turek-hron-fsi2/fluid
        every: 50
        forces: {body: [cylinder, flag], flag: [flag]}
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Flag
    settings:
      mesh: {file: ../meshes/solid/turek-hron-csm.geo, order: 2, size: 0.005}
      material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 10000}
      boundary: [{group: clamp, type: fixed}]
      time: {scheme: newmark}
      interface: {group: interface, read: Force}
      output: {dir: out/turek-hron-fsi2/solid, every: 50}

coupling:
  scheme: serial-implicit
  order: [Fluid, Solid]
  exchange:
    - {data: Force, from: Fluid, to: Solid, mapping: {method: nearest-projection, constraint: conservative}}
    - {data: Displacement, from: Solid, to: Fluid, mapping: nearest-projection}
  convergence:
    - {data: Displacement, relative: 1.0e-6}
    - {data: Force, relative: 1.0e-5}
  max-iterations: 30
  predictor: linear
  acceleration: {method: iqn-ils, data: [Displacement], initial-relaxation: 0.5, reuse-windows: 8}

output:
  dir: out/turek-hron-fsi2
  watch:
    - {name: A, mesh: Solid-Flag, point: [0.6, 0.2, 0]}
  # The benchmark's quantities over the periodic state (t >= 13.0 s), against Turek & Hron's
  # finest level: mean and amplitude from the last period (max + min) / 2 and (max - min) / 2,
  # frequency over the last 3 periods. Tolerances where the scene's targets are (uy amplitude,
  # the frequencies and the drag mean 5 %, the lift amplitude 10 %); the others are reported.
  quantities:
    - {name: ux-mean, file: watch-A.csv, column: Displacement_x, reduce: mean, from: 13.0, scale: 1000, reference: -14.58}
    - {name: ux-amplitude, file: watch-A.csv, column: Displacement_x, reduce: amplitude, from: 13.0, scale: 1000, reference: 12.44}
    - {name: ux-frequency, file: watch-A.csv, column: Displacement_x, reduce: frequency, from: 13.0, periods: 3, reference: 3.8, tolerance: 0.05}
    - {name: uy-mean, file: watch-A.csv, column: Displacement_y, reduce: mean, from: 13.0, scale: 1000, reference: 1.23}
    - {name: uy-amplitude, file: watch-A.csv, column: Displacement_y, reduce: amplitude, from: 13.0, scale: 1000, reference: 80.6, tolerance: 0.05}
    - {name: uy-frequency, file: watch-A.csv, column: Displacement_y, reduce: frequency, from: 13.0, periods: 3, reference: 2.0, tolerance: 0.05}
    - {name: drag-mean, file: fluid/forces-body.csv, column: fx, reduce: mean, from: 13.0, reference: 208.83, tolerance: 0.05}
    - {name: drag-amplitude, file: fluid/forces-body.csv, column: fx, reduce: amplitude, from: 13.0, reference: 73.75}
    - {name: drag-frequency, file: fluid/forces-body.csv, column: fx, reduce: frequency, from: 13.0, periods: 3, reference: 3.8}
    - {name: lift-mean, file: fluid/forces-body.csv, column: fy, reduce: mean, from: 13.0, reference: 0.88}
    - {name: lift-amplitude, file: fluid/forces-body.csv, column: fy, reduce: amplitude, from: 13.0, reference: 234.2, tolerance: 0.1}
    - {name: lift-frequency, file: fluid/forces-body.csv, column: fy, reduce: frequency, from: 13.0, periods: 3, reference: 2.0}
