// A test fixture with a scratch directory of its own for output files, named after the test; removed when the
// test passes, kept (and its path printed) when it fails, for inspection. Plus loading a shipped case.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "scene/case_file.hpp"

namespace swesph::testing {

class ScratchDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    output_dir_ = std::filesystem::temp_directory_path() /
                  ("swesph_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "." + info->name());
    std::filesystem::create_directories(output_dir_);
  }
  void TearDown() override {
    if (HasFailure()) {
      std::cout << "outputs kept in " << output_dir_.string() << "\n";
      return;
    }
    std::error_code ignored;
    std::filesystem::remove_all(output_dir_, ignored);
  }

  // cases/<stem>.toml with --set-style overrides such as "particles.count=2000".
  static Scene load_shipped_case(const std::string& stem, const std::vector<std::string>& overrides = {}) {
    return load_case(std::filesystem::path(SWESPH_CASES_DIR) / (stem + ".toml"), overrides);
  }

  std::filesystem::path output_dir_;
};

}  // namespace swesph::testing
