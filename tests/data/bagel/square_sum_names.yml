# x^2 + y^2 in the name style the Bagel GUI saves (no ids: c_bagel numbers them 1, 2, ...).
nodes:
- name: x
  type: INPUT
- name: y
  type: INPUT
- name: x_squared
  type: PIPE
  inputs:
  - {name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
- name: y_squared
  type: PIPE
  inputs:
  - {name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
- name: sum
  type: OUTPUT
  inputs:
  - {name: in1, type: SUM, bias: 0.0, default: 0.0}
edges:
- {fromNode: x, fromNodeOutput: out1, toNode: x_squared, toNodeInput: in1, weight: 1.0}
- {fromNode: x, fromNodeOutput: out1, toNode: x_squared, toNodeInput: in1, weight: 1.0}
- {fromNode: y, fromNodeOutput: out1, toNode: y_squared, toNodeInput: in1, weight: 1.0}
- {fromNode: y, fromNodeOutput: out1, toNode: y_squared, toNodeInput: in1, weight: 1.0}
- {fromNode: x_squared, fromNodeOutput: out1, toNode: sum, toNodeInput: in1, weight: 1.0}
- {fromNode: y_squared, fromNodeOutput: out1, toNode: sum, toNodeInput: in1, weight: 1.0}
