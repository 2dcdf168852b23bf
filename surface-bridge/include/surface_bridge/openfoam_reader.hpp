// Reads back what an OpenFOAM run leaves in a case the bridge wrote: the
// internal field of a volScalarField (as OpenFOAM writes it: ascii or
// binary, uniform or nonuniform), the grid in constant/voxeliseSummary, and
// the case's time directories. The files are read by readFoamFile
// (foam_dictionary.hpp); every error names the file and line.
#pragma once

#include "surface_bridge/cartesian_grid.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace surface_bridge {

// One value per cell; throws InputError naming the file and line unless it
// holds exactly cellCount finite values and a boundaryField of patches.
std::vector<double> readScalarInternalField(const std::filesystem::path& file, std::size_t cellCount);

// The grid of a case surface-bridge voxelise wrote, as its
// constant/voxeliseSummary records it; throws InputError naming the file if
// the entries are missing or unreadable.
struct VoxelisedGrid
{
    std::vector<double> bounds;     // xMin xMax yMin yMax zMin zMax [m]
    double cellSize;                // [m]
    std::vector<double> zNodes;     // of a graded grid (entry zNodes), else empty

    CartesianGrid grid(const std::array<bool, 3>& periodic) const;
};
VoxelisedGrid readVoxelisedGrid(const std::filesystem::path& caseDir);

// The time directories of a case (numeric names, 0 included), earliest first.
std::vector<std::filesystem::path> timeDirectories(const std::filesystem::path& caseDir);

// The latest time directory of a case (the largest numeric name, 0 included);
// throws InputError if there is none.
std::filesystem::path latestTimeDirectory(const std::filesystem::path& caseDir);

// The directory of time `time` ("latest", a directory name such as 0.004, or
// a number equal to one, such as 4e-3). Throws InputError naming the times
// the case has if it has no such time, and saying to run reconstructPar if
// the time is only in the processor directories of a decomposed case.
std::filesystem::path timeDirectory(const std::filesystem::path& caseDir, const std::string& time);

} // namespace surface_bridge
