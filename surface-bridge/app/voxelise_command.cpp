#include "commands.hpp"

#include "surface_bridge/liggghts_dump.hpp"
#include "surface_bridge/openfoam_case.hpp"
#include "surface_bridge/openfoam_reader.hpp"
#include "surface_bridge/staged_directory.hpp"
#include "surface_bridge/voxelise.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace surface_bridge {
namespace {

const char* const description =
    "Writes an OpenFOAM case CASE (system/blockMeshDict, 0/alpha.metal, 0/T, CASE.foam,\n"
    "constant/voxeliseSummary, system/metalVolume for `postProcess -func metalVolume`) whose\n"
    "alpha.metal is the exact metal volume fraction of every cell: the spheres of the last\n"
    "snapshot of the LIGGGHTS text dump (columns id type x y z radius, by name) plus a flat\n"
    "floor solid below --floor-height, or the solid of the case below (--solid-below).\n"
    "With --uniform-band the cells are graded along z: uniform cells of --cell-size in the\n"
    "band (where metal can melt, move or land), growing by --expansion-ratio up to\n"
    "--max-cell-size below and above it. The band also reaches two cells above the highest\n"
    "particle and, over --solid-below, one cell beyond every cell of the case below whose\n"
    "metal is not pure (alpha in (1e-3, 1 - 1e-3)), so that the coarse cells start all\n"
    "solid or all gas, and the height function's stencils at the metal start on uniform\n"
    "cells. constant/voxeliseSummary then lists uniformBand (as widened) and zNodes.";

struct VoxeliseOptions
{
    std::string dump, out, solidBelow;
    std::vector<double> bounds, uniformBand;
    double cellSize = 1e-5;
    double expansionRatio = 1.5;
    double maxCellSize = 5e-5;
    double floorHeight = 0.0;
    std::string periodic = "y";
    double temperature = 298.0;
    bool overwrite = false;
};

std::array<bool, 3> parsePeriodic(const std::string& axes, const CLI::App& verb)
{
    std::array<bool, 3> periodic{false, false, false};
    if (axes == "none")
        return periodic;
    for (const char axis : axes)
    {
        if (axis < 'x' || axis > 'z')
            usageError(verb, "--periodic takes a combination of x, y and z, or none; got '" + axes + "'");
        periodic[axis - 'x'] = true;
    }
    return periodic;
}

long availableMemoryBytes()
{
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    long kilobytes = 0;
    std::string unit;
    while (meminfo >> key >> kilobytes >> unit)
        if (key == "MemAvailable:")
            return kilobytes * 1024;
    return -1;
}

// The field lives once as numbers and once as text while it is written.
void checkMemory(const CartesianGrid& grid)
{
    constexpr double bytesPerCell = 8.0 + 24.0;
    const double needed = bytesPerCell * static_cast<double>(grid.cellCount());
    const long available = availableMemoryBytes();
    if (available > 0 && needed > available)
    {
        std::ostringstream message;
        message << "the mesh has " << grid.cellCount() << " cells of " << grid.cellSize()
                << " m, which needs " << needed / (1 << 30) << " GiB to voxelise but only "
                << static_cast<double>(available) / (1 << 30)
                << " GiB are available (and the solver needs far more per cell): "
                   "use a larger cell size or a smaller window";
        throw InputError(message.str());
    }
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

std::string boundsEntry(const std::vector<double>& bounds)
{
    std::string text = "(";
    for (std::size_t n = 0; n < bounds.size(); ++n)
        text += (n ? " " : "") + formatNumber(bounds[n]);
    return text + ")";
}

// A case this verb wrote and a solver ran: its grid and alpha.metal of its latest time.
struct PreviousCase
{
    CartesianGrid grid;
    std::vector<double> alpha;          // at its last time: the melt's end
    std::vector<double> start;          // at 0: what the melt started from
};

PreviousCase readPreviousCase(const std::filesystem::path& previousCase, const std::vector<double>& bounds,
                              double cellSize, const std::array<bool, 3>& periodic)
{
    const VoxelisedGrid previous = readVoxelisedGrid(previousCase);
    const std::vector<double>& p = previous.bounds;
    const double tolerance = 1e-6 * cellSize;
    const bool sameColumns = std::abs(previous.cellSize - cellSize) < 1e-9 * cellSize
                          && std::abs(p[0] - bounds[0]) < tolerance
                          && std::abs(p[1] - bounds[1]) < tolerance
                          && std::abs(p[2] - bounds[2]) < tolerance
                          && std::abs(p[3] - bounds[3]) < tolerance
                          && std::abs(p[4] - bounds[4]) < tolerance
                          && p[5] <= bounds[5] + tolerance;
    if (!sameColumns)
        throw InputError("the case '" + previousCase.string() + "' (bounds " + boundsEntry(p)
                         + ", cell size " + formatNumber(previous.cellSize) + ") does not lie below the new one (bounds "
                         + boundsEntry(bounds) + ", cell size " + formatNumber(cellSize)
                         + "): --solid-below needs the same x, y bounds, cell size and bottom");
    CartesianGrid grid = previous.grid(periodic);
    const auto cells = static_cast<std::size_t>(grid.cellCount());
    std::vector<double> alpha = readScalarInternalField(latestTimeDirectory(previousCase) / "alpha.metal", cells);
    const std::filesystem::path startFile = previousCase / "0" / "alpha.metal";
    if (!std::filesystem::exists(startFile))
        throw InputError("'" + startFile.string() + "' is missing: --solid-below needs the field the previous "
                         "layer's melt started from, to tell the residue its melt left from its powder");
    std::vector<double> start = readScalarInternalField(startFile, cells);
    return {std::move(grid), std::move(alpha), std::move(start)};
}

// The highest top of a particle in the window (across a periodic
// direction: any), if any is.
std::optional<double> highestParticleTop(const std::vector<Particle>& particles, const std::vector<double>& bounds,
                                         const std::array<bool, 3>& periodic)
{
    std::optional<double> top;
    for (const Particle& p : particles)
    {
        bool over = p.position.z() + p.radius > bounds[4] && p.position.z() - p.radius < bounds[5];
        for (int axis = 0; axis < 2 && over; ++axis)
            over = periodic[axis] || (p.position[axis] + p.radius > bounds[2 * axis]
                                      && p.position[axis] - p.radius < bounds[2 * axis + 1]);
        if (over)
            top = std::max(top.value_or(bounds[4]), p.position.z() + p.radius);
    }
    return top;
}

// The z grading of the options, its band widened to hold every particle
// with a pure gas cell above it (the cell above the highest metal and the
// stencils that reach it: one more) and the mixed cells of the case below,
// so that every graded cell starts all solid or all gas.
std::optional<ZGrading> zGrading(const VoxeliseOptions& options, const std::vector<Particle>& particles,
                                 const std::array<bool, 3>& periodic, const std::optional<PreviousCase>& below)
{
    if (options.uniformBand.empty())
        return std::nullopt;
    ZGrading grading{options.uniformBand[0], options.uniformBand[1], options.expansionRatio, options.maxCellSize};
    const double h = options.cellSize, bottom = options.bounds[4];
    // Out to the uniform lattice's nodes, so the band stays whole cells.
    auto nodeBelow = [&](double z) { return bottom + h * std::floor((z - bottom) / h + 1e-6); };
    auto nodeAbove = [&](double z) { return bottom + h * std::ceil((z - bottom) / h - 1e-6); };
    if (const auto top = highestParticleTop(particles, options.bounds, periodic))
        grading.bandTop = std::max(grading.bandTop, nodeAbove(*top) + 2 * h);
    if (below)
        if (const auto mixed = mixedExtent(below->grid, below->alpha, 1e-3))
        {
            grading.bandBottom = std::min(grading.bandBottom, nodeBelow(mixed->first) - h);
            grading.bandTop = std::max(grading.bandTop, nodeAbove(mixed->second) + h);
        }
    return grading;
}

void runVoxelise(const CLI::App& verb, const VoxeliseOptions& options, std::ostream& out)
{
    const std::filesystem::path dumpFile = options.dump;
    const std::filesystem::path caseDir = options.out;
    if (options.uniformBand.empty() && (verb.count("--expansion-ratio") || verb.count("--max-cell-size")))
        usageError(verb, "--expansion-ratio and --max-cell-size grade the cells only with --uniform-band ZLO ZHI");
    const double cellSize = options.cellSize;
    const std::optional<double> floorHeight
        = verb.count("--floor-height") ? std::optional<double>(options.floorHeight) : std::nullopt;
    const std::optional<std::string> solidBelow
        = verb.count("--solid-below") ? std::optional<std::string>(options.solidBelow) : std::nullopt;
    const double temperature = options.temperature;
    if (!(temperature > 0.0))
        usageError(verb, "--temperature must be a positive temperature in kelvin");
    if (floorHeight && !std::isfinite(*floorHeight))
        usageError(verb, "--floor-height must be a finite height in metres");
    if (floorHeight && solidBelow)
        usageError(verb, "give either --floor-height or --solid-below, not both");

    const std::vector<double>& b = options.bounds;
    const std::array<bool, 3> periodic = parsePeriodic(options.periodic, verb);
    if (!options.uniformBand.empty() && !(options.uniformBand[0] < options.uniformBand[1]))
        usageError(verb, "--uniform-band takes ZLO ZHI with ZLO < ZHI");
    std::optional<PreviousCase> below
        = solidBelow ? std::optional<PreviousCase>(readPreviousCase(*solidBelow, b, cellSize, periodic)) : std::nullopt;
    // The layer below passes on its solid, its powder and the spatter on
    // it, not the residue its melt left in the gas (reported: the mass
    // account).
    const double residueBelow = below ? dropResidue(below->grid, below->alpha, below->start) : 0.0;
    const DumpSnapshot snapshot = readLastSnapshot(dumpFile);
    const std::optional<ZGrading> grading = zGrading(options, snapshot.particles, periodic, below);
    const CartesianGrid grid({b[0], b[2], b[4]}, {b[1], b[3], b[5]}, cellSize, periodic,
                             grading ? gradedZNodes(b[4], b[5], cellSize, *grading) : std::vector<double>{});
    checkMemory(grid);
    StagedDirectory staged(caseDir, options.overwrite);

    MetalFraction metal = voxelise(snapshot.particles, grid, floorHeight);
    if (below)
        addSolidBelow(metal, grid, below->grid, below->alpha);
    const VoxeliseReport& report = metal.report;
    if (report.metalVolume <= 0.0)
        throw InputError("the window (" + formatNumber(b[0]) + " " + formatNumber(b[1]) + ", "
                         + formatNumber(b[2]) + " " + formatNumber(b[3]) + ", " + formatNumber(b[4])
                         + " " + formatNumber(b[5]) + ") contains no metal: none of the "
                         + std::to_string(report.particles) + " particles of '" + dumpFile.string()
                         + "' and no floor lie in it; check --bounds, --floor-height and --solid-below");

    const OpenFoamCaseWriter writer(staged.path(), caseDir.filename().string(), grid);
    writer.writeMeshAndSystem();
    writer.writeField("alpha.metal", "[0 0 0 0 0 0 0]", metal.alpha);
    writer.writeUniformField("T", "[0 0 0 1 0 0 0]", temperature);

    const std::vector<std::pair<std::string, std::string>> summary{
        {"dumpFile", quoted(std::filesystem::absolute(dumpFile).string())},
        {"dumpTimestep", std::to_string(snapshot.timestep)},
        {"bounds", boundsEntry(b)},
        {"cellSize", formatNumber(cellSize)},
        {"cells", std::to_string(grid.cellCount())},
        {"cellsZ", std::to_string(grid.cells(2))},
        {"uniformBand", grading ? "(" + formatNumber(grading->bandBottom) + " " + formatNumber(grading->bandTop) + ")"
                                : std::string("none")},
        {"floorHeight", floorHeight ? formatNumber(*floorHeight) : "none"},
        {"solidBelow", solidBelow ? quoted(std::filesystem::absolute(*solidBelow).string()) : "none"},
        {"particles", std::to_string(report.particles)},
        {"particlesClipped", std::to_string(report.particlesClipped)},
        {"particlesOutside", std::to_string(report.particlesOutside)},
        {"particleVolume", formatNumber(report.particleVolume)},
        {"floorOverlapVolume", formatNumber(report.floorOverlapVolume)},
        {"clippedVolume", formatNumber(report.clippedVolume)},
        {"overlapExcessVolume", formatNumber(report.overlapExcessVolume)},
        {"floorVolume", formatNumber(report.floorVolume)},
        {"solidBelowVolume", formatNumber(report.solidBelowVolume)},
        {"residueBelowVolume", formatNumber(residueBelow)},
        {"metalVolume", formatNumber(report.metalVolume)},
    };
    std::vector<std::pair<std::string, std::string>> summaryFile = summary;
    if (grid.graded())
    {
        std::string nodes = "(";
        for (const double z : grid.nodes(2))
            nodes += (nodes.size() > 1 ? " " : "") + formatNumber(z);
        summaryFile.emplace_back("zNodes", nodes + ")");
    }
    writer.writeDictionary("constant/voxeliseSummary", summaryFile);
    // `postProcess -func metalVolume` integrates alpha.metal with OpenFOAM's own tools.
    writer.writeDictionary("system/metalVolume", {{"type", "volFieldValue"},
                                                  {"libs", "(\"libfieldFunctionObjects.so\")"},
                                                  {"fields", "(alpha.metal)"},
                                                  {"operation", "volIntegrate"},
                                                  {"regionType", "all"},
                                                  {"writeFields", "false"}});
    staged.commit();

    out << "surface-bridge voxelise: wrote " << caseDir.string() << " (" << grid.cells(0) << " x "
        << grid.cells(1) << " x " << grid.cells(2) << " cells)\n";
    for (const auto& [key, value] : summary)
        out << "  " << std::left << std::setw(22) << key << value << '\n';
}

} // namespace

void addVoxeliseCommand(CLI::App& app, std::ostream& out)
{
    const auto options = std::make_shared<VoxeliseOptions>();
    CLI::App* verb = app.add_subcommand("voxelise", "LIGGGHTS dump + floor -> OpenFOAM case with alpha.metal and T");
    verb->footer(description);
    verb->add_option("--dump", options->dump, "the LIGGGHTS text dump (custom: id type x y z radius)")->required();
    verb->add_option("--out", options->out, "the case to write")->required();
    verb->add_option("--bounds", options->bounds,
                     "XMIN XMAX YMIN YMAX ZMIN ZMAX: the CFD window in metres; each extent a whole number of cells")
        ->expected(6)->required();
    verb->add_option("--cell-size", options->cellSize, "cell size in metres (of the uniform band if graded)")->capture_default_str();
    verb->add_option("--floor-height", options->floorHeight, "top of the solid floor in metres (default: no floor)");
    verb->add_option("--solid-below", options->solidBelow,
                     "instead of a floor, the metal of a case this verb wrote and a solver ran (the previous "
                     "layer): alpha.metal of its latest time, cell for cell by the overlap along z (its grid may be "
                     "graded otherwise than this one); same x, y bounds, cell size and bottom, a top no higher; particles add to it, never above 1 (default: none)");
    verb->add_option("--uniform-band", options->uniformBand,
                     "ZLO ZHI: grade the cells along z, uniform --cell-size cells only from ZLO to ZHI (metres, "
                     "whole cells from the window's bottom; clipped to the window) (default: uniform throughout)")
        ->expected(2);
    verb->add_option("--expansion-ratio", options->expansionRatio,
                     "with --uniform-band: the largest ratio of neighbouring cells' heights, > 1")
        ->capture_default_str();
    verb->add_option("--max-cell-size", options->maxCellSize,
                     "with --uniform-band: the largest cell height in metres, >= --cell-size")
        ->capture_default_str();
    verb->add_option("--periodic", options->periodic,
                     "periodic directions, e.g. y, xy or none; a particle crossing a periodic boundary "
                     "contributes on both sides")->capture_default_str();
    verb->add_option("--temperature", options->temperature, "uniform initial temperature in kelvin")
        ->capture_default_str();
    verb->add_flag("--overwrite", options->overwrite, "replace CASE if it exists (only once the new one is complete)");
    verb->callback([verb, options, &out] { runVoxelise(*verb, *options, out); });
}

} // namespace surface_bridge
