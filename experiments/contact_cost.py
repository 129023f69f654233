"""Cost of the default shift with the physical tooth contact against the model before it, in one run.

    python experiments/contact_cost.py [--old REV] [--rounds N] [--out DIR] [--json]

The revision before the physical contact model (``--old``, default :data:`BEFORE`: the last commit before the
roof/flank tooth pieces and their springs) is checked out into a temporary ``git worktree``; this checkout is the
new side. Each round runs, for both trees in turn (interleaved, so both see the same machine load), one subprocess
that imports that tree's ``nsamt_mj`` and times:

- the default shift of each strategy (``run_shift`` from the CLI's default angle with the per-step trace, as
  ``nsamt-mj shift`` runs it, the model compile included): CPU time of the process, and per physics step;
- MuJoCo alone replaying that shift's per-step controls on the closed loop's own model from its state after the
  first step (``mujoco.rollout``, one thread): CPU time per physics step, and the mean contact count.

Reported: the medians over the rounds, new/old ratios per shift and per step. Measure on a quiet machine; CPU time,
not wall time, so a busy machine inflates both sides less, but it still does (caches, turbo): compare ratios.

Writes ``contact_cost.json`` into ``--out`` (default ``<repo>/out/contact/``).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DEFAULT_OUT = REPO / "out" / "contact"
BEFORE = "a8577bd"
"""The parent of the commit that made every tooth contact a physical spring (roof and flank pieces, penalty-limit
soft contact, Coulomb hub friction, half-shafts)."""
STRATEGIES = ("conventional", "active")


def _worker() -> dict:
    """In the subprocess: time the default shift of each strategy with the ``nsamt_mj`` found first on sys.path."""
    import math

    import mujoco
    import numpy as np
    from mujoco import rollout

    import nsamt_mj
    from nsamt_mj.cli import DEFAULT_INITIAL_ANGLE_DEG
    from nsamt_mj.params import Params
    from nsamt_mj.shift import run_shift

    class Recorder:
        """Simulation 0's controls at every step, its state after the first step, and the closed loop's model."""

        def __init__(self, loop) -> None:
            self.model, self.ctrl, self.first = loop.model, [], None

        def on_tick(self, record) -> None:
            if not record.active[0]:
                return
            if self.first is None:
                self.first = (record.qpos[0, 0].copy(), record.qvel[0, 0].copy(), record.act[0, 0].copy(),
                              float(record.time_s[0]))
            self.ctrl.append(record.ctrl[0].copy())

    out: dict = {"package": str(Path(nsamt_mj.__file__).resolve().parent)}
    params = Params()
    for strategy in STRATEGIES:
        recorders: list[Recorder] = []

        def make(loop, recorders=recorders):
            recorders.append(Recorder(loop))
            return recorders

        c0, w0 = time.process_time(), time.perf_counter()
        run = run_shift(params, strategy, [math.radians(DEFAULT_INITIAL_ANGLE_DEG)], observers=make)
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
        rec = recorders[0]
        ctrl = np.concatenate(rec.ctrl)[1:]
        model = rec.model
        data = mujoco.MjData(model)
        data.qpos[:], data.qvel[:], data.act[:] = rec.first[0], rec.first[1], rec.first[2]
        data.time = rec.first[3]
        mujoco.mj_forward(model, data)
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        state = np.zeros((1, mujoco.mj_stateSize(model, spec)))
        mujoco.mj_getState(model, data, state[0], spec)
        nstep = len(ctrl)
        c1 = time.process_time()
        _, sensordata = rollout.rollout(model, data, state, ctrl[None])
        replay = time.process_time() - c1
        del sensordata
        ncon = []
        for k in range(0, nstep, 50):  # contact count along the shift, from a second replay sampled every 50 steps
            if k == 0:
                mujoco.mj_setState(model, data, state[0], spec)
            for j in range(k, min(k + 50, nstep)):
                data.ctrl[:] = ctrl[j]
                mujoco.mj_step(model, data)
            ncon.append(data.ncon)
        out[strategy] = {"shift_cpu_s": cpu, "shift_wall_s": wall, "steps": int(run.trace.nstep),
                         "shift_us_per_step": cpu / run.trace.nstep * 1e6, "replay_steps": nstep,
                         "replay_us_per_step": replay / nstep * 1e6, "ncon_mean": float(np.mean(ncon)),
                         "shift_time_s": float(run.metrics.shift_time_s[0])}
    return out


def _worktree(rev: str, where: Path) -> Path:
    """A detached worktree of ``rev`` whose ``nsamt_mj`` imports as installed (controllers/ and assets/ linked in)."""
    path = where / "old"
    subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", "-f", str(path), rev], check=True,
                   capture_output=True)
    for name in ("controllers", "assets"):
        link = path / "nsamt_mj" / name
        if not link.exists():
            link.symlink_to(Path("..") / name)
    return path


def _run_worker(tree: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(tree))
    res = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--worker"], cwd=tree, env=env,
                         capture_output=True, text=True, check=False)
    if res.returncode:
        raise RuntimeError(f"worker in {tree} failed:\n{res.stderr[-3000:]}")
    got = json.loads(res.stdout.strip().splitlines()[-1])
    if Path(got["package"]) != (tree / "nsamt_mj").resolve():
        raise RuntimeError(f"worker in {tree} imported {got['package']}")
    return got


def measure(old_rev: str = BEFORE, rounds: int = 3) -> dict:
    """Interleaved rounds old/new; medians and new/old ratios."""
    runs: dict[str, list[dict]] = {"old": [], "new": []}
    with tempfile.TemporaryDirectory(prefix="contact_cost_") as tmp:
        old = _worktree(old_rev, Path(tmp))
        try:
            for _ in range(rounds):
                for side, tree in (("old", old), ("new", REPO)):
                    runs[side].append(_run_worker(tree))
        finally:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(old)], check=False,
                           capture_output=True)
    keys = ("shift_cpu_s", "shift_us_per_step", "replay_us_per_step", "steps", "ncon_mean", "shift_time_s")
    summary: dict = {"old_rev": old_rev, "rounds": rounds, "load_average_1min": os.getloadavg()[0]}
    for strategy in STRATEGIES:
        row = {side: {k: statistics.median(r[strategy][k] for r in runs[side]) for k in keys} for side in runs}
        row["ratio"] = {k: row["new"][k] / row["old"][k] for k in ("shift_cpu_s", "shift_us_per_step",
                                                                   "replay_us_per_step")}
        summary[strategy] = row
    summary["runs"] = runs
    return summary


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--old", default=BEFORE, help=f"the revision to compare with (default {BEFORE})")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds (default 3)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        print(json.dumps(_worker()))
        return 0
    if args.rounds < 1:
        parser.error(f"--rounds {args.rounds} must be ≥ 1")
    result = measure(args.old, args.rounds)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "contact_cost.json").write_text(json.dumps(result, indent=2))
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"default shift, old = {args.old}, new = this checkout; medians of {args.rounds} interleaved rounds, "
          f"CPU time (load average {result['load_average_1min']:.1f})")
    for strategy in STRATEGIES:
        r = result[strategy]
        o, n, q = r["old"], r["new"], r["ratio"]
        print(f"{strategy:>12}: shift {o['shift_cpu_s']:.2f} → {n['shift_cpu_s']:.2f} s ({q['shift_cpu_s']:.2f}×), "
              f"{o['steps']:.0f} → {n['steps']:.0f} steps; per step closed loop {o['shift_us_per_step']:.1f} → "
              f"{n['shift_us_per_step']:.1f} µs ({q['shift_us_per_step']:.2f}×), MuJoCo replay "
              f"{o['replay_us_per_step']:.1f} → {n['replay_us_per_step']:.1f} µs ({q['replay_us_per_step']:.2f}×); "
              f"mean contacts {o['ncon_mean']:.1f} → {n['ncon_mean']:.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
