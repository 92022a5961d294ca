// Shared by the GLU sources: the library is built with hidden visibility, and only the
// GLU entry points are exported.
#pragma once

#define RASTRUM_GLU_EXPORT __attribute__((visibility("default")))
