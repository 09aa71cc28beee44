"""The study's report: markdown with PNG figures and tables, from the files the workflow made.

Called by the Snakefile's report rule when every job succeeded, and by its error handler
(partial=True) when some failed: then every job whose output is missing is listed, a failed one
with its log, and the figures show what exists. Also writes failed.txt (one failed job a line:
rule, id, log) into the study's folder.
"""
import csv
import functools
import glob
import json
import math
import os
import re
import subprocess

MODES = ("tension", "compression", "shear_tension", "shear_compression")
MODE_LABELS = ("tension", "compression", "shear-tension", "shear-compression")
BAND_TYPES = {0: "no band", 1: "1: two bands reach the lower platen", 2: "2: a band reaches a platen",
              3: "3: a band reaches neither platen"}


def _load(path):
    with open(path) as f:
        return json.load(f)


# What the programs' error messages contain (they prefix them with their name); progress lines do not.
ERROR_WORDS = ("invalid", "rror", "failed", "cannot", "could not", "refused")


def _tail(path, n=3):
    """The lines of a log that say why it failed (the programs prefix them with their name), else its end."""
    try:
        with open(path, errors="replace") as f:
            lines = [ln.rstrip() for ln in f.read().replace("\r", "\n").split("\n") if ln.strip()]
    except OSError:
        return []
    why = [ln for ln in lines if any(w in ln for w in ERROR_WORDS)]
    return why[:n] if why else lines[-n:]


def _stopped(run_dir, log):
    """A biaxial job stopped or still running, not failed: its folder holds checkpoints (a finished
    run removes them) and its log ends without an error (the programs name theirs)."""
    if not os.path.isdir(os.path.join(run_dir, "checkpoints")):
        return False
    try:
        with open(log, errors="replace") as f:
            end = f.read()[-4000:]
    except OSError:
        return False
    return not any(w in end for w in ERROR_WORDS + ("exit code",))


def read_history(path):
    """eps_a, q, eps_v and bonds_intact columns of a history.csv (lists), {} when unreadable."""
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
        return {k: [float(r[k]) for r in rows] for k in ("eps_a", "q", "eps_v", "bonds_intact")}
    except (OSError, KeyError, ValueError):
        return {}


def decided_residual(summary, history_path):
    """A summary older than spec section 9's decided residual (no residual_q_std: its residual_q is
    the mean over the last 2 % of strain) with residual_q recomputed from its history: the mean q over
    the second half of the strain, as the library's result-folder reader does."""
    if not summary or "residual_q_std" in summary:
        return summary
    h = read_history(history_path)
    if h and h["eps_a"]:
        end = h["eps_a"][-1]
        q = [x for e, x in zip(h["eps_a"], h["q"]) if e + 1e-9 >= end / 2]
        if q:
            summary = dict(summary, residual_q=sum(q) / len(q))
    return summary


def _finite(values):
    return [v for v in values if v is not None and math.isfinite(v)]


def _seed_stats(values):
    """Mean and half the range of one value over the seeds (half range 0 with one seed)."""
    vals = _finite(values)
    if not vals:
        return math.nan, 0.0
    return sum(vals) / len(vals), (max(vals) - min(vals)) / 2


def _scatter(values, digits=1):
    """'mean (a, b, ...)' of the seeds' values, '-' when none."""
    vals = _finite(values)
    if not vals:
        return "-"
    return f"{_seed_stats(vals)[0]:.{digits}f}" + (f" ({', '.join(f'{v:.{digits}f}' for v in vals)})" if len(vals) > 1 else "")


def health(history, confining):
    """Why a run that exited normally cannot be trusted, or None. Seen at 500 discs and 2 MPa: the
    specimen escaped through a membrane late in the test and the program still exited 0."""
    try:
        with open(history) as f:
            rows = list(csv.DictReader(f))
    except OSError:
        return "no history.csv"
    for r in rows:
        try:
            eps, s3, q, ev = (float(r[k]) for k in ("eps_a", "sigma_3", "q", "eps_v"))
        except (KeyError, ValueError):
            return "unreadable history.csv row"
        if not all(math.isfinite(x) for x in (s3, q, ev)):
            return f"q or eps_v not finite from eps_a = {100 * eps:.2f} %"
        if abs(ev) > 0.5:
            return f"eps_v beyond 50 % from eps_a = {100 * eps:.2f} % (the specimen left its membranes)"
        if eps > 0.001 and s3 < 0.5 * confining:
            return f"measured sigma_3 below half the applied from eps_a = {100 * eps:.2f} %"
    return None


def _num(x, spec, scale=1.0):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return format(x * scale, spec)


class Results:
    """Status of every job and the data of those that succeeded."""

    def __init__(self, plan):
        self.plan = plan
        self.status = {}  # (rule, id) -> ok | failed | blocked | not run
        for rule, jid, ups in plan.jobs():
            if os.path.exists(plan.outputs(rule, jid)):
                s = "ok"
            elif os.path.exists(plan.log(rule, jid)):
                s = "stopped" if rule == "biaxial" and _stopped(plan.runs[jid]["dir"], plan.log(rule, jid)) else "failed"
            elif any(self.status.get(u) in ("failed", "blocked") for u in ups):
                s = "blocked"
            else:
                s = "not run"
            self.status[(rule, jid)] = s
        self.summary, self.bands, self.envelope = {}, {}, {}
        self.suspect = {}  # run id -> why its numbers cannot be trusted
        for rid in plan.runs:
            if self.status[("biaxial", rid)] == "ok":
                self.summary[rid] = decided_residual(_load(plan.summary(rid)),
                                                     os.path.join(plan.runs[rid]["dir"], "history.csv"))
                why = health(os.path.join(plan.runs[rid]["dir"], "history.csv"), plan.runs[rid]["s3"])
                if why:
                    self.suspect[rid] = why
            if self.status[("localization", rid)] == "ok":
                self.bands[rid] = _load(plan.bands(rid))
        for eid in plan.envelopes:
            if self.status[("envelope", eid)] == "ok":
                self.envelope[eid] = _load(plan.envelope(eid))

    def failed(self):
        return [(r, j) for (r, j), s in self.status.items() if s == "failed"]

    def missing(self):
        return [(r, j, s) for (r, j), s in self.status.items() if s in ("blocked", "not run", "stopped")]

    def main_band(self, rid, state):
        """The band of the criteria's average at a state, since O, that the most criteria found (the
        first on a tie; {} when none): the first band of the average may be one criterion's alone,
        e.g. a breakage zone along a platen at 1 degree (280 K / 10 MPa, D)."""
        avg = self.bands.get(rid, {}).get("results", {}).get(state, {}).get("since_O", {}).get("average", {})
        bands = [avg[k] for k in sorted((k for k in avg if re.fullmatch(r"band_\d+", k)), key=lambda k: int(k[5:]))]
        return max(bands, key=lambda x: x.get("criteria", 0), default={})

    def band(self, rid, state):
        """(eps_a, band type, band count, thickness D50, inclination deg) at a state, since O."""
        b = self.bands.get(rid, {}).get("results", {}).get(state)
        if not b:
            return None
        avg = b.get("since_O", {}).get("average", {})
        b1 = self.main_band(rid, state)
        return (b.get("eps_a"), avg.get("type"), avg.get("band_count", 0), b1.get("thickness_d50"),
                b1.get("inclination_deg"))

    def band_type(self, rid):
        """Band type at the plan's band state, or at the latest state analysed when it was not reached."""
        res = self.bands.get(rid, {}).get("results", {})
        for s in [self.plan.band_state] + [s for s in "EDCBA" if s != self.plan.band_state]:
            if s in res:
                b = self.band(rid, s)
                return b[1], s
        return None, None


