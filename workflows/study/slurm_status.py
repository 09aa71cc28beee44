#!/usr/bin/env python3
"""Job status for Snakemake's generic cluster mode (--cluster-status): prints running, success or failed.

Asks slurmctld itself (scontrol, then squeue), so no accounting database (slurmdbd) is needed. sacct is
tried only for a job slurmctld has already forgotten (older than MinJobAge), where it exists.
Usage: slurm_status.py JOBID   (sbatch --parsable may print JOBID;CLUSTER)
"""
import subprocess
import sys
import time

RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED", "REQUEUE_FED",
           "REQUEUE_HOLD", "RESIZING", "SIGNALING", "STAGE_OUT", "RESV_DEL_HOLD", "STOPPED", "SPECIAL_EXIT"}


class Unreachable(Exception):
    pass


def ask(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise Unreachable(str(e))
    return r.returncode, r.stdout, r.stderr


def from_scontrol(job):
    rc, out, err = ask(["scontrol", "-o", "show", "job", job])
    if rc != 0:
        if "Invalid job id" in err:
            return None
        raise Unreachable(err.strip())
    for field in out.split():
        if field.startswith("JobState="):
            return field.split("=", 1)[1]
    return None


def from_squeue(job):
    rc, out, err = ask(["squeue", "-h", "-t", "all", "-j", job, "-o", "%T"])
    return out.split()[0] if rc == 0 and out.split() else None


def from_sacct(job):
    try:
        rc, out, _ = ask(["sacct", "-n", "-X", "-P", "-j", job, "-o", "State"])
    except Unreachable:
        return None
    return out.split()[0] if rc == 0 and out.split() else None


def main():
    job = sys.argv[1].split(";")[0].strip()
    state = None
    for attempt in range(3):
        try:
            state = from_scontrol(job) or from_squeue(job) or from_sacct(job)
            break
        except Unreachable as e:
            # The controller may be busy; an unknown answer must not fail a running job.
            if attempt == 2:
                print(f"slurm_status: job {job}: controller unreachable ({e}), reporting running", file=sys.stderr)
                print("running")
                return
            time.sleep(2)
    if state is None:
        print(f"slurm_status: job {job} is unknown to Slurm, reporting failed", file=sys.stderr)
        print("failed")
    elif state == "COMPLETED":
        print("success")
    elif state.rstrip("+") in RUNNING:
        print("running")
    else:  # FAILED, CANCELLED, TIMEOUT, OUT_OF_MEMORY, NODE_FAIL, BOOT_FAIL, DEADLINE, PREEMPTED
        print("failed")


if __name__ == "__main__":
    main()
