// The CFD domain the bridge writes: a lattice (cell_lattice.hpp) of cells
// uniform along x and y, and along z uniform too or graded: a band of
// uniform cells where metal can melt, move or land, coarser cells below and
// above it (gradedZNodes). Periodic directions are cyclic on both sides, the
// others held.
#pragma once

#include "surface_bridge/cell_lattice.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace surface_bridge {

class CartesianGrid : public CellLattice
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

    Eigen::Vector3d lower() const { return {node(0, 0), node(1, 0), node(2, 0)}; }
    Eigen::Vector3d upper() const { return {nodes(0).back(), nodes(1).back(), nodes(2).back()}; }
    // The cell size along x and y, and of the uniform cells along z.
    double cellSize() const { return cellSize_; }
    double extent(int axis) const { return nodes(axis).back() - nodes(axis).front(); }
    // Whether the z nodes are other than those of uniform cells.
    bool graded() const { return graded_; }
    // Volume of each cell of horizontal layer k.
    double cellVolume(std::int64_t k) const { return cellSize_ * cellSize_ * width(2, k); }

private:
    double cellSize_;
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
