"""Cover a labelled grid with axis-aligned rectangles, each inside one label: the convex parts of places.

Fat rectangles first: per label, the largest free square (a chessboard distance transform) is grown
into a maximal rectangle, removed, and so on while squares of `min_side` cells remain; what is left (the
ragged rims of curved or stepped boundaries) is tiled by a row sweep, which extends a run of equal
labels down while the next row has the same run. Every labelled cell is covered exactly once. No library
offers a rectangle cover of a label image; the distance transforms are scipy's.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

Rectangle = tuple[int, int, int, int, int]   # (label, row0, row1, col0, col1), half-open cell ranges
MIN_SIDE = 3
BATCH = 256                 # squares tried per distance transform


def rectangles(labels: np.ndarray, min_side: int = MIN_SIDE) -> list[Rectangle]:
    """Rectangles tiling the cells with `labels > 0`, each of one label, the fat ones first."""
    remaining = labels.copy()
    done: list[Rectangle] = []
    for label, window in enumerate(ndimage.find_objects(labels), start=1):
        if window is None:
            continue
        local = remaining[window]
        for r0, r1, c0, c1 in _fat(local == label, min_side):
            done.append((label, r0 + window[0].start, r1 + window[0].start, c0 + window[1].start,
                         c1 + window[1].start))
            local[r0:r1, c0:c1] = 0
    done += _sweep(remaining)
    return done


def _fat(mask: np.ndarray, min_side: int) -> list[tuple[int, int, int, int]]:
    """Maximal rectangles grown from the largest squares of `mask` (which this consumes).

    One distance transform serves a batch: squares are taken largest first while they are still wholly
    free, each grown into a maximal rectangle, and the transform is recomputed only for the next batch.
    """
    found = []
    while True:
        side = ndimage.distance_transform_cdt(np.pad(mask, 1), metric="chessboard")[1:-1, 1:-1]
        half = (min_side + 2) // 2
        top = int(side.max(initial=0))
        if top < half:
            return found
        rows, cols = np.nonzero(side >= max(half, (top + 1) // 2))
        sizes = side[rows, cols]
        order = np.argsort(-sizes, kind="stable")[:BATCH]
        for k in order.tolist():
            best, row, col = int(sizes[k]), int(rows[k]), int(cols[k])
            if not mask[row, col]:
                continue
            r0, r1, c0, c1 = row - best + 1, row + best, col - best + 1, col + best
            if not mask[r0:r1, c0:c1].all():
                continue
            r0, r1, c0, c1 = _grow(mask, r0, r1, c0, c1)
            found.append((r0, r1, c0, c1))
            mask[r0:r1, c0:c1] = False


def _grow(mask: np.ndarray, r0: int, r1: int, c0: int, c1: int) -> tuple[int, int, int, int]:
    """Push each side of the rectangle out while the new row or column is all inside `mask`; the side
    with the longest free run goes first, so a square in a corridor becomes the corridor."""
    height, width = mask.shape
    grown = True
    while grown:
        grown = False
        for side in ("up", "down", "left", "right"):
            if side == "up":
                while r0 > 0 and mask[r0 - 1, c0:c1].all():
                    r0, grown = r0 - 1, True
            elif side == "down":
                while r1 < height and mask[r1, c0:c1].all():
                    r1, grown = r1 + 1, True
            elif side == "left":
                while c0 > 0 and mask[r0:r1, c0 - 1].all():
                    c0, grown = c0 - 1, True
            else:
                while c1 < width and mask[r0:r1, c1].all():
                    c1, grown = c1 + 1, True
    return r0, r1, c0, c1


def _runs(row: np.ndarray) -> list[tuple[int, int, int]]:
    """(start, stop, label) of each maximal run of one positive label."""
    change = np.flatnonzero(np.diff(row)) + 1
    starts = np.concatenate([[0], change])
    stops = np.concatenate([change, [len(row)]])
    labels = row[starts]
    keep = labels > 0
    return list(zip(starts[keep].tolist(), stops[keep].tolist(), labels[keep].tolist(), strict=True))


def _sweep(labels: np.ndarray) -> list[Rectangle]:
    done: list[Rectangle] = []
    open_runs: dict[tuple[int, int, int], int] = {}
    for r in range(labels.shape[0]):
        runs = set(_runs(labels[r])) if labels[r].any() else set()
        for run in [run for run in open_runs if run not in runs]:
            start = open_runs.pop(run)
            done.append((run[2], start, r, run[0], run[1]))
        for run in runs:
            open_runs.setdefault(run, r)
    for run, start in open_runs.items():
        done.append((run[2], start, labels.shape[0], run[0], run[1]))
    return done
