// The VTK window, the viewer plugin's one backend: PCL's visualiser with an
// interactor style of our own in front of PCL's (the viewer's keys first,
// PCL's for the rest), a headlight like the OSMesa backend's, the legend,
// status line and help as 2-D text, and event handling that returns after a
// given time (the viewer runs the loop).
#include <dlfcn.h>
#include <pcl/visualization/pcl_visualizer.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkProperty2D.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkCoordinate.h>
#include <vtkDataSet.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkPointPicker.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "render/viewer/viewer_backend.h"
#include "render/viewer/vtk/vtk_scene.h"

namespace gengrasp::render {
namespace {

// The viewer's keys before PCL's: on_key returns true for a key it took,
// which PCL then never sees (neither its key-down nor its char handler, where
// 'p' would turn every actor into points). Idle timers draw nothing (PCL's
// style redraws everything at each).
class ViewerStyle : public pcl::visualization::PCLVisualizerInteractorStyle {
 public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, pcl::visualization::PCLVisualizerInteractorStyle);

  std::function<bool(const KeyEvent&)> on_key;
  // The slider's mouse handling before the camera's: on_press (display pixels, origin
  // bottom-left) returns true when the press is on the slider, which then follows the mouse
  // until the button is released.
  std::function<bool(int x, int y)> on_press;
  std::function<void(int x, int y)> on_drag;

  void OnLeftButtonDown() override {
    const int* p = Interactor->GetEventPosition();
    if (on_press && on_press(p[0], p[1])) {
      dragging_ = true;
      return;
    }
    Superclass::OnLeftButtonDown();
  }
  void OnMouseMove() override {
    if (dragging_) {
      const int* p = Interactor->GetEventPosition();
      if (on_drag) on_drag(p[0], p[1]);
      return;
    }
    Superclass::OnMouseMove();
  }
  void OnLeftButtonUp() override {
    if (dragging_) {
      dragging_ = false;
      return;
    }
    Superclass::OnLeftButtonUp();
  }

  void OnKeyDown() override {
    taken_ = false;
    if (on_key) {
      const char* sym = Interactor->GetKeySym();
      KeyEvent e;
      e.key = sym ? sym : "";
      e.ctrl = Interactor->GetControlKey() != 0;
      e.alt = Interactor->GetAltKey() != 0;
      e.shift = Interactor->GetShiftKey() != 0;
      taken_ = on_key(e);
    }
    if (!taken_) Superclass::OnKeyDown();
  }
  void OnChar() override {
    if (taken_) {
      taken_ = false;
      return;
    }
    Superclass::OnChar();
  }
  void OnTimer() override {}

 private:
  bool taken_ = false;
  bool dragging_ = false;
};
vtkStandardNewMacro(ViewerStyle);

// A 2-D text actor at pixel offset (dx, dy) from a corner of the viewport,
// given in normalised coordinates (0, 0 bottom-left; 1, 1 top-right).
vtkSmartPointer<vtkTextActor> hud_text(double corner_x, double corner_y, int dx, int dy, int font_size) {
  auto corner = vtkSmartPointer<vtkCoordinate>::New();
  corner->SetCoordinateSystemToNormalizedViewport();
  corner->SetValue(corner_x, corner_y);
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  vtkCoordinate* pos = actor->GetPositionCoordinate();
  pos->SetCoordinateSystemToDisplay();
  pos->SetReferenceCoordinate(corner);
  pos->SetValue(dx, dy);
  actor->GetTextProperty()->SetFontFamilyToArial();
  actor->GetTextProperty()->SetFontSize(font_size);
  actor->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
  actor->GetTextProperty()->SetVerticalJustificationToTop();
  return actor;
}

class VtkBackend final : public ViewerBackend {
 public:
  explicit VtkBackend(const BackendOptions& options);
  ~VtkBackend() override { window_->Finalize(); }

