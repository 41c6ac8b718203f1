# yaml-language-server: $schema=../../bagel/graph.schema.json
# A running sum: the PIPE node's self-loop is a unit delay, so for the input
# sequence 1, 1, 1, ... the output is 1, 2, 3, ...  (name style: edges name nodes).
nodes:
  - name: x
    type: INPUT
  - name: acc
    type: PIPE
    inputs:
      - {name: in1, type: SUM, bias: 0.0, default: 0.0}
  - name: sum
    type: OUTPUT
edges:
  - {fromNode: x, fromNodeOutput: out1, toNode: acc, toNodeInput: in1, weight: 1.0}
  - {fromNode: acc, fromNodeOutput: out1, toNode: acc, toNodeInput: in1, weight: 1.0}
  - {fromNode: acc, fromNodeOutput: out1, toNode: sum, toNodeInput: in1, weight: 1.0}
