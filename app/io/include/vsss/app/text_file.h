#pragma once
// Writing a whole text file at once, for the result files of tournaments.
#include <filesystem>
#include <string>

namespace vsss::app {

// Replaces `path` with `text` (bytes as given); throws EnvironmentError naming the file and the
// OS's reason (disk full, read-only, permission).
void writeTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace vsss::app
