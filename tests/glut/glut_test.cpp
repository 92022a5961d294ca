// The main loop, frame selection, the event script, timers on the fixed clock, state
// queries, argv handling and the errors of the RASTRUM_GLUT_* variables.
#include <fstream>
#include <string>
#include <vector>

#include "glut/glut_fixture.hpp"
#include "rastrum/io/png.hpp"

namespace rastrum_glut_test {
namespace {

std::vector<std::string> g_log;

void log(const std::string& entry) {
  g_log.push_back(entry);
}

void clear_display() {
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  log("display t=" + std::to_string(glutGet(GLUT_ELAPSED_TIME)));
  glutSwapBuffers();
}
void logging_reshape(int w, int h) {
  glViewport(0, 0, w, h);
  log("reshape " + std::to_string(w) + "x" + std::to_string(h));
}
void logging_idle() {
  log("idle t=" + std::to_string(glutGet(GLUT_ELAPSED_TIME)));
  glutPostRedisplay();
}
void logging_visibility(int state) {
  log("visibility " + std::to_string(state));
}

class MainLoop : public GlutTest {
 protected:
  void SetUp() override {
    GlutTest::SetUp();
    g_log.clear();
  }
};

TEST_F(MainLoop, ReshapeThenDisplayThenIdleAndRedisplayPerFrame) {
  setenv("RASTRUM_GLUT_FRAMES", "3", 1);
  setenv("RASTRUM_GLUT_STEP_MS", "10", 1);
  init();
  glutInitWindowSize(64, 32);
  glutCreateWindow("order");
  glutDisplayFunc(clear_display);
  glutReshapeFunc(logging_reshape);
  glutVisibilityFunc(logging_visibility);
  glutIdleFunc(logging_idle);
  glutMainLoop();
  const std::vector<std::string> expected = {"visibility 1", "reshape 64x32", "display t=0",
                                             "idle t=10",    "display t=10",  "idle t=20",
                                             "display t=20"};
  EXPECT_EQ(g_log, expected);
  EXPECT_EQ(glutGetWindow(), 0);  // the run closed its windows
}

TEST_F(MainLoop, WithoutRedisplayTheDisplayCallbackRunsOnce) {
  setenv("RASTRUM_GLUT_FRAMES", "4", 1);
  init();
  glutCreateWindow("once");
  glutDisplayFunc(clear_display);
  glutMainLoop();
  EXPECT_EQ(g_log, std::vector<std::string>{"display t=0"});
}

void close_logger() {
  log("close");
}

TEST_F(MainLoop, TheEndOfTheRunClosesWindowsThroughTheCloseCallback) {
  setenv("RASTRUM_GLUT_FRAMES", "2", 1);
  init();
  glutCreateWindow("close");
  glutDisplayFunc(clear_display);
  glutCloseFunc(close_logger);
  glutMainLoop();
  EXPECT_EQ(g_log, (std::vector<std::string>{"display t=0", "close"}));
}

void run_with_default_close_action() {
  int argc = 1;
  char name[] = "exit";
  char* argv[] = {name, nullptr};
  glutInit(&argc, argv);
  glutCreateWindow("exit");
  glutDisplayFunc(clear_display);
  glutMainLoop();
  std::exit(3);  // never reached
}

TEST_F(MainLoop, ByDefaultTheProgramExitsWithStatusZeroAfterTheLastFrame) {
  setenv("RASTRUM_GLUT_FRAMES", "2", 1);
  EXPECT_EXIT(run_with_default_close_action(), ::testing::ExitedWithCode(0), "");
}

void leave_at_second_idle() {
  log("idle");
  if (g_log.size() >= 3) glutLeaveMainLoop();
}

TEST_F(MainLoop, LeaveMainLoopEndsTheRunAfterTheCurrentFrame) {
  setenv("RASTRUM_GLUT_FRAMES", "100", 1);
  init();
  glutCreateWindow("leave");
  glutDisplayFunc(clear_display);
  glutIdleFunc(leave_at_second_idle);
  glutMainLoop();
  EXPECT_EQ(g_log, (std::vector<std::string>{"display t=0", "idle", "idle"}));
}

TEST_F(MainLoop, MainLoopEventRunsOneFrameAtATime) {
  setenv("RASTRUM_GLUT_FRAMES", "3", 1);
  setenv("RASTRUM_GLUT_STEP_MS", "5", 1);
  init();
  glutCreateWindow("step");
  glutDisplayFunc(clear_display);
  glutIdleFunc(logging_idle);
  glutMainLoopEvent();
  EXPECT_EQ(g_log, std::vector<std::string>{"display t=0"});
  glutMainLoopEvent();
  EXPECT_EQ(g_log.size(), 3u);
  glutMainLoopEvent();
  EXPECT_EQ(g_log.size(), 5u);
  EXPECT_NE(glutGetWindow(), 0);
  glutMainLoopEvent();  // past the last frame: the windows close
  EXPECT_EQ(glutGetWindow(), 0);
  EXPECT_EQ(g_log.size(), 5u);
}

void destroy_in_display() {
  log("display");
  glutDestroyWindow(glutGetWindow());
}

TEST_F(MainLoop, DestroyingTheLastWindowEndsTheRun) {
  setenv("RASTRUM_GLUT_FRAMES", "10", 1);
  init();
  glutCreateWindow("destroy");
  glutDisplayFunc(destroy_in_display);
  glutIdleFunc(logging_idle);
  glutMainLoop();
  EXPECT_EQ(g_log, std::vector<std::string>{"display"});
}

// ---- frames written ----

class Frames : public GlutTest {
 protected:
  void run(const char* frames, const char* write) {
    setenv("RASTRUM_GLUT_FRAMES", frames, 1);
    setenv("RASTRUM_GLUT_WRITE", write, 1);
    init();
    glutInitWindowSize(8, 4);
    glutCreateWindow("frames");
    glutDisplayFunc(clear_display);
    glutIdleFunc(logging_idle);
    glutMainLoop();
  }
};

TEST_F(Frames, AllWritesEveryFrame) {
  run("3", "all");
  EXPECT_EQ(files(),
            (std::vector<std::string>{"frame-0000.png", "frame-0001.png", "frame-0002.png"}));
}

TEST_F(Frames, LastWritesTheLastFrame) {
  run("4", "last");
  EXPECT_EQ(files(), std::vector<std::string>{"frame-0003.png"});
}

TEST_F(Frames, NoneWritesNothing) {
  run("4", "none");
  EXPECT_TRUE(files().empty());
}

TEST_F(Frames, AListWritesThoseFrames) {
  run("21", "20,0,10");
  EXPECT_EQ(files(),
            (std::vector<std::string>{"frame-0000.png", "frame-0010.png", "frame-0020.png"}));
}

TEST_F(Frames, ThePatternTakesWidthsAndPercentSigns) {
  setenv("RASTRUM_GLUT_OUTPUT", (dir_ / "run%%-%3d.png").string().c_str(), 1);
  run("2", "all");
  EXPECT_EQ(files(), (std::vector<std::string>{"run%-  0.png", "run%-  1.png"}));
}

TEST_F(Frames, AFrameWithoutRedisplayShowsThePreviousPicture) {
  setenv("RASTRUM_GLUT_FRAMES", "3", 1);
  setenv("RASTRUM_GLUT_WRITE", "all", 1);
  init();
  glutInitWindowSize(8, 4);
  glutCreateWindow("still");
  glutDisplayFunc(clear_display);
  glutMainLoop();
  EXPECT_EQ(files().size(), 3u);
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Single-buffered: no glutSwapBuffers, glFlush ends the frame. The lower half is green.
void single_buffered_display() {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 1, 0, 1, -1, 1);
  glColor3f(0, 1, 0);
  glRectf(0, 0, 1, 0.5f);
  glFlush();
}

TEST_F(Frames, SingleBufferedProgramsAreWrittenTopRowFirst) {
  setenv("RASTRUM_GLUT_WRITE", "all", 1);
  init();
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(16, 8);
  glutCreateWindow("single");
  glutDisplayFunc(single_buffered_display);
  glutMainLoop();
  const auto bytes = read_bytes(frame_path(0));
  auto image = rastrum::io::decode_png(bytes);
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image->width(), 16);
  ASSERT_EQ(image->height(), 8);
  // The image's row 0 is the bottom row (GL's), the file's last row.
  EXPECT_EQ(image->at(3, 0).g, 255);
  EXPECT_EQ(image->at(3, 0).b, 0);
  EXPECT_EQ(image->at(3, 7).b, 255);
  EXPECT_EQ(image->at(3, 7).g, 0);
}

TEST_F(Frames, SecondWindowsGetTheirOwnFiles) {
  setenv("RASTRUM_GLUT_WRITE", "all", 1);
  init();
  const int first = glutCreateWindow("one");
  glutDisplayFunc(clear_display);
  const int second = glutCreateWindow("two");
  glutDisplayFunc(clear_display);
  EXPECT_EQ(first, 1);
  EXPECT_EQ(second, 2);
  EXPECT_EQ(glutGetWindow(), 2);
  glutSetWindow(1);
  EXPECT_EQ(glutGetWindow(), 1);
  glutMainLoop();
  EXPECT_EQ(files(), (std::vector<std::string>{"frame-0000-w2.png", "frame-0000.png"}));
}

// ---- the event script ----

int g_modifiers_seen = -1;

void key_logger(unsigned char key, int x, int y) {
  g_modifiers_seen = glutGetModifiers();
  log("key " + std::string(1, char(key)) + " " + std::to_string(x) + "," + std::to_string(y) +
      " mods " + std::to_string(g_modifiers_seen));
}
void key_up_logger(unsigned char key, int, int) {
  log("keyup " + std::string(1, char(key)));
}
void special_logger(int key, int, int) {
  log("special " + std::to_string(key) + " mods " + std::to_string(glutGetModifiers()));
}
void special_up_logger(int key, int, int) {
  log("specialup " + std::to_string(key));
}
void mouse_logger(int button, int state, int x, int y) {
  log("mouse " + std::to_string(button) + " " + std::to_string(state) + " " + std::to_string(x) +
      "," + std::to_string(y) + " mods " + std::to_string(glutGetModifiers()));
}
void motion_logger(int x, int y) {
  log("motion " + std::to_string(x) + "," + std::to_string(y));
}
void passive_logger(int x, int y) {
  log("passive " + std::to_string(x) + "," + std::to_string(y));
}
void entry_logger(int state) {
  log("entry " + std::to_string(state));
}
void frame_display() {
  log("display " + std::to_string(glutGet(GLUT_WINDOW_WIDTH)) + "x" +
      std::to_string(glutGet(GLUT_WINDOW_HEIGHT)));
  glClear(GL_COLOR_BUFFER_BIT);
  glutSwapBuffers();
}

class Events : public MainLoop {
 protected:
  void run() {
    init();
    glutInitWindowSize(40, 30);
    glutCreateWindow("events");
    glutDisplayFunc(frame_display);
    glutReshapeFunc(logging_reshape);
    glutKeyboardFunc(key_logger);
    glutKeyboardUpFunc(key_up_logger);
    glutSpecialFunc(special_logger);
    glutSpecialUpFunc(special_up_logger);
    glutMouseFunc(mouse_logger);
    glutMotionFunc(motion_logger);
    glutPassiveMotionFunc(passive_logger);
    glutEntryFunc(entry_logger);
    glutMainLoop();
  }
};

TEST_F(Events, EveryKindReachesItsCallbackAtItsFrame) {
  setenv("RASTRUM_GLUT_FRAMES", "8", 1);
  setenv("RASTRUM_GLUT_EVENTS",
         "frame 1 key a shift ctrl; frame 1 keyup a\n"
         "frame 2 special UP alt; frame 2 specialup f5 # a comment\n"
         "frame 3 mouse left down 10 12 shift\n"
         "frame 4 motion 13 14; frame 4 mouse left up 15 16\n"
         "frame 5 motion 17 18; frame 5 passive 1 2; frame 5 key space\n"
         "frame 6 reshape 20 10; frame 7 entry leave",
         1);
  run();
  const std::vector<std::string> expected = {"reshape 40x30",
                                             "display 40x30",
                                             "key a 0,0 mods 3",
                                             "keyup a",
                                             "special 101 mods 4",
                                             "specialup 5",
                                             "mouse 0 0 10,12 mods 1",
                                             "motion 13,14",
                                             "mouse 0 1 15,16 mods 0",
                                             "passive 17,18",
                                             "passive 1,2",
                                             "key   1,2 mods 0",
                                             "reshape 20x10",
                                             "display 20x10",
                                             "entry 0"};
  EXPECT_EQ(g_log, expected);
  EXPECT_EQ(glutGetModifiers(), 0);  // outside an input callback
}

TEST_F(Events, TheScriptCanComeFromAFile) {
  const std::string path = (dir_ / "events.txt").string();
  std::ofstream(path) << "# keys\nframe 0 key 0x41\nframe 1 key escape\n";
  setenv("RASTRUM_GLUT_FRAMES", "2", 1);
  setenv("RASTRUM_GLUT_EVENTS_FILE", path.c_str(), 1);
  run();
  EXPECT_EQ(g_log, (std::vector<std::string>{"reshape 40x30", "key A 0,0 mods 0", "display 40x30",
                                             "key \x1b 0,0 mods 0"}));
}

TEST_F(Events, EventsBeyondTheLastFrameNeverArrive) {
  setenv("RASTRUM_GLUT_FRAMES", "2", 1);
  setenv("RASTRUM_GLUT_EVENTS", "frame 5 key z", 1);
  run();
  EXPECT_EQ(g_log, (std::vector<std::string>{"reshape 40x30", "display 40x30"}));
}

void wheel_logger(int wheel, int direction, int x, int y) {
  log("wheel " + std::to_string(wheel) + " " + std::to_string(direction) + " " + std::to_string(x) +
      "," + std::to_string(y));
}

TEST_F(Events, TheWheelGoesToTheWheelCallbackElseToButtonsThreeAndFour) {
  setenv("RASTRUM_GLUT_EVENTS", "frame 0 wheel up 3 4; frame 0 wheel down 5 6", 1);
  init();
  glutCreateWindow("wheel");
  glutDisplayFunc(frame_display);
  glutMouseFunc(mouse_logger);
  glutMainLoop();
  EXPECT_EQ(g_log, (std::vector<std::string>{"mouse 3 0 3,4 mods 0", "mouse 3 1 3,4 mods 0",
                                             "mouse 4 0 5,6 mods 0", "mouse 4 1 5,6 mods 0",
                                             "display 300x300"}));
  g_log.clear();
  glutExit();
  init();
  glutCreateWindow("wheel");
  glutDisplayFunc(frame_display);
  glutMouseFunc(mouse_logger);
  glutMouseWheelFunc(wheel_logger);
  glutMainLoop();
  EXPECT_EQ(g_log,
            (std::vector<std::string>{"wheel 0 1 3,4", "wheel 0 -1 5,6", "display 300x300"}));
}

// ---- timers on the fixed clock ----

void timer_logger(int value) {
  log("timer " + std::to_string(value) + " t=" + std::to_string(glutGet(GLUT_ELAPSED_TIME)));
}
void rearming_timer(int value) {
  timer_logger(value);
  if (value < 103) glutTimerFunc(0, rearming_timer, value + 1);
}

TEST_F(MainLoop, TimersFireAtTheFirstFrameAtOrAfterTheirTime) {
  setenv("RASTRUM_GLUT_FRAMES", "5", 1);
  setenv("RASTRUM_GLUT_STEP_MS", "10", 1);
  init();
  glutCreateWindow("timers");
  glutDisplayFunc(clear_display);
  glutTimerFunc(25, timer_logger, 1);
  glutTimerFunc(20, timer_logger, 2);
  glutTimerFunc(20, timer_logger, 3);  // same time: registration order
  glutTimerFunc(0, rearming_timer, 100);
  glutTimerFunc(1000, timer_logger, 4);  // after the run
  glutMainLoop();
  const std::vector<std::string> expected = {"timer 100 t=0",  "display t=0",  "timer 101 t=10",
                                             "timer 102 t=20", "timer 2 t=20", "timer 3 t=20",
                                             "timer 103 t=30", "timer 1 t=30"};
  EXPECT_EQ(g_log, expected);
}

TEST_F(MainLoop, TheDefaultStepIsASixtiethOfASecond) {
  setenv("RASTRUM_GLUT_FRAMES", "61", 1);
  init();
  glutCreateWindow("clock");
  glutDisplayFunc(clear_display);
  glutIdleFunc(logging_idle);
  glutMainLoop();
  EXPECT_EQ(g_log[1], "idle t=16");
  EXPECT_EQ(g_log[3], "idle t=33");
  EXPECT_EQ(g_log.back(), "display t=1000");
}

// ---- state ----

TEST_F(GlutTest, GetReportsTheInitialStateAndTheWindow) {
  init();
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_X), -1);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_Y), -1);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_WIDTH), 300);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_HEIGHT), 300);
  EXPECT_EQ(glutGet(GLUT_INIT_STATE), 1);
  EXPECT_EQ(glutGet(GLUT_ELAPSED_TIME), 0);
  EXPECT_EQ(glutGet(GLUT_WINDOW_WIDTH), 0);  // no window yet
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowPosition(30, 40);
  glutInitWindowSize(123, 45);
  EXPECT_EQ(glutGet(GLUT_INIT_DISPLAY_MODE), GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  EXPECT_EQ(glutGet(GLUT_DISPLAY_MODE_POSSIBLE), 1);
  glutCreateWindow("state");
  EXPECT_EQ(glutGet(GLUT_WINDOW_X), 30);
  EXPECT_EQ(glutGet(GLUT_WINDOW_Y), 40);
  EXPECT_EQ(glutGet(GLUT_WINDOW_WIDTH), 123);
  EXPECT_EQ(glutGet(GLUT_WINDOW_HEIGHT), 45);
  EXPECT_EQ(glutGet(GLUT_WINDOW_RGBA), 1);
  EXPECT_EQ(glutGet(GLUT_WINDOW_DOUBLEBUFFER), 1);
  EXPECT_EQ(glutGet(GLUT_WINDOW_RED_SIZE), 8);
  EXPECT_EQ(glutGet(GLUT_WINDOW_ALPHA_SIZE), 8);
  EXPECT_EQ(glutGet(GLUT_WINDOW_BUFFER_SIZE), 32);
  EXPECT_EQ(glutGet(GLUT_WINDOW_DEPTH_SIZE), 24);
  EXPECT_EQ(glutGet(GLUT_WINDOW_PARENT), 0);
  EXPECT_EQ(glutGet(GLUT_SCREEN_WIDTH), 1920);
  EXPECT_EQ(glutGet(GLUT_SCREEN_HEIGHT), 1080);
  EXPECT_EQ(glutGet(GLUT_FULL_SCREEN), 0);
  glutFullScreen();
  EXPECT_EQ(glutGet(GLUT_FULL_SCREEN), 1);
  EXPECT_EQ(glutGet(GLUT_WINDOW_WIDTH), 123);  // full screen keeps the buffer
  glutSetCursor(GLUT_CURSOR_CROSSHAIR);
  EXPECT_EQ(glutGet(GLUT_WINDOW_CURSOR), GLUT_CURSOR_CROSSHAIR);
  EXPECT_EQ(glutGet(GLenum(0x7fff)), -1);
  EXPECT_EQ(glutDeviceGet(GLUT_HAS_KEYBOARD), 1);
  EXPECT_EQ(glutDeviceGet(GLUT_NUM_MOUSE_BUTTONS), 3);
  glutIgnoreKeyRepeat(1);
  EXPECT_EQ(glutDeviceGet(GLUT_DEVICE_IGNORE_KEY_REPEAT), 1);
  EXPECT_EQ(glutLayerGet(GLUT_OVERLAY_POSSIBLE), 0);
  EXPECT_EQ(glutLayerGet(GLUT_LAYER_IN_USE), GLUT_NORMAL);
  int data = 7;
  glutSetWindowData(&data);
  EXPECT_EQ(glutGetWindowData(), &data);
}

