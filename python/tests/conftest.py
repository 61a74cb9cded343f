"""Shared fixtures: the repository's files and the command-line binary the package is checked
against (what `eval`, `snippet` and `metrics` print is what the package must return)."""

import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def binary() -> str:
    """The terminator-explorer binary: $TERMINATOR_EXPLORER, else the checkout's build, else the
    one on PATH. The checks against it fail (not skip) without one: build it with `cargo build`."""
    given = os.environ.get("TERMINATOR_EXPLORER")
    if given:
        return given
    for profile in ("debug", "release"):
        path = ROOT / "target" / profile / "terminator-explorer"
        if path.exists():
            return str(path)
    found = shutil.which("terminator-explorer")
    if found:
        return found
    raise RuntimeError(
        "no terminator-explorer binary: run `cargo build` in the checkout, or set TERMINATOR_EXPLORER"
    )


@pytest.fixture(scope="session")
def cli() -> str:
    return binary()


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT
