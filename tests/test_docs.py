"""The docs name what exists: every repository path and every musel_ros module (and the name taken from it) that
README.md, scripts/README.md and docs/*.md mention is in the tree, so that a file list or a pointer left behind by
a move fails here instead of misleading a reader."""
import ast
import re
from functools import cache
from pathlib import Path

import pytest

from conftest import REPO

PAGES = sorted([REPO / "README.md", REPO / "scripts" / "README.md", *(REPO / "docs").glob("*.md")])
TOP = ("musel_ros", "scripts", "tests", "docs", "examples", "config", "results", "sim_node", "learner_node",
       "selector_node", "experiment_node", "musel_msgs_py", "launch")
PATH = re.compile(r"(?<![\w./~-])((?:%s)/[\w./*{},<>-]*[\w*}>])" % "|".join(TOP))  # {a,b}, <id>: placeholders
MODULE = re.compile(r"(?<![\w./-])((?:musel_ros|sim_node|learner_node|selector_node|experiment_node)(?:\.\w+)+)")
PLACEHOLDER = re.compile(r"[<>{}]|NAME|\.\.\.")
FILE_NAME = re.compile(r"^[\w]+\.(py|md|json|yaml|csv|png|sh|txt)$")  # experiment_node.py: a file, not a module


def mentions(pattern) -> list[tuple[str, str]]:
    """(page, mention) of every match in the pages, placeholders (runs/<id>, FILE.py:NAME) left out."""
    found = []
    for page in PAGES:
        for match in pattern.finditer(page.read_text()):
            text = match.group(1).rstrip(".").removesuffix("**")  # a path in bold
            if not PLACEHOLDER.search(text) and not FILE_NAME.search(text):
                found.append((str(page.relative_to(REPO)), text))
    return sorted(set(found))


@cache
def defined_names(source: Path) -> set[str]:
    """The names a module defines at its top level or imports (what `module.NAME` can mean)."""
    names = set()
    for node in ast.parse(source.read_text()).body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for target in targets:
                names |= {n.id for n in ast.walk(target) if isinstance(n, ast.Name)}
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            names |= {(alias.asname or alias.name).split(".")[0] for alias in node.names}
    return names


def resolves(dotted: str) -> bool:
    """A module of the tree, or a module and a name it defines (a class's attribute counts as the class)."""
    parts = dotted.split(".")
    for cut in range(len(parts), 0, -1):
        base = REPO.joinpath(*parts[:cut])
        source = base / "__init__.py" if base.is_dir() else base.with_suffix(".py")
        if source.exists():
            rest = parts[cut:]
            return not rest or rest[0] in defined_names(source)
    return False


@pytest.mark.parametrize("page, path", mentions(PATH))
def test_every_path_the_docs_name_exists(page, path):
    assert list(REPO.glob(path)) if "*" in path else (REPO / path).exists(), f"{page} names {path}, not in the tree"


@pytest.mark.parametrize("page, module", mentions(MODULE))
def test_every_module_the_docs_name_exists(page, module):
    assert resolves(module), f"{page} names {module}, which the code does not define"
