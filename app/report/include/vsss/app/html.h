#pragma once
// Small helpers for the HTML reports (scenario failures, tournaments).
#include <string>

namespace vsss::app {

// `s` with &, <, > and " escaped for HTML text and attribute values.
std::string escapeHtml(const std::string& s);

}  // namespace vsss::app
