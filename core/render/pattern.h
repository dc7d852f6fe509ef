// POV-Ray 3.7's patterns and pigments, as its documentation and renders define them (pattern.cpp,
// pigment.cpp): the value of a pattern at a point in pattern space, and the colour a pigment
// gives it. The images match POV-Ray's at the points tests/render/pattern_test.cpp checks.
#pragma once

#include "core/model/material.h"

namespace zs {

// The pattern's value at p (pattern space): for a discrete pattern its cell index (0, 1 or 2);
// for a continuous one the raw value shaped by frequency, phase and wave into [0, 1].
double PatternValue(const PatternDesc &pattern, const Point3 &p);

// The same for a point already moved by the pattern's turbulence (WarpedPoint).
double PatternValueWarped(const PatternDesc &pattern, const Point3 &warped);
Point3 WarpedPoint(const PatternDesc &pattern, const Point3 &p);

// The unit normal n at render-space point p, perturbed by a normal pattern (POV-Ray's
// Perturb_Normal): bumps, dents and wrinkles add their noise gradients, every other pattern its
// slope, sampled around p.
Vec3 PerturbedNormal(const NormalDesc &normal, const Transform &patternFromRender, const Point3 &p,
                     const Vec3 &n);

// An image map's colour at p (pattern space): clear white where it does not reach.
ColorFT ImageMapColor(const ImageMapDesc &image, const Point3 &p);

// A material map's texture number at p (pattern space): the image's palette index there (its
// red x 255 without a palette), 0 outside a `once` image (POV-Ray's material_map).
int ImageMaterialNumber(const ImageMapDesc &image, const Point3 &p);

// A function pattern's expression at p, its calls evaluated (before POV-Ray's modulo 1).
double FunctionPatternValue(const FunctionPatternDesc &f, const Point3 &p);

// The pigment's colour at p (pattern space).
ColorFT PigmentColor(const PigmentDesc &pigment, const Point3 &p);

// A material's pigment colour at a render-space point.
inline ColorFT MaterialColor(const Material &m, const Point3 &pRender) {
    if (!m.pigment) return m.PlainColor();
    return PigmentColor(*m.pigment, m.patternFromRender.ApplyPoint(pRender));
}

// Map lookup: the colour at value v (clamped to the map's ends; linear between entries).
ColorFT ColorMapAt(const std::vector<ColorMapEntry> &map, double v);

}  // namespace zs
