#include "surface_bridge/voxelise.hpp"

#include "surface_bridge/error.hpp"
#include "surface_bridge/sphere_box_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace surface_bridge {
namespace {

// Cell-index range [first, last] that an interval [from, to] touches, clipped
// to the grid; empty when first > last.
struct IndexRange
{
    std::int64_t first;
    std::int64_t last;
};

IndexRange touchedCells(const CartesianGrid& grid, int axis, double from, double to)
{
    return {std::max<std::int64_t>(grid.cellAt(axis, from), 0),
            std::min(grid.cellAt(axis, to), grid.cells(axis) - 1)};
}

// Offsets of the periodic images of a sphere (itself included) that reach
// into the grid.
std::vector<Eigen::Vector3d> periodicImages(const CartesianGrid& grid, const Eigen::Vector3d& centre,
                                            double radius)
{
    std::vector<Eigen::Vector3d> images{centre};
    for (int axis = 0; axis < 3; ++axis)
    {
        if (!grid.periodic(axis))
            continue;
        const double length = grid.extent(axis);
        const std::size_t count = images.size();
        for (std::size_t n = 0; n < count; ++n)
        {
            for (const double shift : {-length, length})
            {
                Eigen::Vector3d image = images[n];
                image[axis] += shift;
                if (image[axis] + radius > grid.lower()[axis]
                    && image[axis] - radius < grid.upper()[axis])
                    images.push_back(image);
            }
        }
    }
    return images;
}

Eigen::Vector3d wrapIntoPeriodicDirections(const CartesianGrid& grid, Eigen::Vector3d position)
{
    for (int axis = 0; axis < 3; ++axis)
    {
        if (!grid.periodic(axis))
            continue;
        const double length = grid.extent(axis);
        double offset = std::fmod(position[axis] - grid.lower()[axis], length);
        if (offset < 0.0)
            offset += length;
        position[axis] = grid.lower()[axis] + offset;
    }
    return position;
}

// Adds one sphere's volume to the cells it touches, computing each orthant
// volume once per grid node and sharing it between the eight cells around
// the node. Returns the volume added.
double addSphere(const CartesianGrid& grid, const Eigen::Vector3d& centre, double radius,
                 double floorHeight, std::vector<double>& cellVolume, std::vector<double>& nodeCache)
{
    const double bottom = std::max(centre.z() - radius, floorHeight);
    const IndexRange rx = touchedCells(grid, 0, centre.x() - radius, centre.x() + radius);
    const IndexRange ry = touchedCells(grid, 1, centre.y() - radius, centre.y() + radius);
    const IndexRange rz = touchedCells(grid, 2, bottom, centre.z() + radius);
    if (rx.first > rx.last || ry.first > ry.last || rz.first > rz.last || bottom >= centre.z() + radius)
        return 0.0;

    const std::int64_t nx = rx.last - rx.first + 2;
    const std::int64_t ny = ry.last - ry.first + 2;
    const std::int64_t nz = rz.last - rz.first + 2;
    auto scaled = [&](int axis, std::int64_t index, double clampBelow) {
        const double coordinate = std::max(grid.node(axis, index), clampBelow);
        return std::clamp((coordinate - centre[axis]) / radius, -1.0, 1.0);
    };
    constexpr double noClamp = -std::numeric_limits<double>::infinity();
    nodeCache.resize(nx * ny * nz);
    for (std::int64_t k = 0; k < nz; ++k)
    {
        const double c = scaled(2, rz.first + k, floorHeight);
        for (std::int64_t j = 0; j < ny; ++j)
        {
            const double b = scaled(1, ry.first + j, noClamp);
            for (std::int64_t i = 0; i < nx; ++i)
                nodeCache[i + nx * (j + ny * k)] =
                    unitBallOrthantVolume(scaled(0, rx.first + i, noClamp), b, c);
        }
    }

    const double r3 = radius * radius * radius;
    double added = 0.0;
    for (std::int64_t k = 0; k + 1 < nz; ++k)
        for (std::int64_t j = 0; j + 1 < ny; ++j)
            for (std::int64_t i = 0; i + 1 < nx; ++i)
            {
                auto w = [&](std::int64_t di, std::int64_t dj, std::int64_t dk) {
                    return nodeCache[(i + di) + nx * ((j + dj) + ny * (k + dk))];
                };
                const double volume =
                    r3 * (w(0, 0, 0) - w(1, 0, 0) - w(0, 1, 0) + w(1, 1, 0)
                          - w(0, 0, 1) + w(1, 0, 1) + w(0, 1, 1) - w(1, 1, 1));
                if (volume <= 0.0)
                    continue;
                cellVolume[grid.cellIndex(rx.first + i, ry.first + j, rz.first + k)] += volume;
                added += volume;
            }
    return added;
}

} // namespace

