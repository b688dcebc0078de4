// libFuzzer target: the settings a user types (--config file text, then each line as a
// --set KEY=VALUE) applied to a problem. Anything but a clean std::invalid_argument is a
// bug: a crash, a sanitizer report, another exception, or settings accepted that leave
// the problem inconsistent.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "mass_rail/mass_rail.h"
#include "coopt/io/settings.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Before the first blank line: a config file; after it: --set lines.
  const size_t split = text.find("\n\n");
  coopt::study::SolveSetup setup{coopt::mass_rail::makeProblem(), {}};
  try {
    std::vector<coopt::io::Setting> settings = coopt::io::parseConfig(text.substr(0, split), "fuzz.json");
    if (split != std::string::npos) {
      std::istringstream lines(text.substr(split + 2));
      for (std::string line; std::getline(lines, line);) settings.push_back(coopt::io::parseSetting(line));
    }
    coopt::io::applySettings(settings, setup);
    coopt::validate(setup.problem);  // accepted settings must leave a valid problem
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
