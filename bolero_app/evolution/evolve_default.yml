# The embedded default of `bolero evolve` (docs/evolve.md): SABRE evolves the shipped EASY4 CPG
# (graphs/easy4_cpg.yml) on the paper's fitness, with a budget for a 2-core laptop.
# Keys under BehaviorSearch other than type/ConfigFile replace those of sabre/default_sabre.yml.
BehaviorSearch:
  type: sabre_behavior_search
  ConfigFile: null            # null: sabre/default_sabre.yml (population 60, 6000 evaluations)
  population_size: 16         # small generations: about 20 s each on 2 cores
  perturbation:
    sigma_init: 0.015         # small steps: the start graph already walks, and a step of 0.1
    indpb: 0.2                #   of every range on all 153 parameters breaks it
  speciation:
    target_species: 2         # with 16 individuals, more species mean mostly elites
  selection:
    elitism: 1
Environment:
  type: locomotion_environment
  MaxTime: 10000              # 10 s episodes (the paper: 30 s), 3 times the evaluations
  EvaluationCountdown: 1000
Controller:
  MaxEvaluations: 1000
Evolve:
  TimeLimit: 5                # minutes; the run stops before a generation that would not fit
  KeepCheckpoints: 3
