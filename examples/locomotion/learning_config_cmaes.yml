# The same run as learning_config.yml with CMA-ES instead of SABRE: the structure of the shipped
# EASY4 CPG (graphs/easy4_cpg.yml) stays fixed and CMA-ES tunes its 153 declared parameters
# (frequency, leg offsets and duties, joint offsets, kernel amplitudes, centres and widths).
#
#   bolero run examples/locomotion/learning_config_cmaes.yml
BehaviorSearch:
  type: black_box_search
  behavior:
    type: open_loop_graph_behavior   # = graph_behavior with ignore_inputs: true, clip: true
    graph: easy4_cpg.yml               # next to this file, as given, or a shipped graph
  optimizer:
    type: cmaes_optimizer
    variance: 0.0004                   # step size 0.02 (rad, cycles, Hz) around the start graph
Environment:
  type: locomotion_environment
  EvaluationCountdown: 1000
  MaxTime: 30000
  FeetNodeNames:
    - name: fl_foot
    - name: fr_foot
    - name: rl_foot
    - name: rr_foot
  RobotScene: easy4/easy4.xml
  GroundScene: easy4/ground.xml
  FootPosZ: null
  EvaluationNodeName: root
Controller:
  GenerateFitnessLog: true
  LogResults: true
  MaxEvaluations: 6000
