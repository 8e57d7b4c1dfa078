#include "vk/fault_injection.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace nimbus::fault {
namespace {

constexpr uint64_t k_max_n = 1000000000;

enum class Mode { Off, Fail, Count };

std::atomic<Mode> g_mode{Mode::Off};
Site g_site = Site::Allocation;
uint64_t g_at = 0;  // the event (1-based) that fails
std::atomic<uint64_t> g_counts[3];

void print_counts() {
  std::fprintf(stderr, "nimbus: fault sites: %llu allocations, %llu submits, %llu writes\n",
               static_cast<unsigned long long>(count(Site::Allocation)),
               static_cast<unsigned long long>(count(Site::Submit)),
               static_cast<unsigned long long>(count(Site::Write)));
}

// "123" -> 123; false for anything but 1 to k_max_n in plain decimal digits.
bool parse_count(const std::string& text, uint64_t& out) {
  if (text.empty() || text.size() > 10 || text[0] == '0') return false;
  uint64_t n = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    n = n * 10 + uint64_t(c - '0');
  }
  if (n > k_max_n) return false;
  out = n;
  return true;
}

}  // namespace

std::string configure(const std::string& value) {
  const std::string bad = "NIMBUS_FAULT='" + value +
                          "' is not alloc:N, device-lost:N, write:N (N from 1 to 1000000000) "
                          "or count";
  if (value == "count") {
    g_mode = Mode::Count;
    static const bool registered = std::atexit(print_counts) == 0;
    (void)registered;
    return {};
  }
  const auto colon = value.find(':');
  if (colon == std::string::npos) return bad;
  const std::string kind = value.substr(0, colon);
  Site site;
  if (kind == "alloc")
    site = Site::Allocation;
  else if (kind == "device-lost")
    site = Site::Submit;
  else if (kind == "write")
    site = Site::Write;
  else
    return bad;
  uint64_t at = 0;
  if (!parse_count(value.substr(colon + 1), at)) return bad;
  g_site = site;
  g_at = at;
  g_mode = Mode::Fail;
  return {};
}

std::string configure_from_environment() {
  static const std::string error = [] {
    const char* value = std::getenv("NIMBUS_FAULT");
    return value ? configure(value) : std::string();
  }();
  return error;
}

bool should_fail(Site site) {
  const Mode mode = g_mode.load(std::memory_order_relaxed);
  if (mode == Mode::Off) return false;
  const uint64_t n = ++g_counts[static_cast<int>(site)];
  return mode == Mode::Fail && site == g_site && n == g_at;
}

uint64_t count(Site site) {
  return g_counts[static_cast<int>(site)].load();
}

}  // namespace nimbus::fault
