# A learning configuration for `bolero run` (see docs/config.md):
#   bolero run examples/optimizers_learning.yml --out /tmp/rosenbrock-run
Environment:
  type: objective_function      # a BBOB benchmark function as an environment
  name: Rosenbrock
  n_params: 2
  random_state: 0
BehaviorSearch:
  type: just_optimizer          # the behaviour's outputs are the optimizer's parameters
  optimizer:
    type: cmaes_optimizer
    variance: 1.0
    active: true
    random_state: 0
Controller:
  MaxEvaluations: 500           # the paper's Listing 2 name for n_episodes
  n_episodes_before_test: 100   # regret of the best behaviour every 100 episodes
