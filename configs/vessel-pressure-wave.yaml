# vessel-pressure-wave: a pressure pulse travelling down a straight 3D elastic vessel, the seed's
# first application (§ 3.1) and the standard 3D FSI benchmark of Formaggia, Gerbeau, Nobile &
# Quarteroni (2001).
#
# A straight tube, inner radius a = 5 mm, wall h = 1 mm thick (outer radius b = 6 mm), 50 mm long.
# Wall: E = 3e5 Pa, ν = 0.3, ρs = 1200 kg/m³, linear elastic (the radial strain stays near 2 %),
# both ends clamped. Blood: ρf = 1000 kg/m³, μ = 3e-3 Pa s, at rest at t = 0. The inlet (z = 0)
# sees a pressure of 1333.2 Pa (10 mmHg) for t < 3 ms, then 0. The outlet (z = 50 mm) is a
# resistance R = ρf c / (π a²) = 6.5e7 Pa s/m³, the tube's characteristic impedance at the
# thick-wall Moens–Korteweg speed c = 5.07 m/s (validation/vessel.py): it absorbs the arriving
# wave (1D theory) instead of reflecting it, so what the stations see near the outlet is still
# the incoming pulse (a traction-free outlet, p = 0, reflects it with the opposite sign).
#
# Fluid: navier-stokes on meshes/fluid/vessel-lumen.geo (cells of 1.25 mm across, 2 mm layers
# along the tube, and four graded rings at the wall from 0.06 mm: on uniform tetrahedra the no-slip
# wall held back the cells touching it, half of the lumen, and the wave ran 5-6 % slow; the .geo
# says why), stabilized P1–P1 (Taylor–Hood cost 30x as much on uniform cells), BDF2, ALE with
# harmonic mesh motion. Solid: solid-fe on meshes/solid/vessel-wall.geo (hexahedra, 2 through the
# wall, 32 around, 50 along), generalized-α with ρ∞ = 0: with Newmark the pressure
# on the axis alternates by about ±120 Pa from one window to the next (an undamped two-step
# mode of the wall that the incompressible blood feels at once); ρ∞ = 0 damps it to 1-2 Pa, and
# its front was the fastest of ρ∞ = 0, 0.5, 1 (the sweep's set-up at E = 1e7 on the earlier
# uniform lumen). The interface meshes do not match (24 fluid cells around, 32 solid ones; 2 mm
# and 1 mm along): the fluid writes its wall traction (Traction, the nodal force over the node's
# share of the wall), interpolated onto the wall by nearest projection and integrated there by the
# solid; the wall's Displacement comes back the same way. (Nodal forces carried conservatively
# from the coarser fluid surface loaded the wall unevenly: 6 % less displacement at the stations
# and a front 2-3 % slower.) Blood and wall weigh nearly the same (ρs/ρf = 1.2): a strong
# added-mass effect, so the coupling is serial-implicit with IQN-ILS keeping the secant columns of
# the last 30 windows (300 columns; the default 50 columns hold only 5 windows: 9.2 iterations per
# window instead of 6.6, measured on the earlier lumen). Δt = 0.1 ms, 10 ms: the front reaches
# z = 40 mm at about 8.5 ms.
#
# The parallel variant (both solvers at once): coupling.scheme: parallel-implicit, IQN-ILS on
# data [Displacement, Traction] and both in the convergence list (the stability label runs it: 15
# iterations per window on the coarse meshes, against 8.3 serial).
#
#     scripts/run configs/vessel-pressure-wave.yaml          (about a minute on 2 cores)
#     scripts/validate vessel        the wave speed against Moens–Korteweg and Womersley, five
#                                    wall stiffnesses, mesh and time-step study (validation/vessel.py)
#
# Outputs in out/vessel-pressure-wave/: watch-z10.csv … watch-z40.csv (the wall's Displacement at
# (a, 0, z): Displacement_x is the radial displacement there, per window), fluid/watch-p*.csv
# (pressure p on the axis at the same stations), quantities.csv (per station: the peak radial
# displacement [mm], its time, and the front's arrival time, when the radial displacement first
# exceeds 0.06 mm, half the Lamé static displacement under 1333.2 Pa), iterations.csv, timing.csv,
# fluid/fluid.xdmf and solid/fields.xdmf for ParaView.
scene: vessel-pressure-wave
description: A pressure pulse travelling down a straight 3D elastic vessel (Formaggia et al. 2001).
effects: [inertia, convection, viscosity, wall-elasticity]

time:
  window: 1.0e-4 # [s]
  end: 0.01      # [s]

