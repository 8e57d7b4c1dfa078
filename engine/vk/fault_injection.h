// Fault injection, for the tests of the error paths: NIMBUS_FAULT makes one device-memory
// allocation, one queue submission or one output-file write fail the way the real failure would,
// so that the messages, the exit code and what is left on disk can be checked without a broken
// GPU or a full disk.
//
//   NIMBUS_FAULT=alloc:N        the Nth device-memory allocation returns
//                               VK_ERROR_OUT_OF_DEVICE_MEMORY (the memory is never allocated)
//   NIMBUS_FAULT=device-lost:N  the Nth queue submission is made, and waiting for it reports
//                               VK_ERROR_DEVICE_LOST (as a lost GPU reports it)
//   NIMBUS_FAULT=write:N        the Nth output file fails as a full disk would (ENOSPC), after
//                               its temporary file was written
//   NIMBUS_FAULT=count          nothing fails; at exit, stderr gets one line with how many of
//                               each the run made ("nimbus: fault sites: 41 allocations, ...")
//
// N counts from 1 over the whole process and goes up to 1000000000. Unset, every check is one
// relaxed atomic load.
#pragma once

#include <cstdint>
#include <string>

namespace nimbus::fault {

enum class Site { Allocation, Submit, Write };

// Reads NIMBUS_FAULT (once per process; main calls it before any GPU work). Returns an empty
// string when it is unset or valid, else the one-line message for a malformed value.
std::string configure_from_environment();

// Parses a NIMBUS_FAULT value and arms it; the same checks as configure_from_environment.
std::string configure(const std::string& value);

// Counts one event at `site`; true when it is the one NIMBUS_FAULT asks to fail.
bool should_fail(Site site);

// How many events each site has seen (for the count mode and the tests).
uint64_t count(Site site);

}  // namespace nimbus::fault
