"""What the project's commands (musel-run, musel-study, musel-inspect) share: a usage error is one line on stderr
and status EXIT_USAGE, as a script that calls them can read."""
from __future__ import annotations

import argparse

EXIT_USAGE = 2


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line: '<command>: error: ...' (a sub-command's too)."""

    def error(self, message):
        self.exit(EXIT_USAGE, f"{self.prog.split()[0]}: error: {message}\n")
