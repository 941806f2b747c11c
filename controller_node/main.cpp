// controller_node: a registered controller (asmc, baseline, ...) on the
// lockstep topics: x_k and r_k in, u_k for exactly step k out.
#include "fahv/lockstep/node_cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fahvsim controller node: a registered control law over DDS, in lockstep"};
  fahv::lockstep::NodeArgs args;
  fahv::lockstep::add_node_options(app, args, FAHV_DEFAULT_SIM);
  CLI11_PARSE(app, argc, argv);
  return fahv::lockstep::run_node_main("controller_node", [&] {
    fahv::lockstep::run_controller_node(fahv::lockstep::load_node_common(args));
  });
}
