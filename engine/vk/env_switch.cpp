#include "vk/env_switch.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <string>

namespace nimbus {

std::string shown_env_value(const char* raw) {
  std::string shown;
  for (unsigned char c : std::string(raw).substr(0, 40)) shown += std::isprint(c) ? char(c) : '?';
  return shown;
}

bool env_switch(const char* name, bool fallback) {
  const char* raw = std::getenv(name);
  if (!raw || !*raw) return fallback;
  std::string value = raw;
  std::transform(value.begin(), value.end(), value.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* yes : {"1", "true", "yes", "on"})
    if (value == yes) return true;
  for (const char* no : {"0", "false", "no", "off"})
    if (value == no) return false;
  throw EnvSwitchError(std::string(name) + "='" + shown_env_value(raw) +
                       "' is not a switch; use 1, true, yes, on or 0, false, no, off");
}

}  // namespace nimbus
