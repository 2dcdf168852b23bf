// Times voxelising 1e5 particles into about 1e7 cells against writing the
// resulting alpha.metal field, in one run on one machine, and prints both and
// their ratio. Particles: a jittered lattice (50 um pitch, so no overlaps) of
// log-normal diameters around D50 = 31.9 um, as in a powder bed.
#include "surface_bridge/openfoam_case.hpp"
#include "surface_bridge/voxelise.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

using namespace surface_bridge;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv)
{
    const std::filesystem::path out = argc > 1 ? argv[1] : "voxelise-benchmark-case";
    constexpr double um = 1e-6, pitch = 50 * um;
    const int nx = 100, ny = 50, nz = 20;
    std::mt19937_64 rng(42);
    std::lognormal_distribution<double> diameter(std::log(31.9 * um), std::log(1.35));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Particle> particles;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                Particle p;
                p.radius = 0.5 * std::clamp(diameter(rng), 15 * um, 48 * um);
                const double slack = 0.5 * pitch - p.radius;
                p.position = Eigen::Vector3d((i + 0.5) * pitch, (j + 0.5) * pitch, (k + 0.5) * pitch)
                           + slack * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) / std::sqrt(3.0);
                particles.push_back(p);
            }
    const CartesianGrid grid({0, 0, 0}, {nx * pitch, ny * pitch, nz * pitch}, 10 * um,
                           {false, true, false});

    // Alternate the two, three times each, and compare medians: the machine is noisy.
    std::vector<double> voxeliseSeconds, writeSeconds;
    VoxeliseReport report;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
        const auto start = Clock::now();
        const MetalFraction metal = voxelise(particles, grid, std::nullopt);
        const auto voxelised = Clock::now();
        std::filesystem::remove_all(out);
        OpenFoamCaseWriter(out, out.filename().string(), grid)
            .writeField("alpha.metal", "[0 0 0 0 0 0 0]", metal.alpha);
        const auto written = Clock::now();
        voxeliseSeconds.push_back(std::chrono::duration<double>(voxelised - start).count());
        writeSeconds.push_back(std::chrono::duration<double>(written - voxelised).count());
        report = metal.report;
        std::filesystem::remove_all(out);
    }
    const auto median = [](std::vector<double> values) {
        std::sort(values.begin(), values.end());
        return values[values.size() / 2];
    };
    std::printf("particles            %zu\n", particles.size());
    std::printf("cells                %lld\n", static_cast<long long>(grid.cellCount()));
    std::printf("metal volume error   %.3e (relative to the sum of sphere volumes)\n",
                report.metalVolume / report.particleVolume - 1.0);
    std::printf("voxelise_seconds     %.3f (median of 3)\n", median(voxeliseSeconds));
    std::printf("write_seconds        %.3f (median of 3, ASCII alpha.metal)\n", median(writeSeconds));
    std::printf("voxelise_over_write  %.2f\n", median(voxeliseSeconds) / median(writeSeconds));
    return 0;
}
