// Specialisation constants of a compute pipeline: `layout(constant_id = id) const uint/bool`
// in the shader, given a 32-bit value when the pipeline is created. The driver folds them like
// literals, so code a constant rules out is gone from the pipeline. On lavapipe, which runs both
// sides of most branches, that is the only way a per-scene switch saves the cost of the code it
// turns off (docs/benchmarks.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace nimbus {

struct SpecialisationConstant {
  uint32_t id = 0;
  uint32_t value = 0;  // a bool is 0 or 1
  bool operator==(const SpecialisationConstant&) const = default;
};
using SpecialisationConstants = std::vector<SpecialisationConstant>;

// "id=value,id=value": part of a pipeline's cache key and of its debug name.
inline std::string specialisation_suffix(const SpecialisationConstants& constants) {
  std::string s;
  for (const SpecialisationConstant& c : constants) {
    if (!s.empty()) s += ',';
    s += std::to_string(c.id);
    s += '=';
    s += std::to_string(c.value);
  }
  return s;
}

}  // namespace nimbus
