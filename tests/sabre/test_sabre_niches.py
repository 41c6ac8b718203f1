"""The noise-aware search (``search: cma_niches``) on cheap noisy objectives, no MuJoCo."""

from __future__ import annotations

import pickle
import zlib
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from sabre_helpers import start_pattern, state_summary, two_kernel_task

from bagel import ParameterView
from bolero_core.evaluation import EvaluationResult, Evaluator, InProcessEvaluator
from sabre import Sabre, SabreConfigError, generation_seed, load_config
from sabre.niches import validation_seed

#: Weights of the ellipsoid's axes (condition 100).
WEIGHTS = np.logspace(0, 2, 13)


class NoisyEllipsoid:
    """An ellipsoid on a graph's declared parameters, scaled to [0, 1], plus heavy noise.

    The noise is a function of the seed *and* the parameters (hashed), as the chaotic
    locomotion fitness is: common random numbers do not cancel it, and a lucky sample
    stays lucky on its seed. ``metrics["true"]`` is the noise-free value.
    """

    def __init__(self, noise: float, target: float = 0.3) -> None:
        self.noise = noise
        self.target = target

    def true_fitness(self, graph) -> float:
        view = ParameterView(graph, declared_only=True)
        x = (view.get() - view.lower) / (view.upper - view.lower)
        return float(np.sum(WEIGHTS[: len(x)] * (x - self.target) ** 2))

    def __call__(self, graph, seed: int = 0) -> EvaluationResult:
        true = self.true_fitness(graph)
        x = ParameterView(graph, declared_only=True).get()
        h = zlib.crc32(np.ascontiguousarray(x).tobytes())
        eps = np.random.default_rng([int(seed), h]).standard_normal()
        return EvaluationResult(true + self.noise * eps, {"true": true})


class NoisySignal:
    """The two-kernel signal fit (RMSE, rad) plus noise of the seed and the parameters."""

    def __init__(self, noise: float) -> None:
        self.task = two_kernel_task()
        self.noise = noise

    def __call__(self, graph, seed: int = 0) -> EvaluationResult:
        r = self.task(graph, seed)
        h = zlib.crc32(np.ascontiguousarray(ParameterView(graph).get()).tobytes())
        eps = np.random.default_rng([int(seed), h]).standard_normal()
        return EvaluationResult(r.fitness + self.noise * eps, {"true": r.fitness}, r.failed,
                                r.error)


def settings(search: str, seed: int, **extra) -> dict:
    return {"seed": seed, "population_size": 16, "max_evaluations": 700, "search": search,
            "perturbation": {"sigma_init": 0.1}, **extra}


def test_beats_elitist_selection_on_a_noisy_ellipsoid():
    # 13 parameters, fixed structure; noise std 1 against a start fitness of about 4
    task = NoisyEllipsoid(noise=1.0)
    cma, ga = [], []
    for seed in range(5):
        for search, out in (("cma_niches", cma), ("ga", ga)):
            s = Sabre(settings(search, seed, fixed_structure=True, max_evaluations=500),
                      start_pattern(3))
            best = s.run(InProcessEvaluator(task))
            out.append(task.true_fitness(best.graph))
    start = task.true_fitness(start_pattern(3))
    assert np.median(cma) < 0.5 * np.median(ga), (cma, ga)
    assert sum(c < g for c, g in zip(cma, ga, strict=True)) >= 4, (cma, ga)
    assert max(cma) < start


@pytest.mark.slow
def test_beats_elitist_selection_with_structure_on_a_noisy_signal_fit():
    # one kernel must become two; noise std 0.05 rad against RMSEs of 0.07 to 0.2
    task = NoisySignal(noise=0.05)
    cma, ga = [], []
    for seed in range(4):
        for search, out in (("cma_niches", cma), ("ga", ga)):
            s = Sabre(settings(search, seed, max_evaluations=900), start_pattern(1))
            best = s.run(InProcessEvaluator(task))
            out.append(task.task(best.graph).fitness)
    assert np.median(cma) < np.median(ga), (cma, ga)


def test_the_best_is_the_incumbent_niche_mean_scored_on_validation():
    task = NoisyEllipsoid(noise=1.0)
    seen: list[tuple[int, float, str]] = []

    class Recording(InProcessEvaluator):
        def map(self, candidates, seeds):
            results = super().map(candidates, seeds)
            seen.extend((s, r.fitness, c.to_yaml_string())
                        for c, s, r in zip(candidates, seeds, results, strict=True))
            return results

    s = Sabre(settings("cma_niches", 3, max_generations=8, max_evaluations=None,
                       niches={"trial_generations": 3}), start_pattern(2))
    s.run(Recording(task))
    valid = validation_seed(3)
    # samples share their generation's seed (common random numbers)
    assert {seed for seed, _, _ in seen} <= {valid} | {generation_seed(3, g) for g in range(8)}
    # the best: the last validated mean of the best niche, scored by its last 3 validations
    assert len(s.hall_of_fame) == 1
    best, niche = s.best, s.niches.best_niche(3)
    last = [text for seed, _, text in seen if seed == valid][-len(s.niches.niches):]
    assert best.graph.to_yaml_string() in last
    scores = [niche.validation[g] for g in sorted(niche.validation)[-3:]]
    assert best.fitness.values[0] == pytest.approx(np.mean(scores))
    assert min(f for seed, f, _ in seen if seed != valid) < best.fitness.values[0]


