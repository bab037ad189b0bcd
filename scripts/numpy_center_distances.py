#!/usr/bin/env python3
"""Writes scikit-learn's centre distances (the nuScenes devkit's) as numpy computes them on the BLAS it
was loaded with, for tests/eval/test_distance_rounding_vs_numpy.cpp.

The distance is euclidean_distances(gt, pred) for float64 input: XX = einsum("ij,ij->i", X, X),
D = -2 * (X @ Y.T); D += XX[:, None]; D += YY[None, :]; max(D, 0); sqrt. scikit-learn is not needed (or
installed) for that: these are its lines for dense float64 arrays. numpy.hypot of the differences is
written too (the `exact` mode).

Output (text): "# blas <name>" then per case "case n m", n lines "gx gy", m lines "px py", n lines of m
distances and n lines of m hypot values, every number as a C99 hex float (every bit kept).
"""
import argparse
import ctypes
import sys

import numpy as np


def blas_name():
    try:
        lib = ctypes.CDLL("libblas.so.3")
        lib.openblas_get_corename.restype = ctypes.c_char_p
        return "openblas " + lib.openblas_get_corename().decode()
    except (OSError, AttributeError):
        return "reference"


def sklearn_distances(X, Y):
    XX = np.einsum("ij,ij->i", X, X)[:, np.newaxis]
    YY = np.einsum("ij,ij->i", Y, Y)[np.newaxis, :]
    D = -2 * (X @ Y.T)
    D += XX
    D += YY
    np.maximum(D, 0, out=D)
    return np.sqrt(D, out=D)


def cases(rng):
    # Every BLAS routine numpy uses (ddot 1x1, dgemv 1xm / nx1, dgemm), and dgemm shapes on both sides of
    # the AVX-512 kernel's special columns (more than 192 predictions, at least 12 GT rows, m mod 8 >= 4).
    shapes = [(1, 1)] * 40 + [(1, 2), (1, 7), (1, 40), (3, 1), (12, 1), (2, 2), (3, 5), (8, 8), (11, 30),
                              (20, 20), (11, 196), (12, 188), (12, 196), (13, 197), (12, 198), (40, 203),
                              (16, 385), (12, 404), (30, 500)]
    for n, m in shapes:
        gt = rng.uniform(300.0, 2500.0, size=(n, 2)).round(3)  # map coordinates, mm as in the tables
        # Predictions near GT centres (where the formula's cancellation shows), some exactly on them.
        pick = gt[rng.integers(0, n, size=m)]
        noise = rng.normal(0.0, 1e-3, size=(m, 2)) * rng.integers(0, 2, size=(m, 1))
        yield gt, pick + noise


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", type=int, default=2026)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    with open(args.out, "w") as f:
        f.write(f"# blas {blas_name()}\n")
        for gt, pred in cases(rng):
            n, m = len(gt), len(pred)
            d = sklearn_distances(gt, pred)
            h = np.hypot(gt[:, 0:1] - pred[:, 0][None, :], gt[:, 1:2] - pred[:, 1][None, :])
            f.write(f"case {n} {m}\n")
            for p in list(gt) + list(pred):
                f.write(f"{float(p[0]).hex()} {float(p[1]).hex()}\n")
            for mat in (d, h):
                for row in mat:
                    f.write(" ".join(float(v).hex() for v in row) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
