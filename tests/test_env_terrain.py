"""The env on a terrain grid: spawn on tiles, height above local ground, curriculum moves, out-of-terrain."""
from collections import Counter

import torch

from locomotion.env import LocomotionEnv
from locomotion.envcfg import make_env_cfg

SMALL_GRID = {"terrain.num_rows": 4, "terrain.num_cols": 2, "terrain.tile_size_m": 4.0, "terrain.border_m": 2.0,
              "sim.num_threads": 1}


def test_robots_spawn_on_tile_origins_and_stand_on_stairs():
    cfg = make_env_cfg(terrain="stairs", num_envs=8, **SMALL_GRID)
    env = LocomotionEnv(cfg)
    cur = env.curriculum
    origins = cur.origins_w[cur.level, cur.col]
    assert torch.all(torch.linalg.norm(env.spawn_origins_w[:, :2] - origins[:, :2], dim=1) <= 0.3 * 2 ** 0.5 + 1e-6)
    for _ in range(100):
        _, _, done, _ = env.step(torch.zeros(8, 12))
        assert not done.any()
    h = env.base_height_m()
    assert torch.all((h - env.info.nominal_base_height_m).abs() < 0.03), h
    ground = torch.from_numpy(env.terrain.height_at(env.state.base_pos_w[:, 0].numpy(), env.state.base_pos_w[:, 1].numpy()))
    assert torch.allclose(env.state.base_pos_w[:, 2] - ground.float(), h)


def test_curriculum_moves_up_far_walkers_and_down_short_ones():
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=4, **SMALL_GRID))
    cur = env.curriculum
    cur.level[:] = 1
    ids = torch.arange(4)
    walked = torch.tensor([3.0, 0.1, 1.0, 3.0])  # tile 4 m: > 2 m is up
    asked = torch.tensor([4.0, 4.0, 1.0, 4.0])
    cur.level[3] = cur.num_rows - 1
    cur.update(ids, walked, asked, fell=torch.zeros(4, dtype=torch.bool))
    assert cur.level[0] == 2 and cur.level[1] == 0 and cur.level[2] == 1
    assert 0 <= cur.level[3] < cur.num_rows
    levels = []
    for _ in range(16):  # past the top: a random level (a clamp would leave every one at the top)
        cur.level[:] = cur.num_rows - 1
        cur.update(ids, torch.full((4,), 3.0), torch.full((4,), 4.0), fell=torch.zeros(4, dtype=torch.bool))
        levels += cur.level.tolist()
    assert set(levels) == set(range(cur.num_rows))


def test_out_of_terrain_terminates():
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=2, **SMALL_GRID))
    b = env.info.base_qpos_adr
    env.sim.qpos[0, b] = float(env.terrain.x0 + env.terrain.size_m[0] - 0.2)
    env.sim.batch.forward()
    _, _, done, extras = env.step(torch.zeros(2, 12))
    assert done[0] and not done[1] and not extras["time_outs"][0]


def test_bad_terrain_parameter_names_the_key():
    import pytest
    from locomotion.errors import ConfigError
    cfg = make_env_cfg(terrain="stairs", num_envs=2, **SMALL_GRID)
    cfg.terrain.params["pyramid_stairs"]["step_height_min_m"] = -0.1
    with pytest.raises(ConfigError, match=r"^terrain\.params\.pyramid_stairs\.step_height_min_m"):
        LocomotionEnv(cfg)


