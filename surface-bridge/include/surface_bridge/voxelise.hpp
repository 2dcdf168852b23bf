// Particles and a flat floor to the metal volume fraction of every cell.
//
// Each particle adds the exact volume of its sphere inside each cell it
// touches (sphere_box_volume.hpp), so the cost grows with the number of cells
// the particles touch, not with particles times cells. The floor is solid
// below its height; particle volume below the floor is already metal and is
// not counted twice. Across a periodic direction a particle contributes on
// both sides; across a non-periodic window boundary only its volume inside
// counts, and the report says how much was left out.
#pragma once

#include "surface_bridge/particle.hpp"
#include "surface_bridge/cartesian_grid.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace surface_bridge {

struct VoxeliseReport
{
    std::size_t particles = 0;
    std::size_t particlesClipped = 0;   // partly or wholly outside the window
    std::size_t particlesOutside = 0;   // wholly outside the window
    double particleVolume = 0.0;        // all spheres, whole
    double floorOverlapVolume = 0.0;    // sphere volume inside the floor
    double clippedVolume = 0.0;         // sphere volume outside the window
    double overlapExcessVolume = 0.0;   // removed where fractions summed above 1
    double floorVolume = 0.0;           // floor inside the window
    double solidBelowVolume = 0.0;      // metal of a previous layer (addSolidBelow)
    double metalVolume = 0.0;           // sum of alpha times cell volume
};

struct MetalFraction
{
    std::vector<double> alpha;          // one value per cell, blockMesh order
    VoxeliseReport report;
};

MetalFraction voxelise(const std::vector<Particle>& particles, const CartesianGrid& grid,
                       std::optional<double> floorHeight);

// Adds the solid a new layer lies on: solidFraction is the metal fraction of
// the cells of `below` (the grid of the previous layer's case, same x, y
// cells and bottom, its top at most the new one's), as the final field of
// that case holds it. Each cell of the grid takes the solid of the cells of
// its column that it overlaps along z, by the share of its height they
// overlap, so the metal volume is kept to round-off on uniform and graded
// grids alike. Values are clamped to [0, 1] (VoF leaves ~1e-8 outside);
// metal summed above 1 is removed and reported like particle overlaps.
// Throws InputError unless the grids share their columns and bottom.
void addSolidBelow(MetalFraction& metal, const CartesianGrid& grid, const CartesianGrid& below,
                   const std::vector<double>& solidFraction);

// Removes the residue a melt left in the gas: sets to 0 each cell with
// alpha < 0.5 that has no face neighbour (across periodic boundaries too)
// with alpha > 0.5 and held no metal (at most 1e-6) in `start`, the field
// the melt started from; the solver's metalDispersion counts the same
// cells. Resolved bodies (cells above one half, with their diffuse edges)
// are kept, and so are powder particles too small for a cell above one
// half, which held their metal from the start. Returns the metal volume
// removed.
double dropResidue(const CartesianGrid& grid, std::vector<double>& alpha, const std::vector<double>& start);

// The z range (bottom of the lowest, top of the highest horizontal layer of
// the grid) of the cells whose alpha lies strictly between pureTolerance and
// 1 - pureTolerance; none if every cell is pure.
std::optional<std::pair<double, double>> mixedExtent(const CartesianGrid& grid, const std::vector<double>& alpha,
                                                     double pureTolerance);

} // namespace surface_bridge
