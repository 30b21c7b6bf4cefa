#include "narrowgap/run/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "narrowgap/interrupt.h"

namespace narrowgap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kindName(OutputKind kind) { return kind == OutputKind::kRun ? "run" : "compare"; }

constexpr char kInsideScratchPrefix[] = ".narrowgap-partial-";
constexpr std::uintmax_t kMaxLegacyResultBytes = 64u << 20;

std::string systemReason(int error) { return std::strerror(error); }

// What the marker says.
struct Marker {
  OutputKind kind = OutputKind::kRun;
  bool complete = false;
  std::vector<std::string> files;
  std::vector<std::string> runs;  // compare only: "stack/seedN"
};

std::string markerText(const Marker& m) {
  json j = {{"narrowgap", NARROWGAP_VERSION}, {"kind", kindName(m.kind)}, {"complete", m.complete}, {"files", m.files}};
  if (m.kind == OutputKind::kCompare) j["runs"] = m.runs;
  return j.dump(2) + "\n";
}

// A plain file name, nothing that would lead out of the folder.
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
  if (kind != "run" && kind != "compare") return std::nullopt;
  m.kind = kind == "run" ? OutputKind::kRun : OutputKind::kCompare;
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

// The names in `dir`, empty when it cannot be read (never throws).
std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) out.push_back(it->path().filename().string());
  return out;
}

// open(2) and write(2), for the system's reason when it fails.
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

// Written beside and renamed over, so that no reader sees half of it.
void replaceFile(const fs::path& file, const std::string& text) {
  fs::path partial = file;
  partial += ".partial";
  writeFile(partial, text);
  renameOrThrow(partial, file);
}

void writeMarker(const fs::path& dir, const Marker& m) { replaceFile(dir / kResultMarkerName, markerText(m)); }

// Removes what `names` lists in `dir`, the marker, then `dir` if that left it
// empty. Never anything else: a file someone put there keeps it, and `dir`.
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

// The number after `prefix` in a scratch name, up to '-' or the end.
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

// Stale scratch of a killed process: its marker's files (or, unmarked from an
// older narrowgap, nothing but result files) are removed, then the folder.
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

// "result.json" for "result.json.partial" (a file being replaced).
std::optional<std::string> partialOf(const std::string& name) {
  constexpr std::size_t n = sizeof ".partial" - 1;
  if (name.size() <= n || name.compare(name.size() - n, n, ".partial") != 0) return std::nullopt;
  return name.substr(0, name.size() - n);
}

// An unmarked result folder of an older narrowgap: only its file names, and a
// result.json (comparison.json) with the keys it always wrote.
bool isLegacyResult(const fs::path& dir, const std::vector<std::string>& entries, OutputKind kind) {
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

std::string listNames(const fs::path& dir, const std::vector<std::string>& names) {
  std::error_code ec;
  std::string out;
  const std::size_t shown = std::min<std::size_t>(names.size(), 5);
  for (std::size_t i = 0; i < shown; ++i) {
    out += (i ? ", " : "") + names[i] + (fs::is_directory(fs::symlink_status(dir / names[i], ec)) ? "/" : "");
  }
  if (names.size() > shown) out += " and " + std::to_string(names.size() - shown) + " more";
  return out;
}

// "out/x", or "out/x (that is /real/path)" where a link, "." or ".." made them differ.
std::string folderName(const OutputFolder& f) {
  const std::string given = f.given.string();
  std::error_code ec;
  fs::path absolute = fs::absolute(f.given, ec).lexically_normal();
  if (!absolute.has_filename() && absolute.has_relative_path()) absolute = absolute.parent_path();
  const auto dot = [](const fs::path& p) { return p == "." || p == ".."; };
  const bool dots = std::any_of(f.given.begin(), f.given.end(), dot);
  if (absolute == f.target && !dots) return given;
  return given + " (that is " + f.target.string() + ")";
}

bool isPrefixOf(const fs::path& a, const fs::path& b) {
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib) {
    if (ia->empty()) continue;  // a trailing separator
    if (ib == b.end() || *ia != *ib) return false;
  }
  return true;
}

std::atomic<int> g_scratch_counter{0};

// Whether `dir` is on another filesystem than its parent (a mount point, a
// container's volume): rename cannot move a folder over it.
bool isMountPoint(const fs::path& dir) {
  struct stat here {}, above {};
  return ::stat(dir.c_str(), &here) == 0 && ::stat(dir.parent_path().c_str(), &above) == 0 &&
         here.st_dev != above.st_dev;
}

// Swapped in whole by rename (beside the target), or written in place (inside
// it): the working directory, a folder with files that are not narrowgap's,
// and a mount point are never moved.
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

