"""Config fuzzer (issue #27): random overrides on every app's schema (train, evaluate, distill, replay,
terrain_export), 1-3 per example: a real key (or a config group, or a typo of a key) with a value of the
wrong type, out of range, empty, NaN/inf, huge, tiny, malformed, or a plausible one near its default.

Guarantee, per example, through the CLI's own in-process precheck (compose + the app's validate):
  (b) it is refused with exit code 2 and ONE stderr line that names a key (a ConfigError, or the CLI's
      one-line Hydra/OmegaConf message); any other exception is a failure showing the override list; or
  (a) it passes, and then no typo'd key was accepted, no value breaks the issue's rules (NaN/inf never
      accepted for a numeric key; probabilities and discount factors in [0, 1]; rates > 0; counts are
      integers >= 1), and for train the env builds (<= 8 envs: huge sizes are validated, never built) and
      steps once with finite observations and rewards (a one-line ConfigError while building is also fine).

FUZZ_EXAMPLES (default 250) is the total over the five apps; runs are derandomized (reproducible in CI).
"""

import atexit
import contextlib
import copy
import functools
import io
import math
import os
import re
import shutil
import tempfile
from pathlib import Path
from unittest import mock

import hydra
import pytest
import torch
from hypothesis import HealthCheck, Phase, given, note, settings
from hypothesis import strategies as st
from omegaconf import AnyNode, DictConfig, ListConfig, OmegaConf

from locomotion.apps._cli import precheck
from locomotion.env import LocomotionEnv
from locomotion.envcfg import to_plain_dict, to_typed
from locomotion.errors import ConfigError
from locomotion.eval.config import validate_evaluate
from locomotion.eval.replay import validate_replay
from locomotion.learn.distill.distill import validate_distill
from locomotion.learn.ppo.ppo import validate_train
from locomotion.schemas import compose, expand_term_overrides, register_schemas
from locomotion.terrain_export import validate as validate_terrain_export

TOTAL = int(os.environ.get("FUZZ_EXAMPLES", "250"))
SHARE = {"train": 0.6, "distill": 0.1, "evaluate": 0.1, "replay": 0.1, "terrain_export": 0.1}
VALIDATE = {"train": validate_train, "distill": validate_distill, "evaluate": validate_evaluate,
            "replay": validate_replay, "terrain_export": validate_terrain_export}
BASE = {"train": ["num_envs=2", "sim.num_threads=1"], "distill": ["teacher={teacher}"],
        "evaluate": ["checkpoint={teacher}"], "replay": ["checkpoint={teacher}", "terrain=rough"], "terrain_export": []}
CHOICES = {  # config groups, and settings not in the default config, with good and bad choices
    "train": {"robot": ["anymal_c", "hexapod", "nosuchbot"], "terrain": ["rough", "stairs", "nosuch"],
              "task": ["rough_teacher", "nosuch"], "randomization": ["teacher", "seed001", "nosuch"],
              "algo": ["ppo", "nosuch"], "+experiment": ["teacher_rough", "hexapod", "nosuch"],
              "++algo.ppo.optimizer": ["adam", "sgd", "bogus", "1"], "++algo.ppo.schedule": ["fixed", "null", "[]"]},
    "replay": {"terrain": ["stairs", "null", "nosuch"]}, "terrain_export": {"terrain": ["stairs", "flat"]}}
GROUP_NAMES = {"robot", "terrain", "task", "randomization", "algo", "experiment"}
TYPOS = ["nosuchkey", "+nosuchkey", "++nosuch.key", "algo.ppo.gama", "+algo.ppo.gama", "sim.timestep",
         "task.rewards.tracking_lin_vel.wieght", "+task.rewards.not_a_term.weight", "+task.rewards.stand_still.wieght",
         "+terrain.proportions.lava", "+task.terminations.bad_orientation.params.max_yaw_rad"]
WILD = ["nan", "inf", "-inf", "1e308", "-1e308", "1e-300", "0", "-1", "-0.5", "0.5", "1.5", "2", "1000000000",
        "abc", "''", "null", "true", "[]", "[1]", "[1,-1]", "[0,inf]", "[nan,0]", "[1,2,3]", "[a,b]", "{a: 1}", "[1,2"]
# The rules on accepted values, by dotted key (first match wins): counts (or 0), [0, 1], > 0.
RULES = [(r"(^|\.)(num_threads|noise_curriculum_iterations|max_init_level|video_every)$", "count0"),
         (r"(^|\.)(num_\w+|\w+_iterations|decimation|save_interval|envs_per_command|gradient_length|rnn_\w+_(dim|layers)"
          r"|torch_threads|video_(width|height)|length|\w*hidden_dims)$", "count"),
         (r"algo\.ppo\.(gamma|lam|clip_param)$|_fraction$|(^|\.)beta(_decay)?$|noise_scale_start$|_prob$"
          r"|difficult(y_range|ies)$", "unit"),
         (r"learning_rate$|base_frequency_hz$|desired_kl$|max_grad_norm$|init_noise_std$", "positive")]
