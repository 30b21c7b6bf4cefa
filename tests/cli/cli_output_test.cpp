// Output folders end to end: `run` and `compare` write only into a new or
// empty folder or over one of their own results, refuse anything else with
// exit status 2 naming the folder and why (before planning), and even with
// --force never remove or replace a file they did not write. Output errors of
// the system (a parent that is a file, a name too long, /proc, /sys) are exit
// status 2 with the path and the system's reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_process.h"

namespace narrowgap::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr int kBadInput = 2;

fs::path defaultStudy() { return fs::path(NARROWGAP_SOURCE_DIR) / "configs" / "studies" / "engine_bay_pipes.yaml"; }

// A quick plan of the shipped study (under a second).
std::vector<std::string> quickRun(const fs::path& out, std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"run",
                                   defaultStudy().string(),
                                   "--out",
                                   out.string(),
                                   "--quiet",
                                   "--set",
                                   "parameters.theta_step=15",
                                   "--set",
                                   "parameters.n1=4",
                                   "--set",
                                   "parameters.n2=40",
                                   "--set",
                                   "parameters.threads=2"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

bool ranAndWrote(const CliResult& r, const fs::path& out) {
  return (r.status == 0 || r.status == 3) && fs::exists(out / "result.json") && fs::exists(out / ".narrowgap-result");
}

// The case that lost a user's thesis: a folder of their own files given as --out.
TEST(CliOutput, FolderWithTheUsersFilesIsRefusedAndKeptWhole) {
  ScratchDir dir;
  const fs::path out = dir.path() / "mine";
  fs::create_directories(out / "chapters");
  std::ofstream(out / "thesis.txt") << "years of work";
  std::ofstream(out / "chapters" / "one.tex") << "\\chapter{One}";
  const CliResult r = runCli(quickRun(out));
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr(out.string()));
  EXPECT_THAT(r.output, HasSubstr("holds files narrowgap did not write (chapters/, thesis.txt)"));
  EXPECT_THAT(r.output, HasSubstr("--force"));
  EXPECT_THAT(r.output, Not(HasSubstr("internal error")));
  EXPECT_EQ(entries(out), (std::vector<std::string>{"chapters", "thesis.txt"})) << "nothing added, nothing removed";
  EXPECT_EQ(readFile(out / "thesis.txt"), "years of work");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"mine"}) << "no scratch beside it";
}

TEST(CliOutput, ForceWritesBesideTheUsersFilesAndReplacesOnlyItsOwn) {
  ScratchDir dir;
  const fs::path out = dir.path() / "mine";
  fs::create_directories(out);
  std::ofstream(out / "thesis.txt") << "years of work";
  for (int pass = 0; pass < 2; ++pass) {  // the second replaces the first result, never the thesis
    const CliResult r = runCli(quickRun(out, {"--force"}));
    ASSERT_TRUE(ranAndWrote(r, out)) << r.status << ": " << r.output;
    EXPECT_EQ(readFile(out / "thesis.txt"), "years of work");
    const nlohmann::json marker = nlohmann::json::parse(readFile(out / ".narrowgap-result"));
    EXPECT_EQ(marker.at("kind"), "run");
    EXPECT_TRUE(marker.at("complete").get<bool>());
    EXPECT_EQ(marker.at("files"),
              nlohmann::json({"result.json", "trajectory.csv", "study.effective.yaml", "report.html", "result.glb"}));
    expectNoScratch(dir.path());
  }
  // Without --force the folder is now narrowgap's result with a file of the user's: written in place, kept.
  const CliResult r = runCli(quickRun(out));
  ASSERT_TRUE(ranAndWrote(r, out)) << r.output;
  EXPECT_EQ(readFile(out / "thesis.txt"), "years of work");
  expectNoScratch(dir.path());
}

