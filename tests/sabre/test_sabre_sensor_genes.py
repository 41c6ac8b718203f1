"""Sensor genes: observations wired into the CPG by SABRE, valid, portable and closed loop."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import bagel
from bagel.cpg import new_controller
from bolero_data import graphs_dir
from sabre import Genome, InnovationRegistry, SabreConfigError, config_from_dict, load_config
from sabre.genome import edge_names
from sabre.operators import mut_add_sensor, mut_remove_kernel, mut_remove_sensor
from sabre.sensor_genes import (
    check_observations,
    remove_sensor_gene,
    sensor_genes,
    target_ports,
)
from sabre.speciation import compatibility_distance
from sabre.variation import cx_innovation, mutate

#: Examples of the issue: yaw rate into the hip-yaw offsets, roll into the hip-roll amplitudes,
#: foot contact into the leg's phase offset.
LINKS = {"yaw_rate": ["*_hip_yaw.in1"], "roll": ["*_hip_roll_k*.amplitude"],
         "fl_contact": ["fl_pulse.offset"]}


def sensor_config(structure: dict | None = None, **sensors) -> object:
    data = {"observations": list(LINKS), "observation_targets": LINKS, **sensors}
    return config_from_dict({"max_evaluations": 10, "sensors": data,
                             "structure": structure or {},
                             "operators": {"add_sensor": 0.5, "remove_sensor": 0.2}})


EASY4 = bagel.load_graph(graphs_dir() / "easy4_cpg.yml")


def easy4_genome(config, registry=None) -> Genome:
    return Genome.from_graph(EASY4, InnovationRegistry() if registry is None else registry,
                             config)


def check_valid(genome: Genome) -> None:
    """The graph validates and runs, the side tables match it, parameters are in bounds.

    Its outputs are finite wherever those of the graph without its sensor genes are: the
    other operators may cut the CPG's own edges (a slope generator's duty edge, split and
    bridged back, counts as SABRE's), a valid graph whose outputs are NaN, a bad gait.
    """
    g = genome.graph
    bagel.validate(g)
    assert set(genome.node_innovation) == {n.name for n in g.nodes}
    assert set(genome.edge_innovation) == set(edge_names(g))
    x = genome.get_parameters()
    lower, upper = genome.parameter_bounds()
    assert np.all(np.isfinite(x)) and np.all(lower <= x) and np.all(x <= upper)
    assert np.all(np.isfinite(genome.parameter_ranges())) and np.all(genome.parameter_ranges() > 0)
    for node in g.input_nodes:  # remove_sensor leaves no unused INPUT node behind
        assert g.edges_from(node.id), node.name
    ev = g.compile()
    y = ev.step(np.full(len(g.input_names), 0.3))
    assert y.shape == (len(g.output_names),)
    if not np.all(np.isfinite(y)):
        plain = g.copy()
        for gene in sensor_genes(plain):
            remove_sensor_gene(plain, gene)
        y0 = plain.compile().step(np.full(len(plain.input_names), 0.3))
        np.testing.assert_array_equal(np.isfinite(y), np.isfinite(y0))


def test_rates_are_zero_by_default_and_the_shipped_file_keeps_them_off():
    from sabre.behavior_search import default_config_path

    for cfg in (config_from_dict({}), load_config(default_config_path())):
        assert (cfg.operators.add_sensor, cfg.operators.remove_sensor) == (0.0, 0.0)


def test_without_sensor_rates_mutate_draws_what_it_drew_before_sensor_genes(monkeypatch):
    """Rates 0: the same random numbers as a SABRE without the sensor operators (same runs)."""
    import sabre.variation as variation

    cfg = config_from_dict({"max_evaluations": 10, "operators": {"add_edge": 0.5}})

    def states(config):
        out = []
        for seed in range(5):
            rng = np.random.default_rng(seed)
            genome = easy4_genome(config)
            mutate(genome, rng, InnovationRegistry(), config)
            out.append((rng.bit_generator.state["state"], genome.graph.to_yaml_string()))
        return out

    with_sensor_operators = states(cfg)
    monkeypatch.setattr(variation, "SENSOR_OPERATORS", {})
    assert states(cfg) == with_sensor_operators
    monkeypatch.undo()
    tiny = config_from_dict({"max_evaluations": 10, "operators": {"add_edge": 0.5,
                                                                  "add_sensor": 1e-12}})
    assert [s for s, _ in states(tiny)] != [s for s, _ in with_sensor_operators]


@pytest.mark.parametrize(("filter_", "saturation"), [(False, False), (True, False), (True, True)])
def test_the_gain_chain_computes_what_the_docs_say(filter_, saturation):
    cfg = config_from_dict({"max_evaluations": 10, "sensors": {
        "observations": ["yaw_rate"], "targets": ["fl_hip_yaw.in1"], "filter": filter_,
        "saturation": saturation}})
    genome = easy4_genome(cfg)
    base = genome.graph.copy()
    assert mut_add_sensor(genome, np.random.default_rng(0), InnovationRegistry(), cfg)
    (gene,) = sensor_genes(genome.graph)
    assert (gene.observation, gene.target) == ("yaw_rate", "fl_hip_yaw.in1")
    g = genome.graph
    assert g.input_names == ["yaw_rate"] and g.node_by_name("yaw_rate").type == "INPUT"
    params = dict(zip(genome.parameter_names(), genome.get_parameters(), strict=True))
    gain = params[f"yaw_rate.out1->sensor_{gene.link}_gain.in1.weight"]
    bias = params[f"sensor_{gene.link}_gain.in1.bias"]
    pole = params.get(f"sensor_{gene.link}_gain.out1->sensor_{gene.link}_gain.in1.weight", 0.0)
    out_w = params.get(f"sensor_{gene.link}_tanh.out1->fl_hip_yaw.in1.weight")
    assert (f"sensor_{gene.link}_gain.out1->sensor_{gene.link}_gain.in1.weight" in params) \
        == filter_ and (out_w is not None) == saturation
    assert gain != 0.0 and -1.0 <= gain <= 1.0 and 0.0 <= pole <= 0.95
    # move the gain node's bias off 0 so that its effect is seen too
    genome.set_parameters(np.where(np.array(genome.parameter_names())
                                   == f"sensor_{gene.link}_gain.in1.bias", 0.2,
                                   genome.get_parameters()))
    bias = 0.2
    x = np.sin(np.arange(30) * 0.7)
    ev, ev0 = g.compile(), base.compile()
    column = g.output_names.index("fl_hip_yaw")
    state = 0.0
    for xk in x:
        y, y0 = ev.step([xk]), ev0.step([])
        state = bias + gain * xk + pole * state
        added = out_w * np.tanh(state) if saturation else state
        np.testing.assert_allclose(y[column] - y0[column], added, atol=1e-12)
        others = np.delete(np.arange(len(y)), column)
        np.testing.assert_array_equal(y[others], y0[others])


def test_the_same_link_is_the_same_gene_in_two_genomes():
    cfg = config_from_dict({"max_evaluations": 10, "sensors": {
        "observations": ["roll"], "targets": ["fl_hip_roll_k1.amplitude"]}})
    registry = InnovationRegistry()
    a, b, plain = (easy4_genome(cfg, registry) for _ in range(3))
    assert mut_add_sensor(a, np.random.default_rng(1), registry, cfg)
    assert mut_add_sensor(b, np.random.default_rng(2), registry, cfg)
    assert not mut_add_sensor(a, np.random.default_rng(3), registry, cfg)  # linked already
    assert a.node_innovation == b.node_innovation and a.edge_innovation == b.edge_innovation
    assert ("sensor", "roll", "fl_hip_roll_k1.amplitude", 0) in registry
    # the parameters differ (drawn gains) but no gene is unmatched
    d = compatibility_distance(a, b, cfg.speciation)
    assert 0 < d < cfg.speciation.parameter_coefficient
    assert compatibility_distance(a, plain, cfg.speciation) >= cfg.speciation.structure_coefficient \
        * 4 / len(a.gene_ids())  # INPUT, gain node, two edges
    # crossover aligns them: the child has the gene with the mean gain
    a.fitness.values, b.fitness.values = (1.0,), (2.0,)
    child = cx_innovation(a, b, np.random.default_rng(0))
    name = f"roll.out1->sensor_{sensor_genes(a.graph)[0].link}_gain.in1.weight"
    values = [dict(zip(x.parameter_names(), x.get_parameters(), strict=True))[name]
              for x in (a, b, child)]
    assert values[2] == pytest.approx((values[0] + values[1]) / 2)
    check_valid(child)


def test_remove_sensor_takes_the_whole_gene_and_an_unused_input():
    cfg = sensor_config(filter=True, saturation=True, observation_targets={
        "yaw_rate": ["fl_hip_yaw.in1", "fr_hip_yaw.in1"]}, observations=["yaw_rate"])
    registry = InnovationRegistry()
    genome = easy4_genome(cfg, registry)
    start = genome.graph.copy()
    rng = np.random.default_rng(4)
    assert mut_add_sensor(genome, rng, registry, cfg) and mut_add_sensor(genome, rng, registry, cfg)
    assert len(sensor_genes(genome.graph)) == 2 and genome.graph.input_names == ["yaw_rate"]
    assert mut_remove_sensor(genome, rng, registry, cfg)
    assert genome.graph.input_names == ["yaw_rate"]  # the other gene still reads it
    assert mut_remove_sensor(genome, rng, registry, cfg)
    assert not mut_remove_sensor(genome, rng, registry, cfg)
    assert genome.graph.to_yaml_string() == start.to_yaml_string()
    check_valid(genome)


def test_with_protect_initial_remove_sensor_keeps_the_initial_graphs_genes():
    genome = closed_loop_genome(0)
    for protect in (True, False):
        cfg = sensor_config(structure={"protect_initial": protect})
        registry = InnovationRegistry()
        again = Genome.from_graph(genome.graph, registry, cfg)  # a new run from a reactive graph
        removed = mut_remove_sensor(again, np.random.default_rng(0), registry, cfg)
        assert removed == (not protect)
        assert mut_add_sensor(again, np.random.default_rng(0), registry, cfg)
        assert mut_remove_sensor(again, np.random.default_rng(0), registry, cfg)


def test_max_sensors_and_the_kernel_a_sensor_feeds_are_respected():
    cfg = sensor_config(max_sensors=2, observation_targets={"roll": ["fl_hip_roll_k2.amplitude"],
                                                            "yaw_rate": ["fl_hip_roll.in1"],
                                                            "fl_contact": ["fl_hip_roll.in1"]})
    registry = InnovationRegistry()
    genome = easy4_genome(cfg, registry)
    rng = np.random.default_rng(0)
    while len(sensor_genes(genome.graph)) < 2:
        mut_add_sensor(genome, rng, registry, cfg)
    assert not mut_add_sensor(genome, rng, registry, cfg)
    if "fl_hip_roll_k2" in {s.target_node for s in sensor_genes(genome.graph)}:
        for _ in range(20):  # fl_hip_roll keeps k2; other joints lose kernels
            mut_remove_kernel(genome, rng, registry, cfg)
        assert genome.graph.node_by_name("fl_hip_roll_k2")
    check_valid(genome)


def test_target_ports_take_sum_ports_that_an_edge_does_not_change():
    g = new_controller(2, 1, 1)
    cfg = config_from_dict({"sensors": {"targets": ["*.*"]}})
    ports = target_ports(g, cfg.sensors, "roll")
    assert "phase.frequency" in ports and all(p.split(".")[0] in {n.name for n in g.nodes}
                                              for p in ports)
    g.nodes[-1].inputs[0].merge = "PRODUCT"
    assert f"{g.nodes[-1].name}.in1" not in target_ports(g, cfg.sensors, "roll")
    g.nodes[-1].inputs[0].merge = "SUM"
    for e in [e for e in g.edges if e.to_id == g.nodes[-1].id]:
        g.edges.remove(e)
    g.nodes[-1].inputs[0].default = 0.5  # an edge would drop the default: not a target
    assert f"{g.nodes[-1].name}.in1" not in target_ports(g, cfg.sensors, "roll")


#: A CPG of EASY4's legs with two joints of one kernel each: the names LINKS matches, and
#: quick to compile (the whole EASY4 CPG takes seconds per offspring on a loaded machine).
SMALL = new_controller(4, 2, 1, joint_names=["hip_yaw", "hip_roll"])


def offspring_stay_valid(seed: int, filter_: bool, saturation: bool, protect: bool,
                         n_children: int = 8) -> None:
    """Sensor operators mixed with all others and crossover: every offspring is valid."""
    cfg = config_from_dict({"max_evaluations": 10, "sensors": {
        "observations": list(LINKS), "observation_targets": LINKS, "filter": filter_,
        "saturation": saturation, "max_sensors": 4}, "structure": {"protect_initial": protect},
        "operators": {k: 0.3 for k in ("add_edge", "remove_edge", "add_node", "remove_node",
                                       "change_node_type", "change_merge_type", "add_kernel",
                                       "remove_kernel")} | {"add_sensor": 0.7,
                                                             "remove_sensor": 0.2}})
    rng = np.random.default_rng(seed)
    registry = InnovationRegistry()
    population = [Genome.from_graph(SMALL, registry, cfg)]
    applied = []
    for _ in range(n_children):
        parent = population[int(rng.integers(len(population)))]
        if len(population) > 1 and rng.random() < 0.3:
            other = population[int(rng.integers(len(population)))]
            parent.fitness.values, other.fitness.values = (rng.random(),), (rng.random(),)
            child = cx_innovation(parent, other, rng)
        else:
            child = parent.copy()
        applied += mutate(child, rng, registry, cfg, force=True)
        check_valid(child)
        text = child.graph.to_yaml_string()
        again = bagel.Graph.from_yaml_string(text, base_dir=str(graphs_dir()))
        assert again.to_yaml_string() == text
        population.append(child)
    assert "add_sensor" in applied


@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), filter_=st.booleans(), saturation=st.booleans(),
       protect=st.booleans())
def test_every_offspring_is_a_valid_graph_that_round_trips(seed, filter_, saturation, protect):
    offspring_stay_valid(seed, filter_, saturation, protect)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(40))
def test_every_offspring_is_valid_over_many_seeds(seed):
    offspring_stay_valid(seed, bool(seed & 1), bool(seed & 2), bool(seed & 4), n_children=15)


def test_config_errors_name_file_line_and_key(tmp_path):
    cases = [
        ("sensors:\n  observations: [roll, roll]\n", "sensors.observations", 2, "twice"),
        ("sensors:\n  observations: [roll]\n  observation_targets:\n    yaw_rat: ['*.in1']\n",
         "sensors.observation_targets.yaw_rat", 4, "not in sensors.observations"),
        ("sensors:\n  targets: ['fl_hip_yaw']\n", "sensors.targets", 2, "write node.port"),
        ("sensors:\n  pole_bounds: [0.0, 1.0]\n", "sensors.pole_bounds", 2, "[0, 1)"),
        ("sensors:\n  gain_bounds: [0.5, 0.5]\n", "sensors.gain_bounds", 2, "must be below"),
        ("sensors:\n  filtr: true\n", "sensors.filtr", 2, "did you mean 'filter'"),
        ("operators:\n  add_sensor: 2\n", "operators.add_sensor", 2, "must be <= 1.0"),
        ("sensors:\n  observation_targets: {roll: []}\n",
         "sensors.observation_targets.roll", 2, "non-empty list"),
    ]
    for text, key, line, fragment in cases:
        path = tmp_path / "sabre.yml"
        path.write_text(text)
        with pytest.raises(SabreConfigError) as info:
            load_config(path)
        err = info.value
        assert (err.key, err.line, err.file) == (key, line, str(path)), text
        assert str(err).startswith(f"{path}:{line}: key {key!r}") and fragment in str(err)
        assert "\n" not in str(err)


def test_observations_the_environment_lacks_are_named_at_their_line(tmp_path):
    from locomotion_env import EnvConfig, load_robot

    names = load_robot(EnvConfig()).observation_names
    path = tmp_path / "sabre.yml"
    path.write_text("seed: 1\nsensors:\n  observations: [roll, yaw_rat]\n")
    with pytest.raises(SabreConfigError) as info:
        check_observations(load_config(path), names)
    assert str(info.value).startswith(f"{path}:3: key 'sensors.observations'")
    assert "did you mean 'yaw_rate'" in str(info.value)
    path.write_text("sensors:\n  observations: [roll, fl_contact, fl_hip_yaw_vel]\n")
    check_observations(load_config(path), names)


def closed_loop_genome(seed: int = 0) -> Genome:
    """The shipped evolved gait with the issue's three kinds of feedback, gains well off 0."""
    cfg = sensor_config(filter=True, saturation=bool(seed % 2), new_gain_std=0.5)
    registry = InnovationRegistry()
    genome = Genome.from_graph(bagel.load_graph(graphs_dir() / "easy4_evolved.yml"), registry,
                               cfg)
    rng = np.random.default_rng(seed)
    while {s.observation for s in sensor_genes(genome.graph)} != set(LINKS):
        mut_add_sensor(genome, rng, registry, cfg)
        if len(sensor_genes(genome.graph)) >= cfg.sensors.max_sensors:
            mut_remove_sensor(genome, rng, registry, cfg)
    check_valid(genome)
    return genome


