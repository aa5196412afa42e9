# solid-csm3: Turek & Hron (2006) CSM3, the bar of the FSI benchmark released from rest under
# gravity (2 m/s² downward) and swinging about its loaded equilibrium.
#
# Saint Venant–Kirchhoff, plane strain, μs = 0.5e6 Pa, νs = 0.4, ρs = 1000 kg/m³; Newmark
# (average acceleration, no numerical damping) with Δt = 0.005 s. Published tip displacement:
# ux = -14.305e-3 ± 14.305e-3 m, uy = -63.607e-3 ± 65.160e-3 m, both at 1.0995 Hz.
#
#     build/bin/systole-solid --standalone configs/solid-csm3.yaml
#
# Results: out/solid-csm3/watch-A.csv (tip displacement over time), out/solid-csm3/fields.xdmf.
scene: solid-csm3
description: Turek-Hron CSM3, dynamic swinging of an elastic bar under gravity.

time:
  window: 0.005   # time step [s]
  end: 10.0       # [s]

participants:
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Interface
    settings:
      mesh: {file: ../meshes/solid/turek-hron-csm.geo, order: 2, size: 0.005}
      material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 1000}
      boundary:
        - {group: clamp, type: fixed}
      loads:
        gravity: [0, -2]
      time: {scheme: newmark}
      linear-solver: {type: cholmod}
      output:
        dir: out/solid-csm3
        every: 20
        watch:
          - {name: A, point: [0.6, 0.2, 0]}
