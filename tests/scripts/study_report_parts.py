"""Parts of the study report on hand-made inputs (spec section 10's measures are the scorecard's,
tested in tests/measure/scorecard_test.cpp): when an
unfinished biaxial job counts as stopped rather than failed (_stopped), how the commits of
runs are named (commits_line, on this repository's history), when band types agree
(type_agreement), and the band map's notes on the two phase policies. Exit 1 on a mismatch."""
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../workflows/study/scripts"))
import study_report  # noqa: E402

bad = []
# Stopped: checkpoints in the run folder and a log that ends in progress lines; failed: no
# checkpoints (a refused start) or a log that names an error.
with tempfile.TemporaryDirectory() as d:
    run, log = os.path.join(d, "run"), os.path.join(d, "run.log")
    with open(log, "w") as f:
        f.write("[shear] eps_a   8.80 %  q   1143.2 kPa  eps_v  -0.59 %  broken  10556\n")
    no_checkpoints = study_report._stopped(run, log)
    os.makedirs(os.path.join(run, "checkpoints"))
    progress = study_report._stopped(run, log)
    with open(log, "a") as f:
        f.write("biaxial: invalid --confining 0 (allowed: > 0)\n")
    named_error = study_report._stopped(run, log)
bad += [f"_stopped: {what} gave {got}" for what, got, want in
        (("no checkpoints", no_checkpoints, False), ("checkpoints and progress", progress, True),
         ("an error in the log", named_error, False)) if got != want]
# Commits of runs, one entry per program: three runs of program aaaa started on 0b071ff, 4491f05 and
# 00234d3 (committed in the order 4491f05, 0b071ff, 00234d3, so 4491f05 is the oldest) and one run of
# program bbbb on c922b5d read "4491f05 (3 run(s); one program, sha256 aaaaaaaa, started on 3 trees
# from this one on), c922b5d (1 run(s))"; the first program alone reads without the counts.
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../..")
writer = study_report.Writer.__new__(study_report.Writer)
writer.plan = type("P", (), {"root": root})()
with tempfile.TemporaryDirectory() as d:
    runs = []
    for k, (commit, program) in enumerate((("0b071ff06f0c", "a" * 64), ("4491f0547299", "a" * 64),
                                           ("00234d381d62-dirty", "a" * 64), ("c922b5d", "b" * 64))):
        os.makedirs(os.path.join(d, str(k)))
        with open(os.path.join(d, str(k), "command.txt"), "w") as f:
            f.write(f"biaxial --seed 1\nversion: {commit}\nprogram: {program} biaxial\n")
        runs.append({"dir": os.path.join(d, str(k))})
    both = writer.commits_line(runs)
    first = writer.commits_line(runs[:3])
# Without those commits in git (a shallow clone) the oldest is the first in text order, 00234d3.
known = subprocess.run(["git", "-C", root, "cat-file", "-e", "4491f05^{commit}"], capture_output=True).returncode == 0
oldest = "4491f05" if known else "00234d3"
want_both = (f"{oldest} (3 run(s); one program, sha256 aaaaaaaa, started on 3 trees from this one on), "
             "c922b5d (1 run(s))")
want_first = f"{oldest} (one program, sha256 aaaaaaaa, started on 3 trees from this one on)"
bad += [f"commits_line: {got!r} instead of {want!r}" for got, want in ((both, want_both), (first, want_first))
        if got != want]
# Band types of a condition on other seeds: a condition with one known type says nothing (its
# other run has no band type), equal types agree, unequal ones differ; the order is the input's.
agree, differ = study_report.type_agreement({"a": [("seed 1", 2), ("seed 2", 2)], "b": [("seed 1", 3), ("seed 2", None)],
                                             "c": [("seed 1", 2), ("seed 2", 3)], "d": [("seed 1", 1)]})
want = ([("a", [("seed 1", 2), ("seed 2", 2)])], [("c", [("seed 1", 2), ("seed 2", 3)])])
bad += [f"type_agreement: {(agree, differ)} instead of {want}"] if (agree, differ) != want else []
# The map's policy notes. Paper policy: the point 7 K beyond the line is set beside the stable
# point as far inside (-5 K, not -1 K). Signed policy: two runs beyond the line with equal summaries
# are one response; unequal ones are flagged.
def run(rid, T, phase):
    return {"id": rid, "variant": phase, "T": T, "w": 5e6}
writer.plan.variant = lambda name: {"options": {"phase": name}}
writer.res = type("R", (), {"summary": {
    "far": {"hydrate_L": 0.0288, "peak_q": 2.508e6}, "in5": {"hydrate_L": 0.0206, "peak_q": 2.405e6},
    "in1": {"hydrate_L": 0.004, "peak_q": 2.0e6},
    "s1": {"bonds_initial": 0, "peak_q": 1.2117e6, "residual_q": 9e5, "steps": 10},
    "s2": {"bonds_initial": 0, "peak_q": 1.2117e6, "residual_q": 9e5, "steps": 10},
    "s3": {"bonds_initial": 0, "peak_q": 1.3e6, "residual_q": 9e5, "steps": 10}}})()
paper = [run("far", 286, "paper"), run("in5", 274, "paper"), run("in1", 278, "paper")]
mirror = writer.paper_mirror(paper, {"far": 7.0, "in5": -5.0, "in1": -1.0})
want_pair = ("286 K / 5 MPa (+7.0 K): L 0.0288, peak q 2508 kPa against 274 K / 5 MPa (-5.0 K): L 0.0206, "
             "peak q 2405 kPa.")
bad += [f"paper_mirror: {mirror!r} lacks {want_pair!r}"] if want_pair not in mirror else []
same = writer.signed_sameness([run("s1", 283, "signed"), run("s2", 286, "signed")], {"s1": 1.2, "s2": 4.2})
other = writer.signed_sameness([run("s1", 283, "signed"), run("s3", 286, "signed")], {"s1": 1.2, "s3": 4.2})
bad += [f"signed_sameness: {got!r} lacks {want!r}" for got, want in
        ((same, "have the same peak q (1211.7 kPa)"), (other, "differ")) if want not in got]
checks = 3 + 2 + 1 + 1 + 2
for b in bad:
    print("study_report_parts:", b)
print(f"study_report_parts: {checks - len(bad)} of {checks} checks passed")
sys.exit(1 if bad else 0)
