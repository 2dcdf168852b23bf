#include "commands.hpp"

#include "surface_bridge/height_field_mesh.hpp"
#include "surface_bridge/height_map.hpp"
#include "surface_bridge/openfoam_case.hpp"
#include "surface_bridge/openfoam_reader.hpp"
#include "surface_bridge/run_program.hpp"
#include "surface_bridge/staged_directory.hpp"
#include "surface_bridge/stl.hpp"
#include "surface_bridge/top_surface.hpp"
#include "surface_bridge/cartesian_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace surface_bridge {
namespace {
namespace fs = std::filesystem;

// Raking over a sampled rough floor with lattice cells of this size cost
// 1.2-1.4x the flat floor's CPU time per particle-step, over 5 um cells
// 1.5-2.4x (benchmarks/rake-floor-cost, three runs each): the default budget
// gives the window cells of this size, inside the 2x allowed with room.
constexpr double defaultTriangleSpacing = 1e-5;

const char* const description =
    "Samples the solid metal of a melted layer: CASE is a case written by\n"
    "`surface-bridge voxelise` (constant/voxeliseSummary gives its grid) and run by\n"
    "meltPoolFoam, with alpha.metal and liquidFraction at time T (default: the latest).\n"
    "The verb runs OpenFOAM's postProcess itself (OpenFOAM's environment must be\n"
    "sourced: etc/bashrc): the `surfaces` function object writes the iso-surface\n"
    "alpha.metal = 0.5 to CASE/postProcessing/sampleTopSurface/T/isoSurface.stl. The\n"
    "top surface is the highest point of that iso-surface over each point (x, y):\n"
    "what powder falling from above lands on, with the pores under unmelted particles\n"
    "covered. Writes DIR (complete or not at all; an existing DIR only with --overwrite):\n"
    "  floor.stl       the top surface as an ASCII STL height field spanning the case's\n"
    "                  x, y window exactly, normals up, for LIGGGHTS' fix mesh/surface:\n"
    "                  a lattice of at most N triangles (2 per lattice cell), never finer\n"
    "                  than the pixel; the last row repeats the first with --periodic y\n"
    "  height-map.csv  x_m,y_m,height_m of the top surface at the centres of pixels P\n"
    "  height-map.png  the same, in micrometres (surface-bridge/scripts/plot-height-map)\n"
    "  iso-surface.stl OpenFOAM's iso-surface as sampled\n"
    "  summary         `key value` lines, SI units (m, m^3), also printed:\n"
    "                  case time cellSize xMin xMax yMin yMax zMin zMax pixel\n"
    "                  meanHeight minHeight maxHeight Sa Sq Sp Sv Sz (ISO 25178-2 about\n"
    "                  the level mean plane, from the height map), metalVolume (sum of\n"
    "                  alpha.metal x cell volume), solidVolume (under the top surface,\n"
    "                  above zMin), poreVolume (solidVolume - metalVolume), denseHeight\n"
    "                  (zMin + metalVolume / window area: the mean height with the pores\n"
    "                  closed), maxLiquidFraction (largest alpha.metal x liquidFraction),\n"
    "                  liquidThreshold, isoSurfaceTriangles, stlTriangles stlCellsX\n"
    "                  stlCellsY stlSpacingX stlSpacingY, stlVolume (under floor.stl)\n"
    "  sampleDict, log.postProcess, log.plot-height-map  what was run, and its output\n"
    "Errors (exit 1, nothing written): no such case or time, a missing or malformed\n"
    "field, metal still liquid, no metal, a window the surface does not cover.";

struct SampleOptions
{
    std::string caseDir, out;
    std::string time = "latest";
    double triangles = 0.0, pixel = 0.0;
    std::string periodic = "y";
    double liquidThreshold = 1e-3;
    bool overwrite = false;
};

const std::string surfaceFunction = "sampleTopSurface";
const std::string surfaceName = "isoSurface";

// The function object postProcess runs: OpenFOAM's iso-surface of the metal
// fraction written as ASCII STL (the proxy surface writer).
std::string sampleDictionary()
{
    return "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
           "    object      sampleDict;\n}\n// Written by surface-bridge sample, run as `postProcess -dict`.\n\n"
           "functions\n{\n    " + surfaceFunction + "\n    {\n"
           "        type            surfaces;\n"
           "        libs            (\"libsampling.so\");\n"
           "        surfaceFormat   stl;\n"
           "        fields          ();\n"
           "        surfaces\n        (\n            " + surfaceName + "\n            {\n"
           "                type        isoSurface;\n"
           "                isoField    alpha.metal;\n"
           "                isoValue    0.5;\n"
           "                interpolate true;\n"
           "            }\n        );\n    }\n}\n";
}

// The lines of a log from its first error or warning on, for a message.
std::string logExcerpt(const fs::path& logFile)
{
    std::ifstream log(logFile);
    std::string line, excerpt;
    int kept = 0;
    while (std::getline(log, line) && kept < 12)
    {
        if (kept == 0 && line.find("FOAM FATAL") == std::string::npos
            && line.find("FOAM Warning") == std::string::npos && line.find("rror") == std::string::npos)
            continue;
        if (!line.empty())
        {
            excerpt += "\n    " + line;
            ++kept;
        }
    }
    return excerpt;
}

std::string where(const CartesianGrid& grid, std::size_t cell)
{
    const std::array<std::int64_t, 3> index = grid.cellOf(static_cast<std::int64_t>(cell));
    Eigen::Vector3d centre;
    for (int axis = 0; axis < 3; ++axis)
        centre[axis] = grid.node(axis, index[axis]) + 0.5 * grid.width(axis, index[axis]);
    std::ostringstream text;   // 6 digits: a place for a reader
    text << "(" << centre.x() << " " << centre.y() << " " << centre.z() << ")";
    return text.str();
}

// given: --triangles as parsed (unused unless the verb has it).
std::size_t triangleBudget(double given, const PlatformWindow& window, const CLI::App& verb)
{
    if (!verb.count("--triangles"))
        return static_cast<std::size_t>(
            std::ceil(2.0 * window.area() / (defaultTriangleSpacing * defaultTriangleSpacing) * (1 - 1e-9)));
    if (!(given >= 2.0) || given != std::floor(given) || given > 1e9)
        usageError(verb, "--triangles takes a whole number of triangles, at least 2");
    return static_cast<std::size_t>(given);
}

void writeText(const fs::path& file, const std::string& text)
{
    std::ofstream stream(file, std::ios::binary);
    stream << text;
    stream.close();
    if (!stream)
        throw InputError("cannot write '" + file.string() + "': check the disk space and permissions");
}

struct SolidMetal
{
    double volume;              // sum of alpha.metal x cell volume [m^3]
    double maxLiquidFraction;   // largest alpha.metal x liquidFraction of a cell
};

// The metal of the case at this time, checked to be there and solid.
SolidMetal solidMetal(const std::vector<double>& alpha, const std::vector<double>& liquid,
                      const CartesianGrid& grid, double liquidThreshold, const std::string& atTime)
{
    const auto mostMetal = std::max_element(alpha.begin(), alpha.end());
    if (*mostMetal < 0.5)
        throw InputError(atTime + " holds no metal (the largest alpha.metal is " + formatNumber(*mostMetal)
                         + ", below the iso-value 0.5): there is no surface to sample; check --case");
    std::size_t liquidCells = 0, mostLiquid = 0;
    SolidMetal metal{0.0, 0.0};
    for (std::size_t cell = 0; cell < alpha.size(); ++cell)
    {
        // Liquid metal, not liquid fraction: the solver's liquidFraction
        // follows T in the gas too, and hot gas over solid metal is fine.
        const double liquidMetal = alpha[cell] * liquid[cell];
        liquidCells += liquidMetal > liquidThreshold;
        if (liquidMetal > metal.maxLiquidFraction)
        {
            metal.maxLiquidFraction = liquidMetal;
            mostLiquid = cell;
        }
        metal.volume += alpha[cell] * grid.cellVolume(grid.cellOf(static_cast<std::int64_t>(cell))[2]);
    }
    if (liquidCells > 0)
        throw InputError("the metal of " + atTime + " is still liquid: " + std::to_string(liquidCells)
                         + " cells hold more liquid metal (alpha.metal x liquidFraction) than "
                         + formatNumber(liquidThreshold) + ", up to " + formatNumber(metal.maxLiquidFraction)
                         + " at " + where(grid, mostLiquid)
                         + " m; run meltPoolFoam further (raise endTime in system/controlDict) until the "
                           "melt has solidified, and sample that time");
    return metal;
}

// OpenFOAM's iso-surface alpha.metal = 0.5 of the case at this time: runs
// postProcess with the sampling dictionary and its log in `staging`, and
// copies the surface there.
std::vector<Triangle> isoSurfaceOfMetal(const fs::path& caseDir, const std::string& timeName,
                                        const fs::path& staging, const std::string& atTime)
{
    const fs::path dictFile = staging / "sampleDict";
    writeText(dictFile, sampleDictionary());
    const fs::path isoFile = caseDir / "postProcessing" / surfaceFunction / timeName / (surfaceName + ".stl");
    fs::remove(isoFile);   // never read the surface of an earlier run
    const fs::path log = staging / "log.postProcess";
    int status = 0;
    try
    {
        status = runProgram({"postProcess", "-case", caseDir.string(), "-time", timeName, "-dict",
                             dictFile.string(), "-fields", "(alpha.metal)"},
                            log);
    }
    catch (const InputError& error)
    {
        throw InputError(std::string(error.what()) + ": source etc/bashrc for OpenFOAM's environment");
    }
    // postProcess reports a field it cannot read as a warning and exits 0:
    // only the surface file says that it worked.
    if (status != 0 || !fs::exists(isoFile))
        throw InputError("OpenFOAM's postProcess "
                         + (status != 0 ? "failed (exit " + std::to_string(status) + ")"
                                        : std::string("wrote no iso-surface"))
                         + " on " + atTime + " (is OpenFOAM's environment, etc/bashrc, sourced?):"
                         + logExcerpt(log));
    fs::copy_file(isoFile, staging / "iso-surface.stl");
    return readStl(isoFile);
}

void runSample(const CLI::App& verb, const SampleOptions& options, std::ostream& out)
{
    const fs::path caseDir = fs::absolute(options.caseDir).lexically_normal();
    const fs::path outDir = options.out;
    const std::string& time = options.time;
    const std::string& periodic = options.periodic;
    const double liquidThreshold = options.liquidThreshold;
    const bool overwrite = options.overwrite;
    if (periodic != "y" && periodic != "none")
        usageError(verb, "--periodic takes y or none");
    if (!(liquidThreshold >= 0.0 && liquidThreshold < 1.0))
        usageError(verb, "--liquid-threshold must lie in [0, 1)");
    if (!fs::is_directory(caseDir))
        throw InputError("the case '" + caseDir.string() + "' does not exist");

    const VoxelisedGrid voxelised = readVoxelisedGrid(caseDir);
    const std::vector<double>& b = voxelised.bounds;
    const CartesianGrid grid = voxelised.grid({false, periodic == "y", false});
    const PlatformWindow window{b[0], b[1], b[2], b[3]};
    const double pixel = verb.count("--pixel") ? options.pixel : 0.5 * grid.cellSize();
    pixelsAcross(window.xMax - window.xMin, pixel);
    pixelsAcross(window.yMax - window.yMin, pixel);
    const std::size_t budget = triangleBudget(options.triangles, window, verb);

    const fs::path timeDir = timeDirectory(caseDir, time);
    const std::string timeName = timeDir.filename().string();
    const std::string atTime = "case '" + caseDir.string() + "' at time " + timeName;
    for (const char* field : {"alpha.metal", "liquidFraction"})
        if (!fs::exists(timeDir / field))
            throw InputError(atTime + " has no field " + field + " (" + (timeDir / field).string()
                             + "): sample a time that meltPoolFoam wrote (it writes alpha.metal and "
                               "liquidFraction at every write time), not the initial time of a "
                               "voxelised case");
    const auto cells = static_cast<std::size_t>(grid.cellCount());
    const std::vector<double> alpha = readScalarInternalField(timeDir / "alpha.metal", cells);
    const std::vector<double> liquid = readScalarInternalField(timeDir / "liquidFraction", cells);

    const SolidMetal metal = solidMetal(alpha, liquid, grid, liquidThreshold, atTime);

    StagedDirectory staged(outDir, overwrite);
    std::vector<Triangle> isoSurface = isoSurfaceOfMetal(caseDir, timeName, staged.path(), atTime);
    const std::size_t isoTriangles = isoSurface.size();

    const TopSurface top(std::move(isoSurface), window, grid.cellSize());
    HeightMap map;
    std::vector<double> nodeHeights;
    const Lattice lattice = latticeForBudget(window, budget, pixel);
    try
    {
        map = sampleHeightMap(top, pixel);
        nodeHeights = sampleLatticeNodes(top, lattice, periodic == "y");
    }
    catch (const InputError& error)
    {
        throw InputError(atTime + ": " + error.what()
                         + ": there the metal fills the column to the top of the domain, or the column "
                           "holds no metal at all (voxelise the layer on a floor or on the solid below)");
    }
    const Roughness r = roughness(map);
    const std::vector<Triangle> floorMesh = heightFieldTriangles(lattice, nodeHeights);
    writeStl(staged.path() / "floor.stl", "floor", floorMesh);
    writeHeightMapCsv(map, staged.path() / "height-map.csv");
    const std::string plotScript = SURFACE_BRIDGE_SCRIPTS_DIR "/plot-height-map";
    if (runProgram({plotScript, (staged.path() / "height-map.csv").string(),
                    (staged.path() / "height-map.png").string()},
                   staged.path() / "log.plot-height-map") != 0)
        throw InputError(plotScript + " failed:" + logExcerpt(staged.path() / "log.plot-height-map"));

    const double solidVolume = (r.mean - b[4]) * window.area();
    const std::vector<std::pair<std::string, std::string>> summary{
        {"case", caseDir.string()},
        {"time", timeName},
        {"cellSize", formatNumber(grid.cellSize())},
        {"xMin", formatNumber(b[0])},
        {"xMax", formatNumber(b[1])},
        {"yMin", formatNumber(b[2])},
        {"yMax", formatNumber(b[3])},
        {"zMin", formatNumber(b[4])},
        {"zMax", formatNumber(b[5])},
        {"pixel", formatNumber(pixel)},
        {"meanHeight", formatNumber(r.mean)},
        {"minHeight", formatNumber(r.mean - r.Sv)},
        {"maxHeight", formatNumber(r.mean + r.Sp)},
        {"Sa", formatNumber(r.Sa)},
        {"Sq", formatNumber(r.Sq)},
        {"Sp", formatNumber(r.Sp)},
        {"Sv", formatNumber(r.Sv)},
        {"Sz", formatNumber(r.Sz)},
        {"metalVolume", formatNumber(metal.volume)},
        {"solidVolume", formatNumber(solidVolume)},
        {"poreVolume", formatNumber(solidVolume - metal.volume)},
        {"denseHeight", formatNumber(b[4] + metal.volume / window.area())},
        {"maxLiquidFraction", formatNumber(metal.maxLiquidFraction)},
        {"liquidThreshold", formatNumber(liquidThreshold)},
        {"isoSurfaceTriangles", std::to_string(isoTriangles)},
        {"stlTriangles", std::to_string(floorMesh.size())},
        {"stlCellsX", std::to_string(lattice.nx)},
        {"stlCellsY", std::to_string(lattice.ny)},
        {"stlSpacingX", formatNumber((b[1] - b[0]) / lattice.nx)},
        {"stlSpacingY", formatNumber((b[3] - b[2]) / lattice.ny)},
        {"stlVolume", formatNumber(volumeAbove(floorMesh, b[4]))},
    };
    std::string lines;
    for (const auto& [key, value] : summary)
        lines += key + ' ' + value + '\n';
    writeText(staged.path() / "summary", lines);
    staged.commit();

    out << "surface-bridge sample: " << atTime << " -> " << outDir.string() << '\n';
    for (const auto& [key, value] : summary)
        out << "  " << std::left << std::setw(22) << key << value << '\n';
}

} // namespace

