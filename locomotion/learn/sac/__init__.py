"""`train algo=sac`: stable-baselines3's SAC on the batched env, its policy in plain torch, its checkpoints."""
