#include "accel/embree_accelerator.h"

#include <embree3/rtcore.h>
#include <limits>
#include <stdexcept>
#include <string>

namespace glint {

struct EmbreeAccelerator::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::atomic<long long> bytes{0};
};

namespace {

bool count_bytes(void* user, ssize_t bytes, bool) {
    static_cast<std::atomic<long long>*>(user)->fetch_add(bytes);
    return true;
}

RTCRayHit to_embree(const Ray& ray) {
    RTCRayHit rh{};
    rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.dir.x, rh.ray.dir_y = ray.dir.y, rh.ray.dir_z = ray.dir.z;
    rh.ray.tnear = ray.t_min;
    rh.ray.tfar = ray.t_max;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

std::optional<Hit> trace(RTCScene scene, const Ray& ray, RTCIntersectContextFlags flags) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = flags;
    RTCRayHit rh = to_embree(ray);
    rtcIntersect1(scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return Hit{rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.primID};
}

}  // namespace

EmbreeAccelerator::EmbreeAccelerator(std::span<const Triangle> triangles,
                                     const EmbreeOptions& options)
    : impl_(std::make_unique<Impl>()) {
    const std::string config =
        options.threads > 0 ? "threads=" + std::to_string(options.threads) : "";
    impl_->device = rtcNewDevice(config.c_str());
    if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
    rtcSetDeviceMemoryMonitorFunction(impl_->device, count_bytes, &impl_->bytes);
    impl_->scene = rtcNewScene(impl_->device);
    if (options.robust) rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), 3 * triangles.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const Triangle& t = triangles[i];
        const glm::vec3 corners[3] = {t.p0, t.p1, t.p2};
        for (int k = 0; k < 3; ++k) {
            for (int c = 0; c < 3; ++c) vertices[9 * i + 3 * k + c] = corners[k][c];
            indices[3 * i + k] = unsigned(3 * i + k);
        }
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(impl_->scene);
}

EmbreeAccelerator::~EmbreeAccelerator() {
    rtcReleaseScene(impl_->scene);
    rtcReleaseDevice(impl_->device);
}

std::optional<Hit> EmbreeAccelerator::intersect(const Ray& ray) const {
    return trace(impl_->scene, ray, RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT);
}

std::optional<Hit> EmbreeAccelerator::intersect_coherent(const Ray& ray) const {
    return trace(impl_->scene, ray, RTC_INTERSECT_CONTEXT_FLAG_COHERENT);
}

bool EmbreeAccelerator::occluded(const Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = to_embree(ray).ray;
    rtcOccluded1(impl_->scene, &context, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

std::size_t EmbreeAccelerator::memory_bytes() const {
    return std::size_t(std::max(0LL, impl_->bytes.load()));
}

}  // namespace glint
