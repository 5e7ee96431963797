"""Seed 000 as written (+experiment=seed000): its task under section 5.1's randomization list, and seed 001
Table 2's ranges in randomization=seed001."""

import pytest

from locomotion.env import LocomotionEnv
from locomotion.schemas import make_train_cfg

# Seed 000 section 5.1 names each entry and gives no number: the range is randomization=robust's for it
# (conf/randomization/seed000.yaml says so). entry -> (the seed's words, range)
SEED000_51 = {
    "friction": ("Floor Friction", [0.5, 1.25]),
    "action_latency_steps": ("Latency", [0, 1]),
    "added_base_mass_kg": ("Physical Parameters: mass (base)", [-1.0, 2.0]),
    "link_mass_scale": ("Physical Parameters: mass (other bodies)", [0.85, 1.15]),
    "link_inertia_scale": ("Physical Parameters: inertia", [0.85, 1.15]),
    "motor_strength": ("Physical Parameters: battery voltage", [0.9, 1.1]),
    "joint_friction_loss_Nm": ("Physical Parameters: motor friction", [0.0, 0.3]),
    "imu_gyro_bias_rad_s": ("Sensor Noise", [-0.05, 0.05]),
    "imu_gravity_bias": ("Sensor Noise", [-0.02, 0.02]),
}
SEED000_OFF = (
    "com_offset_m",
    "kp_scale",
    "kd_scale",
    "joint_damping_Nms_rad",
    "joint_armature_scale",
    "payload_mass_kg",
)

# Seed 001 Table 2 (A1): entry -> range; the torque limit [28.5, 33.5] N m is a scale of the A1's 33.5 N m
SEED001_TABLE2 = {
    "friction": [0.8, 1.0],
    "motor_strength": [28.5 / 33.5, 1.0],
    "added_base_mass_kg": [-0.94, 0.94],
    "com_offset_m": [-0.15, 0.15],
}


@pytest.fixture(scope="module")
def cfg():
    return make_train_cfg(["+experiment=seed000", "num_envs=8", "sim.num_threads=1"])


@pytest.mark.parametrize("entry", list(SEED000_51))
def test_each_range_of_section_5_1_is_the_presets(cfg, entry):
    assert list(cfg.randomization[entry]) == pytest.approx(SEED000_51[entry][1])


def test_entries_section_5_1_does_not_name_are_off_and_forces_and_noise_are_on(cfg):
    assert all(cfg.randomization[k] is None for k in SEED000_OFF)
    assert cfg.randomization.push_interval_s == 10.0 and cfg.randomization.push_velocity_m_s == 1.0  # "Forces"
    assert cfg.randomization.motor_strength_per_joint is True
    assert cfg.task.name == "velocity_seed000" and cfg.task.observations.policy.enable_noise is True


def test_the_preset_trains_the_48_dim_task_with_draws_inside_its_ranges(cfg):
    env = LocomotionEnv(cfg)
    assert env.get_observations()["policy"].shape == (8, 48)
    rz = env.randomization
    assert rz is not None
    p = rz.params
    assert ((p[:, 0] >= 0.5) & (p[:, 0] <= 1.25)).all()  # friction
    assert ((p[:, 2] >= -1.0) & (p[:, 2] <= 2.0)).all()  # added base mass, kg
    lat = rz.latency_steps
    assert ((lat >= 0) & (lat <= 1)).all()


def test_randomization_seed001_has_table_2s_ranges():
    rz = make_train_cfg(["randomization=seed001"]).randomization
    for entry, rng in SEED001_TABLE2.items():
        assert list(rz[entry]) == pytest.approx(rng, abs=1e-4), entry