// Cleans the stale scratch folders of earlier, killed writes to `f`: beside it
// and inside it.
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

// The files are complete in `scratch` (beside the target); moves it into place.
void swapIntoPlace(const OutputFolder& f, const fs::path& scratch, const std::vector<std::string>& old_files) {
  if (!f.exists) {
    renameOrThrow(scratch, f.target);
    return;
  }
  std::error_code ec;
  if (fs::is_empty(f.target, ec) && !ec) {
    renameOrThrow(scratch, f.target);  // rename(2) replaces an empty folder
    return;
  }
  // The earlier result: exchanged whole (the folder never absent), else moved aside.
  fs::path old = scratch;
  if (::renameat2(AT_FDCWD, scratch.c_str(), AT_FDCWD, f.target.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
      throw OutputError(f.target, "cannot move " + scratch.string() + " into place: " + systemReason(errno));
    }
    old = f.target.parent_path() / (beside(f, "old") + scratchSuffix());
    renameOrThrow(f.target, old);
    try {
      renameOrThrow(scratch, f.target);
    } catch (...) {
      ::rename(old.c_str(), f.target.c_str());
      throw;
    }
  }
  removeOwnFiles(old, old_files);
}

// Renames the files one by one from `scratch` (inside the target) into place,
// under a marker that lists old and new until the last one is in.
void moveIntoPlace(const OutputFolder& f, OutputKind kind, const fs::path& scratch,
                   const std::vector<std::string>& names, const std::vector<std::string>& old_files,
                   const std::vector<std::string>& runs) {
  Marker pending{kind, false, old_files, runs};
  for (const auto& n : names) {
    if (std::find(pending.files.begin(), pending.files.end(), n) == pending.files.end()) pending.files.push_back(n);
  }
  writeMarker(f.target, pending);
  for (const auto& n : names) renameOrThrow(scratch / n, f.target / n);
  std::error_code ec;
  for (const auto& n : old_files) {
    if (std::find(names.begin(), names.end(), n) == names.end() && plainName(n)) fs::remove(f.target / n, ec);
  }
  writeMarker(f.target, Marker{kind, true, names, runs});
  removeOwnFiles(scratch, {});
}

// The files of the earlier result in `f` that narrowgap wrote (to be replaced).
std::vector<std::string> ownFiles(const OutputFolder& f, OutputKind kind) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& name : f.own) {
    if (name == kResultMarkerName) continue;
    if (fs::is_regular_file(fs::symlink_status(f.target / name, ec)) && isKnownFile(name, kind)) out.push_back(name);
  }
  if (const auto marker = readMarker(f.target)) {
    for (const auto& name : marker->files) {
      if (std::find(out.begin(), out.end(), name) == out.end() &&
          fs::is_regular_file(fs::symlink_status(f.target / name, ec))) {
        out.push_back(name);
      }
    }
  }
  return out;
}

void refuseCollisions(const OutputFolder& f, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    if (std::find(f.foreign.begin(), f.foreign.end(), name) != f.foreign.end()) {
      throw OutputError(f.given, "holds '" + name + "', which narrowgap did not write; it never replaces such a file, "
                                 "even with --force: choose another folder");
    }
  }
}

void makeFolder(const OutputFolder& f, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    // The first part of the path that is missing or not a folder: what the reason is about.
    fs::path at = dir;
    for (fs::path p = dir; p.has_relative_path() && p != p.parent_path(); p = p.parent_path()) {
      std::error_code e;
      if (fs::exists(fs::symlink_status(p.parent_path(), e))) {
        at = p;
        break;
      }
    }
    const std::string where = at == f.target ? "" : " (at " + at.string() + ")";
    throw OutputError(f.given, "cannot create the folder" + where + ": " + ec.message());
  }
}

}  // namespace

const std::vector<std::string>& outputFileNames(OutputKind kind) {
  static const std::vector<std::string> run = {"result.json", "trajectory.csv", "study.effective.yaml", "report.html",
                                               "result.glb"};
  static const std::vector<std::string> compare = {"comparison.json", "comparison.csv", "comparison.log",
                                                   "comparison.html"};
  return kind == OutputKind::kRun ? run : compare;
}

