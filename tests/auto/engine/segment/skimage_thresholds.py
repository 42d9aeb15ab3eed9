#!/usr/bin/env python3
"""Reference thresholds from scikit-image for tst_threshold_skimage (engine/segment).

  skimage_thresholds.py --export DIR   writes real 8-bit grey images from skimage.data (and
                                       each channel of its colour images) as PNG into DIR and
                                       prints their paths as a JSON list
  skimage_thresholds.py FILE...        prints {FILE: {method: threshold or null}} for otsu, li,
                                       yen, isodata, mean, minimum, triangle, and
                                       li_converged (li iterated to tolerance 1e-6),
                                       imagej_li, imagej_minimum (ImageJ's algorithm
                                       transcribed independently in numpy)

Thresholds are scikit-image's own values (floats for li and mean; foreground = image > t).
Exit 3 when scikit-image is missing, so the test can skip.
"""
import json
import os
import sys

try:
    import numpy as np
    import imageio
    import skimage
    import skimage.data
    import skimage.filters as f
except ImportError as e:  # pragma: no cover
    print(f"scikit-image not available: {e}", file=sys.stderr)
    sys.exit(3)

GREY = ["camera", "coins", "moon", "page", "text", "brick", "grass", "gravel"]
COLOUR = ["astronaut", "chelsea", "coffee", "rocket"]


def export(folder):
    os.makedirs(folder, exist_ok=True)
    paths = []
    for name in GREY:
        path = os.path.join(folder, f"real_{name}.png")
        imageio.imwrite(path, getattr(skimage.data, name)().astype(np.uint8))
        paths.append(path)
    for name in COLOUR:
        rgb = getattr(skimage.data, name)()
        for k, channel in enumerate("rgb"):
            path = os.path.join(folder, f"real_{name}_{channel}.png")
            imageio.imwrite(path, np.ascontiguousarray(rgb[:, :, k]).astype(np.uint8))
            paths.append(path)
    print(json.dumps(paths))


def imagej_minimum(h):
    """ImageJ's Minimum, transcribed independently (3-point means, zeros outside, until two
    strict maxima; then the first i >= 1 with h[i-1] > h[i] <= h[i+1])."""
    h = h.astype(float)
    top = max(i for i in range(256) if h[i] > 0)

    def modes(y):
        return [k for k in range(1, 255) if y[k - 1] < y[k] and y[k + 1] < y[k]]
    for _ in range(10000):
        if len(modes(h)) == 2:
            break
        t = h.copy()
        t[1:255] = (h[:-2] + h[1:-1] + h[2:]) / 3
        t[0], t[255] = (h[0] + h[1]) / 3, (h[254] + h[255]) / 3
        h = t
    else:
        return 0
    return next((i for i in range(1, top) if h[i - 1] > h[i] and h[i + 1] >= h[i]), 0)


def imagej_li(h):
    """ImageJ's Li: integer-rounded iterates, background <= T, stop at |new - old| <= 0.5."""
    levels = np.arange(256)
    new = float((levels * h).sum() / h.sum())
    while True:
        old = new
        t = int(old + 0.5)
        b, o = h[: t + 1], h[t + 1:]
        mb = (levels[: t + 1] * b).sum() / b.sum() if b.sum() else 0.0
        mo = (levels[t + 1:] * o).sum() / o.sum() if o.sum() else 0.0
        x = (mb - mo) / (np.log(mb) - np.log(mo))
        new = float(int(x - 0.5) if x < -2.220446049250313e-16 else int(x + 0.5))
        if abs(new - old) <= 0.5:
            return t


def reference(path):
    image = np.asarray(imageio.imread(path))
    if image.ndim == 3:
        image = image[:, :, 0]
    image = image.astype(np.uint8)
    out = {"skimage": skimage.__version__}
    hist = np.bincount(image.ravel(), minlength=256).astype(float)
    out["imagej_minimum"] = float(imagej_minimum(hist))
    out["imagej_li"] = float(imagej_li(hist))
    for name, fn in [("otsu", f.threshold_otsu), ("li", f.threshold_li), ("yen", f.threshold_yen),
                     ("isodata", f.threshold_isodata), ("mean", f.threshold_mean),
                     ("minimum", f.threshold_minimum), ("triangle", f.threshold_triangle),
                     ("li_converged", lambda im: f.threshold_li(im, tolerance=1e-6))]:
        try:
            out[name] = float(fn(image))
        except Exception:  # minimum raises when the histogram never becomes bimodal
            out[name] = None
    return out


def main(argv):
    if len(argv) == 3 and argv[1] == "--export":
        export(argv[2])
        return 0
    print(json.dumps({path: reference(path) for path in argv[1:]}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
