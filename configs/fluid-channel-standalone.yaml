# fluid-channel-standalone: pulsatile Navier–Stokes flow in a 2D vessel section whose walls move.
#
# A 10 cm × 1 cm channel (meshes/fluid/channel.geo, meshed on load) with blood-like properties.
# The inlet velocity is a parabolic profile times a sine pulse; the outlet is a three-element
# windkessel. Both walls breathe in and out by 0.2 mm (prescribed; in a coupled run the solid's
# Displacement takes its place), the interior mesh follows by harmonic extension, and the mesh
# velocity enters the convective term (ALE). Implicit BDF2 with Newton, MUMPS direct solves.
#
#     build/bin/systole-fluid --standalone configs/fluid-channel-standalone.yaml
#     mpirun -np 2 build/bin/systole-fluid --standalone configs/fluid-channel-standalone.yaml
#
# On N ranks every rank reads the whole mesh and assembles its part of the cells (recursive
# bisection); the system is solved by PETSc over all ranks and rank 0 writes the output.
#
# Writes out/fluid-channel-standalone/fluid.xdmf (+ .h5: velocity, pressure, mesh displacement)
# and watch-mid.csv, watch-outlet.csv.
scene: fluid-channel-standalone
time: {window: 0.005, end: 0.1}
participants:
  Fluid:
    solver: systole-fluid
    model: navier-stokes
    mesh: Fluid-Wall
    settings:
      mesh: ../meshes/fluid/channel.geo
      density: 1060          # [kg/m³]
      viscosity: 0.0035      # [Pa s]
      time-step: 0.005
      time-scheme: bdf2
      linearization: newton
      linear-solver: direct
      boundaries:
        inlet: {type: velocity-inlet, profile: parabolic, peak: 0.3,
                time: {type: sine, value: 1.0, amplitude: 0.5, period: 0.8}}
        outlet: {type: windkessel, resistance: 1.0e4, distal-resistance: 1.0e5, compliance: 1.0e-5}
        top: {type: wall}
        bottom: {type: wall}
      mesh-motion: {method: harmonic, stiffening: 1.0}
      wall-motion: {group: top, direction: radial, amplitude: 2.0e-4, period: 0.8}
      output:
        dir: out/fluid-channel-standalone
        every: 5
        watch:
          - {name: mid, point: [0.05, 0.005, 0]}
          - {name: outlet, point: [0.1, 0.005, 0]}
