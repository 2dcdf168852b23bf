// Writes an OpenFOAM case for a CartesianGrid: the blockMeshDict of its
// blocks (one per run of equal cell heights along z, one block for a uniform
// grid), the minimal system files that blockMesh, checkMesh and
// postProcess need, fields in the 0 directory, and the empty <case>.foam file
// that ParaView's built-in OpenFOAM reader opens.
//
// Patches: xMin, xMax, yMin, yMax, zMin, zMax; a periodic direction becomes a
// pair of cyclic patches; zMin (the build plate side) is a wall.
#pragma once

#include "surface_bridge/cartesian_grid.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace surface_bridge {

class OpenFoamCaseWriter
{
public:
    // caseName names the .foam file (the directory may still be a staging one).
    OpenFoamCaseWriter(std::filesystem::path caseDir, std::string caseName, CartesianGrid grid);

    void writeMeshAndSystem() const;
    void writeField(const std::string& name, const std::string& dimensions,
                    const std::vector<double>& values) const;
    void writeUniformField(const std::string& name, const std::string& dimensions,
                           double value) const;
    // A dictionary of `key value;` entries, values written as given.
    void writeDictionary(const std::filesystem::path& relativePath,
                         const std::vector<std::pair<std::string, std::string>>& entries) const;

private:
    void writeFieldFile(const std::string& name, const std::string& dimensions,
                        const std::string& internalField) const;

    std::filesystem::path caseDir_;
    std::string caseName_;
    CartesianGrid grid_;
};

// Shortest text that reads back as the same double.
std::string formatNumber(double value);
void appendNumber(std::string& text, double value);

} // namespace surface_bridge
