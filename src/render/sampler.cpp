#include "render/sampler.h"

namespace glint {
namespace sobol {

uint32_t reverse_bits(uint32_t x) {
    x = __builtin_bswap32(x);
    x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
    x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
    return ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
}

// Sobol's second dimension has the generator matrix of Pascal's triangle mod 2 (direction
// numbers 1/2, 3/4, 5/8, ...): the fraction's digit i is the XOR of the index bits k with
// C(k, i) odd, which by Lucas's theorem are the k whose bits include i's. That XOR over
// supersets is five shift-and-XOR steps, one per bit of a bit position, with no loop over
// the index's bits.
uint32_t second_dimension_digits(uint32_t index) {
    uint32_t x = index;
    x ^= (x >> 1) & 0x55555555u;
    x ^= (x >> 2) & 0x33333333u;
    x ^= (x >> 4) & 0x0f0f0f0fu;
    x ^= (x >> 8) & 0x00ff00ffu;
    return x ^ ((x >> 16) & 0x0000ffffu);
}

uint32_t second_dimension(uint32_t index) {
    return reverse_bits(second_dimension_digits(index));
}

// Laine and Karras's permutation scrambles each bit by the bits below it; applied to the
// reversed bits, it scrambles each digit of the fraction by the ones before it, which is
// Owen's nested uniform scrambling (Burley 2020, with his constants).
uint32_t laine_karras(uint32_t x, uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
    return reverse_bits(laine_karras(reverse_bits(x), seed));
}

}  // namespace sobol

namespace {

/// A 32-bit hash with low bias (Wellons's lowbias32).
uint32_t hash32(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    return x ^ (x >> 16);
}

/// A 32-bit fraction as a float in [0, 1): its top 24 bits, so 1.0f never comes out.
float to_unit(uint32_t fraction) {
    return float(fraction >> 8) * 0x1p-24f;
}

}  // namespace

Sampler::PixelSeeds::PixelSeeds(uint64_t seed, uint32_t x, uint32_t y)
    : seed_(seed),
      x_(x),
      y_(y),
      pixel_hash_(uint32_t(mix64(seed ^ mix64(uint64_t(x) << 32 | y)) >> 32)) {
    for (uint32_t d = 0; d <= pixel_dimension; ++d)
        for (uint32_t role = 0; role < roles; ++role)
            scrambles_[d * roles + role] = hashed(d, role);
}

// A dimension's scrambles each have a seed of their own, hashed from the pixel's, the dimension
// and their role.
uint32_t Sampler::PixelSeeds::hashed(uint32_t dimension, uint32_t role) const {
    return hash32(pixel_hash_ ^ ((dimension * roles + role) * 0x9e3779b9u));
}

Sampler::Sampler(const PixelSeeds& pixel, uint32_t index)
    : pixel_(pixel),
      reversed_index_(sobol::reverse_bits(index)),
      rng_(pixel.seed_, pixel.x_, pixel.y_, index) {}

// Burley's shuffled, scrambled Sobol point, with each nested scramble written out as
// reverse(laine_karras(reverse(x))) and the reversals that meet back to back left out: the
// index is shuffled by one nested scramble, and each coordinate (the first Sobol dimension is
// the shuffled index reversed; the second's digits come out reversed) scrambled by another.
float Sampler::stratified_1d(uint32_t dimension) const {
    const uint32_t shuffled =
        sobol::reverse_bits(sobol::laine_karras(reversed_index_, seed(dimension, 0)));
    return to_unit(sobol::reverse_bits(sobol::laine_karras(shuffled, seed(dimension, 1))));
}

glm::vec2 Sampler::stratified_2d(uint32_t dimension) const {
    const uint32_t shuffled =
        sobol::reverse_bits(sobol::laine_karras(reversed_index_, seed(dimension, 2)));
    const uint32_t x = sobol::laine_karras(shuffled, seed(dimension, 3));
    const uint32_t y =
        sobol::laine_karras(sobol::second_dimension_digits(shuffled), seed(dimension, 4));
    return {to_unit(sobol::reverse_bits(x)), to_unit(sobol::reverse_bits(y))};
}

}  // namespace glint
