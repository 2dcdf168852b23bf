#!/usr/bin/python3
"""Checks the pictures of a finished study (tests/study/quick_study.sh).

1. Every layer has bed-top, bed-side, melt-top and melt-side.png of the
   size pictures.py sets, and results/layers-pictures.png is the contact
   sheet of all layers (a half-size column per layer, 4 px between).
2. No picture is blank: inside the study's window (where the cameras of
   pictures.py put it, so the colour bar and the captions do not count)
   it has at least 20 distinct colours; a flat grey floor, a white
   background or one flat colour would have one.
3. The particles are where the dump has them: at the pixel of every
   particle centre over the window, bed-top.png shows the colour map
   (saturated), and every pixel of the window farther than the largest
   radius plus 2 px from all particle centres shows the grey floor
   (unsaturated). A camera off by a particle radius, a particle left out
   or drawn where there is none fails.
4. The melted region is marked: melt-top.png has its cyan edge where the
   layer's tracks melted (tracks.csv: depth > 0), at least the length of
   one track in pixels.
"""
import csv
import json
import os
import sys

import matplotlib.image
import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from check_study import particle_rows  # noqa: E402  (this script's folder)
from pbf_study.geometry import Geometry  # noqa: E402
from pbf_study.pictures import IMAGE_SIZE, PICTURES, pixel, side_view_heights, views  # noqa: E402

SATURATED = 0.1     # max - min of R, G, B: the colour maps' colours are above, greys 0
DISTINCT_COLOURS = 20
GREY = 0.02         # shaded grey floor, anti-aliased: max - min of R, G, B below this


def saturation(rgb):
    return rgb.max(axis=-1) - rgb.min(axis=-1)


def window_pixels(view, corners):
    """Column and row ranges of the window, 2 px inside its edges."""
    columns, rows = zip(*(pixel(view, corner) for corner in corners))
    return (int(numpy.ceil(min(columns))) + 2, int(numpy.floor(max(columns))) - 2,
            int(numpy.ceil(min(rows))) + 2, int(numpy.floor(max(rows))) - 2)


def main(study_directory, layers):
    failures = []

    def check(ok, what):
        print("%-80s %s" % (what, "ok" if ok else "FAILED"))
        if not ok:
            failures.append(what)

    with open(os.path.join(study_directory, "parameters-run.json")) as file:
        study = json.load(file)
    geometry = Geometry(study, os.path.join(study_directory, "system", "studyDict"))
    pictures = views(geometry, layers)
    length, width = geometry.length, geometry.width
    low, high = side_view_heights(geometry, layers)
    corners = {
        "top": [(0, 0, 0), (length, width, 0)],
        "side": [(0, 0, low), (length, 0, high)],
    }
    with open(os.path.join(study_directory, "results", "tracks.csv")) as file:
        tracks = list(csv.DictReader(file))

    for k in range(1, layers + 1):
        layer = os.path.join(study_directory, "layer-%02d" % k)
        images = {}
        for name in PICTURES:
            file = os.path.join(layer, "pictures", name)
            if not os.path.isfile(file):
                check(False, "%s exists" % file)
                continue
            rgb = matplotlib.image.imread(file)[:, :, :3]
            images[name] = rgb
            check(rgb.shape[:2] == (IMAGE_SIZE[1], IMAGE_SIZE[0]),
                  "layer %d %s: %d x %d px (expected %d x %d)" % (k, name, rgb.shape[1], rgb.shape[0], *IMAGE_SIZE))
            c0, c1, r0, r1 = window_pixels(pictures[name], corners["top" if "top" in name else "side"])
            window = rgb[r0:r1 + 1, c0:c1 + 1].reshape(-1, 3)
            distinct = len(numpy.unique(numpy.round(window * 255).astype(int), axis=0))
            check(distinct >= DISTINCT_COLOURS,
                  "layer %d %s: %d distinct colours in the window (at least %d)" % (k, name, distinct, DISTINCT_COLOURS))
        if "bed-top.png" in images:
            rgb = images["bed-top.png"]
            view = pictures["bed-top.png"]
            over = [(p["x"], p["y"], p["z"], p["radius"])
                    for p in particle_rows(os.path.join(layer, "dem", "particles.dump"))
                    if 0 <= p["x"] <= length and 0 <= p["y"] <= width]
            centres = [pixel(view, p[:3]) for p in over]
            shown = [saturation(rgb[int(round(row)), int(round(column))]) > SATURATED for column, row in centres]
            check(over and all(shown), "layer %d bed-top.png: the colour map at the centres of all %d particles "
                  "over the window (%d shown)" % (k, len(over), sum(shown)))
            metres_per_pixel = 2 * view["camera"]["parallelScale"] / IMAGE_SIZE[1]
            reach = max(p[3] for p in over) / metres_per_pixel + 2
            c0, c1, r0, r1 = window_pixels(view, corners["top"])
            rows, columns = numpy.mgrid[r0:r1 + 1, c0:c1 + 1]
            free = numpy.ones(rows.shape, dtype=bool)
            for column, row in centres:
                free &= (rows - row) ** 2 + (columns - column) ** 2 > reach ** 2
            floor_grey = saturation(rgb[r0:r1 + 1, c0:c1 + 1])[free] < GREY
            check(free.any() and floor_grey.all(), "layer %d bed-top.png: the grey floor at all %d pixels away from "
                  "every particle (%d grey)" % (k, free.sum(), floor_grey.sum()))
        if "melt-top.png" in images:
            rgb = images["melt-top.png"]
            cyan = (rgb[:, :, 0] < 0.3) & (rgb[:, :, 1] > 0.6) & (rgb[:, :, 2] > 0.7)
            melted = [t for t in tracks if int(t["layer"]) == k and float(t["depth_m"] or 0) > 0]
            metres_per_pixel = 2 * pictures["melt-top.png"]["camera"]["parallelScale"] / IMAGE_SIZE[1]
            track_pixels = study["laser"]["trackLength"] / metres_per_pixel
            check(melted and cyan.sum() >= track_pixels,
                  "layer %d melt-top.png: %d px of the melted region's edge (%d tracks melted; at least %.0f px)"
                  % (k, cyan.sum(), len(melted), track_pixels))

    sheet_file = os.path.join(study_directory, "results", "layers-pictures.png")
    if os.path.isfile(sheet_file):
        sheet = matplotlib.image.imread(sheet_file)
        expected = (len(PICTURES) * (IMAGE_SIZE[1] // 2), layers * (IMAGE_SIZE[0] // 2) + 4 * (layers - 1))
        check(sheet.shape[:2] == expected, "results/layers-pictures.png: %d x %d px (expected %d x %d)"
              % (sheet.shape[1], sheet.shape[0], expected[1], expected[0]))
    else:
        check(False, "%s exists" % sheet_file)
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2])))