TEST(CliOutput, ForceNeverReplacesAFileNamedLikeItsOwn) {
  ScratchDir dir;
  const fs::path out = dir.path() / "mine";
  fs::create_directories(out);
  std::ofstream(out / "result.json") << "{\"mine\": true}";
  const CliResult r = runCli(quickRun(out, {"--force"}));
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("holds 'result.json', which narrowgap did not write"));
  EXPECT_EQ(readFile(out / "result.json"), "{\"mine\": true}");
  EXPECT_EQ(entries(out), std::vector<std::string>{"result.json"});
}

TEST(CliOutput, AnEarlierResultIsReplacedWholeWithoutForce) {
  ScratchDir dir;
  const fs::path out = dir.path() / "result";
  ASSERT_TRUE(ranAndWrote(runCli(quickRun(out)), out));
  std::ofstream(out / "result.json.partial") << "debris of a killed write";  // ours by its name
  const CliResult r = runCli(quickRun(out, {"--set", "parameters.seed=7"}));
  ASSERT_TRUE(ranAndWrote(r, out)) << r.output;
  EXPECT_EQ(nlohmann::json::parse(readFile(out / "result.json")).at("parameters").at("seed"), 7);
  EXPECT_EQ(entries(out), (std::vector<std::string>{".narrowgap-result", "report.html", "result.glb", "result.json",
                                                    "study.effective.yaml", "trajectory.csv"}));
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"result"});
}

TEST(CliOutput, AnUnmarkedResultOfAnOlderNarrowgapIsReplaced) {
  ScratchDir dir;
  const fs::path out = dir.path() / "old";
  ASSERT_TRUE(ranAndWrote(runCli(quickRun(out)), out));
  fs::remove(out / ".narrowgap-result");
  const CliResult r = runCli(quickRun(out));
  EXPECT_TRUE(ranAndWrote(r, out)) << r.output;
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"old"});
}

TEST(CliOutput, DotIsTheWorkingDirectoryAndIsNeverRemoved) {
  ScratchDir dir;
  std::ofstream(dir.path() / "notes.txt") << "mine";
  const CliResult r = runCli(quickRun("."), {}, dir.path());
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("holds files narrowgap did not write (notes.txt)"));
  EXPECT_THAT(r.output, Not(HasSubstr("internal error")));
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"notes.txt"});

  // An empty working directory is written into, in place: it stays the same folder.
  ScratchDir empty;
  const fs::path cwd = empty.path() / "here";
  fs::create_directories(cwd);
  struct stat before {};
  ASSERT_EQ(stat(cwd.c_str(), &before), 0);
  const CliResult w = runCli(quickRun("."), {}, cwd);
  ASSERT_TRUE(ranAndWrote(w, cwd)) << w.output;
  struct stat after {};
  ASSERT_EQ(stat(cwd.c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino) << "the working directory was replaced";
  EXPECT_EQ(entries(empty.path()), std::vector<std::string>{"here"}) << "nothing beside it";
  // And again, over its own result, still in place.
  ASSERT_TRUE(ranAndWrote(runCli(quickRun("."), {}, cwd), cwd));
  ASSERT_EQ(stat(cwd.c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);
  expectNoScratch(empty.path());
}

TEST(CliOutput, DotDotAndAStudyNamedDotDotAreRefused) {
  ScratchDir dir;
  const fs::path cwd = dir.path() / "work";
  fs::create_directories(cwd);
  std::ofstream(dir.path() / "keep.txt") << "mine";
  const CliResult up = runCli(quickRun(".."), {}, cwd);
  EXPECT_EQ(up.status, kBadInput) << up.output;
  EXPECT_THAT(up.output, HasSubstr("holds files narrowgap did not write"));
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"keep.txt", "work"}));

  // A study named ".." would put its result in out/.., the working directory.
  std::string text = readFile(defaultStudy());
  text.replace(text.find("study: engine_bay_pipes"), 23, "study: \"..\"");
  text.replace(text.find("output:\n  dir: out/engine_bay_pipes\n"), 36, "");
  text.replace(text.find("../scenes/"), 10, fs::path(NARROWGAP_SOURCE_DIR).string() + "/configs/scenes/");
  std::ofstream(cwd / "dots.yaml") << text;
  std::ofstream(cwd / "data.csv") << "1,2,3";
  const CliResult named = runCli({"run", "dots.yaml", "--quiet"}, {}, cwd);
  EXPECT_EQ(named.status, kBadInput) << named.output;
  EXPECT_THAT(named.output, HasSubstr("dots.yaml: study: the study's name '..' cannot name its result folder"));
  EXPECT_EQ(entries(cwd), (std::vector<std::string>{"data.csv", "dots.yaml"}));
}

