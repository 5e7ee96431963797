"""An exported policy: its ONNX session, its metadata, and its recurrent state per robot."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from locomotion.deploy.schema import policy_schema, problem
from locomotion.errors import ConfigError

METADATA_KEY = "locomotion_policy"  # learn/io/export.py writes it (this module must not import that one)
FORMAT = "locomotion-policy/2"  # /2 added robot.mjcf_sha256, robot.assets, robot.joint_range_rad, action.params
REQUIRED = ("observation", "action", "robot", "physics", "policy")
JOINT_SPACE_ACTIONS = ("joint_position", "joint_range", "torque")  # one action per joint


def _read_metadata(path: Path, session, key: str) -> dict:
    text = session.get_modelmeta().custom_metadata_map.get(METADATA_KEY)
    side = path.with_suffix(".json")
    if text is None and side.is_file():
        text = side.read_text()
    if text is None:
        raise ConfigError(
            key,
            f"{path} carries no {METADATA_KEY!r} metadata and there is no {side.name} beside it "
            "(an export from before metadata: `export-policy checkpoint=<its checkpoint>` writes them)",
        )
    try:
        meta = json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(key, f"{path}: its metadata is not JSON ({e.msg} at {e.pos})") from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        fmt = meta.get("format") if isinstance(meta, dict) else None
        raise ConfigError(
            key,
            f"{path}: metadata format {fmt!r}, this runner reads {FORMAT!r} "
            "(`export-policy checkpoint=<its checkpoint>` re-exports it)",
        )
    bad = problem(meta, policy_schema())
    if bad:
        raise ConfigError(key, f"{path}: metadata breaks deploy/policy_schema.json at {bad}")
    return meta


def _state_specs(meta: dict) -> list[dict]:
    """The policy's state inputs (learn/io/export.py); exports from before `policy.state` name a recurrent one."""
    if "state" in meta["policy"]:
        return list(meta["policy"]["state"])
    rec = meta.get("recurrent")
    if not rec:
        return []
    names = [n.removesuffix("_in") for n in meta["policy"]["inputs"][1:]]
    return [
        {"name": n, "shape": [int(rec["layers"]), int(rec["hidden"])], "batch_axis": 1, "initial": 0.0} for n in names
    ]


class OnnxPolicy:
    """obs (B, D) float32 -> actions (B, A); a recurrent policy keeps one state per robot (reset(ids))."""

    def __init__(self, path: str | Path, *, key: str = "policy", threads: int = 1):
        import onnxruntime as ort

        self.path = Path(path)
        if not self.path.is_file():
            raise ConfigError(key, f"file not found: {self.path}")
        opts = ort.SessionOptions()
        opts.intra_op_num_threads, opts.inter_op_num_threads = threads, 1
        opts.log_severity_level = 3
        try:
            self.session = ort.InferenceSession(str(self.path), opts, providers=["CPUExecutionProvider"])
        except Exception as e:
            raise ConfigError(key, f"{self.path} is not an ONNX model ({str(e).splitlines()[0][:200]})") from None
        self.meta = _read_metadata(self.path, self.session, key)
        self._check_model(key)
        self.obs_dim = int(self.meta["observation"]["dim"])
        self.action_dim = int(self.meta["action"]["dim"])
        self.state_specs = _state_specs(self.meta)
        self.state: list[np.ndarray] = []

    def _check_model(self, key: str) -> None:
        """The metadata must describe this model: its input and output names and widths."""
        m = self.meta
        names_in = [i.name for i in self.session.get_inputs()]
        names_out = [o.name for o in self.session.get_outputs()]
        if names_in != m["policy"]["inputs"] or names_out != m["policy"]["outputs"]:
            raise ConfigError(
                key,
                f"{self.path}: model inputs/outputs {names_in}/{names_out}, metadata says "
                f"{m['policy']['inputs']}/{m['policy']['outputs']}",
            )
        d_obs = self.session.get_inputs()[0].shape[-1]
        d_act = self.session.get_outputs()[0].shape[-1]
        dims = sum(int(t["dim"]) for t in m["observation"]["terms"])
        if d_obs != m["observation"]["dim"] or dims != d_obs:
            raise ConfigError(key, f"{self.path}: model takes {d_obs} observations, its metadata lists {dims}")
        if d_act != m["action"]["dim"]:
            raise ConfigError(key, f"{self.path}: model gives {d_act} actions, its metadata says {m['action']['dim']}")
        joints = len(m["robot"]["joint_names"])
        if m["action"]["kind"] in JOINT_SPACE_ACTIONS and d_act != joints:  # others (cpg, task space) map to joints
            raise ConfigError(key, f"{self.path}: model gives {d_act} actions, metadata has {joints} joints")

    def start(self, num_robots: int) -> None:
        """Each state input at its starting value for num_robots robots (a GRU's zeros, RMA's z and age)."""
        self.num_robots = num_robots
        self.state = []
        for spec in self.state_specs:
            shape = list(spec["shape"])
            shape.insert(spec["batch_axis"], num_robots)
            self.state.append(np.full(shape, float(spec["initial"]), np.float32))

    def reset(self, ids) -> None:
        for s, spec in zip(self.state, self.state_specs, strict=True):
            index = [slice(None)] * s.ndim
            index[spec["batch_axis"]] = ids
            s[tuple(index)] = float(spec["initial"])

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        feed = {"obs": np.asarray(obs, np.float32)}
        names = self.meta["policy"]["inputs"]
        feed.update({n: s for n, s in zip(names[1:], self.state, strict=True)})
        out = self.session.run(None, feed)
        if self.state:
            self.state = [np.ascontiguousarray(o) for o in out[1:]]
        return np.asarray(out[0])
