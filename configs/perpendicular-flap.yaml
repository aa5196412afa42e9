# perpendicular-flap: the flagship case of the preCICE tutorials, an elastic flap standing in a
# channel flow, bent over by the fluid and swinging back and forth.
#
# A 2D channel 6 m × 4 m (x from -3 to 3, y from 0 to 4), uniform inflow 10 m/s at x = -3, the
# outlet at x = 3 traction-free, floor and ceiling no-slip; the fluid (ρ = 1 kg/m³, ν = 1 m²/s,
# so μ = 1 Pa s) starts at 10 m/s everywhere. The flap, 0.1 m × 1 m on the floor at x = 0, is
# clamped at its foot: E = 4e6 Pa, ν = 0.3, ρs = 3000 kg/m³, linear elastic (as the tutorial's
# deal.II solid), plane strain, quadratic triangles, generalized-α in time. Δt = 0.01 s, 5 s.
# Parallel-implicit coupling with IQN-ILS on both data and the tutorial's tolerances (relative
# 5e-3), the fluid writing nodal forces carried conservatively, the flap's displacement coming
# back by nearest projection.
#
#     scripts/run configs/perpendicular-flap.yaml
#
# Outputs in out/perpendicular-flap/: watch-tip.csv (the flap tip (0, 1): Displacement_x/y and
# the force there, per window), fluid/forces-flap.csv, quantities.csv (the tip's first peak, its
# time and the period), timing.csv, iterations.csv, fluid/fluid.xdmf, solid/fields.xdmf.
#
# Reference: preCICE 3.4 + OpenFOAM (pimpleFoam) + deal.II, run on this 2-core machine: the tip
# peaks at ux = 0.1991 m at t = 0.75 s, period 1.615 s; 14.7 s of wall time per simulated second
# with 2.01 iterations per window.
scene: perpendicular-flap
description: The preCICE tutorial's perpendicular flap, an elastic flap swinging in channel flow.
effects: [inertia, convection, viscosity, wall-elasticity]

time:
  window: 0.01   # [s]
  end: 5.0       # [s]

participants:
  Fluid:
    solver: systole-fluid
    model: navier-stokes
    mesh: Fluid-Flap
    settings:
      mesh: ../meshes/fluid/perpendicular-flap-fluid.geo
      density: 1
      viscosity: 1
      time-step: 0.01
      element: taylor-hood
      initial: {velocity: [10, 0, 0]}
      boundaries:
        inlet: {type: velocity-inlet, profile: uniform, peak: 10}
        outlet: {type: traction-free}
        walls: {type: wall}
        flap: {type: wall}
      mesh-motion: {method: harmonic}
      interface: {group: flap, write: force}
      output:
        dir: out/perpendicular-flap/fluid
        every: 10
        forces: {flap: [flap]}
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Flap
    settings:
      mesh: {file: ../meshes/solid/perpendicular-flap-solid.geo, order: 2}
      material: {law: linear-elastic, young-modulus: 4.0e6, poisson: 0.3, density: 3000}
      boundary: [{group: clamp, type: fixed}]
      # Generalized-α with ρ∞ = 0: the sudden start (full flow against a flap at rest) rings the
      # flap's 3rd and 4th bending modes (10 and 22 Hz, ωΔt 0.6–1.4), which Newmark keeps
      # forever as wiggles of ±2 mm on the tip; ρ∞ = 0 removes them within a few steps and leaves
      # the swing (0.6 Hz, ωΔt 0.04) as it is. Measured: tip peak 0.1919 m at 0.69 s (Newmark,
      # the wiggle on top) against 0.1923 m at 0.73 s, and 2.0 instead of 2.4 iterations/window.
      time: {scheme: generalized-alpha, spectral-radius: 0}
      interface: {group: interface, read: Force}
      output: {dir: out/perpendicular-flap/solid, every: 10}

coupling:
  scheme: parallel-implicit
  exchange:
    - {data: Force, from: Fluid, to: Solid, mapping: {method: nearest-projection, constraint: conservative}}
    - {data: Displacement, from: Solid, to: Fluid, mapping: nearest-projection}
  convergence:
    - {data: Displacement, relative: 5.0e-3}
    - {data: Force, relative: 5.0e-3}
  max-iterations: 50
  predictor: linear
  acceleration:
    method: iqn-ils
    data: [Displacement, Force]
    initial-relaxation: 0.5
    columns: 100
    reuse-windows: 15
    filter: {type: qr2, limit: 1.0e-2}

output:
  dir: out/perpendicular-flap
  watch:
    - {name: tip, mesh: Solid-Flap, point: [0, 1, 0]}
  # The tip's first swing and the period of the oscillation, against the preCICE + OpenFOAM +
  # deal.II run above: 5 % on the peak and its time, 3 % on the period (what mesh and step size
  # change least).
  quantities:
    - {name: tip-peak, file: watch-tip.csv, column: Displacement_x, reduce: max, reference: 0.1991, tolerance: 0.05}
    - {name: tip-peak-time, file: watch-tip.csv, column: Displacement_x, reduce: time-of-max, reference: 0.75, tolerance: 0.05}
    - {name: tip-period, file: watch-tip.csv, column: Displacement_x, reduce: period, from: 1.0, periods: 1, reference: 1.615, tolerance: 0.03}
