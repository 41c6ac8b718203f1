"""Tune the default start gait of the EASY4 CPG (``graphs/easy4_cpg.yml``) with CMA-ES.

Objective (minimised): the paper's fitness of a 10 s episode, plus a penalty of
``500 x (speed_min - speed)`` when the mean forward speed over the scored window is below
``--speed`` (m/s), and ``1000 + ...`` for a collision, a failure or a pattern that asks a
joint for more than ``--max-joint-speed`` rad/s (the servo's no-load speed is 1.047 rad/s;
such candidates are not simulated; in stage 2 the amplitudes of such a joint are scaled
down instead, :func:`limit_speed`). Every leg gets the same pattern, trot offsets
(fl+rr and fr+rl half a cycle apart) and two Gaussian kernels per joint, as
:func:`bagel.cpg.easy4.easy4_spec` has. With ``--robust N`` a candidate's objective is
its worst over the nominal episode and the robustness changes of
:func:`locomotion_env.robustness.default_perturbations` (ground friction 0.7 and 0.9,
torso +10 %, N noisy start poses), each a batched :class:`~locomotion_env.robustness.PerturbedTask`.

Two stages, each a CMA-ES (``cma``) in coordinates scaled to [0, 1] by the bounds:

1. ``design``: a foot path in the hip frame (:func:`foot_path`): stance is a straight
   line at constant depth ``h`` from ``x0 + s/2`` to ``x0 - s/2`` (the foot stays put
   while the body moves), swing lifts the foot by ``lift`` on a half sine while it returns.
   Inverse kinematics of the leg (upper leg 0.15 m, lower leg 0.20 m, knee pointing
   forward) gives hip pitch and knee angles, and a least-squares fit turns each into an
   offset and two kernels (:func:`fit_pattern`). Parameters: frequency, duty, s, h, x0,
   lift, a rear-leg shift of x0 and a hip roll offset (8).
2. ``kernels``: the tied kernel parameters themselves, started from stage 1's best:
   frequency, duty, hip roll offset, and for the front and the rear legs the hip pitch and
   knee offsets and two kernels each (31; kernels have equal left and right widths).

Episodes run as one population per generation through
:meth:`locomotion_env.LocomotionTask.evaluate_parameters` (one batched graph, threaded
``mujoco.rollout`` on ``--threads``). The best gait is checked on a 30 s episode and
written to ``--out``/``best_spec.json`` and as a controller graph to ``best.yml``,
with every evaluation in ``log.csv``.

How the shipped gait was made (about 18 minutes on a shared 2-core machine; stage 1 is
skipped: on its own it found shuffling gaits, 0.28 m/s with 44 % slip)::

    git show 8882d61:graphs/easy4_cpg.yml > /tmp/previous_default.yml
    python benchmarks/locomotion/tune_start_gait.py --out /tmp/tune1 \
        --start /tmp/previous_default.yml --frequency 0.6 --minutes 0 14 --sigma 0.05
    python benchmarks/locomotion/tune_start_gait.py --out /tmp/tune2 \
        --start /tmp/tune1/best_spec.json --minutes 0 4 --sigma 0.02

followed by rounding and a frequency of 5/7 Hz (see :mod:`bagel.cpg.easy4`). Results
depend on the wall time given, so on the machine's load.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

import bagel
from bagel.cpg import controller_graph, reference
from bagel.cpg.easy4 import easy4_spec
from bagel.cpg.spec import BOUNDS, EASY4_LEGS, CPGSpec, JointSpec, KernelSpec, LegSpec, trot_offsets

UPPER_LEG, LOWER_LEG = 0.15, 0.20  # m, hip to knee and knee to foot centre (robots/easy4/README.md)
PSI = np.arange(200) / 200.0  # local phase grid for the fits

#: stage 1: (name, lower, upper, start)
DESIGN = [("frequency", 0.6, 1.2, 0.8), ("duty", 0.40, 0.70, 0.5),
          ("stride", 0.08, 0.26, 0.18), ("depth", 0.28, 0.345, 0.33),
          ("x0", -0.05, 0.08, 0.0), ("lift", 0.005, 0.05, 0.015),
          ("rear_shift", -0.06, 0.06, 0.0), ("roll", -0.15, 0.25, 0.0)]
FIT_WIDTH = (0.03, 0.15)  # kernel widths of the fit: wide enough, no large jump at +-0.5
FIT_SPEED = 0.92  # rad/s: joint speed the fitted patterns should stay under


def foot_path(psi: np.ndarray, stride: float, depth: float, x0: float,
              lift: float) -> tuple[np.ndarray, np.ndarray]:
    """Foot centre in the hip frame over the local phase (stance for psi < 0.5).

    Returns
    -------
    x, z : arrays, shape of ``psi``
        Forward position and depth below the hip (m).
    """
    stance = psi < 0.5
    u = np.where(stance, psi / 0.5, (psi - 0.5) / 0.5)
    x = np.where(stance, x0 + stride / 2 - stride * u,
                 x0 - stride / 2 + stride * (1 - np.cos(np.pi * u)) / 2)
    z = np.where(stance, depth, depth - lift * np.sin(np.pi * u))
    return x, z


def leg_ik(x: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Hip pitch and knee angles (rad, robots/easy4/README.md signs) that put the foot at (x, z)."""
    c = (x * x + z * z - UPPER_LEG ** 2 - LOWER_LEG ** 2) / (2 * UPPER_LEG * LOWER_LEG)
    knee = np.arccos(np.clip(c, -1.0, 1.0))
    pitch = np.arctan2(x, z) + np.arctan2(LOWER_LEG * np.sin(knee),
                                          UPPER_LEG + LOWER_LEG * np.cos(knee))
    return pitch, knee


