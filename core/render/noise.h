// POV-Ray 3.7's solid noise, the generator behind its turbulence and noise patterns (bozo,
// granite, wood and marble turbulence, ...): a lattice noise whose lattice values come from a
// fixed table of 267 random numbers and a 4096-entry permutation drawn with a 32-bit linear
// congruential generator (multiplier 1812433253, increment 12345), as POV-Ray 3.7 documents and
// draws them; noise_generator 3 is Perlin's gradient noise over 2048 random unit gradients
// drawn with the same generator. Values match a live POV-Ray 3.7 at points
// (tests/importers/pov_pattern_test.cpp).
#pragma once

#include "core/math/vecmath.h"

namespace zs {

// POV-Ray's noise_generator: 1 the original noise, 2 range-corrected (POV-Ray 3.7's default),
// 3 Perlin's improved noise.
inline constexpr int kDefaultNoiseGenerator = 2;

// POV-Ray's lattice hash of three integers (its Hash3d, over the noise's permutation): in
// [0, 4096).
int Hash3(int a, int b, int c);

// POV-Ray's table of 32768 pattern random numbers in [0, 1) (the first outputs of the 32-bit
// Mersenne twister with its default seed, divided by 2^32), indexed modulo its size; cells and
// crackle read it at hashes of their lattice cells.
double PatternRandom(size_t index);

// Noise at p, in [0, 1].
double Noise(const Point3 &p, int generator = kDefaultNoiseGenerator);
// The vector-valued noise (POV-Ray's DNoise), each component in about [-1, 1].
Vec3 DNoise(const Point3 &p);

// Turbulence parameters: POV-Ray keeps omega and lambda in single precision.
struct TurbulenceParams {
    int octaves = 6;
    float omega = 0.5f, lambda = 2.0f;
};
// Sum of octaves of Noise (POV-Ray's Turbulence).
double Turbulence(const Point3 &p, const TurbulenceParams &t, int generator);
// Sum of octaves of DNoise (POV-Ray's DTurbulence).
Vec3 DTurbulence(const Point3 &p, const TurbulenceParams &t);

}  // namespace zs
