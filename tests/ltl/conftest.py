"""Puts this folder on the path, so the tests import the Hypothesis strategies in formula_strategies.py."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
