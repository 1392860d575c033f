#!/usr/bin/env python3
"""The Slurm recipe of `symaxis batch --emit-jobs` on a one-node Slurm started here: munged,
slurmctld and slurmd configured in WORK_DIR (Debian's munge, slurmctld and slurmd; as root),
the analyses and the pairs submitted as two dependent job arrays by scripts/slurm/submit_batch.sh,
then the table; batch.csv (timings aside) and every map must be those of `symaxis batch` run
directly. The daemons are stopped at the end, whatever happens.

usage: check_slurm.py SYMAXIS CGAL_DATA_ARCHIVE SUBMIT_SCRIPT WORK_DIR
"""
import csv
import filecmp
import os
import shutil
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_batch import extract_meshes  # noqa: E402

OPTIONS = ["--vertices", "1500", "--quiet"]


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def table(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k not in ("seconds", "reused")} for r in csv.DictReader(f)]


def main():
    symaxis, archive, submit, work = sys.argv[1:5]
    missing = [p for p in ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol")
               if shutil.which(p) is None and not os.path.exists("/usr/sbin/" + p)]
    if os.geteuid() != 0 or missing or not os.path.exists(archive):
        print("skipped: needs root, Debian's munge, slurmctld, slurmd and slurm-client, and %s (missing: %s%s)" %
              (archive, ", ".join(missing) or "none", "" if os.geteuid() == 0 else "; not root"))
        return 0
    camel, cow, moved = extract_meshes(archive, work)
    with open(os.path.join(work, "meshes.txt"), "w") as f:
        f.write("%s\n%s\n%s\n" % (camel, cow, moved))

    s = os.path.join(work, "slurm")
    for d in ("munge", "state", "spool"):
        os.makedirs(os.path.join(s, d))
    key = os.path.join(s, "munge", "munge.key")
    with open(key, "wb") as f:
        f.write(os.urandom(1024))
    os.chmod(key, 0o400)
    os.chmod(os.path.join(s, "munge"), 0o700)
    sock = os.path.join(s, "munge", "munge.socket")
    host = socket.gethostname().split(".")[0]
    conf = os.path.join(s, "slurm.conf")
    with open(conf, "w") as f:
        f.write("\n".join([
            "ClusterName=symaxis_test", "SlurmctldHost=%s(127.0.0.1)" % host,
            "SlurmctldPort=%d" % free_port(), "SlurmdPort=%d" % free_port(),
            "AuthType=auth/munge", "CredType=cred/munge", "AuthInfo=socket=%s" % sock,
            "SlurmUser=root", "SlurmdUser=root",
            "StateSaveLocation=%s/state" % s, "SlurmdSpoolDir=%s/spool" % s,
            "SlurmctldPidFile=%s/slurmctld.pid" % s, "SlurmdPidFile=%s/slurmd.pid" % s,
            "SlurmctldLogFile=%s/slurmctld.log" % s, "SlurmdLogFile=%s/slurmd.log" % s,
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none", "MpiDefault=none",
            "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core", "ReturnToService=2",
            "SchedulerType=sched/backfill", "JobCompType=jobcomp/none",
            "AccountingStorageType=accounting_storage/none", "JobAcctGatherType=jobacct_gather/none",
            "MailProg=/bin/true",
            "MinJobAge=2", "SlurmdTimeout=30",
            "NodeName=%s NodeAddr=127.0.0.1 CPUs=%d State=UNKNOWN" % (host, os.cpu_count() or 1),
            "PartitionName=test Nodes=%s Default=YES MaxTime=INFINITE State=UP" % host, ""]))
    env = dict(os.environ, SLURM_CONF=conf)
    started = []
    failures = []
    t0 = time.monotonic()
    try:
        subprocess.run(["munged", "--force", "--key-file", key, "--socket", sock,
                        "--pid-file", os.path.join(s, "munge", "munged.pid"),
                        "--log-file", os.path.join(s, "munge", "munged.log"),
                        "--seed-file", os.path.join(s, "munge", "munged.seed")], check=True)
        started.append("munged")
        subprocess.run(["slurmctld", "-f", conf], check=True, env=env)
        started.append("slurmctld")
        subprocess.run(["slurmd", "-f", conf], check=True, env=env)
        started.append("slurmd")
        deadline = time.monotonic() + 90
        state = ""
        while time.monotonic() < deadline:
            p = subprocess.run(["sinfo", "-h", "-o", "%T"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, env=env)
            state = p.stdout.strip()
            if state.startswith("idle"):
                break
            time.sleep(1)
        if not state.startswith("idle"):
            raise RuntimeError("the Slurm node did not come up (state '%s'); see %s" % (state, s))
        maps, cache, jobs = (os.path.join(work, d) for d in ("maps", "cache", "jobs"))
        subprocess.run([symaxis, "batch", os.path.join(work, "meshes.txt"), "-o", maps, "--cache", cache,
                        "--emit-jobs", jobs] + OPTIONS, check=True)
        subprocess.run(["bash", submit, jobs], check=True, env=env)
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            p = subprocess.run(["squeue", "-h"], stdout=subprocess.PIPE, text=True, env=env)
            if p.returncode == 0 and not p.stdout.strip():
                break
            time.sleep(1)
        else:
            failures.append("the jobs did not end within 300 s")
        local = os.path.join(work, "local")
        subprocess.run([symaxis, "batch", os.path.join(work, "meshes.txt"), "-o", local] + OPTIONS, check=True)
        if not os.path.exists(os.path.join(maps, "batch.csv")):
            failures.append("the table job wrote no batch.csv (see %s/table.out)" % jobs)
        else:
            rows = table(os.path.join(maps, "batch.csv"))
            if rows != table(os.path.join(local, "batch.csv")):
                failures.append("batch.csv of the Slurm run differs from the local batch's")
            for r in rows:
                for name in ("map.txt", "p2p.txt", "vertex_quality.txt"):
                    if not filecmp.cmp(os.path.join(maps, r["pair"], name), os.path.join(local, r["pair"], name),
                                       shallow=False):
                        failures.append("%s/%s differs from the local batch's" % (r["pair"], name))
            if len(rows) != 6 or any(r["status"] != "ok" for r in rows):
                failures.append("not every pair is ok: %s" % rows)
    except (subprocess.CalledProcessError, RuntimeError) as e:
        failures.append(str(e))
    finally:
        if "slurmctld" in started:
            subprocess.run(["scontrol", "shutdown"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for pid_file in (os.path.join(s, "slurmd.pid"), os.path.join(s, "slurmctld.pid"),
                         os.path.join(s, "munge", "munged.pid")):
            try:
                os.kill(int(open(pid_file).read().split()[0]), 15)
            except (OSError, ValueError):
                pass
    for f in failures:
        print("FAIL: " + f)
    print("Slurm run: %.0f s" % (time.monotonic() - t0))
    if failures:
        return 1
    print("symaxis batch on Slurm: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
