#!/usr/bin/env python3
"""vigil-cli cameras probe against a real RTSP server (GStreamer's, tests/support/rtsp_server.py)
serving 1280x720 frames rendered by the simulator at 15 fps: frames and size, and, when the
server is killed and started again on the same port, one outage whose start is within 1 s of
the kill and which ends (the camera back on its own) within 5 s of the server's return."""
import datetime
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest

CLI = sys.argv.pop(1)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from rtsp_server import RtspServer  # noqa: E402


def parse_time(text):
    return datetime.datetime.strptime(text, "%Y-%m-%dT%H:%M:%S.%fZ").replace(tzinfo=datetime.timezone.utc)


class RtspProbe(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.frames = os.path.join(cls.tmp.name, "frames")
        os.mkdir(cls.frames)
        out = os.path.join(cls.tmp.name, "render")  # one picture of the station, looped
        subprocess.run([CLI, "render", "--scene", "station", "--width", "1280", "--height", "720",
                        "--out", out], check=True, capture_output=True, timeout=120)
        os.rename(os.path.join(out, "ambient.png"), os.path.join(cls.frames, "f0.png"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def probe(self, url, seconds):
        p = subprocess.run([CLI, "cameras", "probe", "--source", url, "--seconds", str(seconds),
                            "--open-timeout", "3000", "--json"], capture_output=True, text=True,
                           timeout=seconds + 30)
        self.assertEqual(p.returncode, 0, p.stderr)
        return json.loads(p.stdout)

    def test_the_server_dies_and_comes_back(self):
        with RtspServer(self.frames, fps=15) as server:
            result = {}
            probing = threading.Thread(target=lambda: result.update(self.probe(server.url, 12)))
            probing.start()
            time.sleep(4)  # the probe opens the stream and gets frames
            server.kill()
            killed = datetime.datetime.now(datetime.timezone.utc)
            time.sleep(2)
            server.start()
            back = datetime.datetime.now(datetime.timezone.utc)
            probing.join()
        self.assertEqual((result["width"], result["height"]), (1280, 720))
        self.assertGreater(result["frames"], 60)  # 4 s before the kill and some after the return
        self.assertEqual(len(result["outages"]), 1, result)
        outage = result["outages"][0]
        self.assertIsNotNone(outage["end"], "the camera came back on its own")
        start, end = parse_time(outage["start"]), parse_time(outage["end"])
        print(f"outage start {(start - killed).total_seconds():+.2f} s from the kill, "
              f"end {(end - back).total_seconds():+.2f} s from the server's return")
        self.assertLess(abs((start - killed).total_seconds()), 1.0)
        self.assertGreaterEqual((end - back).total_seconds(), -0.5)
        self.assertLessEqual((end - back).total_seconds(), 5.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
