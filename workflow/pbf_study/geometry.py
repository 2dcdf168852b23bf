"""Where each layer lies: one set of coordinates for DEM and CFD (design.md:
x raking and scanning, y across and periodic, z up, SI units).

The platform of layer 1 is at z = 0 on a solid plate `substrate` thick.
"Lowering the platform by one layer thickness" is, in the part's frame,
raising the nominal layer top by it: layer k's nominal top is
(k - 1) * layerThickness and its blade edge `gap` above that. Every layer's
CFD window has the same columns (x, y, cell size) and the same bottom, and
reaches `gasAbove` over the blade: so the previous layer's final metal
field is the lowest cells of the next layer's window, cell for cell
(surface-bridge voxelise --solid-below).
"""
import math

from .study_dict import StudyDictError


def whole_cells(value, cell_size, name, file):
    cells = value / cell_size
    if abs(cells - round(cells)) > 1e-6:
        raise StudyDictError("%s: %s = %g m is not a whole number of cells of "
                             "mesh/cellSize = %g m: change either" % (file, name, value, cell_size))
    return int(round(cells))


class Geometry:
    def __init__(self, study, file):
        self.cell_size = h = study["mesh"]["cellSize"]
        domain = study["domain"]
        self.length_cells = whole_cells(domain["length"], h, "domain/length", file)
        self.width_cells = whole_cells(domain["width"], h, "domain/width", file)
        self.substrate_cells = whole_cells(domain["substrate"], h, "domain/substrate", file)
        self.layer_cells = whole_cells(study["layerThickness"], h, "layerThickness", file)
        self.gap = study["raking"]["gap"]
        # Cells from the nominal layer top to the window top, rounded up.
        self.above_cells = int(math.ceil((self.gap + domain["gasAbove"]) / h - 1e-9))
        self.grading = study["mesh"]["grading"]

    def z(self, cells):
        return cells * self.cell_size

    @property
    def length(self):
        return self.z(self.length_cells)

    @property
    def width(self):
        return self.z(self.width_cells)

    @property
    def bottom(self):
        return -self.z(self.substrate_cells)

    def platform(self, layer):
        """Nominal top of the layers below layer `layer` (1-based)."""
        return self.z((layer - 1) * self.layer_cells)

    def blade(self, layer):
        return self.platform(layer) + self.gap

    def cfd_bounds(self, layer):
        top = self.z((layer - 1) * self.layer_cells + self.above_cells)
        return (0.0, self.length, 0.0, self.width, self.bottom, top)


    def uniform_band(self, layer):
        """The z range of uniform cells of layer `layer`'s window, or None if
        it is uniform throughout: from grading/belowFloor under its floor to
        grading/aboveBlade over its blade, each rounded out to whole cells
        (the bridge clips it to the window)."""
        if self.grading is None:
            return None
        below = int(math.ceil(self.grading["belowFloor"] / self.cell_size - 1e-9))
        above = int(math.ceil((self.gap + self.grading["aboveBlade"]) / self.cell_size - 1e-9))
        floor = (layer - 1) * self.layer_cells
        return (self.z(floor - below), self.z(floor + above))


def number(value):
    """Text of a coordinate without binary noise (9e-4, not 0.0009000000000000001)."""
    return "%.12g" % value
