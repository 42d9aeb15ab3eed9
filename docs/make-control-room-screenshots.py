#!/usr/bin/env python3
"""A control room on one PostgreSQL server, shown (issue 15): two workstations and the
supervisor's review screen on one server, an incident raised on the first one appearing in
the review, measured from the review's side, and a screenshot of each screen.

    docs/make-control-room-screenshots.py [BUILD_DIR] [--out DIR] [--timeout S] [--docs]

BUILD_DIR defaults to build/release, DIR to docs/screenshots (control-room-*.png, full size,
not committed); --docs also writes README's copies at 2/3 size (docs/control-room/). Steps:
1. a throw-away server (tests/pg/pg_test_server.sh, as the tests start it: initdb as an
   unprivileged user, socket in a temporary folder, a free port on 127.0.0.1, durable),
   stopped at the end, even on a failure (and by its watchdog after a kill);
2. the log and the roles as README's "A control room on one PostgreSQL server" makes them:
   `vigil-cli incidents users add` as the log's owner (migrates), a database login role per
   workstation IN ROLE vigil_workstation and one for the review IN ROLE vigil_supervisor;
   three incidents logged earlier by the second workstation (`vigil-cli incidents demo`);
3. each seat a home folder of its own (its settings, data folder and spool) whose setting
   incidents/database is the server, with its own database role and Vigil user;
4. the review screen (`vigil --view review --user sup --wait-new`) is opened; once its list
   is loaded, workstation 1 (`vigil --demo --raise`, the knife scene) and workstation 2
   (`vigil --demo`, the umbrella scene) start, each on a station file of its own
   (`vigil-cli station init --sim`, named Platform 1 and Platform 2); workstation 1 raises
   the analysed knife as an incident; the review saves its picture once that incident is
   listed (LISTEN/NOTIFY) and shown.
Prints when workstation 1 asked to raise it and when its store reported the commit, when
the review listed it, and the delays between them (the clocks are one machine's), and which
database roles were connected at the time. Exit 0 when every picture was saved and the
incident was listed within the time-out, 1 otherwise. Takes about 15 s (25 s with --docs).
"""
import argparse
import datetime
import json
import math
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SERVER = os.path.join(ROOT, "tests", "pg", "pg_test_server.sh")
CHECK_PNG = os.path.join(ROOT, "packaging", "check_png.py")
sys.path.insert(0, os.path.join(ROOT, "packaging"))
import check_png  # noqa: E402  (its PNG reader)
XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24"]
ADMIN_PW = "root password 1"
# Vigil users (Argon2id in the log) and the database login roles of each seat.
USERS = {"op1": ("operator", "op1 password"), "op2": ("operator", "op2 password"),
         "sup": ("supervisor", "sup password")}
ROLES = {"ws1": ("vigil_workstation", "ws1-db-pass"), "ws2": ("vigil_workstation", "ws2-db-pass"),
         "review": ("vigil_supervisor", "review-db-pass")}


def fail(message):
    sys.exit("make-control-room-screenshots: " + message)


def utc(text):
    return datetime.datetime.fromisoformat(text.replace("Z", "+00:00"))


def weights(size, scale):
    """Area averaging along one axis: for each output pixel, (input index, weight) pairs."""
    out = []
    for o in range(int(size * scale)):
        lo, hi = o / scale, (o + 1) / scale
        out.append([(i, (min(hi, i + 1) - max(lo, i)) * scale) for i in range(int(lo), min(size, math.ceil(hi)))])
    return out


