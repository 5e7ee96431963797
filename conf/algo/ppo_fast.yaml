# The default: conf/algo/ppo.yaml made quicker to learn per minute on 2 CPU cores (docs/benchmarks.md section 24):
# rollouts of 12 steps (twice the updates per env-step), [128, 64] nets (the fp32 update costs a third), 3 epochs,
# and rsl-rl's left-right mirror augmentation where the robot, the terms and the action mirror (auto).
# Experiments measured with ppo.yaml name it (`override /algo: ppo`); `train algo=ppo` is that recipe.
defaults:
  - ppo
  - _self_
num_steps_per_env: 12
actor_hidden_dims: [128, 64]
critic_hidden_dims: [128, 64]
ppo:
  num_learning_epochs: 3
symmetry:
  enabled: auto   # on where everything mirrors; another action space, a user term or robot: off (the start line says why)
