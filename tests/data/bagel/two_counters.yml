# Two instances of the same module: each has its own state.
nodes:
- {id: 1, type: INPUT, name: x}
- id: 2
  type: SUBGRAPH
  name: a
  subgraph_name: counter_child.yml
- id: 3
  type: SUBGRAPH
  name: b
  subgraph_name: counter_child.yml
  inputs:
  - {name: u, type: SUM, bias: 0.5, default: 0.0}
- {id: 4, type: OUTPUT, name: a_total}
- {id: 5, type: OUTPUT, name: b_total}
- {id: 6, type: OUTPUT, name: b_echo}
edges:
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1.0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 2.0}
- {fromNode: a, fromNodeOutput: total, toNode: a_total, toNodeInput: in1, weight: 1.0}
- {fromNode: b, fromNodeOutput: total, toNode: b_total, toNodeInput: in1, weight: 1.0}
- {fromNode: b, fromNodeOutputIdx: 1, toNode: b_echo, toNodeInput: in1, weight: 1.0}
parameters:
  b/acc.in1.bias: {lower: -1.0, upper: 1.0, description: drift of counter b}
