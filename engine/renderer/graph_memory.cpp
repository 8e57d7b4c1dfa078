#include "renderer/graph_memory.h"

namespace nimbus {

MemoryFigures graph_memory(const GpuGraph& gpu) {
  MemoryFigures m;
  m.transient = gpu.plan().transient_bytes;
  m.transient_unaliased = gpu.plan().transient_bytes_unaliased;
  const auto& resources = gpu.graph().resources();
  for (uint32_t r = 0; r < resources.size(); ++r) {
    if (gpu.plan().lifetimes[r].first < 0) continue;
    const ResourceDecl& res = resources[r];
    switch (res.kind) {
      case ResourceKind::History:
        for (HistorySlot slot : {HistorySlot::Current, HistorySlot::Previous})
          m.history += gpu.image(r, slot, 0).memory_requirements().size;
        break;
      case ResourceKind::Persistent:
        m.persistent += gpu.image(r, HistorySlot::Current, 0).memory_requirements().size;
        break;
      case ResourceKind::Imported:
        if (!res.is_image) m.host += gpu.buffer(r).size();  // swapchain images are not ours
        break;
      case ResourceKind::Transient:
        break;
    }
  }
  return m;
}

}  // namespace nimbus
