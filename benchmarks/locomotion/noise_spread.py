"""Spread of a gait's noise-aware fitness on re-evaluation, and the cost of K episodes.

For each K, the gait is evaluated ``--repeats`` times, each time with fresh draws (the
seeds of generations 0, 1, ... of a run, as SABRE's common random numbers give them);
the table lists the std and IQR of the aggregated fitness. Then the batch path's
throughput (episodes per second) is measured serially and on a local pool::

    nice -n 10 python3 benchmarks/locomotion/noise_spread.py --repeats 20

The figures of docs/results.md ("Noise-aware evaluation") come from this command.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

import bagel
from bolero_core.parallel import make_evaluator
from bolero_data import find_graph
from locomotion_env import EnvConfig
from locomotion_env.noisy_evaluation import MultiEpisodeTask
from sabre import generation_seed


def spread(graph, env: EnvConfig, k: int, repeats: int, noise: dict, aggregate: str,
           seed: int) -> np.ndarray:
    """Aggregated fitness of ``repeats`` re-evaluations of ``graph`` with K episodes."""
    task = MultiEpisodeTask(env, k, aggregate, noise, nthread=0)
    seeds = [generation_seed(seed, g) for g in range(repeats)]
    results = task.evaluate_batch([graph] * repeats, seeds, serial=True)
    return np.array([r.fitness for r in results])


def throughput(graph, env: EnvConfig, k: int, n: int, noise: dict, workers: int) -> float:
    """Episodes per second of one batch of ``n`` evaluations of K episodes."""
    task = MultiEpisodeTask(env, k, "mean", noise)
    seeds = [generation_seed(0, 100)] * n
    if workers == 1:
        task.nthread = 0
        start = time.perf_counter()
        task.evaluate_batch([graph] * n, seeds, serial=True)
        return n * k / (time.perf_counter() - start)
    with make_evaluator(task, workers=workers) as ev:
        ev.map([graph] * 2, seeds[:2])  # start the workers and load the model first
        start = time.perf_counter()
        ev.map([graph] * n, seeds)
        return n * k / (time.perf_counter() - start)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--graph", default="easy4_cpg.yml")
    ap.add_argument("--max-time", type=int, default=10000, help="episode length (ms)")
    ap.add_argument("--ks", default="1,2,4,8")
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--noise", type=float, default=0.05, help="start-pose noise (rad)")
    ap.add_argument("--aggregate", default="mean")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--batch", type=int, default=16, help="evaluations of the throughput batch")
    args = ap.parse_args()
    graph = bagel.load_graph(str(find_graph(args.graph)))
    env = EnvConfig.from_mapping({"MaxTime": args.max_time, "EvaluationCountdown": 1000})
    noise = {"start_pose_noise": args.noise}
    print(f"load before: {os.getloadavg()}")
    print("| K | re-evaluations | median | std | IQR |")
    print("|---|---|---|---|---|")
    for k in (int(v) for v in args.ks.split(",")):
        f = spread(graph, env, k, args.repeats, noise, args.aggregate, args.seed)
        q1, q3 = np.percentile(f, [25, 75])
        print(f"| {k} | {len(f)} | {np.median(f):.2f} | {np.std(f, ddof=1):.2f} | "
              f"{q3 - q1:.2f} |", flush=True)
    for workers in (1, 2):
        rate = throughput(graph, env, 4, args.batch, noise, workers)
        print(f"throughput K=4, {args.batch} evaluations, workers {workers}: "
              f"{rate:.2f} episodes/s", flush=True)
    print(f"load after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
