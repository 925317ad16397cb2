"""Shared fixtures: configs as plain dicts, and the repository root."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from dempipe.config import load_config, read_yaml

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def paper_raw() -> dict:
    return read_yaml(ROOT / "config" / "paper.yaml")


@pytest.fixture
def raw(paper_raw) -> dict:
    """A fresh, mutable copy of the paper's config as read from YAML."""
    return copy.deepcopy(paper_raw)


@pytest.fixture(scope="session")
def quick() -> dict:
    return load_config(ROOT / "config" / "quick.yaml")
