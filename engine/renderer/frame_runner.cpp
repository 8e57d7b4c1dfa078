#include "renderer/frame_runner.h"

#include <chrono>

#include "vk/context.h"

namespace nimbus {

FrameRunner::FrameRunner(const Context& context, Allocator& allocator, const Samplers& samplers,
                         PipelineCache& pipelines, PersistentStore& store)
    : context_(context),
      allocator_(allocator),
      samplers_(samplers),
      pipelines_(pipelines),
      store_(store),
      commands_(context) {}

FrameRunner::~FrameRunner() {
  reset();
}

void FrameRunner::reset() {
  if (!gpu_) return;
  vkDeviceWaitIdle(context_.device());
  timer_.reset();
  gpu_.reset();
  buffers_.reset();
}

void FrameRunner::build(RenderGraph graph, HostBuffers buffers, const RunnerOptions& options,
                        const std::function<void(GpuGraph&)>& bind) {
  reset();
  auto gpu = std::make_unique<GpuGraph>(context_, allocator_, samplers_, pipelines_,
                                        std::move(graph), &store_);
  buffers_ = std::make_unique<HostBuffers>(std::move(buffers));
  buffers_->bind(*gpu);
  if (bind) bind(*gpu);
  gpu->build({.aliasing = options.aliasing});
  // Only scenes with weather_states have the state atlas: a graph without it frees it, so going
  // back to another scene leaves device memory as it was.
  if (gpu->graph().find_resource("weather states") < 0) store_.release("weather states");
  if (options.timing) {
    std::vector<std::string> names;
    for (const PassDecl& p : gpu->graph().passes()) names.push_back(p.name);
    timer_ = std::make_unique<PassTimer>(context_, std::move(names));
    gpu->set_pass_hook([timer = timer_.get()](VkCommandBuffer cmd, uint32_t pass, bool begin) {
      begin ? timer->begin_pass() : timer->end_pass(cmd, pass);
    });
  }
  gpu_ = std::move(gpu);
  frame_ = 0;
}

double FrameRunner::run_frame(VkSemaphore wait, VkSemaphore signal) {
  VkCommandBuffer cmd = commands_.begin("frame " + std::to_string(frame_));
  if (timer_) timer_->begin_frame(cmd, frame_);
  gpu_->record(cmd, frame_);
  if (timer_) timer_->end_frame(cmd);
  if (timer_) timer_->submitted();
  const auto submitted = std::chrono::steady_clock::now();
  commands_.submit_and_wait(wait, signal);
  ++frame_;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted)
      .count();
}

std::vector<FrameTiming> FrameRunner::collect_timings() {
  return timer_ ? timer_->collect() : std::vector<FrameTiming>{};
}

std::string FrameRunner::plan_text() const {
  return describe(gpu_->graph(), gpu_->plan());
}

}  // namespace nimbus
