"""Pictures of one layer with ParaView: pvbatch render_layer.py JOB.json

JOB.json (written by pictures.py, which runs this script) gives the input
files, the output directory, the cameras, the colour ranges and the
melting temperature. Writes bed-top.png and bed-side.png (the raked
particles as spheres of their own radii, coloured by their height above
the floor, on the floor surface) and melt-top.png and melt-side.png (the
metal surface alpha.metal = 0.5 at the melt's last time, coloured by the
peak temperature each point reached, the melted region outlined where the
peak reached the melting temperature). Every picture has a colour bar and
a scale bar; the cameras and colour ranges are the study's, the same for
every layer, so that pictures of layers compare.
"""
import json
import os
import sys

from paraview import simple as pv
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import reference, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellLocator, vtkPolyData
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
import numpy

MICROMETRES = 1e6
BLACK = [0.0, 0.0, 0.0]
FLOOR_GREY = [0.72, 0.72, 0.72]
MELTED_EDGE = [0.0, 0.9, 1.0]   # cyan: apart from every colour of the temperature map


def fail(message):
    print("render_layer: error: " + message, file=sys.stderr)
    sys.exit(1)


def read_vtk(reader_class, file, remedy):
    if not os.path.isfile(file):
        fail("%s is missing: %s" % (file, remedy))
    reader = reader_class()
    reader.SetFileName(file)
    reader.Update()
    return reader.GetOutput()


def particles_over_floor(job):
    """The particles whose centres lie over the window, with the height of
    each centre above the floor under it [um] (along the vertical through
    the floor surface; the layer's nominal platform where the floor has a
    hole), and the floor surface."""
    dump = os.path.join(os.path.dirname(job["particles"]), "particles.dump")
    particles = read_vtk(vtkXMLPolyDataReader, job["particles"],
                         "write it again: surface-bridge particles-vtp --dump %s --out %s" % (dump, job["particles"]))
    floor = read_vtk(vtkSTLReader, job["floor"], "the layer's floor stage writes it")
    if floor.GetNumberOfCells() == 0:
        fail("%s has no triangles: remove it and run Allrun again" % job["floor"])
    locator = vtkCellLocator()
    locator.SetDataSet(floor)
    locator.BuildLocator()
    below, above = floor.GetBounds()[4] - 1.0, floor.GetBounds()[5] + 1.0

    def floor_height(x, y):
        hit, parametric, distance, sub_id = [0.0] * 3, [0.0] * 3, reference(0.0), reference(0)
        crossed = locator.IntersectWithLine([x, y, above], [x, y, below], 1e-12, distance, hit, parametric, sub_id)
        return hit[2] if crossed else job["platformHeight"]

    if particles.GetNumberOfPoints():
        centres = vtk_to_numpy(particles.GetPoints().GetData())
        radii = vtk_to_numpy(particles.GetPointData().GetArray("radius"))
    else:
        centres, radii = numpy.zeros((0, 3)), numpy.zeros(0)
    x_min, x_max, y_min, y_max = job["window"]
    inside = ((centres[:, 0] >= x_min) & (centres[:, 0] <= x_max)
              & (centres[:, 1] >= y_min) & (centres[:, 1] <= y_max))
    centres = centres[inside]
    arrays = {
        "radius": radii[inside],
        "heightAboveFloor_um": numpy.array([(z - floor_height(x, y)) * MICROMETRES for x, y, z in centres]),
    }
    bed = vtkPolyData()
    bed.SetPoints(vtkPoints())
    bed.GetPoints().SetData(numpy_to_vtk(numpy.ascontiguousarray(centres), deep=True))
    for name, values in arrays.items():
        array = numpy_to_vtk(numpy.ascontiguousarray(values, dtype=float), deep=True)
        array.SetName(name)
        bed.GetPointData().AddArray(array)
    return bed, floor


def producer(data):
    source = pv.TrivialProducer()
    source.GetClientSideObject().SetOutput(data)
    return source


def new_view(job):
    """The one view of every picture (each render window costs about a second to set up)."""
    view = pv.CreateView("RenderView")
    view.ViewSize = job["imageSize"]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.CameraParallelProjection = 1
    # The light kit's lights white, not warm and cool: a grey floor stays
    # grey and the colours are the colour map's.
    view.KeyLightWarmth = view.FillLightWarmth = view.BackLightWarmth = view.HeadLightWarmth = 0.5
    return view


