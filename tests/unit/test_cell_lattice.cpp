#include "surface_bridge/cell_lattice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace surface_bridge;

namespace {

constexpr double um = 1e-6;
using Index = CellLattice::Index;

// 3 x 2 x 5 cells: x uniform, y uniform, z graded (20 um below a band of
// three 10 um cells, 30 um above it); coordinates in metres.
const std::array<std::vector<double>, 3> gradedNodes{{{0, 10 * um, 20 * um, 30 * um},
                                                      {-10 * um, 0, 10 * um},
                                                      {-20 * um, 0, 10 * um, 20 * um, 30 * um, 60 * um}}};
constexpr double tolerance = 1e-6 * 10 * um;

std::array<Beyond, 6> allHeld()
{
    std::array<Beyond, 6> sides;
    sides.fill(Beyond::hold);
    return sides;
}

// The cells of the lattice as boxes, last cell first, each face off by a
// rounding error as a mesh file's coordinates are.
std::vector<Box> boxesOf(const std::array<std::vector<double>, 3>& nodes)
{
    std::vector<Box> boxes;
    for (std::size_t k = 0; k + 1 < nodes[2].size(); ++k)
        for (std::size_t j = 0; j + 1 < nodes[1].size(); ++j)
            for (std::size_t i = 0; i + 1 < nodes[0].size(); ++i)
                boxes.push_back({{{nodes[0][i], nodes[1][j], nodes[2][k] * (1 + 1e-12)}},
                                 {{nodes[0][i + 1] * (1 - 1e-12), nodes[1][j + 1], nodes[2][k + 1]}}});
    std::reverse(boxes.begin(), boxes.end());
    return boxes;
}

std::array<std::vector<double>, 3> facesOf(const std::vector<Box>& boxes)
{
    std::array<std::vector<double>, 3> faces;
    for (int axis = 0; axis < 3; ++axis)
        for (const Box& box : boxes)
        {
            faces[axis].push_back(box.lower[axis]);
            faces[axis].push_back(box.upper[axis]);
        }
    return faces;
}

std::string messageOf(const CellLattice& lattice, const std::vector<Box>& boxes)
{
    try
    {
        lattice.cellIndices(boxes);
    }
    catch (const InputError& error)
    {
        return error.what();
    }
    return "";
}

} // namespace

TEST(CellLattice, TheCellsOfATensorProductAreFoundFromTheirBoxes)
{
    const std::vector<Box> boxes = boxesOf(gradedNodes);
    const std::array<std::vector<double>, 3> faces = facesOf(boxes);
    std::array<std::vector<double>, 3> nodes;
    for (int axis = 0; axis < 3; ++axis)
    {
        nodes[axis] = distinctCoordinates(faces[axis], tolerance);
        ASSERT_EQ(nodes[axis].size(), gradedNodes[axis].size()) << "xyz"[axis];
        for (std::size_t i = 0; i < nodes[axis].size(); ++i)
            EXPECT_NEAR(nodes[axis][i], gradedNodes[axis][i], tolerance);
    }
    const CellLattice lattice(nodes, tolerance, allHeld());
    EXPECT_EQ(lattice.cellCount(), 30);
    EXPECT_EQ(static_cast<Index>(boxes.size()), lattice.cellCount());

    // Every box is one cell, each cell one box: the boxes were listed last
    // cell first, so their indices count down.
    const std::vector<Index> indices = lattice.cellIndices(boxes);
    ASSERT_EQ(indices.size(), boxes.size());
    for (std::size_t b = 0; b < boxes.size(); ++b)
        EXPECT_EQ(indices[b], lattice.cellCount() - 1 - static_cast<Index>(b));
}

TEST(CellLattice, CellsAreNumberedXFastestThenYThenZAndBack)
{
    const CellLattice lattice(gradedNodes, tolerance, allHeld());
    EXPECT_EQ(lattice.cellIndex(1, 0, 0), 1);
    EXPECT_EQ(lattice.cellIndex(0, 1, 0), 3);
    EXPECT_EQ(lattice.cellIndex(0, 0, 1), 6);
    std::set<Index> seen;
    for (Index k = 0; k < lattice.cells(2); ++k)
        for (Index j = 0; j < lattice.cells(1); ++j)
            for (Index i = 0; i < lattice.cells(0); ++i)
            {
                const Index index = lattice.cellIndex(i, j, k);
                EXPECT_EQ(index, static_cast<Index>(seen.size()));   // in blockMesh's order
                seen.insert(index);
                const std::array<Index, 3> back{{i, j, k}};
                EXPECT_EQ(lattice.cellOf(index), back);
            }
    // A point on a node belongs to the cell above it.
    EXPECT_EQ(lattice.cellAt(2, 10 * um), 2);
    EXPECT_EQ(lattice.cellAt(2, 59 * um), 4);
    EXPECT_EQ(lattice.cellAt(2, -21 * um), -1);
    EXPECT_EQ(lattice.cellAt(2, 61 * um), 5);
}

