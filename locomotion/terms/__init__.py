"""Terms: small named functions (or classes when stateful) selected and weighted by config.

commands.py      what the robot is asked to do
actions/         how a policy output becomes joint targets (one config dataclass per kind)
observations.py  what the policy and critic see
rewards.py       what is rewarded and penalized
terminations.py  when an episode ends
events.py        resets (and, later, randomization and pushes)
"""