OK = {"count0": lambda x: isinstance(x, int) and x >= 0, "count": lambda x: isinstance(x, int) and x >= 1,
      "unit": lambda x: 0.0 <= x <= 1.0, "positive": lambda x: x > 0, None: lambda x: True}
HEAVY = re.compile(r"^(num_envs|sim\.|terrain\.|task\.actions\.ik_iterations|curriculum\.|.*\.params\.)")
REAL_COMPOSE, COMPOSED = hydra.compose, {}


def compose_fast(config_name: str, overrides: list[str]):
    """hydra.compose, with each choice of config groups composed once (Hydra's defaults list: 90 % of its
    time); the other overrides go through Hydra's own code for them, as in compose (config_loader_impl.py)."""
    from hydra._internal.config_loader_impl import ConfigLoaderImpl
    from hydra.core.override_parser.overrides_parser import OverridesParser
    parsed = OverridesParser.create().parse_overrides(overrides)
    if any(o.is_sweep_override() for o in parsed):
        return REAL_COMPOSE(config_name=config_name, overrides=overrides)
    groups = tuple(o.input_line for o in parsed if o.key_or_group in GROUP_NAMES)
    if (config_name, groups) not in COMPOSED:
        COMPOSED[config_name, groups] = REAL_COMPOSE(config_name=config_name, overrides=list(groups))
    cfg = copy.deepcopy(COMPOSED[config_name, groups])
    ConfigLoaderImpl._apply_overrides_to_config([o for o in parsed if o.input_line not in groups], cfg)
    return cfg


@functools.cache
def files() -> dict:
    """A checkpoint without weights carrying the config of `train +experiment=teacher_rough`, and bad files."""
    d = tempfile.mkdtemp(prefix="config_fuzz_")
    atexit.register(shutil.rmtree, d, ignore_errors=True)
    cfg = to_plain_dict(compose("train", ["+experiment=teacher_rough"]))
    torch.save({"actor_state_dict": {}, "iter": 0, "infos": {"config": cfg}}, f"{d}/teacher.pt")
    torch.save({}, f"{d}/empty.pt")
    Path(f"{d}/text.pt").write_text("not a checkpoint")
    return {"teacher": f"{d}/teacher.pt", "paths": [f"{d}/empty.pt", f"{d}/text.pt", d, "/nonexistent/m.pt"]}


def plain(v):  # a config value as plain Python
    return OmegaConf.to_container(v) if OmegaConf.is_config(v) else v


@functools.cache
def schema(app: str) -> dict:
    """{dotted key: (default value, its OmegaConf node)} of every leaf of the app's composed default config."""
    out, todo = {}, [("", compose(app, [o.format(**files()) for o in BASE[app]]))]
    while todo:
        prefix, node = todo.pop()
        for k in node.keys():
            child, key = node._get_node(k), f"{prefix}{k}"
            if isinstance(child, DictConfig) and not child._is_none() and len(child):
                todo.append((key + ".", child))
            elif re.fullmatch(r"\w+", str(k)):  # not robot.kp's regex keys
                out[key] = (plain(OmegaConf.select(node, str(k))), child)
    return out


def near(default, key: str) -> list[str]:
    """Plausible values: the default and a few around it (so that some examples pass)."""
    if re.search(r"(^|\.)(checkpoint|teacher|resume|init_from)$", key):
        return [files()["teacher"]] + files()["paths"]
    if isinstance(default, bool) or default is None:
        return ["true", "false"]
    if isinstance(default, (int, float)):
        return [str(type(default)(x)) for x in (default, default * 2, default / 2, default + 1, -default)]
    if isinstance(default, list) and len(default) == 2 and all(isinstance(v, (int, float)) for v in default):
        lo, hi = default
        return [f"[{lo},{hi}]", f"[{hi},{lo}]", f"[{lo},{lo}]", f"[{2 * lo},{2 * hi}]"]
    return [str(default).replace(" ", "")]


@st.composite
def overrides(draw, app: str) -> list[str]:
    keys, out, used = schema(app), [], set()
    terms = [k for k in sorted(keys) if ".terms." in k]  # many and alike: drawn 1 time in 5
    pools = [[k for k in sorted(keys) if k not in terms]] * 4 + ([terms] if terms else [])
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["key"] * 8 + ["typo", "choice"]))
        if kind == "choice" and app in CHOICES:
            key = draw(st.sampled_from(sorted(CHOICES[app])))
            value = draw(st.sampled_from(CHOICES[app][key]))
        elif kind == "typo":
            key, value = draw(st.sampled_from(TYPOS + [k + "x" for k in sorted(keys)[::10]])), "1"
        else:
            key = draw(st.sampled_from(pools).flatmap(st.sampled_from))
            value = draw(st.sampled_from(WILD) | st.sampled_from(near(keys[key][0], key)))
        if key.lstrip("+") not in used:
            used.add(key.lstrip("+"))
            out.append(f"{key}={value}")
    return out


