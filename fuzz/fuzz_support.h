// What every fuzz target shares: a private scratch folder, writing an input
// to a file there, and the rule that decides what counts as a finding.
//
// The readers under test take file paths, so each input is written to a file
// (named with the extension the reader dispatches on) and read back through
// the public API. A reader may reject an input only with InputError (the
// command line's exit status 2); any other exception is what a user sees as
// "internal error" (exit 1) and is reported as a finding, like a crash.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "narrowgap/error.h"

namespace narrowgap::fuzz {

// A folder of this process's own under $TMPDIR (or /tmp), removed at exit.
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && tmp[0] != '\0' ? tmp : "/tmp") + "/narrowgap-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("narrowgap fuzz: mkdtemp");
      std::abort();
    }
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchFolder(), ec);
    });
    return std::filesystem::path(pattern);
  }();
  return folder;
}

// Writes the input bytes to `file`, replacing what was there.
inline void writeInput(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "narrowgap fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

// Runs `read`; InputError is a correct answer to bad input, anything else a finding.
template <typename Read>
void expectOnlyInputErrors(const char* what, Read&& read) {
  try {
    read();
  } catch (const InputError&) {
    // The reader refused the input, as it should.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "narrowgap fuzz: %s threw a non-InputError exception (exit 1 for bad input): %s\n", what,
                 e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "narrowgap fuzz: %s threw an unknown exception\n", what);
    std::abort();
  }
}

}  // namespace narrowgap::fuzz
