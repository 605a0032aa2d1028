#include "commands.h"

#include <csignal>
#include <map>

namespace sinav::cli {
namespace {
std::map<const CLI::App*, std::function<int()>>& registry() {
  static std::map<const CLI::App*, std::function<int()>> r;
  return r;
}
}  // namespace

namespace {
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_stop_signal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
  std::signal(sig, SIG_DFL);
}
}  // namespace

std::atomic<bool>* install_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return &g_stop;
}

void restore_stop_signals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

int stop_exit_code() { return 128 + (g_signal.load() != 0 ? g_signal.load() : SIGINT); }

CLI::Option* add_seed_option(CLI::App* sub, const std::string& name, uint64_t* seed,
                             const std::string& help) {
  auto seed_text = [](std::string& text) -> std::string {
    const bool digits = !text.empty() && text.size() <= 20 &&
                        text.find_first_not_of("0123456789") == std::string::npos;
    // 2^64 - 1 = 18446744073709551615 has 20 digits; equal-length strings compare as numbers.
    if (!digits || (text.size() == 20 && text > "18446744073709551615")) {
      return "'" + text + "' is not a seed (allowed: 0 to 2^64 - 1)";
    }
    return "";
  };
  return sub->add_option(name, *seed, help)
      ->check(CLI::Validator(seed_text, "SEED"))
      ->capture_default_str();
}

CLI::Option* add_episodes_option(CLI::App* sub, int* episodes, const std::string& help,
                                 int min_episodes) {
  return sub->add_option("--episodes", *episodes, help)
      ->check(CLI::Range(min_episodes, kMaxEpisodes));
}

CLI::Option* add_path_option(CLI::App* sub, const std::string& name, std::string* path,
                             const std::string& help) {
  auto not_empty = [](std::string& text) -> std::string {
    return text.empty() ? "an empty path (give a file or directory name)" : "";
  };
  return sub->add_option(name, *path, help)->check(CLI::Validator(not_empty, "PATH"));
}

void register_command(CLI::App* sub, std::function<int()> run) { registry()[sub] = std::move(run); }

int run_selected(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    auto it = registry().find(sub);
    if (it != registry().end()) return it->second();
  }
  throw UsageError("no subcommand given (see --help)");
}

}  // namespace sinav::cli
