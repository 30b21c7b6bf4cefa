// Helpers shared by the study tests: fixture paths, temporary study files,
// and checking that an InputError names the file, the line and the key.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "narrowgap/error.h"
#include "narrowgap/study/study.h"

namespace narrowgap::test {

inline const std::filesystem::path kData = std::filesystem::path(NARROWGAP_SOURCE_DIR) / "tests/data";
inline const std::filesystem::path kStudies = kData / "studies";

// 1-based line of the first line of `file` containing `marker` (0 if none), so
// that tests follow the fixtures when they are edited.
inline int lineOf(const std::filesystem::path& file, const std::string& marker) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(marker) != std::string::npos) return n;
  }
  ADD_FAILURE() << marker << " not in " << file;
  return 0;
}

// Writes `text` to a file of its own under the test temporary folder.
inline std::filesystem::path writeStudy(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "narrowgap_study_tests";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

// The InputError of loading `file`; fails the test when there is none.
inline InputError loadError(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}) {
  try {
    loadStudy(file, overrides);
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return InputError("", 0, "", "");
  }
  ADD_FAILURE() << "no error for " << file;
  return InputError("", 0, "", "");
}

// The message has "file:line: key: ..." and contains `text`.
inline void expectError(const InputError& e, const std::string& file, int line, const std::string& key,
                        const std::string& text) {
  const std::string what = e.what();
  const std::string prefix = file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                             (key.empty() ? std::string() : key + ": ");
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << "expected prefix \"" << prefix << "\" in: " << what;
  EXPECT_NE(what.find(text), std::string::npos) << "expected \"" << text << "\" in: " << what;
  EXPECT_EQ(e.file(), file) << what;
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_EQ(e.key(), key) << what;
}

}  // namespace narrowgap::test
