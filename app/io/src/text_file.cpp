#include "vsss/app/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "vsss/app/cli.h"

namespace vsss::app {

void writeTextFile(const std::filesystem::path& path, const std::string& text) {
  const auto fail = [&](const char* what) {
    throw EnvironmentError("cannot " + std::string(what) + " " + path.string() + ": " +
                           std::strerror(errno));
  };
  errno = 0;
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) fail("create");
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  const int saved = errno;
  if (std::fclose(out) != 0 || !written) {
    if (!written) errno = saved;
    fail("write");
  }
}

}  // namespace vsss::app
