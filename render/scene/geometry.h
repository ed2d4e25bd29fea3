// The geometry a scene node can carry: one of the plain-data kinds below.
#pragma once

#include <variant>

#include "render/scene/arrow.h"
#include "render/scene/coordinate_frame.h"
#include "render/scene/line_set.h"
#include "render/scene/point_set.h"
#include "render/scene/text_label.h"
#include "render/scene/display_mesh.h"

namespace gengrasp::render {

using Geometry = std::variant<PointSet, DisplayMesh, LineSet, Arrow, CoordinateFrame, TextLabel>;

}  // namespace gengrasp::render
