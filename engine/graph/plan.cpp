#include "graph/plan.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>

namespace nimbus {
namespace {

bool writes(Access a) {
  return access_info(a).writes;
}
bool reads(Access a) {
  return access_info(a).reads;
}

// ---- validation -------------------------------------------------------------------------------

bool writes_current(const PassDecl& pass, uint32_t resource) {
  return std::any_of(pass.accesses.begin(), pass.accesses.end(), [&](const AccessDecl& a) {
    return a.resource == resource && a.slot == HistorySlot::Current && writes(a.access);
  });
}

void validate(const RenderGraph& graph) {
  const auto& passes = graph.passes();
  for (size_t p = 0; p < passes.size(); ++p) {
    const PassDecl& pass = passes[p];
    if (!pass.accesses.size() && !pass.side_effect)
      throw GraphError("pass '" + pass.name + "' declares no resources and no side effect");
    const bool producer = graph.is_producer(static_cast<uint32_t>(p));
    for (const AccessDecl& a : pass.accesses) {
      const ResourceDecl& r = graph.resource(a.resource);
      // A producer is skipped while its images are up to date, so it may not make anything else.
      if (producer && writes(a.access) && r.kind != ResourceKind::Persistent)
        throw GraphError("pass '" + pass.name + "' makes a persistent image and writes '" + r.name +
                         "', which is not persistent");
      if (a.slot == HistorySlot::Previous) {
        bool any = std::any_of(passes.begin(), passes.end(),
                               [&](const PassDecl& q) { return writes_current(q, a.resource); });
        if (!any)
          throw GraphError("pass '" + pass.name + "' reads the history of '" + r.name +
                           "', but no pass writes '" + r.name + "'");
        continue;
      }
      if (!reads(a.access)) continue;
      if (r.kind == ResourceKind::Imported && r.imported_state) continue;
      bool before = false;
      for (size_t q = 0; q < p && !before; ++q) before = writes_current(passes[q], a.resource);
      if (before) continue;
      for (size_t q = p + 1; q < passes.size(); ++q)
        if (writes_current(passes[q], a.resource))
          throw GraphError("pass '" + pass.name + "' reads '" + r.name + "' before pass '" +
                           passes[q].name + "' writes it; declare '" + passes[q].name + "' first");
      throw GraphError(
          "pass '" + pass.name + "' reads '" + r.name + "', but no pass writes it" +
          (r.kind == ResourceKind::Imported ? " (import it with a state if it holds data already)"
           : r.kind == ResourceKind::Persistent ? " (a persistent image needs a producing pass)"
                                                : ""));
    }
  }
}

// ---- culling ----------------------------------------------------------------------------------

std::vector<bool> find_live(const RenderGraph& graph) {
  const auto& passes = graph.passes();
  std::vector<bool> live(passes.size(), false);
  std::vector<size_t> work;
  for (size_t p = 0; p < passes.size(); ++p) {
    bool keep = passes[p].side_effect;
    for (const AccessDecl& a : passes[p].accesses)
      keep = keep || (writes(a.access) && graph.resource(a.resource).output);
    if (keep) {
      live[p] = true;
      work.push_back(p);
    }
  }
  while (!work.empty()) {
    size_t p = work.back();
    work.pop_back();
    for (const AccessDecl& a : passes[p].accesses) {
      if (!reads(a.access)) continue;
      // A history read depends on the writers of the previous frame, i.e. all of them; a plain
      // read on every earlier writer (a write may cover only part of a resource).
      size_t end = a.slot == HistorySlot::Previous ? passes.size() : p;
      for (size_t q = 0; q < end; ++q)
        if (!live[q] && writes_current(passes[q], a.resource)) {
          live[q] = true;
          work.push_back(q);
        }
    }
  }
  return live;
}

// ---- memory -----------------------------------------------------------------------------------

void assign_memory(const RenderGraph& graph, const CompileOptions& options, Plan& plan) {
  const auto& resources = graph.resources();
  plan.slot_of.assign(resources.size(), -1);
  std::vector<uint32_t> transients;
  std::vector<MemoryNeed> needs(resources.size());
  for (uint32_t r = 0; r < resources.size(); ++r) {
    if (resources[r].kind != ResourceKind::Transient || plan.lifetimes[r].first < 0) continue;
    transients.push_back(r);
    if (options.memory_need) {
      needs[r] = options.memory_need(r);
    } else {
      needs[r].size =
          resources[r].is_image ? estimate_bytes(resources[r].image) : resources[r].buffer.size;
    }
    plan.transient_bytes_unaliased += needs[r].size;
  }
  // Largest first, so small images fill the slots big ones opened (first-fit decreasing).
  std::stable_sort(transients.begin(), transients.end(),
                   [&](uint32_t a, uint32_t b) { return needs[a].size > needs[b].size; });
  auto overlaps = [&](uint32_t a, uint32_t b) {
    const Lifetime &x = plan.lifetimes[a], &y = plan.lifetimes[b];
    return x.first <= y.last && y.first <= x.last;
  };
  for (uint32_t r : transients) {
    int chosen = -1;
    if (options.aliasing && resources[r].is_image) {
      for (size_t s = 0; s < plan.slots.size() && chosen < 0; ++s) {
        const MemorySlot& slot = plan.slots[s];
        if (!resources[slot.resources.front()].is_image) continue;
        if (!(slot.type_bits & needs[r].type_bits)) continue;
        bool free = std::none_of(slot.resources.begin(), slot.resources.end(),
                                 [&](uint32_t other) { return overlaps(r, other); });
        if (free) chosen = static_cast<int>(s);
      }
    }
    if (chosen < 0) {
      plan.slots.push_back({});
      chosen = static_cast<int>(plan.slots.size() - 1);
    }
    MemorySlot& slot = plan.slots[chosen];
    slot.resources.push_back(r);
    slot.size = std::max(slot.size, needs[r].size);
    slot.alignment = std::max(slot.alignment, needs[r].alignment);
    slot.type_bits &= needs[r].type_bits;
    plan.slot_of[r] = chosen;
  }
  for (MemorySlot& slot : plan.slots) {
    std::sort(slot.resources.begin(), slot.resources.end(), [&](uint32_t a, uint32_t b) {
      return plan.lifetimes[a].first < plan.lifetimes[b].first;
    });
    plan.transient_bytes += slot.size;
  }
}

// ---- barrier simulation -----------------------------------------------------------------------

// Synchronisation state of one piece of memory between accesses.
struct MemoryState {
  VkPipelineStageFlags2 write_stage = 0;     // last write (or layout transition) to wait for
  VkAccessFlags2 write_access = 0;           // ...and its accesses still to be made available
  VkPipelineStageFlags2 read_stages = 0;     // reads since then, which a write must wait for
  VkPipelineStageFlags2 visible_stages = 0;  // the last write is visible to these...
  VkAccessFlags2 visible_access = 0;         // ...accesses already
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  int occupant = -1;  // resource whose data the memory holds (transient slots)
};

class Simulator {
 public:
  Simulator(const RenderGraph& graph, const Plan& plan) : graph_(graph), plan_(plan) {
    const auto& resources = graph.resources();
    base_.assign(resources.size(), 0);
    uint32_t next = static_cast<uint32_t>(plan.slots.size());
    for (uint32_t r = 0; r < resources.size(); ++r) {
      if (resources[r].kind == ResourceKind::Transient) {
        base_[r] = plan.slot_of[r] < 0 ? 0 : static_cast<uint32_t>(plan.slot_of[r]);
      } else {
        base_[r] = next;
        next += resources[r].kind == ResourceKind::History ? 2 : 1;
      }
    }
    state_.resize(next);
    for (uint32_t r = 0; r < resources.size(); ++r) {
      std::optional<Access> start;
      if (resources[r].kind == ResourceKind::Imported) start = resources[r].imported_state;
      if (resources[r].kind == ResourceKind::Persistent && !produced(r))
        start = resources[r].final_access;
      if (start) {
        // As if the declared access had just happened on this queue.
        const AccessInfo& info = access_info(*start);
        MemoryState& s = state_[base_[r]];
        s.layout = resources[r].is_image ? info.layout : VK_IMAGE_LAYOUT_UNDEFINED;
        if (info.writes) {
          s.write_stage = info.stage;
          s.write_access = info.access;
        } else {
          s.read_stages = info.stage;
        }
      }
    }
    // A producer runs on frame 0 when any persistent image it writes is out of date.
    runs_first_frame_.assign(graph.passes().size(), false);
    for (uint32_t p = 0; p < graph.passes().size(); ++p)
      for (const AccessDecl& a : graph.passes()[p].accesses)
        if (writes(a.access) && produced(a.resource)) runs_first_frame_[p] = true;
  }

