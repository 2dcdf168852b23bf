// The CFD domain: a box of axis-aligned cells on a lattice (the tensor product
// of one list of node coordinates per axis), numbered as blockMesh numbers the
// cells of blocks stacked along z (x fastest, then y, then z). Along x and y
// the cells are uniform; along z they are uniform too, or graded: a band of
// uniform cells where metal can melt, move or land, coarser cells below and
// above it (gradedNodes).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace surface_bridge {

class CartesianGrid
{
public:
    // Uniform cubic cells. Throws InputError unless the bounds are a whole
    // number of cells wide.
    CartesianGrid(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double cellSize,
                  const std::array<bool, 3>& periodic);
    // Uniform cells of cellSize along x and y, zNodes along z (ascending,
    // from lower.z() to upper.z()); throws InputError otherwise.
    CartesianGrid(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, double cellSize,
                  const std::array<bool, 3>& periodic, std::vector<double> zNodes);

    Eigen::Vector3d lower() const { return {nodes_[0].front(), nodes_[1].front(), nodes_[2].front()}; }
    Eigen::Vector3d upper() const { return {nodes_[0].back(), nodes_[1].back(), nodes_[2].back()}; }
    // The cell size along x and y, and of the uniform cells along z.
    double cellSize() const { return cellSize_; }
    std::int64_t cells(int axis) const { return static_cast<std::int64_t>(nodes_[axis].size()) - 1; }
    std::int64_t cellCount() const { return cells(0) * cells(1) * cells(2); }
    bool periodic(int axis) const { return periodic_[axis]; }
    double extent(int axis) const { return nodes_[axis].back() - nodes_[axis].front(); }
    // Whether the z nodes are other than those of uniform cells.
    bool graded() const { return graded_; }

    double node(int axis, std::int64_t index) const { return nodes_[axis][index]; }
    const std::vector<double>& nodes(int axis) const { return nodes_[axis]; }
    double width(int axis, std::int64_t index) const
    {
        return nodes_[axis][index + 1] - nodes_[axis][index];
    }
    // Volume of each cell of horizontal layer k.
    double cellVolume(std::int64_t k) const { return cellSize_ * cellSize_ * width(2, k); }
    // The index of the cell whose [node(i), node(i + 1)) holds the
    // coordinate: -1 below the grid, cells(axis) above it.
    std::int64_t cellAt(int axis, double coordinate) const;

    std::int64_t cellIndex(std::int64_t i, std::int64_t j, std::int64_t k) const
    {
        return i + cells(0) * (j + cells(1) * k);
    }

private:
    double cellSize_;
    std::array<std::vector<double>, 3> nodes_;
    std::array<bool, 3> periodic_;
    bool graded_ = false;
};

// How the cells grow from the uniform band to the bottom and the top of the
// domain: each cell at most expansionRatio times its neighbour towards the
// band and at most maxCellSize, the first one at most expansionRatio times
// the band's cell size.
struct ZGrading
{
    double bandBottom;       // [m]
    double bandTop;          // [m]
    double expansionRatio;   // > 1
    double maxCellSize;      // [m], >= cellSize
};

// The z nodes from bottom to top: uniform cells of cellSize from
// grading.bandBottom to grading.bandTop (each clipped to the domain), and in
// each zone beyond it the fewest cells that grow by grading.expansionRatio up
// to grading.maxCellSize and fill the zone, all scaled by one factor to end on
// the boundary exactly. The factor is at most 1 (no cell larger or growing
// faster than asked) unless that would make the zone's first cell smaller than
// cellSize (which would shorten the time step): then one cell fewer,
// stretched. Throws InputError naming the entry for a band that is not a whole
// number of cells or lies outside the domain, for bad ratios, or a zone that
// is shorter than one cell.
std::vector<double> gradedZNodes(double bottom, double top, double cellSize, const ZGrading& grading);

} // namespace surface_bridge
