#include "fahv/lockstep/message_conversion.hpp"

#include "fahv/transport/conversions.hpp"

namespace fahv::lockstep {

namespace {
template <std::size_t N, typename V>
void copy_to(std::array<double, N>& dst, const V& src) {
  for (std::size_t i = 0; i < N; ++i) dst[i] = src(static_cast<Eigen::Index>(i));
}
template <std::size_t N, typename V>
void copy_from(V& dst, const std::array<double, N>& src) {
  for (std::size_t i = 0; i < N; ++i) dst(static_cast<Eigen::Index>(i)) = src[i];
}
}  // namespace

fahv_msgs::msg::PlantState to_message(const loop::StateSample& s) {
  fahv_msgs::msg::PlantState m;
  m.stamp(transport::to_time(s.t));
  m.step(s.step);
  m.t(s.t);
  copy_to(m.x(), s.x);
  copy_to(m.y(), s.y);
  copy_to(m.u(), s.u);
  m.status(static_cast<std::uint8_t>(s.status));
  return m;
}

loop::StateSample from_message(const fahv_msgs::msg::PlantState& m) {
  loop::StateSample s;
  s.step = m.step();
  s.t = m.t();
  copy_from(s.x, m.x());
  copy_from(s.y, m.y());
  copy_from(s.u, m.u());
  s.status =
      m.status() <= 2 ? static_cast<loop::PlantStatus>(m.status()) : loop::PlantStatus::kAborted;
  return s;
}

fahv_msgs::msg::Reference to_message(const loop::ReferenceSample& s) {
  fahv_msgs::msg::Reference m;
  m.stamp(transport::to_time(s.t));
  m.step(s.step);
  m.t(s.t);
  copy_to(m.r(), s.r);
  copy_to(m.xm(), s.xm);
  copy_to(m.command(), s.command);
  return m;
}

loop::ReferenceSample from_message(const fahv_msgs::msg::Reference& m) {
  loop::ReferenceSample s;
  s.step = m.step();
  s.t = m.t();
  copy_from(s.r, m.r());
  copy_from(s.xm, m.xm());
  copy_from(s.command, m.command());
  return s;
}

fahv_msgs::msg::Control to_message(const loop::ControlSample& s) {
  fahv_msgs::msg::Control m;
  m.stamp(transport::to_time(s.t));
  m.step(s.step);
  m.t(s.t);
  copy_to(m.u(), s.u);
  copy_to(m.s(), s.s);
  m.rho_hat(s.rho_hat);
  transport::set_controller_name(m, s.controller);
  return m;
}

loop::ControlSample from_message(const fahv_msgs::msg::Control& m) {
  loop::ControlSample s;
  s.step = m.step();
  s.t = m.t();
  copy_from(s.u, m.u());
  copy_from(s.s, m.s());
  s.rho_hat = m.rho_hat();
  s.controller = transport::get_controller_name(m);
  return s;
}

rosgraph_msgs::msg::Clock clock_message(double t_s) {
  rosgraph_msgs::msg::Clock c;
  c.clock(transport::to_time(t_s));
  return c;
}

}  // namespace fahv::lockstep
