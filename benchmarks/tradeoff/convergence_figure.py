#!/usr/bin/python3
"""q against axial strain for result folders of one specimen, one panel per group: the picture of a
convergence study (docs/calibration.md section 4).

usage: convergence_figure.py OUT.png "TITLE" "PANEL TITLE|MAX_STRAIN|DIR[=LABEL],DIR[=LABEL],..." ...
Each panel argument: a title, the largest axial strain shown (a fraction, e.g. 0.01), and the
folders (each with history.csv), optionally labelled."""
import csv
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def history(folder):
    with open(f"{folder}/history.csv") as f:
        rows = list(csv.DictReader(f))
    return [float(r["eps_a"]) for r in rows], [float(r["q"]) for r in rows]


def main(argv):
    if len(argv) < 4 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    out, title, panels = argv[1], argv[2], argv[3:]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 3.6 * len(panels)), squeeze=False)
    for ax, panel in zip(axes[:, 0], panels):
        name, limit, runs = panel.split("|")
        limit = float(limit)
        for run in runs.split(","):
            folder, _, label = run.partition("=")
            eps, q = history(folder)
            keep = [k for k, e in enumerate(eps) if e <= limit + 1e-9]
            ax.plot([100 * eps[k] for k in keep], [q[k] / 1e3 for k in keep], lw=1.0,
                    label=label or folder.rstrip("/").split("/")[-1])
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("axial strain eps_a (%)")
        ax.set_ylabel("q (kPa)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    lines = textwrap.wrap(title, 110)
    fig.suptitle("\n".join(lines), fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.012 * (len(lines) + 1) * 4 / len(panels)))
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
