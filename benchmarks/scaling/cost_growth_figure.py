#!/usr/bin/env python3
"""Draws docs/cost_growth.png from benchmarks/results/cost_growth.csv (benchmarks/scaling/cost_growth.sh):
nanoseconds per disc and step against the disc count, per scene and thread count (median over
passes, bars from the fastest to the slowest pass), and the peak memory against the disc count.

usage: /usr/bin/python3 benchmarks/scaling/cost_growth_figure.py [CSV] [PNG] [TITLE]
"""
import csv
import sys
import textwrap

if any(a in ("--help", "-h") for a in sys.argv[1:]):
    print(__doc__)
    sys.exit(0)

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

src = sys.argv[1] if len(sys.argv) > 1 else "benchmarks/results/cost_growth.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "docs/cost_growth.png"
title = sys.argv[3] if len(sys.argv) > 3 else ""
rows = list(csv.DictReader(open(src)))
series = {}
for r in rows:
    series.setdefault((r["scene"], int(r["threads"])), []).append(r)
fig, (ax, am) = plt.subplots(1, 2, figsize=(11, 4.2))
styles = {1: "-o", 2: "--s"}
colours = {"bonded": "tab:red", "frictional": "tab:blue", "rolling": "tab:green"}
for (scene, threads), rs in sorted(series.items()):
    rs.sort(key=lambda r: int(r["discs"]))
    n = [int(r["discs"]) for r in rs]
    med = [float(r["median_ns_per_disc_step"]) for r in rs]
    lo = [m - float(r["min_ns"]) for m, r in zip(med, rs)]
    hi = [float(r["max_ns"]) - m for m, r in zip(med, rs)]
    ax.errorbar(n, med, yerr=[lo, hi], fmt=styles.get(threads, "-x"), color=colours.get(scene, "k"), capsize=3,
                label=f"{scene}, {threads} thread{'s' if threads > 1 else ''}")
    if threads == 1:
        am.plot(n, [float(r["max_rss_kb"]) / 1024 for r in rs], "-o", color=colours.get(scene, "k"), label=scene)
ax.set_xscale("log")
ax.set_ylim(bottom=0)
ax.set_xlabel("discs")
ax.set_ylabel("ns per disc and step (wall)")
ax.set_title("cost per disc and step")
ax.grid(True, alpha=0.3)
ax.legend(fontsize=8)
am.set_xlabel("discs")
am.set_ylabel("peak resident memory (MB)")
am.set_title("memory (1 thread)")
am.grid(True, alpha=0.3)
am.legend(fontsize=8)
if title:
    fig.suptitle("\n".join(textwrap.wrap(title, 110)), fontsize=9)
fig.tight_layout()
fig.savefig(dst, dpi=110)
print(f"wrote {dst}")
