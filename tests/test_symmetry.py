"""algo.symmetry: the left-right mirror of observations and actions (locomotion/learn/ppo/symmetry.py)."""

import numpy as np
import pytest
import torch

from locomotion.errors import ConfigError
from locomotion.learn.ppo import symmetry as sym

ROBOTS = ["go1", "go2", "a1", "aliengo", "anymal_c", "spot", "hexapod"]
SMALL = ["num_envs=2", "sim.num_threads=1"]
TASKS = {
    "flat": [],
    "teacher": ["+experiment=teacher_rough", "terrain.num_rows=2", "terrain.num_cols=4", "terrain.tile_size_m=4.0"],
}
# the teacher's terms (histories, contact forces, normals, leg contacts, heights) on a plane, no randomization
TEACHER_ON_PLANE = ["+experiment=teacher_rough", "terrain=flat", "randomization=none"]
# and a payload off the base's x-z plane, observed by both groups (env 1's sits at -y: _mirrored_payloads)
PAYLOAD_ON_PLANE = [
    *TEACHER_ON_PLANE,
    "randomization.payload_mass_kg=[3,3]",
    "randomization.payload_inertia_kg_m2=[0.005,0.005]",
    "randomization.payload_x_m=[0.05,0.05]",
    "randomization.payload_y_m=[-0.04,0.04]",
    "+task.observations.policy.terms.payload_estimate.params.noise_fraction=0",
    "+task.observations.critic.terms.payload_params={}",
]
EVOLVING = {"flat": ["randomization=none"], "teacher_on_plane": TEACHER_ON_PLANE, "payload_on_plane": PAYLOAD_ON_PLANE}
ABDUCTION = ("hip_joint", "HAA", "coxa_joint")  # the joints about the base's x (or z): their sign flips


def make_env(robot: str, extra: list[str]):
    from locomotion.env import LocomotionEnv
    from locomotion.schemas import make_train_cfg

    return LocomotionEnv(make_train_cfg([f"robot={robot}", *SMALL, *extra]))


@pytest.mark.parametrize("robot", ROBOTS)
def test_joint_partners_and_signs_from_the_model(robot):
    from locomotion.envcfg import to_typed
    from locomotion.robot import build_scene
    from locomotion.schemas import make_train_cfg

    cfg = to_typed(make_train_cfg([f"robot={robot}"]))
    model, info = build_scene(cfg.robot, cfg.sim)
    m = sym.RobotMirror.build(model, info, cfg.robot)
    names = info.joint_names
    for j, p in enumerate(m.joint_perm.tolist()):
        assert names[p] != names[j] and names[p].endswith(names[j].split("_", 1)[1])  # the other side's same joint
        assert m.joint_sign[j] == (-1.0 if names[j].endswith(ABDUCTION) else 1.0), names[j]
    assert sorted(m.foot_perm.tolist()) == list(range(info.num_legs))
    assert not any(i == p for i, p in enumerate(m.foot_perm.tolist()))


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("robot", ROBOTS)
def test_mirror_twice_is_identity(robot, task):
    env = make_env(robot, TASKS[task])
    for _ in range(2):
        env.step(torch.rand(env.num_envs, env.num_actions) * 2 - 1)
    obs, actions = env.get_observations(), torch.randn(env.num_envs, env.num_actions)
    m = sym.mirror_of(env)
    twice = m.observations(m.observations(obs))
    for g in obs.keys():
        assert torch.equal(twice[g], obs[g]), g
        assert not torch.equal(m.observations(obs)[g], obs[g]), g  # it does move something
    assert torch.equal(m.actions(m.actions(actions)), actions)
    aug_obs, aug_actions = sym.augment(env, obs=obs, actions=actions)
    assert aug_obs is not None and aug_actions is not None
    assert aug_obs.batch_size[0] == aug_actions.shape[0] == 2 * env.num_envs
    assert torch.equal(aug_obs["policy"][: env.num_envs], obs["policy"])
    assert sym.augment(env, obs=None, actions=actions)[0] is None


