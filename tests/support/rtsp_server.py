#!/usr/bin/env python3
"""A real RTSP server for the IP camera tests and benches: GStreamer's RTSP server serving
the PNG frames of a folder (rendered by `vigil-cli render`), looped, as MJPEG over RTP at a
given rate, on 127.0.0.1.

    rtsp_server.py --frames DIR [--port 0] [--fps 15] [--path /cam]
    python3 tests/support/rtsp_server.py --frames /tmp/frames   # e.g. by hand

Prints one line `READY rtsp://127.0.0.1:PORT/PATH` on stdout once it listens (port 0: a
free one), then serves until SIGTERM or SIGINT. Tests start it with `RtspServer` (below) in a
`with` block, so that it is stopped even when a test fails."""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time


def serve(args):
    try:
        import gi
    except ImportError:  # run under a Python without PyGObject: hand over to one with it
        os.execv(python_with_gi(), [python_with_gi(), os.path.abspath(__file__), *sys.argv[1:]])
    gi.require_version("Gst", "1.0")
    gi.require_version("GstRtspServer", "1.0")
    from gi.repository import GLib, Gst, GstRtspServer

    links = args.frames if args.numbered else numbered_links(args.frames)
    Gst.init(None)
    launch = (f"( multifilesrc location={links}/frame%05d.png index=0 loop=true "
              f"caps=image/png,framerate={args.fps}/1 ! pngdec ! videoconvert ! "
              f"video/x-raw,format=I420 ! jpegenc quality=85 ! rtpjpegpay name=pay0 pt=96 )")
    server = GstRtspServer.RTSPServer()
    server.set_address("127.0.0.1")
    server.set_service(str(args.port))
    factory = GstRtspServer.RTSPMediaFactory()
    factory.set_launch(launch)
    factory.set_shared(True)
    server.get_mount_points().add_factory(args.path, factory)
    if server.attach(None) == 0:
        sys.exit(f"rtsp_server: cannot listen on 127.0.0.1:{args.port}")
    loop = GLib.MainLoop()
    for sig in (signal.SIGTERM, signal.SIGINT):
        GLib.unix_signal_add(GLib.PRIORITY_DEFAULT, sig, loop.quit)
    print(f"READY rtsp://127.0.0.1:{server.get_bound_port()}{args.path}", flush=True)
    try:
        loop.run()
    finally:
        if not args.numbered:
            remove_links(links)


def numbered_links(folder):
    """multifilesrc wants numbered names: the folder's PNG frames, in name order, linked
    into a new temporary folder."""
    frames = sorted(f for f in os.listdir(folder) if f.lower().endswith(".png"))
    if not frames:
        sys.exit(f"rtsp_server: no PNG frame in {folder}")
    links = tempfile.mkdtemp(prefix="vigil-rtsp-")
    for i, f in enumerate(frames):
        os.symlink(os.path.abspath(os.path.join(folder, f)), os.path.join(links, f"frame{i:05d}.png"))
    return links


def remove_links(links):
    for f in os.listdir(links):
        os.unlink(os.path.join(links, f))
    os.rmdir(links)


def python_with_gi():
    """An interpreter that has PyGObject: this one, or Debian's own (python3-gi installs
    there only, and a test may run under another Python)."""
    for candidate in (sys.executable, "/usr/bin/python3"):
        if candidate and os.path.exists(candidate) and subprocess.run(
                [candidate, "-c", "import gi"], capture_output=True).returncode == 0:
            return candidate
    raise RuntimeError("no Python with PyGObject (python3-gi): run packaging/install-deps.sh")


class RtspServer:
    """Starts the server as a child process; `url` once ready. Use in a `with` block: the
    server is killed on the way out, whatever happened. kill() and start() again (same
    port) make an outage."""

    def __init__(self, frames, port=0, fps=15, path="/cam"):
        self.frames, self.port, self.fps, self.path = frames, port, fps, path
        self.proc, self.url, self.links = None, None, None

    def start(self, timeout=15):
        if self.links is None:
            self.links = numbered_links(self.frames)
        self.proc = subprocess.Popen([python_with_gi(), os.path.abspath(__file__), "--numbered", "--frames", self.links,
                                      "--port", str(self.port), "--fps", str(self.fps), "--path", self.path],
                                     stdout=subprocess.PIPE, text=True)
        deadline = time.time() + timeout
        line = self.proc.stdout.readline()
        if not line.startswith("READY ") or time.time() > deadline:
            self.kill()
            raise RuntimeError(f"the RTSP server did not start: {line!r}")
        self.url = line.split()[1]
        self.port = int(self.url.rsplit(":", 1)[1].split("/")[0])  # keep the port for a restart
        return self

    def kill(self):
        if self.proc and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(timeout=10)
        if self.proc:
            self.proc.stdout.close()
        self.proc = None

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.kill()
        if self.links:
            remove_links(self.links)
            self.links = None
        return False


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", required=True)
    p.add_argument("--port", type=int, default=0)
    p.add_argument("--fps", type=int, default=15)
    p.add_argument("--path", default="/cam")
    p.add_argument("--numbered", action="store_true", help="--frames already holds frame00000.png ...")
    serve(p.parse_args())
