#!/usr/bin/python3
"""Seeded random UAV worlds with a fixed-wing's hard limits, for measuring on worlds nobody tuned on.

Each world is data/worlds/uav-limits-hard.yaml, read as the template (the paper's terrain,
altitude band, weights and the hard limits `curvature/radius=100/horizontal/hard+climb/limit=15/hard`;
every setting but its name, threats, start and goal), with its own threats and mission: 8 to 12 cylinders of radius 30 to 70 whose centres lie in [100, 900]^2 and whose
danger bands (radius + drone radius + danger margin) do not overlap each other or the start and
goal; a start within 150 of one side of the map and a goal within 150 of the opposite side (which
pair of sides, and which way, drawn too), at least 700 apart. Same seed, same worlds.

    /usr/bin/python3 benchmark/experiments/uav_worlds.py --seed 40001 --count 10 --out DIR

writes DIR/fresh-uav-NN.yaml and prints their paths. Format: docs/uav.md.
"""
import argparse
import math
import os
import random
import sys

TEMPLATE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "worlds",
                        "uav-limits-hard.yaml")
# The template's keys a world replaces; every other setting line is kept as it is.
REPLACED = ("name:", "threats:", "  - ", "start:", "goal:")


def template():
    """The template's setting lines (no comments) and its danger band, drone_radius + danger_margin."""
    with open(TEMPLATE) as f:
        lines = [l.rstrip("\n") for l in f if l.strip() and not l.startswith("#")]
    value = {l.split(":")[0]: l.split(":", 1)[1].strip() for l in lines if not l.startswith(" ")}
    kept = [l for l in lines if not l.startswith(REPLACED)]
    return kept, float(value["drone_radius"]) + float(value["danger_margin"])


KEPT, BAND = template()


def mission(rng):
    """A start and goal on opposite sides of the map, at least 700 apart."""
    while True:
        a = (rng.uniform(30, 150), rng.uniform(30, 970))
        b = (rng.uniform(850, 970), rng.uniform(30, 970))
        if rng.random() < 0.5:
            a, b = (a[1], a[0]), (b[1], b[0])
        if rng.random() < 0.5:
            a, b = b, a
        if math.dist(a, b) >= 700:
            return a, b


def threats(rng, ends):
    """8 to 12 cylinders whose danger bands keep clear of each other and of the mission's ends."""
    count = rng.randint(8, 12)
    out = []
    while len(out) < count:
        x, y, r = rng.uniform(100, 900), rng.uniform(100, 900), rng.uniform(30, 70)
        clear = all(math.dist((x, y), e) > r + BAND + 20 for e in ends)
        clear = clear and all(math.dist((x, y), (u, v)) > r + s + 2 * BAND for u, v, s in out)
        if clear:
            out.append((x, y, r))
    return out


def world(name, rng):
    start, goal = mission(rng)
    lines = [f"# A seeded random UAV world (benchmark/experiments/uav_worlds.py): {name}.", f"name: {name}"]
    lines += KEPT
    lines.append("threats:")
    lines += [f"  - {{x: {x:.3f}, y: {y:.3f}, radius: {r:.3f}}}" for x, y, r in threats(rng, (start, goal))]
    lines += [f"start: [{start[0]:.3f}, {start[1]:.3f}, 50]", f"goal: [{goal[0]:.3f}, {goal[1]:.3f}, 150]"]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, required=True, help="world seed (any integer)")
    ap.add_argument("--count", type=int, default=10, help="worlds, 1..1000 (default 10)")
    ap.add_argument("--out", required=True, help="folder to write the worlds into (created)")
    a = ap.parse_args()
    if not 1 <= a.count <= 1000:
        ap.error(f"--count {a.count} is outside 1..1000")  # exit code 2, as for the other bad input
    os.makedirs(a.out, exist_ok=True)
    rng = random.Random(a.seed)
    for i in range(1, a.count + 1):
        name = f"fresh-uav-{i:02d}"
        path = os.path.join(a.out, name + ".yaml")
        with open(path, "w") as f:
            f.write(world(f"{name} of seed {a.seed}", rng))
        print(path)


if __name__ == "__main__":
    main()
