"""init_from a checkpoint whose observation groups lack terms this run adds (learn/ppo/widen.py): the new run's
first policy is the checkpoint's, whatever the added terms read."""

import pytest
import torch

from locomotion.errors import ConfigError
from locomotion.learn.ppo.widen import widen_inputs


def _mlp_state(dim_in, gen):
    return {
        "obs_normalizer._mean": torch.randn(1, dim_in, generator=gen),
        "obs_normalizer._var": torch.rand(1, dim_in, generator=gen) + 0.5,
        "obs_normalizer._std": torch.rand(1, dim_in, generator=gen) + 0.5,
        "obs_normalizer.count": torch.tensor(10**9),
        "mlp.0.weight": torch.randn(8, dim_in, generator=gen),
        "mlp.0.bias": torch.randn(8, generator=gen),
    }


def _first_layer(state, x):
    z = (x - state["obs_normalizer._mean"]) / (state["obs_normalizer._std"] + 1e-2)
    return z @ state["mlp.0.weight"].T + state["mlp.0.bias"]


def test_an_added_term_changes_nothing_until_learned_and_is_normalized_by_this_runs_samples():
    gen = torch.Generator().manual_seed(0)
    old = _mlp_state(5, gen)  # terms a (2 columns), b (3)
    new_slices = {"a": slice(0, 2), "added": slice(2, 6), "b": slice(6, 9)}  # the added term between them
    sample = torch.randn(256, 9, generator=gen) * 3 + 7
    new = widen_inputs(old, old_terms=["a", "b"], new_slices=new_slices, sample=sample)
    x = torch.randn(32, 9, generator=gen) * 5
    shared = torch.cat([x[:, 0:2], x[:, 6:9]], 1)
    torch.testing.assert_close(_first_layer(new, x), _first_layer(old, shared))
    x2 = x.clone()
    x2[:, 2:6] = 1e3  # whatever the added term reads
    torch.testing.assert_close(_first_layer(new, x2), _first_layer(old, shared))
    torch.testing.assert_close(new["obs_normalizer._mean"][0, 2:6], sample[:, 2:6].mean(0))
    torch.testing.assert_close(new["obs_normalizer._std"][0, 2:6], sample[:, 2:6].std(0, unbiased=False))
    torch.testing.assert_close(new["obs_normalizer._var"][0, 6:9], old["obs_normalizer._var"][0, 2:5])
    assert new["obs_normalizer.count"] == old["obs_normalizer.count"]


def test_a_term_the_checkpoint_has_and_this_run_lacks_is_refused():
    old = _mlp_state(5, torch.Generator().manual_seed(1))
    with pytest.raises(ConfigError, match=r"^init_from: the checkpoint observes b, which this run does not"):
        widen_inputs(old, old_terms=["a", "b"], new_slices={"a": slice(0, 2)}, sample=torch.zeros(4, 2))
    with pytest.raises(ConfigError, match=r"^init_from: the checkpoint's 5 input columns are not its terms"):
        widen_inputs(old, old_terms=["a", "b"], new_slices={"a": slice(0, 2), "b": slice(2, 4)},
                     sample=torch.zeros(4, 4))


def test_init_from_with_an_added_term_starts_from_the_checkpoints_policy(tmp_path):
    from locomotion.learn.ppo.ppo import train, validate_train
    from locomotion.schemas import make_train_cfg

    tiny = ["num_envs=16", "algo.num_steps_per_env=8", "sim.num_threads=1", "torch_threads=1", "export=false",
            "max_iterations=1", "max_time_min=null"]
    a = train(make_train_cfg(tiny), tmp_path / "a") / "model_0.pt"
    payload = ["randomization.payload_mass_kg=[0,5]",
               "+task.observations.policy.terms.payload_estimate={params:{noise_fraction:0.1}}"]
    with pytest.raises(ConfigError, match=r"^task\.observations\.policy\.terms"):
        validate_train(make_train_cfg([*payload, f"resume={a}"]))  # resume: the layout must be the same
    cfg = make_train_cfg([*tiny, *payload, "algo.ppo.learning_rate=1e-12", f"init_from={a}"])
    validate_train(cfg)
    b = train(cfg, tmp_path / "b") / "model_0.pt"
    wa = torch.load(a, weights_only=False)["actor_state_dict"]["mlp.0.weight"]
    wb = torch.load(b, weights_only=False)["actor_state_dict"]["mlp.0.weight"]
    assert wb.shape[1] == wa.shape[1] + 4  # mass and 3 inertias
    cols = list(range(wb.shape[1] - 4))  # the estimate is the group's last term
    torch.testing.assert_close(wb[:, cols], wa, atol=1e-6, rtol=0)
    assert wb[:, -4:].abs().max() < 1e-6  # zero weight, one update at a vanishing learning rate


@pytest.mark.parametrize("extra", [[], ["~task.observations.policy.terms.payload_estimate"]])
def test_the_payload_preset_starts_from_the_shipped_teacher(extra):
    from locomotion.learn.ppo.ppo import validate_train
    from locomotion.schemas import make_train_cfg

    cfg = make_train_cfg(["+experiment=teacher_rough_payload", *extra])
    validate_train(cfg)  # the shipped teacher's layout plus the payload terms: accepted before any work starts
    assert ("payload_estimate" in cfg.task.observations.policy.terms) == (not extra)
    assert "payload_params" in cfg.task.observations.critic.terms and cfg.randomization.payload_mass_kg == [0.0, 5.0]
