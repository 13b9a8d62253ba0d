#pragma once

// The uniform numbers a camera path is built from: one randomised low-discrepancy point set
// per pixel, so that a pixel's samples cover each decision of a path evenly instead of
// clumping as independent random numbers do.

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>

#include "render/rng.h"

namespace glint {

/// Owen-scrambled Sobol points with shuffled indices (Burley 2020, "Practical Hash-based Owen
/// Scrambling"). Each dimension of a path (the light choice at bounce 2, the BSDF direction at
/// bounce 0, ...) is its own 1D or 2D point set: the first one or two Sobol dimensions, with the
/// sample index shuffled and the coordinates scrambled by hashes of the pixel and the dimension.
/// Over 2^k samples of one pixel, every 1D dimension has one point in each interval of width
/// 2^-k, and every 2D one is a (0, k, 2)-net (one point in each elementary box of area 2^-k);
/// across pixels and dimensions the scrambles are independent, and each point is uniform on
/// its own, so estimates stay unbiased.
///
/// A value depends only on (seed, pixel, sample index, dimension), never on what was drawn
/// before, so a path that skips a decision does not shift the ones after it, and images do not
/// depend on threads or tiles.
///
/// Only the first `stratified_dimensions` dimensions of each kind are stratified; deeper ones
/// draw from the sample's PCG stream. A scrambled point costs about 60 cycles, a PCG number a
/// few, and bounces past the third gain little from stratification: on the Cornell box at 64
/// spp, stratifying every bounce instead of three took the error from 1.74e-4 to 1.73e-4 and
/// the render 1 % longer. Paths through glass are the exception: the path integrator keeps
/// stratified numbers past the third bounce while a path has only crossed deltas, through
/// stratified_1d() and stratified_2d() of dimensions after the pixel's.
class Sampler {
  public:
    /// Three bounces of the path integrator (PathIntegrator's dimensions_per_bounce).
    static constexpr uint32_t stratified_dimensions = 9;
    /// The 2D dimension of the sample's position in its pixel (pixel_2d), after those.
    static constexpr uint32_t pixel_dimension = stratified_dimensions;

    /// What all samples of one pixel share: the hash of (seed, pixel) and the scrambling seeds
    /// of its stratified dimensions, hashed once per pixel instead of at every draw.
    class PixelSeeds {
      public:
        PixelSeeds(uint64_t seed, uint32_t x, uint32_t y);

      private:
        friend class Sampler;
        /// Roles per dimension: 1D dimensions take 0-1, 2D ones 2-4.
        static constexpr uint32_t roles = 5;
        /// A dimension's scramble seed for one role, hashed from the pixel's.
        uint32_t hashed(uint32_t dimension, uint32_t role) const;

        uint64_t seed_;
        uint32_t x_, y_;
        uint32_t pixel_hash_;
        std::array<uint32_t, (pixel_dimension + 1) * roles> scrambles_;
    };

    Sampler(uint64_t seed, uint32_t x, uint32_t y, uint32_t index)
        : Sampler(PixelSeeds(seed, x, y), index) {}
    Sampler(const PixelSeeds& pixel, uint32_t index);

    /// The sample's value in 1D dimension `dimension`, in [0, 1).
    float get_1d(uint32_t dimension) {
        return dimension < stratified_dimensions ? stratified_1d(dimension) : rng_.next_float();
    }
    /// The sample's point in 2D dimension `dimension` (numbered apart from 1D), in [0, 1)^2.
    glm::vec2 get_2d(uint32_t dimension) {
        if (dimension < stratified_dimensions) return stratified_2d(dimension);
        const float u = rng_.next_float();
        return {u, rng_.next_float()};
    }
    /// Where the sample lies in its pixel, in [0, 1)^2 (the pixel filter maps it on): a 2D
    /// dimension of its own, after the integrator's, so a pixel's first 2^k samples form a
    /// scrambled (0, k, 2)-net over it. Each row and column of 2^k strips then holds one sample,
    /// which is what antialiases a bright edge: on the Cornell box at 64 spp it halved the error
    /// around the light against the R2 sequence used before (the same in every pixel).
    glm::vec2 pixel_2d() const { return stratified_2d(pixel_dimension); }

    /// The scrambled Sobol point itself, for any dimension.
    float stratified_1d(uint32_t dimension) const;
    glm::vec2 stratified_2d(uint32_t dimension) const;

    /// Uniforms for draws whose number varies along a path (stochastic transparency tests):
    /// a PCG stream of the same sample.
    Rng& incidental() { return rng_; }

  private:
    uint32_t seed(uint32_t dimension, uint32_t role) const {
        return dimension <= pixel_dimension
                   ? pixel_.scrambles_[dimension * PixelSeeds::roles + role]
                   : pixel_.hashed(dimension, role);
    }

    PixelSeeds pixel_;
    uint32_t reversed_index_;  ///< The sample index, bits reversed: where every scramble starts.
    Rng rng_;
};

namespace sobol {

/// Bits in reverse order: Sobol's first dimension is the index's bit reversal.
uint32_t reverse_bits(uint32_t x);
/// The index's point in Sobol's second dimension, as a 32-bit fixed-point fraction.
uint32_t second_dimension(uint32_t index);
/// The same with its bits reversed (the fraction's first digit in bit 0), as computed.
uint32_t second_dimension_digits(uint32_t index);
/// Laine and Karras's permutation: each bit of x flipped by a hash of the bits below it.
uint32_t laine_karras(uint32_t x, uint32_t seed);
/// An Owen scramble of x, seen as a 32-bit fraction, by a hash of its leading digits (Laine and
/// Karras's permutation of the reversed bits, Burley's nested form): a bijection that maps
/// every aligned interval of width 2^-k onto one of the same width.
uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed);

}  // namespace sobol

}  // namespace glint
