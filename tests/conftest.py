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
