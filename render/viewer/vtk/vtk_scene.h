// Internal to the VTK viewer: a DrawList as PCL visualiser shapes, clouds and
// VTK text actors, shaded as the OSMesa backend shades it (ambient + Lambert
// headlight, vertex colours, translucency, labels on top).
#pragma once

#include <string>
#include <vector>

#include "render/scene/draw_list.h"
#include "render/scene/lighting.h"

namespace pcl::visualization {
class PCLVisualizer;
}
class vtkRenderer;

namespace gengrasp::render::vtk_internal {

// What was added, so that it can be taken away again.
struct SceneProps {
  std::vector<std::string> shapes;  // ids of PCL shapes (meshes, lines)
  std::vector<std::string> clouds;  // ids of PCL point clouds
  std::vector<void*> labels;        // vtkTextActor*, owned by the renderer
};

// Adds `list` to the visualiser's first renderer.
SceneProps add_draw_list(pcl::visualization::PCLVisualizer& viewer, const DrawList& list,
                         const Lighting& lighting);

// Removes what add_draw_list added.
void remove_props(pcl::visualization::PCLVisualizer& viewer, SceneProps& props);

// One headlight fixed to the camera at lighting.direction_eye, as the OSMesa backend's.
void set_headlight(vtkRenderer* renderer, const Lighting& lighting);

}  // namespace gengrasp::render::vtk_internal
