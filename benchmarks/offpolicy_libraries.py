"""Soft Actor-Critic from three libraries (stable-baselines3, skrl, torchrl) on the gymnasium vector env.

    .venv/bin/python benchmarks/offpolicy_libraries.py --all                      # the three, one after the other
    .venv/bin/python benchmarks/offpolicy_libraries.py --library sb3              # or skrl, torchrl
    .venv/bin/python benchmarks/offpolicy_libraries.py --all --num-envs 1024 --gradient-steps 4 --minutes 20
    MUJOCO_GL=egl nice -n 19 .venv/bin/python benchmarks/offpolicy_libraries.py --library sb3 --num-envs 8 \\
        --batch-size 64 --minutes 0.2 --threads 1 --buffer-size 10000 --out /tmp/ol.jsonl   # a smoke run

Go1 velocity task, `locomotion.gym_env.make_vector(..., autoreset_mode="same_step", array_type="torch")` for
training (the true last observation of an ended episode comes in info["final_obs"]; every library bootstraps
through time-outs, `truncated`, and not through falls, `terminated`). No RL algorithm is written here: the
loss, the target-network update and the entropy tuning are each library's own SAC; this driver and
benchmarks/offpolicy/ (harness.py: the Face, the statistics, the evaluation, the phases; one runner per
library: sb3_sac.py, skrl_sac.py, torchrl_sac.py) are the glue.

The same settings for every library, from the flags: num_envs, batch size, gradient steps per batched env step
(each batched step adds num_envs transitions, so the update-to-data ratio per transition is
gradient_steps / num_envs), buffer size, lr (actor, critic and entropy coefficient, Adam), gamma, tau, MLPs
[256, 256] with ReLU for the actor and each of the two critics, a state-dependent log-std clamped to [-20, 2],
the entropy coefficient learned from --ent-coef-init towards the target entropy -dim(A), Q loss MSE,
uniform sampling with replacement, no observation or reward normalization, CPU, --threads torch threads and
--threads MuJoCo threads. Every library sees the same action space, [-1, 1]^12, mapped affinely onto the env's
box (the joint range in action units, 7 to 21 units wide) by the `Face` wrapper (harness.py; `--action-map centered`:
0 is the default pose instead of the box centre), so that the entropy target means the same spread for all
three (on the raw box, torchrl's TanhNormal(low, high) counts the box's log-volume in its log-prob, SB3 does not,
and skrl's Gaussian lives in raw units); the same wrapper counts episodes, so returns and lengths are measured
one way.

Phases, per library (one JSON line appended to --out, and a printed table):
1. warm-up = the collection benchmark: max(ceil(--warmup / num_envs), 20) batched steps of uniform random
   actions through the library's own collection path (action sampling, its env wrapper, storing in its replay
   buffer); env-steps/s timed after the first 2 steps. Learning starts after it (no update before).
2. updates benchmark: --bench-updates gradient updates only, on that buffer; updates/s.
3. training: --minutes of wall clock (setup, phases 1-2 and the evaluation not counted), stochastic actions,
   --gradient-steps updates after every batched step. Reported: env steps and updates (in training and in
   total), the mean return and length of the last 100 episodes ended during training.
4. evaluation: the library's deterministic actor (tanh of the Gaussian mean for sb3/torchrl, the mean for skrl)
   for --eval-seconds of sim time on a fresh GymVectorEnv (next_step autoreset, num_envs envs): mean
   ||v_xy command - v_xy measured||_2 (m/s, base frame, from `gv.env.command.vel` and
   `gv.env.state.base_lin_vel_b`, env-steps of an episode's first and last step left out, as the env has
   already started over there), the mean commanded speed ||v_xy command|| beside it (what standing still
   scores), and the fall rate (terminated count / num_envs).

Wiring:
- sb3: `SB3VecEnv` (sb3_sac.py) is a stable_baselines3 VecEnv over the Face: numpy views, one info dict per env with
  "terminal_observation" and "TimeLimit.truncated" on ended episodes; SAC("MlpPolicy") with train_freq=1 step,
  model.learn() with a wall-clock callback; ReplayBuffer(handle_timeout_termination=True).
- skrl: skrl.envs.wrappers.torch.wrap_env(Face, wrapper="gymnasium"); SAC with SAC_CFG, RandomMemory
  (replacement=True), GaussianMixin actor / DeterministicMixin critics; a 15-line loop around agent.act /
  record_transition / post_interaction (what SequentialTrainer.train does) because the trainer runs a fixed
  number of timesteps and stores the returned observation as next_observations, which at a same_step reset is
  the next episode's first one (next_step instead would store a junk transition from the last observation to
  the next episode's first one); the loop passes info["final_obs"] for the ended envs. skrl's SAC is a Gaussian
  without tanh squashing (log-prob without the tanh correction): its actor's mean is tanh-bounded and its samples
  may leave [-1, 1] (the Face clips them to the box).
- torchrl: GymWrapper(Face) (+ its VecGymEnvTransform for the final observations) in a Collector(frames_per_batch=
  num_envs, init_random_frames=warm-up); ProbabilisticActor + TanhNormal, two ValueOperator critics; SACLoss
  (loss_function="l2", TD(0) with gamma), SoftUpdate(tau), TensorDictReplayBuffer(LazyTensorStorage); the update is
  the one of torchrl's SAC example (sum of the three losses, one backward, actor/critic/alpha Adam steps, target
  update). The Face drops info["obs_groups"]: GymWrapper's automatic info reader fails on that nested dict.
Not a test; CPU by default (--device). Numbers go in docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import time
import traceback
import uuid
from typing import Any

import numpy as np
import torch
from offpolicy import sb3_sac, skrl_sac, torchrl_sac
from offpolicy.harness import HIDDEN, LIBRARIES, Clock, warmup_steps

RUNNERS = {"sb3": sb3_sac.run, "skrl": skrl_sac.run, "torchrl": torchrl_sac.run}


def settings(a) -> dict:
    keys = (
        "num_envs batch_size gradient_steps buffer_size lr gamma tau minutes threads warmup bench_updates "
        "eval_seconds ent_coef_init action_map action_bound override seed device"
    )
    return {k: getattr(a, k) for k in keys.split()} | {"hidden": list(HIDDEN), "warmup_batched_steps": warmup_steps(a)}


def run_one(a) -> dict:
    torch.set_num_threads(a.threads)
    random.seed(a.seed)
    np.random.seed(a.seed)
    torch.manual_seed(a.seed)
    row: dict[str, Any] = {"library": a.library, "run_id": a.run_id, "time": time.strftime("%Y-%m-%dT%H:%M:%S")}
    row |= {"settings": settings(a), "torch_threads": torch.get_num_threads()}
    clock = Clock()
    t = time.perf_counter()
    try:
        row |= RUNNERS[a.library](a, clock)
        row["ok"] = True
    except Exception as e:  # report and go on: the table says which library could not run and why
        traceback.print_exc()
        row |= {"ok": False, "error": f"{type(e).__name__}: {e}"}
    row |= clock.out | {"wall_s": time.perf_counter() - t}
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "a") as f:
        f.write(json.dumps(row) + "\n")
    return row


def fmt(x, spec: str) -> str:
    return "-" if x is None else format(x, spec)


def print_table(rows: list[dict]) -> None:
    cols = [
        ("library", "library", "s"),
        ("collect env-steps/s", "collect_env_steps_per_s", ",.0f"),
        ("updates/s", "updates_per_s", ",.1f"),
        ("train env steps", "train_env_steps", ","),
        ("train updates", "train_updates", ","),
        ("train env-steps/s", "train_env_steps_per_s", ",.0f"),
        ("ep return", "ep_return_mean", ".3f"),
        ("ep len", "ep_len_mean", ".1f"),
        ("track err xy m/s", "track_err_xy", ".3f"),
        ("cmd xy m/s", "cmd_xy_mean", ".3f"),
        ("fall rate", "fall_rate", ".2f"),
    ]
    print("| " + " | ".join(c[0] for c in cols) + " |")
    print("|" + "---|" * len(cols))
    for r in rows:
        if not r.get("ok"):
            print(f"| {r['library']} | FAILED: {r.get('error')} |")
            continue
        print("| " + " | ".join(fmt(r.get(k), s) for _, k, s in cols) + " |")
    if rows and rows[0].get("settings"):
        print("settings:", json.dumps(rows[0]["settings"]))


def run_all(a, argv: list[str]) -> list[dict]:
    """Each library in its own subprocess (fresh memory and torch state), then the table of this run's lines."""
    child = [x for x in argv if x != "--all"]
    for lib in LIBRARIES:
        print(f"== {lib}", flush=True)
        rc = subprocess.call(
            [sys.executable, os.path.abspath(__file__), *child, "--library", lib, "--run-id", a.run_id]
        )
        if rc != 0:
            print(f"{lib}: exit status {rc}", flush=True)
    rows = []
    if os.path.exists(a.out):
        with open(a.out) as f:
            rows = [r for r in map(json.loads, f) if r.get("run_id") == a.run_id]
    for lib in LIBRARIES:
        if not any(r["library"] == lib for r in rows):
            rows.append({"library": lib, "ok": False, "error": "the subprocess wrote no result (crashed?)"})
    return sorted(rows, key=lambda r: LIBRARIES.index(r["library"]))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--library", choices=LIBRARIES)
    g.add_argument("--all", action="store_true", help="the three libraries, one subprocess each")
    p.add_argument("--num-envs", type=int, default=256)
    p.add_argument("--batch-size", type=int, default=4096)
    p.add_argument("--gradient-steps", type=int, default=1, help="updates per batched env step (num_envs transitions)")
    p.add_argument("--buffer-size", type=int, default=1_000_000, help="transitions")
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--gamma", type=float, default=0.99)
    p.add_argument("--tau", type=float, default=0.005)
    p.add_argument("--minutes", type=float, default=10.0, help="wall-clock training budget")
    p.add_argument("--threads", type=int, default=2, help="torch threads and MuJoCo threads")
    p.add_argument("--warmup", type=int, default=5000, help="random transitions before learning (>= 20 batched steps)")
    p.add_argument("--bench-updates", type=int, default=50, help="updates in the timed updates-only phase")
    p.add_argument("--eval-seconds", type=float, default=10.0, help="sim time of the deterministic evaluation")
    p.add_argument("--ent-coef-init", type=float, default=1.0, help="initial entropy coefficient (then learned)")
    p.add_argument("--action-map", choices=("box", "centered"), default="box", help="[-1, 1] -> env actions")
    p.add_argument("--action-bound", type=float, default=None, help="centered: |action| <= this (action units)")
    p.add_argument("--override", action="append", default=[], help="env config key=value (repeatable)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--device", default="cpu")
    p.add_argument("--out", default="outputs/offpolicy_libraries.jsonl", help="JSON lines, appended")
    p.add_argument("--run-id", default=None, help=argparse.SUPPRESS)
    a = p.parse_args()
    a.run_id = a.run_id or uuid.uuid4().hex[:12]
    rows = run_all(a, sys.argv[1:]) if a.all else [run_one(a)]
    print_table(rows)
    if not all(r.get("ok") for r in rows):
        sys.exit(1)


if __name__ == "__main__":
    main()
