#!/usr/bin/env python3
"""Checks that two `exoservo compare` (or `sim`) output folders hold the same figures.

Every metrics.json below A is compared with the one at the same relative path below B, key by
key, exactly (the simulation is deterministic: a refactor that keeps the arithmetic keeps every
bit). The wall-clock figures (`timing`) differ between any two runs and are left out; so are keys
present on one side only, which are listed. Exit status 0 when every shared figure is equal.

    python3 docs/experiments/same_metrics.py runs/before runs/after
"""
import json
import pathlib
import sys

IGNORED = {"timing"}


def flatten(value, prefix=""):
    if isinstance(value, dict):
        for key, inner in value.items():
            if prefix == "" and key in IGNORED:
                continue
            yield from flatten(inner, f"{prefix}{key}.")
    elif isinstance(value, list):
        for i, inner in enumerate(value):
            yield from flatten(inner, f"{prefix}{i}.")
    else:
        yield prefix.rstrip("."), value


def main(a, b):
    a, b = pathlib.Path(a), pathlib.Path(b)
    files = sorted(p.relative_to(a) for p in a.rglob("metrics.json"))
    if not files:
        print(f"no metrics.json below {a}", file=sys.stderr)
        return 2
    differences = 0
    for rel in files:
        other = b / rel
        if not other.exists():
            print(f"{rel}: missing below {b}")
            differences += 1
            continue
        left = dict(flatten(json.loads((a / rel).read_text())))
        right = dict(flatten(json.loads(other.read_text())))
        for key in sorted(left.keys() | right.keys()):
            if key not in left or key not in right:
                print(f"{rel}: {key} only in {'B' if key not in left else 'A'}")
            elif left[key] != right[key]:
                print(f"{rel}: {key}: {left[key]!r} → {right[key]!r}")
                differences += 1
    print(f"{len(files)} runs compared, {differences} figures differ")
    return 0 if differences == 0 else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