def _pattern(p: np.ndarray, psi: np.ndarray) -> np.ndarray:
    k = p[1:].reshape(-1, 3)
    return reference.pattern(psi, p[0], np.column_stack([k, k[:, 2]]))


def fit_pattern(q: np.ndarray, p0: list[float], rate: np.ndarray,
                speed_limit: float) -> np.ndarray:
    """Offset and two symmetric kernels (7 values: c, a1, mu1, w1, a2, mu2, w2) fitted to a joint trajectory ``q`` on :data:`PSI`.

    ``rate`` (shape of PSI) is d psi / dt (1/s); joint speeds above ``speed_limit`` (rad/s)
    are penalised, so the fit trades shape for a pattern the servos can follow.
    """
    lo = [-1.5] + [-1.0, -0.5, FIT_WIDTH[0]] * 2
    hi = [1.5] + [1.0, 1.5, FIT_WIDTH[1]] * 2

    def residual(p: np.ndarray) -> np.ndarray:
        y = _pattern(p, PSI)
        speed = np.abs(np.diff(y, append=y[:1])) * len(PSI) * rate
        return np.concatenate([y - q, 3.0 * np.maximum(0.0, speed - speed_limit)])

    r = least_squares(residual, np.clip(p0, lo, hi), bounds=(lo, hi))
    p = r.x.copy()
    p[[2, 5]] %= 1.0  # centres back into [0, 1)
    return p


def _kernels(p: np.ndarray) -> list[KernelSpec]:
    # equal widths: an asymmetric kernel jumps at the phase opposite its centre
    return [KernelSpec(float(p[i]), float(p[i + 1]), float(p[i + 2]), float(p[i + 2]))
            for i in (1, 4)]


def _idle() -> list[KernelSpec]:
    return [KernelSpec(0.0, 0.25, 0.1, 0.1), KernelSpec(0.0, 0.75, 0.1, 0.1)]


def tied_spec(frequency: float, duty: float, pitch: dict, knee: dict, roll: float) -> CPGSpec:
    """A trot with the same pattern on every leg; ``pitch``/``knee`` map front/rear to 7 values."""
    legs = []
    for leg, offset in zip(EASY4_LEGS, trot_offsets(4), strict=True):
        end = "front" if leg.startswith("f") else "rear"
        joints = [JointSpec(f"{leg}_hip_yaw", 0.0, _idle()),
                  JointSpec(f"{leg}_hip_roll", float(roll), _idle()),
                  JointSpec(f"{leg}_hip_pitch", float(pitch[end][0]), _kernels(pitch[end])),
                  JointSpec(f"{leg}_knee", float(knee[end][0]), _kernels(knee[end]))]
        legs.append(LegSpec(leg, float(offset), float(duty), joints))
    return CPGSpec(float(frequency), 0.01, legs)


