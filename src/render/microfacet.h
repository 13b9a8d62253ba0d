#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/baked_table.h"

namespace glint {

/// The GGX (Trowbridge-Reitz) microfacet distribution with height-correlated Smith
/// masking-shadowing, as glTF's Appendix B and KHR_materials_anisotropy specify. Directions are
/// in the local shading frame (+Z = normal, +X = the anisotropy direction) and unit length.
/// `alpha` is the GGX width: glTF's roughness squared. The anisotropic overloads take the widths
/// along +X and +Y as a glm::vec2 (both > 0); the isotropic ones are those with x == y.
namespace ggx {

/// D(h): the density of microfacet normals h, per steradian of projected area.
float distribution(const glm::vec3& h, glm::vec2 alpha);
float distribution(const glm::vec3& h, float alpha);

/// Smith's Lambda(w), from which G1 = 1 / (1 + Lambda) and G2 = 1 / (1 + Lambda_o + Lambda_i).
float lambda(const glm::vec3& w, glm::vec2 alpha);
float lambda(const glm::vec3& w, float alpha);

/// G1(w): the fraction of microfacets visible from w.
float masking(const glm::vec3& w, glm::vec2 alpha);
float masking(const glm::vec3& w, float alpha);

/// G2(wo, wi), height-correlated: the fraction visible from both directions.
float masking_shadowing(const glm::vec3& wo, const glm::vec3& wi, glm::vec2 alpha);
float masking_shadowing(const glm::vec3& wo, const glm::vec3& wi, float alpha);

/// A microfacet normal drawn from the distribution of normals visible from wo (wo.z > 0), by
/// Dupuy and Benyoub's spherical-cap method (2023). Its density is pdf_visible_normal().
glm::vec3 sample_visible_normal(const glm::vec3& wo, glm::vec2 alpha, glm::vec2 u);
glm::vec3 sample_visible_normal(const glm::vec3& wo, float alpha, glm::vec2 u);

/// Density of sample_visible_normal()'s h: G1(wo) max(0, wo.h) D(h) / wo.z.
float pdf_visible_normal(const glm::vec3& wo, const glm::vec3& h, glm::vec2 alpha);
float pdf_visible_normal(const glm::vec3& wo, const glm::vec3& h, float alpha);

/// E(mu, alpha): the directional albedo of the single-scattering GGX reflector with a perfect
/// (F = 1) Fresnel term, seen at cos(theta_o) = mu, from a precomputed table.
/// 1 - E is the energy that single scattering loses to multiple bounces between microfacets.
float directional_albedo(float mu, float alpha);

/// The same with Schlick's Fresnel term F = f0 + (1 - f0) (1 - wo.h)^5 in place of F = 1: the
/// fraction of light a GGX dielectric or coat of reflectance f0 reflects at cos(theta_o) = mu.
float directional_albedo(float mu, float alpha, float f0);

/// E_avg(alpha) = 2 * integral of E(mu) mu dmu: the cosine-weighted hemispherical average of
/// directional_albedo(), from a table derived once from E's.
float average_albedo(float alpha);

/// The tables of E, of E with Schlick's term and of E_avg, shipped in render/baked/ (see
/// render/baked_table.h).
BakedTable albedo_table(bool recompute);

/// Kulla and Conty's (2017) multiple-scattering lobe with a perfect Fresnel term, times pi:
/// (1 - E(mu_o)) (1 - E(mu_i)) / (1 - E_avg). Divided by pi it is a BRDF that is symmetric in
/// mu_o and mu_i and whose directional albedo is exactly the 1 - E(mu_o) single scattering loses.
float multiple_scattering(float mu_o, float mu_i, float alpha);

/// E(wo, alpha) of the anisotropic GGX reflector with F = 1: its directional albedo seen from
/// wo (local frame, wo.z > 0), which depends on wo's azimuth as well as its angle. Read from a
/// table over cos(theta), azimuth and both widths, integrated once on first use; for
/// alpha.x == alpha.y it is directional_albedo(wo.z, alpha.x).
float directional_albedo(const glm::vec3& wo, glm::vec2 alpha);

/// E_avg of an anisotropic surface: the cosine-weighted mean of directional_albedo() over the
/// hemisphere, as multiple_scattering() reads it.
float average_albedo(glm::vec2 alpha);

/// Kulla and Conty's multiple-scattering lobe for an anisotropic GGX surface, times pi:
/// (1 - E(wo)) (1 - E(wi)) / (1 - E_avg), with the anisotropic E. Symmetric in wo and wi; its
/// albedo from wo is 1 - E(wo) up to the table's accuracy (the lobe itself is isotropic: the
/// light multiple bounces scatter is spread over all directions, as in the isotropic lobe).
/// For alpha.x == alpha.y it is the isotropic lobe.
float multiple_scattering(const glm::vec3& wo, const glm::vec3& wi, glm::vec2 alpha);

/// The Fresnel factor of the multiple-scattering lobe, per channel: F_avg^2 E_avg /
/// (1 - F_avg (1 - E_avg)), the geometric series of bounces each reflecting F_avg, of which
/// all but the first (the single-scattering lobe's) are kept. 1 when F_avg = 1.
glm::vec3 multiple_scattering_fresnel(const glm::vec3& f_avg, float e_avg);

}  // namespace ggx
}  // namespace glint
