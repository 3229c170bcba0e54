#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""Draws the architecture of the ARC Nav stack (which component feeds which) as doc/stack_architecture.png.

Run from anywhere: /usr/bin/python3 demos/nav/doc/stack_architecture.py [OUT.png]
Needs python3-matplotlib (Debian package) only.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "..", "doc", "stack_architecture.png")

# name: (x, y, width, height, colour, title, lines)
SIM, EST, WORLD, PLAN, CTRL, ORCH = "#dde8f6", "#e3f2dc", "#fbe7cf", "#f6dede", "#ece0f4", "#eeeeee"
BOXES = {
    "sim": (0.0, 6.6, 4.2, 1.9, SIM, "arcnav_sim  (demos/sim)",
            ["World (YAML: boxes, cylinders, tables,", "chairs, rooms, people), DiffDriveSimulator,",
             "DepthCamera, SafetyLidar, people, walkers"]),
    "ekf": (0.0, 3.7, 4.2, 1.6, EST, "arcnav_ekf  (demos/ekf)",
            ["15-D EKF, robot_localization keys,", "2D mode, gates, late measurements"]),
    "mapper": (5.8, 6.6, 4.2, 1.9, WORLD, "Mapper  (src/arcnav, 3D-world layer)",
               ["depth frame at the EKF's pose", "-> OctoMap (5 cm), returns discretised,",
                "max-range clearing above the horizon"]),
    "world": (5.8, 3.7, 4.2, 1.6, WORLD, "makeWorld  (src/arcnav)",
              ["CollisionMap, distance field (fast),", "FclEngine (exact), SE(2) / R^3 / SE(3)"]),
    "planner": (11.6, 6.6, 4.2, 1.9, PLAN, "2BIT*  (src/ompl, bitstar2)",
                ["ompl::geometric::BITstar2", "ground body: 2 spheres in SE(2)", "aerial: sphere in R^3"]),
    "smoother": (11.6, 3.7, 4.2, 1.6, PLAN, "arcnav_smoother  (demos/smoother)",
                 ["CHOLMOD least squares, 0.15 m steps,", "DistanceGrid2D, exact re-check, fallback"]),
    "live": (0.0, 0.6, 4.2, 1.6, CTRL, "LocalObstacleGrid  (demos/control)",
             ["live 212x120 depth frame every 0.1 s", "-> occupied cells, clearance(x, y)"]),
    "rpp": (5.8, 0.6, 4.2, 1.6, CTRL, "RegulatedPurePursuit  (demos/control)",
            ["20 Hz, speed by curvature / clearance,", "path checked 1 m ahead -> blocked"]),
    "monitor": (11.6, 0.6, 4.2, 1.6, CTRL, "BlockageMonitor  (demos/control)",
                ["continue / wait / replan / done,", "resume delay, wait timeout"]),
    "safety": (4.6, -2.9, 6.6, 1.9, CTRL, "CollisionMonitor + ObstacleTracker  (demos/control)",
               ["every command vs the safety lidar (360 deg, 10 Hz) and live depth points,",
                "tracks (Kalman filter) predicted: stop / slow down / approach / give way;",
                "moving tracks kept out of the map, standing ones obstacles for the planner"]),
}


def anchor(name, side):
    x, y, w, h = BOXES[name][:4]
    return {"l": (x, y + h / 2), "lb": (x, y + h * 0.2), "lt": (x, y + h * 0.8), "rb": (x + w, y + h * 0.25), "r": (x + w, y + h / 2), "t": (x + w / 2, y + h), "b": (x + w / 2, y),
            "tl": (x + w * 0.25, y + h), "tr": (x + w * 0.75, y + h), "bl": (x + w * 0.25, y),
            "br": (x + w * 0.75, y)}[side]