  void draw(const DrawList& list, const Color& background) override {
    vtk_internal::remove_props(*pcl_, props_);
    props_ = vtk_internal::add_draw_list(*pcl_, list, options_.lighting);
    pcl_->setBackgroundColor(background.r, background.g, background.b);
  }
  void set_camera(const Camera& c, double near_clip, double far_clip) override;
  Camera camera() const override;
  void set_legend(const std::vector<LegendLine>& legend) override;
  void set_status(const std::string& text) override { status_->SetInput(text.c_str()); }
  void set_help(const std::string& text, bool visible) override {
    help_->SetInput(text.c_str());
    help_->SetVisibility(visible ? 1 : 0);
    // Left-aligned lines in a block at the bottom-right corner, above the status line.
    double size[2] = {0.0, 0.0};
    help_->GetSize(renderer_, size);
    help_->GetPositionCoordinate()->SetValue(-8.0 - size[0], 8.0 + size[1]);
  }
  void render() override { window_->Render(); }
  std::optional<Eigen::Vector3d> pick_at(int x, int y) override;
  Image grab() override;
  bool process_events(int milliseconds) override;
  void set_slider(double min, double max, double value, const std::string& format) override;
  void drag(int x0, int y0, int x1, int y1) override;

 private:
  void make_slider();
  // The slider's value at display x, when (x, y) is on it.
  std::optional<double> slider_value_at(int x, int y, bool anywhere_along) const;
  void slide_to(double value);

  BackendOptions options_;
  vtkSmartPointer<ViewerStyle> style_;
  std::unique_ptr<pcl::visualization::PCLVisualizer> pcl_;
  vtkRenderer* renderer_ = nullptr;
  vtkRenderWindow* window_ = nullptr;
  vtkRenderWindowInteractor* interactor_ = nullptr;
  vtk_internal::SceneProps props_;
  std::vector<vtkSmartPointer<vtkTextActor>> legend_;
  vtkSmartPointer<vtkTextActor> status_, help_;
  vtkSmartPointer<vtkSliderRepresentation2D> slider_rep_;  // drawn only: the style moves it
  bool slider_shown_ = false;
  std::string slider_format_;
};

// Where the slider lies, in normalised display coordinates.
constexpr double kSliderX0 = 0.06, kSliderX1 = 0.94, kSliderY = 0.14, kSliderHalfHeight = 0.035;

void VtkBackend::make_slider() {
  // Across the window above the status line, in the legend's colours.
  slider_rep_ = vtkSmartPointer<vtkSliderRepresentation2D>::New();
  slider_rep_->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  slider_rep_->GetPoint1Coordinate()->SetValue(kSliderX0, kSliderY);
  slider_rep_->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  slider_rep_->GetPoint2Coordinate()->SetValue(kSliderX1, kSliderY);
  slider_rep_->SetSliderLength(0.025);
  slider_rep_->SetSliderWidth(0.04);
  slider_rep_->SetTubeWidth(0.01);
  slider_rep_->SetEndCapLength(0.0);
  slider_rep_->SetEndCapWidth(0.04);
  slider_rep_->SetLabelHeight(0.025);
  slider_rep_->GetSliderProperty()->SetColor(0.95, 0.45, 0.1);
  slider_rep_->GetTubeProperty()->SetColor(0.45, 0.45, 0.45);
  slider_rep_->GetCapProperty()->SetColor(0.3, 0.3, 0.3);
  slider_rep_->GetLabelProperty()->SetColor(0.0, 0.0, 0.0);
  slider_rep_->SetRenderer(renderer_);
  renderer_->AddViewProp(slider_rep_);
  style_->on_press = [this](int x, int y) {
    const std::optional<double> v = slider_value_at(x, y, false);
    if (v) slide_to(*v);
    return v.has_value();
  };
  style_->on_drag = [this](int x, int y) {
    if (const std::optional<double> v = slider_value_at(x, y, true)) slide_to(*v);
  };
}

std::optional<double> VtkBackend::slider_value_at(int x, int y, bool anywhere_along) const {
  if (!slider_shown_) return std::nullopt;
  const int* size = window_->GetSize();
  const double u = static_cast<double>(x) / std::max(1, size[0]), w = static_cast<double>(y) / std::max(1, size[1]);
  if (!anywhere_along && (std::abs(w - kSliderY) > kSliderHalfHeight || u < kSliderX0 - 0.02 || u > kSliderX1 + 0.02))
    return std::nullopt;
  const double f = std::clamp((u - kSliderX0) / (kSliderX1 - kSliderX0), 0.0, 1.0);
  return slider_rep_->GetMinimumValue() + f * (slider_rep_->GetMaximumValue() - slider_rep_->GetMinimumValue());
}

void VtkBackend::slide_to(double value) {
  slider_rep_->SetValue(value);
  slider_rep_->BuildRepresentation();
  if (on_slider) on_slider(slider_rep_->GetValue());
  render();
}

void VtkBackend::set_slider(double min, double max, double value, const std::string& format) {
  if (!(max > min)) {
    if (slider_rep_) slider_rep_->SetVisibility(0);
    slider_shown_ = false;
    return;
  }
  if (!slider_rep_) make_slider();
  slider_format_ = format;
  slider_rep_->SetLabelFormat(slider_format_.c_str());
  slider_rep_->SetMinimumValue(min);
  slider_rep_->SetMaximumValue(max);
  slider_rep_->SetValue(std::min(max, std::max(min, value)));
  slider_rep_->SetVisibility(1);
  slider_rep_->BuildRepresentation();
  slider_shown_ = true;
}

void VtkBackend::drag(int x0, int y0, int x1, int y1) {
  render();
  const int height = window_->GetSize()[1];
  auto at = [&](int x, int y) { interactor_->SetEventInformation(x, height - 1 - y, 0, 0); };
  at(x0, y0);
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
  interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, nullptr);
  for (int k = 1; k <= 8; ++k) {
    at(x0 + (x1 - x0) * k / 8, y0 + (y1 - y0) * k / 8);
    interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
  }
  interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, nullptr);
  render();
}

