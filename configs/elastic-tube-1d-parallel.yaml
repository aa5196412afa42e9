# elastic-tube-1d-parallel: the default scene (configs/elastic-tube-1d.yaml) with both
# participants on 2 MPI ranks (`systole run` starts each under mpirun -np 2).
#
# Each rank registers a contiguous share of its participant's interface vertices, writes and
# reads only those; the coupler joins the shares in rank order and maps across the whole tube.
# The wall (tube-wall-1d) is pointwise, so each rank solves its share alone. The fluid
# (tube-1d) is one coupled Newton solve of 100 cells (well under a millisecond): its ranks
# gather the whole cross-section and solve the whole tube redundantly. The results are bitwise
# those of the 1-rank scene (tests/integration/ParallelTest.cpp).
#
#     scripts/run configs/elastic-tube-1d-parallel.yaml
#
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
    ranks: 2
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
    ranks: 2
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
  dir: out/elastic-tube-1d-parallel
  watch:
    - {name: inlet, mesh: Fluid-Nodes, point: [0, 0, 0]}
    - {name: middle, mesh: Fluid-Nodes, point: [5, 0, 0]}
    - {name: outlet, mesh: Fluid-Nodes, point: [10, 0, 0]}