def test_a_terrain_preset_sets_the_proportions_exactly():
    """Hydra merges dicts key by key: a default mapping in the schema would add its types to every preset."""
    from omegaconf import OmegaConf
    from locomotion.envcfg import CONF_DIR
    from locomotion.schemas import make_train_cfg
    for preset in ("rough", "stairs", "blocks", "fractal"):
        want = OmegaConf.load(CONF_DIR / "terrain" / f"{preset}.yaml").proportions
        assert dict(make_train_cfg([f"terrain={preset}"]).terrain.proportions) == dict(want)
    cfg = make_train_cfg(["+experiment=teacher_rough"])
    teacher = dict(cfg.terrain.proportions)  # reweights rough's types
    assert set(teacher) == set(OmegaConf.load(CONF_DIR / "terrain" / "rough.yaml").proportions)
    assert teacher == dict(OmegaConf.load(CONF_DIR / "experiment" / "teacher_rough.yaml").terrain.proportions)
    assert cfg.terrain.params.discrete_blocks.block_height_max_m == 0.25
    assert cfg.terrain.params.discrete_blocks.num_blocks == 20  # the rest of rough.yaml's blocks params kept
    assert "feet_stumble" in cfg.task.rewards and cfg.task.terminations.out_of_terrain.time_out
    from terrains import allocate_columns  # the 0 entries leave slopes down and random uniform out of the grid
    columns = Counter(allocate_columns(teacher, int(cfg.terrain.num_cols)))
    assert columns == {"pyramid_stairs": 5, "pyramid_stairs_inverted": 5, "discrete_blocks": 8, "fractal": 1,
                       "pyramid_slope": 1}
    import locomotion.apps.replay  # noqa: F401  (the replay and terrain apps take a terrain preset too)
    import locomotion.apps.terrain  # noqa: F401
    stairs = dict(OmegaConf.load(CONF_DIR / "terrain" / "stairs.yaml").proportions)
    assert dict(make_train_cfg(["checkpoint=x", "terrain=stairs"], config_name="replay").terrain.proportions) == stairs
    assert dict(make_train_cfg(["terrain=stairs"], config_name="terrain_export").terrain.proportions) == stairs


def test_skipping_static_terrain_geoms_leaves_the_physics_bit_identical():
    """sim.skip_static_geoms (one MjData per env + MuJoCo sleeping, so the terrain's boxes are skipped in
    kinematics) must not change a trajectory: same actions, same qpos to the last bit, robots on stairs."""
    g = torch.Generator().manual_seed(0)
    actions = [0.5 * torch.randn(4, 12, generator=g) for _ in range(40)]
    runs = {}
    for skip in (False, True):
        env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=4, randomization="teacher",
                                         **SMALL_GRID, **{"sim.skip_static_geoms": skip}))
        assert env.sim.skip_static is skip and env.sim.batch.persistent is skip
        qpos = []
        for a in actions:  # random actions: robots stumble on the risers, fall and are reset
            env.step(a)
            qpos.append(env.sim.qpos.clone())
        runs[skip] = torch.stack(qpos)
    assert torch.equal(runs[False], runs[True])
    assert runs[False][:, :, 2].max() > 0.05 + runs[False][0, :, 2].min()  # they moved


def test_skip_static_geoms_is_on_by_default_only_for_a_world_full_of_boxes():
    small = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=1, **SMALL_GRID))  # 8 tiles: 81 geoms
    large = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=1, **{**SMALL_GRID, "terrain.num_rows": 10,
                                                                        "terrain.num_cols": 4}))  # 401
    plane = LocomotionEnv(make_env_cfg(num_envs=1, **{"sim.num_threads": 1}))
    assert int(large.model.body_geomnum[0]) > 100 > int(small.model.body_geomnum[0])
    assert large.sim.skip_static and not small.sim.skip_static and not plane.sim.skip_static


def test_a_faulted_episode_takes_no_curriculum_step():
    """A fault sanitizes the state (base position 0) before the reset; measured from that, the robot would have
    'walked' the length of its tile origin's position vector (> half a tile here) and been promoted."""
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=2, **SMALL_GRID, **{"curriculum.max_init_level": 1}))
    cur = env.curriculum
    before = cur.level.clone()  # below the top level: a promotion would show
    origin = env.spawn_origins_w[0, :2]
    assert torch.linalg.norm(origin) > 0.5 * env.terrain.tile_size_m  # the false distance would promote
    env.sim.qvel[0, env.info.qvel_adr] = 1e4  # an unstable simulation (MuJoCo resets it: a fault, not motion)
    _, _, done, extras = env.step(torch.zeros(2, 12))
    assert done[0] and extras["time_outs"][0] and not done[1]
    assert sum(v for k, v in extras["log"].items() if k.startswith("Faults/")) >= 1
    assert torch.equal(cur.level, before)


def test_a_real_episode_end_promotes_a_far_walker_and_demotes_a_stayer():
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=2, **SMALL_GRID, **{"curriculum.max_init_level": 1}))
    cur = env.curriculum
    cur.level[:] = 1
    env.command.set(torch.tensor([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]))  # 1 m/s asked: 20 m per episode
    b = env.info.base_qpos_adr
    env.sim.qpos[0, b] += 2.5  # env 0 "walked" 2.5 m (> half the 4 m tile); env 1 stays where it spawned
    env.sim.batch.forward()
    env.episode_length_buf[:] = env.max_episode_length - 1  # both episodes time out on this step
    _, _, done, extras = env.step(torch.zeros(2, 12))
    assert done.all() and extras["time_outs"].all()
    assert cur.level.tolist() == [2, 0]


