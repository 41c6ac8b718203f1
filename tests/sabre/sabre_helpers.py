"""Small graphs and tasks shared by the SABRE tests."""

from __future__ import annotations

import numpy as np

from bagel import Graph, InputPort, ParameterSpec
from bolero_core.environment import Environment
from sabre.tasks import SignalFitTask, pattern_graph, target_pattern

#: A two-kernel joint trajectory that one kernel cannot follow.
TWO_KERNELS = [(0.5, 0.3, 0.08, 0.12), (-0.3, 0.75, 0.1, 0.05)]
TWO_KERNEL_OFFSET = 0.1
#: Start points: kernels spread over the cycle, as the CPG generator does.
START_KERNELS = [(0.2, 0.25, 0.1, 0.1), (0.2, 0.75, 0.1, 0.1)]


def phase_grid(n: int = 50) -> np.ndarray:
    """One cycle of phase samples, shape (n,)."""
    return np.arange(n) / n


def two_kernel_task() -> SignalFitTask:
    """Fit the two-kernel target over one cycle (fitness: RMSE in rad)."""
    phase = phase_grid()
    return SignalFitTask(target_pattern(phase, TWO_KERNELS, TWO_KERNEL_OFFSET), phase)


def start_pattern(n_kernels: int) -> Graph:
    """A pattern graph with ``n_kernels`` kernels at the start values."""
    return pattern_graph(START_KERNELS[:n_kernels], 0.0)


def small_network() -> Graph:
    """Two inputs, three function nodes (one with a self-loop), one output, no sub-graphs.

    The bias of ``mix.in1`` is declared (bounded), the rest is not.
    """
    g = Graph(source="<small network>")
    x = g.add_node("INPUT", "x")
    y = g.add_node("INPUT", "y")
    s = g.add_node("SIN", "s")
    m = g.add_node("PIPE", "mix", inputs=[InputPort("in1", "SUM", bias=0.5)])
    acc = g.add_node("TANH", "acc")
    out = g.add_node("OUTPUT", "out")
    g.add_edge(x.id, 0, s.id, 0, 2.0)
    g.add_edge(s.id, 0, m.id, 0, 1.0)
    g.add_edge(y.id, 0, m.id, 0, -1.0)
    g.add_edge(m.id, 0, acc.id, 0, 0.5)
    g.add_edge(acc.id, 0, acc.id, 0, 0.9)
    g.add_edge(acc.id, 0, out.id, 0, 1.0)
    g.parameters["mix.in1.bias"] = ParameterSpec(-1.0, 1.0)
    g.validate()
    return g


class SignalEnvironment(Environment):
    """A bolero_core environment for the signal-fitting task (no physics).

    Observation: the phase (one value); action: the joint angle (one value);
    feedback: minus the RMSE against the two-kernel target over one cycle.
    """

    def __init__(self, n_steps: int = 50) -> None:
        self.n_steps = n_steps
        self.phase = phase_grid(n_steps)
        self.target = target_pattern(self.phase, TWO_KERNELS, TWO_KERNEL_OFFSET)

    def init(self) -> None:
        self.t = 0
        self.actions = np.zeros(self.n_steps)

    def reset(self) -> None:
        self.t = 0

    def get_num_inputs(self) -> int:
        return 1

    def get_num_outputs(self) -> int:
        return 1

    def get_outputs(self, values: np.ndarray) -> None:
        values[0] = self.phase[min(self.t, self.n_steps - 1)]

    def set_inputs(self, values: np.ndarray) -> None:
        self.actions[self.t] = values[0]

    def step_action(self) -> None:
        self.t += 1

    def is_evaluation_done(self) -> bool:
        return self.t >= self.n_steps

    def get_feedback(self) -> np.ndarray:
        return np.array([-np.sqrt(np.mean((self.actions - self.target) ** 2))])

    def is_behavior_learning_done(self) -> bool:
        return False


def quick_settings(**extra) -> dict:
    """A short run (12 individuals, 6 generations) with busy structural operators."""
    return {"seed": 7, "population_size": 12, "max_generations": 6,
            "operators": {"add_edge": 0.2, "add_node": 0.2, "add_kernel": 0.2}, **extra}


def state_summary(sabre) -> tuple:
    """Everything observable of a run, for bit-identity comparisons."""
    return (
        [g.graph.to_yaml_string() for g in sabre.population],
        [g.fitness.values for g in sabre.population],
        [g.uid for g in sabre.population],
        [dict(g.sigma) for g in sabre.population],
        [(s.key, [m.uid for m in s.members], s.best_fitness, s.last_improved)
         for s in sabre.species],
        sabre.threshold, sabre.evaluations, sabre.generation,
        repr(sabre.rng.bit_generator.state),
        [dict(r) for r in sabre.logbook],
        [(h.uid, h.fitness.values) for h in sabre.hall_of_fame],
        sabre.registry.next_id,
    )
