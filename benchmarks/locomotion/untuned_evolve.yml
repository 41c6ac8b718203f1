# From an untuned CPG to a walk (issue 16, item 3; docs/results.md, "From an untuned CPG"):
#
#   bolero evolve --config benchmarks/locomotion/untuned_evolve.yml --seed 0
#
# SABRE's noise-aware search (search: cma_niches) in fixed-structure mode, sep-CMA-ES on
# the 153 declared parameters of graphs/easy4_untuned.yml (what `bolero graph new cpg`
# writes: it stands still), under the `walk` objective (docs/locomotion.md, Objectives: the
# paper's fitness with the distance cap scaled to the episode, a shortfall below 0.3 m/s and
# 10 per rad of heading change), 10 s episodes, for at most 15 minutes of wall time.
# Measured (docs/results.md, "From an untuned CPG"): 5 of 5 seeds walk over 30 s within
# 1.1 to 3.6 minutes; the final best walks over 30 s in 4 of 5.
BehaviorSearch:
  type: sabre_behavior_search
  initial_graph: easy4_untuned.yml
  search: cma_niches
  fixed_structure: true       # parameters only: one niche of population_size samples
  population_size: 20         # about pycma's default for 153 parameters (4 + 3 ln n = 19)
  perturbation:
    sigma_init: 0.05          # of each range: 0.1 rad of amplitude, the untuned kernels' size
Environment:
  type: locomotion_environment
  MaxTime: 10000              # 10 s episodes; the walk is checked over 30 s afterwards
  Fitness: walk
Controller:
  MaxEvaluations: 100000      # the time limit ends the run
Evolve:
  TimeLimit: 15               # minutes
