# SPDX-License-Identifier: MIT
"""Write examples/room.json: a 12 m x 8 m x 3 m room lit by 240 ceiling disk
lights and 60 elliptical wall and desk lights, seen from a 16 x 10 grid of
points at desk height. Deterministic (seeded); the committed file is its
output, regenerate with `python examples/make_room.py`."""
import json
import math
import os
import random


def unit(v):
    # not sum(): from Python 3.12 it adds floats with compensation, a different last bit
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return [t / n for t in v]


def main():
    rng = random.Random(2017)
    lights = []
    for i in range(240):  # ceiling disks facing down: axes horizontal
        r = rng.choice([0.04, 0.08, 0.15, 0.3])
        lights.append({"name": "ceiling disk %d" % i,
                       "center": [round(rng.uniform(0.2, 11.8), 3), round(rng.uniform(0.2, 7.8), 3), 2.99],
                       "axis_x": [1.0, 0.0, 0.0], "axis_y": [0.0, -1.0, 0.0], "len_x": r, "len_y": r})
    for i in range(60):  # wall sconces and tilted panels: ellipses in vertical or tilted planes
        phi = rng.uniform(0, 2 * math.pi)
        tilt = rng.uniform(0.0, 1.2)
        ax = [math.cos(phi), math.sin(phi), 0.0]
        ay = unit([-math.sin(phi) * math.cos(tilt), math.cos(phi) * math.cos(tilt), math.sin(tilt)])
        lx = rng.uniform(0.1, 0.6)
        lights.append({"name": "panel %d" % i,
                       "center": [round(rng.uniform(0.3, 11.7), 3), round(rng.uniform(0.3, 7.7), 3),
                                  round(rng.uniform(1.5, 2.8), 3)],
                       "axis_x": ax, "axis_y": ay, "len_x": lx, "len_y": round(lx * rng.uniform(0.2, 1.0), 4)})
    observers = [[0.4 + 11.2 * i / 15, 0.4 + 7.2 * j / 9, 0.8] for i in range(16) for j in range(10)]
    scene = {"description": __doc__.split("\n\n")[0].replace("\n", " "),
             "observers": observers, "lights": lights}
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "room.json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=0)
    print("wrote", path, len(lights), "lights,", len(observers), "observers")


if __name__ == "__main__":
    main()
