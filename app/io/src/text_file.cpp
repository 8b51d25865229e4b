#include "vsss/app/text_file.h"

#include <fstream>
#include <stdexcept>

namespace vsss::app {

void writeTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace vsss::app
