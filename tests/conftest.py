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
