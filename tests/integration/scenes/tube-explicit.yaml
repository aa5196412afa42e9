# The elastic tube with a stiff wall (E = 1e8), coupled serial-explicit: one exchange per window,
# staggered. Stable only because the wall is stiff (at E = 1e4 the added-mass effect makes the
# staggered scheme blow up within a few windows). tests/integration/TubeTest.cpp runs it at two
# window sizes against the monolithic reference: the splitting error is first order in the window.
scene: tube-explicit
time: {window: 0.01, end: 0.2}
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
      wall: {young-modulus: 1.0e8, area: 1.0, pressure: 0.0}
  Solid:
    solver: systole-solid
    model: tube-wall-1d
    mesh: Solid-Nodes
    settings: {length: 10, cells: 100, young-modulus: 1.0e8, area: 1.0, pressure: 0.0}
coupling:
  scheme: serial-explicit
  order: [Fluid, Solid]
  exchange:
    - {data: Pressure, from: Fluid, to: Solid}
    - {data: CrossSectionLength, from: Solid, to: Fluid, initialize: true}
output:
  dir: out/tube-explicit
  watch:
    - {name: inlet, mesh: Fluid-Nodes, point: [0, 0, 0]}
    - {name: middle, mesh: Fluid-Nodes, point: [5, 0, 0]}
    - {name: outlet, mesh: Fluid-Nodes, point: [10, 0, 0]}
