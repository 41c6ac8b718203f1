# A PIPE with a self-loop adds its input to its last output: 1, 2, 3, ... for input 1.
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: PIPE, name: acc}
- {id: 3, type: OUTPUT, name: y}
edges:
- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1.0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1.0}
- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 1.0}
