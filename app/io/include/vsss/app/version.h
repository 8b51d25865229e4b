#pragma once
// Which build of vsss this is: "<project version> <git describe --tags --always --dirty> <build
// type>", e.g. "0.1.0 bed18bd-dirty Release" ("unknown" for the commit when built outside a git
// clone). Computed at build time (cmake/write_version.cmake); `vsss --version` prints it and every
// summary.json, games.jsonl manifest, report and recording carries it.
#include <string_view>

namespace vsss::app {

std::string_view buildVersion();

}  // namespace vsss::app
