// raykit::scene internals — owning handles for Embree's device and scene, and the one place
// Embree errors become exceptions.
//
// Embree reports an error twice: through the device's error callback, with a message, and as a
// per-thread error code that rtcGetDeviceError returns (and clears). EmbreeDevice keeps the last
// message the callback gave; check() turns a pending error code into an exception naming the
// call that failed, Embree's error code and that message: EmbreeOutOfMemory (a std::bad_alloc,
// so callers treat it as any other allocation failure) for RTC_ERROR_OUT_OF_MEMORY,
// std::runtime_error for the rest.
#pragma once

#include <embree3/rtcore.h>

#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace raykit::scene_detail {

[[nodiscard]] inline const char* error_name(RTCError code) noexcept {
  switch (code) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
  }
  return "unknown RTCError";
}

// Embree could not allocate: a std::bad_alloc that keeps Embree's message.
class EmbreeOutOfMemory : public std::bad_alloc {
 public:
  explicit EmbreeOutOfMemory(std::string message) : message_(std::move(message)) {}
  [[nodiscard]] const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

// One Embree device, released in the destructor. Not copyable or movable: Embree holds a pointer
// to it (the error callback's user pointer).
class EmbreeDevice {
 public:
  // config: Embree's device configuration string ("" for the defaults). Throws
  // std::runtime_error when Embree cannot create the device.
  explicit EmbreeDevice(const char* config = "") : device_(rtcNewDevice(config)) {
    if (device_ == nullptr) {
      throw std::runtime_error(std::string("raykit::Scene: Embree rtcNewDevice(\"") + config +
                               "\") failed: " + error_name(rtcGetDeviceError(nullptr)));
    }
    rtcSetDeviceErrorFunction(device_, &EmbreeDevice::remember, this);
  }
  ~EmbreeDevice() { rtcReleaseDevice(device_); }
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  [[nodiscard]] RTCDevice get() const noexcept { return device_; }

  // Throws when the calling thread has a pending Embree error: EmbreeOutOfMemory for
  // RTC_ERROR_OUT_OF_MEMORY, else std::runtime_error.
  void check(const char* what) const {
    const RTCError code = rtcGetDeviceError(device_);
    if (code == RTC_ERROR_NONE) return;
    std::string message;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      message = last_message_;
    }
    const std::string description = std::string("raykit::Scene: Embree error in ") + what + ": " +
                                    error_name(code) + (message.empty() ? "" : ": " + message);
    if (code == RTC_ERROR_OUT_OF_MEMORY) throw EmbreeOutOfMemory(description);
    throw std::runtime_error(description);
  }

 private:
  static void remember(void* self, RTCError, const char* message) {
    auto* device = static_cast<EmbreeDevice*>(self);
    const std::lock_guard<std::mutex> lock(device->mutex_);
    device->last_message_ = message != nullptr ? message : "";
  }

  RTCDevice device_;
  mutable std::mutex mutex_;
  std::string last_message_;
};

// An owned RTCScene (or none), released when replaced or destroyed.
class EmbreeScene {
 public:
  EmbreeScene() noexcept = default;
  explicit EmbreeScene(RTCScene scene) noexcept : scene_(scene) {}
  ~EmbreeScene() { reset(); }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  void reset(RTCScene scene = nullptr) noexcept {
    if (scene_ != nullptr) rtcReleaseScene(scene_);
    scene_ = scene;
  }
  [[nodiscard]] RTCScene get() const noexcept { return scene_; }

 private:
  RTCScene scene_ = nullptr;
};

// An RTCGeometry released at the end of the scope: attaching it to a scene takes a reference
// of its own, so the local one is dropped after the geometry is set up (or on an exception).
class EmbreeGeometry {
 public:
  explicit EmbreeGeometry(RTCGeometry geometry) noexcept : geometry_(geometry) {}
  ~EmbreeGeometry() {
    if (geometry_ != nullptr) rtcReleaseGeometry(geometry_);
  }
  EmbreeGeometry(const EmbreeGeometry&) = delete;
  EmbreeGeometry& operator=(const EmbreeGeometry&) = delete;
  [[nodiscard]] RTCGeometry get() const noexcept { return geometry_; }

 private:
  RTCGeometry geometry_;
};

}  // namespace raykit::scene_detail
