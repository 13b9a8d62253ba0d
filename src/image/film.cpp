#include "image/film.h"

#include <cstring>
#include <stdexcept>

namespace glint {

Film::Film(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("Film: size must be positive");
    pixels_.resize(std::size_t(width) * std::size_t(height));
}

bool same_bits(const Film& a, const Film& b) {
    if (a.width() != b.width() || a.height() != b.height()) return false;
    for (int y = 0; y < a.height(); ++y)
        if (std::memcmp(&a.at(0, y), &b.at(0, y), sizeof(FilmPixel) * std::size_t(a.width())))
            return false;
    return true;
}

}  // namespace glint