def equilibrium_curve(plan, pressures):
    """T_eq(sigma_w) from the project's own mh_properties (docs/hydrate.md, Eq. 12); None without it."""
    import study_plan  # already loaded by the Snakefile or by __main__ below
    try:
        return [study_plan.equilibrium_temperature(plan.bin, p) for p in pressures]
    except (RuntimeError, ValueError, KeyError):
        return None


def margin(plan, T, w):
    return _margin(plan.bin, T, w)


@functools.lru_cache(maxsize=None)
def _margin(bin_dir, T, w):
    """T - T_eq from mh_properties, asked once per (T, sigma_w): every variant's map repeats the points."""
    prog = os.path.join(bin_dir, "mh_properties")
    try:
        r = subprocess.run([prog, "--temperature", f"{T:.10g}", "--water-pressure", f"{w:.10g}", "--json"],
                           capture_output=True, text=True, check=True)
        return json.loads(r.stdout)["margin_beyond_equilibrium_K"]
    except (OSError, subprocess.CalledProcessError, ValueError, KeyError):
        return None


def breakage_rate(h):
    """(eps_a midpoints, -d bonds_intact / d eps_a as a share of the initial bonds per unit strain)
    between consecutive rows of a history; rows of equal strain are skipped."""
    b0 = h["bonds_intact"][0] if h and h["bonds_intact"] else 0
    mids, rates = [], []
    if not b0:
        return mids, rates
    e, b = h["eps_a"], h["bonds_intact"]
    for k in range(1, len(e)):
        if e[k] > e[k - 1]:
            mids.append(0.5 * (e[k] + e[k - 1]))
            rates.append((b[k - 1] - b[k]) / b0 / (e[k] - e[k - 1]))
    return mids, rates


def type_agreement(groups):
    """Band types of one condition on other specimens or sizes. `groups` maps a condition to its
    [(what, type)], type None where no band type was found; a condition with fewer than two types
    says nothing. Returns (agree, differ), each [(condition, [(what, type)])] in `groups`' order."""
    agree, differ = [], []
    for cond, pairs in groups.items():
        known = [(w, t) for w, t in pairs if t is not None]
        if len(known) > 1:
            (agree if len({t for _, t in known}) == 1 else differ).append((cond, known))
    return agree, differ


def _label(run):
    return f"{run['T']:g} K, {run['w'] / 1e6:g} MPa, {run['s3'] / 1e3:g} kPa"


