#include "surface_bridge/error.hpp"
#include "surface_bridge/sphere_box_volume.hpp"
#include "surface_bridge/voxelise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

using namespace surface_bridge;

namespace {

constexpr double um = 1e-6;

CartesianGrid window(std::array<bool, 3> periodic = {false, true, false})
{
    return CartesianGrid({0, 0, -50 * um}, {300 * um, 200 * um, 150 * um}, 10 * um, periodic);
}

Particle sphere(double x, double y, double z, double r)
{
    Particle p;
    p.position = {x * um, y * um, z * um};
    p.radius = r * um;
    return p;
}

double fractionSum(const MetalFraction& metal, const CartesianGrid& grid)
{
    const std::int64_t layer = grid.cells(0) * grid.cells(1);
    double volume = 0.0;
    for (std::size_t cell = 0; cell < metal.alpha.size(); ++cell)
        volume += metal.alpha[cell] * grid.cellVolume(static_cast<std::int64_t>(cell) / layer);
    return volume;
}

} // namespace

TEST(CartesianGrid, BoundsMustBeAWholeNumberOfCells)
{
    EXPECT_THROW(CartesianGrid({0, 0, 0}, {105e-6, 1e-4, 1e-4}, 1e-5, {}), InputError);
    EXPECT_THROW(CartesianGrid({0, 0, 0}, {0, 1e-4, 1e-4}, 1e-5, {}), InputError);
    const CartesianGrid grid({0, 0, 0}, {3e-4, 2e-4, 1e-4}, 1e-5, {});
    EXPECT_EQ(grid.cells(0), 30);
    EXPECT_EQ(grid.cells(1), 20);
    EXPECT_EQ(grid.cells(2), 10);
    EXPECT_EQ(grid.cellIndex(1, 1, 1), 1 + 30 + 600);
}

TEST(Voxelise, MetalVolumeIsSpheresPlusFloor)
{
    const CartesianGrid grid = window();
    const std::vector<Particle> particles{sphere(100, 100, 40, 16), sphere(153, 101, 30, 22.5),
                                          sphere(200, 50, 60, 10)};
    const MetalFraction metal = voxelise(particles, grid, 0.0);
    double spheres = 0.0;
    for (const Particle& p : particles)
        spheres += sphereVolume(p.radius);
    const double floor = 300 * um * 200 * um * 50 * um;
    EXPECT_NEAR(metal.report.floorVolume / floor, 1.0, 1e-12);
    EXPECT_NEAR(metal.report.metalVolume / (spheres + floor), 1.0, 1e-12);
    EXPECT_NEAR(fractionSum(metal, grid) / (spheres + floor), 1.0, 1e-12);
    EXPECT_EQ(metal.report.particlesClipped, 0u);
    EXPECT_LE(*std::max_element(metal.alpha.begin(), metal.alpha.end()), 1.0);
    EXPECT_GE(*std::min_element(metal.alpha.begin(), metal.alpha.end()), 0.0);
}

TEST(Voxelise, FloorBetweenNodesFillsPartOfItsCells)
{
    const CartesianGrid grid = window();
    const MetalFraction metal = voxelise({}, grid, 3 * um);
    EXPECT_NEAR(metal.alpha[grid.cellIndex(4, 4, 5)], 0.3, 1e-12);   // cell from 0 to 10 um
    EXPECT_EQ(metal.alpha[grid.cellIndex(4, 4, 4)], 1.0);
    EXPECT_EQ(metal.alpha[grid.cellIndex(4, 4, 6)], 0.0);
}

TEST(Voxelise, SphereInTheFloorIsNotCountedTwice)
{
    const CartesianGrid grid = window();
    const Particle p = sphere(100, 100, 5, 16);   // 11 um of it below z = 0
    const MetalFraction metal = voxelise({p}, grid, 0.0);
    const double below = sphereVolumeBelow(p.position.z(), p.radius, 0.0);
    EXPECT_NEAR(metal.report.floorOverlapVolume / below, 1.0, 1e-12);
    const double floor = 300 * um * 200 * um * 50 * um;
    EXPECT_NEAR(metal.report.metalVolume / (floor + sphereVolume(p.radius) - below), 1.0, 1e-12);
    EXPECT_LT(metal.report.overlapExcessVolume, 1e-12 * sphereVolume(p.radius));
}

TEST(Voxelise, ParticleAcrossThePeriodicBoundaryCountsOnBothSides)
{
    const CartesianGrid grid = window();
    const Particle p = sphere(100, 195, 60, 16);
    const MetalFraction metal = voxelise({p}, grid, std::nullopt);
    EXPECT_NEAR(metal.report.metalVolume / sphereVolume(p.radius), 1.0, 1e-12);
    EXPECT_GT(metal.alpha[grid.cellIndex(10, 0, 11)], 0.1);    // wrapped to y = 0
    EXPECT_GT(metal.alpha[grid.cellIndex(10, 19, 11)], 0.1);
    EXPECT_EQ(metal.report.particlesClipped, 0u);
}

