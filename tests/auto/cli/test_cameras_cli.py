#!/usr/bin/env python3
"""vigil-cli cameras probe on real sources: the simulated station, an uncompressed AVI
written here, an image folder, an HTTP stream that stalls 2 s and then ends, and sources
that never answer (exit 2, one line naming them, no hang). Standard library only."""
import datetime
import http.server
import json
import os
import socket
import socketserver
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import zlib

CLI = sys.argv.pop(1)


def run(*args, timeout=60):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def chunk(fourcc, data):
    return fourcc + struct.pack("<I", len(data)) + data + (b"\0" if len(data) % 2 else b"")


def avi_bytes(width, height, fps, count):
    """An uncompressed 24-bit AVI of `count` flat frames; returns (bytes, offset of the first
    frame chunk, size of one frame chunk)."""
    row = (width * 3 + 3) & ~3
    size = row * height
    avih = struct.pack("<IIIIIIIIII4I", int(1e6 / fps), size * fps, 0, 0x10, count, 0, 1, size,
                       width, height, 0, 0, 0, 0)
    strh = struct.pack("<4s4sIHHIIIIIIIIhhhh", b"vids", b"DIB ", 0, 0, 0, 0, 1, fps, 0, count,
                       size, 0xFFFFFFFF, 0, 0, 0, width, height)
    strf = struct.pack("<IiiHHIIiiII", 40, width, height, 1, 24, 0, size, 0, 0, 0, 0)
    strl = chunk(b"LIST", b"strl" + chunk(b"strh", strh) + chunk(b"strf", strf))
    hdrl = chunk(b"LIST", b"hdrl" + chunk(b"avih", avih) + strl)
    frames = [chunk(b"00db", (bytes([(5 * i) % 256, 80, 120]) * width + b"\0" * (row - 3 * width)) * height)
              for i in range(count)]
    idx, offset = b"", 4
    for f in frames:
        idx += struct.pack("<4sIII", b"00db", 0x10, offset, size)
        offset += len(f)
    head = b"RIFF" + b"\0" * 4 + b"AVI " + hdrl
    movi_head = b"LIST" + struct.pack("<I", 4 + sum(map(len, frames))) + b"movi"
    data = head + movi_head + b"".join(frames) + chunk(b"idx1", idx)
    data = data[:4] + struct.pack("<I", len(data) - 8) + data[8:]
    return data, len(head) + len(movi_head), len(frames[0])


