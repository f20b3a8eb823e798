// Fuzz target: run config YAML text -> parseRunConfig. Must never crash; an accepted config is valid, and its
// printed form reads back to a config that prints the same (printRunConfig is what `omnitopo config --print`
// shows a user, so it must be a config file that means the same).
#include <cstddef>
#include <cstdint>
#include <string>

#include "omnitopo/app/explore/run_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto cfg = omnitopo::explore::parseRunConfig(text, "fuzz.yaml");
  if (!cfg.ok()) return 0;
  if (!cfg.value().validate().ok()) __builtin_trap();
  const std::string printed = omnitopo::explore::printRunConfig(cfg.value());
  const auto again = omnitopo::explore::parseRunConfig(printed, "printed.yaml");
  if (!again.ok() || omnitopo::explore::printRunConfig(again.value()) != printed) __builtin_trap();
  return 0;
}
