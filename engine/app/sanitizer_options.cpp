// Built into the nimbus executable and the GPU tests in the sanitizer build only
// (NIMBUS_SANITIZE). LeakSanitizer is off there: the Vulkan loader unloads lavapipe before LSan
// looks, so the driver's own leaks come with unresolvable stacks that no suppression can match.
// Leaked Vulkan objects are still caught, by the validation layer at vkDestroyDevice, and the
// CPU-only tests keep full leak checking.
extern "C" const char* __asan_default_options() {
  return "detect_leaks=0:abort_on_error=1";
}
extern "C" const char* __ubsan_default_options() {
  return "print_stacktrace=1:halt_on_error=1";
}