MetalFraction voxelise(const std::vector<Particle>& particles, const CartesianGrid& grid,
                       std::optional<double> floorHeight)
{
    MetalFraction result;
    VoxeliseReport& report = result.report;
    // Metal volume per cell first; fractions at the end.
    std::vector<double>& metal = result.alpha;
    metal.assign(grid.cellCount(), 0.0);
    const double floorTop = floorHeight.value_or(-std::numeric_limits<double>::infinity());

    std::vector<double> nodeCache;
    report.particles = particles.size();
    for (const Particle& particle : particles)
    {
        const double whole = sphereVolume(particle.radius);
        const double inFloor = sphereVolumeBelow(particle.position.z(), particle.radius, floorTop);
        double inside = 0.0;
        const Eigen::Vector3d centre = wrapIntoPeriodicDirections(grid, particle.position);
        for (const Eigen::Vector3d& image : periodicImages(grid, centre, particle.radius))
            inside += addSphere(grid, image, particle.radius, floorTop, metal, nodeCache);

        const double clipped = std::max(whole - inFloor - inside, 0.0);
        report.particleVolume += whole;
        report.floorOverlapVolume += inFloor;
        report.clippedVolume += clipped;
        // Rounding leaves ~1e-15 of the sphere volume unaccounted for inside.
        if (clipped > 1e-9 * whole)
            ++report.particlesClipped;
        if (inside == 0.0 && inFloor < whole)
            ++report.particlesOutside;
    }

    for (std::int64_t k = 0; k < grid.cells(2); ++k)
    {
        const double cellVolume = grid.cellVolume(k);
        const double floorFraction = std::clamp((floorTop - grid.node(2, k)) / grid.width(2, k), 0.0, 1.0);
        report.floorVolume += floorFraction * cellVolume * grid.cells(0) * grid.cells(1);
        const std::int64_t first = grid.cellIndex(0, 0, k);
        const std::int64_t end = first + grid.cells(0) * grid.cells(1);
        for (std::int64_t cell = first; cell < end; ++cell)
        {
            const double fraction = metal[cell] / cellVolume + floorFraction;
            if (fraction > 1.0)
                report.overlapExcessVolume += (fraction - 1.0) * cellVolume;
            metal[cell] = std::min(fraction, 1.0);
            report.metalVolume += metal[cell] * cellVolume;
        }
    }
    return result;
}

