"""Moving a module must not break a shipped file or a path the code names: every class or function the pickles of
pretrained/*/model_*.pt name imports under that name (they hold tensors and plain data, none of this project's
classes), and every dotted `module:name` a config or the code names (a term's func, rsl-rl's class_name) imports."""

import importlib
import io
import pickletools
import re
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHECKPOINTS = sorted(ROOT.glob("pretrained/*/model_*.pt"))
DOTTED = re.compile(r"\b((?:locomotion|terrains)(?:\.\w+)+)(?::(\w+))?")


def _pickle_globals(path: Path) -> set[tuple[str, str]]:
    """(module, name) of every GLOBAL / STACK_GLOBAL in the checkpoint's pickle (torch.save's data.pkl)."""
    with zipfile.ZipFile(path) as z:
        data = z.read(next(n for n in z.namelist() if n.endswith("data.pkl")))
    found, strings = set(), []
    for op, arg, _ in pickletools.genops(io.BytesIO(data)):
        if op.name == "GLOBAL":
            module, name = str(arg).split(" ", 1)
            found.add((module, name))
        elif op.name in ("SHORT_BINUNICODE", "BINUNICODE", "UNICODE"):
            strings.append(arg)
        elif op.name == "STACK_GLOBAL":
            found.add((strings[-2], strings[-1]))
    return found


def _resolves(module: str, name: str) -> bool:
    obj = importlib.import_module(module)
    for part in name.split("."):
        obj = getattr(obj, part, None)
    return obj is not None


@pytest.mark.parametrize("path", CHECKPOINTS, ids=lambda p: p.parent.name)
def test_a_shipped_checkpoint_names_only_importable_globals_and_none_of_this_project(path):
    names = _pickle_globals(path)
    assert names and ("torch._utils", "_rebuild_tensor_v2") in names  # the scan sees the pickle's tensors
    assert not [n for n in names if n[0].split(".")[0] in ("locomotion", "terrains")], names
    assert all(_resolves(m, n) for m, n in names), [n for n in names if not _resolves(*n)]


def test_shipped_configs_name_only_modules_that_import():
    configs = sorted(ROOT.glob("pretrained/*/config.yaml")) + sorted(ROOT.glob("conf/**/*.yaml"))
    assert len(configs) > 20
    bad = []
    for path in configs:
        for module, name in DOTTED.findall(path.read_text()):
            try:
                ok = _resolves(module, name) if name else importlib.import_module(module) is not None
            except ImportError:
                ok = False
            if not ok:
                bad.append(f"{path.relative_to(ROOT)}: {module}:{name}")
    assert not bad, bad


def test_every_dotted_path_the_code_names_imports():
    """A `module:name` string in locomotion/ (rsl-rl's class_name, the writer table, the apps' schema paths) that
    a move left behind would only fail when that path is taken; each resolves here."""
    import ast

    found, bad = 0, []
    for path in sorted((ROOT / "locomotion").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                m = re.fullmatch(r"((?:locomotion|terrains)(?:\.\w+)+):(\w*)", node.value)
                if m:
                    found += 1
                    try:
                        ok = _resolves(m[1], m[2]) if m[2] else importlib.import_module(m[1]) is not None
                    except ImportError:
                        ok = False
                    if not ok:
                        bad.append(f"{path.relative_to(ROOT)}: {node.value}")
    assert found >= 8 and not bad, bad
