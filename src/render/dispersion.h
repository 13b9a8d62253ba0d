#pragma once

#include <glm/vec3.hpp>

namespace glint {

/// KHR_materials_dispersion: light of different wavelengths refracts by different indices. A
/// path that first refracts through a dispersive volume picks one wavelength for the rest of
/// its way (uniform over the visible range) and from then on carries only the colour of that
/// wavelength; every other path is left as it is, so dispersion 0 renders exactly as no
/// dispersion does.

/// The visible range wavelengths are drawn from, in nm.
inline constexpr float shortest_wavelength = 380.0f, longest_wavelength = 780.0f;

/// The index of refraction at `wavelength` (nm) of a material of index `ior` (at the Fraunhofer
/// d line, 587.6 nm) and dispersion 20 / V_d (V_d its Abbe number), by the extension's closed
/// form of Cauchy's equation through the F, d and C lines; never below 1.
float dispersive_ior(float ior, float dispersion, float wavelength);

/// What a path of one wavelength carries in linear sRGB: the colour of that spectral line (the
/// CIE 1931 observer, Wyman et al. 2013's fit), scaled so that its mean over wavelengths drawn
/// uniformly from the visible range is exactly (1, 1, 1): white light stays white on average.
/// Some channels are negative outside the sRGB gamut, as such colours are.
glm::vec3 wavelength_weight(float wavelength);

}  // namespace glint
