#include "surface_bridge/cartesian_grid.hpp"

#include "surface_bridge/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surface_bridge {
namespace {

std::int64_t wholeCells(double from, double to, double cellSize, const std::string& what)
{
    const double length = to - from;
    const double cells = length / cellSize;
    if (!std::isfinite(length) || !(length > 0.0))
    {
        std::ostringstream message;
        message << what << " (" << from << ", " << to << ") is empty: the upper bound must be above the lower";
        throw InputError(message.str());
    }
    if (std::abs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells) || cells < 0.5)
    {
        std::ostringstream message;
        message << what << " " << length << " m is not a whole number of cells of " << cellSize << " m ("
                << cells << " cells): adjust the bounds or the cell size";
        throw InputError(message.str());
    }
    return std::llround(cells);
}

std::vector<double> uniformNodes(double from, double cellSize, std::int64_t cells)
{
    std::vector<double> nodes(cells + 1);
    for (std::int64_t i = 0; i <= cells; ++i)
        nodes[i] = from + i * cellSize;
    return nodes;
}

// Uniform nodes along x and y, and along z unless zNodes are given (checked
// to run from the bottom to the top).
std::array<std::vector<double>, 3> gridNodes(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                             double cellSize, std::vector<double> zNodes)
{
    if (!(cellSize > 0.0) || !std::isfinite(cellSize))
        throw InputError("the cell size must be a positive number");
    std::array<std::vector<double>, 3> nodes;
    for (int axis = 0; axis < 3; ++axis)
    {
        const std::string what = std::string("the domain's ") + "xyz"[axis] + " extent";
        if (axis == 2 && !zNodes.empty())
            continue;
        nodes[axis] = uniformNodes(lower[axis], cellSize, wholeCells(lower[axis], upper[axis], cellSize, what));
    }
    if (zNodes.empty())
        return nodes;
    const double tolerance = 1e-9 * cellSize;
    if (zNodes.size() < 2 || std::abs(zNodes.front() - lower.z()) > tolerance
        || std::abs(zNodes.back() - upper.z()) > tolerance)
    {
        std::ostringstream message;
        message << "the z nodes must run from the domain's bottom " << lower.z() << " m to its top "
                << upper.z() << " m; got " << zNodes.size() << " nodes from " << zNodes.front() << " to "
                << zNodes.back() << " m";
        throw InputError(message.str());
    }
    zNodes.front() = lower.z();
    zNodes.back() = upper.z();
    nodes[2] = std::move(zNodes);
    return nodes;
}

std::array<Beyond, 6> sides(const std::array<bool, 3>& periodic)
{
    std::array<Beyond, 6> beyond;
    for (int side = 0; side < 6; ++side)
        beyond[side] = periodic[side / 2] ? Beyond::periodic : Beyond::hold;
    return beyond;
}

// Widths of the cells of a graded zone of this length, the first one next to
// the band.
std::vector<double> zoneWidths(double length, double cellSize, const ZGrading& grading, const char* side)
{
    if (length < cellSize * (1 - 1e-9))
    {
        std::ostringstream message;
        message << "the graded zone " << side << " the uniform band is " << length
                << " m, less than one cell of " << cellSize
                << " m: let the band reach the domain's boundary there or leave a zone of at least one cell";
        throw InputError(message.str());
    }
    std::vector<double> widths;
    double sum = 0.0;
    double width = cellSize;
    while (sum < length * (1 - 1e-12))
    {
        width = std::min(width * grading.expansionRatio, grading.maxCellSize);
        widths.push_back(width);
        sum += width;
    }
    double scale = length / sum;
    if (scale * widths.front() < cellSize && widths.size() > 1)
    {
        sum -= widths.back();
        widths.pop_back();
        scale = length / sum;
    }
    for (double& w : widths)
        w *= scale;
    return widths;
}

} // namespace

CartesianGrid::CartesianGrid(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double cellSize,
                             const std::array<bool, 3>& periodic)
    : CartesianGrid(lower, upper, cellSize, periodic, {})
{
}

CartesianGrid::CartesianGrid(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double cellSize,
                             const std::array<bool, 3>& periodic, std::vector<double> zNodes)
    : CellLattice(gridNodes(lower, upper, cellSize, std::move(zNodes)), 1e-9 * cellSize, sides(periodic)),
      cellSize_(cellSize)
{
    for (std::int64_t k = 0; k < cells(2); ++k)
        graded_ = graded_ || std::abs(width(2, k) - cellSize) > tolerance();
}

std::vector<double> gradedZNodes(double bottom, double top, double cellSize, const ZGrading& grading)
{
    if (!(grading.expansionRatio > 1.0) || !std::isfinite(grading.expansionRatio))
        throw InputError("the grading's expansion ratio must be a number above 1");
    if (!(grading.maxCellSize >= cellSize) || !std::isfinite(grading.maxCellSize))
        throw InputError("the grading's largest cell must be at least the cell size");
    const double tolerance = 1e-9 * cellSize;
    const double bandBottom = std::max(grading.bandBottom, bottom);
    const double bandTop = std::min(grading.bandTop, top);
    if (!(bandBottom < bandTop))
    {
        std::ostringstream message;
        message << "the uniform band (" << grading.bandBottom << ", " << grading.bandTop
                << ") m does not overlap the domain's z extent (" << bottom << ", " << top << ") m";
        throw InputError(message.str());
    }
    // The band on the lattice of cellSize from the bottom, its nodes those of
    // the uniform mesh: the cells of every layer's band are the uniform mesh's.
    const std::int64_t cellsBelow = bandBottom - bottom > tolerance
        ? wholeCells(bottom, bandBottom, cellSize, "the distance from the domain's bottom to the uniform band")
        : 0;
    const std::int64_t bandCells = wholeCells(bandBottom, bandTop, cellSize, "the uniform band");

    std::vector<double> nodes{bottom};
    if (cellsBelow > 0)
    {
        std::vector<double> below = zoneWidths(bandBottom - bottom, cellSize, grading, "below");
        std::reverse(below.begin(), below.end());
        for (std::size_t i = 0; i + 1 < below.size(); ++i)
            nodes.push_back(nodes.back() + below[i]);
        nodes.push_back(bottom + cellsBelow * cellSize);
    }
    for (std::int64_t i = 1; i <= bandCells; ++i)
        nodes.push_back(bottom + (cellsBelow + i) * cellSize);
    if (top - bandTop > tolerance)
        for (const double w : zoneWidths(top - bandTop, cellSize, grading, "above"))
            nodes.push_back(nodes.back() + w);
    nodes.back() = top;
    return nodes;
}

} // namespace surface_bridge