OutputFolder inspectOutputFolder(const fs::path& dir, OutputKind kind) {
  OutputFolder f;
  f.given = dir;
  if (dir.empty()) throw OutputError("", "the output folder is an empty path");
  std::error_code ec;
  const fs::path absolute = fs::absolute(dir, ec);
  if (ec) throw OutputError(dir, "cannot resolve the path: " + ec.message());
  const fs::file_status link = fs::symlink_status(absolute, ec);
  if (fs::is_symlink(link) && !fs::exists(fs::status(absolute, ec))) {
    throw OutputError(dir, "is a symbolic link to " + fs::read_symlink(absolute, ec).string() +
                               ", which does not exist (or cannot be reached)");
  }
  f.target = fs::weakly_canonical(absolute, ec);
  if (ec) throw OutputError(dir, "cannot resolve the path: " + ec.message());
  f.target = f.target.lexically_normal();
  if (!f.target.has_filename() && f.target.has_relative_path()) f.target = f.target.parent_path();
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  f.holds_working_directory = !ec && isPrefixOf(f.target, cwd);

  const fs::file_status status = fs::status(f.target, ec);
  if (ec == std::errc::not_a_directory) {
    fs::path file = f.target;  // the part of the path that is a file
    for (fs::path p = f.target.parent_path(); p.has_relative_path(); p = p.parent_path()) {
      std::error_code e;
      if (fs::exists(fs::status(p, e))) {
        file = p;
        break;
      }
    }
    throw OutputError(dir, "cannot create the folder: " + ec.message() + " (" + file.string() + " is a file)");
  }
  if (ec && ec != std::errc::no_such_file_or_directory) throw OutputError(dir, "cannot use the path: " + ec.message());
  if (!fs::exists(status)) {
    f.ours = true;
    return f;
  }
  f.exists = true;
  if (!fs::is_directory(status)) {
    throw OutputError(dir, std::string("is ") + (fs::is_regular_file(status) ? "a file" : "not a folder") +
                               ": narrowgap writes its result folder only as a new folder, into an empty one or over "
                               "one of its earlier results, and never replaces a file, even with --force");
  }
  std::vector<std::string> entries;
  fs::directory_iterator it(f.target, ec);
  if (ec) throw OutputError(dir, "cannot read the folder: " + ec.message());
  for (; it != fs::directory_iterator(); it.increment(ec)) entries.push_back(it->path().filename().string());
  if (ec) throw OutputError(dir, "cannot read the folder: " + ec.message());
  std::sort(entries.begin(), entries.end());

  std::set<std::string> own;
  const std::optional<Marker> marker = readMarker(f.target);
  if (entries.empty()) {
    f.ours = true;
  } else if (marker && marker->kind == kind) {
    f.ours = true;
    own.insert(kResultMarkerName);
    own.insert(marker->files.begin(), marker->files.end());
    for (const auto& run : marker->runs) own.insert(fs::path(run).begin()->string());
    f.previous_runs = marker->runs;
  } else if (!marker && isLegacyResult(f.target, entries, kind)) {
    f.ours = true;
    own.insert(entries.begin(), entries.end());
  }
  for (const auto& name : entries) {
    const bool scratch = scratchPid(name, kInsideScratchPrefix).has_value() || name == ".narrowgap-result.partial";
    const bool partial = partialOf(name) && own.count(*partialOf(name)) > 0;
    if (f.ours && (own.count(name) || scratch || partial)) {
      f.own.push_back(name);
    } else {
      f.foreign.push_back(name);
    }
  }
  return f;
}

namespace {

// Where the scratch folder will be made, or the nearest folder that exists on
// the way there: a folder and its scratch are tried there before any work, so
// that a read-only place, /proc or /sys is refused before planning, not after.
void probeWritable(const OutputFolder& f) {
  fs::path at = writesBeside(f) ? f.target.parent_path() : f.target;
  std::error_code ec;
  while (!fs::exists(fs::status(at, ec)) && at.has_relative_path()) at = at.parent_path();
  if (!fs::is_directory(fs::status(at, ec))) return;  // makeFolder names what is in the way
  const fs::path probe = at / (std::string(kInsideScratchPrefix) + "probe-" + std::to_string(::getpid()));
  if (::mkdir(probe.c_str(), 0777) != 0) {
    const int error = errno;
    if (error == EEXIST) return;
    const std::string where = at == f.target ? std::string("it") : at.string();
    throw OutputError(f.given, "cannot write in " + where + ": " + systemReason(error));
  }
  ::rmdir(probe.c_str());
}

}  // namespace

