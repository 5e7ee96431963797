"""The deploy commands' command line: key=value overrides (Hydra's syntax for plain keys) merged onto a
schema, a bad key or value one line on stderr and exit 2. Not Hydra's app runner: that one composes the
training configs, which these commands do not read."""

from __future__ import annotations

import logging
import sys
from typing import Callable


def run_cli(schema: type, fn: Callable, argv: list[str] | None = None) -> None:
    from omegaconf import OmegaConf

    from locomotion.errors import ConfigError

    args = list(sys.argv[1:] if argv is None else argv)
    if any(a in ("--help", "-h") for a in args):
        from locomotion.apps.help import app_help
        from locomotion.apps.registry import APPS

        ref = f"{schema.__module__}:{schema.__name__}"
        print(app_help(next(a.name for a in APPS.values() if a.schema == ref)))
        sys.exit(0)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    try:
        cli = OmegaConf.from_dotlist(args)
        cfg = OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(schema), cli))
        fn(cfg)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    except Exception as e:  # OmegaConf's own: an unknown key, a value of the wrong type; named in its first line
        if type(e).__module__.startswith("omegaconf"):
            print(f"error: {str(e).splitlines()[0]}", file=sys.stderr)
            sys.exit(2)
        raise
