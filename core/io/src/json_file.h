// json_file.h (internal to coopt::io): a file's text and its JSON, each failure a
// std::invalid_argument naming the file (the readers of solution.json and its kin).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace coopt::io::detail {

/// The whole file; "PATH: cannot be read" if it cannot be.
std::string fileText(const std::string& path);
/// text as JSON; "PATH: is not JSON (line L, column C)" if it is not.
nlohmann::json parsedJson(const std::string& text, const std::string& path);
/// Throws std::invalid_argument "PATH: WHAT".
[[noreturn]] void refuse(const std::string& path, const std::string& what);
/// j's field `name`; "PATH: no field "NAME"" if j is no object or has none.
const nlohmann::json& field(const nlohmann::json& j, const char* name, const std::string& path);

}  // namespace coopt::io::detail
