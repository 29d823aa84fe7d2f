"""Imports point one way: every module of ``src/bakebot`` parsed, function-local imports included."""

from __future__ import annotations

import ast
from pathlib import Path

import bakebot

ROOT = Path(bakebot.__file__).parent
#: what execute may use of robot/: the contract and the registry that builds a robot
ROBOT_SEAMS = ("bakebot.robot.interface", "bakebot.robot.registry")


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path, module: str | None = None) -> set[str]:
    """Every module ``path`` (the module ``module``) imports, anywhere in the file
    (``from a import b`` counts as a and a.b)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    module = module if module is not None else module_name(path)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                base = f"{anchor}.{base}" if base else anchor
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names)
    return {name for name in found if name == "bakebot" or name.startswith("bakebot.")}


def graph() -> dict[str, set[str]]:
    return {module_name(p): imports(p) for p in sorted(ROOT.rglob("*.py"))}


def package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def upward(module: str, target: str) -> str | None:
    """Why ``module`` importing ``target`` points the wrong way, or None."""
    src, dst = package_of(module), package_of(target)
    if src == "robot" and dst in ("plan", "execute"):
        return f"robot imports {dst}"
    if src == "plan" and dst == "execute":
        return "plan imports execute"
    seam = any(target == m or target.startswith(m + ".") for m in ROBOT_SEAMS)
    if src == "execute" and dst == "robot" and not seam:
        return "execute imports a robot's internals"
    if src == "kitchen" and dst not in ("kitchen", "errors"):
        return "kitchen imports more than bakebot.errors"
    if src == "vocabulary" and dst not in ("vocabulary", "errors"):
        return "the vocabulary is a leaf"
    return None


def test_the_import_graph_has_no_upward_edge() -> None:
    edges = graph()
    assert len(edges) > 50 and "bakebot.execute.run" in edges
    wrong = sorted(f"{m} -> {t}: {why}" for m, targets in edges.items() for t in targets
                   if (why := upward(m, t)) is not None)
    assert not wrong, "\n".join(wrong)


def test_function_local_imports_are_seen(tmp_path: Path) -> None:
    sneaky = tmp_path / "m.py"
    sneaky.write_text("def f():\n    from bakebot.robot.layout import free_positions\n    import bakebot.plan\n")
    assert imports(sneaky, "bakebot.execute.m") >= {"bakebot.robot.layout", "bakebot.plan"}
    assert upward("bakebot.execute.executor", "bakebot.robot.layout") is not None
    assert upward("bakebot.execute.executor", "bakebot.robot.interface") is None
    assert upward("bakebot.execute.executor", "bakebot.robot.interface.Robot") is None
    assert upward("bakebot.execute.executor", "bakebot.robot.SimulatedRobot") is not None
    assert upward("bakebot.robot.world", "bakebot.plan.vocabulary") is not None
