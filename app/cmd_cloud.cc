#include "app/commands.h"
namespace gengrasp::app {
void register_cloud_commands(CLI::App& app) { (void)app; }
}  // namespace gengrasp::app
