#!/usr/bin/env python3
"""The structure of the code as its imports draw it: the wings (packages) with their modules and lines, the import
circles (between modules, and between the children of each package), the largest modules and the single-file
modules at the top of musel_ros. Prints a report; --json writes it too. Read from the code's own imports by grimp
(the library import-linter checks the contracts with), so it counts imports inside functions as well.

Usage: .venv/bin/python scripts/tools/house.py [--root DIR] [--json OUT.json]
  --root: a checkout other than this one (e.g. a `git worktree` of an older commit), to compare two states.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import grimp
import networkx

PACKAGES = ("musel_ros", "sim_node", "learner_node", "selector_node", "experiment_node")
LARGEST = 8


def source(root: Path, module: str) -> Path:
    base = root.joinpath(*module.split("."))
    return base / "__init__.py" if base.is_dir() else base.with_suffix(".py")


def lines(path: Path) -> int:
    return len(path.read_text().splitlines())


def circles(graph: networkx.DiGraph) -> list[list[str]]:
    """The strongly connected components of more than one node, largest first."""
    return sorted((sorted(c) for c in networkx.strongly_connected_components(graph) if len(c) > 1),
                  key=lambda c: (-len(c), c))


def house(root: Path) -> dict:
    sys.path.insert(0, str(root))
    # This venv's numerics hook imported musel_ros at start, from the venv's checkout: found again from `root`.
    for name in [name for name in sys.modules if name.split(".")[0] in PACKAGES]:
        del sys.modules[name]
    packages = [p for p in PACKAGES if (root / p).is_dir()]
    imports = grimp.build_graph(*packages, include_external_packages=False, cache_dir=None)
    modules = sorted(imports.modules)
    arrows = networkx.DiGraph()
    arrows.add_nodes_from(modules)
    for module in modules:
        arrows.add_edges_from((module, other) for other in imports.find_modules_directly_imported_by(module)
                              if other != module)
    sibling_circles = {}
    for package in (m for m in modules if source(root, m).name == "__init__.py"):
        children = {child: child for child in imports.find_children(package)}
        collapsed = networkx.DiGraph()
        for a, b in arrows.edges:
            ca = next((c for c in children if a == c or a.startswith(c + ".")), None)
            cb = next((c for c in children if b == c or b.startswith(c + ".")), None)
            if ca and cb and ca != cb:
                collapsed.add_edge(ca, cb)
        if found := circles(collapsed):
            sibling_circles[package] = found
    sizes = {m: lines(source(root, m)) for m in modules}
    top = [m for m in modules if m.count(".") == 1 and m.startswith("musel_ros.") and
           source(root, m).name != "__init__.py"]
    wings = {}
    for module in modules:
        wing = ".".join(module.split(".")[:2]) if module.startswith("musel_ros.") else module.split(".")[0]
        if wing not in top and wing != "musel_ros":
            wings.setdefault(wing, 0)
            wings[wing] += sizes[module]
    return {"modules": len(modules), "imports": arrows.number_of_edges(), "wings": wings,
            "module_circles": circles(arrows), "sibling_circles": sibling_circles,
            "top_level_modules": {m: sizes[m] for m in top},
            "largest": dict(sorted(sizes.items(), key=lambda kv: -kv[1])[:LARGEST])}


def report(found: dict) -> str:
    out = [f"{found['modules']} modules, {found['imports']} imports between them", "wings (lines):"]
    out += [f"  {wing:<28} {n:>6}" for wing, n in found["wings"].items()]
    out.append(f"single-file modules at musel_ros's top: {len(found['top_level_modules'])}: "
               + ", ".join(m.split(".")[-1] for m in found["top_level_modules"]))
    out.append(f"import circles between modules: {len(found['module_circles'])}")
    out += [f"  {' <-> '.join(c)}" for c in found["module_circles"]]
    out.append(f"packages whose children import one another in a circle: {len(found['sibling_circles'])}")
    out += [f"  {p}: " + "; ".join(" <-> ".join(c) for c in cs) for p, cs in found["sibling_circles"].items()]
    out.append("largest modules (lines):")
    out += [f"  {m:<44} {n:>5}" for m, n in found["largest"].items()]
    return "\n".join(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parents[2], help="the checkout")
    parser.add_argument("--json", type=Path, help="also write the report as JSON")
    args = parser.parse_args(argv)
    found = house(args.root.resolve())
    print(report(found))
    if args.json:
        args.json.write_text(json.dumps(found, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
