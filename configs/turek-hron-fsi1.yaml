# turek-hron-fsi1: the Turek & Hron (2006) FSI1 benchmark, an elastic flag in laminar channel
# flow that settles to a steady deflection (Re = 20).
#
# A 2.5 m × 0.41 m channel; a rigid cylinder (centre (0.2, 0.2), radius 0.05) with an elastic
# flag 0.35 m × 0.02 m attached behind it, its tip A = (0.6, 0.2). The inflow is parabolic with
# mean Ū = 0.2 m/s (peak 0.3), ramped as the benchmark does, U(t) = U (1 - cos(πt/2))/2 for
# t < 2 s; the outlet is traction-free; walls, cylinder and flag are no-slip. Fluid ρf = 1000
# kg/m³, νf = 1e-3 m²/s (μ = 1 Pa s); flag ρs = 1000 kg/m³, μs = 0.5e6 Pa, νs = 0.4 (E = 1.4e6),
# Saint Venant–Kirchhoff, plane strain.
#
# Fluid: navier-stokes, Taylor–Hood (P2–P1) on meshes/fluid/turek-hron-fluid.geo, BDF2, ALE with
# harmonic mesh motion. Solid: solid-fe, quadratic triangles on meshes/solid/turek-hron-csm.geo,
# Newmark. They meet on the flag's three free sides, with meshes that do not match: the fluid
# writes nodal forces (Force) and the coupler carries them conservatively (the total force the
# solid receives is the fluid's, to round-off); the solid's Displacement comes back by nearest
# projection onto its edges. Serial-implicit coupling, IQN-ILS on the displacement.
#
# FSI1 is steady: the scene steps with Δt = 0.1 s to t = 20 s, long enough for the flag and the
# wake to settle (the steady state does not depend on the path).
#
#     scripts/run configs/turek-hron-fsi1.yaml
#
# Outputs in out/turek-hron-fsi1/: watch-A.csv (tip displacement and the force there, per window),
# fluid/forces-body.csv (drag fx and lift fy on cylinder + flag [N/m]; forces-flag.csv on the
# flag alone), solid/interface-load.csv (the force the solid received: forces-flag's to round-off), quantities.csv (the
# benchmark's values against the published ones), timing.csv and iterations.csv, fluid/fluid.xdmf
# and solid/fields.xdmf for ParaView. `scripts/validate turek-hron` runs FSI1–3 and plots them.
#
# Reference (Turek & Hron 2006, finest level): ux(A) = 0.0227e-3 m, uy(A) = 0.8209e-3 m,
# drag 14.295 N/m, lift 0.7638 N/m.
scene: turek-hron-fsi1
description: Turek-Hron FSI1, an elastic flag behind a cylinder settling in laminar channel flow.
effects: [inertia, convection, viscosity, wall-elasticity]

time:
  window: 0.1   # [s]
  end: 20.0     # [s]

participants:
  Fluid:
    solver: systole-fluid
    model: navier-stokes
    mesh: Fluid-Flag
    settings:
      mesh: ../meshes/fluid/turek-hron-fluid.geo
      density: 1000
      viscosity: 1.0
      time-step: 0.1
      element: taylor-hood
      boundaries:
        inlet: {type: velocity-inlet, profile: parabolic, peak: 0.3, time: {type: ramp, duration: 2}}
        outlet: {type: traction-free}
        walls: {type: wall}
        cylinder: {type: wall}
        flag: {type: wall}
      mesh-motion: {method: harmonic}
      interface: {group: flag, write: force}
      output:
        dir: out/turek-hron-fsi1/fluid
        every: 20
        forces: {body: [cylinder, flag], flag: [flag]}
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Flag
    settings:
      mesh: {file: ../meshes/solid/turek-hron-csm.geo, order: 2, size: 0.005}
      material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 1000}
      boundary: [{group: clamp, type: fixed}]
      time: {scheme: newmark}
      interface: {group: interface, read: Force}
      output: {dir: out/turek-hron-fsi1/solid, every: 20}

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
  dir: out/turek-hron-fsi1
  watch:
    - {name: A, mesh: Solid-Flag, point: [0.6, 0.2, 0]}
  # The benchmark's quantities at the end of the run (steady), against Turek & Hron's finest
  # level. Tolerances: 1 % for uy and drag, 3 % for lift (the targets of this scene); ux is tiny
  # (its relative error says little) and is reported without one.
  quantities:
    - {name: ux, file: watch-A.csv, column: Displacement_x, reduce: final, scale: 1000, reference: 0.0227}
    - {name: uy, file: watch-A.csv, column: Displacement_y, reduce: final, scale: 1000, reference: 0.8209, tolerance: 0.01}
    - {name: drag, file: fluid/forces-body.csv, column: fx, reduce: final, reference: 14.295, tolerance: 0.01}
    - {name: lift, file: fluid/forces-body.csv, column: fy, reduce: final, reference: 0.7638, tolerance: 0.03}