def shrink(src, dst, scale):
    """SRC scaled by SCALE (< 1, averaging the pixels each output pixel covers) into DST, an
    8-bit RGB PNG of 64 levels a channel: the docs' copies, small enough to keep in the
    repository."""
    width, height, bpp, lines = check_png.rows(src)
    across, down = weights(width, scale), weights(height, scale)
    narrow = []
    for line in lines:
        row = bytearray()
        for taps in across:
            for ch in range(3):
                row.append(min(255, round(sum(line[i * bpp + ch] * w for i, w in taps))))
        narrow.append(row)
    raw = bytearray()
    for taps in down:
        raw.append(0)  # filter: none
        # 64 levels a channel (multiples of 4): no visible change, less than half the bytes.
        raw += bytes(min(252, 4 * round(sum(narrow[i][x] * w for i, w in taps) / 4)) for x in range(len(narrow[0])))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    header = struct.pack(">IIBBBBB", len(across), len(down), 8, 2, 0, 0, 0)
    with open(dst, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9))
                + chunk(b"IEND", b""))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default=os.path.join(ROOT, "build", "release"))
    ap.add_argument("--out", default=os.path.join(HERE, "screenshots"))
    ap.add_argument("--timeout", type=int, default=120)
    ap.add_argument("--docs", action="store_true",
                    help="also write the README's copies, 2/3 of the size, to docs/control-room/")
    a = ap.parse_args()
    vigil = os.path.join(a.build, "app", "gui", "vigil")
    cli = os.path.join(a.build, "app", "vigil-cli")
    for exe in (vigil, cli):
        if not os.access(exe, os.X_OK):
            fail(exe + " is not an executable (build vigil and vigil-cli first)")
    if not shutil.which("xvfb-run"):
        fail("xvfb-run missing (packaging/install-deps.sh)")
    os.makedirs(a.out, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="vigil-control-room-", dir="/tmp")
    os.chmod(tmp, 0o755)  # the server's unprivileged user enters it
    sdir = os.path.join(tmp, "server")
    procs = []
    try:
        port = int(subprocess.run(["bash", SERVER, "start", sdir, str(os.getpid()), "--durable"],
                                  capture_output=True, text=True, check=True).stdout)
        with open(os.path.join(sdir, "password")) as f:
            owner_pw = f.read().strip()
        uri = "postgresql://%s:%s@127.0.0.1:" + str(port) + "/%s"
        subprocess.run(["psql", "-X", "-q", uri % ("vigiltest", owner_pw, "postgres"), "-c",
                        "CREATE DATABASE vigil"], check=True)
        owner = uri % ("vigiltest", owner_pw, "vigil")

        def cli_ok(*args, password=None, stdin=""):
            env = dict(os.environ)
            env.pop("VIGIL_PASSWORD", None)
            if password:
                env["VIGIL_PASSWORD"] = password
            p = subprocess.run([cli, *args], capture_output=True, text=True, input=stdin, env=env)
            if p.returncode != 0:
                fail("vigil-cli %s: %s" % (" ".join(args[:3]), p.stderr.strip()))
            return p.stdout

        # README: the first user migrates the log; then the seats' users and database roles.
        cli_ok("incidents", "users", "add", "root", "--role", "admin", "--db", owner, stdin=ADMIN_PW + "\n")
        for name, (role, pw) in USERS.items():
            cli_ok("incidents", "users", "add", name, "--role", role, "--db", owner, "--user", "root",
                   password=ADMIN_PW, stdin=pw + "\n")
        for name, (group, pw) in ROLES.items():
            subprocess.run(["psql", "-X", "-q", owner, "-c",
                            "CREATE ROLE %s LOGIN PASSWORD '%s' IN ROLE %s" % (name, pw, group)], check=True)
        seat_uri = {name: uri % (name, pw, "vigil") for name, (_, pw) in ROLES.items()}
        # Earlier in the shift, the second workstation logged three incidents.
        cli_ok("incidents", "demo", "--count", "3", "--seed", "4", "--camera", "stairs-2",
               "--db", seat_uri["ws2"], "--user", "op2", password=USERS["op2"][1])

        def seat_env(seat, user):
            home = os.path.join(tmp, seat)
            conf = os.path.join(home, ".config", "Vigil")
            os.makedirs(conf)
            with open(os.path.join(conf, "vigil.conf"), "w") as f:  # QSettings of Vigil/vigil
                f.write('[incidents]\ndatabase="%s"\n' % seat_uri[seat])
            env = {k: v for k, v in os.environ.items()
                   if not k.startswith("XDG_") and k not in ("QT_QPA_PLATFORM", "VIGIL_PASSWORD")}
            env.update(HOME=home, VIGIL_PASSWORD=USERS[user][1])
            return env

        def station(seat, scene, seed, platform):
            # `vigil-cli station init` (a commissioned simulated station), renamed as a
            # technician names a real one: the workstations' pictures and incidents say which.
            path = os.path.join(tmp, seat + "-station.json")
            cli_ok("station", "init", "--sim", "--scene", scene, "--seed", str(seed), "--cameras", "2",
                   "--out", path)
            with open(path) as f:
                config = json.load(f)
            config["name"] = "Platform %d" % platform
            for k, camera in enumerate(config["cameras"]):
                camera["name"] = ("platform-%d" if k == 0 else "stairs-%d") % platform
            with open(path, "w") as f:
                json.dump(config, f, indent=2)
            return path

        def start(seat, user, name, *options):
            out = open(os.path.join(tmp, seat + ".out"), "w+")
            png = os.path.join(a.out, "control-room-%s.png" % name)
            p = subprocess.Popen(XVFB + [vigil, "--lang", "en", "--user", user, *options, "--screenshot", png,
                                         "--timeout", str(a.timeout)],
                                 env=seat_env(seat, user), stdout=out, stderr=subprocess.STDOUT, text=True,
                                 start_new_session=True)  # its Xvfb and vigil go with it
            procs.append(p)
            return p, out, png

        def lines(out):
            out.seek(0)
            return out.read()

        review, review_out, review_png = start("review", "sup", "review", "--view", "review", "--wait-new")
        deadline = time.monotonic() + a.timeout
        while "review listening at" not in lines(review_out):
            if review.poll() is not None or time.monotonic() > deadline:
                fail("the review screen did not open:\n" + lines(review_out))
            time.sleep(0.1)
        ws1, ws1_out, ws1_png = start("ws1", "op1", "workstation-1", "--station", station("ws1", "knife", 1, 1),
                                      "--demo", "--raise")
        ws2, ws2_out, ws2_png = start("ws2", "op2", "workstation-2", "--station", station("ws2", "umbrella", 2, 2),
                                      "--demo")
        connected = ""
        while ws1.poll() is None and time.monotonic() < deadline:
            if not connected and "raised at" in lines(ws1_out):
                connected = subprocess.run(
                    ["psql", "-X", "-A", "-t", owner, "-c",
                     "SELECT string_agg(DISTINCT usename, ' ') FROM pg_stat_activity WHERE datname = 'vigil' "
                     "AND usename <> 'vigiltest'"], capture_output=True, text=True).stdout.strip()
            time.sleep(0.1)
        codes = {}
        for name, p in (("review", review), ("workstation 1", ws1), ("workstation 2", ws2)):
            try:
                codes[name] = p.wait(timeout=max(1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                codes[name] = "killed after the time-out"
        text = {"review": lines(review_out), "workstation 1": lines(ws1_out), "workstation 2": lines(ws2_out)}
        for name, code in codes.items():
            if code != 0:
                print("%s: exit %s\n%s" % (name, code, text[name]), file=sys.stderr)
        asked = re.search(r"raise asked at (\S+)", text["workstation 1"])
        raised = re.search(r"incident (\d+) raised at (\S+)", text["workstation 1"])
        listed = re.search(r"incident (\d+) listed at (\S+)", text["review"])
        if not (asked and raised and listed) or raised.group(1) != listed.group(1):
            fail("the incident raised on workstation 1 was not listed in the review")
        ms = lambda t0, t1: (utc(t1) - utc(t0)).total_seconds() * 1000
        print("database roles connected to the log: %s" % (connected or "(not seen)"))
        print("workstation 1: raise asked at %s, incident %s committed (reported) at %s"
              % (asked.group(1), raised.group(1), raised.group(2)))
        print("review: incident %s listed at %s" % (listed.group(1), listed.group(2)))
        # The commit lies between the two workstation times: the delay from the ask is an upper
        # bound (it includes the insert); the review may list it before the workstation's own
        # thread has reported the commit (a negative second number).
        print("live review: listed %.0f ms after workstation 1 asked to raise it (an upper bound, the insert "
              "included); %+.0f ms from workstation 1's report of the commit"
              % (ms(asked.group(1), listed.group(2)), ms(raised.group(2), listed.group(2))))
        pictures_ok = all(subprocess.run([sys.executable, CHECK_PNG, png]).returncode == 0
                          for png in (ws1_png, ws2_png, review_png))
        if a.docs and pictures_ok:
            docs = os.path.join(HERE, "control-room")
            os.makedirs(docs, exist_ok=True)
            for png in (ws1_png, ws2_png, review_png):
                small = os.path.join(docs, os.path.basename(png).replace("control-room-", ""))
                shrink(png, small, 2 / 3)
                print("%s: %d kB" % (small, os.path.getsize(small) // 1024))
        return 0 if pictures_ok and all(c == 0 for c in codes.values()) else 1
    finally:
        for p in procs:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
        subprocess.run(["bash", SERVER, "stop", sdir], capture_output=True)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
