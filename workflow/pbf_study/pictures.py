"""Pictures of every layer (the render stage) and the contact sheet of all
layers (results/layers-pictures.png).

The render stage writes layer-NN/pictures/ with ParaView's pvbatch
(render_layer.py beside this file; $PBF_PVBATCH, or pvbatch on the PATH).
Debian's ParaView renders through X only (no EGL or OSMesa build): with
DISPLAY set it renders off screen on that display, without it in a
virtual X server (Xvfb). The cameras and
colour ranges come from the study, not from each layer's data, so that
the same pixel is the same place and the same colour the same value in
every layer.
"""
import json
import os
import shutil
import subprocess

from .bridge import read_dictionary
from .staging import StageError, run

PICTURES = ("bed-top.png", "bed-side.png", "melt-top.png", "melt-side.png")
IMAGE_SIZE = (900, 600)   # [px] width, height of every picture
SCALE_BAR_LENGTHS_UM = (10, 20, 50, 100, 200, 500, 1000)
# Fractions of a picture the study's window may fill: the colour bar takes
# the right of it, the caption the top, the scale bar the bottom.
WINDOW_WIDTH, WINDOW_HEIGHT, WINDOW_LEFT = 0.75, 0.70, 0.06
CAMERA_DISTANCE = 0.01    # [m] parallel projection: any distance beyond the window


def _frame(horizontal, vertical):
    """World height of the picture that frames a horizontal x vertical window."""
    aspect = IMAGE_SIZE[0] / IMAGE_SIZE[1]
    return max(horizontal / (WINDOW_WIDTH * aspect), vertical / WINDOW_HEIGHT)


def side_view_heights(geometry, layers):
    """The heights a side view shows: from a gap below the first floor to a
    gap above the last layer's blade, so that every layer's bed fits."""
    return geometry.platform(1) - geometry.gap, geometry.blade(layers) + geometry.gap


def views(geometry, layers):
    """Camera and scale bar of each picture, from the study's window.

    camera: focal point, position, view up, parallel scale (half the
    picture's height in metres); scale bar: its two end points [m]."""
    aspect = IMAGE_SIZE[0] / IMAGE_SIZE[1]
    length, width = geometry.length, geometry.width
    bar = max([b for b in SCALE_BAR_LENGTHS_UM if b <= 0.25 * length * 1e6] or SCALE_BAR_LENGTHS_UM[:1]) * 1e-6

    top_height = _frame(length, width)
    top_centre_x = (0.5 - WINDOW_LEFT) * aspect * top_height
    # The top views' scale bar lies above every layer's bed, never hidden.
    top_z = geometry.blade(layers) + geometry.gap
    top_bar_y = -(top_height - width) / 4
    top = {
        "camera": {"focalPoint": [top_centre_x, width / 2, top_z],
                   "position": [top_centre_x, width / 2, top_z + CAMERA_DISTANCE],
                   "viewUp": [0, 1, 0], "parallelScale": top_height / 2},
        "scaleBar": [[0, top_bar_y, top_z], [bar, top_bar_y, top_z]],
    }
    low, high = side_view_heights(geometry, layers)
    side_height = _frame(length, high - low)
    side_centre_x = (0.5 - WINDOW_LEFT) * aspect * side_height
    side_bar_z = low - (side_height - (high - low)) / 4
    in_front = -1e-6   # [m] the side views' scale bar, just before the window's near side y = 0
    side = {
        "camera": {"focalPoint": [side_centre_x, width / 2, (low + high) / 2],
                   "position": [side_centre_x, width / 2 - CAMERA_DISTANCE, (low + high) / 2],
                   "viewUp": [0, 0, 1], "parallelScale": side_height / 2},
        "scaleBar": [[0, in_front, side_bar_z], [bar, in_front, side_bar_z]],
    }
    return {"bed-top.png": top, "bed-side.png": side, "melt-top.png": top, "melt-side.png": side}