def test_fixed_structure_is_one_niche_and_full_mode_founds_new_structure():
    task = NoisySignal(noise=0.01)
    fixed = Sabre(settings("cma_niches", 1, fixed_structure=True, max_evaluations=300),
                  start_pattern(1))
    fixed.run(InProcessEvaluator(task))
    assert len(fixed.niches.niches) == 1 and fixed.niches.next_key == 1
    assert {g.graph.to_yaml_string().count("SUBGRAPH") for g in fixed.population} == {1}
    full = Sabre(settings("cma_niches", 1, max_evaluations=300,
                          operators={"add_kernel": 1.0}), start_pattern(1))
    full.run(InProcessEvaluator(task))
    assert full.niches.next_key > 2  # new niches were founded and losers dropped
    assert len(full.niches.niches) <= 2
    child = next(n for n in full.niches.niches + [None] if n is None or n.parent is not None)
    if child is not None:  # it inherited the adapted step sizes, not sigma_init
        assert child.sigma0 != pytest.approx(0.1)


def test_trial_niches_draw_few_samples_and_a_winner_is_promoted():
    task = NoisySignal(noise=0.01)
    counts: list[list[int]] = []

    class Counting(InProcessEvaluator):
        def map(self, candidates, seeds):
            counts.append(sorted(n.popsize for n in s.niches.niches))
            return super().map(candidates, seeds)

    s = Sabre(settings("cma_niches", 1, max_evaluations=600, operators={"add_kernel": 1.0},
                       niches={"trial_popsize": 4, "trial_generations": 2}), start_pattern(1))
    s.run(Counting(task))
    # the best niche draws 16 - 4 = 12 samples, a niche on trial 4
    assert counts[0] == [12] and set(map(tuple, counts[1:])) <= {(4, 12), (12,)}
    assert all(sum(c) + len(c) <= 18 for c in counts)
    # a trial niche won at least once: its promoted copy has a parent and 12 samples
    best = s.niches.best_niche(2)
    promoted = [n for n in s.niches.niches if n.popsize == 12 and n.parent is not None]
    assert promoted, [(n.key, n.parent, n.popsize) for n in s.niches.niches]
    assert best.popsize == 12


@pytest.mark.parametrize("fresh", [None, 0.25])
def test_a_new_niche_gives_added_parameters_their_own_step(monkeypatch, fresh):
    from sabre.niches import NicheSearch

    founded = []
    original = NicheSearch._found

    def recording(self, sabre, template, parent, popsize=None):
        niche = original(self, sabre, template, parent, popsize)
        if parent is not None:
            founded.append((parent.template.parameter_names(), parent.sigma(True), niche))
        return niche

    monkeypatch.setattr(NicheSearch, "_found", recording)
    s = Sabre(settings("cma_niches", 1, max_evaluations=200, operators={"add_kernel": 1.0},
                       niches={"trial_generations": 2, "new_parameter_sigma": fresh}),
              start_pattern(1))
    s.run(InProcessEvaluator(NoisySignal(noise=0.01)))
    assert founded
    for parent_names, sigma0, niche in founded:
        names = niche.template.parameter_names()
        steps = dict(zip(names, np.asarray(niche.stds) * sigma0, strict=True))
        added = [n for n in names if n not in parent_names]
        assert added  # add_kernel declares the new kernel's parameters
        for name in added:
            assert steps[name] == pytest.approx(sigma0 if fresh is None else fresh)
        kept = [n for n in names if n in parent_names]
        assert kept and all(steps[n] != pytest.approx(0.25) for n in kept)


class ChunkedThreads(Evaluator):
    """Evaluates pickled copies of the task on threads, in ``workers`` chunks, last first."""

    def __init__(self, task, workers: int) -> None:
        super().__init__(task)
        self.workers = workers

    def map(self, candidates, seeds):
        chunks = np.array_split(np.arange(len(candidates)), self.workers)

        def run(idx):
            task = pickle.loads(pickle.dumps(self.task))
            return [task(candidates[i], seeds[i]) for i in idx]

        with ThreadPoolExecutor(self.workers) as pool:
            done = list(pool.map(run, chunks[::-1]))[::-1]
        return [r for chunk in done for r in chunk]


def test_same_results_for_any_worker_count():
    task = NoisySignal(noise=0.02)
    runs = []
    for workers in (1, 3):
        s = Sabre(settings("cma_niches", 5, max_generations=8, max_evaluations=None,
                           operators={"add_kernel": 0.5}), start_pattern(1))
        s.run(ChunkedThreads(task, workers))
        runs.append(state_summary(s))
    assert runs[0] == runs[1]