def violation(key: str, v, default_and_node: tuple) -> str | None:
    """What is wrong with an accepted value by the issue's rules, or None."""
    default, node = default_and_node
    if v is None:  # null is an off switch of typed Optional fields; a free-form dict entry has no such meaning
        return "null accepted" if isinstance(node, AnyNode) and default is not None else None
    if isinstance(node, ListConfig):
        numeric = node._metadata.element_type in (int, float) or all(type(x) in (int, float) for x in default or [1])
    else:
        numeric = type(node).__name__ in ("FloatNode", "IntegerNode") or type(default) in (int, float)
    values = v if isinstance(v, list) else [v]
    if not numeric:
        return None
    if any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in values):
        return f"non-number {v!r} accepted"
    if not all(math.isfinite(x) for x in values):
        return f"non-finite {v!r} accepted"
    rule = next((r for pattern, r in RULES if re.search(pattern, key)), None)
    return None if all(OK[rule](x) for x in values) else f"{v!r} accepted, breaks rule {rule!r}"


def names_a_key(line: str, fuzzed: list[str], keys) -> bool:
    """The line names a fuzzed key, or starts with a key of the config or the part of a fuzzed key it refuses."""
    m = re.match(r"error: ([\w.]+)[/:]", line)
    return any(k in line for k in fuzzed) or bool(m) and any(k == m[1] or k.startswith(m[1] + ".")
                                                             for k in [*keys, *fuzzed])


def check(app: str, fuzzed: list[str]) -> None:
    keys, seen, err = schema(app), [], io.StringIO()
    fuzzed_keys = [o.split("=", 1)[0].lstrip("+") for o in fuzzed]
    base = [o.format(**files()) for o in BASE[app] if o.split("=", 1)[0] not in fuzzed_keys]
    argv = expand_term_overrides(base + fuzzed)
    note(f"argv: {argv}")
    register_schemas()
    with mock.patch("hydra.compose", compose_fast), contextlib.redirect_stderr(err), pytest.raises(SystemExit) as exit_:
        precheck(app, argv, lambda cfg: (seen.append(cfg), VALIDATE[app](cfg)))
        raise SystemExit(0)  # passed validation
    lines = [line for line in err.getvalue().splitlines() if line.strip()]
    if exit_.value.code != 0:
        assert exit_.value.code == 2 and len(lines) == 1 and lines[0].startswith("error: "), (argv, lines)
        assert names_a_key(lines[0], fuzzed_keys, keys), f"{argv}: error names no key: {lines[0]}"
        return
    typos = [k for k in fuzzed_keys if k in {t.lstrip("+") for t in TYPOS} or k[:-1] in keys and k.endswith("x")]
    bad = {k: violation(k, plain(OmegaConf.select(seen[-1], k)), keys[k]) for k in fuzzed_keys if k in keys}
    if app == "train":
        build_and_step(seen[-1], fuzzed_keys)
    assert not typos, f"{argv} passed validation with unknown key(s) {typos}"
    assert not any(bad.values()), f"{argv} passed validation: {({k: v for k, v in bad.items() if v})}"


def build_and_step(cfg, fuzzed_keys: list[str]) -> None:
    for k in filter(HEAVY.match, fuzzed_keys):
        values = plain(OmegaConf.select(cfg, k))
        for x in values if isinstance(values, list) else [values]:
            if isinstance(x, (int, float)) and not isinstance(x, bool) and (abs(x) > 64 or 0 < abs(x) < 1e-3) \
                    and not k.startswith("sim.timestep"):
                return  # a size: validated, not built
    if cfg.num_envs > 8:
        return
    try:
        env = LocomotionEnv(to_typed(cfg))
    except ConfigError as e:
        top = e.key.split(".")[0]
        assert "\n" not in str(e) and any(k.split(".")[0] == top for k in schema("train")), str(e)
        return
    obs, reward, _, _ = env.step(torch.zeros(env.num_envs, env.num_actions))
    for group, x in obs.items():
        assert torch.isfinite(x).all(), f"non-finite observation {group}: {x}"
    assert torch.isfinite(reward).all(), f"non-finite reward {reward}"


@pytest.mark.parametrize("app", list(SHARE))
def test_fuzz(app):
    @settings(max_examples=max(1, round(TOTAL * SHARE[app])), deadline=None, derandomize=True, database=None,
              phases=[Phase.explicit, Phase.generate, Phase.shrink], suppress_health_check=[HealthCheck.too_slow])
    @given(fuzzed=overrides(app))
    def fuzz(fuzzed):
        check(app, fuzzed)

    torch.set_num_threads(1)
    fuzz()
