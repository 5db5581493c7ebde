/* bifa/bifa.h: Bifa's embedding API (issue 15), plain C99, so that C, C++,
 * Python (ctypes, cffi), Java (JNA, Panama) or Rust (bindgen) front-ends can
 * run a style pack without Bifa's C++ headers. docs/embedding.md.
 *
 * What it does: opens a style pack (a bifa-pack/2 folder or .zip, a legacy
 * bifa-style-pack/1 folder or bifa-pack/1 bundle), verified first exactly as
 * `bifa pack verify` does; takes one character's trajectories; returns
 * phase 1 (each stroke's standard name and which namer gave it), phase 2
 * (each segment's code, style and the rule that chose it) and renders the
 * elliptic brush's outline as SVG path text and as an 8-bit bitmap. The
 * answers are those of `bifa infer` and `bifa render` for the same input.
 *
 * Coordinates: the 400 x 400 copybook frame, y down (seed 000 §3.1). A
 * rendering of `size` px scales that frame by size / 400.
 *
 * Errors: every function that can fail returns a bifa_error by value: a
 * status (BIFA_OK or a bifa_status) and a NUL-terminated UTF-8 message. On
 * failure the out-pointer is set to NULL and nothing is left to free. There
 * is no global error state and no errno; no C++ exception crosses this
 * header (an unexpected one, such as out of memory, is BIFA_ERROR_INTERNAL).
 * The library never prints.
 *
 * Ownership: every pointer the library hands out belongs to the library
 * object it came from, and is freed only with that object's *_free / close
 * function (named at each type). Strings and arrays inside a result live as
 * long as the result. The library never keeps a pointer it was given: input
 * arrays may be freed as soon as the call returns. Every *_free accepts NULL.
 *
 * Threads: a bifa_pack (it holds a CLIPS rule session) is used by one thread
 * at a time; use one pack per thread to run in parallel. CLIPS 6.30 keeps a
 * process-wide list of environments, so open and close packs from one
 * thread, or serialise those two calls. Results (bifa_character,
 * bifa_rendering, bifa_traces) are immutable: any number of threads may read
 * them, and bifa_render may run on them concurrently.
 */
#ifndef BIFA_BIFA_H
#define BIFA_BIFA_H

#include <stddef.h>

#if defined(_WIN32)
#  if defined(BIFA_EMBED_BUILDING)
#    define BIFA_API __declspec(dllexport)
#  else
#    define BIFA_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__)
#  define BIFA_API __attribute__((visibility("default")))
#else
#  define BIFA_API
#endif

/* The version of this header's contract. It changes whenever a declaration
 * below changes incompatibly; compare it with bifa_version() at run time. */
#define BIFA_API_VERSION 1

