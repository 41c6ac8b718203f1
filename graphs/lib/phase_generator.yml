nodes:
- id: 1
  type: INPUT
  name: frequency
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 2
  type: INPUT
  name: dt
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 3
  type: PIPE
  name: increment
  inputs:
  - {idx: 0, name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 4
  type: MOD
  name: accumulator
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 5
  type: OUTPUT
  name: phase
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
edges:
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 4, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 4, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 5, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
descriptions:
  module: global phase generator (DESIGN.md section 4)
  formula: phase_{k+1} = fmod(phase_k + frequency * dt, 1); first step gives frequency*dt
