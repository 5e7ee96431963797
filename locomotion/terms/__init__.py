"""Terms: small named functions (or classes when stateful) selected and weighted by config, one protocol for
every kind (registry.py), built, reset and updated by one manager base (manager.py).

commands.py      what the robot is asked to do
actions/         how a policy output becomes joint targets (one config dataclass per kind)
observations.py  what the policy and critic see (exteroception.py: scans and privileged state;
                 observation_manager.py: the groups and histories)
rewards.py       what is rewarded and penalized
terminations.py  when an episode ends
events.py        resets, and a config's own event terms (randomization.py: randomization and pushes)
curriculum.py    the terrain curriculum, and a config's own curriculum terms
"""
