#!/usr/bin/python3
"""Error against cost for runs compared with one reference: the picture of docs/speed-accuracy.md.

usage: speed_accuracy_figure.py TABLE.csv OUT.png "TITLE" "LIMITS" [NOISE-RUN]
TABLE.csv is what `convergence --against first --csv TABLE.csv REFERENCE DIR...` writes: the first
row is the reference, every other row a run with its changes against it. Three panels, each against
the run's shear steps (the cost that does not depend on the machine's load); green: the run
is within all three limits, red: outside one: |change of peak q|,
|change of residual q| (both in %), and the largest change of the broken share at 1 % and 5 % strain
(in points of the bonds). The dashed lines are the limits of the quasi-static check, LIMITS as
`convergence --tolerances` prints them ("peak 0.05 residual 0.1 broken_share 0.05"); NOISE-RUN, a
run of the table that differs from another only by a perturbation (e.g. a tolerance moved by 1 %),
is drawn as a grey band from 0 to its own changes: the path noise. Peak q on a log scale."""
import csv
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402



def limits_from(text):
    """The check's limits in % (peak, residual) and points (broken) from `convergence --tolerances`."""
    words = text.split()
    given = {words[k]: 100 * float(words[k + 1]) for k in range(0, len(words) - 1, 2)}
    return {"peak": given["peak"], "residual": given["residual"], "broken": given["broken_share"]}


def main():
    if len(sys.argv) not in (5, 6) or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help") else 2)
    table, out, title = sys.argv[1:4]
    limits = limits_from(sys.argv[4])
    noise = sys.argv[5] if len(sys.argv) == 6 else None
    with open(table) as f:
        rows = list(csv.DictReader(f))
    reference, runs = rows[0], rows[1:]
    panels = [
        ("peak", "|change of peak q| (%)", lambda r: 100 * abs(float(r["change_peak"]))),
        ("residual", "|change of residual q| (%)", lambda r: 100 * abs(float(r["change_residual"]))),
        ("broken", "largest change of broken share\nat 1 % and 5 % (points)",
         lambda r: 100 * max(abs(float(r["change_broken_1"])), abs(float(r["change_broken_5"])))),
    ]
    fig, axes = plt.subplots(1, 3, figsize=(15, 5))
    for ax, (key, label, value) in zip(axes, panels):
        for r in runs:
            if r["change_" + ("broken_1" if key == "broken" else key)] == "":
                continue
            steps = float(r["shear_steps"]) / 1e6
            ax.scatter(steps, value(r), color="tab:green" if r["passes"] == "1" else "tab:red", zorder=3)
            ax.annotate(os.path.basename(r["run"].rstrip("/")), (steps, value(r)), textcoords="offset points", xytext=(4, 4), fontsize=7)
        for r in runs:
            if noise and os.path.basename(r["run"].rstrip("/")) == noise:
                ax.axhspan(0, value(r), color="grey", alpha=0.2, label=f"path noise ({noise})")
        ax.scatter([], [], color="tab:green", label="within every limit")
        ax.scatter([], [], color="tab:red", label="outside a limit")
        ax.axvline(float(reference["shear_steps"]) / 1e6, color="grey", linestyle=":", label="reference's cost")
        ax.axhline(limits[key], color="black", linestyle="--", label="limit of the check")
        ax.set_xlabel("shear steps (millions)")
        ax.set_ylabel(label)
        if key == "peak":
            ax.set_yscale("log")
        else:
            ax.set_ylim(bottom=0)
        ax.set_xlim(left=0)
        ax.grid(alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=len(labels))
    fig.suptitle("\n".join(textwrap.wrap(title, 140)), fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