  FramePlan run_frame(uint64_t frame) {
    const auto& passes = graph_.passes();
    used_.assign(graph_.resources().size(), false);
    FramePlan out;
    if (frame == 0) {
      for (uint32_t r = 0; r < graph_.resources().size(); ++r)
        if (history_read_by_live_pass(r)) {
          Step step{StepKind::ClearHistory, r, {}};
          access(r, HistorySlot::Previous, Access::TransferDst, frame, step.barriers);
          out.steps.push_back(std::move(step));
        }
    }
    for (uint32_t p : plan_.order) {
      if (graph_.is_producer(p) && (frame > 0 || !runs_first_frame_[p])) continue;
      Step step{StepKind::Pass, p, {}};
      for (const AccessDecl& a : passes[p].synchronised_accesses())
        access(a.resource, a.slot, a.access, frame, step.barriers);
      out.steps.push_back(std::move(step));
    }
    for (uint32_t r = 0; r < graph_.resources().size(); ++r) {
      const ResourceDecl& res = graph_.resource(r);
      if (res.final_access && plan_.lifetimes[r].first >= 0)
        access(r, HistorySlot::Current, *res.final_access, frame, out.final_barriers);
    }
    return out;
  }

 private:
  bool history_read_by_live_pass(uint32_t r) const {
    for (uint32_t p : plan_.order)
      for (const AccessDecl& a : graph_.passes()[p].accesses)
        if (a.resource == r && a.slot == HistorySlot::Previous) return true;
    return false;
  }

