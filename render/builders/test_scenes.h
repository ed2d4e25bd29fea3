// Fixed scenes for snapshot tests and `gengrasp render scene-test`: every kind
// of geometry at known poses, seen by a fixed camera.
#pragma once

#include "render/scene/camera.h"
#include "render/scene/scene.h"

namespace gengrasp::render {

// Ground grid (layer "grid"), world frame, a blue box, a red sphere, a green
// capsule, an orange arrow, a ring of points coloured and sized along it
// (layer "points") and a text label. Node names: grid, world_frame, box,
// sphere, capsule, arrow, points, label.
Scene make_test_scene();

// An opaque red box behind a translucent blue sphere (opacity 0.4) and a
// translucent green slab, with a label. Node names: back_box, glass_sphere, slab, label.
Scene make_translucency_scene();

// The camera both scenes are drawn with in the snapshot tests.
Camera test_scene_camera(int width = 320, int height = 240);

}  // namespace gengrasp::render
