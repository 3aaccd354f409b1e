#include "embree_direct.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace raykit_bench {

namespace {

RTCRay embree_ray(const raykit::Ray<float>& ray) {
  RTCRay result{};
  result.org_x = ray.origin.x;
  result.org_y = ray.origin.y;
  result.org_z = ray.origin.z;
  result.dir_x = ray.dir.x;
  result.dir_y = ray.dir.y;
  result.dir_z = ray.dir.z;
  result.tnear = ray.tmin;
  result.tfar = ray.tmax;
  result.mask = ~0u;
  return result;
}

// Up to 16 rays into Embree's SoA packet; valid[i] = -1 for the rays present, 0 after them.
void fill_packet(const raykit::Ray<float>* rays, std::size_t count, RTCRay16& packet, int (&valid)[16]) {
  for (std::size_t lane = 0; lane < 16; ++lane) {
    valid[lane] = lane < count ? -1 : 0;
    const RTCRay ray = lane < count ? embree_ray(rays[lane]) : RTCRay{};
    packet.org_x[lane] = ray.org_x;
    packet.org_y[lane] = ray.org_y;
    packet.org_z[lane] = ray.org_z;
    packet.dir_x[lane] = ray.dir_x;
    packet.dir_y[lane] = ray.dir_y;
    packet.dir_z[lane] = ray.dir_z;
    packet.tnear[lane] = ray.tnear;
    packet.tfar[lane] = ray.tfar;
    packet.mask[lane] = ray.mask;
    packet.time[lane] = 0;
    packet.id[lane] = 0;
    packet.flags[lane] = 0;
  }
}

// answer(context, ray) for each ray; answer(context, packet, valid, lanes) for each group of 16.
template <class Answer>
Tally for_each_ray(const raykit::Ray<float>* rays, std::size_t count, Answer answer) {
  Tally tally;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (std::size_t i = 0; i < count; ++i) tally = tally + answer(context, rays[i]);
  return tally;
}
RTCRay16& rays_of(RTCRay16& packet) { return packet; }
RTCRay16& rays_of(RTCRayHit16& packet) { return packet.ray; }
template <class Packet, class Answer>
Tally for_each_packet(const raykit::Ray<float>* rays, std::size_t count, Answer answer) {
  Tally tally;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (std::size_t first = 0; first < count; first += 16) {
    const std::size_t lanes = std::min<std::size_t>(16, count - first);
    Packet packet;
    int valid[16];
    fill_packet(rays + first, lanes, rays_of(packet), valid);
    tally = tally + answer(context, packet, valid, lanes);
  }
  return tally;
}

// Embree sets tfar to -inf for an occluded ray.
Tally any_hits(RTCScene scene, const raykit::Ray<float>* rays, std::size_t count) {
  return for_each_ray(rays, count, [&](RTCIntersectContext& context, const raykit::Ray<float>& ray) {
    RTCRay query = embree_ray(ray);
    rtcOccluded1(scene, &context, &query);
    return Tally{query.tfar < 0 ? 1u : 0u, 0};
  });
}
Tally closest_hits(RTCScene scene, const raykit::Ray<float>* rays, std::size_t count) {
  return for_each_ray(rays, count, [&](RTCIntersectContext& context, const raykit::Ray<float>& ray) {
    RTCRayHit query{};
    query.ray = embree_ray(ray);
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &query);
    return query.hit.geomID != RTC_INVALID_GEOMETRY_ID ? Tally{1, query.ray.tfar} : Tally{};
  });
}

// The callbacks of EmbreeUser (rtcIntersect1 / rtcOccluded1 only: N = 1).
void user_bounds(const RTCBoundsFunctionArguments* args) {
  *args->bounds_o = static_cast<const EmbreeUser*>(args->geometryUserPtr)->bounds(args->primID);
}
raykit::Ray<float> caller_ray(const RTCRay& ray) {
  return {{ray.org_x, ray.org_y, ray.org_z}, {ray.dir_x, ray.dir_y, ray.dir_z}, ray.tnear, ray.tfar};
}
void user_intersect(const RTCIntersectFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  auto& query = *reinterpret_cast<RTCRayHit*>(args->rayhit);
  const auto hit = static_cast<const EmbreeUser*>(args->geometryUserPtr)->hit(caller_ray(query.ray), args->primID);
  if (!hit) return;
  query.ray.tfar = hit->t;
  query.hit.u = hit->b1;
  query.hit.v = hit->b2;
  query.hit.geomID = args->geomID;
  query.hit.primID = args->primID;
}
void user_occluded(const RTCOccludedFunctionNArguments* args) {
  if (args->valid[0] == 0) return;
  auto& ray = *reinterpret_cast<RTCRay*>(args->ray);
  if (static_cast<const EmbreeUser*>(args->geometryUserPtr)->hit(caller_ray(ray), args->primID)) {
    ray.tfar = -std::numeric_limits<float>::infinity();
  }
}

}  // namespace

EmbreeScene::EmbreeScene() {
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) throw std::runtime_error("rtcNewDevice failed");
  scene_ = rtcNewScene(device_);
  if (scene_ == nullptr) {
    rtcReleaseDevice(device_);
    throw std::runtime_error("rtcNewScene failed");
  }
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

