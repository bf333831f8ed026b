// The process's one Embree device and the checks around every Embree call
// that can fail. Embree reports errors per thread through
// rtcGetDeviceError; check_embree turns one into an exception right where it
// happened: running out of memory is the environment's error (InputError),
// anything else is strider misusing Embree (InternalError, core/check.h).
#pragma once
#include <embree3/rtcore.h>

#include <cstddef>
#include <string>

namespace strider {

RTCDevice embree_device();
std::string embree_isa();  // "avx2" where the CPU has it, else "sse4.2" (pinned for goldens)

// Throws if the calling thread's last Embree call failed; `what` names it.
void check_embree(const char* what);
// rtcNewGeometry, checked.
RTCGeometry new_geometry(RTCGeometryType type);
// rtcSetNewGeometryBuffer, checked: `count` items of `item_bytes` each.
void* new_geometry_buffer(RTCGeometry g, RTCBufferType type, RTCFormat format, size_t item_bytes, size_t count);

}  // namespace strider
