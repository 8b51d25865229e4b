#pragma once
// Plugins (docs/EXTENDING.md): a team's own BT leaves and policies in a shared library, loaded
// with `--plugin LIB.so` by every command that builds a team, without rebuilding vsss. The
// library defines one C entry point,
//
//   extern "C" int vsss_plugin_register(int api_version);
//
// which registers its nodes and policies with registerBtNodes and registerPolicy (policies.h),
// the API the project's own extensions use, and returns 0 (non-zero: it refuses, e.g. another
// api_version). It is compiled against this project's headers with the same compiler.
#include <string>
#include <vector>

#include <cxxopts.hpp>

namespace vsss::app {

inline constexpr int kPluginApiVersion = 1;
inline constexpr const char* kPluginEntryPoint = "vsss_plugin_register";

// Loads the library at `path` (once per path and process) and calls its entry point. Throws
// UsageError naming --plugin and the path when it does not load, lacks the entry point or
// refuses.
void loadPlugin(const std::string& path);

// Declares --plugin LIB.so (repeatable) on a command; loadPlugins loads every one given.
void addPluginOption(cxxopts::Options& options);
void loadPlugins(const cxxopts::ParseResult& args);

}  // namespace vsss::app
