// The check that keeps a pass's one resource list and its shader's GLSL bindings in agreement:
// every declaration the shader sees must sit at the binding it took, with the descriptor type the
// access table gives it, read or written as the shader does; the shader may use nothing the pass
// does not declare; and the push-constant sizes must match. Needs no GPU: GpuGraph::build runs
// it, and tests run it on the real frame graph.
#pragma once

#include <cstddef>

#include "graph/render_graph.h"
#include "graph/shader_reflection.h"
#include "vk/compute_pipeline.h"

namespace nimbus {

// Throws GraphError at the first disagreement, naming the pass, the binding, the declared type
// and the shader's type.
void check_pass_shader(const RenderGraph& graph, const PassDecl& pass,
                       const ShaderInterface& shader);

// Checks every pass that names a shader against `reflection(shader)` (an unknown shader is an
// error too); returns how many passes it checked.
size_t check_shaders(const RenderGraph& graph, const ReflectionLookup& reflection);

}  // namespace nimbus
