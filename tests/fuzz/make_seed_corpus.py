#!/usr/bin/env python3
"""Writes every packet of the golden wire vectors as one seed file, for the fuzz targets.

usage: make_seed_corpus.py <vector dir> <corpus dir>

The vectors live in the shared folder beside the checkout, which a clone on its own lacks:
then the corpus holds one empty seed and the fuzzers start from nothing (slower to reach
deep paths in their short CTest runs, but still fuzzing).
"""
import os
import sys

src, dst = sys.argv[1], sys.argv[2]
os.makedirs(dst, exist_ok=True)
if not os.path.isdir(src):
    open(os.path.join(dst, "seed0000"), "wb").close()
    print("no wire vectors at %s: the fuzzers start from an empty seed" % src)
    sys.exit(0)
n = 0
for name in sorted(os.listdir(src)):
    if not name.endswith(".hex"):
        continue
    chunk, kind = [], None
    def flush():
        global n
        if chunk and kind == "packet":
            with open(os.path.join(dst, "seed%04d" % n), "wb") as f:
                f.write(bytes(chunk))
            n += 1
    for line in open(os.path.join(src, name)):
        if line.startswith("@ "):
            flush()
            chunk = []
            kind = "packet" if "kind=packet" in line else "banner"
        elif not line.startswith("#") and line.strip():
            chunk.extend(int(b, 16) for b in line.split())
    flush()
print("%d seeds" % n)
