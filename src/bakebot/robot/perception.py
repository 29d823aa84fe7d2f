"""Finding the objects on the table (paper 4.4.1).

Each view of the table gives noisy point-cloud clusters (:class:`Detection`); the views are
merged into one set of objects by clustering the detections by distance, and each merged
cluster is named by the ingredient-resolution mapping: the known grid position it lies
nearest to (no object recognition). Everything here is a pure function of its inputs and
a random generator.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from bakebot.robot.interface import DetectedObject, Detection
from bakebot.robot.layout import Placement

#: metres
POSITION_NOISE = 0.012
RADIUS_NOISE = 0.006
MERGE_DISTANCE = 0.06
#: how far a cluster may lie from its mapped grid cell before it is left unnamed
MAPPING_DISTANCE = 0.15


def sense(
    items: Sequence[Placement], rng: random.Random, views: int = 3, miss: float = 0.08, clutter: float = 0.3
) -> list[Detection]:
    """The clusters each of ``views`` views returns: items seen with noise, some missed, some clutter."""
    out: list[Detection] = []
    for view in range(views):
        for item in items:
            if rng.random() < miss:
                continue
            out.append(
                Detection(
                    view,
                    item.x + rng.gauss(0.0, POSITION_NOISE),
                    item.y + rng.gauss(0.0, POSITION_NOISE),
                    max(0.01, item.radius + rng.gauss(0.0, RADIUS_NOISE)),
                )
            )
        if rng.random() < clutter:  # a reflection or a crumb: seen in one view only
            out.append(Detection(view, rng.uniform(-0.9, 0.9), rng.uniform(0.3, 1.0), rng.uniform(0.01, 0.03)))
    return out


def merge(detections: Sequence[Detection], distance: float = MERGE_DISTANCE, min_views: int = 2) -> list[Detection]:
    """Detections clustered greedily by distance to the running centroid; clusters seen in
    fewer than ``min_views`` views are dropped. Each result is the mean of its cluster."""
    clusters: list[list[Detection]] = []
    for d in detections:
        best, best_dist = None, distance
        for c in clusters:
            cx = sum(e.x for e in c) / len(c)
            cy = sum(e.y for e in c) / len(c)
            dist = math.hypot(d.x - cx, d.y - cy)
            if dist < best_dist:
                best, best_dist = c, dist
        if best is None:
            clusters.append([d])
        else:
            best.append(d)
    merged = []
    for c in clusters:
        if len({e.view for e in c}) < min_views:
            continue
        n = len(c)
        merged.append(
            Detection(-n, sum(e.x for e in c) / n, sum(e.y for e in c) / n, sum(e.radius for e in c) / n)
        )
    return merged


def name_clusters(clusters: Sequence[Detection], known: Sequence[Placement]) -> tuple[DetectedObject, ...]:
    """Each cluster named after the known grid position it is matched to (a minimum-distance
    assignment); clusters far from every known position stay unnamed and are dropped."""
    if not clusters or not known:
        return ()
    cost = np.array([[math.hypot(c.x - k.x, c.y - k.y) for k in known] for c in clusters])
    rows, cols = linear_sum_assignment(cost)
    found = [
        DetectedObject(known[j].name, round(clusters[i].x, 4), round(clusters[i].y, 4), round(clusters[i].radius, 4),
                       -clusters[i].view)
        for i, j in zip(rows, cols, strict=True)
        if cost[i, j] <= MAPPING_DISTANCE
    ]
    order = {k.name: n for n, k in enumerate(known)}
    return tuple(sorted(found, key=lambda o: order[o.name]))


def perceive(items: Sequence[Placement], known: Sequence[Placement], rng: random.Random) -> tuple[DetectedObject, ...]:
    """Sense, merge and name: the objects on the table as the robot believes them to be."""
    return name_clusters(merge(sense(items, rng)), known)
