#pragma once
// The process's one Embree device (Embree 3, Debian's libembree-dev): created the first time a
// mesh is built, from whichever thread that is, and kept for the life of the process (every
// Embree scene holds a reference to it, so no static destruction order can free it early).
// Every byte Embree allocates through it is counted (its memory monitor), so a mesh can
// report what its acceleration structure costs.

#include <embree3/rtcore.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace hillray {

RTCDevice embreeDevice();

// Bytes Embree holds right now, over all scenes of the device (allocations minus frees).
std::int64_t embreeBytesInUse();

// Throws std::runtime_error naming `what` and Embree's error, if the device has one pending.
void throwIfEmbreeError(const char* what);

}  // namespace hillray