void addSampleCommand(CLI::App& app, std::ostream& out)
{
    const auto options = std::make_shared<SampleOptions>();
    CLI::App* verb = app.add_subcommand("sample", "melted layer (OpenFOAM case) -> floor STL of the next layer, "
                                                  "height map, roughness, volumes");
    verb->footer(description);
    verb->add_option("--case", options->caseDir, "the melted case (written by voxelise, run by meltPoolFoam)")
        ->required();
    verb->add_option("--out", options->out, "the directory to write")->required();
    verb->add_option("--time", options->time, "latest, or a time directory's name or value")->capture_default_str();
    verb->add_option("--triangles", options->triangles,
                     "triangle budget of floor.stl (default: cells of 10 um, 2 triangles per 100 um^2 of the "
                     "window)");
    verb->add_option("--pixel", options->pixel, "height-map pixel in metres (default: half the cell size)");
    verb->add_option("--periodic", options->periodic, "y (the DEM's y is periodic) or none")->capture_default_str();
    verb->add_option("--liquid-threshold", options->liquidThreshold,
                     "the largest alpha.metal x liquidFraction of a cell that counts as solid; above it "
                     "anywhere the verb stops")->capture_default_str();
    verb->add_flag("--overwrite", options->overwrite, "replace DIR if it exists (only once the new one is complete)");
    verb->callback([verb, options, &out] { runSample(*verb, *options, out); });
}

} // namespace surface_bridge
