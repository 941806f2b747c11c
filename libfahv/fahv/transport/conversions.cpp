#include "fahv/transport/conversions.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fahv::transport {

builtin_interfaces::msg::Time to_time(double t_s) {
  if (!std::isfinite(t_s)) {
    throw std::out_of_range("fahv::transport::to_time: the time " + std::to_string(t_s) +
                            " s is not finite.");
  }
  double sec = std::floor(t_s);
  double nsec = std::round((t_s - sec) * 1e9);
  if (nsec >= 1e9) {
    sec += 1.0;
    nsec -= 1e9;
  }
  if (sec < static_cast<double>(std::numeric_limits<std::int32_t>::min()) ||
      sec > static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
    throw std::out_of_range("fahv::transport::to_time: the time " + std::to_string(t_s) +
                            " s does not fit builtin_interfaces/Time (int32 seconds).");
  }
  builtin_interfaces::msg::Time time;
  time.sec(static_cast<std::int32_t>(sec));
  time.nanosec(static_cast<std::uint32_t>(nsec));
  return time;
}

double to_seconds(const builtin_interfaces::msg::Time& time) {
  return static_cast<double>(time.sec()) + static_cast<double>(time.nanosec()) * 1e-9;
}

void set_controller_name(std::array<std::uint8_t, kControllerNameSize>& field,
                         std::string_view name) {
  if (name.size() > kControllerNameSize) {
    throw std::invalid_argument("fahv::transport: the controller name \"" + std::string(name) +
                                "\" has " + std::to_string(name.size()) +
                                " characters; Control.controller holds at most 16.");
  }
  for (char c : name) {
    if (c < 0x20 || c > 0x7e) {
      throw std::invalid_argument("fahv::transport: the controller name \"" + std::string(name) +
                                  "\" is not printable ASCII, which Control.controller requires.");
    }
  }
  field.fill(0);
  for (std::size_t i = 0; i < name.size(); ++i) field[i] = static_cast<std::uint8_t>(name[i]);
}

void set_controller_name(fahv_msgs::msg::Control& msg, std::string_view name) {
  set_controller_name(msg.controller(), name);
}

std::string get_controller_name(const std::array<std::uint8_t, kControllerNameSize>& field) {
  std::string out;
  for (std::uint8_t b : field) {
    if (b == 0) break;
    out.push_back(static_cast<char>(b));
  }
  return out;
}

std::string get_controller_name(const fahv_msgs::msg::Control& msg) {
  return get_controller_name(msg.controller());
}

}  // namespace fahv::transport
