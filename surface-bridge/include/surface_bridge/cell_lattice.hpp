// The lattice of a case's mesh: the contract between the bridge, which writes
// the mesh (voxelise's blockMeshDict), and the solver, which works along its
// grid lines (meltPoolModels' cartesianGrid), both of which include this file.
//
// The cells are the boxes of the tensor product of one ascending list of node
// coordinates per axis: cell (i, j, k) spans [node(0, i), node(0, i + 1)] x
// [node(1, j), node(1, j + 1)] x [node(2, k), node(2, k + 1)], and its index
// is blockMesh's for blocks stacked along z, x fastest, then y, then z. Along
// an axis the cells are of one width or of several (the bridge grades z:
// uniform cells where metal can melt, move or land, coarser ones below and
// above); each run of cells of one width is one block of blockMesh. Beyond
// each of the six sides lies a copy of the boundary cell (held), its mirror
// image (a symmetry plane) or the other end of the lattice (periodic).
//
// Plain C++11 without OpenFOAM's types: wmake compiles the solver with
// -std=c++11.
#pragma once

#include "surface_bridge/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace surface_bridge {

enum class Beyond { hold, mirror, periodic };

// A cell's extent along x, y and z.
struct Box
{
    std::array<double, 3> lower;
    std::array<double, 3> upper;
};

class CellLattice
{
public:
    using Index = std::int64_t;

    // nodes: per axis, at least two, each above the one before by more than
    // tolerance [m], the distance below which two coordinates or two widths
    // are the same. sides: what lies beyond the side 2 axis (the minimum)
    // and 2 axis + 1 (the maximum). Throws InputError otherwise.
    CellLattice(std::array<std::vector<double>, 3> nodes, double tolerance, const std::array<Beyond, 6>& sides)
        : nodes_(std::move(nodes)), tolerance_(tolerance), sides_(sides)
    {
        for (int axis = 0; axis < 3; ++axis)
        {
            const std::vector<double>& x = nodes_[axis];
            if (x.size() < 2)
                throw InputError(std::string("the lattice needs at least two ") + axisName(axis) + " nodes");
            for (std::size_t i = 1; i < x.size(); ++i)
                if (!(x[i] - x[i - 1] > tolerance))
                {
                    std::ostringstream message;
                    message << "the lattice's " << axisName(axis) << " nodes must each rise by more than "
                            << tolerance << " m, but node " << i << " is " << x[i] << " m after " << x[i - 1] << " m";
                    throw InputError(message.str());
                }
            findRuns(axis);
        }
    }

    Index cells(int axis) const { return static_cast<Index>(nodes_[axis].size()) - 1; }
    Index cellCount() const { return cells(0) * cells(1) * cells(2); }
    double node(int axis, Index i) const { return nodes_[axis][i]; }
    const std::vector<double>& nodes(int axis) const { return nodes_[axis]; }
    double width(int axis, Index i) const { return nodes_[axis][i + 1] - nodes_[axis][i]; }
    double tolerance() const { return tolerance_; }
    Beyond beyond(int axis, bool atMax) const { return sides_[2 * axis + atMax]; }
    bool periodic(int axis) const
    {
        return beyond(axis, false) == Beyond::periodic && beyond(axis, true) == Beyond::periodic;
    }

    Index cellIndex(Index i, Index j, Index k) const { return i + cells(0) * (j + cells(1) * k); }
    std::array<Index, 3> cellOf(Index index) const
    {
        return {{index % cells(0), (index / cells(0)) % cells(1), index / (cells(0) * cells(1))}};
    }
    // The cell whose [node(i), node(i + 1)) holds the coordinate: -1 below
    // the lattice, cells(axis) above it.
    Index cellAt(int axis, double coordinate) const
    {
        const std::vector<double>& x = nodes_[axis];
        return static_cast<Index>(std::upper_bound(x.begin(), x.end(), coordinate) - x.begin()) - 1;
    }

