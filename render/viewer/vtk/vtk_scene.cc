#include "render/viewer/vtk/vtk_scene.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/visualization/pcl_visualizer.h>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace gengrasp::render::vtk_internal {
namespace {

using pcl::visualization::PCLVisualizer;

// Cap height of VTK's Arial as a fraction of its font size, so that labels of
// `pixel_height` capitals come out as tall as the bitmap font's.
constexpr double kCapHeight = 0.72;

vtkRenderer* first_renderer(PCLVisualizer& v) { return v.getRendererCollection()->GetFirstRenderer(); }

std::uint8_t byte_of(float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

vtkSmartPointer<vtkUnsignedCharArray> color_array(const std::vector<Color>& colors) {
  auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
  a->SetName("Colors");
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(colors.size()));
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const std::uint8_t rgb[3] = {byte_of(colors[i].r), byte_of(colors[i].g), byte_of(colors[i].b)};
    a->SetTypedTuple(static_cast<vtkIdType>(i), rgb);
  }
  return a;
}

vtkSmartPointer<vtkPoints> points_of(const std::vector<Eigen::Vector3f>& p) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) pts->SetPoint(static_cast<vtkIdType>(i), p[i].x(), p[i].y(), p[i].z());
  return pts;
}

// The actor PCL made for shape `id`, with colours taken as they are (no lookup table).
vtkActor* shape_actor(PCLVisualizer& v, const std::string& id, bool cell_colors) {
  const auto it = v.getShapeActorMap()->find(id);
  if (it == v.getShapeActorMap()->end()) return nullptr;
  vtkActor* actor = vtkActor::SafeDownCast(it->second);
  if (!actor) return nullptr;
  if (auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper())) {
    mapper->ScalarVisibilityOn();
    mapper->SetColorModeToDirectScalars();
    if (cell_colors)
      mapper->SetScalarModeToUseCellData();
    else
      mapper->SetScalarModeToUsePointData();
    // VTK 9 takes scalars as both the ambient and the diffuse colour, as glColorMaterial does.
    mapper->InterpolateScalarsBeforeMappingOff();
  }
  return actor;
}

// reference: OpenGL fixed-function lighting, ambient a * c + diffuse d * c * max(0, n . l).
void add_mesh(PCLVisualizer& v, const DrawMesh& m, const std::string& id, const Lighting& lighting) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points_of(m.p_W));
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(m.n_W.size()));
  for (std::size_t i = 0; i < m.n_W.size(); ++i) normals->SetTypedTuple(static_cast<vtkIdType>(i), m.n_W[i].data());
  poly->GetPointData()->SetNormals(normals);
  poly->GetPointData()->SetScalars(color_array(m.colors));
  auto tris = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& t : m.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    tris->InsertNextCell(3, ids);
  }
  poly->SetPolys(tris);
  v.addModelFromPolyData(poly, id);
  vtkActor* actor = shape_actor(v, id, false);
  if (!actor) return;
  vtkProperty* p = actor->GetProperty();
  p->SetInterpolationToGouraud();
  p->SetAmbient(lighting.ambient);
  p->SetDiffuse(lighting.diffuse);
  p->SetSpecular(0.0);
  p->SetOpacity(m.opacity);
  p->BackfaceCullingOff();
}

void add_lines(PCLVisualizer& v, const DrawLines& l, const std::string& id) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points_of(l.p_W));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (std::size_t i = 0; i + 1 < l.p_W.size(); i += 2) {
    const vtkIdType ids[2] = {static_cast<vtkIdType>(i), static_cast<vtkIdType>(i + 1)};
    cells->InsertNextCell(2, ids);
  }
  poly->SetLines(cells);
  poly->GetCellData()->SetScalars(color_array(l.colors));
  v.addModelFromPolyData(poly, id);
  vtkActor* actor = shape_actor(v, id, true);
  if (!actor) return;
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetLineWidth(l.width);
  actor->GetProperty()->SetOpacity(l.opacity);
}

