// The index page of a `check` output folder: each failure check recorded there
// (<scene>-<mode>-failure.json, one per failing image) as a section with its message, the worst
// pixel and the pictures beside it. Self-contained: relative links to files in the same folder, no
// scripts, nothing from the network, so a CI artefact folder can be reviewed on its own. Because it
// is rebuilt from the records, runs of check for different scenes into one folder (one CTest test
// per scene) share one index.
#pragma once

#include <filesystem>
#include <string>

namespace tf {

inline constexpr const char* kFailureRecordSuffix = "-failure.json";
inline constexpr const char* kFailureIndexName = "index.html";

// Writes FOLDER/index.html over every failure record in `folder`; when there are none, only
// rewrites an index.html that is already there (to say so). Returns the number of failures listed.
size_t writeFailureIndex(const std::filesystem::path& folder);

// `text` with &, <, >, " escaped for HTML.
std::string htmlEscaped(const std::string& text);

}  // namespace tf
