#pragma once

// The one place the renderer includes OpenGL. OSMesa exports the GL 3.3 entry points directly,
// so prototypes from the system headers are all the "loader" needed (no GLX, no libGL).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
