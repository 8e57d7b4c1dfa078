// The running test's own folder under the build's test output, emptied: ctest runs every test as
// a parallel process, so two tests never share a folder and a scan for leftovers sees only its own.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

// NIMBUS_TEST_OUTPUT_DIR/group/Suite.Name (a parameterised name's '/' becomes '_'), empty.
inline std::filesystem::path fresh_test_folder(const std::string& group) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(test->test_suite_name()) + "." + test->name();
  std::replace(name.begin(), name.end(), '/', '_');
  std::filesystem::path dir = std::filesystem::path(NIMBUS_TEST_OUTPUT_DIR) / group / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
