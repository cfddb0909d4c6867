// Embree's C API without linking libembree3: each function hillray calls is defined here and
// forwards to the library's own, which is opened with dlopen (with TBB, which it needs) the
// first time any of them is called, so a scene without a triangle mesh never loads either
// (about 1 ms of CPU per process, docs/performance.md, "Start-up").
//
// The definitions repeat Embree's declarations (embree3/rtcore.h), so the compiler checks each
// one against them; a call to an Embree function not defined here is a link error, never a
// silent load of the library at start-up. A program that links libembree3 itself (the mesh
// benchmark, which measures raw Embree) takes the library's definitions and none of these.
#include <embree3/rtcore.h>

#include <dlfcn.h>

#include <stdexcept>
#include <string>

#ifndef HILLRAY_EMBREE_LIBRARY
#error "HILLRAY_EMBREE_LIBRARY (the soname of the Embree library built against) must be defined"
#endif

// The functions forwarded, X(name) each.
#define HILLRAY_EMBREE_FUNCTIONS(X)                                                                       \
  X(rtcNewDevice) X(rtcGetDeviceError) X(rtcSetDeviceMemoryMonitorFunction) X(rtcNewScene)               \
  X(rtcReleaseScene) X(rtcSetSceneFlags) X(rtcSetSceneBuildQuality) X(rtcCommitScene) X(rtcNewGeometry) \
  X(rtcReleaseGeometry) X(rtcCommitGeometry) X(rtcAttachGeometry) X(rtcSetGeometryUserData)              \
  X(rtcSetGeometryUserPrimitiveCount) X(rtcSetGeometryBoundsFunction) X(rtcSetGeometryIntersectFunction) \
  X(rtcSetGeometryOccludedFunction) X(rtcIntersect1) X(rtcIntersect4) X(rtcIntersect8) X(rtcIntersect16) \
  X(rtcOccluded1) X(rtcOccluded4) X(rtcOccluded8) X(rtcOccluded16)

namespace {

struct EmbreeLibrary {
#define HILLRAY_EMBREE_POINTER(name) decltype(&::name) name = nullptr;
  HILLRAY_EMBREE_FUNCTIONS(HILLRAY_EMBREE_POINTER)
#undef HILLRAY_EMBREE_POINTER
};

// Throws std::runtime_error when the library or one of its functions cannot be found.
EmbreeLibrary openLibrary() {
  const std::string unavailable =
      "Embree, which hillray uses for triangle meshes, is not available: cannot load " HILLRAY_EMBREE_LIBRARY " (";
  // Never closed: Embree's device lives as long as the process (embree_device.hpp).
  void* handle = ::dlopen(HILLRAY_EMBREE_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw std::runtime_error(unavailable + (why ? why : "unknown error") + ")");
  }
  EmbreeLibrary library;
#define HILLRAY_EMBREE_RESOLVE(name)                                                         \
  library.name = reinterpret_cast<decltype(library.name)>(::dlsym(handle, #name));           \
  if (library.name == nullptr) throw std::runtime_error(unavailable + "it has no " #name ")");
  HILLRAY_EMBREE_FUNCTIONS(HILLRAY_EMBREE_RESOLVE)
#undef HILLRAY_EMBREE_RESOLVE
  return library;
}

// Opened on the first call from any thread (a thread-safe static); tried again after a failure.
const EmbreeLibrary& embree() {
  static const EmbreeLibrary library = openLibrary();
  return library;
}

}  // namespace

RTCDevice rtcNewDevice(const char* config) { return embree().rtcNewDevice(config); }
RTCError rtcGetDeviceError(RTCDevice device) { return embree().rtcGetDeviceError(device); }
void rtcSetDeviceMemoryMonitorFunction(RTCDevice device, RTCMemoryMonitorFunction monitor, void* user) {
  embree().rtcSetDeviceMemoryMonitorFunction(device, monitor, user);
}
RTCScene rtcNewScene(RTCDevice device) { return embree().rtcNewScene(device); }
void rtcReleaseScene(RTCScene scene) { embree().rtcReleaseScene(scene); }
void rtcSetSceneFlags(RTCScene scene, RTCSceneFlags flags) { embree().rtcSetSceneFlags(scene, flags); }
void rtcSetSceneBuildQuality(RTCScene scene, RTCBuildQuality quality) {
  embree().rtcSetSceneBuildQuality(scene, quality);
}
void rtcCommitScene(RTCScene scene) { embree().rtcCommitScene(scene); }
RTCGeometry rtcNewGeometry(RTCDevice device, RTCGeometryType type) { return embree().rtcNewGeometry(device, type); }
void rtcReleaseGeometry(RTCGeometry geometry) { embree().rtcReleaseGeometry(geometry); }
void rtcCommitGeometry(RTCGeometry geometry) { embree().rtcCommitGeometry(geometry); }
unsigned int rtcAttachGeometry(RTCScene scene, RTCGeometry geometry) {
  return embree().rtcAttachGeometry(scene, geometry);
}
void rtcSetGeometryUserData(RTCGeometry geometry, void* pointer) { embree().rtcSetGeometryUserData(geometry, pointer); }
void rtcSetGeometryUserPrimitiveCount(RTCGeometry geometry, unsigned int count) {
  embree().rtcSetGeometryUserPrimitiveCount(geometry, count);
}
void rtcSetGeometryBoundsFunction(RTCGeometry geometry, RTCBoundsFunction bounds, void* user) {
  embree().rtcSetGeometryBoundsFunction(geometry, bounds, user);
}
void rtcSetGeometryIntersectFunction(RTCGeometry geometry, RTCIntersectFunctionN intersect) {
  embree().rtcSetGeometryIntersectFunction(geometry, intersect);
}
void rtcSetGeometryOccludedFunction(RTCGeometry geometry, RTCOccludedFunctionN occluded) {
  embree().rtcSetGeometryOccludedFunction(geometry, occluded);
}
void rtcIntersect1(RTCScene scene, RTCIntersectContext* context, RTCRayHit* rayhit) {
  embree().rtcIntersect1(scene, context, rayhit);
}
void rtcIntersect4(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit4* rayhit) {
  embree().rtcIntersect4(valid, scene, context, rayhit);
}
void rtcIntersect8(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit8* rayhit) {
  embree().rtcIntersect8(valid, scene, context, rayhit);
}
void rtcIntersect16(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRayHit16* rayhit) {
  embree().rtcIntersect16(valid, scene, context, rayhit);
}
void rtcOccluded1(RTCScene scene, RTCIntersectContext* context, RTCRay* ray) {
  embree().rtcOccluded1(scene, context, ray);
}
void rtcOccluded4(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRay4* ray) {
  embree().rtcOccluded4(valid, scene, context, ray);
}
void rtcOccluded8(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRay8* ray) {
  embree().rtcOccluded8(valid, scene, context, ray);
}
void rtcOccluded16(const int* valid, RTCScene scene, RTCIntersectContext* context, RTCRay16* ray) {
  embree().rtcOccluded16(valid, scene, context, ray);
}
