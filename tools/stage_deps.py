"""Keep each dvc.yaml stage's code deps equal to the import closure of its script.

A stage's command `python -m pipeline.<name> ...` imports project modules (`omx_lib.*`,
`pipeline.*`) at top level or inside functions; every file of that closure is a dep, and no other
project Python file is. Data deps (anything outside `omx_lib/` and `pipeline/`) are left as they are.

    python tools/stage_deps.py          # rewrite dvc.yaml
    python tools/stage_deps.py --check  # exit 1 and list the differences
"""

from __future__ import annotations

import argparse
import ast
import re
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("omx_lib", "pipeline")
CMD_MODULE = re.compile(r"python -m (pipeline\.[\w.]+)")


def module_file(module: str, root: Path = ROOT) -> Path | None:
    """The project file that defines `module` (a module or a package's __init__), if any."""
    base = root.joinpath(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def imported_modules(path: Path) -> set[str]:
    """Project modules named by the import statements of one file, wherever they sit in it."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            # `from package import module` names a submodule too.
            names.update(f"{node.module}.{a.name}" for a in node.names)
    return {n for n in names if n.split(".")[0] in PACKAGES}


def import_closure(module: str, root: Path = ROOT) -> set[Path]:
    """Files of `module` and of everything it imports from the project, transitively, including
    the `__init__.py` of each package on the way (Python runs them)."""
    seen: set[Path] = set()
    todo = [module]
    while todo:
        name = todo.pop()
        parts = name.split(".")
        for i in range(1, len(parts) + 1):
            path = module_file(".".join(parts[:i]), root)
            if path is None or path in seen:
                continue
            seen.add(path)
            todo.extend(imported_modules(path))
    return seen


def is_code_dep(dep: str) -> bool:
    return dep.split("/")[0] in PACKAGES


def code_deps(cmd: str, root: Path = ROOT) -> list[str]:
    match = CMD_MODULE.search(cmd)
    if match is None:
        raise ValueError(f"stage command {cmd!r} does not run `python -m pipeline.<script>`")
    return sorted(str(p.relative_to(root)) for p in import_closure(match.group(1), root))


def stage_bodies(dvc: dict) -> dict[str, dict]:
    """Each stage's body (the `do` of a foreach stage)."""
    return {name: stage.get("do", stage) for name, stage in dvc["stages"].items()}


def differences(dvc: dict, root: Path = ROOT) -> list[str]:
    out = []
    for name, body in stage_bodies(dvc).items():
        declared = {d for d in body.get("deps", []) if is_code_dep(d)}
        wanted = set(code_deps(body["cmd"], root))
        out += [f"{name}: imports {d} but does not depend on it" for d in sorted(wanted - declared)]
        out += [f"{name}: depends on {d} but does not import it" for d in sorted(declared - wanted)]
    return out


STAGE_LINE = re.compile(r"^  ([^\s#][^:]*):\s*$")
DEPS_LINE = re.compile(r"^(\s+)deps:\s*$")


def rewrite(text: str, root: Path = ROOT) -> str:
    """dvc.yaml's text with each stage's `deps:` list keeping its data deps' lines as they are (comments
    included) and listing its code deps after them; every other line is left untouched."""
    bodies = stage_bodies(yaml.safe_load(text))
    lines, out, stage, i = text.splitlines(keepends=True), [], None, 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        i += 1
        if m := STAGE_LINE.match(line):
            stage = m.group(1)
        elif (m := DEPS_LINE.match(line)) and stage in bodies:
            item = f"{m.group(1)}- "
            block = []
            while i < len(lines) and lines[i].startswith(item):
                block.append(lines[i])
                i += 1
            out += [d for d in block if not is_code_dep(d[len(item):].strip())]
            out += [f"{item}{d}\n" for d in code_deps(bodies[stage]["cmd"], root)]
    return "".join(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    path = ROOT / "dvc.yaml"
    dvc = yaml.safe_load(path.read_text())
    if args.check:
        diff = differences(dvc)
        print("\n".join(diff) or "dvc.yaml: every stage's code deps equal its imports")
        sys.exit(1 if diff else 0)
    path.write_text(rewrite(path.read_text()))


if __name__ == "__main__":
    main()
