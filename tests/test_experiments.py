"""Every preset under conf/experiment composes and passes train's checks (a typo in one is refused before a long
run), and the harder-ground teacher adds its two terrain types to the rough teacher's recipe without changing it."""

import pytest

from locomotion.envcfg import CONF_DIR
from locomotion.learn.ppo import validate_train
from locomotion.schemas import make_train_cfg

EXPERIMENTS = sorted(p.stem for p in (CONF_DIR / "experiment").glob("*.yaml"))


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_every_experiment_preset_composes_and_validates(name):
    validate_train(make_train_cfg([f"+experiment={name}"]))


def test_the_hard_teacher_is_the_rough_teacher_with_gaps_and_stepping_stones():
    rough = make_train_cfg(["+experiment=teacher_rough"])
    hard = make_train_cfg(["+experiment=teacher_rough_hard"])
    weights = {k: v for k, v in hard.terrain.proportions.items() if v > 0}
    assert {"gaps", "stepping_stones"} <= set(weights) and set(weights) - {"gaps", "stepping_stones"} <= {
        k for k, v in rough.terrain.proportions.items() if v > 0
    }
    assert hard.algo == rough.algo and hard.task == rough.task and hard.randomization == rough.randomization
    assert hard.max_time_min == 110.0
