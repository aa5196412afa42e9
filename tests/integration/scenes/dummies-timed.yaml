# The solver dummies with DummyCpp's solver taking 20 ms per coupling iteration (--sleep-ms 20),
# and quantities of interest on the coupler's watch file. QuantitiesTimingTest.cpp checks that
# timing.csv sees the sleep as DummyCpp's solve time, and that the quantities are computed after
# the run and judged against their references.
scene: dummies-timed
time: {window: 0.1, end: 0.5}
participants:
  DummyCpp:
    solver: systole-dummy-cpp
    mesh: DummyCpp-Mesh
    args: [--scene, "{scene}", --participant, "{participant}", --sleep-ms, "20"]
  DummyC: {solver: systole-dummy-c, mesh: DummyC-Mesh}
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
  dir: out/dummies-timed
  watch:
    - {name: origin, mesh: DummyCpp-Mesh, point: [0, 0, 0]}
  # At x = 0 the dummies' coupled fixed point is P = (t/12 + sin t) / 0.875 and D_x = P/2 + t
  # (adapters/examples/solverdummy.cpp); the watch file samples it at the end of every window.
  quantities:
    - {name: dx-end, file: watch-origin.csv, column: Displacement_x, reduce: final,
       reference: 0.7977669744, tolerance: 1.0e-6}
    - {name: p-crosses-half, file: watch-origin.csv, column: Pressure, reduce: crossing,
       threshold: 0.5, direction: up}
    - {name: p-max-mpa, file: watch-origin.csv, column: Pressure, reduce: max, scale: 1.0e-6,
       from: 0.25, reference: 5.955339489e-7, tolerance: 1.0e-6}
    # Deliberately 10 % off: `systole quantities` must report it and exit 3.
    - {name: p-max-off, file: watch-origin.csv, column: Pressure, reduce: max,
       reference: 0.6550873438, tolerance: 0.01}
