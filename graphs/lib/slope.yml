nodes:
- id: 1
  type: INPUT
  name: leg_phase
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 2
  type: INPUT
  name: pulse
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 3
  type: INPUT
  name: duty
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 4
  type: DIVIDE
  name: inv_on
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 5
  type: PIPE
  name: ramp_on
  inputs:
  - {idx: 0, name: in1, type: PRODUCT, bias: 0.5, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 6
  type: DIVIDE
  name: inv_off
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 7
  type: PIPE
  name: since_off
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 8
  type: PIPE
  name: ramp_off
  inputs:
  - {idx: 0, name: in1, type: PRODUCT, bias: 0.5, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 9
  type: ">0"
  name: select
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: in3, type: SUM, bias: 0.5, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 10
  type: OUTPUT
  name: local_phase
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
edges:
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 4, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 5, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 5, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 6, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 7, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 7, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 6, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 10, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
descriptions:
  module: slope generator of one leg (DESIGN.md section 4)
  formula: local_phase = 0.5 * leg_phase / duty if pulse > 0 else 0.5 + 0.5 * (leg_phase
    - duty) / (1 - duty)
