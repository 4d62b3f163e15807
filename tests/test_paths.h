#pragma once
// Where tests find checked-in data and write their scratch files.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace fc::test {

inline std::filesystem::path data_file(const std::string& name) { return std::filesystem::path(FC_TEST_DATA_DIR) / name; }

// The running test's own folder, scratch/<suite>.<test>/, emptied on the test's first call.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path p = std::filesystem::path(FC_TEST_SCRATCH_DIR) /
                                  (std::string(info->test_suite_name()) + "." + info->name());
  static std::filesystem::path last;
  if (p != last) {
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    last = p;
  }
  return p;
}

// Writes `content` to `name` in the running test's scratch folder; returns its path.
inline std::filesystem::path scratch_file(const std::string& name, const std::string& content) {
  const std::filesystem::path p = scratch_dir() / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

}  // namespace fc::test
