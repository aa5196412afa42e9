# elastic-tube-1d: the default Systole scene.
#
# A pulsating flow through a straight, elastic tube of length 10, in one dimension. The fluid
# solver (1D incompressible flow, tube-1d) computes the pressure along the tube from the
# cross-section it is given; the solid solver (tube-wall-1d) turns that pressure into the new
# cross-section of the elastic wall. Fluid and wall are strongly coupled (added-mass effect), so
# the coupler iterates the two within each time window until pressure and cross-section settle
# (serial-implicit, accelerated by IQN-ILS) instead of exchanging once per window.
#
# Run it from the repository root:
#
#     scripts/run configs/elastic-tube-1d.yaml
#
# Results go to out/elastic-tube-1d/; watch-inlet.csv, watch-middle.csv and watch-outlet.csv
# trace the fluid at three points along the tube.
#
# Keys under `settings:` belong to each solver and are checked by it, not by the scene loader.

scene: elastic-tube-1d
description: Pulsating flow through a 1D elastic tube (fluid-structure interaction benchmark).
effects: [inertia, wall-elasticity]

time:
  window: 0.01   # coupling time window [s]
  end: 1.0       # [s]; 100 windows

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
  max-iterations: 40
  # Strong added-mass effect: plain iteration diverges, constant relaxation needs about 300
  # iterations per window. Interface quasi-Newton (least squares on residual differences,
  # reusing the last 8 windows) converges in a handful.
  acceleration:
    method: iqn-ils
    data: [CrossSectionLength]
    initial-relaxation: 0.01
    columns: 50
    reuse-windows: 8
    filter: {type: qr2, limit: 1.0e-3}
    # For much softer walls or smaller windows, add `complement-relaxation: 0.05` (relaxes the
    # part of the residual the columns do not span yet; see tests/stability/TubeGridTest.cpp).

output:
  dir: out/elastic-tube-1d
  watch:
    - {name: inlet, mesh: Fluid-Nodes, point: [0, 0, 0]}
    - {name: middle, mesh: Fluid-Nodes, point: [5, 0, 0]}
    - {name: outlet, mesh: Fluid-Nodes, point: [10, 0, 0]}