VtkBackend::VtkBackend(const BackendOptions& options) : options_(options) {
  style_ = vtkSmartPointer<ViewerStyle>::New();
  int argc = 1;
  char name[] = "gengrasp";
  char* argv[] = {name, nullptr};
  pcl_ = std::make_unique<pcl::visualization::PCLVisualizer>(argc, argv, options.title, style_.GetPointer(), true);
  pcl_->setShowFPS(false);
  renderer_ = pcl_->getRendererCollection()->GetFirstRenderer();
  window_ = pcl_->getRenderWindow();
  interactor_ = window_->GetInteractor();
  style_->UseTimersOff();
  style_->on_key = [this](const KeyEvent& e) { return on_key && on_key(e); };
  // While the mouse moves the camera, aim at 5 frames a second (llvmpipe is slow):
  // big meshes and clouds are drawn simplified meanwhile by PCL's level-of-detail actors.
  interactor_->SetDesiredUpdateRate(5.0);
  window_->SetMultiSamples(0);
  renderer_->SetUseDepthPeeling(1);  // translucent meshes blended in depth order
  renderer_->SetMaximumNumberOfPeels(8);
  renderer_->SetOcclusionRatio(0.0);
  renderer_->UseFXAAOn();
  vtk_internal::set_headlight(renderer_, options.lighting);
  pcl_->registerPointPickingCallback([this](const pcl::visualization::PointPickingEvent& e) {
    if (e.getPointIndex() < 0 || !on_pick) return;
    float x = 0, y = 0, z = 0;
    e.getPoint(x, y, z);
    on_pick(Eigen::Vector3d(x, y, z));
  });
  status_ = hud_text(0.0, 0.0, 8, 24, 14);
  renderer_->AddActor2D(status_);
  help_ = hud_text(1.0, 0.0, -8, 8, 13);
  vtkTextProperty* hp = help_->GetTextProperty();
  hp->SetFontFamilyToCourier();
  hp->SetBackgroundColor(1.0, 1.0, 1.0);
  hp->SetBackgroundOpacity(0.9);
  hp->SetFrame(1);
  hp->SetFrameColor(0.5, 0.5, 0.5);
  help_->SetVisibility(0);
  renderer_->AddActor2D(help_);
}

void VtkBackend::set_camera(const Camera& c, double near_clip, double far_clip) {
  window_->SetSize(c.width, c.height);
  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->SetPosition(c.from.x(), c.from.y(), c.from.z());
  cam->SetFocalPoint(c.at.x(), c.at.y(), c.at.z());
  cam->SetViewUp(c.up.x(), c.up.y(), c.up.z());
  cam->OrthogonalizeViewUp();
  cam->UseHorizontalViewAngleOff();
  cam->SetViewAngle(c.vertical_fov_deg);
  cam->ParallelProjectionOff();
  cam->SetClippingRange(near_clip, far_clip);
}

