// surface-bridge: the command-line tool between LIGGGHTS and OpenFOAM.
#include "arguments.hpp"
#include "commands.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace {

const char* const usage =
    "usage: surface-bridge <verb> [options]\n"
    "verbs:\n"
    "  voxelise     LIGGGHTS dump + floor -> OpenFOAM case with alpha.metal and T\n"
    "  bed-metrics  raked bed(s) -> coverage, packing, height map, effective gap\n"
    "  repose-angle pile(s) -> angle of repose\n"
    "  sample       melted layer (OpenFOAM case) -> floor STL of the next layer,\n"
    "               height map, roughness, volumes\n"
    "  particles-vtp LIGGGHTS dump -> VTK PolyData (.vtp) of the particles for ParaView\n"
    "  foam-dictionary OpenFOAM dictionary or field -> its entries as JSON\n"
    "Run `surface-bridge <verb> --help` for the options of a verb.\n";

} // namespace

int main(int argc, char** argv)
{
    const std::vector<std::string> words(argv + std::min(argc, 2), argv + argc);
    const std::string verb = argc > 1 ? argv[1] : "";
    try
    {
        if (verb == "voxelise")
            return surface_bridge::runVoxelise(surface_bridge::Arguments(verb, words), std::cout);
        if (verb == "bed-metrics")
            return surface_bridge::runBedMetrics(surface_bridge::Arguments(verb, words), std::cout);
        if (verb == "repose-angle")
            return surface_bridge::runReposeAngle(surface_bridge::Arguments(verb, words), std::cout);
        if (verb == "sample")
            return surface_bridge::runSample(surface_bridge::Arguments(verb, words), std::cout);
        if (verb == "particles-vtp")
            return surface_bridge::runParticlesVtp(surface_bridge::Arguments(verb, words), std::cout);
        if (verb == "foam-dictionary")
            return surface_bridge::runFoamDictionary(surface_bridge::Arguments(verb, words), std::cout);
        if (verb == "--help" || verb == "-h")
        {
            std::cout << usage;
            return 0;
        }
        std::cerr << (verb.empty() ? "" : "surface-bridge: unknown verb '" + verb + "'\n") << usage;
        return 2;
    }
    catch (const std::exception& error)
    {
        std::cerr << "surface-bridge " << verb << ": error: " << error.what() << '\n';
        return 1;
    }
}
