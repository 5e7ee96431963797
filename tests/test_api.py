"""docs/api.md's example runs as written: its code blocks, in a scratch working directory."""
import os
import re
from pathlib import Path

import pytest

from locomotion.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]


def test_the_api_page_runs_as_written(tmp_path, monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "docs" / "api.md").read_text(), re.S)
    assert blocks
    monkeypatch.chdir(tmp_path)  # its outputs/ goes here
    scope: dict = {}
    for code in blocks:
        exec(compile(code, "docs/api.md", "exec"), scope)
    runs = sorted(p for p in (tmp_path / "outputs").rglob("config.yaml"))
    assert len(runs) == 3  # three train calls, three run dirs
    assert "algo.ppo.gamma: must be a number in [0, 1], got 1.5" in capsys.readouterr().out
    assert scope["train_cfg"].algo.ppo["learning_rate"] == pytest.approx(3e-4)  # "latest" was the third run


def test_compose_refuses_a_bad_value_with_the_key(tmp_path, monkeypatch):
    from locomotion import api
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ConfigError, match=r"^resume: latest: no train run under outputs, multirun"):
        api.compose("train", ["resume=latest"])
    with pytest.raises(ValueError, match="app: unknown 'trian'"):
        api.compose("trian")
    assert not os.listdir(tmp_path)
