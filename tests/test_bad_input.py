"""Bad configs fail before simulation: exit code 2 and one line naming the key."""
import subprocess
import sys
from pathlib import Path

import pytest

from locomotion.errors import ConfigError
from locomotion.envcfg import make_env_cfg

ROOT = Path(__file__).resolve().parents[1]
TRAIN = [sys.executable, "-m", "locomotion.apps.train"]

BAD_OVERRIDES = [
    (["robot=nosuchbot"], "robot"),
    (["task.rewards.tracking_lin_vel.wieght=1.0"], "wieght"),
    (["num_envs=abc"], "num_envs"),
    (["num_envs=-4"], "num_envs"),
    (["task.commands.lin_vel_x=[1.0,-1.0]"], "task.commands.lin_vel_x"),
    (["+task.rewards.not_a_term.weight=1.0"], "task.rewards.not_a_term: unknown term 'not_a_term'"),
    (["+task.rewards.stand_still.wieght=-0.5"], "task.rewards.stand_still.wieght"),
    (["+task.rewards.feet_air_time.params.target=0.5"],
     "task.rewards.feet_air_time.params.target: feet_air_time takes no such parameter; it takes: target_s"),
    (["sim.decimation=0"], "sim.decimation"),
    (["resume=/nonexistent/model_1.pt"], "resume"),
    (["algo.ppo.learnin_rate=1e-3"], "algo.ppo.learnin_rate"),
    (["task.actions.kind=telepathy"], "task.actions.kind"),
    (["task=nosuchtask"], "task"),
    (["algo.ppo.num_mini_batches=0"], "algo.ppo.num_mini_batches"),
    (["task.episode_length_s=0"], "task.episode_length_s"),
    (["task.commands.standing_fraction=1.5"], "task.commands.standing_fraction"),
    (["task.commands.turn_in_place_min_rad_s=-0.5"], "task.commands.turn_in_place_min_rad_s"),
    (["task.actions.clip=-1"], "task.actions.clip"),
    (["terrain=stairs", "terrain.horizontal_scale_m=0"], "terrain.horizontal_scale_m"),
    (["terrain=stairs", "terrain.params.pyramid_stairs.step_height_min_m=-0.1"],
     "terrain.params.pyramid_stairs.step_height_min_m"),
    (["terrain=rough", "+terrain.proportions.lava=0.5"], "terrain.proportions.lava"),
    (["task.observations.policy.terms.joint_vel.noise=-1"], "task.observations.policy.terms.joint_vel.noise"),
    (["+task.observations.policy.terms.joint_vel.history_length=-1"],
     "task.observations.policy.terms.joint_vel.history_length: must be an integer in [0, 50], got -1"),
    (["+task.observations.policy.terms.joint_vel.history_length=2.5"],
     "task.observations.policy.terms.joint_vel.history_length"),
    (["+task.observations.policy.terms.joint_vel.histroy_length=3"],
     "task.observations.policy.terms.joint_vel.histroy_length"),
    (["+task.events.kick.func=no_such_module_xyz.kick"], "task.events.kick: cannot import 'no_such_module_xyz'"),
    (["+curriculum.terms.level.func=not_a_term"], "curriculum.terms.level: unknown term 'not_a_term'"),
    (["algo.actor_hidden_dims=[]"], "algo.actor_hidden_dims"),
    (["max_iterations=0"], "max_iterations"),
    (["hydra.run.dir={tmp}/a_file/run"], "hydra.run.dir"),  # under a regular file: unwritable even for root
    (["sim.timestep_s=-0.005"], "sim.timestep_s"),
    # learner settings, each against its declared bound (locomotion/errors.py Bound)
    (["algo.ppo.gamma=1.5"], "algo.ppo.gamma: must be a number in [0, 1], got 1.5"),
    (["algo.ppo.lam=-0.1"], "algo.ppo.lam: must be a number in [0, 1]"),
    (["algo.ppo.learning_rate=0"], "algo.ppo.learning_rate: must be a number > 0"),
    (["algo.ppo.entropy_coef=nan"], "algo.ppo.entropy_coef"),
    (["algo.ppo.num_learning_epochs=2.5"], "algo.ppo.num_learning_epochs: must be an integer >= 1"),
    (["algo.ppo.schedule=cosine"], "algo.ppo.schedule: unknown 'cosine'; known: adaptive, fixed"),
    (["algo.init_noise_std=inf"], "algo.init_noise_std"),
    (["+algo.ppo.not_a_ppo_key=1"], "algo.ppo.not_a_ppo_key: not a setting of rsl_rl's PPO"),
    (["task.commands.lin_vel_x=[0,.nan]"], "task.commands.lin_vel_x"),
]


