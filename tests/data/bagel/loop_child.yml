# Child with an internal two-node loop (B -> A is the delay) and a same-step path.
nodes:
- {id: 1, type: INPUT, name: u}
- {id: 2, type: PIPE, name: A}
- {id: 3, type: TANH, name: B}
- {id: 4, type: OUTPUT, name: out}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: 1.0}
- {fromNodeId: 2, toNodeId: 3, weight: 0.8}
- {fromNodeId: 3, toNodeId: 2, weight: 0.5}
- {fromNodeId: 3, toNodeId: 4, weight: 1.0}
