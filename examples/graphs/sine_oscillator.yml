# yaml-language-server: $schema=../../bagel/graph.schema.json
# A 1 Hz sine with a scalable amplitude, sampled every 10 ms.
#   clock:  t_k = t_(k-1) + 0.01   (self-loop = unit delay, bias = time step)
#   phase:  sin(2 pi * 1.0 * t_k)
#   y:      amplitude * sin(...)   (PRODUCT merge; its bias 1 keeps the product)
nodes:
  - name: amplitude
    type: INPUT
    inputs:
      - {name: in1, type: SUM, bias: 0.0, default: 0.0}
  - name: clock
    type: PIPE
    inputs:
      - {name: in1, type: SUM, bias: 0.01, default: 0.0}
  - name: phase
    type: SIN
  - name: y
    type: OUTPUT
    inputs:
      - {name: in1, type: PRODUCT, bias: 1.0, default: 0.0}
edges:
  - {fromNode: clock, fromNodeOutput: out1, toNode: clock, toNodeInput: in1, weight: 1.0}
  - {fromNode: clock, fromNodeOutput: out1, toNode: phase, toNodeInput: in1, weight: 6.283185307179586}
  - {fromNode: phase, fromNodeOutput: out1, toNode: y, toNodeInput: in1, weight: 1.0}
  - {fromNode: amplitude, fromNodeOutput: out1, toNode: y, toNodeInput: in1, weight: 1.0}
# pybolero extension (c_bagel ignores it): bounds of the tunable parameters.
parameters:
  "clock.out1->phase.in1.weight": {lower: 0.0, upper: 62.83185307179586, description: "angular frequency 2 pi f (rad/s)"}
  "clock.in1.bias": {lower: 0.001, upper: 0.1, description: "time step (s)"}
