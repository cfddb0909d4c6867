// The lattice noise as render/textures/noise.cpp computed it before its pairs of corners were
// taken two at a time in SSE2 registers (one corner at a time, in plain double arithmetic):
// kept as the reference the faster code is compared with bit for bit (noise_test.cpp). And
// turbulence as render/textures/turbulence.cpp computed it before it took its octaves' noises
// at once (noise_lanes.hpp): one octave after another, each its own noise call.
#include "tests/render/textures/noise_reference.hpp"

#include <algorithm>
#include <limits>

#include "render/textures/noise_lattice.hpp"
#include "render/textures/turbulence.hpp"

namespace hillray::noise_reference {
namespace {

// POV-Ray offsets lattice coordinates by 10000 before wrapping them into the hash's period,
// so that small negative coordinates need no special case.
constexpr unsigned latticeCoordinateOffset = 10000;
// POV-Ray's floor for negative coordinates, (int)(x - (1 - 1e-10)): a coordinate less than
// 1e-10 below an integer counts to the cell above it, its offset in the cell then a hair
// below 0. Kept, as it decides which cell's corners are blended there (the blend is continuous
// across cells, so this moves values by rounding errors only, but it moves them).
constexpr double negativeCellTolerance = 1e-10;
// The raw blend's range as POV-Ray's authors measured it, and the scale they map it to [0, 1]
// with (their numbers; 0.48985582 is about 1 / (1.05242 + 0.988997)).
constexpr double rawNoiseLowest = 1.05242;
constexpr double rawNoiseToUnit = 0.48985582;

// C's (int) conversion as x86-64 performs it (cvttsd2si): truncation toward zero, and INT_MIN
// for values outside int's range or NaN, which is what POV-Ray computes for coordinates past
// +-2^31 (written out here instead of relying on undefined behaviour).
int truncateToInt(double x) {
  if (x > -2147483649.0 && x < 2147483648.0) return static_cast<int>(x);
  return std::numeric_limits<int>::min();
}

// p's place along one axis: its cell's lower lattice coordinate (wrapped), its offsets from
// the cell's two sides, and the smooth weight of the upper side and its complement.
struct LatticeAxis {
  int index;
  double below;  // p - lower side, in [0, 1)
  double above;  // p - upper side = below - 1
  double upperWeight;
  double lowerWeight;
};

LatticeAxis latticeAxis(double x) {
  const int cell = x >= 0.0 ? truncateToInt(x) : truncateToInt(x - (1.0 - negativeCellTolerance));
  LatticeAxis axis;
  // Unsigned: the offset wraps as POV-Ray's int arithmetic does on this machine.
  axis.index = static_cast<int>((static_cast<unsigned>(cell) + latticeCoordinateOffset) &
                                (noiseHashPeriod - 1));
  axis.below = x - cell;
  axis.above = axis.below - 1;
  axis.upperWeight = axis.below * axis.below * (3.0 - 2.0 * axis.below);
  axis.lowerWeight = 1 - axis.upperWeight;
  return axis;
}

// The hash of a lattice column (x, y), then the table slot of the point (x, y, z) on it.
int columnHash(int x, int y) { return noiseHash[noiseHash[x] ^ y]; }
int latticeSlot(int columnHash, int z) { return noiseHash[columnHash ^ z] & 0xFF; }

// One lattice point's linear function at offsets (dx, dy, dz) from it, weighted: table entries
// from `slot` on are its offset (halved) and gradient.
double cornerTerm(int slot, double weight, double dx, double dy, double dz) {
  const auto& v = noiseLatticeValues;
  return weight * (v[slot] * 0.5 + v[slot + 1] * dx + v[slot + 2] * dy + v[slot + 3] * dz);
}

// The cell's corners: the four columns (x, y) around p, each with its blend weight in x and y
// and p's offsets from it.
struct CellColumns {
  LatticeAxis x, y, z;
  int hash[2][2];       // [x side][y side]
  double weight[2][2];  // the columns' weights in x and y
  double dx[2], dy[2], dz[2];
  double zWeight[2];

  explicit CellColumns(const Point3& p)
      : x(latticeAxis(p.x)), y(latticeAxis(p.y)), z(latticeAxis(p.z)) {
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) hash[i][j] = columnHash(x.index + i, y.index + j);
    }
    weight[0][0] = x.lowerWeight * y.lowerWeight;
    weight[1][0] = x.upperWeight * y.lowerWeight;
    weight[0][1] = x.lowerWeight * y.upperWeight;
    weight[1][1] = x.upperWeight * y.upperWeight;
    dx[0] = x.below, dx[1] = x.above;
    dy[0] = y.below, dy[1] = y.above;
    dz[0] = z.below, dz[1] = z.above;
    zWeight[0] = z.lowerWeight, zWeight[1] = z.upperWeight;
  }

  int slot(int i, int j, int k) const { return latticeSlot(hash[i][j], z.index + k); }
  double cornerWeight(int i, int j, int k) const { return weight[i][j] * zWeight[k]; }
};

struct Corner {
  int i, j, k;  // x, y, z side: 0 lower, 1 upper
};

// The orders in which POV-Ray sums the corners (floating-point addition does not commute
// with rounding across eight terms, so the order is part of the function).
constexpr Corner scalarNoiseOrder[8] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                        {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
constexpr Corner vectorNoiseOrder[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                        {0, 1, 1}, {1, 1, 1}, {1, 0, 1}, {0, 0, 1}};
// The vector noise's y and z components read the table four and eight entries on.
constexpr int vectorComponentStride = 4;

}  // namespace

double latticeNoise(const Point3& p) {
  const CellColumns cell(p);
  double sum = 0.0;
  for (const Corner& c : scalarNoiseOrder) {
    sum += cornerTerm(cell.slot(c.i, c.j, c.k), cell.cornerWeight(c.i, c.j, c.k), cell.dx[c.i],
                      cell.dy[c.j], cell.dz[c.k]);
  }
  sum += rawNoiseLowest;
  sum *= rawNoiseToUnit;
  return std::clamp(sum, 0.0, 1.0);
}

Vec3 latticeNoiseVector(const Point3& p) {
  const CellColumns cell(p);
  Vec3 sum(0.0);
  for (const Corner& c : vectorNoiseOrder) {
    const int slot = cell.slot(c.i, c.j, c.k);
    const double weight = cell.cornerWeight(c.i, c.j, c.k);
    for (int axis = 0; axis < 3; ++axis) {
      sum[axis] += cornerTerm(slot + axis * vectorComponentStride, weight, cell.dx[c.i],
                              cell.dy[c.j], cell.dz[c.k]);
    }
  }
  return sum;
}

double turbulence(const Point3& p) {
  double value = std::clamp(2.0 * latticeNoise(p) - 0.5, 0.0, 1.0);
  double frequency = turbulenceLambda;
  double weight = turbulenceOmega;
  for (int octave = 2; octave <= turbulenceOctaves; ++octave) {
    value += weight * (2.0 * latticeNoise(p * frequency) - 0.5);
    frequency *= turbulenceLambda;
    weight *= turbulenceOmega;
  }
  return value;
}

Vec3 turbulenceVector(const Point3& p) {
  Vec3 value = latticeNoiseVector(p);
  double frequency = turbulenceLambda;
  double weight = turbulenceOmega;
  for (int octave = 2; octave <= turbulenceOctaves; ++octave) {
    value += weight * latticeNoiseVector(p * frequency);
    frequency *= turbulenceLambda;
    weight *= turbulenceOmega;
  }
  return value;
}

}  // namespace hillray::noise_reference
