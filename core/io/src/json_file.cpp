#include "json_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace coopt::io::detail {
namespace {

// Line and column (from 1) of a byte offset, for parse errors.
std::string position(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

nlohmann::json parsedJson(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(path + ": " + "is not JSON (" + position(text, e.byte > 0 ? e.byte - 1 : 0) + ")");
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double (found by fuzzing)
    throw std::invalid_argument(path + ": " + std::string("is not usable JSON (") + e.what() + ")");
  }
  return j;
}

void refuse(const std::string& path, const std::string& what) { throw std::invalid_argument(path + ": " + what); }

const nlohmann::json& field(const nlohmann::json& j, const char* name, const std::string& path) {
  if (!j.is_object() || !j.contains(name)) refuse(path, std::string("no field \"") + name + "\"");
  return j.at(name);
}

}  // namespace coopt::io::detail
