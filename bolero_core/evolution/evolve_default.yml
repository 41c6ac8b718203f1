# The embedded default of `bolero evolve` (docs/evolve.md): SABRE evolves the shipped EASY4 CPG
# (graphs/easy4_cpg.yml) on the paper's fitness, with a budget for a 2-core laptop.
# Keys under BehaviorSearch other than type/ConfigFile replace those of sabre/default_sabre.yml.
BehaviorSearch:
  type: sabre_behavior_search
  ConfigFile: null            # null: sabre/default_sabre.yml
  population_size: 16
  perturbation:
    sigma_init: 0.015         # small steps: the start graph already walks
    indpb: 0.2                # perturb about a fifth of the parameters per child
Environment:
  type: locomotion_environment
  MaxTime: 10000              # 10 s episodes (the paper: 30 s); see docs/evolve.md
  EvaluationCountdown: 1000
Controller:
  MaxEvaluations: 400
Evolve:
  TimeLimit: 5                # minutes
  KeepCheckpoints: 3
