#include "app/commands.h"
namespace gengrasp::app {
void register_hand_commands(CLI::App& app) { (void)app; }
}  // namespace gengrasp::app
