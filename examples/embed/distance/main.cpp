// Reads points "x y z" from standard input, one per line, and prints for each
// the field value, its gradient and the material name: a collision query
// (value < 0: inside) in a few lines over the kernel's descriptor.
// Usage: distance [NAME=VALUE...]   (param values; defaults otherwise)
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "distance_model.hpp"

int main(int argc, char** argv) {
  const csg_kernel* k = csg_kernel_distance_model();
  std::vector<double> params;
  for (std::size_t i = 0; i < k->param_count; ++i) params.push_back(k->params[i].default_value);
  for (int a = 1; a < argc; ++a) {
    const char* eq = std::strchr(argv[a], '=');
    std::size_t i = 0;
    while (eq && i < k->param_count && std::string(argv[a], static_cast<std::size_t>(eq - argv[a])) != k->params[i].name) ++i;
    if (!eq || i == k->param_count) {
      std::fprintf(stderr, "distance: '%s' is not NAME=VALUE for a param of scene %s\n", argv[a], k->scene_name);
      return 2;
    }
    params[i] = std::strtod(eq + 1, nullptr);
  }
  if (k->check_inputs(0.0, params.data(), params.size()) != CSG_OK) {
    std::fprintf(stderr, "distance: a param value is outside its declared range\n");
    return 2;
  }
  std::string line;
  for (int n = 1; std::getline(std::cin, line); ++n) {
    std::istringstream in(line);
    double x, y, z;
    if (!(in >> x >> y >> z)) {
      std::fprintf(stderr, "distance: line %d: expected three numbers 'x y z'\n", n);
      return 1;
    }
    double v, gx, gy, gz, m;
    k->gradients_d(1, &x, &y, &z, 0.0, params.data(), &v, &gx, &gy, &gz);
    k->materials_d(1, &x, &y, &z, 0.0, params.data(), &m);
    const std::size_t id = m >= 0 && m < static_cast<double>(k->material_count) ? static_cast<std::size_t>(m) : 0;
    std::printf("%.17g %.17g %.17g %.17g %s\n", v, gx, gy, gz, k->materials[id].name);
  }
  return 0;
}
