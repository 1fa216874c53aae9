"""Shared test fixtures: where the robots and the third-party reference data are."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def shared_dir() -> Path:
    """The ``shared/`` folder beside the checkout (or ``$R2OP_SHARED``)."""
    return Path(os.environ.get("R2OP_SHARED", REPO.parent / "shared"))


@pytest.fixture(scope="session")
def reference_r2c6() -> Path:
    """Folder of the third-party R2C6 reference description; skips the test when absent."""
    folder = shared_dir() / "reference" / "r2c6"
    if not (folder / "r2c6_minimal_spherized.urdf").is_file():
        pytest.skip(f"reference R2C6 description not found at {folder} (set R2OP_SHARED)")
    return folder