// Points in clouds of one size each (a VTK actor has one point size).
void add_points(PCLVisualizer& v, const DrawPoints& s, const std::string& id, std::vector<std::string>& clouds) {
  std::map<float, pcl::PointCloud<pcl::PointXYZRGB>::Ptr> by_size;
  for (std::size_t i = 0; i < s.p_W.size(); ++i) {
    auto& cloud = by_size[s.sizes[i]];
    if (!cloud) cloud.reset(new pcl::PointCloud<pcl::PointXYZRGB>);
    pcl::PointXYZRGB p;
    p.x = s.p_W[i].x();
    p.y = s.p_W[i].y();
    p.z = s.p_W[i].z();
    p.r = byte_of(s.colors[i].r);
    p.g = byte_of(s.colors[i].g);
    p.b = byte_of(s.colors[i].b);
    cloud->push_back(p);
  }
  int k = 0;
  for (const auto& [size, cloud] : by_size) {
    const std::string cid = id + "#" + std::to_string(k++);
    pcl::visualization::PointCloudColorHandlerRGBField<pcl::PointXYZRGB> rgb(cloud);
    v.addPointCloud<pcl::PointXYZRGB>(cloud, rgb, cid);
    v.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, std::max(1.0f, size), cid);
    v.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_OPACITY, s.opacity, cid);
    clouds.push_back(cid);
  }
}

// A label: anchored at a world point, shifted by its pixel offsets, on top of everything.
vtkTextActor* add_label(vtkRenderer* renderer, const DrawText& t) {
  auto anchor = vtkSmartPointer<vtkCoordinate>::New();
  anchor->SetCoordinateSystemToWorld();
  anchor->SetValue(t.p_W.x(), t.p_W.y(), t.p_W.z());
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(t.label.text.c_str());
  vtkCoordinate* pos = actor->GetPositionCoordinate();
  pos->SetCoordinateSystemToDisplay();
  pos->SetReferenceCoordinate(anchor);
  const int dx = t.label.anchor == TextAnchor::kRight ? -t.label.offset_x : t.label.offset_x;
  pos->SetValue(dx, t.label.offset_y);
  vtkTextProperty* p = actor->GetTextProperty();
  p->SetFontFamilyToArial();
  p->SetFontSize(std::max(6, static_cast<int>(std::lround(t.label.pixel_height / kCapHeight))));
  p->SetColor(t.label.color.r, t.label.color.g, t.label.color.b);
  p->SetVerticalJustificationToBottom();
  if (t.label.anchor == TextAnchor::kCenter) p->SetJustificationToCentered();
  if (t.label.anchor == TextAnchor::kRight) p->SetJustificationToRight();
  if (t.label.anchor == TextAnchor::kLeft) p->SetJustificationToLeft();
  renderer->AddActor2D(actor);
  return actor.GetPointer();
}

}  // namespace

SceneProps add_draw_list(PCLVisualizer& viewer, const DrawList& list, const Lighting& lighting) {
  SceneProps props;
  int k = 0;
  for (const DrawMesh& m : list.meshes) {
    const std::string id = "mesh" + std::to_string(k++) + ":" + m.node;
    add_mesh(viewer, m, id, lighting);
    props.shapes.push_back(id);
  }
  for (const DrawLines& l : list.lines) {
    const std::string id = "lines" + std::to_string(k++) + ":" + l.node;
    add_lines(viewer, l, id);
    props.shapes.push_back(id);
  }
  for (const DrawPoints& s : list.points) add_points(viewer, s, "points" + std::to_string(k++) + ":" + s.node, props.clouds);
  vtkRenderer* renderer = first_renderer(viewer);
  for (const DrawText& t : list.texts) props.labels.push_back(add_label(renderer, t));
  return props;
}

void remove_props(PCLVisualizer& viewer, SceneProps& props) {
  for (const std::string& id : props.shapes) viewer.removeShape(id);
  for (const std::string& id : props.clouds) viewer.removePointCloud(id);
  vtkRenderer* renderer = first_renderer(viewer);
  for (void* label : props.labels) renderer->RemoveActor2D(static_cast<vtkTextActor*>(label));
  props = SceneProps{};
}

void set_headlight(vtkRenderer* renderer, const Lighting& lighting) {
  renderer->AutomaticLightCreationOff();
  renderer->RemoveAllLights();
  renderer->TwoSidedLightingOn();  // open meshes lit from inside too, as in the OSMesa backend
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToCameraLight();  // camera coordinates: eye at (0, 0, 1) looking at the origin
  light->PositionalOff();
  const Eigen::Vector3f d = lighting.direction_eye.normalized();
  light->SetPosition(d.x(), d.y(), d.z());
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetIntensity(1.0);
  light->SetColor(1.0, 1.0, 1.0);
  renderer->AddLight(light);
}

}  // namespace gengrasp::render::vtk_internal
