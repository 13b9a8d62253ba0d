#pragma once

#include <atomic>
#include <memory>
#include <span>

#include "accel/accelerator.h"
#include "geometry/triangle.h"

namespace glint {

/// How Embree is set up.
struct EmbreeOptions {
    int threads = 0;  ///< Build threads (0 = Embree's default, all cores).
    /// RTC_SCENE_FLAG_ROBUST: Embree's watertight mode, the one Cycles uses. Without it Embree
    /// trades accuracy for speed, and rays aimed at a vertex where many triangles meet can pass
    /// through the mesh; glint's kernel never does, so the robust mode is the like-for-like one.
    bool robust = false;
};

/// Intel Embree 3 behind the Accelerator interface: the yardstick for glint's own BVH in
/// `glint bench`. Built only when Embree is installed (GLINT_HAS_EMBREE). Embree is used as its
/// documentation recommends for a static scene: default device, default build quality; only its
/// build threads and, on request, its robust mode are set. It ignores Ray::skip_prim:
/// rtcIntersect1 has no such argument (a filter callback could do it, at a cost to every hit),
/// and on rays offset off the surface they leave, as glint's are, the hits are the same;
/// `glint bench` checks that.
class EmbreeAccelerator final : public Accelerator {
  public:
    explicit EmbreeAccelerator(std::span<const Triangle> triangles,
                               const EmbreeOptions& options = {});
    ~EmbreeAccelerator() override;
    EmbreeAccelerator(const EmbreeAccelerator&) = delete;
    EmbreeAccelerator& operator=(const EmbreeAccelerator&) = delete;

    std::optional<Hit> intersect(const Ray& ray) const override;
    /// As intersect(), with Embree's hint that neighbouring calls trace coherent rays.
    std::optional<Hit> intersect_coherent(const Ray& ray) const;
    bool occluded(const Ray& ray) const override;
    /// Bytes Embree allocated for the scene, as reported by its memory monitor.
    std::size_t memory_bytes() const override;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace glint
