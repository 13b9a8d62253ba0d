#pragma once

#include <glm/vec3.hpp>

#include "render/baked_table.h"

namespace glint {

/// The sheen of KHR_materials_sheen: Estevez and Kulla's (2017) "Charlie" microfibre
/// distribution with their fitted visibility term, as the extension's implementation notes
/// give both. Directions are local (+Z = normal) and unit; `roughness` is sheenRoughness,
/// clamped to [0.07, 1] (as three.js does), whose square is the distribution's alpha. Below
/// sheenRoughness 0.27 the fitted visibility lets this lobe reflect more than comes in at
/// grazing angles (E up to 2.7 at cos 0.005 and roughness 0.07); SheenLayer scales it down
/// there.
namespace sheen {

/// D(h): sin(theta_h)^(1 / alpha) (2 + 1 / alpha) / (2 pi).
float distribution(float cos_h, float roughness);

/// The fitted Lambda(cos theta) of the Charlie distribution, for the visibility
/// 1 / ((1 + Lambda_o + Lambda_i) 4 cos_o cos_i).
float lambda(float cos_theta, float roughness);

/// f cos(theta_i) of a white sheen (colour 1, Fresnel 1): D V |wi.z|. Symmetric in wo and wi
/// apart from the cosine; 0 unless both are above the surface.
float reflectance(const glm::vec3& wo, const glm::vec3& wi, float roughness);
/// The same with Lambda(wo.z) given, for a caller that evaluates many wi from one wo.
float reflectance(const glm::vec3& wo, float lambda_o, const glm::vec3& wi, float roughness);

/// E(mu): the directional albedo of reflectance() seen at cos(theta_o) = mu, from a
/// precomputed table. A base under a sheen of colour c is scaled by
/// min(1 - max(c) E(mu_o), 1 - max(c) E(mu_i)), which keeps the pair reciprocal and below 1.
float directional_albedo(float mu, float roughness);

/// directional_albedo()'s table, shipped in render/baked/ (see render/baked_table.h).
BakedTable albedo_table(bool recompute);

}  // namespace sheen
}  // namespace glint
