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
  name: amplitude_1
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 4
  type: INPUT
  name: center_1
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 5
  type: INPUT
  name: width_left_1
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 6
  type: INPUT
  name: width_right_1
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 7
  type: INPUT
  name: amplitude_2
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 8
  type: INPUT
  name: center_2
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 9
  type: INPUT
  name: width_left_2
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 10
  type: INPUT
  name: width_right_2
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 11
  type: INPUT
  name: amplitude_3
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 12
  type: INPUT
  name: center_3
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 13
  type: INPUT
  name: width_left_3
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 14
  type: INPUT
  name: width_right_3
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 15
  type: OUTPUT
  name: value
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 16
  type: MOD
  name: k1_shift
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 17
  type: MOD
  name: k1_wrapped
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 1.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 18
  type: ">0"
  name: k1_width
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: in3, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 19
  type: POW
  name: k1_square
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 20
  type: POW
  name: k1_inv_var
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: -2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 21
  type: POW
  name: k1_gauss
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 2.718281828459045, default: 0.0}
  - {idx: 1, name: in2, type: PRODUCT, bias: -0.5, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 22
  type: PIPE
  name: k1_value
  inputs:
  - {idx: 0, name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 23
  type: MOD
  name: k2_shift
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 24
  type: MOD
  name: k2_wrapped
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 1.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 25
  type: ">0"
  name: k2_width
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: in3, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 26
  type: POW
  name: k2_square
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 27
  type: POW
  name: k2_inv_var
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: -2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 28
  type: POW
  name: k2_gauss
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 2.718281828459045, default: 0.0}
  - {idx: 1, name: in2, type: PRODUCT, bias: -0.5, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 29
  type: PIPE
  name: k2_value
  inputs:
  - {idx: 0, name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 30
  type: MOD
  name: k3_shift
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 31
  type: MOD
  name: k3_wrapped
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 1.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 32
  type: ">0"
  name: k3_width
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 2, name: in3, type: SUM, bias: 0.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 33
  type: POW
  name: k3_square
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: -0.5, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: 2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 34
  type: POW
  name: k3_inv_var
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 0.0, default: 0.0}
  - {idx: 1, name: in2, type: SUM, bias: -2.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 35
  type: POW
  name: k3_gauss
  inputs:
  - {idx: 0, name: in1, type: SUM, bias: 2.718281828459045, default: 0.0}
  - {idx: 1, name: in2, type: PRODUCT, bias: -0.5, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
- id: 36
  type: PIPE
  name: k3_value
  inputs:
  - {idx: 0, name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
  outputs:
  - {idx: 0, name: out1}
edges:
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 15, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 16, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 16, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 16, fromNodeOutputIdx: 0, toNodeId: 17, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 17, fromNodeOutputIdx: 0, toNodeId: 18, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 6, fromNodeOutputIdx: 0, toNodeId: 18, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 5, fromNodeOutputIdx: 0, toNodeId: 18, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 17, fromNodeOutputIdx: 0, toNodeId: 19, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 18, fromNodeOutputIdx: 0, toNodeId: 20, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 19, fromNodeOutputIdx: 0, toNodeId: 21, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 20, fromNodeOutputIdx: 0, toNodeId: 21, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 3, fromNodeOutputIdx: 0, toNodeId: 22, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 21, fromNodeOutputIdx: 0, toNodeId: 22, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 22, fromNodeOutputIdx: 0, toNodeId: 15, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 23, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 8, fromNodeOutputIdx: 0, toNodeId: 23, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 23, fromNodeOutputIdx: 0, toNodeId: 24, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 24, fromNodeOutputIdx: 0, toNodeId: 25, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 10, fromNodeOutputIdx: 0, toNodeId: 25, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 9, fromNodeOutputIdx: 0, toNodeId: 25, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 24, fromNodeOutputIdx: 0, toNodeId: 26, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 25, fromNodeOutputIdx: 0, toNodeId: 27, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 26, fromNodeOutputIdx: 0, toNodeId: 28, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 27, fromNodeOutputIdx: 0, toNodeId: 28, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 7, fromNodeOutputIdx: 0, toNodeId: 29, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 28, fromNodeOutputIdx: 0, toNodeId: 29, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 29, fromNodeOutputIdx: 0, toNodeId: 15, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 30, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 12, fromNodeOutputIdx: 0, toNodeId: 30, toNodeInputIdx: 0, weight: -1.0, ignore_for_sort: 0}
- {fromNodeId: 30, fromNodeOutputIdx: 0, toNodeId: 31, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 31, fromNodeOutputIdx: 0, toNodeId: 32, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 14, fromNodeOutputIdx: 0, toNodeId: 32, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 13, fromNodeOutputIdx: 0, toNodeId: 32, toNodeInputIdx: 2, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 31, fromNodeOutputIdx: 0, toNodeId: 33, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 32, fromNodeOutputIdx: 0, toNodeId: 34, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 33, fromNodeOutputIdx: 0, toNodeId: 35, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 34, fromNodeOutputIdx: 0, toNodeId: 35, toNodeInputIdx: 1, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 11, fromNodeOutputIdx: 0, toNodeId: 36, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 35, fromNodeOutputIdx: 0, toNodeId: 36, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
- {fromNodeId: 36, fromNodeOutputIdx: 0, toNodeId: 15, toNodeInputIdx: 0, weight: 1.0, ignore_for_sort: 0}
descriptions:
  module: Gaussian joint pattern with 3 kernels (DESIGN.md section 4)
  formula: value = offset + sum_n amplitude_n * G(wrap(phase - center_n))
