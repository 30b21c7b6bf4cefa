// Fixture folders, a scoped environment variable and a temporary folder for
// the plugin host tests.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "narrowgap/plugin/registry.h"

namespace narrowgap::test {

inline std::filesystem::path fixtureDir() { return NARROWGAP_TEST_FIXTURE_DIR; }
inline std::filesystem::path shadowDir() { return NARROWGAP_TEST_SHADOW_DIR; }
inline std::filesystem::path faultyDir() { return NARROWGAP_TEST_FAULTY_DIR; }
// A fixture by "<kind>_<name>", e.g. "collision_dummy": libnarrowgap_collision_dummy.so.
inline std::filesystem::path fixtureFile(const std::string& kind_and_name) {
  return std::filesystem::weakly_canonical(fixtureDir() / ("libnarrowgap_" + kind_and_name + ".so"));
}

// Sets (or unsets, for nullopt) an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old;
    if (value) {
      setenv(name_.c_str(), value->c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// A fresh folder under the system temp folder, removed with its contents.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "narrowgap-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = std::filesystem::weakly_canonical(pattern);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Writes a file named like a plugin that is only text.
inline std::filesystem::path writeNotALibrary(const std::filesystem::path& folder) {
  const auto file = folder / "libnarrowgap_collision_not_a_library.so";
  std::ofstream out(file);
  out << "This file is named like a plugin but is plain text, long enough to hold an ELF header.\n";
  return file;
}

inline const RefusedPlugin* findRefused(const PluginRegistry& registry, const std::filesystem::path& file) {
  for (const auto& r : registry.refused()) {
    if (r.file == file) return &r;
  }
  return nullptr;
}

}  // namespace narrowgap::test