def test_on_a_fall_only_type_a_halted_robot_keeps_its_level_and_a_fallen_one_moves_down():
    """curriculum.demote_on_fall_only=[pyramid_stairs]: the grid's stairs-up column (0) demotes only on a
    termination; its stairs-down column (1) keeps the rule of the command's distance."""
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=4, **SMALL_GRID,
                                     **{"curriculum.demote_on_fall_only": ["pyramid_stairs"]}))
    cur = env.curriculum
    assert cur.types[:2] == ["pyramid_stairs", "pyramid_stairs_inverted"]
    cur.col[:] = torch.tensor([0, 0, 1, 1])
    cur.level[:] = 2
    halted, asked = torch.zeros(4), torch.full((4,), 4.0)  # nobody walked: all short of the command
    cur.update(torch.arange(4), halted, asked, fell=torch.tensor([False, True, False, True]))
    assert cur.level.tolist() == [2, 1, 1, 1]
    cur.update(torch.arange(4), torch.full((4,), 3.0), asked, fell=torch.tensor([True, True, True, True]))
    assert cur.level.tolist() == [3, 2, 2, 2]  # walking far still promotes, fall or not


def test_the_env_tells_the_curriculum_which_episodes_ended_in_a_fall():
    """Both envs stay where they spawned on fall-only columns; the one turned upside down (bad_orientation, a
    termination) moves down, the one that times out keeps its level."""
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=2, **SMALL_GRID,
                                     **{"curriculum.demote_on_fall_only": ["pyramid_stairs", "pyramid_stairs_inverted"]}))
    cur = env.curriculum
    cur.level[:] = 1
    env.command.set(torch.tensor([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]))  # 20 m asked of each
    b = env.info.base_qpos_adr
    env.sim.qpos[0, b + 3 : b + 7] = torch.tensor([0.0, 1.0, 0.0, 0.0]).double()  # env 0: rolled 180 degrees
    env.sim.batch.forward()
    env.episode_length_buf[1] = env.max_episode_length - 1  # env 1 times out on this step
    _, _, done, extras = env.step(torch.zeros(2, 12))
    assert done.all() and not extras["time_outs"][0] and extras["time_outs"][1]
    assert cur.level.tolist() == [0, 1]


def test_a_fall_only_type_must_be_a_terrain_type():
    import pytest
    from locomotion.envcfg import validate_env
    from locomotion.errors import ConfigError
    cfg = make_env_cfg(terrain="stairs", num_envs=2, **SMALL_GRID, **{"curriculum.demote_on_fall_only": ["gap"]})
    with pytest.raises(ConfigError, match=r"curriculum.demote_on_fall_only: unknown terrain type 'gap'; known: .*gaps"):
        validate_env(cfg)


def test_levels_clamp_at_zero_start_below_max_init_level_and_round_trip_a_checkpoint():
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=64, **SMALL_GRID, **{"curriculum.max_init_level": 1}))
    cur = env.curriculum
    assert set(cur.level.tolist()) == {0, 1}  # drawn in [0, max_init_level]
    ids = torch.arange(64)
    cur.level[:] = 0
    cur.update(ids, torch.zeros(64), torch.full((64,), 4.0), fell=torch.ones(64, dtype=torch.bool))  # all fell short: level 0 stays 0
    assert (cur.level == 0).all()
    cur.level[:] = torch.arange(64) % 4
    saved = env.state_dict()
    cur.level[:] = 3
    env.load_state_dict(saved)
    assert torch.equal(cur.level, torch.arange(64) % 4)


def test_without_a_curriculum_levels_never_move():
    env = LocomotionEnv(make_env_cfg(terrain="stairs", num_envs=4, **SMALL_GRID, **{"terrain.curriculum": False}))
    cur = env.curriculum
    before = cur.level.clone()
    cur.update(torch.arange(4), torch.full((4,), 3.0), torch.full((4,), 4.0), fell=torch.zeros(4, dtype=torch.bool))
    assert torch.equal(cur.level, before)
