#pragma once

#include <glm/vec3.hpp>

#include "image/rgba_image.h"

namespace glint {

/// A large soft light of the studio: a disc of uniform radiance whose edge fades out (smoothstep
/// over its outer quarter), so that highlights are soft and the map has no hard step to alias.
struct SoftBox {
    glm::vec3 direction;  ///< Towards the box's centre; normalised when tabulated.
    float radius_degrees;
    float radiance;
};

/// glint's default lighting: a neutral grey room (a bright ceiling, mid-grey walls and a dark
/// floor, blended smoothly from the horizon) with three soft boxes, laid out for a viewer at +Z
/// looking towards -Z: a key light high at the viewer's left, a broad dim fill low at the right,
/// and a rim light high behind the model. Every colour is grey (R = G = B), so the lighting casts
/// no hue, and the values are set so that a white Lambertian surface facing the key comes out
/// at 0.85 and one facing away at 0.18: a white model shows its form and a black one its
/// highlights. Environment lighting turns it so that the layout follows the camera.
struct StudioModel {
    float ceiling = 0.28f;  ///< Straight up.
    float wall = 0.2f;      ///< At the horizon.
    float floor = 0.05f;    ///< Straight down.
    SoftBox key{{-0.55f, 0.65f, 0.55f}, 22.0f, 5.5f};
    SoftBox fill{{0.85f, 0.2f, 0.45f}, 30.0f, 0.9f};
    SoftBox rim{{0.35f, 0.6f, -0.7f}, 14.0f, 4.0f};
};

/// The backdrop seen behind a model lit by the studio (linear radiance, grey): darker than a
/// white model's lit side and brighter than a black model's highlights' surroundings, so that
/// neither vanishes into it. The studio itself lights the scene but is not seen directly: its
/// soft boxes would be distracting shapes behind the model.
constexpr float studio_backdrop = 0.16f;

/// The studio's radiance seen looking towards dir (unit).
float studio_radiance(const StudioModel& studio, const glm::vec3& dir);

/// The studio as an equirectangular image (equirect.h) for Environment::equirect, each texel its
/// radiance at the texel's centre. 512 x 256 texels resolve the smallest box (14 degrees) with
/// about 20 texels across; building it takes a few milliseconds.
RgbaImage tabulate_studio(const StudioModel& studio, int width = 512, int height = 256);

}  // namespace glint