void EmbreeScene::check(const char* call) const {
  const RTCError error = rtcGetDeviceError(device_);
  if (error != RTC_ERROR_NONE) throw std::runtime_error(std::string(call) + " failed: Embree error " + std::to_string(error));
}

void EmbreeScene::commit(RTCGeometry geometry) const {
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
  check("rtcCommitScene");
}

EmbreeDirect::EmbreeDirect(const ObjMesh& mesh, bool robust) {
  const auto start = Clock::now();
  if (robust) rtcSetSceneFlags(embree_.scene(), RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geometry = rtcNewGeometry(embree_.device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  embree_.check("rtcNewGeometry");
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                3 * sizeof(float), mesh.positions.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), mesh.triangles.size()));
  embree_.check("rtcSetNewGeometryBuffer");
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const raykit::Vec3<float> p = raykit::convert<float>(mesh.positions[i]);
    vertices[3 * i] = p.x;
    vertices[3 * i + 1] = p.y;
    vertices[3 * i + 2] = p.z;
  }
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    std::copy(mesh.triangles[i].begin(), mesh.triangles[i].end(), indices + 3 * i);
  }
  embree_.commit(geometry);
  build_seconds_ = seconds_since(start);
}

Tally EmbreeDirect::closest1(const raykit::Ray<float>* rays, std::size_t count) const {
  return closest_hits(embree_.scene(), rays, count);
}

Tally EmbreeDirect::closest16(const raykit::Ray<float>* rays, std::size_t count) const {
  return for_each_packet<RTCRayHit16>(rays, count, [&](RTCIntersectContext& context, RTCRayHit16& query, int* valid,
                                                       std::size_t lanes) {
    std::fill(std::begin(query.hit.geomID), std::end(query.hit.geomID), RTC_INVALID_GEOMETRY_ID);
    rtcIntersect16(valid, embree_.scene(), &context, &query);
    Tally tally;
    for (std::size_t lane = 0; lane < lanes; ++lane) {
      if (query.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID) tally = tally + Tally{1, query.ray.tfar[lane]};
    }
    return tally;
  });
}

Tally EmbreeDirect::any1(const raykit::Ray<float>* rays, std::size_t count) const { return any_hits(embree_.scene(), rays, count); }

Tally EmbreeDirect::any16(const raykit::Ray<float>* rays, std::size_t count) const {
  return for_each_packet<RTCRay16>(rays, count, [&](RTCIntersectContext& context, RTCRay16& packet, int* valid,
                                                    std::size_t lanes) {
    rtcOccluded16(valid, embree_.scene(), &context, &packet);
    Tally tally;
    for (std::size_t lane = 0; lane < lanes; ++lane) tally.hits += packet.tfar[lane] < 0;
    return tally;
  });
}

EmbreeUser::EmbreeUser(const ObjMesh& mesh, Method method) : method_(method) {
  const auto start = Clock::now();
  for (const auto& corners : mesh.triangles) {
    const raykit::Triangle<float> triangle{raykit::convert<float>(mesh.positions[corners[0]]),
                                           raykit::convert<float>(mesh.positions[corners[1]]),
                                           raykit::convert<float>(mesh.positions[corners[2]])};
    triangles_.push_back(triangle);
    const auto lowest = [&](auto axis) { return std::min({triangle.a.*axis, triangle.b.*axis, triangle.c.*axis}); };
    const auto highest = [&](auto axis) { return std::max({triangle.a.*axis, triangle.b.*axis, triangle.c.*axis}); };
    using V = raykit::Vec3<float>;
    bounds_.push_back(RTCBounds{lowest(&V::x), lowest(&V::y), lowest(&V::z), 0, highest(&V::x), highest(&V::y),
                                highest(&V::z), 0});
  }
  RTCGeometry geometry = rtcNewGeometry(embree_.device(), RTC_GEOMETRY_TYPE_USER);
  embree_.check("rtcNewGeometry");
  rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(triangles_.size()));
  rtcSetGeometryUserData(geometry, this);
  rtcSetGeometryBoundsFunction(geometry, &user_bounds, nullptr);
  rtcSetGeometryIntersectFunction(geometry, &user_intersect);
  rtcSetGeometryOccludedFunction(geometry, &user_occluded);
  embree_.commit(geometry);
  build_seconds_ = seconds_since(start);
}

std::optional<raykit::TriangleHit<float>> EmbreeUser::hit(const raykit::Ray<float>& ray, unsigned index) const {
  const raykit::Triangle<float>& triangle = triangles_[index];
  return method_ == Method::exact ? raykit::intersect(ray, triangle, raykit::exact)
                                  : raykit::intersect(ray, triangle, raykit::moller_trumbore);
}

Tally EmbreeUser::closest1(const raykit::Ray<float>* rays, std::size_t count) const {
  return closest_hits(embree_.scene(), rays, count);
}
Tally EmbreeUser::any1(const raykit::Ray<float>* rays, std::size_t count) const { return any_hits(embree_.scene(), rays, count); }

}  // namespace raykit_bench
