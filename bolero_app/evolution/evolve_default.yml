# The embedded default of `bolero evolve` (docs/evolve.md): SABRE evolves the shipped EASY4 CPG
# (graphs/easy4_cpg.yml) on the paper's fitness, with a budget for a 2-core laptop.
# Keys under BehaviorSearch other than type/ConfigFile replace those of sabre/default_sabre.yml.
BehaviorSearch:
  type: sabre_behavior_search
  ConfigFile: null            # null: sabre/default_sabre.yml (population 60, 6000 evaluations)
  search: cma_niches          # sep-CMA-ES inside structure niches (docs/sabre.md): handles the noise
  population_size: 16         # samples per generation: 2 niches of 8
  perturbation:
    sigma_init: 0.002         # of each range: the tuned gait sits in a valley about 1e-3 wide
  structure:
    kernel_amplitude: [-0.004, 0.004]  # a new kernel (rad) as small as the parameter steps
    new_weight_std: 0.02               # a new edge's weight, likewise
  evaluation:                 # each candidate on the same 2 perturbed episodes (common random numbers)
    episodes: 2
    aggregate: mean
    perturbations: {start_pose_noise: 0.05}   # rad per joint
Environment:
  type: locomotion_environment
  MaxTime: 10000              # 10 s episodes (the paper: 30 s), 3 times the evaluations
  EvaluationCountdown: 1000
Controller:
  MaxEvaluations: 1250        # evaluations of 2 episodes: an idle 2-core machine's 5 minutes
Evolve:
  TimeLimit: 5                # minutes; the run stops before a generation that would not fit
  KeepCheckpoints: 3
