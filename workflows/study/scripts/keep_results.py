"""The study's kept results: the small files of each finished job, tracked in the repository.

    keep_results.py store   JOB_DIR KEEP_DIR [--pictures] OPTIONS...
                                                          copy what the report and a reader need
    keep_results.py restore JOB_DIR KEEP_DIR OPTIONS...   exit 0 and fill JOB_DIR from KEEP_DIR when
                                                          KEEP_DIR holds this job with these options;
                                                          exit 1 (JOB_DIR untouched) when it does not

JOB_DIR is a biaxial run's folder, its localization/ folder or an envelope's folder; OPTIONS are the
job's own options (the biaxial arguments of the study plan, without --out and --threads, which do not
change a result), stored as options.txt, so a kept job stands for a rerun only with the same physics.
The history and timing.csv are thinned (every row up to 1 % of axial strain, where the peak and the
cascade are; every fifth after; for the timing also the rows where a resumed run's clock restarts): frames, VTK and checkpoints stay out. With --pictures (the band cases' analyses) the
mosaic and bond-breakage pictures at C, D and E are kept too, 400 pixels wide in 256 colours, where
Pillow is installed (a picture of 24,000 discs is about 0.8 MB as written). Otherwise standard
library only (runs inside cluster jobs).
"""
import csv
import os
import shutil
import sys

# What each kind of job leaves that is small and read later (the report, a reader, a resume).
# (increments.csv, the equilibrium driver's holds, stays out: 170 kB at 24,000 discs, read by no report.)
KEPT = ("summary.json", "command.txt", "bands.json", "envelope.json")
THINNED = ("history.csv", "timing.csv")
DENSE_UNTIL = 0.01  # axial strain up to which every history row is kept
EVERY = 5           # then every EVERY-th row, and the last
PICTURES = [f"{s}_since_O_{k}.png" for s in "CDE" for k in ("mosaic", "bond_breakage")]
PICTURE_WIDTH = 400


def thin_rows(src, dst):
    """Every row up to DENSE_UNTIL of axial strain, every EVERY-th after, the last, and (timing.csv)
    both rows around a drop of the wall clock, where a resumed run's pieces meet."""
    with open(src, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        shutil.copyfile(src, dst)
        return
    head, body = rows[0], rows[1:]
    col = head.index("eps_a") if "eps_a" in head else None
    wall = head.index("wall_seconds") if "wall_seconds" in head else None
    keep, sparse = set(), 0
    for k, row in enumerate(body):
        dense = col is None or float(row[col]) <= DENSE_UNTIL
        if dense or sparse % EVERY == 0 or k == len(body) - 1:
            keep.add(k)
        if not dense:
            sparse += 1
        if wall is not None and k > 0 and float(row[wall]) < float(body[k - 1][wall]):
            keep.update((k - 1, k))
    tmp = dst + ".tmp"
    with open(tmp, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows([head] + [body[k] for k in sorted(keep)])
    os.replace(tmp, dst)


def keep_pictures(job, keep):
    try:
        from PIL import Image
    except ImportError:
        print("keep_results: Pillow is not installed; the pictures are not kept", file=sys.stderr)
        return
    for name in PICTURES:
        src = os.path.join(job, name)
        if not os.path.exists(src):
            continue
        with Image.open(src) as im:
            w = min(PICTURE_WIDTH, im.size[0])
            small = im.convert("RGB").resize((w, round(im.size[1] * w / im.size[0])), Image.LANCZOS)
            tmp = os.path.join(keep, name + ".tmp")
            small.quantize(colors=256).save(tmp, format="PNG", optimize=True)
            os.replace(tmp, os.path.join(keep, name))


def options_text(options):
    return "\n".join(options) + "\n"


def holds(keep, options):
    """KEEP_DIR holds a finished store of the job with these options."""
    try:
        with open(os.path.join(keep, "options.txt")) as f:
            return f.read() == options_text(options)
    except OSError:
        return False


def store(job, keep, options, pictures=False):
    os.makedirs(keep, exist_ok=True)
    # The marker goes first and comes back last: an interrupted store over an older one is not taken
    # for the older job.
    if os.path.exists(os.path.join(keep, "options.txt")):
        os.remove(os.path.join(keep, "options.txt"))
    if pictures:
        keep_pictures(job, keep)
    for name in KEPT:
        src = os.path.join(job, name)
        if os.path.exists(src):
            shutil.copyfile(src, os.path.join(keep, name + ".tmp"))
            os.replace(os.path.join(keep, name + ".tmp"), os.path.join(keep, name))
    for name in THINNED:
        if os.path.exists(os.path.join(job, name)):
            thin_rows(os.path.join(job, name), os.path.join(keep, name))
    # Written last: a folder without it is an interrupted store and is not restored from.
    with open(os.path.join(keep, "options.txt"), "w") as f:
        f.write(options_text(options))
    return 0


def restore(job, keep, options):
    if not holds(keep, options):
        if os.path.exists(os.path.join(keep, "options.txt")):
            print(f"keep_results: {keep} holds this job with other options; running it again", file=sys.stderr)
        return 1
    os.makedirs(job, exist_ok=True)
    for name in os.listdir(keep):
        if name != "options.txt" and os.path.isfile(os.path.join(keep, name)):
            shutil.copyfile(os.path.join(keep, name), os.path.join(job, name))
    print(f"keep_results: {job} restored from {keep} (not run again)")
    return 0


def main(argv):
    if len(argv) < 4 or argv[1] not in ("store", "restore"):
        print(__doc__, file=sys.stderr)
        return 2
    what, job, keep, options = argv[1], argv[2], argv[3], argv[4:]
    pictures = bool(options) and options[0] == "--pictures"
    if pictures:
        options = options[1:]
    return store(job, keep, options, pictures) if what == "store" else restore(job, keep, options)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