TEST(Voxelise, ParticleOutsideAPeriodicBoxIsWrappedIn)
{
    const CartesianGrid grid = window();
    const MetalFraction inside = voxelise({sphere(100, 30, 60, 16)}, grid, std::nullopt);
    const MetalFraction outside = voxelise({sphere(100, 230, 60, 16)}, grid, std::nullopt);
    for (std::size_t n = 0; n < inside.alpha.size(); ++n)
        ASSERT_NEAR(inside.alpha[n], outside.alpha[n], 1e-12);
}

TEST(Voxelise, WindowClipsAndReportsWhatItLeavesOut)
{
    const CartesianGrid grid = window({false, false, false});
    // Centred on x = 0: half outside. Wholly outside in x. Across y = 0 without periodicity.
    const std::vector<Particle> particles{sphere(0, 100, 60, 16), sphere(400, 100, 60, 16),
                                          sphere(150, 0, 60, 16)};
    const MetalFraction metal = voxelise(particles, grid, std::nullopt);
    const double v = sphereVolume(16 * um);
    EXPECT_EQ(metal.report.particlesClipped, 3u);
    EXPECT_EQ(metal.report.particlesOutside, 1u);
    EXPECT_NEAR(metal.report.clippedVolume / (2.0 * v), 1.0, 1e-12);
    EXPECT_NEAR(metal.report.metalVolume / v, 1.0, 1e-12);
}

TEST(Voxelise, OverlappingSpheresNeverExceedOne)
{
    const CartesianGrid grid = window();
    const std::vector<Particle> particles{sphere(100, 100, 60, 20), sphere(105, 100, 60, 20)};
    const MetalFraction metal = voxelise(particles, grid, std::nullopt);
    EXPECT_LE(*std::max_element(metal.alpha.begin(), metal.alpha.end()), 1.0);
    EXPECT_GT(metal.report.overlapExcessVolume, 0.0);
    EXPECT_NEAR(metal.report.metalVolume + metal.report.overlapExcessVolume,
                2.0 * sphereVolume(20 * um), 1e-12 * sphereVolume(20 * um));
}

