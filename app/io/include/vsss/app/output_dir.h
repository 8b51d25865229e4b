#pragma once
// Outputs that never lose work (docs/INPUT.md, "Outputs"): everything is written under a temporary
// name and renamed into place when complete, and a directory that holds another run's files is
// refused unless --force, which removes exactly those files first.
#include <filesystem>
#include <string>
#include <vector>

namespace vsss::app {

// One output file: written as "<path>.partial-<pid>" and renamed onto `path` by commit(). The
// constructor fails (UsageError naming `flag`) before any work when the file cannot be created,
// so a long game is never played for an unwritable --record.
class OutputFile {
 public:
  OutputFile(std::string path, std::string flag);
  ~OutputFile();  // removes the temporary unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& temporary() const { return temporary_; }
  void commit();  // throws std::runtime_error when the rename fails

 private:
  std::string path_, flag_, temporary_;
  bool committed_ = false;
};

// Which entries of an output directory a command writes: names with at most one '*' wildcard
// ("frame_*.png", "games.jsonl"). A directory holding any of them holds "another run's files".
using OwnFiles = std::vector<std::string>;
inline const OwnFiles kTournamentFiles = {"tournament.json", "games.jsonl", "summary.json",
                                          "report.md",       "report.html", "goal_difference.png"};
inline const OwnFiles kFrameFiles = {"frame_*.png", "contact_sheet.png"};

// The entries of `dir` that match `own`, sorted; empty when `dir` does not exist.
std::vector<std::string> ownFilesIn(const std::filesystem::path& dir, const OwnFiles& own);

// A command's output directory. The constructor creates `dir` (UsageError naming `flag` if it
// cannot), refuses one that already holds files matching `own` unless `force` (then removes those
// files), and makes an empty staging directory inside it. Write into staging(); commit() moves
// its entries into `dir` (each by one rename) and removes it; the destructor removes an
// uncommitted staging directory, so an interrupted or failed command leaves `dir` as it was.
class OutputDir {
 public:
  OutputDir(std::filesystem::path dir, const std::string& flag, const OwnFiles& own, bool force);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& staging() const { return staging_; }
  void commit();

 private:
  std::filesystem::path dir_, staging_;
  bool committed_ = false;
};

// Throws UsageError unless `dir` holds none of `own` (or `force`, which removes them): the refusal
// names up to three of the files found, and `why` when given (how that run differs).
void refuseOtherRun(const std::filesystem::path& dir, const std::string& flag, const OwnFiles& own,
                    bool force, const std::string& why = "");

// Holds `dir` for this process: a second vsss run given the same output directory is refused
// (UsageError naming `flag` and the other run's pid) instead of replacing the first's files.
// An advisory lock (flock) on `dir/.vsss-lock`, which holds the pid and is removed on release; the
// OS drops the lock when the process ends however it ends (kill -9 included), so a stale file
// never blocks a later run.
class OutputLock {
 public:
  static constexpr const char* kLockName = ".vsss-lock";
  OutputLock(const std::filesystem::path& dir, const std::string& flag);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// A report folder name from a scenario's file name and its `name:` (both reduced to [A-Za-z0-9_-],
// at most 60 characters each), e.g. "penalty_for--penalty-for-blue". Never a path: no separators,
// no "." or "..". `taken` holds the names already used in this run; a clash gets "-2", "-3", ...
std::string reportFolderName(const std::string& file, const std::string& scenario_name,
                             std::vector<std::string>& taken);

}  // namespace vsss::app