TEST(CliOutput, HomeIsRefusedWithItsFiles) {
  ScratchDir home;
  std::ofstream(home.path() / ".bashrc") << "# mine";
  fs::create_directories(home.path() / "Documents");
  for (const std::string& out : std::vector<std::string>{"~", home.path().string(), "~/"}) {
    const CliResult r = runCli(quickRun(out), {{"HOME", home.path().string()}});
    EXPECT_EQ(r.status, kBadInput) << out << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("holds files narrowgap did not write (.bashrc, Documents/)")) << out;
  }
  EXPECT_EQ(entries(home.path()), (std::vector<std::string>{".bashrc", "Documents"}));
  // "~/results" is a folder in the home folder, not "./~/results".
  const CliResult r = runCli(quickRun("~/results"), {{"HOME", home.path().string()}});
  EXPECT_TRUE(ranAndWrote(r, home.path() / "results")) << r.output;
  EXPECT_EQ(readFile(home.path() / ".bashrc"), "# mine");
}

TEST(CliOutput, SymbolicLinkToAFolderWithFilesIsRefused) {
  ScratchDir dir;
  fs::create_directories(dir.path() / "real");
  std::ofstream(dir.path() / "real" / "photo.jpg") << "jpeg";
  fs::create_directory_symlink(dir.path() / "real", dir.path() / "link");
  const CliResult r = runCli(quickRun(dir.path() / "link"));
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(that is " + (dir.path() / "real").string() + ")"));
  EXPECT_EQ(entries(dir.path() / "real"), std::vector<std::string>{"photo.jpg"});
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link"));

  // A link to an empty folder: the result goes into the folder, the link stays a link.
  fs::create_directories(dir.path() / "empty");
  fs::create_directory_symlink(dir.path() / "empty", dir.path() / "to-empty");
  ASSERT_TRUE(ranAndWrote(runCli(quickRun(dir.path() / "to-empty")), dir.path() / "empty"));
  EXPECT_TRUE(fs::is_symlink(dir.path() / "to-empty"));
  // A link to nothing.
  fs::create_directory_symlink(dir.path() / "gone", dir.path() / "dangling");
  const CliResult d = runCli(quickRun(dir.path() / "dangling"));
  EXPECT_EQ(d.status, kBadInput) << d.output;
  EXPECT_THAT(d.output,
              HasSubstr("is a symbolic link to " + (dir.path() / "gone").string() + ", which does not exist"));
}

TEST(CliOutput, FolderOfAnotherProgramIsRefused) {
  ScratchDir dir;
  const fs::path repo = dir.path() / "project";
  fs::create_directories(repo / ".git" / "objects");
  std::ofstream(repo / ".git" / "HEAD") << "ref: refs/heads/main\n";
  std::ofstream(repo / "Makefile") << "all:\n";
  for (const std::vector<std::string>& more : {std::vector<std::string>{}, std::vector<std::string>{"--force"}}) {
    const CliResult r = runCli(quickRun(repo, more));
    if (more.empty()) {
      EXPECT_EQ(r.status, kBadInput) << r.output;
      EXPECT_THAT(r.output, HasSubstr("holds files narrowgap did not write (.git/, Makefile)"));
      EXPECT_EQ(entries(repo), (std::vector<std::string>{".git", "Makefile"}));
    } else {  // --force: beside them, nothing of theirs touched
      ASSERT_TRUE(ranAndWrote(r, repo)) << r.output;
      EXPECT_EQ(readFile(repo / ".git" / "HEAD"), "ref: refs/heads/main\n");
      EXPECT_EQ(readFile(repo / "Makefile"), "all:\n");
    }
  }
}

