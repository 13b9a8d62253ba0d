#include "frame/frame_merge.h"

#include <algorithm>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/memory.h"
#include "frame/part_check.h"
#include "image/exr_parts.h"
#include "image/image_io.h"

namespace glint {
namespace {

bool is_exr(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext == ".exr";
}

/// Refuses a frame that would not fit in memory: merge holds it once, and for a display format
/// also a Film and the writer's RGB float and sRGB copies.
void check_memory(const PartHeader& first, bool exr) {
    const std::size_t per_pixel =
        first.channels.size() * sizeof(float) + (exr ? 0 : sizeof(FilmPixel) + 6 * sizeof(float));
    const std::size_t needed = first.display.pixels() * per_pixel;
    const std::size_t available = available_memory();
    if (available && needed > available)
        throw Error(first.path.string() + ": merging the " + std::to_string(first.display.width()) +
                    "x" + std::to_string(first.display.height()) + " frame needs about " +
                    std::to_string(needed >> 20) + " MiB but only " +
                    std::to_string(available >> 20) + " MiB of memory is available");
}

/// The frame's colour and coverage as a Film, for the display writer that glint render uses.
Film film_from_frame(const ChannelImage& frame, const std::filesystem::path& output) {
    const int r = frame.find("R"), g = frame.find("G"), b = frame.find("B");
    const int a = frame.find("A");
    if (r < 0 || g < 0 || b < 0)
        throw Error(output.string() + ": the parts have no R, G, B channels to display");
    Film film(frame.width, frame.height);
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(frame.width) + std::size_t(x);
            FilmPixel& p = film.at(x, y);
            p.rgb = {frame.at(i, r), frame.at(i, g), frame.at(i, b)};
            p.alpha = a < 0 ? 1.0f : frame.at(i, a);
        }
    return film;
}

}  // namespace

MergedFrame merge_parts(std::span<const std::filesystem::path> paths,
                        const std::filesystem::path& output) {
    std::vector<PartHeader> parts;
    for (const std::filesystem::path& path : paths) parts.push_back(read_part_header(path));
    const bool exr = is_exr(output);
    check_memory(parts.front(), exr);  // First: a huge display window says so, not "gap".
    check_parts(parts);
    const ChannelImage frame = assemble_parts(parts);
    if (exr)
        write_frame_exr(frame, parts.front(), output);
    else  // Tone-mapped as glint render would have, with the settings the parts record.
        write_image(film_from_frame(frame, output), output, recorded_display(parts.front()));
    return {frame.width, frame.height};
}

}  // namespace glint