def _prechecked(overrides, tmp_path):
    """The CLI's own precheck, in-process: (exit code, stderr lines)."""
    from locomotion.apps._cli import precheck
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import expand_term_overrides, register_schemas
    register_schemas()
    with pytest.raises(SystemExit) as e:
        precheck("train", expand_term_overrides(overrides), validate_train)
        raise SystemExit(0)  # the precheck passed: no error to see
    return e.value.code


@pytest.mark.parametrize("overrides,key", BAD_OVERRIDES)
def test_bad_override_exits_2_with_one_line_before_anything_is_built(overrides, key, tmp_path, capsys):
    (tmp_path / "a_file").write_text("not a directory")
    overrides = [o.replace("{tmp}", str(tmp_path)) for o in overrides]
    if not any(o.startswith("hydra.run.dir=") for o in overrides):
        overrides.append(f"hydra.run.dir={tmp_path}/run")
    assert _prechecked(overrides, tmp_path) == 2
    lines = [line for line in capsys.readouterr().err.strip().splitlines() if line.strip()]
    assert len(lines) == 1, lines
    assert lines[0].startswith("error:") and key in lines[0], lines[0]
    assert not (tmp_path / "run").exists()  # nothing was built


def test_a_good_override_passes_the_precheck(tmp_path, capsys):
    assert _prechecked(["num_envs=64", f"hydra.run.dir={tmp_path}/run"], tmp_path) == 0
    assert capsys.readouterr().err == ""


@pytest.mark.parametrize("overrides,key", [(["task.rewards.tracking_lin_vel.wieght=1.0"], "wieght"),
                                           (["sim.decimation=0"], "sim.decimation")])
def test_the_command_line_exits_2_with_one_line(overrides, key, tmp_path):
    """Two of the cases above through a real `train` process: what a user sees."""
    p = subprocess.run(TRAIN + overrides + [f"hydra.run.dir={tmp_path}/run"], cwd=ROOT, capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    lines = [line for line in p.stderr.strip().splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error:") and key in lines[0], p.stderr
    assert "Traceback" not in p.stderr and not (tmp_path / "run").exists()


def test_checkpoint_of_another_robot_is_refused(tmp_path):
    import torch
    ckpt = tmp_path / "other.pt"
    torch.save({"actor_state_dict": {}, "iter": 0, "infos": {"config": {"robot": {"name": "anymal_c"}}}}, ckpt)
    p = subprocess.run(TRAIN + [f"init_from={ckpt}", f"hydra.run.dir={tmp_path}/run"], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and "init_from" in p.stderr and "anymal_c" in p.stderr, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1


def test_validate_names_the_bad_key():
    from locomotion.envcfg import validate_env
    cfg = make_env_cfg()
    cfg.task.reset.yaw_rad = [1.0, 0.0]
    with pytest.raises(ConfigError, match=r"task.reset.yaw_rad: min 1.0 > max 0.0"):
        validate_env(cfg)


def test_missing_body_lists_the_names_the_model_has():
    from locomotion.env import LocomotionEnv
    cfg = make_env_cfg(num_envs=2)
    cfg.robot.foot_bodies = ["FR_foot", "FL_foot", "RR_foot", "XX_foot"]
    with pytest.raises(ConfigError) as e:
        LocomotionEnv(cfg)
    msg = str(e.value)
    assert msg.startswith("robot.foot_bodies") and "XX_foot" in msg and "RL_foot" in msg and "\n" not in msg


def test_unmatched_gain_pattern_is_an_error():
    from locomotion.env import LocomotionEnv
    cfg = make_env_cfg(num_envs=2)
    cfg.robot.kp = {".*_hip_joint": 35.0}
    with pytest.raises(ConfigError, match="robot.kp"):
        LocomotionEnv(cfg)
