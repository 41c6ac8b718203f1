# The paper's Listing 2 ("a minimal configuration file for the locomotion learning example"),
# with pybolero's names. Run it with either runner (docs/evolve.md):
#
#   bolero run examples/locomotion/learning_config.yml       # BOLeRo's Controller loop
#   bolero evolve --config examples/locomotion/learning_config.yml   # results folder, plots
#
# Listing 2's MARS names map to MuJoCo ones (docs/environments.md): the foot spheres
# Sphere.012-015 are the geoms fl_foot, fr_foot, rl_foot, rr_foot, the scored node `root` is the
# torso's free joint, the SMURF robot and plane scene are robots/easy4/easy4.xml and
# robots/easy4/ground.xml.
# BagelGraphFitness (a fitness written as a BAGEL graph) has no counterpart: the environment
# computes the paper's fitness, equations 1 to 3, itself.
BehaviorSearch:
  type: sabre_behavior_search          # the paper's spelling sabre_behaivor_search works too
  ConfigFile: sabre.yml                # the SABRE settings, next to this file
Environment:
  type: locomotion_environment
  EvaluationCountdown: 1000            # ms not scored at the start
  MaxTime: 30000                       # ms per episode (Listing 2: 40000; the text: 30 s)
  FeetNodeNames:
    - name: fl_foot
    - name: fr_foot
    - name: rl_foot
    - name: rr_foot
  ContactSensorID: 1                   # MARS detail, accepted and ignored
  SupportNodeName: root                # MARS detail, accepted and ignored
  RobotScene: easy4/easy4.xml
  GroundScene: easy4/ground.xml
  FootPosZ: null                       # null: feet touch by MuJoCo contact (Listing 2: 0.07 in MARS)
  EvaluationNodeName: root             # the torso's free joint
Controller:
  GenerateFitnessLog: true             # record every episode's feedback
  LogResults: true                     # store the search's results in the output folder
  MaxEvaluations: 6000                 # Listing 2: 1000000
