#!/usr/bin/env python3
"""The peak's halving check for runs of one specimen at several rates that stop at different strains.

    /usr/bin/python3 benchmarks/scaling/peak_halving.py RUN_DIR [RUN_DIR ...]

Each RUN_DIR is a biaxial result folder (its history.csv, and inputs from summary.json if the run
has finished; else the rate is read from the folder name `..._r<RATE>...`). The peak is the largest
q over the strain that every given run has reached, so a run still going, or one stopped earlier,
compares on the same range. For each pair of neighbouring rates it prints the change of the peak
against the slower run's, and whether that passes the 5 % tolerance of docs/calibration.md section 4.
"""
import csv
import json
import os
import re
import sys


def load(folder):
    rows = [r for r in csv.DictReader(open(os.path.join(folder, "history.csv"))) if float(r["eps_a"]) > 0]
    if not rows:
        sys.exit(f"peak_halving: {folder} has no shear rows yet")
    summary = os.path.join(folder, "summary.json")
    if os.path.exists(summary):
        rate = json.load(open(summary))["inputs"]["strain_rate"]
    else:
        m = re.search(r"_r([0-9.eE+-]+?)(_to|$)", os.path.basename(os.path.normpath(folder)))
        if not m:
            sys.exit(f"peak_halving: no summary.json in {folder} and no _r<RATE> in its name")
        rate = float(m.group(1))
    return float(rate), [(float(r["eps_a"]), float(r["q"])) for r in rows]


def main(folders):
    if len(folders) < 2:
        sys.exit(__doc__)
    runs = sorted((load(f) + (f,) for f in folders), key=lambda t: -t[0])
    reach = min(rows[-1][0] for _, rows, _ in runs)
    print(f"common strain range: 0 to {100 * reach:.2f} %")
    peaks = []
    for rate, rows, folder in runs:
        eps, q = max((r for r in rows if r[0] <= reach), key=lambda r: r[1])
        peaks.append(q)
        print(f"{rate:>10g} 1/s  peak q {q / 1e3:9.1f} kPa at {100 * eps:.3f} %   ({folder}, to {100 * rows[-1][0]:.2f} %)")
    for (ra, _, _), (rb, _, _), qa, qb in zip(runs, runs[1:], peaks, peaks[1:]):
        change = abs(qa - qb) / qb
        verdict = "passes" if change < 0.05 else "fails"
        print(f"halving {ra:g} -> {rb:g} 1/s: peak {qa / 1e3:.1f} -> {qb / 1e3:.1f} kPa ({100 * change:.1f} %): {verdict} (within 5 %)")


if __name__ == "__main__":
    main(sys.argv[1:])
