#!/usr/bin/env python3
"""A real RTSP server for the IP camera tests and benches: GStreamer's RTSP server serving
the PNG frames of a folder (rendered by `vigil-cli render`), in name order and looped, as
MJPEG over RTP at a given rate, on 127.0.0.1.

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
import time


def serve(args):
    try:
        import gi
    except ImportError:  # run under a Python without PyGObject: hand over to one with it
        os.execv(python_with_gi(), [python_with_gi(), os.path.abspath(__file__), *sys.argv[1:]])
    gi.require_version("Gst", "1.0")
    gi.require_version("GstRtspServer", "1.0")
    from gi.repository import GLib, Gst, GstRtspServer

    Gst.init(None)
    frames = [jpeg(Gst, os.path.join(args.frames, f))
              for f in sorted(os.listdir(args.frames)) if f.lower().endswith(".png")]
    if not frames:
        sys.exit(f"rtsp_server: no PNG frame in {args.frames}")
    sizes = {(w, h) for _, w, h in frames}
    if len(sizes) != 1:
        sys.exit(f"rtsp_server: the frames in {args.frames} differ in size: {sorted(sizes)}")
    (width, height), = sizes
    # Encoded once: serving costs no decoding, so the rate holds on a busy machine. appsrc
    # stamps frame i at i/fps; the server's sinks pace on those stamps.
    launch = (f"( appsrc name=src format=time "
              f"caps=image/jpeg,width={width},height={height},framerate={args.fps}/1 "
              f"! rtpjpegpay name=pay0 pt=96 )")
    period = Gst.SECOND // args.fps

    def configure(_factory, media):
        src = media.get_element().get_child_by_name("src")
        state = {"i": 0}

        def need_data(appsrc, _length):
            data = frames[state["i"] % len(frames)][0]
            buf = Gst.Buffer.new_wrapped(data)
            buf.pts = state["i"] * period
            buf.duration = period
            state["i"] += 1
            appsrc.emit("push-buffer", buf)

        src.connect("need-data", need_data)

    server = GstRtspServer.RTSPServer()
    server.set_address("127.0.0.1")
    server.set_service(str(args.port))
    factory = GstRtspServer.RTSPMediaFactory()
    factory.set_launch(launch)
    factory.set_shared(True)
    factory.connect("media-configure", configure)
    server.get_mount_points().add_factory(args.path, factory)
    if server.attach(None) == 0:
        sys.exit(f"rtsp_server: cannot listen on 127.0.0.1:{args.port}")
    loop = GLib.MainLoop()
    for sig in (signal.SIGTERM, signal.SIGINT):
        GLib.unix_signal_add(GLib.PRIORITY_DEFAULT, sig, loop.quit)
    print(f"READY rtsp://127.0.0.1:{server.get_bound_port()}{args.path}", flush=True)
    loop.run()


def jpeg(Gst, png):
    """The PNG file as JPEG bytes, with its width and height (GStreamer's decoder and
    encoder)."""
    pipeline = Gst.parse_launch(f'filesrc location="{png}" ! pngdec ! videoconvert ! video/x-raw,format=I420 ! '
                                "jpegenc quality=85 ! appsink name=out sync=false")
    pipeline.set_state(Gst.State.PLAYING)
    sample = pipeline.get_by_name("out").emit("pull-sample")
    pipeline.set_state(Gst.State.NULL)
    if sample is None:
        sys.exit(f"rtsp_server: cannot read {png}")
    structure = sample.get_caps().get_structure(0)
    ok, info = sample.get_buffer().map(Gst.MapFlags.READ)
    data = bytes(info.data)
    sample.get_buffer().unmap(info)
    return data, structure.get_value("width"), structure.get_value("height")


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
        self.proc, self.url = None, None

    def start(self, timeout=15):
        self.proc = subprocess.Popen([python_with_gi(), os.path.abspath(__file__), "--frames", self.frames,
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
        return False


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", required=True)
    p.add_argument("--port", type=int, default=0)
    p.add_argument("--fps", type=int, default=15)
    p.add_argument("--path", default="/cam")
    serve(p.parse_args())
