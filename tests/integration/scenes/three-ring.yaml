# Three participants in one parallel-implicit loop: a ring A -> B -> C -> A of ring dummies
# (tests/integration/participants/ring_dummy.cpp), out = gain * in + offset + x + t each. The
# gains multiply to -2, so plain (Jacobi) iteration diverges; IQN-ILS on all three data converges
# to the closed-form fixed point, which tests/integration/ThreeParticipantsTest.cpp checks.
scene: three-ring
time: {window: 0.1, end: 1.0}
participants:
  A: {solver: systole-test-ring-dummy, model: ring, mesh: A-Nodes, settings: {reads: Uc, writes: Ua, gain: -2, offset: 1}}
  B: {solver: systole-test-ring-dummy, model: ring, mesh: B-Nodes, settings: {reads: Ua, writes: Ub, gain: 1, offset: 2}}
  C: {solver: systole-test-ring-dummy, model: ring, mesh: C-Nodes, settings: {reads: Ub, writes: Uc, gain: 1, offset: 3}}
coupling:
  scheme: parallel-implicit
  exchange:
    - {data: Ua, dimension: 1, from: A, to: B}
    - {data: Ub, dimension: 1, from: B, to: C}
    - {data: Uc, dimension: 1, from: C, to: A}
  convergence:
    - {data: Ua, relative: 1.0e-10}
    - {data: Ub, relative: 1.0e-10}
    - {data: Uc, relative: 1.0e-10}
  max-iterations: 30
  acceleration:
    method: iqn-ils
    data: [Ua, Ub, Uc]
    initial-relaxation: 0.5
output:
  dir: out/three-ring
  watch:
    - {name: a, mesh: A-Nodes, point: [2, 0, 0]}
    - {name: b, mesh: B-Nodes, point: [2, 0, 0]}
