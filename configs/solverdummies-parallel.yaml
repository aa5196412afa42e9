# The solver dummies of solverdummies.yaml, each participant on 2 MPI ranks: every rank registers
# half of the interface mesh, the coupler maps across the whole of it. The coupled results are
# bitwise those of the serial scene (tests/integration/ParallelTest.cpp).
#   scripts/run configs/solverdummies-parallel.yaml
scene: solverdummies
time: {window: 0.1, end: 1.0}
participants:
  DummyCpp: {solver: systole-dummy-cpp, mesh: DummyCpp-Mesh, ranks: 2}
  DummyC: {solver: systole-dummy-c, mesh: DummyC-Mesh, ranks: 2}
coupling:
  scheme: serial-implicit
  order: [DummyCpp, DummyC]
  exchange:
    - {data: Displacement, from: DummyCpp, to: DummyC}
    - {data: Pressure, from: DummyC, to: DummyCpp}
  convergence:
    - {data: Displacement, relative: 1.0e-10}
    - {data: Pressure, relative: 1.0e-10}
  max-iterations: 50
output:
  dir: out/solverdummies-parallel
  watch:
    - {name: origin, mesh: DummyCpp-Mesh, point: [0, 0, 0]}   # on rank 0 of DummyCpp
    - {name: far-end, mesh: DummyCpp-Mesh, point: [9, 0, 0]}  # on rank 1 of DummyCpp
    - {name: c-origin, mesh: DummyC-Mesh, point: [0, 0, 0]}   # on rank 1 of DummyC (reversed)
