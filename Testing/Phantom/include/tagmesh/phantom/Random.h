#pragma once
// Deterministic random numbers, identical on every platform (std distributions are not):
// splitmix64 for hashing seeds, xoshiro256** for streams, Box-Muller for normals.
#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace tagmesh::phantom {

inline std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline std::uint64_t hashSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0)
{
  return splitmix64(splitmix64(splitmix64(seed) ^ a) ^ b);
}

class Random {
public:
  explicit Random(std::uint64_t seed)
  {
    for (auto& s : s_)
      s = seed = splitmix64(seed);
  }
  std::uint64_t next()
  {
    const std::uint64_t r = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return r;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller; one value per call, no cached state).
  double normal()
  {
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  /// Uniform direction in 3D (rejection from the cube; draws x, y, z in that order).
  Eigen::Vector3d unitVector()
  {
    for (;;) {
      const double x = uniform(-1, 1), y = uniform(-1, 1), z = uniform(-1, 1);
      const double n = std::sqrt(x * x + y * y + z * z);
      if (n > 0.1 && n <= 1)
        return Eigen::Vector3d(x, y, z) / n;
    }
  }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

} // namespace tagmesh::phantom
