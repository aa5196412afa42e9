# turek-hron-fsi3: the Turek & Hron (2006) FSI3 benchmark, a light, stiff elastic flag behind a
# cylinder in fast channel flow (Re = 200): the added-mass stress test of partitioned coupling
# (the flag is as dense as the fluid, so a plain fixed-point iteration diverges).
#
# Geometry, boundary conditions and coupling as in turek-hron-fsi1.yaml (read that scene's
# comments and docs/fsi-scene.md first); what differs: mean inflow Ū = 2 m/s (peak 3), ramped
# U(t) = U (1 - cos(πt/2))/2 for t < 2 s; flag ρs = 1000 kg/m³, μs = 2e6 Pa, νs = 0.4
# (E = 5.6e6), Saint Venant–Kirchhoff. Δt = 2 ms (about 50 steps per period of ux(A)) to
# t = 7 s; the quantities come from t >= 6 s (five periods of uy). Measured on this mesh: the
# oscillation grows from t ≈ 3 s and is periodic from 4.5 s; every window converged with 5.3
# IQN-ILS iterations per window; uy amplitude, frequencies, drag mean and lift amplitude within
# 3.3 %, 3.1 %, 1.2 % and 6.3 % of the reference (63 min on 2 cores shared with other runs).
#
#     scripts/run configs/turek-hron-fsi3.yaml        (about an hour on 2 cores: see the README)
#     scripts/validate turek-hron --cases fsi3
#
# Outputs in out/turek-hron-fsi3/: as FSI1's; quantities.csv holds the mean, amplitude and
# frequency of ux(A), uy(A), drag and lift over the periodic state.
#
# Reference (Turek & Hron 2006, finest level): ux(A) = -2.69 ± 2.53 mm (10.9 Hz),
# uy(A) = 1.48 ± 34.38 mm (5.3 Hz), drag 457.3 ± 22.66 N/m (10.9 Hz), lift 2.22 ± 149.78 N/m (5.3 Hz).
scene: turek-hron-fsi3
description: Turek-Hron FSI3, a light stiff flag oscillating fast behind a cylinder (the added-mass test).
effects: [inertia, convection, viscosity, wall-elasticity]

time:
  window: 0.002 # [s]
  end: 7.0      # [s]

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
        inlet: {type: velocity-inlet, profile: parabolic, peak: 3.0, time: {type: ramp, duration: 2}}
        outlet: {type: traction-free}
        walls: {type: wall}
        cylinder: {type: wall}
        flag: {type: wall}
      mesh-motion: {method: harmonic}
      interface: {group: flag, write: force}
      output:
        dir: out/turek-hron-fsi3/fluid
        every: 50
        forces: {body: [cylinder, flag], flag: [flag]}
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Flag
    settings:
      mesh: {file: ../meshes/solid/turek-hron-csm.geo, order: 2, size: 0.005}
      material: {law: saint-venant-kirchhoff, young-modulus: 5.6e6, poisson: 0.4, density: 1000}
      boundary: [{group: clamp, type: fixed}]
      time: {scheme: newmark}
      interface: {group: interface, read: Force}
      output: {dir: out/turek-hron-fsi3/solid, every: 50}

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
  acceleration: {method: iqn-ils, data: [Displacement], initial-relaxation: 0.5, reuse-windows: 8}

output:
  dir: out/turek-hron-fsi3
  watch:
    - {name: A, mesh: Solid-Flag, point: [0.6, 0.2, 0]}
  # The benchmark's quantities over the periodic state (t >= 6.0 s), against Turek & Hron's
  # finest level: mean and amplitude from the last period (max + min) / 2 and (max - min) / 2,
  # frequency over the last 3 periods. Tolerances where the scene's targets are (uy amplitude,
  # the frequencies and the drag mean 5 %, the lift amplitude 10 %); the others are reported.
  quantities:
    - {name: ux-mean, file: watch-A.csv, column: Displacement_x, reduce: mean, from: 6.0, scale: 1000, reference: -2.69}
    - {name: ux-amplitude, file: watch-A.csv, column: Displacement_x, reduce: amplitude, from: 6.0, scale: 1000, reference: 2.53}
    - {name: ux-frequency, file: watch-A.csv, column: Displacement_x, reduce: frequency, from: 6.0, periods: 3, reference: 10.9, tolerance: 0.05}
    - {name: uy-mean, file: watch-A.csv, column: Displacement_y, reduce: mean, from: 6.0, scale: 1000, reference: 1.48}
    - {name: uy-amplitude, file: watch-A.csv, column: Displacement_y, reduce: amplitude, from: 6.0, scale: 1000, reference: 34.38, tolerance: 0.05}
    - {name: uy-frequency, file: watch-A.csv, column: Displacement_y, reduce: frequency, from: 6.0, periods: 3, reference: 5.3, tolerance: 0.05}
    - {name: drag-mean, file: fluid/forces-body.csv, column: fx, reduce: mean, from: 6.0, reference: 457.3, tolerance: 0.05}
    - {name: drag-amplitude, file: fluid/forces-body.csv, column: fx, reduce: amplitude, from: 6.0, reference: 22.66}
    - {name: drag-frequency, file: fluid/forces-body.csv, column: fx, reduce: frequency, from: 6.0, periods: 3, reference: 10.9}
    - {name: lift-mean, file: fluid/forces-body.csv, column: fy, reduce: mean, from: 6.0, reference: 2.22}
    - {name: lift-amplitude, file: fluid/forces-body.csv, column: fy, reduce: amplitude, from: 6.0, reference: 149.78, tolerance: 0.1}
    - {name: lift-frequency, file: fluid/forces-body.csv, column: fy, reduce: frequency, from: 6.0, periods: 3, reference: 5.3}
