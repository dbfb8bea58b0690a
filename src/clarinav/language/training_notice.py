"""The one line a command prints before it trains a default model, so that a first run never stalls silently.

`make install` (and `clarinav models build`) train the default models ahead of time; a plain `pip install`
cannot run code after installing, so the first command that needs a model trains it, after saying so.
"""

from __future__ import annotations

import sys


def announce_training(model: str, duration: str) -> None:
    """Say on stderr that `model` is being trained now, how long it takes, and how to do it ahead of time."""
    print(f"clarinav: training the {model} once for this code and data ({duration}); "
          "`clarinav models build` does this ahead of time", file=sys.stderr, flush=True)
