"""Polygonal approximation of boundaries (Sarfraz ch.12): dominant points by Teh-Chin, Marji-Siy, Wu and
SAMAPA, the optimal dynamic programme they are measured against, and the chain codes of the test shapes.

Every method takes a closed boundary ((N, 2) points; the chain-code methods need an 8-connected integer
chain) and returns the ascending indices of its dominant points; `core.capture.measures` scores them.
"""

from core.capture.polygon.marjisiy import marji_siy
from core.capture.polygon.optimal import fewest_vertices, optimal_ise_curve, optimal_polygon
from core.capture.polygon.samapa import samapa
from core.capture.polygon.tehchin import teh_chin
from core.capture.polygon.wu import wu

HEURISTICS = {"teh-chin": teh_chin, "marji-siy": marji_siy, "wu": wu, "samapa": samapa}

__all__ = [
    "HEURISTICS",
    "fewest_vertices",
    "marji_siy",
    "optimal_ise_curve",
    "optimal_polygon",
    "samapa",
    "teh_chin",
    "wu",
]
