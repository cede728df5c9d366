// The index page of a `check` output folder: this run's results (the report check writes as
// OUTPUT/check-run.json) as one table of every scene and mode with its verdict, then a section per
// warning and failure with its message, the worst pixel, the pictures beside it (expected on the
// left, actual in the middle) and the command that approves the new images. Self-contained:
// relative links to files in the same folder, no scripts, nothing from the network, so a CI
// artefact folder can be reviewed on its own.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace tf {

inline constexpr const char* kFailureRecordSuffix = "-failure.json";
inline constexpr const char* kFailureIndexName = "index.html";

// Writes FOLDER/index.html for `report` ({"run": ..., "results": [checkResultJson, ...]});
// `approve` is the command line that approves this run's images. Returns the number of results
// that fail.
size_t writeCheckIndex(const std::filesystem::path& folder, const nlohmann::ordered_json& report,
                       const std::string& approve);

}  // namespace tf