# (from, side, to, side, label, curvature)
ARROWS = [
    ("sim", "b", "ekf", "t", "odometry 50 Hz, IMU 200 Hz", 0.0),
    ("sim", "r", "mapper", "l", "depth frames\n848x480 / 212x120", 0.0),
    ("ekf", "r", "mapper", "bl", "pose", -0.15),
    ("mapper", "b", "world", "t", "OctoMap", 0.0),
    ("world", "r", "planner", "bl", "validity, motions", -0.1),
    ("planner", "b", "smoother", "t", "path vertices", 0.0),
    ("world", "rb", "smoother", "l", "exact check, slice", 0.0),
    ("smoother", "b", "rpp", "tr", "smoothed path", 0.15),
    ("sim", "lb", "live", "lt", "live depth\n10 Hz", 0.35),
    ("ekf", "b", "live", "t", "pose", 0.0),
    ("ekf", "br", "rpp", "tl", "pose, velocity", 0.0),
    ("live", "r", "rpp", "l", "clearance", 0.0),
    ("rpp", "r", "monitor", "l", "status", 0.0),
    ("monitor", "r", "planner", "r", "replan\n(after the\ntimeout)", 0.45),
    ("rpp", "b", "sim", "b", "", 0.0),  # drawn separately below (the command loop)
]


def main():
    fig, ax = plt.subplots(figsize=(15.5, 9.6))
    ax.set_xlim(-1.2, 17.4)
    ax.set_ylim(-3.3, 9.4)
    ax.axis("off")
    for name, (x, y, w, h, colour, title, lines) in BOXES.items():
        ax.add_patch(FancyBboxPatch((x, y), w, h, boxstyle="round,pad=0.05,rounding_size=0.12", fc=colour,
                                    ec="#555555", lw=1.2))
        ax.text(x + w / 2, y + h - 0.3, title, ha="center", va="center", fontsize=10, weight="bold")
        for i, line in enumerate(lines):
            ax.text(x + w / 2, y + h - 0.75 - 0.38 * i, line, ha="center", va="center", fontsize=9)
    for a, sa, b, sb, label, curve in ARROWS:
        if a == "rpp" and b == "sim":
            continue
        p, q = anchor(a, sa), anchor(b, sb)
        ax.add_patch(FancyArrowPatch(p, q, arrowstyle="-|>", mutation_scale=14, lw=1.4, color="#333333",
                                     connectionstyle="arc3,rad=%.2f" % curve, shrinkA=2, shrinkB=2))
        mx, my = (p[0] + q[0]) / 2, (p[1] + q[1]) / 2
        if a == "sim" and b == "live":
            mx -= 0.45
        if a == "monitor":
            mx += 1.0
        if label.startswith("exact"):
            my -= 0.55
        ax.text(mx, my + 0.12, label, ha="center", va="bottom", fontsize=8.5, color="#1a3d7c",
                bbox=dict(fc="white", ec="none", alpha=0.8, pad=0.5))
    # The command loop: follower -> safety stage -> base (the simulator, or a robot).
    ax.add_patch(FancyArrowPatch((7.9, 0.6), (7.9, -1.0), arrowstyle="-|>", mutation_scale=14, lw=1.4,
                                 color="#333333"))
    ax.add_patch(FancyArrowPatch((4.6, -1.95), (-0.9, -1.95), arrowstyle="-", lw=1.4, color="#333333"))
    ax.add_patch(FancyArrowPatch((-0.9, -1.95), (-0.9, 8.0), arrowstyle="-", lw=1.4, color="#333333"))
    ax.add_patch(FancyArrowPatch((-0.9, 8.0), (0.0, 8.0), arrowstyle="-|>", mutation_scale=14, lw=1.4,
                                 color="#333333"))
    ax.text(6.0, -0.45, "velocity command (v, w); zero while waiting", ha="center", va="bottom", fontsize=8.5,
            color="#1a3d7c")
    ax.text(1.85, -1.87, "checked command to the wheels", ha="center", va="bottom", fontsize=8.5,
            color="#1a3d7c")
    ax.text(14.2, -1.95, "arcnav_nav (demos/nav) orchestrates: when to map,\nplan, smooth, follow, wait, replan",
            ha="center", va="center", fontsize=9, style="italic", color="#444444")
    ax.text(7.9, 9.05, "ARC Nav: the navigation stack of `arcnav demo` (which component feeds which)", ha="center",
            fontsize=13, weight="bold")
    fig.savefig(OUT, dpi=90, bbox_inches="tight")
    print("wrote", os.path.normpath(OUT))


if __name__ == "__main__":
    main()
