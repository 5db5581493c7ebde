/* Runs a Bifa style pack from C through bifa/bifa.h only (docs/embedding.md).
 *   bifa-embed-example <pack> <traces.json> <out-prefix> [size]
 * For each character of a bifa-traces/1 file: phase 1's name of each
 * stroke, each segment's code, style and rule, then the brush's rendering
 * as <out-prefix><i>.pgm (8-bit) and <out-prefix><i>.svg. */
#include <bifa/bifa.h>

#include <stdio.h>
#include <stdlib.h>

static int fail(bifa_error e) {
  fprintf(stderr, "error %d: %s\n", e.status, e.message);
  return 1;
}

static int writeFile(const char* path, const void* bytes, size_t n, const char* header) {
  FILE* f = fopen(path, "wb");
  if (!f) return 0;
  fputs(header, f);
  int ok = fwrite(bytes, 1, n, f) == n;
  return fclose(f) == 0 && ok;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: %s <pack> <traces.json> <out-prefix> [size]\n", argv[0]);
    return 2;
  }
  if (bifa_version() != BIFA_API_VERSION) return fail((bifa_error){BIFA_ERROR_ARGUMENT, "library/header mismatch"});
  int size = argc > 4 ? atoi(argv[4]) : 256;
  bifa_pack* pack = NULL;
  bifa_error e = bifa_open(argv[1], &pack);
  if (e.status != BIFA_OK) return fail(e);
  bifa_traces* traces = NULL;
  e = bifa_traces_read(argv[2], &traces);
  if (e.status != BIFA_OK) {
    bifa_close(pack);
    return fail(e);
  }
  printf("pack %s\n", bifa_pack_name(pack));
  for (size_t i = 0; i < traces->character_count && e.status == BIFA_OK; ++i) {
    const bifa_traced_character* t = &traces->characters[i];
    bifa_character* c = NULL;
    bifa_rendering* r = NULL;
    e = bifa_style(pack, t->strokes, t->stroke_count, &c);
    if (e.status == BIFA_OK) e = bifa_render(c, size, &r);
    if (e.status != BIFA_OK) break;
    printf("character %s\n", t->id);
    for (size_t s = 0; s < c->stroke_count; ++s)
      printf("stroke %zu %s %s\n", s, c->strokes[s].name, c->strokes[s].named_by);
    for (size_t k = 0; k < c->segment_count; ++k) {
      const bifa_segment* g = &c->segments[k];
      /* "-": no single style concluded (no rule, or rules in conflict). */
      printf("segment %zu stroke %zu %s %s %s\n", k, g->stroke, g->code, g->fallback ? "-" : g->style,
             g->fallback || !g->rule[0] ? "-" : g->rule);
    }
    char path[4096], header[64];
    snprintf(header, sizeof header, "P5\n%d %d\n255\n", r->size, r->size);
    snprintf(path, sizeof path, "%s%zu.pgm", argv[3], i);
    int ok = writeFile(path, r->pixels, (size_t)r->size * (size_t)r->size, header);
    snprintf(path, sizeof path, "%s%zu.svg", argv[3], i);
    ok = ok && writeFile(path, "", 0, r->svg);
    bifa_rendering_free(r);
    bifa_character_free(c);
    if (!ok) e = (bifa_error){BIFA_ERROR_ARGUMENT, "cannot write the output files"};
  }
  bifa_traces_free(traces);
  bifa_close(pack);
  return e.status == BIFA_OK ? 0 : fail(e);
}
