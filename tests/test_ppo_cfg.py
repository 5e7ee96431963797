"""What train hands rsl-rl's PPO: the mixed-precision choice resolved for the machine, and its checks."""

import pytest

from locomotion.errors import ConfigError
from locomotion.learn.ppo.ppo import mixed_precision, rsl_rl_cfg, validate_train
from locomotion.schemas import make_train_cfg


@pytest.mark.parametrize("value,device,want", [(True, "cpu", True), (False, "cuda", False), ("auto", "cuda", True)])
def test_use_mixed_precision_true_false_or_auto(value, device, want):
    assert mixed_precision({"use_mixed_precision": value}, device) is want


def test_auto_follows_the_cpus_native_bf16(monkeypatch):
    import locomotion.learn.ppo.ppo as ppo
    for native in (True, False):
        monkeypatch.setattr(ppo, "native_bf16", lambda device, native=native: native)
        from locomotion.envcfg import to_typed
        cfg = to_typed(make_train_cfg(["algo.ppo.use_mixed_precision=auto"]))
        assert rsl_rl_cfg(cfg)["algorithm"]["use_mixed_precision"] is native


def test_a_bad_mixed_precision_value_names_the_key():
    cfg = make_train_cfg(["algo.ppo.use_mixed_precision=sometimes"])
    with pytest.raises(ConfigError, match=r"^algo\.ppo\.use_mixed_precision: expected true, false or auto"):
        validate_train(cfg)


def test_ppo_settings_are_rsl_rls_own_keywords():
    """Keys are read off rsl_rl's PPO signature: its newer keywords (rnd_cfg, symmetry_cfg) pass, ours don't."""
    import inspect

    from rsl_rl.algorithms import PPO

    from locomotion.learn.ppo.ppo import ppo_keys
    signature = set(inspect.signature(PPO.__init__).parameters)
    assert {"gamma", "rnd_cfg", "symmetry_cfg"} <= set(ppo_keys()) <= signature
    assert not {"actor", "critic", "storage", "device"} & set(ppo_keys())
    validate_train(make_train_cfg(["+algo.ppo.rnd_cfg=null", "+algo.ppo.symmetry_cfg=null"]))
    with pytest.raises(ConfigError, match=r"^algo\.ppo\.device: not a setting"):
        validate_train(make_train_cfg(["+algo.ppo.device=cuda"]))


@pytest.mark.parametrize("key,ok,bad", [("gamma", 1.0, 1.0001), ("lam", 0.0, -1e-9), ("clip_param", 1e-6, 0.0),
                                        ("entropy_coef", 0.0, -0.01), ("num_mini_batches", 1, 0)])
def test_each_ppo_bound_admits_its_edge_and_refuses_past_it(key, ok, bad):
    validate_train(make_train_cfg([f"algo.ppo.{key}={ok}"]))
    with pytest.raises(ConfigError, match=rf"^algo\.ppo\.{key}: must be"):
        validate_train(make_train_cfg([f"algo.ppo.{key}={bad}"]))
