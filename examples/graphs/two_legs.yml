# yaml-language-server: $schema=../../bagel/graph.schema.json
# Two instances of sine_oscillator.yml (each SUBGRAPH node has its own clock):
# the right leg gets the negated amplitude, so the legs move in anti-phase.
# The child's INPUT/OUTPUT node names (amplitude, y) name the SUBGRAPH node's ports;
# c_bagel names them by the child's port names (in1, out1) unless the inputs:/outputs:
# lists below name them, as they do here, so both read the edges alike.
nodes:
  - name: amplitude
    type: INPUT
  - name: left_osc
    type: SUBGRAPH
    subgraph_name: sine_oscillator.yml
    inputs:
      - {name: amplitude, type: SUM, bias: 0.0, default: 0.0}
    outputs:
      - {name: y}
  - name: right_osc
    type: SUBGRAPH
    subgraph_name: sine_oscillator.yml
    inputs:
      - {name: amplitude, type: SUM, bias: 0.0, default: 0.0}
    outputs:
      - {name: y}
  - name: left
    type: OUTPUT
  - name: right
    type: OUTPUT
edges:
  - {fromNode: amplitude, fromNodeOutput: out1, toNode: left_osc, toNodeInput: amplitude, weight: 1.0}
  - {fromNode: amplitude, fromNodeOutput: out1, toNode: right_osc, toNodeInput: amplitude, weight: -1.0}
  - {fromNode: left_osc, fromNodeOutput: y, toNode: left, toNodeInput: in1, weight: 1.0}
  - {fromNode: right_osc, fromNodeOutput: y, toNode: right, toNodeInput: in1, weight: 1.0}
