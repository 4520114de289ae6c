#!/usr/bin/env python3
"""Issue #30: the bulk porosity of a boxed specimen (the whole container up to a height) with a
standard error, and the core's coordination number with one.

    bulk.py SPECIMEN.csv [SPECIMEN.csv ...] [--height-m H] [--block-dmax K]

SPECIMEN.csv is `drpack export STATE --format csv`; its header gives the box, and the top is the
highest sphere unless --height-m says otherwise. The error is a stratified block estimate: the
specimen is cut into cubes of about K d_max (default 1.5, the core's blocks), each sphere's volume
spread over the cubes by a lattice of points inside it (10 per diameter, so a cube's solid volume
is within about 1 % of a sphere's volume of the exact one), and the cubes are grouped by the boundaries they touch (none, one or two side walls, the
floor, the top). The layers at the walls are looser or denser by construction in every seed; only
the scatter within a group is noise, so each group adds (its share)^2 x its variance / its count.

The core's CN (the export's cn column: contacts within the paper's 0.02 d_min) is the mean over
the centres in the core (the box inset by 1 d_max from the side walls, the floor and the top, as
`measurement.core_margin_dmax`'s default), and its error is the spread of the means over the
core's sub-blocks of at least 1.5 d_max (batch means, as the core porosity's).
"""
import argparse
import math
import re
import statistics


def read_specimen(path):
    box, spheres = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                m = re.search(r"box 0\.\.(\S+) x 0\.\.(\S+) x 0\.\.(\S+) m", line)
                if m:
                    box = tuple(float(v) for v in m.groups())
                continue
            if line.startswith("x,"):
                continue
            x, y, z, r, cn = (float(v) for v in line.split(",")[:5])
            spheres.append((x, y, z, r, cn))
    if box is None:
        raise SystemExit(f"{path}: no 'box 0..X x 0..Y x 0..Z m' line in the header")
    return box, spheres


# Points of the unit ball on a lattice of 10 per diameter, each standing for an equal share of it.
LATTICE = [
    (a, b, c)
    for a in [(i + 0.5) / 5.0 - 1.0 for i in range(10)]
    for b in [(i + 0.5) / 5.0 - 1.0 for i in range(10)]
    for c in [(i + 0.5) / 5.0 - 1.0 for i in range(10)]
    if a * a + b * b + c * c <= 1.0
]


def bulk(box, spheres, height, block_dmax):
    d_max = 2.0 * max(s[3] for s in spheres)
    counts = [max(1, math.floor(extent / (block_dmax * d_max))) for extent in (box[0], box[1], height)]
    sizes = (box[0] / counts[0], box[1] / counts[1], height / counts[2])
    solid = {}
    total = 0.0
    for x, y, z, r, _ in spheres:
        v = 4.0 / 3.0 * math.pi * r**3 / len(LATTICE)
        for a, b, c in LATTICE:
            p = (x + a * r, y + b * r, z + c * r)
            if not all(0.0 <= q < extent for q, extent in zip(p, (box[0], box[1], height))):
                continue
            key = tuple(min(int(q / s), n - 1) for q, s, n in zip(p, sizes, counts))
            solid[key] = solid.get(key, 0.0) + v
            total += v
    block_volume = sizes[0] * sizes[1] * sizes[2]
    groups = {}
    for i in range(counts[0]):
        for j in range(counts[1]):
            for k in range(counts[2]):
                sides = (i in (0, counts[0] - 1)) + (j in (0, counts[1] - 1))
                layer = "floor" if k == 0 else "top" if k == counts[2] - 1 else "inside"
                fraction = solid.get((i, j, k), 0.0) / block_volume
                groups.setdefault((sides, layer), []).append(fraction)
    n_blocks = counts[0] * counts[1] * counts[2]
    variance = sum(
        (len(g) / n_blocks) ** 2 * statistics.variance(g) / len(g) for g in groups.values() if len(g) > 1
    )
    porosity = 1.0 - total / (box[0] * box[1] * height)
    return porosity, math.sqrt(variance), counts, d_max


def core_cn(box, spheres, height, block_dmax=1.5, margin_dmax=1.0):
    d_max = 2.0 * max(s[3] for s in spheres)
    lo = [margin_dmax * d_max] * 3
    hi = [box[0] - lo[0], box[1] - lo[1], height - lo[2]]
    counts = [max(1, math.floor((h - l) / (block_dmax * d_max))) for l, h in zip(lo, hi)]
    blocks, every = {}, []
    for x, y, z, r, cn in spheres:
        p = (x, y, z)
        if not all(l <= q < h for q, l, h in zip(p, lo, hi)):
            continue
        key = tuple(min(int((q - l) / ((h - l) / n)), n - 1) for q, l, h, n in zip(p, lo, hi, counts))
        blocks.setdefault(key, []).append(cn)
        every.append(cn)
    means = [statistics.mean(b) for b in blocks.values()]
    return statistics.mean(every), statistics.stdev(means) / math.sqrt(len(means))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("specimens", nargs="+")
    parser.add_argument("--height-m", type=float, help="the bulk's top (default: the highest sphere)")
    parser.add_argument("--block-dmax", type=float, default=1.5)
    args = parser.parse_args()
    print("specimen,height_m,bulk_porosity,bulk_porosity_se,blocks,d_max_m,core_cn,core_cn_se")
    for path in args.specimens:
        box, spheres = read_specimen(path)
        height = args.height_m or box[2]
        n, se, counts, d_max = bulk(box, spheres, height, args.block_dmax)
        cn, cn_se = core_cn(box, spheres, height)
        print(f"{path},{height:.6f},{n:.4f},{se:.4f},{'x'.join(map(str, counts))},{d_max:.5f},{cn:.3f},{cn_se:.3f}")


if __name__ == "__main__":
    main()
