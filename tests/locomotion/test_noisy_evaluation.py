"""Noise-aware evaluation: K perturbed episodes, common random numbers, per-episode terms."""

from __future__ import annotations

import csv
import pickle

import numpy as np
import pytest

import bagel
import locomotion_env as le
from bolero_core.evaluation import EvaluationResult, InProcessEvaluator
from locomotion_env.noisy_evaluation import (
    EpisodeNoise,
    MultiEpisodeTask,
    aggregate_results,
    episode_draws,
    evaluation_task,
)
from locomotion_env.robustness import Perturbation, PerturbedTask
from sabre import Sabre, evaluation_seed, generation_seed
from sabre.tasks import pattern_graph


@pytest.fixture(scope="module")
def gait():
    from bolero_data import graphs_dir

    return bagel.load_graph(str(graphs_dir() / "easy4_cpg.yml"))


@pytest.fixture(scope="module")
def two_s():
    return le.EnvConfig.from_mapping({"MaxTime": 1500, "EvaluationCountdown": 500})


def test_draws_are_a_function_of_the_seed_only():
    noise = EpisodeNoise(0.05, friction_spread=0.2, torso_mass_spread=0.1)
    a = episode_draws(11, 4, noise)
    assert a == episode_draws(11, 4, noise)
    assert a != episode_draws(12, 4, noise)
    assert len({d.seed for d in a}) == 4
    assert all(0.8 <= d.friction_scale <= 1.2 and 0.9 <= d.torso_mass_scale <= 1.1 for d in a)
    # one unperturbed episode keeps the evaluation's own seed: today's numbers
    assert episode_draws(11, 1) == [le.noisy_evaluation.EpisodeDraw(11)]


def test_bad_noise_settings_are_refused():
    with pytest.raises(le.LocomotionError, match="friction_spread"):
        EpisodeNoise(friction_spread=1.5)
    with pytest.raises(le.LocomotionError, match="unknown perturbation key 'jitter'"):
        EpisodeNoise.from_mapping({"jitter": 1})
    with pytest.raises(le.LocomotionError, match="aggregate"):
        MultiEpisodeTask(episodes=2, aggregate="max")


def test_one_unperturbed_episode_is_the_plain_task(gait, two_s):
    assert type(evaluation_task(two_s)) is le.LocomotionTask
    plain = le.LocomotionTask(two_s, nthread=0).evaluate_batch([gait], [5])[0]
    one = MultiEpisodeTask(two_s, episodes=1, nthread=0).evaluate_batch([gait], [5])[0]
    assert one.fitness == plain.fitness and one.metrics == plain.metrics


def test_k_episodes_are_the_drawn_single_episodes_and_their_mean(gait, two_s):
    task = MultiEpisodeTask(two_s, episodes=3, noise={"start_pose_noise": 0.05}, nthread=0)
    result = task.evaluate_batch([gait], [99])[0]
    noisy = two_s.replace(StartPoseNoise=0.05)
    singles = [le.evaluate(gait, noisy, seed=d.seed)[0] for d in episode_draws(99, 3)]
    assert len(set(singles)) == 3  # the start poses differ
    assert [result.metrics[f"ep{k}_fitness"] for k in range(3)] == singles
    assert result.fitness == pytest.approx(np.mean(singles), rel=1e-12)
    for term in ("p_x", "theta", "f_s", "mean_speed"):
        eps = [result.metrics[f"ep{k}_{term}"] for k in range(3)]
        assert result.metrics[term] == pytest.approx(np.mean(eps), rel=1e-12)
    median = MultiEpisodeTask(two_s, 3, "median", {"start_pose_noise": 0.05}, nthread=0)
    assert median.evaluate_batch([gait], [99])[0].fitness == np.median(singles)


def test_friction_and_mass_draws_use_the_perturbed_robot(gait, two_s):
    noise = EpisodeNoise(friction_spread=0.2, torso_mass_spread=0.1)
    task = MultiEpisodeTask(two_s, episodes=2, noise=noise, nthread=0)
    result = task.evaluate_batch([gait], [3])[0]
    for k, d in enumerate(episode_draws(3, 2, noise)):
        one = PerturbedTask(Perturbation("x", friction=0.8 * d.friction_scale,
                                         torso_mass_scale=d.torso_mass_scale), two_s, nthread=0)
        assert result.metrics[f"ep{k}_fitness"] == one.evaluate_batch([gait], [d.seed])[0].fitness