def test_a_closed_loop_genome_saves_exports_for_c_bagel_and_computes_the_same(cli, tmp_path):
    from bagel.portability import c_bagel_problems

    for seed in range(2):  # with and without the saturation stage
        genome = closed_loop_genome(seed)
        path = tmp_path / f"reactive{seed}.yml"
        bagel.save_graph(genome.graph, path)
        loaded = bagel.load_graph(path)
        assert loaded.to_yaml_string() == genome.graph.to_yaml_string()
        assert bagel.ParameterView(loaded, declared_only=True).names == \
            bagel.ParameterView(genome.graph, declared_only=True).names
        flat = tmp_path / f"reactive{seed}_c_bagel.yml"
        code, _, err = cli("graph", "export", "--c-bagel", path, "-o", flat)
        assert code == 0, err
        code, out, err = cli("graph", "validate", "--c-bagel", flat)
        assert code == 0 and err == "" and out.startswith("OK"), err
        exported = bagel.load_graph(flat)
        assert c_bagel_problems(exported) == []
        assert {n.type for n in exported.nodes} <= set(bagel.NODE_TYPES) - {"SUBGRAPH", "EXTERN"}
        assert exported.input_names == loaded.input_names
        ev_a, ev_b = loaded.compile(), exported.compile()
        x = np.random.default_rng(seed).normal(0.0, 0.3, (200, len(loaded.input_names)))
        for row in x:
            np.testing.assert_allclose(ev_a.step(row), ev_b.step(row), rtol=0, atol=1e-12)


