"""A ROS 2 parameters file for a renamed node: the section of one node, under another node's name.

ROS matches a params file's sections by the node's full name, so a second sim node started as /musel/sim_1 does not
read the /musel/sim section of config/*.yaml (a wildcard such as `/musel/*` would reach every node, and a partial
token such as `sim*` is not allowed). scripts/start_nodes.sh --sims N gives each extra sim its own file made here.

Usage: python -m musel_ros.ros.params_file FILE --from /musel/sim --to /musel/sim_1 > OUT.yaml
Wildcard sections (`/**`, `/**/name`) are kept as they are; a file without the `--from` section gives one without
the `--to` section (the node then runs its defaults, like the node it copies).
"""
from __future__ import annotations

import argparse
import sys

import yaml


def renamed_sections(document: dict, source: str, target: str) -> dict:
    """The params file document for `target`: its wildcard sections and `source`'s section under `target`."""
    if not isinstance(document, dict):
        raise ValueError("a parameters file maps node names to {ros__parameters: {...}}")
    kept = {name: section for name, section in document.items() if "*" in str(name)}
    if source in document:
        kept[target] = document[source]
    return kept


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file")
    parser.add_argument("--from", dest="source", required=True, help="full name of the node whose section to copy")
    parser.add_argument("--to", dest="target", required=True, help="full name of the node to give it to")
    args = parser.parse_args(argv)
    try:
        with open(args.file) as f:
            document = yaml.safe_load(f) or {}
        yaml.safe_dump(renamed_sections(document, args.source, args.target), sys.stdout, sort_keys=False)
    except (OSError, yaml.YAMLError, ValueError) as exc:
        print(f"params_file: {args.file}: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
