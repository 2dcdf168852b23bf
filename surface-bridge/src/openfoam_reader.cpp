#include "surface_bridge/openfoam_reader.hpp"

#include "surface_bridge/error.hpp"
#include "surface_bridge/foam_dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace surface_bridge {
namespace fs = std::filesystem;

namespace {

double numberOf(const FoamToken& token, const std::string& what)
{
    char* end = nullptr;
    const double value = token.kind == FoamToken::Kind::number ? std::strtod(token.text.c_str(), &end) : 0.0;
    if (!end || *end != '\0')
        throw syntaxError(token.position, what + " must be a number, found '" + token.canonical() + "'");
    return value;
}

// Every patch of boundaryField is a dictionary with a type: a field cut
// off or edited by hand fails here rather than later in OpenFOAM.
void checkBoundaryField(const FoamDictionary& body, const std::string& file)
{
    const FoamEntry& boundary = body.require("boundaryField", "the patches of a volScalarField, in " + file);
    if (!boundary.dictionary)
        throw syntaxError(boundary.position, "boundaryField must be a dictionary of patches { patch { type ...; } }");
    for (const FoamEntry& patch : boundary.dictionary->entries)
    {
        if (!patch.dictionary)
            throw syntaxError(patch.position, "patch " + patch.keyword + " of boundaryField must be a dictionary "
                                              "{ type ...; }");
        const FoamEntry& type = patch.dictionary->require("type", "the condition of patch " + patch.keyword);
        if (type.value.size() != 1 || type.value[0].kind != FoamToken::Kind::word)
            throw syntaxError(type.position, "the type of patch " + patch.keyword + " must be one word");
    }
}

} // namespace

std::vector<double> readScalarInternalField(const fs::path& file, std::size_t cellCount)
{
    const FoamFile field = readFoamFile(file);
    if (field.header.entries.empty())
        throw InputError("'" + file.string() + "' has no FoamFile header: it is not a field OpenFOAM wrote");
    if (const FoamEntry* type = field.header.find("class"); type && type->valueText() != "volScalarField")
        throw syntaxError(type->position, "class " + type->valueText() + ": a volScalarField is expected here");
    const FoamEntry& internal = field.body.require("internalField", "the cell values, in " + file.string());
    const std::vector<FoamToken>& value = internal.value;
    const std::string kind = value.empty() ? "" : value[0].text;
    std::vector<double> values;
    if (kind == "uniform" && value.size() == 2)
        values.assign(cellCount, numberOf(value[1], "the uniform value of internalField"));
    else if (kind == "nonuniform" && value.size() == 2 && value[1].kind == FoamToken::Kind::scalarList
             && value[1].text == "scalar")
        values = value[1].scalars;
    else
        throw syntaxError(internal.position, "internalField must be `uniform <value>` or `nonuniform "
                                             "List<scalar> N (...)`, found `" + internal.valueText().substr(0, 80)
                                             + "`");
    if (values.size() != cellCount)
        throw syntaxError(internal.position, "internalField has " + std::to_string(values.size())
                                             + " values but the mesh has " + std::to_string(cellCount)
                                             + " cells: the field belongs to another mesh");
    for (std::size_t cell = 0; cell < values.size(); ++cell)
        if (!std::isfinite(values[cell]))
            throw syntaxError(internal.position, "internalField holds a non-finite value (cell "
                                                 + std::to_string(cell) + "): the run that wrote it diverged");
    checkBoundaryField(field.body, file.string());
    return values;
}

