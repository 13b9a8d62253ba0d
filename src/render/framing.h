#pragma once

#include <limits>
#include <optional>
#include <span>

#include "scene/scene.h"

namespace glint {

/// How a camera is fitted to a scene.
struct FitOptions {
    float aspect = 16.0f / 9.0f;  ///< The output's width / height.
    /// The share of the frame's limiting dimension (the one the model is tightest in) that the
    /// projected triangles fill; the other dimension is centred and fills less.
    float fill = 0.9f;
    /// Turntable angles in radians about the vertical axis through the scene's centre: the fit
    /// holds the scene turned by each of them, so that one camera distance frames every view of
    /// an orbit. Empty: the scene as it is.
    std::span<const float> turns = {};
};

/// A camera fitted to several scenes at once, added one after another: the poses of an
/// animation, so that one view frames all of them (the camera does not follow the model from
/// frame to frame). Adding one scene is fit_camera().
class PoseFit {
  public:
    PoseFit(const CameraSpec& camera, const FitOptions& options);
    void add(const Scene& scene);
    /// The camera moved to frame every scene added; unchanged when none had triangles.
    CameraSpec camera() const;

  private:
    CameraSpec camera_;
    FitOptions options_;
    glm::vec3 right_, up_, back_;
    float tx_ = 0.0f, ty_ = 0.0f;
    std::optional<glm::vec3> origin_;
    bool any_ = false;
    float px_ = lowest, qx_ = lowest, py_ = lowest, qy_ = lowest;   ///< Perspective extremes.
    glm::vec3 lo_{std::numeric_limits<float>::max()}, hi_{lowest};  ///< Orthographic extents.
    static constexpr float lowest = -std::numeric_limits<float>::max();
};

/// glint's automatic view's orientation and lens: 40 degrees, looking from the front (+Z), a
/// little from above and the right. Its position is left at the origin, for a fit to set.
CameraSpec automatic_camera();

/// `camera` moved, keeping its orientation and projection, so that the scene's triangles fill
/// options.fill of the frame's limiting dimension, centred in it: for perspective cameras the
/// frustum's side planes are pushed back until they touch the outermost vertices, for
/// orthographic ones xmag and ymag are set. A scene without triangles leaves the camera as is.
CameraSpec fit_camera(const CameraSpec& camera, const Scene& scene, const FitOptions& options);

/// The camera for scenes without one: a 40 degree perspective view from the front (+Z), a little
/// from above and the right, fitted to the triangles as fit_camera says.
CameraSpec framing_camera(const Scene& scene, const FitOptions& options);

/// `camera` turned by `radians` about the vertical axis through the scene's centre: the
/// turntable's view of frame k is orbit_camera(fitted, scene, turns[k]).
CameraSpec orbit_camera(const CameraSpec& camera, const Scene& scene, float radians);

}  // namespace glint
