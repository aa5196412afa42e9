# solid-csm1: Turek & Hron (2006) CSM1, the bar of the FSI benchmark bending under its own weight.
#
# A Saint Venant–Kirchhoff bar (0.35 × 0.02 m, plane strain) clamped to a rigid cylinder, under
# gravity 2 m/s² downward, solved statically. The published tip displacement (point A at
# (0.6, 0.2)) is ux = -7.187e-3 m, uy = -6.610e-2 m. Run it standalone from the repository root:
#
#     build/bin/systole-solid --standalone configs/solid-csm1.yaml
#
# Results: out/solid-csm1/watch-A.csv (tip displacement), out/solid-csm1/fields.xdmf (ParaView).
scene: solid-csm1
description: Turek-Hron CSM1, static bending of an elastic bar under gravity.

participants:
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Interface
    settings:
      mesh: {file: ../meshes/solid/turek-hron-csm.geo, order: 2, size: 0.004}
      material: {law: saint-venant-kirchhoff, young-modulus: 1.4e6, poisson: 0.4, density: 1000}
      boundary:
        - {group: clamp, type: fixed}
      loads:
        gravity: [0, -2]
      time: {scheme: static}
      static: {load-steps: 2}
      linear-solver: {type: cholmod}
      output:
        dir: out/solid-csm1
        watch:
          - {name: A, point: [0.6, 0.2, 0]}