OutputFolder checkOutputFolder(const fs::path& dir, OutputKind kind, bool force) {
  OutputFolder f = inspectOutputFolder(dir, kind);
  if (f.ours) {
    probeWritable(f);
    return f;
  }
  if (!force) {
    const auto marker = readMarker(f.target);
    const std::string what =
        marker ? std::string("is the result folder of a narrowgap ") + kindName(marker->kind) + ", not of a " +
                     kindName(kind)
               : "holds files narrowgap did not write (" + listNames(f.target, f.foreign) + ")";
    throw OutputError(folderName(f),
                      what + ": narrowgap writes a result only into a new or empty folder or over one of its own "
                             "results (marked by " + kResultMarkerName + "); choose another folder, or give --force "
                             "to write beside these files (it then replaces only files it wrote itself)");
  }
  std::vector<std::string> names = outputFileNames(kind);
  names.push_back(kResultMarkerName);
  refuseCollisions(f, names);
  probeWritable(f);
  return f;
}

namespace {

// Any filesystem_error that escaped the checks above is still an output error: exit 2, path and reason.
template <typename Work>
auto outputSide(const fs::path& dir, Work work) {
  try {
    return work();
  } catch (const fs::filesystem_error& e) {
    throw OutputError(e.path1().empty() ? dir : e.path1(), e.code().message());
  }
}

void writeOutputFilesUnguarded(const fs::path& dir, OutputKind kind, const OutputFiles& files, bool force) {
  OutputFolder f = checkOutputFolder(dir, kind, force);
  std::vector<std::string> names;
  for (const auto& [name, text] : files) names.push_back(name);
  refuseCollisions(f, names);
  const WriteGuard guard;  // a stop waits for the result to be whole
  cleanStaleScratch(f, kind);
  const std::vector<std::string> old_files = ownFiles(f, kind);
  const fs::path parent = f.target.parent_path();
  const bool swap = writesBeside(f);
  if (swap) {
    makeFolder(f, parent);
  } else {
    makeFolder(f, f.target);
  }
  const fs::path scratch = swap ? parent / (beside(f, "partial") + scratchSuffix())
                                : f.target / (kInsideScratchPrefix + scratchSuffix());
  if (::mkdir(scratch.c_str(), 0777) != 0) {
    throw OutputError(f.given, "cannot write in " + scratch.parent_path().string() + ": " + systemReason(errno));
  }
  try {
    writeMarker(scratch, Marker{kind, false, names, {}});
    for (const auto& [name, text] : files) writeFile(scratch / name, text);
    if (swap) {
      writeMarker(scratch, Marker{kind, true, names, {}});
      swapIntoPlace(f, scratch, old_files);
    } else {
      moveIntoPlace(f, kind, scratch, names, old_files, {});
    }
  } catch (...) {
    removeOwnFiles(scratch, names);
    throw;
  }
}

OutputFolder openCompareFolderUnguarded(const fs::path& dir, bool force) {
  OutputFolder f = checkOutputFolder(dir, OutputKind::kCompare, force);
  const WriteGuard guard;
  cleanStaleScratch(f, OutputKind::kCompare);
  makeFolder(f, f.target);
  std::error_code ec;
  for (const auto& name : ownFiles(f, OutputKind::kCompare)) {
    fs::remove(f.target / name, ec);
    fs::remove(f.target / (name + ".partial"), ec);
  }
  std::vector<std::string> runs;
  for (const auto& run : f.previous_runs) {
    if (fs::exists(f.target / run / kResultMarkerName, ec)) runs.push_back(run);
  }
  f.previous_runs = runs;
  writeMarker(f.target, Marker{OutputKind::kCompare, false, outputFileNames(OutputKind::kCompare), runs});
  f.exists = true;
  return f;
}

void finishCompareFolderUnguarded(const OutputFolder& f, const OutputFiles& table,
                                  const std::vector<std::string>& runs) {
  std::vector<std::string> names;
  for (const auto& [name, text] : table) names.push_back(name);
  refuseCollisions(f, names);
  std::vector<std::string> all_runs = f.previous_runs;
  for (const auto& run : runs) {
    if (std::find(all_runs.begin(), all_runs.end(), run) == all_runs.end()) all_runs.push_back(run);
  }
  const WriteGuard guard;
  for (const auto& [name, text] : table) replaceFile(f.target / name, text);
  writeMarker(f.target, Marker{OutputKind::kCompare, true, names, all_runs});
}

}  // namespace

void writeOutputFiles(const fs::path& dir, OutputKind kind, const OutputFiles& files, bool force) {
  outputSide(dir, [&] { writeOutputFilesUnguarded(dir, kind, files, force); });
}

OutputFolder openCompareFolder(const fs::path& dir, bool force) {
  return outputSide(dir, [&] { return openCompareFolderUnguarded(dir, force); });
}

void finishCompareFolder(const OutputFolder& folder, const OutputFiles& table, const std::vector<std::string>& runs) {
  outputSide(folder.given, [&] { finishCompareFolderUnguarded(folder, table, runs); });
}

}  // namespace narrowgap
