// The hand as a scene node: a node "hand" at the wrist pose whose children are
// its links, each at its pose from forward kinematics and carrying its shapes.
#pragma once

#include <string>

#include "core/hand/hand_model.h"
#include "core/hand/hand_structure.h"
#include "core/hand/kinematics.h"
#include "render/scene/node.h"
#include "render/scene/primitives.h"

namespace gengrasp::render {

struct HandStyle {
  Color color{0.78f, 0.76f, 0.72f};  // every link, unless colour_by_link
  bool colour_by_link = false;       // a categorical colour per link instead
  float opacity = 1.0f;
  bool prefer_visual = true;  // a link's <visual> shapes when it has any, else <collision>
  double frame_length = 0.0;  // > 0: a coordinate frame of this size [m] at every link
  std::string layer = "hand";
  Tessellation tessellation{24, 12};
};

// The hand for link poses ws.X_WL (from forward_kinematics) with the wrist at
// X_WH: node "hand" at X_WH, children named after the links at
// X_HL = X_WH^-1 * X_WL. Links without geometry are kept (empty) so
// that a link's node can always be found by name.
Node make_hand_node(const HandModel& model, const HandWorkspace& ws, const Pose& X_WH,
                    const HandStyle& style = {});

// Which way the palm faces (a blue arrow from the middle of the wrist link's first shape, `reach`
// long) and which chain is the thumb (a red label at its tip), as `hand info` says
// (core/hand/hand_structure.h): node "structure" at X_WH, layer "structure"; ws from
// forward_kinematics at that wrist.
Node make_hand_structure_node(const HandModel& model, const HandWorkspace& ws, const Pose& X_WH,
                              const HandStructure& structure, double reach);

// One URDF shape as a render mesh in its link's frame (empty for a missing mesh).
DisplayMesh shape_mesh(const Shape& shape, const Color& color, const Tessellation& t = {});

}  // namespace gengrasp::render