Camera VtkBackend::camera() const {
  vtkCamera* cam = renderer_->GetActiveCamera();
  Camera c;
  double v[3];
  cam->GetPosition(v);
  c.from = Eigen::Vector3d(v[0], v[1], v[2]);
  cam->GetFocalPoint(v);
  c.at = Eigen::Vector3d(v[0], v[1], v[2]);
  cam->GetViewUp(v);
  c.up = Eigen::Vector3d(v[0], v[1], v[2]);
  c.vertical_fov_deg = cam->GetViewAngle();
  const int* size = window_->GetSize();
  c.width = size[0];
  c.height = size[1];
  cam->GetClippingRange(v);
  c.near_clip = v[0];
  c.far_clip = v[1];
  return c;
}

void VtkBackend::set_legend(const std::vector<LegendLine>& legend) {
  for (auto& a : legend_) renderer_->RemoveActor2D(a);
  legend_.clear();
  // As the headless legend (picture.h): 14-pixel capitals, lines stacked from the top.
  int top = 10;
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const LegendLine& line = legend[i];
    int left = 8;
    if (line.has_swatch) {
      auto swatch = hud_text(0.0, 1.0, left, -top, 14);
      swatch->SetInput("    ");
      swatch->GetTextProperty()->SetBackgroundColor(line.swatch.r, line.swatch.g, line.swatch.b);
      swatch->GetTextProperty()->SetBackgroundOpacity(1.0);
      renderer_->AddActor2D(swatch);
      legend_.push_back(swatch);
      left += 18;
    }
    auto text = hud_text(0.0, 1.0, left, -top, 19);
    text->SetInput(line.text.c_str());
    text->GetTextProperty()->SetColor(line.color.r, line.color.g, line.color.b);
    renderer_->AddActor2D(text);
    legend_.push_back(text);
    top += 14 + (i == 0 ? 10 : 8);
  }
}

std::optional<Eigen::Vector3d> VtkBackend::pick_at(int x, int y) {
  render();
  auto* picker = vtkPointPicker::SafeDownCast(interactor_->GetPicker());
  if (!picker) return std::nullopt;
  const int height = window_->GetSize()[1];
  picker->Pick(x, height - 1 - y, 0.0, renderer_);
  const vtkIdType id = picker->GetPointId();
  if (id < 0 || !picker->GetDataSet()) return std::nullopt;
  double p[3];
  picker->GetDataSet()->GetPoint(id, p);
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

Image VtkBackend::grab() {
  render();
  auto w2i = vtkSmartPointer<vtkWindowToImageFilter>::New();
  w2i->SetInput(window_);
  w2i->SetInputBufferTypeToRGB();
  w2i->ReadFrontBufferOff();
  w2i->Update();
  vtkImageData* data = w2i->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  Image image(dims[0], dims[1]);
  const auto* rgb = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  const int comps = data->GetNumberOfScalarComponents();
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const std::uint8_t* s = rgb + (static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] + x) * comps;
      std::uint8_t* d = image.pixel(x, y);
      d[0] = s[0];
      d[1] = s[comps > 1 ? 1 : 0];
      d[2] = s[comps > 2 ? 2 : 0];
      d[3] = 255;
    }
  return image;
}

bool VtkBackend::process_events(int milliseconds) {
  // A timer bounds VTK's wait for X events, so that this returns in time.
  interactor_->CreateOneShotTimer(std::max(1, milliseconds));
  interactor_->ProcessEvents();
  return !pcl_->wasStopped() && !interactor_->GetDone();
}

}  // namespace
}  // namespace gengrasp::render

// The plugin's one exported symbol (everything else is hidden).
extern "C" __attribute__((visibility("default"))) gengrasp::render::ViewerBackend* gengrasp_create_viewer_backend(
    const gengrasp::render::BackendOptions* options, std::string* error) {
  try {
    return new gengrasp::render::VtkBackend(*options);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
  }
  return nullptr;
}
