// The fragment entry. One loop casts every ray of the pixel in the order a
// nested renderer would: the camera ray (and, with transparency, up to 8
// layers behind it), each hit's shadow ray (with shadows), each hit's
// reflection chain (with reflections). So cast_ray, and with it the field,
// is compiled once, as are hit_normal and material_at (llvmpipe inlines a
// function at every call site). The scene part defines CSG_SHADOWS,
// CSG_REFLECTIONS and CSG_TRANSPARENCY (0 or 1).
//
// Shading a hit (p, d, n, m) is a chain: shade_local (after its shadow ray),
// then either the end (no reflections: the environment mixed in by the
// material's reflect; or u_reflections bounces done) or a reflection ray
// whose hit is shaded next with what the earlier ones pass on (w). Each
// bounce keeps (1 - r) of its local color; a material without its own
// reflect reflects 0.3 when reflections are traced. A finished chain is the
// layer's color; the next layer starts just past the camera hit.
const int RAY_CAMERA = 0, RAY_SHADOW = 1, RAY_REFLECT = 2;
const int MAX_LAYERS = 8, MAX_BOUNCES = 64;

void main() {
  vec3 o0 = camera_origin(), d0 = camera_dir();
  o_color = vec4(env(d0), 0.0);
  o_normal_depth = vec4(0.0, 0.0, 0.0, INF);
  o_material = -1.0;
  o_steps = 0.0;
  // The next ray.
  int kind = RAY_CAMERA;
  vec3 ro = o0, rd = d0;
  float rtmin = 0.0, reps = u_eps;
  // The hit being shaded and its chain.
  vec3 p = vec3(0.0), d = d0, n = vec3(0.0);
  int m = 0;
  vec3 acc = vec3(0.0);
  float w = 1.0;
  int bounce = 0;
  // The layers: their sum, what the camera ray passes on, the camera hit.
  vec3 layers = vec3(0.0);
  float keep = 1.0, t_camera = 0.0, alpha = 1.0;
  int layer = 0;
  bool any = false, chain_open = false;
  for (;;) {
    Hit h = cast_ray(ro, rd, rtmin, reps, kind == RAY_CAMERA && layer == 0 && u_open_bounds == 0);
    if (kind == RAY_CAMERA && layer == 0) o_steps = float(h.steps);
    float vis = 1.0;
    bool ended = false;  // the chain's color is final in acc
    if (kind == RAY_SHADOW) {
      vis = h.hit ? 0.0 : 1.0;
    } else if (kind == RAY_CAMERA && !h.hit) {
      break;  // nothing (more) along the camera ray
    } else if (!h.hit) {
      acc += w * env(rd);  // a reflection ray that leaves
      ended = true;
    } else {
      p = ro + h.t * rd;
      d = rd;
      if (kind == RAY_REFLECT && ++bounce >= MAX_BOUNCES) ended = true;
    }
    if (!ended && kind != RAY_SHADOW) {
      n = h.face != vec3(0.0) ? h.face : hit_normal(p, d);
      m = material_at(p);
      if (kind == RAY_CAMERA) {
        if (layer == 0) {
          o_normal_depth = vec4(n, h.t);
          o_material = float(m);
          any = true;
        }
        t_camera = h.t;
#if CSG_TRANSPARENCY
        alpha = clamp(1.0 - (MAT_TRANSPARENCY[m] > 0.0 ? MAT_TRANSPARENCY[m] : u_transparency), 0.0, 1.0);
#endif
        acc = vec3(0.0);
        w = 1.0;
        bounce = 0;
        chain_open = true;
      }
#if CSG_SHADOWS
      kind = RAY_SHADOW;
      ro = p + 2.0 * u_shadow_eps * n;
      rd = light_dir();
      rtmin = 0.0;
      reps = u_shadow_eps;
      continue;
#endif
    }
    if (!ended) {
      vec3 c = shade_local(p, d, n, m, vis);
#if CSG_REFLECTIONS
      float r = MAT_REFLECT[m] > 0.0 ? MAT_REFLECT[m] : 0.3;
      vec3 rr = reflect(d, n);
      if (bounce >= u_reflections) {
        acc += w * mix(c, env(rr), r);
        ended = true;
      } else {
        acc += w * (1.0 - r) * c;
        w *= r;
        kind = RAY_REFLECT;
        ro = p + 2.0 * u_eps * n;
        rd = rr;
        rtmin = 0.0;
        reps = u_eps;
        continue;
      }
#else
      float r = MAT_REFLECT[m];
      acc = r > 0.0 ? mix(c, env(reflect(d, n)), r) : c;
      ended = true;
#endif
    }
    // The chain is done: acc is the layer's color.
    chain_open = false;
#if CSG_TRANSPARENCY
    layers += keep * alpha * acc;
    keep *= 1.0 - alpha;
    if (keep <= 0.0 || ++layer >= MAX_LAYERS) break;
    kind = RAY_CAMERA;
    ro = o0;
    rd = d0;
    rtmin = t_camera + 2.0 * u_eps;
    reps = u_eps;
#else
    break;
#endif
  }
#if CSG_TRANSPARENCY
  // A chain a driver's loop limit cut short still counts with what it has.
  if (chain_open) {
    layers += keep * alpha * acc;
    keep *= 1.0 - alpha;
  }
  o_color = vec4(layers + keep * env(d0), any ? 1.0 : 0.0);
#else
  if (any) o_color = vec4(acc, 1.0);
#endif
}