def design_spec(v: dict) -> CPGSpec:
    """Stage 1: the spec of a foot-path design (keys of :data:`DESIGN`)."""
    pitch, knee = {}, {}
    f, d = v["frequency"], v["duty"]
    rate = np.where(PSI < 0.5, 0.5 * f / d, 0.5 * f / (1.0 - d))
    for end, shift in (("front", 0.0), ("rear", v["rear_shift"])):
        qp, qk = leg_ik(*foot_path(PSI, v["stride"], v["depth"], v["x0"] + shift, v["lift"]))
        pitch[end] = fit_pattern(qp, [qp.mean(), 0.2, 0.0, 0.12, -0.2, 0.5, 0.12],
                                 rate, FIT_SPEED)
        knee[end] = fit_pattern(qk, [qk.mean() - 0.1, 0.3, 0.7, 0.1, 0.1, 0.25, 0.1],
                                rate, FIT_SPEED)
    return tied_spec(v["frequency"], v["duty"], pitch, knee, v["roll"])


# stage 2 vector: frequency, duty, roll, then front/rear offsets, then shared kernels
KERNEL_KINDS = ("amplitude", "center", "width_left", "width_right")
TIED_KINDS = ("amplitude", "center", "width_left")  # width_right = width_left


def kernel_vector(spec: CPGSpec) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stage 2 coordinates of a tied spec (values, lower, upper), from legs fl and rl.

    Frequency, duty, hip roll offset, then for the front and the rear legs and each of hip
    pitch and knee: the offset and, per kernel, amplitude, centre and width (31 values).
    """
    fl, rl = spec.legs[0], spec.legs[2]
    vals, lo, hi = [spec.frequency, fl.duty, fl.joints[1].offset], [0.4, 0.35, -0.3], [
        1.4, 0.75, 0.3]

    def add(value: float, kind: str) -> None:
        vals.append(value)
        lo.append(BOUNDS[kind].lower)
        hi.append(0.18 if kind.startswith("width") else BOUNDS[kind].upper)

    for leg in (fl, rl):
        for j in (2, 3):
            add(leg.joints[j].offset, "joint_offset")
            for k in leg.joints[j].kernels:
                add(k.amplitude, "amplitude")
                add(k.center, "center")
                add(k.width_left, "width_left")
    return np.array(vals), np.array(lo), np.array(hi)


def spec_from_kernel_vector(x: np.ndarray) -> CPGSpec:
    """Inverse of :func:`kernel_vector`."""
    pitch = {"front": x[3:10], "rear": x[17:24]}
    knee = {"front": x[10:17], "rear": x[24:31]}
    return tied_spec(x[0], x[1], pitch, knee, x[2])


def limit_speed(spec: CPGSpec, limit: float) -> CPGSpec:
    """Scale the kernel amplitudes of every joint whose pattern asks for more than ``limit``
    rad/s (a joint's speed is proportional to its amplitudes), so every candidate is one
    the servos can follow; returns ``spec``, changed in place."""
    speeds = reference.max_joint_speed(spec)
    for joint, speed in zip(spec.joints, speeds, strict=True):
        if speed > limit:
            for k in joint.kernels:
                k.amplitude *= 0.999 * limit / speed
    return spec


class Evaluator:
    """Scores specs of the EASY4 structure as one population per call."""

    def __init__(self, max_time_ms: int, threads: int, speed_min: float,
                 max_joint_speed: float, log: Path, robust: int = 0) -> None:
        import locomotion_env as le
        from locomotion_env.robustness import PerturbedTask, default_perturbations

        self.base = controller_graph(easy4_spec())
        self.full = bagel.ParameterView(self.base)
        self.declared = bagel.ParameterView(self.base, declared_only=True)
        self.index = np.array([self.full.index(n) for n in self.declared.names])
        cfg = le.EnvConfig().replace(MaxTime=int(max_time_ms))
        self.task = le.LocomotionTask(cfg, nthread=threads)
        # robust: every candidate also runs under each robustness change (friction,
        # torso mass, ``robust`` noisy start poses); its objective is the worst one
        self.conditions = [(self.task, [0])]
        if robust:
            self.conditions += [(PerturbedTask(p, cfg, nthread=threads), list(p.seeds))
                                for p in default_perturbations(robust)[1:]]
        self.speed_min, self.max_joint_speed = speed_min, max_joint_speed
        self.count = 0
        self._log = open(log, "w", newline="", encoding="utf-8")  # noqa: SIM115
        self._csv = csv.writer(self._log)
        self._csv.writerow(["evaluation", "stage", "objective", "fitness", "mean_speed",
                            "slip_percent", "collided", "max_pattern_speed"])

    def declared_vector(self, spec: CPGSpec) -> np.ndarray:
        """The declared parameter vector of ``spec`` (order of the parameter view)."""
        values = {"phase.frequency.bias": spec.frequency}
        for leg in spec.legs:
            values[f"{leg.name}_pulse.offset.bias"] = leg.offset
            values[f"{leg.name}_pulse.duty.bias"] = leg.duty
            for j in leg.joints:
                values[f"{j.name}.in1.bias"] = j.offset
                for n, k in enumerate(j.kernels, start=1):
                    for kind in KERNEL_KINDS:
                        values[f"{j.name}_k{n}.{kind}.bias"] = getattr(k, kind)
        return np.array([values[n] for n in self.declared.names], dtype=float)

    def __call__(self, specs: list[CPGSpec], stage: str) -> tuple[list[float], list[dict]]:
        """Objective values and metrics (empty dict when not simulated) of ``specs``."""
        objective = [math.inf] * len(specs)
        metrics: list[dict] = [{} for _ in specs]
        rows, where, speeds = [], [], []
        for i, spec in enumerate(specs):
            d = np.clip(self.declared_vector(spec), self.declared.lower, self.declared.upper)
            qmax = float(reference.max_joint_speed(spec).max())
            speeds.append(qmax)
            if qmax > self.max_joint_speed:
                objective[i] = 1000.0 + 100.0 * (qmax - self.max_joint_speed)
                continue
            full = self.full.get()
            full[self.index] = d
            rows.append(full)
            where.append(i)
        for n_cond, (task, seeds) in enumerate(self.conditions if rows else []):
            for seed in seeds:
                results = task.evaluate_parameters(self.base, np.stack(rows), [seed] * len(rows))
                for i, res in zip(where, results, strict=True):
                    m = res.metrics
                    if n_cond == 0:
                        metrics[i] = m  # the log shows the nominal episode
                    if res.failed or m.get("collided"):
                        value = 1000.0 + 0.01 * min(res.fitness, 1e5)
                    else:
                        gap = max(0.0, self.speed_min - float(m["mean_speed"]))
                        value = float(res.fitness) + 500.0 * gap
                    objective[i] = value if n_cond == 0 else max(objective[i], value)
        for i in range(len(specs)):
            self.count += 1
            m = metrics[i]
            self._csv.writerow([self.count, stage, f"{objective[i]:.4f}",
                                f"{m.get('fitness', math.nan):.4f}",
                                f"{m.get('mean_speed', math.nan):.4f}",
                                f"{m.get('slip_percent', math.nan):.3f}",
                                int(bool(m.get("collided", 0))), f"{speeds[i]:.3f}"])
        self._log.flush()
        return objective, metrics


def run_cma(name: str, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, decode, evaluate,
            minutes: float, popsize: int, sigma: float, seed: int,
            on_best=None) -> tuple[np.ndarray, float, dict]:
    """CMA-ES in [0, 1]-scaled coordinates for ``minutes`` of wall time.

    ``on_best(x)``, if given, is called with each new best (unscaled) coordinates.

    Returns
    -------
    best_x : array
        Best coordinates (unscaled).
    best_objective : float
    best_metrics : dict
    """
    import cma

    span = hi - lo
    es = cma.CMAEvolutionStrategy((x0 - lo) / span, sigma, {
        "bounds": [0.0, 1.0], "popsize": popsize, "seed": seed + 1, "verbose": -9})
    best = (x0, math.inf, {})
    t0 = time.perf_counter()
    gen = 0
    while time.perf_counter() - t0 < 60.0 * minutes and not es.stop():
        xs = es.ask()
        values = [lo + span * np.asarray(u) for u in xs]
        objective, metrics = evaluate([decode(v) for v in values], name)
        es.tell(xs, [min(o, 1e4) for o in objective])
        gen += 1
        i = int(np.argmin(objective))
        if objective[i] < best[1]:
            best = (values[i], objective[i], metrics[i])
            if on_best is not None:
                on_best(values[i])
        m = best[2]
        print(f"{name} gen {gen:3d} evals {evaluate.count:5d} {time.perf_counter() - t0:6.0f} s"
              f"  gen best {objective[i]:8.2f}  best {best[1]:7.2f} (v {m.get('mean_speed', 0):.3f}"
              f" m/s, f_s {m.get('slip_percent', 0):5.1f} %)", flush=True)
    return best


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, required=True, help="folder for log.csv and best_spec.json")
    p.add_argument("--minutes", type=float, nargs=2, default=(0.0, 14.0),
                   metavar=("DESIGN", "KERNELS"), help="wall time of each stage (0 skips it)")
    p.add_argument("--speed", type=float, default=0.28, help="mean forward speed below which "
                   "the objective is penalised (m/s)")
    p.add_argument("--max-joint-speed", type=float, default=1.04, help="rad/s the pattern may ask")
    p.add_argument("--episode-ms", type=int, default=10000)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--popsize", type=int, nargs=2, default=(10, 14), metavar=("DESIGN", "KERNELS"))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--frequency", type=float, default=None, help="replace the start's "
                   "gait frequency (Hz)")
    p.add_argument("--start", type=Path, default=None, help="start stage 2 from this graph "
                   "(.yml) or best_spec.json / design_spec.json (skips stage 1)")
    p.add_argument("--sigma", type=float, default=0.03, help="stage 2 step size (fraction "
                   "of each range)")
    p.add_argument("--robust", type=int, default=0, metavar="N",
                   help="score each candidate by its worst episode over the nominal one, "
                        "ground friction 0.7 and 0.9, torso +10 %% and N start poses with "
                        "0.05 rad of noise (0: nominal only)")
    return p.parse_args(argv)


def load_start(path: Path) -> CPGSpec:
    """A start spec from a controller graph (``.yml``) or a ``best_spec.json``,
    ``best_so_far.json`` or ``design_spec.json`` of a previous run."""
    from bagel.cpg import spec_from_graph

    if path.suffix == ".json":
        data = json.loads(path.read_text(encoding="utf-8"))["spec"]
        legs = [LegSpec(leg["name"], leg["offset"], leg["duty"], [
            JointSpec(j["name"], j["offset"], [KernelSpec(**k) for k in j["kernels"]])
            for j in leg["joints"]]) for leg in data.pop("legs")]
        return CPGSpec(legs=legs, **data)
    return spec_from_graph(bagel.load_graph(path))


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    ev = Evaluator(args.episode_ms, args.threads, args.speed, args.max_joint_speed,
                   args.out / "log.csv", args.robust)
    names = [d[0] for d in DESIGN]
    lo, hi, x0 = (np.array([d[i] for d in DESIGN]) for i in (1, 2, 3))
    if args.start is not None:
        spec = load_start(args.start)
    else:
        spec = design_spec(dict(zip(names, x0, strict=True)))
    if args.minutes[0] > 0 and args.start is None:
        bx, bo, _ = run_cma("design", x0, lo, hi,
                            lambda v: design_spec(dict(zip(names, v, strict=True))), ev,
                            args.minutes[0], args.popsize[0], 0.15, args.seed)
        spec = design_spec(dict(zip(names, bx, strict=True)))
        design = dict(zip(names, np.round(bx, 4).tolist(), strict=True))
        print("design best:", design, flush=True)
        (args.out / "design_spec.json").write_text(json.dumps(
            {"design": design, "objective": bo, "spec": asdict(spec)}, indent=1),
            encoding="utf-8")
    if args.frequency is not None:
        spec.frequency = float(args.frequency)
    if args.minutes[1] > 0:
        kx, klo, khi = kernel_vector(spec)
        kx = np.clip(kx, klo, khi)
        def decode(x: np.ndarray) -> CPGSpec:
            return limit_speed(spec_from_kernel_vector(x), args.max_joint_speed)

        def save(x: np.ndarray) -> None:  # so an interrupted run leaves its best
            (args.out / "best_so_far.json").write_text(
                json.dumps({"spec": asdict(decode(x))}, indent=1), encoding="utf-8")

        bx, bo, _ = run_cma("kernels", kx, klo, khi, decode, ev, args.minutes[1],
                            args.popsize[1], args.sigma, args.seed, on_best=save)
        spec = decode(bx)
    import locomotion_env as le

    report = {"spec": asdict(spec), "evaluations": ev.count}
    for ms in (10000, 30000):
        graph = controller_graph(spec)
        fitness, m = le.evaluate(graph, {"MaxTime": ms}, seed=0)
        report[f"episode_{ms // 1000}s"] = {"fitness": fitness, **{
            k: m.as_dict()[k] for k in ("mean_speed", "slip_percent", "f_t1", "f_t2",
                                        "collided", "lateral_deviation", "heading")}}
        print(f"{ms // 1000:2d} s episode: fitness {fitness:.2f}, "
              f"{report[f'episode_{ms // 1000}s']}", flush=True)
    report["max_pattern_speed"] = float(reference.max_joint_speed(spec).max())
    (args.out / "best_spec.json").write_text(json.dumps(report, indent=1), encoding="utf-8")
    bagel.save_graph(controller_graph(spec), args.out / "best.yml")
    return 0


if __name__ == "__main__":
    sys.exit(main())
