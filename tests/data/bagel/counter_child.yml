# Sub-graph module: an accumulator of its input plus a same-step pass-through.
nodes:
- {id: 1, type: INPUT, name: u}
- {id: 2, type: PIPE, name: acc}
- {id: 3, type: OUTPUT, name: total}
- {id: 4, type: OUTPUT, name: echo}
edges:
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1.0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1.0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 1.0}
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 4, toNodeInputIdx: 0, weight: 1.0}
parameters:
  acc.in1.bias: {lower: -10.0, upper: 10.0, description: constant added every step}
