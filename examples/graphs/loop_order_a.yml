# yaml-language-server: $schema=../../bagel/graph.schema.json
# A loop a -> b -> a. The depth-first search in edge-list order meets b -> a last,
# so b -> a is the delay: a runs first and the output is 1, 2, 3, ... for input 1
# (as in c_bagel; every edge states its weight, which c_bagel reads as 0 when missing).
# loop_order_b.yml has the same edges in another order, and the delay moves.
nodes:
  - {name: x, type: INPUT}
  - {name: a, type: PIPE}
  - {name: b, type: PIPE}
  - {name: y, type: OUTPUT}
edges:
  - {fromNode: x, toNode: a, weight: 1}
  - {fromNode: a, toNode: b, weight: 1}
  - {fromNode: b, toNode: a, weight: 1}
  - {fromNode: b, toNode: y, weight: 1}
