// GLUT's windows, callbacks, state queries and the bounded main loop on a fixed clock.
//
// GLUT's programming interface is global by nature (a current window, one idle callback);
// everything lives in one State object so that glutExit can return to the start.
#include <GL/freeglut.h>
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "glut/backend_p.hpp"
#include "glut/config_p.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/io/png.hpp"

namespace rastrum::glut {
namespace {

constexpr int kDefaultWindowSide = 300;
// The screen that glutGet reports: 1920 x 1080 at 96 dots per inch.
constexpr int kScreenWidth = 1920, kScreenHeight = 1080;
constexpr int kScreenWidthMm = 508, kScreenHeightMm = 286;
constexpr int kGlutVersion = 30000;  // freeglut's encoding of the 3.0 interface
constexpr int kNoModifiers = -1;     // glutGetModifiers outside an input callback
// Clock comparisons forgive rounding: frame * (1000 / 60) need not be a whole 1000.
constexpr double kClockSlackMs = 1e-6;

struct Callbacks {
  void (*display)() = nullptr;
  void (*reshape)(int, int) = nullptr;
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboard_up)(unsigned char, int, int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*special_up)(int, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passive_motion)(int, int) = nullptr;
  void (*wheel)(int, int, int, int) = nullptr;
  void (*entry)(int) = nullptr;
  void (*visibility)(int) = nullptr;
  void (*window_status)(int) = nullptr;
  void (*close)() = nullptr;
  void (*position)(int, int) = nullptr;
};

struct Window {
  int id = 0;
  int parent = 0;
  bool alive = true;
  std::unique_ptr<Surface> surface;
  int x = 0, y = 0;
  unsigned display_mode = 0;
  std::string title;
  Callbacks callbacks;
  bool redisplay = true;  // a new window is drawn once
  bool shown = false;     // reshape and visibility were delivered
  bool visible = true;
  bool full_screen = false;
  int pending_width = 0, pending_height = 0;
  int pending_x = 0, pending_y = 0;
  bool reshape_pending = false, position_pending = false;
  bool swapped_during_display = false;
  int cursor = GLUT_CURSOR_INHERIT;
  int attached_menus[3] = {0, 0, 0};
  void* data = nullptr;
  // What the window shows: the colour buffer at the last swap (or, without one, after the
  // last display callback), rows bottom to top.
  std::vector<std::uint8_t> front;
  int front_width = 0, front_height = 0;
};

struct MenuItem {
  std::string label;
  int value = 0;
  bool submenu = false;
};

struct Menu {
  int id = 0;
  bool alive = true;
  void (*callback)(int) = nullptr;
  void (*destroy_callback)() = nullptr;
  std::vector<MenuItem> items;
  void* data = nullptr;
};

struct Timer {
  double due_ms = 0;
  std::uint64_t order = 0;
  void (*callback)(int) = nullptr;
  int value = 0;
};

struct State {
  bool initialized = false;
  Config config;
  int init_x = -1, init_y = -1;
  int init_width = kDefaultWindowSide, init_height = kDefaultWindowSide;
  unsigned init_mode = GLUT_RGBA | GLUT_SINGLE;
  int context_major = 1, context_minor = 0, context_flags = 0, context_profile = 0;
  std::vector<std::unique_ptr<Window>> windows;  // window id - 1
  int current_window = 0;
  std::vector<Menu> menus;  // menu id - 1
  int current_menu = 0;
  void (*idle)() = nullptr;
  void (*menu_state)(int) = nullptr;
  void (*menu_status)(int, int, int) = nullptr;
  std::vector<Timer> timers;
  std::uint64_t timer_order = 0;
  int frame = 0;        // the frame the loop runs next
  double clock_ms = 0;  // GLUT_ELAPSED_TIME, advanced by the configured step per frame
  std::size_t next_event = 0;
  bool leave_requested = false;
  bool finished = false;
  int action_on_close = GLUT_ACTION_EXIT;
  int rendering_context = GLUT_CREATE_NEW_CONTEXT;
  int direct_rendering = GLUT_TRY_DIRECT_CONTEXT;
  int visualize_normals = 0, join_dots = 0, skip_stale_motion = 0;
  int modifiers = kNoModifiers;
  int pointer_x = 0, pointer_y = 0;
  unsigned buttons_down = 0;
  int ignore_key_repeat = 0;
  int key_repeat = GLUT_KEY_REPEAT_DEFAULT;
  std::string game_mode_string;
  int game_mode_window = 0;
};

// Never destroyed: a program may call exit() from any callback, and the contexts must not
// be torn down by static destructors after the GL libraries' own.
State& state() {
  static State* instance = new State;
  return *instance;
}

[[noreturn]] void fail(int status, const std::string& message) {
  std::fprintf(stderr, "rastrum GLUT: %s\n", message.c_str());
  std::fflush(stderr);
  std::exit(status);
}

void ensure_initialized() {
  State& s = state();
  if (s.initialized) return;
  auto config = config_from_environment();
  if (!config) fail(2, config.error().message);
  s.config = std::move(*config);
  s.initialized = true;
}

Window* window_by_id(int id) {
  State& s = state();
  if (id < 1 || id > int(s.windows.size())) return nullptr;
  Window* window = s.windows[std::size_t(id) - 1].get();
  return window && window->alive ? window : nullptr;
}

Window* current_window() {
  return window_by_id(state().current_window);
}

void make_current(Window& window) {
  if (!window.surface->make_current()) {
    fail(1, "the context of window " + std::to_string(window.id) + " cannot be made current");
  }
  state().current_window = window.id;
}

Menu* menu_by_id(int id) {
  State& s = state();
  if (id < 1 || id > int(s.menus.size())) return nullptr;
  Menu& menu = s.menus[std::size_t(id) - 1];
  return menu.alive ? &menu : nullptr;
}

Menu* current_menu() {
  return menu_by_id(state().current_menu);
}

void capture_front(Window& window) {
  if (!window.surface->read_color(window.front)) {
    fail(1, "the colour buffer of window " + std::to_string(window.id) + " cannot be read");
  }
  window.front_width = window.surface->width();
  window.front_height = window.surface->height();
}

int create_window(const char* title, int parent, int x, int y, int width, int height) {
  ensure_initialized();
  State& s = state();
  auto window = std::make_unique<Window>();
  window->surface = create_surface(width, height);
  if (!window->surface) {
    fail(1, "cannot create a " + std::to_string(width) + " x " + std::to_string(height) +
                " window (each side must be 1 to 16384)");
  }
  window->id = int(s.windows.size()) + 1;
  window->parent = parent;
  window->x = std::max(x, 0);
  window->y = std::max(y, 0);
  window->display_mode = s.init_mode;
  window->title = title ? title : "";
  s.windows.push_back(std::move(window));
  Window& created = *s.windows.back();
  make_current(created);
  return created.id;
}

// Closes `target` and its subwindows, children before parents. A child is created after
// its parent, so one pass in id order finds every descendant.
void destroy_window(Window& target) {
  if (!target.alive) return;
  State& s = state();
  std::vector<bool> doomed(s.windows.size(), false);
  doomed[std::size_t(target.id) - 1] = true;
  for (std::size_t i = 0; i < s.windows.size(); ++i) {
    const Window* window = s.windows[i].get();
    if (window && window->alive && window->parent > 0 && doomed[std::size_t(window->parent) - 1])
      doomed[i] = true;
  }
  for (std::size_t i = s.windows.size(); i-- > 0;) {
    Window* window = s.windows[i].get();
    if (!doomed[i] || !window || !window->alive) continue;
    if (window->callbacks.close) {
      make_current(*window);
      window->callbacks.close();
    }
    window->alive = false;
    if (s.current_window == window->id) {
      s.current_window = 0;
      release_current();
    }
  }
}

// Contexts of destroyed windows are released between callbacks, never inside one.
void collect_destroyed_windows() {
  for (auto& window : state().windows) {
    if (window && !window->alive && window->surface) window->surface.reset();
  }
}

bool any_window_alive() {
  for (auto& window : state().windows) {
    if (window && window->alive) return true;
  }
  return false;
}

void deliver_reshape(Window& window, int width, int height) {
  make_current(window);
  if (window.callbacks.reshape) {
    window.callbacks.reshape(width, height);
  } else {
    glViewport(0, 0, width, height);
  }
  window.redisplay = true;
}

// First showing, size and position changes: what a window system reports before drawing.
void process_window_work() {
  State& s = state();
  for (std::size_t i = 0; i < s.windows.size(); ++i) {
    Window* window = s.windows[i].get();
    if (!window || !window->alive) continue;
    if (window->position_pending) {
      window->position_pending = false;
      window->x = window->pending_x;
      window->y = window->pending_y;
      if (window->callbacks.position) {
        make_current(*window);
        window->callbacks.position(window->x, window->y);
      }
    }
    if (!window->alive) continue;
    if (window->reshape_pending) {
      window->reshape_pending = false;
      if (window->pending_width != window->surface->width() ||
          window->pending_height != window->surface->height() || !window->shown) {
        if (!window->surface->resize(window->pending_width, window->pending_height)) {
          fail(1, "window " + std::to_string(window->id) + " cannot be resized to " +
                      std::to_string(window->pending_width) + " x " +
                      std::to_string(window->pending_height));
        }
        if (window->shown) {
          deliver_reshape(*window, window->pending_width, window->pending_height);
        }
      }
    }
    if (!window->alive) continue;
    if (!window->shown) {
      window->shown = true;
      make_current(*window);
      if (window->callbacks.window_status) window->callbacks.window_status(GLUT_FULLY_RETAINED);
      if (window->alive && window->callbacks.visibility) window->callbacks.visibility(GLUT_VISIBLE);
      if (window->alive) {
        deliver_reshape(*window, window->surface->width(), window->surface->height());
      }
    }
  }
}

Window* first_window_alive() {
  for (auto& window : state().windows) {
    if (window && window->alive) return window.get();
  }
  return nullptr;
}

// Runs an input callback with the modifiers of its event visible to glutGetModifiers.
template <class Callback, class... Args>
void call_input(Callback callback, int modifiers, Args... args) {
  if (!callback) return;
  State& s = state();
  s.modifiers = modifiers;
  callback(args...);
  s.modifiers = kNoModifiers;
}

void deliver_event(const ScriptEvent& event) {
  State& s = state();
  Window* window = event.window ? window_by_id(event.window) : first_window_alive();
  if (!window) return;
  make_current(*window);
  if (event.has_position) {
    s.pointer_x = event.x;
    s.pointer_y = event.y;
  }
  const Callbacks& cb = window->callbacks;
  const int x = s.pointer_x, y = s.pointer_y;
  switch (event.kind) {
    case EventKind::key:
      call_input(cb.keyboard, event.modifiers, static_cast<unsigned char>(event.code), x, y);
      break;
    case EventKind::key_up:
      call_input(cb.keyboard_up, event.modifiers, static_cast<unsigned char>(event.code), x, y);
      break;
    case EventKind::special:
      call_input(cb.special, event.modifiers, event.code, x, y);
      break;
    case EventKind::special_up:
      call_input(cb.special_up, event.modifiers, event.code, x, y);
      break;
    case EventKind::mouse:
      if (event.state == GLUT_DOWN) {
        s.buttons_down |= 1u << event.code;
      } else {
        s.buttons_down &= ~(1u << event.code);
      }
      call_input(cb.mouse, event.modifiers, event.code, event.state, x, y);
      break;
    case EventKind::wheel:
      if (cb.wheel) {
        call_input(cb.wheel, event.modifiers, 0, event.code, x, y);
      } else if (cb.mouse) {
        // Without a wheel callback the wheel is buttons 3 (up) and 4 (down), as in X.
        const int button = event.code > 0 ? 3 : 4;
        call_input(cb.mouse, event.modifiers, button, int(GLUT_DOWN), x, y);
        if (window->alive) call_input(cb.mouse, event.modifiers, button, int(GLUT_UP), x, y);
      }
      break;
    case EventKind::motion:
      if (s.buttons_down != 0) {
        if (cb.motion) cb.motion(x, y);
      } else if (cb.passive_motion) {
        cb.passive_motion(x, y);
      }
      break;
    case EventKind::passive_motion:
      if (cb.passive_motion) cb.passive_motion(x, y);
      break;
    case EventKind::reshape:
      window->pending_width = event.x;
      window->pending_height = event.y;
      window->reshape_pending = true;
      break;
    case EventKind::entry:
      if (cb.entry) cb.entry(event.code);
      break;
  }
}

void deliver_script_events(int frame) {
  State& s = state();
  const auto& events = s.config.events;
  while (s.next_event < events.size() && events[s.next_event].frame <= frame) {
    deliver_event(events[s.next_event]);
    ++s.next_event;
  }
}

// Timers due by now, in order of due time then of registration; timers registered by
// these callbacks wait for the next frame even when already due.
void fire_timers() {
  State& s = state();
  std::vector<Timer> due;
  std::vector<Timer> later;
  for (const Timer& timer : s.timers) {
    (timer.due_ms <= s.clock_ms + kClockSlackMs ? due : later).push_back(timer);
  }
  s.timers = std::move(later);
  std::sort(due.begin(), due.end(), [](const Timer& a, const Timer& b) {
    return a.due_ms != b.due_ms ? a.due_ms < b.due_ms : a.order < b.order;
  });
  for (const Timer& timer : due)
    timer.callback(timer.value);
}

void redisplay_windows() {
  State& s = state();
  for (std::size_t i = 0; i < s.windows.size(); ++i) {
    Window* window = s.windows[i].get();
    if (!window || !window->alive || !window->redisplay || !window->shown) continue;
    window->redisplay = false;
    if (!window->callbacks.display) {
      fail(1, "no display callback registered for window " + std::to_string(window->id));
    }
    make_current(*window);
    window->swapped_during_display = false;
    window->callbacks.display();
    // A single-buffered program ends its frame with glFlush: show what it drew.
    if (window->alive && !window->swapped_during_display) capture_front(*window);
  }
}

void write_frame(int frame) {
  State& s = state();
  if (!s.config.write.selected(frame, s.config.frames)) return;
  for (auto& window : s.windows) {
    if (!window || !window->alive || window->front.empty()) continue;
    auto image = Image::create(window->front_width, window->front_height);
    if (!image) fail(1, image.error().message);
    std::memcpy(image->pixels().data(), window->front.data(), window->front.size());
    const std::string path = s.config.output.file_name(frame, window->id);
    if (Status written = io::write_png(*image, path); !written) {
      fail(1, "frame " + std::to_string(frame) + ": " + written.message());
    }
  }
}

// The run is over: windows close as if their user closed them.
void finish_run() {
  State& s = state();
  if (s.finished) return;
  s.finished = true;
  for (std::size_t i = 0; i < s.windows.size(); ++i) {
    Window* window = s.windows[i].get();
    if (window && window->alive) destroy_window(*window);
  }
  collect_destroyed_windows();
  if (s.action_on_close == GLUT_ACTION_EXIT) std::exit(0);
}

// One frame of the main loop; false when the run is over.
bool run_frame() {
  State& s = state();
  if (s.finished) return false;
  if (s.frame >= s.config.frames || s.leave_requested || !any_window_alive()) {
    finish_run();
    return false;
  }
  s.clock_ms = double(s.frame) * s.config.step_ms;
  process_window_work();
  deliver_script_events(s.frame);
  fire_timers();
  if (s.frame > 0 && s.idle) s.idle();
  process_window_work();
  redisplay_windows();
  write_frame(s.frame);
  collect_destroyed_windows();
  ++s.frame;
  return true;
}

// X's geometry strings: [=][W[xH]][{+-}X{+-}Y].
void parse_geometry(const char* text) {
  State& s = state();
  const char* p = text;
  if (*p == '=') ++p;
  auto read_number = [&p](int& value) {
    if (*p < '0' || *p > '9') return false;
    long v = 0;
    while (*p >= '0' && *p <= '9') {
      v = std::min(v * 10 + (*p - '0'), 1L << 20);
      ++p;
    }
    value = int(v);
    return true;
  };
  int width = 0, height = 0;
  if (read_number(width)) {
    s.init_width = std::clamp(width, 1, 16384);
    if (*p == 'x' || *p == 'X') {
      ++p;
      if (read_number(height)) s.init_height = std::clamp(height, 1, 16384);
    }
  }
  if (*p == '+' || *p == '-') {
    const bool x_negative = *p == '-';
    ++p;
    int x = 0, y = 0;
    if (read_number(x) && (*p == '+' || *p == '-')) {
      const bool y_negative = *p == '-';
      ++p;
      if (read_number(y)) {
        s.init_x = x_negative ? kScreenWidth - s.init_width - x : x;
        s.init_y = y_negative ? kScreenHeight - s.init_height - y : y;
      }
    }
  }
}

unsigned mode_from_display_string(const char* text) {
  unsigned mode = 0;
  std::string_view rest(text ? text : "");
  while (!rest.empty()) {
    const std::size_t space = rest.find_first_of(" \t");
    std::string_view word = rest.substr(0, space);
    rest = space == std::string_view::npos ? std::string_view() : rest.substr(space + 1);
    const std::size_t comparator = word.find_first_of("=!<>~");
    word = word.substr(0, comparator);
    if (word == "double")
      mode |= GLUT_DOUBLE;
    else if (word == "depth")
      mode |= GLUT_DEPTH;
    else if (word == "stencil")
      mode |= GLUT_STENCIL;
    else if (word == "alpha")
      mode |= GLUT_ALPHA;
    else if (word == "acca" || word == "acc")
      mode |= GLUT_ACCUM;
    else if (word == "samples")
      mode |= GLUT_MULTISAMPLE;
    else if (word == "index")
      mode |= GLUT_INDEX;
    else if (word == "stereo")
      mode |= GLUT_STEREO;
  }
  return mode;
}

int gl_integer(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

}  // namespace
}  // namespace rastrum::glut

