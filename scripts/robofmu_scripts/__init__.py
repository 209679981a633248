"""The Python that robofmu's scripts (scripts/*.py) and tests (tests/test_*.py) share.

Installed into .venv by `scripts/setup python FILE` (editable: the modules are read from here).
"""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
ROBOTS_DIR = REPO_ROOT / "robots"
# The program `cargo build --release` makes.
ROBOFMU = REPO_ROOT / "target" / "release" / "robofmu"
