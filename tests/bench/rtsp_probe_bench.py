#!/usr/bin/env python3
"""The IP camera's frame rate over a real RTSP stream (a measurement, not a test): GStreamer's
RTSP server (tests/support/rtsp_server.py) serves 1280x720 frames of the simulated station at
15 fps on 127.0.0.1, and `vigil-cli cameras probe` reads it through the OpenCV source for
--seconds (default 60). Prints the probe's JSON and the frames per second received.

    python3 tests/bench/rtsp_probe_bench.py build/release/app/vigil-cli [--seconds 60]"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rtsp_server import RtspServer  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cli")
    p.add_argument("--seconds", type=int, default=60)
    p.add_argument("--fps", type=int, default=15)
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        frames = os.path.join(tmp, "frames")
        os.mkdir(frames)
        for i, t in enumerate(("0", "0.5", "1")):
            out = os.path.join(tmp, f"r{i}")
            subprocess.run([args.cli, "render", "--scene", "station", "--width", "1280", "--height", "720",
                            "--time", t, "--out", out], check=True, capture_output=True)
            os.rename(os.path.join(out, "ambient.png"), os.path.join(frames, f"f{i}.png"))
        with RtspServer(frames, fps=args.fps) as server:
            probe = subprocess.run([args.cli, "cameras", "probe", "--source", server.url, "--seconds",
                                    str(args.seconds), "--json"], capture_output=True, text=True)
    if probe.returncode != 0:
        sys.exit(probe.stderr.strip())
    d = json.loads(probe.stdout)
    print(json.dumps(d))
    print(f"{d['width']}x{d['height']}: {d['frames']} frames in {d['seconds']:.1f} s = "
          f"{d['frames'] / d['seconds']:.2f} fps received (probe's rate between frames {d['fps']:.2f}); "
          f"{len(d['outages'])} outage(s); served at {args.fps} fps")


if __name__ == "__main__":
    main()