def png_bytes(width, height, grey):
    raw = b"".join(b"\0" + bytes([grey]) * (3 * width) for _ in range(height))
    def part(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return (b"\x89PNG\r\n\x1a\n" + part(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + part(b"IDAT", zlib.compress(raw)) + part(b"IEND", b""))


class QuietHandler(http.server.BaseHTTPRequestHandler):
    """A camera server whose viewer may hang up (the probe ends): not worth a traceback."""
    def handle(self):
        try:
            super().handle()
        except (BrokenPipeError, ConnectionResetError):
            pass

    def log_message(self, *args):
        pass


def parse_time(text):
    return datetime.datetime.strptime(text, "%Y-%m-%dT%H:%M:%S.%fZ")


class CamerasProbe(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def probe(self, *args, timeout=60):
        code, out, err = run("cameras", "probe", *args, "--json", timeout=timeout)
        self.assertEqual(code, 0, err)
        d = json.loads(out)
        for key in ("frames", "fps", "width", "height", "outages"):
            self.assertIn(key, d)
        return d

    def one_line_exit_2(self, *args, mentions=None, within=None):
        start = time.monotonic()
        code, out, err = run("cameras", "probe", *args)
        took = time.monotonic() - start
        self.assertEqual(code, 2, err)
        self.assertEqual(out, "")
        lines = [l for l in err.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, lines)
        if mentions:
            self.assertIn(mentions, lines[0])
        if within:
            self.assertLess(took, within)

    def test_the_simulated_station(self):
        d = self.probe("--source", "sim", "--seconds", "2")
        self.assertGreater(d["frames"], 1)
        self.assertEqual((d["width"], d["height"]), (640, 480))
        self.assertLessEqual(d["fps"], 15 * 1.02)
        self.assertIsNone(d["ended"])

    def test_a_video_file_at_its_frame_rate(self):
        path = os.path.join(self.tmp.name, "clip.avi")
        with open(path, "wb") as f:
            f.write(avi_bytes(64, 48, 15, 30)[0])
        d = self.probe("--source", path, "--seconds", "5")
        self.assertEqual(d["frames"], 30)
        self.assertEqual((d["width"], d["height"]), (64, 48))
        self.assertLessEqual(d["fps"], 15 * 1.02)  # paced as a camera would deliver, never faster
        self.assertGreater(d["fps"], 5)
        self.assertIn("ended after 30 frames", d["ended"])
        self.assertEqual(d["outages"], [])

    def test_an_image_folder(self):
        for i in range(4):
            with open(os.path.join(self.tmp.name, f"f{i}.png"), "wb") as f:
                f.write(png_bytes(20, 10, 40 * i))
        d = self.probe("--source", self.tmp.name, "--fps", "10", "--seconds", "3")
        self.assertEqual(d["frames"], 4)
        self.assertEqual((d["width"], d["height"]), (20, 10))
        self.assertLessEqual(d["fps"], 10 * 1.02)

    def test_a_stream_that_stalls_then_ends(self):
        data, first, step = avi_bytes(64, 48, 15, 75)

        class Stalling(QuietHandler):
            def do_GET(self):
                self.send_response(200)
                self.send_header("Content-Type", "video/x-msvideo")
                self.end_headers()
                self.wfile.write(data[:first])
                for i in range(75):
                    if i == 45:
                        time.sleep(2.0)  # the outage
                    self.wfile.write(data[first + i * step:first + (i + 1) * step])
                    self.wfile.flush()
                    time.sleep(1 / 15)
                self.wfile.write(data[first + 75 * step:])

        server = socketserver.TCPServer(("127.0.0.1", 0), Stalling)
        thread = threading.Thread(target=server.handle_request)  # one viewer, then the server is gone
        thread.start()
        try:
            d = self.probe("--source", f"http://127.0.0.1:{server.server_address[1]}/camera.avi",
                           "--seconds", "9")  # reads wait 5 s, longer than the stall
        finally:
            thread.join()
            server.server_close()
        print(json.dumps(d), file=sys.stderr)
        self.assertEqual(d["frames"], 75)
        self.assertLessEqual(d["fps"], 15 * 1.05)  # the rate while it delivered, outages left out
        self.assertGreater(d["fps"], 5)
        self.assertGreaterEqual(len(d["outages"]), 1)
        stall = d["outages"][0]
        self.assertIsNotNone(stall["end"])
        gap = (parse_time(stall["end"]) - parse_time(stall["start"])).total_seconds()
        self.assertGreater(gap, 1.5)
        self.assertLess(gap, 3.5)
        # After the last frame the server is gone: an outage that has not ended.
        self.assertEqual(len(d["outages"]), 2, d["outages"])
        self.assertIsNone(d["outages"][1]["end"])

    def test_a_stream_that_drops_is_reopened(self):
        data, first, step = avi_bytes(64, 48, 15, 60)
        viewers = []

        class Dropping(QuietHandler):
            def do_GET(self):
                viewers.append(time.monotonic())
                if len(viewers) > 1:
                    time.sleep(1.5)  # the camera takes its time to come back
                self.send_response(200)
                self.send_header("Content-Type", "video/x-msvideo")
                self.end_headers()
                self.wfile.write(data[:first])
                for i in range(30 if len(viewers) == 1 else 60):  # the first viewer is dropped
                    self.wfile.write(data[first + i * step:first + (i + 1) * step])
                    self.wfile.flush()
                    time.sleep(1 / 15)
                if len(viewers) > 1:
                    self.wfile.write(data[first + 60 * step:])

        server = socketserver.TCPServer(("127.0.0.1", 0), Dropping)
        thread = threading.Thread(target=lambda: [server.handle_request() for _ in range(2)])
        thread.start()
        try:
            d = self.probe("--source", f"http://127.0.0.1:{server.server_address[1]}/camera.avi",
                           "--seconds", "5")
        finally:
            thread.join(timeout=15)
            server.server_close()
        print(json.dumps(d), file=sys.stderr)
        self.assertGreaterEqual(d["reopened"], 1)
        self.assertGreater(d["frames"], 30)
        self.assertGreaterEqual(len(d["outages"]), 1)
        drop = d["outages"][0]
        self.assertIsNotNone(drop["end"])
        gap = (parse_time(drop["end"]) - parse_time(drop["start"])).total_seconds()
        self.assertGreater(gap, 1.0)
        self.assertLess(gap, 4.0)

    def test_a_stream_that_goes_silent_ends_on_time(self):
        data, first, step = avi_bytes(64, 48, 15, 40)
        hang_up = threading.Event()

        class Silent(QuietHandler):
            def do_GET(self):
                self.send_response(200)
                self.end_headers()
                self.wfile.write(data[:first + 20 * step])  # 20 frames, then not a word
                self.wfile.flush()
                hang_up.wait(30)

        server = socketserver.TCPServer(("127.0.0.1", 0), Silent)
        thread = threading.Thread(target=server.handle_request)
        thread.start()
        start = time.monotonic()
        try:
            d = self.probe("--source", f"http://127.0.0.1:{server.server_address[1]}/camera.avi",
                           "--seconds", "3", "--open-timeout", "1000")
        finally:
            took = time.monotonic() - start
            hang_up.set()
            thread.join()
            server.server_close()
        self.assertLess(took, 3 + 1 + 3)  # the probe, one wait for a frame, start-up
        self.assertEqual(d["frames"], 20)
        self.assertEqual(len(d["outages"]), 1)
        self.assertIsNone(d["outages"][0]["end"])

    def test_sources_that_never_answer(self):
        self.one_line_exit_2("--source", "rtsp://127.0.0.1:1/none", "--seconds", "1", "--open-timeout", "500",
                             mentions="rtsp://127.0.0.1:1/none", within=6)
        # A server that accepts and never says a word.
        silent = socket.socket()
        silent.bind(("127.0.0.1", 0))
        silent.listen(4)
        try:
            url = f"http://127.0.0.1:{silent.getsockname()[1]}/camera"
            self.one_line_exit_2("--source", url, "--seconds", "2", "--open-timeout", "1000",
                                 mentions=url, within=2 + 5)
        finally:
            silent.close()

    def test_bad_input(self):
        empty = os.path.join(self.tmp.name, "empty")
        os.mkdir(empty)
        self.one_line_exit_2("--source", "ftp://camera/1", mentions="unknown source kind")
        self.one_line_exit_2("--source", os.path.join(self.tmp.name, "no-such.avi"), mentions="no-such.avi")
        self.one_line_exit_2("--source", empty, mentions="holds no image")
        not_video = os.path.join(self.tmp.name, "notes.txt")
        with open(not_video, "w") as f:
            f.write("not a video\n")
        self.one_line_exit_2("--source", not_video, mentions="notes.txt")
        self.one_line_exit_2("--source", "sim", "--seconds", "0", mentions="1..3600")
        self.one_line_exit_2("--source", "sim", "--seconds", "3601", mentions="1..3600")
        self.one_line_exit_2("--source", "sim", "--min-gap", "0")
        self.one_line_exit_2("--seconds", "1")  # no --source
        self.one_line_exit_2("--source", "sim", "--scene", "no-such-scene")
        self.one_line_exit_2("--source", "57", "--seconds", "1", mentions="camera 57")


if __name__ == "__main__":
    unittest.main(verbosity=2)