void addSolidBelow(MetalFraction& metal, const CartesianGrid& grid, const CartesianGrid& below,
                   const std::vector<double>& solidFraction)
{
    const double tolerance = 1e-6 * grid.cellSize();
    bool sameColumns = below.cells(0) == grid.cells(0) && below.cells(1) == grid.cells(1)
                    && std::abs(below.lower().z() - grid.lower().z()) < tolerance
                    && below.upper().z() <= grid.upper().z() + tolerance;
    for (int axis = 0; axis < 2 && sameColumns; ++axis)
        for (std::int64_t i = 0; i <= grid.cells(axis) && sameColumns; ++i)
            sameColumns = std::abs(below.node(axis, i) - grid.node(axis, i)) < tolerance;
    if (!sameColumns)
        throw InputError("the solid below does not lie below the new grid: it needs the same x, y cells and "
                         "bottom and a top no higher than the new one's");
    if (solidFraction.size() != static_cast<std::size_t>(below.cellCount()))
        throw InputError("the solid below has " + std::to_string(solidFraction.size()) + " cells, not the "
                         + std::to_string(below.cellCount()) + " of its grid");
    const auto layerCells = static_cast<std::size_t>(grid.cells(0) * grid.cells(1));
    VoxeliseReport& report = metal.report;
    // Each new cell takes the solid of the old cells of its column by the
    // share of its height they overlap: the metal volume is kept exactly.
    std::int64_t first = 0;
    for (std::int64_t k = 0; k < grid.cells(2); ++k)
    {
        const double zLow = grid.node(2, k), zHigh = grid.node(2, k + 1);
        while (first < below.cells(2) && below.node(2, first + 1) <= zLow)
            ++first;
        for (std::int64_t m = first; m < below.cells(2) && below.node(2, m) < zHigh; ++m)
        {
            const double overlap = std::min(zHigh, below.node(2, m + 1)) - std::max(zLow, below.node(2, m));
            if (overlap <= 0.0)
                continue;
            const double share = overlap / grid.width(2, k);
            for (std::size_t column = 0; column < layerCells; ++column)
            {
                const double solid = std::clamp(solidFraction[m * layerCells + column], 0.0, 1.0) * share;
                double& alpha = metal.alpha[k * layerCells + column];
                const double kept = std::min(alpha + solid, 1.0);
                report.solidBelowVolume += solid * grid.cellVolume(k);
                report.overlapExcessVolume += (alpha + solid - kept) * grid.cellVolume(k);
                report.metalVolume += (kept - alpha) * grid.cellVolume(k);
                alpha = kept;
            }
        }
    }
}

double dropResidue(const CartesianGrid& grid, std::vector<double>& alpha, const std::vector<double>& start)
{
    if (alpha.size() != static_cast<std::size_t>(grid.cellCount()) || start.size() != alpha.size())
        throw InputError("the metal fractions have " + std::to_string(alpha.size()) + " and "
                         + std::to_string(start.size()) + " cells, not the " + std::to_string(grid.cellCount())
                         + " of their grid");
    const std::array<std::int64_t, 3> n{grid.cells(0), grid.cells(1), grid.cells(2)};
    // Decided on the field as it is, then applied: a removal must not detach
    // a neighbour.
    std::vector<std::int64_t> detached;
    for (std::int64_t k = 0; k < n[2]; ++k)
        for (std::int64_t j = 0; j < n[1]; ++j)
            for (std::int64_t i = 0; i < n[0]; ++i)
            {
                const std::int64_t cell = grid.cellIndex(i, j, k);
                if (alpha[cell] <= 0.0 || alpha[cell] >= 0.5 || start[cell] > 1e-6)
                    continue;
                bool attached = false;
                const std::array<std::int64_t, 3> at{i, j, k};
                for (int axis = 0; axis < 3 && !attached; ++axis)
                    for (const std::int64_t step : {-1, 1})
                    {
                        std::array<std::int64_t, 3> next = at;
                        next[axis] += step;
                        if ((next[axis] < 0 || next[axis] >= n[axis]) && !grid.periodic(axis))
                            continue;
                        next[axis] = grid.wrap(next[axis], axis);
                        if (alpha[grid.cellIndex(next[0], next[1], next[2])] > 0.5)
                        {
                            attached = true;
                            break;
                        }
                    }
                if (!attached)
                    detached.push_back(cell);
            }
    double removed = 0.0;
    for (const std::int64_t cell : detached)
    {
        removed += alpha[cell] * grid.cellVolume(grid.cellOf(cell)[2]);
        alpha[cell] = 0.0;
    }
    return removed;
}

std::optional<std::pair<double, double>> mixedExtent(const CartesianGrid& grid, const std::vector<double>& alpha,
                                                     double pureTolerance)
{
    const auto layerCells = static_cast<std::size_t>(grid.cells(0) * grid.cells(1));
    std::optional<std::pair<double, double>> extent;
    for (std::int64_t k = 0; k < grid.cells(2); ++k)
    {
        const auto begin = alpha.begin() + k * layerCells;
        const bool mixed = std::any_of(begin, begin + layerCells, [&](double a) {
            return a > pureTolerance && a < 1.0 - pureTolerance;
        });
        if (!mixed)
            continue;
        if (!extent)
            extent = std::make_pair(grid.node(2, k), grid.node(2, k + 1));
        extent->second = grid.node(2, k + 1);
    }
    return extent;
}

} // namespace surface_bridge