  bool produced(uint32_t r) const {
    return std::find(plan_.produced.begin(), plan_.produced.end(), r) != plan_.produced.end();
  }

  MemoryState& memory(uint32_t r, HistorySlot slot, uint64_t frame) {
    if (graph_.resource(r).kind != ResourceKind::History) return state_[base_[r]];
    return state_[base_[r] + history_image_index(frame, slot)];
  }

  void access(uint32_t r, HistorySlot slot, Access kind, uint64_t frame,
              std::vector<Barrier>& barriers) {
    const ResourceDecl& res = graph_.resource(r);
    const AccessInfo& info = access_info(kind);
    MemoryState& s = memory(r, slot, frame);
    bool transient = res.kind == ResourceKind::Transient;
    // A transient's first use in a frame starts from nothing: its old contents are garbage by
    // definition, and another image may have used the memory since.
    bool discard = (transient && (!used_[r] || s.occupant != static_cast<int>(r))) ||
                   (res.discard_each_frame && !used_[r]);  // swapchain images too

    Barrier b;
    b.resource = r;
    b.slot = slot;
    b.is_image = res.is_image;
    b.dst_stage = info.stage;
    b.dst_access = info.access;
    if (transient && s.occupant >= 0 && s.occupant != static_cast<int>(r))
      b.aliased_from = s.occupant;
    bool layout_change = false;
    if (res.is_image) {
      b.old_layout = discard ? VK_IMAGE_LAYOUT_UNDEFINED : s.layout;
      b.new_layout = info.layout;
      layout_change = discard || b.old_layout != b.new_layout;
    }

    bool needed;
    if (info.writes || layout_change) {
      // Write-after-write and write-after-read; a layout transition is a write too.
      b.src_stage = s.write_stage | s.read_stages;
      b.src_access = s.write_access;
      needed = b.src_stage != 0 || layout_change;
    } else {
      b.src_stage = s.write_stage;
      b.src_access = s.write_access;
      bool visible = (s.visible_stages & info.stage) == info.stage &&
                     (s.visible_access & info.access) == info.access;
      needed = s.write_stage != 0 && !visible;
    }
    if (needed) barriers.push_back(b);

    if (info.writes) {
      s.write_stage = info.stage;
      s.write_access = info.access;
      s.read_stages = 0;
      s.visible_stages = 0;
      s.visible_access = 0;
    } else if (layout_change) {
      // Later accesses chain on this barrier's destination stage.
      s.write_stage = info.stage;
      s.write_access = 0;
      s.read_stages = info.stage;
      s.visible_stages = info.stage;
      s.visible_access = info.access;
    } else {
      s.read_stages |= info.stage;
      if (needed) {
        s.visible_stages |= info.stage;
        s.visible_access |= info.access;
      }
    }
    if (res.is_image) s.layout = info.layout;
    s.occupant = static_cast<int>(r);
    used_[r] = true;
  }

