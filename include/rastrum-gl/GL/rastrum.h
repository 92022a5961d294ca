/* rastrum's context API: create an offscreen OpenGL 1.x context, make it current for the
   calling thread and read its colour buffer. The gl* functions of GL/gl.h act on the
   calling thread's current context; with none current they do nothing. */
#ifndef RASTRUM_GL_RASTRUM_H
#define RASTRUM_GL_RASTRUM_H

/* Like OSMesa's header, this one brings GL's declarations with it. */
#include <GL/gl.h>

#if defined(__GNUC__)
#define RASTRUM_CONTEXT_API __attribute__((visibility("default")))
#else
#define RASTRUM_CONTEXT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef struct RastrumContext RastrumContext;

/* A context with an RGBA8 colour buffer and a 24-bit depth buffer of width x height
   (1..16384 each); NULL when the size is out of range or memory is short. */
RASTRUM_CONTEXT_API RastrumContext* rastrumCreateContext(int width, int height);

/* Frees the context; if it is current for the calling thread, no context is current
   afterwards. NULL is ignored. */
RASTRUM_CONTEXT_API void rastrumDestroyContext(RastrumContext* context);

/* Makes `context` current for the calling thread (NULL: none). Returns 1 on success. */
RASTRUM_CONTEXT_API int rastrumMakeCurrent(RastrumContext* context);

/* The calling thread's current context, or NULL. */
RASTRUM_CONTEXT_API RastrumContext* rastrumGetCurrentContext(void);

/* New buffer sizes, GL state kept, buffer contents undefined. Returns 1 on success. */
RASTRUM_CONTEXT_API int rastrumResizeContext(RastrumContext* context, int width, int height);

/* The colour buffer: RGBA8, width * 4 bytes per row, rows bottom to top (GL's window
   coordinates). Valid until the next resize or destroy. `width` and `height` may be NULL;
   when given they receive the buffer's size. Returns NULL for a NULL context. */
RASTRUM_CONTEXT_API const unsigned char* rastrumGetColorBuffer(RastrumContext* context, int* width,
                                                               int* height);

/* Rasterizer threads (0: one per hardware thread; the default is 1). Output is the same
   for any thread count. Returns 1 on success. */
RASTRUM_CONTEXT_API int rastrumSetThreads(RastrumContext* context, int threads);

#ifdef __cplusplus
}
#endif

#endif
