#include "graph/shader_check.h"

#include <algorithm>

namespace nimbus {
namespace {

// "a storage image", "a readonly storage image", "an array of 2 combined image samplers"
std::string described(const ShaderBinding& b, const std::string& qualifier = "") {
  if (b.count != 1)
    return "an array of " + std::to_string(b.count) + " " + qualifier + b.type_name + "s";
  return "a " + qualifier + b.type_name;
}

}  // namespace

void check_pass_shader(const RenderGraph& graph, const PassDecl& pass,
                       const ShaderInterface& shader) {
  const std::string where = "pass '" + pass.name + "': ";
  const std::string of_shader = "shader '" + pass.shader + "'";
  for (const AccessDecl& a : pass.accesses) {
    if (!a.descriptor) continue;
    const AccessInfo& info = access_info(a.access);
    const std::string binding = "binding " + std::to_string(a.binding);
    const std::string declared = std::string(descriptor_type_name(*a.descriptor)) + " ('" +
                                 graph.resource(a.resource).name + "', " + std::string(info.name) +
                                 ")";
    const ShaderBinding* s = shader.find(0, a.binding);
    if (!s)
      throw GraphError(where + binding + " is declared as " + declared + " but " + of_shader +
                       " has no " + binding);
    if (s->type != a.descriptor || s->count != 1)
      throw GraphError(where + binding + " is declared as " + declared + " but " + of_shader +
                       " has " + described(*s) + " there");
    if (info.writes && s->readonly)
      throw GraphError(where + binding + " is declared as " + declared + " but " + of_shader +
                       " has " + described(*s, "readonly ") + " there");
    if (info.reads && s->writeonly)
      throw GraphError(where + binding + " is declared as " + declared + " but " + of_shader +
                       " has " + described(*s, "writeonly ") + " there");
  }
  const std::string declared_range =
      pass.binding_count ? "bindings 0-" + std::to_string(pass.binding_count - 1) + " of set 0"
                         : "no bindings";
  for (const ShaderBinding& s : shader.bindings)
    if (s.set != 0 || s.binding >= pass.binding_count)
      throw GraphError(where + (s.set ? "set " + std::to_string(s.set) + " " : "") + "binding " +
                       std::to_string(s.binding) + " is not declared but " + of_shader + " has " +
                       described(s) + " there (the pass declares " + declared_range + ")");
  if (pass.push_bytes != shader.push_constant_bytes)
    throw GraphError(where + "push constants are declared as " + std::to_string(pass.push_bytes) +
                     " bytes but " + of_shader + " has a " +
                     std::to_string(shader.push_constant_bytes) + "-byte push-constant block");
  // Every specialisation constant set, and set by the pass: a default left in by mistake would
  // compile code the scene does not want (cloud_trace.glsl's defaults are never meant to be used).
  std::vector<uint32_t> set_ids;
  for (const SpecialisationConstant& c : pass.constants) set_ids.push_back(c.id);
  for (uint32_t id : set_ids)
    if (!std::binary_search(shader.specialisation_ids.begin(), shader.specialisation_ids.end(), id))
      throw GraphError(where + "sets specialisation constant " + std::to_string(id) + " but " +
                       of_shader + " has no constant_id " + std::to_string(id));
  for (uint32_t id : shader.specialisation_ids)
    if (!std::binary_search(set_ids.begin(), set_ids.end(), id))
      throw GraphError(where + "does not set specialisation constant " + std::to_string(id) +
                       " of " + of_shader);
}

size_t check_shaders(const RenderGraph& graph, const ReflectionLookup& reflection) {
  size_t checked = 0;
  for (const PassDecl& pass : graph.passes()) {
    if (pass.shader.empty()) continue;
    std::string_view text = reflection(pass.shader);
    if (text.empty())
      throw GraphError("pass '" + pass.name + "' names shader '" + pass.shader +
                       "', which the shader library does not hold");
    check_pass_shader(graph, pass, parse_reflection(text));
    ++checked;
  }
  return checked;
}

}  // namespace nimbus
