#include "image/film.h"

#include <stdexcept>

namespace glint {

Film::Film(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("Film: size must be positive");
    pixels_.resize(std::size_t(width) * std::size_t(height));
}

}  // namespace glint
