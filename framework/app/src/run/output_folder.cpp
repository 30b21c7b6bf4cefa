// Where narrowgap may write (output_folder.h): what is in an output folder,
// and whether a result of a kind may go there. The marker and the scratch
// folders are in output_marker.cpp; the write itself, and the swap into
// place, in output_write.cpp.
#include "narrowgap/run/output_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <optional>
#include <set>

#include "output_marker.h"

namespace narrowgap {

namespace {

namespace fs = std::filesystem;
using namespace output_internal;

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

const std::vector<std::string>& outputFileNames(OutputKind kind) {
  static const std::vector<std::string> run = {"result.json", "trajectory.csv", "study.effective.yaml", "report.html",
                                               "result.glb"};
  static const std::vector<std::string> compare = {"comparison.json", "comparison.csv", "comparison.log",
                                                   "comparison.html"};
  static const std::vector<std::string> batch = {"batch.json", "batch.csv", "batch.html"};
  return kind == OutputKind::kRun ? run : kind == OutputKind::kCompare ? compare : batch;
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

OutputFolder checkOutputFolder(const fs::path& dir, OutputKind kind, bool force) {
  OutputFolder f = inspectOutputFolder(dir, kind);
  if (f.ours) {
    probeWritable(f);
    return f;
  }
  if (!force) {
    const auto marker = readMarker(f.target);
    const std::string what = marker ? std::string("is the result folder of a narrowgap ") + kindName(marker->kind) +
                                          ", not of a " + kindName(kind)
                                    : "holds files narrowgap did not write (" + listNames(f.target, f.foreign) + ")";
    throw OutputError(folderName(f),
                      what +
                          ": narrowgap writes a result only into a new or empty folder or over one of its own "
                          "results (marked by " +
                          kResultMarkerName +
                          "); choose another folder, or give --force "
                          "to write beside these files (it then replaces only files it wrote itself)");
  }
  std::vector<std::string> names = outputFileNames(kind);
  names.push_back(kResultMarkerName);
  refuseCollisions(f, names);
  probeWritable(f);
  return f;
}

}  // namespace narrowgap
