// Animation: the scene at a time. Only blobs animate (their key-framed tracks); time is in
// seconds and equals POV-Ray's `clock` in exported scenes.
#pragma once

#include "core/model/scene.h"

namespace zs {

// Every blob (also inside CSG, bounded_by, clipped_by) with its tracks applied at `time`.
SceneDesc SceneAtTime(const SceneDesc &scene, double time);
// Does any object of the scene animate?
bool SceneIsAnimated(const SceneDesc &scene);

}  // namespace zs