TEST(CellLattice, GradedWidthsAndTheirRuns)
{
    std::array<Beyond, 6> sides = allHeld();
    sides[0] = sides[1] = Beyond::periodic;
    const CellLattice lattice(gradedNodes, tolerance, sides);
    EXPECT_DOUBLE_EQ(lattice.width(2, 0), 20 * um);
    EXPECT_DOUBLE_EQ(lattice.width(2, 2), 10 * um);
    EXPECT_DOUBLE_EQ(lattice.width(2, 4), 30 * um);
    // The band is cells 1 to 3 of z; the coarse cells are runs of their own.
    for (Index k = 1; k <= 3; ++k)
    {
        EXPECT_EQ(lattice.runFirst(2, k), 1);
        EXPECT_EQ(lattice.runLast(2, k), 3);
    }
    EXPECT_EQ(lattice.runFirst(2, 0), 0);
    EXPECT_EQ(lattice.runLast(2, 4), 4);
    EXPECT_EQ(lattice.runFirst(0, 2), 0);
    EXPECT_EQ(lattice.runLast(0, 0), 2);

    // Cell 2 of the band has its neighbours' height; cells 1 and 3 touch the
    // coarse cells. A whole line of one width is uniform whatever the reach.
    EXPECT_TRUE(lattice.uniformAround({{0, 0, 2}}, 1));
    EXPECT_FALSE(lattice.uniformAround({{0, 0, 2}}, 2));
    EXPECT_FALSE(lattice.uniformAround({{0, 0, 1}}, 1));
    EXPECT_FALSE(lattice.uniformAround({{0, 0, 3}}, 1));
    EXPECT_TRUE(lattice.uniformAround({{2, 1, 2}}, 1));

    // Beyond a held bottom lies a copy of the bottom cell, in its run;
    // beyond a periodic one, the top's 30 um cell.
    const CellLattice bandAtTheBottom({{gradedNodes[0], gradedNodes[1], {0, 10 * um, 20 * um, 50 * um}}}, tolerance, sides);
    EXPECT_TRUE(bandAtTheBottom.uniformAround({{0, 0, 0}}, 1));
    std::array<Beyond, 6> periodicZ = sides;
    periodicZ[4] = periodicZ[5] = Beyond::periodic;
    const CellLattice wrapped({{gradedNodes[0], gradedNodes[1], {0, 10 * um, 20 * um, 50 * um}}}, tolerance, periodicZ);
    EXPECT_FALSE(wrapped.uniformAround({{0, 0, 0}}, 1));
}

TEST(CellLattice, WrapHoldsMirrorsOrWrapsBySide)
{
    std::array<Beyond, 6> sides = allHeld();
    sides[0] = sides[1] = Beyond::periodic;   // x: 3 cells
    sides[2] = Beyond::mirror;                // y min: 2 cells
    const CellLattice lattice(gradedNodes, tolerance, sides);
    EXPECT_TRUE(lattice.periodic(0));
    EXPECT_FALSE(lattice.periodic(1));
    EXPECT_EQ(lattice.wrap(-1, 0), 2);
    EXPECT_EQ(lattice.wrap(3, 0), 0);
    EXPECT_EQ(lattice.wrap(-4, 0), 2);
    EXPECT_EQ(lattice.wrap(-1, 1), 0);
    EXPECT_EQ(lattice.wrap(-2, 1), 1);
    EXPECT_EQ(lattice.wrap(-3, 1), 1);
    EXPECT_EQ(lattice.wrap(2, 1), 1);    // held y max
    EXPECT_EQ(lattice.wrap(7, 1), 1);
    EXPECT_EQ(lattice.wrap(-1, 2), 0);   // held z min
    EXPECT_EQ(lattice.wrap(1, 0), 1);
}

TEST(CellLattice, CellsThatAreNotATensorProductAreRefusedNamingTheCell)
{
    const CellLattice lattice(gradedNodes, tolerance, allHeld());
    std::vector<Box> boxes = boxesOf(gradedNodes);

    // Two cells of x merged: a box across two intervals of the x nodes.
    std::vector<Box> merged = boxes;
    merged.front().lower[0] = 10 * um;
    merged.front().upper[0] = 30 * um;
    EXPECT_EQ(messageOf(lattice, merged),
              "a cell spans 1e-05 to 3e-05 m along x, not one interval of the lattice's x nodes");

    // A cell between the nodes of z (a mesh not on these nodes).
    std::vector<Box> shifted = boxes;
    shifted.back().lower[2] = -15 * um;
    EXPECT_NE(messageOf(lattice, shifted).find("along z, not one interval"), std::string::npos);

    // Beyond the last node.
    std::vector<Box> outside = boxes;
    outside.back().lower[1] = 10 * um;
    outside.back().upper[1] = 20 * um;
    EXPECT_NE(messageOf(lattice, outside).find("along y"), std::string::npos);

    // Nodes that do not rise (a coordinate twice) are no lattice.
    try
    {
        CellLattice({{{0, 10 * um, 10 * um}, gradedNodes[1], gradedNodes[2]}}, tolerance, allHeld());
        ADD_FAILURE() << "nodes that do not rise were taken";
    }
    catch (const InputError& error)
    {
        EXPECT_NE(std::string(error.what()).find("x nodes must each rise"), std::string::npos) << error.what();
    }
    EXPECT_THROW(CellLattice({{{0}, gradedNodes[1], gradedNodes[2]}}, tolerance, allHeld()), InputError);
}