def test_a_closed_loop_genome_runs_through_graph_controller_on_the_gym_env(tmp_path):
    from locomotion_env import Easy4Env

    genome = closed_loop_genome(0)
    path = tmp_path / "reactive.yml"
    bagel.save_graph(genome.graph, path)
    controller = bagel.GraphController(path)
    open_loop = bagel.GraphController(bagel.load_graph(graphs_dir() / "easy4_evolved.yml"))
    assert set(controller.input_names) == set(LINKS)
    env = Easy4Env(normalize_actions=False, start_pose_noise=0.0)
    obs, _ = env.reset(seed=3)
    differs = 0
    for _ in range(300):
        named = dict(zip(env.observation_names, obs.tolist(), strict=True))
        targets = controller.step(named)
        reference = open_loop.step(named)
        differs += any(abs(targets[k] - reference[k]) > 1e-9 for k in targets)
        action = np.array([targets.get(k, 0.0) for k in env.action_names])
        obs, reward, terminated, truncated, info = env.step(
            np.clip(action, env.action_space.low, env.action_space.high))
        assert np.all(np.isfinite(obs)) and np.isfinite(reward)
        if terminated or truncated:
            break
    env.close()
    assert differs > 100  # the feedback acts on the targets


def test_the_locomotion_task_evaluates_a_sensor_genome_closed_loop():
    from locomotion_env import EnvConfig, LocomotionTask, bind_controller, load_robot
    from locomotion_env.evaluation import simulate_episode

    config = EnvConfig(max_time_ms=3000.0)
    robot = load_robot(config)
    genome = closed_loop_genome(0)
    assert not bind_controller(genome.graph, robot).open_loop
    task = LocomotionTask(config)
    result, = task.evaluate_batch([genome.graph], [7], serial=True)
    assert not result.failed, result.error
    stepped = simulate_episode(genome.graph, robot, 7, path="step").metrics(robot)
    assert result.fitness == stepped.fitness
    opened, = task.evaluate_batch([bagel.load_graph(graphs_dir() / "easy4_evolved.yml")], [7],
                                  serial=True)
    assert opened.fitness != result.fitness
    # a generation: two genomes of one structure (other gains), another structure, open loop
    twin = genome.copy()
    twin.set_parameters(np.clip(twin.get_parameters() * 0.5, *twin.parameter_bounds()))
    other = closed_loop_genome(1)
    graphs = [genome.graph, twin.graph, other.graph, EASY4]
    results = task.evaluate_batch(graphs, [7, 8, 9, 10])
    for graph, seed, got in zip(graphs, [7, 8, 9, 10], results, strict=True):
        assert not got.failed, got.error
        assert got.fitness == simulate_episode(graph, robot, seed).metrics(robot).fitness


