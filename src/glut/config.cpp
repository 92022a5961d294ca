#include <GL/freeglut.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "glut/config_p.hpp"

namespace rastrum::glut {
namespace {

constexpr int kMaxFrames = 10'000'000;
constexpr int kMaxCoordinate = 1 << 20;

// 'text', built by appending (GCC 12 misreads a literal followed by operator+ as an
// overlapping copy).
std::string quoted(std::string_view text) {
  std::string out = "'";
  out += text;
  out += "'";
  return out;
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool parse_int(std::string_view text, int& value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
      ++i;
    std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
      ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// A key as the keyboard callback receives it: one character, a name, or 0xNN.
bool parse_key(std::string_view word, int& key) {
  if (word.size() == 1) {
    key = static_cast<unsigned char>(word[0]);
    return true;
  }
  const std::string name = lower(word);
  static constexpr struct {
    const char* name;
    int key;
  } kNames[] = {{"space", ' '},     {"tab", '\t'}, {"enter", '\r'},  {"return", '\r'},
                {"escape", 27},     {"esc", 27},   {"backspace", 8}, {"delete", 127},
                {"semicolon", ';'}, {"hash", '#'}};
  for (const auto& entry : kNames) {
    if (name == entry.name) {
      key = entry.key;
      return true;
    }
  }
  if (name.size() > 2 && name.starts_with("0x")) {
    const char* first = name.data() + 2;
    const char* last = name.data() + name.size();
    auto [ptr, ec] = std::from_chars(first, last, key, 16);
    return ec == std::errc() && ptr == last && key >= 0 && key <= 255;
  }
  return false;
}

bool parse_special(std::string_view word, int& key) {
  const std::string name = lower(word);
  if (name.size() >= 2 && name[0] == 'f') {
    int n = 0;
    if (parse_int(std::string_view(name).substr(1), n) && n >= 1 && n <= 12) {
      key = GLUT_KEY_F1 + n - 1;
      return true;
    }
  }
  static constexpr struct {
    const char* name;
    int key;
  } kNames[] = {{"left", GLUT_KEY_LEFT},       {"up", GLUT_KEY_UP},
                {"right", GLUT_KEY_RIGHT},     {"down", GLUT_KEY_DOWN},
                {"page_up", GLUT_KEY_PAGE_UP}, {"page_down", GLUT_KEY_PAGE_DOWN},
                {"home", GLUT_KEY_HOME},       {"end", GLUT_KEY_END},
                {"insert", GLUT_KEY_INSERT},   {"num_lock", GLUT_KEY_NUM_LOCK},
                {"begin", GLUT_KEY_BEGIN},     {"delete", GLUT_KEY_DELETE},
                {"shift_l", GLUT_KEY_SHIFT_L}, {"shift_r", GLUT_KEY_SHIFT_R},
                {"ctrl_l", GLUT_KEY_CTRL_L},   {"ctrl_r", GLUT_KEY_CTRL_R},
                {"alt_l", GLUT_KEY_ALT_L},     {"alt_r", GLUT_KEY_ALT_R}};
  for (const auto& entry : kNames) {
    if (name == entry.name) {
      key = entry.key;
      return true;
    }
  }
  return false;
}

bool parse_button(std::string_view word, int& button) {
  const std::string name = lower(word);
  if (name == "left")
    button = GLUT_LEFT_BUTTON;
  else if (name == "middle")
    button = GLUT_MIDDLE_BUTTON;
  else if (name == "right")
    button = GLUT_RIGHT_BUTTON;
  else
    return parse_int(word, button) && button >= 0 && button < 32;
  return true;
}

bool parse_coordinate(std::string_view word, int& value) {
  return parse_int(word, value) && value >= -kMaxCoordinate && value <= kMaxCoordinate;
}

// Trailing modifier words: shift, ctrl, alt.
bool parse_modifiers(const std::vector<std::string_view>& words, std::size_t from, int& modifiers,
                     std::string& why) {
  modifiers = 0;
  for (std::size_t i = from; i < words.size(); ++i) {
    const std::string name = lower(words[i]);
    if (name == "shift")
      modifiers |= GLUT_ACTIVE_SHIFT;
    else if (name == "ctrl")
      modifiers |= GLUT_ACTIVE_CTRL;
    else if (name == "alt")
      modifiers |= GLUT_ACTIVE_ALT;
    else {
      why = quoted(words[i]) + " is not a modifier (shift, ctrl, alt)";
      return false;
    }
  }
  return true;
}

// One event; `why` says what is wrong when it returns false.
bool parse_event(const std::vector<std::string_view>& words, ScriptEvent& event, std::string& why) {
  if (words.size() < 3 || lower(words[0]) != "frame") {
    why = "an event is 'frame N [window W] KIND ...'";
    return false;
  }
  if (!parse_int(words[1], event.frame) || event.frame < 0 || event.frame >= kMaxFrames) {
    why = quoted(words[1]) + " is not a frame number (0 to 9999999)";
    return false;
  }
  std::size_t at = 2;
  if (lower(words[at]) == "window") {
    if (words.size() < 5 || !parse_int(words[3], event.window) || event.window < 1) {
      why = "'window' needs a window number of 1 or more";
      return false;
    }
    at = 4;
  }
  const std::string kind = lower(words[at]);
  const std::size_t args = words.size() - at - 1;
  auto arg = [&](std::size_t k) { return words[at + 1 + k]; };
  if (kind == "key" || kind == "keyup") {
    event.kind = kind == "key" ? EventKind::key : EventKind::key_up;
    if (args < 1 || !parse_key(arg(0), event.code)) {
      why = kind +
            " needs a character, a key name (space, tab, enter, escape, backspace, "
            "delete, semicolon, hash) or 0xNN";
      return false;
    }
    return parse_modifiers(words, at + 2, event.modifiers, why);
  }
  if (kind == "special" || kind == "specialup") {
    event.kind = kind == "special" ? EventKind::special : EventKind::special_up;
    if (args < 1 || !parse_special(arg(0), event.code)) {
      why = kind +
            " needs a key: F1..F12, LEFT, UP, RIGHT, DOWN, PAGE_UP, PAGE_DOWN, HOME, "
            "END, INSERT, NUM_LOCK, BEGIN, DELETE, SHIFT_L/R, CTRL_L/R, ALT_L/R";
      return false;
    }
    return parse_modifiers(words, at + 2, event.modifiers, why);
  }
  if (kind == "mouse") {
    event.kind = EventKind::mouse;
    const std::string state = args >= 2 ? lower(arg(1)) : "";
    if (args < 4 || !parse_button(arg(0), event.code) || (state != "down" && state != "up") ||
        !parse_coordinate(arg(2), event.x) || !parse_coordinate(arg(3), event.y)) {
      why = "mouse needs 'left|middle|right|N down|up X Y'";
      return false;
    }
    event.state = state == "down" ? GLUT_DOWN : GLUT_UP;
    event.has_position = true;
    return parse_modifiers(words, at + 5, event.modifiers, why);
  }
  if (kind == "wheel") {
    event.kind = EventKind::wheel;
    const std::string direction = args >= 1 ? lower(arg(0)) : "";
    if (args < 3 || (direction != "up" && direction != "down") ||
        !parse_coordinate(arg(1), event.x) || !parse_coordinate(arg(2), event.y)) {
      why = "wheel needs 'up|down X Y'";
      return false;
    }
    event.code = direction == "up" ? 1 : -1;
    event.has_position = true;
    return parse_modifiers(words, at + 4, event.modifiers, why);
  }
  if (kind == "motion" || kind == "passive") {
    event.kind = kind == "motion" ? EventKind::motion : EventKind::passive_motion;
    if (args != 2 || !parse_coordinate(arg(0), event.x) || !parse_coordinate(arg(1), event.y)) {
      why = kind + " needs 'X Y'";
      return false;
    }
    event.has_position = true;
    return true;
  }
  if (kind == "reshape") {
    event.kind = EventKind::reshape;
    if (args != 2 || !parse_int(arg(0), event.x) || !parse_int(arg(1), event.y) || event.x < 1 ||
        event.y < 1 || event.x > 16384 || event.y > 16384) {
      why = "reshape needs 'W H', each 1 to 16384";
      return false;
    }
    return true;
  }
  if (kind == "entry") {
    event.kind = EventKind::entry;
    const std::string state = args == 1 ? lower(arg(0)) : "";
    if (state != "enter" && state != "leave") {
      why = "entry needs 'enter' or 'leave'";
      return false;
    }
    event.code = state == "enter" ? GLUT_ENTERED : GLUT_LEFT;
    return true;
  }
  why = quoted(words[at]) +
        " is not an event (key, keyup, special, specialup, mouse, wheel, motion, passive, "
        "reshape, entry)";
  return false;
}

Result<int> parse_bounded(const char* name, const char* text, int low, int high) {
  int value = 0;
  if (!parse_int(text, value) || value < low || value > high) {
    return make_error(std::string(name) + "='" + text + "': expected a whole number from " +
                      std::to_string(low) + " to " + std::to_string(high));
  }
  return value;
}

Result<FrameSelection> parse_selection(const char* text, int frame_count) {
  FrameSelection selection;
  const std::string value = lower(text);
  if (value == "all") return selection;
  if (value == "last") {
    selection.kind = FrameSelection::Kind::last;
    return selection;
  }
  if (value == "none") {
    selection.kind = FrameSelection::Kind::none;
    return selection;
  }
  selection.kind = FrameSelection::Kind::list;
  std::string_view rest(value);
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    int frame = 0;
    if (!parse_int(item, frame) || frame < 0) {
      return make_error(std::string("RASTRUM_GLUT_WRITE='") + text +
                        "': expected all, last, none or frame numbers like 0,10,20");
    }
    if (frame >= frame_count) {
      return make_error(std::string("RASTRUM_GLUT_WRITE='") + text + "': frame " +
                        std::to_string(frame) + " is not below RASTRUM_GLUT_FRAMES (" +
                        std::to_string(frame_count) + ")");
    }
    selection.frames.push_back(frame);
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  std::sort(selection.frames.begin(), selection.frames.end());
  return selection;
}

}  // namespace

std::string OutputPattern::file_name(int frame, int window) const {
  std::string number = std::to_string(frame);
  if (int(number.size()) < width)
    number.insert(0, std::size_t(width) - number.size(), zero_pad ? '0' : ' ');
  std::string name = prefix + number + suffix;
  if (window > 1) {
    const std::size_t slash = name.rfind('/');
    const std::size_t dot = name.rfind('.');
    const std::size_t at = (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                               ? name.size()
                               : dot;
    name.insert(at, "-w" + std::to_string(window));
  }
  return name;
}

bool FrameSelection::selected(int frame, int frame_count) const {
  switch (kind) {
    case Kind::all:
      return true;
    case Kind::last:
      return frame == frame_count - 1;
    case Kind::none:
      return false;
    case Kind::list:
      return std::binary_search(frames.begin(), frames.end(), frame);
  }
  return false;
}

Result<OutputPattern> parse_output_pattern(std::string_view text) {
  OutputPattern pattern;
  bool seen = false;
  std::string* part = &pattern.prefix;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      *part += text[i];
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '%') {
      *part += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    if (j < text.size() && text[j] == '0') {
      pattern.zero_pad = true;
      ++j;
    }
    int width = 0;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) {
      width = width * 10 + (text[j] - '0');
      if (width > 32) break;
      ++j;
    }
    if (j >= text.size() || text[j] != 'd' || width > 32 || seen) {
      return make_error(std::string("RASTRUM_GLUT_OUTPUT='") + std::string(text) +
                        "': expected one %d conversion (flags: 0 and a width up to 32; %% "
                        "for a percent sign)");
    }
    pattern.width = width;
    seen = true;
    part = &pattern.suffix;
    i = j;
  }
  if (!seen) {
    return make_error(std::string("RASTRUM_GLUT_OUTPUT='") + std::string(text) +
                      "': the pattern needs a %d for the frame number");
  }
  return pattern;
}

Result<std::vector<ScriptEvent>> parse_event_script(std::string_view text,
                                                    std::string_view origin) {
  std::vector<ScriptEvent> events;
  std::size_t start = 0;
  int line_number = 0;
  while (start <= text.size()) {
    std::size_t end = text.find_first_of(";\n", start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    const auto words = split_words(line);
    if (!words.empty()) {
      ScriptEvent event;
      std::string why;
      if (!parse_event(words, event, why)) {
        return make_error(std::string(origin) + ": event " + std::to_string(line_number) + " ('" +
                          std::string(line) + "'): " + why);
      }
      events.push_back(event);
    }
    start = end + 1;
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
  return events;
}

Result<Config> config_from_environment() {
  Config config;
  if (const char* text = std::getenv("RASTRUM_GLUT_FRAMES")) {
    auto frames = parse_bounded("RASTRUM_GLUT_FRAMES", text, 1, kMaxFrames);
    if (!frames) return frames.error();
    config.frames = *frames;
  }
  if (const char* text = std::getenv("RASTRUM_GLUT_WRITE")) {
    auto selection = parse_selection(text, config.frames);
    if (!selection) return selection.error();
    config.write = std::move(*selection);
  }
  auto pattern = parse_output_pattern(
      std::getenv("RASTRUM_GLUT_OUTPUT") ? std::getenv("RASTRUM_GLUT_OUTPUT") : "frame-%04d.png");
  if (!pattern) return pattern.error();
  config.output = std::move(*pattern);
  if (const char* text = std::getenv("RASTRUM_GLUT_STEP_MS")) {
    char* end = nullptr;
    const double step = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(step) || step < 0 || step > 1e6) {
      return make_error(std::string("RASTRUM_GLUT_STEP_MS='") + text +
                        "': expected milliseconds from 0 to 1000000");
    }
    config.step_ms = step;
  }
  if (const char* text = std::getenv("RASTRUM_GLUT_THREADS")) {
    auto threads = parse_bounded("RASTRUM_GLUT_THREADS", text, 0, 1024);
    if (!threads) return threads.error();
    config.threads = *threads;
  }
  const char* inline_script = std::getenv("RASTRUM_GLUT_EVENTS");
  const char* script_file = std::getenv("RASTRUM_GLUT_EVENTS_FILE");
  if (inline_script && script_file) {
    return make_error("RASTRUM_GLUT_EVENTS and RASTRUM_GLUT_EVENTS_FILE are both set; set one");
  }
  std::string script;
  std::string origin;
  if (inline_script) {
    script = inline_script;
    origin = "RASTRUM_GLUT_EVENTS";
  } else if (script_file) {
    std::ifstream in(script_file, std::ios::binary);
    if (!in) {
      return make_error(std::string("RASTRUM_GLUT_EVENTS_FILE='") + script_file +
                        "': cannot be read");
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    script = bytes.str();
    origin = std::string("RASTRUM_GLUT_EVENTS_FILE '") + script_file + "'";
  }
  auto events = parse_event_script(script, origin);
  if (!events) return events.error();
  config.events = std::move(*events);
  return config;
}

}  // namespace rastrum::glut
