// On/off environment variables (NIMBUS_VALIDATION, NIMBUS_UPDATE_GOLDENS): read strictly, so
// that NIMBUS_VALIDATION=false means off and a typo is an error rather than a guess.
#pragma once

#include <stdexcept>
#include <string>

namespace nimbus {

// A NIMBUS_* variable whose value is not a switch. main() turns it into exit code 2.
class EnvSwitchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The variable `name` as a switch: 1, true, yes, on are true; 0, false, no, off are false (any
// letter case); unset or empty is `fallback`. Anything else throws EnvSwitchError naming the
// variable and its value.
bool env_switch(const char* name, bool fallback = false);

// A variable's value as an error message may show it: its first 40 characters, each byte that
// is not printable (a newline, an escape sequence) as '?', so that the message stays one line.
std::string shown_env_value(const char* raw);

}  // namespace nimbus