TEST_F(GlutTest, ReshapeWindowTakesEffectBeforeTheNextDisplay) {
  setenv("RASTRUM_GLUT_FRAMES", "2", 1);
  g_log.clear();
  init();
  glutInitWindowSize(50, 50);
  glutCreateWindow("reshape");
  glutDisplayFunc(frame_display);
  glutReshapeFunc(logging_reshape);
  glutIdleFunc([] { glutReshapeWindow(70, 20); });
  glutMainLoop();
  EXPECT_EQ(g_log, (std::vector<std::string>{"reshape 50x50", "display 50x50", "reshape 70x20",
                                             "display 70x20"}));
}

TEST_F(GlutTest, InitRemovesWindowSystemOptionsAndReadsTheGeometry) {
  std::vector<std::string> words = {"prog",      "-display",      ":0",      "first",
                                    "-geometry", "200x100+10+20", "-iconic", "-direct",
                                    "-indirect", "-gldebug",      "-sync",   "last"};
  std::vector<char*> argv;
  for (auto& word : words)
    argv.push_back(word.data());
  argv.push_back(nullptr);
  int argc = int(words.size());
  glutInit(&argc, argv.data());
  ASSERT_EQ(argc, 3);
  EXPECT_STREQ(argv[0], "prog");
  EXPECT_STREQ(argv[1], "first");
  EXPECT_STREQ(argv[2], "last");
  EXPECT_EQ(argv[3], nullptr);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_WIDTH), 200);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_HEIGHT), 100);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_X), 10);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_Y), 20);
}