TEST(CliOutput, AFileGivenAsOutIsRefusedEvenWithForce) {
  ScratchDir dir;
  const fs::path file = dir.path() / "report.pdf";
  std::ofstream(file) << "pdf";
  for (const std::vector<std::string>& more : {std::vector<std::string>{}, std::vector<std::string>{"--force"}}) {
    const CliResult r = runCli(quickRun(file, more));
    EXPECT_EQ(r.status, kBadInput) << r.output;
    EXPECT_THAT(r.output, HasSubstr(file.string() + ": is a file"));
    EXPECT_EQ(readFile(file), "pdf");
  }
  const CliResult c =
      runCli({"compare", defaultStudy().string(), "--stacks", "fcl/ceres/ompl", "--out", file.string()});
  EXPECT_EQ(c.status, kBadInput) << c.output;
  EXPECT_THAT(c.output, HasSubstr(file.string() + ": is a file"));
  EXPECT_EQ(readFile(file), "pdf");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"report.pdf"});
}

TEST(CliOutput, TheStudysOwnFolderIsRefused) {
  ScratchDir dir;
  std::string text = readFile(defaultStudy());
  text.replace(text.find("../scenes/"), 10, fs::path(NARROWGAP_SOURCE_DIR).string() + "/configs/scenes/");
  const fs::path study = dir.write("study.yaml", text);
  std::ofstream(dir.path() / "notes.md") << "notes";
  const CliResult r = runCli({"run", study.string(), "--out", dir.path().string(), "--quiet"});
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("holds files narrowgap did not write (notes.md, study.yaml)"));
  EXPECT_EQ(readFile(study), text);
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"notes.md", "study.yaml"}));
}

TEST(CliOutput, CompareRefusesAFolderWithFilesAndMarksItsOwn) {
  ScratchDir dir;
  const fs::path out = dir.path() / "cmp";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine";
  const std::vector<std::string> args = {
      "compare", defaultStudy().string(),    "--stacks", "fcl/ceres/ompl",  "--out", out.string(),      "--quiet",
      "--set",   "parameters.theta_step=15", "--set",    "parameters.n1=4", "--set", "parameters.n2=40"};
  const CliResult r = runCli(args);
  EXPECT_EQ(r.status, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("holds files narrowgap did not write (keep.txt)"));
  EXPECT_EQ(entries(out), std::vector<std::string>{"keep.txt"});

  fs::remove(out / "keep.txt");
  for (int pass = 0; pass < 2; ++pass) {  // the second over the first
    const CliResult ok = runCli(args);
    ASSERT_EQ(ok.status, 0) << ok.output;
    const nlohmann::json marker = nlohmann::json::parse(readFile(out / ".narrowgap-result"));
    EXPECT_EQ(marker.at("kind"), "compare");
    EXPECT_TRUE(marker.at("complete").get<bool>());
    EXPECT_EQ(marker.at("runs"), nlohmann::json({"fcl-ceres-ompl/seed1"}));
    EXPECT_TRUE(fs::exists(out / "fcl-ceres-ompl" / "seed1" / ".narrowgap-result"));
    EXPECT_EQ(entries(out), (std::vector<std::string>{".narrowgap-result", "comparison.csv", "comparison.html",
                                                      "comparison.json", "comparison.log", "fcl-ceres-ompl"}));
    expectNoScratch(out);
  }
  // A run's result folder is not a comparison's.
  const fs::path run = dir.path() / "run";
  ASSERT_TRUE(ranAndWrote(runCli(quickRun(run)), run));
  std::vector<std::string> into_run = args;
  into_run[5] = run.string();
  const CliResult wrong = runCli(into_run);
  EXPECT_EQ(wrong.status, kBadInput) << wrong.output;
  EXPECT_THAT(wrong.output, HasSubstr("is the result folder of a narrowgap run, not of a compare"));
}

