#pragma once
// Reading back the flat JSON objects ivrl's tools write (core/json_writer.h): eval.json, ivrl-bench's and
// ivrl-rollout's --json files.

#include <cstddef>
#include <map>
#include <set>
#include <string>

namespace ivrl {

/// The largest JSON file read_json_numbers reads.
inline constexpr std::size_t kMaxJsonFileBytes = std::size_t{1} << 20;

/// The members of the JSON object in the file at `path` whose values are numbers (strings, nulls, lists and
/// objects are left out, and named in `others` when given). Throws IoError when the file cannot be read or
/// exceeds kMaxJsonFileBytes, and ConfigError naming the file when it is not one JSON object.
std::map<std::string, double> read_json_numbers(const std::string& path, std::set<std::string>* others = nullptr);

}  // namespace ivrl
