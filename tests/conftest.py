import os

os.environ.setdefault("MUJOCO_GL", "egl")

import pytest
import torch

torch.set_num_threads(1)


@pytest.fixture
def env_cfg():
    from locomotion.envcfg import make_env_cfg

    def make(**overrides):
        base = {"num_envs": 8, "sim.num_threads": 1}
        base.update(overrides)
        return make_env_cfg(**base)
    return make


def offscreen_rendering() -> str | None:
    """None if MuJoCo can render offscreen here (MUJOCO_GL=egl); else why not. Tests skip on this one
    missing capability only, never on any exception of the code they test."""
    import mujoco
    try:
        model = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='1'/></worldbody></mujoco>")
        with mujoco.Renderer(model, 16, 16) as r:
            r.update_scene(mujoco.MjData(model))
            r.render()
    except (ImportError, RuntimeError, mujoco.FatalError) as e:  # no libEGL / no GL context
        return f"{type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}"
    return None


@pytest.fixture
def needs_rendering():
    why = offscreen_rendering()
    if why is not None:
        pytest.skip(f"no offscreen rendering on this machine ({why})")


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """One tiny default training (flat Go1, 1 iteration of 8 envs x 4 steps, exported) shared by every test that
    needs a checkpoint of the default task: <run>/model_0.pt and <run>/exported/policy.{pt,onnx}."""
    from locomotion.learn.ppo.ppo import train
    from locomotion.schemas import make_train_cfg
    run = tmp_path_factory.mktemp("tiny") / "run"
    cfg = make_train_cfg(["num_envs=8", "algo.num_steps_per_env=4", "max_iterations=1", "max_time_min=null",
                          "sim.num_threads=1", "torch_threads=1"])
    train(cfg, run)
    torch.set_num_threads(1)
    return run


@pytest.fixture(scope="session")
def tiny_robot_files(tmp_path_factory):
    """tests/tiny_robot.py's MJCF and mapping YAML, written once: the robot=custom pair."""
    from tests.tiny_robot import write_tiny_robot
    return write_tiny_robot(tmp_path_factory.mktemp("tiny_robot"))


@pytest.fixture
def tiny_env_cfg(tiny_robot_files):
    """env_cfg's twin on the tiny robot (8 joints, 4 legs), for unit tests that need no Go1 dynamics."""
    from tests.tiny_robot import tiny_cfg
    return lambda **overrides: tiny_cfg(*tiny_robot_files, **overrides)
