"""A trained policy back from its checkpoint: a `train` teacher, a `distill` student or an `adapt` (RMA)
policy, deterministic, on an env built from the checkpoint's own config."""

from __future__ import annotations

from pathlib import Path

from omegaconf import OmegaConf

from locomotion.envcfg import to_typed
from locomotion.errors import ConfigError
from locomotion.learn.io import checkpoints
from locomotion.learn.distill.distill import DistillCfg, rsl_rl_distill_cfg
from locomotion.learn.ppo.ppo import TrainCfg, checkpoint_train_cfg, rsl_rl_cfg


def run_config(checkpoint: str | Path) -> TrainCfg:
    """The typed training config of a checkpoint (a student's: the env it was distilled in)."""
    return to_typed(checkpoint_train_cfg(checkpoint))


def load_policy(checkpoint: str | Path, env, train_cfg: TrainCfg, *, stochastic: bool = False):
    """The deterministic policy of a checkpoint, on env. A recurrent student keeps its hidden state
    between calls; `policy.reset()` clears it. stochastic: a PPO policy's actions sampled from its Gaussian,
    as in training (the policy behind a training curve)."""
    from locomotion.learn.ppo.runner import Runner

    ckpt = checkpoints.read_checkpoint(checkpoint)
    if stochastic and (
        train_cfg.algo.name != "ppo" or "student_state_dict" in ckpt or "adapt" in (ckpt.get("infos") or {})
    ):
        raise ConfigError("stochastic", f"{checkpoint}: only a `train` PPO policy samples its actions here")
    if train_cfg.algo.name == "sac":  # plain torch: no stable-baselines3 needed to use it
        from locomotion.learn.sac.sac import make_policy

        policy = make_policy(env, train_cfg.algo)
        policy.load_state_dict(ckpt["actor_state_dict"])
        return policy.eval()
    if "adapt" in (ckpt.get("infos") or {}):  # RMA phase 2: phi and the frozen phase-1 policy
        from locomotion.learn.distill.adapt import AdaptCfg, rsl_rl_adapt_cfg

        infos = ckpt["infos"]
        acfg = to_typed(OmegaConf.merge(OmegaConf.structured(AdaptCfg), infos["adapt"]))
        teacher_cfg = to_typed(OmegaConf.merge(OmegaConf.structured(TrainCfg), infos["teacher_config"]))
        runner = Runner(env, rsl_rl_adapt_cfg(acfg, teacher_cfg), log_dir=None)
        runner.load(str(checkpoint), load_cfg={"student": True, "teacher": True, "iteration": False})
    elif "student_state_dict" in ckpt:
        infos = ckpt["infos"]
        dcfg = to_typed(OmegaConf.merge(OmegaConf.structured(DistillCfg), infos["distill"]))
        teacher_cfg = to_typed(OmegaConf.merge(OmegaConf.structured(TrainCfg), infos["teacher_config"]))
        runner = Runner(env, rsl_rl_distill_cfg(dcfg, teacher_cfg, env), log_dir=None)
        runner.load(str(checkpoint), load_cfg={"student": True, "teacher": True, "iteration": False})
    else:
        runner = Runner(env, rsl_rl_cfg(train_cfg), log_dir=None)
        runner.load(str(checkpoint), load_cfg={"actor": True, "critic": False, "optimizer": False, "iteration": False})
    policy = runner.get_inference_policy()
    if stochastic:
        return lambda obs: policy(obs, stochastic_output=True)
    return policy


def reset_policy(policy) -> None:
    """A recurrent student starts with a clear memory."""
    if hasattr(policy, "reset"):
        policy.reset()


def probe_env(checkpoint: str | Path):
    """(train_cfg, env): a checkpoint's typed training config and a one-env env built from it."""
    import copy

    from locomotion.env import LocomotionEnv

    train_cfg = run_config(checkpoint)
    probe_cfg = copy.deepcopy(train_cfg)
    probe_cfg.num_envs = 1
    return train_cfg, LocomotionEnv(probe_cfg)


def load_checkpoint(checkpoint: str | Path, *, stochastic: bool = False):
    """(policy, train_cfg) of a checkpoint: its typed training config, and its policy on a one-env probe."""
    train_cfg, env = probe_env(checkpoint)
    return load_policy(checkpoint, env, train_cfg, stochastic=stochastic), train_cfg