def pixel(view, point):
    """(column, row) of a point in a picture of `view` (row 0 at the top):
    where tests/study/check_pictures.py looks for what the picture shows."""
    camera = view["camera"]
    up = camera["viewUp"]
    towards = [f - p for f, p in zip(camera["focalPoint"], camera["position"])]
    right = [towards[1] * up[2] - towards[2] * up[1], towards[2] * up[0] - towards[0] * up[2],
             towards[0] * up[1] - towards[1] * up[0]]
    norm = sum(r * r for r in right) ** 0.5
    offset = [p - f for p, f in zip(point, camera["focalPoint"])]
    metres_per_pixel = 2 * camera["parallelScale"] / IMAGE_SIZE[1]
    column = IMAGE_SIZE[0] / 2 + sum(o * r for o, r in zip(offset, right)) / norm / metres_per_pixel
    row = IMAGE_SIZE[1] / 2 - sum(o * u for o, u in zip(offset, up)) / metres_per_pixel
    return column, row


# pvbatch's XOpenDisplay fails at times on a busy machine ("bad X server
# connection", SIGABRT), the cause not found. Measured here with the
# render of study.quick's layer 1 while other jobs ran: on Xvfb's display
# :0, 3 of 4 renders failed with pvbatch started in a loop beside them, 1
# of 4 with that loop's GPU probe off; on display :12, 1 of 6. The probe:
# ParaView's MPI start-up (Open MPI's hwloc) opens the X displays :0, :1,
# ... to look for GPUs, 57 connections a start (strace); HWLOC_COMPONENTS
# =-gl turns it off, and this machine has no GPU. A render that lost its
# display is started again.
DISPLAY_ATTEMPTS = 4


def _pvbatch_on_display(pvbatch, script, job, log, private_display=None):
    """pvbatch on the user's display (offscreen) or on our Xvfb's."""
    env = dict(os.environ, HWLOC_COMPONENTS="-gl")
    if private_display:
        env["DISPLAY"] = private_display
    command = [pvbatch] + ([] if private_display else ["--force-offscreen-rendering"]) + [script, job]
    for attempt in range(1, DISPLAY_ATTEMPTS + 1):
        try:
            run(command, log, env=env)
            return
        except StageError:
            with open(log, errors="replace") as out:
                lost_display = "bad X server connection" in out.read()
            if not lost_display or attempt == DISPLAY_ATTEMPTS:
                raise


def _pvbatch(script, job, log):
    """Runs pvbatch on script with the job: on the display, or in a private
    virtual X server (Xvfb picks a free display itself: two xvfb-run
    --auto-servernum started at once can take the same one). The server
    takes local clients only (-nolisten tcp) and has no access control
    (-ac): without -ac its host list refused pvbatch at times."""
    wanted = os.environ.get("PBF_PVBATCH", "pvbatch")
    pvbatch = shutil.which(wanted)
    if not pvbatch:
        raise StageError("pvbatch (ParaView's Python) not found: '%s' (PBF_PVBATCH, default pvbatch on the "
                         "PATH): install Debian's paraview and python3-paraview (etc/install-dependencies "
                         "installs them) or set PBF_PVBATCH to a ParaView's pvbatch" % wanted)
    if os.environ.get("DISPLAY"):
        _pvbatch_on_display(pvbatch, script, job, log)
        return
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        raise StageError("no X display (DISPLAY is unset) and no Xvfb: Debian's ParaView renders through X "
                         "only; install Debian's xvfb (etc/install-dependencies installs it) or run with "
                         "DISPLAY set")
    xvfb_log = log + "-Xvfb"
    read_end, write_end = os.pipe()
    with open(xvfb_log, "w") as out:
        server = subprocess.Popen([xvfb, "-displayfd", str(write_end), "-screen", "0", "1280x1024x24",
                                   "-nolisten", "tcp", "-ac"], pass_fds=(write_end,), stdout=out, stderr=out)
    os.close(write_end)
    try:
        with os.fdopen(read_end) as pipe:
            number = pipe.readline().strip()
        if not number:
            with open(xvfb_log, errors="replace") as out:
                raise StageError("Xvfb did not start (log: %s):\n%s" % (xvfb_log, out.read()[-2000:]))
        _pvbatch_on_display(pvbatch, script, job, log, private_display=":" + number)
    finally:
        server.terminate()
        server.wait()


