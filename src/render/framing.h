#pragma once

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
