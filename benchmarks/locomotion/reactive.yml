# Issue 17, item 4, as a `bolero bench` suite (docs/bench.md): SABRE with sensor genes (search:
# cma_niches; a new niche is the best niche's mean with one more sensor gene, docs/sabre.md
# "Sensor genes") against CMA-ES on the fixed open-loop default graph (easy4_cpg.yml) and against
# fixed-structure SABRE (sep-CMA-ES on the same parameters), under the `straight` objective
# (docs/locomotion.md, Objectives: the paper's fitness + 10 |heading| + 10 |lateral deviation|),
# 30 s episodes, on flat ground with lateral pushes and on rough ground.
#
#   nice -n 10 bolero bench benchmarks/locomotion/reactive.yml --out runs/reactive --workers 2
#
# Equal budget: every method scores a candidate on the same 2 perturbed episodes (0.05 rad of
# start-pose noise per joint; the episode's seed also draws its push times and sides), with common
# random numbers; SABRE's validations and CMA-ES's final mean count against the budget. Each
# cell's best is re-scored on 5 held-out draws no search sees. 30 cells of 160 evaluations
# (320 episodes of 30 s), 1.5 to 3.5 minutes each: about 45 minutes on 2 idle cores
# (docs/results.md, "Reactive controllers", has the table and what it took).
seeds: 5
budget: 160                   # evaluations of 2 episodes each
population: 16
sigma: 0.002                  # the tuned trot sits in a narrow fitness valley (compare.yml)
problems:
  flat_push:                  # flat ground, 5 pushes of 1.5 N s in 30 s (easy4_cpg survives 1.25)
    graph: easy4_cpg.yml
    objective: straight
    environment: {MaxTime: 30000, PushImpulse: 1.5}
  rough:                      # the seeded 2 cm heightfield, no pushes
    graph: easy4_cpg.yml
    objective: straight
    environment: {MaxTime: 30000, Terrain: rough, TerrainHeight: 0.02}
methods:
  sabre_sensors:              # parameters and sensor genes: up to 2 niches, a new one every 3
    kind: sabre               # generations with one more sensor gene (no other structure)
    sabre:
      search: cma_niches
      niches.trial_generations: 3
      niches.new_parameter_sigma: 0.2   # a new gain starts with a step of 0.4 (its range is 2)
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
      operators: {perturb: 0.9, crossover: 0.0, add_kernel: 0.0, remove_kernel: 0.0,
                  add_edge: 0.0, remove_edge: 0.0, add_node: 0.0, remove_node: 0.0,
                  change_node_type: 0.0, change_merge_type: 0.0, add_sensor: 1.0,
                  remove_sensor: 0.0}
      sensors:
        observations: [yaw, yaw_rate, roll, roll_rate]
        observation_targets:  # heading into the hip-yaw offsets, roll into the hip-roll offsets
          yaw: ['*_hip_yaw.in1']
          yaw_rate: ['*_hip_yaw.in1']
          roll: ['*_hip_roll.in1']
          roll_rate: ['*_hip_roll.in1']
        gain_bounds: [-1.0, 1.0]    # rad of offset per rad (rad/s) of the observation
        bias_bounds: [-0.2, 0.2]
        new_gain_std: 0.3           # graphs/easy4_reactive.yml uses gains of 0.8
        filter: false
        max_sensors: 8
  sabre_fixed:                # parameters only, open loop: one niche of 16 samples (sep-CMA-ES)
    kind: sabre_fixed
    sabre:
      search: cma_niches
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
  cmaes:                      # full CMA-ES on the open-loop graph; its best is its final mean
    kind: cmaes
    options:
      best: mean
      evaluation: {episodes: 2, aggregate: mean, perturbations: {start_pose_noise: 0.05}}
held_out:                     # never used in selection
  episodes: 5
  aggregate: median
  seed: 1000003
  perturbations: {start_pose_noise: 0.05}