class Interrupt(Exception):
    pass


class DiesAt(InProcessEvaluator):
    def __init__(self, task, call: int) -> None:
        super().__init__(task)
        self.calls, self.call = 0, call

    def map(self, candidates, seeds):
        self.calls += 1
        if self.calls == self.call:
            raise Interrupt
        return super().map(candidates, seeds)


def niche_summary(s: Sabre) -> list:
    return [(n.key, n.parent, n.sigma(True), n.tells, sorted(n.validation.items()),
             np.asarray(n.strategy(True).mean).tolist()) for n in s.niches.niches]


def interrupt_and_resume(tmp_path, cfg: dict, call: int) -> tuple[Sabre, Sabre]:
    """The run of ``cfg`` uninterrupted, and the same run killed at evaluation ``call``
    and resumed from its checkpoint; both finished."""
    task = NoisySignal(noise=0.02)
    path = tmp_path / "run.ckpt"
    reference = Sabre(cfg, start_pattern(1))
    reference.run(InProcessEvaluator(task))
    interrupted = Sabre({**cfg, "checkpoint": {"path": str(path)}}, start_pattern(1))
    with pytest.raises(Interrupt):
        interrupted.run(DiesAt(task, call=call))
    resumed = Sabre.from_checkpoint(path)
    assert resumed.generation == call - 1
    resumed.run(InProcessEvaluator(task))
    assert state_summary(resumed) == state_summary(reference)
    assert niche_summary(resumed) == niche_summary(reference)
    return reference, resumed


def test_interrupted_and_resumed_run_is_bit_identical(tmp_path):
    cfg = settings("cma_niches", 2, max_generations=12, max_evaluations=None,
                   operators={"add_kernel": 0.5}, niches={"trial_generations": 3})
    reference, _ = interrupt_and_resume(tmp_path, cfg, call=8)
    assert reference.niches.next_key > 1  # the run founded niches across the resume


def test_active_switch_reaches_pycma_and_survives_a_checkpoint(tmp_path):
    task = NoisyEllipsoid(noise=0.5)
    runs = {}
    for active in (True, False):
        path = tmp_path / f"{active}.ckpt"
        s = Sabre(settings("cma_niches", 0, fixed_structure=True, max_generations=4,
                           max_evaluations=None, niches={"active": active},
                           checkpoint={"path": str(path)}), start_pattern(2))
        s.run(InProcessEvaluator(task))
        (niche,) = s.niches.niches
        assert niche.active is active
        assert bool(niche.strategy(True).opts["CMA_active"]) is active
        (again,) = Sabre.from_checkpoint(path).niches.niches
        assert again.active is active
        runs[active] = niche_summary(s)
    assert runs[True] != runs[False]


def test_trial_popsize_run_resumes_bit_identically(tmp_path):
    cfg = settings("cma_niches", 2, max_generations=14, max_evaluations=None,
                   operators={"add_kernel": 1.0},
                   niches={"trial_generations": 2, "trial_popsize": 4})
    interrupt_and_resume(tmp_path, cfg, call=9)


def test_checkpoint_between_ask_and_tell_resumes_exactly(tmp_path):
    task = NoisySignal(noise=0.02)
    cfg = settings("cma_niches", 4, max_generations=6, max_evaluations=None,
                   operators={"add_kernel": 0.5})
    reference = Sabre(cfg, start_pattern(1))
    reference.run(InProcessEvaluator(task))
    s = Sabre(cfg, start_pattern(1))
    for _ in range(3):
        s.tell(InProcessEvaluator(task).map([g.graph for g in s.ask()], s.pending_seeds()))
    s.ask()
    s.save_checkpoint(tmp_path / "mid.ckpt")
    resumed = Sabre.from_checkpoint(tmp_path / "mid.ckpt")
    resumed.run(InProcessEvaluator(task))
    assert state_summary(resumed) == state_summary(reference)


@pytest.mark.parametrize(("text", "line", "key"), [
    ("search: cma_niche\n", 1, "search"),
    ("population_size: 8\nniches:\n  max_niche: 2\n", 3, "niches.max_niche"),
    ("niches:\n  popsize: 1\n", 2, "niches.popsize"),
    ("search: cma_niches\npopulation_size: 6\nniches:\n  max_niches: 4\n", 4,
     "niches.max_niches"),
    ("niches:\n  diagonal: yes please\n", 2, "niches.diagonal"),
    ("search: cma_niches\npopulation_size: 8\nniches:\n  trial_popsize: 7\n", 4,
     "niches.trial_popsize"),
])
def test_config_errors_name_file_line_and_key(tmp_path, text, line, key):
    path = tmp_path / "sabre.yml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(SabreConfigError) as info:
        load_config(path)
    message = str(info.value)
    assert message.startswith(f"{path}:{line}:"), message
    assert repr(key) in message or key in message
    assert "\n" not in message