class Writer:
    def __init__(self, plan, res, partial):
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        self.plt = plt
        self.plan, self.res, self.partial = plan, res, partial
        self.figdir = plan.figures_dir()
        self.reldir = os.path.relpath(self.figdir, os.path.dirname(plan.report))
        for old in glob.glob(os.path.join(self.figdir, "*.png")):
            os.remove(old)
        self.md = []
        self.multi = len(plan.variants) > 1

    def p(self, *lines):
        self.md.extend(lines)

    def fig(self, fig, name, alt):
        os.makedirs(self.figdir, exist_ok=True)
        fig.savefig(os.path.join(self.figdir, name), dpi=110, bbox_inches="tight")
        self.plt.close(fig)
        self.p(f"![{alt}]({self.reldir}/{name})", "")

    def rel(self, path):
        r = os.path.relpath(path, self.plan.root)
        return path if r.startswith("..") else r

    def vlabel(self, v):
        return f" ({v})" if self.multi else ""

    @staticmethod
    def unseeded(variant):
        """A variant's name without its seed: the runs of one setting on different specimens."""
        return re.sub(r"-seed\d+-", "-", variant)

    def envelopes_over_seeds(self):
        """The fitted envelopes by (setting, T, sigma_w): one per seed run at that condition."""
        groups = {}
        for e in self.plan.envelopes.values():
            if e["id"] in self.res.envelope:
                groups.setdefault((self.unseeded(e["variant"]), e["T"], e["w"]), []).append(e)
        return groups

    @functools.lru_cache(maxsize=None)
    def stamp_of(self, run_dir):
        """The text after `version:` and `program:` (their first lines) in a run's command.txt, None
        without the file; read once per report, as the header and every table's line ask for it."""
        stamp = {}
        try:
            with open(os.path.join(run_dir, "command.txt")) as f:
                for ln in f:
                    key, _, rest = ln.partition(":")
                    if key in ("version", "program") and key not in stamp:
                        stamp[key] = rest.strip()
        except OSError:
            return None
        return stamp

    def _stamp_word(self, run_dir, key):
        """The first word of a stamp line ('?' when empty), '' without the line."""
        text = (self.stamp_of(run_dir) or {}).get(key)
        return "" if text is None else (text.split() or ["?"])[0]

    def commit_of(self, run_dir):
        """The commit (7 characters) of a run's `version:` line, '' without one."""
        return self._stamp_word(run_dir, "version")[:7]

    def program_of(self, run_dir):
        """The sha256 (8 characters) of a run's `program:` line, '' without one."""
        return self._stamp_word(run_dir, "program")[:8]

    @functools.lru_cache(maxsize=None)
    def oldest_commit(self, commits):
        """The oldest of commits by git's commit date; the first in text order without git."""
        try:
            r = subprocess.run(["git", "-C", self.plan.root, "log", "--no-walk=sorted", "--format=%h",
                                "--abbrev=7", *commits], capture_output=True, text=True, check=True)
            dated = [c[:7] for c in r.stdout.split()]
            if dated:
                return dated[-1]
        except (OSError, subprocess.CalledProcessError):
            pass
        return sorted(commits)[0]

    def commits_line(self, runs):
        """The commits of runs, one entry per program: a run's `version:` is the tree it started on,
        which moves with commits that leave the program alone, so runs of one program (same sha256)
        name the oldest of their trees, the program's sha256 and how many trees they started on."""
        by_program = {}
        for r in runs:
            c = self.commit_of(r["dir"])
            if c:
                key = self.program_of(r["dir"]) or c
                by_program.setdefault(key, []).append(c)
        entries = []
        for prog, cs in by_program.items():
            trees = sorted(set(cs))
            first = trees[0] if len(trees) == 1 else self.oldest_commit(tuple(trees))
            parts = [f"{len(cs)} run(s)"] if len(by_program) > 1 else []
            if len(trees) > 1:
                parts.append(f"one program, sha256 {prog}, started on {len(trees)} trees from this one on")
            entries.append(f"{first} ({'; '.join(parts)})" if parts else first)
        return ", ".join(entries) or "-"

    @functools.lru_cache(maxsize=None)
    def config_file(self):
        """The config the study was last started with (invocations.txt), relative to the repository."""
        try:
            with open(os.path.join(self.plan.out, "invocations.txt")) as f:
                starts = [ln for ln in f if " start: " in ln and "--configfile" in ln]
        except OSError:
            return ""
        if not starts:
            return ""
        words = starts[-1].split()
        return self.rel(words[words.index("--configfile") + 1])

    def made_by(self, rids):
        """One line under a table: size, seeds, loading and commit of its runs, and the command."""
        plan = self.plan
        rids = list(dict.fromkeys(r for r in rids if r in plan.runs))
        if not rids:
            return
        runs = [plan.runs[r] for r in rids]
        sizes = ", ".join(f"{n:,}" for n in sorted({r["particles"] for r in runs}))
        seeds = ", ".join(str(n) for n in sorted({r["seed"] for r in runs}))
        loadings = {}
        for r in runs:
            v = plan.variant(r["variant"])
            loadings[v["loading"]] = " ".join(f"--{k} {x}" for k, x in v["loading_options"].items())
        loading = "; ".join(f"`{n}` ({o})" for n, o in loadings.items())
        made = self.commits_line(runs)
        cfg = self.config_file()
        cmd = f"; command: `bash scripts/study.sh {cfg}`" if cfg else ""
        self.p(f"*{len(rids)} run(s): {sizes} discs, seed(s) {seeds}; loading {loading}; commit {made}{cmd}.*", "")

    # Sections.
    def header(self):
        plan = self.plan
        if plan.report_head:
            with open(plan.report_head) as f:
                self.p(f.read().rstrip(), "")
        self.p(f"## Results: {plan.name}", "")
        n_ok = sum(1 for s in self.res.status.values() if s == "ok")
        self.p(f"Generated by the study workflow (`workflows/study/Snakefile`) from `{self.rel(plan.out)}/`: "
               f"{len(plan.runs)} biaxial runs, {len(plan.envelopes)} envelopes; {n_ok} of "
               f"{len(self.res.status)} jobs have their results.", "")
        if self.partial:
            self.p(f"**Incomplete.** {len(self.res.failed())} job(s) failed and {len(self.res.missing())} did not run; "
                   "this report shows the results that exist. "
                   "Rerunning the same command redoes only the missing jobs.", "")
        variants = ", ".join(f"`{v['name']}` ({' '.join(f'--{k} {x}' for k, x in v['options'].items())})"
                             for v in plan.variants)
        self.p(f"Runs: {variants}; OpenMP threads per run: {plan.threads}.", "")
        walls = {}
        for rid, sm in self.res.summary.items():
            if sm.get("wall_seconds"):
                walls.setdefault(plan.runs[rid]["particles"], []).append(sm["wall_seconds"])
        if walls:
            def each(w):
                lo, hi = round(min(w) / 60), round(max(w) / 60)
                return f"{lo}-{hi} min each" if lo != hi else f"{lo} min" + (" each" if len(w) > 1 else "")

            per = "; ".join(f"{n:,} discs: {len(w)} run(s), {sum(w) / 3600:.1f} h in all, {each(w)}"
                            for n, w in sorted(walls.items()))
            self.p(f"Time the finished runs took (wall clock of each run, its `summary.json`, with the threads "
                   f"its `command.txt` gives; runs side by side share the cores): {per}.", "")
        inv = os.path.join(plan.out, "invocations.txt")
        if os.path.exists(inv):
            with open(inv) as f:
                lines = f.read().rstrip().split("\n")
            self.p("Invocations (the exact commands and versions, newest last; `invocations.txt`):", "", "```",
                   *lines[-6:], "```", "")
        versions = {}
        for rid in plan.runs:
            stamp = self.stamp_of(plan.runs[rid]["dir"])
            if stamp is not None:
                key = " / ".join(f"{k}: {stamp[k]}" for k in ("version", "program") if k in stamp)
                versions[key] = versions.get(key, 0) + 1
        if versions:
            self.p("Programs that made the runs (each run's `command.txt` has its exact command):", "")
            for k, n in versions.items():
                self.p(f"- {n} run(s): {k}")
            self.p("")

    def failures(self):
        failed = self.res.failed()
        if not failed and not self.res.missing():
            return
        self.p("### Failed jobs", "")
        if failed:
            self.p("| job | log | last lines of the log |", "|---|---|---|")
            for rule, jid in failed:
                tail = " <br> ".join(ln.replace("|", "\\|") for ln in _tail(self.plan.log(rule, jid), 3))
                why = self.plan.runs.get(jid, {}).get("why", "") if rule == "biaxial" else ""
                self.p(f"| {rule} `{jid}`{' (' + why + ')' if why else ''} | `{self.rel(self.plan.log(rule, jid))}` "
                       f"| {tail} |")
            self.p("")
        missing = self.res.missing()
        if missing:
            why = {"blocked": "needs a failed job", "stopped": "stopped or running, checkpointed: rerun resumes it"}
            shown = ", ".join(f"{r} `{j}` ({why.get(s, s)})" for r, j, s in missing[:12])
            more = f", and {len(missing) - 12} more" if len(missing) > 12 else ""
            self.p(f"Not run ({len(missing)}): {shown}{more}.", "")

    def checks(self):
        if not self.res.suspect:
            return
        self.p("### Runs that finished but cannot be trusted", "",
               "These runs exited normally, but their history fails a check of the report (finite q and eps_v, "
               "eps_v within 50 %, measured sigma_3 at least half the applied). Their numbers are in the tables, "
               "marked *suspect*; an envelope that uses one is marked too.", "",
               "| run | why |", "|---|---|")
        for rid, why in self.res.suspect.items():
            self.p(f"| `{rid}` | {why} |")
        self.p("")

    def envelopes(self):
        plan, res = self.plan, self.res
        self.p("### Strength envelopes: c and phi against T and against sigma_w", "")
        if not plan.envelopes:
            self.p("No envelope in this study.", "")
            return
        self.made_by([r for e in plan.envelopes.values() for r in e["runs"] if r in res.summary])
        fig, ax = self.plt.subplots(2, 2, figsize=(10, 7.5))
        drawn = [False, False]
        # One line per setting (the variant without its seed): each point the mean over the seeds run
        # at that condition, its bar half their range.
        settings = {}
        for (setting, T, w), seeds in self.envelopes_over_seeds().items():
            settings.setdefault(setting, {})[(T, w)] = seeds
        for setting, by_condition in settings.items():
            for row, (key, xs) in enumerate((("w", "T"), ("T", "w"))):
                groups = {}
                for (T, w), seeds in by_condition.items():
                    groups.setdefault({"T": T, "w": w}[key], []).append(({"T": T, "w": w}, seeds))
                for fixed, g in sorted(groups.items()):
                    if len(g) < 2:
                        continue
                    g.sort(key=lambda cs: cs[0][xs])
                    x = [c[xs] / (1e6 if xs == "w" else 1) for c, _ in g]
                    fixed_txt = f"sigma_w = {fixed / 1e6:g} MPa" if key == "w" else f"T = {fixed:g} K"
                    for kind, style in (("peak", "-o"), ("residual", "--s")):
                        lab = f"{kind}, {fixed_txt}{self.vlabel(setting)}"
                        for col, (name, scale) in enumerate(((f"cohesion_{kind}", 1e-3), (f"phi_{kind}_deg", 1.0))):
                            stats = [_seed_stats([res.envelope[e["id"]][name] * scale for e in seeds]) for _, seeds in g]
                            ax[row][col].errorbar(x, [m for m, _ in stats], yerr=[h for _, h in stats], fmt=style,
                                                  capsize=3, label=lab)
                    drawn[row] = True
        for row, (xl, need) in enumerate((("T (K)", "two temperatures at one sigma_w"),
                                          ("sigma_w (MPa)", "two water pressures at one T"))):
            for col, yl in enumerate(("c (kPa)", "phi (deg)")):
                a = ax[row][col]
                a.set_xlabel(xl)
                a.set_ylabel(yl)
                a.grid(alpha=0.3)
                if drawn[row]:
                    a.legend(fontsize=7)
                else:
                    a.text(0.5, 0.5, f"needs {need}", ha="center", va="center", transform=a.transAxes)
        fig.suptitle("Mohr-Coulomb fits of peak and residual q (envelope.json of each condition; points: the mean "
                     "over the seeds, bars: half their range)", fontsize=10)
        fig.tight_layout()
        self.fig(fig, "envelopes.png", "c and phi against T and sigma_w")
        self.p("| condition | sigma_3 (kPa) | peak c (kPa) | peak phi (deg) | R2 | residual c (kPa) | "
               "residual phi (deg) | R2 |", "|---|---|---|---|---|---|---|---|")
        for eid, e in plan.envelopes.items():
            j = res.envelope.get(eid)
            s3 = ", ".join(f"{s / 1e3:g}" for s in e["confining"])
            cond = f"{e['T']:g} K, {e['w'] / 1e6:g} MPa{self.vlabel(e['variant'])}"
            if j is None:
                self.p(f"| {cond} | {s3} | {res.status[('envelope', eid)]} | | | | | |")
                continue
            if any(r in res.suspect for r in e["runs"]):
                cond += " (*suspect* run)"
            self.p(f"| {cond} | {s3} | {_num(j['cohesion_peak'], '.1f', 1e-3)} | {_num(j['phi_peak_deg'], '.1f')} "
                   f"| {_num(j['r2_peak'], '.3f')} | {_num(j['cohesion_residual'], '.1f', 1e-3)} | "
                   f"{_num(j['phi_residual_deg'], '.1f')} | {_num(j['r2_residual'], '.3f')} |")
        self.p("", "Two pressures give an exact line (R2 = 1); the peak is the largest q of the run, the residual "
               "the mean q over the second half of its axial strain (spec section 9).", "")

    def seed_scatter(self):
        """The same condition and setting on several specimens: how far the seeds differ."""
        plan, res = self.plan, self.res
        env_groups = {k: g for k, g in self.envelopes_over_seeds().items() if len(g) > 1}
        runs = {}
        for rid, r in plan.runs.items():
            if rid in res.summary:
                runs.setdefault((self.unseeded(r["variant"]), r["T"], r["w"], r["s3"]), []).append(r)
        run_groups = {k: g for k, g in runs.items() if len(g) > 1}
        if not env_groups and not run_groups:
            return
        self.p("### Seed-to-seed scatter", "",
               "The same condition and setting on different specimens (seeds): the mean, then each seed's value. "
               "A difference between conditions smaller than this scatter is not a result.", "")
        self.made_by([r for g in env_groups.values() for e in g for r in e["runs"]] +
                     [r["id"] for g in run_groups.values() for r in g])
        if env_groups:
            self.p("| condition | seeds | peak c (kPa) | peak phi (deg) | residual c (kPa) | residual phi (deg) |",
                   "|---|---|---|---|---|---|")
            for (v, T, w), g in sorted(env_groups.items(), key=lambda kv: kv[0][1:]):
                seeds = ", ".join(str(plan.runs[e["runs"][0]]["seed"]) for e in g)
                cells = [_scatter([res.envelope[e["id"]][k] * sc for e in g])
                         for k, sc in (("cohesion_peak", 1e-3), ("phi_peak_deg", 1), ("cohesion_residual", 1e-3),
                                       ("phi_residual_deg", 1))]
                self.p(f"| {T:g} K, {w / 1e6:g} MPa{self.vlabel(v)} | {seeds} | " + " | ".join(cells) + " |")
            self.p("")
        if run_groups:
            self.p("| run (T, sigma_w, sigma_3) | seeds | peak q (kPa) | eps_a at peak (%) | residual q (kPa) | "
                   "broken at the end (%) | band type |", "|---|---|---|---|---|---|---|")
            for (v, T, w, s3), g in sorted(run_groups.items(), key=lambda kv: kv[0][1:]):
                sm = [res.summary[r["id"]] for r in g]
                broken = [100 * sum(x[f"broken_{k}"] for k in MODES) / x["bonds_initial"] if x["bonds_initial"] else None
                          for x in sm]
                types = ", ".join(str(res.band_type(r["id"])[0]) for r in g)
                self.p(f"| {_label(g[0])}{self.vlabel(v)} | {', '.join(str(r['seed']) for r in g)} | "
                       f"{_scatter([x['peak_q'] / 1e3 for x in sm], 0)} | {_scatter([100 * x['eps_a_at_peak'] for x in sm], 2)} | "
                       f"{_scatter([x['residual_q'] / 1e3 for x in sm], 0)} | {_scatter(broken)} | {types} |")
            self.p("")

    def band_cases(self):
        """The runs of the `bands` part: curves, band geometry at C, D, E, and their pictures."""
        plan, res = self.plan, self.res
        rids = [rid for rid, r in plan.runs.items() if "band" in r["roles"] and rid in res.summary]
        if not rids:
            return
        rids.sort(key=lambda r: (plan.runs[r]["T"], plan.runs[r]["w"]))
        sizes = sorted({plan.runs[r]["particles"] for r in rids})
        self.p(f"### The band cases ({', '.join(f'{n:,}' for n in sizes)} discs)", "")
        self.made_by(rids)
        fig, ax = self.plt.subplots(1, 4, figsize=(18, 4.2))
        for r in rids:
            h = read_history(os.path.join(plan.runs[r]["dir"], "history.csv"))
            if not h:
                continue
            lab = _label(plan.runs[r])
            b0 = h["bonds_intact"][0] or 1
            ax[0].plot([100 * e for e in h["eps_a"]], [q / 1e3 for q in h["q"]], label=lab)
            ax[1].plot([100 * e for e in h["eps_a"]], [100 * v for v in h["eps_v"]], label=lab)
            ax[2].plot([100 * e for e in h["eps_a"]], [100 * (1 - b / b0) for b in h["bonds_intact"]], label=lab)
            mids, rates = breakage_rate(h)
            line = ax[3].plot([100 * e for e in mids], rates, label=lab)[0]
            peak = res.summary[r]["eps_a_at_peak"]
            ax[3].axvline(100 * peak, color=line.get_color(), ls=":", lw=1)
        for a, yl in zip(ax, ("q (kPa)", "eps_v (%, dilation negative)", "bonds broken since O (%)",
                              "dN/d eps_a (% of the bonds per % of strain)")):
            a.set_xlabel("axial strain (%)")
            a.set_ylabel(yl)
            a.grid(alpha=0.3)
        ax[3].set_xscale("log")
        ax[3].set_xlim(left=0.01)
        ax[3].set_title("breakage rate (dotted: the peak q)", fontsize=9)
        ax[0].legend(fontsize=8)
        fig.tight_layout()
        self.fig(fig, "band_cases_curves.png", "q, eps_v, broken bonds and breakage rate against axial strain, the band cases")
        self.p("| run | peak q (kPa) at (%) | residual q (kPa) | " +
               " | ".join(f"{S}: thickness D50, inclination deg" for S in plan.band_states) + " |",
               "|---|---|---|" + "---|" * len(plan.band_states))
        for r in rids:
            sm = res.summary[r]
            cells = []
            for S in plan.band_states:
                b = res.band(r, S)
                cells.append("not reached" if b is None else "no band" if not b[2] else
                             f"{_num(b[3], '.1f')}, {_num(b[4], '.1f')} (type {b[1]})")
            self.p(f"| {_label(plan.runs[r])} | {sm['peak_q'] / 1e3:.0f} at {100 * sm['eps_a_at_peak']:.2f} | "
                   f"{sm['residual_q'] / 1e3:.0f} | " + " | ".join(cells) + " |")
        self.p("")
        # Pictures at C, D and E side by side: one row per case, mosaic then bond breakage.
        for kind, what in (("mosaic", "deformation (initial blocks)"), ("bond_breakage", "bond breakage")):
            files = [[os.path.join(plan.runs[r]["dir"], "localization", f"{S}_since_O_{kind}.png")
                      for S in plan.band_states] for r in rids]
            if not any(os.path.exists(f) for row in files for f in row):
                continue
            fig, ax = self.plt.subplots(len(rids), len(plan.band_states), figsize=(3.6 * len(plan.band_states),
                                                                                   3.8 * len(rids)), squeeze=False)
            for i, (r, row) in enumerate(zip(rids, files)):
                for j, (S, f) in enumerate(zip(plan.band_states, row)):
                    a = ax[i][j]
                    a.axis("off")
                    if os.path.exists(f):
                        a.imshow(self.plt.imread(f))
                    else:
                        a.text(0.5, 0.5, "not analysed", ha="center", va="center", transform=a.transAxes)
                    a.set_title(f"{_label(plan.runs[r])}, {S}", fontsize=8)
            fig.suptitle(f"The band cases at {', '.join(plan.band_states)}: {what}", fontsize=10)
            fig.tight_layout()
            self.fig(fig, f"band_cases_{kind}.png", f"the band cases at C, D and E, {what}")

    def against_section_10(self):
        """Spec section 10, point by point: the scorecard of `calibration score` (one implementation,
        measure/scorecard.hpp) over the finished runs of each policy, with the seed scatter."""
        plan, res = self.plan, self.res
        by_policy = {}
        for r in sorted(res.summary):
            by_policy.setdefault(plan.variant(plan.runs[r]["variant"])["policy"], []).append(r)
        if not by_policy:
            return
        self.p("### Against spec section 10", "",
               "Each finding of the source (spec section 10) as the study measures it: the scorecard of "
               "`calibration score` over the finished runs of each policy (envelopes: a Mohr-Coulomb fit per "
               "condition and specimen, then the seed means and half ranges; single tests: the bonded runs at "
               "1 MPa). A threshold is ours and stated in its row; a verdict counts the cases that meet it.", "")
        prog = os.path.join(plan.bin, "calibration")
        for policy, rids in by_policy.items():
            self.made_by(rids)
            if len(by_policy) > 1:
                self.p(f"Policy `{policy}` ({len(rids)} runs):", "")
            try:
                out = subprocess.run([prog, "score"] + [plan.runs[r]["dir"] for r in rids], capture_output=True,
                                     text=True, check=True).stdout
            except (OSError, subprocess.CalledProcessError) as e:
                self.p(f"The scorecard could not be made ({prog}: {getattr(e, 'stderr', '') or e}).", "")
                continue
            self.p(out.rstrip("\n"), "")

    def failure_modes(self):
        plan, res = self.plan, self.res
        self.p("### Bond failure modes per condition", "")
        rids = [r for r in plan.runs if r in res.summary]
        if not rids:
            self.p("No finished run.", "")
            return
        self.made_by(rids)
        rids.sort(key=lambda r: (plan.runs[r]["variant"], plan.runs[r]["T"], plan.runs[r]["w"], plan.runs[r]["s3"]))
        fig, a = self.plt.subplots(figsize=(8, 0.9 + 0.32 * len(rids)))
        left = [0.0] * len(rids)
        labels = [_label(plan.runs[r]) + self.vlabel(plan.runs[r]["variant"]) for r in rids]
        for m, ml in zip(MODES, MODE_LABELS):
            frac = []
            for r in rids:
                s = res.summary[r]
                total = sum(s[f"broken_{k}"] for k in MODES)
                frac.append(100 * s[f"broken_{m}"] / total if total else 0)
            a.barh(range(len(rids)), frac, left=left, label=ml)
            left = [x + y for x, y in zip(left, frac)]
        # An empty bar means no bond broke: say whether any had formed.
        ticks = [lab + (" - no bond formed" if res.summary[r]["bonds_initial"] == 0 else
                        " - none broken" if not sum(res.summary[r][f"broken_{k}"] for k in MODES) else "")
                 for r, lab in zip(rids, labels)]
        a.set_yticks(range(len(rids)), ticks, fontsize=8)
        a.invert_yaxis()
        a.set_xlabel("share of the broken bonds (%)")
        a.set_xlim(0, 100)
        a.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5))
        a.set_title("Failure-mode mix at the end of each run")
        self.fig(fig, "failure_modes.png", "failure-mode mix per run")
        self.p("| run (T, sigma_w, sigma_3) | bonds | broken | " + " | ".join(f"{m} %" for m in MODE_LABELS) + " |",
               "|---|---|---|" + "---|" * len(MODES))
        for r, lab in zip(rids, labels):
            s = res.summary[r]
            total = sum(s[f"broken_{k}"] for k in MODES)
            shares = " | ".join(_num(100 * s[f"broken_{m}"] / total if total else None, ".1f") for m in MODES)
            self.p(f"| {lab} | {s['bonds_initial']} | {total} | {shares} |")
        self.p("")

    def band_strain(self):
        plan, res = self.plan, self.res
        self.p(f"### Shear band thickness and inclination against strain (states {', '.join(plan.band_states)})", "")
        s3_map = plan.first_part("map").get("confining")
        rids = [r for r in plan.runs if r in res.bands and (s3_map is None or plan.runs[r]["s3"] == float(s3_map))]
        if not rids:
            self.p("No analysed run.", "")
            return
        self.made_by(rids)
        if s3_map is not None:
            self.p(f"Runs at sigma_3' = {float(s3_map) / 1e3:g} kPa; the band is the band of the four criteria's average "
                   "(`localization`, deformation since O, docs/analysis.md) that the most criteria found, the first "
                   "one on a tie.", "")
        fig, ax = self.plt.subplots(1, 2, figsize=(11, 4.2))
        rows = []
        for r in sorted(rids, key=lambda r: (plan.runs[r]["T"], plan.runs[r]["w"])):
            pts = [(s,) + self.res.band(r, s) for s in plan.band_states if self.res.band(r, s)]
            rows.append((r, {p[0]: p for p in pts}))
            pts = [p for p in pts if p[3]]
            if not pts:
                continue
            lab = _label(plan.runs[r]) + self.vlabel(plan.runs[r]["variant"])
            ax[0].plot([100 * p[1] for p in pts], [p[4] for p in pts], "-o", label=lab)
            ax[1].plot([100 * p[1] for p in pts], [p[5] for p in pts], "-o", label=lab)
        for a, yl in zip(ax, ("thickness (D50)", "inclination to the horizontal (deg)")):
            a.set_xlim(0, 100 * float(plan.config.get("max_strain", 0.15)))
            a.set_xlabel("axial strain (%)")
            a.set_ylabel(yl)
            a.grid(alpha=0.3)
        if ax[0].lines:
            ax[1].legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5))
        fig.tight_layout()
        self.fig(fig, "band_strain.png", "band thickness and inclination against axial strain")
        self.p("| run | " + " | ".join(f"{s}: eps_a %, thickness D50, inclination deg" for s in plan.band_states) + " |",
               "|---|" + "---|" * len(plan.band_states))
        for r, by_state in rows:
            cells = []
            for s in plan.band_states:
                p = by_state.get(s)
                if p is None:
                    cells.append("not reached")
                elif not p[3]:
                    cells.append(f"{100 * p[1]:.1f}: no band")
                else:
                    cells.append(f"{100 * p[1]:.1f}: {p[4]:.2f}, {p[5]:.1f}")
            self.p(f"| {_label(plan.runs[r])}{self.vlabel(plan.runs[r]['variant'])} | " + " | ".join(cells) + " |")
        self.p("")

    def band_map(self):
        plan, res = self.plan, self.res
        mp = plan.first_part("map")
        self.p("### Band-type map in the (T, sigma_w) plane", "")
        runs = [r for r in plan.runs.values() if "map" in r["roles"]]
        self.made_by([r["id"] for r in runs if r["id"] in res.summary])
        if not runs:
            self.p("No map in this study.", "")
            return
        s3 = float(mp.get("confining", runs[0]["s3"]))
        self.p(f"Band type (docs/analysis.md section 6) at state {plan.band_state} (the latest analysed state where "
               f"a run stopped before it), sigma_3' = {s3 / 1e3:g} kPa, against the hydrate equilibrium line "
               "T_eq(sigma_w) of Eq. 12 (`mh_properties`); right of the line the hydrate is beyond equilibrium.", "")
        ws = [r["w"] for r in runs]
        lo, hi = max(0.0, 0.8 * min(ws)), 1.15 * max(ws)
        pressures = [lo + (hi - lo) * k / 120 for k in range(121)]
        curve = equilibrium_curve(plan, pressures)
        # A panel per variant that has map points (a band-case or envelope-only variant would be empty).
        names = [v["name"] for v in plan.variants if any(r["variant"] == v["name"] for r in runs)]
        fig, axes = self.plt.subplots(1, len(names), figsize=(8.4 * len(names), 4.8), squeeze=False)
        markers = {0: ("o", "white"), 1: ("s", "tab:red"), 2: ("D", "tab:blue"), 3: ("^", "tab:green")}
        for a, vname in zip(axes[0], names):
            xs = [r["T"] for r in runs]
            x0, x1 = min(xs) - 2, max(xs) + 2
            if curve:
                a.plot(curve, [p / 1e6 for p in pressures], "k-", lw=1.5, label="equilibrium T_eq(sigma_w)")
                a.fill_betweenx([p / 1e6 for p in pressures], curve, max(x1, max(curve)), color="tab:red", alpha=0.08,
                                label="beyond equilibrium")
            seen = set()
            for r in runs:
                if r["variant"] != vname:
                    continue
                t, _ = res.band_type(r["id"])
                x, y = r["T"], r["w"] / 1e6
                if t is None:
                    failed = res.status[("biaxial", r["id"])] == "failed" or \
                        res.status[("localization", r["id"])] == "failed"
                    lab = "failed" if failed else "not run"
                    a.plot(x, y, "x" if failed else ".", color="tab:red" if failed else "grey", ms=10,
                           label=None if lab in seen else lab)
                    seen.add(lab)
                    continue
                m, col = markers.get(t, ("*", "k"))
                lab = BAND_TYPES.get(t, f"type {t}")
                a.plot(x, y, m, mfc=col, mec="k", ms=9, label=None if lab in seen else lab)
                seen.add(lab)
            a.set_xlabel("T (K)")
            a.set_ylabel("sigma_w (MPa)")
            a.grid(alpha=0.3)
            a.set_title(f"sigma_3' = {s3 / 1e3:g} kPa{self.vlabel(vname)}", fontsize=10)
            a.set_xlim(x0, x1)
            a.set_ylim(lo / 1e6, hi / 1e6)
            # Outside the axes: inside, it covered the points near the equilibrium line.
            a.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
        fig.tight_layout()
        self.fig(fig, "band_map.png", "band type in the (T, sigma_w) plane with the equilibrium line")
        if not curve:
            self.p("(The equilibrium line is missing: `mh_properties` was not found next to the other programs.)", "")
        policy_col = self.multi
        self.p("| T (K) | sigma_w (MPa) | T - T_eq (K) |" + (" variant |" if policy_col else "")
               + " phase distance L | bonds | band type | at state | bands | peak q (kPa) | run |",
               "|---|---|---|" + ("---|" if policy_col else "") + "---|---|---|---|---|---|---|")
        margins = {}
        for r in sorted(runs, key=lambda r: (r["variant"], r["w"], r["T"])):
            t, st = res.band_type(r["id"])
            b = res.band(r["id"], st) if st else None
            s = res.summary.get(r["id"])
            mg = margins[r["id"]] = margin(plan, r["T"], r["w"]) if 200 <= r["T"] <= 330 else None
            status = res.status[("biaxial", r["id"])]
            if status == "ok" and t is None:
                status = f"localization {res.status[('localization', r['id'])]}"
            self.p(f"| {r['T']:g} | {r['w'] / 1e6:g} | {_num(mg, '+.2f')} |"
                   + (f" `{r['variant']}` |" if policy_col else "")
                   + f" {_num(s.get('hydrate_L') if s else None, '.4f')} | {s['bonds_initial'] if s else '-'} |"
                   + f" {BAND_TYPES.get(t, '-') if t is not None else '-'} "
                   f"| {st or '-'} | {b[2] if b else '-'} | {_num(s['peak_q'] if s else None, '.1f', 1e-3)} "
                   f"| {'ok' if t is not None else status} |")
        note = ("T - T_eq > 0: beyond equilibrium; under the `paper` phase policy the bonds there still carry "
                "load (docs/hydrate.md).") + self.paper_mirror(runs, margins)
        if any(v.get("map_only") for v in plan.variants):
            note += (" The map-only variants (" + ", ".join(f"`{v['name']}`" for v in plan.variants if v.get("map_only"))
                     + ") run those points again under another policy; under `--phase signed` no bond forms "
                     "beyond the line, so such a run is the host sand's response and the same at every "
                     "(T, sigma_w) of the same specimen.")
            note += self.signed_sameness(runs, margins)
        self.p("", note, "")
        self.type_is_the_conditions(s3)

    def phase_of(self, r):
        """The run's phase policy, from its variant's options (the example's default, paper, without one)."""
        return self.plan.variant(r["variant"])["options"].get("phase", "paper")

    def paper_mirror(self, runs, margins):
        """Under `paper` L = |v| beyond the line: it grows again with the distance from it, so a point
        far beyond gets bonds like a point well inside. Said with the runs' own L and peak q."""
        res = self.res
        done = [r for r in runs if r["id"] in res.summary and self.phase_of(r) == "paper"
                and margins.get(r["id"]) is not None and res.summary[r["id"]].get("hydrate_L") is not None]
        beyond = [r for r in done if margins[r["id"]] > 0]
        if not beyond:
            return ""

        def say(r):
            sm = res.summary[r["id"]]
            return (f"{r['T']:g} K / {r['w'] / 1e6:g} MPa ({margins[r['id']]:+.1f} K): L {sm['hydrate_L']:.4f}, "
                    f"peak q {sm['peak_q'] / 1e3:.0f} kPa")
        pairs = []
        for r in sorted(beyond, key=lambda r: (r["w"], r["T"])):
            inside = [x for x in done if x["variant"] == r["variant"] and x["w"] == r["w"] and margins[x["id"]] < 0]
            if inside:  # the stable point as far inside as this one is beyond
                twin = min(inside, key=lambda x: abs(abs(margins[x["id"]]) - margins[r["id"]]))
                pairs.append(say(r) + " against " + say(twin))
        if not pairs:
            return ""
        return (" There L = |v| (the phase distance of spec section 5 with its sign dropped), so it grows again with the distance "
                "beyond the line and the bonds with it: " + "; ".join(pairs) + ". Right of the line the "
                "`paper` map mirrors the stable side; it reproduces the source's bonded 283 K / 10 MPa, not "
                "dissociating hydrate.")

    def signed_sameness(self, runs, margins):
        """The claim that signed runs beyond the line are one response, checked on their peak q."""
        res = self.res
        groups = {}
        for r in runs:
            if (r["id"] in res.summary and self.phase_of(r) == "signed" and (margins.get(r["id"]) or 0) > 0
                    and res.summary[r["id"]]["bonds_initial"] == 0):
                groups.setdefault(r["variant"], []).append(res.summary[r["id"]])
        said = []
        for v, sm in groups.items():
            if len(sm) > 1:
                same = len({(x["peak_q"], x["residual_q"], x["steps"]) for x in sm}) == 1
                said.append(f"its {len(sm)} runs beyond the line" + (f" in `{v}`" if len(groups) > 1 else "")
                            + (f" have the same peak q ({sm[0]['peak_q'] / 1e3:.1f} kPa), residual q and step count, "
                               "to the last digit" if same else " differ (not one response: a bug)"))
        return (" Measured: " + "; ".join(said) + ".") if said else ""

    def type_is_the_conditions(self, s3):
        """Whether a band type belongs to its (T, sigma_w): the same condition on another seed (same
        size and setting) and at another size (same seed and setting), at the map's sigma_3'."""
        plan, res = self.plan, self.res
        by_seed, by_size = {}, {}
        for r in plan.runs.values():
            if r["s3"] != s3 or r["id"] not in res.summary:
                continue
            t = res.band_type(r["id"])[0]
            setting = r["variant"].split("-", 2)[2]
            by_seed.setdefault((setting, r["particles"], r["T"], r["w"]), []).append((f"seed {r['seed']}", t))
            by_size.setdefault((setting, r["seed"], r["T"], r["w"]), []).append((f"{r['particles']:,} discs", t))
        lines = []
        for name, groups, same in (("seeds", by_seed, "size and setting"), ("sizes", by_size, "seed and setting")):
            agree, differ = type_agreement(dict(sorted(groups.items(), key=lambda kv: kv[0][2:])))
            if not agree and not differ:
                continue
            settings = {k[0] for k, _ in agree + differ}

            def each(items):
                return "; ".join(f"{k[2]:g} K / {k[3] / 1e6:g} MPa" + (f" ({k[0]})" if len(settings) > 1 else "")
                                 + (f" at {k[1]:,} discs" if name == "seeds" else "") + ": "
                                 + "types " + ", ".join(str(t) for _, t in known) + " (" + ", ".join(w for w, _ in known) + ")"
                                 for k, known in items)
            lines.append(f"across {name} (same {same}): the same type at {len(agree)} of {len(agree) + len(differ)} "
                         f"conditions" + (f" ({each(agree)})" if agree else "")
                         + (f", another at {len(differ)} ({each(differ)})" if differ else ""))
        if lines:
            self.p(f"**Is a band type the condition's?** At sigma_3' = {s3 / 1e3:g} kPa, state {plan.band_state} or "
                   "the latest analysed, " + "; ".join(lines) + ". A difference between two map points says "
                   "something about (T, sigma_w) only where neither point's type changes with the seed or the size.",
                   "")

    def runs_table(self):
        plan, res = self.plan, self.res
        self.p("### Every run", "")
        self.made_by([r for r in plan.runs if r in res.summary])
        self.p("| run | status | peak q (kPa) | eps_a at peak (%) | residual q (kPa) | bonds | broken | band type |",
               "|---|---|---|---|---|---|---|---|")
        rows = []
        for rid, r in plan.runs.items():
            s = res.summary.get(rid)
            t, st = res.band_type(rid)
            broken = sum(s[f"broken_{k}"] for k in MODES) if s else None
            status = "*suspect*" if rid in res.suspect else res.status[("biaxial", rid)]
            self.p(f"| `{rid}` | {status} | {_num(s['peak_q'] if s else None, '.1f', 1e-3)} | "
                   f"{_num(s['eps_a_at_peak'] if s else None, '.2f', 100)} | "
                   f"{_num(s['residual_q'] if s else None, '.1f', 1e-3)} | {s['bonds_initial'] if s else '-'} | "
                   f"{broken if s else '-'} | {f'{t} at {st}' if t is not None else '-'} |")
            row = {"run": rid, "variant": r["variant"], "T": r["T"], "sigma_w": r["w"], "sigma_3": r["s3"],
                   "status": status, "suspect": res.suspect.get(rid, ""), "band_type": t, "band_state": st}
            if s:
                row.update({k: s[k] for k in ("peak_q", "eps_a_at_peak", "residual_q", "bonds_initial")})
                row.update({f"broken_{k}": s[f"broken_{k}"] for k in MODES})
            for S in plan.band_states:
                b = res.band(rid, S)
                row[f"thickness_d50_{S}"] = b[3] if b else None
                row[f"inclination_deg_{S}"] = b[4] if b else None
            rows.append(row)
        self.p("", f"Machine-readable: `{self.reldir}/runs.csv`.", "")
        os.makedirs(self.figdir, exist_ok=True)
        keys = []
        for row in rows:
            keys += [k for k in row if k not in keys]
        with open(os.path.join(self.figdir, "runs.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(rows)

    def not_run(self):
        plan = self.plan
        if plan.report_head:
            with open(plan.report_head) as f:
                self.p(f.read().rstrip(), "")
        self.p(f"## Results: {plan.name}", "", f"Not run yet: no result in `{self.rel(plan.out)}/`. The study has "
               f"{len(plan.runs)} biaxial runs ({len(plan.variants)} variant(s)) and {len(plan.envelopes)} envelopes:", "")
        for e in plan.envelopes.values():
            self.p(f"- envelope at {e['T']:g} K, {e['w'] / 1e6:g} MPa: sigma_3' = "
                   + ", ".join(f"{s / 1e3:g}" for s in e["confining"]) + " kPa")
        mp = plan.first_part("map")
        if mp:
            self.p(f"- band-type map at sigma_3' = {float(mp.get('confining', 1e6)) / 1e3:g} kPa: T = "
                   + ", ".join(f"{float(t):g}" for t in mp.get("temperatures", [])) + " K x sigma_w = "
                   + ", ".join(f"{float(w) / 1e6:g}" for w in mp.get("water_pressures", [])) + " MPa")
        self.p("", "Variants: " + ", ".join(f"`{v['name']}`" for v in plan.variants) + ".", "")

    def save(self):
        tmp = self.plan.report + ".tmp"
        with open(tmp, "w") as f:
            f.write("\n".join(self.md).rstrip() + "\n")
        os.replace(tmp, self.plan.report)


def write(plan, log=None, partial=False):
    """partial: written by the error handler; None: decide from what exists."""
    res = Results(plan)
    if partial is None:
        partial = any(s != "ok" for s in res.status.values())
    os.makedirs(plan.out, exist_ok=True)
    with open(plan.failed_file(), "w") as f:
        for rule, jid in res.failed():
            f.write(f"{rule}\t{jid}\t{plan.log(rule, jid)}\n")
    os.makedirs(os.path.dirname(plan.report), exist_ok=True)
    w = Writer(plan, res, partial)
    if any(s in ("ok", "failed") for s in res.status.values()):
        w.header()
        w.failures()
        w.checks()
        w.envelopes()
        w.seed_scatter()
        w.band_cases()
        w.against_section_10()
        w.failure_modes()
        w.band_strain()
        w.band_map()
        w.runs_table()
    else:
        w.not_run()
    w.save()
    if partial:
        if os.path.exists(plan.report_done):
            os.remove(plan.report_done)
    else:
        with open(plan.report_done, "w") as f:
            f.write(plan.report + "\n")
    msg = f"study: report {plan.report} ({len(res.failed())} failed jobs, {len(res.missing())} not run)"
    print(msg)
    if log:
        with open(log, "w") as f:
            f.write(msg + "\n")
    return res


if __name__ == "__main__":
    # Report from whatever a study folder holds, without Snakemake (e.g. after stopping a study).
    import argparse
    import sys

    import yaml

    sys.dont_write_bytecode = True  # no __pycache__ in the source tree
    import study_plan

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("config", help="the study's config file (workflows/study/*.yaml)")
    ap.add_argument("--root", default=study_plan.default_root(os.path.dirname(os.path.abspath(__file__)) + "/.."),
                    help="the repository (paths in the config are relative to it)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a config key (out, bin)")
    a = ap.parse_args()
    with open(a.config) as f:
        cfg = yaml.safe_load(f)
    for kv in a.set:
        k, v = kv.split("=", 1)
        cfg[k] = v
    plan = study_plan.Plan(cfg, a.root)
    r = write(plan, partial=None)
    sys.exit(1 if r.failed() else 0)
