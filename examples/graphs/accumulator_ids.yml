# yaml-language-server: $schema=../../bagel/graph.schema.json
# accumulator.yml in id style, as c_bagel's own tools write it: edges refer to node ids
# and 0-based port indices. A port listed without a name is called in_00000, ...
nodes:
  - {id: 1, name: x, type: INPUT}
  - {id: 2, name: acc, type: PIPE, inputs: [{idx: 0, type: SUM, bias: 0, default: 0}]}
  - {id: 3, name: sum, type: OUTPUT}
edges:
  - {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1}
  - {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1}
  - {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 1}
