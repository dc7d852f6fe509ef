#include "core/render/camera.h"

namespace zs {

Camera::Camera(const CameraDesc &desc, int width, int height)
    : type_(desc.type), location_(desc.location), width_(width), height_(height) {
    direction_ = desc.direction;
    right_ = desc.right.value_or(Vec3{double(width) / height, 0, 0});
    up_ = desc.up;
    Vec3 sky = desc.sky;
    if (!(LengthSquared(direction_) > 0)) throw SceneError(desc.loc, "camera direction is zero");
    if (!(LengthSquared(right_) > 0) || !(LengthSquared(up_) > 0))
        throw SceneError(desc.loc, "camera right and up must be non-zero vectors");

    if (desc.angle) {
        double angle = *desc.angle;
        if (!(angle > 0 && angle < 180))
            throw SceneError(desc.loc, "camera angle must be in (0, 180) degrees");
        direction_ = Normalize(direction_) * (Length(right_) / std::tan(Radians(angle) / 2) / 2);
    }

    if (desc.lookAt) {
        double dirLen = Length(direction_), upLen = Length(up_), rightLen = Length(right_);
        double handedness = Dot(Cross(up_, direction_), right_);
        Vec3 d = *desc.lookAt - location_;
        if (!(LengthSquared(d) > 0))
            throw SceneError(desc.loc, "camera location and look_at must be different");
        d = Normalize(d);
        Vec3 r = Cross(sky, d);
        // POV-Ray keeps the given right vector when sky is parallel to the view direction.
        if (LengthSquared(r) < 1e-20) r = right_;
        r = Normalize(r);
        up_ = Cross(d, r) * upLen;
        direction_ = d * dirLen;
        right_ = r * (handedness > 0 ? rightLen : -rightLen);
    }

    if (type_ == CameraDesc::Type::Orthographic &&
        ((!desc.right && desc.up == Vec3{0, 1, 0}) || desc.angle)) {
        Point3 lookAt = desc.lookAt.value_or(Point3{0, 0, 1});
        double k1 = Distance(lookAt, location_), k2 = Length(direction_);
        if (k1 > 1e-10 && k2 > 1e-10) {
            right_ *= k1 / k2;
            up_ *= k1 / k2;
        }
    }
}

Ray Camera::GenerateRay(double px, double py) const {
    double x0 = px / width_ - 0.5;
    double y0 = 0.5 - py / height_;
    if (type_ == CameraDesc::Type::Orthographic)
        return {location_ + right_ * x0 + up_ * y0, Normalize(direction_)};
    return {location_, Normalize(direction_ + right_ * x0 + up_ * y0)};
}

}  // namespace zs