TEST(Voxelise, SolidBelowAddsCellForCellAndCapsAtOne)
{
    const CartesianGrid grid = window();
    const CartesianGrid below({0, 0, -50 * um}, {300 * um, 200 * um, -30 * um}, 10 * um, {false, true, false});
    const std::int64_t layer = grid.cells(0) * grid.cells(1);
    // Two layers of cells: the lower full, the upper half full; VoF noise
    // outside [0, 1] is clamped.
    std::vector<double> solid(2 * layer, 1.0);
    std::fill(solid.begin() + layer, solid.end(), 0.5);
    solid[0] = 1.0 + 1e-9;
    solid[layer] = -1e-9;
    // A sphere wholly inside the half-full cell (2, 2, 1).
    const Particle p = sphere(25, 25, -35, 4);
    MetalFraction metal = voxelise({p}, grid, std::nullopt);
    const double before = metal.report.metalVolume;
    addSolidBelow(metal, grid, below, solid);
    const double cell = grid.cellVolume(0);
    const double solidVolume = (layer + 0.5 * (layer - 1)) * cell;
    EXPECT_NEAR(metal.report.solidBelowVolume / solidVolume, 1.0, 1e-12);
    // The sphere (268 um^3) fits in the half-empty cell (500 um^3): no excess.
    EXPECT_DOUBLE_EQ(metal.report.overlapExcessVolume, 0.0);
    EXPECT_NEAR(metal.report.metalVolume / (before + solidVolume), 1.0, 1e-12);
    EXPECT_NEAR(fractionSum(metal, grid) / metal.report.metalVolume, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(metal.alpha[0], 1.0);
    EXPECT_DOUBLE_EQ(metal.alpha[layer + 1], 0.5);

    // Under a full layer the same sphere is all excess.
    MetalFraction buried = voxelise({p}, grid, std::nullopt);
    addSolidBelow(buried, grid, below, std::vector<double>(2 * layer, 1.0));
    EXPECT_NEAR(buried.report.overlapExcessVolume / sphereVolume(p.radius), 1.0, 1e-12);

    EXPECT_THROW(addSolidBelow(metal, grid, below, std::vector<double>(layer + 1, 0.0)), InputError);
    const CartesianGrid shifted({0, 0, -40 * um}, {300 * um, 200 * um, -20 * um}, 10 * um, {false, true, false});
    EXPECT_THROW(addSolidBelow(metal, grid, shifted, solid), InputError);
}

TEST(Voxelise, DropResidueRemovesOnlyNewMetalAwayFromEverySurface)
{
    // 30 x 20 x 20 cells of 10 um, periodic in y; counted cell by cell.
    const CartesianGrid grid = window();
    std::vector<double> alpha(grid.cellCount(), 0.0);
    auto at = [&](std::int64_t i, std::int64_t j, std::int64_t k) -> double& { return alpha[grid.cellIndex(i, j, k)]; };
    for (std::int64_t j = 0; j < 20; ++j)
        for (std::int64_t i = 0; i < 30; ++i)
        {
            at(i, j, 0) = 1.0;      // the solid
            at(i, j, 1) = 0.3;      // its diffuse surface: attached
        }
    at(25, 15, 3) = 0.35;           // a powder particle too small for a cell above one half...
    at(26, 15, 3) = 0.2;
    std::vector<double> start = alpha;   // ...there from the start: kept
    at(10, 10, 8) = 1.0;            // a resolved droplet, kept
    at(11, 10, 8) = 0.2;            // its edge, attached
    at(5, 0, 8) = 1.0;              // a droplet at y's first cell...
    at(5, 19, 8) = 0.4;             // ...and its edge across the periodic boundary
    at(20, 5, 10) = 0.1;            // residue: no neighbour above one half
    at(21, 5, 10) = 0.45;           // residue beside residue
    at(0, 5, 15) = 0.05;            // residue at the x boundary (not periodic)
    const double cell = grid.cellVolume(0);
    const double before = std::accumulate(alpha.begin(), alpha.end(), 0.0) * cell;
    const double removed = dropResidue(grid, alpha, start);
    EXPECT_NEAR(removed / cell, 0.1 + 0.45 + 0.05, 1e-12);
    EXPECT_NEAR(std::accumulate(alpha.begin(), alpha.end(), 0.0) * cell + removed, before, 1e-12 * before);
    EXPECT_DOUBLE_EQ(at(20, 5, 10), 0.0);
    EXPECT_DOUBLE_EQ(at(21, 5, 10), 0.0);
    EXPECT_DOUBLE_EQ(at(0, 5, 15), 0.0);
    EXPECT_DOUBLE_EQ(at(11, 10, 8), 0.2);
    EXPECT_DOUBLE_EQ(at(5, 19, 8), 0.4);
    EXPECT_DOUBLE_EQ(at(7, 7, 1), 0.3);
    EXPECT_DOUBLE_EQ(at(25, 15, 3), 0.35);
    EXPECT_DOUBLE_EQ(at(26, 15, 3), 0.2);
    std::vector<double> tooFew(3, 0.0);
    EXPECT_THROW(dropResidue(grid, tooFew, tooFew), InputError);
    EXPECT_THROW(dropResidue(grid, alpha, tooFew), InputError);
}

namespace {

// The default study's layer 1 along z: a 0.3 mm plate below the floor at 0,
// the blade 60 um above it and 100 um of gas over the blade; uniform 10 um
// cells from 0.2 mm below the floor to 40 um above the blade.
const ZGrading layerOneGrading{-200 * um, 100 * um, 1.5, 50 * um};

std::vector<double> layerOneZNodes()
{
    return gradedZNodes(-300 * um, 160 * um, 10 * um, layerOneGrading);
}

} // namespace

TEST(GradedZNodes, UniformBandIsTheUniformMeshsNodesAndTheZonesGrowWithinTheBounds)
{
    const std::vector<double> nodes = layerOneZNodes();
    const CartesianGrid uniform({0, 0, -300 * um}, {100 * um, 100 * um, 160 * um}, 10 * um, {});
    ASSERT_EQ(nodes.front(), -300 * um);
    ASSERT_EQ(nodes.back(), 160 * um);
    // The band's nodes are the uniform mesh's to the bit.
    const auto bandStart = std::find(nodes.begin(), nodes.end(), uniform.node(2, 10));
    ASSERT_NE(bandStart, nodes.end());
    for (std::int64_t k = 10; k <= 40; ++k)
        EXPECT_EQ(bandStart[k - 10], uniform.node(2, k)) << "band node " << k;
    std::vector<double> widths;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
        widths.push_back(nodes[k + 1] - nodes[k]);
    for (std::size_t k = 0; k < widths.size(); ++k)
    {
        EXPECT_GE(widths[k], 10 * um * (1 - 1e-9)) << "cell " << k;
        EXPECT_LE(widths[k], 50 * um * (1 + 1e-9)) << "cell " << k;
        if (k > 0)
        {
            const double ratio = std::max(widths[k] / widths[k - 1], widths[k - 1] / widths[k]);
            EXPECT_LE(ratio, 1.5 * (1 + 1e-9)) << "cells " << k - 1 << " and " << k;
        }
    }
    // 100 um below: 4 cells (15 + 22.5 + 33.75 + 50.6 um scaled by 0.82);
    // 60 um above: 3 (15 + 22.5 + 33.75 scaled by 0.84); 30 in the band.
    EXPECT_EQ(widths.size(), 4u + 30u + 3u);
}

TEST(GradedZNodes, BadBandsAndRatiosAreErrors)
{
    const double h = 10 * um;
    // Not a whole number of cells, or not on the uniform lattice from the bottom.
    EXPECT_THROW(gradedZNodes(-300 * um, 160 * um, h, {-200 * um, 95 * um, 1.5, 50 * um}), InputError);
    EXPECT_THROW(gradedZNodes(-300 * um, 160 * um, h, {-205 * um, 95 * um, 1.5, 50 * um}), InputError);
    // A zone of less than a cell above the band.
    EXPECT_THROW(gradedZNodes(-300 * um, 160 * um, h, {-200 * um, 155 * um, 1.5, 50 * um}), InputError);
    EXPECT_THROW(gradedZNodes(-300 * um, 160 * um, h, {-200 * um, 100 * um, 1.0, 50 * um}), InputError);
    EXPECT_THROW(gradedZNodes(-300 * um, 160 * um, h, {-200 * um, 100 * um, 1.5, 5 * um}), InputError);
    EXPECT_THROW(gradedZNodes(-300 * um, 160 * um, h, {200 * um, 300 * um, 1.5, 50 * um}), InputError);
    // A band reaching past the domain is clipped to it: uniform throughout.
    EXPECT_EQ(gradedZNodes(-300 * um, 160 * um, h, {-400 * um, 200 * um, 1.5, 50 * um}).size(), 47u);
}

TEST(Voxelise, GradedGridHoldsTheUniformGridsMetalAndItsBandCellsExactly)
{
    const std::array<bool, 3> periodic{false, true, false};
    const CartesianGrid uniform({0, 0, -300 * um}, {300 * um, 200 * um, 160 * um}, 10 * um, periodic);
    const CartesianGrid graded({0, 0, -300 * um}, {300 * um, 200 * um, 160 * um}, 10 * um, periodic,
                               layerOneZNodes());
    ASSERT_TRUE(graded.graded());
    // Powder on the floor at 0 below the blade (60 um), one across y's period.
    const std::vector<Particle> particles{sphere(100, 100, 16, 16), sphere(153, 101, 25, 22.5),
                                          sphere(200, 195, 12, 12), sphere(60, 40, 40, 15)};
    const MetalFraction u = voxelise(particles, uniform, 0.0);
    const MetalFraction g = voxelise(particles, graded, 0.0);
    EXPECT_NEAR(g.report.metalVolume / u.report.metalVolume, 1.0, 1e-12);
    EXPECT_NEAR(fractionSum(g, graded) / g.report.metalVolume, 1.0, 1e-12);
    EXPECT_NEAR(g.report.floorVolume / u.report.floorVolume, 1.0, 1e-12);
    const std::int64_t layer = uniform.cells(0) * uniform.cells(1);
    for (std::int64_t k = 0; k < graded.cells(2); ++k)
    {
        const std::int64_t kUniform = uniform.cellAt(2, graded.node(2, k) + 1e-3 * um);
        const bool inBand = graded.width(2, k) == uniform.width(2, kUniform)
                         && graded.node(2, k) == uniform.node(2, kUniform);
        for (std::int64_t cell = 0; cell < layer; ++cell)
        {
            const double a = g.alpha[k * layer + cell];
            if (inBand)
                ASSERT_NEAR(a, u.alpha[kUniform * layer + cell], 1e-12) << "band layer " << k;
            else
                ASSERT_EQ(a, graded.node(2, k) < 0.0 ? 1.0 : 0.0) << "graded layer " << k;
        }
    }

    // Layer 2's grid (the band 60 um higher) takes layer 1's metal, graded
    // or uniform, with its volume.
    const CartesianGrid layerTwo({0, 0, -300 * um}, {300 * um, 200 * um, 220 * um}, 10 * um, periodic,
                                 gradedZNodes(-300 * um, 220 * um, 10 * um, {-140 * um, 160 * um, 1.5, 50 * um}));
    for (const auto& [grid, metal] : {std::make_pair(&uniform, &u), std::make_pair(&graded, &g)})
    {
        MetalFraction next = voxelise({}, layerTwo, std::nullopt);
        addSolidBelow(next, layerTwo, *grid, metal->alpha);
        EXPECT_NEAR(next.report.metalVolume / metal->report.metalVolume, 1.0, 1e-12);
        EXPECT_NEAR(fractionSum(next, layerTwo) / next.report.metalVolume, 1.0, 1e-12);
    }
}
