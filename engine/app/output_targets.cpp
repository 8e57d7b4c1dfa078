#include "app/output_targets.h"

#include <limits.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>
#include <system_error>

namespace nimbus {
namespace fs = std::filesystem;

bool is_sequence_pattern(const std::string& out) {
  const auto pos = out.find('%');
  if (pos == std::string::npos) return false;
  size_t i = pos + 1;
  const size_t digits_from = i;
  while (i < out.size() && std::isdigit(static_cast<unsigned char>(out[i]))) ++i;
  // At most two digits of width (with the optional 0 flag among them, %099d at most): wider names
  // only pad, and a bounded width keeps every name within NAME_MAX.
  const bool width_ok = i - digits_from <= 3 && !(i - digits_from == 3 && out[digits_from] != '0');
  if (i >= out.size() || out[i] != 'd' || !width_ok || out.find('%', i) != std::string::npos)
    throw IoError("output '" + out + "' may hold one %d (e.g. frame_%04d.png), nothing else");
  return true;
}

std::string frame_path(const std::string& pattern, uint32_t frame) {
  // Long enough for any pattern is_sequence_pattern accepts: the name, plus 99 of padding.
  std::string out(pattern.size() + 128, '\0');
  const int n = std::snprintf(out.data(), out.size(), pattern.c_str(), frame);
  out.resize(n > 0 ? size_t(n) : 0);
  return out;
}

OutputTargets check_output_targets(const std::string& out, uint32_t frames) {
  OutputTargets targets;
  targets.sequence = is_sequence_pattern(out);
  if (!targets.sequence) {
    targets.format = check_output_path(out);
    targets.paths = {out};
    return targets;
  }
  std::set<std::string> folders_checked, names;
  for (uint32_t f = 0; f < frames; ++f) {
    const std::string path = frame_path(out, f);
    const std::string frame = "frame " + std::to_string(f) + " of the sequence: ";
    try {
      fs::path folder = fs::path(path).parent_path();
      if (folders_checked.insert(folder.string()).second) {
        // The whole check (extension, folder, writable) once per folder; the extension is the
        // same for every frame (a %d inside it leaves no known one, which frame 0 refuses).
        ImageFileFormat format = check_output_path(path);
        if (f == 0) targets.format = format;
      } else {
        std::error_code ec;
        if (fs::is_directory(path, ec)) throw IoError("output '" + path + "' is a folder");
      }
      if (fs::path(path).filename().string().size() > NAME_MAX || path.size() >= PATH_MAX)
        throw IoError("output '" + path + "' is a longer name than the file system allows");
      if (!names.insert(path).second)
        throw IoError("output '" + path + "' is the name of an earlier frame too");
    } catch (const IoError& e) {
      throw IoError(frame + e.what());
    }
    targets.paths.push_back(path);
  }
  return targets;
}

}  // namespace nimbus