// Output errors of the system: exit 2, the path and the reason, no "internal error".
TEST(CliOutput, SystemErrorsOnTheOutputSideAreBadInputWithThePathAndReason) {
  ScratchDir dir;
  const fs::path file = dir.path() / "plain.txt";
  std::ofstream(file) << "x";
  struct Case {
    fs::path out;
    std::string reason;
  };
  std::vector<Case> cases = {
      {file / "result", "Not a directory"},
      {dir.path() / std::string(300, 'n'), "File name too long"},
      {"/proc/narrowgap-result", ""},
      {"/sys/narrowgap-result", ""},
  };
  if (geteuid() != 0) {  // root writes into read-only folders
    fs::create_directories(dir.path() / "locked");
    fs::permissions(dir.path() / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    cases.push_back({dir.path() / "locked" / "result", "Permission denied"});
  }
  for (const Case& c : cases) {
    for (const std::string command : {"run", "compare"}) {
      std::vector<std::string> args = quickRun(c.out);
      if (command == "compare")
        args = {"compare", defaultStudy().string(), "--stacks", "fcl/ceres/ompl", "--out", c.out.string()};
      const CliResult r = runCli(args);
      EXPECT_EQ(r.status, kBadInput) << command << " " << c.out << ": " << r.output;
      EXPECT_THAT(r.output, HasSubstr("error: " + c.out.string().substr(0, 40))) << command;
      EXPECT_THAT(r.output, HasSubstr(c.reason)) << command;
      EXPECT_THAT(r.output, Not(HasSubstr("internal error"))) << command;
    }
  }
  if (geteuid() != 0) fs::permissions(dir.path() / "locked", fs::perms::owner_all);
  EXPECT_EQ(readFile(file), "x");
}

// A killed run leaves its scratch folder; the next write to the same folder
// removes it, and only what narrowgap wrote in it.
TEST(CliOutput, StaleScratchOfAKilledRunIsCleanedByTheNext) {
  ScratchDir dir;
  const fs::path out = dir.path() / "result";
  const fs::path marked = dir.path() / ".result.partial-4194999-0";  // beyond any pid
  fs::create_directories(marked);
  std::ofstream(marked / ".narrowgap-result")
      << R"({"narrowgap": "0.1.0", "kind": "run", "complete": false, "files": ["result.json", "report.html"]})";
  std::ofstream(marked / "result.json") << "{";
  const fs::path older = dir.path() / ".result.partial-3735928559";  // an older narrowgap's: a random number
  fs::create_directories(older);
  std::ofstream(older / "result.json") << "{}";
  std::ofstream(older / "trajectory.csv") << "index";
  const fs::path with_user_file = dir.path() / ".result.old-4194998-0";
  fs::create_directories(with_user_file);
  std::ofstream(with_user_file / ".narrowgap-result")
      << R"({"narrowgap": "0.1.0", "kind": "run", "complete": true, "files": ["result.json"]})";
  std::ofstream(with_user_file / "result.json") << "{}";
  std::ofstream(with_user_file / "mine.txt") << "not narrowgap's";

  ASSERT_TRUE(ranAndWrote(runCli(quickRun(out)), out));
  EXPECT_FALSE(fs::exists(marked));
  EXPECT_FALSE(fs::exists(older));
  EXPECT_EQ(entries(with_user_file), std::vector<std::string>{"mine.txt"}) << "only narrowgap's files removed";
}

}  // namespace
}  // namespace narrowgap::test
