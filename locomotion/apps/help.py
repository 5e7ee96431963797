"""`<app> --help`: the app's one line (apps/registry.py), then each of its own settings with its default
and the comment its dataclass gives it, its config groups and their options, and which settings take a
run name or a shipped policy. Built from the schema and (Hydra apps) the composed config, so it cannot
drift from what the app reads."""

from __future__ import annotations

import dataclasses
import inspect
import re
from pathlib import Path

from locomotion.apps.registry import APPS, App, load

HELP_FLAGS = ("--help", "-h")
_FIELD = re.compile(r"^    (\w+)\s*:")
_CONF_DIR = Path(__file__).resolve().parents[2] / "conf"


def wants_help(argv: list[str]) -> bool:
    return any(a in HELP_FLAGS for a in argv)


def field_comments(cls: type) -> dict[str, str]:
    """field -> its comment in the class source: the one on its own lines, else the block just above it."""
    comments: dict[str, str] = {}
    above: list[str] = []
    current = None
    for line in inspect.getsource(cls).splitlines()[1:]:
        stripped = line.strip()
        if stripped.startswith("#"):
            above.append(stripped.lstrip("# "))
            continue
        m = _FIELD.match(line)
        if m:
            current = m.group(1)
            if above:
                comments[current] = " ".join(above)
            above = []
        code, hash_, comment = line.partition("  #")
        if hash_ and current and not code.strip().startswith(("def ", "@")):
            comments[current] = comment.strip()
        if stripped.startswith(("def ", "@")):
            break
    return comments


def _default(f: dataclasses.Field):
    if f.default is not dataclasses.MISSING:
        return f.default
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    return "???"


def _show(value) -> str:
    if isinstance(value, dict):
        return f"{{{', '.join(f'{k}: {_show(v)}' for k, v in value.items())}}}" if value else "{}"
    if isinstance(value, list):
        return f"[{', '.join(_show(v) for v in value)}]"
    return "null" if value is None else str(value)


def _config_groups(config: str) -> dict[str, list[str]]:
    """conf/<config>.yaml's own groups (its defaults list, overrides left out) -> their options."""

    return {g: sorted(p.stem for p in (_CONF_DIR / g).glob("*.yaml")) for g in _group_defaults(config)}


def _group_defaults(config: str) -> dict[str, str | None]:
    """conf/<config>.yaml's groups -> the option it picks (None: none)."""
    import yaml

    defaults = (yaml.safe_load((_CONF_DIR / f"{config}.yaml").read_text()) or {}).get("defaults", [])
    pairs = [next(iter(d.items())) for d in defaults if isinstance(d, dict)]
    return {g: v for g, v in pairs if not g.startswith("override") and (_CONF_DIR / g).is_dir()}


def _values(app: App) -> dict:
    """The app's settings as it would run with no override (Hydra apps: composed; `???`: to be given)."""
    cls = load(app.schema) if app.schema else None
    if app.config is None:
        return {f.name: _default(f) for f in dataclasses.fields(cls)} if cls else {}
    from omegaconf import OmegaConf

    from locomotion.schemas import compose

    node = OmegaConf.to_container(compose(app.config, []), resolve=False)
    assert isinstance(node, dict)
    return {str(k): v for k, v in node.items() if k != "hydra"}


def settings_lines(app: App) -> list[str]:
    cls = load(app.schema) if app.schema else None
    if cls is None:
        return []
    comments, values = field_comments(cls), _values(app)
    groups = _group_defaults(app.config) if app.config else {}
    choices = {k: load(ref) for k, ref in app.choices.items()}
    rows = []
    for f in dataclasses.fields(cls):
        v = values.get(f.name, _default(f))
        if f.name in groups or (isinstance(v, dict) and "name" in v):
            shown = f"{f.name}={_show(groups.get(f.name, v.get('name') if isinstance(v, dict) else v))}"
        elif isinstance(v, dict):
            shown = f"{f.name}.<key>=...  ({len(v)} keys)"
        else:
            shown = f"{f.name}={_show(v)}"
        what = comments.get(f.name, "")
        if f.name in choices:
            what = "; ".join(filter(None, [what, f"one of: {', '.join(choices[f.name])}"]))
        rows.append((shown, what))
    width = min(36, max(len(s) for s, _ in rows))
    return [f"  {s:<{width}}  {w}".rstrip() for s, w in rows]


def checkpoint_lines(app: App) -> list[str]:
    fields = [f.name for f in dataclasses.fields(load(app.schema))] if app.schema else []
    keys = [k for k in fields if k == "checkpoint"]
    if app.config:  # a Hydra app (the deploy commands' help must not import the training side: pyyaml, ...)
        from locomotion.learn.io.runs import CHECKPOINT_KEYS

        keys = list(CHECKPOINT_KEYS.get(app.config, {}))
    shipped = "checkpoint" in keys or "pretrained" in fields
    lines = [f"  {'=, '.join(keys)}=: a checkpoint file, a run dir, `latest` or a run name (`runs` lists them)"]
    lines = lines if keys else []
    from locomotion.pretrained import names

    if shipped:
        lines.append(f"  pretrained=<name>: a shipped policy (pretrained/): {', '.join(names())}")
    return lines


def app_help(name: str) -> str:
    app = APPS[name]
    out = [f"{app.name}: {app.help}", ""]
    if app.usage:
        out += [f"usage: {app.name} {app.usage}"]
        return "\n".join(out)
    flags = "   (Hydra's overrides; --hydra-help: Hydra's own flags, -m: a sweep)" if app.config else ""
    out += [f"usage: {app.name} [key=value ...]{flags}", "", "settings (default, what it is):"]
    out += settings_lines(app)
    if app.config:
        groups = _config_groups(app.config)
        if groups:
            out += ["", "config groups (group=option):"]
            out += [f"  {g}: {', '.join(opts)}" for g, opts in groups.items()]
    ckpt = checkpoint_lines(app)
    if ckpt:
        out += ["", "runs and shipped policies:", *ckpt]
    return "\n".join(out)
