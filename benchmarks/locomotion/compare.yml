# The locomotion comparison of issue 16 as a `bolero bench` suite (docs/bench.md): the noise-aware
# SABRE search (search: cma_niches, docs/sabre.md) with and without structure search against
# CMA-ES, from the shipped EASY4 trot, on the paper's fitness over the default run's 10 s episodes.
#
#   nice -n 10 bolero bench benchmarks/locomotion/compare.yml --out runs/compare --workers 2
#
# Equal budget: every method scores a candidate on the same 2 perturbed episodes (0.05 rad of
# start-pose noise per joint, common random numbers: every candidate of a generation sees the
# same 2 draws), so 1250 evaluations are 2500 episodes for each method. SABRE's validation
# evaluations of its niche means, and CMA-ES's final evaluation of its mean, count against the
# budget. The best of each cell is re-scored on the held-out draws, which no search sees.
# The budget is `bolero evolve`'s default (1250 evaluations): 5 to 14 minutes per cell on one
# core (5 with the other core idle), about 75 minutes for the 25 cells with --workers 2
# (results: docs/results.md, Locomotion; an earlier run used `budget: 160`). A finished cell is
# kept, so an interrupted run continues where it stopped.
seeds: 5
budget: 1250                  # evaluations of 2 episodes each, as bolero evolve's default
population: 16                # as bolero evolve's default
sigma: 0.002                  # the tuned gait sits in a fitness valley about 1e-3 of each range wide
problems:
  easy4:
    graph: easy4_cpg.yml
    objective: paper
    environment: {MaxTime: 10000, EvaluationCountdown: 1000}
methods:
  sabre:                      # structure and parameters: up to 2 niches of 8 samples each
    kind: sabre
    sabre:
      search: cma_niches
      niches.trial_generations: 5   # as bolero evolve's default: a new structure every 5 generations
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
  sabre_fixed:                # parameters only: one niche of 16 samples (sep-CMA-ES)
    kind: sabre_fixed
    sabre:
      search: cma_niches
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
  cmaes:                      # full CMA-ES; its best is its final mean
    kind: cmaes
    options:
      best: mean
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
  sabre_passive:              # as sabre, but CMA-ES without active (negative) updates, as cmaes
    kind: sabre
    sabre:
      search: cma_niches
      niches.active: false
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
  sabre_fullcov:              # structure and parameters, full-covariance CMA-ES in each niche;
    kind: sabre               # the best niche draws 12 samples, a new structure on trial 4
    sabre:
      search: cma_niches
      niches.diagonal: false
      niches.trial_popsize: 4
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
held_out:                     # never used in selection
  episodes: 5
  aggregate: median
  seed: 1000003
  perturbations: {start_pose_noise: 0.05}
