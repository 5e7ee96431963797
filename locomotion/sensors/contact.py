"""Per-foot air time and contact time, updated once per policy step."""

import torch


class FootAirTime:
    def __init__(self, num_envs: int, num_legs: int):
        self.air_time_s = torch.zeros(num_envs, num_legs)  # time since the foot left the ground
        self.contact_time_s = torch.zeros(num_envs, num_legs)
        self.last_air_time_s = torch.zeros(num_envs, num_legs)  # length of the swing that just ended
        self.first_contact = torch.zeros(num_envs, num_legs, dtype=torch.bool)  # touched down this step
        self.in_contact = torch.zeros(num_envs, num_legs, dtype=torch.bool)

    def update(self, contact: torch.Tensor, dt: float) -> None:
        self.first_contact = contact & ~self.in_contact & (self.air_time_s > 0)
        self.last_air_time_s = torch.where(self.first_contact, self.air_time_s + dt, self.last_air_time_s)
        self.air_time_s = torch.where(contact, torch.zeros_like(self.air_time_s), self.air_time_s + dt)
        self.contact_time_s = torch.where(contact, self.contact_time_s + dt, torch.zeros_like(self.contact_time_s))
        self.in_contact = contact

    def reset(self, ids: torch.Tensor) -> None:
        for t in (self.air_time_s, self.contact_time_s, self.last_air_time_s):
            t[ids] = 0.0
        self.first_contact[ids] = False
        self.in_contact[ids] = True