def colour_bar(view, display, array, preset, value_range, title):
    """Colours display by the point array over the study's fixed range."""
    pv.ColorBy(display, ("POINTS", array))
    lookup = pv.GetColorTransferFunction(array)
    lookup.AutomaticRescaleRangeMode = "Never"
    lookup.ApplyPreset(preset, True)
    lookup.RescaleTransferFunction(*value_range)
    bar = pv.GetScalarBar(lookup, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = BLACK
    bar.TitleFontSize = 14
    bar.LabelFontSize = 13
    bar.RangeLabelFormat = "%.0f"
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [0.87, 0.15]
    bar.ScalarBarLength = 0.7
    display.SetScalarBarVisibility(view, True)


def solid_colour(display, colour):
    display.ColorArrayName = ["POINTS", ""]
    display.AmbientColor = display.DiffuseColor = colour


class Annotations:
    """The caption and the scale bar of the pictures."""

    def __init__(self, view):
        self.view = view
        self.caption = pv.Text()
        caption = pv.Show(self.caption, view)
        caption.Color = BLACK
        caption.FontSize = 14
        caption.WindowLocation = "Upper Left Corner"
        self.ruler = pv.Ruler()
        ruler = pv.Show(self.ruler, view)
        ruler.Scale = MICROMETRES
        ruler.LabelFormat = "%.0f \u00b5m"
        ruler.Color = ruler.AxisColor = BLACK
        ruler.AxisLineWidth = 3
        ruler.FontSize = 14
        self.ruler_display = ruler

    def save(self, job, picture, caption):
        """Writes the picture with the study's camera, caption and scale bar."""
        start, end = job["scaleBars"][picture]
        self.ruler.Point1, self.ruler.Point2 = start, end
        self.ruler_display.Graduation = (end[0] - start[0]) / 2
        self.ruler_display.NumberOfTicks = 3
        self.caption.Text = caption
        camera = job["cameras"][picture]
        view = self.view
        # A view's first render fits its camera to the data: the study's camera after it.
        pv.Render(view)
        view.CameraFocalPoint = camera["focalPoint"]
        view.CameraPosition = camera["position"]
        view.CameraViewUp = camera["viewUp"]
        view.CameraParallelScale = camera["parallelScale"]
        file = os.path.join(job["out"], picture)
        if not pv.SaveScreenshot(file, view, ImageResolution=job["imageSize"], TransparentBackground=0):
            fail("could not write %s (is the disk full?)" % file)


def bed_pictures(job, view, annotations):
    particles, floor = particles_over_floor(job)
    floor_source = producer(floor)
    solid_colour(pv.Show(floor_source, view), FLOOR_GREY)
    spheres = pv.Glyph(Input=producer(particles), GlyphType="Sphere")
    spheres.GlyphType.ThetaResolution = 16
    spheres.GlyphType.PhiResolution = 12
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0   # the glyph sphere has radius 0.5
    spheres.GlyphMode = "All Points"
    spheres_display = pv.Show(spheres, view)
    colour_bar(view, spheres_display, "heightAboveFloor_um", "Viridis (matplotlib)", job["heightRange_um"],
               "particle centre\nabove floor [\u00b5m]")
    caption = "layer %d: raked bed, %d particles over the platform" % (job["layer"], particles.GetNumberOfPoints())
    for picture in ("bed-top.png", "bed-side.png"):
        annotations.save(job, picture, caption)
    spheres_display.SetScalarBarVisibility(view, False)
    pv.Hide(spheres, view)
    pv.Hide(floor_source, view)


def melt_pictures(job, view, annotations):
    case = job["case"]
    if not os.path.isfile(case):
        fail("%s is missing: the layer's cfd stage did not finish" % case)
    reader = pv.OpenFOAMReader(FileName=case)
    reader.MeshRegions = ["internalMesh"]
    reader.UpdatePipelineInformation()
    available = reader.GetProperty("CellArrayInfo")[::2]
    for field in ("alpha.metal", "peakTemperature"):
        if field not in available:
            fail("%s: no field %s at the melt's times (fields: %s); meltPoolFoam writes peakTemperature "
                 "since issue 17: rebuild (etc/build) and run this layer's cfd stage again"
                 % (os.path.dirname(case), field, ", ".join(available)))
    reader.CellArrays = ["alpha.metal", "peakTemperature"]
    last = reader.TimestepValues[-1] if reader.TimestepValues else 0.0
    view.ViewTime = last
    surface = pv.Contour(Input=reader, ContourBy=["POINTS", "alpha.metal"], Isosurfaces=[0.5])
    melted = pv.Contour(Input=surface, ContourBy=["POINTS", "peakTemperature"],
                        Isosurfaces=[job["meltingTemperature"]])
    surface_display = pv.Show(surface, view)
    colour_bar(view, surface_display, "peakTemperature", "Inferno (matplotlib)", job["temperatureRange"],
               "peak\ntemperature [K]")
    outline = pv.Show(melted, view)
    solid_colour(outline, MELTED_EDGE)
    outline.LineWidth = 3
    caption = ("layer %d: metal surface at t = %.3g ms; cyan: edge of the melted region (peak T = %.0f K)"
               % (job["layer"], last * 1e3, job["meltingTemperature"]))
    for picture in ("melt-top.png", "melt-side.png"):
        annotations.save(job, picture, caption)


def main(job_file):
    with open(job_file) as file:
        job = json.load(file)
    view = new_view(job)
    annotations = Annotations(view)
    bed_pictures(job, view, annotations)
    melt_pictures(job, view, annotations)


if __name__ == "__main__":
    main(sys.argv[1])
