# x^2 + y^2 as in c_bagel's own YAML test: PIPE nodes with a PRODUCT merge (bias 1)
# fed twice by the same input. Edges before nodes, ids only, no names.
edges:
- {fromNodeId: 8, fromNodeOutputIdx: 0, toNodeId: 14, toNodeInputIdx: 0, weight: 1}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: 1}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 8, toNodeInputIdx: 0, weight: 1}
- {fromNodeId: 10, fromNodeOutputIdx: 0, toNodeId: 14, toNodeInputIdx: 0, weight: 1}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 10, toNodeInputIdx: 0, weight: 1}
- {fromNodeId: 4, fromNodeOutputIdx: 0, toNodeId: 10, toNodeInputIdx: 0, weight: 1}
nodes:
- id: 14
  inputs:
  - {idx: 0, bias: 0, default: 0.0, type: 'SUM'}
  type: 'OUTPUT'
- id: 8
  inputs:
  - {idx: 0, bias: 1, default: 0.0, type: 'PRODUCT'}
  type: 'PIPE'
- id: 2
  inputs:
  - {idx: 0, bias: 0, default: 0.0, type: 'SUM'}
  type: 'INPUT'
- id: 10
  inputs:
  - {idx: 0, bias: 1, default: 0.0, type: 'PRODUCT'}
  type: 'PIPE'
- id: 4
  inputs:
  - {idx: 0, bias: 0, default: 0.0, type: 'SUM'}
  type: 'INPUT'