    // Index i along the axis brought into the lattice by what lies beyond
    // the side it is past: periodic wraps, mirror reflects about the
    // boundary face (-1 -> 0, n -> n - 1), hold takes the boundary cell.
    Index wrap(Index i, int axis) const
    {
        const Index n = cells(axis);
        if (i >= 0 && i < n)
            return i;
        switch (beyond(axis, i >= n))
        {
        case Beyond::periodic:
        {
            const Index j = i % n;
            return j < 0 ? j + n : j;
        }
        case Beyond::mirror:
        {
            Index j = i % (2 * n);
            if (j < 0)
                j += 2 * n;
            return j < n ? j : 2 * n - 1 - j;
        }
        default:
            return i < 0 ? 0 : n - 1;
        }
    }

    // The first and the last cell of the run of cells of one width (each
    // within tolerance of its neighbour's) that holds cell i.
    Index runFirst(int axis, Index i) const { return runFirst_[axis][i]; }
    Index runLast(int axis, Index i) const { return runLast_[axis][i]; }

    // Whether the cells within reach of the cell (along each axis, as wrap()
    // brings them in) have its width: where they do, a stencil of uniform
    // spacing holds. Beyond a held or mirrored side lie copies of the cells
    // inside; beyond a periodic one, the other end's cells (not in the run).
    bool uniformAround(const std::array<Index, 3>& cell, Index reach) const
    {
        for (int axis = 0; axis < 3; ++axis)
        {
            const Index first = runFirst(axis, cell[axis]), last = runLast(axis, cell[axis]);
            if (first == 0 && last == cells(axis) - 1)
                continue;
            const Index lo = cell[axis] - reach, hi = cell[axis] + reach;
            const bool loInside = beyond(axis, false) == Beyond::periodic ? lo >= first : std::max<Index>(lo, 0) >= first;
            const bool hiInside =
                beyond(axis, true) == Beyond::periodic ? hi <= last : std::min(hi, cells(axis) - 1) <= last;
            if (!loInside || !hiInside)
                return false;
        }
        return true;
    }

    // The index of each box's cell; throws InputError naming the first box
    // that does not span exactly one interval of each axis' nodes.
    std::vector<Index> cellIndices(const std::vector<Box>& boxes) const
    {
        std::vector<Index> indices;
        indices.reserve(boxes.size());
        for (const Box& box : boxes)
        {
            std::array<Index, 3> c{};
            for (int axis = 0; axis < 3; ++axis)
            {
                const std::vector<double>& x = nodes_[axis];
                const double lo = box.lower[axis], hi = box.upper[axis];
                c[axis] = static_cast<Index>(std::lower_bound(x.begin(), x.end(), lo - tolerance_) - x.begin());
                if (c[axis] >= cells(axis) || std::abs(x[c[axis]] - lo) > tolerance_
                    || std::abs(x[c[axis] + 1] - hi) > tolerance_)
                {
                    std::ostringstream message;
                    message << "a cell spans " << lo << " to " << hi << " m along " << axisName(axis)
                            << ", not one interval of the lattice's " << axisName(axis) << " nodes";
                    throw InputError(message.str());
                }
            }
            indices.push_back(cellIndex(c[0], c[1], c[2]));
        }
        return indices;
    }

private:
    std::array<std::vector<double>, 3> nodes_;
    double tolerance_;
    std::array<Beyond, 6> sides_;
    std::array<std::vector<Index>, 3> runFirst_;
    std::array<std::vector<Index>, 3> runLast_;

    void findRuns(int axis)
    {
        const Index n = cells(axis);
        auto sameWidth = [&](Index a, Index b) { return std::abs(width(axis, a) - width(axis, b)) < tolerance_; };
        runFirst_[axis].resize(n);
        runLast_[axis].resize(n);
        for (Index i = 0; i < n; ++i)
            runFirst_[axis][i] = i > 0 && sameWidth(i, i - 1) ? runFirst_[axis][i - 1] : i;
        for (Index i = n - 1; i >= 0; --i)
            runLast_[axis][i] = i + 1 < n && sameWidth(i, i + 1) ? runLast_[axis][i + 1] : i;
    }

    static char axisName(int axis) { return "xyz"[axis]; }
};

// The values sorted, each one within tolerance of the one kept before it
// dropped: the nodes of an axis from the coordinates of the cells' faces.
inline std::vector<double> distinctCoordinates(std::vector<double> values, double tolerance)
{
    std::sort(values.begin(), values.end());
    std::vector<double> kept;
    for (const double v : values)
        if (kept.empty() || v - kept.back() > tolerance)
            kept.push_back(v);
    return kept;
}

} // namespace surface_bridge
