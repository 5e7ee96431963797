"""Export a trained policy as a self-describing file pair: TorchScript and ONNX with a dynamic batch, and the
metadata a runner outside this env needs (docs/deploy.md). One path for every policy kind:

  mlp      obs [batch, D] -> actions [batch, A]
  gru      obs, h_in [layers, batch, H] -> actions, h_out        (the recurrent DAgger student)
  lstm     obs, h_in, c_in -> actions, h_out, c_out
  encoders_mlp  obs -> actions   (seed 004's teacher: encoded groups after the proprioception; export_encoders.py)
  rma      obs, z_in [batch, Z], age_in [batch, 1] -> actions, z_out, age_out   (RMA phase 2: phi every k steps;
           a robot starts with z 0 and age k, so phi runs at its first step; learn/distill/rma.py)

An RMA phase-1 policy (it reads the true env parameters) exports as `mlp` with those parameters' terms after
its proprioception, a phase-2 policy its adaptation history's.

The metadata (`policy.json` beside the model, and the same JSON under the ONNX metadata_props key
`locomotion_policy`) names the observation terms in order with their columns, scales, clips and params,
the joints in action order, the homing pose, the action's kind/scale/clip, kp/kd and effort limits, the
physics timestep and decimation, the height-scan pattern, the command layout and the training config's hash.

Long: one module for every kind a runner outside this env may load, so their metadata cannot drift apart.
"""

from __future__ import annotations

import copy
import hashlib
import json
from pathlib import Path

import torch
from omegaconf import OmegaConf

from locomotion.constants import GROUND_FRICTION
from locomotion.learn.io import export_encoders

METADATA_KEY = "locomotion_policy"
FORMAT = "locomotion-policy/2"  # deploy/policy.py reads it; deploy/policy_schema.json describes it
COMMAND_LAYOUT = ["lin_vel_x_m_s", "lin_vel_y_m_s", "ang_vel_z_rad_s"]  # velocity_command's columns, base frame


def _recurrent(model) -> str | None:
    rnn = getattr(getattr(model, "rnn", None), "rnn", None)
    if isinstance(rnn, torch.nn.LSTM):
        return "lstm"
    if isinstance(rnn, torch.nn.GRU):
        return "gru"
    return None


def _deterministic_head(model) -> torch.nn.Module:
    dist = getattr(model, "distribution", None)
    return dist.as_deterministic_output_module() if dist is not None else torch.nn.Identity()


class _Mlp(torch.nn.Module):
    def __init__(self, model):
        super().__init__()
        # only these: the model's distribution holds non-leaf tensors from the last update
        self.normalizer = copy.deepcopy(model.obs_normalizer).cpu().eval()
        self.mlp = copy.deepcopy(model.mlp).cpu().eval()
        self.head = _deterministic_head(model)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.head(self.mlp(self.normalizer(obs)))


