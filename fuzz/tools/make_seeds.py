#!/usr/bin/env python3
"""Writes the hand-made seed inputs of the binary fuzz targets (removal_sequence, removal_fast,
differential_solver, tetgen_input) into corpus/<target>/seed-*.bin. Deterministic: the random
seeds come from random.Random(SEED), printed. Usage: fuzz/tools/make_seeds.py [--seed N]."""
import argparse
import os
import random
import struct

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Must match fuzz/fuzz_meshes.cc: 7 TetGen families, grid, then 4 reference files.
FAMILIES = ["cube", "sphere", "cylinder", "sheet", "torus", "liver", "points", "grid",
            "ref-liver", "ref-cylinder", "ref-cube_low_res", "ref-msh4_cube"]


def u16(k):
    return struct.pack("<H", k & 0xFFFF)


# removal_sequence, version 1 (fuzz/README.md)
def header(family, size, seed, period):
    return bytes([1, family, size, seed, period])


def remove_kth(k, opt=0):
    return bytes([0]) + u16(k) + bytes([opt])


def cautery(x, y, z, r, opt=0):
    return bytes([1, x, y, z, r, opt])


def batch(ks):
    return bytes([2, len(ks) - 1]) + b"".join(u16(k) for k in ks)


def single(k):
    return bytes([3]) + u16(k)


UNDO = bytes([4])


def removal_seeds(rng):
    seeds = {}
    for f, name in enumerate(FAMILIES):
        sizes = [0] if f >= 8 else [0, 1]
        for s in sizes:
            # A cautery going down through the middle, as the simulator does.
            body = b"".join(cautery(128, 128, 255 - 24 * i, 40 + 10 * i, 0) for i in range(8))
            seeds[f"seed-{name}-{s}-cautery.bin"] = header(f, s, 0, 3) + body
    # Every operation kind, every solver option bit, on small meshes.
    for f in (0, 3, 7, 10):
        body = b""
        for opt in (0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x30, 0x40, 0x80, 0xC0):
            body += remove_kth(rng.randrange(65536), opt)
        body += batch([rng.randrange(65536) for _ in range(3)])
        body += single(rng.randrange(65536)) + UNDO + UNDO
        body += cautery(0, 0, 0, 255, 0x05) + UNDO
        seeds[f"seed-{FAMILIES[f]}-mixed.bin"] = header(f, 0, 1, 0) + body
    # Removals all over a grid box (a mesh that does not depend on TetGen): with the solver
    # bypassed (CAUTERY_FUZZ_SABOTAGE=raw-remove) this must break the manifold, which the
    # self-test in fuzz/CMakeLists.txt checks is reported.
    grid = FAMILIES.index("grid")
    seeds["seed-grid-sabotage.bin"] = header(grid, 1, 0, 4) + b"".join(
        remove_kth(7 * k, 0) for k in range(24))
    # Random programs on the 2000-tet meshes.
    for i in range(6):
        f = rng.randrange(7)
        body = random_program(rng, 24)
        seeds[f"seed-random-{i}.bin"] = header(f, 2, rng.randrange(2), rng.randrange(8)) + body
    return seeds


# removal_fast, version 1: the mesh's index in fuzz/removal_fast.cc's fast_meshes(), then at
# most 8 operations of the removal_sequence encoding.
FAST_MESHES = ["cube-0", "cube-1", "cylinder-0", "cylinder-1", "sheet-0", "sheet-1", "points-0",
               "points-1", "grid-2x2x2-0", "grid-2x2x2-1", "grid-4x3x3-0", "grid-4x3x3-1",
               "ref-cube_low_res", "ref-msh4_cube"]


