#!/usr/bin/env python3
"""Compares two corpus runs (bench --corpus --jsonl), trial by trial:

    scripts/corpus_compare.py BEFORE.jsonl... -- AFTER.jsonl...

prints what failed after that was solved before, and pace, sideways share and planning-time
medians of both over the trials both solved. A planner change is kept only where nothing
solved before fails after and the medians improve (issue 36).
"""
import json
import statistics
import sys


def load(files):
    out = {}
    for f in files:
        for line in open(f):
            if line.strip():
                t = json.loads(line)
                out[(t["scene"], t["seed"])] = t
    return out


def main():
    if "--" not in sys.argv:
        sys.exit(__doc__)
    i = sys.argv.index("--")
    before, after = load(sys.argv[1:i]), load(sys.argv[i + 1:])
    keys = sorted(set(before) & set(after))
    lost = [k for k in keys if before[k]["solved"] and not after[k]["solved"]]
    gained = [k for k in keys if after[k]["solved"] and not before[k]["solved"]]
    unsound = [k for k in keys if after[k]["solved"] and not after[k].get("verified", False)]
    both = [k for k in keys if before[k]["solved"] and after[k]["solved"]]
    for k in lost:
        print(f"lost: {k[0]} seed {k[1]}: {after[k].get('status')}: {after[k].get('message')}")
    for k in unsound:
        print(f"unsound: {k[0]} seed {k[1]}: {after[k].get('violation')}")
    for k in gained:
        print(f"gained: {k[0]} seed {k[1]}")
    print(f"{len(keys)} trials in both runs, {len(both)} solved in both, {len(lost)} lost, "
          f"{len(gained)} gained, {len(unsound)} unsound after")
    for key in ("pace", "sideways_share", "walk_seconds", "stage1_seconds", "stage2_seconds",
                "total_seconds"):
        b = statistics.median(before[k][key] for k in both) if both else float("nan")
        a = statistics.median(after[k][key] for k in both) if both else float("nan")
        print(f"  {key:16s} median {b:8.3f} -> {a:8.3f}")
    worse = sorted(both, key=lambda k: after[k]["pace"] - before[k]["pace"])[:5]
    for k in worse:
        print(f"  pace {before[k]['pace']:.2f} -> {after[k]['pace']:.2f}: {k[0]}")


if __name__ == "__main__":
    main()
