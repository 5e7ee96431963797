"""sim.backend=warp against the default mujoco_batch: the same Go1, stairs grid, randomization and actions on both,
Warp on its CPU device. One pair of envs for the module: the first Warp build compiles its kernels (about 35 s on
a 2-core CPU for a plane, more with the grid's boxes and height field; warp caches them for later runs).

Tolerances: Warp steps in float32 and stops its Newton solver at a tolerance of 1e-6 (MuJoCo: float64, 1e-8), so
the two drift apart where contacts switch (each robot lands from its spawn height); over the first second the
base heights stay within 1 cm and the joint angles within 0.05 rad of each other (measured: 2.0 mm and 0.018 rad
at worst, medians 2e-7 m and 2e-6 rad, every foot contact the same)."""

import mujoco
import pytest
import torch

pytest.importorskip("mujoco_warp", reason="the warp extra is not installed (pip install -e .[warp])")

from locomotion.env import LocomotionEnv  # noqa: E402
from locomotion.envcfg import make_env_cfg  # noqa: E402
from locomotion.errors import ConfigError  # noqa: E402
from locomotion.sim import SimCfg, validate  # noqa: E402
from locomotion.terms.exteroception import height_scan_base, height_scan_feet  # noqa: E402

SMALL_GRID = {"terrain.num_rows": 4, "terrain.num_cols": 2, "terrain.tile_size_m": 4.0, "terrain.border_m": 2.0,
              "sim.num_threads": 1}
BACKENDS = ("mujoco_batch", "warp")
N = 4


@pytest.fixture(scope="module")
def envs():
    return {b: LocomotionEnv(make_env_cfg(terrain="stairs", randomization="robust", num_envs=N,
                                          **SMALL_GRID, **{"sim.backend": b})) for b in BACKENDS}


@pytest.fixture(scope="module")
def standing(envs):
    """1 s (50 policy steps) of the homing targets from the same resets: per step base height above the
    ground, joint angles, foot contacts and forces, the star and grid height scans."""
    out = {}
    for b, env in envs.items():
        env.reset_all()
        feet, base = height_scan_feet(env), height_scan_base(env)
        rec = {k: [] for k in ("height", "joints", "contact", "force_z", "scan_feet", "scan_base")}
        for _ in range(50):
            env.step(torch.zeros(N, env.num_actions))
            s = env.state
            for k, v in (("height", env.base_height_m()), ("joints", s.joint_pos), ("contact", s.foot_contact),
                         ("force_z", s.foot_force_w[..., 2]), ("scan_feet", feet(env)), ("scan_base", base(env))):
                rec[k].append(v.clone())
        out[b] = {k: torch.stack(v) for k, v in rec.items()}
    return out


def test_same_randomized_model_in_every_world(envs):
    a, w = envs["mujoco_batch"].randomization, envs["warp"].randomization
    assert a is not None and w is not None
    assert torch.equal(a.params, w.params) and a.params[:, 0].std() > 0  # the same draws, per world
    base = envs["warp"].info.base_body_id
    mass_a, mass_w = (torch.as_tensor(r._fields["body_mass"][:, base]) for r in (a, w))  # the sims' own rows
    assert torch.allclose(mass_a.float(), mass_w) and mass_a.std() > 0


def test_standing_go1_base_height_and_joints_agree_over_one_second(standing):
    a, w = standing["mujoco_batch"], standing["warp"]
    assert (a["height"][-1] > 0.2).all()  # it stands
    dz, dq = (a["height"] - w["height"]).abs(), (a["joints"] - w["joints"]).abs()
    assert dz.max() < 0.01 and dq.max() < 0.05  # where one landing's contacts switched a substep apart
    assert dz.median() < 1e-4 and dq.median() < 1e-4  # elsewhere float32's rounding


def test_height_scan_and_contact_sensors_agree(standing):
    a, w = standing["mujoco_batch"], standing["warp"]
    assert (a["contact"][-10:] == w["contact"][-10:]).all()  # standing: every foot down on both
    assert (a["contact"] == w["contact"]).float().mean() > 0.99  # landing: a foot may touch a substep apart
    assert ((a["force_z"] - w["force_z"]).abs()[-10:] < 0.1 * a["force_z"].abs().max()).all()
    for scan in ("scan_feet", "scan_base"):  # a sample near a riser's edge may fall on either side of it
        assert ((a[scan] - w[scan]).abs() < 0.01).float().mean() > 0.99


def test_fall_and_riser_contact_end_alike(envs):
    """World 0 upside down (a fall), 1 and 2 run at 3 m/s off the top step and into the pit's risers on the
    hardest row, 3 stands: every termination term hits the same worlds at the same steps."""
    hits = {}
    for b, env in envs.items():
        o = torch.as_tensor(env.terrain.origins_w, dtype=torch.float32)
        env.place(torch.arange(N), torch.stack([o[0, 0, :2], o[-1, 0, :2], o[-1, 1, :2], o[1, 1, :2]]), torch.zeros(N))
        q, v = env.info.base_qpos_adr, env.info.base_qvel_adr
        env.sim.qpos[0, q + 3 : q + 7] = torch.tensor([0.0, 1.0, 0.0, 0.0])
        env.sim.qvel[1:3, v] = 3.0
        steps = []
        for _ in range(20):
            env.step(torch.zeros(N, env.num_actions))
            steps.append(env.termination_manager.hits.clone())
        hits[b] = torch.stack(steps)  # (step, term, world)
    assert torch.equal(hits["mujoco_batch"], hits["warp"])
    names = [name for name, *_ in envs["warp"].termination_manager.terms]
    ended = hits["warp"].any(0)
    assert ended[names.index("bad_orientation"), 0] and ended[names.index("illegal_contact"), 1:3].all()
    assert not ended[:, 3].any()


def test_what_warp_lacks_is_refused_in_one_line(envs):
    from locomotion.sim_warp import WarpSim

    model = mujoco.MjModel.from_xml_string("<mujoco><option solver='PGS'/><worldbody><geom size='1 1 .1' "
                                           "type='box'/></worldbody></mujoco>")
    with pytest.raises(ConfigError, match="sim.backend: warp does not support this model: mjSOL_PGS") as e:
        WarpSim(model, 2)
    assert "\n" not in str(e.value)
    with pytest.raises(ConfigError, match="cannot set the model field geom_type per world"):
        envs["warp"].sim.expand("geom_type")
    with pytest.raises(ConfigError, match="sim.backend: unknown backend 'physx'; known: mujoco_batch, warp"):
        validate(SimCfg(backend="physx"))
    with pytest.raises(ConfigError, match="sim.skip_static_geoms"):
        validate(SimCfg(backend="warp", skip_static_geoms=True))
