#include "fahv/control/registry.hpp"

#include <functional>
#include <stdexcept>
#include <utility>

#include "fahv/control/asmc/asmc_controller.hpp"
#include "fahv/control/asmc_integral/asmc_integral_controller.hpp"
#include "fahv/control/baseline/baseline_controller.hpp"

namespace fahv::control {

namespace {
using Factory = std::function<std::unique_ptr<Controller>()>;

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> entries = {
      {"asmc", [] { return std::make_unique<AsmcController>(); }},
      {"asmc_integral", [] { return std::make_unique<AsmcIntegralController>(); }},
      {"baseline", [] { return std::make_unique<BaselineController>(); }},
  };
  return entries;
}
}  // namespace

std::unique_ptr<Controller> make_controller(std::string_view name) {
  for (const auto& [n, f] : registry()) {
    if (n == name) return f();
  }
  throw std::invalid_argument("unknown controller '" + std::string(name) +
                              "' (known: " + config::join(controller_names()) + ")");
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

}  // namespace fahv::control
