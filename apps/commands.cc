#include "commands.h"

#include <map>

namespace sinav::cli {
namespace {
std::map<const CLI::App*, std::function<int()>>& registry() {
  static std::map<const CLI::App*, std::function<int()>> r;
  return r;
}
}  // namespace

void register_command(CLI::App* sub, std::function<int()> run) { registry()[sub] = std::move(run); }

int run_selected(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    auto it = registry().find(sub);
    if (it != registry().end()) return it->second();
  }
  throw UsageError("no subcommand given (see --help)");
}

}  // namespace sinav::cli
