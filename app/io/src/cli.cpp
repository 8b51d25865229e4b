#include "vsss/app/cli.h"

#include <filesystem>
#include <iostream>

namespace vsss::app {

int guarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const cxxopts::exceptions::exception& e) {
    std::cerr << "vsss " << command << ": error: " << e.what() << "\n"
              << "  (see: vsss " << command << " --help)\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "vsss " << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const EnvironmentError& e) {
    std::cerr << "vsss " << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "vsss " << command << ": error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "vsss " << command << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

bool parseOrHelp(cxxopts::Options& options, int argc, char** argv, cxxopts::ParseResult& out) {
  options.add_options()("h,help", "Show this help");
  out = options.parse(argc, argv);
  if (out.count("help")) {
    std::cout << options.help() << "\n";
    return true;
  }
  if (!out.unmatched().empty()) {
    throw UsageError("unexpected argument '" + out.unmatched().front() + "'");
  }
  return false;
}

}  // namespace vsss::app
