// Shared set-up of the GPU tests: a Vulkan context with validation and synchronization
// validation always on; each test ends by asserting the layer said nothing.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "vk/context.h"

namespace nimbus::testing {

inline Context& validated_context() {
  static std::unique_ptr<Context> context =
      std::make_unique<Context>(ContextOptions{.validation = true});
  return *context;
}

// Fails the current test when the layer reported anything since construction.
class ValidationGuard {
 public:
  ValidationGuard() : before_(validated_context().validation_message_count()) {}
  ~ValidationGuard() {
    EXPECT_EQ(validated_context().validation_message_count(), before_)
        << "the validation layer reported messages (printed above)";
  }

 private:
  uint32_t before_;
};

}  // namespace nimbus::testing
