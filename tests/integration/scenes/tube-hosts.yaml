# The elastic tube (20 windows, IQN-ILS as in configs/elastic-tube-1d.yaml) with the coupler and
# each participant on its own host. tests/integration/HostsTest.cpp replaces the three host
# names by network namespaces it makes; `ip netns exec` stands in for ssh. The coupler listens
# on its host's bridge address, so the participants must reach it over their veth links.

scene: tube-hosts
time:
  window: 0.01
  end: 0.2

coupler:
  host: coupler-host
  listen: tcp://10.77.0.1:0
  remote-command: ip netns exec {host} {command}
  # Short, so a cut link is noticed quickly (the test bounds the exits by it).
  peer-timeout: 3
  heartbeat: 0.5

participants:
  Fluid:
    solver: systole-fluid
    model: tube-1d
    mesh: Fluid-Nodes
    host: fluid-host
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
    host: solid-host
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
    - {data: CrossSectionLength, from: Solid, to: Fluid, initialize: true}
  convergence:
    - {data: Pressure, relative: 1.0e-5}
    - {data: CrossSectionLength, relative: 1.0e-5}
  max-iterations: 40
  acceleration:
    method: iqn-ils
    data: [CrossSectionLength]
    initial-relaxation: 0.01
    columns: 50
    reuse-windows: 8
    filter: {type: qr2, limit: 1.0e-3}

output:
  watch:
    - {name: inlet, mesh: Fluid-Nodes, point: [0, 0, 0]}
    - {name: outlet, mesh: Fluid-Nodes, point: [10, 0, 0]}
