#include "vsss/app/plugin.h"

#include <dlfcn.h>

#include <set>

#include "vsss/app/cli.h"

namespace vsss::app {

void loadPlugin(const std::string& path) {
  static std::set<std::string> loaded;  // a library registers its names once
  if (loaded.count(path)) return;
  // dlopen searches the library path for a bare name: a plugin is always a file path.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  void* library = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw UsageError("--plugin " + path + ": " + (why ? why : "cannot load"));
  }
  using Entry = int (*)(int);
  auto entry = reinterpret_cast<Entry>(dlsym(library, kPluginEntryPoint));
  if (entry == nullptr) {
    dlclose(library);
    throw UsageError("--plugin " + path + ": no entry point " + kPluginEntryPoint +
                     " (extern \"C\" int " + kPluginEntryPoint + "(int api_version))");
  }
  int status = 0;
  try {
    status = entry(kPluginApiVersion);
  } catch (const std::exception& e) {  // e.g. registerPolicy refusing a name that is taken
    throw UsageError("--plugin " + path + ": " + e.what());
  }
  if (status != 0) {
    throw UsageError("--plugin " + path + ": " + kPluginEntryPoint + " returned " +
                     std::to_string(status) + " (plugin API version " +
                     std::to_string(kPluginApiVersion) + ")");
  }
  loaded.insert(path);  // kept loaded: its nodes and policies live until the process ends
}

void addPluginOption(cxxopts::Options& options) {
  options.add_options()("plugin",
                        "Load BT nodes and policies from a shared library (repeatable; "
                        "docs/EXTENDING.md)",
                        cxxopts::value<std::vector<std::string>>());
}

void loadPlugins(const cxxopts::ParseResult& args) {
  if (!args.count("plugin")) return;
  for (const auto& path : args["plugin"].as<std::vector<std::string>>()) loadPlugin(path);
}

}  // namespace vsss::app
