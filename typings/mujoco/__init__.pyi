# MuJoCo's Python API lives in compiled pybind11 modules (mujoco/_functions, _structs, _enums, ...) that ship no
# stubs, so a type checker sees none of the names `mujoco/__init__.py` star-imports from them (mujoco.MjModel,
# mujoco.mj_step, mujoco.mjtGeom, ...). This partial stub types every attribute of the package as Any: the
# same as an untyped library, without a false "not a known attribute" at each use. Submodules written in
# Python and imported as such (import mujoco.viewer) are still read from the installed package.
from typing import Any

def __getattr__(name: str) -> Any: ...
