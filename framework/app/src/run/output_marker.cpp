// The pieces of an output folder's safety: its marker, files written whole,
// what narrowgap's own files and scratch folders are, and their cleaning.
// output_folder.cpp (inspect, check) and output_write.cpp (the write, the
// swap into place) are built from them.
#include "output_marker.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace narrowgap::output_internal {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::uintmax_t kMaxLegacyResultBytes = 64u << 20;

std::atomic<int> g_scratch_counter{0};

// Whether `dir` is on another filesystem than its parent (a mount point, a
// container's volume): rename cannot move a folder over it.
bool isMountPoint(const fs::path& dir) {
  struct stat here {
  }, above{};
  return ::stat(dir.c_str(), &here) == 0 && ::stat(dir.parent_path().c_str(), &above) == 0 &&
         here.st_dev != above.st_dev;
}

}  // namespace

const char* kindName(OutputKind kind) {
  switch (kind) {
    case OutputKind::kRun:
      return "run";
    case OutputKind::kCompare:
      return "compare";
    case OutputKind::kBatch:
      return "batch";
  }
  return "run";
}

std::string systemReason(int error) { return std::strerror(error); }

std::string markerText(const Marker& m) {
  json j = {{"narrowgap", NARROWGAP_VERSION}, {"kind", kindName(m.kind)}, {"complete", m.complete}, {"files", m.files}};
  if (m.kind != OutputKind::kRun) j["runs"] = m.runs;
  return j.dump(2) + "\n";
}

bool plainName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

std::optional<Marker> readMarker(const fs::path& dir) {
  std::error_code ec;
  const fs::path file = dir / kResultMarkerName;
  if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) > (1u << 20)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  const json j = json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("narrowgap") || !j.contains("kind") || !j["kind"].is_string() ||
      !j.contains("files") || !j["files"].is_array()) {
    return std::nullopt;
  }
  Marker m;
  const std::string kind = j["kind"].get<std::string>();
  if (kind == "run") {
    m.kind = OutputKind::kRun;
  } else if (kind == "compare") {
    m.kind = OutputKind::kCompare;
  } else if (kind == "batch") {
    m.kind = OutputKind::kBatch;
  } else {
    return std::nullopt;
  }
  m.complete = j.value("complete", false);
  for (const json& f : j["files"]) {
    if (f.is_string() && plainName(f.get<std::string>())) m.files.push_back(f.get<std::string>());
  }
  if (j.contains("runs") && j["runs"].is_array()) {
    for (const json& r : j["runs"]) {
      if (!r.is_string()) continue;
      const fs::path p = fs::path(r.get<std::string>()).lexically_normal();
      if (p.is_relative() && !p.empty() && *p.begin() != "..") m.runs.push_back(p.generic_string());
    }
  }
  return m;
}

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) out.push_back(it->path().filename().string());
  return out;
}

void writeFile(const fs::path& file, const std::string& text) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError(file, "cannot write: " + systemReason(errno));
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw OutputError(file, "cannot write: " + systemReason(error));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw OutputError(file, "cannot write: " + systemReason(errno));
}

void renameOrThrow(const fs::path& from, const fs::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) {
    throw OutputError(to, "cannot move " + from.string() + " into place: " + systemReason(errno));
  }
}

void replaceFile(const fs::path& file, const std::string& text) {
  fs::path partial = file;
  partial += ".partial";
  writeFile(partial, text);
  renameOrThrow(partial, file);
}

void writeMarker(const fs::path& dir, const Marker& m) { replaceFile(dir / kResultMarkerName, markerText(m)); }

void removeOwnFiles(const fs::path& dir, const std::vector<std::string>& names) {
  std::error_code ec;
  for (const std::string& name : names) {
    if (!plainName(name)) continue;
    const fs::path file = dir / name;
    if (fs::is_regular_file(fs::symlink_status(file, ec))) fs::remove(file, ec);
    fs::path partial = file;
    partial += ".partial";
    if (fs::is_regular_file(fs::symlink_status(partial, ec))) fs::remove(partial, ec);
  }
  for (const char* name : {".narrowgap-result.partial", ".narrowgap-result"}) fs::remove(dir / name, ec);
  ::rmdir(dir.c_str());  // only if empty
}