def test_results_do_not_depend_on_how_a_batch_is_split(gait, two_s):
    # a worker pool splits a batch into chunks: each chunk must give the same numbers
    task = MultiEpisodeTask(two_s, 2, "mean", {"start_pose_noise": 0.05}, nthread=2)
    seed = generation_seed(1, 4)
    shifted = gait.copy()
    params = bagel_params(gait)
    params[0] += 1e-3  # another individual, still within its bounds
    bagel.ParameterView(shifted).set(params)
    whole = task.evaluate_batch([gait, shifted, gait], [seed] * 3)
    alone = [task.evaluate_batch([c], [seed], serial=True)[0] for c in (gait, shifted, gait)]
    assert all(same(a, b) for a, b in zip(whole, alone, strict=True))
    assert not whole[0].failed and not whole[1].failed
    assert same(whole[0], whole[2])  # the same draws for every individual
    assert whole[0].fitness != whole[1].fitness
    assert same(pickle.loads(pickle.dumps(task)).evaluate_batch([gait], [seed])[0], whole[0])
    params = np.stack([bagel_params(gait), bagel_params(shifted)])
    by_rows = task.evaluate_parameters(gait, params, [seed, seed])
    assert [r.fitness for r in by_rows] == [r.fitness for r in whole[:2]]
    task.close()


def same(a: EvaluationResult, b: EvaluationResult) -> bool:
    """Bit-identical results (NaN terms equal)."""
    return (a.fitness == b.fitness and list(a.metrics) == list(b.metrics)
            and np.array_equal(list(a.metrics.values()), list(b.metrics.values()),
                               equal_nan=True))


def bagel_params(graph) -> np.ndarray:
    return bagel.ParameterView(graph).get()


def test_aggregate_marks_a_failed_or_collided_episode():
    ok = EvaluationResult(2.0, {"fitness": 2.0, "collided": 0.0, "failed": 0.0})
    bad = EvaluationResult(10.0, {"fitness": 10.0, "collided": 1.0, "failed": 1.0}, True, "boom")
    r = aggregate_results([ok, bad, ok], "median")
    assert r.fitness == 2.0 and r.failed and r.error == "boom"
    assert r.metrics["collided"] == 1.0 and r.metrics["ep1_fitness"] == 10.0
    assert aggregate_results([ok, bad], "mean").fitness == 6.0


def noisy_task(candidate, seed):
    return EvaluationResult(float(np.random.default_rng(seed).random()))


class SeedLog(InProcessEvaluator):
    """Records the seeds of every batch (one batch a generation)."""

    def __init__(self):
        super().__init__(noisy_task)
        self.batches: list[list[int]] = []

    def map(self, candidates, seeds):
        self.batches.append([int(s) for s in seeds])
        return super().map(candidates, seeds)


@pytest.mark.parametrize("noisy", [False, True])
def test_sabre_gives_a_generation_common_random_numbers(noisy):
    evaluation = {"episodes": 4} if noisy else {}
    sabre = Sabre({"seed": 5, "population_size": 6, "max_generations": 3,
                   "evaluation": evaluation}, pattern_graph([(0.2, 0.3, 0.1, 0.1)]))
    log = SeedLog()
    sabre.run(log)
    gens = log.batches
    assert len(gens) == 3
    if noisy:
        assert [set(g) for g in gens] == [{generation_seed(5, i)} for i in range(3)]
        assert len({g[0] for g in gens}) == 3  # new draws each generation
    else:
        assert gens[0] == [evaluation_seed(5, 0, i) for i in range(6)]


@pytest.mark.slow
def test_evolve_writes_per_episode_columns(tmp_path, cli):
    config = tmp_path / "noisy.yml"
    config.write_text(
        "BehaviorSearch:\n  type: sabre_behavior_search\n  population_size: 3\n"
        "  evaluation: {episodes: 2, aggregate: median, perturbations: {start_pose_noise: 0.03}}\n"
        "Environment:\n  type: locomotion_environment\n  MaxTime: 1000\n"
        "  EvaluationCountdown: 500\nController:\n  MaxEvaluations: 6\n"
        "Evolve:\n  TimeLimit: null\n", encoding="utf-8")
    out = tmp_path / "run"
    result = cli("evolve", "--config", config, "--out", out, "--workers", "1")
    assert result.code == 0, result.err
    with (out / "fitness_log.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 6
    for row in rows:
        eps = sorted(float(row[f"ep{k}_fitness"]) for k in range(2))
        assert float(row["fitness"]) == pytest.approx(np.median(eps), rel=1e-9)
        assert "ep1_p_x" in row and "ep0_f_s" in row


@pytest.mark.slow
def test_a_worker_pool_gives_the_in_process_numbers(gait, two_s):
    from bolero_core.parallel import make_evaluator

    task = MultiEpisodeTask(two_s, 2, "mean", {"start_pose_noise": 0.05})
    shifted = gait.copy()
    params = bagel_params(gait)
    params[0] += 1e-3
    bagel.ParameterView(shifted).set(params)
    candidates, seeds = [gait, shifted, gait, shifted], [generation_seed(2, 0)] * 4
    with make_evaluator(task, workers=1) as serial, make_evaluator(task, workers=2) as pool:
        a, b = serial.map(candidates, seeds), pool.map(candidates, seeds)
    assert all(same(x, y) for x, y in zip(a, b, strict=True))
