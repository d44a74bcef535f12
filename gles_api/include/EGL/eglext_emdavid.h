/* EGL_EMDAVID_frame_stats: a private extension for the project's tools.
 *
 * eglGetProcAddress("eglQueryFrameStatsEMDAVID") returns a function that
 * fills EGLFrameStatsEMDAVID with the figures of the last frame ended by
 * eglSwapBuffers on the surface: the device's performance counters (reset at
 * every swap, so they cover exactly one frame), the driver's counters for the
 * same frame, and the device clock the cycle counter counts. Before the first
 * swap all figures are 0 and frame_index is 0.
 *
 * Plain C so that tools, the tracer and applications can use it alike.
 */
#ifndef EGLEXT_EMDAVID_H
#define EGLEXT_EMDAVID_H

#include <EGL/egl.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Indices into EGLFrameStatsEMDAVID.counters: the order of
 * hw::emdavid::Counter (hw_regs/emdavid.toml), checked at compile time. */
enum {
  EGL_EMDAVID_COUNTER_CYCLES = 0,           /* device clock cycles while busy */
  EGL_EMDAVID_COUNTER_STALL_CYCLES = 1,     /* cycles lost waiting on DRAM */
  EGL_EMDAVID_COUNTER_TRIANGLES_IN = 2,     /* triangles read from vertex buffers */
  EGL_EMDAVID_COUNTER_TRIANGLES_CULLED = 3, /* culled (face or zero area) */
  EGL_EMDAVID_COUNTER_TRIANGLES_DRAWN = 4,  /* reached span generation */
  EGL_EMDAVID_COUNTER_FRAGMENTS = 5,        /* generated inside triangles */
  EGL_EMDAVID_COUNTER_FRAGMENTS_PASSED = 6, /* written, all tests passed */
  EGL_EMDAVID_COUNTER_TEXELS = 7,           /* texels fetched (bilinear = 4) */
  EGL_EMDAVID_COUNTER_TCACHE_HITS = 8,
  EGL_EMDAVID_COUNTER_TCACHE_MISSES = 9,
  EGL_EMDAVID_COUNTER_CCACHE_HITS = 10,
  EGL_EMDAVID_COUNTER_CCACHE_MISSES = 11,
  EGL_EMDAVID_COUNTER_ZCACHE_HITS = 12,
  EGL_EMDAVID_COUNTER_ZCACHE_MISSES = 13,
  EGL_EMDAVID_COUNTER_MEM_READ_BYTES = 14,
  EGL_EMDAVID_COUNTER_MEM_WRITE_BYTES = 15,
  EGL_EMDAVID_COUNTER_VERTICES = 16,        /* vertex records read */
  EGL_EMDAVID_COUNTER_STATE_WRITES = 17,    /* state registers written from VBs */
  EGL_EMDAVID_COUNTER_COUNT = 18
};

/* EGLNativeWindowType on the emDavid platform: a head of the board's
 * display (the board has one). eglCreateWindowSurface(dpy, config,
 * EGL_EMDAVID_DISPLAY_HEAD0, attribs) on the default display makes a
 * double-buffered surface of the display's mode (DISPLAY_MODE, 640x480);
 * each eglSwapBuffers flips it onto the head, and the emulated board writes
 * the frame to the sink of its back-end spec (inproc:display=DIR). */
#define EGL_EMDAVID_DISPLAY_HEAD0 ((EGLNativeWindowType)1)

/* Room for counters a later register map adds; counter_count says how many
 * entries are valid. */
#define EGL_EMDAVID_MAX_COUNTERS 32

typedef struct EGLFrameStatsEMDAVID {
  uint64_t frame_index;        /* swaps on this display so far; 0 = no frame yet */
  uint32_t counter_count;      /* valid entries of counters */
  uint32_t reserved;
  uint64_t counters[EGL_EMDAVID_MAX_COUNTERS];
  /* Driver counters for the same frame. */
  uint64_t vbs_submitted;      /* vertex buffers rung in */
  uint64_t vb_bytes;           /* bytes of those vertex buffers */
  uint64_t triangles_sent;     /* triangles handed to the driver */
  uint64_t state_writes;       /* state-register words the driver sent */
  uint64_t state_writes_saved; /* words skipped by dirty tracking (value unchanged) */
  uint64_t dropped_triangles;  /* triangles the driver refused (non-finite vertices) */
  /* T&L figures for the same frame. */
  uint64_t vertices_transformed;
  uint64_t vertex_references;  /* vertices the triangles named; / transformed = reuse */
  uint64_t triangles_clipped;
  uint64_t triangles_rejected; /* outside the frustum or non-finite */
  uint64_t triangles_culled;   /* culled by face before packing (not sent to the device) */
  double clock_hz;             /* device clock (board CLOCK_HZ register) */
} EGLFrameStatsEMDAVID;

typedef EGLBoolean (*PFNEGLQUERYFRAMESTATSEMDAVIDPROC)(EGLDisplay dpy, EGLSurface surface,
                                                        EGLFrameStatsEMDAVID* stats);
#ifdef EGL_EGLEXT_PROTOTYPES
/* Also exported by libEGL.so.1, for programs that link it directly. */
EGLAPI EGLBoolean EGLAPIENTRY eglQueryFrameStatsEMDAVID (EGLDisplay dpy, EGLSurface surface, EGLFrameStatsEMDAVID *stats);
#endif

#ifdef __cplusplus
}
#endif

#endif /* EGLEXT_EMDAVID_H */
