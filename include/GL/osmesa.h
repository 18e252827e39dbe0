/*
 * osmesa.h -- gl_lite's off-screen rendering interface.
 *
 * Source-compatible with Mesa's OSMesa API (interface version 11.2): a
 * context renders into a block of client memory given to OSMesaMakeCurrent.
 * By default row 0 of that buffer is the bottom row of the image, as with
 * glReadPixels.
 */

#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Interface version. */
#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Pixel formats of the colour buffer (format argument / OSMESA_FORMAT). */
#define OSMESA_COLOR_INDEX      GL_COLOR_INDEX
#define OSMESA_RGBA             GL_RGBA
#define OSMESA_BGRA             0x1
#define OSMESA_ARGB             0x2
#define OSMESA_RGB              GL_RGB
#define OSMESA_BGR              0x4
#define OSMESA_RGB_565          0x5

/* OSMesaPixelStore parameters (also readable with OSMesaGetIntegerv). */
#define OSMESA_ROW_LENGTH       0x10   /* pixels per row, 0 = width       */
#define OSMESA_Y_UP             0x11   /* nonzero: row 0 is the bottom    */

/* OSMesaGetIntegerv parameters. */
#define OSMESA_WIDTH            0x20
#define OSMESA_HEIGHT           0x21
#define OSMESA_FORMAT           0x22
#define OSMESA_TYPE             0x23
#define OSMESA_MAX_WIDTH        0x24
#define OSMESA_MAX_HEIGHT       0x25

/* OSMesaCreateContextAttribs attributes (zero-terminated pair list). */
#define OSMESA_DEPTH_BITS            0x30
#define OSMESA_STENCIL_BITS          0x31
#define OSMESA_ACCUM_BITS            0x32
#define OSMESA_PROFILE               0x33
#define OSMESA_CORE_PROFILE          0x34
#define OSMESA_COMPAT_PROFILE        0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

/* An opaque off-screen rendering context. */
typedef struct osmesa_context *OSMesaContext;

/* Generic entry point returned by OSMesaGetProcAddress. */
typedef void (*OSMESAproc)(void);

/* Context creation and destruction. ------------------------------------- */

/* Creates a context with the given colour format and a default depth
 * (and stencil/accum) configuration; sharelist may be NULL. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContext(GLenum format, OSMesaContext sharelist);

/* Creates a context with explicit depth, stencil and accumulation sizes
 * in bits (0 = no such buffer). */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                       GLint accumBits, OSMesaContext sharelist);

/* Creates a context from (attribute, value) pairs terminated by 0. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist);

GLAPI void GLAPIENTRY
OSMesaDestroyContext(OSMesaContext ctx);

/* Binding. -------------------------------------------------------------- */

/* Binds ctx to a client buffer of width x height pixels of the given
 * component type and makes it current. Returns GL_FALSE on error. */
GLAPI GLboolean GLAPIENTRY
OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                  GLsizei width, GLsizei height);

GLAPI OSMesaContext GLAPIENTRY
OSMesaGetCurrentContext(void);

/* Buffer layout and queries. -------------------------------------------- */

GLAPI void GLAPIENTRY
OSMesaPixelStore(GLint pname, GLint value);

GLAPI void GLAPIENTRY
OSMesaGetIntegerv(GLint pname, GLint *value);

/* Returns the context's depth buffer; bytesPerValue is 2 or 4. */
GLAPI GLboolean GLAPIENTRY
OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                     GLint *bytesPerValue, void **buffer);

/* Returns the context's colour buffer and its OSMESA_* format. */
GLAPI GLboolean GLAPIENTRY
OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                     GLint *format, void **buffer);

/* Miscellaneous. -------------------------------------------------------- */

/* Looks up an exported GL or OSMesa entry point by name (NULL if none). */
GLAPI OSMESAproc GLAPIENTRY
OSMesaGetProcAddress(const char *funcName);

/* Enables or disables clamping of colours to [0,1] (off by default). */
GLAPI void GLAPIENTRY
OSMesaColorClamp(GLboolean enable);

/* Enables a named post-processing filter before the first MakeCurrent. */
GLAPI void GLAPIENTRY
OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                  unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
