"""The runs of a study, built from its config (workflows/study/config.yaml explains the keys).

Shared by the Snakefile (which jobs exist, their paths and options) and the report (which results
to expect, so that a missing one is reported rather than skipped). Standard library only: the
Snakefile is parsed again inside every cluster job.
"""
import functools
import itertools
import json
import os
import re
import subprocess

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
        self.variants = self._variants()
        self.runs = {}  # id -> run
        self.envelopes = {}  # id -> envelope
        self._build()

    def path(self, p):
        p = os.path.expanduser(str(p))
        return p if os.path.isabs(p) else os.path.normpath(os.path.join(self.root, p))

    # A variant is one choice of size, seed, rate and policy; every condition is run in each.
    def _variants(self):
        c = self.config
        sizes = c.get("sizes", [1500])
        seeds = c.get("seeds", [1])
        rates = c.get("strain_rates", [0.0625])
        policies = c.get("policies") or {"default": {}}
        out = []
        for n, seed, rate, (pname, popts) in itertools.product(sizes, seeds, rates, policies.items()):
            name = f"n{int(n)}-seed{int(seed)}-rate{fmt(rate)}-{pname}"
            options = {"particles": str(int(n)), "seed": str(int(seed)), "strain-rate": fmt(rate),
                       "max-strain": fmt(c.get("max_strain", 0.15))}
            for k, v in (popts or {}).items():
                options[str(k)] = str(v)
            out.append({"name": name, "particles": int(n), "seed": int(seed), "strain_rate": num(rate),
                        "policy": pname, "options": options})
        return out

    def _run(self, variant, T, w, s3, role, why=""):
        cond = f"T{fmt(T)}K-w{mpa(w)}MPa"
        rid = f"{variant['name']}/{cond}/sigma3_{kpa(s3)}kPa"
        r = self.runs.get(rid)
        if r is None:
            args = []
            for k, v in variant["options"].items():
                args += [f"--{k}", v]
            args += ["--temperature", fmt(T), "--water-pressure", fmt(w), "--confining", fmt(s3)]
            r = {"id": rid, "variant": variant["name"], "condition": cond, "T": num(T), "w": num(w),
                 "s3": num(s3), "roles": set(), "why": why, "args": args,
                 "dir": os.path.join(self.out, "runs", rid)}
            self.runs[rid] = r
        r["roles"].add(role)
        if why:
            r["why"] = why
        return r

    def _build(self):
        c = self.config
        env = c.get("envelopes") or {}
        confining = [num(s) for s in env.get("confining", [])]
        mp = c.get("map") or {}
        # Map points beyond the equilibrium line, again under other policies (e.g. the signed phase
        # policy, under which no hydrate bonds there): only there do the phase policies differ.
        beyond = []
        for v in list(self.variants):
            for pname, popts in (mp.get("beyond_equilibrium_policies") or {}).items():
                extra = dict(v, name=re.sub(r"-[^-]+$", f"-{pname}", v["name"]), policy=pname, map_only=True,
                             options={**{k: x for k, x in v["options"].items()
                                         if k in ("particles", "seed", "strain-rate", "max-strain")},
                                      **{str(k): str(x) for k, x in (popts or {}).items()}})
                beyond.append(extra)
        for v in beyond:
            for T in mp.get("temperatures", []):
                for w in mp.get("water_pressures", []):
                    if num(T) > equilibrium_temperature(self.bin, num(w)):
                        self._run(v, T, w, mp.get("confining", 1e6), "map")
        self.variants += beyond
        for v in self.variants:
            if v.get("map_only"):
                continue
            for T, w in env.get("conditions", []):
                runs = [self._run(v, T, w, s3, "envelope") for s3 in confining]
                eid = f"{v['name']}/T{fmt(T)}K-w{mpa(w)}MPa"
                self.envelopes[eid] = {"id": eid, "variant": v["name"], "T": num(T), "w": num(w),
                                       "confining": confining, "runs": [r["id"] for r in runs],
                                       "dir": os.path.join(self.out, "runs", eid), "options": v["options"]}
            if mp:
                for T in mp.get("temperatures", []):
                    for w in mp.get("water_pressures", []):
                        self._run(v, T, w, mp.get("confining", 1e6), "map")
            for extra in c.get("runs") or []:
                self._run(v, extra["temperature"], extra["water_pressure"], extra.get("confining", 1e6), "extra",
                          str(extra.get("why", "")))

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
