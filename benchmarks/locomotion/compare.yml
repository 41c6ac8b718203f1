# The locomotion comparison as a `bolero bench` suite (docs/bench.md): the defaults of
# run_locomotion.py (3 seeds x 2000 evaluations, population 20, sigma 0.002, 30 s episodes,
# the shipped EASY4 trot), plus the held-out re-scoring the issue asks for.
#
#   nice -n 10 bolero bench benchmarks/locomotion/compare.yml --out runs/compare
#
# About 6 to 9 minutes per cell on a quiet 2-core machine (9 cells); a finished cell is
# kept, so an interrupted run continues where it stopped.
seeds: 3
budget: 2000
population: 20
sigma: 0.002                  # the tuned gait sits in a fitness valley about 1e-3 of each range wide
problems:
  easy4:
    graph: easy4_cpg.yml
    objective: paper
    environment: {MaxTime: 30000}
methods:
  sabre: {kind: sabre}
  sabre_fixed: {kind: sabre_fixed}
  cmaes: {kind: cmaes}
held_out:                     # never used in selection
  episodes: 5
  aggregate: median
  seed: 1000003
  perturbations: {start_pose_noise: 0.05}
