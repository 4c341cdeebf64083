// The fragment entry points: one opaque, one with transparency layers.

//@ fn main_opaque requires camera_dir cast_ray hit_normal material_at env
void main() {
  vec3 o = camera_origin(), d = camera_dir();
  Hit h = cast_ray(o, d, 0.0, u_eps);
  o_steps = float(h.steps);
  if (!h.hit) {
    o_color = vec4(env(d), 0.0);
    o_normal_depth = vec4(0.0, 0.0, 0.0, INF);
    o_material = -1.0;
    return;
  }
  vec3 p = o + h.t * d;
  vec3 n = hit_normal(p, d);
  int m = material_at(p);
  o_color = vec4(shade_hit(p, d, n, m), 1.0);
  o_normal_depth = vec4(n, h.t);
  o_material = float(m);
}

//@ fn main_layers requires camera_dir cast_ray hit_normal material_at env
// Up to 8 layers front to back; alpha = 1 - (the material's transparency, or
// u_transparency when it has none); each next ray starts just past the hit.
void main() {
  vec3 o = camera_origin(), d = camera_dir();
  o_normal_depth = vec4(0.0, 0.0, 0.0, INF);
  o_material = -1.0;
  o_steps = 0.0;
  vec3 acc = vec3(0.0);
  float keep = 1.0, tmin = 0.0;
  bool any = false;
  for (int layer = 0; layer < 8; layer++) {
    Hit h = cast_ray(o, d, tmin, u_eps);
    if (layer == 0) o_steps = float(h.steps);
    if (!h.hit) break;
    vec3 p = o + h.t * d;
    vec3 n = hit_normal(p, d);
    int m = material_at(p);
    if (layer == 0) {
      o_normal_depth = vec4(n, h.t);
      o_material = float(m);
      any = true;
    }
    float a = clamp(1.0 - (MAT_TRANSPARENCY[m] > 0.0 ? MAT_TRANSPARENCY[m] : u_transparency), 0.0, 1.0);
    acc += keep * a * shade_hit(p, d, n, m);
    keep *= 1.0 - a;
    tmin = h.t + 2.0 * u_eps;
    if (keep <= 0.0) break;
  }
  o_color = vec4(acc + keep * env(d), any ? 1.0 : 0.0);
}
