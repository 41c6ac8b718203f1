# yaml-language-server: $schema=../../bagel/graph.schema.json
# loop_order_a.yml with b -> a listed first: now the search starts at b and a -> b
# is the delay, b runs first, and the output is 0, 1, 2, ... for input 1.
nodes:
  - {name: x, type: INPUT}
  - {name: a, type: PIPE}
  - {name: b, type: PIPE}
  - {name: y, type: OUTPUT}
edges:
  - {fromNode: b, toNode: a, weight: 1}
  - {fromNode: a, toNode: b, weight: 1}
  - {fromNode: x, toNode: a, weight: 1}
  - {fromNode: b, toNode: y, weight: 1}
