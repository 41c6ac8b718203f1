"""Benchmark SABRE against DEAP, neat-python and CMA-ES, in one run.

1. GA overhead per generation (population 100, trivial fitness): SABRE on a BAGEL
   graph genome (structure and fixed-structure mode) against DEAP's
   ``eaMuPlusLambda`` on a list of floats and neat-python's ``Population.run``.
2. The signal-fitting task (a two-kernel joint trajectory, RMSE in rad over one
   gait cycle): evaluations until the best RMSE reaches the target, for SABRE,
   fixed-structure SABRE, CMA-ES on the fixed graph's parameter vector, and
   neat-python (a network from (sin, cos) of the phase to the angle).

Run ``python benchmarks/bench_sabre.py`` (``--seeds 1 --budget 1500`` for a quick
look). neat-python is in the ``bench`` extra (``pip install neat-python``); without it
its rows are skipped.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from bolero_core.evaluation import EvaluationResult, InProcessEvaluator
from sabre import Sabre
from sabre.tasks import SignalFitTask, pattern_graph, target_pattern

TARGET_KERNELS = [(0.5, 0.3, 0.08, 0.12), (-0.3, 0.75, 0.1, 0.05)]
TARGET_OFFSET = 0.1
START_KERNELS = [(0.2, 0.25, 0.1, 0.1), (0.2, 0.75, 0.1, 0.1)]
PHASE = np.arange(50) / 50
TARGET = target_pattern(PHASE, TARGET_KERNELS, TARGET_OFFSET)


def trivial(candidate, seed: int) -> EvaluationResult:
    """Constant-time fitness, so only the GA's own work is timed."""
    return EvaluationResult((seed % 9973) / 9973.0)


# --- 1. overhead --------------------------------------------------------------------------

def overhead_sabre(n_gen: int, fixed: bool) -> float:
    sabre = Sabre({"population_size": 100, "max_generations": n_gen, "max_evaluations": None,
                   "fixed_structure": fixed}, pattern_graph(START_KERNELS, 0.0))
    t = time.perf_counter()
    sabre.run(InProcessEvaluator(trivial))
    return (time.perf_counter() - t) / n_gen


def overhead_deap(n_gen: int) -> float:
    from deap import algorithms, base, tools

    class Fitness(base.Fitness):  # a local class instead of DEAP's global creator
        weights = (-1.0,)

    class Individual(list):
        def __init__(self, values):
            super().__init__(values)
            self.fitness = Fitness()

    random.seed(0)  # DEAP's operators draw from the global random module
    tb = base.Toolbox()
    tb.register("evaluate", lambda ind: (random.random(),))
    tb.register("mate", tools.cxBlend, alpha=0.5)
    tb.register("mutate", tools.mutGaussian, mu=0.0, sigma=0.1, indpb=1.0)
    tb.register("select", tools.selTournament, tournsize=3)
    pop = [Individual([random.random() for _ in range(9)]) for _ in range(100)]
    t = time.perf_counter()
    algorithms.eaMuPlusLambda(pop, tb, mu=100, lambda_=100, cxpb=0.5, mutpb=0.5, ngen=n_gen,
                              stats=None, halloffame=tools.HallOfFame(10), verbose=False)
    return (time.perf_counter() - t) / n_gen


