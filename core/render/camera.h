// POV-Ray 3.7's perspective and orthographic cameras, built exactly as its parser builds them
// (parse.cpp, Parse_Camera) and shooting rays as its tracer does (tracepixel.cpp, CreateCameraRay):
//  1. start from direction, right, up, sky (POV-Ray's defaults; right defaults here to <W/H,0,0>);
//  2. angle: direction = normalize(direction) * |right| / (2 tan(angle/2));
//  3. look_at: keep the three lengths; direction -> look_at - location, right -> sky x direction,
//     up -> direction x right; right keeps the handedness sign of (up x direction) . right;
//  4. orthographic with neither up nor right given, or with an angle: right and up are scaled by
//     |look_at - location| / |direction| (look_at defaults to <0,0,1>) so the image area matches
//     the perspective camera's.
// A pixel (x, y), with x to the right and y down from the top-left, and a sub-pixel offset (u, v)
// in [0,1)² has the screen coordinates x0 = (x + u)/W - 0.5, y0 = 0.5 - (y + v)/H; the ray is
// location + t (direction + x0 right + y0 up) (perspective) or starts at location + x0 right + y0
// up with the direction `direction` (orthographic).
#pragma once

#include "core/math/vecmath.h"
#include "core/model/scene.h"

namespace zs {

class Camera {
  public:
    Camera() = default;
    // Throws SceneError at desc.loc for a degenerate camera.
    Camera(const CameraDesc &desc, int width, int height);

    // Unit-length direction.
    Ray GenerateRay(double px, double py) const;
    const Point3 &Location() const { return location_; }
    const Vec3 &Direction() const { return direction_; }
    const Vec3 &Right() const { return right_; }
    const Vec3 &Up() const { return up_; }

  private:
    CameraDesc::Type type_ = CameraDesc::Type::Perspective;
    Point3 location_;
    Vec3 direction_{0, 0, 1}, right_{4.0 / 3, 0, 0}, up_{0, 1, 0};
    double width_ = 1, height_ = 1;
};

}  // namespace zs