def melting_temperature(metal, file):
    """Where the metal's liquid fraction reaches one half (meltingModel:
    linear from solidus to liquidus), as meltPoolDimensions counts a cell
    molten."""
    try:
        return (float(metal["solidus"]) + float(metal["liquidus"])) / 2
    except (KeyError, TypeError, ValueError):
        raise StageError("%s: the metal's solidus and liquidus are missing or not numbers" % file)


def render_layer(layer, tmp):
    """The layer's four pictures in the directory tmp."""
    study, geometry = layer.study, layer.geometry
    transport = layer.path("cfd", "constant", "transportProperties")
    metal = read_dictionary(transport).get("metal", {})
    if "boilingPoint" not in metal:
        raise StageError("%s: the metal has no boilingPoint (the top of the temperature colour bar)" % transport)
    pictures = views(geometry, study["layers"])
    os.makedirs(tmp)
    job = {
        "layer": layer.number,
        "particles": layer.path("dem", "particles.vtp"),
        "floor": layer.path("floor.stl"),
        "case": layer.path("cfd", "cfd.foam"),
        "out": tmp,
        "imageSize": list(IMAGE_SIZE),
        "window": [0.0, geometry.length, 0.0, geometry.width],
        "platformHeight": geometry.platform(layer.number),
        # An effective gap reaches about twice the set one where the
        # floor under the blade has sunk (README, quick study, layer 2).
        "heightRange_um": [0.0, 2 * geometry.gap * 1e6],
        "temperatureRange": [study["melt"]["initialTemperature"], float(metal["boilingPoint"])],
        "meltingTemperature": melting_temperature(metal, transport),
        "cameras": {name: view["camera"] for name, view in pictures.items()},
        "scaleBars": {name: view["scaleBar"] for name, view in pictures.items()},
    }
    job_file = os.path.join(tmp, "render-job.json")
    with open(job_file, "w") as file:
        json.dump(job, file, indent=1)
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "render_layer.py")
    _pvbatch(script, job_file, layer.log("render"))
    missing = [name for name in PICTURES if not os.path.isfile(os.path.join(tmp, name))]
    if missing:
        raise StageError("pvbatch wrote no %s (log: %s)" % (", ".join(missing), layer.log("render")))


def contact_sheet(file, layers):
    """All layers side by side, a column each, a row per picture, at half
    their size (each picture's caption names its layer). A picture that is
    missing or unreadable (its render failed) is a grey tile."""
    import matplotlib.image
    import numpy

    missing = numpy.full((IMAGE_SIZE[1] // 2, IMAGE_SIZE[0] // 2, 3), 0.85)
    columns = []
    for layer in layers:
        tiles = []
        for name in PICTURES:
            try:
                rgb = matplotlib.image.imread(layer.path("pictures", name))[:, :, :3]
            except (OSError, ValueError):
                tiles.append(missing)
                continue
            if rgb.shape[:2] != (IMAGE_SIZE[1], IMAGE_SIZE[0]):
                tiles.append(missing)
                continue
            # the mean of each 2 x 2 block of pixels
            tiles.append(rgb.reshape(IMAGE_SIZE[1] // 2, 2, IMAGE_SIZE[0] // 2, 2, 3).mean(axis=(1, 3)))
        columns.append(numpy.concatenate(tiles, axis=0))
    gutter = numpy.full((columns[0].shape[0], 4, 3), 0.5)
    sheet = numpy.concatenate([part for column in columns for part in (column, gutter)][:-1], axis=1)
    matplotlib.image.imsave(file, numpy.clip(sheet, 0, 1))
