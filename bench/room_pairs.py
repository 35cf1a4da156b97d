# SPDX-License-Identifier: MIT
"""Write the (observer, light) pairs of a room file (examples/room.json) as
raw float64, 11 per pair (center relative to the observer, axis_x, axis_y,
len_x, len_y), for bench/bench_room.c:  python bench/room_pairs.py ROOM OUT"""
import json
import struct
import sys


def main(room, out):
    d = json.load(open(room))
    with open(out, "wb") as f:
        for o in d["observers"]:
            for light in d["lights"]:
                c = [light["center"][k] - o[k] for k in range(3)]
                f.write(struct.pack("<11d", *c, *light["axis_x"], *light["axis_y"],
                                    light["len_x"], light["len_y"]))
    print("room_pairs: %d pairs" % (len(d["observers"]) * len(d["lights"])))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
