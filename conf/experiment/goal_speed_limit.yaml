# @package _global_
# Our goal recipe (task=goal on AlienGo) with a rated top speed: pretrained/aliengo_goal gallops to its goals at
# about 2.5-3 m/s (feet in the air 65-73 % of the time) where seed 002 asks for a walk. The base's horizontal
# speed over the rated top speed (max_speed_m_s) is penalized as (|v_xy| - limit)^2 per second; the goal
# command's 0.8 m/s (task.goal.speed_m_s) is unchanged. evaluate scenario=goal reports the speed beside the success.
#   train +experiment=goal_speed_limit
#   train +experiment=goal_speed_limit task.rewards.speed_over_limit.params.max_speed_m_s=1.5
defaults:
  - override /robot: aliengo
  - override /task: goal
task:
  rewards:
    speed_over_limit: {weight: -10.0, params: {max_speed_m_s: 1.0}}   # rated top speed (m/s)