def _mirrored_state(env, qpos: torch.Tensor, qvel: torch.Tensor, *, m: sym.Mirror):
    """The reflection y -> -y of a state: base y, orientation (w, -x, y, -z), world linear velocity
    (x, -y, z), body angular velocity (-x, y, -z), joints by the mirror's permutation and signs."""
    info = env.info
    b, v = info.base_qpos_adr, info.base_qvel_adr
    qp, qv = qpos.clone(), qvel.clone()
    qp[:, b + 1] *= -1
    qp[:, b + 3 : b + 7] *= torch.tensor([1.0, -1.0, 1.0, -1.0], dtype=qp.dtype)
    qv[:, v + 1] *= -1
    qv[:, v + 3 : v + 6] *= torch.tensor([-1.0, 1.0, -1.0], dtype=qv.dtype)
    qp[:, info.qpos_adr] = m.actions(qpos[:, info.qpos_adr].float()).double()  # joints mirror as actions do
    qv[:, info.qvel_adr] = m.actions(qvel[:, info.qvel_adr].float()).double()
    return qp, qv


def _pose(env, gen: torch.Generator):
    """A standing state with some tilt, joint offsets and velocities (one env's qpos, qvel)."""
    info = env.info
    b, v = info.base_qpos_adr, info.base_qvel_adr
    qpos, qvel = env.sim.qpos[:1].clone(), torch.zeros_like(env.sim.qvel[:1])
    rnd = lambda *s: torch.rand(*s, generator=gen, dtype=torch.float64) * 2 - 1
    qpos[:, b : b + 3] = torch.tensor([0.1, 0.2, info.init_base_height_m], dtype=torch.float64)
    quat = torch.tensor([1.0, 0.03, -0.05, 0.2], dtype=torch.float64)
    qpos[:, b + 3 : b + 7] = quat / quat.norm()
    qpos[:, info.qpos_adr] = torch.as_tensor(info.default_joint_pos) + 0.15 * rnd(info.num_joints)
    qvel[:, v : v + 6] = 0.3 * rnd(6)
    qvel[:, info.qvel_adr] = rnd(info.num_joints)
    return qpos, qvel


def _mirrored_payloads(lo_hi, shape, gen):
    """Each range drawn for two envs as (hi, lo): the payload's y is +0.04 m on env 0 and -0.04 m on env 1."""
    return torch.linspace(float(lo_hi[1]), float(lo_hi[0]), 2) if shape == 2 else torch.full((shape,), float(lo_hi[1]))


@pytest.mark.parametrize("task", EVOLVING)
@pytest.mark.parametrize("robot", ROBOTS)
def test_a_mirrored_state_evolves_into_the_mirror_image(robot, task, monkeypatch):
    """Env 1 starts as the mirror of env 0 and gets the mirrored actions: its observations stay the mirror of
    env 0's through contacts and PD (this is what proves the joint signs, not only their round trip)."""
    from locomotion import env as env_module
    from locomotion.robot import build_scene
    from locomotion.state import EnvState
    from locomotion.terms import randomization

    def symmetric_base(*args, **kwargs):  # Go1's trunk centre of mass is 4.5 mm left of its x-z plane
        model, info = build_scene(*args, **kwargs)
        model.body_ipos[info.base_body_id, 1] = 0.0
        return model, info

    monkeypatch.setattr(env_module, "build_scene", symmetric_base)
    if task == "payload_on_plane":
        monkeypatch.setattr(randomization, "_uniform", _mirrored_payloads)
    env = make_env(robot, EVOLVING[task])
    if task == "payload_on_plane":
        assert env.randomization is not None
        torch.testing.assert_close(env.randomization.payload[:, 5], torch.tensor([0.04, -0.04]))
    env.set_observation_noise(False)
    m = sym.mirror_of(env)
    gen = torch.Generator().manual_seed(3)
    qpos, qvel = _pose(env, gen)
    mq, mv = _mirrored_state(env, qpos, qvel, m=m)
    env.sim.reset(np.arange(2), torch.cat([qpos, mq]), torch.cat([qvel, mv]))
    env.state = EnvState.read(env.sim, env.info, prev_joint_vel=None, dt_policy=env.step_dt)
    env.obs_manager.restart_histories(torch.arange(2))  # histories start from this state
    env.obs_manager.update(env)
    env.command.set(torch.tensor([[0.6, 0.3, 0.5], [0.6, -0.3, -0.5]]))
    env.command.heading_rad[:] = torch.tensor([0.4, -0.4])  # the teacher steers to a heading
    for _ in range(6):
        a = 0.5 * (torch.rand(1, env.num_actions, generator=gen) * 2 - 1)
        obs, _, done, _ = env.step(torch.cat([a, m.actions(a)]))
        assert not done.any()
        mirrored = m.observations(obs[:1])
        for g in obs.keys():
            torch.testing.assert_close(obs[g][1], mirrored[g][0], atol=1e-4, rtol=1e-4, msg=str(g))
    # and a state is not its own mirror: the test can fail
    assert not torch.allclose(obs["policy"][0], obs["policy"][1], atol=1e-2)


