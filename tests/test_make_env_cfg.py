"""make_env_cfg composes conf/ groups with Hydra's compose API: the same robot, task, terrain and randomization
as the train app composes from the same group names, and dotted overrides that may add a term."""

import pytest
from omegaconf import OmegaConf

from locomotion.envcfg import CONF_DIR, EnvCfg, make_env_cfg
from locomotion.schemas import make_train_cfg

ROBOTS = sorted(p.stem for p in (CONF_DIR / "robot").glob("*.yaml") if p.stem != "custom")  # custom needs an mjcf
TASKS = sorted(p.stem for p in (CONF_DIR / "task").glob("*.yaml"))
PARTS = ("robot", "task", "terrain", "randomization")


def _plain(cfg, part):
    return OmegaConf.to_container(cfg[part], resolve=True, throw_on_missing=False)


@pytest.mark.parametrize("robot,task", [(r, "velocity") for r in ROBOTS] + [("go1", t) for t in TASKS[1:]])
def test_the_groups_compose_as_the_train_app_composes_them(robot, task):
    env = make_env_cfg(robot, task, "flat", randomization="robust")  # conf/train.yaml's terrain and randomization
    train = make_train_cfg([f"robot={robot}", f"task={task}"])
    assert OmegaConf.get_type(env) is EnvCfg
    for part in PARTS:
        assert _plain(env, part) == _plain(train, part), part
    assert list(env.task.observations.policy.terms) == list(train.task.observations.policy.terms)  # column order


def test_a_group_files_defaults_list_puts_its_base_first():
    rough = make_env_cfg(task="rough_teacher")  # conf/task/rough_teacher.yaml: defaults [velocity, _self_]
    assert rough.task.name == "rough_teacher"
    assert set(make_env_cfg().task.rewards) <= set(rough.task.rewards)


def test_unnamed_groups_keep_the_schemas_defaults():
    cfg = make_env_cfg()
    assert cfg.terrain.kind == "plane" and cfg.num_envs == EnvCfg().num_envs
    assert _plain(cfg, "randomization") == OmegaConf.to_container(OmegaConf.structured(EnvCfg).randomization)


def test_a_dotted_override_adds_a_term_with_its_defaults_and_refuses_an_unknown_field():
    cfg = make_env_cfg(**{"task.rewards.stand_still.weight": -0.5,
                          "task.observations.policy.terms.extra": {"func": "base_lin_vel"}})
    assert OmegaConf.to_container(cfg.task.rewards.stand_still) == {"func": "", "weight": -0.5, "params": {}}
    assert list(cfg.task.observations.policy.terms)[-1] == "extra"
    with pytest.raises(Exception, match="wieght"):
        make_env_cfg(**{"task.rewards.stand_still.wieght": -0.5})
    with pytest.raises(Exception, match="foo"):
        make_env_cfg(**{"robot.foo": 1})


def test_an_unknown_group_name_is_refused():
    with pytest.raises(Exception, match="nosuchrobot"):
        make_env_cfg(robot="nosuchrobot")
