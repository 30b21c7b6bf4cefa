// What output_folder.cpp and output_write.cpp share: the marker (which files
// in a folder narrowgap wrote), files written whole, the scratch folders'
// names and the cleaning of stale ones, and the tests of what is narrowgap's.
// Nothing here removes a file that no marker of ours names. Private to
// framework/app/src/run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "narrowgap/run/output_folder.h"

namespace narrowgap::output_internal {

// The prefix of a scratch folder inside the target, followed by "PID-N".
inline constexpr char kInsideScratchPrefix[] = ".narrowgap-partial-";

const char* kindName(OutputKind kind);
std::string systemReason(int error);

// What the marker says.
struct Marker {
  OutputKind kind = OutputKind::kRun;
  bool complete = false;
  std::vector<std::string> files;
  std::vector<std::string> runs;  // compare only: "stack/seedN"
};

std::string markerText(const Marker& m);
// A plain file name, nothing that would lead out of the folder.
bool plainName(const std::string& name);
// The marker in `dir`, or nothing when there is none or it is not one of ours.
std::optional<Marker> readMarker(const std::filesystem::path& dir);
void writeMarker(const std::filesystem::path& dir, const Marker& m);

// The names in `dir`, empty when it cannot be read (never throws).
std::vector<std::string> namesIn(const std::filesystem::path& dir);
// open(2) and write(2), for the system's reason when it fails.
void writeFile(const std::filesystem::path& file, const std::string& text);
void renameOrThrow(const std::filesystem::path& from, const std::filesystem::path& to);
// Written beside and renamed over, so that no reader sees half of it.
void replaceFile(const std::filesystem::path& file, const std::string& text);
// Removes what `names` lists in `dir`, the marker, then `dir` if that left it
// empty. Never anything else: a file someone put there keeps it, and `dir`.
void removeOwnFiles(const std::filesystem::path& dir, const std::vector<std::string>& names);

// The number after `prefix` in a scratch name, up to '-' or the end.
std::optional<long> scratchPid(const std::string& name, const std::string& prefix);
bool processAlive(long pid);
bool isKnownFile(const std::string& name, OutputKind kind);
// Stale scratch of a killed process: its marker's files (or, unmarked from an
// older narrowgap, nothing but result files) are removed, then the folder.
void cleanScratch(const std::filesystem::path& scratch, OutputKind kind);
// "result.json" for "result.json.partial" (a file being replaced).
std::optional<std::string> partialOf(const std::string& name);
// An unmarked result folder of an older narrowgap: only its file names, and a
// result.json (comparison.json) with the keys it always wrote.
bool isLegacyResult(const std::filesystem::path& dir, const std::vector<std::string>& entries, OutputKind kind);

// Swapped in whole by rename (beside the target), or written in place (inside
// it): the working directory, a folder with files that are not narrowgap's,
// and a mount point are never moved.
bool writesBeside(const OutputFolder& f);
// "PID-N", unique within the process.
std::string scratchSuffix();
// ".NAME.WHAT-": the prefix of a scratch folder beside the target.
std::string beside(const OutputFolder& f, const char* what);
// Cleans the stale scratch folders of earlier, killed writes to `f`: beside it
// and inside it.
void cleanStaleScratch(const OutputFolder& f, OutputKind kind);
// Throws when one of `names` is a file in `f` that narrowgap did not write.
void refuseCollisions(const OutputFolder& f, const std::vector<std::string>& names);

}  // namespace narrowgap::output_internal
