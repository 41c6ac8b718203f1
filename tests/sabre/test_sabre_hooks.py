"""SABRE's one generation loop: hooks, the generation report, stop reasons, checkpoint writer."""

from __future__ import annotations

from sabre_helpers import quick_settings, start_pattern, state_summary, two_kernel_task

from bolero_core.evaluation import EvaluationResult, InProcessEvaluator
from sabre import CheckpointWriter, GenerationReport, RunHook, Sabre, stop_message


class Recorder(RunHook):
    """Records what it is told, and asks to stop after ``stop_after`` generations."""

    def __init__(self, name: str, log: list, stop_after: int | None = None) -> None:
        self.name, self.log, self.stop_after = name, log, stop_after

    def on_generation(self, sabre, report):
        self.log.append((self.name, report))

    def should_stop(self, sabre):
        if self.stop_after is not None and sabre.generation >= self.stop_after:
            return {"enough": f"{self.name} says stop"}
        return {}


def test_hooks_get_every_generation_in_order_and_the_run_is_unchanged():
    task = two_kernel_task()
    plain = Sabre(quick_settings(max_generations=3), start_pattern(1))
    plain.run(InProcessEvaluator(task))
    log: list = []
    hooked = Sabre(quick_settings(max_generations=3), start_pattern(1),
                   hooks=[Recorder("object", log)], callback=lambda r: log.append(("cb", r)))
    hooked.run(InProcessEvaluator(task), hooks=[Recorder("run", log)])
    assert state_summary(hooked) == state_summary(plain)  # hooks only watch
    assert [name for name, _ in log] == ["object", "run", "cb"] * 3
    reports = [r for name, r in log if name == "object"]
    assert [r.generation for r in reports] == [0, 1, 2]
    last = reports[-1]
    assert isinstance(last, GenerationReport) and last is hooked.last_report
    assert last.evaluations == hooked.evaluations == sum(len(r.evaluated) for r in reports)
    assert len(last.results) == len(last.evaluated) == hooked.logbook[-1]["nevals"]
    assert [g.fitness.values[0] for g in last.evaluated] == [r.fitness for r in last.results]
    assert last.best_fitness == hooked.best.fitness.values[0]
    assert last.median_fitness == hooked.logbook[-1]["median"]
    assert last.max_generations == 3 and last.max_evaluations == hooked.config.max_evaluations
    assert last.session_evaluations == hooked.evaluations
    assert 0 < last.generation_time <= last.elapsed and last.evaluations_per_second > 0
    assert last.time_left == 0.0  # the budget is used up
    assert reports[0].time_left > 0
    # hooks given to run() are active during that call only
    assert hooked.hooks == [hooked.hooks[0]] and not hooked._run_hooks


def test_a_hook_can_stop_the_run_and_the_reasons_are_pycma_style():
    log: list = []
    sabre = Sabre(quick_settings(max_generations=6), start_pattern(1))
    sabre.run(InProcessEvaluator(two_kernel_task()), hooks=[Recorder("h", log, stop_after=2)])
    assert sabre.generation == 2
    assert sabre.stop_reasons == {"enough": "h says stop"}
    assert sabre.stop() == {}  # the run's hook is gone
    assert stop_message(sabre.stop_reasons) == "h says stop"
    sabre.run(InProcessEvaluator(two_kernel_task()))
    assert sabre.generation == 6 and sabre.stop_reasons == {"max_generations": 6}
    assert stop_message({"max_generations": 6, "time_limit": 1.5},
                        {"time_limit": "time limit of {:g} min"}) == \
        "max_generations 6 reached; time limit of 1.5 min"


def test_the_budget_target_and_stagnation_criteria():
    def constant(graph, seed):
        return EvaluationResult(1.0)

    sabre = Sabre({**quick_settings(max_generations=50), "max_stagnant_generations": 3},
                  start_pattern(1))
    sabre.run(InProcessEvaluator(constant))
    # the best (1.0) was found in generation 0 and never beaten
    assert sabre.generation == 4 and sabre.stagnant_generations() == 3
    assert sabre.stop_reasons == {"max_stagnant_generations": 3}
    assert stop_message(sabre.stop_reasons) == "no better fitness in 3 generations"

    sabre = Sabre({**quick_settings(max_generations=None), "max_evaluations": 30},
                  start_pattern(1))
    sabre.run(InProcessEvaluator(constant))
    assert sabre.stop_reasons == {"max_evaluations": 30} and sabre.evaluations >= 30
    assert stop_message(sabre.stop_reasons) == "max_evaluations 30 reached"

    sabre = Sabre({**quick_settings(), "target_fitness": 2.0}, start_pattern(1))
    sabre.run(InProcessEvaluator(constant))
    assert sabre.generation == 1 and sabre.stop_reasons == {"target_fitness": 2.0}
    assert sabre.evaluations_to_target == 1


def test_no_stop_reason_in_the_middle_of_a_generation():
    sabre = Sabre({**quick_settings(), "target_fitness": 2.0}, start_pattern(1))
    todo = sabre.ask()
    assert sabre.stop() == {}
    sabre.tell([EvaluationResult(0.0)] * len(todo))
    assert sabre.stop() == {"target_fitness": 2.0}


def test_checkpoint_writer_keeps_the_newest_files(tmp_path):
    writer = CheckpointWriter(lambda n: tmp_path / f"gen_{n:04d}.zip", keep=2,
                              pattern="gen_*.zip", extra=lambda s: {"generation": s.generation})
    sabre = Sabre(quick_settings(max_generations=4), start_pattern(1), hooks=[writer])
    sabre.run(InProcessEvaluator(two_kernel_task()))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["gen_0003.zip", "gen_0004.zip"]
    restored = Sabre.from_checkpoint(tmp_path / "gen_0003.zip")
    assert restored.generation == 3 and restored.checkpoint_extra == {"generation": 3}
    assert restored.logbook[-1]["gen"] == 2
