"""Shared fixtures of the felis Python tests (run by CTest: see python/CMakeLists.txt)."""

import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    """The source tree (scenario paths in the tests are relative to it)."""
    return ROOT


@pytest.fixture(scope="session")
def felis_bin():
    """The felis executable the module was built with (CTest sets FELIS_BIN)."""
    path = pathlib.Path(os.environ.get("FELIS_BIN", ROOT / "build" / "felis"))
    assert path.exists(), f"no felis executable at {path}: build it first"
    return path


@pytest.fixture(scope="session")
def walk(root):
    """The walking scenario."""
    return str(root / "configs" / "walk.yaml")
