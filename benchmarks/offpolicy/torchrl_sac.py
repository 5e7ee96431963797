"""torchrl's SAC: GymWrapper over the Face, a Collector, SACLoss and the update of torchrl's SAC example (the
wiring: benchmarks/offpolicy_libraries.py)."""

from __future__ import annotations


import torch
from torch import nn

from . import harness as h


def run(a, clock: h.Clock) -> dict:
    import torchrl
    from tensordict import TensorDict
    from tensordict.nn import TensorDictModule
    from torchrl.collectors import Collector
    from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
    from torchrl.envs import ExplorationType, set_exploration_type
    from torchrl.envs.libs.gym import GymWrapper
    from torchrl.modules import ProbabilisticActor, TanhNormal, ValueOperator
    from torchrl.objectives import SACLoss, SoftUpdate, ValueEstimators

    class LocScale(nn.Module):
        """The actor MLP's two heads: loc and exp(log-std clamped to [h.LOG_STD_MIN, h.LOG_STD_MAX])."""

        def __init__(self, n_obs: int, n_act: int):
            super().__init__()
            self.net = h.mlp(n_obs, 2 * n_act)

        def forward(self, obs):
            loc, log_std = self.net(obs).chunk(2, dim=-1)
            return loc, log_std.clamp(h.LOG_STD_MIN, h.LOG_STD_MAX).exp()

    class QNet(nn.Module):
        def __init__(self, n_in: int):
            super().__init__()
            self.net = h.mlp(n_in, 1)

        def forward(self, obs, action):
            return self.net(torch.cat([obs, action], dim=-1))

    torch.manual_seed(a.seed)
    _, face = h.make_face(a, "same_step")
    env = GymWrapper(face, device=a.device)
    env.set_seed(a.seed)
    n, w = a.num_envs, h.warmup_steps(a)
    n_obs, n_act = face.single_observation_space.shape[0], face.single_action_space.shape[0]
    actor = ProbabilisticActor(
        TensorDictModule(LocScale(n_obs, n_act), in_keys=["observation"], out_keys=["loc", "scale"]),
        in_keys=["loc", "scale"],
        spec=env.action_spec_unbatched,
        distribution_class=TanhNormal,
        distribution_kwargs={"low": -1.0, "high": 1.0},
        return_log_prob=False,
    ).to(a.device)
    qvalue = ValueOperator(QNet(n_obs + n_act), in_keys=["observation", "action"]).to(a.device)
    loss = SACLoss(
        actor,
        qvalue,
        num_qvalue_nets=2,
        loss_function="l2",
        alpha_init=a.ent_coef_init,
        target_entropy=-float(n_act),
        delay_qvalue=True,
    )
    loss.make_value_estimator(ValueEstimators.TD0, gamma=a.gamma)
    target_updater = SoftUpdate(loss, tau=a.tau)
    optimizers = [
        torch.optim.Adam(list(loss.actor_network_params.flatten_keys().values()), lr=a.lr),
        torch.optim.Adam(list(loss.qvalue_network_params.flatten_keys().values()), lr=a.lr),
        torch.optim.Adam([loss.log_alpha], lr=a.lr),
    ]
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(a.buffer_size, device=a.device), batch_size=a.batch_size)
    collector = Collector(
        env,
        actor,
        frames_per_batch=n,
        total_frames=-1,
        init_random_frames=w * n,  # uniform random actions (the action spec's rand) for the warm-up
        device=a.device,
        auto_register_policy_transforms=False,  # an MLP policy: no recurrent state to prime
    )
    batches = iter(collector)

    def collect() -> None:
        buffer.extend(next(batches).reshape(-1))

    def update() -> None:
        losses = loss(buffer.sample())
        total = losses["loss_actor"] + losses["loss_qvalue"] + losses["loss_alpha"]
        for opt in optimizers:
            opt.zero_grad(set_to_none=True)
        total.backward()
        for opt in optimizers:
            opt.step()
        target_updater.step()

    def train_step() -> None:
        collect()
        for _ in range(a.gradient_steps):
            update()  # the collector runs this same actor module (no weight copy to sync)

    h.warm_up(a, clock, collect)
    assert len(buffer) == min(w * n, a.buffer_size)
    h.bench_updates(a, clock, update)
    steps = h.train_for_minutes(a, clock, face, train_step)
    clock.out.update(total_env_steps=(w + steps) * n, total_updates=steps * a.gradient_steps + a.bench_updates)

    def act(obs):
        with set_exploration_type(ExplorationType.DETERMINISTIC):
            return actor(TensorDict({"observation": obs.to(a.device)}, batch_size=[obs.shape[0]]))["action"].cpu()

    clock.out.update(h.evaluate(a, act))
    collector.shutdown()
    env.close()
    return {"version": torchrl.__version__}
