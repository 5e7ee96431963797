# @package _global_
# Seed 003 as written: its task (conf/task/hexapod_seed003.yaml) with its SAC settings (section 4.2): two hidden
# layers of 512 (twice Minitaur's 256), ReLU, Adam 3e-4 for both Q networks and the policy, the entropy
# coefficient at the same 3e-4 with target entropy -N_joints (-18), cosine annealing of the learning rate with
# warm restarts, mini-batch 100, replay buffer 1e6, 5000 initial samples.
#   train +experiment=hexapod_seed003                # PPO on the same task: +experiment=hexapod_seed003_ppo
# What differs (docs/seeds.md, Seed 003): SB3's SAC, not the Autonomous Learning Library's; 16 envs with 8
# updates per batched step (one update per two transitions, ALL's "one in every two frames"); the restart
# period (1.5M transitions, the length of the seed's first run) is ours, the seed gives none; SB3 stores a
# fall's last transition as terminal, ALL drops it; no observation normalization (the seed names none).
defaults:
  - override /algo: sac
  - override /sim: 200hz
  - override /randomization: none
  - override /robot: hexapod
  - override /task: hexapod_seed003
num_envs: 16
task:
  rewards:
    termination: {weight: 0.0}   # the seed's fall penalty "has no effect on learning" (section 3.2): none here
algo:
  actor_hidden_dims: [512, 512]
  critic_hidden_dims: [512, 512]
  activation: relu
  obs_normalization: false
  sac_options:
    lr_restart_period_steps: 1500000   # transitions from a restart to the next (SB3 counts all envs' steps)
  sac:
    learning_rate: 3.0e-4   # the schedule's peak: actor, both Q networks and the entropy coefficient (SB3 shares it)
    buffer_size: 1000000
    learning_starts: 5000
    batch_size: 100
    tau: 0.005              # ALL's default Polyak rate (section 5.1's later fixed copy every 1000 steps: not this preset)
    gamma: 0.99
    train_freq: 1
    gradient_steps: 8       # per batched step of 16 envs: one update per two transitions
    ent_coef: auto
    target_entropy: -18.0   # -N_joints