TEST_F(GlutTest, GeometryTakesASizeAlone) {
  std::vector<std::string> words = {"prog", "-geometry", "64x48"};
  std::vector<char*> argv;
  for (auto& word : words)
    argv.push_back(word.data());
  argv.push_back(nullptr);
  int argc = 3;
  glutInit(&argc, argv.data());
  EXPECT_EQ(argc, 1);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_WIDTH), 64);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_HEIGHT), 48);
  EXPECT_EQ(glutGet(GLUT_INIT_WINDOW_X), -1);
}

TEST_F(GlutTest, ProcAddressFindsGlAndGlutEntryPoints) {
  init();
  glutCreateWindow("procs");
  EXPECT_EQ(glutGetProcAddress("glClear"), reinterpret_cast<GLUTproc>(&glClear));
  EXPECT_EQ(glutGetProcAddress("glutSolidCube"), reinterpret_cast<GLUTproc>(&glutSolidCube));
  EXPECT_NE(glutGetProcAddress("gluPerspective"), nullptr);
  EXPECT_EQ(glutGetProcAddress("printf"), nullptr);
  EXPECT_EQ(glutGetProcAddress("glNoSuchFunction"), nullptr);
  EXPECT_EQ(glutExtensionSupported(""), 0);
  EXPECT_EQ(glutExtensionSupported("GL_NO_such_extension"), 0);
  EXPECT_EQ(glutExtensionSupported("GL_ARB_multitexture GL_EXT"), 0);
}