NEAT_CONFIG = """\
[NEAT]
fitness_criterion = max
fitness_threshold = 1e9
no_fitness_termination = True
pop_size = {pop}
reset_on_extinction = False
seed = {seed}

[DefaultGenome]
activation_default = sigmoid
activation_mutate_rate = 0.1
activation_options = sigmoid gauss sin tanh identity
aggregation_default = sum
aggregation_mutate_rate = 0.0
aggregation_options = sum
bias_init_mean = 0.0
bias_init_stdev = 1.0
bias_init_type = gaussian
bias_max_value = 30.0
bias_min_value = -30.0
bias_mutate_power = 0.5
bias_mutate_rate = 0.7
bias_replace_rate = 0.1
compatibility_disjoint_coefficient = 1.0
compatibility_weight_coefficient = 0.5
conn_add_prob = 0.5
conn_delete_prob = 0.5
enabled_default = True
enabled_mutate_rate = 0.01
enabled_rate_to_true_add = 0.0
enabled_rate_to_false_add = 0.0
feed_forward = True
initial_connection = full
node_add_prob = 0.2
node_delete_prob = 0.2
num_hidden = 0
num_inputs = 2
num_outputs = 1
response_init_mean = 1.0
response_init_stdev = 0.0
response_init_type = gaussian
response_max_value = 30.0
response_min_value = -30.0
response_mutate_power = 0.0
response_mutate_rate = 0.0
response_replace_rate = 0.0
weight_init_mean = 0.0
weight_init_stdev = 1.0
weight_init_type = gaussian
weight_max_value = 30
weight_min_value = -30
weight_mutate_power = 0.5
weight_mutate_rate = 0.8
weight_replace_rate = 0.1
single_structural_mutation = false
structural_mutation_surer = default

[DefaultSpeciesSet]
compatibility_threshold = 3.0

[DefaultStagnation]
species_fitness_func = max
max_stagnation = 20
species_elitism = 2

[DefaultReproduction]
elitism = 2
survival_threshold = 0.2
min_species_size = 2
"""


def neat_population(pop: int, seed: int):
    import neat

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "neat.cfg"
        path.write_text(NEAT_CONFIG.format(pop=pop, seed=seed))
        config = neat.Config(neat.DefaultGenome, neat.DefaultReproduction,
                             neat.DefaultSpeciesSet, neat.DefaultStagnation, str(path))
    random.seed(seed)
    return neat, config, neat.Population(config)


def overhead_neat(n_gen: int) -> float:
    _, _, population = neat_population(100, 0)

    def fitness(genomes, config):
        for _, g in genomes:
            g.fitness = random.random()

    t = time.perf_counter()
    population.run(fitness, n_gen)
    return (time.perf_counter() - t) / n_gen


# --- 2. signal fitting --------------------------------------------------------------------

class Counter:
    """Counts evaluations and remembers when the target was first reached."""

    def __init__(self, target: float) -> None:
        self.target, self.n, self.hit, self.best = target, 0, None, np.inf

    def record(self, rmse: float) -> None:
        self.n += 1
        self.best = min(self.best, rmse)
        if self.hit is None and rmse <= self.target:
            self.hit = self.n


def fit_sabre(seed: int, n_kernels: int, fixed: bool, target: float, budget: int) -> Counter:
    task = SignalFitTask(TARGET, PHASE)
    counter = Counter(target)
    sabre = Sabre({"seed": seed, "population_size": 40, "max_evaluations": budget,
                   "target_fitness": target, "fixed_structure": fixed},
                  pattern_graph(START_KERNELS[:n_kernels], 0.0))
    sabre.run(InProcessEvaluator(task))
    counter.n, counter.hit = sabre.evaluations, sabre.evaluations_to_target
    counter.best = sabre.best.fitness.values[0]
    return counter


def fit_cmaes(seed: int, target: float, budget: int) -> Counter:
    import cma

    from bagel import ParameterView

    task = SignalFitTask(TARGET, PHASE)
    graph = pattern_graph(START_KERNELS, 0.0)
    view = ParameterView(graph, declared_only=True)
    lower, upper = view.lower, view.upper
    counter = Counter(target)

    def f(u: np.ndarray) -> float:  # search in [0, 1]^n, the bounds scaled away
        view.set(lower + np.clip(u, 0.0, 1.0) * (upper - lower))
        rmse = task(graph).fitness
        counter.record(rmse)
        return rmse

    es = cma.CMAEvolutionStrategy((view.get() - lower) / (upper - lower), 0.2,
                                  {"bounds": [0, 1], "seed": seed + 1, "verbose": -9,
                                   "maxfevals": budget, "ftarget": target})
    while not es.stop():
        xs = es.ask()
        es.tell(xs, [f(x) for x in xs])
    return counter


