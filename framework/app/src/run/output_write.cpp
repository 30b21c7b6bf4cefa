// The write of a result folder (output_folder.h): in a scratch folder beside
// the target, swapped in whole, or, where a swap would move what is not
// narrowgap's, inside it and renamed into place file by file; and compare's
// folder, opened before its runs and finished after them.
#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "narrowgap/interrupt.h"
#include "narrowgap/run/output_folder.h"
#include "output_marker.h"

namespace narrowgap {

namespace {

namespace fs = std::filesystem;
using namespace output_internal;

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
  const fs::path scratch =
      swap ? parent / (beside(f, "partial") + scratchSuffix()) : f.target / (kInsideScratchPrefix + scratchSuffix());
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

OutputFolder openTableFolderUnguarded(const fs::path& dir, OutputKind kind, bool force) {
  OutputFolder f = checkOutputFolder(dir, kind, force);
  const WriteGuard guard;
  cleanStaleScratch(f, kind);
  makeFolder(f, f.target);
  std::error_code ec;
  for (const auto& name : ownFiles(f, kind)) {
    fs::remove(f.target / name, ec);
    fs::remove(f.target / (name + ".partial"), ec);
  }
  std::vector<std::string> runs;
  for (const auto& run : f.previous_runs) {
    if (fs::exists(f.target / run / kResultMarkerName, ec)) runs.push_back(run);
  }
  f.previous_runs = runs;
  writeMarker(f.target, Marker{kind, false, outputFileNames(kind), runs});
  f.exists = true;
  return f;
}

void recordTableRunsUnguarded(OutputFolder& f, OutputKind kind, const std::vector<std::string>& runs) {
  for (const auto& run : runs) {
    if (std::find(f.previous_runs.begin(), f.previous_runs.end(), run) == f.previous_runs.end()) {
      f.previous_runs.push_back(run);
    }
  }
  const WriteGuard guard;
  writeMarker(f.target, Marker{kind, false, outputFileNames(kind), f.previous_runs});
}

void finishTableFolderUnguarded(const OutputFolder& f, OutputKind kind, const OutputFiles& table,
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
  writeMarker(f.target, Marker{kind, true, names, all_runs});
}

}  // namespace

void writeOutputFiles(const fs::path& dir, OutputKind kind, const OutputFiles& files, bool force) {
  outputSide(dir, [&] { writeOutputFilesUnguarded(dir, kind, files, force); });
}

OutputFolder openTableFolder(const fs::path& dir, OutputKind kind, bool force) {
  return outputSide(dir, [&] { return openTableFolderUnguarded(dir, kind, force); });
}

void recordTableRuns(OutputFolder& folder, OutputKind kind, const std::vector<std::string>& runs) {
  outputSide(folder.given, [&] { recordTableRunsUnguarded(folder, kind, runs); });
}

void finishTableFolder(const OutputFolder& folder, OutputKind kind, const OutputFiles& table,
                       const std::vector<std::string>& runs) {
  outputSide(folder.given, [&] { finishTableFolderUnguarded(folder, kind, table, runs); });
}

}  // namespace narrowgap
