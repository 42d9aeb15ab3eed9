#!/usr/bin/env python3
"""Concurrent writers on one incident log (issue 15), measured, not asserted in a unit test.

    python3 tests/bench/pg_writers.py BUILD_DIR [--writers 8] [--count 500] [--size 320x240]
                                      [--crash ROUNDS] [--sqlite]

Starts a PostgreSQL server of its own (tests/pg/pg_test_server.sh, durable: fsync and
synchronous_commit on), makes a log with an admin and an operator, and a workstation login
role (vigil_workstation: insert and read only). Then WRITERS processes
(vigil_incident_writer) each commit COUNT incidents of the simulated station at once. Prints
the total rate (commits / time from the first to the last commit), the insert median and
95th percentile, and checks that every commit a writer reported is in the log and that
`vigil-cli incidents verify` passes on it.

--crash ROUNDS: each round starts the writers, SIGKILLs half of them at a random moment and
stops the server with `pg_ctl stop -m immediate`, restarts it, and checks that every commit
reported so far is present; at the end the log must verify.
--failover: a second server runs as a synchronous hot standby (pg_basebackup -R, every
commit waits for it); the writers use a multi-host URI with target_session_attrs=read-write
and retry an unreachable server; mid-write the primary is stopped with -m immediate and the
standby promoted; every reported commit must be on the new primary, which must verify.
--sqlite: the same writers on one SQLite file instead (the single-seat backend, for comparison).
"""
import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SERVER = os.path.join(HERE, "..", "pg", "pg_test_server.sh")
ADMIN_PW, OP_PW, WS_PW = "admin password 1", "operator pass 1", "workstation 1"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--writers", type=int, default=8)
    ap.add_argument("--count", type=int, default=500)
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--crash", type=int, default=0)
    ap.add_argument("--sqlite", action="store_true")
    ap.add_argument("--failover", action="store_true")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    random.seed(a.seed)
    cli = os.path.join(a.build, "app", "vigil-cli")
    writer = os.path.join(a.build, "tests", "bench", "vigil_incident_writer")
    w, h = a.size.split("x")
    tmp = tempfile.mkdtemp(prefix="vigil-writers-", dir="/tmp")
    os.chmod(tmp, 0o755)
    sdir = os.path.join(tmp, "server")
    try:
        if a.sqlite:
            owner = workstation = os.path.join(tmp, "log.db")
        else:
            port = int(subprocess.run(["bash", SERVER, "start", sdir, str(os.getpid()), "--durable"],
                                      capture_output=True, text=True, check=True).stdout)
            with open(os.path.join(sdir, "password")) as f:
                pw = f.read().strip()
            base = "postgresql://%s:%s@127.0.0.1:%d/%s"
            subprocess.run(["psql", "-X", "-q", base % ("vigiltest", pw, port, "postgres"), "-c",
                            "CREATE DATABASE log"], check=True)
            owner = base % ("vigiltest", pw, port, "log")
            workstation = base % ("ws", WS_PW.replace(" ", "%20"), port, "log")
            if a.failover:
                standby_dir = os.path.join(tmp, "standby")
                sport = int(subprocess.run(["bash", SERVER, "standby", standby_dir, sdir, str(os.getpid())],
                                           capture_output=True, text=True, check=True).stdout)
                hosts = "127.0.0.1:%d,127.0.0.1:%d" % (port, sport)
                multi = "postgresql://%s:%s@" + hosts + "/log?target_session_attrs=read-write"
                owner = multi % ("vigiltest", pw)
                workstation = multi % ("ws", WS_PW.replace(" ", "%20"))

        def cli_ok(*args, password=None, stdin=""):
            env = dict(os.environ, VIGIL_PASSWORD=password) if password else dict(os.environ)
            p = subprocess.run([cli, *args], capture_output=True, text=True, input=stdin, env=env)
            if p.returncode != 0:
                sys.exit("vigil-cli %s: %s" % (args[:2], p.stderr.strip()))
            return p.stdout

        cli_ok("incidents", "users", "add", "root", "--role", "admin", "--db", owner, stdin=ADMIN_PW + "\n")
        cli_ok("incidents", "users", "add", "op", "--role", "operator", "--db", owner, "--user", "root",
               password=ADMIN_PW, stdin=OP_PW + "\n")
        if not a.sqlite:
            subprocess.run(["psql", "-X", "-q", owner, "-c",
                            "CREATE ROLE ws LOGIN PASSWORD '%s' IN ROLE vigil_workstation" % WS_PW], check=True)

        reported, latencies, first_last = [], [], [None, None]
        lock = threading.Lock()

        def reader(proc):
            for line in proc.stdout:
                now = time.monotonic()
                try:
                    j = json.loads(line)
                except ValueError:
                    continue  # a line cut by a kill
                with lock:
                    reported.append(j["committed"])
                    latencies.append(j["ms"])
                    first_last[0] = now if first_last[0] is None else first_last[0]
                    first_last[1] = now

        def start_writers(count):
            procs, threads = [], []
            for _ in range(a.writers):
                env = dict(os.environ, VIGIL_WRITER_RETRY_S="60") if a.failover else None
                p = subprocess.Popen([writer, workstation, "op", OP_PW, str(count), w, h], stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL if a.failover else subprocess.PIPE, text=True, env=env)
                t = threading.Thread(target=reader, args=(p,), daemon=True)
                t.start()
                procs.append(p)
                threads.append(t)
            return procs, threads

        def present():
            if a.sqlite:
                import sqlite3
                with sqlite3.connect(owner) as db:
                    return {r[0] for r in db.execute("SELECT id FROM incidents")}
            out = subprocess.run(["psql", "-X", "-A", "-t", owner, "-c", "SELECT id FROM incidents"],
                                 capture_output=True, text=True, check=True).stdout
            return {int(x) for x in out.split()}

        rounds = []
        failover = {}
        if a.failover:
            procs, threads = start_writers(a.count)
            deadline = time.monotonic() + 120
            while len(reported) < a.writers * a.count // 3 and time.monotonic() < deadline:
                time.sleep(0.05)
            failover["reported_before"] = len(reported)
            subprocess.run(["bash", SERVER, "crash", sdir], check=True)
            t0 = time.monotonic()
            subprocess.run(["bash", SERVER, "promote", standby_dir], check=True)
            failover["promoted_after_s"] = round(time.monotonic() - t0, 2)
            for p in procs:
                p.wait()
            for t in threads:
                t.join()
            failover["writer_exit_codes"] = sorted({p.returncode for p in procs})
        elif a.crash == 0:
            procs, threads = start_writers(a.count)
            failures = []
            for p in procs:
                p.wait()
                if p.returncode != 0:
                    failures.append(p.stderr.read().strip())
            for t in threads:
                t.join()
            if failures:
                print("writer failures:", failures[:3])
        else:
            for r in range(a.crash):
                before = len(reported)
                procs, threads = start_writers(100000)
                # Wait until the writers are committing, then a random moment more.
                deadline = time.monotonic() + 120
                while len(reported) < before + a.writers and time.monotonic() < deadline:
                    time.sleep(0.05)
                time.sleep(random.uniform(0.5, 3.0))
                victims = random.sample(procs, max(1, a.writers // 2))
                for p in victims:
                    p.kill()
                subprocess.run(["bash", SERVER, "crash", sdir], check=True)
                for p in procs:
                    try:
                        p.wait(timeout=30)
                    except subprocess.TimeoutExpired:
                        p.kill()
                        p.wait()
                for t in threads:
                    t.join()
                subprocess.run(["bash", SERVER, "restart", sdir], check=True)
                have = present()
                missing = sorted(set(reported) - have)
                rounds.append({"round": r + 1, "reported_this_round": len(reported) - before,
                               "killed_writers": len(victims), "missing": len(missing)})
                print(json.dumps(rounds[-1]), flush=True)
                if missing:
                    print("MISSING reported commits:", missing[:10])

        have = present()
        missing = sorted(set(reported) - have)
        verify = subprocess.run([cli, "incidents", "verify", owner, "--json"], capture_output=True, text=True)
        vj = json.loads(verify.stdout) if verify.stdout.strip() else {"ok": False, "problems": [verify.stderr]}
        span = (first_last[1] - first_last[0]) if first_last[0] is not None else 0.0
        result = {
            "backend": "sqlite" if a.sqlite else "postgresql",
            "writers": a.writers, "per_writer": a.count if not a.crash else None, "size": a.size,
            "reported_commits": len(reported), "present": len(have), "missing_reported": len(missing),
            "rate_per_s": round(len(reported) / span, 1) if span > 0 else None,
            "insert_ms_median": round(statistics.median(latencies), 1) if latencies else None,
            "insert_ms_p95": round(sorted(latencies)[int(0.95 * (len(latencies) - 1))], 1) if latencies else None,
            "verify_ok": vj.get("ok"), "verify_problems": vj.get("problems", [])[:3],
            "audit_rows": vj.get("audit_rows"), "crash_rounds": len(rounds),
        }
        if a.failover:
            result["failover"] = failover
        print(json.dumps(result, indent=1))
        return 0 if not missing and vj.get("ok") else 1
    finally:
        if not a.sqlite:
            subprocess.run(["bash", SERVER, "stop", sdir], capture_output=True)
            subprocess.run(["bash", SERVER, "stop", os.path.join(tmp, "standby")], capture_output=True)
        subprocess.run(["rm", "-rf", tmp])


if __name__ == "__main__":
    sys.exit(main())
