# The default elastic-tube scene cut to 20 windows: the implicit run compared with the monolithic
# reference in tests/integration/TubeTest.cpp.

scene: tube-implicit
description: Pulsating flow through a 1D elastic tube (fluid-structure interaction benchmark).
effects: [inertia, wall-elasticity]

time:
  window: 0.01   # coupling time window [s]
  end: 0.2

participants:
  Fluid:
    solver: systole-fluid
    model: tube-1d
    mesh: Fluid-Nodes
    settings:
      length: 10
      cells: 100
      density: 1
      inlet-velocity: {mean: 10, amplitude: 3, period: 0.2}
      wall: {young-modulus: 1.0e4, area: 1.0, pressure: 0.0}
  Solid:
    solver: systole-solid
    model: tube-wall-1d
    mesh: Solid-Nodes
    settings:
      length: 10
      cells: 100
      young-modulus: 1.0e4
      area: 1.0
      pressure: 0.0

coupling:
  scheme: serial-implicit
  order: [Fluid, Solid]
  exchange:
    - {data: Pressure, from: Fluid, to: Solid}
    # The solid writes the undeformed cross-section before the first window, so the fluid
    # starts from a consistent geometry.
    - {data: CrossSectionLength, from: Solid, to: Fluid, initialize: true}
  convergence:
    - {data: Pressure, relative: 1.0e-5}
    - {data: CrossSectionLength, relative: 1.0e-5}
  max-iterations: 1000
  # Strong added-mass effect: the cross-section must be heavily under-relaxed to converge.
  acceleration:
    method: constant
    relaxation: 0.01
    data: [CrossSectionLength]

output:
  dir: out/tube-implicit
  watch:
    - {name: inlet, mesh: Fluid-Nodes, point: [0, 0, 0]}
    - {name: middle, mesh: Fluid-Nodes, point: [5, 0, 0]}
    - {name: outlet, mesh: Fluid-Nodes, point: [10, 0, 0]}