  const RenderGraph& graph_;
  const Plan& plan_;
  std::vector<uint32_t> base_;
  std::vector<MemoryState> state_;
  std::vector<bool> used_;
  std::vector<bool> runs_first_frame_;  // per pass
};

std::string mib(VkDeviceSize bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f MiB", double(bytes) / (1024.0 * 1024.0));
  return buf;
}

}  // namespace

size_t FramePlan::barrier_count() const {
  size_t n = final_barriers.size();
  for (const Step& s : steps) n += s.barriers.size();
  return n;
}

bool Plan::is_live(uint32_t pass) const {
  return std::find(order.begin(), order.end(), pass) != order.end();
}

Plan compile(const RenderGraph& graph, const CompileOptions& options) {
  validate(graph);
  Plan plan;
  std::vector<bool> live = find_live(graph);
  for (uint32_t p = 0; p < graph.passes().size(); ++p)
    (live[p] ? plan.order : plan.culled).push_back(p);
  if (plan.order.empty())
    throw GraphError("no pass produces an output: mark the graph's results with mark_output");

  plan.lifetimes.assign(graph.resources().size(), {});
  for (size_t i = 0; i < plan.order.size(); ++i)
    for (const AccessDecl& a : graph.passes()[plan.order[i]].accesses) {
      Lifetime& l = plan.lifetimes[a.resource];
      if (l.first < 0) l.first = static_cast<int>(i);
      l.last = static_cast<int>(i);
    }
  assign_memory(graph, options, plan);
  for (uint32_t r = 0; r < graph.resources().size(); ++r)
    if (graph.resource(r).kind == ResourceKind::Persistent && plan.lifetimes[r].first >= 0 &&
        std::find(options.up_to_date.begin(), options.up_to_date.end(), r) ==
            options.up_to_date.end())
      plan.produced.push_back(r);

  // Frame 0 is special; frames 1.. repeat after at most two more (history images alternate).
  Simulator sim(graph, plan);
  for (uint64_t f = 0; f < 4; ++f) plan.frames.push_back(sim.run_frame(f));
  while (plan.frames.size() > 2 && plan.frames.back() == plan.frames[plan.frames.size() - 2])
    plan.frames.pop_back();
  return plan;
}

std::string describe(const RenderGraph& graph, const Plan& plan) {
  std::ostringstream out;
  auto res_name = [&](uint32_t r, HistorySlot slot) {
    std::string n = "'" + graph.resource(r).name + "'";
    if (graph.resource(r).kind == ResourceKind::History)
      n += slot == HistorySlot::Previous ? " (previous)" : " (current)";
    return n;
  };
  auto barrier_line = [&](const Barrier& b) {
    std::string line = "    barrier " + res_name(b.resource, b.slot) + ": " +
                       stage_names(b.src_stage) + "/" + access_names(b.src_access) + " -> " +
                       stage_names(b.dst_stage) + "/" + access_names(b.dst_access);
    if (b.is_image)
      line += ", " + std::string(layout_name(b.old_layout)) + " -> " +
              std::string(layout_name(b.new_layout));
    if (b.aliased_from >= 0)
      line += ", takes memory of '" + graph.resource(b.aliased_from).name + "'";
    return line + "\n";
  };

  out << "render graph: " << plan.order.size() << " passes";
  if (!plan.culled.empty()) {
    out << ", culled:";
    for (uint32_t p : plan.culled) out << " '" << graph.passes()[p].name << "'";
  }
  out << "\n";
  for (size_t f = 0; f < plan.frames.size(); ++f) {
    out << "frame " << f << (f + 1 == plan.frames.size() ? "+" : "") << ":\n";
    for (const Step& step : plan.frames[f].steps) {
      if (step.kind == StepKind::ClearHistory)
        out << "  clear " << res_name(step.index, HistorySlot::Previous) << "\n";
      else
        out << "  pass '" << graph.passes()[step.index].name << "'\n";
      for (const Barrier& b : step.barriers) out << barrier_line(b);
    }
    if (!plan.frames[f].final_barriers.empty()) out << "  end of frame\n";
    for (const Barrier& b : plan.frames[f].final_barriers) out << barrier_line(b);
  }
  out << "memory:\n";
  for (size_t s = 0; s < plan.slots.size(); ++s) {
    out << "  slot " << s << " (" << mib(plan.slots[s].size) << "):";
    for (uint32_t r : plan.slots[s].resources)
      out << " '" << graph.resource(r).name << "' [" << plan.lifetimes[r].first << "-"
          << plan.lifetimes[r].last << "]";
    out << "\n";
  }
  out << "peak transient memory: " << mib(plan.transient_bytes) << " with aliasing, "
      << mib(plan.transient_bytes_unaliased) << " without\n";
  return out.str();
}

}  // namespace nimbus
