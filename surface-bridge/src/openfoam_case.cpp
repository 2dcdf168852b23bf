#include "surface_bridge/openfoam_case.hpp"

#include "surface_bridge/error.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace surface_bridge {
namespace fs = std::filesystem;

namespace {

struct Patch
{
    std::string name;
    std::string type;
    std::string neighbour;
    std::vector<std::array<int, 4>> faces;   // outward-facing, blockMesh vertex numbering
};

// The grid's blocks, stacked along z: each run of cells of one height is a
// block, so that every z node of the grid is a vertex and blockMesh makes the
// grid's cells exactly (a uniform grid is one block). The boundaries of the
// runs, as indices of z nodes.
std::vector<std::int64_t> blockLevels(const CartesianGrid& grid)
{
    std::vector<std::int64_t> levels;
    for (std::int64_t k = 0; k < grid.cells(2); ++k)
        if (grid.runFirst(2, k) == k)
            levels.push_back(k);
    levels.push_back(grid.cells(2));
    return levels;
}

// Vertices 4l .. 4l + 3 are level l's corners (x0y0, x1y0, x1y1, x0y1);
// block b lies between levels b and b + 1.
std::vector<Patch> patches(const CartesianGrid& grid)
{
    const int blocks = static_cast<int>(blockLevels(grid).size()) - 1;
    const std::array<std::array<int, 4>, 4> sides{{{0, 4, 7, 3}, {2, 6, 5, 1}, {1, 5, 4, 0}, {3, 7, 6, 2}}};
    auto offset = [](std::array<int, 4> face, int by) {
        for (int& vertex : face)
            vertex += by;
        return face;
    };
    std::vector<Patch> result;
    for (int axis = 0; axis < 3; ++axis)
    {
        std::array<std::vector<std::array<int, 4>>, 2> faces;
        if (axis < 2)
            for (int b = 0; b < blocks; ++b)
                for (int end = 0; end < 2; ++end)
                    faces[end].push_back(offset(sides[2 * axis + end], 4 * b));
        else
        {
            faces[0].push_back({0, 3, 2, 1});
            faces[1].push_back(offset({4, 5, 6, 7}, 4 * (blocks - 1)));
        }
        const std::string lower = std::string(1, "xyz"[axis]) + "Min";
        const std::string upper = std::string(1, "xyz"[axis]) + "Max";
        if (grid.periodic(axis))
        {
            result.push_back({lower, "cyclic", upper, faces[0]});
            result.push_back({upper, "cyclic", lower, faces[1]});
        }
        else
        {
            result.push_back({lower, axis == 2 ? "wall" : "patch", "", faces[0]});
            result.push_back({upper, "patch", "", faces[1]});
        }
    }
    return result;
}

std::string header(const std::string& className, const std::string& location,
                   const std::string& object)
{
    return "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " + className
         + ";\n    location    \"" + location + "\";\n    object      " + object
         + ";\n}\n// Written by surface-bridge.\n\n";
}

void writeFile(const fs::path& file, const std::string& text)
{
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out)
        throw InputError("cannot write '" + file.string() + "': check the disk space and permissions");
}

} // namespace

void appendNumber(std::string& text, double value)
{
    std::array<char, 32> buffer;
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    text.append(buffer.data(), result.ptr);
}

std::string formatNumber(double value)
{
    std::string text;
    appendNumber(text, value);
    return text;
}

OpenFoamCaseWriter::OpenFoamCaseWriter(fs::path caseDir, std::string caseName, CartesianGrid grid)
    : caseDir_(std::move(caseDir)), caseName_(std::move(caseName)), grid_(std::move(grid))
{
}

