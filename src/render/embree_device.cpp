#include "render/embree_device.h"

#include "core/check.h"
#include "core/error.h"

namespace strider {
namespace {

// Embree calls this on the failing thread before the call returns; the
// message joins the exception check_embree throws.
thread_local std::string last_embree_message;

void on_embree_error(void*, RTCError, const char* message) { last_embree_message = message ? message : ""; }

const char* embree_error_name(RTCError e) {
  switch (e) {
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "error";
  }
}

}  // namespace

std::string embree_isa() { return __builtin_cpu_supports("avx2") ? "avx2" : "sse4.2"; }

RTCDevice embree_device() {
  static RTCDevice device = [] {
    std::string config = "isa=" + embree_isa();
    RTCDevice d = rtcNewDevice(config.c_str());
    if (!d) fail("cannot create the Embree device (" + config + "): " + embree_error_name(rtcGetDeviceError(nullptr)));
    rtcSetDeviceErrorFunction(d, on_embree_error, nullptr);
    return d;
  }();
  return device;
}

void check_embree(const char* what) {
  const RTCError e = rtcGetDeviceError(embree_device());
  if (e == RTC_ERROR_NONE) return;
  std::string detail = std::string(what) + ": " + embree_error_name(e);
  if (!last_embree_message.empty()) detail += " (" + last_embree_message + ")";
  last_embree_message.clear();
  if (e == RTC_ERROR_OUT_OF_MEMORY) fail("Embree ran out of memory building the scene: " + detail);
  check_failed(__FILE__, __LINE__, "Embree call succeeded", detail);
}

RTCGeometry new_geometry(RTCGeometryType type) {
  RTCGeometry g = rtcNewGeometry(embree_device(), type);
  check_embree("rtcNewGeometry");
  STRIDER_CHECK(g != nullptr, "rtcNewGeometry gave no geometry");
  return g;
}

void* new_geometry_buffer(RTCGeometry g, RTCBufferType type, RTCFormat format, size_t item_bytes, size_t count) {
  void* data = rtcSetNewGeometryBuffer(g, type, 0, format, item_bytes, count);
  check_embree("rtcSetNewGeometryBuffer");
  STRIDER_CHECK(data != nullptr, "rtcSetNewGeometryBuffer gave no buffer");
  return data;
}

}  // namespace strider
