"""The layout's rules, read from the source: no import cycles (function-level imports included), the
terrain package never imports locomotion, modules stay short, and the env's step reads top to bottom."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("locomotion", "terrains")
MAX_MODULE_LINES = 300  # longer modules say why in their docstring, on a line starting "Long:"
MAX_STEP_LINES = 40


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph() -> dict[str, set[str]]:
    """module -> the project modules it imports anywhere in its body (`from pkg import mod` counts mod)."""
    files = {module_name(p): p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py")}
    graph = {}
    for name, path in files.items():
        deps = set()
        is_pkg = path.name == "__init__.py"
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                deps |= {a.name for a in node.names}
            elif isinstance(node, ast.ImportFrom):
                if node.level:  # relative
                    base = name.split(".")[: len(name.split(".")) - node.level + (1 if is_pkg else 0)]
                    mod = ".".join(base + ([node.module] if node.module else []))
                else:
                    mod = node.module or ""
                deps.add(mod)
                deps |= {f"{mod}.{a.name}" for a in node.names}
        graph[name] = {d for d in deps if d in files and d != name}
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state, stack = {}, []

    def visit(n):
        state[n] = "open"
        stack.append(n)
        for m in sorted(graph[n]):
            if state.get(m) == "open":
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        state[n] = "done"
        stack.pop()
        return None

    for n in sorted(graph):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def test_the_import_graph_has_no_cycle():
    graph = import_graph()
    assert "locomotion.env" in graph and "locomotion.envcfg" in graph["locomotion.env"]
    cycle = find_cycle(graph)
    assert cycle is None, " -> ".join(cycle)


def test_the_cycle_finder_finds_a_planted_cycle():
    graph = import_graph()
    graph["locomotion.errors"] = graph["locomotion.errors"] | {"locomotion.env"}  # errors -> env -> ... -> errors
    cycle = find_cycle(graph)
    assert cycle is not None and cycle[0] == cycle[-1]


def test_terrains_never_import_locomotion():
    graph = import_graph()
    bad = {m: sorted(d for d in deps if d.startswith("locomotion")) for m, deps in graph.items()
           if m.startswith("terrains")}
    assert not any(bad.values()), bad


def test_modules_are_short_or_say_why():
    long = []
    for pkg in PACKAGES:
        for p in (ROOT / pkg).rglob("*.py"):
            n = len(p.read_text().splitlines())
            doc = ast.get_docstring(ast.parse(p.read_text())) or ""
            if n > MAX_MODULE_LINES and not any(line.startswith("Long:") for line in doc.splitlines()):
                long.append(f"{p.relative_to(ROOT)} ({n} lines)")
    assert not long, long


def test_the_env_step_reads_top_to_bottom_in_40_lines():
    tree = ast.parse((ROOT / "locomotion" / "env.py").read_text())
    env = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "LocomotionEnv")
    step = next(n for n in env.body if isinstance(n, ast.FunctionDef) and n.name == "step")
    assert step.end_lineno - step.lineno + 1 <= MAX_STEP_LINES
    calls = {n.func.attr for n in ast.walk(step) if isinstance(n, ast.Call) and isinstance(n.func, ast.Attribute)}
    assert {"actuate", "compute"} <= calls  # the actuator steps the physics; the managers do the rest
