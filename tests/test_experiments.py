"""Every preset under conf/experiment composes and passes train's checks (a typo in one is refused before a long
run), and the harder-ground teacher adds its two terrain types to the rough teacher's recipe without changing it."""

import pytest
from omegaconf import OmegaConf

from locomotion.envcfg import CONF_DIR, to_typed
from locomotion.errors import ConfigError
from locomotion.learn.ppo.ppo import validate_train
from locomotion.schemas import make_train_cfg

EXPERIMENTS = sorted(p.stem for p in (CONF_DIR / "experiment").glob("*.yaml"))
NEEDS_A_CHECKPOINT = {
    "teacher_rough_payload_anymal_c",
    "hexapod_seed003_forward_finetune",
    "hexapod_seed003_adapt_side",
    "hexapod_seed003_adapt_main",
}  # no shipped checkpoint to start from


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_every_experiment_preset_composes_and_validates(name):
    cfg = make_train_cfg([f"+experiment={name}"])
    if name not in NEEDS_A_CHECKPOINT:
        validate_train(cfg)
        return
    with pytest.raises(ConfigError) as e:  # refused in one line before anything is built
        validate_train(cfg)
    assert str(e.value).startswith("init_from: checkpoint not found: required") and "\n" not in str(e.value)


def _robot_mass_kg(cfg) -> float:
    from locomotion.robot import build_scene

    typed = to_typed(cfg)
    return build_scene(typed.robot, typed.sim)[1].total_mass_kg


def test_the_anymal_payload_preset_is_its_teacher_with_a_payload_scaled_to_the_robot():
    teacher = make_train_cfg(["+experiment=teacher_rough", "robot=anymal_c"])
    ft = make_train_cfg(["+experiment=teacher_rough_payload_anymal_c"])
    go1 = make_train_cfg(["+experiment=teacher_rough_payload"])
    assert ft.robot == teacher.robot and ft.task.rewards == teacher.task.rewards and ft.terrain == teacher.terrain
    algo = OmegaConf.to_container(ft.algo)
    assert isinstance(algo, dict) and algo["ppo"].pop("learning_rate") == 1e-4
    expected = OmegaConf.to_container(teacher.algo)
    assert isinstance(expected, dict)
    expected["ppo"].pop("learning_rate")
    assert algo == expected  # the networks, rollouts and mirror of the checkpoint it starts from
    assert set(ft.task.observations.policy.terms) - set(teacher.task.observations.policy.terms) == {"payload_estimate"}
    # the heaviest payload is the same fraction of the robot as Go1's 5 kg (its 12.7 kg)
    fraction = lambda cfg: cfg.randomization.payload_mass_kg[1] / _robot_mass_kg(cfg)
    assert fraction(ft) == pytest.approx(fraction(go1), rel=0.05)


def test_the_hard_teacher_is_the_rough_teacher_with_gaps_and_stepping_stones():
    rough = make_train_cfg(["+experiment=teacher_rough"])
    hard = make_train_cfg(["+experiment=teacher_rough_hard"])
    weights = {k: v for k, v in hard.terrain.proportions.items() if v > 0}
    assert {"gaps", "stepping_stones"} <= set(weights) and set(weights) - {"gaps", "stepping_stones"} <= {
        k for k, v in rough.terrain.proportions.items() if v > 0
    }
    assert hard.algo == rough.algo and hard.task == rough.task and hard.randomization == rough.randomization
    assert hard.max_time_min == 110.0