class _Slope:
    """A terrain whose height depends on x and y (the star scan's point permutation shows)."""

    def __init__(self, flip: bool):
        self.k = -1.0 if flip else 1.0

    def height_at(self, x, y):
        return 0.3 * x + 0.5 * self.k * y + 0.2 * (self.k * y) ** 2


def test_the_star_and_grid_scans_mirror_with_the_terrain():
    from locomotion.sensors.height_scan import GridScanner, StarScanner

    gen = torch.Generator().manual_seed(0)
    feet = torch.rand(3, 4, 3, generator=gen)
    quat = torch.nn.functional.normalize(torch.rand(3, 4, generator=gen) - 0.5, dim=1)
    m_feet, m_quat = feet * torch.tensor([1.0, -1.0, 1.0]), quat * torch.tensor([1.0, -1.0, 1.0, -1.0])
    foot_perm = torch.tensor([1, 0, 3, 2])
    star = StarScanner()
    p = sym.point_perm(star.offsets)
    a = star.scan(_Slope(False), feet, quat).view(3, 4, -1)
    b = star.scan(_Slope(True), m_feet[:, foot_perm], m_quat).view(3, 4, -1)
    torch.testing.assert_close(b, a[:, foot_perm][..., p], atol=1e-5, rtol=0)
    grid = GridScanner()
    a, b = grid.scan(_Slope(False), feet[:, 0], quat), grid.scan(_Slope(True), m_feet[:, 0], m_quat)
    torch.testing.assert_close(b, a[:, sym.point_perm(grid.offsets)], atol=1e-5, rtol=0)


def test_a_term_without_a_rule_is_refused_in_one_line():
    from locomotion.envcfg import to_typed
    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg(
        ["algo.symmetry.enabled=true", "+task.observations.policy.terms.mine.func=locomotion.math:wrap_to_pi"]
    )
    with pytest.raises(ConfigError) as e:
        sym.rsl_rl_symmetry_cfg(to_typed(cfg))
    assert str(e.value).startswith("task.observations.policy.terms.mine:") and "\n" not in str(e.value)
    with pytest.raises(ConfigError, match="algo.symmetry.enabled: actions 'cpg' have no mirror"):
        sym.rsl_rl_symmetry_cfg(to_typed(make_train_cfg(["algo.symmetry.enabled=true", "task.actions.kind=cpg"])))


def test_switched_on_it_reaches_rsl_rl_and_off_it_does_not():
    from locomotion.envcfg import to_typed
    from locomotion.learn.ppo.ppo import rsl_rl_cfg
    from locomotion.schemas import make_train_cfg

    assert "symmetry_cfg" not in rsl_rl_cfg(to_typed(make_train_cfg(["algo.symmetry.enabled=false"])))["algorithm"]
    on = rsl_rl_cfg(to_typed(make_train_cfg(["algo.symmetry.enabled=true", "algo.symmetry.use_mirror_loss=true"])))
    assert on["algorithm"]["symmetry_cfg"] == {
        "use_data_augmentation": True,
        "use_mirror_loss": True,
        "mirror_loss_coeff": 0.0,
        "data_augmentation_func": sym.AUGMENT_FUNC,
    }


def test_auto_is_on_where_everything_mirrors_and_off_with_the_reason_elsewhere():
    """The default recipe (conf/algo/ppo_fast.yaml) mirrors Go1; another action space, a user term or SAC
    turns it off instead of stopping the run, and says why; true still refuses them."""
    from locomotion.envcfg import to_typed
    from locomotion.learn.ppo.ppo import rsl_rl_cfg, validate_train
    from locomotion.schemas import make_train_cfg

    default = to_typed(make_train_cfg([]))
    assert default.algo.symmetry.enabled == "auto"
    assert sym.resolve(default) == (True, "on (auto)")
    assert rsl_rl_cfg(default)["algorithm"]["symmetry_cfg"]["data_augmentation_func"] == sym.AUGMENT_FUNC
    for overrides, reason in (
        (["task.actions.kind=cpg"], "actions 'cpg' have no mirror"),
        (["+task.observations.policy.terms.mine.func=locomotion.math:wrap_to_pi"], "terms.mine: has no mirror rule"),
        (["algo=sac", "algo.symmetry.enabled=auto"], "not with algo=sac"),
    ):
        cfg = to_typed(make_train_cfg(overrides))
        on, why = sym.resolve(cfg)
        assert not on and why.startswith("off (auto: ") and reason in why, why
        assert "symmetry_cfg" not in rsl_rl_cfg(cfg)["algorithm"] if cfg.algo.name == "ppo" else True
    validate_train(make_train_cfg(["task.actions.kind=cpg"]))  # auto: trains, without the mirror
    with pytest.raises(ConfigError, match=r"^algo\.symmetry\.enabled: actions 'cpg' have no mirror"):
        validate_train(make_train_cfg(["task.actions.kind=cpg", "algo.symmetry.enabled=true"]))
    with pytest.raises(ConfigError, match=r"^algo\.symmetry\.enabled: expected true, false or auto, got 'yes'$"):
        validate_train(make_train_cfg(["algo.symmetry.enabled=yes"]))


