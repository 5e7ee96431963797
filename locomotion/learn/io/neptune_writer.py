"""logger=neptune's writer (its own module: importing neptune takes seconds, so only rsl-rl's Logger does)."""

from __future__ import annotations

from rsl_rl.utils import NeptuneLogWriter

from locomotion.learn.io.trackers import PlainCfg


class NeptuneWriter(NeptuneLogWriter):
    """rsl-rl's Neptune writer, the configs' lists and None stored as strings (Neptune drops them otherwise)."""

    def store_config(self, env_cfg, train_cfg: dict) -> None:
        from neptune.utils import stringify_unsupported  # pyright: ignore[reportMissingImports] (extra: trackers)

        if not isinstance(env_cfg, PlainCfg):
            return super().store_config(env_cfg, train_cfg)
        self.run["train_cfg"] = stringify_unsupported(train_cfg)
        self.run["env_cfg"] = stringify_unsupported(env_cfg.to_dict())
