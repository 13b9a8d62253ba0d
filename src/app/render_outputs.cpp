#include "app/render_outputs.h"

#include <map>

namespace glint {

namespace fs = std::filesystem;

fs::path frame_file(const fs::path& pattern, int frame, int count) {
    std::string name = pattern.filename().string();
    std::size_t end = name.rfind('#');
    if (end == std::string::npos) {
        const std::string stem = pattern.stem().string();
        const std::size_t digits = std::max<std::size_t>(3, std::to_string(count - 1).size());
        name = stem + "_" + std::string(digits, '#') + pattern.extension().string();
        end = name.rfind('#');
    }
    std::size_t begin = end;
    while (begin > 0 && name[begin - 1] == '#') --begin;
    std::string number = std::to_string(frame);
    const std::size_t width = end - begin + 1;
    if (number.size() < width) number.insert(0, width - number.size(), '0');
    name.replace(begin, width, number);
    return pattern.parent_path() / name;
}

fs::path batch_file(const fs::path& folder, const fs::path& scene, const std::string& format) {
    return folder / (scene.stem().string() + "." + format);
}

std::string batch_problem(const fs::path& folder, std::span<const fs::path> scenes) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return "folder does not exist: " + folder.string();
    std::map<std::string, const fs::path*> seen;
    for (const fs::path& scene : scenes) {
        const auto [it, fresh] = seen.emplace(scene.stem().string(), &scene);
        if (!fresh)
            return scene.string() + " and " + it->second->string() + " would both write " +
                   (folder / scene.stem()).string() + ".*";
    }
    return "";
}

}  // namespace glint