TEST_F(GlutTest, MenusAreNumberedAndKeepTheirItems) {
  init();
  glutCreateWindow("menus");
  const int sub = glutCreateMenu([](int) {});
  glutAddMenuEntry("one", 1);
  const int main_menu = glutCreateMenu([](int) {});
  EXPECT_EQ(sub, 1);
  EXPECT_EQ(main_menu, 2);
  EXPECT_EQ(glutGetMenu(), 2);
  glutAddMenuEntry("a", 10);
  glutAddSubMenu("more", sub);
  glutAddMenuEntry("b", 11);
  EXPECT_EQ(glutGet(GLUT_MENU_NUM_ITEMS), 3);
  glutRemoveMenuItem(2);
  EXPECT_EQ(glutGet(GLUT_MENU_NUM_ITEMS), 2);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  glutSetMenu(sub);
  EXPECT_EQ(glutGet(GLUT_MENU_NUM_ITEMS), 1);
  glutDestroyMenu(sub);
  EXPECT_EQ(glutGetMenu(), 0);
}

TEST_F(GlutTest, SubwindowsHaveParents) {
  init();
  const int parent = glutCreateWindow("parent");
  const int child = glutCreateSubWindow(parent, 5, 6, 20, 10);
  EXPECT_EQ(glutGetWindow(), child);
  EXPECT_EQ(glutGet(GLUT_WINDOW_PARENT), parent);
  EXPECT_EQ(glutGet(GLUT_WINDOW_WIDTH), 20);
  glutSetWindow(parent);
  EXPECT_EQ(glutGet(GLUT_WINDOW_NUM_CHILDREN), 1);
  glutDestroyWindow(parent);
  EXPECT_EQ(glutGetWindow(), 0);
  glutSetWindow(child);  // gone with its parent
  EXPECT_EQ(glutGetWindow(), 0);
}