#ifdef __cplusplus
extern "C" {
#endif

/* ---- versions and errors ------------------------------------------------ */

/* The BIFA_API_VERSION the library was built with. */
BIFA_API int bifa_version(void);
/* Bifa's release, e.g. "0.1.0". Static storage: never freed. */
BIFA_API const char* bifa_version_string(void);

typedef enum bifa_status {
  BIFA_OK = 0,
  BIFA_ERROR_ARGUMENT = 1,   /* a NULL pointer or a count out of range */
  BIFA_ERROR_PACK = 2,       /* the pack cannot be read, or verification refused it */
  BIFA_ERROR_TRAJECTORY = 3, /* bad input points: NaN or infinite, fewer than 2, an unknown stated name */
  BIFA_ERROR_RENDER = 4,     /* the brush cannot draw: a size <= 0 */
  BIFA_ERROR_TRACES = 5,     /* a bifa-traces/1 file that cannot be read */
  BIFA_ERROR_INTERNAL = 70   /* a bug or out of memory; the objects passed in are unchanged */
} bifa_status;

#define BIFA_MESSAGE_SIZE 1024

/* Returned by value. `message` is "" when status is BIFA_OK; otherwise each
 * error diagnostic on a line, "code: message (where)", cut at a UTF-8
 * character boundary to fit. */
typedef struct bifa_error {
  int status; /* a bifa_status */
  char message[BIFA_MESSAGE_SIZE];
} bifa_error;

/* ---- packs -------------------------------------------------------------- */

/* A verified style pack with its rule session, phase-1 namer and brush.
 * Opaque. Open with bifa_open, free with bifa_close. */
typedef struct bifa_pack bifa_pack;

/* Reads `path` (a folder, a .zip, or a bifa-pack/1 .json bundle), verifies
 * it as `bifa pack verify` does (checksums, manifest, rules against the
 * allowlist, a probe run under a firing limit, a profile per style) and
 * builds the pipeline. A refused pack gives BIFA_ERROR_PACK with the
 * verification's errors, and *out == NULL. Writes nothing anywhere. */
BIFA_API bifa_error bifa_open(const char* path, bifa_pack** out);
/* Frees the pack. Results made with it stay valid. NULL is allowed. */
BIFA_API void bifa_close(bifa_pack* pack);
/* The pack's name (manifest "name"). Owned by the pack. */
BIFA_API const char* bifa_pack_name(const bifa_pack* pack);
/* Verification's warnings and notes (e.g. "pack.migrated"), one a line;
 * "" when none. Owned by the pack. */
BIFA_API const char* bifa_pack_diagnostics(const bifa_pack* pack);

/* ---- input -------------------------------------------------------------- */

typedef struct bifa_point {
  double x, y; /* px, 400 frame, y down; finite */
} bifa_point;

/* One traced stroke, in writing order. Borrowed: the library copies it. */
typedef struct bifa_trajectory {
  const bifa_point* points; /* point_count >= 2 points */
  size_t point_count;
  const double* pressure;   /* NULL, or point_count finite values (0..1) */
  const char* name;         /* NULL, or the standard name an expert stated (UTF-8, "横"): phase 1 takes it */
} bifa_trajectory;

/* ---- phases 1 and 2 ----------------------------------------------------- */

typedef struct bifa_stroke {
  const char* name;     /* phase 1's standard name, UTF-8, e.g. "横折钩" */
  const char* named_by; /* "learned", "hand-rules", "stated", "context", "hand-rules-tiebreak" */
  double confidence;    /* the namer's probability of `name`, 0..1 */
  size_t first_segment; /* index into bifa_character.segments */
  size_t segment_count;
} bifa_stroke;

typedef struct bifa_segment {
  size_t stroke;     /* index of the trajectory it comes from */
  const char* code;  /* phase-1 base code, e.g. "A1" */
  const char* style; /* phase-2 style code, e.g. "A1b"; equals `code` when fallback */
  const char* rule;  /* the rule(s) that chose it, e.g. "r12" or "r3+r7"; "" when none */
  int fallback;      /* 1: no single style concluded (no rule, or conflicting rules) */
} bifa_segment;

struct bifa_character_priv;

/* One character after phases 1 and 2. Made by bifa_style, freed with
 * bifa_character_free; every pointer inside lives as long as it does, and
 * it outlives the pack that made it. */
typedef struct bifa_character {
  const bifa_stroke* strokes; /* one per input trajectory, input order */
  size_t stroke_count;
  const bifa_segment* segments; /* writing order */
  size_t segment_count;
  const char* diagnostics;  /* warnings and notes, one a line; "" when none */
  struct bifa_character_priv* priv; /* the library's; do not touch */
} bifa_character;

/* Phases 1 and 2 on one character's trajectories. Bad input (see
 * bifa_trajectory) gives BIFA_ERROR_TRAJECTORY naming the stroke and point;
 * so do strokes phase 1 rejects. The pack is used (one thread at a time)
 * but not changed. */
BIFA_API bifa_error bifa_style(bifa_pack* pack, const bifa_trajectory* strokes, size_t stroke_count,
                               bifa_character** out);
BIFA_API void bifa_character_free(bifa_character* character);

/* ---- the brush ---------------------------------------------------------- */

struct bifa_rendering_priv;

/* Made by bifa_render, freed with bifa_rendering_free. */
typedef struct bifa_rendering {
  int size;                     /* side in px */
  const unsigned char* pixels;  /* size * size ink values, row-major, 0 none .. 255 full */
  const char* const* paths;     /* per segment (bifa_character order) its outline as SVG path data
                                   ("M x y L ... Z", px of the size x size frame, fill-rule nonzero) */
  size_t path_count;            /* == the character's segment_count */
  const char* svg;              /* the whole SVG document, a <path> per segment with its metadata */
  struct bifa_rendering_priv* priv;
} bifa_rendering;

/* Draws the character with its pack's brush (profiles and sample strokes)
 * at size x size px; sizes above 8192 are clamped to 8192. size <= 0 gives
 * BIFA_ERROR_RENDER. */
BIFA_API bifa_error bifa_render(const bifa_character* character, int size, bifa_rendering** out);
BIFA_API void bifa_rendering_free(bifa_rendering* rendering);

/* ---- bifa-traces/1 files (docs/formats.md) ------------------------------ */

typedef struct bifa_traced_character {
  const char* id; /* the file's opaque label */
  const bifa_trajectory* strokes; /* points already scaled to the 400 frame */
  size_t stroke_count;
} bifa_traced_character;

struct bifa_traces_priv;

/* Made by bifa_traces_read, freed with bifa_traces_free; the trajectories
 * can be passed to bifa_style as they are. */
typedef struct bifa_traces {
  const bifa_traced_character* characters;
  size_t character_count;
  struct bifa_traces_priv* priv;
} bifa_traces;

/* Reads a bifa-traces/1 file with Bifa's own reader and limits (as `bifa
 * infer traces.json` does). Any error in it gives BIFA_ERROR_TRACES. */
BIFA_API bifa_error bifa_traces_read(const char* path, bifa_traces** out);
BIFA_API void bifa_traces_free(bifa_traces* traces);

#ifdef __cplusplus
}
#endif

#endif /* BIFA_BIFA_H */