VoxelisedGrid readVoxelisedGrid(const fs::path& caseDir)
{
    const fs::path summaryFile = caseDir / "constant" / "voxeliseSummary";
    if (!fs::exists(summaryFile))
        throw InputError("'" + caseDir.string() + "' has no constant/voxeliseSummary: it is not a case "
                         "written by surface-bridge voxelise");
    const FoamDictionary summary = readFoamFile(summaryFile).body;
    const std::string meaning = "written by surface-bridge voxelise";
    const FoamEntry& bounds = summary.require("bounds", "xMin xMax yMin yMax zMin zMax, " + meaning);
    const FoamEntry& cellSize = summary.require("cellSize", meaning);
    const std::vector<FoamToken>& list = bounds.value;
    if (list.size() != 8 || !list.front().isPunctuation('(') || !list.back().isPunctuation(')'))
        throw syntaxError(bounds.position, "bounds must be (xMin xMax yMin yMax zMin zMax), found `"
                                           + bounds.valueText() + "`");
    VoxelisedGrid grid{std::vector<double>(6), 0.0, {}};
    for (std::size_t i = 0; i < 6; ++i)
        grid.bounds[i] = numberOf(list[i + 1], "bounds");
    if (cellSize.value.size() != 1 || !((grid.cellSize = numberOf(cellSize.value[0], "cellSize")) > 0.0))
        throw syntaxError(cellSize.position, "cellSize must be one positive number, found `"
                                             + cellSize.valueText() + "`");
    if (const FoamEntry* zNodes = summary.find("zNodes"))
    {
        const std::vector<FoamToken>& nodes = zNodes->value;
        if (nodes.size() < 4 || !nodes.front().isPunctuation('(') || !nodes.back().isPunctuation(')'))
            throw syntaxError(zNodes->position, "zNodes must be a list (z0 z1 ...) of the graded grid's z nodes, "
                                                "found `" + zNodes->valueText() + "`");
        for (std::size_t i = 1; i + 1 < nodes.size(); ++i)
            grid.zNodes.push_back(numberOf(nodes[i], "zNodes"));
    }
    return grid;
}

CartesianGrid VoxelisedGrid::grid(const std::array<bool, 3>& periodic) const
{
    const std::vector<double>& b = bounds;
    return CartesianGrid({b[0], b[2], b[4]}, {b[1], b[3], b[5]}, cellSize, periodic, zNodes);
}

namespace {

std::optional<double> timeValue(const fs::path& directory)
{
    const std::string name = directory.filename().string();
    char* end = nullptr;
    const double time = std::strtod(name.c_str(), &end);
    if (name.empty() || *end != '\0' || !std::isfinite(time))
        return std::nullopt;
    return time;
}

} // namespace

std::vector<fs::path> timeDirectories(const fs::path& caseDir)
{
    std::vector<std::pair<double, fs::path>> times;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(caseDir, error))
        if (const auto time = timeValue(entry.path()); time && entry.is_directory())
            times.emplace_back(*time, entry.path());
    if (error)
        throw InputError("cannot read the case directory '" + caseDir.string() + "': " + error.message());
    std::sort(times.begin(), times.end());
    std::vector<fs::path> directories;
    for (const auto& [time, directory] : times)
        directories.push_back(directory);
    return directories;
}

fs::path latestTimeDirectory(const fs::path& caseDir)
{
    const std::vector<fs::path> times = timeDirectories(caseDir);
    if (times.empty())
        throw InputError("'" + caseDir.string() + "' has no time directory: it is not a case that has been run");
    return times.back();
}

fs::path timeDirectory(const fs::path& caseDir, const std::string& time)
{
    const std::vector<fs::path> times = timeDirectories(caseDir);
    const fs::path processor0 = caseDir / "processor0";
    const std::vector<fs::path> decomposed = fs::is_directory(processor0) ? timeDirectories(processor0)
                                                                          : std::vector<fs::path>{};
    auto reconstruct = [&](const fs::path& found) {
        return InputError("time " + found.filename().string() + " of '" + caseDir.string()
                          + "' is only in its processor directories: run `reconstructPar -case "
                          + caseDir.string() + " -time " + found.filename().string() + "` first");
    };
    if (time == "latest")
    {
        if (!decomposed.empty() && (times.empty() || *timeValue(decomposed.back()) > *timeValue(times.back())))
            throw reconstruct(decomposed.back());
        return latestTimeDirectory(caseDir);
    }
    char* end = nullptr;
    const double wanted = std::strtod(time.c_str(), &end);
    const bool numeric = !time.empty() && *end == '\0' && std::isfinite(wanted);
    auto matches = [&](const fs::path& directory) {
        return directory.filename() == time
            || (numeric && std::abs(*timeValue(directory) - wanted) <= 1e-9 * std::abs(wanted));
    };
    for (const fs::path& directory : times)
        if (matches(directory))
            return directory;
    for (const fs::path& directory : decomposed)
        if (matches(directory))
            throw reconstruct(directory);
    std::string names;
    for (const fs::path& directory : times)
        names += (names.empty() ? "" : " ") + directory.filename().string();
    throw InputError("'" + caseDir.string() + "' has no time " + time + " (its times: "
                     + (names.empty() ? "none" : names) + "): give --time latest or one of them");
}

} // namespace surface_bridge