void OpenFoamCaseWriter::writeMeshAndSystem() const
{
    const Eigen::Vector3d lo = grid_.lower();
    const Eigen::Vector3d hi = grid_.upper();
    const std::vector<std::int64_t> levels = blockLevels(grid_);
    std::ostringstream mesh;
    mesh << header("dictionary", "system", "blockMeshDict") << "scale 1;\n\nvertices\n(\n";
    for (const std::int64_t level : levels)
        for (const int corner : {0, 1, 3, 2})
        {
            // blockMesh order: (x0 y0) (x1 y0) (x1 y1) (x0 y1) on each level.
            const bool ux = corner & 1, uy = corner & 2;
            mesh << "    (" << formatNumber(ux ? hi.x() : lo.x()) << ' ' << formatNumber(uy ? hi.y() : lo.y())
                 << ' ' << formatNumber(grid_.node(2, level)) << ")\n";
        }
    mesh << ");\n\nblocks\n(\n";
    for (std::size_t b = 0; b + 1 < levels.size(); ++b)
    {
        mesh << "    hex (";
        for (int vertex = 0; vertex < 8; ++vertex)
            mesh << (vertex ? " " : "") << 4 * b + vertex;
        mesh << ") (" << grid_.cells(0) << ' ' << grid_.cells(1) << ' ' << levels[b + 1] - levels[b]
             << ") simpleGrading (1 1 1)\n";
    }
    mesh << ");\n\nedges ();\n\nboundary\n(\n";
    for (const Patch& patch : patches(grid_))
    {
        mesh << "    " << patch.name << "\n    {\n        type " << patch.type << ";\n";
        if (!patch.neighbour.empty())
            mesh << "        neighbourPatch " << patch.neighbour << ";\n";
        mesh << "        faces (";
        for (const std::array<int, 4>& face : patch.faces)
            mesh << "(" << face[0] << ' ' << face[1] << ' ' << face[2] << ' ' << face[3] << ")";
        mesh << ");\n    }\n";
    }
    mesh << ");\n\nmergePatchPairs ();\n";
    writeFile(caseDir_ / "system" / "blockMeshDict", mesh.str());

    writeFile(caseDir_ / "system" / "controlDict",
              header("dictionary", "system", "controlDict")
                  + "application     blockMesh;\nstartFrom       startTime;\nstartTime       0;\n"
                    "stopAt          endTime;\nendTime         0;\ndeltaT          1;\n"
                    "writeControl    timeStep;\nwriteInterval   1;\nwriteFormat     ascii;\n"
                    "writePrecision  17;\ntimeFormat      general;\nrunTimeModifiable false;\n");
    writeFile(caseDir_ / "system" / "fvSchemes",
              header("dictionary", "system", "fvSchemes")
                  + "ddtSchemes { default Euler; }\ngradSchemes { default Gauss linear; }\n"
                    "divSchemes { default none; }\nlaplacianSchemes { default Gauss linear corrected; }\n"
                    "interpolationSchemes { default linear; }\nsnGradSchemes { default corrected; }\n");
    writeFile(caseDir_ / "system" / "fvSolution",
              header("dictionary", "system", "fvSolution") + "solvers {}\n");
    writeFile(caseDir_ / (caseName_ + ".foam"), "");
}

void OpenFoamCaseWriter::writeField(const std::string& name, const std::string& dimensions,
                                    const std::vector<double>& values) const
{
    std::string internal = "nonuniform List<scalar>\n" + std::to_string(values.size()) + "\n(\n";
    internal.reserve(internal.size() + values.size() * 8);
    for (const double value : values)
    {
        appendNumber(internal, value);
        internal.push_back('\n');
    }
    internal += ")\n";
    writeFieldFile(name, dimensions, internal);
}

void OpenFoamCaseWriter::writeUniformField(const std::string& name, const std::string& dimensions,
                                           double value) const
{
    writeFieldFile(name, dimensions, "uniform " + formatNumber(value));
}

void OpenFoamCaseWriter::writeFieldFile(const std::string& name, const std::string& dimensions,
                                        const std::string& internalField) const
{
    std::string text = header("volScalarField", "0", name) + "dimensions      " + dimensions
                     + ";\n\ninternalField   " + internalField + ";\n\nboundaryField\n{\n";
    for (const Patch& patch : patches(grid_))
        text += "    " + patch.name + " { type "
              + (patch.type == "cyclic" ? "cyclic" : "zeroGradient") + "; }\n";
    text += "}\n";
    writeFile(caseDir_ / "0" / name, text);
}

void OpenFoamCaseWriter::writeDictionary(
    const fs::path& relativePath, const std::vector<std::pair<std::string, std::string>>& entries) const
{
    std::string text = header("dictionary", relativePath.parent_path().string(),
                              relativePath.filename().string());
    for (const auto& [key, value] : entries)
        text += key + std::string(std::max<std::size_t>(1, 28 - key.size()), ' ') + value + ";\n";
    writeFile(caseDir_ / relativePath, text);
}

} // namespace surface_bridge
