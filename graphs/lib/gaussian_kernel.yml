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
  name: amplitude
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 3
  type: INPUT
  name: center
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 4
  type: INPUT
  name: width_left
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 5
  type: INPUT
  name: width_right
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 6
  type: OUTPUT
  name: value
  inputs:
  - {idx: 0, name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 7
  type: MOD
  name: shift
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 8
  type: MOD
  name: wrapped
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 1.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 9
  type: ">0"
  name: width
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: in3, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 10
  type: POW
  name: square
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 11
  type: POW
  name: inv_var
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: -2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 12
  type: POW
  name: gauss
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 2.718281828459045, default: 0.0}
  - {idx: 1, name: in2, type: PRODUCT, bias: -0.5, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
edges:
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 7, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 7, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 9, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 0, toNodeId: 10, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 11, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 10, fromNodeOutputIdx: 0, toNodeId: 12, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 11, fromNodeOutputIdx: 0, toNodeId: 12, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 6, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 12, fromNodeOutputIdx: 0, toNodeId: 6, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
descriptions:
  module: periodic asymmetric Gaussian kernel (DESIGN.md section 4)
  formula: x = fmod(fmod(phase - center + 0.5, 1) + 1, 1) - 0.5; sigma = width_right
    if x > 0 else width_left; value = amplitude * e ** (-0.5 * x^2 / sigma^2)
