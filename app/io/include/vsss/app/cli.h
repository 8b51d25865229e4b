#pragma once
// Shared plumbing for the `vsss` subcommands: exit codes and the error guard.
#include <functional>
#include <stdexcept>
#include <string>

#include <cxxopts.hpp>

namespace vsss::app {

// Exit codes of every subcommand (docs/CLI.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;    // a scenario expectation or assertion failed
inline constexpr int kExitBadInput = 2;       // bad usage, bad flag value, malformed input file
inline constexpr int kExitInternal = 3;       // a bug: an exception nobody expected
inline constexpr int kExitInterrupted = 130;  // SIGINT/SIGTERM: partial results saved (128 + 2)

// Bad usage or a bad value on the command line.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The environment refused a file or folder (disk full, read-only, no permission): the message
// names the path and the OS's reason. Exit 2, like bad input: nothing in the program is wrong.
struct EnvironmentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs `body`, mapping errors to exit codes: cxxopts errors, UsageError and any
// std::invalid_argument (the libraries' bad-input errors), EnvironmentError and
// std::filesystem::filesystem_error (a path and the OS's reason) -> 2; other exceptions -> 3.
// Messages go to stderr as "vsss <command>: error: ...".
int guarded(const std::string& command, const std::function<int()>& body);

// Parses `argc/argv` with `options`; prints help and returns true when --help was given.
// Rejects positional arguments unless `options` declares them.
bool parseOrHelp(cxxopts::Options& options, int argc, char** argv, cxxopts::ParseResult& out);

}  // namespace vsss::app
