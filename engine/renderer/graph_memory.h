// The device memory a built graph holds, by kind of resource: what `nimbus bench` reports per
// resolution.
#pragma once

#include "graph/gpu_graph.h"
#include "timing/profile_result.h"

namespace nimbus {

// Transient from the plan (with and without aliasing, the real memory requirements the graph
// was compiled with); history, persistent images and imported (staging, readback) buffers from
// their objects. Unused resources (culled with their passes) hold nothing.
MemoryFigures graph_memory(const GpuGraph& gpu);

}  // namespace nimbus
