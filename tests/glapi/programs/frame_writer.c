/* Stands in for a GLUT program in the tests of `rastrum run-gl`: it is linked against
   librastrum-gl without a run path, so it starts only when the loader is pointed at the
   library; it renders RASTRUM_GLUT_FRAMES frames into a context, stores each as a file
   named by RASTRUM_GLUT_OUTPUT (raw bytes, enough for listing), prints the variables it
   was given and exits with the status named by its first argument. */
#include <GL/gl.h>
#include <GL/rastrum.h>

#include <stdio.h>
#include <stdlib.h>

static const char* variable(const char* name) {
  const char* value = getenv(name);
  return value != NULL ? value : "(unset)";
}

int main(int argc, char** argv) {
  static const char* const names[] = {"RASTRUM_GLUT_FRAMES",      "RASTRUM_GLUT_WRITE",
                                      "RASTRUM_GLUT_OUTPUT",      "RASTRUM_GLUT_STEP_MS",
                                      "RASTRUM_GLUT_EVENTS_FILE", "RASTRUM_GLUT_THREADS"};
  const char* pattern = getenv("RASTRUM_GLUT_OUTPUT");
  const int frames = getenv("RASTRUM_GLUT_FRAMES") ? atoi(getenv("RASTRUM_GLUT_FRAMES")) : 1;
  RastrumContext* context = rastrumCreateContext(8, 8);
  unsigned i;
  int frame;
  int k;
  for (i = 0; i < sizeof names / sizeof names[0]; ++i)
    printf("%s=%s\n", names[i], variable(names[i]));
  for (k = 1; k < argc; ++k)
    printf("arg %d=%s\n", k, argv[k]);
  if (context == NULL || !rastrumMakeCurrent(context)) return 3;
  for (frame = 0; pattern != NULL && frame < frames; ++frame) {
    char name[4096];
    FILE* file;
    int width, height;
    const unsigned char* pixels;
    glClearColor((float)frame / (float)frames, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    pixels = rastrumGetColorBuffer(context, &width, &height);
    snprintf(name, sizeof name, pattern, frame);
    file = fopen(name, "wb");
    if (file == NULL) return 4;
    fwrite(pixels, 4, (size_t)width * (size_t)height, file);
    fclose(file);
  }
  rastrumMakeCurrent(NULL);
  rastrumDestroyContext(context);
  return argc > 1 ? atoi(argv[1]) : 0;
}