class _Gru(_Mlp):
    def __init__(self, model):
        super().__init__(model)
        self.rnn = copy.deepcopy(model.rnn.rnn).cpu().eval()

    def forward(self, obs: torch.Tensor, h_in: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        x, h = self.rnn(self.normalizer(obs).unsqueeze(0), h_in)
        return self.head(self.mlp(x.squeeze(0))), h


class _Lstm(_Gru):
    def forward(  # type: ignore[override]
        self, obs: torch.Tensor, h_in: torch.Tensor, c_in: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        x, (h, c) = self.rnn(self.normalizer(obs).unsqueeze(0), (h_in, c_in))
        return self.head(self.mlp(x.squeeze(0))), h, c


class _LatentMlp(_Mlp):
    """RMA phase 1: obs = [proprioception, the latent group's input], z = latent_net(latent input)."""

    def __init__(self, model):
        super().__init__(model)
        self.split = int(model.obs_dim)
        self.latent_normalizer = copy.deepcopy(model.latent_normalizer).cpu().eval()
        self.latent_net = copy.deepcopy(model.latent_net).cpu().eval()

    def z(self, obs: torch.Tensor) -> torch.Tensor:
        return self.latent_net(self.latent_normalizer(obs[:, self.split :]))

    def act(self, obs: torch.Tensor, z: torch.Tensor) -> torch.Tensor:
        return self.head(self.mlp(torch.cat([self.normalizer(obs[:, : self.split]), z], dim=1)))

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.act(obs, self.z(obs))


class _Rma(_LatentMlp):
    """RMA phase 2: phi re-estimates z when a robot's age (steps since it last ran) reaches every_k_steps."""

    def __init__(self, model):
        super().__init__(model)
        self.every_k_steps = float(model.every_k_steps)

    def forward(  # type: ignore[override]
        self, obs: torch.Tensor, z_in: torch.Tensor, age_in: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        due = age_in >= self.every_k_steps
        z = torch.where(due, self.z(obs), z_in)
        age = torch.where(due, torch.zeros_like(age_in), age_in) + 1.0
        return self.act(obs, z), z, age


def _kind(model) -> str:
    if export_encoders.has_encoders(model):
        return export_encoders.KIND
    if hasattr(model, "every_k_steps"):
        return "rma"
    if hasattr(model, "latent_net"):
        return "latent_mlp"
    return _recurrent(model) or "mlp"


def policy_groups(model) -> list[str]:
    """The observation groups a model reads, in the order its exported input concatenates them."""
    groups = list(getattr(model, "obs_groups", None) or ["policy"])
    latent = getattr(model, "latent_group", None)
    return (groups + [latent] if latent else groups) + export_encoders.encoded_groups(model)


def _io(kind: str) -> tuple[list[str], list[str]]:
    state = {
        "mlp": [],
        "latent_mlp": [],
        export_encoders.KIND: [],
        "gru": ["h"],
        "lstm": ["h", "c"],
        "rma": ["z", "age"],
    }[kind]
    return ["obs"] + [f"{s}_in" for s in state], ["actions"] + [f"{s}_out" for s in state]


def _state_specs(kind: str, module) -> list[dict]:
    """Each state input: its shape without the batch axis, where the batch axis goes, its value at a start."""
    if kind in ("gru", "lstm"):
        rnn = module.rnn
        spec = {"shape": [rnn.num_layers, rnn.hidden_size], "batch_axis": 1, "initial": 0.0}
        return [{"name": n, **spec} for n in ("h", "c")[: 1 if kind == "gru" else 2]]
    if kind == "rma":
        return [
            {"name": "z", "shape": [int(module.latent_net[-1].out_features)], "batch_axis": 0, "initial": 0.0},
            {"name": "age", "shape": [1], "batch_axis": 0, "initial": module.every_k_steps},
        ]
    return []


def config_hash(cfg) -> str:
    """sha256 of the resolved training config's YAML: two exports of one run share it."""
    text = OmegaConf.to_yaml(OmegaConf.create(OmegaConf.to_container(OmegaConf.create(cfg), resolve=True)))
    return hashlib.sha256(text.encode()).hexdigest()


def _action_params(actions, term) -> dict:
    """The action kind's own settings: its config less kind, scale and clip (a CPG's pattern, IK iterations);
    a task-space kind's foot boxes too (L, 3 corners, m, leg frames: robot.foot_box_m or the kinematics')."""
    node = OmegaConf.to_container(OmegaConf.create(actions), resolve=True)
    assert isinstance(node, dict)
    params = {str(k): v for k, v in node.items() if k not in ("kind", "scale", "clip")}
    if actions.kind in ("task_space", "task_space_ik"):
        params["foot_box_m"] = {"lo": term.box_lo.tolist(), "hi": term.box_hi.tolist()}
    return params


def policy_metadata(env, run_config: dict, *, model=None) -> dict:
    """What the policy reads and drives, from the env it acts in (its EnvCfg: robot, sim, task, terrain);
    run_config (the resolved config a checkpoint stores) gives the hash; model, the observation groups it reads
    (default: `policy`)."""
    import mujoco

    from locomotion.deploy.robot_files import model_hashes
    from locomotion.robot import resolve_mjcf

    cfg = env.cfg
    om = env.obs_manager
    if not om.groups:
        env.get_observations()
    t = cfg.task
    terms = []
    for group, name, dim in (
        (g, name, dim)
        for g in (policy_groups(model) if model is not None else ["policy"])
        for name, _, _, dim in om.groups[g][0]
    ):
        tc = env.cfg.task.observations[group].terms[name]
        params = OmegaConf.to_container(OmegaConf.create(dict(tc.params)), resolve=True)
        assert isinstance(params, dict)
        terms.append(
            {
                "name": name,
                "group": group,
                "func": tc.func or name,
                "dim": int(dim),
                "scale": float(tc.scale),
                "clip": None if tc.clip is None else float(tc.clip),
                "params": params,
                "history_length": int(tc.history_length),  # > 0: that many frames of the term, newest first
            }
        )
    info, model, a = env.info, env.model, env.action_term
    ctrl_limited = model.actuator_ctrllimited[info.actuator_ids].astype(bool)
    ctrl_range = [
        model.actuator_ctrlrange[i].tolist() if lim else None
        for i, lim in zip(info.actuator_ids, ctrl_limited, strict=True)
    ]
    rings = None
    for term in terms:
        if term["func"] in ("height_scan_feet", "height_scan_feet_noisy"):
            from locomotion.sensors.height_scan import DEFAULT_RINGS

            rings = [list(r) for r in (term["params"].get("rings") or DEFAULT_RINGS)]
    terminations = OmegaConf.to_container(OmegaConf.create(dict(t.terminations)), resolve=True)
    terrain = None
    if cfg.terrain.kind == "grid":
        from locomotion.envcfg import terrain_config

        terrain = terrain_config(cfg.terrain).to_dict()
    r = cfg.robot
    return {
        "format": FORMAT,
        "observation": {"dim": sum(x["dim"] for x in terms), "terms": terms},
        "action": {
            "kind": t.actions.kind,
            "dim": int(a.dim),
            "scale": float(getattr(a, "scale", 1.0)),
            "clip": float(t.actions.clip),
            "target": "homing + scale * clip(action)" if t.actions.kind == "joint_position" else t.actions.kind,
            "params": _action_params(t.actions, a),
        },
        "robot": {
            "name": r.name,
            "mjcf": str(r.mjcf),
            **model_hashes(resolve_mjcf(str(r.mjcf))),
            "base_body": r.base_body,
            "foot_bodies": list(r.foot_bodies),
            "termination_contact_bodies": list(r.termination_contact_bodies),
            "joint_names": list(info.joint_names),
            "homing_pose_rad": info.default_joint_pos.tolist(),
            "kp_nm_per_rad": info.kp.tolist(),
            "kd_nm_s_per_rad": info.kd.tolist(),
            "effort_limit_nm": [None if v == float("inf") else float(v) for v in info.effort_limits],
            "target_range_rad": ctrl_range,
            "joint_range_rad": [
                [None if abs(v) == float("inf") else float(v) for v in lim] for lim in info.joint_limits
            ],
            "init_base_height_m": float(r.init_base_height_m),
            "nominal_base_height_m": float(r.nominal_base_height_m),
        },
        "physics": {
            "timestep_s": float(cfg.sim.timestep_s),
            "decimation": int(cfg.sim.decimation),
            "control_period_s": float(cfg.sim.timestep_s * cfg.sim.decimation),
            "solver_iterations": int(cfg.sim.solver_iterations),
            "ls_iterations": int(cfg.sim.ls_iterations),
            "cone": mujoco.mjtCone(model.opt.cone).name.removeprefix("mjCONE_").lower(),
            "integrator": mujoco.mjtIntegrator(model.opt.integrator).name.removeprefix("mjINT_").lower(),
            "ground_friction": list(GROUND_FRICTION),
        },
        "height_scan": None
        if rings is None
        else {"pattern": "star", "rings_m_count": rings, "frame": "yaw-aligned, around each foot"},
        "command": {
            "layout": COMMAND_LAYOUT,
            "lin_vel_x_m_s": list(t.commands.lin_vel_x),
            "lin_vel_y_m_s": list(t.commands.lin_vel_y),
            "ang_vel_z_rad_s": list(t.commands.ang_vel_z),
            "directions": None if t.commands.directions is None else list(t.commands.directions),
            "goal": None if t.goal is None else {"reach_radius_m": float(t.goal.reach_radius_m)},
        },
        "episode_length_s": float(t.episode_length_s),
        "terminations": terminations,
        "terrain": terrain,
        "config_sha256": config_hash(run_config),
    }


def export_policy(model, out_dir: str | Path, metadata: dict, *, name: str = "policy") -> dict:
    """Writes <name>.pt (TorchScript), <name>.onnx and <name>.json into out_dir; returns their paths."""
    import onnx

    kind = _kind(model)
    classes = {"mlp": _Mlp, "latent_mlp": _LatentMlp, "gru": _Gru, "lstm": _Lstm, "rma": _Rma}
    classes[export_encoders.KIND] = export_encoders.EncodersMlp
    module = classes[kind](model).eval()
    inputs, outputs = _io(kind)
    obs_dim = int(metadata["observation"]["dim"])
    states = _state_specs(kind, module)
    dummy = [torch.zeros(1, obs_dim)]
    for st in states:
        shape = list(st["shape"])
        shape.insert(st["batch_axis"], 1)
        dummy.append(torch.full(shape, float(st["initial"])))
    recurrent = None
    if kind in ("gru", "lstm"):
        rnn = module.rnn
        recurrent = {"kind": kind, "layers": rnn.num_layers, "hidden": rnn.hidden_size}
    metadata = {**metadata, "recurrent": recurrent}
    metadata = {**metadata, "policy": {"kind": kind, "inputs": inputs, "outputs": outputs, "state": states}}
    with torch.no_grad():
        expect = module(*dummy)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {k: out / f"{name}.{k}" for k in ("pt", "onnx", "json")}
    torch.jit.script(module).save(str(paths["pt"]))
    axis = {st["name"]: st["batch_axis"] for st in states}
    batch_axis = {n: {axis.get(n.rsplit("_", 1)[0], 0): "batch"} for n in inputs + outputs}
    torch.onnx.export(
        module,
        tuple(dummy),
        str(paths["onnx"]),
        input_names=inputs,
        output_names=outputs,
        dynamic_axes=batch_axis,
        opset_version=17,
        dynamo=False,
    )
    text = json.dumps(metadata, indent=1)
    proto = onnx.load(str(paths["onnx"]))
    entry = proto.metadata_props.add()
    entry.key, entry.value = METADATA_KEY, text
    onnx.save(proto, str(paths["onnx"]))
    paths["json"].write_text(text + "\n")
    del expect
    return {k: str(v) for k, v in paths.items()}