def test_bolero_evolve_names_an_unknown_observation_before_it_starts(cli, tmp_path):
    (tmp_path / "sabre.yml").write_text(
        "initial_graph: easy4_cpg.yml\noperators:\n  add_sensor: 0.1\nsensors:\n"
        "  observations: [roll, fl_contakt]\n")
    (tmp_path / "evolve.yml").write_text(
        "BehaviorSearch:\n  type: sabre_behavior_search\n  ConfigFile: sabre.yml\n"
        "Environment:\n  type: locomotion_environment\n")
    code, _, err = cli("evolve", "--config", tmp_path / "evolve.yml", "--out", tmp_path / "run",
                       "--quiet")
    assert code == 2 and not (tmp_path / "run").exists()
    line = err.strip()
    assert "\n" not in line and f"{tmp_path / 'sabre.yml'}:5: key 'sensors.observations'" in line
    assert "'fl_contakt'" in line and "did you mean 'fl_contact'" in line


class ClosedLoopTask:
    """A cheap closed-loop score: the outputs' distance from a sine while the inputs swing."""

    def __call__(self, graph, seed):
        from bolero_core.evaluation import EvaluationResult

        ev = graph.compile()
        k = np.arange(30)
        x = np.sin(0.3 * k[:, None] + np.arange(len(graph.input_names))[None, :])
        y = np.array([ev.step(row) for row in x])
        return EvaluationResult(fitness=float(np.mean(np.abs(y - 0.2 * np.sin(0.3 * k)[:, None]))))


