# solid-csm2: Turek & Hron (2006) CSM2, the bar of the FSI benchmark four times stiffer than in
# CSM1 (μs = 2e6 Pa), bending under gravity 2 m/s², solved statically with PETSc so the same
# scene runs on one rank or many (the cells are partitioned over the ranks). Published tip
# displacement (point A at (0.6, 0.2)): ux = -4.690e-4 m, uy = -1.690e-2 m.
#
#     build/bin/systole-solid --standalone configs/solid-csm2.yaml
#     mpirun -np 2 build/bin/systole-solid --standalone configs/solid-csm2.yaml
#
# Results: out/solid-csm2/watch-A.csv (tip displacement), out/solid-csm2/fields.xdmf (ParaView).
scene: solid-csm2
description: Turek-Hron CSM2, static bending of a stiff elastic bar under gravity (1 or N ranks).

participants:
  Solid:
    solver: systole-solid
    model: solid-fe
    mesh: Solid-Interface
    settings:
      mesh: {file: ../meshes/solid/turek-hron-csm.geo, order: 2, size: 0.004}
      material: {law: saint-venant-kirchhoff, young-modulus: 5.6e6, poisson: 0.4, density: 1000}
      boundary:
        - {group: clamp, type: fixed}
      loads:
        gravity: [0, -2]
      time: {scheme: static}
      newton: {residual-tolerance: 1.0e-10, increment-tolerance: 1.0e-10}
      # MUMPS: a parallel direct solver, the same factorization on 1 or N ranks.
      linear-solver: {type: petsc, petsc-options: "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps"}
      output:
        dir: out/solid-csm2
        watch:
          - {name: A, point: [0.6, 0.2, 0]}
