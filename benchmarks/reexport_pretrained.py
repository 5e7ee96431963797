"""Re-export every shipped policy (pretrained/<name>/exported/) from its checkpoint with the current export
code, when the metadata format gains fields (learn/io/export.py FORMAT). The weights must come out as they
were: each ONNX model's initializers are compared byte for byte with the old file's, and a change stops
the run before anything else is written.

    python benchmarks/reexport_pretrained.py               # every card
    python benchmarks/reexport_pretrained.py go1_flat      # some
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import onnx
from onnx import numpy_helper

from locomotion import pretrained
from locomotion.apps.export_policy import export_checkpoint


def weights(path: Path) -> dict[str, bytes]:
    return {t.name: numpy_helper.to_array(t).tobytes() for t in onnx.load(str(path)).graph.initializer}


def reexport(name: str) -> str:
    onnx_path = pretrained.exported_policy(name)
    before = weights(onnx_path)
    old = json.loads(onnx_path.with_suffix(".json").read_text())
    paths = export_checkpoint(pretrained.checkpoint(name), onnx_path.parent)
    after = weights(Path(paths["onnx"]))
    if Path(paths["onnx"]) != onnx_path or before != after:
        raise SystemExit(f"{name}: the re-exported weights differ from the shipped ones; not continuing")
    new = json.loads(Path(paths["json"]).read_text())
    return f"{name:24s} {old['format']} -> {new['format']}, {len(after)} initializers unchanged"


def main(argv: list[str]) -> int:
    for name in argv or pretrained.names():
        print(reexport(name), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
