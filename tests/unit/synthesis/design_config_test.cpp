#include <gtest/gtest.h>

#include "fahv/config/yaml_reader.hpp"
#include "synthesis_fixture.hpp"

namespace fahv::synthesis {
namespace {

constexpr const char* kName = "bad_design.yaml";

void expect_error(const std::function<void(YAML::Node&)>& edit, const std::string& key) {
  const std::string text = test::design_text(edit);
  try {
    load_design_config(config::Section::from_string(text, kName));
    FAIL() << "expected ConfigError naming " << key;
  } catch (const config::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(kName), std::string::npos) << msg;
    EXPECT_NE(msg.find("'" + key + "'"), std::string::npos) << msg;
  }
}

TEST(SynthesisDesignConfig, ShippedFileLoads) {
  const DesignConfig d = load_design_config(test::design_file());
  EXPECT_EQ(d.trim.h_ft, 85000.0);
  EXPECT_EQ(d.trim.V_ft_s, 7702.0808);
  EXPECT_TRUE(d.lmi.r_is_fraction);
  EXPECT_EQ(d.lmi.r_fraction, 0.5);
}

TEST(SynthesisDesignConfig, AbsoluteRIsAccepted) {
  const DesignConfig d = load_design_config(config::Section::from_string(
      test::design_text([](YAML::Node& n) { n["lmi"]["r"] = 0.25; }), kName));
  EXPECT_FALSE(d.lmi.r_is_fraction);
  EXPECT_EQ(d.lmi.r_value, 0.25);
}

TEST(SynthesisDesignConfig, MissingKeys) {
  expect_error([](YAML::Node& n) { n["trim"].remove("h_ft"); }, "trim.h_ft");
  expect_error([](YAML::Node& n) { n["scaling"]["state"].remove("eta2_dot"); },
               "scaling.state.eta2_dot");
  expect_error([](YAML::Node& n) { n["lqr"]["input_weights"].remove("Phi"); },
               "lqr.input_weights.Phi");
  expect_error([](YAML::Node& n) { n["lmi"].remove("r"); }, "lmi.r");
  expect_error([](YAML::Node& n) { n.remove("adaptive"); }, "adaptive");
  expect_error([](YAML::Node& n) { n["adaptive"].remove("delta"); }, "adaptive.delta");
}

TEST(SynthesisDesignConfig, WrongTypes) {
  expect_error([](YAML::Node& n) { n["trim"]["V_ft_s"] = "fast"; }, "trim.V_ft_s");
  expect_error([](YAML::Node& n) { n["trim"]["bounds"]["Phi"] = 0.5; }, "trim.bounds.Phi");
  expect_error([](YAML::Node& n) { n["scaling"]["state"] = 3; }, "scaling.state");
  expect_error([](YAML::Node& n) { n["lmi"]["r"] = "half"; }, "lmi.r");
  expect_error([](YAML::Node& n) { n["schema"] = "fahvsim.design/9"; }, "schema");
}

TEST(SynthesisDesignConfig, NonPositiveValues) {
  expect_error([](YAML::Node& n) { n["lqr"]["state_weights"]["V"] = 0.0; }, "lqr.state_weights.V");
  expect_error([](YAML::Node& n) { n["lqr"]["input_weights"]["delta_e"] = -1.0; },
               "lqr.input_weights.delta_e");
  expect_error([](YAML::Node& n) { n["scaling"]["state"]["h"] = -1000.0; }, "scaling.state.h");
  expect_error([](YAML::Node& n) { n["lmi"]["r"] = -0.1; }, "lmi.r");
  expect_error([](YAML::Node& n) { n["lmi"]["r"]["fraction_of_margin"] = 1.5; },
               "lmi.r.fraction_of_margin");
  expect_error([](YAML::Node& n) { n["adaptive"]["delta"] = 0.0; }, "adaptive.delta");
  expect_error([](YAML::Node& n) { n["trim"]["bounds"]["delta_e_deg"][0] = 40.0; },
               "trim.bounds.delta_e_deg");
}

TEST(SynthesisDesignConfig, UnknownKeys) {
  expect_error([](YAML::Node& n) { n["lqr"]["state_weight"] = 1.0; }, "lqr.state_weight");
  expect_error([](YAML::Node& n) { n["lqr"]["state_weights"]["gamma"] = 1.0; },
               "lqr.state_weights.gamma");
  expect_error([](YAML::Node& n) { n["lmi"]["r"]["fraction"] = 0.5; }, "lmi.r.fraction");
  expect_error([](YAML::Node& n) { n["extra"] = 1; }, "extra");
}

}  // namespace
}  // namespace fahv::synthesis
