nodes:
- id: 1
  type: INPUT
  name: phase
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 2
  type: INPUT
  name: offset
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
  type: PIPE
  name: duty_low
  inputs:
  - {idx: 0, name: in1, type: MAX, bias: 0.01, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 5
  type: PIPE
  name: duty_clipped
  inputs:
  - {idx: 0, name: in1, type: MIN, bias: 0.99, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 6
  type: MOD
  name: shift
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 7
  type: MOD
  name: wrapped
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 1.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 8
  type: ">0"
  name: gate
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  - {idx: 2, name: in3, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 9
  type: OUTPUT
  name: pulse
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 10
  type: OUTPUT
  name: leg_phase
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 11
  type: OUTPUT
  name: clipped_duty
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
edges:
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 4, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 5, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 6, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 6, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 6, fromNodeOutputIdx: 0, toNodeId: 7, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 10, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 11, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
descriptions:
  module: pulse of one leg (DESIGN.md section 4)
  formula: leg_phase = fmod(fmod(phase - offset, 1) + 1, 1); d = min(0.99, max(0.01,
    duty)); pulse = 1 if leg_phase < d else 0