// ---- errors in the environment: one line, exit status 2 ----

void init_with(const char* name, const char* value) {
  setenv(name, value, 1);
  int argc = 1;
  char program[] = "errors";
  char* argv[] = {program, nullptr};
  glutInit(&argc, argv);
  std::exit(0);
}

TEST_F(GlutTest, BadVariablesExitWithStatusTwo) {
  const struct {
    const char* name;
    const char* value;
    const char* message;
  } cases[] = {
      {"RASTRUM_GLUT_FRAMES", "abc", "RASTRUM_GLUT_FRAMES='abc': expected a whole number"},
      {"RASTRUM_GLUT_FRAMES", "0", "RASTRUM_GLUT_FRAMES='0'"},
      {"RASTRUM_GLUT_WRITE", "some", "RASTRUM_GLUT_WRITE='some': expected all, last, none"},
      {"RASTRUM_GLUT_WRITE", "0,1", "frame 1 is not below RASTRUM_GLUT_FRAMES \\(1\\)"},
      {"RASTRUM_GLUT_OUTPUT", "out.png", "needs a %d"},
      {"RASTRUM_GLUT_OUTPUT", "out-%s.png", "expected one %d conversion"},
      {"RASTRUM_GLUT_OUTPUT", "%d-%d.png", "expected one %d conversion"},
      {"RASTRUM_GLUT_STEP_MS", "-1", "RASTRUM_GLUT_STEP_MS='-1'"},
      {"RASTRUM_GLUT_STEP_MS", "fast", "RASTRUM_GLUT_STEP_MS='fast'"},
      {"RASTRUM_GLUT_THREADS", "-3", "RASTRUM_GLUT_THREADS='-3'"},
      {"RASTRUM_GLUT_EVENTS", "frame x key a", "event 1 .*'x' is not a frame number"},
      {"RASTRUM_GLUT_EVENTS", "frame 1 key a; frame 2 teleport", "event 2 .*not an event"},
      {"RASTRUM_GLUT_EVENTS", "frame 1 key a hyper", "'hyper' is not a modifier"},
      {"RASTRUM_GLUT_EVENTS", "frame 1 mouse left sideways 1 2", "mouse needs"},
      {"RASTRUM_GLUT_EVENTS", "frame 1 special F13", "special needs"},
      {"RASTRUM_GLUT_EVENTS", "frame 1 reshape 0 10", "reshape needs"},
      {"RASTRUM_GLUT_EVENTS_FILE", "/nonexistent/events", "cannot be read"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(c.name) + "=" + c.value);
    EXPECT_EXIT(init_with(c.name, c.value), ::testing::ExitedWithCode(2),
                std::string("rastrum GLUT: .*") + c.message);
  }
}

TEST_F(GlutTest, BothScriptVariablesAtOnceAreAnError) {
  setenv("RASTRUM_GLUT_EVENTS", "frame 0 key a", 1);
  EXPECT_EXIT(init_with("RASTRUM_GLUT_EVENTS_FILE", "x"), ::testing::ExitedWithCode(2), "both set");
}

void init_with_geometry_but_no_value() {
  char program[] = "prog";
  char option[] = "-geometry";
  char* argv[] = {program, option, nullptr};
  int argc = 2;
  glutInit(&argc, argv);
  std::exit(0);
}

TEST_F(GlutTest, AMissingOptionArgumentIsAnError) {
  EXPECT_EXIT(init_with_geometry_but_no_value(), ::testing::ExitedWithCode(2),
              "missing argument for -geometry");
}

}  // namespace
}  // namespace rastrum_glut_test
