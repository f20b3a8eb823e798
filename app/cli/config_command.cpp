#include "omnitopo/app/cli/config_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "omnitopo/app/explore/run_config.h"

namespace omnitopo::cli {

namespace {
struct ConfigOptions {
  bool print = false;
  bool json = false;
  std::string config;
};
}  // namespace

void registerConfigCommand(CLI::App& app) {
  auto opts = std::make_shared<ConfigOptions>();
  CLI::App* c = app.add_subcommand("config", "print every run config key with its default, unit and meaning");
  c->add_flag("--print", opts->print, "print the config as YAML, every key nested as the structs nest (the default)");
  c->add_flag("--json", opts->json, "print it as one JSON object instead");
  c->add_option("--config", opts->config, "a run config YAML to resolve over the defaults first");
  c->callback([opts] {
    auto cfg = opts->config.empty() ? Result<explore::RunConfig>(explore::defaultRunConfig())
                                    : explore::loadRunConfig(opts->config);
    if (!cfg.ok()) {
      std::fprintf(stderr, "omnitopo config: %s\n", cfg.error().describe().c_str());
      std::exit(1);
    }
    const std::string text =
        opts->json ? explore::runConfigJson(cfg.value()).dump(2) + "\n" : explore::printRunConfig(cfg.value());
    std::fputs(text.c_str(), stdout);
  });
}

}  // namespace omnitopo::cli
