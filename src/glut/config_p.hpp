// What a run does, read from the RASTRUM_GLUT_* environment variables: how many frames,
// which ones are written and where, the clock step and the script of input events.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rastrum/core/result.hpp"

namespace rastrum::glut {

enum class EventKind {
  key,
  key_up,
  special,
  special_up,
  mouse,
  motion,
  passive_motion,
  wheel,
  reshape,
  entry
};

struct ScriptEvent {
  int frame = 0;
  int window = 0;  // 0: the first window alive
  EventKind kind = EventKind::key;
  int code = 0;      // key, special key, button, wheel direction or entry state
  int state = 0;     // GLUT_DOWN / GLUT_UP for mouse buttons
  int x = 0, y = 0;  // pointer position, or the new size of a reshape
  bool has_position = false;
  int modifiers = 0;
};

// "frame-%04d.png": the text around one printf-style integer conversion.
struct OutputPattern {
  std::string prefix, suffix;
  int width = 0;
  bool zero_pad = false;
  // The file name of `frame` for window `window` (windows after the first get "-wN" before
  // the extension).
  std::string file_name(int frame, int window) const;
};

struct FrameSelection {
  enum class Kind { all, last, none, list } kind = Kind::all;
  std::vector<int> frames;  // sorted, for Kind::list
  bool selected(int frame, int frame_count) const;
};

struct Config {
  int frames = 1;
  FrameSelection write;
  OutputPattern output;
  double step_ms = 1000.0 / 60.0;
  int threads = 1;
  std::vector<ScriptEvent> events;  // sorted by frame, script order kept within a frame
};

// Parses one script: events separated by new lines or ';', '#' starts a comment. `origin`
// names the script in errors.
Result<std::vector<ScriptEvent>> parse_event_script(std::string_view text, std::string_view origin);
Result<OutputPattern> parse_output_pattern(std::string_view text);
// Reads every RASTRUM_GLUT_* variable; errors name the variable and what was wrong.
Result<Config> config_from_environment();

}  // namespace rastrum::glut