using namespace rastrum::glut;

extern "C" {

void glutInit(int* argcp, char** argv) {
  State& s = state();
  if (argcp && argv) {
    int kept = 1;
    const int argc = *argcp;
    for (int i = 1; i < argc; ++i) {
      const char* arg = argv[i];
      if (!std::strcmp(arg, "-display") || !std::strcmp(arg, "-geometry")) {
        if (i + 1 >= argc) fail(2, std::string("glutInit: missing argument for ") + arg);
        if (!std::strcmp(arg, "-geometry")) parse_geometry(argv[i + 1]);
        ++i;
      } else if (!std::strcmp(arg, "-iconic") || !std::strcmp(arg, "-direct") ||
                 !std::strcmp(arg, "-indirect") || !std::strcmp(arg, "-gldebug") ||
                 !std::strcmp(arg, "-sync")) {
        // Window-system options: accepted, nothing to do offscreen.
      } else {
        argv[kept++] = argv[i];
      }
    }
    if (argc > 0) {
      for (int i = kept; i < argc; ++i)
        argv[i] = nullptr;
      *argcp = kept;
    }
  }
  s.initialized = false;
  ensure_initialized();
}

void glutInitDisplayMode(unsigned int mode) {
  state().init_mode = mode;
}
void glutInitDisplayString(const char* string) {
  state().init_mode = mode_from_display_string(string);
}
void glutInitWindowPosition(int x, int y) {
  state().init_x = x;
  state().init_y = y;
}
void glutInitWindowSize(int width, int height) {
  if (width > 0) state().init_width = width;
  if (height > 0) state().init_height = height;
}
void glutInitContextVersion(int majorVersion, int minorVersion) {
  state().context_major = majorVersion;
  state().context_minor = minorVersion;
}
void glutInitContextFlags(int flags) {
  state().context_flags = flags;
}
void glutInitContextProfile(int profile) {
  state().context_profile = profile;
}
void glutInitErrorFunc(void (*)(const char*, va_list)) {}
void glutInitWarningFunc(void (*)(const char*, va_list)) {}

void glutMainLoop(void) {
  ensure_initialized();
  if (!any_window_alive()) fail(1, "glutMainLoop: no windows were created");
  while (run_frame()) {
  }
}

void glutMainLoopEvent(void) {
  ensure_initialized();
  run_frame();
}

void glutLeaveMainLoop(void) {
  state().leave_requested = true;
}

void glutExit(void) {
  State& s = state();
  for (auto& window : s.windows) {
    if (window) window->alive = false;
  }
  collect_destroyed_windows();
  release_current();
  s = State();
}

int glutCreateWindow(const char* title) {
  State& s = state();
  return create_window(title, 0, s.init_x, s.init_y, s.init_width, s.init_height);
}

int glutCreateSubWindow(int win, int x, int y, int width, int height) {
  if (!window_by_id(win)) return 0;
  return create_window("", win, x, y, std::max(width, 1), std::max(height, 1));
}

void glutDestroyWindow(int win) {
  if (Window* window = window_by_id(win)) destroy_window(*window);
}

void glutPostRedisplay(void) {
  if (Window* window = current_window()) window->redisplay = true;
}
void glutPostWindowRedisplay(int win) {
  if (Window* window = window_by_id(win)) window->redisplay = true;
}

void glutSwapBuffers(void) {
  Window* window = current_window();
  if (!window) return;
  capture_front(*window);
  window->swapped_during_display = true;
}

int glutGetWindow(void) {
  return current_window() ? state().current_window : 0;
}
void glutSetWindow(int win) {
  if (Window* window = window_by_id(win)) make_current(*window);
}
void glutSetWindowTitle(const char* title) {
  if (Window* window = current_window()) window->title = title ? title : "";
}
void glutSetIconTitle(const char*) {}
void glutPositionWindow(int x, int y) {
  if (Window* window = current_window()) {
    window->pending_x = x;
    window->pending_y = y;
    window->position_pending = true;
    window->full_screen = false;
  }
}
void glutReshapeWindow(int width, int height) {
  Window* window = current_window();
  if (!window || width < 1 || height < 1) return;
  window->pending_width = width;
  window->pending_height = height;
  window->reshape_pending = true;
  window->full_screen = false;
}
void glutPopWindow(void) {}
void glutPushWindow(void) {}
void glutIconifyWindow(void) {
  if (Window* window = current_window()) window->visible = false;
}
void glutShowWindow(void) {
  if (Window* window = current_window()) window->visible = true;
}
void glutHideWindow(void) {
  if (Window* window = current_window()) window->visible = false;
}
void glutFullScreen(void) {
  if (Window* window = current_window()) window->full_screen = true;
}
void glutFullScreenToggle(void) {
  if (Window* window = current_window()) window->full_screen = !window->full_screen;
}
void glutLeaveFullScreen(void) {
  if (Window* window = current_window()) window->full_screen = false;
}
void glutSetCursor(int cursor) {
  if (Window* window = current_window()) window->cursor = cursor;
}
void glutWarpPointer(int x, int y) {
  state().pointer_x = x;
  state().pointer_y = y;
}
void* glutGetWindowData(void) {
  Window* window = current_window();
  return window ? window->data : nullptr;
}
void glutSetWindowData(void* data) {
  if (Window* window = current_window()) window->data = data;
}

void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay(void) {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}

int glutCreateMenu(void (*func)(int)) {
  State& s = state();
  Menu menu;
  menu.id = int(s.menus.size()) + 1;
  menu.callback = func;
  s.menus.push_back(std::move(menu));
  s.current_menu = s.menus.back().id;
  return s.current_menu;
}
void glutDestroyMenu(int menu_id) {
  Menu* menu = menu_by_id(menu_id);
  if (!menu) return;
  if (menu->destroy_callback) menu->destroy_callback();
  menu->alive = false;
  menu->items.clear();
  if (state().current_menu == menu_id) state().current_menu = 0;
}
int glutGetMenu(void) {
  return current_menu() ? state().current_menu : 0;
}
void glutSetMenu(int menu) {
  if (menu_by_id(menu)) state().current_menu = menu;
}
void glutAddMenuEntry(const char* label, int value) {
  if (Menu* menu = current_menu()) menu->items.push_back({label ? label : "", value, false});
}
void glutAddSubMenu(const char* label, int submenu) {
  if (Menu* menu = current_menu()) menu->items.push_back({label ? label : "", submenu, true});
}
void glutChangeToMenuEntry(int item, const char* label, int value) {
  Menu* menu = current_menu();
  if (menu && item >= 1 && item <= int(menu->items.size())) {
    menu->items[std::size_t(item) - 1] = {label ? label : "", value, false};
  }
}
void glutChangeToSubMenu(int item, const char* label, int submenu) {
  Menu* menu = current_menu();
  if (menu && item >= 1 && item <= int(menu->items.size())) {
    menu->items[std::size_t(item) - 1] = {label ? label : "", submenu, true};
  }
}
void glutRemoveMenuItem(int item) {
  Menu* menu = current_menu();
  if (menu && item >= 1 && item <= int(menu->items.size())) {
    menu->items.erase(menu->items.begin() + (item - 1));
  }
}
void glutAttachMenu(int button) {
  Window* window = current_window();
  if (window && button >= 0 && button < 3) window->attached_menus[button] = state().current_menu;
}
void glutDetachMenu(int button) {
  Window* window = current_window();
  if (window && button >= 0 && button < 3) window->attached_menus[button] = 0;
}
void glutSetMenuFont(int, void*) {}
void glutMenuDestroyFunc(void (*func)(void)) {
  if (Menu* menu = current_menu()) menu->destroy_callback = func;
}
void* glutGetMenuData(void) {
  Menu* menu = current_menu();
  return menu ? menu->data : nullptr;
}
void glutSetMenuData(void* data) {
  if (Menu* menu = current_menu()) menu->data = data;
}

#define RASTRUM_GLUT_WINDOW_CALLBACK(setter, field, signature)             \
  void setter signature {                                                  \
    if (Window* window = current_window()) window->callbacks.field = func; \
  }
RASTRUM_GLUT_WINDOW_CALLBACK(glutDisplayFunc, display, (void (*func)(void)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutReshapeFunc, reshape, (void (*func)(int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutKeyboardFunc, keyboard, (void (*func)(unsigned char, int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutKeyboardUpFunc, keyboard_up,
                             (void (*func)(unsigned char, int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutSpecialFunc, special, (void (*func)(int, int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutSpecialUpFunc, special_up, (void (*func)(int, int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutMouseFunc, mouse, (void (*func)(int, int, int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutMotionFunc, motion, (void (*func)(int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutPassiveMotionFunc, passive_motion, (void (*func)(int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutMouseWheelFunc, wheel, (void (*func)(int, int, int, int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutEntryFunc, entry, (void (*func)(int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutVisibilityFunc, visibility, (void (*func)(int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutWindowStatusFunc, window_status, (void (*func)(int)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutCloseFunc, close, (void (*func)(void)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutWMCloseFunc, close, (void (*func)(void)))
RASTRUM_GLUT_WINDOW_CALLBACK(glutPositionFunc, position, (void (*func)(int, int)))
#undef RASTRUM_GLUT_WINDOW_CALLBACK

void glutIdleFunc(void (*func)(void)) {
  state().idle = func;
}
void glutTimerFunc(unsigned int millis, void (*func)(int), int value) {
  if (!func) return;
  State& s = state();
  s.timers.push_back({s.clock_ms + double(millis), s.timer_order++, func, value});
}
void glutMenuStateFunc(void (*func)(int)) {
  state().menu_state = func;
}
void glutMenuStatusFunc(void (*func)(int, int, int)) {
  state().menu_status = func;
}
void glutOverlayDisplayFunc(void (*)(void)) {}
void glutSpaceballMotionFunc(void (*)(int, int, int)) {}
void glutSpaceballRotateFunc(void (*)(int, int, int)) {}
void glutSpaceballButtonFunc(void (*)(int, int)) {}
void glutButtonBoxFunc(void (*)(int, int)) {}
void glutDialsFunc(void (*)(int, int)) {}
void glutTabletMotionFunc(void (*)(int, int)) {}
void glutTabletButtonFunc(void (*)(int, int, int, int)) {}
void glutJoystickFunc(void (*)(unsigned int, int, int, int), int) {}
void glutForceJoystickFunc(void) {}

void glutSetColor(int, GLfloat, GLfloat, GLfloat) {}
GLfloat glutGetColor(int, int) {
  return -1.0f;
}
void glutCopyColormap(int) {}

int glutGet(GLenum type) {
  State& s = state();
  Window* window = current_window();
  switch (type) {
    case GLUT_INIT_WINDOW_X:
      return s.init_x;
    case GLUT_INIT_WINDOW_Y:
      return s.init_y;
    case GLUT_INIT_WINDOW_WIDTH:
      return s.init_width;
    case GLUT_INIT_WINDOW_HEIGHT:
      return s.init_height;
    case GLUT_INIT_DISPLAY_MODE:
      return int(s.init_mode);
    case GLUT_ELAPSED_TIME:
      return int(std::floor(s.clock_ms + kClockSlackMs));
    case GLUT_SCREEN_WIDTH:
      return kScreenWidth;
    case GLUT_SCREEN_HEIGHT:
      return kScreenHeight;
    case GLUT_SCREEN_WIDTH_MM:
      return kScreenWidthMm;
    case GLUT_SCREEN_HEIGHT_MM:
      return kScreenHeightMm;
    case GLUT_MENU_NUM_ITEMS:
      return current_menu() ? int(current_menu()->items.size()) : 0;
    case GLUT_DISPLAY_MODE_POSSIBLE:
      return (s.init_mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE)) ? 0 : 1;
    case GLUT_INIT_STATE:
      return s.initialized ? 1 : 0;
    case GLUT_ACTION_ON_WINDOW_CLOSE:
      return s.action_on_close;
    case GLUT_VERSION:
      return kGlutVersion;
    case GLUT_RENDERING_CONTEXT:
      return s.rendering_context;
    case GLUT_DIRECT_RENDERING:
      return s.direct_rendering;
    case GLUT_GEOMETRY_VISUALIZE_NORMALS:
      return s.visualize_normals;
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS:
      return s.join_dots;
    case GLUT_SKIP_STALE_MOTION_EVENTS:
      return s.skip_stale_motion;
    case GLUT_INIT_MAJOR_VERSION:
      return s.context_major;
    case GLUT_INIT_MINOR_VERSION:
      return s.context_minor;
    case GLUT_INIT_FLAGS:
      return s.context_flags;
    case GLUT_INIT_PROFILE:
      return s.context_profile;
    default:
      break;
  }
  if (!window) return type >= GLUT_WINDOW_X && type <= GLUT_WINDOW_FORMAT_ID ? 0 : -1;
  switch (type) {
    case GLUT_WINDOW_X:
      return window->x;
    case GLUT_WINDOW_Y:
      return window->y;
    case GLUT_WINDOW_WIDTH:
      return window->surface->width();
    case GLUT_WINDOW_HEIGHT:
      return window->surface->height();
    case GLUT_WINDOW_BUFFER_SIZE:
      return gl_integer(GL_RED_BITS) + gl_integer(GL_GREEN_BITS) + gl_integer(GL_BLUE_BITS) +
             gl_integer(GL_ALPHA_BITS);
    case GLUT_WINDOW_STENCIL_SIZE:
      return gl_integer(GL_STENCIL_BITS);
    case GLUT_WINDOW_DEPTH_SIZE:
      return gl_integer(GL_DEPTH_BITS);
    case GLUT_WINDOW_RED_SIZE:
      return gl_integer(GL_RED_BITS);
    case GLUT_WINDOW_GREEN_SIZE:
      return gl_integer(GL_GREEN_BITS);
    case GLUT_WINDOW_BLUE_SIZE:
      return gl_integer(GL_BLUE_BITS);
    case GLUT_WINDOW_ALPHA_SIZE:
      return gl_integer(GL_ALPHA_BITS);
    case GLUT_WINDOW_ACCUM_RED_SIZE:
    case GLUT_WINDOW_ACCUM_GREEN_SIZE:
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE:
      return 0;
    case GLUT_WINDOW_DOUBLEBUFFER:
      return (window->display_mode & GLUT_DOUBLE) ? 1 : 0;
    case GLUT_WINDOW_RGBA:
      return 1;
    case GLUT_WINDOW_PARENT:
      return window->parent;
    case GLUT_WINDOW_NUM_CHILDREN: {
      int children = 0;
      for (auto& other : s.windows) {
        if (other && other->alive && other->parent == window->id) ++children;
      }
      return children;
    }
    case GLUT_WINDOW_COLORMAP_SIZE:
      return 0;
    case GLUT_WINDOW_NUM_SAMPLES:
      return 0;
    case GLUT_WINDOW_STEREO:
      return 0;
    case GLUT_WINDOW_CURSOR:
      return window->cursor;
    case GLUT_WINDOW_FORMAT_ID:
      return 0;
    case GLUT_WINDOW_BORDER_WIDTH:
      return 0;
    case GLUT_WINDOW_HEADER_HEIGHT:
      return 0;
    case GLUT_FULL_SCREEN:
      return window->full_screen ? 1 : 0;
    default:
      return -1;
  }
}

void glutSetOption(GLenum option_flag, int value) {
  State& s = state();
  switch (option_flag) {
    case GLUT_INIT_WINDOW_X:
      s.init_x = value;
      break;
    case GLUT_INIT_WINDOW_Y:
      s.init_y = value;
      break;
    case GLUT_INIT_WINDOW_WIDTH:
      if (value > 0) s.init_width = value;
      break;
    case GLUT_INIT_WINDOW_HEIGHT:
      if (value > 0) s.init_height = value;
      break;
    case GLUT_INIT_DISPLAY_MODE:
      s.init_mode = unsigned(value);
      break;
    case GLUT_ACTION_ON_WINDOW_CLOSE:
      s.action_on_close = value;
      break;
    case GLUT_RENDERING_CONTEXT:
      s.rendering_context = value;
      break;
    case GLUT_DIRECT_RENDERING:
      s.direct_rendering = value;
      break;
    case GLUT_GEOMETRY_VISUALIZE_NORMALS:
      s.visualize_normals = value;
      break;
    case GLUT_STROKE_FONT_DRAW_JOIN_DOTS:
      s.join_dots = value;
      break;
    case GLUT_SKIP_STALE_MOTION_EVENTS:
      s.skip_stale_motion = value;
      break;
    case GLUT_WINDOW_CURSOR:
      glutSetCursor(value);
      break;
    default:
      break;
  }
}

int* glutGetModeValues(GLenum, int* size) {
  if (size) *size = 0;
  return nullptr;
}

int glutDeviceGet(GLenum type) {
  State& s = state();
  switch (type) {
    case GLUT_HAS_KEYBOARD:
      return 1;
    case GLUT_HAS_MOUSE:
      return 1;
    case GLUT_NUM_MOUSE_BUTTONS:
      return 3;
    case GLUT_DEVICE_IGNORE_KEY_REPEAT:
      return s.ignore_key_repeat;
    case GLUT_DEVICE_KEY_REPEAT:
      return s.key_repeat;
    case GLUT_JOYSTICK_POLL_RATE:
      return 0;
    default:
      return 0;
  }
}

int glutLayerGet(GLenum type) {
  switch (type) {
    case GLUT_OVERLAY_POSSIBLE:
      return 0;
    case GLUT_LAYER_IN_USE:
      return GLUT_NORMAL;
    case GLUT_HAS_OVERLAY:
      return 0;
    case GLUT_TRANSPARENT_INDEX:
      return -1;
    case GLUT_NORMAL_DAMAGED:
      return 0;
    case GLUT_OVERLAY_DAMAGED:
      return -1;
    default:
      return -1;
  }
}

int glutExtensionSupported(const char* name) {
  if (!name || !*name || std::strchr(name, ' ') || !current_window()) return 0;
  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!extensions) return 0;
  const std::string_view list(extensions), wanted(name);
  std::size_t at = 0;
  while ((at = list.find(wanted, at)) != std::string_view::npos) {
    const bool starts = at == 0 || list[at - 1] == ' ';
    const std::size_t end = at + wanted.size();
    if (starts && (end == list.size() || list[end] == ' ')) return 1;
    at = end;
  }
  return 0;
}

int glutGetModifiers(void) {
  const int modifiers = state().modifiers;
  return modifiers == kNoModifiers ? 0 : modifiers;
}

GLUTproc glutGetProcAddress(const char* procName) {
  if (!procName || std::strncmp(procName, "gl", 2) != 0) return nullptr;
  void* symbol = dlsym(RTLD_DEFAULT, procName);
  GLUTproc proc = nullptr;
  static_assert(sizeof(proc) == sizeof(symbol));
  std::memcpy(&proc, &symbol, sizeof(proc));
  return proc;
}

int glutVideoResizeGet(GLenum) {
  return 0;
}
void glutSetupVideoResizing(void) {}
void glutStopVideoResizing(void) {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}

void glutReportErrors(void) {
  for (int guard = 0; guard < 64; ++guard) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    std::fprintf(stderr, "rastrum GLUT: GL error: %s\n",
                 reinterpret_cast<const char*>(gluErrorString(error)));
  }
}

void glutIgnoreKeyRepeat(int ignore) {
  state().ignore_key_repeat = ignore ? 1 : 0;
}
void glutSetKeyRepeat(int repeatMode) {
  state().key_repeat = repeatMode;
}

void glutGameModeString(const char* string) {
  state().game_mode_string = string ? string : "";
}
int glutEnterGameMode(void) {
  State& s = state();
  if (window_by_id(s.game_mode_window)) return s.game_mode_window;
  int width = kScreenWidth, height = kScreenHeight;
  // "WxH[:bpp][@hz]"; what does not parse keeps the screen size.
  if (std::sscanf(s.game_mode_string.c_str(), "%dx%d", &width, &height) != 2 || width < 1 ||
      height < 1 || width > 16384 || height > 16384) {
    width = kScreenWidth;
    height = kScreenHeight;
  }
  s.game_mode_window = create_window("", 0, 0, 0, width, height);
  window_by_id(s.game_mode_window)->full_screen = true;
  return s.game_mode_window;
}
void glutLeaveGameMode(void) {
  State& s = state();
  glutDestroyWindow(s.game_mode_window);
  s.game_mode_window = 0;
}
int glutGameModeGet(GLenum mode) {
  State& s = state();
  Window* window = window_by_id(s.game_mode_window);
  switch (mode) {
    case GLUT_GAME_MODE_ACTIVE:
      return window ? 1 : 0;
    case GLUT_GAME_MODE_POSSIBLE:
      return 1;
    case GLUT_GAME_MODE_WIDTH:
      return window ? window->surface->width() : -1;
    case GLUT_GAME_MODE_HEIGHT:
      return window ? window->surface->height() : -1;
    case GLUT_GAME_MODE_PIXEL_DEPTH:
      return 32;
    case GLUT_GAME_MODE_REFRESH_RATE:
      return 60;
    case GLUT_GAME_MODE_DISPLAY_CHANGED:
      return window ? 1 : 0;
    default:
      return -1;
  }
}

}  // extern "C"
