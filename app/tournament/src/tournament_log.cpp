// games.jsonl while a tournament plays: each finished game appended at once, in index order.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "vsss/app/cli.h"
#include "vsss/app/tournament.h"

namespace vsss::app {

GameLog::GameLog(const std::string& dir, std::vector<int> indices)
    : path_(dir + "/games.jsonl"), indices_(std::move(indices)), last_sync_(Clock::now()) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) fail("open");
}

GameLog::~GameLog() {
  if (fd_ < 0) return;
  ::fsync(fd_);
  ::close(fd_);
}

void GameLog::fail(const char* what) const {
  throw EnvironmentError("cannot " + std::string(what) + " " + path_ + ": " + std::strerror(errno));
}

void GameLog::add(const GameRecord& g) {
  pending_.emplace(g.plan.index, gameToJson(g) + "\n");
  while (next_ < indices_.size() && !pending_.empty() &&
         pending_.begin()->first == indices_[next_]) {
    const std::string& line = pending_.begin()->second;
    // One write() per line: a kill leaves whole lines, or a last one cut short that the reader
    // does not take for a game.
    std::size_t off = 0;
    while (off < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + off, line.size() - off);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail("append to");
      off += static_cast<std::size_t>(n);
    }
    pending_.erase(pending_.begin());
    ++next_;
  }
  // A power cut loses at most the last kSyncSeconds of games; fsync is too slow for every one.
  if (Clock::now() - last_sync_ >= std::chrono::duration<double>(kSyncSeconds)) {
    if (::fsync(fd_) != 0) fail("sync");
    last_sync_ = Clock::now();
  }
}

}  // namespace vsss::app
