#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace glint {

/// <build>/test_output/<name>, created if missing: where a test leaves the files it writes.
inline std::filesystem::path test_output_dir(const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::path(GLINT_BINARY_DIR) / "test_output" / name;
    std::filesystem::create_directories(dir);
    return dir;
}

/// <build>/test_output/<name>/<Suite.Test> of the running test: CTest runs the tests of one
/// executable as parallel processes, so files of the same name must not share a folder.
inline std::filesystem::path test_scratch_dir(const std::string& name) {
    const testing::TestInfo* t = testing::UnitTest::GetInstance()->current_test_info();
    return test_output_dir(name + "/" + t->test_suite_name() + "." + t->name());
}

}  // namespace glint