def test_a_run_with_sensor_genes_resumes_from_its_checkpoint_bit_identically(tmp_path):
    import dataclasses

    from sabre_helpers import state_summary

    from bolero_core.evaluation import InProcessEvaluator
    from sabre import Sabre

    settings = {"seed": 3, "population_size": 8, "max_generations": 3,
                "operators": {"add_sensor": 0.6, "remove_sensor": 0.1, "add_edge": 0.1},
                "sensors": {"observations": list(LINKS), "observation_targets": LINKS,
                            "filter": True}}
    whole = Sabre(settings, SMALL)
    whole.run(InProcessEvaluator(ClosedLoopTask()))
    assert any(sensor_genes(g.graph) for g in whole.population)
    first = Sabre({**settings, "max_generations": 1}, SMALL)
    first.run(InProcessEvaluator(ClosedLoopTask()))
    first.save_checkpoint(tmp_path / "run.ckpt")
    resumed = Sabre.from_checkpoint(tmp_path / "run.ckpt")
    resumed.config = dataclasses.replace(resumed.config, max_generations=3)
    resumed.run(InProcessEvaluator(ClosedLoopTask()))
    assert state_summary(resumed) == state_summary(whole)


def test_the_reactive_example_loads_and_every_observation_has_a_port():
    from bolero_app.evolution.evolve_config import load_evolve_config

    root = Path(__file__).resolve().parents[2]
    config = load_evolve_config(root / "examples/locomotion/reactive_config.yml")
    cfg = config.sabre
    assert cfg.operators.add_sensor > 0 and cfg.sensors.filter
    graph = bagel.load_graph(graphs_dir() / cfg.initial_graph)
    for observation in cfg.sensors.observations:
        assert target_ports(graph, cfg.sensors, observation), observation


