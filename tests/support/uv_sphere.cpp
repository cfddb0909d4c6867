// A UV sphere as a mesh (uv_sphere.hpp).
#include "tests/support/uv_sphere.hpp"

#include <cmath>
#include <cstdint>

namespace hillray::testing_support {

MeshData uvSphere(int slices, int stacks, bool smooth) {
  MeshData m;
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= stacks; ++j) {
    const double theta = pi * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double phi = 2 * pi * i / slices;
      m.positions.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    }
  }
  if (smooth) m.normals = m.positions;
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = j * slices + i, b = j * slices + (i + 1) % slices, c = a + slices, d = b + slices;
      const auto n = [&](std::uint32_t v) { return smooth ? std::int32_t(v) : -1; };
      if (j > 0) m.triangles.push_back({{a, b, d}, {n(a), n(b), n(d)}});
      if (j < stacks - 1) m.triangles.push_back({{a, d, c}, {n(a), n(d), n(c)}});
    }
  return m;
}

}  // namespace hillray::testing_support
