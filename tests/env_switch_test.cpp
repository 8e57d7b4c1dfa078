// NIMBUS_* on/off environment variables are read strictly (GPU-free): NIMBUS_VALIDATION=false is
// off, and a value that is no switch is an error naming the variable, never a guess.
#include <gtest/gtest.h>

#include <cstdlib>

#include "vk/env_switch.h"

namespace nimbus {
namespace {

constexpr const char* k_name = "NIMBUS_ENV_SWITCH_TEST";

bool with_value(const char* value, bool fallback = false) {
  setenv(k_name, value, 1);
  return env_switch(k_name, fallback);
}

TEST(EnvSwitch, OnAndOffInAnyCase) {
  for (const char* on : {"1", "true", "yes", "on", "TRUE", "Yes", "ON"})
    EXPECT_TRUE(with_value(on)) << on;
  for (const char* off : {"0", "false", "no", "off", "FALSE", "No", "Off"})
    EXPECT_FALSE(with_value(off, true)) << off;
}

TEST(EnvSwitch, UnsetOrEmptyIsTheFallback) {
  unsetenv(k_name);
  EXPECT_FALSE(env_switch(k_name));
  EXPECT_TRUE(env_switch(k_name, true));
  EXPECT_TRUE(with_value("", true));
}

TEST(EnvSwitch, AnythingElseIsAnErrorNamingTheVariable) {
  for (const char* bad : {"maybe", "2", "-1", "ture", " 1", "on\n"}) {
    try {
      with_value(bad);
      ADD_FAILURE() << "'" << bad << "' was taken as a switch";
    } catch (const EnvSwitchError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("NIMBUS_ENV_SWITCH_TEST='", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("is not a switch; use 1, true, yes, on or 0, false, "
                                           "no, off"),
                std::string::npos)
          << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
    }
  }
  unsetenv(k_name);
}

}  // namespace
}  // namespace nimbus
