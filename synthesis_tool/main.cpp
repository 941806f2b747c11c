// synthesis_tool: turns config/vehicle.yaml and config/design.yaml into a gains
// file (schema fahvsim.gains/1). See libfahv/fahv/synthesis/pipeline.hpp.
//
//   synthesis_tool --vehicle V.yaml --design D.yaml --out gains.yaml
//                  [--h FT --V FT_S --gamma-deg DEG] [--quiet]
//   synthesis_tool --check-fresh gains.yaml [--vehicle ..] [--design ..] [--h ..]
//
// Exit codes: 0 success (or fresh), 1 not fresh, 2 synthesis or configuration
// failure. On a failed synthesis an existing file at --out is removed, so a
// stale gains file is never mistaken for the new result.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "fahv/config/yaml_reader.hpp"
#include "fahv/synthesis/pipeline.hpp"

int main(int argc, char** argv) {
  namespace syn = fahv::synthesis;
  CLI::App app{"fahvsim synthesis: trim, linearization, reference model, Theorem 1 LMI, gains"};
  std::string vehicle = std::string(FAHV_CONFIG_DIR) + "/vehicle.yaml";
  std::string design = std::string(FAHV_CONFIG_DIR) + "/design.yaml";
  std::string out, check_fresh;
  std::optional<double> h, V, gamma_deg;
  bool quiet = false;
  app.add_option("--vehicle", vehicle, "vehicle file (fahvsim.vehicle/1)")->capture_default_str();
  app.add_option("--design", design, "design file (fahvsim.design/1)")->capture_default_str();
  auto* out_opt = app.add_option("--out", out, "gains file to write (atomically)");
  auto* fresh_opt =
      app.add_option("--check-fresh", check_fresh,
                     "exit 0 if this gains file matches the current inputs, 1 if not");
  app.add_option("--h", h, "trim altitude, ft (overrides the design file)");
  app.add_option("--V", V, "trim speed, ft/s (overrides the design file)");
  app.add_option("--gamma-deg", gamma_deg,
                 "trim flight-path angle, deg (overrides the design file)");
  app.add_flag("--quiet", quiet, "print only errors");
  out_opt->excludes(fresh_opt);
  CLI11_PARSE(app, argc, argv);

  syn::SynthesisOptions opt;
  opt.vehicle_file = vehicle;
  opt.design_file = design;
  opt.h_ft = h;
  opt.V_ft_s = V;
  opt.gamma_deg = gamma_deg;

  if (!check_fresh.empty()) {
    const fahv::gains::Freshness f = syn::check_fresh(check_fresh, opt);
    if (!quiet) std::cout << f.reason << "\n";
    return f.fresh ? 0 : 1;
  }
  if (out.empty()) {
    std::cerr << "synthesis_tool: --out is required (or --check-fresh)\n";
    return 2;
  }
  try {
    const syn::SynthesisReport rep = syn::synthesize_to_file(opt, out);
    if (!quiet) std::cout << syn::format_report(rep) << "wrote " << out << "\n";
    return 0;
  } catch (const fahv::config::ConfigError& e) {
    std::cerr << "synthesis_tool: configuration error: " << e.what() << "\n";
  } catch (const syn::SynthesisError& e) {
    std::cerr << "synthesis_tool: synthesis failed in stage " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "synthesis_tool: " << e.what() << "\n";
  }
  std::cerr << "synthesis_tool: no gains file written; " << out << " does not exist\n";
  return 2;
}
