// Outputs that never lose work: temporary names, renames, refusing another run's files.
#include "vsss/app/output_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "vsss/app/cli.h"

namespace vsss::app {
namespace fs = std::filesystem;

namespace {

std::string pidSuffix() {
  return std::to_string(static_cast<long>(getpid()));
}

bool matches(const std::string& name, const std::string& pattern) {
  const auto star = pattern.find('*');
  if (star == std::string::npos) return name == pattern;
  const std::string head = pattern.substr(0, star), tail = pattern.substr(star + 1);
  return name.size() >= head.size() + tail.size() && name.compare(0, head.size(), head) == 0 &&
         name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

std::string sanitised(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
    if (out.size() >= 60) break;
    if (keep) {
      out += c;
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "unnamed" : out;
}

}  // namespace

OutputFile::OutputFile(std::string path, std::string flag)
    : path_(std::move(path)), flag_(std::move(flag)) {
  if (path_.empty()) throw UsageError(flag_ + ": an empty path");
  std::error_code ec;
  if (fs::is_directory(path_, ec)) throw UsageError(flag_ + " " + path_ + ": is a directory");
  temporary_ = path_ + ".partial-" + pidSuffix();
  if (!std::ofstream(temporary_, std::ios::binary)) {
    throw UsageError(flag_ + " " + path_ + ": cannot create a file there");
  }
}

OutputFile::~OutputFile() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(temporary_, ec);
}

void OutputFile::commit() {
  std::error_code ec;
  fs::rename(temporary_, path_, ec);
  if (ec)
    throw EnvironmentError("cannot rename " + temporary_ + " to " + path_ + ": " + ec.message());
  committed_ = true;
}

std::vector<std::string> ownFilesIn(const fs::path& dir, const OwnFiles& own) {
  std::vector<std::string> found;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return found;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (std::any_of(own.begin(), own.end(), [&](const auto& p) { return matches(name, p); })) {
      found.push_back(name);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

void refuseOtherRun(const fs::path& dir, const std::string& flag, const OwnFiles& own, bool force,
                    const std::string& why) {
  const std::vector<std::string> found = ownFilesIn(dir, own);
  if (found.empty()) return;
  if (!force) {
    std::string list;
    for (std::size_t i = 0; i < found.size() && i < 3; ++i) list += (i ? ", " : "") + found[i];
    if (found.size() > 3) list += " and " + std::to_string(found.size() - 3) + " more";
    throw UsageError(flag + " " + dir.string() + " already holds another run's files (" + list +
                     ")" + (why.empty() ? "" : "; " + why) +
                     "; choose another directory, or give --force to replace them");
  }
  for (const auto& name : found) {
    std::error_code ec;
    fs::remove_all(dir / name, ec);
    if (ec) throw UsageError(flag + " " + dir.string() + ": cannot remove " + name);
  }
}

OutputDir::OutputDir(fs::path dir, const std::string& flag, const OwnFiles& own, bool force)
    : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (!fs::is_directory(dir_)) {
    throw UsageError(flag + " " + dir_.string() + ": cannot create the directory" +
                     (ec ? " (" + ec.message() + ")" : ""));
  }
  refuseOtherRun(dir_, flag, own, force);
  staging_ = dir_ / (".partial-" + pidSuffix());
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec) {
    throw UsageError(flag + " " + dir_.string() + ": cannot write there" +
                     (ec ? " (" + ec.message() + ")" : ""));
  }
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputDir::commit() {
  for (const auto& e : fs::directory_iterator(staging_)) {
    const fs::path target = dir_ / e.path().filename();
    std::error_code ec;
    if (fs::is_directory(target, ec)) fs::remove_all(target, ec);
    fs::rename(e.path(), target, ec);
    if (ec) {
      throw EnvironmentError("cannot move " + e.path().string() + " to " + target.string() + ": " +
                             ec.message());
    }
  }
  fs::remove_all(staging_);
  committed_ = true;
}

OutputLock::OutputLock(const fs::path& dir, const std::string& flag) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  path_ = dir / kLockName;
  // Lock, then check that the name still leads to the locked file (a run that just finished
  // removes it): otherwise another run may hold a newer one, so try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw EnvironmentError(flag + " " + dir.string() + ": cannot create " + path_.string() +
                             ": " + std::strerror(errno));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      char pid[32] = {};
      [[maybe_unused]] const auto n = ::pread(fd_, pid, sizeof pid - 1, 0);
      ::close(fd_);
      fd_ = -1;
      std::string other(pid);
      while (!other.empty() && (other.back() == '\n' || other.back() == ' ')) other.pop_back();
      throw UsageError(flag + " " + dir.string() + " is being written by another vsss run (pid " +
                       (other.empty() ? "unknown" : other) +
                       "); wait for it, or choose another directory");
    }
    struct stat named {
    }, held{};
    if (::stat(path_.c_str(), &named) == 0 && ::fstat(fd_, &held) == 0 &&
        named.st_ino == held.st_ino && named.st_dev == held.st_dev) {
      const std::string pid = pidSuffix() + "\n";
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // The lock holds without the pid; a refused run then says "pid unknown".
      }
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw EnvironmentError(flag + " " + dir.string() + ": cannot lock " + path_.string());
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still locked: a waiting run sees the name gone and retries
  ::close(fd_);
}

std::string reportFolderName(const std::string& file, const std::string& scenario_name,
                             std::vector<std::string>& taken) {
  const std::string base =
      sanitised(fs::path(file).stem().string()) + "--" + sanitised(scenario_name);
  std::string name = base;
  for (int k = 2; std::find(taken.begin(), taken.end(), name) != taken.end(); ++k) {
    name = base + "-" + std::to_string(k);
  }
  taken.push_back(name);
  return name;
}

}  // namespace vsss::app
