// reference_node: command prefilter and reference model (Eq. 4) from the gains
// file; publishes /fahv/reference ahead of the plant, paced by /clock ticks.
#include "fahv/lockstep/node_cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fahvsim reference node: prefilter and reference model over DDS, in lockstep"};
  fahv::lockstep::NodeArgs args;
  fahv::lockstep::add_node_options(app, args, FAHV_DEFAULT_SIM);
  CLI11_PARSE(app, argc, argv);
  return fahv::lockstep::run_node_main("reference_node", [&] {
    fahv::lockstep::run_reference_node(fahv::lockstep::load_node_common(args));
  });
}
