#include "scene/keyframes.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

/// Key `k`'s value (for cubic_spline the middle of its triplet), as doubles.
std::vector<double> key_value(const Keyframes& keys, std::size_t k) {
    const std::size_t stride = keys.interpolation == Interpolation::cubic_spline ? 3 : 1;
    const std::size_t first = (k * stride + (stride == 3 ? 1 : 0)) * keys.width;
    return std::vector<double>(keys.values.begin() + std::ptrdiff_t(first),
                               keys.values.begin() + std::ptrdiff_t(first + keys.width));
}

void normalize(std::vector<double>& q) {
    double length = 0.0;
    for (double c : q) length += c * c;
    length = std::sqrt(length);
    if (length > 0.0)
        for (double& c : q) c /= length;
}

/// Spherical interpolation along the shorter arc: q and -q are one rotation, so b is flipped
/// when it lies more than 90 degrees from a.
std::vector<double> slerp(const std::vector<double>& a, std::vector<double> b, double s) {
    double cosine = 0.0;
    for (std::size_t i = 0; i < 4; ++i) cosine += a[i] * b[i];
    if (cosine < 0.0) {
        for (double& c : b) c = -c;
        cosine = -cosine;
    }
    double wa = 1.0 - s, wb = s;
    // Nearly equal rotations: sin(angle) vanishes, and linear interpolation is as good.
    if (cosine < 1.0 - 1e-9) {
        const double angle = std::acos(std::min(cosine, 1.0));
        wa = std::sin((1.0 - s) * angle) / std::sin(angle);
        wb = std::sin(s * angle) / std::sin(angle);
    }
    std::vector<double> out(4);
    for (std::size_t i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * b[i];
    normalize(out);
    return out;
}

/// The cubic Hermite spline between keys k and k + 1 (glTF Appendix C), whose tangents are
/// per second and so are scaled by the interval `dt`.
std::vector<double> hermite(const Keyframes& keys, std::size_t k, double s, double dt) {
    const std::size_t w = keys.width;
    auto at = [&](std::size_t key, std::size_t part, std::size_t i) {
        return double(keys.values[(key * 3 + part) * w + i]);
    };
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
    const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    std::vector<double> out(w);
    for (std::size_t i = 0; i < w; ++i)
        out[i] = h00 * at(k, 1, i) + h10 * dt * at(k, 2, i) + h01 * at(k + 1, 1, i) +
                 h11 * dt * at(k + 1, 0, i);
    return out;
}

}  // namespace

std::vector<double> sample(const Keyframes& keys, double t) {
    const std::vector<float>& times = keys.times;
    if (times.empty()) return {};
    if (!(t > double(times.front()))) return key_value(keys, 0);
    if (t >= double(times.back())) return key_value(keys, times.size() - 1);
    // The interval [times[k], times[k + 1]) that holds t.
    const std::size_t k =
        std::size_t(std::upper_bound(times.begin(), times.end(), t,
                                     [](double v, float key) { return v < double(key); }) -
                    times.begin()) -
        1;
    const double t0 = times[k], dt = double(times[k + 1]) - t0;
    const double s = (t - t0) / dt;
    if (s == 0.0 || keys.interpolation == Interpolation::step) return key_value(keys, k);
    if (keys.interpolation == Interpolation::cubic_spline) {
        std::vector<double> v = hermite(keys, k, s, dt);
        if (keys.quaternion) normalize(v);
        return v;
    }
    const std::vector<double> a = key_value(keys, k), b = key_value(keys, k + 1);
    if (keys.quaternion) return slerp(a, b, s);
    std::vector<double> out(keys.width);
    for (std::size_t i = 0; i < keys.width; ++i) out[i] = a[i] + s * (b[i] - a[i]);
    return out;
}

}  // namespace glint
