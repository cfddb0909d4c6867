#include "render/accel/embree_device.hpp"

#include <atomic>

namespace hillray {
namespace {

std::atomic<std::int64_t> bytesInUse{0};

bool countBytes(void*, std::ptrdiff_t bytes, bool) noexcept {
  bytesInUse.fetch_add(bytes, std::memory_order_relaxed);
  return true;  // never refuse: running out of memory is reported as Embree's error
}

const char* errorName(RTCError error) {
  switch (error) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unknown error";
}

RTCDevice createDevice() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (device == nullptr) {
    throw std::runtime_error(std::string("Embree: cannot create a device: ") +
                             errorName(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceMemoryMonitorFunction(device, countBytes, nullptr);
  return device;
}

}  // namespace

RTCDevice embreeDevice() {
  static const RTCDevice device = createDevice();  // thread-safe initialisation (C++11)
  return device;
}

std::int64_t embreeBytesInUse() { return bytesInUse.load(std::memory_order_relaxed); }

void throwIfEmbreeError(const char* what) {
  const RTCError error = rtcGetDeviceError(embreeDevice());
  if (error != RTC_ERROR_NONE) {
    throw std::runtime_error(std::string("Embree: ") + what + ": " + errorName(error));
  }
}

}  // namespace hillray