def test_the_niche_search_founds_niches_with_sensor_genes():
    """``search: cma_niches`` with only ``add_sensor`` founds closed-loop niches (it once
    left the second niche empty: the niche search knew the structural operators only)."""
    from bolero_core.evaluation import EvaluationResult
    from sabre import Sabre

    s = Sabre({"seed": 3, "population_size": 8, "max_evaluations": 200, "search": "cma_niches",
               "niches": {"trial_generations": 2, "new_parameter_sigma": 0.2},
               "sensors": {"observations": ["yaw"], "observation_targets":
                           {"yaw": ["*_hip_yaw.in1"]}},
               "operators": {"add_sensor": 1.0, "add_edge": 0.0, "remove_edge": 0.0,
                             "add_node": 0.0, "remove_node": 0.0, "change_node_type": 0.0,
                             "change_merge_type": 0.0, "add_kernel": 0.0,
                             "remove_kernel": 0.0}}, EASY4)
    rng = np.random.default_rng(0)
    closed = {}
    for _ in range(4):
        todo = s.ask()
        closed.update({n.key: n for n in s.niches.niches if sensor_genes(n.template.graph)})
        s.tell([EvaluationResult(float(rng.random())) for _ in todo])
    closed = list(closed.values())
    assert closed, [(n.key, n.parent) for n in s.niches.niches]
    for niche in closed:
        (gene,) = sensor_genes(niche.template.graph)
        assert gene.observation == "yaw" and gene.target.endswith("_hip_yaw.in1")
        check_valid(niche.template)
        assert niche.popsize == 4  # the population's other half, as a structure niche gets
