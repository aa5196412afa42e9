# A hinged plate (systole-rigid, rigid-6dof) coupled implicitly with a "fluid" whose pressure
# depends analytically on the plate angle (systole-rigid-pressure-dummy): the pressure difference
# across the plate is P(φ) = P0 (1 - φ/φ1), a moment P(φ) A L/2 about the hinge, against a torsion
# spring k. The coupled equilibrium is φ* = a / (k + a/φ1) with a = P0 A L/2 (= 1/3 rad here);
# the damper (about critical) brings the plate there well within the 100 windows.
# Run by tests/integration/RigidCoupledTest.cpp.

scene: rigid-hinged-plate-coupled
description: Hinged plate against an angle-dependent pressure (rigid-body participant test).

time:
  window: 0.04   # [s]
  end: 4.0       # 100 windows

participants:
  # First in the serial scheme: the rigid participant's Displacement is relaxed, and only the
  # second participant's data can be.
  Pressure:
    solver: systole-rigid-pressure-dummy
    model: angle-pressure
    mesh: Pressure-Nodes
    settings: {rigid: Rigid, pressure: 10, zero-angle: 1}
  Rigid:
    solver: systole-rigid
    model: rigid-6dof
    mesh: Rigid-Surface
    settings:
      bodies:
        - name: plate
          mass: 1
          centre-of-mass: [0.5, 0, 0]
          # About the centre of mass of a 1 × 0.05 × 1 m plate of 1 kg [kg m²].
          inertia: [0.08354166666666667, 0.16666666666666667, 0.08354166666666667]
          joint: {type: hinge, point: [0, 0, 0], axis: [0, 0, 1]}
          torsion-spring: {stiffness: 10, damping: 4.5}
          shape: {type: box, size: [1, 0.05, 1], centre: [0.5, 0, 0], cells: [4, 1, 4]}

coupling:
  scheme: serial-implicit
  order: [Pressure, Rigid]
  exchange:
    - {data: Pressure, from: Pressure, to: Rigid}
    - {data: Displacement, from: Rigid, to: Pressure}
  convergence:
    - {data: Displacement, relative: 1.0e-10}
    - {data: Pressure, relative: 1.0e-10}
  max-iterations: 60
  on-max-iterations: abort
  acceleration:
    method: constant
    relaxation: 0.9
    data: [Displacement]

output:
  dir: out/rigid-hinged-plate-coupled
  watch:
    - {name: tip, mesh: Rigid-Surface, point: [1, 0.025, 0.5]}
