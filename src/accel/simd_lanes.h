#pragma once

// Four float lanes (SSE) and eight (AVX) behind one set of names, so that a SIMD kernel is
// written once for both widths and performs the same IEEE operations lane for lane at either.
// The structs wrap the raw registers because GCC drops their attributes in template arguments.

#include <immintrin.h>

namespace glint::wide {

struct F4 {
    __m128 v;
    static constexpr int lanes = 4;
    static F4 all(float x) { return {_mm_set1_ps(x)}; }
    static F4 load(const float* p) { return {_mm_load_ps(p)}; }  ///< 16-byte aligned.
};

inline F4 operator+(F4 a, F4 b) {
    return {_mm_add_ps(a.v, b.v)};
}
inline F4 operator-(F4 a, F4 b) {
    return {_mm_sub_ps(a.v, b.v)};
}
inline F4 operator*(F4 a, F4 b) {
    return {_mm_mul_ps(a.v, b.v)};
}
inline F4 operator/(F4 a, F4 b) {
    return {_mm_div_ps(a.v, b.v)};
}
inline F4 operator&(F4 a, F4 b) {
    return {_mm_and_ps(a.v, b.v)};
}
inline F4 operator|(F4 a, F4 b) {
    return {_mm_or_ps(a.v, b.v)};
}
#ifdef __FMA__
/// a * b - c, rounded once.
inline F4 fmsub(F4 a, F4 b, F4 c) {
    return {_mm_fmsub_ps(a.v, b.v, c.v)};
}
#endif
/// SSE's min and max: the second operand when either is NaN.
inline F4 min(F4 a, F4 b) {
    return {_mm_min_ps(a.v, b.v)};
}
inline F4 max(F4 a, F4 b) {
    return {_mm_max_ps(a.v, b.v)};
}
inline F4 operator>=(F4 a, F4 b) {
    return {_mm_cmpge_ps(a.v, b.v)};
}
inline F4 operator<=(F4 a, F4 b) {
    return {_mm_cmple_ps(a.v, b.v)};
}
inline F4 operator>(F4 a, F4 b) {
    return {_mm_cmpgt_ps(a.v, b.v)};
}
inline F4 operator==(F4 a, F4 b) {
    return {_mm_cmpeq_ps(a.v, b.v)};
}
/// Lanes where a is not above b: a < b, or either is NaN.
inline F4 below_or_nan(F4 a, F4 b) {
    return {_mm_cmpnge_ps(a.v, b.v)};
}
/// |a|, by clearing the sign bit.
inline F4 abs(F4 a) {
    return {_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)};
}
/// Lanes that are neither zero nor NaN.
inline F4 nonzero(F4 a) {
    const __m128 zero = _mm_setzero_ps();
#ifdef __AVX__
    return {_mm_cmp_ps(a.v, zero, _CMP_NEQ_OQ)};
#else
    return {_mm_or_ps(_mm_cmplt_ps(a.v, zero), _mm_cmpgt_ps(a.v, zero))};
#endif
}
/// ~a & b.
inline F4 andnot(F4 a, F4 b) {
    return {_mm_andnot_ps(a.v, b.v)};
}
/// a where the mask is set, else b.
inline F4 select(F4 mask, F4 a, F4 b) {
    return {_mm_or_ps(_mm_and_ps(mask.v, a.v), _mm_andnot_ps(mask.v, b.v))};
}
inline int bits(F4 mask) {
    return _mm_movemask_ps(mask.v);
}
inline void store(float* out, F4 a) {
    _mm_storeu_ps(out, a.v);
}

#ifdef __AVX__
struct F8 {
    __m256 v;
    static constexpr int lanes = 8;
    static F8 all(float x) { return {_mm256_set1_ps(x)}; }
    static F8 load(const float* p) { return {_mm256_load_ps(p)}; }  ///< 32-byte aligned.
    /// Lanes 0-3 from lo, 4-7 from hi.
    static F8 join(F4 lo, F4 hi) { return {_mm256_set_m128(hi.v, lo.v)}; }
};

inline F8 operator+(F8 a, F8 b) {
    return {_mm256_add_ps(a.v, b.v)};
}
inline F8 operator-(F8 a, F8 b) {
    return {_mm256_sub_ps(a.v, b.v)};
}
inline F8 operator*(F8 a, F8 b) {
    return {_mm256_mul_ps(a.v, b.v)};
}
inline F8 operator/(F8 a, F8 b) {
    return {_mm256_div_ps(a.v, b.v)};
}
inline F8 operator&(F8 a, F8 b) {
    return {_mm256_and_ps(a.v, b.v)};
}
inline F8 operator|(F8 a, F8 b) {
    return {_mm256_or_ps(a.v, b.v)};
}
#ifdef __FMA__
/// a * b - c, rounded once.
inline F8 fmsub(F8 a, F8 b, F8 c) {
    return {_mm256_fmsub_ps(a.v, b.v, c.v)};
}
#endif
inline F8 min(F8 a, F8 b) {
    return {_mm256_min_ps(a.v, b.v)};
}
inline F8 max(F8 a, F8 b) {
    return {_mm256_max_ps(a.v, b.v)};
}
inline F8 operator>=(F8 a, F8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_GE_OS)};
}
inline F8 operator<=(F8 a, F8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OS)};
}
inline F8 operator>(F8 a, F8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OS)};
}
inline F8 operator==(F8 a, F8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)};
}
inline F8 below_or_nan(F8 a, F8 b) {
    return {_mm256_cmp_ps(a.v, b.v, _CMP_NGE_UQ)};
}
inline F8 abs(F8 a) {
    return {_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)};
}
inline F8 nonzero(F8 a) {
    return {_mm256_cmp_ps(a.v, _mm256_setzero_ps(), _CMP_NEQ_OQ)};
}
inline F8 andnot(F8 a, F8 b) {
    return {_mm256_andnot_ps(a.v, b.v)};
}
inline F8 select(F8 mask, F8 a, F8 b) {
    return {_mm256_or_ps(_mm256_and_ps(mask.v, a.v), _mm256_andnot_ps(mask.v, b.v))};
}
inline int bits(F8 mask) {
    return _mm256_movemask_ps(mask.v);
}
inline void store(float* out, F8 a) {
    _mm256_storeu_ps(out, a.v);
}
#endif

}  // namespace glint::wide
