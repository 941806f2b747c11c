# gains: the controller gains file (schema fahvsim.gains/1), its reading and
# writing, content hashes and the provenance checks. Everything at run time that
# needs the gains links this module, which needs no optimizer.
find_package(OpenSSL REQUIRED)
fahv_add_module(gains
  SOURCES gains_io.cpp file_hash.cpp provenance.cpp
  DEPS fahv::model fahv::config Eigen3::Eigen OpenSSL::Crypto)
