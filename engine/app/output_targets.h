// The files `nimbus render --out` will write, all checked before the device is created: one
// file, or with a %d pattern (frame_%04d.png) one file per frame, every frame's folder and name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/image_writer.h"

namespace nimbus {

struct OutputTargets {
  bool sequence = false;
  ImageFileFormat format = ImageFileFormat::Png;
  std::vector<std::string> paths;  // one per frame for a sequence, else the one file
};

// Whether `out` is a sequence pattern: exactly one conversion %d, %Nd or %0Nd (N at most 2
// digits), nothing else with a '%'. Throws IoError for any other '%'.
bool is_sequence_pattern(const std::string& out);

// The file of `frame` in a pattern that is_sequence_pattern accepted.
std::string frame_path(const std::string& pattern, uint32_t frame);

// Checks every target `out` names for `frames` frames: extension, folder exists, is a folder and
// a file can be created in it (each distinct folder once), the name is not a folder and not too
// long, and no two frames share a name. Throws IoError naming the first problem (and the frame).
OutputTargets check_output_targets(const std::string& out, uint32_t frames);

}  // namespace nimbus
