// `nimbus demo --input FILE`: scripted input for tests. One event a line, applied at the start
// of frame FRAME (0-based) through the same InputDevice calls as GLFW's callbacks:
//   FRAME key NAME down|up|tap      (NAME as key_code() reads it; tap: down, up next frame)
//   FRAME move X Y                  (cursor, window pixels)
//   FRAME button left|right|middle down|up
//   FRAME scroll DY
//   FRAME drop PATH                 (a file dropped onto the window)
// and demo commands no device has:
//   FRAME preset NAME               (what choosing NAME in the preset combo does)
//   FRAME print panel               (prints "panel: X Y W H" once the panel is drawn)
//   FRAME print painter             (prints the painter's window and map rectangles)
//   FRAME save-weather PATH         (the painter's Save map, to PATH)
//   FRAME save-scene PATH           (the panel's Save as, to PATH)
//   FRAME brush CHANNEL RADIUS STRENGTH SOFTNESS VALUE   (the painter's brush sliders)
// Blank lines and lines starting with # are skipped. A bad line is an error naming it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace nimbus {

class InputDevice;

class InputScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScriptEvent {
  enum Kind { Key, Move, Button, Scroll, Drop, Command };
  uint64_t frame = 0;
  Kind kind = Key;
  int code = 0;         // Key: GLFW key; Button: GLFW button
  int action = 0;       // Key, Button: 1 down, 0 up
  double x = 0, y = 0;  // Move; Scroll: y
  std::string text;     // Drop: the path; Command: "preset NAME", "print panel"
};

class InputScript {
 public:
  InputScript() = default;
  // Parses `text`; `origin` names it in errors ("FILE:LINE: ...").
  static InputScript parse(const std::string& text, const std::string& origin);
  static InputScript load(const std::filesystem::path& path);

  // Feeds frame `frame`'s device events to `device`; returns its commands, in order.
  std::vector<std::string> apply(uint64_t frame, InputDevice& device) const;
  const std::vector<ScriptEvent>& events() const { return events_; }
  bool empty() const { return events_.empty(); }

 private:
  std::vector<ScriptEvent> events_;  // sorted by frame, file order within a frame
};

}  // namespace nimbus
