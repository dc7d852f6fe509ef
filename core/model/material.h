// POV-Ray 3.7's classic finish and a plain pigment colour: the whole shading model. Shaded by
// RenderScene::Shade (core/render/render.cpp), formula for formula POV-Ray's (trace.cpp): colour ×
// ambient light × ambient; per unshadowed light, the light's colour × (colour × diffuse ·
// cos^brilliance + phong · cos_R^phong_size + specular · cos_H^(1/roughness)); plus reflection ×
// the reflected ray's colour.
// Defaults are POV-Ray's, except the colour, which POV-Ray leaves black.
#pragma once

namespace zs {

struct RGB {
    double r = 0, g = 0, b = 0;
    RGB operator+(const RGB &o) const { return {r + o.r, g + o.g, b + o.b}; }
    RGB operator*(const RGB &o) const { return {r * o.r, g * o.g, b * o.b}; }
    RGB operator*(double s) const { return {r * s, g * s, b * s}; }
    RGB &operator+=(const RGB &o) {
        r += o.r;
        g += o.g;
        b += o.b;
        return *this;
    }
    bool operator==(const RGB &o) const = default;
};

struct Material {
    RGB color{1, 1, 1};       // pigment { rgb <...> }
    double ambient = 0.1;     // finish { ambient }
    double diffuse = 0.6;     // finish { diffuse }
    double brilliance = 1;    // finish { brilliance }
    double phong = 0;         // finish { phong }
    double phongSize = 40;    // finish { phong_size }
    double specular = 0;      // finish { specular }
    double roughness = 0.05;  // finish { roughness }
    double reflection = 0;    // finish { reflection }
    bool operator==(const Material &o) const = default;
};

}  // namespace zs
