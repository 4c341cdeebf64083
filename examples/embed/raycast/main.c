/* A C99 ray caster over a csgc kernel: 8 rays at a time through the
 * ray-segment entry point, each with the interval bisection of csgc's
 * docs/rendering.md (drop a segment whose enclosure excludes 0, hit at the
 * midpoint of one shorter than eps, cap at max_steps), Lambert shading from
 * the kernel's gradient and material table, a PNG through libpng.
 * Usage: raycast OUT.png [SIZE]                                          */
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

#include "raycast_model.hpp"

enum { LANES = CSG_KERNEL_LANES, STACK = 128, MAX_STEPS = 20000 };
static const double kEps = 1.0 / 65536;

typedef struct { double a, b; } Segment;
typedef struct {
  Segment stack[STACK];
  int depth, steps;
  double hit; /* the depth of the hit, or -1 for a miss */
} Ray;

static void normalize3(double v[3]) {
  double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  v[0] /= n, v[1] /= n, v[2] /= n;
}

/* The ray's parameter range inside the scene's bounds (slab test); 0 when it misses them. */
static int clip(const csg_kernel* k, const double o[3], const double d[3], Segment* s) {
  double t0 = 0, t1 = INFINITY;
  for (int i = 0; i < 3; ++i) {
    double inv = 1.0 / d[i];
    double ta = (k->bounds_lo[i] - o[i]) * inv, tb = (k->bounds_hi[i] - o[i]) * inv;
    if (ta > tb) { double s2 = ta; ta = tb; tb = s2; }
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
  }
  s->a = t0, s->b = t1;
  return t0 <= t1;
}

/* One step of the bisection for a ray whose segment enclosure is [lo, hi]. */
static void step(Ray* r, double lo, double hi) {
  Segment s = r->stack[--r->depth];
  double m = 0.5 * (s.a + s.b);
  ++r->steps;
  if (lo > 0 || hi < 0) { /* 0 not in F (an empty box too); NaN never drops */
    if (r->depth == 0) r->hit = -1;
    return;
  }
  if (s.b - s.a <= kEps || m == s.a || m == s.b || r->steps >= MAX_STEPS || r->depth + 2 > STACK) {
    r->hit = m; /* the cap and a full stack answer a hit: conservative */
    r->depth = 0;
    return;
  }
  r->stack[r->depth++] = (Segment){m, s.b};
  r->stack[r->depth++] = (Segment){s.a, m};
}

