// Where narrowgap may write, and how, so that it never removes what it did not
// write and a result is complete or absent.
//
// A folder is narrowgap's to write into when it is new, empty, or one of its
// own result folders: marked by kResultMarkerName, a small JSON file that
// names the kind (run, compare or batch), the version and every file narrowgap wrote
// there (docs/STUDY_FORMAT.md), or an unmarked result of an older narrowgap
// (nothing in it but result-folder files, with a result.json of ours). Any
// other folder is refused, naming it and why; `force` lets narrowgap write
// beside other files, never over one of them, and it then removes only the
// files its marker lists.
//
// A run's folder is written in a hidden scratch folder beside it
// (".NAME.partial-PID-N") and swapped in by rename, the previous result then
// removed file by file. Where a swap would move something that is not ours
// (the working directory, a folder that also holds the user's files, a mount
// point), the
// files are written in a scratch folder inside it and renamed into place one
// by one, under a marker that lists old and new until the last is in. Stale
// scratch folders of a killed run (their process gone) are cleaned by the next
// write to the same folder, again only the files their markers list.
//
// Every failure on the output side is an OutputError (exit status 2) naming
// the path and the system's reason.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "narrowgap/error.h"

namespace narrowgap {

class OutputError : public InputError {
 public:
  OutputError(const std::filesystem::path& path, const std::string& message)
      : InputError(path.string(), 0, "", message) {}
};

inline constexpr char kResultMarkerName[] = ".narrowgap-result";

enum class OutputKind { kRun, kCompare, kBatch };

// The files narrowgap writes in a folder of this kind (for compare and batch:
// its table; the runs' folders are below it), without the marker.
const std::vector<std::string>& outputFileNames(OutputKind kind);

// What is in an output folder, as narrowgap sees it.
struct OutputFolder {
  std::filesystem::path given;   // as the user named it
  std::filesystem::path target;  // absolute, symbolic links resolved
  bool exists = false;
  bool ours = false;                       // new, empty, marked for this kind, or an older unmarked result
  std::vector<std::string> own;            // entries narrowgap wrote there (marker, files, run folders, scratch)
  std::vector<std::string> foreign;        // entries it did not write
  std::vector<std::string> previous_runs;  // compare, batch: the run folders its marker lists ("stack/seedN")
  bool holds_working_directory = false;    // the target is the working directory or one of its parents
};

// Looks at `dir` and changes nothing. Throws OutputError when `dir` exists but
// is not a folder (a file, a link to nothing) or cannot be read.
OutputFolder inspectOutputFolder(const std::filesystem::path& dir, OutputKind kind);

// Throws OutputError naming the folder and why, unless narrowgap may write a
// result of `kind` in `dir`: see above. With `force`, a folder holding other
// files is accepted as long as none of them has the name of a file narrowgap
// writes there.
OutputFolder checkOutputFolder(const std::filesystem::path& dir, OutputKind kind, bool force);

using OutputFiles = std::vector<std::pair<std::string, std::string>>;  // file name, contents

// Writes `files` as the folder `dir` of `kind` (checked as checkOutputFolder
// does), replacing an earlier result there: a reader sees the old result or
// the new one, whole. Throws OutputError; on any failure nothing of the new
// result stays.
void writeOutputFiles(const std::filesystem::path& dir, OutputKind kind, const OutputFiles& files, bool force);

// compare, batch (`kind`): claims `dir` before the runs. Checks it, cleans
// stale scratch, removes the previous table (narrowgap's own files) so that no
// table describes runs it did not see, and marks the folder as one in
// progress, listing the earlier run folders that are still there. The runs
// are then written below it by writeOutputFiles.
OutputFolder openTableFolder(const std::filesystem::path& dir, OutputKind kind, bool force);

// batch: lists more finished run folders in the marker of the folder opened
// above while the runs go on, so that a batch killed half-way leaves every
// finished run listed as narrowgap's (and a rerun skips it). Not thread-safe:
// one caller at a time.
void recordTableRuns(OutputFolder& folder, OutputKind kind, const std::vector<std::string>& runs);

// compare, batch: writes the table files into the folder opened above, each
// whole, and marks it complete with its run folders ("stack/seedN").
void finishTableFolder(const OutputFolder& folder, OutputKind kind, const OutputFiles& table,
                       const std::vector<std::string>& runs);

}  // namespace narrowgap
