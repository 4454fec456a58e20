"""Command line: ``polysusp <command> ...``.

Each subpackage that offers commands has a ``cli.py`` with ``register(subparsers)``, which
adds its sub-parsers and sets ``func`` (called with the parsed namespace). Errors of kind
:class:`polysusp.errors.UserError` print one line and exit 2; :class:`SimulationError` exits 3.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from . import __version__
from .errors import SimulationError, UserError

#: modules providing ``register(subparsers)``; missing ones are skipped silently only while
#: the package is being assembled (ImportError of the module itself).
COMMAND_MODULES = ("polysusp.psd.cli", "polysusp.sim.cli", "polysusp.analysis.cli",
                   "polysusp.predict.cli")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="polysusp",
        description="Dense suspension rheology (Pednekar, Chun & Morris 2018) with LF-DEM.",
    )
    parser.add_argument("--version", action="version", version=f"polysusp {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:
                continue
            raise
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        result = args.func(args)
    except UserError as exc:
        print(f"polysusp: error: {exc}", file=sys.stderr)
        return 2
    except SimulationError as exc:
        print(f"polysusp: simulation failed: {exc}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("polysusp: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into a reader that stopped (`| head`): not an error
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # the interpreter's final flush must not fail
        return 0
    return int(result or 0)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