def fast_seeds(rng):
    seeds = {}
    for m, name in enumerate(FAST_MESHES):
        # A cautery going down through the middle.
        body = b"".join(cautery(128, 128, 255 - 60 * i, 40 + 16 * i, 0) for i in range(4))
        seeds[f"seed-{name}-cautery.bin"] = bytes([1, m]) + body
        # Every operation kind and the solver option bits that matter without the exact search.
        body = b"".join(remove_kth(rng.randrange(65536), opt)
                        for opt in (0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x30))
        seeds[f"seed-{name}-options.bin"] = bytes([1, m]) + body
        body = batch([rng.randrange(65536) for _ in range(3)]) + single(rng.randrange(65536))
        body += remove_kth(rng.randrange(65536), 0x0C) + UNDO + UNDO
        body += cautery(rng.randrange(256), rng.randrange(256), rng.randrange(256), 60, 0x05) + UNDO
        body += remove_kth(rng.randrange(65536), 0)
        seeds[f"seed-{name}-mixed.bin"] = bytes([1, m]) + body
        seeds[f"seed-{name}-random.bin"] = bytes([1, m]) + random_program(rng, 8)
    return seeds


def differential_seeds(rng):
    seeds = {}
    for m in range(24):
        carve = rng.randrange(12)
        body = bytes([1, m, carve]) + b"".join(u16(rng.randrange(65536)) for _ in range(carve))
        for _ in range(4):
            body += u16(rng.randrange(65536)) + bytes([rng.randrange(256), rng.randrange(256)])
        seeds[f"seed-{m}.bin"] = body
    return seeds


def tetgen_seeds(rng):
    seeds = {}
    for kind in range(3):
        for sw in (0x00, 0x01, 0x02, 0x03, 0x05, 0x0A, 0x10, 0x20, 0x40, 0x80):
            body = bytes([1, kind, sw])
            body += bytes(rng.randrange(256) for _ in range(160))
            seeds[f"seed-k{kind}-s{sw:02x}.bin"] = body
    return seeds


def write(target, seeds):
    d = os.path.join(REPO, "corpus", target)
    os.makedirs(d, exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(d, name), "wb") as f:
            f.write(data)
    print(f"{target}: {len(seeds)} seeds in {d}")


def random_program(rng, ops):
    body = b""
    for _ in range(ops):
        op = rng.randrange(5)
        if op == 0:
            body += remove_kth(rng.randrange(65536), rng.randrange(256))
        elif op == 1:
            body += cautery(*(rng.randrange(256) for _ in range(4)), rng.randrange(256))
        elif op == 2:
            body += batch([rng.randrange(65536) for _ in range(rng.randrange(1, 7))])
        elif op == 3:
            body += single(rng.randrange(65536))
        else:
            body += UNDO
    return body


def bench_inputs(rng, ops, count):
    """Random removal programs of `ops` operations on the 2000-tet meshes (size index 2) of the
    seven TetGen families, full check at the end only: the exec/s measurement's inputs."""
    return {f"bench-{ops}ops-{i:04d}.bin": header(i % 7, 2, (i // 7) % 2, 7) + random_program(rng, ops)
            for i in range(count)}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seed", type=int, default=4)
    ap.add_argument("--bench", metavar="DIR", help="write exec/s measurement inputs to DIR instead")
    ap.add_argument("--ops", type=int, default=4, help="operations per measurement input")
    ap.add_argument("--count", type=int, default=200, help="number of measurement inputs")
    args = ap.parse_args()
    print(f"make_seeds: seed {args.seed}")
    rng = random.Random(args.seed)
    if args.bench:
        os.makedirs(args.bench, exist_ok=True)
        for name, data in bench_inputs(rng, args.ops, args.count).items():
            with open(os.path.join(args.bench, name), "wb") as f:
                f.write(data)
        print(f"{args.count} inputs of {args.ops} operations in {args.bench}")
        return
    write("removal_sequence", removal_seeds(rng))
    write("differential_solver", differential_seeds(rng))
    write("tetgen_input", tetgen_seeds(rng))
    # Its own stream, so that the seeds above stay what they were.
    write("removal_fast", fast_seeds(random.Random(args.seed + 1)))


if __name__ == "__main__":
    main()
