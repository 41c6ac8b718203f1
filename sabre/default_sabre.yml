# SABRE configuration for evolving the EASY4 CPG controller (the paper's GaussConfig/Sabre.yml).
# Every key is optional; a missing key takes the default listed in docs/sabre.md.
# A wrong key or value is an error naming this file, the line and the key; so is an empty file
# (write {} to take every default).

seed: 0                       # seeds every random choice and every evaluation seed
population_size: 60           # individuals per generation (at most 10000: docs/config.md, Limits)
max_evaluations: 6000         # stop after this many evaluations (null: no limit)
max_generations: null         # stop after this many generations (null: no limit)
target_fitness: null          # stop once the best fitness is at most this (fitness is minimised)
max_stagnant_generations: null  # stop after this many generations without a lower best fitness
initial_graph: easy4_cpg.yml  # next to this file, in the current folder, then the shipped graphs/
fixed_structure: false        # true: mutate parameters only (for comparison with CMA-ES)
initial_population: perturb   # perturb: start graph plus one perturbation; uniform: uniform in bounds
recombination: intermediate   # crossover of matching parameters: intermediate (mean) or discrete
hall_of_fame_size: 10         # best distinct individuals kept
search: ga                    # ga: the genetic search; cma_niches: CMA-ES in structure niches

operators:                    # probability that each operator is applied to one offspring
  perturb: 0.9                # self-adaptive Gaussian perturbation of the parameters
  add_kernel: 0.02            # add a Gaussian kernel to a joint pattern
  remove_kernel: 0.01         # remove a kernel (a joint keeps structure.min_kernels)
  add_edge: 0.01              # add an edge between two unconnected ports
  remove_edge: 0.01           # remove an edge SABRE added
  add_node: 0.01              # split an edge with a new node (type from structure.node_types)
  remove_node: 0.01           # remove a node SABRE added
  change_node_type: 0.01      # change the type of a node SABRE added (same arity)
  change_merge_type: 0.01     # change the merge type of a port of a node SABRE added
  crossover: 0.5              # offspring made by innovation-aligned crossover
  add_sensor: 0.0             # feed an observation into a pattern port (sensors section)
  remove_sensor: 0.0          # remove a sensor gene SABRE added

perturbation:                 # step sizes are fractions of each parameter's range
  indpb: 1.0                  # probability that each parameter is perturbed
  sigma_init: 0.1
  sigma_min: 0.002
  sigma_max: 0.5
  tau_global: null            # null: 1/sqrt(2 n)
  tau_local: null             # null: 1/sqrt(2 sqrt(n))
  unbounded_range: 2.0        # range assumed for a parameter with an infinite bound
  boundary: reflect           # reflect or clip at the bounds

structure:
  node_types: [PIPE, SIN, TANH, FSIGMOID, ABS]
  merge_types: [SUM, PRODUCT, MIN, MAX, MEAN, WEIGHTED_SUM]
  weight_bounds: [-5.0, 5.0]  # weights of edges SABRE adds
  bias_bounds: [-5.0, 5.0]    # biases of nodes SABRE adds
  new_weight_std: 1.0
  protect_initial: true       # removing/retyping operators leave the initial graph's genes alone
  allow_recurrent: true       # add_edge may close cycles (unit delays)
  max_added_nodes: 32
  kernel_amplitude: [-0.1, 0.1]  # a new kernel starts small (rad), so it barely changes the gait
  kernel_width: [0.03, 0.15]     # cycles
  min_kernels: 1
  max_kernels: 6

speciation:
  target_species: 4
  threshold: 0.5
  threshold_step: 0.05
  threshold_min: 0.01
  structure_coefficient: 1.0
  type_coefficient: 0.5
  parameter_coefficient: 0.5
  max_stagnation: 15
  species_elitism: 1

selection:
  elitism: 2                  # per species
  tournament_size: 3
  survival_threshold: 0.2
  min_species_size: 2
  reevaluate_elites: false

evaluation:                   # noise-aware evaluation (docs/evolve.md, Noise-aware evaluation)
  episodes: 1                 # K episodes per evaluation; > 1 or a perturbation: common random numbers
  aggregate: mean             # fitness of the K episodes: mean or median
  perturbations:              # drawn anew for each episode, the same for a whole generation
    start_pose_noise: null    # std of the start joint angles (rad); null: the Environment's
    friction_spread: 0.0      # ground friction times 1 + u, u uniform in [-spread, spread]
    torso_mass_spread: 0.0    # torso mass and inertia likewise

sensors:                      # sensor genes (add_sensor): observation -> gain -> pattern port
  observations: [roll, pitch, yaw, roll_rate, pitch_rate, yaw_rate]  # names as the environment gives them
  targets: ['*.in1']          # ports (node.port, shell patterns) any observation may feed; *.in1: joint offsets
  observation_targets: {}     # per observation, patterns replacing targets, e.g. yaw_rate: ['*_hip_yaw.in1']
  gain_bounds: [-1.0, 1.0]    # the observation edge's weight (target unit per observation unit)
  bias_bounds: [-0.5, 0.5]    # the gain node's bias
  new_gain_std: 0.1           # a new sensor's gain is N(0, this), clipped
  filter: false               # true: a low-pass (self-loop on the gain node, pole in pole_bounds)
  pole_bounds: [0.0, 0.95]
  saturation: false           # true: a TANH stage whose output weight lies in output_bounds
  output_bounds: [-0.5, 0.5]
  max_sensors: 8              # sensor genes per genome

niches:                       # search: cma_niches only (docs/sabre.md, The noise-aware search)
  max_niches: 2               # niches at a time (1 with fixed_structure)
  popsize: null               # samples per niche and generation; null: population_size // max_niches
  trial_generations: 5        # generations before a niche is compared with the best one
  trial_popsize: null         # samples of a niche on trial; the best gets the rest; null: popsize each
  diagonal: true              # separable CMA-ES; false: full covariance
  active: true                # active CMA-ES (negative updates too); false: positive only
  new_parameter_sigma: null    # first step of a parameter a mutation adds (range fraction); null: the parent's

checkpoint:
  path: null                  # e.g. runs/sabre.ckpt; written atomically after every generation
  every: 1