static int write_png(const char* path, const unsigned char* rgb, int size) {
  FILE* f = fopen(path, "wb");
  if (!f) return 0;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fclose(f);
    return 0;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, (png_uint_32)size, (png_uint_32)size, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int j = 0; j < size; ++j) png_write_row(png, (png_const_bytep)(rgb + 3 * (size_t)j * (size_t)size));
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  return fclose(f) == 0;
}

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    fprintf(stderr, "usage: raycast OUT.png [SIZE]\n");
    return 2;
  }
  const int size = argc == 3 ? atoi(argv[2]) : 256;
  if (size < 8 || size > 8192) {
    fprintf(stderr, "raycast: SIZE must be 8 to 8192\n");
    return 2;
  }
  const csg_kernel* k = csg_kernel_raycast_model();
  double params[64];
  if (k->param_count > 64) return 1;
  for (size_t i = 0; i < k->param_count; ++i) params[i] = k->params[i].default_value;

  /* The default camera of docs/rendering.md: from (0.9, 0.7, 1.6), fov 40. */
  double c[3], half = 0, eye[3], fwd[3] = {-0.9, -0.7, -1.6}, up[3] = {0, 1, 0}, right[3], up2[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = 0.5 * (k->bounds_lo[i] + k->bounds_hi[i]);
    half += 0.25 * (k->bounds_hi[i] - k->bounds_lo[i]) * (k->bounds_hi[i] - k->bounds_lo[i]);
  }
  const double tan_half = tan(20.0 * 3.14159265358979323846 / 180.0), dist = sqrt(half) / sin(atan(tan_half));
  normalize3(fwd);
  for (int i = 0; i < 3; ++i) eye[i] = c[i] - dist * fwd[i];
  right[0] = fwd[1] * up[2] - fwd[2] * up[1], right[1] = fwd[2] * up[0] - fwd[0] * up[2],
  right[2] = fwd[0] * up[1] - fwd[1] * up[0];
  normalize3(right);
  up2[0] = right[1] * fwd[2] - right[2] * fwd[1], up2[1] = right[2] * fwd[0] - right[0] * fwd[2],
  up2[2] = right[0] * fwd[1] - right[1] * fwd[0];

  unsigned char* rgb = calloc((size_t)size * (size_t)size * 3, 1);
  Ray* rays = malloc(sizeof(Ray) * LANES);
  if (!rgb || !rays) return 1;
  for (int first = 0; first < size * size; first += LANES) {
    double dir[LANES][3];
    int live = 0;
    for (int l = 0; l < LANES; ++l) {
      int p = first + l, i = p % size, j = p / size;
      double px = (2 * (i + 0.5) / size - 1) * tan_half, py = (1 - 2 * (j + 0.5) / size) * tan_half;
      for (int a = 0; a < 3; ++a) dir[l][a] = fwd[a] + px * right[a] + py * up2[a];
      normalize3(dir[l]);
      rays[l].depth = rays[l].steps = 0;
      rays[l].hit = -1;
      if (p < size * size && clip(k, eye, dir[l], &rays[l].stack[0])) rays[l].depth = 1, ++live;
    }
    double ox[LANES], oy[LANES], oz[LANES], dx[LANES], dy[LANES], dz[LANES], t0[LANES], t1[LANES], lo[LANES],
        hi[LANES];
    for (int l = 0; l < LANES; ++l)
      ox[l] = eye[0], oy[l] = eye[1], oz[l] = eye[2], dx[l] = dir[l][0], dy[l] = dir[l][1], dz[l] = dir[l][2];
    while (live > 0) {
      for (int l = 0; l < LANES; ++l) {
        Segment s = rays[l].depth > 0 ? rays[l].stack[rays[l].depth - 1] : (Segment){0, 0};
        t0[l] = s.a, t1[l] = s.b;
      }
      k->segments8_d(ox, oy, oz, dx, dy, dz, t0, t1, 0.0, params, lo, hi);
      live = 0;
      for (int l = 0; l < LANES; ++l) {
        if (rays[l].depth > 0) step(&rays[l], lo[l], hi[l]);
        live += rays[l].depth > 0;
      }
    }
    for (int l = 0; l < LANES && first + l < size * size; ++l) {
      unsigned char* px = rgb + 3 * (size_t)(first + l);
      if (rays[l].hit < 0) continue;
      double x = eye[0] + rays[l].hit * dir[l][0], y = eye[1] + rays[l].hit * dir[l][1],
             z = eye[2] + rays[l].hit * dir[l][2], v, g[3], m;
      k->gradients_d(1, &x, &y, &z, 0.0, params, &v, &g[0], &g[1], &g[2]);
      k->materials_d(1, &x, &y, &z, 0.0, params, &m);
      normalize3(g);
      double lambert = fabs(g[0] * fwd[0] + g[1] * fwd[1] + g[2] * fwd[2]);
      if (!(lambert == lambert)) lambert = 1; /* a NaN gradient: flat */
      size_t id = m >= 0 && m < (double)k->material_count ? (size_t)m : 0;
      for (int a = 0; a < 3; ++a) px[a] = (unsigned char)(255 * (0.15 + 0.85 * lambert) * k->materials[id].color[a]);
    }
  }
  free(rays);
  int ok = write_png(argv[1], rgb, size);
  free(rgb);
  if (!ok) {
    fprintf(stderr, "raycast: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