std::optional<long> scratchPid(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return std::nullopt;
  const std::string rest = name.substr(prefix.size());
  const std::string digits = rest.substr(0, rest.find('-'));
  const auto digit = [](unsigned char c) { return std::isdigit(c) != 0; };
  if (digits.empty() || digits.size() > 18 || !std::all_of(digits.begin(), digits.end(), digit)) return std::nullopt;
  return std::stol(digits);
}

bool processAlive(long pid) {
  if (pid <= 0 || pid > 0x3fffffff) return false;
  if (pid == static_cast<long>(::getpid())) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

bool isKnownFile(const std::string& name, OutputKind kind) {
  const auto& names = outputFileNames(kind);
  return std::find(names.begin(), names.end(), name) != names.end();
}

void cleanScratch(const fs::path& scratch, OutputKind kind) {
  std::error_code ec;
  std::vector<std::string> names;
  if (const auto marker = readMarker(scratch)) {
    names = marker->files;
  } else {
    for (const std::string& name : namesIn(scratch)) {
      if (!isKnownFile(name, kind)) return;  // not ours: left alone
      names.push_back(name);
    }
  }
  removeOwnFiles(scratch, names);
}

std::optional<std::string> partialOf(const std::string& name) {
  constexpr std::size_t n = sizeof ".partial" - 1;
  if (name.size() <= n || name.compare(name.size() - n, n, ".partial") != 0) return std::nullopt;
  return name.substr(0, name.size() - n);
}

bool isLegacyResult(const fs::path& dir, const std::vector<std::string>& entries, OutputKind kind) {
  if (kind == OutputKind::kBatch) return false;  // batch folders have always been marked
  const std::string main = kind == OutputKind::kRun ? "result.json" : "comparison.json";
  if (std::find(entries.begin(), entries.end(), main) == entries.end()) return false;
  std::error_code ec;
  for (const std::string& name : entries) {
    if (isKnownFile(name, kind)) continue;
    if (kind == OutputKind::kCompare && fs::is_directory(fs::symlink_status(dir / name, ec))) continue;
    if (partialOf(name) && isKnownFile(*partialOf(name), kind)) continue;
    return false;
  }
  if (fs::file_size(dir / main, ec) > kMaxLegacyResultBytes || ec) return false;
  std::ifstream in(dir / main, std::ios::binary);
  const json j = json::parse(in, nullptr, false);
  if (!j.is_object()) return false;
  return kind == OutputKind::kRun ? j.contains("status") && j.contains("stack")
                                  : j.contains("stacks") && j.contains("runs");
}

bool writesBeside(const OutputFolder& f) {
  return f.foreign.empty() && !f.holds_working_directory && f.target.has_filename() &&
         f.target.parent_path() != f.target && !(f.exists && isMountPoint(f.target));
}

std::string scratchSuffix() {
  return std::to_string(::getpid()) + "-" + std::to_string(g_scratch_counter.fetch_add(1));
}

std::string beside(const OutputFolder& f, const char* what) {
  return "." + f.target.filename().string() + "." + what + "-";
}

void cleanStaleScratch(const OutputFolder& f, OutputKind kind) {
  std::error_code ec;
  const fs::path parent = f.target.parent_path();
  if (!f.target.has_filename() || parent == f.target) return;
  for (const char* what : {"partial", "old"}) {
    const std::string prefix = beside(f, what);
    for (const std::string& name : namesIn(parent)) {
      const auto pid = scratchPid(name, prefix);
      if (!pid || processAlive(*pid) || !fs::is_directory(fs::symlink_status(parent / name, ec))) continue;
      cleanScratch(parent / name, kind);
    }
  }
  if (!f.exists) return;
  for (const std::string& name : namesIn(f.target)) {
    const auto pid = scratchPid(name, kInsideScratchPrefix);
    if (!pid || processAlive(*pid) || !fs::is_directory(fs::symlink_status(f.target / name, ec))) continue;
    cleanScratch(f.target / name, kind);
  }
}

void refuseCollisions(const OutputFolder& f, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (std::find(f.foreign.begin(), f.foreign.end(), name) != f.foreign.end()) {
      throw OutputError(f.given, "holds '" + name +
                                     "', which narrowgap did not write; it never replaces such a file, "
                                     "even with --force: choose another folder");
    }
  }
}

}  // namespace narrowgap::output_internal