def test_a_tiny_training_with_symmetry_doubles_each_mini_batch(tmp_path, monkeypatch):
    from locomotion.learn.ppo.ppo import train
    from locomotion.schemas import make_train_cfg

    sizes = []
    real = sym.augment

    def recording(env, obs=None, actions=None):
        out_obs, out_actions = out = real(env, obs=obs, actions=actions)
        if obs is not None and out_obs is not None and out_actions is not None:
            sizes.append((obs.batch_size[0], out_obs.batch_size[0], out_actions.shape[0]))
        return out

    monkeypatch.setattr(sym, "augment", recording)  # rsl-rl resolves AUGMENT_FUNC by import
    cfg = make_train_cfg(
        [
            "num_envs=8",
            "algo.num_steps_per_env=4",
            "max_iterations=2",
            "max_time_min=null",
            "sim.num_threads=1",
            "torch_threads=1",
            "export=false",
            "algo.symmetry.enabled=true",
            "algo.symmetry.use_mirror_loss=true",
            "algo.symmetry.mirror_loss_coeff=0.1",
        ]
    )
    train(cfg, tmp_path / "run")
    torch.set_num_threads(1)
    batch = 8 * 4 // int(cfg.algo.ppo.num_mini_batches)
    assert sizes and all(s == (batch, 2 * batch, 2 * batch) for s in sizes)
    assert len(sizes) == 2 * cfg.algo.ppo.num_learning_epochs * cfg.algo.ppo.num_mini_batches
    assert (tmp_path / "run" / "model_1.pt").exists()


def _equivariance_error(run_dir) -> float:
    """mean |pi(M o) - M pi(o)| over observations of the policy's own env, relative to mean |pi(o)|."""
    from locomotion.learn.io.policy import load_checkpoint
    from locomotion.env import LocomotionEnv

    policy, cfg = load_checkpoint(run_dir / "model_9.pt")
    cfg.num_envs = 64
    env = LocomotionEnv(cfg)
    m = sym.mirror_of(env)
    obs, errs, sizes = env.get_observations(), [], []
    with torch.inference_mode():
        for _ in range(20):
            a = policy(obs)
            errs.append((policy(m.observations(obs)) - m.actions(a)).abs().mean())
            sizes.append(a.abs().mean())
            obs, *_ = env.step(a)
    return float(torch.stack(errs).mean() / torch.stack(sizes).mean())


def test_after_training_with_the_mirror_loss_a_mirrored_state_gets_the_mirrored_action(tmp_path):
    """Same seed and data, with and without the mirror loss: the trained policy is (nearly) equivariant only with."""
    from locomotion.learn.ppo.ppo import train
    from locomotion.schemas import make_train_cfg

    base = [
        "num_envs=32",
        "algo.num_steps_per_env=8",
        "max_iterations=10",
        "max_time_min=null",
        "sim.num_threads=1",
        "torch_threads=1",
        "export=false",
        "robot=a1",
        "algo=ppo",  # the recipe this was calibrated on; its symmetry is off (the default's auto would mirror)
    ]  # A1's model is mirror-symmetric (Go1's CoM is 4.5 mm off)
    train(make_train_cfg(base), tmp_path / "off")
    train(
        make_train_cfg(
            [
                *base,
                "algo.symmetry.enabled=true",
                "algo.symmetry.use_mirror_loss=true",
                "algo.symmetry.mirror_loss_coeff=10",
            ]
        ),
        tmp_path / "on",
    )
    torch.set_num_threads(1)
    off, on = _equivariance_error(tmp_path / "off"), _equivariance_error(tmp_path / "on")
    assert on < 0.25 * off, (on, off)  # measured 0.06 against 0.35-0.45 after 5-minute runs (docs/benchmarks.md)
