"""What train hands rsl-rl's PPO: the mixed-precision choice resolved for the machine, and its checks."""

import pytest

from locomotion.errors import ConfigError
from locomotion.learn.ppo import mixed_precision, rsl_rl_cfg, validate_train
from locomotion.schemas import make_train_cfg


@pytest.mark.parametrize("value,device,want", [(True, "cpu", True), (False, "cuda", False), ("auto", "cuda", True)])
def test_use_mixed_precision_true_false_or_auto(value, device, want):
    assert mixed_precision({"use_mixed_precision": value}, device) is want


def test_auto_follows_the_cpus_native_bf16(monkeypatch):
    import locomotion.learn.ppo as ppo
    for native in (True, False):
        monkeypatch.setattr(ppo, "native_bf16", lambda device, native=native: native)
        from locomotion.envcfg import to_typed
        cfg = to_typed(make_train_cfg(["algo.ppo.use_mixed_precision=auto"]))
        assert rsl_rl_cfg(cfg)["algorithm"]["use_mixed_precision"] is native


def test_a_bad_mixed_precision_value_names_the_key():
    cfg = make_train_cfg(["algo.ppo.use_mixed_precision=sometimes"])
    with pytest.raises(ConfigError, match=r"^algo\.ppo\.use_mixed_precision: expected true, false or auto"):
        validate_train(cfg)
