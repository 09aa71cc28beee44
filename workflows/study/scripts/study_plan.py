"""The runs of a study, built from its config (workflows/study/config.yaml explains the keys).

Shared by the Snakefile (which jobs exist, their paths and options) and the report (which results
to expect, so that a missing one is reported rather than skipped). Standard library only: the
Snakefile is parsed again inside every cluster job.
"""
import functools
import itertools
import json
import math
import os
import re
import subprocess

import keep_results  # beside this file: the Snakefile and the report put this folder on the path

@functools.lru_cache(maxsize=None)
def equilibrium_temperature(bin_dir, water_pressure):
    """T_eq(sigma_w) of Eq. 12 from the project's own mh_properties (docs/hydrate.md)."""
    prog = os.path.join(bin_dir, "mh_properties")
    try:
        r = subprocess.run([prog, "--temperature", "280", "--water-pressure", f"{water_pressure:.10g}", "--json"],
                           capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        raise RuntimeError(f"study: the map's beyond_equilibrium_policies need {prog} to find T_eq: {e}") from e
    return float(json.loads(r.stdout)["T_eq"])


# Rules and the files they leave; the report classifies each job by these.
RULES = ("biaxial", "localization", "envelope")


def num(x):
    """A number from YAML: PyYAML reads 10e6 (no dot) as a string."""
    return float(x)


def fmt(x):
    """How a number is written on a command line and in folder names (no exponent for 10 MPa)."""
    return f"{num(x):.10g}"


def mpa(x):
    return f"{num(x) / 1e6:g}"


def kpa(x):
    # The envelope program names its folders sigma3_{:g}kPa (fmt's {:g} equals Python's here).
    return f"{num(x) / 1e3:g}"


class Plan:
    def __init__(self, config, root):
        self.config = config
        self.root = os.path.realpath(root)
        self.name = str(config.get("name", "study"))
        self.out = self.path(config.get("out", "out/study"))
        report = config.get("report") or os.path.join(self.out, "report.md")
        self.report = self.path(report)
        self.report_done = os.path.join(self.out, "report.complete")
        self.report_head = self.path(config["report_head"]) if config.get("report_head") else ""
        self.bin = self.path(config.get("bin", "build/examples"))
        self.threads = int(config.get("threads", 1))
        self.checkpoint_every = fmt(config.get("checkpoint_every", 0))  # as run_biaxial.sh compares it
        self.band_state = str(config.get("band_state", "E"))
        self.band_states = str(config.get("band_states", "CDE"))
        self.resources = config.get("resources", {})
        # Tracked small results (keep_results.py): a job found there is restored, not run again.
        self.keep = self.path(config["keep"]) if config.get("keep") else ""
        self.variants = []  # every variant a part uses, in order of first use
        self._variant_by_name = {}
        self.runs = {}  # id -> run
        self.envelopes = {}  # id -> envelope
        self._build()

    def path(self, p):
        p = os.path.expanduser(str(p))
        return p if os.path.isabs(p) else os.path.normpath(os.path.join(self.root, p))

    # A variant is one choice of size, seed, loading and policy; every condition of a part is run
    # in each variant of that part. A part (envelopes, map, bands) may name its own sizes and seeds;
    # the loading is a named option set of `loadings`, or else each of `strain_rates`.
    def _loadings(self):
        c = self.config
        if c.get("loadings"):
            return [(str(name), {str(k): str(v) for k, v in (opts or {}).items()}) for name, opts in c["loadings"].items()]
        return [(f"rate{fmt(r)}", {"strain-rate": fmt(r)}) for r in c.get("strain_rates", [0.0625])]

    def variant(self, name):
        """The variant of that name (a dict: particles, seed, loading, loading_options, policy, options)."""
        return self._variant_by_name[name]

    def _variant(self, n, seed, lname, lopts, pname, popts, map_only=False):
        name = f"n{int(n)}-seed{int(seed)}-{lname}-{pname}"
        v = self._variant_by_name.get(name)
        if v is None:
            options = {"particles": str(int(n)), "seed": str(int(seed)), **lopts,
                       "max-strain": fmt(self.config.get("max_strain", 0.15))}
            for k, x in (popts or {}).items():
                options[str(k)] = "" if x is True else str(x)  # `true`: a flag (no-bonds: true)
            v = {"name": name, "particles": int(n), "seed": int(seed), "loading": lname,
                 "loading_options": dict(lopts), "policy": pname, "options": options, "map_only": map_only}
            self._variant_by_name[name] = v
            self.variants.append(v)
        elif not map_only:
            v["map_only"] = False
        return v

    def _part_variants(self, part, policies=None, map_only=False):
        c = self.config
        sizes = part.get("sizes", c.get("sizes", [1500]))
        seeds = part.get("seeds", c.get("seeds", [1]))
        policies = policies if policies is not None else (c.get("policies") or {"default": {}})
        return [self._variant(n, seed, lname, lopts, pname, popts, map_only)
                for n, seed, (lname, lopts), (pname, popts)
                in itertools.product(sizes, seeds, self._loadings(), policies.items())]

    @staticmethod
    def _parts(value):
        """A part of the config: one dict, a list of dicts, or nothing."""
        if not value:
            return []
        return list(value) if isinstance(value, list) else [value]

    def _run(self, variant, T, w, s3, role, why=""):
        cond = f"T{fmt(T)}K-w{mpa(w)}MPa"
        rid = f"{variant['name']}/{cond}/sigma3_{kpa(s3)}kPa"
        r = self.runs.get(rid)
        if r is None:
            args = []
            for k, v in variant["options"].items():
                args += [f"--{k}"] + ([v] if v != "" else [])
            args += ["--temperature", fmt(T), "--water-pressure", fmt(w), "--confining", fmt(s3)]
            r = {"id": rid, "variant": variant["name"], "condition": cond, "T": num(T), "w": num(w),
                 "particles": variant["particles"], "seed": variant["seed"],
                 "max_strain": variant["options"]["max-strain"],
                 "s3": num(s3), "roles": set(), "why": why, "args": args,
                 "dir": os.path.join(self.out, "runs", rid)}
            self.runs[rid] = r
        r["roles"].add(role)
        if why:
            r["why"] = why
        return r

    def _build(self):
        c = self.config
        for env in self._parts(c.get("envelopes")):
            confining = [num(x) for x in env.get("confining", [])]
            for v in self._part_variants(env):
                for T, w in env.get("conditions", []):
                    runs = [self._run(v, T, w, s3, "envelope") for s3 in confining]
                    eid = f"{v['name']}/T{fmt(T)}K-w{mpa(w)}MPa"
                    self.envelopes[eid] = {"id": eid, "variant": v["name"], "T": num(T), "w": num(w),
                                           "confining": confining, "runs": [r["id"] for r in runs],
                                           "dir": os.path.join(self.out, "runs", eid), "options": v["options"]}
        for mp in self._parts(c.get("map")):
            s3 = mp.get("confining", 1e6)
            points = mp.get("points") or [(T, w) for T in mp.get("temperatures", []) for w in mp.get("water_pressures", [])]
            for v in self._part_variants(mp):
                for T, w in points:
                    self._run(v, T, w, s3, "map")
            # Map points beyond the equilibrium line, again under other policies (e.g. the signed phase
            # policy, under which no hydrate bonds there): only there do the phase policies differ.
            beyond = mp.get("beyond_equilibrium_policies") or {}
            if beyond:
                for v in self._part_variants(mp, policies=beyond, map_only=True):
                    for T, w in points:
                        if num(T) > equilibrium_temperature(self.bin, num(w)):
                            self._run(v, T, w, s3, "map")
        # The band cases: the runs whose shear bands the report shows in full (C, D, E).
        for bp in self._parts(c.get("bands")):
            for v in self._part_variants(bp):
                for T, w in bp.get("conditions", []):
                    self._run(v, T, w, bp.get("confining", 1e6), "band")
        for extra in c.get("runs") or []:
            for v in self._part_variants(extra):
                self._run(v, extra["temperature"], extra["water_pressure"], extra.get("confining", 1e6), "extra",
                          str(extra.get("why", "")))

    def kept_dir(self, job_dir):
        """Where a job folder under `out` keeps its small results: the same path under `keep`."""
        return os.path.join(self.keep, os.path.relpath(job_dir, self.out))

    def first_part(self, key):
        """The first of a part's entries (its confining pressure, its grid), {} when it has none."""
        parts = self._parts(self.config.get(key))
        return parts[0] if parts else {}

    # Files of each job.
    def summary(self, rid):
        return os.path.join(self.runs[rid]["dir"], "summary.json")

    def bands(self, rid):
        return os.path.join(self.runs[rid]["dir"], "localization", "bands.json")

    def envelope(self, eid):
        return os.path.join(self.envelopes[eid]["dir"], "envelope.json")

    def log(self, rule, jid):
        return os.path.join(self.out, "logs", rule, jid + ".log")

    def outputs(self, rule, jid):
        return {"biaxial": self.summary, "localization": self.bands, "envelope": self.envelope}[rule](jid)

    def jobs(self):
        """(rule, id, upstream jobs) of every job the study needs, in order."""
        for rid in self.runs:
            yield "biaxial", rid, []
            yield "localization", rid, [("biaxial", rid)]
        for eid, e in self.envelopes.items():
            yield "envelope", eid, [("biaxial", r) for r in e["runs"]]

    # The dry run: what the study holds, what is kept, and what the rest costs.
    def is_kept(self, rid):
        """The run's small results are in `keep` with the options it would run with."""
        return bool(self.keep) and keep_results.holds(self.kept_dir(self.runs[rid]["dir"]), self.runs[rid]["args"])

    def cpu_seconds(self, rid):
        """CPU seconds of one run from the config's `cost` (measured per disc and shear step, and shear
        steps to 10 % by size, log-log between the sizes given, linear in max_strain); None without it."""
        cost = self.config.get("cost")
        if not cost:
            return None
        n = self.runs[rid]["particles"]
        table = sorted((float(k), float(v)) for k, v in cost["shear_steps_to_10_percent"].items())
        if n <= table[0][0]:
            steps = table[0][1]
        elif n >= table[-1][0]:
            steps = table[-1][1]
        else:
            (n0, s0), (n1, s1) = next((a, b) for a, b in zip(table, table[1:]) if a[0] <= n <= b[0])
            w = math.log(n / n0) / math.log(n1 / n0)
            steps = math.exp((1 - w) * math.log(s0) + w * math.log(s1))
        steps *= num(self.runs[rid]["max_strain"]) / 0.10
        return n * (steps * num(cost["seconds_per_disc_step"]) + num(cost.get("seconds_per_disc_before_shear", 0)))

    def describe(self, cores=2):
        """The plan as text: runs per part and size, kept or to run, and the CPU hours of the rest."""
        lines = [f"study '{self.name}': {len(self.runs)} biaxial runs, {len(self.envelopes)} envelopes; results in "
                 f"{self.out}" + (f", kept results in {self.keep}" if self.keep else "")]
        groups = {}
        for rid, r in self.runs.items():
            key = ("+".join(sorted(r["roles"])), r["particles"], r["variant"].split("-", 2)[2])
            g = groups.setdefault(key, {"runs": 0, "kept": 0, "seconds": 0.0, "seeds": set()})
            g["runs"] += 1
            g["seeds"].add(r["seed"])
            if self.is_kept(rid):
                g["kept"] += 1
            else:
                c = self.cpu_seconds(rid)
                g["seconds"] = None if c is None or g["seconds"] is None else g["seconds"] + c
        lines.append(f"{'part':<18} {'discs':>6} {'seeds':<8} {'runs':>5} {'kept':>5} {'CPU h to run':>13}  loading-policy")
        total, known = 0.0, True
        for (roles, n, rest), g in sorted(groups.items(), key=lambda kv: (kv[0][1], kv[0][0])):
            hours = "-" if g["seconds"] is None else f"{g['seconds'] / 3600:.1f}"
            if g["seconds"] is None:
                known = False
            else:
                total += g["seconds"]
            seeds = ",".join(str(x) for x in sorted(g["seeds"]))
            lines.append(f"{roles:<18} {n:>6} {seeds:<8} {g['runs']:>5} {g['kept']:>5} {hours:>13}  {rest}")
        to_run = sum(g["runs"] - g["kept"] for g in groups.values())
        if known:
            lines.append(f"to run: {to_run} runs, {total / 3600:.1f} CPU hours, about {total / 3600 / cores:.1f} h on "
                         f"{cores} cores (runs side by side; the estimate comes from the config's `cost`)")
        else:
            lines.append(f"to run: {to_run} runs; no CPU-hour estimate (the config has no `cost`)")
        return "\n".join(lines)

    def figures_dir(self):
        base, _ = os.path.splitext(self.report)
        return base

    def failed_file(self):
        return os.path.join(self.out, "failed.txt")

    def id_pattern(self, ids):
        return "|".join(re.escape(i) for i in sorted(ids)) or "^$"


def default_root(basedir):
    return os.path.normpath(os.path.join(basedir, "..", ".."))


def version(root):
    """mhbs version and the commit of the tree the study was started from."""
    v = "unknown"
    try:
        with open(os.path.join(root, "CMakeLists.txt")) as f:
            m = re.search(r"project\(mhbs VERSION ([0-9.]+)", f.read())
            v = m.group(1) if m else v
    except OSError:
        pass
    try:
        commit = subprocess.run(["git", "-C", root, "describe", "--always", "--dirty", "--abbrev=12"],
                                capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        commit = "not a git tree"
    return f"mhbs {v}, {commit}"


def main(argv):
    """study_plan.py CONFIG [ROOT] [CORES]: print the plan (scripts/study.sh --plan)."""
    import yaml

    if len(argv) < 2:
        print(main.__doc__)
        return 2
    with open(argv[1]) as f:
        config = yaml.safe_load(f)
    for extra in argv[4:]:  # KEY=VALUE overrides, as --config gives them
        k, _, v = extra.partition("=")
        config[k] = v
    root = argv[2] if len(argv) > 2 and argv[2] else default_root(os.path.dirname(os.path.abspath(__file__)) + "/..")
    cores = int(argv[3]) if len(argv) > 3 else os.cpu_count() or 1
    print(Plan(config, root).describe(cores))
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main(sys.argv))
