"""Why episodes end on one terrain: the termination term and contact body of each fall, and the robot's pose.

    .venv/bin/python benchmarks/fall_causes.py outputs/teacher/run/model_494.pt --kind discrete_blocks --difficulty 1

The same rollout as `evaluate scenario=blocks` (or fractal; 3 x 3 tiles, robots at the centre tile with random
headings, 0.5 m/s forward with the heading held, seed 1). At the step each robot first terminates it records
which terms fired, which termination bodies touched, the base pitch (positive: nose down), and the ground under
the trunk's front and rear ends against the ground under the base. Not a test; results go in docs/benchmarks.md.
"""

import argparse
import math
from collections import Counter

import numpy as np
import torch

from locomotion import math as lm
from locomotion.eval import scenarios
from locomotion.eval.rollout import FALL
from locomotion.learn.io.policy import load_checkpoint


def main():
    p = argparse.ArgumentParser()
    p.add_argument("checkpoint")
    p.add_argument("--kind", default="discrete_blocks")
    p.add_argument("--difficulty", type=float, default=1.0)
    p.add_argument("--envs", type=int, default=64)
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--layout", type=int, default=7, help="the layout seed (evaluate: 7-11)")
    p.add_argument("--half-length-m", type=float, default=0.19, help="trunk front/rear from the base (Go1 0.188)")
    a = p.parse_args()
    torch.set_num_threads(2)
    policy, cfg = load_checkpoint(a.checkpoint)
    m, seed = a.envs, 1
    env = scenarios._make_env(
        cfg,
        m,
        scenarios._tile_cfg(cfg, a.kind, a.difficulty, tiles=3, seed=a.layout),
        duration_s=a.seconds,
        seed=seed,
        threads=0,
    )
    g = torch.Generator().manual_seed(seed)  # as scenarios._survive draws them
    yaw = (2 * torch.rand(m, generator=g) - 1) * math.pi
    env.place(torch.arange(m), torch.as_tensor(env.terrain.origins_w[1, 1, :2], dtype=torch.float32).repeat(m, 1), yaw)

    bodies = list(cfg.robot.termination_contact_bodies)
    hits, pose = {}, {}

    def recording(name, func):
        def term(e, **params):
            hits[name] = func(e, **params).clone()
            if name == "illegal_contact":  # the pre-reset state, once per step
                s = e.state
                b = s.base_pos_w.numpy()
                y = lm.yaw_from_quat(s.base_quat_w).numpy()
                dx, dy = a.half_length_m * np.cos(y), a.half_length_m * np.sin(y)
                under = e.terrain.height_at(b[:, 0], b[:, 1])
                pose["contact"] = s.termination_contact.clone()
                pose["pitch_deg"] = np.degrees(np.arcsin(np.clip(s.projected_gravity_b[:, 0].numpy(), -1, 1)))
                pose["front_minus_base_m"] = e.terrain.height_at(b[:, 0] + dx, b[:, 1] + dy) - under
                pose["rear_minus_base_m"] = e.terrain.height_at(b[:, 0] - dx, b[:, 1] - dy) - under
            return hits[name]

        return term

    tm = env.termination_manager
    tm.terms = [(n, recording(n, f), t, prm) for n, f, t, prm in tm.terms]
    records = {}

    def on_step(e, k):  # called before step k; the previous step's hits are in `hits`
        if not hits:
            return
        ended = hits.get("illegal_contact", torch.zeros(m, dtype=torch.bool))
        for name in ("bad_orientation", "out_of_terrain"):
            ended = ended | hits.get(name, torch.zeros(m, dtype=torch.bool))
        for i in torch.nonzero(ended).flatten().tolist():
            if i in records:
                continue
            cause = [n for n in ("illegal_contact", "bad_orientation", "out_of_terrain") if hits[n][i]]
            cause += [bodies[j] for j in torch.nonzero(pose["contact"][i]).flatten().tolist()]
            records[i] = (
                " + ".join(cause),
                pose["pitch_deg"][i],
                pose["front_minus_base_m"][i],
                pose["rear_minus_base_m"][i],
                k * e.step_dt,
            )

    o = scenarios.rollout(env, policy, yaw, speed_m_s=0.5, duration_s=a.seconds, on_step=on_step)
    fell = o.end_cause == FALL
    print(f"{a.kind} difficulty {a.difficulty:g}: {int(fell.sum())} of {m} fell ({len(records)} with a recorded cause)")
    print(
        "| cause | falls | median pitch (deg, + nose down) | front over higher ground | median front / rear ground "
        "minus the base's (cm) | median time (s) |"
    )
    print("|---|---|---|---|---|---|")
    for cause, n in Counter(r[0] for r in records.values()).most_common():
        rs = [r for r in records.values() if r[0] == cause]
        higher = sum(r[2] > r[3] + 0.02 for r in rs)
        front, rear = (100 * np.median([r[j] for r in rs]) for j in (2, 3))
        print(
            f"| {cause} | {n} | {np.median([r[1] for r in rs]):.0f} | {higher} of {n} | {front:+.0f} / {rear:+.0f} | "
            f"{np.median([r[4] for r in rs]):.1f} |"
        )


if __name__ == "__main__":
    main()
