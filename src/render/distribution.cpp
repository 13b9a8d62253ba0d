#include "render/distribution.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace glint {
namespace {

/// The largest float below 1: where samples are clamped so that x stays in [0, 1).
constexpr float one_minus_epsilon = 0x1.fffffep-1f;

std::vector<float> clean(std::span<const float> f) {
    std::vector<float> out(f.begin(), f.end());
    for (float& v : out)
        if (!(v > 0.0f) || !std::isfinite(v)) v = 0.0f;
    return out;
}

/// One distribution per row of a width x height grid.
std::vector<Distribution1D> split_rows(std::span<const float> f, int width, int height) {
    assert(width > 0 && height > 0 && f.size() == std::size_t(width) * std::size_t(height));
    std::vector<Distribution1D> rows;
    rows.reserve(std::size_t(height));
    for (int y = 0; y < height; ++y) rows.emplace_back(f.subspan(std::size_t(y) * width, width));
    return rows;
}

/// The rows' means: the marginal's values.
std::vector<float> means(const std::vector<Distribution1D>& rows) {
    std::vector<float> out;
    out.reserve(rows.size());
    for (const Distribution1D& r : rows) out.push_back(r.integral());
    return out;
}

}  // namespace

Distribution1D::Distribution1D(std::span<const float> f) : f_(clean(f)), cdf_(f_.size() + 1) {
    assert(!f_.empty());
    // Accumulate in double so that a few bright texels among millions of dim ones keep their
    // share; the stored CDF is float, normalised so its last entry is exactly 1.
    std::vector<double> sum(f_.size() + 1, 0.0);
    for (std::size_t i = 0; i < f_.size(); ++i) sum[i + 1] = sum[i] + double(f_[i]);
    const double total = sum.back();
    integral_ = float(total / double(f_.size()));
    for (std::size_t i = 0; i <= f_.size(); ++i)
        cdf_[i] = total > 0.0 ? float(sum[i] / total) : float(double(i) / double(f_.size()));
    cdf_.back() = 1.0f;
    if (total == 0.0) std::fill(f_.begin(), f_.end(), 1.0f);  // Uniform: pdf() must agree.
}

Sample1D Distribution1D::sample(float u) const {
    // The last i with cdf_[i] <= u; then cdf_[i + 1] > u, so segment i has non-zero mass.
    const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
    const int i = std::clamp(int(it - cdf_.begin()) - 1, 0, size() - 1);
    const float width = cdf_[i + 1] - cdf_[i];
    const float du = width > 0.0f ? (u - cdf_[i]) / width : 0.5f;
    // (i + du) / n can round onto a neighbouring segment at the edges; step back inside, so
    // that the returned x, index and pdf all describe segment i.
    float x = std::min((float(i) + std::clamp(du, 0.0f, 1.0f)) / float(size()), one_minus_epsilon);
    while (index_of(x) > i) x = std::nextafter(x, 0.0f);
    while (index_of(x) < i) x = std::nextafter(x, 1.0f);
    Sample1D s;
    s.x = x;
    s.index = i;
    s.pdf = pdf(x);
    return s;
}

int Distribution1D::index_of(float x) const {
    const float scaled = x * float(size());
    // Written so that NaN lands in segment 0 instead of reaching an undefined int conversion.
    return scaled >= 0.0f ? std::min(int(std::min(scaled, float(size()))), size() - 1) : 0;
}

float Distribution1D::pdf(float x) const {
    if (!(x >= 0.0f && x <= 1.0f)) return 0.0f;
    const float mean = integral_ > 0.0f ? integral_ : 1.0f;
    return f_[index_of(x)] / mean;
}

Distribution2D::Distribution2D(std::span<const float> f, int width, int height)
    : rows_(split_rows(f, width, height)), marginal_(means(rows_)) {}

Sample2D Distribution2D::sample(glm::vec2 u) const {
    const Sample1D row = marginal_.sample(u.y);
    const Sample1D col = rows_[row.index].sample(u.x);
    Sample2D s;
    s.p = {col.x, row.x};
    s.row = row.index;
    s.col = col.index;
    s.pdf = row.pdf * col.pdf;
    return s;
}

float Distribution2D::pdf(glm::vec2 p) const {
    if (!(p.y >= 0.0f && p.y <= 1.0f)) return 0.0f;
    return marginal_.pdf(p.y) * rows_[marginal_.index_of(p.y)].pdf(p.x);
}

}  // namespace glint
