#include "core/model/animate.h"

namespace zs {

namespace {

void Apply(ObjectDesc &o, double time) {
    if (auto *b = std::get_if<BlobDesc>(&o.shape)) *b = BlobAtTime(*b, time);
    if (auto *c = std::get_if<CsgDesc>(&o.shape))
        for (ObjectDesc &child : c->children) Apply(child, time);
    if (o.boundedBy) {
        auto copy = std::make_shared<ObjectDesc>(*o.boundedBy);
        Apply(*copy, time);
        o.boundedBy = copy;
    }
    if (o.clippedBy) {
        auto copy = std::make_shared<ObjectDesc>(*o.clippedBy);
        Apply(*copy, time);
        o.clippedBy = copy;
    }
}

bool Animated(const ObjectDesc &o) {
    if (const auto *b = std::get_if<BlobDesc>(&o.shape); b && !b->tracks.empty()) return true;
    if (const auto *c = std::get_if<CsgDesc>(&o.shape))
        for (const ObjectDesc &child : c->children)
            if (Animated(child)) return true;
    return (o.boundedBy && Animated(*o.boundedBy)) || (o.clippedBy && Animated(*o.clippedBy));
}

}  // namespace

SceneDesc SceneAtTime(const SceneDesc &scene, double time) {
    SceneDesc s = scene;
    for (ObjectDesc &o : s.objects) Apply(o, time);
    return s;
}

bool SceneIsAnimated(const SceneDesc &scene) {
    for (const ObjectDesc &o : scene.objects)
        if (Animated(o)) return true;
    return false;
}

}  // namespace zs