participants:
  Fluid:
    solver: systole-fluid
    model: navier-stokes
    mesh: Fluid-Wall
    settings:
      mesh: ../meshes/fluid/vessel-lumen.geo
      density: 1000
      viscosity: 0.003
      time-step: 1.0e-4
      element: p1p1
      boundaries:
        inlet:
          type: pressure-inlet
          pressure: {type: table, times: [0, 0.003, 0.0030001, 1], values: [1333.2, 1333.2, 0, 0]}
        outlet: {type: resistance, resistance: 6.5e7}
        wall: {type: wall}
      mesh-motion: {method: harmonic}
      interface: {group: wall, write: traction}
      output:
        dir: out/vessel-pressure-wave/fluid
        every: 10
        watch:
          - {name: p10, point: [0, 0, 0.01]}
          - {name: p17, point: [0, 0, 0.0175]}
          - {name: p25, point: [0, 0, 0.025]}
          - {name: p32, point: [0, 0, 0.0325]}
          - {name: p40, point: [0, 0, 0.04]}
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Wall
    settings:
      mesh: {file: ../meshes/solid/vessel-wall.geo, order: 1}
      material: {law: linear-elastic, young-modulus: 3.0e5, poisson: 0.3, density: 1200}
      boundary: [{group: ends, type: fixed}]
      time: {scheme: generalized-alpha, spectral-radius: 0}
      interface: {group: inner, read: Traction}
      output: {dir: out/vessel-pressure-wave/solid, every: 10}

coupling:
  scheme: serial-implicit
  order: [Fluid, Solid]
  exchange:
    - {data: Traction, from: Fluid, to: Solid, mapping: nearest-projection}
    - {data: Displacement, from: Solid, to: Fluid, mapping: nearest-projection}
  convergence:
    - {data: Displacement, relative: 1.0e-5}
  max-iterations: 50
  acceleration:
    method: iqn-ils
    data: [Displacement]
    initial-relaxation: 0.1
    reuse-windows: 30
    columns: 300

output:
  dir: out/vessel-pressure-wave
  watch:
    - {name: z10, mesh: Solid-Wall, point: [0.005, 0, 0.01]}
    - {name: z17, mesh: Solid-Wall, point: [0.005, 0, 0.0175]}
    - {name: z25, mesh: Solid-Wall, point: [0.005, 0, 0.025]}
    - {name: z32, mesh: Solid-Wall, point: [0.005, 0, 0.0325]}
    - {name: z40, mesh: Solid-Wall, point: [0.005, 0, 0.04]}
  # Per station: peak radial displacement [mm] and its time [s], and the front's arrival [s].
  quantities:
    - {name: z10-peak, file: watch-z10.csv, column: Displacement_x, reduce: max, scale: 1000}
    - {name: z10-peak-time, file: watch-z10.csv, column: Displacement_x, reduce: time-of-max}
    - {name: z10-arrival, file: watch-z10.csv, column: Displacement_x, reduce: crossing, scale: 1000, threshold: 0.06, direction: up}
    - {name: z17-peak, file: watch-z17.csv, column: Displacement_x, reduce: max, scale: 1000}
    - {name: z17-peak-time, file: watch-z17.csv, column: Displacement_x, reduce: time-of-max}
    - {name: z17-arrival, file: watch-z17.csv, column: Displacement_x, reduce: crossing, scale: 1000, threshold: 0.06, direction: up}
    - {name: z25-peak, file: watch-z25.csv, column: Displacement_x, reduce: max, scale: 1000}
    - {name: z25-peak-time, file: watch-z25.csv, column: Displacement_x, reduce: time-of-max}
    - {name: z25-arrival, file: watch-z25.csv, column: Displacement_x, reduce: crossing, scale: 1000, threshold: 0.06, direction: up}
    - {name: z32-peak, file: watch-z32.csv, column: Displacement_x, reduce: max, scale: 1000}
    - {name: z32-peak-time, file: watch-z32.csv, column: Displacement_x, reduce: time-of-max}
    - {name: z32-arrival, file: watch-z32.csv, column: Displacement_x, reduce: crossing, scale: 1000, threshold: 0.06, direction: up}
    - {name: z40-peak, file: watch-z40.csv, column: Displacement_x, reduce: max, scale: 1000}
    - {name: z40-peak-time, file: watch-z40.csv, column: Displacement_x, reduce: time-of-max}
    - {name: z40-arrival, file: watch-z40.csv, column: Displacement_x, reduce: crossing, scale: 1000, threshold: 0.06, direction: up}
