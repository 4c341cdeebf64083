// Hit records and shading (docs/rendering.md). Uses the generated
// surface_point / material_point and the baked material arrays.

//@ fn env
vec3 env(vec3 d) {
  return mix(vec3(0.92, 0.93, 0.96), vec3(0.38, 0.52, 0.78), clamp(0.5 + 0.5 * d.y, 0.0, 1.0));
}

//@ fn light_dir
vec3 light_dir() { return normalize(-0.35 * u_right + 0.6 * u_up - 0.7 * u_forward); }

//@ fn hit_normal
// Central differences of the surface field, facing the ray; -d when the
// gradient vanishes or is not finite. A loop keeps surface_point inlined twice.
vec3 hit_normal(vec3 p, vec3 d) {
  vec3 g;
  for (int i = 0; i < 3; i++) {
    vec3 e = vec3(0.0);
    e[i] = NORMAL_H;
    g[i] = surface_point(p + e) - surface_point(p - e);
  }
  float l = length(g);
  vec3 n = (l > 0.0 && !isinf(l)) ? g / l : -d;
  return dot(n, d) > 0.0 ? -n : n;
}

//@ fn material_at
int material_at(vec3 p) {
  float m = material_point(p);
  // A NaN or out-of-range id falls back to the default material, as on the CPU.
  float r = round(m);
  return (m == m && r >= 0.0 && r <= float(NUM_MATERIALS - 1)) ? int(r) : 0;
}

//@ fn vis_none
float vis_at(vec3 p, vec3 n) { return 1.0; }

//@ fn shade_local requires light_dir
// Blinn-Phong with the directional light; vis_at (emitted before) says
// whether the light reaches p.
vec3 shade_local(vec3 p, vec3 d, vec3 n, int m) {
  vec3 L = light_dir();
  float vis = vis_at(p, n);
  vec3 H = normalize(L - d);
  return MAT_COLOR[m] * (0.12 + 0.88 * max(dot(n, L), 0.0) * vis)
       + MAT_SPECULAR[m] * pow(max(dot(n, H), 0.0), MAT_SHININESS[m]) * vis;
}

//@ fn shade_env requires shade_local env
// Without traced reflections a reflective material mixes in the environment.
vec3 shade_hit(vec3 p, vec3 d, vec3 n, int m) {
  vec3 c = shade_local(p, d, n, m);
  float r = MAT_REFLECT[m];
  return r > 0.0 ? mix(c, env(reflect(d, n)), r) : c;
}
