// Controllers by name. Registering one is a line in registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fahv/control/controller.hpp"

namespace fahv::control {

/// A new controller called `name`; throws std::invalid_argument listing the known names.
std::unique_ptr<Controller> make_controller(std::string_view name);
std::vector<std::string> controller_names();

}  // namespace fahv::control
