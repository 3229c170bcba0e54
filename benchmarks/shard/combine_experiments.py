#!/usr/bin/python3
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
"""Combines the experiments of a benchmark database that come from shards of the same problem.

ompl_benchmark_statistics makes one experiment per .log file. A sharded sweep writes one log per
problem x planner x run range, so the same problem appears as many experiments. This script moves
the runs of every group of experiments with the same name and time limit into the first of them
(lowest id), sums their total times, sets runcount to the largest number of runs any planner has,
and deletes the emptied experiments. Experiments with the same name but different time limits are
left alone (with a warning): they are different experiments.
"""
import argparse
import sqlite3
import sys


def combine(db_path):
    conn = sqlite3.connect(db_path)
    cur = conn.cursor()
    groups = cur.execute(
        "SELECT name, timelimit, group_concat(id) FROM experiments GROUP BY name, timelimit").fetchall()
    names = {}
    for name, timelimit, _ in groups:
        names.setdefault(name, []).append(timelimit)
    for name, limits in names.items():
        if len(limits) > 1:
            print("combine_experiments: warning: experiment '%s' has several time limits %s; "
                  "kept apart" % (name, sorted(limits)), file=sys.stderr)
    merged = 0
    for name, timelimit, ids in groups:
        ids = sorted(int(i) for i in ids.split(","))
        keep, others = ids[0], ids[1:]
        if others:
            marks = ",".join("?" * len(others))
            cur.execute("UPDATE runs SET experimentid = ? WHERE experimentid IN (%s)" % marks, [keep] + others)
            total = cur.execute("SELECT sum(totaltime) FROM experiments WHERE id IN (%s)" % ",".join("?" * len(ids)),
                                ids).fetchone()[0]
            cur.execute("UPDATE experiments SET totaltime = ? WHERE id = ?", (total, keep))
            cur.execute("DELETE FROM experiments WHERE id IN (%s)" % marks, others)
            merged += len(others)
        per_planner = cur.execute(
            "SELECT max(n) FROM (SELECT count(*) AS n FROM runs WHERE experimentid = ? GROUP BY plannerid)",
            (keep,)).fetchone()[0]
        cur.execute("UPDATE experiments SET runcount = ? WHERE id = ?", (per_planner or 0, keep))
    conn.commit()
    conn.close()
    return merged


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("database")
    args = parser.parse_args()
    merged = combine(args.database)
    print("combine_experiments: folded %d shard experiment(s) into their problem's experiment" % merged)


if __name__ == "__main__":
    main()