def fit_neat(seed: int, target: float, budget: int) -> Counter:
    neat, config, population = neat_population(40, seed)
    features = np.stack([np.sin(2 * np.pi * PHASE), np.cos(2 * np.pi * PHASE)], axis=1)
    counter = Counter(target)

    def fitness(genomes, cfg):
        for _, g in genomes:
            net = neat.nn.FeedForwardNetwork.create(g, cfg)
            y = np.array([net.activate(x)[0] for x in features])
            rmse = float(np.sqrt(np.mean((y - TARGET) ** 2)))
            counter.record(rmse)
            g.fitness = -rmse

    population.run(fitness, max(1, budget // 40))
    return counter


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3, help="runs per method (task 2)")
    parser.add_argument("--budget", type=int, default=4000, help="evaluations per run")
    parser.add_argument("--target", type=float, default=0.02, help="RMSE target (rad)")
    parser.add_argument("--generations", type=int, default=10, help="generations timed (1.)")
    args = parser.parse_args(argv)
    try:
        import neat  # noqa: F401
        have_neat = True
    except ImportError:
        have_neat = False
        print("neat-python is missing (pip install neat-python): its rows are skipped",
              file=sys.stderr)

    print(f"1. GA overhead per generation, population 100, trivial fitness "
          f"({args.generations} generations)\n")
    rows = [("DEAP eaMuPlusLambda (9 floats, baseline)", overhead_deap(args.generations)),
            ("SABRE, graph genome (2 kernels)", overhead_sabre(args.generations, False)),
            ("SABRE fixed structure", overhead_sabre(args.generations, True))]
    if have_neat:
        rows.append(("neat-python Population.run (2-1 net)", overhead_neat(args.generations)))
    base = rows[0][1]
    print(f"| {'algorithm':<42} | ms/generation | x DEAP |")
    print(f"|{'-' * 44}|---------------|--------|")
    for name, sec in rows:
        print(f"| {name:<42} | {1e3 * sec:13.1f} | {sec / base:6.1f} |")

    print(f"\n2. Signal fitting (two-kernel joint trajectory), evaluations until RMSE <= "
          f"{args.target} rad, budget {args.budget}, {args.seeds} seeds\n")
    methods = [
        ("CMA-ES on the 2-kernel parameters", "2 kernels",
         lambda s: fit_cmaes(s, args.target, args.budget)),
        ("SABRE", "2 kernels", lambda s: fit_sabre(s, 2, False, args.target, args.budget)),
        ("SABRE fixed structure", "2 kernels",
         lambda s: fit_sabre(s, 2, True, args.target, args.budget)),
        ("SABRE", "1 kernel", lambda s: fit_sabre(s, 1, False, args.target, args.budget)),
        ("SABRE fixed structure", "1 kernel",
         lambda s: fit_sabre(s, 1, True, args.target, args.budget)),
    ]
    if have_neat:
        methods.append(("neat-python", "(sin, cos) -> q",
                        lambda s: fit_neat(s, args.target, args.budget)))
    results = []
    for name, start, run in methods:
        t = time.perf_counter()
        counters = [run(seed) for seed in range(args.seeds)]
        results.append((name, start, counters, (time.perf_counter() - t) / args.seeds))
    hits_base = [c.hit for c in results[0][2] if c.hit is not None]
    base_evals = statistics.median(hits_base) if hits_base else None
    print(f"| {'method':<34} | {'start':<15} | reached | median evals | x CMA-ES "
          f"| median best RMSE | s/run |")
    print(f"|{'-' * 36}|{'-' * 17}|---------|--------------|----------|------------------|"
          f"-------|")
    for name, start, counters, sec in results:
        hits = [c.hit for c in counters if c.hit is not None]
        med = statistics.median(hits) if hits else None
        ratio = f"{med / base_evals:8.2f}" if med is not None and base_evals else "       -"
        med_text = f"{med:12.0f}" if med is not None else "           -"
        best = statistics.median(c.best for c in counters)
        print(f"| {name:<34} | {start:<15} | {len(hits)}/{len(counters):<5} | {med_text} "
              f"| {ratio} | {best:16.4f} | {sec:5.1f} |")
    print("\nevals: evaluations until the first individual at or below the target (runs that "
          "reached it); best RMSE: at the end of the budget or at the target.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
