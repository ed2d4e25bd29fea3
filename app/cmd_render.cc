// `gengrasp render KIND ... -o OUT.png`: headless pictures of scenes, drawn
// with OSMesa (no X server, no DISPLAY). Same inputs, same pixels. The kinds
// and their arguments are those of app/scene_kinds.h (shared with `view`):
// scene-test, hand, cloud, demo, receptive-field, clusters, query, candidates,
// trial. Options of every kind: --size WxH, --camera
// from_x,from_y,from_z,at_x,at_y,at_z[,up_x,up_y,up_z], --supersample N, -o OUT.png.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.h"
#include "app/common_flags.h"
#include "app/scene_kinds.h"
#include "render/image/png_io.h"
#include "render/osmesa/osmesa_renderer.h"

namespace gengrasp::app {
namespace {

struct RenderOutput {
  std::string out;
  int supersample = 2;
  CommonFlags flags;  // --json (what was written), --quiet
};

void write_picture(const std::string& kind, const BuiltScene& built, const RenderOutput& o) {
  render::OsmesaParams params;
  params.supersample = o.supersample;
  render::OsmesaRenderer renderer(params);
  const render::Image image = renderer.render(scene_with_legend(built), built.camera);
  const std::filesystem::path out(o.out);
  if (out.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(out.parent_path(), ec);
  }
  render::write_png(image, o.out);
  if (o.flags.json)
    std::cout << nlohmann::json{{"kind", kind}, {"out", o.out}, {"width", image.width}, {"height", image.height},
                                {"supersample", o.supersample}}
                     .dump(2)
              << "\n";
  else if (o.flags.talk())
    std::cout << "wrote " << o.out << " (" << image.width << "x" << image.height << ")\n";
}

}  // namespace

void register_render_commands(CLI::App& app) {
  auto* render_cmd = app.add_subcommand("render", "Draw a scene headless (OSMesa) into a PNG");
  render_cmd->require_subcommand(1);
  // One subcommand runs per process, so every kind can share the output options.
  auto output = std::make_shared<RenderOutput>();
  add_scene_kinds(
      render_cmd,
      [output](CLI::App* cmd) {
        cmd->add_option("-o,--out", output->out, "PNG file to write")->required();
        cmd->add_option("--supersample", output->supersample, "Anti-aliasing: draw N x N samples per pixel (1-4)")
            ->check(CLI::Range(1, 4))
            ->capture_default_str();
        add_common_flags(cmd, output->flags, "The picture written (file, size)", false);
      },
      [output](const std::string& kind, const SceneArgs& args) {
        write_picture(kind, build_scene(kind, args), *output);
        set_exit_code(0);
      });
}

}  // namespace gengrasp::app
