#pragma once

#include "arguments.hpp"

#include <ostream>

namespace surface_bridge {

int runVoxelise(Arguments arguments, std::ostream& out);
int runBedMetrics(Arguments arguments, std::ostream& out);
int runReposeAngle(Arguments arguments, std::ostream& out);
int runSample(Arguments arguments, std::ostream& out);
int runParticlesVtp(Arguments arguments, std::ostream& out);
int runFoamDictionary(Arguments arguments, std::ostream& out);

} // namespace surface_bridge
